#include "sim/case/case_steering.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "sim/case/case_json.hpp"

namespace riser {
namespace {

using Json = nlohmann::json;

// Walks a schema node at `pointer`, collecting the pointers of the nodes marked x-steerable. An
// object's members and the branches of its oneOf/anyOf (the kinds of a boundary, a nullable
// object) are at the same pointer; a steerable node's inside is not walked.
void collect_steerable(const Json& node, const std::string& pointer,
                       std::vector<std::string>& found) {
  if (!node.is_object()) return;
  if (const auto mark = node.find("x-steerable"); mark != node.end() && *mark == true) {
    if (std::find(found.begin(), found.end(), pointer) == found.end()) found.push_back(pointer);
    return;
  }
  if (const auto properties = node.find("properties"); properties != node.end())
    for (const auto& [key, member] : properties->items())
      collect_steerable(member, pointer + "/" + spec::pointer_token(key), found);
  for (const char* branches : {"oneOf", "anyOf", "allOf"})
    if (const auto list = node.find(branches); list != node.end() && list->is_array())
      for (const Json& branch : *list)
        collect_steerable(branch, pointer, found);
}

Json parsed(std::string_view text, const char* what) {
  Json document = Json::parse(text, nullptr, false);
  if (document.is_discarded())
    throw std::invalid_argument(std::string(what) + " case is not valid JSON");
  return document;
}

}  // namespace

const std::vector<std::string>& steerable_pointers() {
  static const std::vector<std::string> pointers = [] {
    std::vector<std::string> found;
    collect_steerable(Json::parse(case_json_schema()), "", found);
    return found;
  }();
  return pointers;
}

bool is_steerable(std::string_view pointer) {
  for (const std::string& steerable : steerable_pointers())
    if (pointer.starts_with(steerable) &&
        (pointer.size() == steerable.size() || pointer[steerable.size()] == '/'))
      return true;
  return false;
}

std::vector<CaseError> unsteerable_changes(std::string_view current_json,
                                           std::string_view next_json) {
  const Json current = parsed(current_json, "the current");
  const Json next = parsed(next_json, "the changed");
  std::vector<CaseError> errors;
  // json::diff gives one RFC 6902 operation per member added, removed or replaced.
  for (const Json& operation : Json::diff(current, next)) {
    const std::string pointer = operation.at("path").get<std::string>();
    if (is_steerable(pointer)) continue;
    errors.push_back({pointer,
                      "cannot change while the run goes on; the members that can are marked "
                      "x-steerable in the case schema"});
  }
  return errors;
}

}  // namespace riser
