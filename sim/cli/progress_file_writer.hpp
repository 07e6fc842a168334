#pragma once

// `riser run --progress-file FILE`: the run's progress (sim/run/progress_file.hpp) written to
// FILE, atomically, at most twice a second of wall time and once more at the end.

#include <filesystem>
#include <optional>

#include "sim/run/case_run.hpp"

namespace riser::cli {

class ProgressFile {
 public:
  // An empty path writes nothing.
  explicit ProgressFile(std::filesystem::path file) : file_(std::move(file)) {}
  void update(const RunProgress& progress);
  void finish();

 private:
  std::filesystem::path file_;
  std::optional<RunProgress> last_;  // without its series
  double last_write_wall_s_ = -1.0;
};

}  // namespace riser::cli
