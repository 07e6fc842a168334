// riserd killed with SIGKILL at 24 seeded random moments while a client submits, deletes and
// reads runs. After the last kill, a daemon on the same data directory must account for
// everything:
// - every acknowledged submission is there, or it was deleted (a delete was sent for it);
// - every study is whole, with all of its runs, and every acknowledged study is there;
// - every run ends;
// - no run directory lacks a registry row;
// - every run that succeeded gives its results.
// The counts go to the test's output (label soak).

#include <signal.h>

#include <gtest/gtest.h>

#include <atomic>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <thread>

#include "tests/support/daemon_client.hpp"
#include "tests/support/temp_dir.hpp"

namespace riser::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr int kKills = 24;

struct Ledger {
  std::map<std::string, std::string> acknowledged;  // run id -> Idempotency-Key
  std::set<std::string> deleted;                    // deletes answered 204
  std::set<std::string> delete_sent;  // a delete the kill cut may still have been carried out
  int submissions_sent = 0;
  int deletes_sent = 0;
  int requests_cut = 0;                        // requests the kill interrupted
  int queue_full = 0;                          // submissions answered 503 (the queue holds 16)
  std::map<std::string, std::string> studies;  // study id -> Idempotency-Key, acknowledged
  int studies_sent = 0;
};

constexpr int kStudyRuns = 2 * 10;  // members x seeds

// Submits short runs, each with a key of its own, and deletes every third run that ended, until
// `stop`; what the daemon acknowledged goes into the ledger.
void client(unsigned short port, int round, const std::atomic<bool>& stop, Ledger& ledger) {
  for (int k = 0; !stop && k < 200; ++k) {
    const std::string key = "soak-" + std::to_string(round) + "-" + std::to_string(k);
    const std::string body =
        R"({"preset": "inelastic", "overrides": {"time": {"end_s": 0.003},
            "output": {"snapshot_interval_s": 0.001, "checkpoint_interval_s": 0.001}}})";
    try {
      ++ledger.submissions_sent;
      const HttpReply reply =
          http(port, "POST", "/api/v1/runs", body,
               {{"Content-Type", "application/json"}, {"Idempotency-Key", key}});
      if (reply.status == 201) ledger.acknowledged[Json::parse(reply.body)["id"]] = key;
      if (k == 2 && round % 2 == 0) {
        ++ledger.studies_sent;
        const HttpReply study = http(
            port, "POST", "/api/v1/studies",
            R"({"name": "soak", "base": {"preset": "inelastic", "overrides": {"time": {"end_s": 0.0005}}},
                "members": [{"name": "a", "patch": {}},
                            {"name": "b", "patch": {"collisions": {"particle_particle": {"restitution": 0.5}}}}],
                "seeds": 10})",
            {{"Content-Type", "application/json"}, {"Idempotency-Key", "study-" + key}});
        if (study.status == 201) ledger.studies[Json::parse(study.body)["id"]] = key;
      }
      if (reply.status == 503) {
        ++ledger.queue_full;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      if (k % 3 != 2) continue;
      const Json listing = Json::parse(http(port, "GET", "/api/v1/runs?state=succeeded").body);
      if (listing["runs"].empty()) continue;
      const std::string id = listing["runs"][0]["id"];
      ++ledger.deletes_sent;
      ledger.delete_sent.insert(id);
      if (http(port, "DELETE", "/api/v1/runs/" + id).status == 204) ledger.deleted.insert(id);
    } catch (const std::exception&) {
      ++ledger.requests_cut;  // the kill came mid-request
      return;
    }
  }
}

TEST(KillSoak, TwentyFourKillsLoseNoAcknowledgedSubmissionAndLeaveNoOrphans) {
  const fs::path data = fresh_directory("soak");
  std::mt19937 random(20261218);
  std::uniform_int_distribution<int> delay_ms(30, 400);
  Ledger ledger;
  int recovered = 0;
  int orphans = 0;
  for (int round = 0; round < kKills; ++round) {
    DaemonProcess daemon(data, {"--workers", "2"});
    const Json health = Json::parse(http(daemon.port(), "GET", "/healthz").body);
    recovered += health["recovered_at_start"].get<int>();
    orphans += health["orphaned_directories_removed_at_start"].get<int>();
    std::atomic<bool> stop = false;
    std::thread submitting(client, daemon.port(), round, std::cref(stop), std::ref(ledger));
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(random)));
    EXPECT_EQ(daemon.stop(SIGKILL), 128 + SIGKILL);
    stop = true;
    submitting.join();
  }
  DaemonProcess daemon(data, {"--workers", "2"});
  const Json health = Json::parse(http(daemon.port(), "GET", "/healthz").body);
  recovered += health["recovered_at_start"].get<int>();
  orphans += health["orphaned_directories_removed_at_start"].get<int>();
  // The studies first, and then cancelled, so that their runs do not hold up the single ones.
  int lost_studies = 0, partial_studies = 0;
  const Json studies = Json::parse(http(daemon.port(), "GET", "/api/v1/studies").body)["studies"];
  std::set<std::string> listed;
  for (const Json& study : studies) {
    listed.insert(study["id"].get<std::string>());
    if (study["run_count"] != kStudyRuns) ++partial_studies;
    http(daemon.port(), "POST", "/api/v1/studies/" + study["id"].get<std::string>() + "/cancel");
  }
  for (const auto& [id, key] : ledger.studies)
    if (!listed.contains(id)) ++lost_studies;
  int lost = 0;
  int unfinished = 0;
  int without_results = 0;
  int succeeded = 0;
  for (const auto& [id, key] : ledger.acknowledged) {
    const HttpReply reply = http(daemon.port(), "GET", "/api/v1/runs/" + id);
    if (reply.status == 404) {
      if (!ledger.delete_sent.contains(id)) ++lost;
      continue;
    }
    const std::string state =
        wait_for_state(daemon.port(), id, "succeeded", std::chrono::seconds(120));
    if (state != "succeeded") {
      ++unfinished;
      ADD_FAILURE() << id << " ended " << state << ": "
                    << http(daemon.port(), "GET", "/api/v1/runs/" + id).body;
      continue;
    }
    ++succeeded;
    if (http(daemon.port(), "GET", "/api/v1/runs/" + id + "/results.h5").status != 200)
      ++without_results;
  }
  int directories_without_row = 0;
  for (const auto& entry : fs::directory_iterator(data / "runs")) {
    const std::string id = entry.path().filename().string();
    if (http(daemon.port(), "GET", "/api/v1/runs/" + id).status == 404) ++directories_without_row;
  }
  std::cout << "kill soak: " << kKills << " kills; " << ledger.submissions_sent
            << " submissions sent, " << ledger.queue_full << " answered 503 (queue full), "
            << ledger.acknowledged.size() << " acknowledged, " << lost << " of them lost; "
            << ledger.deletes_sent << " deletes sent, " << ledger.deleted.size()
            << " acknowledged; " << ledger.requests_cut << " requests cut by a kill; " << recovered
            << " runs resumed at a start; " << orphans
            << " orphaned directories removed at a start; " << succeeded << " runs succeeded, "
            << without_results << " without results; " << directories_without_row
            << " directories without a row at the end; " << ledger.studies_sent << " studies sent, "
            << ledger.studies.size() << " acknowledged, " << studies.size() << " stored, "
            << partial_studies << " of them in part, " << lost_studies
            << " acknowledged and lost\n";
  RecordProperty("acknowledged", static_cast<int>(ledger.acknowledged.size()));
  RecordProperty("resumed", recovered);
  RecordProperty("orphans_removed", orphans);
  // About 90 in the CI build, 18 under AddressSanitizer: enough to mean something either way.
  EXPECT_GE(ledger.acknowledged.size(), 10u);
  EXPECT_EQ(lost, 0);
  EXPECT_EQ(unfinished, 0);
  EXPECT_EQ(without_results, 0);
  EXPECT_EQ(directories_without_row, 0);
  EXPECT_EQ(partial_studies, 0);
  EXPECT_EQ(lost_studies, 0);
}

}  // namespace
}  // namespace riser::test
