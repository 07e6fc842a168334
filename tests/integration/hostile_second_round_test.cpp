// riserd against the second hostile-input campaign (loopback only), each finding sent to a real
// riserd as it was found: studies stored whole or not at all (a kill in the middle of the POST,
// a registry that refuses the write as a full disk does), pointer indices and seeds that
// overflow, a page of another site steering the daemon, files that are links out of the run,
// handshake details, slow request bodies, the owner's view, the registry failing under /readyz.
// Every loop is bounded in count and time.

#include <signal.h>
#include <sqlite3.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <atomic>
#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "tests/support/daemon_client.hpp"
#include "tests/support/temp_dir.hpp"

namespace riser::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const std::map<std::string, std::string> kJson = {{"Content-Type", "application/json"}};

// A study of `members` members x `seeds` seeds of a run too short to matter.
std::string study(int members, int seeds, std::int64_t first_seed = 1) {
  Json list = Json::array();
  for (int m = 0; m < members; ++m)
    list.push_back(
        {{"name", "m" + std::to_string(m)},
         {"patch", {{"collisions", {{"particle_particle", {{"restitution", 0.5 + 0.001 * m}}}}}}}});
  return Json{{"name", "hostile"},
              {"base", {{"preset", "inelastic"}, {"overrides", {{"time", {{"end_s", 0.0005}}}}}}},
              {"members", list},
              {"seeds", seeds},
              {"first_seed", first_seed}}
      .dump();
}

// Runs `sql` on the daemon's registry through a connection of the test's own.
void registry_sql(const fs::path& data, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open((data / "registry.sqlite").c_str(), &db), SQLITE_OK);
  sqlite3_busy_timeout(db, 5000);
  char* message = nullptr;
  const int status = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &message);
  EXPECT_EQ(status, SQLITE_OK) << (message != nullptr ? message : "");
  sqlite3_free(message);
  sqlite3_close(db);
}

// Submits a run of ten steps and waits for it to succeed; its id.
std::string succeeded_run(unsigned short port) {
  const HttpReply run =
      http(port, "POST", "/api/v1/runs",
           R"({"preset": "inelastic", "overrides": {"time": {"end_s": 0.0005}}})");
  const std::string id = Json::parse(run.body).value("id", "");
  EXPECT_EQ(wait_for_state(port, id, "succeeded"), "succeeded") << run.body;
  return id;
}

constexpr const char* kFullDisk =
    "CREATE TRIGGER full_disk_runs BEFORE INSERT ON runs BEGIN "
    "SELECT RAISE(ABORT, 'database or disk is full'); END; "
    "CREATE TRIGGER full_disk_delete BEFORE DELETE ON runs BEGIN "
    "SELECT RAISE(ABORT, 'database or disk is full'); END; "
    "CREATE TRIGGER full_disk_probe BEFORE INSERT ON probe BEGIN "
    "SELECT RAISE(ABORT, 'database or disk is full'); END";
constexpr const char* kDiskFreed =
    "DROP TRIGGER full_disk_runs; DROP TRIGGER full_disk_delete; DROP TRIGGER full_disk_probe";

TEST(HostileSecondRound, AKillWhileAStudyIsStoredLeavesAllOfItOrNone) {
  // Finding 1: killed 0.05-0.5 s into the POST of 3 x 100, a restart replayed 11, 59 or 154
  // runs as the whole study. Here the kill comes at the 40th write to the registry's journal
  // (seen through inotify): the old riserd had by then committed the study's row and some of its
  // runs, one commit each; now it falls inside the one transaction, or after it.
  const fs::path data = fresh_directory("study_kill");
  const std::string body = study(3, 100);
  const std::map<std::string, std::string> keyed = {{"Content-Type", "application/json"},
                                                    {"Idempotency-Key", "study-kill-1"}};
  {
    DaemonProcess daemon(data, {"--workers", "1"});
    ASSERT_TRUE(kill_at_event(daemon, data / "registry.sqlite-wal", IN_MODIFY, 40, [&] {
      http(daemon.port(), "POST", "/api/v1/studies", body, keyed);
    })) << "the study was never written";
  }
  DaemonProcess restarted(data, {"--workers", "1"});
  const Json studies = Json::parse(http(restarted.port(), "GET", "/api/v1/studies").body);
  ASSERT_LE(studies["studies"].size(), 1u);
  if (!studies["studies"].empty()) {
    EXPECT_EQ(studies["studies"][0]["run_count"], 300);
  }
  const std::size_t runs_stored =
      Json::parse(http(restarted.port(), "GET", "/api/v1/runs?limit=1000").body)["runs"].size();
  EXPECT_TRUE(runs_stored == 0 || runs_stored == 300) << runs_stored << " runs of 300 stored";
  RecordProperty("runs_stored_before_the_kill", static_cast<int>(runs_stored));
  const HttpReply retried = http(restarted.port(), "POST", "/api/v1/studies", body, keyed);
  ASSERT_EQ(retried.status, 201) << retried.body;
  EXPECT_EQ(Json::parse(retried.body)["run_count"], 300);
  EXPECT_EQ(
      http(restarted.port(), "POST",
           "/api/v1/studies/" + Json::parse(retried.body)["id"].get<std::string>() + "/cancel")
          .status,
      202);
}

TEST(HostileSecondRound, AStudyTheRegistryCannotStoreLeavesNothingAndReadinessSaysSo) {
  // Findings 2 and 10: on a full disk a refused study left 8 runs that computed, a DELETE was a
  // 500, and /readyz said 200. The registry here refuses every insert and delete as SQLite does
  // on a full disk ("database or disk is full").
  const fs::path data = fresh_directory("study_full");
  DaemonProcess daemon(data, {"--workers", "1", "--min-free-mb", "0"});
  const HttpReply run =
      http(daemon.port(), "POST", "/api/v1/runs",
           R"({"preset": "inelastic", "overrides": {"time": {"end_s": 0.0005}}})");
  ASSERT_EQ(run.status, 201);
  const std::string run_id = Json::parse(run.body)["id"];
  ASSERT_EQ(wait_for_state(daemon.port(), run_id, "succeeded"), "succeeded");
  registry_sql(data, "CREATE TABLE IF NOT EXISTS probe (id INTEGER PRIMARY KEY, written INTEGER)");
  registry_sql(data, kFullDisk);
  const std::map<std::string, std::string> keyed = {{"Content-Type", "application/json"},
                                                    {"Idempotency-Key", "full-1"}};
  const HttpReply refused = http(daemon.port(), "POST", "/api/v1/studies", study(3, 100), keyed);
  EXPECT_EQ(refused.status, 503) << refused.body;
  EXPECT_NE(refused.body.find("registry-unavailable"), std::string::npos);
  EXPECT_EQ(Json::parse(http(daemon.port(), "GET", "/api/v1/runs").body)["runs"].size(), 1u)
      << "no run of the refused study exists, or computes";
  EXPECT_TRUE(Json::parse(http(daemon.port(), "GET", "/api/v1/studies").body)["studies"].empty());
  const HttpReply deleted = http(daemon.port(), "DELETE", "/api/v1/runs/" + run_id);
  EXPECT_EQ(deleted.status, 503) << deleted.body;
  EXPECT_EQ(http(daemon.port(), "GET", "/api/v1/runs/" + run_id).status, 200)
      << "a delete the registry did not take changes nothing";
  EXPECT_EQ(http(daemon.port(), "GET", "/readyz").status, 503);
  const Json health = Json::parse(http(daemon.port(), "GET", "/healthz").body);
  EXPECT_EQ(health["status"], "degraded");
  EXPECT_FALSE(health["storage"]["registry_writable"].get<bool>());

  registry_sql(data, kDiskFreed);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (http(daemon.port(), "GET", "/readyz").status != 200 &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(http(daemon.port(), "GET", "/readyz").status, 200) << "ready again once space is free";
  const HttpReply retried = http(daemon.port(), "POST", "/api/v1/studies", study(3, 100), keyed);
  ASSERT_EQ(retried.status, 201) << retried.body;
  EXPECT_EQ(retried.header("idempotent-replayed"), "") << "the refused study was never stored";
  EXPECT_EQ(Json::parse(retried.body)["id"], "study-000001") << "and took no id";
  EXPECT_EQ(Json::parse(retried.body)["run_count"], 300);
  EXPECT_EQ(http(daemon.port(), "POST", "/api/v1/studies/study-000001/cancel").status, 202);
}

TEST(HostileSecondRound, PointerIndicesAndSeedsThatOverflowAre422s) {
  // Findings 3 and 4: a 500 (and SIGABRT in riser study), and a run with seed -2^63.
  DaemonProcess daemon(fresh_directory("study_overflow"));
  const HttpReply pointer = http(daemon.port(), "POST", "/api/v1/studies",
                                 R"({"name": "x", "base": {"preset": "inelastic"},
      "axes": [{"pointer": "/species/99999999999999999999", "values": [1]}]})");
  EXPECT_EQ(pointer.status, 422) << pointer.body;
  EXPECT_NE(pointer.body.find("/axes/0/pointer"), std::string::npos) << pointer.body;
  const HttpReply seeds =
      http(daemon.port(), "POST", "/api/v1/studies", study(1, 3, 9223372036854775807));
  EXPECT_EQ(seeds.status, 422) << seeds.body;
  EXPECT_NE(seeds.body.find("/first_seed"), std::string::npos) << seeds.body;
  EXPECT_TRUE(Json::parse(http(daemon.port(), "GET", "/api/v1/runs").body)["runs"].empty());
}

TEST(HostileSecondRound, ABigStudyDoesNotStallTheDaemon) {
  // Finding 5: 990 runs took 3.4 s to post and /healthz waited up to 3.3 s behind them, one
  // fsync'd insert per run under the run lock. Now one transaction, outside that lock.
  DaemonProcess daemon(fresh_directory("study_big"), {"--workers", "1"});
  std::atomic<bool> posted = false;
  double worst_s = 0.0;
  std::thread health([&] {
    for (int k = 0; k < 2000 && !posted; ++k) {
      const auto start = std::chrono::steady_clock::now();
      EXPECT_EQ(http(daemon.port(), "GET", "/healthz").status, 200);
      worst_s = std::max(
          worst_s, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
  });
  const auto start = std::chrono::steady_clock::now();
  const HttpReply reply = http(daemon.port(), "POST", "/api/v1/studies", study(10, 99));
  const double post_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  posted = true;
  health.join();
  ASSERT_EQ(reply.status, 201) << reply.body;
  EXPECT_EQ(Json::parse(reply.body)["run_count"], 990);
  // Before, /healthz waited through nearly the whole post (0.31 s of 0.36 here); now only the
  // moment the runs are made, without their JSON, is under the lock it takes.
  EXPECT_LT(worst_s, std::max(0.1, 0.5 * post_s)) << "/healthz waited behind the study";
  RecordProperty("post_ms", static_cast<int>(post_s * 1e3));
  RecordProperty("worst_healthz_ms", static_cast<int>(worst_s * 1e3));
  EXPECT_EQ(http(daemon.port(), "POST", "/api/v1/studies/study-000001/cancel").status, 202);
}

TEST(HostileSecondRound, APageOfAnotherSiteCannotSteerTheDaemon) {
  // Finding 7: a cross-origin form POST cancelled a run; Host: attacker.example was accepted.
  DaemonProcess daemon(fresh_directory("origin"), {"--workers", "1"});
  const HttpReply run = http(daemon.port(), "POST", "/api/v1/runs",
                             R"({"preset": "inelastic", "overrides": {"time": {"end_s": 5}}})");
  ASSERT_EQ(run.status, 201);
  const std::string id = Json::parse(run.body)["id"];
  const std::string cancel = "/api/v1/runs/" + id + "/cancel";
  const HttpReply form = http(daemon.port(), "POST", cancel, "x=1",
                              {{"Origin", "http://attacker.example"},
                               {"Content-Type", "application/x-www-form-urlencoded"}});
  EXPECT_EQ(form.status, 403) << form.body;
  EXPECT_EQ(http(daemon.port(), "POST", cancel, "x=1",
                 {{"Content-Type", "application/x-www-form-urlencoded"}})
                .status,
            415)
      << "a form body without an Origin (an old browser) is refused by its type";
  EXPECT_EQ(http(daemon.port(), "POST", cancel, "", {{"Origin", "null"}}).status, 403);
  EXPECT_EQ(http(daemon.port(), "POST", cancel, "", {{"Sec-Fetch-Site", "cross-site"}}).status,
            403);
  const std::string submission = R"({"preset": "inelastic"})";
  const std::string rebinding =
      "POST /api/v1/runs HTTP/1.1\r\nHost: attacker.example:8080\r\nContent-Type: "
      "application/json\r\nContent-Length: " +
      std::to_string(submission.size()) + "\r\nConnection: close\r\n\r\n" + submission;
  const std::string rebound = raw_http(daemon.port(), rebinding);
  EXPECT_TRUE(rebound.starts_with("HTTP/1.1 403")) << rebound;
  EXPECT_NE(rebound.find("host-not-allowed"), std::string::npos);
  EXPECT_THROW(StreamClient(daemon.port(), "/api/v1/runs/" + id + "/stream", 0,
                            {{"Origin", "http://attacker.example"}}),
               std::exception)
      << "a page may not open the stream of another origin";
  EXPECT_EQ(
      Json::parse(http(daemon.port(), "GET", "/api/v1/runs/" + id).body)["state"] == "cancelled",
      false);
  // The test's client sends "Host: 127.0.0.1"; a browser on riserd's own page sends the same
  // host and port in both.
  EXPECT_EQ(http(daemon.port(), "POST", cancel, "", {{"Origin", "http://127.0.0.1"}}).status, 202)
      << "riserd's own viewer may";
}

TEST(HostileSecondRound, ALinkInARunDirectoryIsNotServed) {
  // Finding 9: snapshots/snap_999999.h5 -> /etc/passwd answered 200 with its contents.
  const fs::path data = fresh_directory("links");
  DaemonProcess daemon(data, {"--workers", "1"});
  const std::string id = succeeded_run(daemon.port());
  const fs::path directory = data / "runs" / id;
  fs::create_symlink("/etc/passwd", directory / "snapshots" / "snap_999999.h5");
  const HttpReply linked =
      http(daemon.port(), "GET", "/api/v1/runs/" + id + "/snapshots/snap_999999.h5");
  EXPECT_EQ(linked.status, 404);
  EXPECT_EQ(linked.body.find("root:"), std::string::npos);
  EXPECT_EQ(http(daemon.port(), "GET", "/api/v1/runs/" + id + "/snapshots").body.find("999999"),
            std::string::npos)
      << "nor listed";
  fs::remove(directory / "results.json");
  fs::create_symlink("/etc/passwd", directory / "results.json");
  EXPECT_EQ(http(daemon.port(), "GET", "/api/v1/runs/" + id + "/results.json").status, 404);
  fs::rename(directory / "series.csv", directory / "series.kept");
  fs::create_symlink("/etc/passwd", directory / "series.csv");
  EXPECT_EQ(http(daemon.port(), "GET", "/api/v1/runs/" + id + "/series").status, 404);
}

TEST(HostileSecondRound, HandshakeDetailsAndASecondDelete) {
  // Finding 11: a one-letter Sec-WebSocket-Key was upgraded, close code 5000 echoed, and two
  // DELETEs of one run both answered 204.
  const fs::path data = fresh_directory("details");
  DaemonProcess daemon(data, {"--workers", "1"});
  const std::string id = succeeded_run(daemon.port());
  for (const char* key : {"a", "dGhlIHNhbXBsZSBub25jZQ=", "dGhlIHNhbXBsZSBub25jZR==",
                          "dGhlIHNhbXBsZSBub25j!Q==", "dGhlIHNhbXBsZSBub25jZQ==AA"}) {
    const std::string reply =
        raw_http(daemon.port(), "GET /api/v1/runs/" + id +
                                    "/stream HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\n"
                                    "Connection: Upgrade\r\nSec-WebSocket-Key: " +
                                    key + "\r\nSec-WebSocket-Version: 13\r\n\r\n");
    EXPECT_TRUE(reply.starts_with("HTTP/1.1 400")) << key << ": " << reply.substr(0, 40);
    EXPECT_NE(reply.find("sec-websocket-key"), std::string::npos) << key;
  }
  StreamClient viewer(daemon.port(), "/api/v1/runs/" + id + "/stream");
  ASSERT_TRUE(viewer.read());
  const std::optional<int> answered = viewer.close_with(5000);
  EXPECT_NE(answered.value_or(0), 5000) << "close code 5000 is not one RFC 6455 defines";
  StreamClient polite(daemon.port(), "/api/v1/runs/" + id + "/stream");
  ASSERT_TRUE(polite.read());
  EXPECT_EQ(polite.close_with(4000).value_or(0), 4000) << "a private-use code is echoed";

  // Both DELETEs sent at once; one removes the run, the other finds it gone.
  for (int k = 0; k < 2000; ++k)
    std::ofstream(data / "runs" / id / "snapshots" / ("filler_" + std::to_string(k))) << k;
  int first = 0, second = 0;
  std::thread other([&] { second = http(daemon.port(), "DELETE", "/api/v1/runs/" + id).status; });
  first = http(daemon.port(), "DELETE", "/api/v1/runs/" + id).status;
  other.join();
  EXPECT_EQ(std::min(first, second), 204);
  EXPECT_EQ(std::max(first, second), 404);
  EXPECT_EQ(
      Json::parse(
          http(daemon.port(), "GET", "/healthz").body)["orphaned_directories_removed_by_delete"],
      0)
      << "the second delete found no orphan";
}

TEST(HostileSecondRound, SlowBodiesDoNotLockEveryoneOut) {
  // Finding 6: 192 connections sending a declared 100 000-byte body a byte at a time got every
  // /healthz a 503 too-many-connections: they were not among the connections that make room.
  DaemonProcess daemon(fresh_directory("slow_bodies"), {"--max-connections", "64"});
  boost::asio::io_context io;
  std::vector<boost::asio::ip::tcp::socket> slow;
  const boost::asio::ip::tcp::endpoint endpoint(boost::asio::ip::make_address("127.0.0.1"),
                                                daemon.port());
  const std::string head =
      "POST /api/v1/runs HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
      "Content-Length: 100000\r\n\r\n{";
  for (int k = 0; k < 192; ++k) {
    slow.emplace_back(io);
    slow.back().connect(endpoint);
    boost::asio::write(slow.back(), boost::asio::buffer(head));
  }
  int answered = 0;
  for (int round = 0; round < 10; ++round) {
    for (auto& socket : slow) {
      boost::system::error_code ignored;
      boost::asio::write(socket, boost::asio::buffer(" ", 1), ignored);
    }
    answered += http(daemon.port(), "GET", "/healthz").status == 200 ? 1 : 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_EQ(answered, 10) << "slow bodies held every connection";
}

TEST(HostileSecondRound, TheTokenHolderAlwaysGetsAView) {
  // Finding 8: sixteen anonymous viewers locked the owner out even with --token.
  const std::string token = "0123456789abcdef0123";
  DaemonProcess daemon(fresh_directory("owner"),
                       {"--workers", "1", "--viewers-per-run", "2", "--token", token});
  const std::map<std::string, std::string> bearer = {{"Content-Type", "application/json"},
                                                     {"Authorization", "Bearer " + token}};
  const HttpReply run =
      http(daemon.port(), "POST", "/api/v1/runs",
           R"({"preset": "inelastic", "overrides": {"time": {"end_s": 5}}})", bearer);
  ASSERT_EQ(run.status, 201);
  const std::string target =
      "/api/v1/runs/" + Json::parse(run.body)["id"].get<std::string>() + "/stream";
  StreamClient first(daemon.port(), target), second(daemon.port(), target);
  ASSERT_TRUE(first.read());
  ASSERT_TRUE(second.read());
  EXPECT_ANY_THROW(StreamClient third(daemon.port(), target));
  StreamClient owner(daemon.port(), target, 0, {{"Authorization", "Bearer " + token}});
  EXPECT_TRUE(owner.read()) << "the owner's view is not one of the anonymous slots";
  EXPECT_ANY_THROW(
      StreamClient(daemon.port(), target, 0, {{"Authorization", "Bearer wrong-token-0000"}}));
  EXPECT_EQ(http(daemon.port(), "POST", target.substr(0, target.size() - 7) + "/cancel", "", bearer)
                .status,
            202);
}

}  // namespace
}  // namespace riser::test
