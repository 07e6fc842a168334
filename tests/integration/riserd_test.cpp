// riserd end to end (server/, docs/design.md section 3), a real daemon process on a free loopback
// port: a submission runs to succeeded and its results and snapshots download and open; pause,
// resume and cancel over HTTP; more than twenty bad requests, each answered with its status and
// an application/problem+json body whose status matches; a full queue answers 503 with
// Retry-After; listening beyond loopback needs a token, and then every mutating request does.

#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sim/core/text_file.hpp"
#include "sim/output/snapshot.hpp"
#include "tests/support/daemon_client.hpp"
#include "tests/support/temp_dir.hpp"

namespace riser::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

std::string short_run(double end_s) {
  return Json{{"preset", "inelastic"},
              {"overrides",
               {{"time", {{"end_s", end_s}}},
                {"output", {{"snapshot_interval_s", 0.001}, {"checkpoint_interval_s", 0.001}}}}}}
      .dump();
}

TEST(Riserd, ASubmissionRunsAndItsResultsDownloadAndOpen) {
  const fs::path data = fresh_directory("submit");
  DaemonProcess daemon(data, {"--workers", "1"});
  const HttpReply created = http(daemon.port(), "POST", "/api/v1/runs", short_run(0.003));
  ASSERT_EQ(created.status, 201) << created.body;
  const Json run = Json::parse(created.body);
  const std::string id = run["id"];
  EXPECT_EQ(created.header("Location"), "/api/v1/runs/" + id);
  EXPECT_EQ(run["case"]["time"]["end_s"], 0.003);  // the override, echoed
  EXPECT_EQ(run["case"]["time"]["dt_s"], 5e-5);    // a default, resolved
  EXPECT_EQ(run["name"], run["case"]["name"]);
  EXPECT_EQ(run["name"], "inelastic");
  ASSERT_EQ(wait_for_state(daemon.port(), id, "succeeded"), "succeeded");
  const Json status = Json::parse(http(daemon.port(), "GET", "/api/v1/runs/" + id).body);
  EXPECT_EQ(status["progress"]["steps"], 60);
  EXPECT_EQ(status["progress"]["fraction"], 1.0);
  EXPECT_GT(status["diagnostics"]["particles_in_riser"].get<double>(), 700.0);

  const HttpReply results = http(daemon.port(), "GET", "/api/v1/runs/" + id + "/results.h5");
  ASSERT_EQ(results.status, 200);
  EXPECT_EQ(results.header("Content-Type"), "application/x-hdf5");
  // Files go out in chunks of 64 KiB, each read on the handler threads: every byte, in order,
  // with the length announced first; here one file of a chunk and one of several.
  const std::string on_disk = read_text_file(data / "runs" / id / "results.h5").value_or("");
  EXPECT_EQ(results.header("Content-Length"), std::to_string(on_disk.size()));
  EXPECT_TRUE(results.body == on_disk) << results.body.size() << " bytes of " << on_disk.size();
  std::string big(3 * 64 * 1024 + 12345, '\0');
  for (std::size_t k = 0; k < big.size(); ++k)
    big[k] = static_cast<char>((k * 2654435761u) >> 13);
  std::ofstream(data / "runs" / id / "snapshots" / "snap_999998.h5", std::ios::binary) << big;
  const HttpReply chunked =
      http(daemon.port(), "GET", "/api/v1/runs/" + id + "/snapshots/snap_999998.h5");
  ASSERT_EQ(chunked.status, 200);
  EXPECT_EQ(chunked.header("Content-Length"), std::to_string(big.size()));
  EXPECT_TRUE(chunked.body == big) << chunked.body.size() << " bytes of " << big.size();
  fs::remove(data / "runs" / id / "snapshots" / "snap_999998.h5");
  const fs::path downloaded = data.parent_path() / "riserd_test_results.h5";
  std::ofstream(downloaded, std::ios::binary) << results.body;
  const hid_t file = H5Fopen(downloaded.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  EXPECT_GT(H5Aexists(file, "case"), 0);
  H5Fclose(file);

  const Json snapshots =
      Json::parse(http(daemon.port(), "GET", "/api/v1/runs/" + id + "/snapshots").body);
  ASSERT_EQ(snapshots["snapshots"].size(), 4u);
  const HttpReply last = http(daemon.port(), "GET", snapshots["snapshots"][3]["href"]);
  ASSERT_EQ(last.status, 200);
  const fs::path snapshot_file = data.parent_path() / "riserd_test_snapshot.h5";
  std::ofstream(snapshot_file, std::ios::binary) << last.body;
  EXPECT_EQ(output::read_snapshot(snapshot_file).step, 60);

  const HttpReply csv =
      http(daemon.port(), "GET", "/api/v1/runs/" + id + "/series?format=csv&columns=fed_sand");
  EXPECT_EQ(csv.header("Content-Type"), "text/csv; charset=utf-8");
  EXPECT_EQ(csv.body.substr(0, csv.body.find('\n')), "time_s,fed_sand[1]");
  const Json series = Json::parse(
      http(daemon.port(), "GET", "/api/v1/runs/" + id + "/series?columns=fed_sand").body);
  EXPECT_EQ(series["columns"].size(), 2u);
  EXPECT_EQ(series["columns"][0]["values"].size(), 4u);  // records at 0, 1, 2, 3 ms

  EXPECT_EQ(http(daemon.port(), "DELETE", "/api/v1/runs/" + id).status, 204);
  EXPECT_EQ(http(daemon.port(), "GET", "/api/v1/runs/" + id).status, 404);
  EXPECT_FALSE(fs::exists(data / "runs" / id));
}

TEST(Riserd, AFailingRunFailsWithItsReasonAndTheOthersGoOn) {
  DaemonProcess daemon(fresh_directory("failing"), {"--workers", "2"});
  const std::string failing = submit(daemon.port(),
                                     R"({"preset":"inelastic","overrides":{"time":{"end_s":0.002},
          "gas":{"solver":{"algorithm":"simple","max_simple_iterations":2}}}})");
  const std::string good = submit(daemon.port(), short_run(0.002));
  ASSERT_EQ(wait_for_state(daemon.port(), failing, "failed"), "failed");
  const Json status = Json::parse(http(daemon.port(), "GET", "/api/v1/runs/" + failing).body);
  EXPECT_NE(status["reason"].get<std::string>().find("SIMPLE"), std::string::npos)
      << status["reason"];
  EXPECT_EQ(wait_for_state(daemon.port(), good, "succeeded"), "succeeded");
  EXPECT_EQ(http(daemon.port(), "GET", "/healthz").status, 200);
}

TEST(Riserd, PauseResumeAndCancelOverHttp) {
  DaemonProcess daemon(fresh_directory("control"), {"--workers", "1"});
  const std::string id = submit(daemon.port(), short_run(0.5));
  ASSERT_EQ(wait_for_state(daemon.port(), id, "running"), "running");
  const std::string base = "/api/v1/runs/" + id;
  EXPECT_EQ(http(daemon.port(), "POST", base + "/pause").status, 202);
  ASSERT_EQ(wait_for_state(daemon.port(), id, "paused"), "paused");
  const auto steps_paused =
      Json::parse(http(daemon.port(), "GET", base).body)["progress"]["steps"].get<int>();
  EXPECT_EQ(http(daemon.port(), "POST", base + "/pause").status, 202);  // harmless repeat
  EXPECT_EQ(http(daemon.port(), "DELETE", base).status, 409);           // not ended
  EXPECT_EQ(http(daemon.port(), "POST", base + "/resume").status, 202);
  ASSERT_EQ(wait_for_state(daemon.port(), id, "running"), "running");
  int steps = steps_paused;
  for (int k = 0; k < 2000 && steps <= steps_paused; ++k) {
    steps = Json::parse(http(daemon.port(), "GET", base).body)["progress"]["steps"].get<int>();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_GT(steps, steps_paused);  // resumed from where it paused
  EXPECT_EQ(http(daemon.port(), "POST", base + "/cancel").status, 202);
  ASSERT_EQ(wait_for_state(daemon.port(), id, "cancelled"), "cancelled");
  EXPECT_EQ(http(daemon.port(), "POST", base + "/resume").status, 409);
  EXPECT_EQ(http(daemon.port(), "POST", base + "/cancel").status, 202);  // harmless repeat
  const Json listing = Json::parse(http(daemon.port(), "GET", "/api/v1/runs?state=cancelled").body);
  ASSERT_EQ(listing["runs"].size(), 1u);
  EXPECT_EQ(listing["runs"][0]["id"], id);
}

struct BadRequest {
  std::string what, method, target, body;
  std::map<std::string, std::string> headers;
  int status;
};

TEST(Riserd, BadRequestsAreAnsweredWithProblemDetails) {
  const fs::path data = fresh_directory("bad");
  DaemonProcess daemon(data,
                       {"--workers", "1", "--max-particles", "100000", "--body-limit", "65536"});
  const std::string done = submit(daemon.port(), short_run(0.001));
  ASSERT_EQ(wait_for_state(daemon.port(), done, "succeeded"), "succeeded");
  const std::string running = submit(daemon.port(), short_run(1.0));
  ASSERT_EQ(wait_for_state(daemon.port(), running, "running"), "running");
  const std::map<std::string, std::string> json = {{"Content-Type", "application/json"}};
  const std::vector<BadRequest> cases = {
      {"malformed JSON", "POST", "/api/v1/runs", "{\"preset\":", json, 400},
      {"form encoding",
       "POST",
       "/api/v1/runs",
       "{}",
       {{"Content-Type", "application/x-www-form-urlencoded"}},
       415},
      {"not an object", "POST", "/api/v1/runs", "[]", json, 422},
      {"unknown preset", "POST", "/api/v1/runs", R"({"preset":"nope"})", json, 422},
      {"negative end time", "POST", "/api/v1/runs",
       R"({"preset":"inelastic","overrides":{"time":{"end_s":-1}}})", json, 422},
      {"unknown member", "POST", "/api/v1/runs", R"({"preset":"inelastic","colour":1})", json, 422},
      {"case and preset", "POST", "/api/v1/runs", R"({"preset":"inelastic","case":{}})", json, 422},
      {"neither", "POST", "/api/v1/runs", R"({})", json, 422},
      {"NaN", "POST", "/api/v1/runs", R"({"preset":"inelastic","overrides":{"seed":NaN}})", json,
       400},
      {"over the particle limit", "POST", "/api/v1/runs",
       R"({"preset":"inelastic","overrides":{"feed":{"particles_per_s":1e8}}})", json, 422},
      {"body too large", "POST", "/api/v1/runs",
       R"({"preset":"inelastic","overrides":{"description":")" + std::string(70000, 'x') + "\"}}",
       json, 413},
      {"idempotency key too long",
       "POST",
       "/api/v1/runs",
       R"({"preset":"inelastic"})",
       {{"Content-Type", "application/json"}, {"Idempotency-Key", std::string(300, 'k')}},
       400},
      {"no such run", "GET", "/api/v1/runs/run-999999", "", {}, 404},
      {"pause a finished run", "POST", "/api/v1/runs/" + done + "/pause", "", {}, 409},
      {"delete a running run", "DELETE", "/api/v1/runs/" + running, "", {}, 409},
      {"limit 0", "GET", "/api/v1/runs?limit=0", "", {}, 400},
      {"limit not a number", "GET", "/api/v1/runs?limit=ten", "", {}, 400},
      {"unknown state", "GET", "/api/v1/runs?state=sleeping", "", {}, 400},
      {"foreign page token", "GET", "/api/v1/runs?page_token=abc", "", {}, 400},
      {"unknown path", "GET", "/api/v1/nothing", "", {}, 404},
      {"wrong method", "PUT", "/api/v1/runs", "", {}, 405},
      {"unknown series", "GET", "/api/v1/runs/" + done + "/series?columns=nope", "", {}, 400},
      {"bad since", "GET", "/api/v1/runs/" + done + "/series?since=soon", "", {}, 400},
      {"bad format", "GET", "/api/v1/runs/" + done + "/series?format=xml", "", {}, 400},
      {"snapshot name", "GET", "/api/v1/runs/" + done + "/snapshots/registry.sqlite", "", {}, 404},
      {"snapshot traversal",
       "GET",
       "/api/v1/runs/" + done + "/snapshots/..%2F..%2Fregistry.sqlite",
       "",
       {},
       404},
      {"results before the end", "GET", "/api/v1/runs/" + running + "/results.h5", "", {}, 404},
      {"unknown preset document", "GET", "/api/v1/presets/nope", "", {}, 404},
      {"malformed escape", "GET", "/api/v1/runs/%zz", "", {}, 400},
      {"stream of no run", "GET", "/api/v1/runs/run-999999/stream", "", {}, 404},
  };
  EXPECT_GE(cases.size(), 20u);
  for (const BadRequest& c : cases) {
    const HttpReply reply = http(daemon.port(), c.method, c.target, c.body, c.headers);
    EXPECT_EQ(reply.status, c.status) << c.what << ": " << reply.body;
    EXPECT_EQ(reply.header("Content-Type"), "application/problem+json") << c.what;
    const Json body = Json::parse(reply.body, nullptr, false);
    ASSERT_TRUE(body.is_object()) << c.what;
    EXPECT_EQ(body.value("status", 0), c.status) << c.what;
    EXPECT_FALSE(body.value("detail", "").empty()) << c.what;
  }
  const Json end_time =
      Json::parse(http(daemon.port(), "POST", "/api/v1/runs",
                       R"({"preset":"inelastic","overrides":{"time":{"end_s":-1}}})", json)
                      .body);
  EXPECT_EQ(end_time["errors"][0]["pointer"], "/overrides/time/end_s");
  const std::string oversized_header = raw_http(
      daemon.port(),
      "GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Big: " + std::string(20000, 'h') + "\r\n\r\n");
  EXPECT_EQ(oversized_header.substr(0, 12), "HTTP/1.1 431");
  EXPECT_EQ(http(daemon.port(), "GET", "/healthz").status, 200);  // the daemon is unharmed
}

TEST(Riserd, AFullQueueAnswers503WithRetryAfter) {
  DaemonProcess daemon(fresh_directory("queue"), {"--workers", "1", "--queue-limit", "1"});
  const std::string running = submit(daemon.port(), short_run(1.0));
  ASSERT_EQ(wait_for_state(daemon.port(), running, "running"), "running");
  const std::string waiting = submit(daemon.port(), short_run(1.0));
  const HttpReply refused = http(daemon.port(), "POST", "/api/v1/runs", short_run(1.0));
  EXPECT_EQ(refused.status, 503);
  EXPECT_FALSE(refused.header("Retry-After").empty());
  EXPECT_EQ(Json::parse(refused.body)["type"], "/problems/queue-full");
  EXPECT_EQ(http(daemon.port(), "POST", "/api/v1/runs/" + waiting + "/cancel").status, 202);
  EXPECT_EQ(http(daemon.port(), "POST", "/api/v1/runs", short_run(0.001)).status, 201);
  EXPECT_NE(http(daemon.port(), "GET", "/metrics").body.find("riser_queue_depth 1"),
            std::string::npos);
}

// What a command prints on stdout and stderr, and its exit status.
std::pair<int, std::string> command_output(const std::string& command) {
  std::string output;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return {-1, "cannot run " + command};
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
    output.append(buffer, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

TEST(Riserd, MetricsAreTextThatPrometheusAcceptsWithoutALintWarning) {
  // promtool (Debian's prometheus package, installed by scripts/deps) parses the exposition
  // format and lints it (names, suffixes, HELP and TYPE): after a run, a failure, a 404 and a 503,
  // so that every family has samples.
  const fs::path data = fresh_directory("promtool");
  DaemonProcess daemon(data, {"--workers", "1", "--queue-limit", "1"});
  const std::string done = submit(daemon.port(), short_run(0.002));
  ASSERT_EQ(wait_for_state(daemon.port(), done, "succeeded"), "succeeded");
  EXPECT_EQ(http(daemon.port(), "GET", "/api/v1/runs/run-999999").status, 404);
  const std::string running = submit(daemon.port(), short_run(1.0));
  ASSERT_EQ(wait_for_state(daemon.port(), running, "running"), "running");
  submit(daemon.port(), short_run(1.0));
  EXPECT_EQ(http(daemon.port(), "POST", "/api/v1/runs", short_run(1.0)).status, 503);
  const HttpReply metrics = http(daemon.port(), "GET", "/metrics");
  ASSERT_EQ(metrics.status, 200);
  EXPECT_EQ(metrics.header("Content-Type").substr(0, 10), "text/plain");
  const fs::path file = data / "metrics.txt";
  std::ofstream(file) << metrics.body;
  const auto [status, output] = command_output("promtool check metrics < " + file.string());
  EXPECT_EQ(status, 0) << output;
  EXPECT_EQ(output, "") << "promtool's lint findings";
  EXPECT_NE(metrics.body.find("riser_runs{state=\"running\"} 1"), std::string::npos);
}

TEST(Riserd, AnIdempotencyKeyMakesARetrySafe) {
  DaemonProcess daemon(fresh_directory("idempotent"), {"--workers", "1"});
  const std::map<std::string, std::string> headers = {{"Content-Type", "application/json"},
                                                      {"Idempotency-Key", "retry-1"}};
  const HttpReply first = http(daemon.port(), "POST", "/api/v1/runs", short_run(0.001), headers);
  const HttpReply again = http(daemon.port(), "POST", "/api/v1/runs", short_run(0.001), headers);
  ASSERT_EQ(first.status, 201);
  ASSERT_EQ(again.status, 201);
  EXPECT_EQ(again.header("Location"), first.header("Location"));
  EXPECT_EQ(again.header("Idempotent-Replayed"), "true");
  EXPECT_EQ(http(daemon.port(), "POST", "/api/v1/runs", short_run(0.002), headers).status, 422);
  EXPECT_EQ(Json::parse(http(daemon.port(), "GET", "/api/v1/runs").body)["runs"].size(), 1u);
}

TEST(Riserd, BeyondLoopbackEveryMutatingRequestNeedsTheToken) {
  const auto [code, message] =
      riserd_refusal({"--listen", "0.0.0.0:0", "--data", fresh_directory("open").string()});
  EXPECT_EQ(code, 2);
  EXPECT_NE(message.find("token"), std::string::npos) << message;
  const std::string token = "a-token-of-enough-length";
  DaemonProcess daemon(fresh_directory("token"), {"--listen", "0.0.0.0:0", "--token", token});
  EXPECT_EQ(http(daemon.port(), "POST", "/api/v1/runs", short_run(0.001)).status, 401);
  EXPECT_EQ(http(daemon.port(), "GET", "/api/v1/runs").status, 200);
  EXPECT_EQ(http(daemon.port(), "POST", "/api/v1/runs", short_run(0.001),
                 {{"Content-Type", "application/json"}, {"Authorization", "Bearer " + token}})
                .status,
            201);
}

TEST(Riserd, SigtermCheckpointsAndTheNextStartResumes) {
  const fs::path data = fresh_directory("sigterm");
  std::string id;
  {
    DaemonProcess daemon(data, {"--workers", "1"});
    id = submit(daemon.port(), short_run(0.004));
    ASSERT_EQ(wait_for_state(daemon.port(), id, "running"), "running");
    EXPECT_EQ(daemon.stop(SIGTERM), 0);
  }
  EXPECT_TRUE(fs::exists(data / "runs" / id / "checkpoint.bin"));
  DaemonProcess restarted(data, {"--workers", "1"});
  EXPECT_EQ(wait_for_state(restarted.port(), id, "succeeded"), "succeeded");
  EXPECT_EQ(Json::parse(http(restarted.port(), "GET", "/healthz").body)["recovered_at_start"], 1);
}

}  // namespace
}  // namespace riser::test
