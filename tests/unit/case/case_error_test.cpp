// Text helpers of case errors (sim/case/case_error.cpp).

#include "sim/case/case_error.hpp"

#include <gtest/gtest.h>

#include <array>

namespace riser::spec {
namespace {

TEST(PointerToken, EscapesTildeAndSlashPerRfc6901) {
  EXPECT_EQ(pointer_token("a/b~c"), "a~1b~0c");
  EXPECT_EQ(pointer_token("plain"), "plain");
}

TEST(FormatNumber, ShortestTextReadsBackExactly) {
  for (const double value : {0.1, 4.552e-5, 1.0 / 3.0, 6.5, -9.81, 1e300}) {
    EXPECT_EQ(std::stod(format_number(value)), value);
  }
  EXPECT_EQ(format_number(0.07), "0.07");
}

TEST(RangeText, StatesBoundsOpennessAndUnit) {
  EXPECT_EQ(range_text(NumberRule{.min = 0, .max = 100, .min_exclusive = true, .unit = "m"}),
            "(0, 100] m");
  EXPECT_EQ(range_text(NumberRule{.min = 0.05, .max = 1, .max_exclusive = true, .unit = "1"}),
            "[0.05, 1)");
  EXPECT_EQ(range_text(NumberRule{.min = 0, .unit = "s"}), ">= 0 s");
  EXPECT_EQ(range_text(IntegerRule{.min = 1, .max = 8}), "integer in [1, 8]");
  EXPECT_EQ(range_text(IntegerRule{.min = 0}), "integer >= 0");
}

TEST(EditDistance, CountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(edit_distance("restitutoin", "restitution"), 2U);
  EXPECT_EQ(edit_distance("", "abc"), 3U);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3U);
}

TEST(NearestName, PicksTheClosestAndTheFirstOfEquals) {
  constexpr std::array<std::string_view, 3> names = {"width_m", "height_m", "depth_m"};
  EXPECT_EQ(nearest_name("hieght_m", names), "height_m");
  EXPECT_EQ(nearest_name("xx", std::array<std::string_view, 2>{"ab", "cd"}), "ab");
  EXPECT_EQ(nearest_name("x", std::span<const std::string_view>{}), "");
}

TEST(CaseError, DocumentLevelErrorsSaySo) {
  EXPECT_EQ((CaseError{"", "not valid JSON"}).to_string(), "(document): not valid JSON");
  EXPECT_EQ((CaseError{"/time/end_s", "required"}).to_string(), "/time/end_s: required");
}

}  // namespace
}  // namespace riser::spec
