#pragma once

// One description of the case file drives three visitors: the reader (JSON -> Case, with every
// error and its JSON pointer), the writer (Case -> resolved JSON) and the JSON Schema writer.
// A describe function names each member once with its key, rule, unit and meaning; the member's
// current value is its default (the schema writer visits a default-constructed Case).

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sim/case/case.hpp"

namespace riser::spec {

enum class Need { required, optional };

struct NumberRule {
  double min = -std::numeric_limits<double>::max();
  double max = std::numeric_limits<double>::max();
  bool min_exclusive = false;
  bool max_exclusive = false;
  std::string_view unit;  // SI unit, or "1" for a dimensionless number
  std::string_view description;
  bool steerable = false;  // may change while a run goes on (schema: x-steerable)
};

struct IntegerRule {
  std::int64_t min = 0;
  std::int64_t max = std::numeric_limits<std::int64_t>::max();
  std::string_view description;
};

struct TextRule {
  std::size_t min_length = 0;
  std::size_t max_length = 200;
  bool identifier = false;  // lower-case letter, then lower-case letters, digits, '_'
  std::string_view description;
};

struct ListRule {
  std::size_t min_items = 0;
  std::size_t max_items = std::numeric_limits<std::size_t>::max();
  std::string_view description;
  bool steerable = false;  // the whole list may change while a run goes on (x-steerable)
};

struct Choice {
  std::string_view name;
  std::string_view description;
};

// The fields of an object, visited in the visitor that is given.
using Fields = std::function<void(class FieldVisitor&)>;

// A list of objects, type-erased so the visitor interface stays non-template.
struct ObjectList {
  std::function<std::size_t()> size;
  std::function<void(std::size_t)> resize;
  std::function<void(FieldVisitor&, std::size_t index)> visit_item;
  std::function<void(FieldVisitor&)> visit_prototype;  // a default-constructed item
};

struct Alternative {
  std::string_view name;
  std::string_view description;
  Fields fields;
};

class FieldVisitor {
 public:
  virtual ~FieldVisitor() = default;

  virtual void number(std::string_view key, double& value, const NumberRule& rule, Need need) = 0;
  virtual void optional_number(std::string_view key, std::optional<double>& value,
                               const NumberRule& rule) = 0;
  virtual void integer(std::string_view key, std::int64_t& value, const IntegerRule& rule,
                       Need need) = 0;
  virtual void optional_integer(std::string_view key, std::optional<std::int64_t>& value,
                                const IntegerRule& rule) = 0;
  virtual void boolean(std::string_view key, bool& value, std::string_view description) = 0;
  virtual void text(std::string_view key, std::string& value, const TextRule& rule, Need need) = 0;
  virtual void text_list(std::string_view key, std::vector<std::string>& values,
                         const TextRule& item_rule, const ListRule& rule, Need need) = 0;
  // One name out of a closed set; `index` indexes `choices`.
  virtual void choice(std::string_view key, int& index, std::span<const Choice> choices,
                      std::string_view description) = 0;
  virtual void choice_list(std::string_view key, std::vector<int>& indices,
                           std::span<const Choice> choices, const ListRule& rule) = 0;
  // A JSON array [x, y] whose components both follow `rule`.
  virtual void vec2(std::string_view key, Vec2& value, const NumberRule& rule, Need need) = 0;
  // A JSON object from species name to number fraction in [0, 1].
  virtual void fractions(std::string_view key, SpeciesFractions& value,
                         std::string_view description) = 0;
  virtual void object(std::string_view key, std::string_view description, const Fields& fields,
                      Need need) = 0;
  // A JSON object of any members, kept as its compact text (a merge patch in a schedule).
  virtual void json_object(std::string_view key, std::string& json_text,
                           std::string_view description, Need need) = 0;
  // A JSON array of values of any type, each kept as its compact text (a study axis' values).
  virtual void json_values(std::string_view key, std::vector<std::string>& json_texts,
                           const ListRule& rule, Need need) = 0;
  // An object that may be absent or null (`present` false).
  virtual void nullable_object(std::string_view key, bool& present, std::string_view description,
                               const Fields& fields, Need need) = 0;
  virtual void object_list(std::string_view key, const ObjectList& list, const ListRule& rule,
                           Need need) = 0;
  // The member `tag` of the current object selects which alternative's fields apply.
  virtual void variant(std::string_view tag, int& index, std::span<const Alternative> choices,
                       std::string_view description) = 0;
  // Exactly one of the given optional members must be present in the current object.
  virtual void exactly_one_of(std::span<const std::string_view> keys) = 0;
  // The current object is the document root; the reader allows a "$schema" member in it.
  virtual void root(std::string_view title, std::string_view description) = 0;
};

template <typename Enum>
int choice_index(Enum value) {
  return static_cast<int>(value);
}

// Visits an enum member whose enumerators are listed, in order, by `choices`.
template <typename Enum>
void enumeration(FieldVisitor& visitor, std::string_view key, Enum& value,
                 std::span<const Choice> choices, std::string_view description) {
  int index = static_cast<int>(value);
  visitor.choice(key, index, choices, description);
  value = static_cast<Enum>(index);
}

template <typename Item, typename Describe>
ObjectList object_list_of(std::vector<Item>& items, Describe describe) {
  return ObjectList{
      .size = [&items] { return items.size(); },
      .resize = [&items](std::size_t n) { items.resize(n); },
      .visit_item = [&items, describe](FieldVisitor& v, std::size_t i) { describe(v, items[i]); },
      .visit_prototype =
          [describe](FieldVisitor& v) {
            Item prototype{};
            describe(v, prototype);
          },
  };
}

}  // namespace riser::spec
