#pragma once

// Which members of a case may change while a run goes on, and whether a change keeps to them
// (docs/case-file.md, "Steering"). The schema marks them x-steerable: the gas inflow velocity or
// profile of an inlet, the feed's rate and entry velocity, the return leg's delay, the end time
// and the snapshot and checkpoint intervals. Everything else is fixed once a run starts.

#include <string>
#include <string_view>
#include <vector>

#include "sim/case/case_error.hpp"

namespace riser {

// The JSON pointers of the steerable members, from the case schema's x-steerable marks, e.g.
// "/time/end_s" and "/boundaries/bottom/inflow_velocity_m_s".
const std::vector<std::string>& steerable_pointers();

// Whether the member at `pointer` lies within a steerable member (by whole reference tokens).
bool is_steerable(std::string_view pointer);

// One error per member that differs between two resolved cases (write_case_json's text) and
// is not steerable, named by its pointer in `next`; none when the change keeps to the steerable
// members. Throws std::invalid_argument if either text is not JSON.
std::vector<CaseError> unsteerable_changes(std::string_view current_json,
                                           std::string_view next_json);

}  // namespace riser
