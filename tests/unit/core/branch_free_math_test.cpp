// The branch-free logarithm, exponential and power (sim/core/branch_free_math.hpp) against libm,
// which glibc documents as within 1 ulp for log, exp and pow: each is checked in ulp of the
// libm value over the range it states, on a dense logarithmic sweep and at the reduction's edges.

#include "sim/core/branch_free_math.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace riser {
namespace {

double ulps_apart(double value, double reference) {
  const double ulp = std::nextafter(std::fabs(reference), std::numeric_limits<double>::infinity()) -
                     std::fabs(reference);
  return std::fabs(value - reference) / ulp;
}

std::vector<double> logarithmic_sweep(double first, double last, int count) {
  std::vector<double> x;
  for (int k = 0; k <= count; ++k)
    x.push_back(first * std::pow(last / first, static_cast<double>(k) / count));
  return x;
}

TEST(BranchFreeMath, LogarithmIsWithinTwoUlpFromTheSmallestNormalToTheLargest) {
  double worst = 0.0;
  for (const double x : logarithmic_sweep(0x1p-1022, 1e308, 200000)) {
    if (std::fabs(std::log(x)) < 1e-300) continue;
    worst = std::max(worst, ulps_apart(log_of_positive(x), std::log(x)));
  }
  EXPECT_LE(worst, 2.0);
  // Near 1 the absolute error matters: log(1 + h) ~ h.
  for (const double h : {1e-15, 1e-9, 1e-4, -1e-4, -1e-9}) {
    EXPECT_LE(ulps_apart(log_of_positive(1.0 + h), std::log(1.0 + h)), 2.0) << h;
  }
  EXPECT_EQ(log_of_positive(1.0), 0.0);
  EXPECT_LE(ulps_apart(log_of_positive(0x1.6a09e667f3bcdp0), std::log(0x1.6a09e667f3bcdp0)), 2.0);
}

TEST(BranchFreeMath, ExponentialIsWithinTwoUlpOverItsRangeAndZeroBelowIt) {
  double worst = 0.0;
  for (int k = -700000; k <= 700000; ++k) {
    const double y = 1e-3 * k + 1e-7;
    worst = std::max(worst, ulps_apart(exp_of_bounded(y), std::exp(y)));
  }
  EXPECT_LE(worst, 2.0);
  EXPECT_EQ(exp_of_bounded(0.0), 1.0);
  EXPECT_EQ(exp_of_bounded(-700.5), 0.0);
  EXPECT_EQ(exp_of_bounded(-std::numeric_limits<double>::infinity()), 0.0);
}

TEST(BranchFreeMath, PowerOfTheSchillerNaumannTermIsWithinItsBoundForEveryReynoldsNumber) {
  // Re^0.687 of the drag (paper eq 15) over the Reynolds numbers a riser has, 1e-12 to 1e3:
  // within 2 + 2 |a ln x| ulp (at most 40 there, a relative 9e-15).
  double worst_excess = -1.0;
  for (const double re : logarithmic_sweep(1e-12, 1e3, 300000)) {
    const double bound = 2.0 + 2.0 * std::fabs(0.687 * std::log(re));
    worst_excess = std::max(
        worst_excess, ulps_apart(power_of_nonnegative(re, 0.687), std::pow(re, 0.687)) - bound);
  }
  EXPECT_LE(worst_excess, 0.0);
  EXPECT_EQ(power_of_nonnegative(0.0, 0.687), 0.0);
  EXPECT_EQ(power_of_nonnegative(1.0, 0.687), 1.0);
  EXPECT_TRUE(std::isnan(power_of_nonnegative(std::nan(""), 0.687)));
}

}  // namespace
}  // namespace riser
