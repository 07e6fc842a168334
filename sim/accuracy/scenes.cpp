#include "sim/accuracy/scenes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sim/accuracy/references.hpp"
#include "sim/case/case_error.hpp"
#include "sim/case/case_json.hpp"
#include "sim/case/presets.hpp"
#include "sim/case/step_count.hpp"
#include "sim/gas/gas_solver.hpp"
#include "sim/simulation.hpp"

namespace riser {

std::string knob_patch(const std::vector<Knob>& knobs) {
  std::string patch = "{}";
  for (const Knob& knob : knobs) {
    // "a.b.c" = v becomes {"a": {"b": {"c": v}}}, merged over the patch so far.
    std::string member = knob.member;
    std::string inner = spec::format_number(knob.value);
    std::size_t dot = member.rfind('.');
    while (true) {
      const std::string key = dot == std::string::npos ? member : member.substr(dot + 1);
      inner = "{\"" + key + "\": " + inner + "}";
      if (dot == std::string::npos) break;
      member.resize(dot);
      dot = member.rfind('.');
    }
    patch = merge_patch(patch, inner);
  }
  return patch;
}

Case preset_case_with(std::string_view name, std::string_view patch) {
  const Preset* preset = find_preset(name);
  if (preset == nullptr) throw std::invalid_argument("no preset named " + std::string(name));
  CaseParseResult parsed = parse_case(merge_patch(preset->json, patch));
  if (!parsed.ok()) {
    std::string message = "preset " + std::string(name) + " with " + std::string(patch) + ":";
    for (const CaseError& error : parsed.errors)
      message += "\n  " + error.to_string();
    throw std::invalid_argument(message);
  }
  return *std::move(parsed.value);
}

namespace {

GasProperties gas_of(const Case& c) {
  return {c.gas->density_kg_m3, c.gas->viscosity_pa_s};
}

}  // namespace

// Largest deviation of the settling speed from the Runge-Kutta history, over the terminal
// velocity, sampled after every step.
Measurement measure_settling(const Case& c) {
  const Species& species = c.species.front();
  const SettlingSphere sphere{species.diameter_m, species.density_kg_m3,
                              c.coupling.porosity_exponent, std::fabs(c.gravity_m_s2.y), gas_of(c)};
  Simulation sim(c);
  std::vector<double> times{0.0};
  std::vector<double> speeds{0.0};
  Measurement m;
  run_to_end(sim, m, [&](const Simulation& s, const StepReport&) {
    times.push_back(s.time());
    speeds.push_back(-s.particles().velocity[0].y);
  });
  const std::vector<double> exact = settling_speed_history(sphere, times, 1e-5);
  double worst = 0.0;
  for (std::size_t k = 0; k < times.size(); ++k)
    worst = std::max(worst, std::fabs(speeds[k] - exact[k]));
  m.error = worst / terminal_velocity(sphere);
  return m;
}

// Largest deviation of rebound velocity or surface spin from the closed form, over the impact
// speed (1 m/s), across incident angles 5, 10, ... 85 degrees.
Measurement measure_oblique_impact(const Case& c) {
  const ContactParameters& wall = c.collisions.particle_wall;
  Measurement m;
  double worst = 0.0;
  for (double angle = 5.0; angle < 89.0; angle += 5.0) {
    const double theta = angle * std::numbers::pi / 180.0;
    Case impact = c;
    impact.initial_particles.particles.front().position_m = {0.01, 0.0015};
    impact.initial_particles.particles.front().velocity_m_s = {std::sin(theta), -std::cos(theta)};
    Simulation scene(impact);
    const WallClock clock;
    while (scene.tally().wall_collisions == 0 && scene.time() < impact.time.end_s - 1e-12) {
      scene.step();
      ++m.steps;
    }
    m.wall_s += clock.seconds();
    const ParticleStore& s = scene.particles();
    const WallRebound exact =
        wall_rebound(wall.restitution, wall.friction, wall.tangential_restitution, std::sin(theta),
                     std::cos(theta));
    const double deviation =
        std::max({std::fabs(s.velocity[0].x - exact.tangential_m_s),
                  std::fabs(s.velocity[0].y - exact.normal_m_s),
                  std::fabs(s.radius[0] * s.spin[0] - exact.surface_spin_m_s)});
    worst = std::max(worst, scene.tally().wall_collisions == 1 ? deviation : 1.0);
  }
  m.error = worst;
  return m;
}

double granular_temperature(const ParticleStore& s) {
  Vec2 momentum{};
  for (const Vec2 v : s.velocity)
    momentum += v;
  const Vec2 mean = momentum / static_cast<double>(s.size());
  double sum = 0.0;
  for (const Vec2 v : s.velocity)
    sum += norm_squared(v - mean);
  return 0.5 * s.mass_of(0) * sum / static_cast<double>(s.size());
}

namespace {

// Largest relative deviation of the granular temperature from Haff's law in one run.
double haff_deviation(const Case& c, Measurement& m) {
  constexpr double kStart = 0.02;  // when the uniform initial speeds have relaxed
  Simulation scene(c);
  const ParticleStore& s = scene.particles();
  const double area = c.domain.width_m * c.domain.height_m;
  const WallClock clock;
  while (scene.time() < kStart - 1e-12) {
    scene.step();
    ++m.steps;
  }
  const double t_start = scene.time();
  const double initial = granular_temperature(s);
  const double t0 =
      haff_cooling_time(initial, static_cast<double>(s.size()) / area, 2.0 * s.radius[0],
                        s.mass_of(0), c.collisions.particle_particle.restitution);
  double worst = 0.0;
  while (scene.time() < c.time.end_s - 1e-12) {
    scene.step();
    ++m.steps;
    const double haff = haff_temperature(initial, t0, scene.time() - t_start);
    worst = std::max(worst, std::fabs(granular_temperature(s) / haff - 1.0));
  }
  m.wall_s += clock.seconds();
  return worst;
}

}  // namespace

// The deviation from Haff's law fluctuates from one random initial state to the next as much as
// any knob moves it (1000 disks), so it is the mean over three seeds (the case's and the next
// two), with its standard error; steps and wall time are summed over the seeds.
Measurement measure_granular_cooling(const Case& c) {
  constexpr int kSeeds = 3;
  Measurement m;
  std::vector<double> deviations;
  for (int k = 0; k < kSeeds; ++k) {
    Case seeded = c;
    seeded.seed = c.seed + k;
    deviations.push_back(haff_deviation(seeded, m));
  }
  double mean = 0.0;
  for (const double d : deviations)
    mean += d / kSeeds;
  double variance = 0.0;
  for (const double d : deviations)
    variance += (d - mean) * (d - mean) / (kSeeds - 1);
  m.error = mean;
  m.error_scatter = std::sqrt(variance / kSeeds);
  m.seeds = kSeeds;
  return m;
}

namespace {

// The gas alone, stepped to the case's end.
GasSolver run_gas(const Case& c, Measurement& m) {
  GasSolver gas(c);
  const std::int64_t steps = step_count(c.time);
  const WallClock clock;
  double iterations = 0.0;
  for (std::int64_t k = 0; k < steps; ++k)
    iterations += gas.step(c.time.dt_s).outer_iterations;
  m.wall_s = clock.seconds();
  m.stages.gas_s = m.wall_s;
  m.steps = steps;
  m.outer_iterations_per_step = steps > 0 ? iterations / static_cast<double>(steps) : 0.0;
  return gas;
}

}  // namespace

// Largest deviation of the u profile from the analytic one, over the centreline velocity.
Measurement measure_poiseuille(const Case& c) {
  Measurement m;
  const GasSolver gas = run_gas(c, m);
  const double h = c.domain.height_m;
  const double nu = c.gas->viscosity_pa_s / c.gas->density_kg_m3;
  const double g = c.gravity_m_s2.x;
  const StaggeredGrid& grid = gas.grid();
  double worst = 0.0;
  for (std::int32_t j = 0; j < grid.ny(); ++j) {
    const double exact = poiseuille_velocity(g, h, nu, (j + 0.5) * grid.dy());
    for (std::int32_t i = 0; i <= grid.nx(); ++i)
      worst = std::max(worst, std::fabs(gas.state().u[grid.u_face(i, j)] - exact));
  }
  m.error = worst / poiseuille_velocity(g, h, nu, 0.5 * h);
  return m;
}

GhiaDeviation ghia_deviation(const GasSolver& gas, const Case& c, const GhiaCentrelines& ghia) {
  const StaggeredGrid& g = gas.grid();
  const double lid = c.boundaries.top.wall_tangential_velocity_m_s;
  // u faces of column nx/2 lie on x = W/2 at y = (j + 1/2) dy; v faces of row ny/2 on y = H/2.
  const auto interpolate = [](double position, double spacing, auto value, std::int32_t count) {
    const double f = position / spacing - 0.5;
    const auto k = std::clamp(static_cast<std::int32_t>(std::floor(f)), 0, count - 2);
    const double w = f - k;
    return (1.0 - w) * value(k) + w * value(k + 1);
  };
  GhiaDeviation worst;
  for (std::size_t k = 0; k < ghia.y.size(); ++k) {
    const double u = interpolate(
        ghia.y[k] * c.domain.height_m, g.dy(),
        [&](std::int32_t j) { return gas.state().u[g.u_face(g.nx() / 2, j)]; }, g.ny());
    worst.u = std::max(worst.u, std::fabs(u / lid - ghia.u[k]));
  }
  for (std::size_t k = 0; k < ghia.x.size(); ++k) {
    const double v = interpolate(
        ghia.x[k] * c.domain.width_m, g.dx(),
        [&](std::int32_t i) { return gas.state().v[g.v_face(i, g.ny() / 2)]; }, g.nx());
    worst.v = std::max(worst.v, std::fabs(v / lid - ghia.v[k]));
  }
  return worst;
}

double cavity_re400_deviation(int cells, const std::string& convection) {
  const std::string n = std::to_string(cells);
  const Case c = preset_case_with(
      "lid_driven_cavity", R"({"gas": {"viscosity_pa_s": 0.0025, "grid": {"nx": )" + n +
                               R"(, "ny": )" + n + R"(}, "solver": {"convection": ")" + convection +
                               R"("}}, "time": {"dt_s": 0.2}})");
  GasSolver gas(c);
  for (int k = 0; k < 200; ++k)
    gas.step(c.time.dt_s);
  const GhiaDeviation deviation = ghia_deviation(gas, c, ghia_re400());
  return std::max(deviation.u, deviation.v);
}

// The larger of the two centreline deviations from Ghia et al.
Measurement measure_cavity(const Case& c) {
  Measurement m;
  const GhiaDeviation deviation = ghia_deviation(run_gas(c, m), c, ghia_re100());
  m.error = std::max(deviation.u, deviation.v);
  return m;
}

double bed_pressure_drop(const Simulation& sim) {
  const GasSolver& gas = sim.gas();
  const StaggeredGrid& grid = gas.grid();
  const auto row_mean = [&](std::int32_t j) {
    double sum = 0.0;
    for (std::int32_t i = 0; i < grid.nx(); ++i)
      sum += gas.state().p[grid.cell(i, j)];
    return sum / grid.nx();
  };
  const double span = sim.spec().domain.height_m - grid.dy();
  const double gas_weight =
      sim.spec().gas->density_kg_m3 * std::fabs(sim.spec().gravity_m_s2.y) * span;
  return row_mean(0) - row_mean(grid.ny() - 1) - gas_weight;
}

double bed_weight_per_area(const Simulation& sim) {
  const ParticleStore& p = sim.particles();
  double weight = 0.0;
  double diameter = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    weight += p.mass_of(i) * std::fabs(sim.spec().gravity_m_s2.y);
    diameter += 2.0 * p.radius[i];
  }
  const double depth = diameter / static_cast<double>(p.size());
  return weight / (sim.spec().domain.width_m * depth);
}

// Relative deviation of the pressure drop across the fluidised bed, averaged over the second
// half of the run, from the bed's weight per area (Kunii and Levenspiel 1991, ch. 3).
Measurement measure_fluidized_bed(const Case& c) {
  Simulation sim(c);
  double sum = 0.0;
  int samples = 0;
  Measurement m;
  run_to_end(sim, m, [&](const Simulation& s, const StepReport&) {
    if (s.time() > 0.5 * c.time.end_s) {
      sum += bed_pressure_drop(s);
      ++samples;
    }
  });
  m.error = std::fabs(sum / samples / bed_weight_per_area(sim) - 1.0);
  return m;
}

namespace {

std::vector<std::vector<Knob>> along(const std::string& member, const std::vector<double>& values,
                                     const std::vector<Knob>& fixed = {}) {
  std::vector<std::vector<Knob>> settings;
  for (const double value : values) {
    std::vector<Knob> knobs = fixed;
    knobs.push_back({member, value});
    settings.push_back(std::move(knobs));
  }
  return settings;
}

std::vector<std::vector<Knob>> grids(const std::vector<std::pair<double, double>>& sizes,
                                     const std::vector<Knob>& fixed = {}) {
  std::vector<std::vector<Knob>> settings;
  for (const auto& [nx, ny] : sizes) {
    std::vector<Knob> knobs{{"gas.grid.nx", nx}, {"gas.grid.ny", ny}};
    knobs.insert(knobs.end(), fixed.begin(), fixed.end());
    settings.push_back(std::move(knobs));
  }
  return settings;
}

template <typename T>
std::vector<T> joined(std::vector<T> a, const std::vector<T>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

std::vector<Scene> verification_scenes() {
  std::vector<Scene> scenes;
  scenes.push_back(
      {"settling_sand", "settling_sand",
       "terminal settling of 0.7 mm sand (the paper reports 6.09 m/s), the speed history by "
       "RK4 of m dv/dt = m g - F_d(v) (eqs 13-16)",
       "largest |v - v_ref(t)| over the terminal velocity",
       along("time.dt_s", {4e-3, 2e-3, 1e-3, 5e-4, 2e-4, 1e-4, 5e-5}),
       along("time.dt_s", {2e-3, 5e-4}), "{}", R"({"time": {"end_s": 0.5}})", measure_settling});
  scenes.push_back({"oblique_wall_impact", "oblique_wall_impact",
                    "closed-form hard-sphere rebound of Wang and Mason (1992), paper section 2.1",
                    "largest deviation of v_t', v_n', R w' over the impact speed, 5-85 degrees",
                    along("time.dt_s", {1e-2, 1e-3, 1e-4}), along("time.dt_s", {1e-3}),
                    R"({"output": {"snapshot_interval_s": 0.01}})", "{}", measure_oblique_impact});
  scenes.push_back(
      {"granular_gas_cooling", "granular_gas_cooling",
       "Haff's law (Haff 1983) with the Enskog cooling time of hard disks (Henderson 1975)",
       "largest |T / T_Haff - 1| from 0.02 s to the end, mean of three seeds",
       joined(
           joined(along("collisions.collapse_remedy.contact_duration_s", {1e-7, 1e-6, 1e-5, 1e-4}),
                  along("collisions.search_cell_diameters", {2.0, 4.0})),
           along("time.dt_s", {1e-4, 1e-2})),
       along("collisions.collapse_remedy.contact_duration_s", {1e-6, 1e-4}), "{}",
       R"({"time": {"end_s": 0.1}})", measure_granular_cooling});
  scenes.push_back(
      {"poiseuille_channel", "poiseuille_channel",
       "plane Poiseuille flow, u = g y (h - y) / (2 nu)",
       "largest |u - u_exact| over the centreline velocity, at steady state",
       joined(joined(along("gas.grid.ny", {4, 8, 16, 32, 64}),
                     along("time.dt_s", {0.2, 1.0}, {{"gas.grid.ny", 16}})),
              joined(along("gas.solver.simple_tolerance", {1e-8}, {{"gas.grid.ny", 32}}),
                     along("gas.solver.simple_tolerance", {1e-8}, {{"gas.grid.ny", 64}}))),
       along("gas.grid.ny", {8, 16}), R"({"gas": {"solver": {"max_simple_iterations": 2000}}})",
       R"({"time": {"end_s": 5.0}})", measure_poiseuille});
  scenes.push_back(
      {"lid_driven_cavity", "lid_driven_cavity",
       "Ghia, Ghia and Shin (1982), Re = 100, Tables I and II",
       "largest |u - u_Ghia|, |v - v_Ghia| on the centrelines over the lid speed",
       joined(grids({{16, 16}, {32, 32}, {64, 64}}),
              along("gas.solver.simple_tolerance", {1e-2, 1e-4},
                    {{"gas.grid.nx", 32}, {"gas.grid.ny", 32}})),
       grids({{16, 16}}),
       R"({"time": {"dt_s": 0.2, "end_s": 30.0}, "gas": {"solver": {"max_simple_iterations": 500}}})",
       R"({"time": {"end_s": 6.0}})", measure_cavity});
  scenes.push_back({"packed_bed_rising_gas", "packed_bed_rising_gas",
                    "fluidised-bed momentum balance: pressure drop = bed weight per area (Kunii "
                    "and Levenspiel 1991, ch. 3)",
                    "|dp / (W / A) - 1|, dp averaged over the second half of the run",
                    joined(grids({{8, 24}, {22, 60}}, {{"time.dt_s", 5e-5}}),
                           joined(grids({{8, 24}}, {{"time.dt_s", 1e-4}}),
                                  grids({{8, 24}}, {{"time.dt_s", 2e-4}}))),
                    grids({{8, 24}}, {{"time.dt_s", 2e-4}}), R"({"time": {"end_s": 0.4}})",
                    R"({"time": {"end_s": 0.05}})", measure_fluidized_bed});
  return scenes;
}

}  // namespace riser
