#pragma once

// The case: one JSON document from which everything a run does follows. These are plain
// aggregates in SI units; the member initialisers are the defaults a case file may omit.
// case_description.cpp states, once, the JSON key, range, unit and meaning of every member; the
// reader, the writer and the JSON Schema all follow from it.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/core/vec2.hpp"

namespace riser {

inline constexpr int kCaseSchemaVersion = 1;

enum class Side { left, right, bottom, top };
inline constexpr std::array<Side, 4> kAllSides = {Side::left, Side::right, Side::bottom, Side::top};

// Unit normal of a side, pointing into the domain.
constexpr Vec2 inward_normal(Side side) {
  switch (side) {
    case Side::left:
      return {1.0, 0.0};
    case Side::right:
      return {-1.0, 0.0};
    case Side::bottom:
      return {0.0, 1.0};
    case Side::top:
      return {0.0, -1.0};
  }
  return {};
}

enum class BoundaryKind { wall, velocity_inlet, outlet, periodic };
// What a side does to a particle that reaches it.
enum class ParticleExit { reflect, remove };

// One point of an inflow profile: position along the side (m, from its start: x for bottom and
// top, y for left and right) and the superficial inflow velocity there (m/s, into the domain).
struct ProfilePoint {
  double position_m = 0.0;
  double inflow_velocity_m_s = 0.0;
};

struct Boundary {
  BoundaryKind kind = BoundaryKind::wall;
  // wall: tangential velocity of the wall surface, seen by the gas and by colliding particles.
  double wall_tangential_velocity_m_s = 0.0;
  // velocity_inlet: exactly one of a uniform inflow velocity or a piecewise-linear profile, as
  // the superficial gas velocity (volume flux per area, eps u) into the domain.
  std::optional<double> inflow_velocity_m_s;
  std::vector<ProfilePoint> inflow_profile;
  ParticleExit inlet_particles = ParticleExit::reflect;
  // outlet: zero normal gradient for the gas; particles leave unless the outlet is a screen.
  ParticleExit outlet_particles = ParticleExit::remove;
};

// An outlet that lets particles out: what leaves through it is the riser's solids flux, and, in
// a closed loop, what returns.
constexpr bool removes_as_outlet(const Boundary& b) {
  return b.kind == BoundaryKind::outlet && b.outlet_particles == ParticleExit::remove;
}

struct Boundaries {
  Boundary left{};
  Boundary right{};
  Boundary bottom{};
  Boundary top{};

  const Boundary& operator[](Side side) const;
  Boundary& operator[](Side side);
};

struct Domain {
  double width_m = 0.0;
  double height_m = 0.0;
};

struct GasGrid {
  std::int64_t nx = 0;
  std::int64_t ny = 0;
};

enum class TimeScheme { crank_nicolson, implicit_euler };
enum class PressureVelocityAlgorithm { simple, simplec, piso };
enum class ConvectionScheme { upwind, van_leer };

struct GasSolverSettings {
  PressureVelocityAlgorithm algorithm = PressureVelocityAlgorithm::simple;
  std::int64_t piso_correctors = 2;
  std::int64_t max_piso_correctors = 10;
  double piso_tolerance = 1e-4;
  ConvectionScheme convection = ConvectionScheme::upwind;
  TimeScheme time_scheme = TimeScheme::crank_nicolson;
  double linear_relative_tolerance = 1e-4;
  std::int64_t max_simple_iterations = 50;
  double simple_tolerance = 1e-6;
  double velocity_relaxation = 0.7;
  double pressure_relaxation = 0.3;
};

struct Gas {
  double density_kg_m3 = 0.0;
  double viscosity_pa_s = 0.0;
  GasGrid grid{};
  Vec2 initial_velocity_m_s{};
  GasSolverSettings solver{};
};

struct Species {
  std::string name;
  double diameter_m = 0.0;
  double density_kg_m3 = 0.0;
};

// Coefficients of one kind of contact (Wang and Mason 1992; paper section 2.1).
struct ContactParameters {
  double restitution = 0.9;
  double friction = 0.3;
  // Not given in the paper; 0.33 after Hoomans et al. (1996), who used e = 0.9, mu = 0.3 too.
  double tangential_restitution = 0.33;
};

// Coefficients that differ from the case's defaults; resolving fills the others in.
struct ContactOverride {
  std::optional<double> restitution;
  std::optional<double> friction;
  std::optional<double> tangential_restitution;
};

struct PairOverride {
  std::vector<std::string> species;  // exactly two names; may be equal
  ContactOverride contact{};
};

struct WallOverride {
  std::string species;
  ContactOverride contact{};
};

enum class CollapseRemedyKind { tc_model, restitution_threshold, none };

struct CollapseRemedy {
  CollapseRemedyKind kind = CollapseRemedyKind::tc_model;
  // tc_model (Luding and McNamara 1998): a particle that collided less than this long ago
  // collides elastically.
  double contact_duration_s = 1e-5;
  // restitution_threshold: collisions with a normal approach speed below this are elastic.
  double normal_velocity_m_s = 1e-3;
};

// Resting particles put to sleep (docs/design.md section 2.3): a sleeper is fixed, a partner of
// infinite mass, until an impact, the gas or the loss of its support wakes it.
struct Sleep {
  // A particle whose centre is slower than this after a collision stops, and falls asleep if
  // its partner was a fixed support below it.
  double speed_m_s = 0.01;
  // An impact that approaches a sleeper faster than this wakes it.
  double wake_speed_m_s = 0.05;
};

struct Collisions {
  bool enabled = true;
  ContactParameters particle_particle{};
  ContactParameters particle_wall{};
  std::vector<PairOverride> pair_overrides;
  std::vector<WallOverride> wall_overrides;
  CollapseRemedy collapse_remedy{};
  std::optional<Sleep> sleep;  // absent: no particle sleeps
  // Guard against a runaway sequence: a particle in more collisions than this within one time
  // step stops the run with an error naming it and the time.
  std::int64_t max_collisions_per_particle_per_step = 10000;
  // Cells of the collision search, in largest particle diameters (1 is the smallest that works;
  // a huge value makes one cell: an all-pairs search).
  double search_cell_diameters = 1.0;
};

enum class CouplingMode { two_way, one_way, none };
enum class DragLaw { wen_yu };
enum class PorosityConversion { ouyang_li_3d, area_2d, hoomans_fcc };
// Which share of the pressure gradient the gas momentum equation carries.
enum class GasPressureGradient { eps_grad_p, grad_p };

struct Coupling {
  CouplingMode mode = CouplingMode::two_way;
  DragLaw drag_law = DragLaw::wen_yu;
  double porosity_exponent = 4.7;
  double porosity_floor = 0.35;
  PorosityConversion porosity_conversion = PorosityConversion::ouyang_li_3d;
  GasPressureGradient gas_pressure_gradient = GasPressureGradient::eps_grad_p;
  // On: the particles take the share of the pressure gradient the gas leaves, and the drag
  // porosity exponent is porosity_exponent - 1 (drag_porosity_exponent).
  bool pressure_gradient_force = false;
  // The drag sees the gas velocity without the particle's own disturbance (two-way only).
  bool undisturbed_gas_velocity = false;
};

// Number fractions by species name.
using SpeciesFractions = std::vector<std::pair<std::string, double>>;

struct Region {
  double x_min_m = 0.0;
  double x_max_m = 0.0;
  double y_min_m = 0.0;
  double y_max_m = 0.0;
};

inline constexpr std::int64_t kMaxBedParticles = 100000000;

struct RandomBed {
  // Exactly one of the two: the number of particles, or the solids mass per metre of slab depth
  // (kg/m, each particle's mass over its own diameter, as Gs counts it), placed as the nearest
  // whole number of particles.
  std::optional<std::int64_t> count;
  std::optional<double> mass_kg_per_m;
  Region region{};
  SpeciesFractions number_fractions;
  Vec2 velocity_m_s{};
  // Each velocity component gets an independent uniform disturbance in [-a, a].
  double velocity_disturbance_m_s = 0.0;
  std::optional<std::int64_t> seed;  // absent: derived from the case seed and the bed's index
};

struct ExplicitParticle {
  Vec2 position_m{};
  Vec2 velocity_m_s{};
  double spin_rad_s = 0.0;
  std::string species;
};

struct InitialParticles {
  std::vector<RandomBed> random_beds;
  std::vector<ExplicitParticle> particles;
};

enum class FeedBlocked { defer, drop, fail };

struct Feed {
  Side side = Side::bottom;
  std::optional<double> from_m;  // along the side; absent: its start
  std::optional<double> to_m;    // along the side; absent: its end
  std::optional<double> particles_per_s;
  std::optional<double> mass_rate_kg_s_per_m;
  SpeciesFractions number_fractions;
  Vec2 velocity_m_s{};
  double velocity_disturbance_m_s = 0.0;
  double start_s = 0.0;
  std::optional<double> end_s;  // absent: until the run ends
  FeedBlocked when_blocked = FeedBlocked::defer;
};

// The return leg of a closed solids loop (docs/operation.md): a delay line, not a simulated
// standpipe. Every particle that leaves through an outlet comes back, with its id and species,
// delay_s after it left, through the return opening at the stated entry velocity.
struct SolidsReturn {
  double delay_s = 0.0;
  Side side = Side::left;
  std::optional<double> from_m;  // along the side; absent: its start
  std::optional<double> to_m;    // along the side; absent: its end
  Vec2 velocity_m_s{};
  double velocity_disturbance_m_s = 0.0;
  FeedBlocked when_blocked = FeedBlocked::defer;
};

struct Time {
  double dt_s = 5e-5;
  double end_s = 0.0;
};

enum class GasField { porosity, gas_velocity, pressure, momentum_source };

struct Output {
  double snapshot_interval_s = 0.01;
  std::vector<GasField> gas_fields = {GasField::porosity, GasField::gas_velocity,
                                      GasField::pressure};
  bool particles = true;
  double checkpoint_interval_s = 0.1;
};

// Time series recorded over the run (sim/diagnostics), and the settings of their measures.
struct Diagnostics {
  // Absent: every millisecond of simulated time, or every step when dt is longer.
  std::optional<double> interval_s;
  // A gas cell belongs to a cluster when this fraction of its area is covered by particles.
  double cluster_solids_fraction = 0.2;
  std::int64_t height_bins = 44;
  std::int64_t histogram_bins = 40;
  // Vertical velocity histograms span [-range, range]; kinetic energy per mass [0, range^2 / 2].
  double velocity_range_m_s = 10.0;
  // Time-mean fields (docs/operation.md): summed in blocks this long (absent: 0.1 s, at least
  // interval_s), and averaged from this time on (absent: from the end of the start-up transient
  // found when the run ends).
  std::optional<double> time_mean_block_s;
  std::optional<double> time_mean_from_s;
};

// One change of the steerable members at a step boundary (docs/case-file.md, "Schedules"): what a
// PATCH of a running run records, and what a replay of it takes.
struct ScheduledChange {
  std::int64_t step = 0;         // taken after this many steps
  std::optional<double> time_s;  // the simulated time it was taken at, for the reader
  std::string patch_json;        // an RFC 7396 merge patch of the case's steerable members
  std::string origin;            // who asked for it
};

struct RampPoint {
  double time_s = 0.0;
  double value = 0.0;
};

// A steerable number as a piecewise-linear function of simulated time, sampled every every_s
// from its first point and at its last; before the first point the case's own value holds, after
// the last the last value.
struct Ramp {
  std::string member;  // JSON pointer of a steerable number, e.g. "/feed/particles_per_s"
  double every_s = 0.01;
  std::vector<RampPoint> points;
};

struct Schedule {
  std::vector<ScheduledChange> changes;  // in step order
  std::vector<Ramp> ramps;
};

struct Case {
  std::int64_t schema_version = kCaseSchemaVersion;
  std::string name;
  std::string description;
  std::int64_t seed = 1;
  Domain domain{};
  Boundaries boundaries{};
  std::optional<Gas> gas;
  Vec2 gravity_m_s2{0.0, -9.81};
  std::vector<Species> species;
  Collisions collisions{};
  Coupling coupling{};
  InitialParticles initial_particles{};
  std::optional<Feed> feed;                   // with solids_return: the make-up feed
  std::optional<SolidsReturn> solids_return;  // absent: an open riser, as in the paper
  Time time{};
  Output output{};
  Diagnostics diagnostics{};
  Schedule schedule{};
};

}  // namespace riser
