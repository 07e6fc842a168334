// The study reader on any bytes: it reports errors and never throws (once a huge array index in
// an axis pointer threw), every error names a JSON pointer, and a study it accepts promises
// runs whose cases validate, whose seeds are those of a case (0 to 2^63 - 1, once one overflowed
// to -2^63), and whose count is within the limits.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "sim/case/case_json.hpp"
#include "sim/study/study.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const riser::StudyLimits limits;
  const riser::StudyParseResult parsed = riser::parse_study(text, limits);
  if (!parsed.ok()) {
    if (parsed.errors.empty()) std::abort();  // refused without a reason
    for (const riser::CaseError& error : parsed.errors)
      if (!error.pointer.empty() && error.pointer.front() != '/') std::abort();
    return 0;
  }
  const std::vector<riser::StudyRun> runs = parsed.value->runs();
  if (runs.empty() || static_cast<int>(runs.size()) > limits.max_runs) std::abort();
  for (const riser::StudyRun& run : runs)
    if (run.seed < 0 || run.spec.seed != run.seed) std::abort();
  // Each member's case once, and the last run, whose seed is the largest.
  for (std::size_t k = 0; k < runs.size(); k += static_cast<std::size_t>(parsed.value->seeds))
    if (!riser::parse_case(riser::write_case_json(runs[k].spec), limits.case_limits).ok())
      std::abort();
  if (!riser::parse_case(riser::write_case_json(runs.back().spec), limits.case_limits).ok())
    std::abort();
  return 0;
}
