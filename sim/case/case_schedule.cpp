#include "sim/case/case_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>

#include "sim/case/case_json.hpp"
#include "sim/case/case_steering.hpp"

namespace riser {
namespace {

using Json = nlohmann::json;

std::string ramp_pointer(std::size_t index) {
  return "/schedule/ramps/" + std::to_string(index);
}
std::string change_pointer(std::size_t index) {
  return "/schedule/changes/" + std::to_string(index);
}

// The case's JSON without its schedule: what changes and ramps act on.
Json unscheduled_json(const Case& c) {
  Case copy = c;
  copy.schedule = {};
  Json document = Json::parse(write_case_json(copy));
  document.erase("schedule");
  return document;
}

std::optional<Json::json_pointer> pointer_of(const std::string& text) {
  try {
    return Json::json_pointer(text);
  } catch (const Json::exception&) {
    return std::nullopt;
  }
}

// The number of the last sample of a ramp at or before `step`, counting its first point as 0
// and its last point as the last; none before the first.
std::optional<std::int64_t> last_sample(const Ramp& ramp, std::int64_t step, double dt_s) {
  const double first = ramp.points.front().time_s;
  const double last = ramp.points.back().time_s;
  if (step_of_time(first, dt_s) > step) return std::nullopt;
  const auto regular = static_cast<std::int64_t>(std::floor((last - first) / ramp.every_s));
  std::int64_t k = std::clamp<std::int64_t>(
      static_cast<std::int64_t>(
          std::floor((static_cast<double>(step) * dt_s - first) / ramp.every_s)),
      0, regular);
  const auto sample_step = [&](std::int64_t n) {
    return step_of_time(first + static_cast<double>(n) * ramp.every_s, dt_s);
  };
  while (k + 1 <= regular && sample_step(k + 1) <= step)
    ++k;
  while (k > 0 && sample_step(k) > step)
    --k;
  if (step_of_time(last, dt_s) <= step) return regular + 1;
  return k;
}

double sample_time(const Ramp& ramp, std::int64_t sample) {
  const double first = ramp.points.front().time_s;
  const double last = ramp.points.back().time_s;
  return std::min(last, first + static_cast<double>(sample) * ramp.every_s);
}

std::string problems_text(const std::vector<CaseError>& errors) {
  std::string text;
  for (const CaseError& error : errors)
    text += (text.empty() ? "" : "; ") + error.to_string();
  return text;
}

}  // namespace

std::int64_t step_of_time(double time_s, double dt_s) {
  return std::llround(time_s / dt_s);
}

double ramp_value(const Ramp& ramp, double time_s) {
  const std::vector<RampPoint>& points = ramp.points;
  if (time_s <= points.front().time_s) return points.front().value;
  if (time_s >= points.back().time_s) return points.back().value;
  const auto after = std::upper_bound(points.begin(), points.end(), time_s,
                                      [](double t, const RampPoint& p) { return t < p.time_s; });
  const RampPoint& a = *(after - 1);
  const RampPoint& b = *after;
  return a.value + (b.value - a.value) * (time_s - a.time_s) / (b.time_s - a.time_s);
}

bool ramp_sample_due(const Case& c, std::int64_t step) {
  for (const Ramp& ramp : c.schedule.ramps) {
    const std::optional<std::int64_t> now = last_sample(ramp, step, c.time.dt_s);
    if (now && (step == 0 || last_sample(ramp, step - 1, c.time.dt_s) != now)) return true;
  }
  return false;
}

std::string changed_case_json(const Case& c, std::size_t taken) {
  std::string text = unscheduled_json(c).dump();
  for (std::size_t k = 0; k < taken && k < c.schedule.changes.size(); ++k)
    text = Json::parse(merge_patch(text, c.schedule.changes[k].patch_json)).dump();
  return text;
}

Case case_in_force_from(const std::string& changed, const Case& c, std::int64_t step) {
  Json document = Json::parse(changed);
  for (const Ramp& ramp : c.schedule.ramps) {
    if (const std::optional<std::int64_t> sample = last_sample(ramp, step, c.time.dt_s))
      document[Json::json_pointer(ramp.member)] = ramp_value(ramp, sample_time(ramp, *sample));
  }
  CaseParseResult parsed = parse_case(document.dump());
  if (!parsed.ok())
    throw std::invalid_argument("the case in force at step " + std::to_string(step) +
                                " is not valid: " + problems_text(parsed.errors));
  parsed.value->schedule = c.schedule;
  return std::move(*parsed.value);
}

Case case_in_force(const Case& c, std::size_t taken, std::int64_t step) {
  if (taken == 0 && c.schedule.ramps.empty()) return c;
  return case_in_force_from(changed_case_json(c, taken), c, step);
}

std::vector<CaseError> change_errors(const std::string& changed, const Case& c,
                                     const std::string& patch, const CaseLimits& limits) {
  std::vector<CaseError> errors;
  std::string next;
  try {
    next = merge_patch(changed, patch);
  } catch (const std::invalid_argument& error) {
    return {{"", error.what()}};
  }
  errors = unsteerable_changes(changed, next);
  const Json before = c.schedule.ramps.empty() ? Json() : Json::parse(changed);
  const Json after = c.schedule.ramps.empty() ? Json() : Json::parse(next);
  for (const Ramp& ramp : c.schedule.ramps) {
    const std::optional<Json::json_pointer> member = pointer_of(ramp.member);
    if (member && before.contains(*member) && after.contains(*member) &&
        before[*member] != after[*member])
      errors.push_back({ramp.member,
                        "has a ramp in the case's schedule; a ramped member is not "
                        "patched"});
  }
  if (!errors.empty()) return errors;
  const CaseParseResult parsed = parse_case(next, limits);
  for (const CaseError& error : parsed.errors)
    errors.push_back({error.pointer, "with this change, " + error.message});
  return errors;
}

std::vector<CaseError> schedule_errors(const Case& c, const CaseLimits& limits,
                                       ScheduleChecks checks) {
  std::vector<CaseError> errors;
  if (c.schedule.changes.empty() && c.schedule.ramps.empty()) return errors;
  const Json base = unscheduled_json(c);
  std::set<std::string> ramped;
  for (std::size_t i = 0; i < c.schedule.ramps.size(); ++i) {
    const Ramp& ramp = c.schedule.ramps[i];
    const std::string at = ramp_pointer(i);
    const std::optional<Json::json_pointer> member = pointer_of(ramp.member);
    if (!member || !is_steerable(ramp.member) || !base.contains(*member) ||
        !base[*member].is_number()) {
      errors.push_back({at + "/member", "\"" + ramp.member +
                                            "\" is not a number of the case marked x-steerable "
                                            "in the case schema"});
      continue;
    }
    if (!ramped.insert(ramp.member).second)
      errors.push_back({at + "/member", "\"" + ramp.member + "\" has a ramp already"});
    if (ramp.every_s < c.time.dt_s)
      errors.push_back({at + "/every_s", "is below time.dt_s (" + std::to_string(c.time.dt_s) +
                                             " s); a ramp changes at most once a step"});
    for (std::size_t j = 0; j < ramp.points.size(); ++j) {
      const std::string point = at + "/points/" + std::to_string(j);
      if (j > 0 && ramp.points[j].time_s <= ramp.points[j - 1].time_s)
        errors.push_back({point + "/time_s", "is not after the time of the point before"});
      Json valued = base;
      valued[*member] = ramp.points[j].value;
      const CaseParseResult parsed = parse_case(valued.dump(), limits);
      for (const CaseError& error : parsed.errors)
        errors.push_back({point + "/value", "puts " + ramp.member + " at " +
                                                std::to_string(ramp.points[j].value) + ": " +
                                                error.to_string()});
    }
  }
  if (checks == ScheduleChecks::ramps_only) return errors;
  std::string current = base.dump();
  for (std::size_t k = 0; k < c.schedule.changes.size(); ++k) {
    const ScheduledChange& change = c.schedule.changes[k];
    const std::string at = change_pointer(k);
    if (k > 0 && change.step < c.schedule.changes[k - 1].step)
      errors.push_back({at + "/step", "is before the step of the change before"});
    const std::vector<CaseError> problems = change_errors(current, c, change.patch_json, limits);
    for (const CaseError& problem : problems)
      errors.push_back({at + "/patch" + problem.pointer, problem.message});
    if (problems.empty()) current = Json::parse(merge_patch(current, change.patch_json)).dump();
  }
  return errors;
}

bool continues_case(std::string_view checkpointed, std::string_view given) {
  Json old_case = Json::parse(checkpointed, nullptr, false);
  Json new_case = Json::parse(given, nullptr, false);
  if (!old_case.is_object() || !new_case.is_object()) return false;
  const Json::json_pointer changes("/schedule/changes");
  const Json old_changes = old_case.value(changes, Json::array());
  const Json new_changes = new_case.value(changes, Json::array());
  if (!old_changes.is_array() || !new_changes.is_array() || new_changes.size() < old_changes.size())
    return false;
  for (std::size_t k = 0; k < old_changes.size(); ++k)
    if (old_changes[k] != new_changes[k]) return false;
  if (old_case.contains(changes)) old_case[changes] = Json::array();
  if (new_case.contains(changes)) new_case[changes] = Json::array();
  return old_case == new_case;
}

}  // namespace riser
