#include "sim/step/particle_drag.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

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
// dx dy D_f (D_f the faces' mean particle diameter, eq 21), divided among the particles on the
// face by their weighted volumes. The gas takes eps_f of the same gradient on the same control
// volume (eq 18), so gas and particles together carry all of it, and a fluidised bed's weight
// appears in full as the pressure drop between the rows of pressure nodes.
struct Buoyancy {
  UFaceField x;
  VFaceField y;
};

template <typename Face>
struct FaceShares {
  Field<Face> volume;
  Field<Face> diameter;
  Field<Face> weight;
};

template <typename Face>
void add_shares(FaceShares<Face>& shares, const FaceWeights<Face>& w, double volume,
                double diameter) {
  for (std::size_t k = 0; k < 4; ++k) {
    shares.volume[w.face[k]] += w.weight[k] * volume;
    shares.diameter[w.face[k]] += w.weight[k] * diameter;
    shares.weight[w.face[k]] += w.weight[k];
  }
}

// (1 - eps_f) dx dy D_f (-G_f) / sum w V on every face with particles; eps_f(face) gives the
// face porosity as the gas solver takes it (the mean of the two cells).
template <typename Face, typename FacePorosity>
Field<Face> buoyancy_on_faces(const FaceShares<Face>& shares, const Field<Face>& gradient,
                              double cell_area, FacePorosity eps_f) {
  Field<Face> result(shares.volume.size(), 0.0);
  for (std::size_t f = 0; f < result.size(); ++f) {
    const double weight = shares.weight.values()[f];
    if (weight == 0.0) continue;
    const double depth = shares.diameter.values()[f] / weight;
    const double solids = 1.0 - eps_f(static_cast<std::int32_t>(f));
    result.values()[f] =
        -solids * cell_area * depth * gradient.values()[f] / shares.volume.values()[f];
  }
  return result;
}

Buoyancy buoyancy(const ParticleStore& store, const StaggeredGrid& grid,
                  const FaceInterpolation& faces, const CellField& porosity, const CellField& p) {
  FaceShares<UFaceIdx> u{grid.u_field(), grid.u_field(), grid.u_field()};
  FaceShares<VFaceIdx> v{grid.v_field(), grid.v_field(), grid.v_field()};
  for (std::size_t i = 0; i < store.size(); ++i) {
    const Vec2 r = store.position[i];
    const double d = 2.0 * store.radius[i];
    add_shares(u, faces.u_weights(r.x, r.y), sphere_volume(d), d);
    add_shares(v, faces.v_weights(r.x, r.y), sphere_volume(d), d);
  }
  const PressureGradient g = pressure_gradient(grid, p);
  const std::int32_t nx = grid.nx();
  const std::int32_t ny = grid.ny();
  const auto eps = [&](std::int32_t i, std::int32_t j) {
    return porosity[grid.cell((i + nx) % nx, (j + ny) % ny)];
  };
  const double area = grid.dx() * grid.dy();
  return {buoyancy_on_faces(u, g.x, area,
                            [&](std::int32_t f) {
                              const std::int32_t i = f % (nx + 1);
                              const std::int32_t j = f / (nx + 1);
                              return 0.5 * (eps(i - 1, j) + eps(i, j));
                            }),
          buoyancy_on_faces(v, g.y, area, [&](std::int32_t f) {
            const std::int32_t i = f % nx;
            const std::int32_t j = f / nx;
            return 0.5 * (eps(i, j - 1) + eps(i, j));
          })};
}

}  // namespace

DragSettings drag_settings(const Case& c) {
  return {{c.gas->density_kg_m3, c.gas->viscosity_pa_s},
          c.coupling.porosity_exponent,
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
                            const DragSettings& settings, double dt, DragLedger& ledger) {
  ledger.clear();
  const StaggeredGrid& grid = gas.grid();
  const GasState& state = gas.state();
  Buoyancy per_volume;
  if (settings.pressure_gradient_force)
    per_volume = buoyancy(store, grid, faces, porosity, state.p);
  for (std::size_t i = 0; i < store.size(); ++i) {
    const Vec2 position = store.position[i];
    const auto u_w = faces.u_weights(position.x, position.y);
    const auto v_w = faces.v_weights(position.x, position.y);
    const Vec2 gas_velocity{interpolate(state.u, u_w), interpolate(state.v, v_w)};
    const CellIdx cell = cell_of(grid, position);
    const double eps = porosity[cell];
    const double diameter = 2.0 * store.radius[i];
    const double mass = store.mass_of(i);
    Vec2 acceleration = settings.gravity_m_s2;
    if (settings.pressure_gradient_force) {
      const Vec2 force_per_volume{interpolate(per_volume.x, u_w), interpolate(per_volume.y, v_w)};
      acceleration += (sphere_volume(diameter) / mass) * force_per_volume;
    }
    const Vec2 slip = gas_velocity - store.velocity[i];
    const double per_slip =
        drag_per_slip_with(eps, porosity_function[cell], norm(slip), diameter, settings.gas);
    const DragUpdate update = exponential_drag_update(mass / per_slip, dt);
    const Vec2 drag_offset = -update.gain * store.velocity[i] + update.lag_s * acceleration;
    store.velocity[i] += update.gain * gas_velocity + drag_offset + dt * acceleration;
    ledger.push(store.id[i], u_w, v_w, mass, diameter, update.gain, drag_offset, gas_velocity);
  }
}

}  // namespace riser
