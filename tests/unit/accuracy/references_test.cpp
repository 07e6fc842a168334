// Reference solutions (sim/accuracy/references.cpp) against published values and the limits
// they must obey.

#include "sim/accuracy/references.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace riser {
namespace {

// 0.7 mm sand in the gas of Table 1 (0.32 kg/m^3, 4.552e-5 Pa s).
constexpr SettlingSphere kSand{0.0007, 2650.0, 4.7, 9.81, {0.32, 4.552e-5}};

TEST(References, TerminalVelocityOfSandIsThePapers) {
  // The paper reports 6.09 m/s; 1% for the rounding of the published value.
  EXPECT_NEAR(terminal_velocity(kSand), 6.09, 0.01 * 6.09);
}

TEST(References, SettlingStartsInFreeFallAndEndsAtTheTerminalVelocity) {
  const std::vector<double> times{0.0, 1e-3, 10.0};
  const std::vector<double> v = settling_speed_history(kSand, times, 1e-4);
  EXPECT_EQ(v[0], 0.0);
  // Over 1 ms the drag at up to 1 cm/s is below 0.5% of the weight.
  EXPECT_NEAR(v[1], 9.81e-3, 0.005 * 9.81e-3);
  // Ten seconds are sixteen relaxation times (v_t / g = 0.62 s).
  EXPECT_NEAR(v[2], terminal_velocity(kSand), 1e-6);
}

TEST(References, SettlingHistoryIsConvergedAtTheReportsStep) {
  // The report integrates with steps of 1e-5 s; halving them changes the speed by far less than
  // the errors it measures (1e-5 of v_t and more). RK4 is short of fourth order here, since
  // Re^0.687 in the drag is not smooth at rest.
  const std::vector<double> times{0.05, 0.5, 2.0};
  const std::vector<double> report = settling_speed_history(kSand, times, 1e-5);
  const std::vector<double> finer = settling_speed_history(kSand, times, 5e-6);
  for (std::size_t k = 0; k < times.size(); ++k)
    EXPECT_NEAR(report[k], finer[k], 1e-9 * terminal_velocity(kSand)) << times[k];
}

TEST(References, HaffsLawQuartersTheTemperatureAfterOneCoolingTime) {
  EXPECT_DOUBLE_EQ(haff_temperature(2.0, 0.1, 0.0), 2.0);
  EXPECT_DOUBLE_EQ(haff_temperature(2.0, 0.1, 0.1), 0.5);
}

TEST(References, CoolingTimeFollowsTheEnskogRate) {
  // dT/dt = -A T^(3/2) at t = 0 from T = T0 / (1 + t/t0)^2: dT/dt = -2 T0 / t0.
  const double t0_temperature = 1e-6;
  const double n = 1e5;
  const double sigma = 1e-3;
  const double mass = 2e-6;
  const double e = 0.9;
  const double t0 = haff_cooling_time(t0_temperature, n, sigma, mass, e);
  const double phi = n * std::numbers::pi * sigma * sigma / 4.0;
  const double g = (1.0 - 7.0 * phi / 16.0) / ((1.0 - phi) * (1.0 - phi));
  const double a = (1.0 - e * e) * std::sqrt(std::numbers::pi) * n * sigma * g / std::sqrt(mass);
  EXPECT_NEAR(2.0 * t0_temperature / t0, a * std::pow(t0_temperature, 1.5), 1e-12 * a);
  // Elastic disks do not cool.
  EXPECT_TRUE(std::isinf(haff_cooling_time(t0_temperature, n, sigma, mass, 1.0)));
}

TEST(References, PoiseuilleProfileIsParabolicWithTheTextbookMaximum) {
  const double g = 0.012;
  const double h = 0.01;
  const double nu = 1.5e-5;
  EXPECT_EQ(poiseuille_velocity(g, h, nu, 0.0), 0.0);
  EXPECT_EQ(poiseuille_velocity(g, h, nu, h), 0.0);
  EXPECT_NEAR(poiseuille_velocity(g, h, nu, h / 2), g * h * h / (8.0 * nu), 1e-15);
}

TEST(References, GhiaTablesAreTheRe100Columns) {
  const GhiaCentrelines ghia = ghia_re100();
  ASSERT_EQ(ghia.y.size(), ghia.u.size());
  ASSERT_EQ(ghia.x.size(), ghia.v.size());
  EXPECT_EQ(ghia.y.size(), 15U);
  // Table I at the centre, y = 0.5: u = -0.20581; Table II at x = 0.5: v = 0.05454.
  EXPECT_EQ(ghia.y[7], 0.5);
  EXPECT_EQ(ghia.u[7], -0.20581);
  EXPECT_EQ(ghia.x[7], 0.5);
  EXPECT_EQ(ghia.v[7], 0.05454);
}

TEST(References, WallReboundIsContinuousAtTheStickingTransitionAndLosesEnergy) {
  const double e = 0.9;
  const double mu = 0.3;
  const double beta0 = 0.33;
  const double critical = 7.0 * mu * (1.0 + e) / (2.0 * (1.0 + beta0));
  const WallRebound below = wall_rebound(e, mu, beta0, critical * (1.0 - 1e-12), 1.0);
  const WallRebound above = wall_rebound(e, mu, beta0, critical * (1.0 + 1e-12), 1.0);
  EXPECT_NEAR(below.tangential_m_s, above.tangential_m_s, 1e-9);
  EXPECT_NEAR(below.surface_spin_m_s, above.surface_spin_m_s, 1e-9);
  for (double tangent = 0.1; tangent < 5.0; tangent += 0.3) {
    const WallRebound r = wall_rebound(e, mu, beta0, tangent, 1.0);
    EXPECT_EQ(r.normal_m_s, e);
    // Kinetic energy of a solid sphere, translation plus 2/5 m (R w)^2 / 2 rotation.
    const double after = r.tangential_m_s * r.tangential_m_s + r.normal_m_s * r.normal_m_s +
                         0.4 * r.surface_spin_m_s * r.surface_spin_m_s;
    EXPECT_LT(after, tangent * tangent + 1.0) << tangent;
  }
}

}  // namespace
}  // namespace riser
