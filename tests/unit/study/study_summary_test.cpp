// The statistics of a study (sim/study/study_summary.cpp) on series whose answers are known by
// hand: time means by the trapezoidal rule over the window, the shares that left at the window's
// end, and over seeds the mean with its standard error s / sqrt(n), beside it the runs' own
// block-averaged errors combined.

#include "sim/study/study_summary.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace riser {
namespace {

SeriesCsv riser_series() {
  SeriesCsv s;
  s.columns = {
      {"time_s", "s"},           {"particles_in_riser", "1"}, {"initial_particles_in_riser", "1"},
      {"particles_sand", "1"},   {"fed_sand", "1"},           {"left_sand", "1"},
      {"left_initial_sand", "1"}};
  s.rows = {{0.0, 100, 100, 100, 0, 0, 0},
            {0.1, 110, 90, 110, 20, 10, 10},
            {0.2, 140, 80, 140, 60, 20, 20},
            {0.3, 130, 70, 130, 60, 30, 30}};
  return s;
}

double value_of(const std::vector<RunStatistic>& statistics, const std::string& name) {
  for (const RunStatistic& s : statistics)
    if (s.name == name) return s.value;
  ADD_FAILURE() << "no statistic " << name;
  return std::nan("");
}

TEST(StudySummary, TimeMeansAndSharesOverTheWindow) {
  const std::vector<RunStatistic> s = run_statistics(riser_series(), 0.1, 0.3);
  // Trapezoids over 0.1-0.3: (110 + 140) / 2 * 0.1 + (140 + 130) / 2 * 0.1 = 26, over 0.2 s.
  EXPECT_NEAR(value_of(s, "particles_in_riser"), 130.0, 1e-12);
  EXPECT_NEAR(value_of(s, "initial_left_fraction"), 0.3, 1e-15);        // 1 - 70 / 100
  EXPECT_NEAR(value_of(s, "left_fraction_sand"), 30.0 / 160.0, 1e-15);  // of 100 + 60
  for (const RunStatistic& statistic : s)
    EXPECT_NE(statistic.name, "pressure_drop") << "a statistic the series does not record";
  // Without gas the series' cluster columns measure nothing, and are left out; with gas they
  // count.
  SeriesCsv with_clusters = riser_series();
  with_clusters.columns.push_back({"cluster_particle_fraction", "1"});
  for (std::vector<double>& row : with_clusters.rows)
    row.push_back(0.0);
  for (const RunStatistic& statistic : run_statistics(with_clusters, 0.1, 0.3))
    EXPECT_NE(statistic.name, "cluster_particle_fraction");
  with_clusters.columns.push_back({"pressure_drop", "Pa"});
  for (std::vector<double>& row : with_clusters.rows)
    row.push_back(400.0);
  const std::vector<RunStatistic> gas = run_statistics(with_clusters, 0.1, 0.3);
  EXPECT_EQ(value_of(gas, "cluster_particle_fraction"), 0.0);
  EXPECT_NEAR(value_of(gas, "pressure_drop"), 400.0, 1e-12);
  // A window holding one record is that record.
  EXPECT_EQ(value_of(run_statistics(riser_series(), 0.15, 0.25), "particles_in_riser"), 140.0);
}

TEST(StudySummary, TheShareThatLeftCountedThreeWaysInAClosedLoop) {
  // 100 initial particles; by the window's end 60 fed and 25 returned, 50 exits, 30 of them
  // initial particles leaving for the first time.
  SeriesCsv s = riser_series();
  s.columns.push_back({"returned_sand", "1"});
  for (std::vector<double>& row : s.rows)
    row.push_back(0.0);
  s.rows.back()[5] = 50;  // left_sand
  s.rows.back().back() = 25;
  const std::vector<RunStatistic> statistics = run_statistics(s, 0.0, 0.3);
  EXPECT_NEAR(value_of(statistics, "left_fraction_sand"), 50.0 / 185.0, 1e-15);
  EXPECT_NEAR(value_of(statistics, "left_fraction_initial_sand"), 30.0 / 100.0, 1e-15);
  EXPECT_NEAR(value_of(statistics, "left_fraction_entered_sand"), 20.0 / 85.0, 1e-15);
}

TEST(StudySummary, TheMeanOverSeedsWithItsStandardError) {
  const std::vector<std::vector<RunStatistic>> runs = {{{"a", "1", 1.0}, {"b", "m/s", 5.0}},
                                                       {{"a", "1", 2.0}, {"b", "m/s", 5.0}},
                                                       {{"a", "1", 3.0}}};
  const std::vector<StatisticEstimate> e = estimate_over_seeds(runs);
  ASSERT_EQ(e.size(), 1u) << "b is not in every run";
  EXPECT_EQ(e[0].name, "a");
  EXPECT_EQ(e[0].seeds, 3);
  EXPECT_NEAR(e[0].mean, 2.0, 1e-15);
  EXPECT_NEAR(e[0].standard_error, 1.0 / std::sqrt(3.0), 1e-15);  // s = 1 over three seeds
  const std::vector<StatisticEstimate> one = estimate_over_seeds({{{"a", "1", 4.0}}});
  EXPECT_EQ(one[0].standard_error, 0.0);
  EXPECT_TRUE(estimate_over_seeds({}).empty());
}

TEST(StudySummary, BesideTheSeedsTheRunsOwnBlockedErrorsCombined) {
  // White noise of variance 1 over 4096 records: the blocked error of a window mean is the naive
  // one, 1 / 64, within its own uncertainty (18% at 16 blocks; Flyvbjerg and Petersen 1989).
  SeriesCsv noise;
  noise.columns = {{"time_s", "s"}, {"pressure_drop", "Pa"}, {"particles_in_riser", "1"}};
  std::uint64_t state = 12345;
  const auto uniform = [&state] {  // a fixed LCG: the same numbers on every machine
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  for (int k = 0; k < 4096; ++k) {
    const double u = uniform();
    noise.rows.push_back({0.001 * k, std::sqrt(12.0) * (u - 0.5), 100.0});
  }
  const std::vector<RunStatistic> run = run_statistics(noise, 0.0, 4.095);
  const auto drop = std::find_if(run.begin(), run.end(),
                                 [](const RunStatistic& s) { return s.name == "pressure_drop"; });
  ASSERT_NE(drop, run.end());
  ASSERT_TRUE(drop->standard_error.has_value());
  EXPECT_NEAR(*drop->standard_error, 1.0 / 64.0, 3.0 * 0.18 / 64.0);
  // Over seeds: sqrt(sum SE_i^2) / n, and none as soon as one run has none.
  const std::vector<StatisticEstimate> both =
      estimate_over_seeds({{{"a", "1", 1.0, 0.3}}, {{"a", "1", 2.0, 0.4}}});
  ASSERT_TRUE(both[0].within_run_standard_error.has_value());
  EXPECT_NEAR(*both[0].within_run_standard_error, 0.5 / 2.0, 1e-15);
  EXPECT_NEAR(both[0].standard_error, 0.5, 1e-15);  // the seeds' own spread, s = 0.707 over 2
  const std::vector<StatisticEstimate> one_missing =
      estimate_over_seeds({{{"a", "1", 1.0, 0.3}}, {{"a", "1", 2.0, std::nullopt}}});
  EXPECT_FALSE(one_missing[0].within_run_standard_error.has_value());
}

}  // namespace
}  // namespace riser
