// results.h5 (sim/output/results.hpp): the case, the summary, the series and the snapshot list,
// and rejection of what would make a wrong file.

#include "sim/output/results.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "sim/output/hdf5_file.hpp"
#include "tests/unit/output/output_test_support.hpp"

namespace riser::output {
namespace {

using hdf5::Reader;
using hdf5::Shape;
using test::TempDir;
using testing::HasSubstr;

Results sample_results() {
  Results results;
  results.resolved_case_json = R"({"domain": {"width_m": 0.07}})";
  results.text_attributes = {{"status", "finished"}, {"riser_version", "0.1.0"}};
  results.number_attributes = {{"wall_time_s", 12.5}, {"steps", 4000}};
  results.series_time_s = {0.0, 0.1, 0.2};
  results.series = {{"solids_mass", "kg/m", "solids in the riser per metre of depth", {1, 2, 3}},
                    {"max_gas_speed", "m/s", "largest gas speed", {4, 5, 6}}};
  results.matrices = {{.name = "solids_fraction_profile",
                       .unit = "1",
                       .description = "solids fraction by height",
                       .axis_name = "height",
                       .axis_unit = "m",
                       .axis = {0.1, 0.3},
                       .values = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6}}};
  results.snapshots = {{"snapshots/snap_000000.h5", 0.0, 0, 0},
                       {"snapshots/snap_000100.h5", 0.1, 100, 2500}};
  return results;
}

template <class Write>
void expect_rejected(const TempDir& dir, Write write, const std::vector<std::string>& parts) {
  try {
    write();
    ADD_FAILURE() << "no OutputError";
  } catch (const OutputError& error) {
    for (const std::string& part : parts)
      EXPECT_THAT(error.what(), HasSubstr(part));
  }
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Results, HoldsTheCaseTheSummaryTheSeriesAndTheSnapshotList) {
  const TempDir dir;
  write_results(dir / "results.h5", sample_results());
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"results.h5"});

  const Reader reader(dir / "results.h5");
  EXPECT_EQ(reader.attribute<std::int32_t>("/", "riser_format_version"), kFormatVersion);
  EXPECT_EQ(reader.string_attribute("/", "case"), sample_results().resolved_case_json);
  EXPECT_EQ(reader.read_string("/case/json"), sample_results().resolved_case_json);
  EXPECT_EQ(reader.string_attribute("/", "status"), "finished");
  EXPECT_EQ(reader.attribute<double>("/", "steps"), 4000);

  EXPECT_EQ(reader.read<double>("/series/time"), (std::vector<double>{0.0, 0.1, 0.2}));
  EXPECT_EQ(reader.string_attribute("/series/time", "unit"), "s");
  EXPECT_EQ(reader.read<double>("/series/solids_mass"), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(reader.string_attribute("/series/solids_mass", "unit"), "kg/m");
  EXPECT_EQ(reader.string_attribute("/series/solids_mass", "description"),
            "solids in the riser per metre of depth");

  EXPECT_EQ(reader.shape("/series/solids_fraction_profile"), (Shape{3, 2}));
  EXPECT_EQ(reader.string_attribute("/series/solids_fraction_profile", "axis"),
            "solids_fraction_profile_axis");
  EXPECT_EQ(reader.read<double>("/series/solids_fraction_profile_axis"),
            (std::vector<double>{0.1, 0.3}));
  EXPECT_EQ(reader.string_attribute("/series/solids_fraction_profile_axis", "unit"), "m");
  EXPECT_EQ(reader.string_attribute("/series/solids_fraction_profile_axis", "description"),
            "height");

  EXPECT_EQ(reader.read_strings("/snapshots/file"),
            (std::vector<std::string>{"snapshots/snap_000000.h5", "snapshots/snap_000100.h5"}));
  EXPECT_EQ(reader.read<double>("/snapshots/time_s"), (std::vector<double>{0.0, 0.1}));
  EXPECT_EQ(reader.read<std::int64_t>("/snapshots/step"), (std::vector<std::int64_t>{0, 100}));
  EXPECT_EQ(reader.read<std::uint64_t>("/snapshots/particle_count"),
            (std::vector<std::uint64_t>{0, 2500}));
}

TEST(Results, ALargeCaseFitsInTheRootAttribute) {
  const TempDir dir;
  Results results = sample_results();
  results.resolved_case_json = "{\"padding\": \"" + std::string(300'000, 'x') + "\"}";
  write_results(dir / "results.h5", results);
  EXPECT_EQ(Reader(dir / "results.h5").string_attribute("/", "case"), results.resolved_case_json);
}

TEST(Results, NoRecordsAndNoSnapshotsAreFine) {
  const TempDir dir;
  Results results;
  results.resolved_case_json = "{}";
  results.matrices = {{.name = "histogram", .unit = "1", .axis_unit = "m", .axis = {1, 2}}};
  write_results(dir / "results.h5", results);
  const Reader reader(dir / "results.h5");
  EXPECT_EQ(reader.shape("/series/time"), (Shape{0}));
  EXPECT_EQ(reader.shape("/series/histogram"), (Shape{0, 2}));
  EXPECT_TRUE(reader.read_strings("/snapshots/file").empty());
}

TEST(Results, NaNInASeriesIsRejectedNamingTheSeries) {
  const TempDir dir;
  Results results = sample_results();
  results.series[1].values[2] = std::numeric_limits<double>::quiet_NaN();
  expect_rejected(dir, [&] { write_results(dir / "results.h5", results); },
                  {(dir / "results.h5").string(), "/series/max_gas_speed: element 2 is nan"});
}

TEST(Results, NaNInTheSummaryIsRejected) {
  const TempDir dir;
  Results results = sample_results();
  results.number_attributes.emplace_back("mean_slip", std::numeric_limits<double>::infinity());
  expect_rejected(dir, [&] { write_results(dir / "results.h5", results); },
                  {"/ attribute mean_slip: element 0 is inf"});
}

TEST(Results, InconsistentResultsAreRejectedBeforeAFileIsMade) {
  const TempDir dir;
  const auto rejects = [&](const Results& results, const std::string& message) {
    expect_rejected(dir, [&] { write_results(dir / "results.h5", results); }, {message});
  };
  Results short_series = sample_results();
  short_series.series[0].values.pop_back();
  rejects(short_series, "/series/solids_mass: has 2 values where 3 are expected");

  Results short_matrix = sample_results();
  short_matrix.matrices[0].values.pop_back();
  rejects(short_matrix, "/series/solids_fraction_profile: has 5 values where 6 are expected");

  Results clash = sample_results();
  clash.series[1].name = "solids_fraction_profile_axis";
  rejects(clash, "series name \"solids_fraction_profile_axis\" is used twice");

  Results time_column = sample_results();
  time_column.series[0].name = "time";
  rejects(time_column, "series name \"time\" is used twice");

  Results case_attribute = sample_results();
  case_attribute.text_attributes.emplace_back("case", "shadow");
  rejects(case_attribute, "root attribute name \"case\" is used twice");

  Results bad_name = sample_results();
  bad_name.series[0].name = "solids mass";
  rejects(bad_name, "series name \"solids mass\"");

  Results no_unit = sample_results();
  no_unit.series[0].unit.clear();
  rejects(no_unit, "/series/solids_mass: needs a unit");
}

TEST(Results, AMissingDirectoryThrowsNamingThePath) {
  const TempDir dir;
  const std::filesystem::path file = dir / "missing" / "results.h5";
  expect_rejected(dir, [&] { write_results(file, sample_results()); }, {file.string()});
}

TEST(Results, SeriesAndMatricesReadBackAsWritten) {
  const TempDir dir;
  const Results written = sample_results();
  write_results(dir / "results.h5", written);
  const Results read = read_results_series(dir / "results.h5");
  EXPECT_EQ(read.series_time_s, written.series_time_s);
  ASSERT_EQ(read.series.size(), written.series.size());
  for (std::size_t k = 0; k < read.series.size(); ++k) {
    EXPECT_EQ(read.series[k].name, written.series[k].name);
    EXPECT_EQ(read.series[k].unit, written.series[k].unit);
    EXPECT_EQ(read.series[k].description, written.series[k].description);
    EXPECT_EQ(read.series[k].values, written.series[k].values);
  }
  ASSERT_EQ(read.matrices.size(), 1u);
  const SeriesMatrix& m = read.matrices[0];
  EXPECT_EQ(m.name, "solids_fraction_profile");
  EXPECT_EQ(m.axis_name, "height");
  EXPECT_EQ(m.axis_unit, "m");
  EXPECT_EQ(m.axis, written.matrices[0].axis);
  EXPECT_EQ(m.values, written.matrices[0].values);
  EXPECT_EQ(read_results_attribute(dir / "results.h5", "status"), "finished");
  EXPECT_EQ(read_results_attribute(dir / "none.h5", "status"), std::nullopt);
}

}  // namespace
}  // namespace riser::output
