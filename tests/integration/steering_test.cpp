// Steering a run over HTTP (PATCH /api/v1/runs/{id}, docs/api.md "Steering a run") against a real
// riserd: a running riser's inflow velocity patched with a merge patch reaches the gas at the step
// the answer names (the inlet flux in the series changes there, to the superficial velocity times
// the inlet width, to 1e-9); every kind of bad patch is refused and changes nothing; a stale
// If-Match is a 412; the run's case, with the change in its schedule, repeats the steered run bit
// for bit when submitted as a new run; and a steered run killed with SIGKILL resumes with its
// change and ends where that replay ends.

#include <signal.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "sim/core/text_file.hpp"
#include "sim/output/results.hpp"
#include "sim/output/snapshot.hpp"
#include "sim/run/run_directory.hpp"
#include "tests/support/daemon_client.hpp"
#include "tests/support/temp_dir.hpp"

namespace riser::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const std::map<std::string, std::string> kMergePatch = {
    {"Content-Type", "application/merge-patch+json"}};
const std::string kFasterGas = R"({"boundaries": {"bottom": {"inflow_velocity_m_s": 8.0}}})";

std::string riser_body(double end_s) {
  return Json{{"preset", "inelastic"},
              {"overrides",
               {{"time", {{"end_s", end_s}}},
                {"output", {{"snapshot_interval_s", 0.002}, {"checkpoint_interval_s", 0.001}}}}}}
      .dump();
}

Json run(unsigned short port, const std::string& id) {
  return Json::parse(http(port, "GET", "/api/v1/runs/" + id).body);
}

// Waits until the run has made at least `steps` steps (at most a minute).
void wait_for_steps(unsigned short port, const std::string& id, std::int64_t steps) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(1);
  while (run(port, id)["progress"]["steps"].get<std::int64_t>() < steps &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
}

HttpReply patch(unsigned short port, const std::string& id, const std::string& body,
                const std::string& if_match = "") {
  std::map<std::string, std::string> headers = kMergePatch;
  if (!if_match.empty()) headers["If-Match"] = if_match;
  return http(port, "PATCH", "/api/v1/runs/" + id, body, headers);
}

std::vector<double> last_velocities(const fs::path& directory) {
  const std::vector<fs::path> files = snapshot_files(directory);
  return files.empty() ? std::vector<double>{} : output::read_snapshot(files.back()).particles.vy;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return !a.empty() && a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// Submits the run's case (its schedule holding the changes steered in) as a new run and says
// whether it ends where the steered run ended, bit for bit.
bool replay_matches(unsigned short port, const fs::path& data, const std::string& steered) {
  const std::string replay = submit(port, Json{{"case", run(port, steered)["case"]}}.dump());
  EXPECT_EQ(wait_for_state(port, replay, "succeeded"), "succeeded");
  return same_bits(last_velocities(data / "runs" / steered),
                   last_velocities(data / "runs" / replay));
}

TEST(Steering, APatchedInflowReachesTheGasAtTheStepTheAnswerNames) {
  const fs::path data = fresh_directory("data");
  DaemonProcess daemon(data, {"--workers", "1"});
  const std::string id = submit(daemon.port(), riser_body(0.03));
  wait_for_steps(daemon.port(), id, 40);
  const HttpReply before = http(daemon.port(), "GET", "/api/v1/runs/" + id);
  ASSERT_EQ(before.header("etag"), "\"steer-0\"");

  const HttpReply answer = patch(daemon.port(), id, kFasterGas, "\"steer-0\"");
  ASSERT_EQ(answer.status, 200) << answer.body;
  EXPECT_EQ(answer.header("etag"), "\"steer-1\"");
  const Json steered = Json::parse(answer.body)["steered"];
  const std::int64_t step = steered["step"];
  EXPECT_GE(step, 40);
  EXPECT_NEAR(steered["time_s"].get<double>(), static_cast<double>(step) * 5e-5, 1e-12);

  const HttpReply stale = patch(daemon.port(), id, kFasterGas, "\"steer-0\"");
  EXPECT_EQ(stale.status, 412) << stale.body;
  EXPECT_EQ(stale.header("etag"), "\"steer-1\"");
  const std::vector<std::pair<std::string, std::string>> bad = {
      {R"({"seed": 3})", "/seed"},
      {R"({"feed": {"particles_per_s": -1}})", "/feed/particles_per_s"},
      {R"({"time": {"end_s": "soon"}})", "/time/end_s"},
      {R"({"boundaries": {"bottom": {"inflow_velocity_m_s": 9, "kind": "wall"}}})",
       "/boundaries/bottom/kind"},
      {R"({"schedule": {"changes": []}})", "/schedule"},
      {"[1]", ""}};
  for (const auto& [body, pointer] : bad) {
    const HttpReply refused = patch(daemon.port(), id, body);
    EXPECT_EQ(refused.status, 422) << body << ": " << refused.body;
    const Json problem = Json::parse(refused.body, nullptr, false);
    bool named = false;
    for (const Json& error : problem.value("errors", Json::array()))
      named = named || error.value("pointer", "?").starts_with(pointer);
    EXPECT_TRUE(named) << body << " did not name " << pointer << ": " << refused.body;
  }
  EXPECT_EQ(http(daemon.port(), "PATCH", "/api/v1/runs/" + id, kFasterGas,
                 {{"Content-Type", "text/plain"}})
                .status,
            415);
  EXPECT_EQ(http(daemon.port(), "GET", "/api/v1/runs/" + id).header("etag"), "\"steer-1\"");

  ASSERT_EQ(wait_for_state(daemon.port(), id, "succeeded"), "succeeded");
  EXPECT_EQ(patch(daemon.port(), id, kFasterGas).status, 409);
  const double width = run(daemon.port(), id)["case"]["domain"]["width_m"];
  const Json series = Json::parse(
      http(daemon.port(), "GET", "/api/v1/runs/" + id + "/series?columns=gas_inlet_flux").body);
  const Json& time = series["columns"][0]["values"];
  const Json& flux = series["columns"][1]["values"];
  ASSERT_GT(flux.size(), 10u);
  int before_change = 0, after_change = 0;
  // The record at t = 0 is of the initial gas field, before the first step set the inflow.
  for (std::size_t k = 1; k < flux.size(); ++k) {
    const bool after = time[k].get<double>() > (static_cast<double>(step) + 0.5) * 5e-5;
    EXPECT_NEAR(flux[k].get<double>(), (after ? 8.0 : 6.5) * width, 1e-9 * 8.0 * width)
        << "at t = " << time[k];
    ++(after ? after_change : before_change);
  }
  EXPECT_GT(before_change, 0);
  EXPECT_GT(after_change, 0);

  const fs::path directory = data / "runs" / id;
  const Json line = Json::parse(read_text_file(directory / "steering.jsonl").value_or("null"));
  EXPECT_EQ(line["step"], step);
  EXPECT_EQ(line["patch"], Json::parse(kFasterGas));
  EXPECT_EQ(output::read_results_attribute(directory / "results.h5", "steering"),
            read_text_file(directory / "steering.jsonl"));
  EXPECT_TRUE(replay_matches(daemon.port(), data, id));
}

TEST(Steering, ASteeredRunKilledWithSigkillResumesWithItsChange) {
  const fs::path data = fresh_directory("data");
  std::string id;
  std::int64_t step = 0;
  {
    DaemonProcess daemon(data, {"--workers", "1"});
    id = submit(daemon.port(), riser_body(0.008));
    wait_for_steps(daemon.port(), id, 30);
    const HttpReply answer = patch(daemon.port(), id, kFasterGas);
    ASSERT_EQ(answer.status, 200) << answer.body;
    step = Json::parse(answer.body)["steered"]["step"];
    ASSERT_LT(step, 120) << "the run went too fast to be killed after the change";
    wait_for_steps(daemon.port(), id, step + 25);
    ASSERT_LT(run(daemon.port(), id)["progress"]["steps"].get<std::int64_t>(), 160)
        << "the run ended before it could be killed";
    EXPECT_EQ(daemon.stop(SIGKILL), 128 + SIGKILL);
  }
  DaemonProcess restarted(data, {"--workers", "1"});
  ASSERT_EQ(wait_for_state(restarted.port(), id, "succeeded"), "succeeded");
  const Json log = run(restarted.port(), id)["case"]["schedule"]["changes"];
  ASSERT_EQ(log.size(), 1u);
  EXPECT_EQ(log[0]["step"], step);
  EXPECT_TRUE(replay_matches(restarted.port(), data, id));
}

}  // namespace
}  // namespace riser::test
