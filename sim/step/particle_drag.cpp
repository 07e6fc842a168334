#include "sim/step/particle_drag.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <utility>

#include "sim/core/parallel_chunks.hpp"
#include "sim/models/coupling/self_disturbance.hpp"
#include "sim/step/resting_contacts.hpp"

namespace riser {
namespace {

double sphere_volume(double diameter) {
  return std::numbers::pi / 6.0 * diameter * diameter * diameter;
}

// The pressure gradient on the faces: (p_E - p_W) / dx on u faces, (p_N - p_S) / dy on v faces,
// with the grid's neighbours (zero on faces of a non-periodic side, which no particle reads).
void pressure_gradient(const StaggeredGrid& grid, const CellField& p, UFaceField& x,
                       VFaceField& y) {
  for (std::int32_t j = 0; j < grid.ny(); ++j) {
    for (std::int32_t i = 0; i <= grid.nx(); ++i) {
      x[grid.u_face(i, j)] =
          (p[grid.neighbour_cell(i, j)] - p[grid.neighbour_cell(i - 1, j)]) / grid.dx();
    }
  }
  for (std::int32_t j = 0; j <= grid.ny(); ++j) {
    for (std::int32_t i = 0; i < grid.nx(); ++i) {
      y[grid.v_face(i, j)] =
          (p[grid.neighbour_cell(i, j)] - p[grid.neighbour_cell(i, j - 1)]) / grid.dy();
    }
  }
}

// The pressure-gradient force on particles per unit particle volume, on each solved face (N/m^3):
// the face control volume's solids share (1 - eps_f) of -grad p over its slab volume
// dx dy D_f (D_f the slab depth of eq 21), divided among the particles on the face by their
// weighted volumes. The gas takes eps_f of the same gradient on the same control volume (eq 18),
// so gas and particles together carry all of it, and a fluidised bed's weight appears in full as
// the pressure drop between the rows of pressure nodes.

template <typename Face>
void add_volume(Field<Face>& volume, const FaceWeights<Face>& w, double particle_volume) {
  for (std::size_t k = 0; k < 4; ++k)
    volume[w.face[k]] += w.spread[k] * particle_volume;
}

// (1 - eps_f) dx dy D_f (-G_f) / sum w V on every face with particles; eps_f(face) gives the
// face porosity as the gas solver takes it (the mean of the two cells).
template <typename Face, typename FacePorosity>
void buoyancy_on_faces(const Field<Face>& volume, const Field<Face>& depth,
                       const Field<Face>& gradient, double cell_area, FacePorosity eps_f,
                       Field<Face>& result) {
  for (std::size_t f = 0; f < result.size(); ++f) {
    const double d = depth.values()[f];
    if (d == 0.0) {
      result.values()[f] = 0.0;
      continue;
    }
    const double solids = 1.0 - eps_f(static_cast<std::int32_t>(f));
    result.values()[f] = -solids * cell_area * d * gradient.values()[f] / volume.values()[f];
  }
}

// Into work.u_buoyancy and work.v_buoyancy.
void buoyancy(const DragLedger& ledger, const StaggeredGrid& grid, const FaceDepths& depths,
              const CellField& porosity, const CellField& p, DragWork& work) {
  // The volumes are sums; the gradient and the force are written on every face.
  work.u_volume.values().assign(static_cast<std::size_t>(grid.u_face_count()), 0.0);
  work.v_volume.values().assign(static_cast<std::size_t>(grid.v_face_count()), 0.0);
  for (UFaceField* field : {&work.u_gradient, &work.u_buoyancy})
    field->values().resize(static_cast<std::size_t>(grid.u_face_count()));
  for (VFaceField* field : {&work.v_gradient, &work.v_buoyancy})
    field->values().resize(static_cast<std::size_t>(grid.v_face_count()));
  for (std::size_t k = 0; k < ledger.size(); ++k) {
    const double volume = sphere_volume(ledger.diameter[k]);
    add_volume(work.u_volume, ledger.u_weights[k], volume);
    add_volume(work.v_volume, ledger.v_weights[k], volume);
  }
  pressure_gradient(grid, p, work.u_gradient, work.v_gradient);
  const std::int32_t nx = grid.nx();
  const auto eps = [&](std::int32_t i, std::int32_t j) {
    return porosity[grid.neighbour_cell(i, j)];
  };
  const double area = grid.dx() * grid.dy();
  buoyancy_on_faces(
      work.u_volume, depths.u, work.u_gradient, area,
      [&](std::int32_t f) {
        const std::int32_t i = f % (nx + 1);
        const std::int32_t j = f / (nx + 1);
        return 0.5 * (eps(i - 1, j) + eps(i, j));
      },
      work.u_buoyancy);
  buoyancy_on_faces(
      work.v_volume, depths.v, work.v_gradient, area,
      [&](std::int32_t f) {
        const std::int32_t i = f % nx;
        const std::int32_t j = f / nx;
        return 0.5 * (eps(i, j - 1) + eps(i, j));
      },
      work.v_buoyancy);
}

// The particle's drag over the step per unit gas velocity at it (N/(m/s)): m gain / dt, as
// implicit_drag_coefficients takes it.
double drag_per_velocity(const DragLedger& ledger, std::size_t k, double dt) {
  return ledger.mass[k] / dt * ledger.gain[k];
}

template <typename Face>
std::array<double, 4> other_coupling(const Field<Face>& coupling, const Field<Face>& depth,
                                     const FaceWeights<Face>& w, double beta) {
  std::array<double, 4> others{};
  for (std::size_t k = 0; k < 4; ++k)
    others[k] = other_particles_coupling(coupling[w.face[k]], w.weight[k], beta, depth[w.face[k]]);
  return others;
}

template <typename Face>
std::array<double, 4> depths_at(const Field<Face>& depth, const FaceWeights<Face>& w) {
  return {depth[w.face[0]], depth[w.face[1]], depth[w.face[2]], depth[w.face[3]]};
}

// coupling.undisturbed_gas_velocity: each particle's u* becomes the undisturbed gas velocity
// (self_disturbance.hpp), with its drag linearised at the gas velocity it sees. The difference
// joins the sides' part, which the ledger holds fixed over the step, so that the gas still
// receives exactly the drag the particle takes. The implicit coefficients are those of every
// particle present: which of them leave during the step is not known yet.
void add_self_disturbance(DragLedger& ledger, const ParticleStore& store, const CellField& porosity,
                          const StaggeredGrid& grid, const FaceDepths& depths,
                          const DragSettings& settings, double dt, DragWork& work) {
  const UFaceField& u_coupling = work.u_coupling;
  const VFaceField& v_coupling = work.v_coupling;
  implicit_drag_coefficients(ledger, dt, depths, CoupledParticles::all, work.u_coupling,
                             work.v_coupling);
  for (std::size_t k = 0; k < ledger.size(); ++k) {
    const auto& u_w = ledger.u_weights[k];
    const auto& v_w = ledger.v_weights[k];
    const double beta = drag_per_velocity(ledger, k, dt);
    const Vec2 seen = ledger.gas_velocity[k];
    const double eps = porosity[cell_of(grid, store.position[k])];
    const Vec2 force_offset = (ledger.mass[k] / dt) * ledger.offset[k];
    const std::array<double, 4> u_depths = depths_at(depths.u, u_w);
    const std::array<double, 4> v_depths = depths_at(depths.v, v_w);
    const std::array<double, 4> u_others = other_coupling(u_coupling, depths.u, u_w, beta);
    const std::array<double, 4> v_others = other_coupling(v_coupling, depths.v, v_w, beta);
    // The disturbance travels with the gas around it, the undisturbed gas: estimated from the
    // seen gas first, then once more from that estimate.
    Vec2 ambient = seen;
    UndisturbedVelocity u;
    UndisturbedVelocity v;
    for (int pass = 0; pass < 2; ++pass) {
      const DisturbanceConductance c =
          disturbance_conductance(ambient, store.velocity[k], eps, settings.gas.density_kg_m3,
                                  settings.gas.viscosity_pa_s, grid.dx(), grid.dy());
      u = undisturbed_velocity(seen.x,
                               self_disturbance_per_force(u_w, u_depths, u_others, c, ambient),
                               beta, force_offset.x);
      v = undisturbed_velocity(seen.y,
                               self_disturbance_per_force(v_w, v_depths, v_others, c, ambient),
                               beta, force_offset.y);
      ambient = {u.value_m_s, v.value_m_s};
    }
    const Vec2 disturbance = ambient - seen;
    ledger.set_drag(k, ledger.gain[k], ledger.offset[k], seen + disturbance,
                    ledger.side_velocity[k] + disturbance);
    ledger.note_self_disturbance(norm(disturbance), u.limited || v.limited);
  }
}

// The arrays the drag pass reads and writes, one element per particle.
struct DragArrays {
  const Vec2* velocity;
  const Vec2* seen;  // the gas velocity at the particle
  const double* inverse_mass;
  const double* diameter;
  const double* eps;
  const double* porosity_factor;
  double* step_over_relaxation_time;
  double* gain;
  double* lag;
};

// The drag updates of particles [begin, end): two passes of arithmetic over contiguous arrays,
// which vectorise (dt over each relaxation time, dt m^-1 F_d / (u - v), then the updates for a
// short step). Kept out of line, so that the one copy the chunks share is the vectorised one.
// Compiled twice, for AVX2 (four lanes) and for the baseline's SSE2 (two), the processor
// choosing at load time: neither fuses a multiply and an add, so both give the same bits. The
// ThreadSanitizer build keeps the baseline's alone: the loader runs the resolver that picks a
// copy before that sanitizer's runtime is up, and the program would crash at its start.
#if defined(__SANITIZE_THREAD__)
#define RISER_DRAG_PASS_COPIES
#else
#define RISER_DRAG_PASS_COPIES __attribute__((target_clones("avx2", "default")))
#endif
[[gnu::noinline]] RISER_DRAG_PASS_COPIES void short_step_drag_updates(const DragArrays& a,
                                                                      const GasProperties& gas,
                                                                      double dt, std::size_t begin,
                                                                      std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) {
    // By component: the vectoriser loads no Vec2 whole.
    const double slip =
        std::sqrt((a.seen[i].x - a.velocity[i].x) * (a.seen[i].x - a.velocity[i].x) +
                  (a.seen[i].y - a.velocity[i].y) * (a.seen[i].y - a.velocity[i].y));
    a.step_over_relaxation_time[i] =
        dt * a.inverse_mass[i] *
        drag_per_slip_with(a.eps[i], a.porosity_factor[i], slip, a.diameter[i], gas);
  }
  for (std::size_t i = begin; i < end; ++i) {
    const DragUpdate update = short_step_drag_update(a.step_over_relaxation_time[i], dt);
    a.gain[i] = update.gain;
    a.lag[i] = update.lag_s;
  }
}

// Every particle's drag update at the gas velocity the ledger holds for it, into work.gain and
// work.lag_s; the particles whose step is not short against their relaxation time once more
// with expm1.
void drag_updates(const ParticleStore& store, const DragLedger& ledger,
                  const DragSettings& settings, double dt, int threads, DragWork& work) {
  const DragArrays arrays{store.velocity.data(),
                          ledger.gas_velocity.data(),
                          store.inverse_mass.data(),
                          ledger.diameter.data(),
                          work.porosity.data(),
                          work.porosity_factor.data(),
                          work.step_over_relaxation_time.data(),
                          work.gain.data(),
                          work.lag_s.data()};
  parallel_chunks(store.size(), threads, [&](std::size_t begin, std::size_t end) {
    short_step_drag_updates(arrays, settings.gas, dt, begin, end);
  });
  for (std::size_t i = 0; i < store.size(); ++i) {
    const double h = work.step_over_relaxation_time[i];
    if (h < kShortDragStep) continue;
    const DragUpdate update = exponential_drag_update(dt / h, dt);
    work.gain[i] = update.gain;
    work.lag_s[i] = update.lag_s;
  }
}

}  // namespace

DragSettings drag_settings(const Case& c) {
  return {{c.gas->density_kg_m3, c.gas->viscosity_pa_s},
          drag_porosity_exponent(c.coupling.porosity_exponent, c.coupling.pressure_gradient_force),
          c.coupling.pressure_gradient_force,
          c.coupling.undisturbed_gas_velocity,
          c.gravity_m_s2};
}

CellIdx cell_of(const StaggeredGrid& grid, Vec2 position) {
  const auto i =
      std::clamp(static_cast<std::int32_t>(std::floor(position.x / grid.dx())), 0, grid.nx() - 1);
  const auto j =
      std::clamp(static_cast<std::int32_t>(std::floor(position.y / grid.dy())), 0, grid.ny() - 1);
  return grid.cell(i, j);
}

void drag_porosity_factors(const CellField& porosity, double porosity_exponent, CellField& out) {
  out.values().resize(porosity.size());
  for (std::size_t c = 0; c < porosity.size(); ++c)
    out.values()[c] = drag_porosity_factor(porosity.values()[c], porosity_exponent);
}

void apply_drag_and_gravity(ParticleStore& store, const GasSolver& gas, const CellField& porosity,
                            const CellField& porosity_factor, const FaceInterpolation& faces,
                            const DragSettings& settings, double dt, int threads,
                            DragLedger& ledger, FaceDepths& depths, DragWork& work) {
  const std::size_t n = store.size();
  const StaggeredGrid& grid = gas.grid();
  const GasState& state = gas.state();
  ledger.start(n);
  for (std::vector<double>* array : {&work.porosity, &work.porosity_factor,
                                     &work.step_over_relaxation_time, &work.gain, &work.lag_s})
    array->resize(n);
  // Where each particle is: its faces, the gas velocity there and its cell's porosity.
  parallel_chunks(n, threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const Vec2 position = store.position[i];
      const FaceWeights<UFaceIdx> u_w = faces.u_weights(position.x, position.y);
      const FaceWeights<VFaceIdx> v_w = faces.v_weights(position.x, position.y);
      ledger.set_place(i, store.id[i], u_w, v_w, store.mass_of(i), 2.0 * store.radius[i]);
      ledger.gas_velocity[i] = {interpolate(state.u, u_w), interpolate(state.v, v_w)};
      ledger.side_velocity[i] = {side_part(state.u, u_w), side_part(state.v, v_w)};
      const CellIdx cell = cell_of(grid, position);
      work.porosity[i] = porosity[cell];
      work.porosity_factor[i] = porosity_factor[cell];
    }
  });
  compute_slab_depths(ledger, grid, depths);
  if (settings.pressure_gradient_force) buoyancy(ledger, grid, depths, porosity, state.p, work);
  const double g = norm(settings.gravity_m_s2);
  const Vec2 up = g > 0.0 ? -settings.gravity_m_s2 / g : Vec2{};
  const auto acceleration_of = [&](std::size_t i) {
    Vec2 acceleration = settings.gravity_m_s2;
    if (settings.pressure_gradient_force) {
      const Vec2 force_per_volume{spread_mean(work.u_buoyancy, ledger.u_weights[i]),
                                  spread_mean(work.v_buoyancy, ledger.v_weights[i])};
      acceleration += (sphere_volume(ledger.diameter[i]) / ledger.mass[i]) * force_per_volume;
    }
    return acceleration;
  };
  // The drag over the step at gas velocity u*: dv = gain u* + offset (offset includes the
  // particle's own velocity and the lag of the acceleration).
  const auto drag_offset_of = [&](std::size_t i, Vec2 acceleration) {
    return -work.gain[i] * store.velocity[i] + work.lag_s[i] * acceleration;
  };
  if (settings.undisturbed_gas_velocity) {
    drag_updates(store, ledger, settings, dt, threads, work);
    for (std::size_t i = 0; i < n; ++i) {
      ledger.set_drag(i, work.gain[i], drag_offset_of(i, acceleration_of(i)),
                      ledger.gas_velocity[i], ledger.side_velocity[i]);
    }
    add_self_disturbance(ledger, store, porosity, grid, depths, settings, dt, work);
  }
  drag_updates(store, ledger, settings, dt, threads, work);
  parallel_chunks(n, threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const Vec2 acceleration = acceleration_of(i);
      const Vec2 gas_velocity = ledger.gas_velocity[i];
      const Vec2 drag_offset = drag_offset_of(i, acceleration);
      const Vec2 change = work.gain[i] * gas_velocity + drag_offset + dt * acceleration;
      // A sleeper's supports hold it while the force on it leans into them; the gas still takes
      // the drag of the particle at rest.
      if (RestingContacts::holds(store, i, change, up)) {
        ledger.hold(i);
      } else {
        store.asleep[i] = 0;
        store.velocity[i] += change;
      }
      ledger.set_drag(i, work.gain[i], drag_offset, gas_velocity, ledger.side_velocity[i]);
    }
  });
}

}  // namespace riser
