#pragma once

// Writes a case through the case description: every member, defaults included (the resolved
// case), and the JSON Schema of the case file. Internal to sim/case.

#include <string_view>

#include "sim/case/json_reader.hpp"

namespace riser::spec {

class JsonWriter final : public FieldVisitor {
 public:
  explicit JsonWriter(Json& object) : object_(object) {}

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

 private:
  Json& object_;
};

// Fills `node` with the JSON Schema (draft 2020-12) of the object whose fields it visits.
class SchemaWriter final : public FieldVisitor {
 public:
  explicit SchemaWriter(Json& node);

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

 private:
  void add(std::string_view key, Json property, Need need);

  Json& node_;
};

}  // namespace riser::spec
