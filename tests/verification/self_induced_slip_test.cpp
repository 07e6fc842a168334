// Self-induced slip (docs/coupling.md, self-induced slip and the undisturbed velocity): a particle
// two-way coupled to the gas spreads its drag back onto the faces it reads its gas velocity from
// (paper eqs 20-21), so it slows the gas it sees. Measured on the paper's grid (22 x 44 cells over
// 7 cm x 37.8 cm, the gas of Table 1, PISO at 5e-5 s), once one-way and once two-way, in two
// settings in which an isolated particle's slip is its terminal velocity (Schiller-Naumann, 6.09
// m/s for the 0.7 mm sand, 6.80 m/s for the 1.2 mm alumina):
// - hovering in gas rising at the terminal velocity: the difference of the gas velocities it
//   reads, over the terminal velocity, is the deficit of its slip against an isolated
//   particle's;
// - settling from its terminal velocity through still gas, and rising at its terminal velocity
//   in gas twice as fast (moving with the gas): the difference of its slips.
// By Newton's third law the deficit is positive. It depends on where the particle sits among the
// faces: least between two lattice lines of v faces (the drag split over two columns), most on
// a line and a face. coupling.undisturbed_gas_velocity adds the estimated disturbance back
// (sim/models/coupling/self_disturbance.hpp); the bounds on what it leaves are stated below.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <string>
#include <utility>

#include "sim/accuracy/references.hpp"
#include "sim/simulation.hpp"
#include "tests/support/scene.hpp"

namespace riser {
namespace {

struct Grain {
  const char* name;
  double diameter_m;
  double density_kg_m3;
};

const Grain kSand{"sand", 0.7e-3, 2650.0};
const Grain kAlumina{"alumina", 1.2e-3, 1350.0};

double terminal(const Grain& grain) {
  return terminal_velocity({grain.diameter_m, grain.density_kg_m3, 4.7, 9.81, {0.32, 4.552e-5}});
}

std::string number(double value) {
  return std::to_string(value);
}

// The reference case's riser, gas and solver with one particle and no feed, the gas entering at
// `inflow` and the particle placed at `position` with `velocity`.
Case one_particle(const Grain& grain, double inflow, Vec2 position, Vec2 velocity, const char* mode,
                  bool undisturbed, double end_s) {
  const std::string name = grain.name;
  return test::preset_case("inelastic", R"({"feed": null,
    "boundaries": {"bottom": {"inflow_velocity_m_s": )" +
                                            number(inflow) + R"(}},
    "gas": {"initial_velocity_m_s": [0, )" + number(inflow) +
                                            R"(]},
    "species": [{"name": ")" + name + R"(", "diameter_m": )" +
                                            number(grain.diameter_m) + R"(, "density_kg_m3": )" +
                                            number(grain.density_kg_m3) + R"(}],
    "coupling": {"mode": ")" + mode + R"(", "undisturbed_gas_velocity": )" +
                                            (undisturbed ? "true" : "false") + R"(},
    "initial_particles": {"random_beds": null,
      "particles": [{"position_m": [)" + number(position.x) +
                                            ", " + number(position.y) + R"(], "velocity_m_s": [)" +
                                            number(velocity.x) + ", " + number(velocity.y) +
                                            R"(], "species": ")" + name + R"("}]},
    "time": {"end_s": )" + number(end_s) + "}}");
}

// The particle's mean vertical slip (the gas velocity its drag took minus its own velocity)
// over the second half of the run, after the disturbance has settled (a cell is crossed in
// about 1 ms); and the largest momentum imbalance of a step.
struct SlipRun {
  double slip_m_s = 0.0;
  double worst_imbalance = 0.0;
};

SlipRun mean_slip(const Case& c) {
  Simulation sim(c);
  SlipRun run;
  double sum = 0.0;
  int samples = 0;
  while (!sim.finished()) {
    const StepReport report = sim.step();
    run.worst_imbalance = std::max(run.worst_imbalance, report.exchange.relative_imbalance);
    if (sim.time() > 0.5 * c.time.end_s) {
      sum += sim.drag_ledger().gas_velocity.at(0).y - sim.particles().velocity.at(0).y;
      ++samples;
    }
  }
  run.slip_m_s = sum / samples;
  return run;
}

enum class Setting { hovering, settling, rising };
constexpr std::array kSettingNames{"hovering", "settling", "rising"};

// Between two lines of v faces and 0.64 of a cell up (the drag on two columns), on a line 0.51
// of a cell up, and on a line and a face (all on one face).
constexpr std::array kPlaces{Vec2{0.035, 0.1}, Vec2{0.0334, 0.0989}, Vec2{0.0334, 0.0945}};

// The slip deficit against an isolated particle's, over its terminal velocity, and the worst
// momentum imbalance of the two-way run.
std::pair<double, double> deficit(const Grain& grain, Setting setting, Vec2 place,
                                  bool undisturbed) {
  const double u_t = terminal(grain);
  const auto run = [&](const char* mode, bool correct) {
    if (setting == Setting::hovering)
      return mean_slip(one_particle(grain, u_t, place, {}, mode, correct, 0.02));
    if (setting == Setting::rising)
      return mean_slip(
          one_particle(grain, 2.0 * u_t, {place.x, 0.05}, {0.0, u_t}, mode, correct, 0.03));
    // From 0.33 m it falls about 0.2 m in 30 ms, through still gas; rising from 0.05 m at u_t
    // in gas at 2 u_t, it keeps its speed (its relaxation time is 0.6 s) over as far.
    return mean_slip(one_particle(grain, 0.0, {place.x, 0.33}, {0.0, -u_t}, mode, correct, 0.03));
  };
  const SlipRun one_way = run("one_way", false);
  const SlipRun two_way = run("two_way", undisturbed);
  // One-way the particle reads the gas as if alone: the stream's core when hovering or rising
  // (faster than the mean by the wall layers), its terminal slip when settling.
  EXPECT_NEAR(one_way.slip_m_s / u_t, 1.0, setting == Setting::rising ? 0.1 : 0.05) << grain.name;
  return {(one_way.slip_m_s - two_way.slip_m_s) / u_t, two_way.worst_imbalance};
}

TEST(SelfInducedSlip, SandSlowsItsOwnGasByAFewPercentOfItsTerminalVelocity) {
  const double d = deficit(kSand, Setting::hovering, kPlaces[0], false).first;
  EXPECT_GT(d, 0.0);
  EXPECT_LT(d, 0.08);  // measured 0.052
  RecordProperty("slip_deficit", std::to_string(d));
}

TEST(SelfInducedSlip, AluminaSlowsItsOwnGasMore) {
  const double d = deficit(kAlumina, Setting::hovering, kPlaces[0], false).first;
  EXPECT_GT(d, 0.0);
  EXPECT_LT(d, 0.10);  // measured 0.062
  RecordProperty("slip_deficit", std::to_string(d));
}

// Split over two columns of faces, each column takes half the drag and reads half the velocity:
// about half the deficit of a particle on one column.
TEST(SelfInducedSlip, IsMostWithAllTheDragOnOneColumnOfFaces) {
  for (const Grain& grain : {kSand, kAlumina}) {
    const double centred = deficit(grain, Setting::hovering, kPlaces[0], false).first;
    const double on_face = deficit(grain, Setting::hovering, kPlaces[2], false).first;
    const double settling_between = deficit(grain, Setting::settling, kPlaces[0], false).first;
    const double settling_on_line = deficit(grain, Setting::settling, kPlaces[1], false).first;
    EXPECT_GT(on_face, 2.0 * centred) << grain.name;                    // measured 2.37, 2.33
    EXPECT_GT(settling_on_line, 1.8 * settling_between) << grain.name;  // measured 2.06, 2.08
    RecordProperty(std::string(grain.name) + "_on_face", std::to_string(on_face));
    RecordProperty(std::string(grain.name) + "_settling_on_line", std::to_string(settling_on_line));
  }
}

TEST(SelfInducedSlip, TheUndisturbedVelocityLeavesLittleOfItWhereverTheParticleIs) {
  for (const Grain& grain : {kSand, kAlumina}) {
    for (const Setting setting : {Setting::hovering, Setting::settling, Setting::rising}) {
      // Settling or rising, the particle passes every height: the last place repeats the second.
      const std::size_t places = setting == Setting::hovering ? kPlaces.size() : 2;
      for (const Vec2 place : std::span(kPlaces).first(places)) {
        const auto [d, imbalance] = deficit(grain, setting, place, true);
        const std::string where =
            std::string(grain.name) + "_" + kSettingNames[static_cast<std::size_t>(setting)] +
            "_at_" + number(place.x) +
            (setting == Setting::hovering ? "_" + number(place.y) : std::string());
        RecordProperty(where, std::to_string(d));
        // Below every deficit without it (0.037 at the least, sand settling between two lines).
        EXPECT_LT(std::fabs(d), 0.03) << where;  // measured -0.016 to 0.024
        // The correction is held fixed over the step: the gas still takes the particle's drag.
        EXPECT_LT(imbalance, 1e-12) << where;
      }
    }
  }
}

}  // namespace
}  // namespace riser
