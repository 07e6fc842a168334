#include "sim/case/case_json.hpp"

#include <algorithm>
#include <stdexcept>

#include "sim/case/case_description.hpp"
#include "sim/case/case_schedule.hpp"
#include "sim/case/case_validation.hpp"
#include "sim/case/json_reader.hpp"
#include "sim/case/json_writer.hpp"

namespace riser {
namespace {

using spec::Json;

std::string line_and_column(std::string_view text, std::size_t byte) {
  std::size_t line = 1;
  std::size_t column = 1;
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// Follows the parser through the document to report members given twice, which JSON parsers
// otherwise resolve silently (the last one wins).
class DuplicateKeyFinder {
 public:
  explicit DuplicateKeyFinder(std::vector<CaseError>& errors) : errors_(&errors) {}

  bool operator()(int, Json::parse_event_t event, Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start:
      case Json::parse_event_t::array_start:
        frames_.push_back(Frame{.pointer = next_pointer(),
                                .is_array = event == Json::parse_event_t::array_start});
        break;
      case Json::parse_event_t::object_end:
      case Json::parse_event_t::array_end:
        frames_.pop_back();
        advance();
        break;
      case Json::parse_event_t::key: {
        Frame& frame = frames_.back();
        frame.key = parsed.get<std::string>();
        if (std::find(frame.keys.begin(), frame.keys.end(), frame.key) != frame.keys.end()) {
          errors_->push_back({next_pointer(), "is given twice; each key may appear once"});
        } else {
          frame.keys.push_back(frame.key);
        }
        break;
      }
      case Json::parse_event_t::value:
        advance();
        break;
    }
    return true;
  }

 private:
  struct Frame {
    std::string pointer;
    bool is_array = false;
    std::size_t index = 0;
    std::string key;
    std::vector<std::string> keys;
  };

  std::string next_pointer() const {
    if (frames_.empty()) return "";
    const Frame& frame = frames_.back();
    return frame.pointer + "/" +
           (frame.is_array ? std::to_string(frame.index) : spec::pointer_token(frame.key));
  }
  void advance() {
    if (!frames_.empty() && frames_.back().is_array) ++frames_.back().index;
  }

  std::vector<CaseError>* errors_;
  std::vector<Frame> frames_;
};

std::string too_deep(std::size_t depth) {
  return "nests " + std::to_string(depth) + " levels of arrays and objects; allowed: at most " +
         std::to_string(kMaxJsonNesting) + " (a case needs 4)";
}

std::optional<Json> parse_json(std::string_view text, std::vector<CaseError>& errors) {
  if (const std::size_t depth = json_nesting_depth(text); depth > kMaxJsonNesting) {
    errors.push_back({"", "the document " + too_deep(depth)});
    return std::nullopt;
  }
  const spec::MarkedText marked = spec::mark_non_finite_literals(text);
  try {
    return Json::parse(marked.text, DuplicateKeyFinder(errors));
  } catch (const Json::parse_error& error) {
    std::string reason = error.what();
    if (const auto at = reason.find("syntax error"); at != std::string::npos) {
      reason = reason.substr(at);
    }
    // nlohmann quotes what it last read, which may be a non-finite marker.
    if (const auto at = reason.find("; last read");
        at != std::string::npos && reason.find("riser-non-finite", at) != std::string::npos) {
      reason = reason.substr(0, at);
    }
    const std::size_t byte = marked.original_offset(error.byte);
    errors.push_back({"", "not valid JSON at " + line_and_column(text, byte) + ": " + reason});
    return std::nullopt;
  } catch (const Json::exception& error) {
    // Numbers beyond the range of a double, such as 1e400.
    errors.push_back({"", std::string("not valid JSON: ") + error.what()});
    return std::nullopt;
  }
}

}  // namespace

CaseParseResult parse_case(std::string_view json_text, const CaseLimits& limits,
                           ScheduleChecks schedule_checks) {
  CaseParseResult result;
  const std::optional<Json> document = parse_json(json_text, result.errors);
  if (!document) return result;
  if (!document->is_object()) {
    result.errors.push_back({"", "a case must be a JSON object"});
    return result;
  }
  Case c;
  spec::JsonReader reader(*document, "", result.errors);
  describe_case(reader, c);
  reader.finish();
  // Checks between members run once every member reads, so that a missing member does not
  // show up again as a misleading geometry error.
  if (!result.errors.empty()) return result;
  resolve_dependent_defaults(c, document->contains(Json::json_pointer("/coupling/mode")));
  result.errors = validate_case(c, limits);
  if (result.errors.empty()) result.errors = schedule_errors(c, limits, schedule_checks);
  if (result.errors.empty()) result.value = std::move(c);
  return result;
}

std::string write_case_json(const Case& c) {
  Case copy = c;
  Json document = Json::object();
  spec::JsonWriter writer(document);
  describe_case(writer, copy);
  return document.dump(2) + "\n";
}

std::string case_json_schema() {
  Json schema = {{"$schema", ""}, {"$id", ""}, {"title", ""}, {"description", ""}};
  Case defaults;
  spec::SchemaWriter writer(schema);
  describe_case(writer, defaults);
  return schema.dump(2) + "\n";
}

namespace {

// RFC 7396, except that a patch object that changes the "kind" of the object it patches
// replaces it: the members of the old kind do not apply to the new one.
void merge_into(Json& target, const Json& patch) {
  if (!patch.is_object()) {
    target = patch;
    return;
  }
  const bool changes_kind = target.is_object() && patch.contains("kind") &&
                            target.contains("kind") && target["kind"] != patch["kind"];
  if (!target.is_object() || changes_kind) target = Json::object();
  for (const auto& [key, value] : patch.items()) {
    if (value.is_null()) {
      target.erase(key);
    } else {
      merge_into(target[key], value);
    }
  }
}

}  // namespace

std::size_t json_nesting_depth(std::string_view text) {
  std::size_t depth = 0;
  std::size_t deepest = 0;
  bool in_string = false;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    if (in_string) {
      if (c == '\\') {
        ++k;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '{' || c == '[') {
      deepest = std::max(deepest, ++depth);
    } else if ((c == '}' || c == ']') && depth > 0) {
      --depth;
    }
  }
  return deepest;
}

std::string merge_patch(std::string_view base_json, std::string_view patch_json) {
  const auto parse = [](std::string_view text, const char* what) {
    if (const std::size_t depth = json_nesting_depth(text); depth > kMaxJsonNesting)
      throw std::invalid_argument(std::string(what) + " " + too_deep(depth));
    try {
      return Json::parse(text);
    } catch (const Json::exception& error) {
      throw std::invalid_argument(std::string(what) + ": not valid JSON: " + error.what());
    }
  };
  Json base = parse(base_json, "the base case");
  const Json patch = parse(patch_json, "the overrides");
  merge_into(base, patch);
  return base.dump(2) + "\n";
}

}  // namespace riser
