#include "sim/study/study.hpp"

#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "sim/case/case_json.hpp"
#include "sim/case/json_reader.hpp"
#include "sim/case/presets.hpp"
#include "sim/study/study_description.hpp"

namespace riser {
namespace {

using Json = nlohmann::ordered_json;
using spec::format_number;
using spec::in_quotes;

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
    // The structure, by the description that gives the study's schema.
    spec::JsonReader reader(document, "", errors_);
    describe_study(reader, file_, limits_.max_seeds);
    reader.finish();
    if (document.contains("members") && document.contains("axes"))
      error("", "give either \"members\" (named merge patches) or \"axes\" (pointers and values)");
    check_first_seed(document);
    const std::optional<Json> base = read_base();
    const std::vector<Variation> variations = read_variations(document);
    if (file_.has_window && file_.window.to_s <= file_.window.from_s)
      error("/window/to_s",
            "must be later than from_s (" + format_number(file_.window.from_s) + " s)");
    if (!base || !errors_.empty()) return finish();
    study_.name = file_.name;
    study_.description = file_.description;
    study_.seeds = static_cast<int>(file_.seeds);
    study_.first_seed = file_.first_seed;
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

  // The last run's seed, first_seed + seeds - 1, is a case seed and must fit one.
  void check_first_seed(const Json& document) {
    const std::int64_t most = std::numeric_limits<std::int64_t>::max() - (file_.seeds - 1);
    if (document.contains("first_seed") && file_.first_seed > most)
      error("/first_seed", "expected an integer in [0, " + std::to_string(most) +
                               "], so that the last of the " + std::to_string(file_.seeds) +
                               " seeds is at most 2^63 - 1");
  }

  // The resolved base case: a preset with its overrides, or a full case.
  std::optional<Json> read_base() {
    const StudyBaseFile& base = file_.base;
    if (base.preset.empty() == base.case_json.empty()) return std::nullopt;  // the reader said
    std::string text;
    std::string prefix = "/base/case";
    if (!base.case_json.empty()) {
      if (!base.overrides_json.empty())
        error("/base/overrides", "overrides apply to a preset; put the values in the case");
      text = base.case_json;
    } else {
      const Preset* preset = find_preset(base.preset);
      if (preset == nullptr) {
        error("/base/preset", "expected one of the preset names: " + preset_names());
        return std::nullopt;
      }
      text = std::string(preset->json);
      prefix = "/base/overrides";
      if (!base.overrides_json.empty()) text = merge_patch(text, base.overrides_json);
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
    std::vector<Variation> variations =
        document.contains("members") ? read_members()
        : document.contains("axes")  ? read_axes()
                                     : std::vector<Variation>{{"base", "", Json::object(), {}}};
    if (static_cast<int>(variations.size()) > limits_.max_members)
      error(document.contains("members") ? "/members" : "/axes",
            std::to_string(variations.size()) + " members; allowed: at most " +
                std::to_string(limits_.max_members));
    return variations;
  }

  std::vector<Variation> read_members() {
    std::vector<Variation> variations;
    std::set<std::string> names;
    for (std::size_t k = 0; k < file_.members.size(); ++k) {
      const StudyMemberFile& member = file_.members[k];
      const std::string pointer = "/members/" + std::to_string(k);
      if (member.name.empty()) continue;  // the reader said
      if (!names.insert(member.name).second)
        error(pointer + "/name",
              "the name " + in_quotes(member.name) + " is taken by an earlier member");
      if (member.patch_json.empty()) continue;  // the reader said
      variations.push_back({member.name, pointer, Json::parse(member.patch_json), {}});
    }
    return variations;
  }

  std::vector<Variation> read_axes() {
    struct Axis {
      std::string pointer;
      std::string label;
      std::vector<Json> values;
    };
    std::vector<Axis> read;
    for (std::size_t k = 0; k < file_.axes.size(); ++k) {
      const StudyAxisFile& axis = file_.axes[k];
      if (axis.values_json.empty()) return {};  // the reader said
      if (!axis.pointer.starts_with("/")) {
        error("/axes/" + std::to_string(k) + "/pointer",
              "expected a JSON pointer (RFC 6901) into the case, such as "
              "\"/collisions/particle_particle/restitution\"");
        continue;
      }
      std::vector<Json> values;
      for (const std::string& value : axis.values_json)
        values.push_back(Json::parse(value));
      read.push_back(
          {axis.pointer, axis.pointer.substr(axis.pointer.rfind('/') + 1), std::move(values)});
    }
    if (read.size() != file_.axes.size()) return {};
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
    const double from = file_.has_window ? file_.window.from_s : end_s / 3.0;
    const double to = file_.has_window ? file_.window.to_s : end_s;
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
  StudyFile file_;
  Study study_;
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
