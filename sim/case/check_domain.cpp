// The checks of what the domain holds and how its sides and models fit: species, boundaries
// (periodic pairs, inlets and outlets), the gas grid, collision overrides and the collapse remedy,
// coupling.

#include "sim/case/case_checks.hpp"

#include <algorithm>
#include <cmath>

#include "sim/models/boundary/inflow_profile.hpp"

namespace riser::case_checks {

using spec::format_number;
using spec::in_quotes;

namespace {

constexpr Side opposite(Side side) {
  switch (side) {
    case Side::left:
      return Side::right;
    case Side::right:
      return Side::left;
    case Side::bottom:
      return Side::top;
    case Side::top:
      return Side::bottom;
  }
  return side;
}

}  // namespace

void CaseChecks::check_species() {
  for (std::size_t i = 0; i < c_.species.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (c_.species[i].name == c_.species[j].name) {
        error("/species/" + std::to_string(i) + "/name",
              "duplicate species name " + in_quotes(c_.species[i].name) + " (also /species/" +
                  std::to_string(j) + ")");
      }
    }
  }
}

void CaseChecks::check_profile(const Boundary& boundary, double length,
                               const std::string& pointer) {
  for (std::size_t i = 0; i < boundary.inflow_profile.size(); ++i) {
    const double position = boundary.inflow_profile[i].position_m;
    const std::string point = pointer + "/inflow_profile/" + std::to_string(i) + "/position_m";
    if (position > length) {
      error(point, format_number(position) + " m is beyond the side's length; allowed: [0, " +
                       format_number(length) + "] m");
    }
    if (i > 0 && position <= boundary.inflow_profile[i - 1].position_m) {
      error(point, "positions must increase strictly; " + format_number(position) + " m follows " +
                       format_number(boundary.inflow_profile[i - 1].position_m) + " m");
    }
  }
}

void CaseChecks::check_boundaries() {
  double inflow = 0.0;
  bool has_outlet = false;
  std::string inlets;
  for (const Side side : kAllSides) {
    const Boundary& boundary = c_.boundaries[side];
    const std::string pointer = "/boundaries/" + std::string(side_name(side));
    if (boundary.kind == BoundaryKind::periodic && !periodic(opposite(side))) {
      error(pointer + "/kind", "periodic needs the opposite side (" +
                                   std::string(side_name(opposite(side))) + ") to be periodic too");
    }
    has_outlet = has_outlet || boundary.kind == BoundaryKind::outlet;
    if (boundary.kind != BoundaryKind::velocity_inlet) continue;
    if (!c_.gas) {
      error(pointer + "/kind",
            "velocity_inlet needs a gas; with \"gas\": null use \"wall\" or \"outlet\"");
    }
    const double length = side_length(c_.domain, side);
    check_profile(boundary, length, pointer);
    inflow += inflow_volume_rate(boundary, length);
    inlets += (inlets.empty() ? "" : ", ") + std::string(side_name(side));
  }
  if (!c_.gas) return;
  // The gas is incompressible: what flows in must be able to leave.
  if (inflow > 0.0 && !has_outlet) {
    error("/boundaries", "gas flows in through the " + inlets +
                             " side but no side is an outlet; make one an outlet");
  }
  const bool all_periodic = periodic(Side::left) && periodic(Side::bottom);
  if (all_periodic && c_.gravity_m_s2 != Vec2{}) {
    error("/gravity_m_s2",
          "a gas periodic on all sides has no wall or outlet to hold it against gravity and "
          "accelerates without bound; use walls on one pair of sides or zero gravity");
  }
}

void CaseChecks::check_gas() {
  if (!c_.gas) return;
  const GasGrid& grid = c_.gas->grid;
  const std::int64_t cells = grid.nx * grid.ny;
  if (cells > limits_.max_cells) {
    error("/gas/grid", std::to_string(cells) +
                           " cells (nx * ny) exceed the limit; allowed: at most " +
                           std::to_string(limits_.max_cells));
  }
  const GasSolverSettings& solver = c_.gas->solver;
  if (solver.max_piso_correctors < solver.piso_correctors) {
    error("/gas/solver/max_piso_correctors",
          std::to_string(solver.max_piso_correctors) + " is fewer than piso_correctors (" +
              std::to_string(solver.piso_correctors) +
              "); allowed: " + std::to_string(solver.piso_correctors) + " to 50");
  }
  const double largest = largest_diameter();
  const double dx = c_.domain.width_m / static_cast<double>(grid.nx);
  const double dy = c_.domain.height_m / static_cast<double>(grid.ny);
  if (largest > 0.0 && std::min(dx, dy) < largest) {
    const auto nx_max = static_cast<std::int64_t>(std::floor(c_.domain.width_m / largest));
    const auto ny_max = static_cast<std::int64_t>(std::floor(c_.domain.height_m / largest));
    error("/gas/grid", "cells of " + format_number(dx) + " m x " + format_number(dy) +
                           " m are smaller than the largest particle (" + format_number(largest) +
                           " m): porosity and drag assume particles smaller than cells (the "
                           "paper's are 4.5 d); allowed: nx <= " +
                           std::to_string(nx_max) + ", ny <= " + std::to_string(ny_max));
  }
}

void CaseChecks::check_collisions() {
  const auto& pairs = c_.collisions.pair_overrides;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const std::string pointer = "/collisions/pair_overrides/" + std::to_string(i) + "/species";
    for (std::size_t k = 0; k < pairs[i].species.size(); ++k) {
      check_species_name(pairs[i].species[k], pointer + "/" + std::to_string(k));
    }
    for (std::size_t j = 0; j < i; ++j) {
      const auto& a = pairs[i].species;
      const auto& b = pairs[j].species;
      if ((a[0] == b[0] && a[1] == b[1]) || (a[0] == b[1] && a[1] == b[0])) {
        error(pointer, "pair " + in_quotes(a[0]) + ", " + in_quotes(a[1]) +
                           " is overridden twice (also /collisions/pair_overrides/" +
                           std::to_string(j) + ")");
      }
    }
  }
  const auto& walls = c_.collisions.wall_overrides;
  for (std::size_t i = 0; i < walls.size(); ++i) {
    const std::string pointer = "/collisions/wall_overrides/" + std::to_string(i) + "/species";
    check_species_name(walls[i].species, pointer);
    for (std::size_t j = 0; j < i; ++j) {
      if (walls[i].species == walls[j].species) {
        error(pointer, "species " + in_quotes(walls[i].species) +
                           " is overridden twice (also /collisions/wall_overrides/" +
                           std::to_string(j) + ")");
      }
    }
  }
  const CollapseRemedy& remedy = c_.collisions.collapse_remedy;
  if (remedy.kind == CollapseRemedyKind::tc_model && remedy.contact_duration_s >= c_.time.dt_s) {
    error("/collisions/collapse_remedy/contact_duration_s",
          format_number(remedy.contact_duration_s) +
              " s is not shorter than the time step, so nearly every collision would be "
              "elastic; allowed: < time.dt_s (" +
              format_number(c_.time.dt_s) + " s)");
  }
  if (const std::optional<Sleep>& sleep = c_.collisions.sleep) {
    if (sleep->wake_speed_m_s < sleep->speed_m_s) {
      error("/collisions/sleep/wake_speed_m_s",
            format_number(sleep->wake_speed_m_s) +
                " m/s is below speed_m_s, so a sleeper would wake on the impacts that put its "
                "neighbours to sleep; allowed: >= speed_m_s (" +
                format_number(sleep->speed_m_s) + " m/s)");
    }
    if (c_.gravity_m_s2 == Vec2{}) {
      error("/collisions/sleep", "needs gravity: a sleeper rests on supports below it");
    }
    if (!c_.collisions.enabled) {
      error("/collisions/sleep", "needs collisions.enabled: sleepers are collision partners");
    }
  }
}

void CaseChecks::check_coupling() {
  if (!c_.gas && c_.coupling.mode != CouplingMode::none) {
    error("/coupling/mode", "a case without gas allows only \"none\"");
  }
  if (c_.coupling.pressure_gradient_force &&
      c_.coupling.gas_pressure_gradient == GasPressureGradient::grad_p) {
    error("/coupling/pressure_gradient_force",
          "must be false with gas_pressure_gradient \"grad_p\": the gas already carries all of "
          "the pressure gradient, and the particles' share would count buoyancy twice (use "
          "\"eps_grad_p\" with the force, or \"grad_p\" without it)");
  }
  if (c_.coupling.undisturbed_gas_velocity && c_.coupling.mode != CouplingMode::two_way) {
    error("/coupling/undisturbed_gas_velocity",
          "must be false unless coupling.mode is \"two_way\": only a particle whose drag the "
          "gas receives disturbs the gas it sees");
  }
  const bool short_period = c_.gas && ((periodic(Side::left) && c_.gas->grid.nx < 3) ||
                                       (periodic(Side::bottom) && c_.gas->grid.ny < 3));
  if (c_.coupling.undisturbed_gas_velocity && short_period) {
    error("/coupling/undisturbed_gas_velocity",
          "needs at least 3 cells along a periodic axis: with fewer, the faces a particle is "
          "spread on wrap onto each other, and its own disturbance is not that of one block");
  }
}

}  // namespace riser::case_checks
