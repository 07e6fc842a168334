// A study's results.h5 (sim/output/study_results.hpp): every member's statistics and curves read
// back exactly as given, and what would make a wrong file (a NaN, a curve whose sizes disagree, a
// name that is not plain) refused with no file left behind.

#include "sim/output/study_results.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "sim/output/hdf5_file.hpp"
#include "sim/output/output_error.hpp"
#include "tests/unit/output/output_test_support.hpp"

namespace riser::output {
namespace {

using hdf5::Reader;
using test::TempDir;
using testing::HasSubstr;

StudyResults sample() {
  StudyResults results;
  results.name = "restitution";
  results.description = "e from 0.7 to 1";
  results.study_json = R"({"name": "restitution"})";
  results.seeds = 5;
  results.first_seed = 11;
  StudyMemberResult member{"e = 0.7", 0.4, 1.2, 4, 1};
  member.statistics = {{"particles_in_riser", "1", 512.5, 3.25, 4},
                       {"pressure_drop", "Pa", 812.0, 0.0, 4}};
  member.profiles = {{"solids_area_fraction",
                      "1",
                      "holdup by height",
                      "height",
                      "m",
                      {0.1, 0.3},
                      {0.2, 0.05},
                      {0.01, 0.002},
                      4}};
  member.time_series = {{"particles_in_riser",
                         "1",
                         "particles",
                         "time",
                         "s",
                         {0.0, 0.5, 1.0},
                         {500, 510, 515},
                         {0, 2, 3},
                         4}};
  results.members = {member};
  return results;
}

TEST(StudyResults, HoldsEveryMembersStatisticsAndCurves) {
  const TempDir dir;
  write_study_results(dir / "results.h5", sample());
  const Reader reader(dir / "results.h5");
  EXPECT_EQ(reader.string_attribute("/", "kind"), "study");
  EXPECT_EQ(reader.string_attribute("/", "study"), "restitution");
  EXPECT_EQ(reader.attribute<std::int32_t>("/", "seeds"), 5);
  EXPECT_EQ(reader.attribute<std::int64_t>("/", "first_seed"), 11);
  EXPECT_EQ(reader.read_string("/study_json"), R"({"name": "restitution"})");
  const std::string m = "/members/member_0";
  EXPECT_EQ(reader.string_attribute(m, "name"), "e = 0.7");
  EXPECT_EQ(reader.attribute<double>(m, "window_to_s"), 1.2);
  EXPECT_EQ(reader.attribute<std::int32_t>(m, "runs_failed"), 1);
  EXPECT_EQ(reader.read_strings(m + "/statistics/name"),
            (std::vector<std::string>{"particles_in_riser", "pressure_drop"}));
  EXPECT_EQ(reader.read_strings(m + "/statistics/unit"), (std::vector<std::string>{"1", "Pa"}));
  EXPECT_EQ(reader.read<double>(m + "/statistics/mean"), (std::vector<double>{512.5, 812.0}));
  EXPECT_EQ(reader.read<double>(m + "/statistics/standard_error"),
            (std::vector<double>{3.25, 0.0}));
  const std::string holdup = m + "/profiles/solids_area_fraction";
  EXPECT_EQ(reader.read<double>(holdup + "/axis"), (std::vector<double>{0.1, 0.3}));
  EXPECT_EQ(reader.read<double>(holdup + "/mean"), (std::vector<double>{0.2, 0.05}));
  EXPECT_EQ(reader.read<double>(holdup + "/standard_error"), (std::vector<double>{0.01, 0.002}));
  EXPECT_EQ(reader.string_attribute(holdup, "axis_unit"), "m");
  EXPECT_EQ(reader.attribute<std::int32_t>(holdup, "seeds"), 4);
  EXPECT_EQ(reader.read<double>(m + "/time_series/particles_in_riser/mean"),
            (std::vector<double>{500, 510, 515}));
}

void expect_refused(StudyResults results, const std::string& part) {
  const TempDir dir;
  try {
    write_study_results(dir / "results.h5", results);
    ADD_FAILURE() << "no OutputError for " << part;
  } catch (const OutputError& error) {
    EXPECT_THAT(error.what(), HasSubstr(part));
  }
  EXPECT_TRUE(dir.entries().empty());
}

TEST(StudyResults, RefusesWhatWouldMakeAWrongFile) {
  StudyResults nan = sample();
  nan.members[0].statistics[0].standard_error = std::numeric_limits<double>::quiet_NaN();
  expect_refused(nan, "statistics/particles_in_riser");
  StudyResults short_curve = sample();
  short_curve.members[0].profiles[0].standard_error.pop_back();
  expect_refused(short_curve, "solids_area_fraction/standard_error");
  StudyResults bad_name = sample();
  bad_name.members[0].time_series[0].name = "particles in riser";
  expect_refused(bad_name, "particles in riser");
}

}  // namespace
}  // namespace riser::output
