#pragma once

// results.h5: the consolidated results of one run, written when it ends (and rebuilt for an
// interrupted run): the resolved case, a summary, the diagnostic time series and the list of
// snapshot files (docs/design.md section 4.2; layout in docs/output.md). Plain data in, file out.

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/output/output_error.hpp"
#include "sim/output/snapshot.hpp"

namespace riser::output {

// One value per record time.
struct SeriesColumn {
  std::string name, unit, description;
  std::vector<double> values;
};

// Row-major (record, axis), e.g. a vertical distribution per record or a histogram.
struct SeriesMatrix {
  std::string name, unit, description;
  std::string axis_name, axis_unit;
  std::vector<double> axis;
  std::vector<double> values;
};

// A group outside /series with attributes only, e.g. /steady/pressure_drop.
struct AttributeGroup {
  std::string path;
  std::vector<std::pair<std::string, std::string>> text_attributes;
  std::vector<std::pair<std::string, double>> number_attributes;
};

// A dataset outside /series, e.g. /residence/residence_s, in a group of `groups` listed before
// it; row-major in `shape` (empty: one dimension). A list with one value per particle is marked:
// results.json (sim/run/results_summary.hpp) leaves it to results.h5.
struct Dataset {
  std::string path, unit, description;
  std::vector<double> values;
  std::vector<std::size_t> shape;
  bool per_particle = false;
};

struct Results {
  std::string resolved_case_json;  // the root attribute "case", and the dataset /case/json
  std::vector<std::pair<std::string, std::string>> text_attributes;  // e.g. status, riser_version
  std::vector<std::pair<std::string, double>> number_attributes;     // e.g. wall_time_s, steps
  std::vector<double> series_time_s;
  std::vector<SeriesColumn> series;
  std::vector<SeriesMatrix> matrices;
  std::vector<SnapshotEntry> snapshots;  // listed (file, time, step), their data not copied
  std::vector<AttributeGroup> groups;    // written in order, so that parents come first
  std::vector<Dataset> datasets;
};

// Writes `file` as `file.part`, fsyncs it and renames it into place. Throws OutputError, leaving
// no file, if a name is not a plain name or is used twice, a size does not match the records,
// a number is not finite, or the file cannot be written.
void write_results(const std::filesystem::path& file, const Results& results);

// The series and matrices of a results file as write_results wrote them (the snapshot list, the
// case and the attributes are not read). Throws OutputError if the file is not such a file.
Results read_results_series(const std::filesystem::path& file);

// A text attribute of a results file's root, e.g. "status" (succeeded, failed or stopped) or
// "reason"; none when there is no readable results file or it has no such attribute.
std::optional<std::string> read_results_attribute(const std::filesystem::path& file,
                                                  const std::string& name);

}  // namespace riser::output
