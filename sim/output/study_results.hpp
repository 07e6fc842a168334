#pragma once

// A study's results.h5: for each member, the mean over its seeds and the standard error of every
// statistic, of every curve along an axis (the vertical profiles and the histograms, averaged over
// the study's time window) and of every series over time (layout in docs/output.md). Plain data
// in, file out; sim/study computes the numbers.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace riser::output {

struct StatisticResult {
  std::string name, unit;
  double mean = 0.0;
  double standard_error = 0.0;  // s / sqrt(n), 0 for one seed
  int seeds = 0;
  // From the runs' own block-averaged error bars, sqrt(sum SE_i^2) / n; none when a run has no
  // such error bar (a statistic read at the window's end, or blocking without a plateau).
  std::optional<double> within_run_standard_error;
};

// mean[k] and standard_error[k] belong to axis[k].
struct CurveResult {
  std::string name, unit, description;
  std::string axis_name, axis_unit;
  std::vector<double> axis, mean, standard_error;
  int seeds = 0;
};

struct StudyMemberResult {
  std::string name;
  double window_from_s = 0.0, window_to_s = 0.0;
  int runs_succeeded = 0, runs_failed = 0;
  std::vector<StatisticResult> statistics;
  std::vector<CurveResult> profiles;     // along height, velocity or energy
  std::vector<CurveResult> time_series;  // along time
};

struct StudyResults {
  std::string name, description;
  std::string study_json;  // the study as it was given
  int seeds = 0;
  long long first_seed = 0;
  std::vector<StudyMemberResult> members;
};

// Writes `file` as `file.part` and renames it into place. Throws OutputError, leaving no file,
// when a number is not finite, a curve's sizes disagree, or the file cannot be written.
void write_study_results(const std::filesystem::path& file, const StudyResults& results);

}  // namespace riser::output
