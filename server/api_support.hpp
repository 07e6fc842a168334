#pragma once

// What the API's handler files (api*.cpp) share; no other part of the daemon includes it.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "server/http_message.hpp"
#include "server/json_text.hpp"
#include "server/run_manager.hpp"

namespace riser::server {

using ApiJson = nlohmann::ordered_json;

inline Response json_response(int status, const ApiJson& body) {
  Response response;
  response.status = status;
  response.body = json_text(body, 2) + "\n";
  return response;
}

// A response whose body the session streams from `file`.
inline Response file_response(const std::filesystem::path& file, std::string content_type) {
  Response response;
  response.file = file;
  response.content_type = std::move(content_type);
  return response;
}

// `file` as a canonical path when it is a regular file that, with every symbolic link followed,
// lies inside `root`; none otherwise (missing, a directory, a device, or a link out of `root`).
// Every route that serves a file from disk asks this first.
std::optional<std::filesystem::path> regular_file_inside(const std::filesystem::path& root,
                                                         const std::filesystem::path& file);

// An ISO 8601 UTC time ("2026-12-18T17:30:00Z") of a Unix time.
std::string iso_time(double unix_s);

// FNV-1a, 64 bits, in hex: stable across builds and restarts, which std::hash is not; what an
// Idempotency-Key was first used with.
std::string digest(std::string_view text);

// The checks every submission (a run, a study) passes before its body is read as what it
// submits: the daemon not draining (503), a JSON content type (415), an Idempotency-Key of 1 to
// 255 characters (400), nesting within bounds (422) and valid JSON (400). A problem to answer
// with, or none, with the parsed body in `body`.
std::optional<Response> refuse_submission(const Request& request, bool draining, int retry_after_s,
                                          ApiJson& body);

// The problem for a submission that was not accepted: a full queue (503, `queue_detail` saying
// why, with Retry-After) or an Idempotency-Key used with another body (422, naming `what` it was
// used for); none for one accepted or replayed.
std::optional<Response> submission_not_accepted(Submit outcome, const std::string& what,
                                                const std::string& queue_detail, int retry_after_s);

// The 503 of a request the registry could not store (a full disk, a read-only mount): `title`
// says what could not be stored, the detail is SQLite's, and nothing of the request was kept.
Response registry_unavailable(const std::string& title, const std::string& detail,
                              int retry_after_s);

// 204 No Content, as a delete answers.
inline Response no_content() {
  Response response;
  response.status = 204;
  response.content_type.clear();
  return response;
}

}  // namespace riser::server
