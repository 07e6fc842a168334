// Stage 1 with gas (sim/step/particle_drag.cpp). The drag and gravity of a step are the exact
// solution of dv/dt = (u - v) / tau + g with tau frozen over the step (docs/paper.md, eqs 13-16),
// tau computed here from the Schiller-Naumann drag by hand; the ledger keeps what the gas needs.
// The pressure-gradient force gives the particles, together, the solids share (1 - eps) of
// -grad p over the slab volume dx dy D_f of every face they occupy (docs/coupling.md): the total
// is checked against that sum, and without the force the pressure moves nothing. The undisturbed
// velocity adds back a particle's own disturbance, less of it among other particles.

#include "sim/step/particle_drag.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/core/rng.hpp"
#include "tests/support/scene.hpp"

namespace riser {
namespace {

constexpr double kEps = 0.8;

// The packed-bed scene's gas (Table 1's air, 8 x 24 cells over 0.07 m x 0.3 m, walls at the
// sides) without its particles, at rest.
struct Stage {
  Stage()
      : c(test::preset_case("packed_bed_rising_gas", R"({"initial_particles": null})")),
        gas(c),
        faces(gas.grid(), c.boundaries),
        settings(drag_settings(c)),
        porosity(gas.grid().cell_field(kEps)) {
    drag_porosity_factors(porosity, settings.porosity_exponent, porosity_factor);
    for (double& u : gas.state().u.values())
      u = 0.0;
    for (double& v : gas.state().v.values())
      v = 0.0;
  }

  void run(double dt) {
    apply_drag_and_gravity(store, gas, porosity, porosity_factor, faces, settings, dt, 1, ledger,
                           depths, work);
  }

  Case c;
  GasSolver gas;
  FaceInterpolation faces;
  DragSettings settings;
  CellField porosity;
  CellField porosity_factor;
  ParticleStore store;
  DragLedger ledger;
  FaceDepths depths;
  DragWork work;
};

std::size_t add_sand(ParticleStore& store, Vec2 position, Vec2 velocity = {}) {
  NewParticle p;
  p.position = position;
  p.velocity = velocity;
  p.radius = 0.35e-3;
  p.density = 2650.0;
  return store.add(p);
}

TEST(ParticleDrag, OneStepIsTheExactRelaxationTowardsTheGasUnderGravity) {
  Stage s;
  for (double& v : s.gas.state().v.values())
    v = 2.0;
  const std::size_t i = add_sand(s.store, {0.035, 0.15});
  const double dt = 5e-5;
  s.run(dt);
  // By hand: Re = eps rho |u - v| d / mu, C_d = 24 / Re (1 + 0.15 Re^0.687) (eqs 15-16),
  // F / (u - v) = pi/8 d^2 C_d rho eps^(2-n) |u - v| (eqs 13-14), tau = m / that.
  const GasProperties air = s.settings.gas;
  const double d = 0.7e-3;
  const double slip = 2.0;
  const double re = kEps * air.density_kg_m3 * slip * d / air.viscosity_pa_s;
  const double cd = 24.0 / re * (1.0 + 0.15 * std::pow(re, 0.687));
  const double per_slip = std::numbers::pi / 8.0 * d * d * cd * air.density_kg_m3 *
                          std::pow(kEps, 2.0 - s.settings.porosity_exponent) * slip;
  const double tau = s.store.mass_of(i) / per_slip;
  const double g = s.settings.gravity_m_s2.y;
  const double exact = (slip + g * tau) * -std::expm1(-dt / tau);
  EXPECT_NEAR(s.store.velocity[i].y, exact, 1e-12 * std::fabs(exact));
  EXPECT_EQ(s.store.velocity[i].x, 0.0);
  ASSERT_EQ(s.ledger.size(), 1u);
  EXPECT_EQ(s.ledger.id[0], s.store.id[i]);
  EXPECT_NEAR(s.ledger.gas_velocity[0].y, 2.0, 1e-14) << "a uniform gas interpolates exactly";
  EXPECT_NEAR(s.ledger.gain[0], -std::expm1(-dt / tau), 1e-15);
  EXPECT_NEAR(s.ledger.diameter[0], d, 1e-18);
}

// A sleeper (collisions.sleep) rests on its supports while the force on it leans into them
// (within 60 degrees of gravity): it keeps still, and the gas still takes the drag of a particle
// at rest there. Gas rising at 2 m/s carries a fraction of a sand grain's weight (its terminal
// velocity in this gas is above 6 m/s); at 20 m/s it lifts it, and the sleeper wakes.
TEST(ParticleDrag, ASleeperStaysAtRestUnlessTheGasWouldLiftIt) {
  for (const double gas_speed : {2.0, 20.0}) {
    Stage s;
    for (double& v : s.gas.state().v.values())
      v = gas_speed;
    const std::size_t i = add_sand(s.store, {0.035, 0.15});
    s.store.asleep[i] = 1;
    s.run(5e-5);
    const bool lifted = gas_speed > 10.0;
    EXPECT_EQ(s.store.asleep[i], lifted ? 0 : 1) << gas_speed;
    EXPECT_EQ(s.store.velocity[i].y > 0.0, lifted) << gas_speed;
    if (!lifted) {
      EXPECT_EQ(s.store.velocity[i], Vec2{});
    }
    ASSERT_EQ(s.ledger.size(), 1u);
    EXPECT_EQ(s.ledger.held[0], lifted ? 0 : 1) << "its supports take the drag";
    EXPECT_GT(s.ledger.gain[0] * s.ledger.gas_velocity[0].y + s.ledger.offset[0].y, 0.0)
        << "the gas feels the drag of the particle at rest";
  }
}

// coupling.undisturbed_gas_velocity: a grain at rest in gas rising at 6 m/s slows the gas on its
// faces, so the undisturbed velocity is faster than the one it sees; beside a twin at the same
// place, whose drag also holds the gas there, its own share of the disturbance is smaller. The
// difference is held with the sides' part of u*, which the gas does not solve for.
TEST(ParticleDrag, TheUndisturbedVelocityAddsBackLessOfItAmongOthers) {
  double alone = 0.0;
  for (const std::size_t count : {1u, 2u}) {
    Stage s;
    s.settings.undisturbed_gas_velocity = true;
    for (double& v : s.gas.state().v.values())
      v = 6.0;
    for (std::size_t n = 0; n < count; ++n)
      add_sand(s.store, {0.035, 0.15});
    s.run(5e-5);
    ASSERT_EQ(s.ledger.size(), count);
    const double correction = s.ledger.gas_velocity[0].y - 6.0;
    EXPECT_GT(correction, 0.0) << count;
    EXPECT_NEAR(s.ledger.side_velocity[0].y, correction, 1e-12) << "held with the sides' part";
    EXPECT_NEAR(s.ledger.gas_velocity[0].x, 0.0, 1e-12);
    EXPECT_EQ(s.ledger.self_disturbance_limited, 0);
    if (count == 1) {
      alone = correction;
    } else {
      EXPECT_LT(correction, alone);  // 0.376 against 0.399 m/s: the twin holds the gas weakly
    }
  }
}

TEST(ParticleDrag, AStepFarLongerThanTheRelaxationTimeIsStableAndEndsAtTheBalance) {
  Stage s;
  const std::size_t i = add_sand(s.store, {0.035, 0.15}, {0.0, -1.0});
  s.run(100.0);  // hundreds of relaxation times: no overshoot, whatever dt / tau
  const double v = s.store.velocity[i].y;
  // With tau frozen at the slip the step began with, drag balances gravity at v = u + g tau.
  const double per_slip =
      drag_per_slip(kEps, std::fabs(-1.0), 0.7e-3, s.settings.porosity_exponent, s.settings.gas);
  EXPECT_NEAR(v, s.settings.gravity_m_s2.y * s.store.mass_of(i) / per_slip, 1e-9);
  EXPECT_TRUE(std::isfinite(v));
}

// Particles at rest in gas at rest, a uniform upward pressure gradient G over the middle of the
// bed, and a gas so thin that its drag does not damp the push within the step.
struct PressureScene {
  explicit PressureScene(bool with_force) {
    s.settings.pressure_gradient_force = with_force;
    s.settings.gravity_m_s2 = {};
    s.settings.gas.viscosity_pa_s = 1e-15;
    const StaggeredGrid& grid = s.gas.grid();
    for (std::int32_t j = 0; j < grid.ny(); ++j)
      for (std::int32_t i = 0; i < grid.nx(); ++i)
        s.gas.state().p[grid.cell(i, j)] = kGradient * (j + 0.5) * grid.dy();
    Rng rng(7, 0);
    for (int k = 0; k < 300; ++k)
      add_sand(s.store, {rng.uniform(0.01, 0.06), rng.uniform(0.06, 0.24)});
  }

  static constexpr double kGradient = -3000.0;  // Pa/m: the pressure falls upwards
  Stage s;
};

TEST(ParticleDrag, TheParticlesTakeTheSolidsShareOfThePressureGradientOnTheirFaces) {
  PressureScene scene(true);
  Stage& s = scene.s;
  const ParticleStore before = s.store;
  const double dt = 1e-4;
  s.run(dt);
  Vec2 impulse{};
  for (std::size_t i = 0; i < s.store.size(); ++i)
    impulse += s.store.mass_of(i) * (s.store.velocity[i] - before.velocity[i]);
  // Every v face the particles touch lies inside the bed, where grad p = G exactly.
  const StaggeredGrid& grid = s.gas.grid();
  double depth_sum = 0.0;
  for (std::size_t f = 0; f < s.depths.v.size(); ++f)
    depth_sum += s.depths.v.values()[f];
  const double expected =
      -(1.0 - kEps) * grid.dx() * grid.dy() * PressureScene::kGradient * depth_sum * dt;
  EXPECT_GT(expected, 0.0) << "a pressure falling upwards pushes the particles up";
  EXPECT_NEAR(impulse.y, expected, 1e-9 * expected);
  EXPECT_NEAR(impulse.x, 0.0, 1e-12 * expected) << "p does not vary across the bed";
}

TEST(ParticleDrag, WithoutThePressureGradientForceThePressureMovesNothing) {
  PressureScene scene(false);
  scene.s.run(1e-4);
  for (const Vec2 v : scene.s.store.velocity) {
    EXPECT_EQ(v.x, 0.0);
    EXPECT_EQ(v.y, 0.0);
  }
}

}  // namespace
}  // namespace riser
