#include "sim/case/json_writer.hpp"

#include <string>

namespace riser::spec {
namespace {

Json vec2_json(Vec2 value) {
  return Json::array({value.x, value.y});
}

std::string described(std::string_view description, std::string_view unit) {
  std::string text(description);
  if (!unit.empty()) text += " [" + std::string(unit) + "]";
  return text;
}

Json number_schema(const NumberRule& rule) {
  Json schema = {{"type", "number"}};
  if (rule.min != -std::numeric_limits<double>::max()) {
    schema[rule.min_exclusive ? "exclusiveMinimum" : "minimum"] = rule.min;
  }
  if (rule.max != std::numeric_limits<double>::max()) {
    schema[rule.max_exclusive ? "exclusiveMaximum" : "maximum"] = rule.max;
  }
  schema["description"] = described(rule.description, rule.unit);
  if (!rule.unit.empty()) schema["x-unit"] = rule.unit;
  if (rule.steerable) schema["x-steerable"] = true;
  return schema;
}

Json integer_schema(const IntegerRule& rule) {
  Json schema = {{"type", "integer"}, {"minimum", rule.min}};
  if (rule.max != std::numeric_limits<std::int64_t>::max()) schema["maximum"] = rule.max;
  schema["description"] = std::string(rule.description);
  return schema;
}

Json text_schema(const TextRule& rule) {
  Json schema = {{"type", "string"}, {"maxLength", rule.max_length}};
  if (rule.min_length > 0) schema["minLength"] = rule.min_length;
  if (rule.identifier) schema["pattern"] = "^[a-z][a-z0-9_]*$";
  if (!rule.description.empty()) schema["description"] = std::string(rule.description);
  return schema;
}

// Each allowed name is a oneOf branch that carries its own description, for editors and the
// viewer to show beside it (an enum has nowhere to put one).
Json choice_schema(std::span<const Choice> choices, std::string_view description) {
  Json branches = Json::array();
  for (const Choice& choice : choices) {
    branches.push_back({{"const", choice.name}, {"description", std::string(choice.description)}});
  }
  Json schema = {{"oneOf", std::move(branches)}};
  if (!description.empty()) schema["description"] = std::string(description);
  return schema;
}

Json list_schema(Json items, const ListRule& rule) {
  Json schema = {{"type", "array"}, {"items", std::move(items)}};
  if (rule.steerable) schema["x-steerable"] = true;
  if (rule.min_items > 0) schema["minItems"] = rule.min_items;
  if (rule.max_items != std::numeric_limits<std::size_t>::max()) {
    schema["maxItems"] = rule.max_items;
  }
  if (!rule.description.empty()) schema["description"] = std::string(rule.description);
  return schema;
}

Json object_schema(std::string_view description) {
  return {{"type", "object"},
          {"description", std::string(description)},
          {"properties", Json::object()},
          {"additionalProperties", false}};
}

}  // namespace

void JsonWriter::number(std::string_view key, double& value, const NumberRule&, Need) {
  object_[std::string(key)] = value;
}
void JsonWriter::optional_number(std::string_view key, std::optional<double>& value,
                                 const NumberRule&) {
  if (value) object_[std::string(key)] = *value;
}
void JsonWriter::integer(std::string_view key, std::int64_t& value, const IntegerRule&, Need) {
  object_[std::string(key)] = value;
}
void JsonWriter::optional_integer(std::string_view key, std::optional<std::int64_t>& value,
                                  const IntegerRule&) {
  if (value) object_[std::string(key)] = *value;
}
void JsonWriter::boolean(std::string_view key, bool& value, std::string_view) {
  object_[std::string(key)] = value;
}
void JsonWriter::text(std::string_view key, std::string& value, const TextRule&, Need) {
  object_[std::string(key)] = value;
}
void JsonWriter::text_list(std::string_view key, std::vector<std::string>& values, const TextRule&,
                           const ListRule&, Need) {
  object_[std::string(key)] = values;
}
void JsonWriter::choice(std::string_view key, int& index, std::span<const Choice> choices,
                        std::string_view) {
  object_[std::string(key)] = choices[static_cast<std::size_t>(index)].name;
}
void JsonWriter::choice_list(std::string_view key, std::vector<int>& indices,
                             std::span<const Choice> choices, const ListRule&) {
  Json names = Json::array();
  for (const int index : indices)
    names.push_back(choices[static_cast<std::size_t>(index)].name);
  object_[std::string(key)] = std::move(names);
}
void JsonWriter::vec2(std::string_view key, Vec2& value, const NumberRule&, Need) {
  object_[std::string(key)] = vec2_json(value);
}
void JsonWriter::fractions(std::string_view key, SpeciesFractions& value, std::string_view) {
  Json fractions = Json::object();
  for (const auto& [name, fraction] : value)
    fractions[name] = fraction;
  object_[std::string(key)] = std::move(fractions);
}
void JsonWriter::object(std::string_view key, std::string_view, const Fields& fields, Need) {
  Json child = Json::object();
  JsonWriter writer(child);
  fields(writer);
  object_[std::string(key)] = std::move(child);
}
void JsonWriter::json_object(std::string_view key, std::string& json_text, std::string_view, Need) {
  object_[std::string(key)] = json_text.empty() ? Json::object() : Json::parse(json_text);
}
void JsonWriter::json_values(std::string_view key, std::vector<std::string>& json_texts,
                             const ListRule&, Need) {
  Json values = Json::array();
  for (const std::string& text : json_texts)
    values.push_back(Json::parse(text));
  object_[std::string(key)] = std::move(values);
}
void JsonWriter::nullable_object(std::string_view key, bool& present, std::string_view description,
                                 const Fields& fields, Need need) {
  if (present) {
    object(key, description, fields, need);
  } else {
    object_[std::string(key)] = nullptr;
  }
}
void JsonWriter::object_list(std::string_view key, const ObjectList& list, const ListRule&, Need) {
  Json items = Json::array();
  for (std::size_t i = 0; i < list.size(); ++i) {
    Json item = Json::object();
    JsonWriter writer(item);
    list.visit_item(writer, i);
    items.push_back(std::move(item));
  }
  object_[std::string(key)] = std::move(items);
}
void JsonWriter::variant(std::string_view tag, int& index, std::span<const Alternative> choices,
                         std::string_view) {
  const Alternative& chosen = choices[static_cast<std::size_t>(index)];
  object_[std::string(tag)] = chosen.name;
  chosen.fields(*this);
}
void JsonWriter::exactly_one_of(std::span<const std::string_view> keys) {
  // An unused list of the group is written as [] by its visit; the group allows only one member.
  for (const std::string_view key : keys) {
    const auto found = object_.find(key);
    if (found != object_.end() && found->is_array() && found->empty()) object_.erase(found);
  }
}
void JsonWriter::root(std::string_view, std::string_view) {}

SchemaWriter::SchemaWriter(Json& node) : node_(node) {
  if (!node_.contains("properties")) node_["properties"] = Json::object();
}

void SchemaWriter::add(std::string_view key, Json property, Need need) {
  node_["properties"][std::string(key)] = std::move(property);
  if (need == Need::required) {
    if (!node_.contains("required")) node_["required"] = Json::array();
    node_["required"].push_back(key);
  }
}

void SchemaWriter::number(std::string_view key, double& value, const NumberRule& rule, Need need) {
  Json schema = number_schema(rule);
  if (need == Need::optional) schema["default"] = value;
  add(key, std::move(schema), need);
}
void SchemaWriter::optional_number(std::string_view key, std::optional<double>&,
                                   const NumberRule& rule) {
  add(key, number_schema(rule), Need::optional);
}
void SchemaWriter::integer(std::string_view key, std::int64_t& value, const IntegerRule& rule,
                           Need need) {
  Json schema = integer_schema(rule);
  if (need == Need::optional) schema["default"] = value;
  add(key, std::move(schema), need);
}
void SchemaWriter::optional_integer(std::string_view key, std::optional<std::int64_t>&,
                                    const IntegerRule& rule) {
  add(key, integer_schema(rule), Need::optional);
}
void SchemaWriter::boolean(std::string_view key, bool& value, std::string_view description) {
  add(key, {{"type", "boolean"}, {"description", std::string(description)}, {"default", value}},
      Need::optional);
}
void SchemaWriter::text(std::string_view key, std::string& value, const TextRule& rule, Need need) {
  Json schema = text_schema(rule);
  if (need == Need::optional) schema["default"] = value;
  add(key, std::move(schema), need);
}
void SchemaWriter::text_list(std::string_view key, std::vector<std::string>&,
                             const TextRule& item_rule, const ListRule& rule, Need need) {
  add(key, list_schema(text_schema(item_rule), rule), need);
}
void SchemaWriter::choice(std::string_view key, int& index, std::span<const Choice> choices,
                          std::string_view description) {
  Json schema = choice_schema(choices, description);
  schema["default"] = choices[static_cast<std::size_t>(index)].name;
  add(key, std::move(schema), Need::optional);
}
void SchemaWriter::choice_list(std::string_view key, std::vector<int>& indices,
                               std::span<const Choice> choices, const ListRule& rule) {
  Json schema = list_schema(choice_schema(choices, ""), rule);
  schema["uniqueItems"] = true;
  Json defaults = Json::array();
  for (const int index : indices)
    defaults.push_back(choices[static_cast<std::size_t>(index)].name);
  schema["default"] = std::move(defaults);
  add(key, std::move(schema), Need::optional);
}
void SchemaWriter::vec2(std::string_view key, Vec2& value, const NumberRule& rule, Need need) {
  Json schema = list_schema(number_schema(rule),
                            ListRule{.min_items = 2, .max_items = 2, .steerable = rule.steerable});
  schema["description"] = described(rule.description, rule.unit);
  // An annotation (draft 2020-12 collects unknown keywords as such): the components' names.
  schema["x-components"] = Json::array({"x", "y"});
  if (need == Need::optional) schema["default"] = vec2_json(value);
  add(key, std::move(schema), need);
}
void SchemaWriter::fractions(std::string_view key, SpeciesFractions&,
                             std::string_view description) {
  add(key,
      {{"type", "object"},
       {"description", std::string(description)},
       {"propertyNames", {{"pattern", "^[a-z][a-z0-9_]*$"}}},
       {"additionalProperties", {{"type", "number"}, {"minimum", 0.0}, {"maximum", 1.0}}}},
      Need::optional);
}
void SchemaWriter::object(std::string_view key, std::string_view description, const Fields& fields,
                          Need need) {
  Json schema = object_schema(description);
  SchemaWriter writer(schema);
  fields(writer);
  add(key, std::move(schema), need);
}
void SchemaWriter::json_object(std::string_view key, std::string&, std::string_view description,
                               Need need) {
  add(key, {{"type", "object"}, {"description", description}}, need);
}
void SchemaWriter::json_values(std::string_view key, std::vector<std::string>&,
                               const ListRule& rule, Need need) {
  Json schema = list_schema(Json::object(), rule);
  schema["description"] = rule.description;
  add(key, std::move(schema), need);
}
void SchemaWriter::nullable_object(std::string_view key, bool&, std::string_view description,
                                   const Fields& fields, Need need) {
  Json object = object_schema("");
  object.erase("description");
  SchemaWriter writer(object);
  fields(writer);
  Json schema = {
      {"description", std::string(description) + " (\"none\" is the same as null)"},
      {"anyOf", Json::array({std::move(object), {{"type", "null"}}, {{"const", "none"}}})}};
  if (need == Need::optional) schema["default"] = nullptr;
  add(key, std::move(schema), need);
}
void SchemaWriter::object_list(std::string_view key, const ObjectList& list, const ListRule& rule,
                               Need need) {
  Json item = object_schema("");
  item.erase("description");
  SchemaWriter writer(item);
  list.visit_prototype(writer);
  add(key, list_schema(std::move(item), rule), need);
}
void SchemaWriter::variant(std::string_view tag, int& index, std::span<const Alternative> choices,
                           std::string_view description) {
  std::vector<Choice> names;
  for (const Alternative& alternative : choices) {
    names.push_back({alternative.name, alternative.description});
  }
  Json tag_schema = choice_schema(names, description);
  tag_schema["default"] = choices[static_cast<std::size_t>(index)].name;
  add(tag, std::move(tag_schema), Need::required);
  // The alternatives' members live in oneOf branches, which additionalProperties cannot see.
  node_.erase("additionalProperties");
  node_["unevaluatedProperties"] = false;
  Json branches = Json::array();
  for (const Alternative& alternative : choices) {
    Json branch = {{"properties", {{std::string(tag), {{"const", alternative.name}}}}}};
    SchemaWriter writer(branch);
    alternative.fields(writer);
    branches.push_back(std::move(branch));
  }
  node_["oneOf"] = std::move(branches);
}
void SchemaWriter::exactly_one_of(std::span<const std::string_view> keys) {
  Json branches = Json::array();
  for (const std::string_view key : keys)
    branches.push_back({{"required", {key}}});
  if (!node_.contains("allOf")) node_["allOf"] = Json::array();
  node_["allOf"].push_back({{"oneOf", std::move(branches)}});
}
void SchemaWriter::root(std::string_view title, std::string_view description) {
  node_["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  node_["$id"] = "urn:riser:case:" + std::to_string(kCaseSchemaVersion);
  node_["title"] = std::string(title);
  node_["description"] = std::string(description);
  node_["type"] = "object";
  node_["additionalProperties"] = false;
  add("$schema", {{"type", "string"}, {"description", "URI of this schema, for editors"}},
      Need::optional);
}

}  // namespace riser::spec
