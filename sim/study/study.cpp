#include "sim/study/study.hpp"

#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "sim/case/case_json.hpp"
#include "sim/case/presets.hpp"

namespace riser {
namespace {

using Json = nlohmann::ordered_json;
using spec::format_number;
using spec::in_quotes;

constexpr std::size_t kMaxNameLength = 200;

// Whether the document has the member `target` names. An array index too large for any array
// (nlohmann throws on those) names no member.
bool has_member(const Json& document, const Json::json_pointer& target) {
  try {
    return document.contains(target);
  } catch (const Json::exception&) {
    return false;
  }
}

class StudyReader {
 public:
  explicit StudyReader(const StudyLimits& limits) : limits_(limits) {}

  StudyParseResult read(std::string_view text) {
    if (const std::size_t depth = json_nesting_depth(text); depth > kMaxJsonNesting) {
      error("", "the study nests " + std::to_string(depth) + " levels deep; allowed: at most " +
                    std::to_string(kMaxJsonNesting));
      return finish();
    }
    const Json document = Json::parse(text, nullptr, false);
    if (document.is_discarded()) {
      error("", "not valid JSON");
      return finish();
    }
    if (!document.is_object()) {
      error("", "a study is a JSON object");
      return finish();
    }
    for (const auto& [key, value] : document.items()) {
      static const std::set<std::string> known = {"$schema", "name",       "description",
                                                  "base",    "members",    "axes",
                                                  "seeds",   "first_seed", "window"};
      if (!known.contains(key))
        error("/" + spec::pointer_token(key),
              "unknown member; a study has name, description, base, members or axes, seeds, "
              "first_seed and window");
    }
    read_header(document);
    const std::optional<Json> base = read_base(document);
    const std::vector<Variation> variations = read_variations(document);
    read_seeds(document);
    read_window(document);
    if (!base || !errors_.empty()) return finish();
    for (const Variation& variation : variations)
      build_member(*base, variation);
    const auto runs = static_cast<std::int64_t>(variations.size()) * study_.seeds;
    if (runs > limits_.max_runs)
      error("/seeds", std::to_string(variations.size()) + " members x " +
                          std::to_string(study_.seeds) + " seeds = " + std::to_string(runs) +
                          " runs; allowed: at most " + std::to_string(limits_.max_runs));
    return finish();
  }

 private:
  // A member before validation: its name, where it was given, and its document.
  struct Variation {
    std::string name;
    std::string pointer;
    Json patch;                                     // named members: a merge patch
    std::vector<std::pair<std::string, Json>> set;  // axes: a value for each pointer
  };

  void error(std::string pointer, std::string message) {
    errors_.push_back({std::move(pointer), std::move(message)});
  }

  StudyParseResult finish() {
    StudyParseResult result;
    if (errors_.empty()) {
      result.value = std::move(study_);
    } else {
      result.errors = std::move(errors_);
    }
    return result;
  }

  void read_header(const Json& document) {
    const auto text = [&](const char* key, std::string& out, bool required) {
      const auto found = document.find(key);
      if (found == document.end()) {
        if (required) error("/" + std::string(key), "required: a name for the study");
        return;
      }
      if (!found->is_string() || found->get_ref<const std::string&>().empty() ||
          found->get_ref<const std::string&>().size() > (required ? kMaxNameLength : 4000)) {
        error("/" + std::string(key), required ? "expected a name of 1 to 200 characters"
                                               : "expected a text of at most 4000 characters");
        return;
      }
      out = found->get<std::string>();
    };
    text("name", study_.name, true);
    text("description", study_.description, false);
  }

  // The resolved base case: a preset with its overrides, or a full case.
  std::optional<Json> read_base(const Json& document) {
    const auto found = document.find("base");
    if (found == document.end() || !found->is_object()) {
      error("/base", "required: {\"preset\": NAME, \"overrides\": {...}} or {\"case\": {...}}");
      return std::nullopt;
    }
    const Json& base = *found;
    for (const auto& [key, value] : base.items()) {
      if (key != "preset" && key != "overrides" && key != "case")
        error("/base/" + spec::pointer_token(key),
              "unknown member; expected preset, overrides or case");
    }
    if (base.contains("preset") == base.contains("case")) {
      error("/base", "give exactly one of \"preset\" (a preset name) and \"case\" (a full case)");
      return std::nullopt;
    }
    std::string text;
    std::string prefix = "/base/case";
    if (base.contains("case")) {
      if (base.contains("overrides"))
        error("/base/overrides", "overrides apply to a preset; put the values in the case");
      text = base["case"].dump();
    } else {
      const Json& name = base["preset"];
      const Preset* preset = name.is_string() ? find_preset(name.get<std::string>()) : nullptr;
      if (preset == nullptr) {
        error("/base/preset", "expected one of the preset names: " + preset_names());
        return std::nullopt;
      }
      text = std::string(preset->json);
      prefix = "/base/overrides";
      if (base.contains("overrides")) {
        if (!base["overrides"].is_object()) {
          error("/base/overrides", "expected an object (a merge patch of the preset)");
          return std::nullopt;
        }
        text = merge_patch(text, base["overrides"].dump());
      }
    }
    const CaseParseResult parsed = parse_case(text, limits_.case_limits);
    if (!parsed.ok()) {
      for (const CaseError& e : parsed.errors)
        error(prefix + e.pointer, "the base case: " + e.message);
      return std::nullopt;
    }
    return Json::parse(write_case_json(*parsed.value));
  }

  std::vector<Variation> read_variations(const Json& document) {
    const bool has_members = document.contains("members");
    const bool has_axes = document.contains("axes");
    if (has_members && has_axes) {
      error("", "give either \"members\" (named merge patches) or \"axes\" (pointers and values)");
      return {};
    }
    std::vector<Variation> variations =
        has_members ? read_members(document["members"])
        : has_axes  ? read_axes(document["axes"])
                    : std::vector<Variation>{{"base", "", Json::object(), {}}};
    if (static_cast<int>(variations.size()) > limits_.max_members)
      error(has_members ? "/members" : "/axes", std::to_string(variations.size()) +
                                                    " members; allowed: at most " +
                                                    std::to_string(limits_.max_members));
    return variations;
  }

  std::vector<Variation> read_members(const Json& members) {
    if (!members.is_array() || members.empty()) {
      error("/members", "expected a non-empty array of {\"name\": ..., \"patch\": {...}}");
      return {};
    }
    std::vector<Variation> variations;
    std::set<std::string> names;
    for (std::size_t k = 0; k < members.size(); ++k) {
      const std::string pointer = "/members/" + std::to_string(k);
      const Json& member = members[k];
      if (!member.is_object()) {
        error(pointer, "expected {\"name\": ..., \"patch\": {...}}");
        continue;
      }
      for (const auto& [key, value] : member.items()) {
        if (key != "name" && key != "patch")
          error(pointer + "/" + spec::pointer_token(key),
                "unknown member; expected name and patch");
      }
      const auto name = member.find("name");
      if (name == member.end() || !name->is_string() ||
          name->get_ref<const std::string&>().empty() ||
          name->get_ref<const std::string&>().size() > kMaxNameLength) {
        error(pointer + "/name", "expected a name of 1 to 200 characters");
        continue;
      }
      if (!names.insert(name->get<std::string>()).second)
        error(pointer + "/name",
              "the name " + in_quotes(name->get<std::string>()) + " is taken by an earlier member");
      const auto patch = member.find("patch");
      if (patch == member.end() || !patch->is_object()) {
        error(pointer + "/patch", "expected an object (a merge patch of the base case)");
        continue;
      }
      variations.push_back({name->get<std::string>(), pointer, *patch, {}});
    }
    return variations;
  }

  std::vector<Variation> read_axes(const Json& axes) {
    if (!axes.is_array() || axes.empty()) {
      error("/axes", "expected a non-empty array of {\"pointer\": ..., \"values\": [...]}");
      return {};
    }
    struct Axis {
      std::string pointer;
      std::string label;
      std::vector<Json> values;
    };
    std::vector<Axis> read;
    for (std::size_t k = 0; k < axes.size(); ++k) {
      const std::string where = "/axes/" + std::to_string(k);
      const Json& axis = axes[k];
      if (!axis.is_object()) {
        error(where, "expected {\"pointer\": ..., \"values\": [...]}");
        continue;
      }
      for (const auto& [key, value] : axis.items()) {
        if (key != "pointer" && key != "values")
          error(where + "/" + spec::pointer_token(key),
                "unknown member; expected pointer and values");
      }
      const auto pointer = axis.find("pointer");
      if (pointer == axis.end() || !pointer->is_string() ||
          !pointer->get_ref<const std::string&>().starts_with("/")) {
        error(where + "/pointer",
              "expected a JSON pointer (RFC 6901) into the case, such as "
              "\"/collisions/particle_particle/restitution\"");
        continue;
      }
      const auto values = axis.find("values");
      if (values == axis.end() || !values->is_array() || values->empty()) {
        error(where + "/values", "expected a non-empty array of the values to take");
        continue;
      }
      const std::string& text = pointer->get_ref<const std::string&>();
      read.push_back({text, text.substr(text.rfind('/') + 1),
                      std::vector<Json>(values->begin(), values->end())});
    }
    if (read.size() != axes.size()) return {};
    std::size_t product = 1;
    for (const Axis& axis : read) {
      product *= axis.values.size();
      if (product > static_cast<std::size_t>(limits_.max_members)) {
        error("/axes", "the axes' product has more than " + std::to_string(limits_.max_members) +
                           " members; allowed: at most " + std::to_string(limits_.max_members));
        return {};
      }
    }
    std::vector<Variation> variations;
    for (std::size_t index = 0; index < product; ++index) {
      Variation variation{"", "/axes", Json::object(), {}};
      // The index in mixed radix, the last axis fastest.
      std::vector<std::size_t> digits(read.size());
      std::size_t rest = index;
      for (std::size_t a = read.size(); a-- > 0;) {
        digits[a] = rest % read[a].values.size();
        rest /= read[a].values.size();
      }
      for (std::size_t a = 0; a < read.size(); ++a)
        variation.set.emplace_back(read[a].pointer, read[a].values[digits[a]]);
      for (std::size_t a = 0; a < read.size(); ++a)
        variation.name += (a ? ", " : "") + read[a].label + " = " + variation.set[a].second.dump();
      variations.push_back(std::move(variation));
    }
    return variations;
  }

  void read_seeds(const Json& document) {
    if (const auto seeds = document.find("seeds"); seeds != document.end()) {
      if (!seeds->is_number_integer() || seeds->get<std::int64_t>() < 1 ||
          seeds->get<std::int64_t>() > limits_.max_seeds) {
        error("/seeds", "expected an integer in [1, " + std::to_string(limits_.max_seeds) + "]");
      } else {
        study_.seeds = seeds->get<int>();
      }
    }
    if (const auto first = document.find("first_seed"); first != document.end()) {
      // The last run's seed, first_seed + seeds - 1, is a case seed and must fit one.
      const std::int64_t most = std::numeric_limits<std::int64_t>::max() - (study_.seeds - 1);
      const bool fits =
          first->is_number_integer() &&
          (first->is_number_unsigned()
               ? first->get<std::uint64_t>() <= static_cast<std::uint64_t>(most)
               : first->get<std::int64_t>() >= 0 && first->get<std::int64_t>() <= most);
      if (!fits) {
        error("/first_seed", "expected an integer in [0, " + std::to_string(most) +
                                 "], so that the last of the " + std::to_string(study_.seeds) +
                                 " seeds is at most 2^63 - 1");
      } else {
        study_.first_seed = first->get<std::int64_t>();
      }
    }
  }

  void read_window(const Json& document) {
    const auto window = document.find("window");
    if (window == document.end()) return;
    const auto member = [&](const char* key) -> std::optional<double> {
      const auto found = window->find(key);
      if (found == window->end() || !found->is_number() || found->get<double>() < 0.0) {
        error(std::string("/window/") + key, "expected a time in seconds, >= 0");
        return std::nullopt;
      }
      return found->get<double>();
    };
    if (!window->is_object()) {
      error("/window", "expected {\"from_s\": ..., \"to_s\": ...}");
      return;
    }
    window_from_s_ = member("from_s");
    window_to_s_ = member("to_s");
    if (window_from_s_ && window_to_s_ && *window_to_s_ <= *window_from_s_)
      error("/window/to_s", "must be later than from_s (" + format_number(*window_from_s_) + " s)");
  }

  void build_member(const Json& base, const Variation& variation) {
    const std::size_t errors_before = errors_.size();
    Json document = base;
    if (variation.set.empty()) {
      document = Json::parse(merge_patch(base.dump(), variation.patch.dump()));
    }
    for (std::size_t a = 0; a < variation.set.size(); ++a) {
      const auto& [pointer, value] = variation.set[a];
      Json::json_pointer target;
      try {
        target = Json::json_pointer(pointer);
      } catch (const Json::exception&) {
        error("/axes/" + std::to_string(a) + "/pointer", "not a JSON pointer (RFC 6901)");
        continue;
      }
      if (!has_member(document, target)) {
        error("/axes/" + std::to_string(a) + "/pointer",
              "the resolved base case has no member " + pointer);
        continue;
      }
      document[target] = value;
    }
    if (errors_.size() != errors_before) return;
    document["seed"] = study_.first_seed;
    CaseParseResult parsed = parse_case(document.dump(), limits_.case_limits);
    if (!parsed.ok()) {
      const std::string where = variation.pointer.empty() ? "/base" : variation.pointer;
      for (const CaseError& e : parsed.errors)
        error(where, "member " + in_quotes(variation.name) + ": " + e.to_string());
      return;
    }
    const double end_s = parsed.value->time.end_s;
    const double from = window_from_s_.value_or(end_s / 3.0);
    const double to = window_to_s_.value_or(end_s);
    if (to > end_s * (1.0 + 1e-12)) {
      error("/window/to_s", "member " + in_quotes(variation.name) + " ends at " +
                                format_number(end_s) +
                                " s; allowed: to_s <= the end of every member");
      return;
    }
    study_.members.push_back({variation.name, std::move(*parsed.value), from, to});
  }

  const StudyLimits& limits_;
  std::vector<CaseError> errors_;
  Study study_;
  std::optional<double> window_from_s_, window_to_s_;
};

}  // namespace

std::vector<StudyRun> Study::runs() const {
  std::vector<StudyRun> all;
  for (std::size_t m = 0; m < members.size(); ++m) {
    for (int k = 0; k < seeds; ++k) {
      StudyRun run{m, first_seed + k, members[m].spec};
      run.spec.seed = run.seed;
      all.push_back(std::move(run));
    }
  }
  return all;
}

StudyParseResult parse_study(std::string_view json_text, const StudyLimits& limits) {
  return StudyReader(limits).read(json_text);
}

}  // namespace riser
