#include "sim/cli/progress_file_writer.hpp"

#include "sim/output/atomic_file.hpp"
#include "sim/run/progress_file.hpp"

namespace riser::cli {

void ProgressFile::update(const RunProgress& progress) {
  if (file_.empty()) return;
  last_ = progress;
  last_->series = nullptr;
  if (last_write_wall_s_ >= 0.0 && progress.wall_s - last_write_wall_s_ < 0.5) return;
  last_write_wall_s_ = progress.wall_s;
  output::write_text_atomically(file_, progress_file_text(*last_));
}

void ProgressFile::finish() {
  if (!file_.empty() && last_) output::write_text_atomically(file_, progress_file_text(*last_));
}

}  // namespace riser::cli
