// The outputs of a run as the API serves them: the diagnostic series (JSON or CSV, read from
// series.csv by sim/run/series_csv), results.h5 with its browser summary results.json, and the
// snapshots. A snapshot's name is checked against the names a run writes before it becomes a
// path, and every file is served only when it is a regular file inside the run directory.

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "server/api.hpp"
#include "server/api_support.hpp"
#include "server/problem.hpp"
#include "server/request_target.hpp"
#include "sim/core/text_file.hpp"
#include "sim/run/run_directory.hpp"
#include "sim/run/series_csv.hpp"

namespace riser::server {
namespace {

namespace fs = std::filesystem;
using Json = ApiJson;

}  // namespace

std::optional<fs::path> regular_file_inside(const fs::path& root, const fs::path& file) {
  std::error_code error;
  const fs::path canonical_root = fs::canonical(root, error);
  if (error) return std::nullopt;
  const fs::path canonical = fs::canonical(file, error);
  if (error || !fs::is_regular_file(canonical, error)) return std::nullopt;
  const auto [root_end, unused] = std::mismatch(canonical_root.begin(), canonical_root.end(),
                                                canonical.begin(), canonical.end());
  if (root_end != canonical_root.end()) return std::nullopt;
  return canonical;
}

Response Api::series(const Request& request, const PathParams& params) const {
  Response failure;
  const std::optional<RunRecord> run = find(params.at("id"), failure);
  if (!run) return failure;
  const std::optional<fs::path> file =
      regular_file_inside(run->directory, run->directory / "series.csv");
  const std::optional<std::string> text = file ? read_text_file(*file) : std::nullopt;
  if (!text) {
    return problem(404, "series-not-found", "No series yet",
                   "run " + run->id + " has not started; its series appear when it does");
  }
  const auto format = request.query.find("format");
  const bool csv = (format != request.query.end() && format->second == "csv") ||
                   (format == request.query.end() &&
                    request.header("accept").value_or("").starts_with("text/csv"));
  if (format != request.query.end() && format->second != "csv" && format->second != "json") {
    return problem(400, "invalid-query", "Invalid query", "unknown format",
                   {{FieldProblem::Where::query, "format",
                     "expected \"json\" or \"csv\", got \"" + format->second + "\""}});
  }
  const std::optional<SeriesCsv> series = read_series_csv(*text);
  if (!series) return problem(500, "internal", "Internal error", "series.csv has no heading");
  const std::vector<SeriesCsvColumn>& columns = series->columns;
  std::vector<bool> wanted(columns.size(), true);
  if (const auto names = request.query.find("columns"); names != request.query.end()) {
    std::fill(wanted.begin(), wanted.end(), false);
    wanted[0] = true;
    std::vector<FieldProblem> errors;
    for (const std::string& name : split_list(names->second, ',')) {
      const auto column = std::find_if(columns.begin(), columns.end(),
                                       [&](const SeriesCsvColumn& c) { return c.name == name; });
      if (column == columns.end()) {
        errors.push_back(
            {FieldProblem::Where::query, "columns", "no series named \"" + name + "\""});
      } else {
        wanted[static_cast<std::size_t>(column - columns.begin())] = true;
      }
    }
    if (!errors.empty())
      return problem(400, "invalid-query", "Invalid query", "unknown series", errors);
  }
  double since = -1.0;
  if (const auto found = request.query.find("since"); found != request.query.end()) {
    char* end = nullptr;
    since = std::strtod(found->second.c_str(), &end);
    if (found->second.empty() || *end != '\0' || !std::isfinite(since))
      return problem(400, "invalid-query", "Invalid query", "since is a time in seconds",
                     {{FieldProblem::Where::query, "since",
                       "expected a number of seconds, got \"" + found->second + "\""}});
  }
  const auto selected = [&wanted](const std::vector<double>& row) {
    std::vector<double> values;
    for (std::size_t c = 1; c < row.size(); ++c)
      if (wanted[c]) values.push_back(row[c]);
    return values;
  };
  if (csv) {
    std::vector<SeriesCsvColumn> headings;
    for (std::size_t c = 1; c < columns.size(); ++c)
      if (wanted[c]) headings.push_back(columns[c]);
    std::string out = series_csv_heading(headings);
    for (const std::vector<double>& row : series->rows)
      if (row[0] > since) out += series_csv_line(row[0], selected(row));
    Response response;
    response.content_type = "text/csv; charset=utf-8";
    response.body = std::move(out);
    return response;
  }
  Json list = Json::array();
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (!wanted[c]) continue;
    Json values = Json::array();
    for (const std::vector<double>& row : series->rows)
      if (row[0] > since) values.push_back(std::isfinite(row[c]) ? Json(row[c]) : Json(nullptr));
    list.push_back({{"name", columns[c].name}, {"unit", columns[c].unit}, {"values", values}});
  }
  Json body{{"run", run->id}, {"state", state_name(run->state)}};
  body["columns"] = std::move(list);
  Response response;
  response.body = json_text(body) + "\n";
  return response;
}

Response Api::ended_run_file(const PathParams& params, const std::string& name,
                             std::string content_type) const {
  Response failure;
  const std::optional<RunRecord> run = find(params.at("id"), failure);
  if (!run) return failure;
  const std::optional<fs::path> file = regular_file_inside(run->directory, run->directory / name);
  if (!is_terminal(run->state) || !file) {
    return problem(404, "results-not-ready", "No results yet",
                   "run " + run->id + " is " + std::string(state_name(run->state)) + "; " + name +
                       " is written when it ends");
  }
  return file_response(*file, std::move(content_type));
}

Response Api::results(const PathParams& params) const {
  Response response = ended_run_file(params, "results.h5", "application/x-hdf5");
  if (response.status == 200) {
    response.with_header("Content-Disposition",
                         "attachment; filename=\"" + params.at("id") + "-results.h5\"");
  }
  return response;
}

Response Api::results_summary(const PathParams& params) const {
  return ended_run_file(params, "results.json", "application/json");
}

Response Api::snapshots(const PathParams& params) const {
  Response failure;
  const std::optional<RunRecord> run = find(params.at("id"), failure);
  if (!run) return failure;
  Json list = Json::array();
  for (const fs::path& file : snapshot_files(run->directory)) {
    const std::string name = file.filename().string();
    std::error_code error;
    list.push_back({{"name", name},
                    {"bytes", fs::file_size(file, error)},
                    {"href", "/api/v1/runs/" + run->id + "/snapshots/" + name}});
  }
  Response response;
  response.body = json_text(Json{{"run", run->id}, {"snapshots", list}}, 2) + "\n";
  return response;
}

Response Api::snapshot(const PathParams& params) const {
  Response failure;
  const std::optional<RunRecord> run = find(params.at("id"), failure);
  if (!run) return failure;
  const std::string& name = params.at("name");
  const std::optional<fs::path> file =
      is_snapshot_name(name)
          ? regular_file_inside(run->directory, run->directory / "snapshots" / name)
          : std::nullopt;
  if (!file) {
    return problem(404, "snapshot-not-found", "No such snapshot",
                   "run " + run->id + " has no snapshot \"" + name +
                       "\" (names are snap_NNNNNN.h5; see the snapshots list)");
  }
  return file_response(*file, "application/x-hdf5");
}

}  // namespace riser::server
