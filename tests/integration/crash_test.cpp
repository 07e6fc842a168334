// riserd survives kill -9 (docs/design.md section 3.6): a run killed mid-way with SIGKILL is
// resumed from its last checkpoint when the daemon starts again on the same data directory, and
// it ends bit for bit where an uninterrupted run of the same case ends. A kill in the middle of a
// DELETE leaves no run half there: the next start removes what the DELETE left and says so.

#include <signal.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sim/output/snapshot.hpp"
#include "tests/support/daemon_client.hpp"
#include "tests/support/temp_dir.hpp"

namespace riser::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

template <typename T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

TEST(Crash, AKilledRunResumesAndEndsAsAnUninterruptedOne) {
  const fs::path data = fresh_directory("data");
  const std::string body =
      Json{{"preset", "inelastic"},
           {"overrides",
            {{"time", {{"end_s", 0.008}}},
             {"output", {{"snapshot_interval_s", 0.002}, {"checkpoint_interval_s", 0.001}}}}}}
          .dump();
  std::string killed;
  {
    DaemonProcess daemon(data, {"--workers", "1"});
    const HttpReply reply = http(daemon.port(), "POST", "/api/v1/runs", body);
    ASSERT_EQ(reply.status, 201);
    killed = Json::parse(reply.body)["id"];
    const fs::path checkpoint = data / "runs" / killed / "checkpoint.bin";
    int steps = 0;
    while (steps < 50 || !fs::exists(checkpoint)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      steps = Json::parse(
          http(daemon.port(), "GET", "/api/v1/runs/" + killed).body)["progress"]["steps"];
      ASSERT_LT(steps, 160) << "the run ended before it could be killed";
    }
    EXPECT_EQ(daemon.stop(SIGKILL), 128 + SIGKILL);
  }
  DaemonProcess restarted(data, {"--workers", "1"});
  const Json health = Json::parse(http(restarted.port(), "GET", "/healthz").body);
  EXPECT_EQ(health["recovered_at_start"], 1);
  EXPECT_EQ(health["unrecoverable_at_start"], 0);
  ASSERT_EQ(wait_for_state(restarted.port(), killed, "succeeded"), "succeeded");
  const HttpReply reference = http(restarted.port(), "POST", "/api/v1/runs", body);
  const std::string straight = Json::parse(reference.body)["id"];
  ASSERT_EQ(wait_for_state(restarted.port(), straight, "succeeded"), "succeeded");

  const fs::path last = fs::path("snapshots") / "snap_000004.h5";
  const output::Snapshot a = output::read_snapshot(data / "runs" / killed / last);
  const output::Snapshot b = output::read_snapshot(data / "runs" / straight / last);
  EXPECT_EQ(a.step, 160);
  EXPECT_EQ(a.step, b.step);
  EXPECT_TRUE(same_bits(a.particles.id, b.particles.id));
  EXPECT_TRUE(same_bits(a.particles.x, b.particles.x));
  EXPECT_TRUE(same_bits(a.particles.y, b.particles.y));
  EXPECT_TRUE(same_bits(a.particles.vx, b.particles.vx));
  EXPECT_TRUE(same_bits(a.particles.spin, b.particles.spin));
  ASSERT_EQ(a.fields.size(), b.fields.size());
  for (std::size_t k = 0; k < a.fields.size(); ++k)
    EXPECT_TRUE(same_bits(a.fields[k].values, b.fields[k].values)) << a.fields[k].name;
  const Json series_a = Json::parse(
      http(restarted.port(), "GET", "/api/v1/runs/" + killed + "/series?columns=fed_sand").body);
  const Json series_b = Json::parse(
      http(restarted.port(), "GET", "/api/v1/runs/" + straight + "/series?columns=fed_sand").body);
  EXPECT_EQ(series_a["columns"], series_b["columns"]);
}

std::size_t files_in(const fs::path& directory) {
  std::size_t count = 0;
  std::error_code error;
  for (auto entry = fs::recursive_directory_iterator(directory, error);
       !error && entry != fs::recursive_directory_iterator(); entry.increment(error))
    ++count;
  return count;
}

TEST(Crash, AKillDuringADeleteLeavesWhatTheNextStartRemovesAndReports) {
  // A DELETE removes the run's registry row, then its directory. The daemon is killed with
  // SIGKILL as the first file in the directory's snapshots/ goes (seen through inotify), with
  // 20 000 more to remove, as a long run would have. The next start finds a directory without
  // a row, removes it and reports it; the run is gone, and the run beside it is intact.
  const fs::path data = fresh_directory("delete");
  const std::string body = R"({"preset": "inelastic", "overrides": {"time": {"end_s": 0.002}}})";
  std::string deleted, kept;
  {
    DaemonProcess daemon(data, {"--workers", "1"});
    deleted = Json::parse(http(daemon.port(), "POST", "/api/v1/runs", body).body)["id"];
    kept = Json::parse(http(daemon.port(), "POST", "/api/v1/runs", body).body)["id"];
    ASSERT_EQ(wait_for_state(daemon.port(), deleted, "succeeded"), "succeeded");
    ASSERT_EQ(wait_for_state(daemon.port(), kept, "succeeded"), "succeeded");
    const fs::path snapshots = data / "runs" / deleted / "snapshots";
    constexpr int kFiles = 20000;
    for (int k = 0; k < kFiles; ++k)
      std::ofstream(snapshots / ("filler_" + std::to_string(k))) << k;

    const bool during = kill_at_event(daemon, snapshots, IN_DELETE, 1, [&] {
      http(daemon.port(), "DELETE", "/api/v1/runs/" + deleted);
    });
    ASSERT_TRUE(during) << "the DELETE never began to remove the directory";
    const std::size_t left = files_in(data / "runs" / deleted);
    EXPECT_GT(left, std::size_t{kFiles / 2}) << "the kill came after the delete, not during it";
    RecordProperty("files_left_by_the_kill", static_cast<int>(left));
  }
  DaemonProcess restarted(data, {"--workers", "1"});
  const Json health = Json::parse(http(restarted.port(), "GET", "/healthz").body);
  EXPECT_EQ(health["orphaned_directories_removed_at_start"], 1);
  EXPECT_FALSE(fs::exists(data / "runs" / deleted));
  EXPECT_EQ(http(restarted.port(), "GET", "/api/v1/runs/" + deleted).status, 404);
  EXPECT_EQ(http(restarted.port(), "DELETE", "/api/v1/runs/" + deleted).status, 404);
  EXPECT_EQ(http(restarted.port(), "GET", "/api/v1/runs/" + kept + "/results.h5").status, 200);
}

}  // namespace
}  // namespace riser::test
