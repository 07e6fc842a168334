#pragma once

// The case file in and out: parse and validate a JSON document, write the resolved case (every
// default filled in), and the JSON Schema of the format. nlohmann::json stays behind this
// header so that it does not reach the rest of the build.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/case/case.hpp"
#include "sim/case/case_error.hpp"

namespace riser {

struct CaseParseResult {
  std::optional<Case> value;  // set when there are no errors
  std::vector<CaseError> errors;

  bool ok() const { return value.has_value(); }
};

// Whether parse_case checks the changes of the case's schedule (a parse per change, see
// case_schedule.hpp): always for a case from outside; a case whose changes were checked one by
// one as they were made (a steered run's, read back) may skip them.
enum class ScheduleChecks { all, ramps_only };

// Parses, resolves defaults and validates; returns every error found, not only the first.
CaseParseResult parse_case(std::string_view json_text, const CaseLimits& limits = {},
                           ScheduleChecks schedule_checks = ScheduleChecks::all);

// The resolved case as pretty-printed JSON; parse_case of it gives the same case.
std::string write_case_json(const Case& c);

// The JSON Schema (draft 2020-12) of a case file, as configs/case.schema.json holds it.
std::string case_json_schema();

// The deepest nesting of arrays and objects in a JSON text (0 for a scalar), found by a scan
// that skips strings, without parsing; malformed text gives a depth that is not meaningful but
// is still bounded by the text's length. A case nests 4 deep; documents deeper than
// kMaxJsonNesting are refused before they are parsed, so that no recursive walk of a document
// (merge patch, reader, writer) can exhaust the stack.
inline constexpr std::size_t kMaxJsonNesting = 32;
std::size_t json_nesting_depth(std::string_view text);

// RFC 7396 merge patch: the base document with `patch` applied (null members delete), except
// that a patch object that changes the "kind" of the object it patches replaces that object.
// Throws std::invalid_argument naming the document that is not valid JSON (or nests deeper than
// kMaxJsonNesting, or holds a number beyond the range of a double).
std::string merge_patch(std::string_view base_json, std::string_view patch_json);

}  // namespace riser
