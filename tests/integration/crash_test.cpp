// riserd survives kill -9 (DESIGN.md section 3, "Durable"): a run killed mid-way with SIGKILL is
// resumed from its last checkpoint when the daemon starts again on the same data directory, and
// it ends bit for bit where an uninterrupted run of the same case ends.

#include <signal.h>

#include <gtest/gtest.h>

#include <cstring>
#include <nlohmann/json.hpp>
#include <thread>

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

}  // namespace
}  // namespace riser::test
