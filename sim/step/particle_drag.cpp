#include "sim/step/particle_drag.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/models/collision/sleep.hpp"

namespace riser {
namespace {

double sphere_volume(double diameter) {
  return std::numbers::pi / 6.0 * diameter * diameter * diameter;
}

// The pressure gradient on the faces: (p_E - p_W) / dx on u faces, (p_N - p_S) / dy on v faces,
// with the grid's neighbours (zero on faces of a non-periodic side, which no particle reads).
struct PressureGradient {
  UFaceField x;
  VFaceField y;
};

PressureGradient pressure_gradient(const StaggeredGrid& grid, const CellField& p) {
  PressureGradient g{grid.u_field(), grid.v_field()};
  for (std::int32_t j = 0; j < grid.ny(); ++j) {
    for (std::int32_t i = 0; i <= grid.nx(); ++i) {
      g.x[grid.u_face(i, j)] =
          (p[grid.neighbour_cell(i, j)] - p[grid.neighbour_cell(i - 1, j)]) / grid.dx();
    }
  }
  for (std::int32_t j = 0; j <= grid.ny(); ++j) {
    for (std::int32_t i = 0; i < grid.nx(); ++i) {
      g.y[grid.v_face(i, j)] =
          (p[grid.neighbour_cell(i, j)] - p[grid.neighbour_cell(i, j - 1)]) / grid.dy();
    }
  }
  return g;
}

// The pressure-gradient force on particles per unit particle volume, on each solved face (N/m^3):
// the face control volume's solids share (1 - eps_f) of -grad p over its slab volume
// dx dy D_f (D_f the slab depth of eq 21), divided among the particles on the face by their
// weighted volumes. The gas takes eps_f of the same gradient on the same control volume (eq 18),
// so gas and particles together carry all of it, and a fluidised bed's weight appears in full as
// the pressure drop between the rows of pressure nodes.
struct Buoyancy {
  UFaceField x;
  VFaceField y;
};

template <typename Face>
void add_volume(Field<Face>& volume, const FaceWeights<Face>& w, double particle_volume) {
  for (std::size_t k = 0; k < 4; ++k)
    volume[w.face[k]] += w.spread[k] * particle_volume;
}

// (1 - eps_f) dx dy D_f (-G_f) / sum w V on every face with particles; eps_f(face) gives the
// face porosity as the gas solver takes it (the mean of the two cells).
template <typename Face, typename FacePorosity>
Field<Face> buoyancy_on_faces(const Field<Face>& volume, const Field<Face>& depth,
                              const Field<Face>& gradient, double cell_area, FacePorosity eps_f) {
  Field<Face> result(volume.size(), 0.0);
  for (std::size_t f = 0; f < result.size(); ++f) {
    const double d = depth.values()[f];
    if (d == 0.0) continue;
    const double solids = 1.0 - eps_f(static_cast<std::int32_t>(f));
    result.values()[f] = -solids * cell_area * d * gradient.values()[f] / volume.values()[f];
  }
  return result;
}

Buoyancy buoyancy(const DragLedger& ledger, const StaggeredGrid& grid, const FaceDepths& depths,
                  const CellField& porosity, const CellField& p) {
  UFaceField u_volume = grid.u_field();
  VFaceField v_volume = grid.v_field();
  for (std::size_t k = 0; k < ledger.size(); ++k) {
    const double volume = sphere_volume(ledger.diameter[k]);
    add_volume(u_volume, ledger.u_weights[k], volume);
    add_volume(v_volume, ledger.v_weights[k], volume);
  }
  const PressureGradient g = pressure_gradient(grid, p);
  const std::int32_t nx = grid.nx();
  const std::int32_t ny = grid.ny();
  const auto eps = [&](std::int32_t i, std::int32_t j) {
    return porosity[grid.cell((i + nx) % nx, (j + ny) % ny)];
  };
  const double area = grid.dx() * grid.dy();
  return {buoyancy_on_faces(u_volume, depths.u, g.x, area,
                            [&](std::int32_t f) {
                              const std::int32_t i = f % (nx + 1);
                              const std::int32_t j = f / (nx + 1);
                              return 0.5 * (eps(i - 1, j) + eps(i, j));
                            }),
          buoyancy_on_faces(v_volume, depths.v, g.y, area, [&](std::int32_t f) {
            const std::int32_t i = f % nx;
            const std::int32_t j = f / nx;
            return 0.5 * (eps(i, j - 1) + eps(i, j));
          })};
}

}  // namespace

DragSettings drag_settings(const Case& c) {
  return {{c.gas->density_kg_m3, c.gas->viscosity_pa_s},
          drag_porosity_exponent(c.coupling.porosity_exponent, c.coupling.pressure_gradient_force),
          c.coupling.pressure_gradient_force,
          c.gravity_m_s2};
}

CellIdx cell_of(const StaggeredGrid& grid, Vec2 position) {
  const auto i =
      std::clamp(static_cast<std::int32_t>(std::floor(position.x / grid.dx())), 0, grid.nx() - 1);
  const auto j =
      std::clamp(static_cast<std::int32_t>(std::floor(position.y / grid.dy())), 0, grid.ny() - 1);
  return grid.cell(i, j);
}

void drag_porosity_functions(const CellField& porosity, double porosity_exponent, CellField& out) {
  out.values().resize(porosity.size());
  for (std::size_t c = 0; c < porosity.size(); ++c)
    out.values()[c] = drag_porosity_function(porosity.values()[c], porosity_exponent);
}

void apply_drag_and_gravity(ParticleStore& store, const GasPhase& gas, const CellField& porosity,
                            const CellField& porosity_function, const FaceInterpolation& faces,
                            const DragSettings& settings, double dt, DragLedger& ledger,
                            FaceDepths& depths) {
  ledger.clear();
  for (std::size_t i = 0; i < store.size(); ++i) {
    const Vec2 position = store.position[i];
    ledger.place(store.id[i], faces.u_weights(position.x, position.y),
                 faces.v_weights(position.x, position.y), store.mass_of(i), 2.0 * store.radius[i]);
  }
  const StaggeredGrid& grid = gas.grid();
  compute_slab_depths(ledger, grid, depths);
  const GasState& state = gas.state();
  Buoyancy per_volume;
  if (settings.pressure_gradient_force)
    per_volume = buoyancy(ledger, grid, depths, porosity, state.p);
  const double g = norm(settings.gravity_m_s2);
  const Vec2 down = g > 0.0 ? settings.gravity_m_s2 / g : Vec2{};
  for (std::size_t i = 0; i < store.size(); ++i) {
    const auto& u_w = ledger.u_weights[i];
    const auto& v_w = ledger.v_weights[i];
    const Vec2 gas_velocity{interpolate(state.u, u_w), interpolate(state.v, v_w)};
    const CellIdx cell = cell_of(grid, store.position[i]);
    const double eps = porosity[cell];
    const double diameter = ledger.diameter[i];
    const double mass = ledger.mass[i];
    Vec2 acceleration = settings.gravity_m_s2;
    if (settings.pressure_gradient_force) {
      const Vec2 force_per_volume{spread_mean(per_volume.x, u_w), spread_mean(per_volume.y, v_w)};
      acceleration += (sphere_volume(diameter) / mass) * force_per_volume;
    }
    const Vec2 slip = gas_velocity - store.velocity[i];
    const double per_slip =
        drag_per_slip_with(eps, porosity_function[cell], norm(slip), diameter, settings.gas);
    const DragUpdate update = exponential_drag_update(mass / per_slip, dt);
    const Vec2 drag_offset = -update.gain * store.velocity[i] + update.lag_s * acceleration;
    const Vec2 change = update.gain * gas_velocity + drag_offset + dt * acceleration;
    // A sleeper's supports hold it while the force on it leans into them; the gas still takes
    // the drag of the particle at rest.
    if (store.asleep[i] != 0 && !within_support_cone(change, down)) store.asleep[i] = 0;
    if (store.asleep[i] == 0) {
      store.velocity[i] += change;
    } else {
      ledger.hold(i);
    }
    ledger.set_drag(i, update.gain, drag_offset, gas_velocity,
                    {side_part(state.u, u_w), side_part(state.v, v_w)});
  }
}

}  // namespace riser
