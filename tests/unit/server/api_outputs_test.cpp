// A run's outputs through the API (server/api_outputs.cpp), on runs whose executor writes a
// known series.csv (sim/run/series_csv): the series as JSON and as CSV carry every record exactly
// as written, a non-finite value becomes null in JSON, a line still being written is left out,
// `columns` and `since` select, bad queries are 400 naming the parameter, and a run without
// series or results says which is missing, and results.json is served as the run wrote it.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <thread>

#include "server/api.hpp"
#include "sim/core/text_file.hpp"
#include "sim/run/series_csv.hpp"
#include "tests/support/scene.hpp"
#include "tests/support/temp_dir.hpp"

namespace riser::server {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const std::vector<SeriesCsvColumn> kColumns{{"particles_in_riser", "1"}, {"pressure_drop", "Pa"}};

const std::string kSummary =
    R"({"format": "riser results summary", "version": 1, "attributes": {}, "groups": {}, )"
    R"("datasets": {}})";

// Ends every run at once, leaving series.csv with three records and half of a fourth line.
class SeriesExecutor final : public BlockingRunExecutor {
 public:
  RunOutcome run(const Case& c, const RunOptions& options) override {
    fs::create_directories(options.directory);
    std::ofstream(options.directory / "series.csv")
        << series_csv_heading(kColumns) << series_csv_line(0.0, {748, 1.0 / 3.0})
        << series_csv_line(0.1, {760, std::numeric_limits<double>::quiet_NaN()})
        << series_csv_line(0.2, {771, 2.5e-17}) << "0.3,78";
    std::ofstream(options.directory / "results.json") << kSummary;
    RunOutcome outcome;
    outcome.time_s = c.time.end_s;
    return outcome;
  }
  std::optional<Frame> last_frame(const fs::path&) override { return std::nullopt; }
};

// Never starts a run: its directory has no series.csv.
class IdleExecutor final : public BlockingRunExecutor {
 public:
  RunOutcome run(const Case&, const RunOptions&) override { return {}; }
  std::optional<Frame> last_frame(const fs::path&) override { return std::nullopt; }
};

struct Fixture {
  Fixture(const std::string& name, std::shared_ptr<RunExecutor> executor)
      : runs({.data_dir = test::fresh_directory(name) / "data",
              .workers = 1,
              .executor = std::move(executor)}),
        api(runs, metrics, {}) {}

  std::string finished_run() {
    const std::string id = runs.submit(test::preset_case("granular_gas_cooling")).id;
    for (int k = 0; k < 2000 && !is_terminal(runs.status(id)->state); ++k)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    return id;
  }

  Response series(const std::string& id, std::map<std::string, std::string> query = {},
                  std::string accept = "") {
    Request request;
    request.method = "GET";
    request.path = "/api/v1/runs/" + id + "/series";
    request.query = std::move(query);
    if (!accept.empty()) request.headers["accept"] = accept;
    return api.handle(request);
  }

  RunManager runs;
  Metrics metrics;
  Api api;
};

TEST(ApiOutputs, TheSeriesAsJsonHoldsEveryWholeRecordExactly) {
  Fixture f("series_json", std::make_shared<SeriesExecutor>());
  const std::string id = f.finished_run();
  const Response response = f.series(id);
  ASSERT_EQ(response.status, 200) << response.body;
  const Json body = Json::parse(response.body);
  EXPECT_EQ(body["run"], id);
  EXPECT_EQ(body["state"], "succeeded");
  const Json& columns = body["columns"];
  ASSERT_EQ(columns.size(), 3u);
  EXPECT_EQ(columns[0], (Json{{"name", "time_s"}, {"unit", "s"}, {"values", {0.0, 0.1, 0.2}}}));
  EXPECT_EQ(columns[1]["name"], "particles_in_riser");
  EXPECT_EQ(columns[1]["values"], (Json{748, 760, 771}));
  EXPECT_EQ(columns[2]["unit"], "Pa");
  EXPECT_EQ(columns[2]["values"][0].get<double>(), 1.0 / 3.0) << "17 digits read back exactly";
  EXPECT_TRUE(columns[2]["values"][1].is_null()) << "NaN is not JSON";
  EXPECT_EQ(columns[2]["values"][2].get<double>(), 2.5e-17);
}

TEST(ApiOutputs, ColumnsAndSinceSelectAndTheTimeIsAlwaysThere) {
  Fixture f("series_select", std::make_shared<SeriesExecutor>());
  const std::string id = f.finished_run();
  const Json body =
      Json::parse(f.series(id, {{"columns", "pressure_drop"}, {"since", "0.05"}}).body);
  ASSERT_EQ(body["columns"].size(), 2u);
  EXPECT_EQ(body["columns"][0]["values"], (Json{0.1, 0.2}));
  EXPECT_EQ(body["columns"][1]["name"], "pressure_drop");
  EXPECT_EQ(body["columns"][1]["values"].size(), 2u);
}

TEST(ApiOutputs, TheSeriesAsCsvIsTheFileItselfSelected) {
  Fixture f("series_csv", std::make_shared<SeriesExecutor>());
  const std::string id = f.finished_run();
  const Response whole = f.series(id, {{"format", "csv"}});
  EXPECT_EQ(whole.content_type, "text/csv; charset=utf-8");
  EXPECT_EQ(whole.body, series_csv_heading(kColumns) + series_csv_line(0.0, {748, 1.0 / 3.0}) +
                            series_csv_line(0.1, {760, std::nan("")}) +
                            series_csv_line(0.2, {771, 2.5e-17}));
  const Response accepted =
      f.series(id, {{"columns", "particles_in_riser"}, {"since", "0.1"}}, "text/csv");
  EXPECT_EQ(accepted.body, "time_s,particles_in_riser[1]\n0.20000000000000001,771\n");
  const std::optional<SeriesCsv> read = read_series_csv(whole.body);
  ASSERT_TRUE(read);
  EXPECT_EQ(read->rows.size(), 3u);
}

TEST(ApiOutputs, BadQueriesNameTheirParameter) {
  Fixture f("series_bad", std::make_shared<SeriesExecutor>());
  const std::string id = f.finished_run();
  for (const auto& [name, value] :
       std::vector<std::pair<std::string, std::string>>{{"format", "xml"},
                                                        {"columns", "holdup,pressure_drop"},
                                                        {"since", "soon"},
                                                        {"since", "inf"},
                                                        {"since", ""}}) {
    const Response response = f.series(id, {{name, value}});
    EXPECT_EQ(response.status, 400) << name << "=" << value;
    const Json problem = Json::parse(response.body);
    EXPECT_EQ(problem["errors"][0]["parameter"], name) << response.body;
  }
  EXPECT_EQ(f.series("run-000999").status, 404);
}

TEST(ApiOutputs, ARunWithoutSeriesOrResultsSaysSo) {
  Fixture f("series_none", std::make_shared<IdleExecutor>());
  const std::string id = f.finished_run();
  const Response series = f.series(id);
  EXPECT_EQ(series.status, 404);
  EXPECT_EQ(Json::parse(series.body)["type"], "/problems/series-not-found");
  Request results;
  results.method = "GET";
  results.path = "/api/v1/runs/" + id + "/results.h5";
  EXPECT_EQ(Json::parse(f.api.handle(results).body)["type"], "/problems/results-not-ready");
  results.path = "/api/v1/runs/" + id + "/results.json";
  const Response summary = f.api.handle(results);
  EXPECT_EQ(summary.status, 404);
  EXPECT_EQ(Json::parse(summary.body)["type"], "/problems/results-not-ready");
}

TEST(ApiOutputs, TheResultsSummaryIsServedAsTheRunWroteIt) {
  Fixture f("results_summary", std::make_shared<SeriesExecutor>());
  const std::string id = f.finished_run();
  Request request;
  request.method = "GET";
  request.path = "/api/v1/runs/" + id + "/results.json";
  const Response response = f.api.handle(request);
  ASSERT_EQ(response.status, 200) << response.body;
  EXPECT_EQ(response.content_type, "application/json");
  const std::optional<std::string> served = read_text_file(response.file);
  ASSERT_TRUE(served);
  EXPECT_EQ(Json::parse(*served), Json::parse(kSummary));
  request.path = "/api/v1/runs/run-000999/results.json";
  EXPECT_EQ(Json::parse(f.api.handle(request).body)["type"], "/problems/run-not-found");
}

}  // namespace
}  // namespace riser::server
