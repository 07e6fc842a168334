#pragma once

// A case's schedule (docs/case-file.md, "Schedules"): changes of the steerable members at step
// boundaries (a steered run's log, which a new run of the case repeats bit for bit) and ramps,
// steerable numbers as piecewise-linear functions of simulated time. This header checks them
// and says which case is in force at a step; sim/run takes them as the run goes.

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "sim/case/case.hpp"
#include "sim/case/case_error.hpp"
#include "sim/case/case_json.hpp"

namespace riser {

// The step at which a ramp sample at simulated time t is taken: the nearest step boundary.
std::int64_t step_of_time(double time_s, double dt_s);

// Every problem of the schedule of an otherwise valid case, by pointer: changes out of step
// order, a patch that touches a member that is not steerable or is ramped, or that leaves an
// invalid case (named at its member in the patch); a ramp of a member that is not a steerable
// number, points out of time order, a value outside the member's range, a sample interval below
// the time step. The changes cost a parse each; ScheduleChecks::ramps_only leaves them out.
std::vector<CaseError> schedule_errors(const Case& c, const CaseLimits& limits,
                                       ScheduleChecks checks = ScheduleChecks::all);

// The case's JSON without its schedule, with its first `taken` changes applied (compact text):
// what a further change applies to.
std::string changed_case_json(const Case& c, std::size_t taken);

// The problems of one more change `patch` of `c` on top of `changed` (changed_case_json's text):
// a member it touches that is not steerable or is ramped, or a case it leaves invalid, each
// named by its pointer in the patch. One parse, however many changes came before.
std::vector<CaseError> change_errors(const std::string& changed, const Case& c,
                                     const std::string& patch, const CaseLimits& limits);

// The value of a ramp at simulated time t (its first value before its first point, the last
// after the last), between points on the straight line.
double ramp_value(const Ramp& ramp, double time_s);

// Whether some ramp takes a new value at this step.
bool ramp_sample_due(const Case& c, std::int64_t step);

// The case with its first `taken` changes applied and each ramp at its last sample at or before
// `step`; its schedule stays as given. Throws std::invalid_argument, naming the problem, when
// that is not a valid case.
Case case_in_force(const Case& c, std::size_t taken, std::int64_t step);
// The same from changed_case_json(c, taken), without applying the changes again.
Case case_in_force_from(const std::string& changed, const Case& c, std::int64_t step);

// Whether a run whose checkpoint holds `checkpointed` (write_case_json's text) may continue
// with `given`: the same case, except that the changes of the checkpointed schedule may be
// followed by more (changes the run had not yet taken when the checkpoint was written).
bool continues_case(std::string_view checkpointed, std::string_view given);

}  // namespace riser
