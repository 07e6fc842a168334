// The runs resource of the API: submit (with idempotency keys), list (pages, state filter), get,
// pause, resume, cancel and delete, over the run manager. Submitted cases are validated by the
// case reader (sim/case parse_case), and every problem names its field by JSON pointer.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <ctime>

#include "server/api.hpp"
#include "server/api_support.hpp"
#include "server/problem.hpp"
#include "server/request_target.hpp"
#include "sim/case/case_json.hpp"
#include "sim/case/presets.hpp"

namespace riser::server {
namespace {

using Json = ApiJson;

constexpr std::int64_t kDefaultPageSize = 20;
constexpr std::int64_t kMaxPageSize = 100;

Response invalid_body(const std::string& detail, std::vector<FieldProblem> errors) {
  return problem(422, "invalid-case", "The case is not valid", detail, errors);
}

// The case text a submission names: {"case": {...}} or {"preset": NAME, "overrides": {...}}.
// On error, `failure` holds the problem; the prefix is the pointer of the case in the body.
std::optional<std::string> submitted_case_text(const Json& body, std::string& prefix,
                                               Response& failure) {
  std::vector<FieldProblem> errors;
  for (const auto& [key, value] : body.items()) {
    if (key != "case" && key != "preset" && key != "overrides")
      errors.push_back({FieldProblem::Where::body, "/" + key,
                        "unknown member; a submission has \"case\", or \"preset\" with optional "
                        "\"overrides\""});
  }
  const bool has_case = body.contains("case");
  const bool has_preset = body.contains("preset");
  if (has_case == has_preset) {
    errors.push_back({FieldProblem::Where::body, "",
                      "give exactly one of \"case\" (a full case) and \"preset\" (a preset name)"});
  }
  if (has_case && body.contains("overrides"))
    errors.push_back({FieldProblem::Where::body, "/overrides",
                      "overrides apply to a preset; put the values in the case itself"});
  if (!errors.empty()) {
    failure = invalid_body("the submission is not of either form", errors);
    return std::nullopt;
  }
  if (has_case) {
    if (!body["case"].is_object()) {
      failure = invalid_body("the case must be a JSON object",
                             {{FieldProblem::Where::body, "/case", "expected an object"}});
      return std::nullopt;
    }
    prefix = "/case";
    return body["case"].dump();
  }
  const Json& name = body["preset"];
  const Preset* preset = name.is_string() ? find_preset(name.get<std::string>()) : nullptr;
  if (preset == nullptr) {
    failure =
        invalid_body("no such preset", {{FieldProblem::Where::body, "/preset",
                                         "expected one of the preset names: " + preset_names()}});
    return std::nullopt;
  }
  prefix = "/overrides";
  std::string text(preset->json);
  if (body.contains("overrides")) {
    if (!body["overrides"].is_object()) {
      failure = invalid_body("overrides must be a JSON object (a merge patch of the preset)",
                             {{FieldProblem::Where::body, "/overrides", "expected an object"}});
      return std::nullopt;
    }
    text = merge_patch(text, body["overrides"].dump());
  }
  return text;
}

Json progress_document(const RunProgressView& p) {
  Json json{{"time_s", p.time_s},
            {"end_s", p.end_s},
            {"fraction", p.end_s > 0 ? std::min(1.0, p.time_s / p.end_s) : 0.0},
            {"steps", p.steps},
            {"total_steps", p.total_steps},
            {"wall_s", p.wall_s},
            {"steps_per_s", p.steps_per_s},
            {"sim_s_per_wall_s", p.sim_s_per_wall_s}};
  json["eta_s"] = p.eta_s ? Json(*p.eta_s) : Json(nullptr);
  return json;
}

std::optional<std::int64_t> parse_integer(const std::string& text) {
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

Json run_document(const RunRecord& run, bool with_case) {
  const std::string self = "/api/v1/runs/" + run.id;
  Json json{{"id", run.id},
            {"state", state_name(run.state)},
            {"terminal", is_terminal(run.state)},
            {"name", run.case_name},
            {"created", iso_time(run.created_s)},
            {"progress", progress_document(run.progress)}};
  json["reason"] = run.reason.empty() ? Json(nullptr) : Json(run.reason);
  json["steering_etag"] = run.steering_etag;
  json["study"] = run.study_id.empty() ? Json(nullptr) : Json(run.study_id);
  Json diagnostics = Json::object();
  for (const SeriesValue& latest : run.latest)
    diagnostics[latest.name] = std::isfinite(latest.value) ? Json(latest.value) : Json(nullptr);
  json["diagnostics"] = std::move(diagnostics);
  json["links"] = {{"self", self},
                   {"stream", self + "/stream"},
                   {"series", self + "/series"},
                   {"results", self + "/results.h5"},
                   {"results_summary", self + "/results.json"},
                   {"snapshots", self + "/snapshots"}};
  if (with_case) json["case"] = Json::parse(run.case_json);
  return json;
}

}  // namespace

std::string iso_time(double unix_s) {
  const auto seconds = static_cast<std::time_t>(unix_s);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

Response registry_unavailable(const std::string& title, const std::string& detail,
                              int retry_after_s) {
  return problem(503, "registry-unavailable", title, detail)
      .with_header("Retry-After", std::to_string(retry_after_s));
}

std::string digest(std::string_view text) {
  std::uint64_t hash = 14695981039346656037ull;
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

namespace {

// The body parsed into `body`, or why it cannot be: too deep to parse safely, or not JSON.
std::optional<Response> refuse_unparsable(const Request& request, ApiJson& body) {
  if (const std::size_t depth = json_nesting_depth(request.body); depth > kMaxJsonNesting) {
    return problem(422, "too-deep", "The body nests too deeply",
                   "the request body nests " + std::to_string(depth) +
                       " levels of arrays and objects; allowed: at most " +
                       std::to_string(kMaxJsonNesting),
                   {{FieldProblem::Where::body, "", "nested too deeply"}});
  }
  try {
    body = ApiJson::parse(request.body);
  } catch (const ApiJson::exception& error) {
    // nlohmann's message names the line and column; NaN and Infinity are not JSON either, and
    // a number beyond the range of a double (1e400) is refused here too.
    return problem(400, "malformed-json", "Malformed JSON", "the request body is not valid JSON",
                   {{FieldProblem::Where::body, "", error.what()}});
  }
  return std::nullopt;
}

}  // namespace

std::optional<Response> refuse_submission(const Request& request, bool draining, int retry_after_s,
                                          ApiJson& body) {
  constexpr std::size_t kMaxIdempotencyKey = 255;
  if (draining)
    return problem(503, "shutting-down", "Shutting down", "the daemon is shutting down")
        .with_header("Retry-After", std::to_string(retry_after_s));
  const std::string type = request.header("content-type").value_or("application/json");
  if (media_type(type) != "application/json") {
    return problem(
        415, "unsupported-media-type", "Unsupported media type",
        "a submission is JSON: send \"Content-Type: application/json\" (got \"" + type + "\")",
        {{FieldProblem::Where::header, "content-type", "expected application/json"}});
  }
  const std::optional<std::string> key = request.header("idempotency-key");
  if (key && (key->empty() || key->size() > kMaxIdempotencyKey)) {
    return problem(400, "invalid-header", "Invalid Idempotency-Key",
                   "an Idempotency-Key has 1 to 255 characters",
                   {{FieldProblem::Where::header, "idempotency-key",
                     "length " + std::to_string(key->size()) + " is outside [1, 255]"}});
  }
  return refuse_unparsable(request, body);
}

std::optional<Response> submission_not_accepted(Submit outcome, const std::string& what,
                                                const std::string& queue_detail,
                                                int retry_after_s) {
  switch (outcome) {
    case Submit::queue_full:
      return problem(503, "queue-full", "The queue is full", queue_detail)
          .with_header("Retry-After", std::to_string(retry_after_s));
    case Submit::key_reused:
      return problem(422, "idempotency-key-reused", "Idempotency-Key reused",
                     "this Idempotency-Key was used for another request body (" + what + ")",
                     {{FieldProblem::Where::header, "idempotency-key", "already used"}});
    case Submit::accepted:
    case Submit::replayed:
      break;
  }
  return std::nullopt;
}

std::string run_json(const RunRecord& run, bool with_case) {
  return json_text(run_document(run, with_case), 2) + "\n";
}

Response Api::submit(const Request& request) {
  Json body;
  if (std::optional<Response> refused =
          refuse_submission(request, draining_, config_.retry_after_s, body))
    return *refused;
  if (std::optional<Response> full = storage_problem()) return *full;
  const std::optional<std::string> key = request.header("idempotency-key");
  if (!body.is_object()) {
    return invalid_body("a submission is a JSON object",
                        {{FieldProblem::Where::body, "", "expected an object"}});
  }
  std::string prefix;
  Response failure;
  std::optional<std::string> text;
  try {
    text = submitted_case_text(body, prefix, failure);
  } catch (const std::invalid_argument& error) {
    return invalid_body(error.what(), {{FieldProblem::Where::body, "/overrides", error.what()}});
  }
  if (!text) return failure;
  CaseParseResult parsed = parse_case(*text, config_.limits);
  if (!parsed.ok()) {
    std::vector<FieldProblem> errors;
    for (const CaseError& error : parsed.errors)
      errors.push_back({FieldProblem::Where::body, prefix + error.pointer, error.message});
    return invalid_body(std::to_string(errors.size()) + " problem(s) in the case", errors);
  }
  SubmitResult result;
  try {
    result = runs_.submit(*parsed.value, {key.value_or(""), digest(request.body)});
  } catch (const RegistryError& error) {
    return registry_unavailable("Cannot store the run", error.what(), config_.retry_after_s);
  }
  if (std::optional<Response> refused = submission_not_accepted(
          result.outcome, "run " + result.id,
          std::to_string(runs_.queue_limit()) + " runs are waiting already; try again later",
          config_.retry_after_s))
    return *refused;
  Response response;
  response.status = 201;
  response.body = run_json(*runs_.status(result.id), true);
  response.with_header("Location", "/api/v1/runs/" + result.id);
  if (result.outcome == Submit::replayed) response.with_header("Idempotent-Replayed", "true");
  return response;
}

Response Api::list(const Request& request) const {
  std::vector<FieldProblem> errors;
  std::int64_t limit = kDefaultPageSize;
  if (const auto found = request.query.find("limit"); found != request.query.end()) {
    const std::optional<std::int64_t> value = parse_integer(found->second);
    if (value && *value >= 1 && *value <= kMaxPageSize) {
      limit = *value;
    } else {
      errors.push_back({FieldProblem::Where::query, "limit",
                        "expected an integer in [1, " + std::to_string(kMaxPageSize) + "], got \"" +
                            found->second + "\""});
    }
  }
  std::vector<RunState> states;
  if (const auto found = request.query.find("state");
      found != request.query.end() && !found->second.empty()) {
    for (const std::string& word : split_list(found->second, ',')) {
      if (const std::optional<RunState> state = state_named(word)) {
        states.push_back(*state);
      } else {
        errors.push_back({FieldProblem::Where::query, "state",
                          "\"" + word +
                              "\" is not a state; expected a comma-separated list of queued, "
                              "running, paused, succeeded, failed, cancelled"});
      }
    }
  }
  std::string study;
  if (const auto found = request.query.find("study"); found != request.query.end())
    study = found->second;
  std::string after;
  if (const auto found = request.query.find("page_token"); found != request.query.end()) {
    after = found->second;
    if (!after.starts_with("run-") || !parse_integer(after.substr(4)))
      errors.push_back({FieldProblem::Where::query, "page_token",
                        "not a page token from this API (use next_page_token of a listing)"});
  }
  if (!errors.empty())
    return problem(400, "invalid-query", "Invalid query", "the listing's query is not valid",
                   errors);
  Json page = Json::array();
  std::string next;
  for (const RunRecord& run : runs_.list()) {
    if (!after.empty() && run.id <= after) continue;
    if (!states.empty() && std::find(states.begin(), states.end(), run.state) == states.end())
      continue;
    if (!study.empty() && run.study_id != study) continue;
    if (static_cast<std::int64_t>(page.size()) == limit) {
      next = page.back()["id"].get<std::string>();
      break;
    }
    page.push_back(run_document(run, false));
  }
  Json body{{"runs", std::move(page)}};
  body["next_page_token"] = next.empty() ? Json(nullptr) : Json(next);
  return json_response(200, body);
}

Response Api::get(const PathParams& params) const {
  Response not_found;
  const std::optional<RunRecord> run = find(params.at("id"), not_found);
  if (!run) return not_found;
  Response response;
  response.body = run_json(*run, true);
  response.with_header("ETag", run->steering_etag);
  return response;
}

Response Api::steer(const Request& request, const PathParams& params) {
  const std::string& id = params.at("id");
  const std::string type = media_type(request.header("content-type").value_or(""));
  if (type != "application/merge-patch+json" && type != "application/json") {
    return problem(415, "unsupported-media-type", "Unsupported media type",
                   "a change of a run is an RFC 7396 merge patch: send \"Content-Type: "
                   "application/merge-patch+json\"",
                   {{FieldProblem::Where::header, "content-type",
                     "expected application/merge-patch+json, got \"" + type + "\""}});
  }
  Json patch;
  if (std::optional<Response> refused = refuse_unparsable(request, patch)) return *refused;
  if (!patch.is_object()) {
    return problem(422, "invalid-patch", "The change is not valid",
                   "a merge patch of a case is a JSON object",
                   {{FieldProblem::Where::body, "", "expected an object"}});
  }
  constexpr std::size_t kMaxOrigin = 80;
  std::string origin = "PATCH";
  if (const std::optional<std::string> agent = request.header("user-agent"))
    origin += " from " + agent->substr(0, kMaxOrigin);
  SteerResult result;
  try {
    result = runs_.steer(id, {patch.dump(), origin, request.header("if-match")});
  } catch (const RegistryError& error) {
    return registry_unavailable("Cannot record the change", error.what(), config_.retry_after_s);
  }
  const auto with_etag = [&result](Response response) {
    if (!result.etag.empty()) response.with_header("ETag", result.etag);
    return response;
  };
  switch (result.outcome) {
    case Steer::not_found:
      return problem(404, "run-not-found", "No such run", "there is no run " + id);
    case Steer::conflict:
      return with_etag(problem(409, "state-conflict", "Not possible in this state", result.detail));
    case Steer::precondition_failed:
      return with_etag(
          problem(412, "precondition-failed", "The run was changed since", result.detail,
                  {{FieldProblem::Where::header, "if-match", "not the current ETag"}}));
    case Steer::busy:
      return with_etag(problem(409, "steering-busy", "Another change is on its way", result.detail)
                           .with_header("Retry-After", "1"));
    case Steer::not_reached:
      return with_etag(problem(503, "steering-not-taken", "The change was not taken", result.detail)
                           .with_header("Retry-After", "1"));
    case Steer::invalid: {
      std::vector<FieldProblem> errors;
      for (const CaseError& error : result.errors)
        errors.push_back({FieldProblem::Where::body, error.pointer, error.message});
      return with_etag(problem(422, "invalid-patch", "The change is not valid",
                               std::to_string(errors.size()) + " problem(s); nothing was changed",
                               errors));
    }
    case Steer::taken:
      break;
  }
  Response not_found;
  const std::optional<RunRecord> run = find(id, not_found);
  if (!run) return not_found;
  Json body = run_document(*run, false);
  body["steered"] = {{"step", result.step}, {"time_s", result.time_s}};
  return with_etag(json_response(200, body));
}

Response Api::control(const PathParams& params, const std::string& action) {
  const std::string& id = params.at("id");
  const Control outcome = action == "pause"    ? runs_.pause(id)
                          : action == "resume" ? runs_.resume(id)
                                               : runs_.cancel(id);
  Response not_found;
  const std::optional<RunRecord> run = find(id, not_found);
  if (!run) return not_found;
  if (outcome == Control::conflict) {
    return problem(
        409, "state-conflict", "Not possible in this state",
        "cannot " + action + " run " + id + ": it is " + std::string(state_name(run->state)));
  }
  Response response;
  response.status = 202;
  response.body = run_json(*run, false);
  return response;
}

Response Api::remove(const PathParams& params) {
  const std::string& id = params.at("id");
  Control outcome = Control::ok;
  try {
    outcome = runs_.remove(id);
  } catch (const RegistryError& error) {
    return registry_unavailable("Cannot record the delete", error.what(), config_.retry_after_s);
  }
  switch (outcome) {
    case Control::ok:
      return no_content();
    case Control::not_found:
      return problem(404, "run-not-found", "No such run", "there is no run " + id);
    case Control::conflict:
      return problem(409, "state-conflict", "Not possible in this state",
                     "run " + id + " has not ended; cancel it first");
  }
  return problem(500, "internal", "Internal error", "unknown outcome");
}

}  // namespace riser::server
