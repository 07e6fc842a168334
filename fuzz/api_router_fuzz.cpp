// The router with the API's handlers behind it, on any bytes read as one HTTP request:
//   METHOD SP TARGET LF, then "name: value" lines, an empty line, and the body.
// The target goes through parse_target as the HTTP session sends it (a target it refuses is the
// session's 400 and goes no further). The handlers work on a run manager over a scratch data
// directory whose executor ends every run at once with a small series.csv and no snapshot, so
// that every route has runs to find in every state and no simulation runs. What must hold: no
// request reaches an internal error (the API's 500 for a handler that threw), every JSON body
// parses, and a problem document carries the response's status.

#include <stdlib.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "server/api.hpp"
#include "server/metrics.hpp"
#include "server/request_target.hpp"
#include "server/run_executor.hpp"
#include "server/run_manager.hpp"
#include "sim/run/series_csv.hpp"

namespace {

using namespace riser;
using namespace riser::server;
namespace fs = std::filesystem;

// Inputs between fresh data directories: enough for a run to be submitted, controlled, listed
// and deleted across inputs; few enough that the registry and the runs held stay small.
constexpr int kInputsPerDirectory = 256;

class InstantExecutor final : public BlockingRunExecutor {
 public:
  RunOutcome run(const Case& c, const RunOptions& options) override {
    fs::create_directories(options.directory);
    std::ofstream(options.directory / "series.csv")
        << series_csv_heading({{"particles_in_riser", "1"}, {"solids_holdup", "1"}})
        << series_csv_line(0.0, {10, 0.01}) << series_csv_line(c.time.end_s, {12, 0.02});
    RunOutcome outcome;
    outcome.time_s = c.time.end_s;
    return outcome;
  }
  std::optional<Frame> last_frame(const fs::path&) override { return std::nullopt; }
};

class Daemon {
 public:
  Daemon() {
    char pattern[] = "/tmp/riser_api_router_fuzz_XXXXXX";
    if (const char* made = mkdtemp(pattern)) root_ = made;
    if (root_.empty()) std::abort();
    renew();
  }
  ~Daemon() {
    api_.reset();
    runs_.reset();
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }
  Daemon(const Daemon&) = delete;
  Daemon& operator=(const Daemon&) = delete;

  Api& api() {
    if (++inputs_ % kInputsPerDirectory == 0) renew();
    return *api_;
  }
  const Metrics& metrics() const { return metrics_; }

 private:
  void renew() {
    api_.reset();
    runs_.reset();
    const fs::path data = root_ / "data";
    std::error_code ignored;
    fs::remove_all(data, ignored);
    runs_ = std::make_unique<RunManager>(
        RunManager::Config{.data_dir = data,
                           .workers = 1,
                           .queue_limit = 4,
                           .executor = std::make_shared<InstantExecutor>()});
    api_ = std::make_unique<Api>(*runs_, metrics_, ApiConfig{});
  }

  fs::path root_;
  Metrics metrics_;
  std::unique_ptr<RunManager> runs_;
  std::unique_ptr<Api> api_;
  long inputs_ = 0;
};

std::string_view next_line(std::string_view& text) {
  const std::size_t end = text.find('\n');
  std::string_view line = text.substr(0, end);
  text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
  if (line.ends_with('\r')) line.remove_suffix(1);
  return line;
}

[[noreturn]] void fail(const char* what, const Request& request, const Response& response) {
  std::fprintf(stderr, "api_router_fuzz: %s: %s %s answered %d %s\n%s\n", what,
               request.method.c_str(), request.path.c_str(), response.status,
               response.content_type.c_str(), response.body.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Daemon daemon;
  std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::string_view request_line = next_line(text);
  const std::size_t space = request_line.find(' ');
  if (space == std::string_view::npos || space == 0) return 0;
  const std::optional<RequestTarget> target = parse_target(request_line.substr(space + 1));
  if (!target) return 0;
  Request request;
  request.method = std::string(request_line.substr(0, space));
  request.path = target->path;
  request.query = target->query;
  for (std::string_view line = next_line(text); !line.empty(); line = next_line(text)) {
    const std::size_t colon = line.find(':');
    if (colon == std::string_view::npos) continue;
    request.headers[lower_case(line.substr(0, colon))] =
        std::string(trim_whitespace(line.substr(colon + 1)));
  }
  request.body = std::string(text);

  const std::uint64_t internal_errors_before = daemon.metrics().internal_errors;
  const Response response = daemon.api().handle(request);
  if (daemon.metrics().internal_errors != internal_errors_before)
    fail("a handler threw", request, response);
  if (response.status < 200 || response.status > 599 || response.status == 500)
    fail("an unexpected status", request, response);
  const bool json = response.content_type == "application/json" ||
                    response.content_type == "application/problem+json";
  if (json && response.file.empty()) {
    const nlohmann::json body = nlohmann::json::parse(response.body, nullptr, false);
    if (body.is_discarded()) fail("a JSON body that does not parse", request, response);
    if (response.content_type == "application/problem+json" &&
        (!body.is_object() || body.value("status", 0) != response.status))
      fail("a problem document without the response's status", request, response);
  }
  return 0;
}
