#pragma once

// `riser bench`: the accuracy-cost report (sim/accuracy/accuracy_cost.hpp).

#include <string_view>
#include <vector>

namespace riser::cli {

// Returns the process exit code: 0 when the matrix ran and the report was written, 1 for bad
// arguments, 3 when a run or the report failed.
int bench(std::vector<std::string_view> args);

}  // namespace riser::cli
