#include "sim/study/study_aggregate.hpp"

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>

#include "sim/case/case_error.hpp"
#include "sim/core/text_file.hpp"
#include "sim/output/output_error.hpp"
#include "sim/output/results.hpp"
#include "sim/run/series_csv.hpp"
#include "sim/study/study_summary.hpp"

namespace riser {
namespace {

using Json = nlohmann::ordered_json;
using output::CurveResult;

// What one run contributes to its member's estimates.
struct RunCurves {
  std::vector<RunStatistic> statistics;
  std::vector<CurveResult> profiles;     // mean holds the run's value, standard_error is empty
  std::vector<CurveResult> time_series;  // the same
};

// The mean of a matrix's rows whose record time lies in [from_s, to_s]; empty when none does.
std::vector<double> window_mean(const output::SeriesMatrix& matrix,
                                const std::vector<double>& time_s, double from_s, double to_s) {
  const std::size_t width = matrix.axis.size();
  std::vector<double> mean(width, 0.0);
  std::size_t rows = 0;
  for (std::size_t r = 0; r < time_s.size(); ++r) {
    if (time_s[r] < from_s || time_s[r] > to_s) continue;
    ++rows;
    for (std::size_t k = 0; k < width; ++k)
      mean[k] += matrix.values[r * width + k];
  }
  if (rows == 0) return {};
  for (double& v : mean)
    v /= static_cast<double>(rows);
  return mean;
}

// The solids area fraction of a height bin holding `count` particles of diameter d (the 2D
// holdup: the particles' cross-sections over the bin's area).
double solids_area_fraction(double count, double diameter_m, double bin_area_m2) {
  return count * std::numbers::pi * diameter_m * diameter_m / 4.0 / bin_area_m2;
}

std::vector<CurveResult> run_profiles(const output::Results& results, const Case& c, double from_s,
                                      double to_s) {
  std::vector<CurveResult> matrices;
  std::optional<CurveResult> holdup;
  for (const output::SeriesMatrix& matrix : results.matrices) {
    std::vector<double> mean = window_mean(matrix, results.series_time_s, from_s, to_s);
    if (mean.empty()) continue;
    for (std::size_t s = 0; s < c.species.size(); ++s) {
      if (matrix.name != "height_distribution_" + c.species[s].name) continue;
      if (!holdup) {
        holdup = CurveResult{"solids_area_fraction",
                             "1",
                             "solids area fraction by height (the solids holdup profile)",
                             matrix.axis_name,
                             matrix.axis_unit,
                             matrix.axis,
                             std::vector<double>(matrix.axis.size(), 0.0),
                             {},
                             0};
      }
      const double bin_area =
          c.domain.width_m * c.domain.height_m / static_cast<double>(matrix.axis.size());
      for (std::size_t k = 0; k < mean.size(); ++k)
        holdup->mean[k] += solids_area_fraction(mean[k], c.species[s].diameter_m, bin_area);
    }
    matrices.push_back({matrix.name,
                        matrix.unit,
                        matrix.description + ", mean over the window",
                        matrix.axis_name,
                        matrix.axis_unit,
                        matrix.axis,
                        std::move(mean),
                        {},
                        0});
  }
  if (!holdup) return matrices;
  std::vector<CurveResult> profiles{std::move(*holdup)};
  for (CurveResult& curve : matrices)
    profiles.push_back(std::move(curve));
  return profiles;
}

std::vector<CurveResult> run_time_series(const output::Results& results) {
  std::vector<CurveResult> series;
  for (const output::SeriesColumn& column : results.series)
    series.push_back({column.name,
                      column.unit,
                      column.description,
                      "time",
                      "s",
                      results.series_time_s,
                      column.values,
                      {},
                      0});
  return series;
}

RunCurves read_run(const StudyMember& member, const std::filesystem::path& directory) {
  RunCurves run;
  const std::optional<std::string> text = read_text_file(directory / "series.csv");
  const std::optional<SeriesCsv> series = text ? read_series_csv(*text) : std::nullopt;
  if (!series) throw output::OutputError(directory / "series.csv", "", "missing or unreadable");
  run.statistics = run_statistics(*series, member.window_from_s, member.window_to_s);
  const output::Results results = output::read_results_series(directory / "results.h5");
  run.profiles = run_profiles(results, member.spec, member.window_from_s, member.window_to_s);
  run.time_series = run_time_series(results);
  return run;
}

// The mean and standard error over runs of each curve that every run has with the same axis
// length; time series of different lengths are cut to the shortest.
std::vector<CurveResult> estimate_curves(const std::vector<std::vector<CurveResult>>& runs) {
  std::vector<CurveResult> estimates;
  if (runs.empty()) return estimates;
  for (const CurveResult& first : runs.front()) {
    std::vector<const CurveResult*> same;
    std::size_t length = first.axis.size();
    for (const std::vector<CurveResult>& run : runs) {
      const auto found = std::find_if(run.begin(), run.end(),
                                      [&](const CurveResult& c) { return c.name == first.name; });
      if (found == run.end()) break;
      same.push_back(&*found);
      length = std::min(length, found->axis.size());
    }
    if (same.size() != runs.size() || length == 0) continue;
    CurveResult estimate = first;
    estimate.axis.resize(length);
    estimate.mean.assign(length, 0.0);
    estimate.standard_error.assign(length, 0.0);
    estimate.seeds = static_cast<int>(same.size());
    std::vector<double> values(same.size());
    for (std::size_t k = 0; k < length; ++k) {
      for (std::size_t r = 0; r < same.size(); ++r)
        values[r] = same[r]->mean[k];
      std::tie(estimate.mean[k], estimate.standard_error[k]) = mean_and_standard_error(values);
    }
    estimates.push_back(std::move(estimate));
  }
  return estimates;
}

}  // namespace

output::StudyResults aggregate_study(const Study& study, std::string_view study_json,
                                     std::vector<StudyRunRecord>& runs) {
  output::StudyResults results{study.name,  study.description, std::string(study_json),
                               study.seeds, study.first_seed,  {}};
  for (std::size_t m = 0; m < study.members.size(); ++m) {
    const StudyMember& member = study.members[m];
    output::StudyMemberResult result{member.name, member.window_from_s, member.window_to_s};
    std::vector<std::vector<RunStatistic>> statistics;
    std::vector<std::vector<CurveResult>> profiles, time_series;
    for (StudyRunRecord& run : runs) {
      if (run.member != m) continue;
      if (!run.succeeded) {
        ++result.runs_failed;
        continue;
      }
      try {
        RunCurves curves = read_run(member, run.directory);
        statistics.push_back(std::move(curves.statistics));
        profiles.push_back(std::move(curves.profiles));
        time_series.push_back(std::move(curves.time_series));
        ++result.runs_succeeded;
      } catch (const output::OutputError& error) {
        run.succeeded = false;
        run.state = "failed";
        run.reason = std::string("its results cannot be read: ") + error.what();
        ++result.runs_failed;
      }
    }
    for (const StatisticEstimate& e : estimate_over_seeds(statistics))
      result.statistics.push_back(
          {e.name, e.unit, e.mean, e.standard_error, e.seeds, e.within_run_standard_error});
    result.profiles = estimate_curves(profiles);
    result.time_series = estimate_curves(time_series);
    results.members.push_back(std::move(result));
  }
  return results;
}

std::string study_summary_json(const output::StudyResults& results,
                               const std::vector<StudyRunRecord>& runs) {
  Json members = Json::array();
  for (std::size_t m = 0; m < results.members.size(); ++m) {
    const output::StudyMemberResult& member = results.members[m];
    Json statistics = Json::array();
    for (const output::StatisticResult& s : member.statistics)
      statistics.push_back(
          {{"name", s.name},
           {"unit", s.unit},
           {"mean", s.mean},
           {"standard_error", s.standard_error},
           {"within_run_standard_error",
            s.within_run_standard_error ? Json(*s.within_run_standard_error) : Json(nullptr)},
           {"seeds", s.seeds}});
    Json member_runs = Json::array();
    Json failed = Json::array();
    for (const StudyRunRecord& run : runs) {
      if (run.member != m) continue;
      member_runs.push_back({{"seed", run.seed}, {"run", run.run}, {"state", run.state}});
      if (!run.reason.empty()) member_runs.back()["reason"] = run.reason;
      if (run.state == "failed" || run.state == "cancelled")
        failed.push_back({{"seed", run.seed}, {"reason", run.reason}});
    }
    members.push_back({{"name", member.name},
                       {"window_s", {member.window_from_s, member.window_to_s}},
                       {"runs_succeeded", member.runs_succeeded},
                       {"statistics", std::move(statistics)},
                       {"runs", std::move(member_runs)},
                       {"failed_runs", std::move(failed)}});
  }
  const Json summary{{"study", results.name},
                     {"description", results.description},
                     {"seeds", results.seeds},
                     {"first_seed", results.first_seed},
                     {"members", std::move(members)}};
  return summary.dump(2) + "\n";
}

namespace {

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text)
    quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

std::string study_summary_csv(const output::StudyResults& results) {
  std::string csv = "member,statistic,unit,mean,standard_error,seeds,within_run_standard_error\n";
  for (const output::StudyMemberResult& member : results.members)
    for (const output::StatisticResult& s : member.statistics)
      csv += csv_field(member.name) + "," + s.name + "," + s.unit + "," +
             spec::format_number(s.mean) + "," + spec::format_number(s.standard_error) + "," +
             std::to_string(s.seeds) + "," +
             (s.within_run_standard_error ? spec::format_number(*s.within_run_standard_error)
                                          : std::string()) +
             "\n";
  return csv;
}

}  // namespace riser
