#include "sim/study/study_description.hpp"

#include <array>
#include <limits>

#include "sim/case/json_writer.hpp"

namespace riser {
namespace {

using spec::FieldVisitor;
using spec::IntegerRule;
using spec::ListRule;
using spec::Need;
using spec::NumberRule;
using spec::TextRule;

void describe_base(FieldVisitor& v, StudyBaseFile& base) {
  v.text("preset", base.preset,
         TextRule{.min_length = 1,
                  .max_length = 80,
                  .description = "the name of a preset (GET /api/v1/presets)"},
         Need::optional);
  v.json_object("overrides", base.overrides_json,
                "a merge patch of the preset (RFC 7396), as a submission's overrides",
                Need::optional);
  v.json_object("case", base.case_json, "a full case (the case schema)", Need::optional);
  constexpr std::array<std::string_view, 2> kinds = {"preset", "case"};
  v.exactly_one_of(kinds);
}

void describe_member(FieldVisitor& v, StudyMemberFile& member) {
  v.text("name", member.name,
         TextRule{.min_length = 1, .max_length = 200, .description = "the member's name, unique"},
         Need::required);
  v.json_object("patch", member.patch_json, "a merge patch of the resolved base case",
                Need::required);
}

void describe_axis(FieldVisitor& v, StudyAxisFile& axis) {
  v.text("pointer", axis.pointer,
         TextRule{.min_length = 1,
                  .max_length = 200,
                  .description = "a JSON pointer (RFC 6901) into the resolved base case, such "
                                 "as /collisions/particle_particle/restitution"},
         Need::required);
  v.json_values("values", axis.values_json,
                ListRule{.min_items = 1,
                         .max_items = 1000,
                         .description = "the values the member takes, one member each (with "
                                        "the other axes: their cartesian product)"},
                Need::required);
}

void describe_window(FieldVisitor& v, StudyWindowFile& window) {
  const NumberRule time{.min = 0.0, .max = 1e6, .unit = "s", .description = ""};
  NumberRule from = time;
  from.description = "the statistics start at this simulated time";
  NumberRule to = time;
  to.description = "and end at this one, at most the end of every member's run";
  v.number("from_s", window.from_s, from, Need::required);
  v.number("to_s", window.to_s, to, Need::required);
}

}  // namespace

void describe_study(FieldVisitor& v, StudyFile& study, std::int64_t max_seeds) {
  v.root("riser study",
         "One base case, variations of it (named merge patches, or axes of values whose "
         "cartesian product gives the members), and seeds of each: every figure of a member is a "
         "mean over its seeds with a standard error (docs/studies.md).");
  v.text("name", study.name,
         TextRule{.min_length = 1, .max_length = 200, .description = "the study's name"},
         Need::required);
  v.text("description", study.description,
         TextRule{.max_length = 4000, .description = "what the study is for"}, Need::optional);
  v.object(
      "base", "the case every member varies: a preset with overrides, or a full case",
      [&study](FieldVisitor& w) { describe_base(w, study.base); }, Need::required);
  v.object_list("members", spec::object_list_of(study.members, describe_member),
                ListRule{.min_items = 1,
                         .description = "named variations; give members or axes, not both "
                                        "(neither: the base alone)"},
                Need::optional);
  v.object_list("axes", spec::object_list_of(study.axes, describe_axis),
                ListRule{.min_items = 1,
                         .description = "pointers with the values they take; the members are "
                                        "every combination, the last axis fastest"},
                Need::optional);
  v.integer("seeds", study.seeds,
            IntegerRule{.min = 1, .max = max_seeds, .description = "runs of each member"},
            Need::optional);
  v.integer("first_seed", study.first_seed,
            IntegerRule{.min = 0,
                        .description = "the seed of each member's first run; the others follow "
                                       "one by one"},
            Need::optional);
  v.nullable_object(
      "window", study.has_window,
      "the statistics' time window (default: the last two thirds of each member's run)",
      [&study](FieldVisitor& w) { describe_window(w, study.window); }, Need::optional);
}

std::string study_json_schema() {
  spec::Json schema = {{"$schema", ""}, {"$id", ""}, {"title", ""}, {"description", ""}};
  StudyFile defaults;
  spec::SchemaWriter writer(schema);
  describe_study(writer, defaults);
  schema["$id"] = "urn:riser:study:1";
  return schema.dump(2) + "\n";
}

}  // namespace riser
