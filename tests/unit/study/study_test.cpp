// Studies (sim/study/study.cpp): a base case, its variations (named merge patches, or the
// cartesian product of axes) and N seeds expand to the runs they promise, each a valid case with
// its own seed; a study that cannot run is refused whole, before anything runs, with errors that
// name the member and the pointer; the limits hold.

#include "sim/study/study.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <set>

#include "sim/case/case_json.hpp"
#include "sim/case/presets.hpp"
#include "sim/core/text_file.hpp"

namespace riser {
namespace {

bool has_error(const StudyParseResult& r, const std::string& pointer, const std::string& part) {
  for (const CaseError& e : r.errors)
    if (e.pointer == pointer && e.message.find(part) != std::string::npos) return true;
  return false;
}

std::string errors_of(const StudyParseResult& r) {
  std::string text;
  for (const CaseError& e : r.errors)
    text += "\n  " + e.to_string();
  return text;
}

TEST(Study, NamedMembersPatchTheResolvedBaseAndEachSeedIsARun) {
  const StudyParseResult r = parse_study(R"({
      "name": "restitution", "base": {"preset": "inelastic",
                                      "overrides": {"time": {"end_s": 0.3}}},
      "members": [{"name": "elastic", "patch": {"collisions": {"particle_particle":
                      {"restitution": 1.0}}}},
                  {"name": "e = 0.7", "patch": {"collisions": {"particle_particle":
                      {"restitution": 0.7}}}}],
      "seeds": 3, "first_seed": 10})");
  ASSERT_TRUE(r.ok()) << errors_of(r);
  const Study& s = *r.value;
  EXPECT_EQ(s.name, "restitution");
  ASSERT_EQ(s.members.size(), 2u);
  EXPECT_EQ(s.members[0].name, "elastic");
  EXPECT_EQ(s.members[0].spec.collisions.particle_particle.restitution, 1.0);
  EXPECT_EQ(s.members[1].spec.collisions.particle_particle.restitution, 0.7);
  EXPECT_EQ(s.members[1].spec.time.end_s, 0.3) << "the base's overrides carry to every member";
  // The default window: the last two thirds of the run.
  EXPECT_NEAR(s.members[0].window_from_s, 0.1, 1e-15);
  EXPECT_EQ(s.members[0].window_to_s, 0.3);
  const std::vector<StudyRun> runs = s.runs();
  ASSERT_EQ(runs.size(), 6u);
  std::set<std::pair<std::size_t, std::int64_t>> seen;
  for (const StudyRun& run : runs) {
    EXPECT_EQ(run.spec.seed, run.seed);
    EXPECT_EQ(run.spec.collisions.particle_particle.restitution,
              s.members[run.member].spec.collisions.particle_particle.restitution);
    seen.insert({run.member, run.seed});
  }
  EXPECT_EQ(seen.size(), 6u);
  EXPECT_EQ(runs.front().seed, 10);
  EXPECT_EQ(runs.back().seed, 12);
}

TEST(Study, AxesTakeTheCartesianProductAndNameEachMemberByItsValues) {
  const StudyParseResult r = parse_study(R"({
      "name": "knobs", "base": {"preset": "inelastic"},
      "axes": [{"pointer": "/collisions/particle_particle/restitution", "values": [0.8, 0.9, 1.0]},
               {"pointer": "/coupling/porosity_exponent", "values": [2.65, 4.7]}],
      "window": {"from_s": 0.4, "to_s": 1.2}})");
  ASSERT_TRUE(r.ok()) << errors_of(r);
  const Study& s = *r.value;
  ASSERT_EQ(s.members.size(), 6u);
  EXPECT_EQ(s.members[0].name, "restitution = 0.8, porosity_exponent = 2.65");
  EXPECT_EQ(s.members[5].name, "restitution = 1.0, porosity_exponent = 4.7");
  std::set<std::pair<double, double>> pairs;
  for (const StudyMember& m : s.members) {
    pairs.insert(
        {m.spec.collisions.particle_particle.restitution, m.spec.coupling.porosity_exponent});
    EXPECT_EQ(m.window_from_s, 0.4);
    EXPECT_EQ(m.window_to_s, 1.2);
  }
  EXPECT_EQ(pairs.size(), 6u) << "every combination once";
  EXPECT_EQ(s.seeds, 1);
  EXPECT_EQ(s.runs().size(), 6u);
}

TEST(Study, AMemberThatDoesNotValidateIsNamedWithTheCasesPointer) {
  const StudyParseResult r = parse_study(R"({
      "name": "bad", "base": {"preset": "inelastic"},
      "members": [{"name": "fine", "patch": {}},
                  {"name": "negative", "patch": {"collisions": {"particle_particle":
                      {"restitution": -0.5}}}}]})");
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(
      has_error(r, "/members/1", "member \"negative\": /collisions/particle_particle/restitution"))
      << errors_of(r);
  const StudyParseResult axis = parse_study(R"({
      "name": "bad axis", "base": {"preset": "inelastic"},
      "axes": [{"pointer": "/time/dt_s", "values": [5e-5, -1]}]})");
  ASSERT_FALSE(axis.ok());
  EXPECT_TRUE(has_error(axis, "/axes", "member \"dt_s = -1\": /time/dt_s")) << errors_of(axis);
}

TEST(Study, TheStudyItselfIsCheckedMemberByMember) {
  const StudyParseResult r = parse_study(R"({
      "base": {"preset": "no_such_preset"},
      "members": [{"name": "a", "patch": 3}, {"name": "a", "patch": {}}, {"patch": {}}],
      "seeds": 0, "colour": "red"})");
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(has_error(r, "/name", "required")) << errors_of(r);
  EXPECT_TRUE(has_error(r, "/base/preset", "inelastic")) << errors_of(r);
  EXPECT_TRUE(has_error(r, "/members/0/patch", "object")) << errors_of(r);
  EXPECT_TRUE(has_error(r, "/members/1/name", "taken")) << errors_of(r);
  EXPECT_TRUE(has_error(r, "/members/2/name", "required")) << errors_of(r);
  EXPECT_TRUE(has_error(r, "/seeds", "[1, 100]")) << errors_of(r);
  EXPECT_TRUE(has_error(r, "/colour", "unknown key")) << errors_of(r);
  const StudyParseResult both = parse_study(R"({"name": "x", "base": {"preset": "inelastic"},
      "members": [{"name": "a", "patch": {}}], "axes": []})");
  EXPECT_TRUE(has_error(both, "", "either")) << errors_of(both);
  const StudyParseResult missing = parse_study(R"({"name": "x", "base": {"preset": "inelastic"},
      "axes": [{"pointer": "/collisions/no_such_member", "values": [1]}]})");
  EXPECT_TRUE(has_error(missing, "/axes/0/pointer", "no member")) << errors_of(missing);
  const StudyParseResult window = parse_study(R"({"name": "x", "base": {"preset": "inelastic"},
      "window": {"from_s": 0.5, "to_s": 2.0}})");
  EXPECT_TRUE(has_error(window, "/window/to_s", "ends at 1.2 s")) << errors_of(window);
  for (const char* text : {"", "[]", "{", "null", "{\"name\": 1}"})
    EXPECT_FALSE(parse_study(text).ok()) << text;
}

TEST(Study, AnArrayIndexBeyondAnyArrayNamesNoMemberAndIsNoException) {
  // Once a 500 from riserd and a SIGABRT from riser study: nlohmann throws on such an index.
  for (const char* pointer : {"/species/99999999999999999999", "/species/18446744073709551616",
                              "/species/2", "/species/-", "/species/01"}) {
    const std::string text = std::string(R"({"name": "x", "base": {"preset": "inelastic"},
        "axes": [{"pointer": ")") +
                             pointer + R"(", "values": [1]}]})";
    StudyParseResult r;
    ASSERT_NO_THROW(r = parse_study(text)) << pointer;
    EXPECT_TRUE(has_error(r, "/axes/0/pointer", "no member")) << pointer << errors_of(r);
  }
}

TEST(Study, TheLastSeedFitsACaseSeed) {
  // Once accepted, making a run with seed -2^63 that a direct submission refuses.
  const auto study = [](const std::string& seeds) {
    return parse_study(R"({"name": "x", "base": {"preset": "inelastic"}, )" + seeds + "}");
  };
  const StudyParseResult over = study(R"("first_seed": 9223372036854775807, "seeds": 3)");
  EXPECT_TRUE(has_error(over, "/first_seed", "[0, 9223372036854775805]")) << errors_of(over);
  const StudyParseResult unsigned_over = study(R"("first_seed": 18446744073709551615)");
  EXPECT_TRUE(has_error(unsigned_over, "/first_seed", "beyond 2^63 - 1"))
      << errors_of(unsigned_over);
  EXPECT_FALSE(study(R"("first_seed": -1)").ok());
  const StudyParseResult edge = study(R"("first_seed": 9223372036854775805, "seeds": 3)");
  ASSERT_TRUE(edge.ok()) << errors_of(edge);
  EXPECT_EQ(edge.value->runs().back().seed, std::numeric_limits<std::int64_t>::max());
}

TEST(Study, TheLimitsHold) {
  StudyLimits limits;
  limits.max_members = 4;
  limits.max_runs = 10;
  const StudyParseResult wide = parse_study(R"({"name": "x", "base": {"preset": "inelastic"},
      "axes": [{"pointer": "/seed", "values": [1, 2, 3]}, {"pointer": "/time/dt_s",
               "values": [5e-5, 1e-4]}]})",
                                            limits);
  EXPECT_TRUE(has_error(wide, "/axes", "at most 4")) << errors_of(wide);
  const StudyParseResult many = parse_study(R"({"name": "x", "base": {"preset": "inelastic"},
      "axes": [{"pointer": "/time/dt_s", "values": [5e-5, 1e-4, 2e-4]}], "seeds": 4})",
                                            limits);
  EXPECT_TRUE(has_error(many, "/seeds", "12 runs; allowed: at most 10")) << errors_of(many);
}

TEST(Study, EveryNamedStudyOfConfigsIsValid) {
  const std::filesystem::path studies = std::filesystem::path(RISER_SOURCE_DIR) / "configs/studies";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(studies)) {
    const StudyParseResult r = parse_study(read_text_file(entry.path()).value_or(""));
    EXPECT_TRUE(r.ok()) << entry.path() << errors_of(r);
    EXPECT_GE(r.ok() ? r.value->seeds : 0, 5) << entry.path() << ": a figure is a mean over seeds";
    ++count;
  }
  EXPECT_GE(count, 2);
}

// Each member of the paper's sensitivity study is its preset, to the last default: the members'
// merge patches over inelastic were made from the presets, and must stay in step with them.
TEST(Study, ThePaperSensitivityStudyIsThePapersSevenPresets) {
  const StudyParseResult r = parse_study(read_text_file(std::filesystem::path(RISER_SOURCE_DIR) /
                                                        "configs/studies/paper_sensitivity.json")
                                             .value_or(""));
  ASSERT_TRUE(r.ok()) << errors_of(r);
  ASSERT_EQ(r.value->members.size(), 7u);
  for (const StudyMember& member : r.value->members) {
    const Preset* preset = find_preset(member.name);
    ASSERT_NE(preset, nullptr) << member.name;
    Case expected = *parse_case(preset->json).value;
    Case got = member.spec;
    got.name = expected.name;
    got.description = expected.description;
    got.seed = expected.seed;
    EXPECT_EQ(write_case_json(got), write_case_json(expected)) << member.name;
  }
}

}  // namespace
}  // namespace riser
