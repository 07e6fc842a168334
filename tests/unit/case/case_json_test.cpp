// Reading, resolving and writing case files (sim/case/case_json.cpp): defaults, round trips, and
// a table of bad cases, each checked for the exact JSON pointer of its error.

#include "sim/case/case_json.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/case/presets.hpp"
#include "tests/support/case_text.hpp"

namespace riser {
namespace {

using test::kMinimalCase;
using test::patched_case;

std::vector<std::string> pointers(const CaseParseResult& result) {
  std::vector<std::string> found;
  for (const CaseError& error : result.errors)
    found.push_back(error.pointer);
  return found;
}

std::string describe(const CaseParseResult& result) {
  std::string text;
  for (const CaseError& error : result.errors)
    text += "\n  " + error.to_string();
  return text.empty() ? "\n  (no errors)" : text;
}

TEST(ParseCase, MinimalCaseIsValidAndTakesTheDefaults) {
  const CaseParseResult result = parse_case(kMinimalCase);
  ASSERT_TRUE(result.ok()) << describe(result);
  const Case& c = *result.value;
  EXPECT_EQ(c.schema_version, kCaseSchemaVersion);
  EXPECT_EQ(c.seed, 1);
  EXPECT_DOUBLE_EQ(c.time.dt_s, 5e-5);  // Table 1 gas time step
  EXPECT_EQ(c.gravity_m_s2, (Vec2{0.0, -9.81}));
  EXPECT_EQ(c.boundaries.left.kind, BoundaryKind::wall);
  EXPECT_EQ(c.boundaries.bottom.kind, BoundaryKind::velocity_inlet);
  EXPECT_EQ(c.boundaries.bottom.inlet_particles, ParticleExit::reflect);
  EXPECT_EQ(c.boundaries.top.outlet_particles, ParticleExit::remove);
  ASSERT_TRUE(c.gas.has_value());
  EXPECT_EQ(c.gas->solver.time_scheme, TimeScheme::crank_nicolson);
  EXPECT_EQ(c.coupling.mode, CouplingMode::two_way);
  EXPECT_DOUBLE_EQ(c.coupling.porosity_exponent, 4.7);
  EXPECT_DOUBLE_EQ(c.collisions.particle_particle.tangential_restitution, 0.33);
  EXPECT_EQ(c.collisions.collapse_remedy.kind, CollapseRemedyKind::tc_model);
}

TEST(ParseCase, DependentDefaultsAreResolved) {
  const CaseParseResult result = parse_case(kMinimalCase);
  ASSERT_TRUE(result.ok()) << describe(result);
  const Case& c = *result.value;
  ASSERT_TRUE(c.feed.has_value());
  EXPECT_EQ(c.feed->from_m, 0.0);
  EXPECT_EQ(c.feed->to_m, 0.07);  // the whole bottom side
  EXPECT_EQ(c.feed->number_fractions, (SpeciesFractions{{"sand", 1.0}}));
  EXPECT_EQ(c.initial_particles.random_beds.at(0).number_fractions,
            (SpeciesFractions{{"sand", 1.0}}));
}

TEST(ParseCase, WithoutGasCouplingDefaultsToNone) {
  const CaseParseResult result = parse_case(patched_case(R"({"$null": ["/gas"], "boundaries": {
          "bottom": {"kind": "wall", "inflow_velocity_m_s": null}, "top": {"kind": "wall"}}})"));
  ASSERT_TRUE(result.ok()) << describe(result);
  EXPECT_FALSE(result.value->gas.has_value());
  EXPECT_EQ(result.value->coupling.mode, CouplingMode::none);
}

TEST(ParseCase, NoneIsTheSameAsNullAndSurvivesAMergePatch) {
  const CaseParseResult result = parse_case(patched_case(R"({"gas": "none", "boundaries": {
      "bottom": {"kind": "wall", "inflow_velocity_m_s": null}, "top": {"kind": "wall"}}})"));
  ASSERT_TRUE(result.ok()) << describe(result);
  EXPECT_FALSE(result.value->gas.has_value());
  EXPECT_NE(write_case_json(*result.value).find("\"gas\": null"), std::string::npos);
}

TEST(ParseCase, OverridesTakeTheCasesCoefficientsForWhatTheyOmit) {
  const CaseParseResult result = parse_case(patched_case(R"({"collisions": {
      "particle_particle": {"restitution": 1.0, "friction": 0.0},
      "particle_wall": {"restitution": 0.8},
      "pair_overrides": [{"species": ["sand", "sand"], "friction": 0.1}],
      "wall_overrides": [{"species": "sand", "tangential_restitution": 0.5}]}})"));
  ASSERT_TRUE(result.ok()) << describe(result);
  const ContactOverride& pair = result.value->collisions.pair_overrides.at(0).contact;
  EXPECT_EQ(pair.restitution, 1.0);
  EXPECT_EQ(pair.friction, 0.1);
  EXPECT_EQ(pair.tangential_restitution, 0.33);
  const ContactOverride& wall = result.value->collisions.wall_overrides.at(0).contact;
  EXPECT_EQ(wall.restitution, 0.8);
  EXPECT_EQ(wall.friction, 0.3);
  EXPECT_EQ(wall.tangential_restitution, 0.5);
}

TEST(ParseCase, SyntaxErrorsGiveTheLineAndColumnOfTheOriginalText) {
  const CaseParseResult result = parse_case("{\"a\": [NaN, NaN],\n \"b\": ,}");
  ASSERT_EQ(result.errors.size(), 1U) << describe(result);
  EXPECT_NE(result.errors[0].message.find("line 2, column 7"), std::string::npos)
      << result.errors[0].message;
  EXPECT_EQ(result.errors[0].message.find("riser-non-finite"), std::string::npos);
}

TEST(ParseCase, IntegralFloatIsAcceptedAsInteger) {
  const CaseParseResult result = parse_case(patched_case(R"({"gas": {"grid": {"nx": 22.0}}})"));
  ASSERT_TRUE(result.ok()) << describe(result);
  EXPECT_EQ(result.value->gas->grid.nx, 22);
}

TEST(ParseCase, SchemaMemberIsAllowedAtTheRootOnly) {
  EXPECT_TRUE(parse_case(patched_case(R"({"$schema": "../case.schema.json"})")).ok());
  const CaseParseResult nested = parse_case(patched_case(R"({"time": {"$schema": "x"}})"));
  EXPECT_EQ(pointers(nested), std::vector<std::string>{"/time/$schema"});
}

TEST(ParseCase, ReportsEveryErrorNotOnlyTheFirst) {
  const CaseParseResult result = parse_case(patched_case(R"({
    "domain": {"width_m": -1},
    "gas": {"grid": {"nx": 0}},
    "species": [{"name": "sand", "diameter_m": 0, "density_kg_m3": 2650}],
    "time": {"dt_s": "fast"},
    "colisions": {}
  })"));
  ASSERT_FALSE(result.ok());
  const std::vector<std::string> expected = {"/domain/width_m", "/gas/grid/nx",
                                             "/species/0/diameter_m", "/colisions", "/time/dt_s"};
  std::vector<std::string> found = pointers(result);
  std::sort(found.begin(), found.end());
  std::vector<std::string> sorted_expected = expected;
  std::sort(sorted_expected.begin(), sorted_expected.end());
  EXPECT_EQ(found, sorted_expected) << describe(result);
}

TEST(ParseCase, UnknownKeyNamesTheNearestKnownKey) {
  const CaseParseResult result =
      parse_case(patched_case(R"({"collisions": {"particle_particle": {"restitutoin": 0.9}}})"));
  ASSERT_EQ(result.errors.size(), 1U) << describe(result);
  EXPECT_EQ(result.errors[0].pointer, "/collisions/particle_particle/restitutoin");
  EXPECT_NE(result.errors[0].message.find("nearest known key: \"restitution\""), std::string::npos)
      << result.errors[0].message;
}

TEST(ParseCase, RangeErrorStatesTheAllowedRangeAndUnit) {
  const CaseParseResult result =
      parse_case(patched_case(R"({"species": [{"name": "sand", "diameter_m": 0.5,
                                               "density_kg_m3": 2650}]})"));
  ASSERT_EQ(result.errors.size(), 1U) << describe(result);
  EXPECT_EQ(result.errors[0].pointer, "/species/0/diameter_m");
  EXPECT_NE(result.errors[0].message.find("allowed: [1e-06, 0.1] m"), std::string::npos)
      << result.errors[0].message;
}

TEST(ParseCase, PythonNonFiniteLiteralsAreErrorsAtTheirPointer) {
  std::string text(kMinimalCase);
  text.replace(text.find("0.32"), 4, "NaN");
  const CaseParseResult result = parse_case(text);
  ASSERT_EQ(result.errors.size(), 1U) << describe(result);
  EXPECT_EQ(result.errors[0].pointer, "/gas/density_kg_m3");
  EXPECT_NE(result.errors[0].message.find("non-finite"), std::string::npos);
}

TEST(ParseCase, LimitsAreConfigurable) {
  CaseLimits limits;
  limits.max_cells = 100;
  const CaseParseResult result = parse_case(kMinimalCase, limits);
  EXPECT_EQ(pointers(result), std::vector<std::string>{"/gas/grid"}) << describe(result);
  limits = CaseLimits{};
  limits.max_particles = 50;
  EXPECT_EQ(pointers(parse_case(kMinimalCase, limits)),
            std::vector<std::string>{"/initial_particles"});
}

TEST(ParseCase, FeedLimitCountsMassRateInParticles) {
  // 1 kg/(s m) over 0.07 m of 0.7 mm sand (4.76e-7 kg each) is 1.47e5 particles/s: 1.47e4 over
  // the 0.1 s run, beyond a limit of 10 000.
  CaseLimits limits;
  limits.max_particles = 10000;
  const CaseParseResult result =
      parse_case(patched_case(R"({"feed": {"particles_per_s": null, "mass_rate_kg_s_per_m": 1.0,
                                "velocity_m_s": [0, 2]}})"),
                 limits);
  EXPECT_EQ(pointers(result), std::vector<std::string>{"/feed/mass_rate_kg_s_per_m"})
      << describe(result);
}

TEST(WriteCase, ResolvedPresetsRoundTrip) {
  for (const Preset& preset : presets()) {
    SCOPED_TRACE(std::string(preset.name));
    const CaseParseResult first = parse_case(preset.json);
    ASSERT_TRUE(first.ok()) << describe(first);
    const std::string written = write_case_json(*first.value);
    const CaseParseResult second = parse_case(written);
    ASSERT_TRUE(second.ok()) << describe(second);
    EXPECT_EQ(write_case_json(*second.value), written);
  }
}

TEST(WriteCase, ResolvedCaseStatesTheDefaults) {
  const std::string written = write_case_json(*parse_case(kMinimalCase).value);
  for (const char* member : {"\"dt_s\": 5e-05", "\"gravity_m_s2\"", "\"collapse_remedy\"",
                             "\"tangential_restitution\": 0.33", "\"to_m\": 0.07"}) {
    EXPECT_NE(written.find(member), std::string::npos) << member << " missing from\n" << written;
  }
}

TEST(Schema, CheckedInSchemaMatchesTheCode) {
  std::ifstream file(std::string(RISER_SOURCE_DIR) + "/configs/case.schema.json");
  ASSERT_TRUE(file) << "configs/case.schema.json is missing";
  std::ostringstream checked_in;
  checked_in << file.rdbuf();
  EXPECT_EQ(checked_in.str(), case_json_schema())
      << "configs/case.schema.json is stale: regenerate it with "
         "`riser schema > configs/case.schema.json`";
}

// The viewer's form reads these keywords (web/js/case_schema.js); docs/case-file.md lists them.
TEST(Schema, ChoicesAreConstBranchesEachWithItsOwnDescription) {
  const nlohmann::json schema = nlohmann::json::parse(case_json_schema());
  const nlohmann::json& side =
      schema.at("properties").at("feed").at("anyOf").at(0).at("properties").at("side");
  EXPECT_FALSE(side.contains("enum"));
  EXPECT_EQ(side.at("description"), "side through which particles enter");
  EXPECT_EQ(side.at("default"), "bottom");
  ASSERT_EQ(side.at("oneOf").size(), 4U);
  EXPECT_EQ(side.at("oneOf").at(0), nlohmann::json({{"const", "left"}, {"description", "x = 0"}}));
  EXPECT_EQ(side.at("oneOf").at(3),
            nlohmann::json({{"const", "top"}, {"description", "y = domain height"}}));

  const nlohmann::json& gas_fields =
      schema.at("properties").at("output").at("properties").at("gas_fields");
  EXPECT_FALSE(gas_fields.at("items").contains("description"));
  EXPECT_EQ(gas_fields.at("items").at("oneOf").at(0).at("const"), "porosity");
}

TEST(Schema, VectorsNameTheirComponents) {
  const nlohmann::json schema = nlohmann::json::parse(case_json_schema());
  const nlohmann::json& gravity = schema.at("properties").at("gravity_m_s2");
  EXPECT_EQ(gravity.at("x-components"), nlohmann::json({"x", "y"}));
  EXPECT_EQ(gravity.at("description"), "gravitational acceleration [m/s^2]");
  EXPECT_EQ(gravity.at("minItems"), 2);
  EXPECT_EQ(gravity.at("maxItems"), 2);
}

TEST(JsonNesting, CountsArraysAndObjectsButNotBracketsInStrings) {
  EXPECT_EQ(json_nesting_depth("1"), 0u);
  EXPECT_EQ(json_nesting_depth(R"({"a": [1, {"b": []}]})"), 4u);
  EXPECT_EQ(json_nesting_depth(R"({"a": "[[[{{{\"]]]"})"), 1u);
  EXPECT_EQ(json_nesting_depth(std::string(100000, '[')), 100000u);
}

TEST(JsonNesting, DeepDocumentsAreRefusedBeforeAnyRecursiveWalk) {
  // 100 000 levels once overflowed the stack in the merge patch.
  std::string deep;
  for (int k = 0; k < 100000; ++k)
    deep += R"({"a": )";
  deep += "1" + std::string(100000, '}');
  const CaseParseResult parsed = parse_case(deep);
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.errors[0].message.find("allowed: at most 32"), std::string::npos)
      << parsed.errors[0].message;
  try {
    merge_patch("{}", deep);
    FAIL() << "a 100 000-level patch was merged";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("the overrides nests 100000 levels"),
              std::string::npos)
        << error.what();
  }
  EXPECT_NO_THROW(merge_patch("{}", R"({"a": {"b": {"c": 1}}})"));
}

TEST(MergePatch, ANumberBeyondDoubleRangeIsInvalidArgumentNotAnotherException) {
  EXPECT_THROW(merge_patch("{}", R"({"end_s": 1e400})"), std::invalid_argument);
}

TEST(MergePatch, NullDeletesAndObjectsMerge) {
  const std::string patched =
      merge_patch(R"({"a": 1, "b": {"c": 2, "d": 3}})", R"({"a": null, "b": {"c": 5}})");
  EXPECT_EQ(patched, "{\n  \"b\": {\n    \"c\": 5,\n    \"d\": 3\n  }\n}\n");
  EXPECT_THROW(merge_patch("{", "{}"), std::invalid_argument);
}

TEST(MergePatch, ChangingTheKindReplacesTheObject) {
  const std::string patched =
      merge_patch(R"({"remedy": {"kind": "tc_model", "contact_duration_s": 1e-5}, "n": 1})",
                  R"({"remedy": {"kind": "none"}})");
  EXPECT_EQ(patched, "{\n  \"remedy\": {\n    \"kind\": \"none\"\n  },\n  \"n\": 1\n}\n");
  const std::string same_kind =
      merge_patch(R"({"r": {"kind": "a", "x": 1}})", R"({"r": {"kind": "a", "y": 2}})");
  EXPECT_NE(same_kind.find("\"x\": 1"), std::string::npos);
}

// One bad case: a merge patch of the minimal case (or, for text JSON cannot express, the whole
// document), the JSON pointer of the one error it must give, and a word the message must hold.
struct BadCase {
  const char* label;
  const char* patch;
  const char* pointer;
  const char* message_part;
  bool whole_document = false;
};

// clang-format off
const BadCase kBadCases[] = {
  {"negative width", R"({"domain": {"width_m": -1}})", "/domain/width_m", "allowed: [0.0001, 100] m"},
  {"zero height", R"({"domain": {"height_m": 0}})", "/domain/height_m", "out of range"},
  {"width as text", R"({"domain": {"width_m": "wide"}})", "/domain/width_m", "got a string"},
  {"domain missing", R"({"domain": null})", "/domain", "required"},
  {"end time missing", R"({"time": {"end_s": null}})", "/time/end_s", "required"},
  {"zero time step", R"({"time": {"dt_s": 0}})", "/time/dt_s", "allowed: (0, 1] s"},
  {"fractional cell count", R"({"gas": {"grid": {"nx": 22.5}}})", "/gas/grid/nx", "integer"},
  {"zero cells", R"({"gas": {"grid": {"ny": 0}}})", "/gas/grid/ny", "[1, 1048576]"},
  {"too many cells", R"({"gas": {"grid": {"nx": 4096, "ny": 4096}},
      "species": [{"name": "sand", "diameter_m": 1e-6, "density_kg_m3": 2650}]})", "/gas/grid", "limit"},
  {"cells smaller than particles", R"({"gas": {"grid": {"nx": 200}}})", "/gas/grid",
   "allowed: nx <= 100, ny <= 540"},
  {"gas density near zero", R"({"gas": {"density_kg_m3": 1e-300}})", "/gas/density_kg_m3",
   "allowed: [0.001, 10000] kg/m^3"},
  {"particle density near zero", R"({"species": [{"name": "sand", "diameter_m": 7e-4, "density_kg_m3": 1e-300}]})",
   "/species/0/density_kg_m3", "allowed: [1, 100000] kg/m^3"},
  {"duplicate key", R"({"domain": {"width_m": 0.07, "height_m": 0.378, "width_m": 0.08},
      "gas": {"density_kg_m3": 0.32, "viscosity_pa_s": 4.552e-5, "grid": {"nx": 22, "ny": 44}},
      "time": {"end_s": 0.1}})", "/domain/width_m", "given twice", true},
  {"duplicate key in a list", R"({"domain": {"width_m": 0.07, "height_m": 0.378}, "gas": null,
      "species": [{"name": "a", "diameter_m": 1e-3, "density_kg_m3": 1},
                  {"name": "b", "name": "c", "diameter_m": 1e-3, "density_kg_m3": 1}],
      "time": {"end_s": 0.1}})", "/species/1/name", "given twice", true},
  {"inflow without an outlet", R"({"boundaries": {"top": {"kind": "wall"}}, "feed": {"side": "bottom"}})",
   "/boundaries", "no side is an outlet"},
  {"negative inflow", R"({"boundaries": {"bottom": {"inflow_velocity_m_s": -6.5}}})",
   "/boundaries/bottom/inflow_velocity_m_s", "allowed: [0, 1000] m/s"},
  {"periodic gas under gravity", R"({"boundaries": {"left": {"kind": "periodic"}, "right": {"kind": "periodic"},
      "bottom": {"kind": "periodic", "inflow_velocity_m_s": null}, "top": {"kind": "periodic"}},
      "feed": null})", "/gravity_m_s2", "without bound"},
  {"contact duration beyond the step", R"({"collisions": {"collapse_remedy": {"kind": "tc_model", "contact_duration_s": 1e-4}}})",
   "/collisions/collapse_remedy/contact_duration_s", "allowed: < time.dt_s (5e-05 s)"},
  {"NaN density", R"({"domain": {"width_m": 0.07, "height_m": 0.378}, "gas": {"density_kg_m3": NaN,
      "viscosity_pa_s": 4.552e-5, "grid": {"nx": 22, "ny": 44}}, "time": {"end_s": 0.1}})",
   "/gas/density_kg_m3", "non-finite", true},
  {"infinite viscosity", R"({"domain": {"width_m": 0.07, "height_m": 0.378}, "gas": {"density_kg_m3": 1,
      "viscosity_pa_s": Infinity, "grid": {"nx": 22, "ny": 44}}, "time": {"end_s": 0.1}})",
   "/gas/viscosity_pa_s", "non-finite", true},
  {"overflowing number", R"({"domain": {"width_m": 1e400}})", "", "number overflow", true},
  {"negative diameter", R"({"species": [{"name": "sand", "diameter_m": -7e-4, "density_kg_m3": 2650}]})",
   "/species/0/diameter_m", "out of range"},
  {"species name not a name", R"({"species": [{"name": "Sand!", "diameter_m": 7e-4, "density_kg_m3": 2650}]})",
   "/species/0/name", "not a name"},
  {"duplicate species", R"({"species": [{"name": "sand", "diameter_m": 7e-4, "density_kg_m3": 2650},
      {"name": "sand", "diameter_m": 1e-3, "density_kg_m3": 2650}], "feed": null,
      "initial_particles": null})", "/species/1/name", "duplicate"},
  {"too many species", R"({"species": [{"name": "a", "diameter_m": 1e-3, "density_kg_m3": 1},
      {"name": "b", "diameter_m": 1e-3, "density_kg_m3": 1}, {"name": "c", "diameter_m": 1e-3, "density_kg_m3": 1},
      {"name": "d", "diameter_m": 1e-3, "density_kg_m3": 1}, {"name": "e", "diameter_m": 1e-3, "density_kg_m3": 1},
      {"name": "f", "diameter_m": 1e-3, "density_kg_m3": 1}, {"name": "g", "diameter_m": 1e-3, "density_kg_m3": 1},
      {"name": "h", "diameter_m": 1e-3, "density_kg_m3": 1}, {"name": "i", "diameter_m": 1e-3, "density_kg_m3": 1}]})",
   "/species", "from 0 to 8"},
  {"restitution above 1", R"({"collisions": {"particle_particle": {"restitution": 1.5}}})",
   "/collisions/particle_particle/restitution", "allowed: [0, 1]"},
  {"negative wall restitution", R"({"collisions": {"particle_wall": {"restitution": -0.1}}})",
   "/collisions/particle_wall/restitution", "allowed: [0, 1]"},
  {"negative friction", R"({"collisions": {"particle_particle": {"friction": -0.3}}})",
   "/collisions/particle_particle/friction", "allowed: [0, 10]"},
  {"tangential restitution above 1", R"({"collisions": {"particle_wall": {"tangential_restitution": 2}}})",
   "/collisions/particle_wall/tangential_restitution", "allowed: [0, 1]"},
  {"collisions switch as text", R"({"collisions": {"enabled": "yes"}})", "/collisions/enabled",
   "true or false"},
  {"misspelt key", R"({"collisions": {"particle_particle": {"restitutoin": 0.9}}})",
   "/collisions/particle_particle/restitutoin", "nearest known key: \"restitution\""},
  {"unknown top-level key", R"({"gravity": [0, -9.81]})", "/gravity",
   "nearest known key: \"gravity_m_s2\""},
  {"unknown boundary kind", R"({"boundaries": {"bottom": {"kind": "inlet"}}})", "/boundaries/bottom/kind",
   "allowed: \"wall\", \"velocity_inlet\", \"outlet\", \"periodic\""},
  {"member of another kind", R"({"boundaries": {"top": {"kind": "outlet", "tangential_velocity_m_s": 1}}})",
   "/boundaries/top/tangential_velocity_m_s", "applies only to kind \"wall\", not to \"outlet\""},
  {"periodic without its pair", R"({"boundaries": {"left": {"kind": "periodic"}}})", "/boundaries/left/kind",
   "opposite side (right)"},
  {"inlet with two profiles", R"({"boundaries": {"bottom": {"inflow_profile": [
      {"position_m": 0, "inflow_velocity_m_s": 6}, {"position_m": 0.07, "inflow_velocity_m_s": 7}]}}})",
   "/boundaries/bottom", "only one of"},
  {"inlet without velocity", R"({"boundaries": {"bottom": {"inflow_velocity_m_s": null}}})",
   "/boundaries/bottom", "give one of"},
  {"profile not increasing", R"({"boundaries": {"bottom": {"inflow_velocity_m_s": null, "inflow_profile": [
      {"position_m": 0.05, "inflow_velocity_m_s": 6}, {"position_m": 0.01, "inflow_velocity_m_s": 7}]}}})",
   "/boundaries/bottom/inflow_profile/1/position_m", "increase strictly"},
  {"inlet without gas", R"({"$null": ["/gas"], "boundaries": {"top": {"kind": "wall"}}})", "/boundaries/bottom/kind",
   "needs a gas"},
  {"coupling without gas", R"({"$null": ["/gas"], "boundaries": {"bottom": {"kind": "wall", "inflow_velocity_m_s": null}},
      "coupling": {"mode": "two_way"}})", "/coupling/mode", "only \"none\""},
  {"unknown drag law", R"({"coupling": {"drag_law": "ergun"}})", "/coupling/drag_law", "allowed: \"wen_yu\""},
  {"sleepers woken by their own landings", R"({"collisions": {"sleep": {"speed_m_s": 0.1, "wake_speed_m_s": 0.05}}})",
   "/collisions/sleep/wake_speed_m_s", ">= speed_m_s (0.1 m/s)"},
  {"sleep without gravity", R"({"gravity_m_s2": [0, 0], "collisions": {"sleep": {}}})", "/collisions/sleep",
   "needs gravity"},
  {"buoyancy counted twice", R"({"coupling": {"gas_pressure_gradient": "grad_p", "pressure_gradient_force": true}})",
   "/coupling/pressure_gradient_force", "count buoyancy twice"},
  {"undisturbed velocity one-way", R"({"coupling": {"mode": "one_way", "undisturbed_gas_velocity": true}})",
   "/coupling/undisturbed_gas_velocity", "unless coupling.mode is \"two_way\""},
  {"undisturbed velocity on a short period", R"({"boundaries": {"left": {"kind": "periodic"},
      "right": {"kind": "periodic"}}, "gas": {"grid": {"nx": 2}},
      "coupling": {"undisturbed_gas_velocity": true}})",
   "/coupling/undisturbed_gas_velocity", "at least 3 cells along a periodic axis"},
  {"porosity floor of 1", R"({"coupling": {"porosity_floor": 1.0}})", "/coupling/porosity_floor",
   "allowed: [0.05, 1)"},
  {"unknown collapse remedy", R"({"collisions": {"collapse_remedy": {"kind": "tc"}}})",
   "/collisions/collapse_remedy/kind", "nearest: \"tc_model\""},
  {"unknown value names the containing one", R"({"boundaries": {"bottom": {"kind": "inlet"}}})",
   "/boundaries/bottom/kind", "nearest: \"velocity_inlet\""},
  {"remedy parameter of another kind", R"({"collisions": {"collapse_remedy": {"kind": "tc_model",
      "normal_velocity_m_s": 0.01}}})", "/collisions/collapse_remedy/normal_velocity_m_s",
   "applies only to kind \"restitution_threshold\""},
  {"zero runaway guard", R"({"collisions": {"max_collisions_per_particle_per_step": 0}})",
   "/collisions/max_collisions_per_particle_per_step", "[1, 1000000]"},
  {"pair override of unknown species", R"({"collisions": {"pair_overrides": [{"species": ["sand", "sant"]}]}})",
   "/collisions/pair_overrides/0/species/1", "nearest: \"sand\""},
  {"pair override of three", R"({"collisions": {"pair_overrides": [{"species": ["sand", "sand", "sand"]}]}})",
   "/collisions/pair_overrides/0/species", "exactly 2"},
  {"wall override twice", R"({"collisions": {"wall_overrides": [{"species": "sand"}, {"species": "sand"}]}})",
   "/collisions/wall_overrides/1/species", "overridden twice"},
  {"bed beyond the domain", R"({"initial_particles": {"random_beds": [{"count": 100,
      "region": {"x_min_m": 0, "x_max_m": 0.08, "y_min_m": 0, "y_max_m": 0.03}}]}})",
   "/initial_particles/random_beds/0/region/x_max_m", "outside the domain"},
  {"bed region inverted", R"({"initial_particles": {"random_beds": [{"count": 100,
      "region": {"x_min_m": 0.05, "x_max_m": 0.01, "y_min_m": 0, "y_max_m": 0.03}}]}})",
   "/initial_particles/random_beds/0/region/x_max_m", "greater than x_min_m"},
  {"beds that cannot fit together", R"({"initial_particles": {"random_beds": [
      {"count": 2500, "region": {"x_min_m": 0, "x_max_m": 0.07, "y_min_m": 0, "y_max_m": 0.03}},
      {"count": 2500, "region": {"x_min_m": 0, "x_max_m": 0.07, "y_min_m": 0, "y_max_m": 0.03}}]}})",
   "/initial_particles/random_beds/1/count", "with the earlier beds"},
  {"bed that cannot fit", R"({"initial_particles": {"random_beds": [{"count": 5000,
      "region": {"x_min_m": 0, "x_max_m": 0.07, "y_min_m": 0, "y_max_m": 0.03}}]}})",
   "/initial_particles/random_beds/0/count", "at most 0.5"},
  {"bed region thinner than a particle", R"({"initial_particles": {"random_beds": [{"count": 1,
      "region": {"x_min_m": 0, "x_max_m": 0.07, "y_min_m": 0, "y_max_m": 0.0005}}]}})",
   "/initial_particles/random_beds/0/region", "smaller than the largest particle"},
  {"bed fraction of unknown species", R"({"initial_particles": {"random_beds": [{"count": 10,
      "number_fractions": {"sant": 1}, "region": {"x_min_m": 0, "x_max_m": 0.07, "y_min_m": 0, "y_max_m": 0.03}}]}})",
   "/initial_particles/random_beds/0/number_fractions/sant", "nearest: \"sand\""},
  {"fractions not summing to 1", R"({"species": [{"name": "sand", "diameter_m": 7e-4, "density_kg_m3": 2650},
      {"name": "alumina", "diameter_m": 1.2e-3, "density_kg_m3": 1350}], "initial_particles": null,
      "feed": {"number_fractions": {"sand": 0.5, "alumina": 0.4}}})", "/feed/number_fractions", "sum to 0.9"},
  {"fractions missing with two species", R"({"species": [{"name": "sand", "diameter_m": 7e-4, "density_kg_m3": 2650},
      {"name": "alumina", "diameter_m": 1.2e-3, "density_kg_m3": 1350}], "initial_particles": null})",
   "/feed/number_fractions", "more than one species"},
  {"fraction above 1", R"({"feed": {"number_fractions": {"sand": 1.5}}})", "/feed/number_fractions/sand",
   "allowed: [0, 1]"},
  {"explicit particle through the wall", R"({"initial_particles": {"particles": [
      {"position_m": [0.0001, 0.1], "species": "sand"}]}})",
   "/initial_particles/particles/0/position_m/0", "outside the domain"},
  {"explicit particles overlapping", R"({"initial_particles": {"particles": [
      {"position_m": [0.01, 0.1], "species": "sand"}, {"position_m": [0.0105, 0.1], "species": "sand"}]}})",
   "/initial_particles/particles/1", "overlaps /initial_particles/particles/0"},
  {"explicit particle of unknown species", R"({"initial_particles": {"particles": [
      {"position_m": [0.01, 0.1], "species": "glass"}]}})", "/initial_particles/particles/0/species",
   "unknown species"},
  {"explicit position of one component", R"({"initial_particles": {"particles": [
      {"position_m": [0.01], "species": "sand"}]}})", "/initial_particles/particles/0/position_m",
   "expected [x, y]"},
  {"feed with two rates", R"({"feed": {"mass_rate_kg_s_per_m": 0.1}})", "/feed", "only one of"},
  {"feed without a rate", R"({"feed": {"particles_per_s": null}})", "/feed", "give one of"},
  {"feed through a periodic side", R"({"boundaries": {"left": {"kind": "periodic"}, "right": {"kind": "periodic"}},
      "feed": {"side": "left", "velocity_m_s": [0.5, 0]}})", "/feed/side", "periodic"},
  {"feed at a side that removes particles", R"({"feed": {"side": "top", "velocity_m_s": [0, -0.5]}})",
   "/feed/side", "removes particles"},
  {"feed moving out of the domain", R"({"feed": {"velocity_m_s": [0, -0.5]}})", "/feed/velocity_m_s",
   "must exceed velocity_disturbance_m_s"},
  {"feed disturbance beyond its speed", R"({"feed": {"velocity_disturbance_m_s": 1}})", "/feed/velocity_m_s",
   "must exceed velocity_disturbance_m_s (1 m/s)"},
  {"feed beyond its opening's capacity", R"({"feed": {"particles_per_s": 1e6}})", "/feed/particles_per_s",
   "more than the 45472"},
  {"feed opening starting beyond the side", R"({"feed": {"from_m": 0.08}})", "/feed/from_m", "not on the side"},
  {"feed opening beyond the side", R"({"feed": {"to_m": 0.1}})", "/feed/to_m", "beyond the side"},
  {"feed after the run", R"({"feed": {"start_s": 0.2}})", "/feed/start_s", "after the run ends"},
  {"feed as a number", R"({"feed": 5})", "/feed", "expected an object"},
  {"feed beyond the particle limit", R"({"feed": {"particles_per_s": 2.5e7, "velocity_m_s": [0, 300]}})",
   "/feed/particles_per_s", "at most 2000000"},
  {"too many steps", R"({"time": {"dt_s": 1e-9, "end_s": 1}, "collisions": {"collapse_remedy": {"kind": "none"}}})",
   "/time/dt_s", "steps"},
  {"run too long", R"({"time": {"end_s": 20000, "dt_s": 0.01}, "feed": null,
      "output": {"snapshot_interval_s": 10, "checkpoint_interval_s": 10}})", "/time/end_s", "limit"},
  {"too many snapshots", R"({"time": {"end_s": 10}, "output": {"snapshot_interval_s": 5e-4}})",
   "/output/snapshot_interval_s", "at most 10000"},
  {"seed written as a huge decimal", R"({"seed": 1e18})", "/seed", "beyond 2^53"},
  {"snapshots faster than steps", R"({"output": {"snapshot_interval_s": 1e-6}})",
   "/output/snapshot_interval_s", "shorter than the time step"},
  {"gas field listed twice", R"({"output": {"gas_fields": ["porosity", "porosity"]}})",
   "/output/gas_fields/1", "listed twice"},
  {"unknown gas field", R"({"output": {"gas_fields": ["velocity"]}})", "/output/gas_fields/0",
   "unknown value"},
  {"gravity of one component", R"({"gravity_m_s2": [0]})", "/gravity_m_s2", "expected [x, y]"},
  {"gravity component as text", R"({"gravity_m_s2": [0, "down"]})", "/gravity_m_s2/1", "got a string"},
  {"future schema version", R"({"schema_version": 2})", "/schema_version", "[1, 1]"},
  {"negative seed", R"({"seed": -1})", "/seed", "integer >= 0"},
  {"seed beyond integers", R"({"seed": 1e30})", "/seed", "integer"},
  {"name too long", R"({"name": "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa"})",
   "/name", "at most 80"},
  {"not JSON", "{\"domain\": ", "", "not valid JSON", true},
  {"not an object", "[1, 2]", "", "must be a JSON object", true},
};
// clang-format on

class BadCaseTest : public testing::TestWithParam<BadCase> {};

void PrintTo(const BadCase& bad, std::ostream* out) {
  *out << bad.label;
}

TEST_P(BadCaseTest, GivesOneErrorAtItsPointer) {
  const BadCase& bad = GetParam();
  const std::string text = bad.whole_document ? std::string(bad.patch) : patched_case(bad.patch);
  const CaseParseResult result = parse_case(text);
  ASSERT_FALSE(result.ok()) << bad.label;
  ASSERT_EQ(result.errors.size(), 1U) << bad.label << describe(result);
  EXPECT_EQ(result.errors[0].pointer, bad.pointer) << bad.label << describe(result);
  EXPECT_NE(result.errors[0].message.find(bad.message_part), std::string::npos)
      << bad.label << ": \"" << bad.message_part << "\" not in" << describe(result);
}

std::string case_name(const testing::TestParamInfo<BadCase>& info) {
  std::string name = info.param.label;
  std::replace_if(
      name.begin(), name.end(), [](char c) { return !std::isalnum(c); }, '_');
  return name;
}

INSTANTIATE_TEST_SUITE_P(Table, BadCaseTest, testing::ValuesIn(kBadCases), case_name);

}  // namespace
}  // namespace riser
