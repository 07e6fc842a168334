#include "sim/cli/progress_bar.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace riser::cli {
namespace {

constexpr double kRedrawInterval_s = 0.25;
constexpr int kBarWidth = 24;

}  // namespace

void format_duration(double seconds, char* text, std::size_t size) {
  if (!std::isfinite(seconds)) {
    std::snprintf(text, size, "--");
  } else if (seconds >= 3600.0) {
    const auto minutes = static_cast<long>(seconds / 60.0);
    std::snprintf(text, size, "%ldh%02ldm", minutes / 60, minutes % 60);
  } else if (seconds >= 60.0) {
    const auto whole = static_cast<long>(seconds);
    std::snprintf(text, size, "%ldm%02lds", whole / 60, whole % 60);
  } else {
    std::snprintf(text, size, "%.1fs", seconds);
  }
}

ProgressBar::ProgressBar(std::FILE* stream)
    : stream_(stream), terminal_(isatty(fileno(stream)) != 0) {}

void ProgressBar::update(const RunProgress& progress) {
  const double fraction = progress.total_steps > 0 ? static_cast<double>(progress.steps) /
                                                         static_cast<double>(progress.total_steps)
                                                   : 1.0;
  if (terminal_) {
    if (progress.wall_s - last_draw_wall_s_ < kRedrawInterval_s &&
        progress.steps < progress.total_steps)
      return;
  } else {
    const int tenth = static_cast<int>(fraction * 10.0);
    if (tenth == last_tenth_) return;
    last_tenth_ = tenth;
  }
  last_draw_wall_s_ = progress.wall_s;
  draw(progress);
}

void ProgressBar::draw(const RunProgress& progress) {
  const double fraction = progress.total_steps > 0 ? static_cast<double>(progress.steps) /
                                                         static_cast<double>(progress.total_steps)
                                                   : 1.0;
  const double wall = std::max(progress.wall_s, 1e-9);
  const double steps_per_s = static_cast<double>(progress.steps) / wall;
  const double sim_per_wall = progress.time_s / wall;
  const double eta = steps_per_s > 0.0
                         ? static_cast<double>(progress.total_steps - progress.steps) / steps_per_s
                         : std::nan("");
  const int filled = static_cast<int>(fraction * kBarWidth);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(kBarWidth, '.');
  char eta_text[16];
  format_duration(eta, eta_text, sizeof eta_text);
  std::fprintf(stream_,
               "%s[%s] %5.1f%%  t = %.4f / %.4g s  %.1f steps/s  %.3g sim-s/wall-s  ETA %s%s",
               terminal_ ? "\r" : "", bar.c_str(), 100.0 * fraction, progress.time_s,
               progress.end_s, steps_per_s, sim_per_wall, eta_text, terminal_ ? "\033[K" : "\n");
  std::fflush(stream_);
  drawn_ = true;
}

void ProgressBar::finish() {
  if (terminal_ && drawn_) std::fputc('\n', stream_);
}

}  // namespace riser::cli
