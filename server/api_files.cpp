// The file-backed routes of the API: the diagnostic series (JSON or CSV), results.h5, the
// snapshots, and the static files of the viewer. No path taken from a request can name a file
// outside the run's directory or the web directory.

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "server/api.hpp"
#include "server/json_text.hpp"
#include "server/problem.hpp"
#include "server/request_target.hpp"
#include "sim/run/run_directory.hpp"

namespace riser::server {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

std::optional<std::string> read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

Response file_response(const fs::path& file, std::string content_type) {
  Response response;
  response.file = file;
  response.content_type = std::move(content_type);
  return response;
}

std::string_view content_type_of(const fs::path& file) {
  const std::string extension = file.extension().string();
  if (extension == ".html") return "text/html; charset=utf-8";
  if (extension == ".js" || extension == ".mjs") return "text/javascript; charset=utf-8";
  if (extension == ".css") return "text/css; charset=utf-8";
  if (extension == ".json") return "application/json";
  if (extension == ".svg") return "image/svg+xml";
  if (extension == ".png") return "image/png";
  if (extension == ".ico") return "image/x-icon";
  return "application/octet-stream";
}

// A request path is safe when no segment is empty (but the last), ".", ".." or holds a
// backslash or NUL; the resolved file must then also lie inside `root`.
std::optional<fs::path> inside(const fs::path& root, std::string_view relative) {
  fs::path path = root;
  const std::vector<std::string> parts = split_list(relative, '/');
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const std::string& part = parts[k];
    if (part.empty() && k + 1 == parts.size()) break;
    if (part.empty() || part == "." || part == ".." ||
        part.find_first_of(std::string("\\\0", 2)) != std::string::npos)
      return std::nullopt;
    path /= part;
  }
  std::error_code error;
  const fs::path canonical_root = fs::canonical(root, error);
  if (error) return std::nullopt;
  const fs::path canonical = fs::weakly_canonical(path, error);
  if (error) return std::nullopt;
  const auto [root_end, unused] = std::mismatch(canonical_root.begin(), canonical_root.end(),
                                                canonical.begin(), canonical.end());
  if (root_end != canonical_root.end()) return std::nullopt;
  return canonical;
}

}  // namespace

Response Api::series(const Request& request, const PathParams& params) const {
  Response failure;
  const std::optional<RunStatus> status = find(params.at("id"), failure);
  if (!status) return failure;
  const fs::path file = status->directory / "series.csv";
  const std::optional<std::string> text = read_file(file);
  if (!text) {
    return problem(404, "series-not-found", "No series yet",
                   "run " + status->id + " has not started; its series appear when it does");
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
  // Only whole lines: the run may be appending one right now.
  const std::string whole = text->substr(0, text->rfind('\n') + 1);
  std::vector<std::string> lines = split_list(whole, '\n');
  if (!lines.empty() && lines.back().empty()) lines.pop_back();
  if (lines.empty()) return problem(500, "internal", "Internal error", "series.csv has no header");
  struct Column {
    std::string name, unit;
    Json values = Json::array();
  };
  std::vector<Column> columns;
  for (const std::string& heading : split_list(lines.front(), ',')) {
    const std::size_t bracket = heading.find('[');
    if (bracket == std::string::npos) {
      columns.push_back({heading, "s"});
    } else {
      columns.push_back(
          {heading.substr(0, bracket), heading.substr(bracket + 1, heading.size() - bracket - 2)});
    }
  }
  std::vector<bool> wanted(columns.size(), true);
  if (const auto names = request.query.find("columns"); names != request.query.end()) {
    std::fill(wanted.begin(), wanted.end(), false);
    wanted[0] = true;
    std::vector<FieldProblem> errors;
    for (const std::string& name : split_list(names->second, ',')) {
      const auto column = std::find_if(columns.begin(), columns.end(),
                                       [&](const Column& c) { return c.name == name; });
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
  if (csv) {
    const std::vector<std::string> headings = split_list(lines.front(), ',');
    std::string out;
    for (std::size_t r = 0; r < lines.size(); ++r) {
      const std::vector<std::string>& cells = r == 0 ? headings : split_list(lines[r], ',');
      if (cells.size() != columns.size()) continue;
      if (r > 0 && std::strtod(cells[0].c_str(), nullptr) <= since) continue;
      std::string line;
      for (std::size_t c = 0; c < cells.size(); ++c)
        if (wanted[c]) line += (line.empty() ? "" : ",") + cells[c];
      out += line + "\n";
    }
    Response response;
    response.content_type = "text/csv; charset=utf-8";
    response.body = std::move(out);
    return response;
  }
  for (std::size_t r = 1; r < lines.size(); ++r) {
    const std::vector<std::string> cells = split_list(lines[r], ',');
    if (cells.size() != columns.size()) continue;
    const double time = std::strtod(cells[0].c_str(), nullptr);
    if (time <= since) continue;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (!wanted[c]) continue;
      const double value = std::strtod(cells[c].c_str(), nullptr);
      columns[c].values.push_back(std::isfinite(value) ? Json(value) : Json(nullptr));
    }
  }
  Json body{{"run", status->id}, {"state", state_name(status->state)}};
  Json list = Json::array();
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (!wanted[c]) continue;
    list.push_back(
        {{"name", columns[c].name}, {"unit", columns[c].unit}, {"values", columns[c].values}});
  }
  body["columns"] = std::move(list);
  Response response;
  response.body = json_text(body) + "\n";
  return response;
}

Response Api::results(const PathParams& params) const {
  Response failure;
  const std::optional<RunStatus> status = find(params.at("id"), failure);
  if (!status) return failure;
  const fs::path file = status->directory / "results.h5";
  if (!is_terminal(status->state) || !fs::exists(file)) {
    return problem(404, "results-not-ready", "No results yet",
                   "run " + status->id + " is " + std::string(state_name(status->state)) +
                       "; results.h5 is written when it ends");
  }
  return file_response(file, "application/x-hdf5")
      .with_header("Content-Disposition", "attachment; filename=\"" + status->id + "-results.h5\"");
}

Response Api::snapshots(const PathParams& params) const {
  Response failure;
  const std::optional<RunStatus> status = find(params.at("id"), failure);
  if (!status) return failure;
  Json list = Json::array();
  for (const fs::path& file : snapshot_files(status->directory)) {
    const std::string name = file.filename().string();
    std::error_code error;
    list.push_back({{"name", name},
                    {"bytes", fs::file_size(file, error)},
                    {"href", "/api/v1/runs/" + status->id + "/snapshots/" + name}});
  }
  Response response;
  response.body = json_text(Json{{"run", status->id}, {"snapshots", list}}, 2) + "\n";
  return response;
}

Response Api::snapshot(const PathParams& params) const {
  Response failure;
  const std::optional<RunStatus> status = find(params.at("id"), failure);
  if (!status) return failure;
  const std::string& name = params.at("name");
  const fs::path file = status->directory / "snapshots" / name;
  if (!is_snapshot_name(name) || !fs::exists(file)) {
    return problem(404, "snapshot-not-found", "No such snapshot",
                   "run " + status->id + " has no snapshot \"" + name +
                       "\" (names are snap_NNNNNN.h5; see the snapshots list)");
  }
  return file_response(file, "application/x-hdf5");
}

Response Api::static_file(const Request& request) const {
  const auto not_found = [&] {
    return problem(404, "not-found", "Not found", "no resource at " + request.path);
  };
  if (request.method != "GET" || config_.web_dir.empty() || request.path.starts_with("/api/"))
    return not_found();
  std::string relative = request.path.substr(1);
  if (relative.empty() || relative.ends_with('/')) relative += "index.html";
  const std::optional<fs::path> file = inside(config_.web_dir, relative);
  if (!file || !fs::is_regular_file(*file)) return not_found();
  return file_response(*file, std::string(content_type_of(*file)));
}

}  // namespace riser::server
