#include "sim/study/study_summary.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "sim/diagnostics/stationarity.hpp"

namespace riser {
namespace {

std::optional<std::size_t> column_index(const SeriesCsv& series, const std::string& name) {
  for (std::size_t c = 0; c < series.columns.size(); ++c)
    if (series.columns[c].name == name) return c;
  return std::nullopt;
}

// The records of column c in [from_s, to_s], as (time, value).
std::vector<std::pair<double, double>> window_points(const SeriesCsv& series, std::size_t c,
                                                     double from_s, double to_s) {
  std::vector<std::pair<double, double>> points;
  for (const std::vector<double>& row : series.rows)
    if (row[0] >= from_s && row[0] <= to_s) points.emplace_back(row[0], row[c]);
  return points;
}

// The time mean of a window's records by the trapezoidal rule (a single record is its own mean).
std::optional<double> time_mean(const std::vector<std::pair<double, double>>& points) {
  if (points.empty()) return std::nullopt;
  if (points.size() == 1) return points.front().second;
  double integral = 0.0;
  for (std::size_t k = 1; k < points.size(); ++k)
    integral +=
        0.5 * (points[k].second + points[k - 1].second) * (points[k].first - points[k - 1].first);
  return integral / (points.back().first - points.front().first);
}

// The block-averaged standard error of the mean of a window's records, when the blocking reaches
// its plateau.
std::optional<double> window_standard_error(const std::vector<std::pair<double, double>>& points) {
  std::vector<double> values;
  values.reserve(points.size());
  for (const auto& point : points)
    values.push_back(point.second);
  const MeanEstimate estimate = blocked_mean(values);
  if (!estimate.plateau) return std::nullopt;
  return estimate.standard_error;
}

// The last record at or before to_s.
const std::vector<double>* last_row(const SeriesCsv& series, double to_s) {
  const std::vector<double>* last = nullptr;
  for (const std::vector<double>& row : series.rows)
    if (row[0] <= to_s) last = &row;
  return last;
}

}  // namespace

std::pair<double, double> mean_and_standard_error(const std::vector<double>& values) {
  if (values.empty()) return {0.0, 0.0};
  const auto n = static_cast<double>(values.size());
  double mean = 0.0;
  for (const double v : values)
    mean += v / n;
  double variance = 0.0;
  for (const double v : values)
    variance += (v - mean) * (v - mean);
  return {mean, values.size() > 1 ? std::sqrt(variance / (n - 1.0) / n) : 0.0};
}

std::vector<RunStatistic> run_statistics(const SeriesCsv& series, double from_s, double to_s) {
  std::vector<RunStatistic> statistics;
  // The cluster measure is taken on the gas grid; a case without gas (no pressure drop) records
  // it as 0, which measures nothing.
  const bool has_gas = column_index(series, "pressure_drop").has_value();
  for (const std::string name :
       {"particles_in_riser", "solids_outflow_rate", "solids_mass", "cluster_particle_fraction",
        "cluster_mean_vertical_velocity", "dispersed_mean_vertical_velocity", "mean_slip_velocity",
        "pressure_drop", "solids_circulation_rate", "solids_return_rate"}) {
    const bool cluster = name.starts_with("cluster_") || name.starts_with("dispersed_");
    const std::optional<std::size_t> c = column_index(series, name);
    if (!c || (cluster && !has_gas)) continue;
    const std::vector<std::pair<double, double>> points = window_points(series, *c, from_s, to_s);
    if (const std::optional<double> mean = time_mean(points))
      statistics.push_back({name, series.columns[*c].unit, *mean, window_standard_error(points)});
  }
  const std::vector<double>* end = last_row(series, to_s);
  if (end == nullptr || series.rows.empty()) return statistics;
  const std::vector<double>& start = series.rows.front();
  if (const auto initial = column_index(series, "initial_particles_in_riser");
      initial && start[*initial] > 0.0) {
    statistics.push_back({"initial_left_fraction", "1", 1.0 - (*end)[*initial] / start[*initial]});
  }
  for (std::size_t c = 0; c < series.columns.size(); ++c) {
    const std::string& name = series.columns[c].name;
    if (!name.starts_with("left_") || name.starts_with("left_initial_")) continue;
    const std::string species = name.substr(5);
    const auto in_riser = column_index(series, "particles_" + species);
    const auto fed = column_index(series, "fed_" + species);
    const auto left_initial = column_index(series, "left_initial_" + species);
    if (!in_riser || !fed || !left_initial) continue;
    const auto returned = column_index(series, "returned_" + species);
    const double initial = start[*in_riser];
    const double came_in = (*end)[*fed] + (returned ? (*end)[*returned] : 0.0);
    const double left = (*end)[c];
    if (initial + came_in > 0.0)
      statistics.push_back({"left_fraction_" + species, "1", left / (initial + came_in)});
    if (initial > 0.0) {
      statistics.push_back(
          {"left_fraction_initial_" + species, "1", (*end)[*left_initial] / initial});
    }
    if (came_in > 0.0) {
      statistics.push_back(
          {"left_fraction_entered_" + species, "1", (left - (*end)[*left_initial]) / came_in});
    }
  }
  return statistics;
}

std::vector<StatisticEstimate> estimate_over_seeds(
    const std::vector<std::vector<RunStatistic>>& runs) {
  std::vector<StatisticEstimate> estimates;
  if (runs.empty()) return estimates;
  for (const RunStatistic& first : runs.front()) {
    std::vector<double> values;
    std::vector<MeanEstimate> with_errors;
    for (const std::vector<RunStatistic>& run : runs) {
      const auto found = std::find_if(run.begin(), run.end(),
                                      [&](const RunStatistic& s) { return s.name == first.name; });
      if (found == run.end()) continue;
      values.push_back(found->value);
      if (found->standard_error) {
        with_errors.push_back({});
        with_errors.back().mean = found->value;
        with_errors.back().standard_error = *found->standard_error;
      }
    }
    if (values.size() != runs.size()) continue;
    const auto [mean, error] = mean_and_standard_error(values);
    StatisticEstimate estimate{
        first.name, first.unit, mean, error, static_cast<int>(values.size()), std::nullopt};
    if (with_errors.size() == values.size())
      estimate.within_run_standard_error = combine_runs(with_errors).within_run_standard_error;
    estimates.push_back(std::move(estimate));
  }
  return estimates;
}

}  // namespace riser
