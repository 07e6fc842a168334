// A study's results from its runs' files (sim/study/study_aggregate.cpp), on runs whose files are
// written here with known numbers: the profiles and time series are means over the seeds with
// the standard error s / sqrt(n), the solids holdup is the particles' cross-section over the
// bin's area, a run whose files cannot be read counts as failed, and summary.json and
// summary.csv carry the same numbers.

#include "sim/study/study_aggregate.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <numbers>

#include "sim/output/results.hpp"
#include "sim/run/series_csv.hpp"
#include "tests/support/temp_dir.hpp"

namespace riser {
namespace {

constexpr std::string_view kStudy = R"({"name": "two seeds", "base": {"preset": "resting_bed",
  "overrides": {"time": {"end_s": 0.3}}}, "members": [{"name": "only", "patch": {}}],
  "seeds": 3, "window": {"from_s": 0.1, "to_s": 0.3}})";

// A run of 4 records at 0, 0.1, 0.2, 0.3 s whose particle counts are `base` + record, with every
// particle in the lowest of two height bins.
void write_run(const std::filesystem::path& dir, double base, const std::string& species) {
  std::filesystem::create_directories(dir);
  output::Results results;
  results.resolved_case_json = "{}";
  results.series_time_s = {0.0, 0.1, 0.2, 0.3};
  std::vector<double> counts, heights;
  for (int r = 0; r < 4; ++r) {
    counts.push_back(base + r);
    heights.insert(heights.end(), {base + r, 0.0});
  }
  results.series = {{"particles_in_riser", "1", "particles in the domain", counts}};
  results.matrices = {{"height_distribution_" + species,
                       "1",
                       "per height bin",
                       "height",
                       "m",
                       {0.25, 0.75},
                       heights}};
  output::write_results(dir / "results.h5", results);
  std::string csv = series_csv_heading({{"particles_in_riser", "1"}});
  for (std::size_t r = 0; r < 4; ++r)
    csv += series_csv_line(results.series_time_s[r], {counts[r]});
  std::ofstream(dir / "series.csv") << csv;
}

const output::CurveResult& curve(const std::vector<output::CurveResult>& curves,
                                 const std::string& name) {
  for (const output::CurveResult& c : curves)
    if (c.name == name) return c;
  throw std::runtime_error("no curve " + name);
}

TEST(StudyAggregate, CurvesAreMeansOverSeedsWithTheirStandardErrors) {
  const StudyParseResult parsed = parse_study(kStudy);
  ASSERT_TRUE(parsed.ok()) << parsed.errors.front().to_string();
  const Study& study = *parsed.value;
  const std::string species = study.members[0].spec.species[0].name;
  const std::filesystem::path dir = test::fresh_directory("curves");
  std::vector<StudyRunRecord> runs;
  for (int seed = 1; seed <= 3; ++seed) {
    const std::filesystem::path run = dir / ("seed-" + std::to_string(seed));
    if (seed < 3) write_run(run, 100.0 * seed, species);
    runs.push_back({0, seed, true, "succeeded", "", "seed-" + std::to_string(seed), run});
  }
  output::StudyResults results = aggregate_study(study, kStudy, runs);
  // The third run has no files: failed, saying why, and left out of the estimates.
  EXPECT_FALSE(runs[2].succeeded);
  EXPECT_EQ(runs[2].state, "failed");
  EXPECT_NE(runs[2].reason.find("cannot be read"), std::string::npos) << runs[2].reason;
  const output::StudyMemberResult& member = results.members.at(0);
  EXPECT_EQ(member.runs_succeeded, 2);
  EXPECT_EQ(member.runs_failed, 1);

  // Window 0.1-0.3 holds records 1, 2, 3: the lowest bin's mean is base + 2, 102 and 202, whose
  // mean is 152 with standard error |202 - 102| / 2 = 50.
  const output::CurveResult& lowest = curve(member.profiles, "height_distribution_" + species);
  EXPECT_EQ(lowest.seeds, 2);
  EXPECT_DOUBLE_EQ(lowest.mean[0], 152.0);
  EXPECT_DOUBLE_EQ(lowest.standard_error[0], 50.0);
  EXPECT_EQ(lowest.mean[1], 0.0);
  const output::CurveResult& holdup = member.profiles.front();
  ASSERT_EQ(holdup.name, "solids_area_fraction");
  const Case& c = study.members[0].spec;
  const double d = c.species[0].diameter_m;
  const double bin_area = c.domain.width_m * c.domain.height_m / 2.0;
  EXPECT_NEAR(holdup.mean[0], 152.0 * std::numbers::pi * d * d / 4.0 / bin_area, 1e-15);

  const output::CurveResult& count = curve(member.time_series, "particles_in_riser");
  EXPECT_EQ(count.axis, (std::vector<double>{0.0, 0.1, 0.2, 0.3}));
  EXPECT_DOUBLE_EQ(count.mean[3], 153.0);
  EXPECT_DOUBLE_EQ(count.standard_error[3], 50.0);

  // summary.json and summary.csv carry the statistics' numbers, and every run with its state.
  const nlohmann::json summary = nlohmann::json::parse(study_summary_json(results, runs));
  const nlohmann::json& m = summary["members"][0];
  EXPECT_EQ(m["runs"].size(), 3u);
  EXPECT_EQ(m["failed_runs"].size(), 1u);
  EXPECT_EQ(m["failed_runs"][0]["seed"], 3);
  ASSERT_FALSE(member.statistics.empty());
  EXPECT_EQ(m["statistics"][0]["mean"].get<double>(), member.statistics[0].mean);
  const std::string csv = study_summary_csv(results);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "member,statistic,unit,mean,standard_error,seeds,within_run_standard_error");
  EXPECT_NE(csv.find("only,particles_in_riser,1,"), std::string::npos) << csv;
}

}  // namespace
}  // namespace riser
