// The daemon under load, measured against a real riserd process (not Google Benchmark: the
// figures are of a live service). Two measurements in one run of this program:
//   1. throughput: the reference case (configs/paper/inelastic.json, shortened) with 0, 1 and
//      10 WebSocket viewers at 30 frames/s, the configurations interleaved and repeated, as the
//      run's own steps per wall second (GET /api/v1/runs/{id}, progress.steps_per_s);
//   2. REST latency: sequential GET /api/v1/runs/{id}, GET /api/v1/runs and GET /healthz while
//      a run computes; median and 99th percentile.
//   bench_riserd [--steps N] [--repeats R] [--requests K]

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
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
  return Json::parse(http(port, "POST", "/api/v1/runs", body.dump()).body)["id"];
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
      client.send_text(R"({"type":"subscribe","rate_hz":30})");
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

}  // namespace

int main(int argc, char** argv) {
  int steps = 600, repeats = 3, requests = 2000;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string option = argv[i];
    const int value = std::stoi(argv[i + 1]);
    if (option == "--steps") steps = value;
    if (option == "--repeats") repeats = value;
    if (option == "--requests") requests = value;
  }
  const std::filesystem::path data = std::filesystem::temp_directory_path() / "bench_riserd";
  std::filesystem::remove_all(data);
  riser::test::DaemonProcess daemon(data, {"--workers", "1"});
  const unsigned short port = daemon.port();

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
