// The reference-riser statistics of the accuracy-cost report (sim/accuracy/riser_study.cpp).

#include "sim/accuracy/riser_study.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "sim/accuracy/scenes.hpp"
#include "sim/diagnostics/diagnostics.hpp"

namespace riser {
namespace {

TEST(RiserStudy, HoldupProfileAccountsForEveryParticle) {
  // The holdup area fractions, times bin area over disk area, sum to the mean particle count of
  // the same records: no particle is lost or counted twice.
  const Case c = preset_case_with("inelastic", R"({"time": {"dt_s": 0.0002, "end_s": 0.02}})");
  Simulation sim(c);
  DiagnosticsRecorder recorder(sim);
  while (!sim.finished())
    recorder.observe(sim, sim.step());
  const RiserStatistics s = riser_statistics(c, recorder, 0.01);
  ASSERT_EQ(s.holdup.size(), 44U);
  ASSERT_EQ(s.height_m.size(), 44U);
  const double bin_area = c.domain.width_m * c.domain.height_m / 44.0;
  const double disk_area = std::numbers::pi * 0.0007 * 0.0007 / 4.0;
  double particles = 0.0;
  for (const double h : s.holdup)
    particles += h * bin_area / disk_area;
  const SeriesTable& t = recorder.series();
  double count = 0.0;
  int records = 0;
  for (std::size_t r = 0; r < t.records(); ++r) {
    if (t.time()[r] < 0.01 - 1e-12) continue;
    count += t.columns()[0].values[r];  // particles_in_riser
    ++records;
  }
  EXPECT_NEAR(particles, count / records, 1e-9 * particles);
  // Nothing reaches the top (0.378 m) in 20 ms, and the gas (6.5 m/s) outruns the solids.
  EXPECT_EQ(s.outflow_kg_s, 0.0);
  EXPECT_GT(s.slip_m_s, 5.0);
  EXPECT_GE(s.cluster_fraction, 0.0);
  EXPECT_LE(s.cluster_fraction, 1.0);
  // No initial particle can have left by 20 ms (none has reached the top).
  EXPECT_EQ(s.initial_left_fraction, 0.0);
  EXPECT_THROW(riser_statistics(c, recorder, 1.0), std::logic_error);
}

TEST(RiserStudy, SameSeedSameStatisticsOtherSeedOtherBed) {
  const RiserSetting setting{2e-4, 22, 44};
  const RiserSample a = run_riser_sample(setting, 1, 0.01, 0.005);
  const RiserSample b = run_riser_sample(setting, 1, 0.01, 0.005);
  const RiserSample other = run_riser_sample(setting, 2, 0.01, 0.005);
  EXPECT_EQ(a.statistics.holdup, b.statistics.holdup);
  EXPECT_EQ(a.statistics.slip_m_s, b.statistics.slip_m_s);
  EXPECT_NE(a.statistics.holdup, other.statistics.holdup);
  EXPECT_EQ(a.cost.steps, 50);
  EXPECT_GT(a.cost.stages.gas_s, 0.0);
}

// The setting's algorithm and convection reach the run: PISO takes one outer iteration a step,
// SIMPLE several, and van Leer changes the gas and so the statistics.
TEST(RiserStudy, TheSettingChoosesTheGasSolver) {
  const RiserSample simple = run_riser_sample({2e-4, 22, 44, "simple"}, 1, 0.01, 0.005);
  const RiserSample piso = run_riser_sample({2e-4, 22, 44, "piso"}, 1, 0.01, 0.005);
  const RiserSample van_leer = run_riser_sample({2e-4, 22, 44, "piso", "van_leer"}, 1, 0.01, 0.005);
  EXPECT_GT(simple.cost.outer_iterations_per_step, 1.5);
  EXPECT_EQ(piso.cost.outer_iterations_per_step, 1.0);
  EXPECT_NE(piso.statistics.slip_m_s, van_leer.statistics.slip_m_s);
}

}  // namespace
}  // namespace riser
