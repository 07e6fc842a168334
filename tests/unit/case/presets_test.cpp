// The preset catalog (sim/case/presets.cpp): every preset validates, the embedded list matches
// configs/, and the paper presets carry Table 1.

#include "sim/case/presets.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>

#include "sim/case/case_json.hpp"

namespace riser {
namespace {

std::string errors_of(const CaseParseResult& result) {
  std::string text;
  for (const CaseError& error : result.errors)
    text += "\n  " + error.to_string();
  return text;
}

TEST(Presets, EveryPresetValidates) {
  for (const Preset& preset : presets()) {
    const CaseParseResult result = parse_case(preset.json);
    EXPECT_TRUE(result.ok()) << preset.path << errors_of(result);
    if (result.ok()) {
      EXPECT_EQ(result.value->name, preset.name) << preset.path << ": name differs from file";
    }
  }
}

TEST(Presets, EmbeddedListMatchesTheConfigsDirectory) {
  std::set<std::string> on_disk;
  const std::filesystem::path configs = std::filesystem::path(RISER_SOURCE_DIR) / "configs";
  for (const char* group : {"paper", "verify"}) {
    for (const auto& entry : std::filesystem::directory_iterator(configs / group)) {
      if (entry.path().extension() == ".json") {
        on_disk.insert("configs/" + std::string(group) + "/" + entry.path().filename().string());
      }
    }
  }
  std::set<std::string> embedded;
  for (const Preset& preset : presets())
    embedded.insert(std::string(preset.path));
  EXPECT_EQ(embedded, on_disk)
      << "list the files in RISER_PRESET_FILES (cmake/RiserSourceLists.cmake)";
}

TEST(Presets, NamesAreUnique) {
  std::set<std::string_view> names;
  for (const Preset& preset : presets()) {
    EXPECT_TRUE(names.insert(preset.name).second) << preset.name;
  }
}

TEST(Presets, EveryCaseOfThePaperIsThere) {
  for (const char* name : {"elastic", "inelastic", "low_porosity_exponent", "binary_size",
                           "binary_density", "binary_size_density", "binary_high_velocity"}) {
    const Preset* preset = find_preset(name);
    ASSERT_NE(preset, nullptr) << name;
    EXPECT_EQ(preset->group, "paper");
  }
  EXPECT_EQ(find_preset("no_such_case"), nullptr);
}

// Table 1 of the paper, as every paper preset must carry it.
TEST(Presets, PaperPresetsCarryTable1) {
  for (const Preset& preset : presets()) {
    if (preset.group != "paper") continue;
    SCOPED_TRACE(std::string(preset.name));
    const Case c = *parse_case(preset.json).value;
    EXPECT_DOUBLE_EQ(c.domain.width_m, 0.07);
    EXPECT_DOUBLE_EQ(c.domain.height_m, 0.378);
    ASSERT_TRUE(c.gas.has_value());
    EXPECT_DOUBLE_EQ(c.gas->density_kg_m3, 0.32);
    EXPECT_DOUBLE_EQ(c.gas->viscosity_pa_s, 4.552e-5);
    EXPECT_EQ(c.gas->grid.nx, 22);
    EXPECT_EQ(c.gas->grid.ny, 44);
    EXPECT_DOUBLE_EQ(c.time.dt_s, 5e-5);
    ASSERT_EQ(c.initial_particles.random_beds.size(), 1U);
    EXPECT_EQ(c.initial_particles.random_beds[0].count, 748);
    ASSERT_TRUE(c.feed.has_value());
    // More than 7000 particles over the 1.2 s run (the paper's results).
    EXPECT_GT(748.0 + c.feed->particles_per_s.value_or(0.0) * c.time.end_s, 7000.0);
    const double inflow = c.boundaries.bottom.inflow_velocity_m_s.value_or(0.0);
    EXPECT_TRUE(inflow == 6.5 || inflow == 7.2) << inflow;
    for (const Species& s : c.species) {
      EXPECT_TRUE(s.diameter_m == 7e-4 || s.diameter_m == 1.2e-3) << s.name;
    }
  }
}

}  // namespace
}  // namespace riser
