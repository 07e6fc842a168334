#pragma once

// The verification scenes of the accuracy-cost report, each with an exact or published
// reference and the cost knobs it is swept over (docs/speed-vs-error/README.md).

#include <string>
#include <string_view>
#include <vector>

#include "sim/accuracy/measurement.hpp"
#include "sim/accuracy/references.hpp"
#include "sim/case/case.hpp"

namespace riser {

struct Scene {
  std::string name;
  std::string preset;
  std::string reference;                    // what the error is measured against, with its citation
  std::string error_measure;                // what the error number is
  std::vector<std::vector<Knob>> settings;  // the full matrix
  std::vector<std::vector<Knob>> quick_settings;  // `riser bench --quick`
  std::string base_patch;   // applied to the preset under the knobs of every setting
  std::string quick_patch;  // and, in quick runs, a shorter end time
  Measurement (*measure)(const Case& c);
};

std::vector<Scene> verification_scenes();

// The preset `name` with the merge patch applied; throws std::invalid_argument naming every
// error when the result does not validate.
Case preset_case_with(std::string_view name, std::string_view patch);

class GasSolver;
class Simulation;

// Largest deviation of u on the vertical and of v on the horizontal centreline of a lid-driven
// cavity from a table of Ghia et al. (1982) (references.hpp), over the lid speed (linear
// interpolation between faces).
struct GhiaDeviation {
  double u = 0.0;
  double v = 0.0;
};
GhiaDeviation ghia_deviation(const GasSolver& gas, const Case& c, const GhiaCentrelines& ghia);

// The lid-driven cavity at Re = 400 (preset lid_driven_cavity with a viscosity of 0.0025 Pa s) on
// cells x cells with the convection scheme `convection` ("upwind", "van_leer"), run 40 s (40
// lid passages, 200 steps of 0.2 s) to steady state: the larger of its centreline deviations
// from Ghia et al.'s Re = 400 tables, over the lid speed.
double cavity_re400_deviation(int cells, const std::string& convection);

// Pressure drop across a fluidised bed (Pa), between the lowest and the highest row of pressure
// nodes (the span of the gas momentum equations), less the gas's own weight over that span.
double bed_pressure_drop(const Simulation& sim);
// Weight per area (Pa) of the particles in the slab one mean diameter deep (paper eq 21).
double bed_weight_per_area(const Simulation& sim);

// Granular temperature T = m <|v - V|^2> / 2 of equal particles (two degrees of freedom), V the
// mean velocity.
class ParticleStore;
double granular_temperature(const ParticleStore& s);

// Each scene's error measure, for the tests.
Measurement measure_settling(const Case& c);
Measurement measure_oblique_impact(const Case& c);
Measurement measure_granular_cooling(const Case& c);
Measurement measure_poiseuille(const Case& c);
Measurement measure_cavity(const Case& c);
Measurement measure_fluidized_bed(const Case& c);

}  // namespace riser
