#include "sim/case/case_description.hpp"

#include <array>

namespace riser {
namespace {

using spec::Alternative;
using spec::Choice;
using spec::FieldVisitor;
using spec::IntegerRule;
using spec::ListRule;
using spec::Need;
using spec::NumberRule;
using spec::TextRule;

constexpr double kMaxLength_m = 100.0;
constexpr double kMaxSpeed_m_s = 1000.0;

constexpr NumberRule length_rule(std::string_view description) {
  return {.min = 1e-4, .max = kMaxLength_m, .unit = "m", .description = description};
}
constexpr NumberRule coordinate_rule(std::string_view description) {
  return {.min = 0.0, .max = kMaxLength_m, .unit = "m", .description = description};
}
constexpr NumberRule velocity_rule(std::string_view description) {
  return {.min = -kMaxSpeed_m_s, .max = kMaxSpeed_m_s, .unit = "m/s", .description = description};
}
// Inflow is the superficial gas velocity (gas volume flux per area, eps u) into the domain.
constexpr NumberRule inflow_rule(std::string_view description) {
  return {.min = 0.0, .max = kMaxSpeed_m_s, .unit = "m/s", .description = description};
}
constexpr NumberRule disturbance_rule(std::string_view description) {
  return {.min = 0.0, .max = kMaxSpeed_m_s, .unit = "m/s", .description = description};
}
constexpr NumberRule unit_interval_rule(std::string_view description) {
  return {.min = 0.0, .max = 1.0, .unit = "1", .description = description};
}
constexpr NumberRule duration_rule(std::string_view description) {
  return {.min = 0.0, .max = 1e6, .min_exclusive = true, .unit = "s", .description = description};
}

// A member that may change while a run goes on (docs/case-file.md, "Steering").
constexpr NumberRule steerable(NumberRule rule) {
  rule.steerable = true;
  return rule;
}

constexpr std::array kSideChoices = {
    Choice{"left", "x = 0"},
    Choice{"right", "x = domain width"},
    Choice{"bottom", "y = 0"},
    Choice{"top", "y = domain height"},
};
constexpr std::array kExitChoices = {
    Choice{"reflect", "particles collide with the side as with a wall"},
    Choice{"remove", "particles that reach the side leave the domain and are counted"},
};
constexpr std::array kFeedBlockedChoices = {
    Choice{"defer", "it waits and enters as soon as there is room; the backlog is reported"},
    Choice{"drop", "it is not inserted, and counted as dropped"},
    Choice{"fail", "the run stops with an error"},
};
constexpr std::array kTimeSchemeChoices = {
    Choice{"crank_nicolson", "second order in time, as the paper (section 4)"},
    Choice{"implicit_euler", "first order, more damping"},
};
constexpr std::array kAlgorithmChoices = {
    Choice{"simple",
           "SIMPLE outer iterations to convergence every step, as the paper (Patankar "
           "1980)"},
    Choice{"simplec",
           "SIMPLE with the consistent velocity correction (Van Doormaal and Raithby "
           "1984); converges in fewer iterations without pressure relaxation"},
    Choice{"piso",
           "one momentum predictor and gas.solver.piso_correctors pressure correctors "
           "per step, more while the momentum residual is above gas.solver.piso_tolerance, "
           "no outer iterations (Issa 1986); for small time steps"},
};
constexpr std::array kConvectionChoices = {
    Choice{"upwind", "first-order upwind, as the paper (section 4)"},
    Choice{"van_leer",
           "second order where the flow is smooth, bounded by the van Leer limiter "
           "(1974), by deferred correction on the upwind matrix"},
};
constexpr std::array kCouplingChoices = {
    Choice{"two_way", "drag acts on particles and, by Newton's third law, on the gas (eq 20)"},
    Choice{"one_way", "the gas drags particles; particles do not act on the gas"},
    Choice{"none", "no drag; required when there is no gas"},
};
constexpr std::array kDragChoices = {
    Choice{"wen_yu",
           "paper eqs 13-16: C_d of Rowe and Henwood (1961) for an isolated sphere times "
           "eps^-n (Wen and Yu 1966)"},
};
constexpr std::array kPorosityConversionChoices = {
    Choice{"ouyang_li_3d",
           "paper eq 23 as printed: 1 - eps_3d = sqrt(2)/sqrt(pi sqrt 3) (1 - eps_2d)^1.5 (after "
           "Ouyang and Li 1999), a hexagonal monolayer to simple cubic packing (solids 0.524)"},
    Choice{"area_2d", "the 2D area fraction of eq 22, unconverted"},
    Choice{"hoomans_fcc",
           "eq 23 with the coefficient of Hoomans et al. (1996), 2/sqrt(pi sqrt 3): a hexagonal "
           "monolayer to face-centred cubic packing (solids 0.7405)"},
};
constexpr std::array kGasPressureGradientChoices = {
    Choice{"eps_grad_p",
           "paper eq 18: the gas carries -eps grad p, the particles the rest only with "
           "pressure_gradient_force (Gidaspow's model A); without it, the paper's form, a "
           "fluidised bed's pressure drop comes out near its weight over eps"},
    Choice{"grad_p",
           "the gas carries all of -grad p and the particles' drag with exponent n is the whole "
           "fluid force (Gidaspow's model B): a fluidised bed's pressure drop is its weight; not "
           "with pressure_gradient_force"},
};
constexpr std::array kGasFieldChoices = {
    Choice{"porosity", "eps at cell centres (1)"},
    Choice{"gas_velocity", "u, v interpolated to cell centres (m/s)"},
    Choice{"pressure", "p at cell centres (Pa)"},
    Choice{"momentum_source", "particle-gas force per volume at cell centres (N/m^3)"},
};

void describe_profile_point(FieldVisitor& v, ProfilePoint& point) {
  v.number("position_m", point.position_m,
           coordinate_rule("position along the side, from its start"), Need::required);
  v.number("inflow_velocity_m_s", point.inflow_velocity_m_s,
           inflow_rule("superficial inflow velocity at this position"), Need::required);
}

void describe_boundary(FieldVisitor& v, Boundary& boundary) {
  const std::array alternatives = {
      Alternative{"wall", "no-slip wall for the gas; particles collide with it",
                  [&boundary](FieldVisitor& w) {
                    w.number("tangential_velocity_m_s", boundary.wall_tangential_velocity_m_s,
                             velocity_rule("velocity of the wall surface along the side, in the "
                                           "direction of increasing x or y (a moving lid)"),
                             Need::optional);
                  }},
      Alternative{
          "velocity_inlet", "prescribed gas inflow (needs a gas)",
          [&boundary](FieldVisitor& w) {
            w.optional_number("inflow_velocity_m_s", boundary.inflow_velocity_m_s,
                              steerable(inflow_rule("uniform superficial inflow velocity")));
            w.object_list("inflow_profile",
                          spec::object_list_of(boundary.inflow_profile, describe_profile_point),
                          ListRule{.min_items = 2,
                                   .max_items = 10000,
                                   .description = "piecewise-linear inflow profile, "
                                                  "positions strictly increasing; "
                                                  "constant beyond its ends",
                                   .steerable = true},
                          Need::optional);
            constexpr std::array<std::string_view, 2> one_of = {"inflow_velocity_m_s",
                                                                "inflow_profile"};
            w.exactly_one_of(one_of);
            spec::enumeration(w, "particles", boundary.inlet_particles, kExitChoices,
                              "what the inlet does to particles (a distributor reflects)");
          }},
      Alternative{"outlet", "zero normal gradient for the gas, outflow corrected to balance mass",
                  [&boundary](FieldVisitor& w) {
                    spec::enumeration(w, "particles", boundary.outlet_particles, kExitChoices,
                                      "what the outlet does to particles (reflect: a screen)");
                  }},
      Alternative{"periodic", "periodic with the opposite side, which must be periodic too",
                  [](FieldVisitor&) {}},
  };
  int kind = spec::choice_index(boundary.kind);
  v.variant("kind", kind, alternatives, "boundary condition of this side");
  boundary.kind = static_cast<BoundaryKind>(kind);
}

void describe_boundaries(FieldVisitor& v, Boundaries& boundaries) {
  for (const Side side : kAllSides) {
    const Choice& choice = kSideChoices[static_cast<std::size_t>(side)];
    v.object(
        choice.name, choice.description,
        [&boundaries, side](FieldVisitor& w) { describe_boundary(w, boundaries[side]); },
        Need::optional);
  }
}

void describe_solver(FieldVisitor& v, GasSolverSettings& solver) {
  spec::enumeration(v, "algorithm", solver.algorithm, kAlgorithmChoices,
                    "pressure-velocity coupling of each gas step");
  v.integer(
      "piso_correctors", solver.piso_correctors,
      IntegerRule{.min = 2,
                  .max = 10,
                  .description = "pressure correctors per step of the piso algorithm at least"},
      Need::optional);
  v.integer("max_piso_correctors", solver.max_piso_correctors,
            IntegerRule{.min = 2,
                        .max = 50,
                        .description = "pressure correctors per step of the piso algorithm at "
                                       "most, no fewer than piso_correctors; a step still above "
                                       "piso_tolerance after them is an error"},
            Need::optional);
  v.number("piso_tolerance", solver.piso_tolerance,
           NumberRule{.min = 0.0,
                      .max = 0.1,
                      .min_exclusive = true,
                      .unit = "1",
                      .description = "piso adds correctors beyond piso_correctors while the "
                                     "largest residual of a face velocity's momentum equation, "
                                     "over the largest gas speed on a face, is above this"},
           Need::optional);
  spec::enumeration(v, "convection", solver.convection, kConvectionChoices,
                    "discretisation of the convective flux of gas momentum");
  spec::enumeration(v, "time_scheme", solver.time_scheme, kTimeSchemeChoices,
                    "time discretisation of the gas momentum equations");
  v.number("linear_relative_tolerance", solver.linear_relative_tolerance,
           NumberRule{.min = 1e-12,
                      .max = 0.5,
                      .unit = "1",
                      .description = "each momentum solve stops when its residual has fallen by "
                                     "this factor from where it started (or below 1e-12); "
                                     "SIMPLE's outer iterations drive the start to zero"},
           Need::optional);
  v.integer("max_simple_iterations", solver.max_simple_iterations,
            IntegerRule{.min = 1,
                        .max = 10000,
                        .description = "SIMPLE (or SIMPLEC) outer iterations per step "
                                       "at most; more is an error (PISO makes one)"},
            Need::optional);
  v.number("simple_tolerance", solver.simple_tolerance,
           NumberRule{.min = 0.0,
                      .max = 0.1,
                      .min_exclusive = true,
                      .unit = "1",
                      .description = "SIMPLE (or SIMPLEC) stops when the largest cell mass "
                                     "imbalance, relative to rho_g U_ref dx (U_ref the largest "
                                     "boundary or initial gas speed, 1 m/s if all are zero), "
                                     "and the change of the velocities over U_ref fall below "
                                     "this (PISO does not iterate)"},
           Need::optional);
  v.number("velocity_relaxation", solver.velocity_relaxation,
           NumberRule{.min = 0.0,
                      .max = 1.0,
                      .min_exclusive = true,
                      .unit = "1",
                      .description = "under-relaxation of the momentum equations (SIMPLE and "
                                     "SIMPLEC; PISO does not relax)"},
           Need::optional);
  v.number("pressure_relaxation", solver.pressure_relaxation,
           NumberRule{.min = 0.0,
                      .max = 1.0,
                      .min_exclusive = true,
                      .unit = "1",
                      .description = "under-relaxation of the pressure correction (SIMPLE and "
                                     "SIMPLEC; PISO does not relax)"},
           Need::optional);
}

void describe_gas(FieldVisitor& v, Gas& gas) {
  v.number("density_kg_m3", gas.density_kg_m3,
           NumberRule{
               .min = 1e-3, .max = 1e4, .unit = "kg/m^3", .description = "gas density (constant)"},
           Need::required);
  v.number(
      "viscosity_pa_s", gas.viscosity_pa_s,
      NumberRule{.min = 1e-7, .max = 1e3, .unit = "Pa s", .description = "dynamic shear viscosity"},
      Need::required);
  v.object(
      "grid", "uniform staggered grid of the gas (pressure and porosity at cell centres)",
      [&gas](FieldVisitor& w) {
        const IntegerRule cells{.min = 1, .max = 1 << 20, .description = ""};
        IntegerRule nx = cells;
        nx.description = "cells across the width";
        IntegerRule ny = cells;
        ny.description = "cells along the height";
        w.integer("nx", gas.grid.nx, nx, Need::required);
        w.integer("ny", gas.grid.ny, ny, Need::required);
      },
      Need::required);
  v.vec2("initial_velocity_m_s", gas.initial_velocity_m_s,
         velocity_rule("uniform gas velocity at t = 0"), Need::optional);
  v.object(
      "solver", "SIMPLE settings", [&gas](FieldVisitor& w) { describe_solver(w, gas.solver); },
      Need::optional);
}

void describe_species(FieldVisitor& v, Species& species) {
  v.text("name", species.name,
         TextRule{.max_length = 40,
                  .identifier = true,
                  .description = "unique name, used by fractions and overrides"},
         Need::required);
  v.number("diameter_m", species.diameter_m,
           NumberRule{.min = 1e-6, .max = 0.1, .unit = "m", .description = "sphere diameter"},
           Need::required);
  v.number(
      "density_kg_m3", species.density_kg_m3,
      NumberRule{
          .min = 1.0, .max = 1e5, .unit = "kg/m^3", .description = "apparent particle density"},
      Need::required);
}

constexpr NumberRule kRestitutionRule = {
    .min = 0.0, .max = 1.0, .unit = "1", .description = "coefficient of normal restitution e"};
constexpr NumberRule kFrictionRule = {
    .min = 0.0,
    .max = 10.0,
    .unit = "1",
    .description = "coefficient of dynamic (Coulomb) friction mu"};
constexpr NumberRule kTangentialRestitutionRule = {
    .min = 0.0,
    .max = 1.0,
    .unit = "1",
    .description = "coefficient of tangential restitution beta0 of sticking collisions"};

void describe_contact(FieldVisitor& v, ContactParameters& contact) {
  v.number("restitution", contact.restitution, kRestitutionRule, Need::optional);
  v.number("friction", contact.friction, kFrictionRule, Need::optional);
  v.number("tangential_restitution", contact.tangential_restitution, kTangentialRestitutionRule,
           Need::optional);
}

// An override names only what differs; the rest comes from particle_particle or particle_wall.
void describe_contact_override(FieldVisitor& v, ContactOverride& contact) {
  v.optional_number("restitution", contact.restitution, kRestitutionRule);
  v.optional_number("friction", contact.friction, kFrictionRule);
  v.optional_number("tangential_restitution", contact.tangential_restitution,
                    kTangentialRestitutionRule);
}

void describe_pair_override(FieldVisitor& v, PairOverride& pair) {
  v.text_list("species", pair.species, TextRule{.max_length = 40, .identifier = true},
              ListRule{.min_items = 2,
                       .max_items = 2,
                       .description = "the two species names (equal for like pairs)"},
              Need::required);
  describe_contact_override(v, pair.contact);
}

void describe_wall_override(FieldVisitor& v, WallOverride& wall) {
  v.text("species", wall.species,
         TextRule{.max_length = 40, .identifier = true, .description = "species name"},
         Need::required);
  describe_contact_override(v, wall.contact);
}

void describe_collapse_remedy(FieldVisitor& v, CollapseRemedy& remedy) {
  const std::array alternatives = {
      Alternative{"tc_model",
                  "TC model (Luding and McNamara 1998): a collision within contact_duration_s of "
                  "a particle's previous collision is elastic",
                  [&remedy](FieldVisitor& w) {
                    w.number("contact_duration_s", remedy.contact_duration_s,
                             NumberRule{.min = 0.0,
                                        .max = 1.0,
                                        .min_exclusive = true,
                                        .unit = "s",
                                        .description = "the duration t_c of a contact"},
                             Need::optional);
                  }},
      Alternative{"restitution_threshold",
                  "restitution goes to 1 below a small normal approach speed",
                  [&remedy](FieldVisitor& w) {
                    w.number("normal_velocity_m_s", remedy.normal_velocity_m_s,
                             NumberRule{.min = 0.0,
                                        .max = 10.0,
                                        .min_exclusive = true,
                                        .unit = "m/s",
                                        .description = "collisions slower than this are elastic"},
                             Need::optional);
                  }},
      Alternative{"none",
                  "constant restitution; dense or resting beds may stop with a runaway error",
                  [](FieldVisitor&) {}},
  };
  int kind = spec::choice_index(remedy.kind);
  v.variant("kind", kind, alternatives, "remedy for inelastic collapse and resting contact");
  remedy.kind = static_cast<CollapseRemedyKind>(kind);
}

void describe_sleep(FieldVisitor& v, Sleep& sleep) {
  v.number("speed_m_s", sleep.speed_m_s,
           NumberRule{.min = 0.0,
                      .max = 10.0,
                      .min_exclusive = true,
                      .unit = "m/s",
                      .description = "a particle whose centre is slower than this after a "
                                     "collision stops, and falls asleep if its partner was a "
                                     "fixed support below it"},
           Need::optional);
  v.number("wake_speed_m_s", sleep.wake_speed_m_s,
           NumberRule{.min = 0.0,
                      .max = 100.0,
                      .min_exclusive = true,
                      .unit = "m/s",
                      .description = "an impact approaching a sleeper faster than this wakes it; "
                                     "at least speed_m_s"},
           Need::optional);
}

void describe_collisions(FieldVisitor& v, Collisions& collisions) {
  v.boolean("enabled", collisions.enabled,
            "false: particles pass through each other (no collision search)");
  v.object(
      "particle_particle", "contact between any two particles unless overridden",
      [&collisions](FieldVisitor& w) { describe_contact(w, collisions.particle_particle); },
      Need::optional);
  v.object(
      "particle_wall", "contact between a particle and a wall unless overridden",
      [&collisions](FieldVisitor& w) { describe_contact(w, collisions.particle_wall); },
      Need::optional);
  v.object_list("pair_overrides",
                spec::object_list_of(collisions.pair_overrides, describe_pair_override),
                ListRule{.max_items = 64, .description = "contact coefficients of species pairs"},
                Need::optional);
  v.object_list("wall_overrides",
                spec::object_list_of(collisions.wall_overrides, describe_wall_override),
                ListRule{.max_items = 8, .description = "wall contact coefficients by species"},
                Need::optional);
  v.object(
      "collapse_remedy", "inelastic-collapse remedy",
      [&collisions](FieldVisitor& w) { describe_collapse_remedy(w, collisions.collapse_remedy); },
      Need::optional);
  bool sleeps = collisions.sleep.has_value();
  Sleep sleep = collisions.sleep.value_or(Sleep{});
  v.nullable_object(
      "sleep", sleeps,
      "resting particles put to sleep (fixed, of infinite mass) until an impact, the gas or the "
      "loss of their support wakes them; null (the default) for none",
      [&sleep](FieldVisitor& w) { describe_sleep(w, sleep); }, Need::optional);
  collisions.sleep = sleeps ? std::optional<Sleep>(sleep) : std::nullopt;
  v.integer("max_collisions_per_particle_per_step", collisions.max_collisions_per_particle_per_step,
            IntegerRule{.min = 1,
                        .max = 1000000,
                        .description = "runaway guard: a particle in more collisions than this "
                                       "within one time step stops the run with an error "
                                       "naming it and the time"},
            Need::optional);
  v.number("search_cell_diameters", collisions.search_cell_diameters,
           NumberRule{.min = 1.0,
                      .max = 1e9,
                      .unit = "1",
                      .description = "width of the cells of the collision search, in largest "
                                     "particle diameters: smaller cells mean fewer candidate "
                                     "pairs and more cell crossings; a huge value makes one cell "
                                     "(an all-pairs search)"},
           Need::optional);
}

void describe_coupling(FieldVisitor& v, Coupling& coupling) {
  spec::enumeration(v, "mode", coupling.mode, kCouplingChoices,
                    "gas-particle coupling (default two_way with a gas, none without)");
  spec::enumeration(v, "drag_law", coupling.drag_law, kDragChoices, "drag law by name");
  v.number("porosity_exponent", coupling.porosity_exponent,
           NumberRule{
               .min = 0.0, .max = 10.0, .unit = "1", .description = "porosity exponent n of eq 14"},
           Need::optional);
  v.number("porosity_floor", coupling.porosity_floor,
           NumberRule{.min = 0.05,
                      .max = 1.0,
                      .max_exclusive = true,
                      .unit = "1",
                      .description = "lower bound on the porosity the gas and the drag see"},
           Need::optional);
  spec::enumeration(v, "porosity_conversion", coupling.porosity_conversion,
                    kPorosityConversionChoices, "2D area fraction to porosity");
  spec::enumeration(v, "gas_pressure_gradient", coupling.gas_pressure_gradient,
                    kGasPressureGradientChoices, "the gas's share of the pressure gradient");
  v.boolean("pressure_gradient_force", coupling.pressure_gradient_force,
            "include the pressure-gradient term of eq 12 (the paper neglects it); the drag then "
            "takes porosity exponent n - 1, so that drag and buoyancy together are Wen and Yu's "
            "fluid force");
  v.boolean("undisturbed_gas_velocity", coupling.undisturbed_gas_velocity,
            "two-way only: the drag takes the gas velocity without the particle's own "
            "disturbance (self-induced slip: its drag, spread on the faces it reads, slows the "
            "gas there), estimated from the discrete momentum equation (docs/coupling.md)");
}

void describe_region(FieldVisitor& v, Region& region) {
  v.number("x_min_m", region.x_min_m, coordinate_rule("left edge"), Need::required);
  v.number("x_max_m", region.x_max_m, coordinate_rule("right edge"), Need::required);
  v.number("y_min_m", region.y_min_m, coordinate_rule("lower edge"), Need::required);
  v.number("y_max_m", region.y_max_m, coordinate_rule("upper edge"), Need::required);
}

void describe_random_bed(FieldVisitor& v, RandomBed& bed) {
  v.optional_integer(
      "count", bed.count,
      IntegerRule{.min = 1, .max = kMaxBedParticles, .description = "number of particles"});
  v.optional_number(
      "mass_kg_per_m", bed.mass_kg_per_m,
      NumberRule{.min = 0.0,
                 .max = 1e6,
                 .min_exclusive = true,
                 .unit = "kg/m",
                 .description = "solids inventory per metre of slab depth, instead of a count: "
                                "each particle a full sphere over its own diameter (the slab it "
                                "stands for, paper eq 21; Gs counts mass the same way), placed "
                                "as the nearest whole number of particles"});
  constexpr std::array<std::string_view, 2> one_of = {"count", "mass_kg_per_m"};
  v.exactly_one_of(one_of);
  v.object(
      "region", "rectangle that holds the whole of every disk",
      [&bed](FieldVisitor& w) { describe_region(w, bed.region); }, Need::required);
  v.fractions("number_fractions", bed.number_fractions,
              "number fraction of each species, summing to 1 (may be omitted with one species)");
  v.vec2("velocity_m_s", bed.velocity_m_s, velocity_rule("mean initial velocity"), Need::optional);
  v.number("velocity_disturbance_m_s", bed.velocity_disturbance_m_s,
           disturbance_rule("amplitude a of the uniform disturbance in [-a, a] added to each "
                            "velocity component"),
           Need::optional);
  v.optional_integer("seed", bed.seed,
                     IntegerRule{.min = 0,
                                 .description = "placement seed; absent: derived from "
                                                "the case seed and the bed's index"});
}

void describe_explicit_particle(FieldVisitor& v, ExplicitParticle& particle) {
  v.vec2("position_m", particle.position_m, coordinate_rule("centre position"), Need::required);
  v.vec2("velocity_m_s", particle.velocity_m_s, velocity_rule("velocity"), Need::optional);
  v.number("spin_rad_s", particle.spin_rad_s,
           NumberRule{.min = -1e7,
                      .max = 1e7,
                      .unit = "rad/s",
                      .description = "angular velocity about the normal of the plane, "
                                     "counter-clockwise positive"},
           Need::optional);
  v.text("species", particle.species,
         TextRule{.max_length = 40, .identifier = true, .description = "species name"},
         Need::required);
}

void describe_initial_particles(FieldVisitor& v, InitialParticles& initial) {
  v.object_list(
      "random_beds", spec::object_list_of(initial.random_beds, describe_random_bed),
      ListRule{.max_items = 64, .description = "random non-overlapping beds, placed in order"},
      Need::optional);
  v.object_list("particles", spec::object_list_of(initial.particles, describe_explicit_particle),
                ListRule{.max_items = 100000,
                         .description = "explicit particles, placed before the random beds"},
                Need::optional);
}

void describe_feed(FieldVisitor& v, Feed& feed) {
  spec::enumeration(v, "side", feed.side, kSideChoices, "side through which particles enter");
  v.optional_number("from_m", feed.from_m,
                    coordinate_rule("start of the feed opening along the side (default: the "
                                    "side's start)"));
  v.optional_number("to_m", feed.to_m,
                    coordinate_rule("end of the feed opening along the side (default: the "
                                    "side's end)"));
  v.optional_number("particles_per_s", feed.particles_per_s,
                    NumberRule{.min = 0.0,
                               .max = 1e8,
                               .min_exclusive = true,
                               .unit = "1/s",
                               .description = "particles fed per second",
                               .steerable = true});
  v.optional_number(
      "mass_rate_kg_s_per_m", feed.mass_rate_kg_s_per_m,
      NumberRule{.min = 0.0,
                 .max = 1e4,
                 .min_exclusive = true,
                 .unit = "kg/(s m)",
                 .description = "solids mass fed per second per metre of the feed opening, "
                                "counting each simulated particle as a full sphere: the 2D "
                                "domain is a slab one mean particle diameter deep (paper eq 21), "
                                "so the 3D solids flux is this divided by that diameter",
                 .steerable = true});
  constexpr std::array<std::string_view, 2> one_of = {"particles_per_s", "mass_rate_kg_s_per_m"};
  v.exactly_one_of(one_of);
  v.fractions("number_fractions", feed.number_fractions,
              "number fraction of each species fed, summing to 1 (may be omitted with one "
              "species)");
  v.vec2("velocity_m_s", feed.velocity_m_s, steerable(velocity_rule("entry velocity")),
         Need::optional);
  v.number("velocity_disturbance_m_s", feed.velocity_disturbance_m_s,
           disturbance_rule("amplitude of the uniform disturbance added to each entry velocity "
                            "component"),
           Need::optional);
  v.number("start_s", feed.start_s,
           NumberRule{.min = 0.0, .max = 1e6, .unit = "s", .description = "feed starts"},
           Need::optional);
  v.optional_number("end_s", feed.end_s, duration_rule("feed stops (default: runs until the end)"));
  spec::enumeration(v, "when_blocked", feed.when_blocked, kFeedBlockedChoices,
                    "what happens to a particle due when there is no room to insert it");
}

void describe_solids_return(FieldVisitor& v, SolidsReturn& back) {
  v.number("delay_s", back.delay_s,
           steerable(duration_rule(
               "residence time of the return leg: a particle that leaves through an outlet at t "
               "comes back through the return opening at t + delay_s (steered: for particles "
               "that leave from then on)")),
           Need::required);
  spec::enumeration(v, "side", back.side, kSideChoices,
                    "side of the return opening (a wall or the inlet)");
  v.optional_number("from_m", back.from_m,
                    coordinate_rule("start of the return opening along the side (default: the "
                                    "side's start)"));
  v.optional_number("to_m", back.to_m,
                    coordinate_rule("end of the return opening along the side (default: the "
                                    "side's end)"));
  v.vec2("velocity_m_s", back.velocity_m_s, velocity_rule("entry velocity of returned particles"),
         Need::required);
  v.number("velocity_disturbance_m_s", back.velocity_disturbance_m_s,
           disturbance_rule("amplitude of the uniform disturbance added to each entry velocity "
                            "component"),
           Need::optional);
  spec::enumeration(v, "when_blocked", back.when_blocked, kFeedBlockedChoices,
                    "what happens to a returning particle when there is no room to insert it "
                    "(drop: it leaves the inventory and is counted)");
}

void describe_time(FieldVisitor& v, Time& time) {
  v.number("dt_s", time.dt_s,
           NumberRule{.min = 0.0,
                      .max = 1.0,
                      .min_exclusive = true,
                      .unit = "s",
                      .description = "time step of the gas solver and of the particle forces; "
                                     "collisions are resolved exactly within it"},
           Need::optional);
  v.number("end_s", time.end_s, steerable(duration_rule("simulated time at which the run ends")),
           Need::required);
}

void describe_output(FieldVisitor& v, Output& output) {
  v.number("snapshot_interval_s", output.snapshot_interval_s,
           steerable(duration_rule("simulated time between snapshots (at least time.dt_s)")),
           Need::optional);
  std::vector<int> fields;
  for (const GasField field : output.gas_fields)
    fields.push_back(spec::choice_index(field));
  v.choice_list("gas_fields", fields, kGasFieldChoices,
                ListRule{.max_items = kGasFieldChoices.size(),
                         .description = "gas fields written to each snapshot, each at most once"});
  output.gas_fields.clear();
  for (const int field : fields)
    output.gas_fields.push_back(static_cast<GasField>(field));
  v.boolean("particles", output.particles,
            "write particle id, position, velocity, spin, diameter and species to each snapshot");
  v.number(
      "checkpoint_interval_s", output.checkpoint_interval_s,
      steerable(duration_rule("simulated time between restart checkpoints (at least time.dt_s)")),
      Need::optional);
}

void describe_diagnostics(FieldVisitor& v, Diagnostics& d) {
  v.optional_number("interval_s", d.interval_s,
                    duration_rule("simulated time between records of the diagnostic series, at "
                                  "least time.dt_s (default: 0.001 s, at least one step and "
                                  "at most 1e5 records)"));
  v.number("cluster_solids_fraction", d.cluster_solids_fraction,
           NumberRule{.min = 0.0,
                      .max = 0.9069,
                      .min_exclusive = true,
                      .description = "a gas cell belongs to a cluster when at least this fraction "
                                     "of its area is covered by particles (1 - eps_2d; 0.9069 is "
                                     "a hexagonal packing)"},
           Need::optional);
  v.integer("height_bins", d.height_bins,
            IntegerRule{.min = 1,
                        .max = 10000,
                        .description = "bins of the vertical distribution of each species"},
            Need::optional);
  v.integer("histogram_bins", d.histogram_bins,
            IntegerRule{.min = 1,
                        .max = 10000,
                        .description = "bins of the velocity and kinetic-energy histograms"},
            Need::optional);
  v.number("velocity_range_m_s", d.velocity_range_m_s,
           NumberRule{.min = 0.0,
                      .max = 1000.0,
                      .min_exclusive = true,
                      .unit = "m/s",
                      .description = "vertical velocity histograms span [-range, range], "
                                     "kinetic energy per mass [0, range^2 / 2]; particles "
                                     "outside are counted apart"},
           Need::optional);
  v.optional_number("time_mean_block_s", d.time_mean_block_s,
                    duration_rule("the time-mean fields are summed in blocks this long, at least "
                                  "interval_s (default: 0.1 s, at least interval_s, and long "
                                  "enough for at most 8e6 block-cells); past 128 blocks "
                                  "neighbours merge in pairs and the length doubles, so memory "
                                  "stays bounded; the spread of the block means gives their "
                                  "error bars"));
  v.optional_number("time_mean_from_s", d.time_mean_from_s,
                    NumberRule{.min = 0.0,
                               .max = 1e6,
                               .unit = "s",
                               .description = "the time-mean fields and profiles start with the "
                                              "first block from this time (default: from the end "
                                              "of the start-up transient that MSER-5 finds)"});
}

void describe_scheduled_change(FieldVisitor& v, ScheduledChange& change) {
  v.integer("step", change.step,
            IntegerRule{.min = 0, .description = "the change is taken after this many steps"},
            Need::required);
  v.optional_number("time_s", change.time_s,
                    NumberRule{.min = 0.0,
                               .max = 1e6,
                               .unit = "s",
                               .description = "the simulated time of that step, for the reader "
                                              "(the step decides)"});
  v.json_object("patch", change.patch_json,
                "an RFC 7396 merge patch of the case that changes x-steerable members only",
                Need::required);
  v.text("origin", change.origin,
         TextRule{.max_length = 200, .description = "who asked for the change"}, Need::optional);
}

void describe_ramp_point(FieldVisitor& v, RampPoint& point) {
  v.number("time_s", point.time_s,
           NumberRule{.min = 0.0, .max = 1e6, .unit = "s", .description = "simulated time"},
           Need::required);
  v.number("value", point.value,
           NumberRule{.description = "the member's value at that time, in the member's unit and "
                                     "within its range"},
           Need::required);
}

void describe_ramp(FieldVisitor& v, Ramp& ramp) {
  v.text("member", ramp.member,
         TextRule{.max_length = 200,
                  .description = "JSON pointer of an x-steerable number of the case, e.g. "
                                 "/boundaries/bottom/inflow_velocity_m_s"},
         Need::required);
  v.number("every_s", ramp.every_s,
           duration_rule("the ramp's value is taken this often from its first point, and at its "
                         "last (at least time.dt_s)"),
           Need::optional);
  v.object_list(
      "points", spec::object_list_of(ramp.points, describe_ramp_point),
      ListRule{.min_items = 1,
               .max_items = 1000,
               .description = "(time, value) points at increasing times, joined by straight lines"},
      Need::required);
}

void describe_schedule(FieldVisitor& v, Schedule& schedule) {
  v.object_list("changes", spec::object_list_of(schedule.changes, describe_scheduled_change),
                ListRule{.max_items = 1000,
                         .description = "changes at step boundaries, in step order: a steered "
                                        "run's log, which a new run of this case repeats"},
                Need::optional);
  v.object_list(
      "ramps", spec::object_list_of(schedule.ramps, describe_ramp),
      ListRule{.max_items = 16,
               .description = "steerable numbers as piecewise-linear functions of simulated "
                              "time; a ramped member is neither patched nor changed otherwise"},
      Need::optional);
}

}  // namespace

void describe_case(spec::FieldVisitor& v, Case& c) {
  v.root("riser case",
         "One simulation of gas-particle flow in a riser: geometry, gas, particles, models, "
         "time and output. SI units throughout.");
  v.integer("schema_version", c.schema_version,
            IntegerRule{.min = kCaseSchemaVersion,
                        .max = kCaseSchemaVersion,
                        .description = "version of this case format"},
            Need::optional);
  v.text("name", c.name, TextRule{.max_length = 80, .description = "short name of the case"},
         Need::optional);
  v.text("description", c.description,
         TextRule{.max_length = 4000, .description = "what the case is for"}, Need::optional);
  v.integer("seed", c.seed,
            IntegerRule{.min = 0, .description = "seed of every random choice of the run"},
            Need::optional);
  v.object(
      "domain", "the rectangle [0, width] x [0, height]",
      [&c](FieldVisitor& w) {
        w.number("width_m", c.domain.width_m, length_rule("width (x)"), Need::required);
        w.number("height_m", c.domain.height_m, length_rule("height (y)"), Need::required);
      },
      Need::required);
  v.object(
      "boundaries", "boundary condition of each side (default: walls)",
      [&c](FieldVisitor& w) { describe_boundaries(w, c.boundaries); }, Need::optional);
  bool has_gas = c.gas.has_value();
  Gas gas = c.gas.value_or(Gas{});
  v.nullable_object(
      "gas", has_gas, "the gas phase, or null for a scene without gas",
      [&gas](FieldVisitor& w) { describe_gas(w, gas); }, Need::required);
  c.gas = has_gas ? std::optional<Gas>(gas) : std::nullopt;
  v.vec2("gravity_m_s2", c.gravity_m_s2,
         NumberRule{.min = -1000.0,
                    .max = 1000.0,
                    .unit = "m/s^2",
                    .description = "gravitational acceleration"},
         Need::optional);
  v.object_list(
      "species", spec::object_list_of(c.species, describe_species),
      ListRule{.max_items = 8, .description = "particle classes (none for a gas-only scene)"},
      Need::optional);
  v.object(
      "collisions", "hard-sphere collisions",
      [&c](FieldVisitor& w) { describe_collisions(w, c.collisions); }, Need::optional);
  v.object(
      "coupling", "gas-particle coupling",
      [&c](FieldVisitor& w) { describe_coupling(w, c.coupling); }, Need::optional);
  v.object(
      "initial_particles", "particles present at t = 0",
      [&c](FieldVisitor& w) { describe_initial_particles(w, c.initial_particles); },
      Need::optional);
  bool has_feed = c.feed.has_value();
  Feed feed = c.feed.value_or(Feed{});
  v.nullable_object(
      "feed", has_feed, "continuous solids feed, or null for none",
      [&feed](FieldVisitor& w) { describe_feed(w, feed); }, Need::optional);
  c.feed = has_feed ? std::optional<Feed>(feed) : std::nullopt;
  bool has_return = c.solids_return.has_value();
  SolidsReturn solids_return = c.solids_return.value_or(SolidsReturn{});
  v.nullable_object(
      "solids_return", has_return,
      "the return leg of a closed solids loop, or null for an open riser (the paper's): what "
      "leaves through the outlets comes back after a delay, so the inventory is fixed and the "
      "feed, if any, is a make-up feed",
      [&solids_return](FieldVisitor& w) { describe_solids_return(w, solids_return); },
      Need::optional);
  c.solids_return = has_return ? std::optional<SolidsReturn>(solids_return) : std::nullopt;
  v.object(
      "time", "time stepping", [&c](FieldVisitor& w) { describe_time(w, c.time); }, Need::required);
  v.object(
      "output", "snapshots and checkpoints",
      [&c](FieldVisitor& w) { describe_output(w, c.output); }, Need::optional);
  v.object(
      "diagnostics", "time series recorded over the run",
      [&c](FieldVisitor& w) { describe_diagnostics(w, c.diagnostics); }, Need::optional);
  v.object(
      "schedule", "changes of the x-steerable members over the run",
      [&c](FieldVisitor& w) { describe_schedule(w, c.schedule); }, Need::optional);
}

}  // namespace riser
