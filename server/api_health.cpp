// The daemon's own state as the API serves it: /healthz (JSON: workers, queue, runs by state, what
// the start found and put right), /livez, /readyz (503 while draining) and /metrics in the
// Prometheus text format.

#include <map>

#include "server/api.hpp"
#include "server/api_support.hpp"
#include "server/problem.hpp"

namespace riser::server {
namespace {

using Json = ApiJson;

// What keeps the data directory from taking a new run: the registry cannot be written (503), or
// the free space is below the floor (507); none when it can take one. /healthz, /readyz and the
// submissions all read it from here.
struct StorageTrouble {
  int status = 0;
  std::string detail;
};

std::optional<StorageTrouble> storage_trouble(const RunManager::Storage& storage,
                                              std::uintmax_t min_free_bytes) {
  if (!storage.registry_writable)
    return StorageTrouble{503, "the registry cannot be written (" + storage.registry_error +
                                   "); free space in the data directory"};
  if (storage.free_bytes < min_free_bytes)
    return StorageTrouble{507, "the data directory has " +
                                   std::to_string(storage.free_bytes >> 20) +
                                   " MiB free, below the " + std::to_string(min_free_bytes >> 20) +
                                   " MiB a run needs to write its results (riserd --min-free-mb)"};
  return std::nullopt;
}

}  // namespace

Response Api::health() const {
  Json by_state = Json::object();
  for (const auto& [state, count] : runs_.census().by_state)
    by_state[std::string(state_name(state))] = count;
  const auto [recovered, unrecoverable] = runs_.recovered();
  const Reconciliation reconciled = runs_.reconciliation();
  const RunManager::Storage storage = runs_.storage();
  const bool storage_ok = !storage_trouble(storage, config_.min_free_bytes);
  Json body{{"status", draining_    ? "draining"
                       : storage_ok ? "ok"
                                    : "degraded"},
            {"storage",
             {{"free_bytes", storage.free_bytes},
              {"min_free_bytes", config_.min_free_bytes},
              {"registry_writable", storage.registry_writable},
              {"registry_error",
               storage.registry_writable ? Json(nullptr) : Json(storage.registry_error)}}},
            {"workers", config_.workers},
            {"queue_depth", runs_.queue_depth()},
            {"queue_limit", runs_.queue_limit()},
            {"runs", by_state},
            {"recovered_at_start", recovered},
            {"unrecoverable_at_start", unrecoverable},
            {"orphaned_directories_removed_at_start", reconciled.orphans_removed_at_start},
            {"orphaned_directories_removed_by_delete", reconciled.orphans_removed_by_delete},
            {"runs_without_directory_at_start", reconciled.runs_without_directory_at_start}};
  Response response;
  response.body = json_text(body, 2) + "\n";
  return response;
}

Response Api::live() const {
  Response response;
  response.content_type = "text/plain";
  response.body = "ok\n";
  return response;
}

Response Api::ready() const {
  Response response;
  response.content_type = "text/plain";
  if (draining_) {
    response.status = 503;
    response.body = "draining\n";
  } else if (const std::optional<StorageTrouble> trouble =
                 storage_trouble(runs_.storage(), config_.min_free_bytes)) {
    response.status = 503;
    response.body = "not ready: " + trouble->detail + "\n";
  } else {
    response.body = "ready\n";
  }
  return response;
}

std::optional<Response> Api::storage_problem() const {
  const std::optional<StorageTrouble> trouble =
      storage_trouble(runs_.storage(), config_.min_free_bytes);
  if (!trouble) return std::nullopt;
  if (trouble->status == 503)
    return registry_unavailable("Cannot store anything now", trouble->detail,
                                config_.retry_after_s);
  return problem(507, "insufficient-storage", "Insufficient storage", trouble->detail);
}

Response Api::metrics() const {
  const RunManager::Census census = runs_.census();
  std::string text;
  text += "# HELP riser_runs Runs by state.\n# TYPE riser_runs gauge\n";
  for (const auto& [state, count] : census.by_state)
    text += "riser_runs{state=\"" + std::string(state_name(state)) + "\"} " +
            std::to_string(count) + "\n";
  const double steps_per_s = census.steps_per_s;
  text += "# HELP riser_steps_per_second Time steps per wall second, summed over running runs.\n";
  text += "# TYPE riser_steps_per_second gauge\nriser_steps_per_second " +
          std::to_string(steps_per_s) + "\n";
  text += "# HELP riser_queue_depth Runs waiting for a worker.\n# TYPE riser_queue_depth gauge\n";
  text += "riser_queue_depth " + std::to_string(runs_.queue_depth()) + "\n";
  text += "# HELP riser_queue_limit Runs that may wait before submissions are refused.\n";
  text += "# TYPE riser_queue_limit gauge\nriser_queue_limit " +
          std::to_string(runs_.queue_limit()) + "\n";
  text += "# HELP riser_workers Worker threads.\n# TYPE riser_workers gauge\nriser_workers " +
          std::to_string(config_.workers) + "\n";
  text += "# HELP riser_viewers WebSocket viewers attached.\n# TYPE riser_viewers gauge\n";
  text += "riser_viewers " + std::to_string(metrics_.viewers.load()) + "\n";
  text += "# HELP riser_viewers_refused_total Viewers refused at the limit per run.\n";
  text += "# TYPE riser_viewers_refused_total counter\nriser_viewers_refused_total " +
          std::to_string(metrics_.viewers_refused.load()) + "\n";
  const auto counter = [&text](const char* name, const char* help, std::uint64_t value) {
    text += std::string("# HELP ") + name + " " + help + "\n# TYPE " + name + " counter\n" + name +
            " " + std::to_string(value) + "\n";
  };
  counter("riser_viewers_closed_for_flooding_total",
          "Viewers closed (1008) for sending faster than their replies could be written.",
          metrics_.viewers_closed_for_flooding.load());
  counter("riser_internal_errors_total", "Requests answered 500 because a handler threw.",
          metrics_.internal_errors.load());
  counter("riser_idle_connections_closed_total",
          "Connections waiting for a request that were closed to make room for a new one.",
          metrics_.idle_connections_closed.load());
  counter("riser_connections_refused_total",
          "Connections closed at once because the daemon holds as many as it allows.",
          metrics_.connections_refused.load());
  text += "# HELP riser_connections Open HTTP and WebSocket connections.\n";
  text += "# TYPE riser_connections gauge\nriser_connections " +
          std::to_string(metrics_.connections.load()) + "\n";
  text += "# HELP riser_frames_sent_total Binary frames written to viewers.\n";
  text += "# TYPE riser_frames_sent_total counter\nriser_frames_sent_total " +
          std::to_string(metrics_.frames_sent.load()) + "\n";
  text +=
      "# HELP riser_frames_dropped_total Frames a viewer missed because its previous write "
      "was still in flight.\n";
  text += "# TYPE riser_frames_dropped_total counter\nriser_frames_dropped_total " +
          std::to_string(metrics_.frames_dropped.load()) + "\n";
  text += "# HELP riser_control_messages_total JSON control messages written to viewers.\n";
  text += "# TYPE riser_control_messages_total counter\nriser_control_messages_total " +
          std::to_string(metrics_.control_messages_sent.load()) + "\n";
  text += "# HELP riser_http_responses_total HTTP responses by status code.\n";
  text += "# TYPE riser_http_responses_total counter\n";
  for (std::size_t code = 100; code < metrics_.responses_by_status.size(); ++code) {
    const std::uint64_t count = metrics_.responses_by_status[code].load();
    if (count > 0)
      text += "riser_http_responses_total{code=\"" + std::to_string(code) + "\"} " +
              std::to_string(count) + "\n";
  }
  Response response;
  response.content_type = "text/plain; version=0.0.4; charset=utf-8";
  response.body = std::move(text);
  return response;
}

}  // namespace riser::server
