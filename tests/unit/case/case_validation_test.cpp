// Checks between members of a case (sim/case/case_validation.cpp and the topic checks it runs,
// check_domain.cpp, check_particles.cpp and check_time.cpp).

#include "sim/case/case_validation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "sim/case/case_json.hpp"
#include "sim/case/species_split.hpp"
#include "tests/support/case_text.hpp"

namespace riser {
namespace {

using test::patched_case;

// The bed-fit rule is the area fraction of the disks in their region against
// kMaxRandomBedAreaFraction, below the random-sequential-addition jamming limit of 0.547.
std::string bed_of(std::int64_t count) {
  return patched_case(
      R"({"initial_particles": {"random_beds": [{"count": )" + std::to_string(count) +
      R"(, "region": {"x_min_m": 0, "x_max_m": 0.01, "y_min_m": 0, "y_max_m": 0.01}}]}})");
}

TEST(RandomBedFit, AcceptsJustBelowTheLimitAndRejectsJustAbove) {
  const double disk_area = std::numbers::pi * 3.5e-4 * 3.5e-4;
  const double region_area = 1e-4;
  const auto limit_count =
      static_cast<std::int64_t>(kMaxRandomBedAreaFraction * region_area / disk_area);
  EXPECT_TRUE(parse_case(bed_of(limit_count)).ok());
  const CaseParseResult over = parse_case(bed_of(limit_count + 1));
  ASSERT_EQ(over.errors.size(), 1U);
  EXPECT_EQ(over.errors[0].pointer, "/initial_particles/random_beds/0/count");
}

std::string bed_of_mass(const std::string& mass_member) {
  return patched_case(
      R"({"initial_particles": {"random_beds": [{)" + mass_member +
      R"(, "region": {"x_min_m": 0, "x_max_m": 0.07, "y_min_m": 0, "y_max_m": 0.1}}]}})");
}

TEST(RandomBedMass, ResolvesToTheNearestCountAndFitsAsTheCountWould) {
  const CaseParseResult weighed = parse_case(bed_of_mass(R"("mass_kg_per_m": 4.272)"));
  ASSERT_TRUE(weighed.ok()) << weighed.errors[0].to_string();
  EXPECT_EQ(
      bed_particle_count(weighed.value->initial_particles.random_beds[0], weighed.value->species),
      6283);  // 4.272 kg/m over 6.7989e-4 kg/m per 0.7 mm sand particle
  // Half the room of the region at most: 0.5 * 0.007 m^2 / (pi 3.5e-4^2) = 9095 particles.
  const CaseParseResult crowded = parse_case(bed_of_mass(R"("mass_kg_per_m": 7)"));
  ASSERT_EQ(crowded.errors.size(), 1U);
  EXPECT_EQ(crowded.errors[0].pointer, "/initial_particles/random_beds/0/mass_kg_per_m");
  EXPECT_NE(crowded.errors[0].message.find("lower the mass"), std::string::npos);
  EXPECT_NE(crowded.errors[0].message.find(" kg/m): enlarge"), std::string::npos)
      << crowded.errors[0].message;
}

TEST(RandomBedMass, LessThanHalfAParticleIsRefusedWithTheAllowedRange) {
  const CaseParseResult tiny = parse_case(bed_of_mass(R"("mass_kg_per_m": 1e-4)"));
  ASSERT_EQ(tiny.errors.size(), 1U);
  EXPECT_EQ(tiny.errors[0].pointer, "/initial_particles/random_beds/0/mass_kg_per_m");
  EXPECT_NE(tiny.errors[0].message.find("allowed: a mass that rounds to 1 to 100000000 particles, "
                                        "[0.00033"),
            std::string::npos)
      << tiny.errors[0].message;
}

TEST(RandomBedMass, CountAndMassTogetherOrNeitherIsAnError) {
  EXPECT_FALSE(parse_case(bed_of_mass(R"("count": 10, "mass_kg_per_m": 1)")).ok());
  EXPECT_FALSE(parse_case(bed_of_mass(R"("velocity_disturbance_m_s": 0.05)")).ok());
}

std::string two_particles(double x0, double y0, double x1, double y1, bool periodic) {
  std::string boundaries =
      periodic ? R"("boundaries": {"left": {"kind": "periodic"}, "right": {"kind": "periodic"},
                                   "bottom": {"kind": "periodic", "inflow_velocity_m_s": null},
                                   "top": {"kind": "periodic"}},)"
               : R"("boundaries": {"bottom": {"kind": "wall", "inflow_velocity_m_s": null},
                                   "top": {"kind": "wall"}},)";
  auto position = [](double x, double y) {
    return "[" + spec::format_number(x) + ", " + spec::format_number(y) + "]";
  };
  return patched_case(R"({"$null": ["/gas"], "feed": null, )" + boundaries +
                      R"("initial_particles": {"random_beds": null, "particles": [
        {"position_m": )" +
                      position(x0, y0) + R"(, "species": "sand"},
        {"position_m": )" +
                      position(x1, y1) + R"(, "species": "sand"}]}})");
}

TEST(ExplicitParticles, TouchingIsAllowedOverlapIsNot) {
  EXPECT_TRUE(parse_case(two_particles(0.01, 0.1, 0.0107, 0.1, false)).ok());
  EXPECT_FALSE(parse_case(two_particles(0.01, 0.1, 0.01069, 0.1, false)).ok());
}

TEST(ExplicitParticles, OverlapAcrossPeriodicSidesIsFound) {
  // Domain 0.07 x 0.378; 0.7 mm particles 0.5 mm apart through the left-right seam, and through
  // the bottom-top seam.
  const CaseParseResult across_x = parse_case(two_particles(0.0002, 0.1, 0.0697, 0.1, true));
  ASSERT_EQ(across_x.errors.size(), 1U);
  EXPECT_EQ(across_x.errors[0].pointer, "/initial_particles/particles/1");
  const CaseParseResult across_y = parse_case(two_particles(0.03, 0.0002, 0.03, 0.3777, true));
  ASSERT_EQ(across_y.errors.size(), 1U);
  EXPECT_TRUE(parse_case(two_particles(0.0002, 0.1, 0.0690, 0.1, true)).ok());
}

TEST(ExplicitParticles, PeriodicSidesLetACentreSitOnTheSeam) {
  EXPECT_TRUE(parse_case(two_particles(0.0, 0.1, 0.03, 0.0, true)).ok());
  const CaseParseResult walls = parse_case(two_particles(0.0, 0.1, 0.03, 0.1, false));
  ASSERT_EQ(walls.errors.size(), 1U);
  EXPECT_EQ(walls.errors[0].pointer, "/initial_particles/particles/0/position_m/0");
}

TEST(SideLength, BottomAndTopSpanTheWidth) {
  const Domain domain{0.07, 0.378};
  EXPECT_EQ(side_length(domain, Side::bottom), 0.07);
  EXPECT_EQ(side_length(domain, Side::left), 0.378);
}

}  // namespace
}  // namespace riser

namespace riser {
namespace {

TEST(OutputIntervals, AnIntervalLeftAtItsDefaultBelowTheStepPointsAtTheStep) {
  // The output section may be absent altogether, so the error names the member that is there.
  const CaseParseResult defaulted = parse_case(patched_case(R"({"time": {"dt_s": 0.05}})"));
  ASSERT_FALSE(defaulted.ok());
  EXPECT_EQ(defaulted.errors.front().pointer, "/time/dt_s");
  EXPECT_NE(
      defaulted.errors.front().message.find("output.snapshot_interval_s (0.01 s, the default)"),
      std::string::npos)
      << defaulted.errors.front().message;
  const CaseParseResult given = parse_case(patched_case(
      R"({"time": {"dt_s": 0.05}, "output": {"snapshot_interval_s": 0.02, "checkpoint_interval_s": 0.5}})"));
  ASSERT_FALSE(given.ok());
  EXPECT_EQ(given.errors.front().pointer, "/output/snapshot_interval_s");
}

TEST(GasSolverSettings, AtMostFewerPisoCorrectorsThanAtLeastIsRefusedByName) {
  const CaseParseResult result = parse_case(patched_case(
      R"({"gas": {"solver": {"algorithm": "piso", "piso_correctors": 4, "max_piso_correctors": 3}}})"));
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.errors.front().pointer, "/gas/solver/max_piso_correctors");
  EXPECT_NE(result.errors.front().message.find("allowed: 4 to 50"), std::string::npos)
      << result.errors.front().message;
  EXPECT_TRUE(parse_case(patched_case(R"({"gas": {"solver": {"piso_correctors": 4,
      "max_piso_correctors": 4}}})"))
                  .ok());
}

// The first error of the minimal case with a return leg patched as `solids_return`.
CaseError return_error(const std::string& solids_return, const std::string& extra = "") {
  const CaseParseResult result =
      parse_case(patched_case(R"({)" + extra + R"("solids_return": )" + solids_return + "}"));
  EXPECT_FALSE(result.ok()) << solids_return;
  return result.errors.empty() ? CaseError{} : result.errors.front();
}

TEST(SolidsReturn, AValidReturnLegIsAcceptedWithItsOpeningFilledIn) {
  const CaseParseResult result = parse_case(patched_case(
      R"({"solids_return": {"delay_s": 0.2, "side": "left", "from_m": 0.01, "to_m": 0.04,
      "velocity_m_s": [0.5, 0]}})"));
  ASSERT_TRUE(result.ok()) << result.errors.front().to_string();
  EXPECT_EQ(result.value->solids_return->when_blocked, FeedBlocked::defer);
  const CaseParseResult whole_side = parse_case(patched_case(
      R"({"solids_return": {"delay_s": 0.2, "side": "bottom", "velocity_m_s": [0, 0.5]}})"));
  ASSERT_TRUE(whole_side.ok());
  EXPECT_EQ(whole_side.value->solids_return->to_m, 0.07);
}

TEST(SolidsReturn, EachBadMemberIsRefusedByItsPointerAndRange) {
  EXPECT_EQ(return_error(R"({"delay_s": 0, "side": "left", "velocity_m_s": [0.5, 0]})").pointer,
            "/solids_return/delay_s");
  EXPECT_EQ(return_error(R"({"side": "left", "velocity_m_s": [0.5, 0]})").pointer,
            "/solids_return/delay_s");
  EXPECT_EQ(return_error(R"({"delay_s": 0.1, "side": "top", "velocity_m_s": [0, -0.5]})").pointer,
            "/solids_return/side");
  const CaseError outward =
      return_error(R"({"delay_s": 0.1, "side": "left", "velocity_m_s": [-0.5, 0]})");
  EXPECT_EQ(outward.pointer, "/solids_return/velocity_m_s");
  EXPECT_NE(outward.message.find("must exceed velocity_disturbance_m_s"), std::string::npos)
      << outward.message;
  EXPECT_EQ(return_error(R"({"delay_s": 0.1, "side": "left", "from_m": 0.5,
      "velocity_m_s": [0.5, 0]})")
                .pointer,
            "/solids_return/from_m");
  EXPECT_EQ(return_error(R"({"delay_s": 0.1, "side": "left", "from_m": 0.01, "to_m": 0.0105,
      "velocity_m_s": [0.5, 0]})")
                .pointer,
            "/solids_return/to_m");
}

TEST(SolidsReturn, ALoopWithoutAnOutletThatRemovesIsRefused) {
  const CaseError error = return_error(R"({"delay_s": 0.1, "side": "left",
      "velocity_m_s": [0.5, 0]})",
                                       R"("boundaries": {"top": {"particles": "reflect"}},)");
  EXPECT_EQ(error.pointer, "/solids_return");
  EXPECT_NE(error.message.find("none would return"), std::string::npos) << error.message;
}

}  // namespace
}  // namespace riser
