// Verification: homogeneous cooling of a granular gas of smooth inelastic disks in a periodic
// box (preset verify/granular_gas_cooling) against Haff's law (Haff 1983, J. Fluid Mech. 134,
// 401), T(t) = T0 / (1 + t / t0)^2, with the cooling time of Enskog kinetic theory for disks:
//   dT/dt = -(1 - e^2) sqrt(pi) n sigma g(sigma) T^(3/2) / sqrt(m),  t0 = 2 / (A sqrt(T0)),
// where T = m <|v - V|^2> / 2 (two degrees of freedom), n the number of disks per area, sigma
// their diameter, and g(sigma) = (1 - 7 phi / 16) / (1 - phi)^2 the contact value of the pair
// correlation of hard disks at area fraction phi (Henderson 1975, Mol. Phys. 30, 971).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/accuracy/references.hpp"
#include "sim/accuracy/scenes.hpp"
#include "tests/support/scene.hpp"

namespace riser {
namespace {

TEST(GranularCooling, TemperatureFollowsHaffsLaw) {
  ParticleScene scene(test::preset_case("granular_gas_cooling"));
  const ParticleStore& s = scene.particles();
  const double n = static_cast<double>(s.size()) / (0.1 * 0.1);
  // Start the comparison once the uniform initial velocities have relaxed (a few collisions).
  while (scene.time() < 0.02 - 1e-12)
    scene.step();
  const double t_start = scene.time();
  const double t0_temperature = granular_temperature(s);
  const double t0 = haff_cooling_time(t0_temperature, n, 2.0 * s.radius[0], s.mass_of(0), 0.9);
  double worst = 0.0;
  while (scene.time() < 0.5 - 1e-12) {
    scene.step();
    const double haff = haff_temperature(t0_temperature, t0, scene.time() - t_start);
    worst = std::max(worst, std::fabs(granular_temperature(s) / haff - 1.0));
  }
  const double cooled = granular_temperature(s) / t0_temperature;
  RecordProperty("haff_worst_relative_error", std::to_string(worst));
  // Over about 5 cooling times T falls 30-fold; it must stay within 10% of Haff's law.
  EXPECT_LT(cooled, 1.0 / 20.0);
  EXPECT_LT(worst, 0.10) << "t0 = " << t0 << " s";
}

}  // namespace
}  // namespace riser
