// results.json (sim/run/results_summary.cpp): the browser's part of results.h5 holds the root
// attributes, every attribute group and every one-dimensional dataset by its HDF5 path, keeps
// the values exactly (shortest round-trip text), and leaves the per-cell fields and the
// per-particle lists to results.h5.

#include "sim/run/results_summary.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace riser {
namespace {

using Json = nlohmann::json;

output::Results stationary_results() {
  output::Results r;
  r.text_attributes = {{"status", "succeeded"}};
  r.number_attributes = {{"wall_time_s", 392.5}};
  r.groups.push_back({.path = "/steady",
                      .text_attributes = {{"stationary", "yes"}},
                      .number_attributes = {{"transient_end_s", 0.99}}});
  r.groups.push_back({.path = "/steady/solids_circulation_rate",
                      .text_attributes = {{"unit", "kg/(m^2 s)"}},
                      .number_attributes = {{"mean", 23.0}, {"standard_error", 0.6}}});
  r.groups.push_back({.path = "/profiles/axial"});
  r.datasets.push_back({"/profiles/axial/height_m", "m", "cell row centres", {0.1, 0.2 / 3.0}, {}});
  r.datasets.push_back(
      {"/time_mean/porosity", "1", "time mean per cell (j, i)", {1, 2, 3, 4}, {2, 2}});
  r.datasets.push_back(
      {"/residence/residence_s", "s", "how long it had been in the riser", {1.5, 2.5}, {}, true});
  return r;
}

TEST(ResultsSummary, HoldsAttributesGroupsAndProfilesByPath) {
  const Json j = Json::parse(results_summary_json(stationary_results()));
  EXPECT_EQ(j["format"], "riser results summary");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["attributes"]["status"], "succeeded");
  EXPECT_EQ(j["attributes"]["wall_time_s"], 392.5);
  EXPECT_EQ(j["groups"]["/steady"]["stationary"], "yes");
  EXPECT_EQ(j["groups"]["/steady"]["transient_end_s"], 0.99);
  EXPECT_EQ(j["groups"]["/steady/solids_circulation_rate"]["mean"], 23.0);
  EXPECT_EQ(j["groups"]["/steady/solids_circulation_rate"]["unit"], "kg/(m^2 s)");
  EXPECT_TRUE(j["groups"]["/profiles/axial"].is_object());
  const Json& heights = j["datasets"]["/profiles/axial/height_m"];
  EXPECT_EQ(heights["unit"], "m");
  EXPECT_EQ(heights["values"][1].get<double>(), 0.2 / 3.0);  // bit for bit
}

TEST(ResultsSummary, LeavesPerCellFieldsAndPerParticleListsToResultsH5) {
  const Json j = Json::parse(results_summary_json(stationary_results()));
  EXPECT_FALSE(j["datasets"].contains("/time_mean/porosity"));
  EXPECT_FALSE(j["datasets"].contains("/residence/residence_s"));
  EXPECT_EQ(j["datasets"].size(), 1U);
}

TEST(ResultsSummary, ANonFiniteValueIsNullNotText) {
  output::Results r;
  r.groups.push_back({.path = "/residence",
                      .text_attributes = {},
                      .number_attributes = {{"variance_s2", std::nan("")}}});
  const Json j = Json::parse(results_summary_json(r));
  EXPECT_TRUE(j["groups"]["/residence"]["variance_s2"].is_null());
}

}  // namespace
}  // namespace riser
