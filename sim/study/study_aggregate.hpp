#pragma once

// A study's results from its runs' files: for each member, the statistics of study_summary.hpp,
// and the curves a riser engineer plots, each as the mean over the member's succeeded seeds with
// its standard error:
//   profiles, averaged over the records in the member's time window: the solids area fraction
//     along the height (the solids holdup profile), each species' particles per height bin (the
//     paper's Figs. 10-12), and the vertical-velocity and kinetic-energy histograms (Fig. 7);
//   time series: every scalar series of the runs over time (particles in the riser: Fig. 8).
// summary.json and summary.csv are written from the same numbers as the study's results.h5, so
// the CLI (riser study) and the daemon (GET /api/v1/studies/{id}/summary) agree.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "sim/output/study_results.hpp"
#include "sim/study/study.hpp"

namespace riser {

// One run of a study as it stands.
struct StudyRunRecord {
  std::size_t member = 0;
  std::int64_t seed = 0;
  bool succeeded = false;
  std::string state;   // e.g. succeeded, failed, running, queued
  std::string reason;  // why it failed
  std::string run;     // how a reader finds the run: its directory under the study's, or its id
  std::filesystem::path directory;  // where its series.csv and results.h5 are
};

// The study's numbers from the succeeded runs' series.csv and results.h5. A succeeded run whose
// files cannot be read is marked failed in `runs`, with the reason.
output::StudyResults aggregate_study(const Study& study, std::string_view study_json,
                                     std::vector<StudyRunRecord>& runs);

// summary.json: the study, and for each member its window, its statistics and its runs.
std::string study_summary_json(const output::StudyResults& results,
                               const std::vector<StudyRunRecord>& runs);
// summary.csv: member,statistic,unit,mean,standard_error,seeds, a line per member and statistic.
std::string study_summary_csv(const output::StudyResults& results);

}  // namespace riser
