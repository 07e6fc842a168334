#include "sim/run/results_summary.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

namespace riser {
namespace {

using Json = nlohmann::ordered_json;

Json number(double value) {
  return std::isfinite(value) ? Json(value) : Json(nullptr);
}

Json attributes(const std::vector<std::pair<std::string, std::string>>& texts,
                const std::vector<std::pair<std::string, double>>& numbers) {
  Json json = Json::object();
  for (const auto& [name, value] : texts)
    json[name] = value;
  for (const auto& [name, value] : numbers)
    json[name] = number(value);
  return json;
}

}  // namespace

std::string results_summary_json(const output::Results& results) {
  Json groups = Json::object();
  for (const output::AttributeGroup& group : results.groups)
    groups[group.path] = attributes(group.text_attributes, group.number_attributes);
  Json datasets = Json::object();
  for (const output::Dataset& dataset : results.datasets) {
    if (!dataset.shape.empty() || dataset.per_particle) continue;
    Json values = Json::array();
    for (const double v : dataset.values)
      values.push_back(number(v));
    datasets[dataset.path] = {
        {"unit", dataset.unit}, {"description", dataset.description}, {"values", values}};
  }
  const Json document = {
      {"format", "riser results summary"},
      {"version", 1},
      {"attributes", attributes(results.text_attributes, results.number_attributes)},
      {"groups", groups},
      {"datasets", datasets}};
  return document.dump() + "\n";
}

}  // namespace riser
