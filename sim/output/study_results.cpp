#include "sim/output/study_results.hpp"

#include "sim/output/atomic_file.hpp"
#include "sim/output/hdf5_file.hpp"
#include "sim/output/results.hpp"
#include "sim/output/value_checks.hpp"

namespace riser::output {
namespace {

using hdf5::Writer;

std::string member_group(std::size_t m) {
  return "/members/member_" + std::to_string(m);
}

void check_curves(const std::filesystem::path& file, const std::string& group,
                  const std::vector<CurveResult>& curves) {
  for (const CurveResult& curve : curves) {
    const std::string object = group + "/" + curve.name;
    require_name(file, "curve", curve.name);
    require_unit(file, object, curve.unit);
    require_unit(file, object + "/axis", curve.axis_unit);
    require_size(file, object + "/mean", curve.mean.size(), curve.axis.size());
    require_size(file, object + "/standard_error", curve.standard_error.size(), curve.axis.size());
    require_finite(file, object + "/axis", curve.axis);
    require_finite(file, object + "/mean", curve.mean);
    require_finite(file, object + "/standard_error", curve.standard_error);
  }
}

void check(const std::filesystem::path& file, const StudyResults& results) {
  for (std::size_t m = 0; m < results.members.size(); ++m) {
    const StudyMemberResult& member = results.members[m];
    const std::string group = member_group(m);
    for (const StatisticResult& s : member.statistics) {
      require_name(file, "statistic", s.name);
      require_unit(file, group + "/statistics/" + s.name, s.unit);
      const double values[] = {s.mean, s.standard_error, s.within_run_standard_error.value_or(0.0)};
      require_finite(file, group + "/statistics/" + s.name, values);
    }
    check_curves(file, group + "/profiles", member.profiles);
    check_curves(file, group + "/time_series", member.time_series);
  }
}

void write_curves(Writer& writer, const std::string& group,
                  const std::vector<CurveResult>& curves) {
  writer.create_group(group);
  for (const CurveResult& curve : curves) {
    const std::string path = group + "/" + curve.name;
    const hdf5::Shape shape{curve.axis.size()};
    writer.create_group(path);
    writer.set_attribute(path, "unit", curve.unit);
    writer.set_attribute(path, "description", curve.description);
    writer.set_attribute(path, "axis_name", curve.axis_name);
    writer.set_attribute(path, "axis_unit", curve.axis_unit);
    writer.set_attribute(path, "seeds", static_cast<std::int32_t>(curve.seeds));
    writer.write<double>(path + "/axis", curve.axis, shape);
    writer.write<double>(path + "/mean", curve.mean, shape);
    writer.write<double>(path + "/standard_error", curve.standard_error, shape);
  }
}

void write_member(Writer& writer, const std::string& group, const StudyMemberResult& member) {
  writer.create_group(group);
  writer.set_attribute(group, "name", member.name);
  writer.set_attribute(group, "window_from_s", member.window_from_s);
  writer.set_attribute(group, "window_to_s", member.window_to_s);
  writer.set_attribute(group, "runs_succeeded", static_cast<std::int32_t>(member.runs_succeeded));
  writer.set_attribute(group, "runs_failed", static_cast<std::int32_t>(member.runs_failed));
  std::vector<std::string> names, units;
  std::vector<double> means, errors, within_run_errors;
  std::vector<std::int32_t> seeds;
  for (const StatisticResult& s : member.statistics) {
    names.push_back(s.name);
    units.push_back(s.unit);
    means.push_back(s.mean);
    errors.push_back(s.standard_error);
    // 0 marks "none": a file holds no NaN.
    within_run_errors.push_back(s.within_run_standard_error.value_or(0.0));
    seeds.push_back(s.seeds);
  }
  const std::string statistics = group + "/statistics";
  const hdf5::Shape shape{names.size()};
  writer.create_group(statistics);
  writer.write_strings(statistics + "/name", names);
  writer.write_strings(statistics + "/unit", units);
  writer.write<double>(statistics + "/mean", means, shape);
  writer.write<double>(statistics + "/standard_error", errors, shape);
  writer.write<double>(statistics + "/within_run_standard_error", within_run_errors, shape);
  writer.write<std::int32_t>(statistics + "/seeds", seeds, shape);
  write_curves(writer, group + "/profiles", member.profiles);
  write_curves(writer, group + "/time_series", member.time_series);
}

void write_contents(const std::filesystem::path& part, const StudyResults& results) {
  Writer writer(part);
  writer.set_attribute("/", "riser_format_version", kFormatVersion);
  writer.set_attribute("/", "kind", std::string("study"));
  writer.set_attribute("/", "study", results.name);
  writer.set_attribute("/", "description", results.description);
  writer.set_attribute("/", "seeds", static_cast<std::int32_t>(results.seeds));
  writer.set_attribute("/", "first_seed", static_cast<std::int64_t>(results.first_seed));
  writer.write_string("/study_json", results.study_json);
  writer.create_group("/members");
  for (std::size_t m = 0; m < results.members.size(); ++m)
    write_member(writer, member_group(m), results.members[m]);
  writer.close();
}

}  // namespace

void write_study_results(const std::filesystem::path& file, const StudyResults& results) {
  check(file, results);
  publish_atomically(
      file, [&results](const std::filesystem::path& part) { write_contents(part, results); });
}

}  // namespace riser::output
