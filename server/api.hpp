#pragma once

// The REST API (ARCHITECTURE.md, The daemon) as transport-free handlers: a Request in, a Response
// out, calling the run manager. Routes, request and response bodies: docs/api.md and GET
// /api/v1/openapi.json. Validation of a submitted case is the CLI's (sim/case parse_case).
// The routes are set up and dispatched in api.cpp; the handlers live in a file per resource:
// api_runs.cpp, api_studies.cpp, api_outputs.cpp (series, results, snapshots), api_catalogue.cpp
// (presets, schema, OpenAPI), api_health.cpp (health, readiness, metrics) and api_static.cpp (the
// viewer's files).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "server/http_message.hpp"
#include "server/metrics.hpp"
#include "server/router.hpp"
#include "server/run_manager.hpp"
#include "server/study_manager.hpp"
#include "sim/case/case_error.hpp"

namespace riser::server {

struct ApiConfig {
  CaseLimits limits;
  std::optional<std::string> token;  // when set, every mutating request must bear it
  std::filesystem::path web_dir;     // static files served at /; empty: none
  int retry_after_s = 30;            // the Retry-After of a full queue
  int workers = 1;
  std::vector<std::string> allowed_hosts;  // DNS names a Host header may give (--allow-host)
  // Free space of the data directory below which riserd is not ready and refuses submissions
  // (507), since their runs could not write their results; 0: no floor.
  std::uintmax_t min_free_bytes = 64u << 20;
};

class Api {
 public:
  Api(RunManager& runs, Metrics& metrics, ApiConfig config);

  // Answers one request; counts the response in the metrics.
  Response handle(const Request& request);
  // The refusal of a request a page of another site could have sent (request_origin.hpp), for
  // handle() and for the WebSocket handshake, which does not pass through it; counted.
  std::optional<Response> refuse_cross_site(const Request& request, bool websocket_handshake);
  // Whether the daemon has a token and the request bears it (Authorization: Bearer).
  bool bears_token(const Request& request) const;
  // Stops accepting submissions (503) while the daemon shuts down; readiness turns 503.
  void drain() { draining_ = true; }
  const Router& router() const { return router_; }
  const ApiConfig& config() const { return config_; }
  // A 500 for a handler that threw: counted, logged with `what`, and nothing of it in the body.
  Response internal_error(const std::string& what);
  // Why the data directory cannot take a new run now (a 507, or a 503 while the registry cannot
  // be written); none when it can.
  std::optional<Response> storage_problem() const;

 private:
  Response submit(const Request& request);
  Response list(const Request& request) const;
  Response get(const PathParams& params) const;
  Response control(const PathParams& params, const std::string& action);
  Response steer(const Request& request, const PathParams& params);
  Response remove(const PathParams& params);
  Response submit_study(const Request& request);
  Response list_studies() const;
  Response get_study(const PathParams& params) const;
  Response cancel_study(const PathParams& params);
  Response remove_study(const PathParams& params);
  Response study_summary(const Request& request, const PathParams& params);
  Response study_results(const PathParams& params);
  Response series(const Request& request, const PathParams& params) const;
  Response results(const PathParams& params) const;
  Response results_summary(const PathParams& params) const;
  // A file a run writes when it ends, or the problem that says why there is none.
  Response ended_run_file(const PathParams& params, const std::string& name,
                          std::string content_type) const;
  Response snapshots(const PathParams& params) const;
  Response snapshot(const PathParams& params) const;
  Response presets() const;
  Response preset(const PathParams& params) const;
  Response schema() const;
  Response study_schema() const;
  Response openapi() const;
  Response health() const;
  Response live() const;
  Response ready() const;
  Response metrics() const;
  Response static_file(const Request& request) const;
  // The status of a run that exists, or a 404 problem.
  std::optional<RunRecord> find(const std::string& id, Response& not_found) const;

  RunManager& runs_;
  Metrics& metrics_;
  ApiConfig config_;
  StudyManager studies_;  // its members are runs of runs_
  Router router_;
  std::atomic<bool> draining_ = false;
};

// The OpenAPI 3.1 document of this API (server/openapi.json, embedded when riserd is built).
std::string_view openapi_document();

// The JSON of a run as GET /api/v1/runs/{id} answers it; `with_case` adds the resolved case.
std::string run_json(const RunRecord& run, bool with_case);

}  // namespace riser::server
