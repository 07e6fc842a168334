#include "server/api.hpp"

#include <cstdio>

#include "server/problem.hpp"
#include "server/request_origin.hpp"

namespace riser::server {
namespace {

bool constant_time_equal(std::string_view a, std::string_view b) {
  unsigned char difference = a.size() == b.size() ? 0 : 1;
  for (std::size_t k = 0; k < a.size(); ++k)
    difference |= static_cast<unsigned char>(a[k] ^ (k < b.size() ? b[k] : 0));
  return difference == 0;
}

}  // namespace

Api::Api(RunManager& runs, Metrics& metrics, ApiConfig config)
    : runs_(runs),
      metrics_(metrics),
      config_(std::move(config)),
      studies_(runs, StudyLimits{.case_limits = config_.limits}) {
  const std::string runs_path = "/api/v1/runs";
  const std::string run_path = runs_path + "/{id}";
  router_.add("POST", runs_path, [this](const Request& r, const PathParams&) { return submit(r); });
  router_.add("GET", runs_path, [this](const Request& r, const PathParams&) { return list(r); });
  router_.add("GET", run_path, [this](const Request&, const PathParams& p) { return get(p); });
  router_.add("DELETE", run_path,
              [this](const Request&, const PathParams& p) { return remove(p); });
  router_.add("PATCH", run_path,
              [this](const Request& r, const PathParams& p) { return steer(r, p); });
  for (const char* action : {"pause", "resume", "cancel"}) {
    router_.add("POST", run_path + "/" + action,
                [this, action](const Request&, const PathParams& p) { return control(p, action); });
  }
  const std::string studies_path = "/api/v1/studies";
  const std::string study_path = studies_path + "/{id}";
  router_.add("POST", studies_path,
              [this](const Request& r, const PathParams&) { return submit_study(r); });
  router_.add("GET", studies_path,
              [this](const Request&, const PathParams&) { return list_studies(); });
  router_.add("GET", study_path,
              [this](const Request&, const PathParams& p) { return get_study(p); });
  router_.add("DELETE", study_path,
              [this](const Request&, const PathParams& p) { return remove_study(p); });
  router_.add("POST", study_path + "/cancel",
              [this](const Request&, const PathParams& p) { return cancel_study(p); });
  router_.add("GET", study_path + "/summary",
              [this](const Request& r, const PathParams& p) { return study_summary(r, p); });
  router_.add("GET", study_path + "/results.h5",
              [this](const Request&, const PathParams& p) { return study_results(p); });
  router_.add("GET", run_path + "/series",
              [this](const Request& r, const PathParams& p) { return series(r, p); });
  router_.add("GET", run_path + "/results.h5",
              [this](const Request&, const PathParams& p) { return results(p); });
  router_.add("GET", run_path + "/results.json",
              [this](const Request&, const PathParams& p) { return results_summary(p); });
  router_.add("GET", run_path + "/snapshots",
              [this](const Request&, const PathParams& p) { return snapshots(p); });
  router_.add("GET", run_path + "/snapshots/{name}",
              [this](const Request&, const PathParams& p) { return snapshot(p); });
  router_.add("GET", "/api/v1/presets",
              [this](const Request&, const PathParams&) { return presets(); });
  router_.add("GET", "/api/v1/presets/{name}",
              [this](const Request&, const PathParams& p) { return preset(p); });
  router_.add("GET", "/api/v1/schema",
              [this](const Request&, const PathParams&) { return schema(); });
  router_.add("GET", "/api/v1/study-schema",
              [this](const Request&, const PathParams&) { return study_schema(); });
  router_.add("GET", "/api/v1/openapi.json",
              [this](const Request&, const PathParams&) { return openapi(); });
  router_.add("GET", "/healthz", [this](const Request&, const PathParams&) { return health(); });
  router_.add("GET", "/livez", [this](const Request&, const PathParams&) { return live(); });
  router_.add("GET", "/readyz", [this](const Request&, const PathParams&) { return ready(); });
  router_.add("GET", "/metrics",
              [this](const Request&, const PathParams&) { return this->metrics(); });
  router_.fallback([this](const Request& r, const PathParams&) { return static_file(r); });
}

std::optional<Response> Api::refuse_cross_site(const Request& request, bool websocket_handshake) {
  std::optional<Response> refused =
      cross_site_problem(request, websocket_handshake, config_.allowed_hosts);
  if (refused && static_cast<std::size_t>(refused->status) < metrics_.responses_by_status.size())
    ++metrics_.responses_by_status[static_cast<std::size_t>(refused->status)];
  return refused;
}

bool Api::bears_token(const Request& request) const {
  return config_.token && constant_time_equal(request.header("authorization").value_or(""),
                                              "Bearer " + *config_.token);
}

Response Api::handle(const Request& request) {
  if (std::optional<Response> refused = refuse_cross_site(request, false)) return *refused;
  Response response;
  if (config_.token && is_mutating(request.method) && !bears_token(request)) {
    response = problem(401, "unauthorized", "Unauthorized",
                       "this daemon requires \"Authorization: Bearer <token>\" on " +
                           request.method + " requests")
                   .with_header("WWW-Authenticate", "Bearer realm=\"riserd\"");
  } else {
    try {
      response = router_.route(request);
    } catch (const std::exception& error) {
      response = internal_error(error.what());
    } catch (...) {
      response = internal_error("an exception that is not a std::exception");
    }
  }
  const auto status = static_cast<std::size_t>(response.status);
  if (status < metrics_.responses_by_status.size()) ++metrics_.responses_by_status[status];
  return response;
}

Response Api::internal_error(const std::string& what) {
  // The detail says nothing of the internals; the log has them.
  const std::uint64_t count = ++metrics_.internal_errors;
  std::fprintf(stderr, "riserd: internal error %llu: %s\n", static_cast<unsigned long long>(count),
               what.c_str());
  return problem(500, "internal", "Internal error",
                 "the request met an internal error (number " + std::to_string(count) +
                     " since start, in the daemon's log); nothing was changed by it");
}

std::optional<RunRecord> Api::find(const std::string& id, Response& not_found) const {
  std::optional<RunRecord> status = runs_.status(id);
  if (!status) not_found = problem(404, "run-not-found", "No such run", "there is no run " + id);
  return status;
}

}  // namespace riser::server
