#pragma once

// The progress of `riser run` on stderr: simulated time, steps per second, simulated seconds per
// wall second and the time left. On a terminal one line is redrawn a few times a second; into a
// file or pipe a line is written at every tenth of the run.

#include <cstdio>

#include "sim/run/case_run.hpp"

namespace riser::cli {

class ProgressBar {
 public:
  explicit ProgressBar(std::FILE* stream);
  void update(const RunProgress& progress);
  // Ends the redrawn line.
  void finish();

 private:
  void draw(const RunProgress& progress);

  std::FILE* stream_;
  bool terminal_;
  double last_draw_wall_s_ = -1.0;
  int last_tenth_ = -1;
  bool drawn_ = false;
};

// "1h02m", "4m05s", "12.3s".
void format_duration(double seconds, char* text, std::size_t size);

}  // namespace riser::cli
