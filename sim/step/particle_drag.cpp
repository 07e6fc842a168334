#include "sim/step/particle_drag.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace riser {
namespace {

// The pressure gradient on the solved faces: (p_E - p_W) / dx on u faces, (p_N - p_S) / dy on
// v faces, wrapping through periodic sides.
struct PressureGradient {
  UFaceField x;
  VFaceField y;
};

PressureGradient pressure_gradient(const StaggeredGrid& grid, const CellField& p) {
  PressureGradient g{grid.u_field(), grid.v_field()};
  const std::int32_t nx = grid.nx();
  const std::int32_t ny = grid.ny();
  for (std::int32_t j = 0; j < ny; ++j) {
    for (std::int32_t i = 0; i <= nx; ++i) {
      const std::int32_t west = (i + nx - 1) % nx;
      const std::int32_t east = i % nx;
      g.x[grid.u_face(i, j)] = (p[grid.cell(east, j)] - p[grid.cell(west, j)]) / grid.dx();
    }
  }
  for (std::int32_t j = 0; j <= ny; ++j) {
    for (std::int32_t i = 0; i < nx; ++i) {
      const std::int32_t south = (j + ny - 1) % ny;
      const std::int32_t north = j % ny;
      g.y[grid.v_face(i, j)] = (p[grid.cell(i, north)] - p[grid.cell(i, south)]) / grid.dy();
    }
  }
  return g;
}

}  // namespace

DragSettings drag_settings(const Case& c) {
  return {{c.gas->density_kg_m3, c.gas->viscosity_pa_s},
          c.coupling.porosity_exponent,
          c.coupling.pressure_gradient_force,
          c.gravity_m_s2};
}

CellIdx cell_of(const StaggeredGrid& grid, Vec2 position) {
  const auto i = std::clamp(static_cast<std::int32_t>(std::floor(position.x / grid.dx())), 0,
                            grid.nx() - 1);
  const auto j = std::clamp(static_cast<std::int32_t>(std::floor(position.y / grid.dy())), 0,
                            grid.ny() - 1);
  return grid.cell(i, j);
}

void apply_drag_and_gravity(ParticleStore& store, const GasPhase& gas, const CellField& porosity,
                            const FaceInterpolation& faces, const DragSettings& settings,
                            double dt, DragLedger& ledger) {
  ledger.clear();
  const StaggeredGrid& grid = gas.grid();
  const GasState& state = gas.state();
  PressureGradient grad_p;
  if (settings.pressure_gradient_force) grad_p = pressure_gradient(grid, state.p);
  for (std::size_t i = 0; i < store.size(); ++i) {
    const Vec2 position = store.position[i];
    const auto u_w = faces.u_weights(position.x, position.y);
    const auto v_w = faces.v_weights(position.x, position.y);
    const Vec2 gas_velocity{interpolate(state.u, u_w), interpolate(state.v, v_w)};
    const double eps = porosity[cell_of(grid, position)];
    const double diameter = 2.0 * store.radius[i];
    const double mass = store.mass_of(i);
    Vec2 acceleration = settings.gravity_m_s2;
    if (settings.pressure_gradient_force) {
      const double volume = std::numbers::pi / 6.0 * diameter * diameter * diameter;
      const Vec2 grad{interpolate(grad_p.x, u_w), interpolate(grad_p.y, v_w)};
      acceleration -= (volume / mass) * grad;
    }
    const Vec2 slip = gas_velocity - store.velocity[i];
    const double per_slip =
        drag_per_slip(eps, norm(slip), diameter, settings.porosity_exponent, settings.gas);
    const DragUpdate update = exponential_drag_update(mass / per_slip, dt);
    const Vec2 drag_offset = -update.gain * store.velocity[i] + update.lag_s * acceleration;
    store.velocity[i] += update.gain * gas_velocity + drag_offset + dt * acceleration;
    ledger.push(store.id[i], u_w, v_w, mass, diameter, update.gain, drag_offset, gas_velocity);
  }
}

}  // namespace riser
