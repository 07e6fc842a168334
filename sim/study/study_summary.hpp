#pragma once

// The statistics of a study: for each member and each statistic a riser engineer reads, the mean
// over the member's seeds and its standard error, s / sqrt(n) with s the sample standard
// deviation over the seeds (0 for one seed), and beside it, for the time means, the error the
// runs' own block-averaged error bars give, sqrt(sum SE_i^2) / n: the two agreeing says the runs'
// error bars are honest and the window is past the transient. Each seed's value comes from its
// run's series.csv (sim/run/series_csv.hpp) over the study's time window:
//   time means over [from, to] of particles_in_riser, solids_outflow_rate, solids_mass,
//   cluster_particle_fraction, cluster_mean_vertical_velocity, dispersed_mean_vertical_velocity,
//   mean_slip_velocity, pressure_drop, solids_circulation_rate (Gs) and, in a closed loop,
//   solids_return_rate (those the case records; the cluster measures only with gas);
//   at the window's end: initial_left_fraction, the share of the initial particles that have left,
//   and each species' share that has left counted three ways (the paper reads its binary cases at
//   1 s and does not say which population it divides by): left_fraction_<species>, exits over
//   the initial, fed and returned particles; left_fraction_initial_<species>, the initial
//   particles that have left over the initial ones; left_fraction_entered_<species>, the other
//   exits over the fed and returned ones.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/run/series_csv.hpp"

namespace riser {

struct StatisticEstimate {
  std::string name, unit;
  double mean = 0.0;
  double standard_error = 0.0;
  int seeds = 0;
  // sqrt(sum SE_i^2) / m from the runs' own block-averaged error bars (combine_runs,
  // stationarity.hpp), when every run has one; to compare with standard_error.
  std::optional<double> within_run_standard_error;
};

// One statistic's value in one run, or nothing when the run's series lacks its columns or has no
// record in the window. A time mean carries its block-averaged standard error over the window's
// records (stationarity.hpp) when the blocking finds its plateau.
struct RunStatistic {
  std::string name, unit;
  double value = 0.0;
  std::optional<double> standard_error;
};

// The mean of `values` and its standard error s / sqrt(n) (0 for fewer than two values).
std::pair<double, double> mean_and_standard_error(const std::vector<double>& values);

// The statistics of one run's series over [from_s, to_s].
std::vector<RunStatistic> run_statistics(const SeriesCsv& series, double from_s, double to_s);

// The mean and standard error over runs of each statistic that every run has, in the order of
// the first run's.
std::vector<StatisticEstimate> estimate_over_seeds(
    const std::vector<std::vector<RunStatistic>>& runs);

}  // namespace riser
