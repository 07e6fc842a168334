// The studies resource (server/api_studies.cpp) with real runs in process: a study submitted as a
// whole becomes one ordinary run per member and seed, listed under /runs with its study; it is
// refused as a whole, naming the member and the pointer, when a member does not validate; an
// Idempotency-Key replays it; its document counts its runs by state with progress and ETA; its
// summary (JSON and CSV) holds each statistic's mean over the seeds, equal to the mean of the
// runs' own statistics; its results.h5 is served; cancel ends every run, delete removes them.

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "server/api.hpp"
#include "server/in_process_executor.hpp"
#include "sim/core/text_file.hpp"
#include "sim/run/series_csv.hpp"
#include "sim/study/study_summary.hpp"
#include "tests/support/temp_dir.hpp"

namespace riser::server {
namespace {

using riser::test::fresh_directory;
using Json = nlohmann::json;

// 60 sand particles falling through an outlet floor; two restitutions x two seeds.
std::string drain_study(double end_s) {
  return R"({"name": "drain", "base": {"preset": "resting_bed", "overrides": {
    "boundaries": {"bottom": {"kind": "outlet"}},
    "initial_particles": {"random_beds": [{"count": 60,
      "region": {"x_min_m": 0, "x_max_m": 0.07, "y_min_m": 0.02, "y_max_m": 0.07}}]},
    "time": {"end_s": )" +
         std::to_string(end_s) + R"(}, "diagnostics": {"interval_s": 0.01}}},
    "axes": [{"pointer": "/collisions/particle_particle/restitution", "values": [0.5, 0.9]}],
    "seeds": 2, "window": {"from_s": 0.0, "to_s": 0.05}})";
}

std::string header(const Response& response, const std::string& name) {
  for (const auto& [key, value] : response.headers)
    if (key == name) return value;
  return "";
}

struct Fixture {
  explicit Fixture(const std::string& name, std::size_t study_queue_limit = 100)
      : runs({.data_dir = fresh_directory(name) / "data",
              .workers = 2,
              .queue_limit = 2,
              .study_queue_limit = study_queue_limit,
              .executor = in_process_executor()}),
        api(runs, metrics, {}) {}

  Response call(std::string method, std::string path, std::string body = "",
                std::map<std::string, std::string> headers = {}) {
    Request r;
    r.method = std::move(method);
    const std::size_t query = path.find('?');
    r.path = path.substr(0, query);
    if (query != std::string::npos) {
      const std::string q = path.substr(query + 1);
      r.query[q.substr(0, q.find('='))] = q.substr(q.find('=') + 1);
    }
    r.body = std::move(body);
    r.headers = std::move(headers);
    r.headers["content-type"] = "application/json";
    return api.handle(r);
  }

  // Polls until the study has ended (or 120 s pass).
  Json ended(const std::string& id) {
    Json study;
    for (int k = 0; k < 12000; ++k) {
      study = Json::parse(call("GET", "/api/v1/studies/" + id).body);
      if (study["terminal"].get<bool>()) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return study;
  }

  RunManager runs;
  Metrics metrics;
  Api api;
};

TEST(ApiStudies, AStudyRunsAsOrdinaryRunsAndSummarisesOverSeeds) {
  Fixture f("studies_summary");
  const std::string body = drain_study(0.05);
  const Response submitted =
      f.call("POST", "/api/v1/studies", body, {{"idempotency-key", "drain-1"}});
  ASSERT_EQ(submitted.status, 201) << submitted.body;
  const Json study = Json::parse(submitted.body);
  const std::string id = study["id"];
  EXPECT_EQ(header(submitted, "Location"), "/api/v1/studies/" + id);
  EXPECT_EQ(study["run_count"], 4);
  ASSERT_EQ(study["members"].size(), 2u);
  EXPECT_EQ(study["members"][1]["name"], "restitution = 0.9");
  EXPECT_EQ(study["members"][1]["runs"][0]["seed"], 1);

  // A retry with the same key and body is the same study; the key with another body is refused.
  const Response replayed =
      f.call("POST", "/api/v1/studies", body, {{"idempotency-key", "drain-1"}});
  EXPECT_EQ(replayed.status, 201);
  EXPECT_EQ(Json::parse(replayed.body)["id"], id);
  EXPECT_EQ(header(replayed, "Idempotent-Replayed"), "true");
  EXPECT_EQ(
      f.call("POST", "/api/v1/studies", drain_study(0.04), {{"idempotency-key", "drain-1"}}).status,
      422);

  // The members are runs: listed with their study, each with its seed's case.
  const Json listed = Json::parse(f.call("GET", "/api/v1/runs?study=" + id).body);
  ASSERT_EQ(listed["runs"].size(), 4u);
  for (const Json& run : listed["runs"])
    EXPECT_EQ(run["study"], id);
  const Json second_seed = Json::parse(
      f.call("GET", "/api/v1/runs/" + study["members"][0]["runs"][1]["run"].get<std::string>())
          .body);
  EXPECT_EQ(second_seed["case"]["seed"], 2);

  const Json done = f.ended(id);
  EXPECT_EQ(done["state"], "succeeded") << done.dump(2);
  EXPECT_EQ(done["counts"]["succeeded"], 4);
  EXPECT_EQ(done["progress"]["fraction"], 1.0);
  EXPECT_TRUE(done["progress"]["eta_s"].is_null());

  // The summary's mean of a statistic is the mean of the member's runs' own values.
  const Response summary = f.call("GET", "/api/v1/studies/" + id + "/summary");
  ASSERT_EQ(summary.status, 200) << summary.body;
  const Json s = Json::parse(summary.body);
  for (std::size_t m = 0; m < 2; ++m) {
    std::vector<double> values;
    for (const Json& run : done["members"][m]["runs"]) {
      const std::optional<RunRecord> record = f.runs.status(run["run"].get<std::string>());
      const std::optional<std::string> text = read_text_file(record->directory / "series.csv");
      ASSERT_TRUE(text);
      for (const RunStatistic& statistic : run_statistics(*read_series_csv(*text), 0.0, 0.05))
        if (statistic.name == "particles_in_riser") values.push_back(statistic.value);
    }
    ASSERT_EQ(values.size(), 2u);
    const Json& first = s["members"][m]["statistics"][0];
    EXPECT_EQ(first["name"], "particles_in_riser");
    EXPECT_DOUBLE_EQ(first["mean"].get<double>(), mean_and_standard_error(values).first);
    EXPECT_DOUBLE_EQ(first["standard_error"].get<double>(), mean_and_standard_error(values).second);
    EXPECT_EQ(first["seeds"], 2);
  }
  const Response csv = f.call("GET", "/api/v1/studies/" + id + "/summary?format=csv");
  EXPECT_EQ(csv.content_type, "text/csv; charset=utf-8");
  EXPECT_EQ(csv.body.substr(0, csv.body.find('\n')),
            "member,statistic,unit,mean,standard_error,seeds,within_run_standard_error");
  EXPECT_EQ(f.call("GET", "/api/v1/studies/" + id + "/summary?format=xml").status, 400);
  const Response results = f.call("GET", "/api/v1/studies/" + id + "/results.h5");
  ASSERT_EQ(results.status, 200);
  ASSERT_FALSE(results.file.empty());
  std::ifstream file(results.file, std::ios::binary);
  char signature[8] = {};
  file.read(signature, 8);
  EXPECT_EQ(std::string(signature, 8), "\x89HDF\r\n\x1a\n") << "an HDF5 file";

  // Deleting the study removes its runs.
  EXPECT_EQ(f.call("DELETE", "/api/v1/studies/" + id).status, 204);
  EXPECT_EQ(f.call("GET", "/api/v1/studies/" + id).status, 404);
  EXPECT_TRUE(Json::parse(f.call("GET", "/api/v1/runs?study=" + id).body)["runs"].empty());
}

TEST(ApiStudies, AnInvalidStudyIsRefusedAsAWholeNamingTheMemberAndThePointer) {
  Fixture f("studies_invalid");
  const Response r = f.call("POST", "/api/v1/studies", R"({"name": "bad",
    "base": {"preset": "inelastic"},
    "members": [{"name": "fine", "patch": {}},
                {"name": "negative", "patch": {"collisions": {"particle_particle":
                  {"restitution": -1}}}}]})");
  ASSERT_EQ(r.status, 422) << r.body;
  const Json problem = Json::parse(r.body);
  EXPECT_EQ(problem["errors"][0]["pointer"], "/members/1");
  EXPECT_NE(problem["errors"][0]["detail"].get<std::string>().find(
                "\"negative\": /collisions/particle_particle/restitution"),
            std::string::npos)
      << r.body;
  EXPECT_TRUE(Json::parse(f.call("GET", "/api/v1/runs").body)["runs"].empty()) << "nothing ran";
  EXPECT_EQ(f.call("POST", "/api/v1/studies", "{nope").status, 400);
}

TEST(ApiStudies, CancelEndsEveryRunAndDeleteWaitsForIt) {
  Fixture f("studies_cancel");
  const Response submitted = f.call("POST", "/api/v1/studies", drain_study(30.0));
  ASSERT_EQ(submitted.status, 201) << submitted.body;
  const std::string id = Json::parse(submitted.body)["id"];
  EXPECT_EQ(f.call("DELETE", "/api/v1/studies/" + id).status, 409) << "runs have not ended";
  EXPECT_EQ(f.call("POST", "/api/v1/studies/" + id + "/cancel").status, 202);
  const Json done = f.ended(id);
  EXPECT_EQ(done["state"], "cancelled") << done.dump(2);
  EXPECT_EQ(done["counts"]["cancelled"], 4);
  EXPECT_EQ(f.call("POST", "/api/v1/studies/" + id + "/cancel").status, 409);
  EXPECT_EQ(f.call("DELETE", "/api/v1/studies/" + id).status, 204);
  EXPECT_EQ(f.call("POST", "/api/v1/studies/study-000099/cancel").status, 404);
}

TEST(ApiStudies, AStudyBeyondTheStudyQueueIsRefusedWhole) {
  Fixture f("studies_queue", 3);
  const Response r = f.call("POST", "/api/v1/studies", drain_study(0.05));
  EXPECT_EQ(r.status, 503) << r.body;
  EXPECT_FALSE(header(r, "Retry-After").empty());
  EXPECT_TRUE(Json::parse(f.call("GET", "/api/v1/runs").body)["runs"].empty());
  EXPECT_TRUE(Json::parse(f.call("GET", "/api/v1/studies").body)["studies"].empty());
}

}  // namespace
}  // namespace riser::server
