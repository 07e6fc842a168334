// The accuracy-cost matrix of `riser bench` (sim/accuracy/accuracy_cost.cpp): its sections and
// scene filters, and what each section records.

#include "sim/accuracy/accuracy_cost.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace riser {
namespace {

using nlohmann::json;

TEST(AccuracyCost, TheScalingSectionTimesTheRequestedSizes) {
  std::vector<std::string> lines;
  const json document = json::parse(
      run_accuracy_cost({.quick = true, .sections = {"scaling"}, .scenes = {}, .seeds = 3},
                        [&lines](const std::string& line) { lines.push_back(line); }));
  EXPECT_FALSE(document.contains("scenes"));
  EXPECT_FALSE(document.contains("riser"));
  const json& particles = document["scaling"]["particles"];
  ASSERT_EQ(particles.size(), 2U);
  EXPECT_EQ(particles[0]["particles"], 1000);  // the bed holds every particle asked for
  EXPECT_EQ(particles[1]["particles"], 10000);
  EXPECT_EQ(particles[0]["cells"], 968);
  const json& cells = document["scaling"]["cells"];
  ASSERT_EQ(cells.size(), 2U);
  EXPECT_EQ(cells[1]["cells"], 44 * 88);
  for (const json& point : {particles[0], particles[1], cells[0], cells[1]})
    EXPECT_GT(point["seconds_per_step"].get<double>(), 0.0);
  EXPECT_EQ(lines.size(), 4U);
}

TEST(AccuracyCost, SceneFilterRunsOnlyTheNamedScene) {
  const json document = json::parse(run_accuracy_cost(
      {.quick = true, .sections = {"scenes"}, .scenes = {"oblique_wall_impact"}, .seeds = 3},
      [](const std::string&) {}));
  ASSERT_EQ(document["scenes"].size(), 1U);
  const json& scene = document["scenes"][0];
  EXPECT_EQ(scene["name"], "oblique_wall_impact");
  ASSERT_EQ(scene["runs"].size(), 1U);
  EXPECT_LT(scene["runs"][0]["error"].get<double>(), 1e-12);
  EXPECT_EQ(scene["runs"][0]["knobs"]["time.dt_s"], 1e-3);
}

}  // namespace
}  // namespace riser
