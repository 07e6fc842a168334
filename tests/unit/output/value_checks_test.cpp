// Checks made before a file is created (sim/output/value_checks.hpp).

#include "sim/output/value_checks.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "sim/output/output_error.hpp"

namespace riser::output {
namespace {

using testing::HasSubstr;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfinity = std::numeric_limits<double>::infinity();

TEST(ValueChecks, FindsTheFirstValueThatIsNotFinite) {
  EXPECT_EQ(first_non_finite(std::vector<double>{1.0, 2.0}), std::nullopt);
  EXPECT_EQ(first_non_finite(std::vector<double>{1.0, -kInfinity, kNaN}), 1U);
  EXPECT_EQ(first_non_finite(std::vector<double>{}), std::nullopt);
}

TEST(ValueChecks, RequireFiniteNamesFileObjectAndElement) {
  try {
    require_finite("run/results.h5", "/series/slip", std::vector<double>{0.0, kNaN});
    ADD_FAILURE() << "no OutputError";
  } catch (const OutputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("run/results.h5: /series/slip: element 1 is nan"));
  }
}

TEST(ValueChecks, NamesAreLettersDigitsAndUnderscores) {
  EXPECT_NO_THROW(require_name("f.h5", "series", "solids_flux_2"));
  for (const char* bad : {"", "a/b", "a b", "a.b", "\xce\xb1", "x&y"}) {
    EXPECT_THROW(require_name("f.h5", "series", bad), OutputError) << bad;
  }
}

TEST(ValueChecks, RequireSizeTellsBothCounts) {
  EXPECT_NO_THROW(require_size("f.h5", "/x", 3, 3));
  try {
    require_size("f.h5", "/x", 2, 3);
    ADD_FAILURE() << "no OutputError";
  } catch (const OutputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("/x: has 2 values where 3 are expected"));
  }
}

TEST(ValueChecks, NumberTextIsShortestAndExact) {
  EXPECT_EQ(number_text(0.1), "0.1");
  EXPECT_EQ(number_text(1e-5), "1e-05");
  EXPECT_EQ(number_text(0.07 / 22), "0.003181818181818182");
  EXPECT_EQ(std::stod(number_text(0.1 + 0.2)), 0.1 + 0.2);
}

}  // namespace
}  // namespace riser::output
