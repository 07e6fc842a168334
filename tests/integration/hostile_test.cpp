// riserd against hostile input on loopback: every request that once ended the process, desynced
// a connection or cost quadratic time is answered with its status and a problem document, and
// the daemon goes on answering. Every loop here is bounded in count and time.

#include <sys/resource.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "tests/support/daemon_client.hpp"
#include "tests/support/temp_dir.hpp"

namespace riser::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const std::map<std::string, std::string> kJson = {{"Content-Type", "application/json"}};

void expect_alive(unsigned short port) {
  EXPECT_EQ(http(port, "GET", "/healthz").status, 200) << "the daemon stopped answering";
}

// The status code of a raw reply ("HTTP/1.1 400 ..."), 0 if there is none.
int status_of(const std::string& reply) {
  return reply.starts_with("HTTP/1.1 ") && reply.size() >= 12 ? std::stoi(reply.substr(9, 3)) : 0;
}

// User and system CPU seconds the process has used so far.
double cpu_seconds(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  std::istringstream fields(text.substr(text.rfind(')') + 2));
  std::string field;
  double ticks = 0.0;
  for (int k = 3; k <= 15 && fields >> field; ++k) {
    if (k == 14 || k == 15) ticks += std::stod(field);
  }
  return ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

// The value of a metric without labels, from /metrics; -1 when it is not there.
long metric(unsigned short port, const std::string& name) {
  const std::string text = http(port, "GET", "/metrics").body;
  const std::size_t at = text.find("\n" + name + " ");
  return at == std::string::npos ? -1 : std::stol(text.substr(at + name.size() + 2));
}

std::string nested_overrides(int depth) {
  std::string body = R"({"preset": "inelastic", "overrides": {"x": )";
  for (int k = 0; k < depth; ++k)
    body += R"({"a": )";
  body += "1";
  body += std::string(static_cast<std::size_t>(depth), '}');
  return body + "}}";
}

TEST(Hostile, BytesThatAreNotUtf8InAPathAreA400AndNeverAnAbort) {
  DaemonProcess daemon(fresh_directory("utf8"));
  // Once: terminate() in the WebSocket upgrade, 500 with the exception text in ordinary GETs.
  const std::string upgrade =
      "GET /api/v1/runs/%FF/stream HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\n"
      "Connection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
      "Sec-WebSocket-Version: 13\r\n\r\n";
  EXPECT_EQ(status_of(raw_http(daemon.port(), upgrade)), 400);
  expect_alive(daemon.port());
  for (const std::string target : {"/api/v1/presets/%21%E9%28", "/api/v1/runs/%90%AD%AE/series",
                                   "/%CA%AE%FF", "/a?q=%C0%80", "/api/v1/runs/%ED%A0%80"}) {
    const HttpReply reply = http(daemon.port(), "GET", target);
    EXPECT_EQ(reply.status, 400) << target << ": " << reply.body;
    EXPECT_EQ(reply.header("Content-Type"), "application/problem+json") << target;
    EXPECT_NE(reply.body.find("UTF-8"), std::string::npos) << reply.body;
  }
  EXPECT_EQ(http(daemon.port(), "GET", "/api/v1/presets/%C3%A9").status, 404);  // valid: é
  expect_alive(daemon.port());
}

TEST(Hostile, DeeplyNestedBodiesAreRefusedBeforeParsingAndCheaply) {
  DaemonProcess daemon(fresh_directory("nesting"));
  // Once: SIGSEGV at 100 000 levels; 4.4 s and 1.7 GB at 15 000.
  for (const int depth : {100000, 15000, 40}) {
    const auto start = std::chrono::steady_clock::now();
    const HttpReply reply =
        http(daemon.port(), "POST", "/api/v1/runs", nested_overrides(depth), kJson);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(reply.status, 422) << depth << ": " << reply.body;
    EXPECT_NE(reply.body.find("at most 32"), std::string::npos) << reply.body;
    EXPECT_LT(seconds, 1.0) << depth;
  }
  // Within the bound the merge patch runs and the case reader names the unknown member.
  const HttpReply shallow =
      http(daemon.port(), "POST", "/api/v1/runs", nested_overrides(20), kJson);
  EXPECT_EQ(shallow.status, 422) << shallow.body;
  EXPECT_EQ(Json::parse(shallow.body)["errors"][0]["pointer"], "/overrides/x");
  expect_alive(daemon.port());
}

TEST(Hostile, ANumberBeyondDoubleRangeIsMalformedJsonNotA500) {
  DaemonProcess daemon(fresh_directory("range"));
  const HttpReply reply =
      http(daemon.port(), "POST", "/api/v1/runs",
           R"({"preset": "inelastic", "overrides": {"time": {"end_s": 1e400}}})", kJson);
  EXPECT_EQ(reply.status, 400) << reply.body;
  EXPECT_EQ(Json::parse(reply.body)["type"], "/problems/malformed-json");
}

TEST(Hostile, OnlyApplicationJsonIsTakenAsJson) {
  DaemonProcess daemon(fresh_directory("media"));
  const std::string body = R"({"preset": "inelastic", "overrides": {"time": {"end_s": -1}}})";
  for (const std::string type : {"application/jsonx", "application/json-seq", "text/json"}) {
    EXPECT_EQ(http(daemon.port(), "POST", "/api/v1/runs", body, {{"Content-Type", type}}).status,
              415)
        << type;
  }
  for (const std::string type : {"application/json", "Application/JSON; charset=utf-8"}) {
    EXPECT_EQ(http(daemon.port(), "POST", "/api/v1/runs", body, {{"Content-Type", type}}).status,
              422)
        << type;  // parsed, then refused for its end time
  }
}

TEST(Hostile, TransferEncodingOtherThanChunkedIsRefusedAndNothingIsSmuggled) {
  DaemonProcess daemon(fresh_directory("smuggle"));
  const std::string smuggled = "DELETE /api/v1/runs/run-1 HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
  for (const std::string coding : {"identity", "gzip", "foo", "chunked, identity"}) {
    const std::string reply = raw_http(
        daemon.port(),
        "POST /api/v1/runs HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
        "Transfer-Encoding: " +
            coding + "\r\nContent-Length: " + std::to_string(smuggled.size()) + "\r\n\r\n" +
            smuggled);
    EXPECT_EQ(status_of(reply), 400) << coding << ": " << reply;
    // One response, then the close: the body was never read as a request.
    EXPECT_EQ(reply.find("HTTP/1.1", 1), std::string::npos) << coding << ": " << reply;
  }
  const std::string gzip = raw_http(daemon.port(),
                                    "POST /api/v1/runs HTTP/1.1\r\nHost: 127.0.0.1\r\n"
                                    "Transfer-Encoding: gzip, chunked\r\n\r\n0\r\n\r\n");
  EXPECT_EQ(status_of(gzip), 501) << gzip;
  EXPECT_NE(gzip.find("application/problem+json"), std::string::npos);
  expect_alive(daemon.port());
}

TEST(Hostile, WebSocketHandshakeErrorsAreProblemDocuments) {
  DaemonProcess daemon(fresh_directory("handshake"));
  const std::string head =
      "GET /api/v1/runs/run-1/stream HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\n"
      "Connection: Upgrade\r\n";
  const std::string empty_key =
      raw_http(daemon.port(), head + "Sec-WebSocket-Key: \r\nSec-WebSocket-Version: 13\r\n\r\n");
  EXPECT_EQ(status_of(empty_key), 400) << empty_key;
  EXPECT_NE(empty_key.find("application/problem+json"), std::string::npos) << empty_key;
  const std::string old_version = raw_http(
      daemon.port(),
      head + "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 8\r\n\r\n");
  EXPECT_EQ(status_of(old_version), 426) << old_version;
  EXPECT_NE(old_version.find("Sec-WebSocket-Version: 13"), std::string::npos) << old_version;
  EXPECT_NE(old_version.find("application/problem+json"), std::string::npos) << old_version;
}

TEST(Hostile, AViewerMessageOfAnyShapeGetsAnErrorReply) {
  DaemonProcess daemon(fresh_directory("viewer"), {"--workers", "1"});
  const HttpReply created =
      http(daemon.port(), "POST", "/api/v1/runs",
           R"({"preset": "inelastic", "overrides": {"time": {"end_s": 0.01}}})", kJson);
  ASSERT_EQ(created.status, 201) << created.body;
  const std::string id = Json::parse(created.body)["id"];
  StreamClient viewer(daemon.port(), "/api/v1/runs/" + id + "/stream");
  ASSERT_TRUE(viewer.read());  // hello
  // Once: type_error.302 and terminate() for each of these.
  for (const std::string message : {R"({"type": 1})", R"({"type": null})", R"({"type": true})",
                                    R"({"type": []})", R"({"type": {}})", "[]", "not json"}) {
    viewer.send_text(message);
    std::optional<StreamClient::Message> reply;
    for (int k = 0; k < 100; ++k) {  // frames and status messages may come first
      reply = viewer.read();
      if (!reply || (!reply->binary && reply->data.find("\"error\"") != std::string::npos)) break;
    }
    ASSERT_TRUE(reply) << message;
    EXPECT_NE(reply->data.find("\"pointer\":\"/type\""), std::string::npos)
        << message << ": " << reply->data;
  }
  expect_alive(daemon.port());
}

TEST(Hostile, AViewerThatSendsButNeverReadsIsClosedAndItsQueueStaysBounded) {
  DaemonProcess daemon(fresh_directory("flood"), {"--workers", "1"});
  const HttpReply created =
      http(daemon.port(), "POST", "/api/v1/runs",
           R"({"preset": "inelastic", "overrides": {"time": {"end_s": 0.01}}})", kJson);
  ASSERT_EQ(created.status, 201);
  const std::string id = Json::parse(created.body)["id"];
  ASSERT_EQ(wait_for_state(daemon.port(), id, "succeeded"), "succeeded");
  {
    StreamClient viewer(daemon.port(), "/api/v1/runs/" + id + "/stream", 4096);
    // Each 10-byte message queues a reply of about 100 bytes; 30 000 of them (3 MB) are more
    // than the socket buffers between the two hold (about 1 MB), so the replies back up while
    // the viewer sends. What the daemon no longer reads after closing (at most the 300 kB sent)
    // fits in the kernel's buffers, so the sends cannot block.
    for (int k = 0; k < 30000 && viewer.open(); ++k)
      viewer.send_text(R"({"type":1})");
    int messages = 0;
    while (viewer.read() && messages < 40000)
      ++messages;
    EXPECT_LT(messages, 30000);  // closed before every reply was written
  }
  const std::string metrics = http(daemon.port(), "GET", "/metrics").body;
  EXPECT_NE(metrics.find("riser_viewers_closed_for_flooding_total 1"), std::string::npos)
      << metrics;
  expect_alive(daemon.port());
}

std::vector<boost::asio::ip::tcp::socket> idle_connections(boost::asio::io_context& io,
                                                           unsigned short port, int count) {
  std::vector<boost::asio::ip::tcp::socket> sockets;
  const boost::asio::ip::tcp::endpoint endpoint(boost::asio::ip::make_address("127.0.0.1"), port);
  for (int k = 0; k < count; ++k) {
    sockets.emplace_back(io);
    sockets.back().connect(endpoint);  // the backlog takes what the daemon has not accepted
    if (k % 2 == 1) {                  // every other one a slowloris: half a request line
      const std::string_view half = "GET /healthz HT";
      boost::asio::write(sockets.back(), boost::asio::buffer(half.data(), half.size()));
    }
  }
  return sockets;
}

TEST(Hostile, AtTheConnectionLimitAnIdleConnectionMakesRoomAndOnlyBusyOnesRefuse) {
  DaemonProcess daemon(fresh_directory("connections"),
                       {"--max-connections", "20", "--viewers-per-run", "30", "--workers", "1"});
  boost::asio::io_context io;
  {
    const auto idle = idle_connections(io, daemon.port(), 20);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    const double cpu_before = cpu_seconds(daemon.pid());
    for (int k = 0; k < 30; ++k) {
      const auto start = std::chrono::steady_clock::now();
      EXPECT_EQ(http(daemon.port(), "GET", "/healthz").status, 200);
      EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
                1.0);
    }
    std::this_thread::sleep_for(std::chrono::seconds(1));
    EXPECT_LT(cpu_seconds(daemon.pid()) - cpu_before, 0.3);  // nothing spins
  }
  // Viewers are not idle: twenty of them fill the daemon, and a new connection gets a 503.
  const HttpReply created =
      http(daemon.port(), "POST", "/api/v1/runs",
           R"({"preset": "inelastic", "overrides": {"time": {"end_s": 0.002}}})", kJson);
  ASSERT_EQ(created.status, 201) << created.body;
  const std::string id = Json::parse(created.body)["id"];
  ASSERT_EQ(wait_for_state(daemon.port(), id, "succeeded"), "succeeded");
  // Until the idle ones and the requests above are gone: only the /metrics request is open. The
  // reading that says so is the one asserted: a second request could count the first one's
  // connection, whose session ends a moment after its reply has arrived.
  auto open = metric(daemon.port(), "riser_connections");
  for (int k = 0; k < 100 && open > 1; ++k, open = metric(daemon.port(), "riser_connections"))
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_EQ(open, 1);
  std::vector<std::unique_ptr<StreamClient>> viewers;
  for (int k = 0; k < 20; ++k) {
    // A connection that has just been answered may hold its place for a moment after the reply
    // has arrived (its session ends when the write completes), so a refused viewer tries again.
    for (int attempt = 0; attempt < 20 && viewers.size() == static_cast<std::size_t>(k);
         ++attempt) {
      try {
        viewers.push_back(
            std::make_unique<StreamClient>(daemon.port(), "/api/v1/runs/" + id + "/stream"));
      } catch (const std::exception&) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    }
  }
  ASSERT_EQ(viewers.size(), 20u);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  for (int k = 0; k < 10; ++k) {
    const std::string reply =
        raw_http(daemon.port(), "GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
    EXPECT_EQ(status_of(reply), 503) << reply;
    EXPECT_NE(reply.find("too-many-connections"), std::string::npos) << reply;
  }
  viewers.clear();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_GE(metric(daemon.port(), "riser_connections_refused_total"), 10);
  EXPECT_GE(metric(daemon.port(), "riser_idle_connections_closed_total"), 1);
}

// Runs `body` with a soft limit of `descriptors` open files, restored after.
template <typename Body>
void with_descriptor_limit(rlim_t descriptors, Body body) {
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_NOFILE, &saved), 0);
  rlimit low = saved;
  low.rlim_cur = descriptors;
  ASSERT_EQ(setrlimit(RLIMIT_NOFILE, &low), 0);
  try {
    body();
  } catch (...) {
    setrlimit(RLIMIT_NOFILE, &saved);
    throw;
  }
  ASSERT_EQ(setrlimit(RLIMIT_NOFILE, &saved), 0);
}

TEST(Hostile, MoreConnectionsThanTheDescriptorsAllowAreRefusedAtStart) {
  // Once a run failed ("series.csv: cannot append a record") when sockets took every
  // descriptor: the files of runs must never lose to connections.
  with_descriptor_limit(256, [] {
    const auto [code, message] = riserd_refusal({"--max-connections", "1000", "--workers", "2"});
    EXPECT_EQ(code, 2);
    EXPECT_NE(message.find("--max-connections: 1000"), std::string::npos) << message;
    EXPECT_NE(message.find("expected 1 to 160"), std::string::npos) << message;
    EXPECT_NE(message.find("ulimit -n"), std::string::npos) << message;
  });
}

TEST(Hostile, AtTheDescriptorLimitIdleConnectionsMakeRoomAndNothingSpins) {
  // The daemon inherits a limit of 128 descriptors, and holds as many connections as that
  // leaves beside its registry and one run's files. 150 idle and slowloris connections reach
  // it while they are held. The daemon closes the idle ones to make room, so a fresh request is
  // answered within a second, and its CPU stays idle.
  std::unique_ptr<DaemonProcess> daemon;
  with_descriptor_limit(128, [&] {
    daemon = std::make_unique<DaemonProcess>(fresh_directory("descriptors"),
                                             std::vector<std::string>{"--workers", "1"});
  });
  boost::asio::io_context io;
  const auto held = idle_connections(io, daemon->port(), 150);
  std::this_thread::sleep_for(std::chrono::seconds(1));
  const double cpu_before = cpu_seconds(daemon->pid());
  std::this_thread::sleep_for(std::chrono::seconds(2));
  EXPECT_LT(cpu_seconds(daemon->pid()) - cpu_before, 0.3);
  double worst_s = 0.0;
  for (int k = 0; k < 10; ++k) {
    const auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(http(daemon->port(), "GET", "/healthz").status, 200);
    const double latency_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(latency_s, 1.0);
    worst_s = std::max(worst_s, latency_s);
  }
  const long closed = metric(daemon->port(), "riser_idle_connections_closed_total");
  EXPECT_GT(closed, 50) << "the descriptors never ran out";
  RecordProperty("worst_healthz_latency_us", static_cast<int>(worst_s * 1e6));
  RecordProperty("idle_connections_closed", static_cast<int>(closed));
}

TEST(Hostile, RunDirectoriesAndRegistryRowsOutOfStepArePutRightAndReported) {
  // A directory without a row (what a kill in a DELETE leaves: tests/integration/crash_test.cpp)
  // is removed by a DELETE of its id; an id that is not a run id names no directory, whatever
  // it decodes to, and a directory not named as a run is left alone, at start too. A succeeded run
  // whose directory was removed outside riserd is failed at the next start, with the reason.
  const fs::path data = fresh_directory("out_of_step");
  const std::string body = R"({"preset": "inelastic", "overrides": {"time": {"end_s": 0.002}}})";
  std::string kept, lost;
  {
    DaemonProcess daemon(data, {"--workers", "1"});
    kept = Json::parse(http(daemon.port(), "POST", "/api/v1/runs", body, kJson).body)["id"];
    lost = Json::parse(http(daemon.port(), "POST", "/api/v1/runs", body, kJson).body)["id"];
    ASSERT_EQ(wait_for_state(daemon.port(), lost, "succeeded"), "succeeded");
    ASSERT_EQ(wait_for_state(daemon.port(), kept, "succeeded"), "succeeded");

    fs::create_directories(data / "runs" / "run-000077" / "snapshots");
    std::ofstream(data / "runs" / "run-000077" / "snapshots" / "snap_000001.h5") << "half-deleted";
    fs::create_directories(data / "runs" / "keep");
    for (const std::string target : {"/api/v1/runs/keep", "/api/v1/runs/..", "/api/v1/runs/%2E%2E",
                                     "/api/v1/runs/run-000077%2F..%2F..%2Fruns"})
      EXPECT_NE(http(daemon.port(), "DELETE", target).status, 204) << target;
    EXPECT_TRUE(fs::exists(data / "runs" / "keep"));
    EXPECT_TRUE(fs::exists(data / "registry.sqlite"));
    EXPECT_EQ(http(daemon.port(), "DELETE", "/api/v1/runs/run-000077").status, 204);
    EXPECT_FALSE(fs::exists(data / "runs" / "run-000077"));
    EXPECT_EQ(http(daemon.port(), "DELETE", "/api/v1/runs/run-000077").status, 404);
    const Json health = Json::parse(http(daemon.port(), "GET", "/healthz").body);
    EXPECT_EQ(health["orphaned_directories_removed_by_delete"], 1);
    daemon.stop(SIGTERM);
  }
  fs::remove_all(data / "runs" / lost);
  DaemonProcess daemon(data);
  const Json health = Json::parse(http(daemon.port(), "GET", "/healthz").body);
  EXPECT_EQ(health["runs_without_directory_at_start"], 1);
  EXPECT_EQ(health["orphaned_directories_removed_at_start"], 0);
  EXPECT_TRUE(fs::exists(data / "runs" / "keep")) << "not a run's: riserd leaves it alone";
  const Json run = Json::parse(http(daemon.port(), "GET", "/api/v1/runs/" + lost).body);
  EXPECT_EQ(run["state"], "failed");
  EXPECT_NE(run["reason"].get<std::string>().find("directory was gone"), std::string::npos);
  EXPECT_EQ(http(daemon.port(), "GET", "/api/v1/runs/" + kept + "/results.h5").status, 200);
}

}  // namespace
}  // namespace riser::test
