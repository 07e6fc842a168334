#pragma once

// Reads one JSON object of a case through the case description, recording every error with its
// JSON pointer and leaving defaults where a member is absent. Internal to sim/case.

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/case/case_error.hpp"
#include "sim/case/field_visitor.hpp"

namespace riser::spec {

using Json = nlohmann::ordered_json;

// JSON has no NaN or Infinity, but Python's json module writes them. They are turned into marked
// strings before parsing so that the reader can report them at their own JSON pointer.
inline constexpr std::string_view kNonFiniteMarker = "\x01riser-non-finite:";
// The marker as it is written inside a JSON string literal.
inline constexpr std::string_view kNonFiniteMarkerEscaped = "\\u0001riser-non-finite:";
struct MarkedText {
  std::string text;
  // (end of a marker in `text`, bytes it added): to map a position back to the original.
  std::vector<std::pair<std::size_t, std::size_t>> insertions;

  std::size_t original_offset(std::size_t marked_offset) const;
};
MarkedText mark_non_finite_literals(std::string_view text);
bool is_non_finite_marker(const Json& value);

class JsonReader final : public FieldVisitor {
 public:
  JsonReader(const Json& object, std::string pointer, std::vector<CaseError>& errors);

  void number(std::string_view key, double& value, const NumberRule& rule, Need need) override;
  void optional_number(std::string_view key, std::optional<double>& value,
                       const NumberRule& rule) override;
  void integer(std::string_view key, std::int64_t& value, const IntegerRule& rule,
               Need need) override;
  void optional_integer(std::string_view key, std::optional<std::int64_t>& value,
                        const IntegerRule& rule) override;
  void boolean(std::string_view key, bool& value, std::string_view description) override;
  void text(std::string_view key, std::string& value, const TextRule& rule, Need need) override;
  void text_list(std::string_view key, std::vector<std::string>& values, const TextRule& item_rule,
                 const ListRule& rule, Need need) override;
  void choice(std::string_view key, int& index, std::span<const Choice> choices,
              std::string_view description) override;
  void choice_list(std::string_view key, std::vector<int>& indices, std::span<const Choice> choices,
                   const ListRule& rule) override;
  void vec2(std::string_view key, Vec2& value, const NumberRule& rule, Need need) override;
  void fractions(std::string_view key, SpeciesFractions& value,
                 std::string_view description) override;
  void object(std::string_view key, std::string_view description, const Fields& fields,
              Need need) override;
  void json_object(std::string_view key, std::string& json_text, std::string_view description,
                   Need need) override;
  void json_values(std::string_view key, std::vector<std::string>& json_texts, const ListRule& rule,
                   Need need) override;
  void nullable_object(std::string_view key, bool& present, std::string_view description,
                       const Fields& fields, Need need) override;
  void object_list(std::string_view key, const ObjectList& list, const ListRule& rule,
                   Need need) override;
  void variant(std::string_view tag, int& index, std::span<const Alternative> choices,
               std::string_view description) override;
  void exactly_one_of(std::span<const std::string_view> keys) override;
  void root(std::string_view title, std::string_view description) override;

  // Reports the members of this object that the description does not know.
  void finish();

 private:
  void error(std::string pointer, std::string message);
  std::string child_pointer(std::string_view key) const;
  const Json* member(std::string_view key, Need need, std::string_view expected);
  const Json* array_member(std::string_view key, const ListRule& rule, Need need);
  bool expect_object(const Json& value, const std::string& pointer);
  std::optional<double> read_number(const Json& value, const std::string& pointer,
                                    const NumberRule& rule);
  std::optional<std::int64_t> read_integer(const Json& value, const std::string& pointer,
                                           const IntegerRule& rule);
  std::optional<std::string> read_text(const Json& value, const std::string& pointer,
                                       const TextRule& rule);
  std::optional<int> read_choice(const Json& value, const std::string& pointer,
                                 std::span<const Choice> choices);

  const Json& object_;
  std::string pointer_;
  std::vector<CaseError>& errors_;
  std::vector<std::string> known_keys_;
  bool variant_failed_ = false;
  std::string chosen_kind_;
  std::map<std::string, std::string, std::less<>> other_kind_keys_;  // key -> its kinds
};

}  // namespace riser::spec
