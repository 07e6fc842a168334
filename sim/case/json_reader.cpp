#include "sim/case/json_reader.hpp"

#include <algorithm>

#include <cmath>
#include <string>
#include "sim/case/json_writer.hpp"

namespace riser::spec {
namespace {

std::string type_name(const Json& value) {
  if (is_non_finite_marker(value))
    return "a non-finite number (" + value.get<std::string>().substr(kNonFiniteMarker.size()) + ")";
  switch (value.type()) {
    case Json::value_t::null:
      return "null";
    case Json::value_t::boolean:
      return "a boolean";
    case Json::value_t::string:
      return "a string";
    case Json::value_t::array:
      return "an array";
    case Json::value_t::object:
      return "an object";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float:
      return "a number";
    default:
      return "an unsupported value";
  }
}

bool in_range(double value, const NumberRule& rule) {
  const bool above = rule.min_exclusive ? value > rule.min : value >= rule.min;
  const bool below = rule.max_exclusive ? value < rule.max : value <= rule.max;
  return above && below;
}

bool is_identifier(std::string_view text) {
  if (text.empty() || text.front() < 'a' || text.front() > 'z') return false;
  return std::all_of(text.begin(), text.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

std::string choice_names(std::span<const Choice> choices) {
  std::string names;
  for (const Choice& choice : choices) {
    if (!names.empty()) names += ", ";
    names += in_quotes(choice.name);
  }
  return names;
}

}  // namespace

bool is_non_finite_marker(const Json& value) {
  return value.is_string() && value.get_ref<const std::string&>().starts_with(kNonFiniteMarker);
}

std::size_t MarkedText::original_offset(std::size_t marked_offset) const {
  std::size_t offset = marked_offset;
  for (const auto& [end, added] : insertions) {
    if (end <= marked_offset) offset -= added;
  }
  return offset;
}

MarkedText mark_non_finite_literals(std::string_view text) {
  MarkedText marked;
  std::string& out = marked.text;
  out.reserve(text.size());
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      out += c;
      if (c == '\\' && i + 1 < text.size()) {
        out += text[++i];
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
      out += c;
      continue;
    }
    bool replaced = false;
    for (const std::string_view literal : {"-Infinity", "Infinity", "NaN", "-NaN"}) {
      if (text.substr(i, literal.size()) == literal) {
        out += "\"" + std::string(kNonFiniteMarkerEscaped) + std::string(literal) + "\"";
        marked.insertions.emplace_back(out.size(), kNonFiniteMarkerEscaped.size() + 2);
        i += literal.size() - 1;
        replaced = true;
        break;
      }
    }
    if (!replaced) out += c;
  }
  return marked;
}

JsonReader::JsonReader(const Json& object, std::string pointer, std::vector<CaseError>& errors)
    : object_(object), pointer_(std::move(pointer)), errors_(errors) {}

void JsonReader::error(std::string pointer, std::string message) {
  errors_.push_back({std::move(pointer), std::move(message)});
}

std::string JsonReader::child_pointer(std::string_view key) const {
  return pointer_ + "/" + pointer_token(key);
}

const Json* JsonReader::member(std::string_view key, Need need, std::string_view expected) {
  known_keys_.emplace_back(key);
  const auto found = object_.find(key);
  if (found == object_.end()) {
    if (need == Need::required) {
      error(child_pointer(key), "required field is missing (" + std::string(expected) + ")");
    }
    return nullptr;
  }
  return &*found;
}

std::optional<double> JsonReader::read_number(const Json& value, const std::string& pointer,
                                              const NumberRule& rule) {
  const std::string expected = range_text(rule);
  if (!value.is_number()) {
    error(pointer, "expected a number " + expected + ", got " + type_name(value));
    return std::nullopt;
  }
  const double number = value.get<double>();
  if (!std::isfinite(number)) {
    error(pointer, "expected a finite number " + expected);
    return std::nullopt;
  }
  if (!in_range(number, rule)) {
    error(pointer, format_number(number) + " is out of range; allowed: " + expected);
    return std::nullopt;
  }
  return number;
}

void JsonReader::number(std::string_view key, double& value, const NumberRule& rule, Need need) {
  const Json* found = member(key, need, "a number " + range_text(rule));
  if (found == nullptr) return;
  if (const auto number = read_number(*found, child_pointer(key), rule)) value = *number;
}

void JsonReader::optional_number(std::string_view key, std::optional<double>& value,
                                 const NumberRule& rule) {
  const Json* found = member(key, Need::optional, "");
  if (found == nullptr) return;
  if (const auto number = read_number(*found, child_pointer(key), rule)) value = *number;
}

std::optional<std::int64_t> JsonReader::read_integer(const Json& value, const std::string& pointer,
                                                     const IntegerRule& rule) {
  const std::string expected = range_text(rule);
  std::optional<std::int64_t> integer;
  if (value.is_number_unsigned()) {
    const auto unsigned_value = value.get<std::uint64_t>();
    if (unsigned_value <= static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
      integer = static_cast<std::int64_t>(unsigned_value);
    } else {
      error(pointer, value.dump() +
                         " is beyond 2^63 - 1, the largest integer a case or study holds; "
                         "allowed: " +
                         expected);
      return std::nullopt;
    }
  } else if (value.is_number_integer()) {
    integer = value.get<std::int64_t>();
  } else if (value.is_number_float()) {
    const double number = value.get<double>();
    constexpr double exact_limit = 9007199254740992.0;  // 2^53
    if (std::floor(number) != number) {
      error(pointer, "expected an " + expected + ", got " + format_number(number));
      return std::nullopt;
    }
    if (std::fabs(number) > exact_limit) {
      error(pointer, format_number(number) +
                         " is a decimal beyond 2^53, where it is no longer exact; write it as a "
                         "plain integer (allowed: " +
                         expected + ")");
      return std::nullopt;
    }
    integer = static_cast<std::int64_t>(number);
  } else {
    error(pointer, "expected an " + expected + ", got " + type_name(value));
    return std::nullopt;
  }
  if (*integer < rule.min || *integer > rule.max) {
    error(pointer, std::to_string(*integer) + " is out of range; allowed: " + expected);
    return std::nullopt;
  }
  return integer;
}

void JsonReader::integer(std::string_view key, std::int64_t& value, const IntegerRule& rule,
                         Need need) {
  const Json* found = member(key, need, "an " + range_text(rule));
  if (found == nullptr) return;
  if (const auto integer = read_integer(*found, child_pointer(key), rule)) value = *integer;
}

void JsonReader::optional_integer(std::string_view key, std::optional<std::int64_t>& value,
                                  const IntegerRule& rule) {
  const Json* found = member(key, Need::optional, "");
  if (found == nullptr) return;
  if (const auto integer = read_integer(*found, child_pointer(key), rule)) value = *integer;
}

void JsonReader::boolean(std::string_view key, bool& value, std::string_view) {
  const Json* found = member(key, Need::optional, "");
  if (found == nullptr) return;
  if (!found->is_boolean()) {
    error(child_pointer(key), "expected true or false, got " + type_name(*found));
    return;
  }
  value = found->get<bool>();
}

std::optional<std::string> JsonReader::read_text(const Json& value, const std::string& pointer,
                                                 const TextRule& rule) {
  if (!value.is_string() || is_non_finite_marker(value)) {
    error(pointer, "expected a string, got " + type_name(value));
    return std::nullopt;
  }
  const auto& text = value.get_ref<const std::string&>();
  if (text.size() < rule.min_length) {
    error(pointer, "is " + std::to_string(text.size()) + " characters long; allowed: at least " +
                       std::to_string(rule.min_length));
    return std::nullopt;
  }
  if (text.size() > rule.max_length) {
    error(pointer, "is " + std::to_string(text.size()) + " characters long; allowed: at most " +
                       std::to_string(rule.max_length));
    return std::nullopt;
  }
  if (rule.identifier && !is_identifier(text)) {
    error(pointer, in_quotes(text) +
                       " is not a name; allowed: a lower-case letter, then lower-case letters, "
                       "digits or '_'");
    return std::nullopt;
  }
  return text;
}

void JsonReader::text(std::string_view key, std::string& value, const TextRule& rule, Need need) {
  const Json* found = member(key, need, "a string");
  if (found == nullptr) return;
  if (auto text = read_text(*found, child_pointer(key), rule)) value = std::move(*text);
}

const Json* JsonReader::array_member(std::string_view key, const ListRule& rule, Need need) {
  const Json* found = member(key, need, "an array");
  if (found == nullptr) return nullptr;
  const std::string pointer = child_pointer(key);
  if (!found->is_array()) {
    error(pointer, "expected an array, got " + type_name(*found));
    return nullptr;
  }
  if (found->size() < rule.min_items || found->size() > rule.max_items) {
    std::string allowed =
        rule.min_items == rule.max_items
            ? "exactly " + std::to_string(rule.min_items)
            : "from " + std::to_string(rule.min_items) + " to " + std::to_string(rule.max_items);
    error(pointer, "has " + std::to_string(found->size()) + " items; allowed: " + allowed);
    return nullptr;
  }
  return found;
}

void JsonReader::text_list(std::string_view key, std::vector<std::string>& values,
                           const TextRule& item_rule, const ListRule& rule, Need need) {
  const Json* found = array_member(key, rule, need);
  if (found == nullptr) return;
  std::vector<std::string> texts;
  for (std::size_t i = 0; i < found->size(); ++i) {
    auto text = read_text((*found)[i], child_pointer(key) + "/" + std::to_string(i), item_rule);
    if (!text) return;
    texts.push_back(std::move(*text));
  }
  values = std::move(texts);
}

std::optional<int> JsonReader::read_choice(const Json& value, const std::string& pointer,
                                           std::span<const Choice> choices) {
  if (!value.is_string() || is_non_finite_marker(value)) {
    error(pointer, "expected one of " + choice_names(choices) + ", got " + type_name(value));
    return std::nullopt;
  }
  const auto& text = value.get_ref<const std::string&>();
  std::vector<std::string_view> names;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (choices[i].name == text) return static_cast<int>(i);
    names.push_back(choices[i].name);
  }
  error(pointer, "unknown value " + in_quotes(text) + "; allowed: " + choice_names(choices) +
                     " (nearest: " + in_quotes(nearest_name(text, names)) + ")");
  return std::nullopt;
}

void JsonReader::choice(std::string_view key, int& index, std::span<const Choice> choices,
                        std::string_view) {
  const Json* found = member(key, Need::optional, "");
  if (found == nullptr) return;
  if (const auto chosen = read_choice(*found, child_pointer(key), choices)) index = *chosen;
}

void JsonReader::choice_list(std::string_view key, std::vector<int>& indices,
                             std::span<const Choice> choices, const ListRule& rule) {
  const Json* found = array_member(key, rule, Need::optional);
  if (found == nullptr) return;
  std::vector<int> chosen;
  for (std::size_t i = 0; i < found->size(); ++i) {
    const std::string pointer = child_pointer(key) + "/" + std::to_string(i);
    const auto index = read_choice((*found)[i], pointer, choices);
    if (!index) return;
    if (std::find(chosen.begin(), chosen.end(), *index) != chosen.end()) {
      error(pointer, in_quotes(choices[static_cast<std::size_t>(*index)].name) +
                         " is listed twice; allowed: each value at most once");
      return;
    }
    chosen.push_back(*index);
  }
  indices = std::move(chosen);
}

void JsonReader::vec2(std::string_view key, Vec2& value, const NumberRule& rule, Need need) {
  const Json* found = member(key, need, "[x, y] with components " + range_text(rule));
  if (found == nullptr) return;
  const std::string pointer = child_pointer(key);
  if (!found->is_array() || found->size() != 2) {
    error(pointer, "expected [x, y] with components " + range_text(rule) + ", got " +
                       (found->is_array() ? "an array of " + std::to_string(found->size())
                                          : type_name(*found)));
    return;
  }
  const auto x = read_number((*found)[0], pointer + "/0", rule);
  const auto y = read_number((*found)[1], pointer + "/1", rule);
  if (x && y) value = {*x, *y};
}

void JsonReader::fractions(std::string_view key, SpeciesFractions& value, std::string_view) {
  const Json* found = member(key, Need::optional, "");
  if (found == nullptr) return;
  const std::string pointer = child_pointer(key);
  if (!found->is_object()) {
    error(pointer,
          "expected an object of species name to number fraction, got " + type_name(*found));
    return;
  }
  const NumberRule fraction_rule{.min = 0.0, .max = 1.0, .unit = "1"};
  SpeciesFractions read;
  bool all_good = true;
  for (const auto& [name, fraction] : found->items()) {
    const auto number = read_number(fraction, pointer + "/" + pointer_token(name), fraction_rule);
    all_good = all_good && number.has_value();
    if (number) read.emplace_back(name, *number);
  }
  if (all_good) value = std::move(read);
}

bool JsonReader::expect_object(const Json& value, const std::string& pointer) {
  if (value.is_object()) return true;
  error(pointer, "expected an object, got " + type_name(value));
  return false;
}

void JsonReader::object(std::string_view key, std::string_view, const Fields& fields, Need need) {
  const Json* found = member(key, need, "an object");
  if (found == nullptr || !expect_object(*found, child_pointer(key))) return;
  JsonReader child(*found, child_pointer(key), errors_);
  fields(child);
  child.finish();
}

void JsonReader::json_object(std::string_view key, std::string& json_text, std::string_view,
                             Need need) {
  const Json* found = member(key, need, "an object");
  if (found == nullptr || !expect_object(*found, child_pointer(key))) return;
  json_text = found->dump();
}

void JsonReader::json_values(std::string_view key, std::vector<std::string>& json_texts,
                             const ListRule& rule, Need need) {
  const Json* found = array_member(key, rule, need);
  if (found == nullptr) return;
  json_texts.clear();
  for (const Json& item : *found)
    json_texts.push_back(item.dump());
}

void JsonReader::nullable_object(std::string_view key, bool& present, std::string_view,
                                 const Fields& fields, Need need) {
  const Json* found = member(key, need, "an object, or null or \"none\"");
  if (found == nullptr) return;
  // "none" says the same as null, and survives a JSON merge patch, where null deletes.
  if (found->is_null() || (found->is_string() && found->get_ref<const std::string&>() == "none")) {
    present = false;
    return;
  }
  if (!expect_object(*found, child_pointer(key))) return;
  present = true;
  JsonReader child(*found, child_pointer(key), errors_);
  fields(child);
  child.finish();
}

void JsonReader::object_list(std::string_view key, const ObjectList& list, const ListRule& rule,
                             Need need) {
  const Json* found = array_member(key, rule, need);
  if (found == nullptr) return;
  list.resize(found->size());
  for (std::size_t i = 0; i < found->size(); ++i) {
    const std::string pointer = child_pointer(key) + "/" + std::to_string(i);
    if (!expect_object((*found)[i], pointer)) continue;
    JsonReader child((*found)[i], pointer, errors_);
    list.visit_item(child, i);
    child.finish();
  }
}

void JsonReader::variant(std::string_view tag, int& index, std::span<const Alternative> choices,
                         std::string_view) {
  std::vector<Choice> names;
  for (const Alternative& alternative : choices)
    names.push_back({alternative.name, ""});
  const Json* found = member(tag, Need::required, "one of " + choice_names(names));
  if (found == nullptr) return;
  const auto chosen = read_choice(*found, child_pointer(tag), names);
  if (!chosen) {
    variant_failed_ = true;
    return;
  }
  index = *chosen;
  chosen_kind_ = choices[static_cast<std::size_t>(*chosen)].name;
  // The other alternatives' keys, so that a key of another kind gets a message that says so.
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (static_cast<int>(i) == *chosen) continue;
    Json branch = Json::object();
    SchemaWriter keys(branch);
    choices[i].fields(keys);
    for (const auto& [key, schema] : branch["properties"].items()) {
      std::string& kinds = other_kind_keys_[key];
      kinds += (kinds.empty() ? "" : ", ") + in_quotes(choices[i].name);
    }
  }
  choices[static_cast<std::size_t>(*chosen)].fields(*this);
}

void JsonReader::exactly_one_of(std::span<const std::string_view> keys) {
  std::string names;
  std::size_t given = 0;
  for (const std::string_view key : keys) {
    names += (names.empty() ? "" : ", ") + in_quotes(key);
    given += object_.contains(key) ? 1U : 0U;
  }
  if (given == 0) error(pointer_, "give one of " + names);
  if (given > 1) error(pointer_, "give only one of " + names);
}

void JsonReader::root(std::string_view, std::string_view) {
  known_keys_.emplace_back("$schema");
}

void JsonReader::finish() {
  // When the variant tag itself was wrong, the other keys cannot be judged.
  if (variant_failed_) return;
  for (const auto& [key, value] : object_.items()) {
    if (std::find(known_keys_.begin(), known_keys_.end(), key) != known_keys_.end()) continue;
    if (const auto other = other_kind_keys_.find(key); other != other_kind_keys_.end()) {
      error(child_pointer(key), in_quotes(key) + " applies only to kind " + other->second +
                                    ", not to " + in_quotes(chosen_kind_));
      continue;
    }
    std::vector<std::string_view> candidates(known_keys_.begin(), known_keys_.end());
    std::erase(candidates, "$schema");
    error(child_pointer(key), "unknown key " + in_quotes(key) + "; nearest known key: " +
                                  in_quotes(nearest_name(key, candidates)));
  }
}

}  // namespace riser::spec
