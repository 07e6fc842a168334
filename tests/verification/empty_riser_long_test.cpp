// Long validation (label long): the empty riser of the paper (7 cm x 37.8 cm, 22 x 44 cells,
// 6.5 m/s of the gas of Table 1, dt = 5e-5 s) runs 1 s of simulated time stably, with outflow
// equal to inflow at every step and continuity holding in every cell.

#include <gtest/gtest.h>

#include <cmath>

#include "sim/gas/gas_solver.hpp"
#include "tests/support/scene.hpp"

namespace riser {
namespace {

TEST(EmptyRiserLong, RunsOneSecondWithOutflowEqualToInflow) {
  const Case c = test::preset_case("empty_riser");
  GasSolver gas(c);
  const double inflow = 6.5 * c.domain.width_m;
  const auto steps = static_cast<int>(std::llround(c.time.end_s / c.time.dt_s));
  int most_iterations = 0;
  for (int k = 0; k < steps; ++k) {
    const GasStepReport report = gas.step(c.time.dt_s);
    most_iterations = std::max(most_iterations, report.outer_iterations);
    ASSERT_LT(std::fabs(gas.net_inflow()), 1e-12 * inflow) << "step " << k;
    ASSERT_LT(report.continuity_residual, 1e-9) << "step " << k;
  }
  RecordProperty("most_outer_iterations", std::to_string(most_iterations));
  for (const double v : gas.state().v.values())
    ASSERT_TRUE(std::isfinite(v));
}

}  // namespace
}  // namespace riser
