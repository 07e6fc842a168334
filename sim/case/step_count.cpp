#include "sim/case/step_count.hpp"

#include <cmath>

namespace riser {

double step_count_as_double(const Time& time) {
  return std::ceil(time.end_s / time.dt_s - 0.5);
}

std::int64_t step_count(const Time& time) {
  return static_cast<std::int64_t>(step_count_as_double(time));
}

}  // namespace riser
