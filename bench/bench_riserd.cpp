// The daemon under load, measured against a real riserd process (not Google Benchmark: the
// figures are of a live service). Two measurements in one run of this program:
//   1. throughput: the reference case (configs/paper/inelastic.json, shortened) with 0, 1 and
//      10 WebSocket viewers at 30 quantised frames/s, the configurations interleaved and repeated,
//      as the run's own steps per wall second (GET /api/v1/runs/{id}, progress.steps_per_s);
//   2. REST latency: sequential GET /api/v1/runs/{id}, GET /api/v1/runs and GET /healthz while
//      a run computes; median and 99th percentile.
//   3. load (--load S): one long run of the closed loop computing, measured for S seconds alone,
//      then with 64 viewers at 30 frames/s (quantised, as the browser's viewer subscribes) and
//      200 REST requests per second, then alone again (A/B/A): riserd's
//      CPU (cores, from /proc), the run's steps per second, the frames each viewer received per
//      second and the REST latency. The serving cost is B's CPU less the mean of the two A's.
//   bench_riserd [--steps N] [--repeats R] [--requests K] [--load S]
// $RISER_RISERD names another riserd to measure (another build).

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/daemon_client.hpp"

namespace {

using riser::test::http;
using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double percentile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  const auto k = static_cast<std::size_t>(p * static_cast<double>(values.size() - 1) + 0.5);
  return values[std::min(k, values.size() - 1)];
}

std::string submit(unsigned short port, int steps) {
  const Json body{{"preset", "inelastic"}, {"overrides", {{"time", {{"end_s", steps * 5e-5}}}}}};
  const riser::test::HttpReply reply = http(port, "POST", "/api/v1/runs", body.dump());
  if (reply.status != 201) {
    std::fprintf(stderr, "bench_riserd: the run was refused: %s\n", reply.body.c_str());
    std::exit(1);
  }
  return Json::parse(reply.body)["id"];
}

struct Throughput {
  double steps_per_s = 0.0;
  long frames = 0;
};

Throughput run_with_viewers(unsigned short port, int steps, int viewers) {
  const std::string id = submit(port, steps);
  std::atomic<long> frames = 0;
  std::vector<std::thread> threads;
  for (int v = 0; v < viewers; ++v) {
    threads.emplace_back([&, v] {
      riser::test::StreamClient client(port, "/api/v1/runs/" + id + "/stream");
      client.send_text(R"({"type":"subscribe","rate_hz":30,"quantise":true})");
      while (auto message = client.read())
        if (message->binary) ++frames;
      (void)v;
    });
  }
  const std::string state =
      riser::test::wait_for_state(port, id, "succeeded", std::chrono::seconds(3600));
  for (std::thread& thread : threads)
    thread.join();
  const Json status = Json::parse(http(port, "GET", "/api/v1/runs/" + id).body);
  if (state != "succeeded")
    std::fprintf(stderr, "bench_riserd: run %s %s\n", id.c_str(), state.c_str());
  http(port, "DELETE", "/api/v1/runs/" + id);
  return {status["progress"]["steps_per_s"].get<double>(), frames.load()};
}

// User and system CPU seconds riserd has used so far.
double cpu_seconds(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  const std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  std::istringstream fields(text.substr(text.rfind(')') + 2));
  std::string field;
  double ticks = 0.0;
  for (int k = 3; k <= 15 && fields >> field; ++k)
    if (k == 14 || k == 15) ticks += std::stod(field);
  return ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

std::int64_t steps_of(unsigned short port, const std::string& id) {
  return Json::parse(http(port, "GET", "/api/v1/runs/" + id).body)["progress"]["steps"]
      .get<std::int64_t>();
}

struct Phase {
  double cores = 0.0, steps_per_s = 0.0, frames_per_viewer_s = 0.0, frame_bytes = 0.0;
  double rest_p99_ms = 0.0;
  long rest_errors = 0;
};

// `seconds` of the run computing, with `viewers` viewers at 30 Hz and `rest_per_s` GETs a
// second when loaded.
Phase measure(const riser::test::DaemonProcess& daemon, const std::string& id, double seconds,
              int viewers, int rest_per_s) {
  const unsigned short port = daemon.port();
  std::atomic<bool> stop = false;
  std::atomic<long> frames = 0, rest_errors = 0;
  std::atomic<std::int64_t> bytes = 0;
  std::vector<double> rest_ms;
  std::vector<std::thread> threads;
  for (int v = 0; v < viewers; ++v) {
    threads.emplace_back([&] {
      riser::test::StreamClient client(port, "/api/v1/runs/" + id + "/stream");
      client.send_text(R"({"type":"subscribe","rate_hz":30,"quantise":true})");
      while (!stop) {
        const auto message = client.read();
        if (!message) break;
        if (!message->binary) continue;
        ++frames;
        bytes += static_cast<std::int64_t>(message->data.size());
      }
    });
  }
  if (rest_per_s > 0) {
    threads.emplace_back([&] {
      const auto interval = std::chrono::microseconds(1'000'000 / rest_per_s);
      auto next = Clock::now();
      while (!stop) {
        const auto start = Clock::now();
        if (http(port, "GET", "/api/v1/runs/" + id).status != 200) ++rest_errors;
        rest_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
        next += interval;
        std::this_thread::sleep_until(next);
      }
    });
  }
  std::this_thread::sleep_for(std::chrono::seconds(1));  // the viewers attached and subscribed
  const double cpu_before = cpu_seconds(daemon.pid());
  const std::int64_t steps_before = steps_of(port, id);
  const long frames_before = frames;
  const std::int64_t bytes_before = bytes;
  const auto start = Clock::now();
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  Phase phase;
  phase.cores = (cpu_seconds(daemon.pid()) - cpu_before) / wall;
  phase.steps_per_s = static_cast<double>(steps_of(port, id) - steps_before) / wall;
  phase.frames_per_viewer_s =
      viewers > 0 ? static_cast<double>(frames - frames_before) / wall / viewers : 0.0;
  if (frames > frames_before)
    phase.frame_bytes =
        static_cast<double>(bytes - bytes_before) / static_cast<double>(frames - frames_before);
  stop = true;
  for (std::thread& thread : threads)
    thread.join();
  phase.rest_p99_ms = rest_ms.empty() ? 0.0 : percentile(rest_ms, 0.99);
  phase.rest_errors = rest_errors;
  return phase;
}

void print_phase(const char* name, const Phase& p) {
  std::printf(
      "  %-6s riserd %.3f cores, run %.1f steps/s, %.1f frames/s per viewer of %.0f kB, REST "
      "p99 %.2f ms (%ld errors)\n",
      name, p.cores, p.steps_per_s, p.frames_per_viewer_s, p.frame_bytes / 1e3, p.rest_p99_ms,
      p.rest_errors);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  int steps = 600, repeats = 3, requests = 2000, load_s = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string option = argv[i];
    const int value = std::stoi(argv[i + 1]);
    if (option == "--steps") steps = value;
    if (option == "--repeats") repeats = value;
    if (option == "--requests") requests = value;
    if (option == "--load") load_s = value;
  }
  const std::filesystem::path data = std::filesystem::temp_directory_path() / "bench_riserd";
  std::filesystem::remove_all(data);
  riser::test::DaemonProcess daemon(
      data, {"--workers", "1", "--threads-per-run", "1", "--viewers-per-run", "64"});
  const unsigned short port = daemon.port();
  if (load_s > 0) {
    // The closed loop: its inventory is fixed, so its two A phases agree (the reference case
    // fills as it runs, and its steps grow dearer by half within a minute).
    const Json body{{"preset", "closed_loop"}, {"overrides", {{"time", {{"end_s", 50.0}}}}}};
    const riser::test::HttpReply reply = http(port, "POST", "/api/v1/runs", body.dump());
    if (reply.status != 201) {
      std::fprintf(stderr, "bench_riserd: the run was refused: %s\n", reply.body.c_str());
      return 1;
    }
    const std::string id = Json::parse(reply.body)["id"];
    riser::test::wait_for_state(port, id, "running");
    std::printf("load: %s, the closed loop computing, %d s per phase, A/B/A\n",
                riser::test::riserd_path().c_str(), load_s);
    const Phase alone = measure(daemon, id, load_s, 0, 0);
    print_phase("alone", alone);
    const Phase loaded = measure(daemon, id, load_s, 64, 200);
    print_phase("loaded", loaded);
    const Phase again = measure(daemon, id, load_s, 0, 0);
    print_phase("alone", again);
    const double base_cores = 0.5 * (alone.cores + again.cores);
    const double base_steps = 0.5 * (alone.steps_per_s + again.steps_per_s);
    std::printf("serving 64 viewers at 30 Hz and 200 REST/s: %.3f cores; the run %.1f%% slower\n",
                loaded.cores - base_cores, 100.0 * (1.0 - loaded.steps_per_s / base_steps));
    http(port, "POST", "/api/v1/runs/" + id + "/cancel");
    return 0;
  }

  std::printf("throughput: reference case, %d steps per run, %d repeats, interleaved\n", steps,
              repeats);
  const int counts[] = {0, 1, 10};
  std::vector<double> speed[3];
  std::vector<long> frames[3];
  for (int r = 0; r < repeats; ++r) {
    for (int c = 0; c < 3; ++c) {
      const Throughput t = run_with_viewers(port, steps, counts[c]);
      speed[c].push_back(t.steps_per_s);
      frames[c].push_back(t.frames);
      std::printf("  repeat %d, %2d viewers: %.2f steps/s, %ld frames received\n", r + 1, counts[c],
                  t.steps_per_s, t.frames);
      std::fflush(stdout);
    }
  }
  const double base = median(speed[0]);
  for (int c = 0; c < 3; ++c) {
    std::printf("viewers %2d: median %.2f steps/s (ratio to none %.3f), median frames %ld\n",
                counts[c], median(speed[c]), median(speed[c]) / base,
                frames[c][frames[c].size() / 2]);
  }

  const std::string id = submit(port, 1'000'000);
  riser::test::wait_for_state(port, id, "running");
  const char* targets[] = {"/api/v1/runs/", "/api/v1/runs?limit=20", "/healthz"};
  for (const char* target : targets) {
    std::vector<double> ms;
    const std::string path =
        std::string(target) == "/api/v1/runs/" ? std::string(target) + id : std::string(target);
    for (int k = 0; k < requests; ++k) {
      const auto start = Clock::now();
      const riser::test::HttpReply reply = http(port, "GET", path);
      ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
      if (reply.status != 200)
        std::fprintf(stderr, "bench_riserd: %s -> %d\n", path.c_str(), reply.status);
    }
    std::printf(
        "latency GET %-28s while a run computes: median %.3f ms, p99 %.3f ms (%d requests)\n",
        path.c_str(), median(ms), percentile(ms, 0.99), requests);
  }
  http(port, "POST", "/api/v1/runs/" + id + "/cancel");
  riser::test::wait_for_state(port, id, "cancelled");
  return 0;
}
