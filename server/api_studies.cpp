// The studies resource of the API: submit (validated as a whole by sim/study parse_study, with
// idempotency keys), list, get (members with their runs, counts, progress, ETA), cancel, delete,
// the summary (JSON or CSV) and results.h5, over the study manager. Members are ordinary runs.

#include <cmath>

#include "server/api.hpp"
#include "server/api_support.hpp"
#include "server/problem.hpp"

namespace riser::server {
namespace {

using Json = ApiJson;

// A study's state from its runs': running while any has not ended (queued while none has
// started), and once all have, succeeded, or failed or cancelled if any was.
std::string study_state(const StudyView& study) {
  bool started = false, open = false, failed = false, cancelled = false;
  for (const StudyRunView& run : study.runs) {
    const RunState state = run.run ? run.run->state : RunState::cancelled;
    started = started || state != RunState::queued;
    open = open || !is_terminal(state);
    failed = failed || state == RunState::failed;
    cancelled = cancelled || state == RunState::cancelled;
  }
  if (open) return started ? "running" : "queued";
  if (failed) return "failed";
  return cancelled ? "cancelled" : "succeeded";
}

Json study_document(const StudyView& study, bool with_members) {
  const std::string self = "/api/v1/studies/" + study.id;
  Json counts = Json::object();
  for (const RunState state : kRunStates)
    counts[std::string(state_name(state))] = 0;
  counts["deleted"] = 0;
  std::int64_t steps = 0, total_steps = 0, remaining_steps = 0;
  double rate = 0.0;
  for (const StudyRunView& run : study.runs) {
    const std::string state = run.run ? std::string(state_name(run.run->state)) : "deleted";
    counts[state] = counts[state].get<int>() + 1;
    if (!run.run) continue;
    const RunProgressView& p = run.run->progress;
    steps += is_terminal(run.run->state) ? p.total_steps : p.steps;
    total_steps += p.total_steps;
    if (!is_terminal(run.run->state)) remaining_steps += p.total_steps - p.steps;
    if (run.run->state == RunState::running) rate += p.steps_per_s;
  }
  const std::string state = study_state(study);
  Json progress{
      {"fraction",
       total_steps > 0 ? static_cast<double>(steps) / static_cast<double>(total_steps) : 0.0},
      {"steps", steps},
      {"total_steps", total_steps}};
  // The steps left over the steps per second of the runs going on now.
  progress["eta_s"] = state == "running" && rate > 0.0
                          ? Json(static_cast<double>(remaining_steps) / rate)
                          : Json(nullptr);
  Json json{{"id", study.id},
            {"name", study.study.name},
            {"description", study.study.description},
            {"state", state},
            {"terminal", state != "queued" && state != "running"},
            {"created", iso_time(study.created_s)},
            {"seeds", study.study.seeds},
            {"first_seed", study.study.first_seed},
            {"run_count", study.runs.size()},
            {"counts", std::move(counts)},
            {"progress", std::move(progress)}};
  if (with_members) {
    Json members = Json::array();
    for (std::size_t m = 0; m < study.study.members.size(); ++m) {
      Json runs = Json::array();
      for (const StudyRunView& run : study.runs) {
        if (run.member != m) continue;
        Json entry{{"seed", run.seed},
                   {"run", run.run_id},
                   {"state", run.run ? std::string(state_name(run.run->state)) : "deleted"}};
        if (run.run && !run.run->reason.empty()) entry["reason"] = run.run->reason;
        runs.push_back(std::move(entry));
      }
      members.push_back(
          {{"name", study.study.members[m].name},
           {"window_s", {study.study.members[m].window_from_s, study.study.members[m].window_to_s}},
           {"runs", std::move(runs)}});
    }
    json["members"] = std::move(members);
  }
  json["links"] = {{"self", self},
                   {"summary", self + "/summary"},
                   {"results", self + "/results.h5"},
                   {"runs", "/api/v1/runs?study=" + study.id}};
  return json;
}

Response study_not_found(const std::string& id) {
  return problem(404, "study-not-found", "No such study", "there is no study " + id);
}

}  // namespace

Response Api::submit_study(const Request& request) {
  Json body;
  if (std::optional<Response> refused =
          refuse_submission(request, draining_, config_.retry_after_s, body))
    return *refused;
  if (std::optional<Response> full = storage_problem()) return *full;
  const StudyParseResult parsed = parse_study(request.body, studies_.limits());
  if (!parsed.ok()) {
    std::vector<FieldProblem> errors;
    for (const CaseError& error : parsed.errors)
      errors.push_back({FieldProblem::Where::body, error.pointer, error.message});
    return problem(422, "invalid-study", "The study is not valid",
                   std::to_string(errors.size()) + " problem(s) in the study", errors);
  }
  const std::optional<std::string> key = request.header("idempotency-key");
  SubmitResult result;
  try {
    result = studies_.submit(*parsed.value, request.body, {key.value_or(""), digest(request.body)});
  } catch (const RegistryError& error) {
    return registry_unavailable("Cannot store the study", error.what(), config_.retry_after_s);
  }
  if (std::optional<Response> refused = submission_not_accepted(
          result.outcome, "study " + result.id,
          "the study's " + std::to_string(parsed.value->runs().size()) +
              " runs would take the runs of studies waiting beyond " +
              std::to_string(runs_.study_queue_limit()) + "; try again later",
          config_.retry_after_s))
    return *refused;
  Response response = json_response(201, study_document(*studies_.get(result.id), true));
  response.with_header("Location", "/api/v1/studies/" + result.id);
  if (result.outcome == Submit::replayed) response.with_header("Idempotent-Replayed", "true");
  return response;
}

Response Api::list_studies() const {
  Json page = Json::array();
  for (const StudyView& study : studies_.list())
    page.push_back(study_document(study, false));
  return json_response(200, Json{{"studies", std::move(page)}});
}

Response Api::get_study(const PathParams& params) const {
  const std::optional<StudyView> study = studies_.get(params.at("id"));
  if (!study) return study_not_found(params.at("id"));
  return json_response(200, study_document(*study, true));
}

Response Api::cancel_study(const PathParams& params) {
  const std::string& id = params.at("id");
  const Control outcome = studies_.cancel(id);
  if (outcome == Control::not_found) return study_not_found(id);
  if (outcome == Control::conflict)
    return problem(409, "state-conflict", "Not possible in this state",
                   "cannot cancel study " + id + ": every run of it has ended");
  return json_response(202, study_document(*studies_.get(id), false));
}

Response Api::remove_study(const PathParams& params) {
  const std::string& id = params.at("id");
  Control outcome = Control::ok;
  try {
    outcome = studies_.remove(id);
  } catch (const RegistryError& error) {
    return registry_unavailable("Cannot record the delete", error.what(), config_.retry_after_s);
  }
  switch (outcome) {
    case Control::ok:
      return no_content();
    case Control::not_found:
      return study_not_found(id);
    case Control::conflict:
      return problem(409, "state-conflict", "Not possible in this state",
                     "study " + id + " has runs that have not ended; cancel it first");
  }
  return problem(500, "internal", "Internal error", "unknown outcome");
}

Response Api::study_summary(const Request& request, const PathParams& params) {
  const auto format = request.query.find("format");
  if (format != request.query.end() && format->second != "csv" && format->second != "json") {
    return problem(400, "invalid-query", "Invalid query", "unknown format",
                   {{FieldProblem::Where::query, "format",
                     "expected \"json\" or \"csv\", got \"" + format->second + "\""}});
  }
  const bool csv = (format != request.query.end() && format->second == "csv") ||
                   (format == request.query.end() &&
                    request.header("accept").value_or("").starts_with("text/csv"));
  const std::optional<StudyReport> report = studies_.report(params.at("id"));
  if (!report) return study_not_found(params.at("id"));
  Response response;
  if (csv) {
    response.content_type = "text/csv; charset=utf-8";
    response.body = study_summary_csv(report->results);
  } else {
    response.body = study_summary_json(report->results, report->runs);
  }
  return response;
}

Response Api::study_results(const PathParams& params) {
  const std::optional<std::filesystem::path> file = studies_.write_results(params.at("id"));
  if (!file) return study_not_found(params.at("id"));
  return file_response(*file, "application/x-hdf5")
      .with_header("Content-Disposition",
                   "attachment; filename=\"" + params.at("id") + "-results.h5\"");
}

}  // namespace riser::server
