#include "sim/accuracy/accuracy_cost.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <span>
#include <sstream>
#include <thread>

#include "sim/accuracy/riser_study.hpp"
#include "sim/accuracy/scenes.hpp"
#include "sim/case/case_json.hpp"
#include "sim/case/presets.hpp"
#include "sim/core/simulation_error.hpp"

namespace riser {
namespace {

using nlohmann::json;

bool wanted(const std::vector<std::string>& list, const std::string& name) {
  return list.empty() || std::find(list.begin(), list.end(), name) != list.end();
}

json stages_json(const StageTimes& t) {
  return {{"forces_s", t.forces_s},
          {"collisions_s", t.collisions_s},
          {"sources_s", t.sources_s},
          {"gas_s", t.gas_s},
          {"observers_s", t.observers_s}};
}

json cost_json(const Measurement& m) {
  return {{"wall_s", m.wall_s},
          {"steps", m.steps},
          {"stages", stages_json(m.stages)},
          {"outer_iterations_per_step", m.outer_iterations_per_step}};
}

std::string describe(const std::vector<Knob>& knobs) {
  std::ostringstream text;
  for (const Knob& k : knobs)
    text << (&k == &knobs.front() ? "" : " ") << k.member << "=" << k.value;
  return text.str();
}

json run_scenes(const AccuracyCostPlan& plan,
                const std::function<void(const std::string&)>& progress) {
  json scenes = json::array();
  for (const Scene& scene : verification_scenes()) {
    if (!wanted(plan.scenes, scene.name)) continue;
    json runs = json::array();
    const auto& settings = plan.quick ? scene.quick_settings : scene.settings;
    for (const std::vector<Knob>& knobs : settings) {
      std::string patch = merge_patch(scene.base_patch, plan.quick ? scene.quick_patch : "{}");
      patch = merge_patch(patch, knob_patch(knobs));
      json knob_values = json::object();
      for (const Knob& k : knobs)
        knob_values[k.member] = k.value;
      std::ostringstream line;
      line << scene.name << " " << describe(knobs) << ": ";
      json run;
      // A setting the solver cannot run is a result too: it is reported, not the end of the matrix.
      try {
        const Measurement m = scene.measure(preset_case_with(scene.preset, patch));
        run = cost_json(m);
        run["error"] = m.error;
        run["error_scatter"] = m.error_scatter;
        run["seeds"] = m.seeds;
        line << "error " << m.error << ", " << m.wall_s << " s, " << m.steps << " steps";
      } catch (const std::exception& failure) {
        run = {{"failed", failure.what()}};
        line << "failed: " << failure.what();
      }
      run["knobs"] = knob_values;
      runs.push_back(run);
      progress(line.str());
    }
    scenes.push_back({{"name", scene.name},
                      {"preset", scene.preset},
                      {"reference", scene.reference},
                      {"error_measure", scene.error_measure},
                      {"base_patch", json::parse(merge_patch(
                                         scene.base_patch, plan.quick ? scene.quick_patch : "{}"))},
                      {"runs", runs}});
  }
  return scenes;
}

json statistics_json(const RiserStatistics& s) {
  return {{"holdup", s.holdup},
          {"outflow_kg_s", s.outflow_kg_s},
          {"cluster_fraction", s.cluster_fraction},
          {"slip_m_s", s.slip_m_s},
          {"initial_left_fraction", s.initial_left_fraction}};
}

json run_riser(const AccuracyCostPlan& plan,
               const std::function<void(const std::string&)>& progress) {
  // The paper's run is 1.2 s. The first solids reach the top at 0.35 s; the statistics are
  // averaged over 0.4-0.8 s. Every setting is compared with the paper's: SIMPLE at dt = 5e-5 s on
  // 22 x 44 cells with upwind convection (the baseline); the others are the faster algorithms,
  // longer steps and the van Leer scheme.
  const double end_s = plan.quick ? 0.01 : 0.8;
  const double from_s = plan.quick ? 0.005 : 0.4;
  struct Row {
    double dt_s;
    const char* algorithm;
    const char* convection;
  };
  constexpr Row kQuick[] = {{1e-4, "simple", "upwind"}, {2e-4, "piso", "upwind"}};
  constexpr Row kFull[] = {{5e-5, "simple", "upwind"}, {5e-5, "simplec", "upwind"},
                           {5e-5, "piso", "upwind"},   {1e-4, "piso", "upwind"},
                           {2e-4, "piso", "upwind"},   {1e-4, "simple", "upwind"},
                           {2e-4, "simple", "upwind"}, {5e-5, "piso", "van_leer"}};
  std::vector<RiserSetting> settings;
  for (const Row& row : plan.quick ? std::span<const Row>(kQuick) : std::span<const Row>(kFull))
    settings.push_back(RiserSetting{row.dt_s, 22, 44, row.algorithm, row.convection});
  const RiserSetting baseline = settings.front();
  const auto knobs_of = [](const RiserSetting& setting) {
    json knobs{{"time.dt_s", setting.dt_s},
               {"gas.grid.nx", setting.nx},
               {"gas.grid.ny", setting.ny},
               {"gas.solver.algorithm", setting.algorithm}};
    if (setting.convection != "upwind") knobs["gas.solver.convection"] = setting.convection;
    return knobs;
  };
  const int seeds = plan.quick ? 2 : plan.seeds;
  json runs = json::array();
  json heights;
  for (const RiserSetting& setting : settings) {
    json samples = json::array();
    std::string failed;
    for (int seed = 1; seed <= seeds; ++seed) {
      RiserSample sample;
      try {
        sample = run_riser_sample(setting, static_cast<std::uint64_t>(seed), end_s, from_s);
      } catch (const std::exception& failure) {
        failed = failure.what();
        progress("riser dt=" + std::to_string(setting.dt_s) + " failed: " + failed);
        break;
      }
      heights = sample.statistics.height_m;
      json entry = cost_json(sample.cost);
      entry["seed"] = sample.seed;
      entry["statistics"] = statistics_json(sample.statistics);
      samples.push_back(entry);
      std::ostringstream line;
      line << "riser " << setting.algorithm << " dt=" << setting.dt_s << " grid=" << setting.nx
           << "x" << setting.ny << " seed=" << seed << ": " << sample.cost.wall_s << " s, outflow "
           << sample.statistics.outflow_kg_s << " kg/s";
      progress(line.str());
    }
    json run = {{"knobs", knobs_of(setting)}, {"samples", samples}};
    if (!failed.empty()) run["failed"] = failed;
    runs.push_back(run);
  }
  return {{"preset", "inelastic"},
          {"base_patch", {{"gas", {{"solver", {{"max_simple_iterations", 200}}}}}}},
          {"end_s", end_s},
          {"average_from_s", from_s},
          {"baseline", knobs_of(baseline)},
          {"height_m", heights},
          {"runs", runs}};
}

json time_valid_steps(const Case& c, int steps);

// Seconds per step, median over `steps` steps after two that settle the start; null (after
// saying why) when the case is not valid or cannot run.
json time_steps(const std::string& case_json, int steps,
                const std::function<void(const std::string&)>& progress) {
  const CaseParseResult parsed = parse_case(case_json);
  if (!parsed.ok()) {
    progress("scaling: skipped, " + parsed.errors.front().to_string());
    return nullptr;
  }
  try {
    return time_valid_steps(*parsed.value, steps);
  } catch (const SimulationError& failure) {
    progress(std::string("scaling: failed, ") + failure.what());
    return nullptr;
  }
}

json time_valid_steps(const Case& c, int steps) {
  Simulation sim(c);
  sim.step();
  sim.step();
  std::vector<double> seconds;
  StageTimes stages;
  for (int k = 0; k < steps; ++k) {
    const WallClock clock;
    const StepReport report = sim.step();
    seconds.push_back(clock.seconds());
    stages += report.times;
  }
  std::sort(seconds.begin(), seconds.end());
  std::int64_t cells = 0;
  if (sim.has_gas()) cells = std::int64_t{sim.gas().grid().nx()} * sim.gas().grid().ny();
  return {{"particles", sim.particles().size()},
          {"cells", cells},
          {"steps", steps},
          {"seconds_per_step", seconds[seconds.size() / 2]},
          {"stages", stages_json(stages)}};
}

json run_scaling(const AccuracyCostPlan& plan,
                 const std::function<void(const std::string&)>& progress) {
  const json reference = json::parse(find_preset("inelastic")->json);
  // Particle count: the initial bed of the reference case (748 particles of 0.7 mm in the lowest
  // 3 cm, area fraction 0.14) with N particles of diameter 0.7 mm sqrt(748 / N), no feed, on the
  // paper's grid.
  json particles = json::array();
  const std::vector<double> counts =
      plan.quick ? std::vector<double>{1e3, 1e4} : std::vector<double>{1e3, 1e4, 1e5, 1e6};
  for (const double n : counts) {
    json c = reference;
    c["feed"] = nullptr;
    c["initial_particles"]["random_beds"][0]["count"] = static_cast<std::int64_t>(n);
    c["species"][0]["diameter_m"] = 0.0007 * std::sqrt(748.0 / n);
    const json point = time_steps(c.dump(), n >= 1e6 ? 3 : 10, progress);
    if (point.is_null()) continue;
    particles.push_back(point);
    progress("scaling particles=" + std::to_string(static_cast<long>(n)) + ": " +
             std::to_string(point["seconds_per_step"].get<double>()) + " s/step");
  }
  // Cell count: the reference case with its feed, the grid refined k times each way.
  json cells = json::array();
  const std::vector<int> refinements =
      plan.quick ? std::vector<int>{1, 2} : std::vector<int>{1, 2, 3, 4};  // 4: cells of 0.8 mm
  for (const int k : refinements) {
    json c = reference;
    c["gas"]["grid"]["nx"] = 22 * k;
    c["gas"]["grid"]["ny"] = 44 * k;
    const json point = time_steps(c.dump(), 10, progress);
    if (point.is_null()) continue;
    cells.push_back(point);
    progress("scaling cells=" + std::to_string(22 * 44 * k * k) + ": " +
             std::to_string(point["seconds_per_step"].get<double>()) + " s/step");
  }
  return {{"particles", particles}, {"cells", cells}};
}

}  // namespace

std::string run_accuracy_cost(const AccuracyCostPlan& plan,
                              const std::function<void(const std::string&)>& progress) {
  json document = {{"quick", plan.quick},
                   {"hardware_threads", std::thread::hardware_concurrency()},
                   {"riser_version", RISER_VERSION}};
  if (wanted(plan.sections, "scenes")) document["scenes"] = run_scenes(plan, progress);
  if (wanted(plan.sections, "riser")) document["riser"] = run_riser(plan, progress);
  if (wanted(plan.sections, "scaling")) document["scaling"] = run_scaling(plan, progress);
  return document.dump(1);
}

std::string merge_accuracy_cost(std::string_view previous, std::string_view update) {
  json document = json::parse(previous);
  const json sections = json::parse(update);
  for (const auto& [key, value] : sections.items())
    document[key] = value;
  return document.dump(1);
}

}  // namespace riser
