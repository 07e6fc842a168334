// The JSON reader's handling of non-finite literals (sim/case/json_reader.cpp).

#include "sim/case/json_reader.hpp"

#include <gtest/gtest.h>

namespace riser::spec {
namespace {

TEST(MarkNonFiniteLiterals, MarksBareLiteralsOnly) {
  const MarkedText marked = mark_non_finite_literals(R"({"a": NaN, "b": -Infinity, "c": "NaN"})");
  const Json document = Json::parse(marked.text);
  EXPECT_TRUE(is_non_finite_marker(document["a"]));
  EXPECT_TRUE(is_non_finite_marker(document["b"]));
  EXPECT_FALSE(is_non_finite_marker(document["c"]));
  EXPECT_EQ(document["c"], "NaN");
}

TEST(MarkNonFiniteLiterals, LeavesEscapedQuotesInStringsAlone) {
  const std::string text = R"({"a": "say \"NaN\" Infinity"})";
  EXPECT_EQ(mark_non_finite_literals(text).text, text);
}

TEST(MarkNonFiniteLiterals, MapsPositionsBackToTheOriginalText) {
  const std::string text = R"({"a": NaN, "b": x})";
  const MarkedText marked = mark_non_finite_literals(text);
  const std::size_t x_in_marked = marked.text.find('x');
  EXPECT_EQ(marked.original_offset(x_in_marked), text.find('x'));
  EXPECT_EQ(marked.original_offset(2), 2U);  // before the marker
}

TEST(JsonReader, ReportsUnknownKeysAfterTheFieldsAreVisited) {
  const Json object = Json::parse(R"({"width_m": 1, "widht_m": 2})");
  std::vector<CaseError> errors;
  JsonReader reader(object, "/domain", errors);
  double width = 0.0;
  reader.number("width_m", width, NumberRule{.min = 0.0, .unit = "m"}, Need::required);
  reader.finish();
  EXPECT_EQ(width, 1.0);
  ASSERT_EQ(errors.size(), 1U);
  EXPECT_EQ(errors[0].pointer, "/domain/widht_m");
}

}  // namespace
}  // namespace riser::spec
