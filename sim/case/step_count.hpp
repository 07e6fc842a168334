#pragma once

// The steps of dt_s a run to end_s takes: end_s / dt_s to the nearest whole number, a half
// rounded down, so that a run ends within half a step of end_s (1.2 s at 5e-5 s is 24 000 steps,
// though 1.2 / 5e-5 is 23 999.999999999996 in doubles). The simulation, its progress, the
// validation's step limit and the benchmarks all count steps with it.

#include <cstdint>

#include "sim/case/case.hpp"

namespace riser {

// Any case, as the validation needs it before it knows that the count fits an integer.
double step_count_as_double(const Time& time);
// A validated case (at most CaseLimits::max_steps steps).
std::int64_t step_count(const Time& time);

}  // namespace riser
