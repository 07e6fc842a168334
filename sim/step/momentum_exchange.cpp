#include "sim/step/momentum_exchange.hpp"

#include <cmath>

namespace riser {
namespace {

Vec2 solved_velocity_at(const GasState& gas, const FaceWeights<UFaceIdx>& u_w,
                        const FaceWeights<VFaceIdx>& v_w) {
  return {solved_part(gas.u, u_w), solved_part(gas.v, v_w)};
}

// A particle's explicit force (N, one component) on its faces by the spreading weights, in 3D
// units.
template <typename Face>
void spread_force(const FaceWeights<Face>& w, double force_n, Field<Face>& sum) {
  for (std::size_t k = 0; k < 4; ++k)
    sum[w.face[k]] += w.spread[k] * force_n;
}

// A particle's implicit coefficient (N s/m) on its faces by the interpolation weights, since the
// force is implicit in the solved faces' part of u*.
template <typename Face>
void spread_coefficient(const FaceWeights<Face>& w, double coefficient_n_s_m, Field<Face>& sum) {
  for (std::size_t k = 0; k < 4; ++k)
    sum[w.face[k]] += w.weight[k] * coefficient_n_s_m;
}

template <typename Face>
void add_diameter(const FaceWeights<Face>& w, double diameter, Field<Face>& weighted_diameter,
                  Field<Face>& weight_sum) {
  for (std::size_t k = 0; k < 4; ++k) {
    const double share = w.spread[k];
    if (share == 0.0) continue;
    weighted_diameter[w.face[k]] += share * diameter;
    weight_sum[w.face[k]] += share;
  }
}

// The weighted mean of the diameters on each face (eq 21), 0 where no particle is.
template <typename Face>
void mean_diameter(Field<Face>& weighted_diameter, const Field<Face>& weight_sum) {
  for (std::size_t f = 0; f < weighted_diameter.size(); ++f) {
    const double w = weight_sum.values()[f];
    weighted_diameter.values()[f] = w == 0.0 ? 0.0 : weighted_diameter.values()[f] / w;
  }
}

// Turns a 3D sum into one per metre of depth.
template <typename Face>
void divide_by_depth(Field<Face>& sum, const Field<Face>& depth) {
  for (std::size_t f = 0; f < depth.size(); ++f) {
    const double d = depth.values()[f];
    if (d != 0.0) sum.values()[f] /= d;
  }
}

template <typename Face>
double gas_force(const Field<Face>& explicit_part, const Field<Face>& implicit_part,
                 const Field<Face>& velocity, const Field<Face>& depth) {
  double force = 0.0;
  for (std::size_t f = 0; f < depth.size(); ++f) {
    force += depth.values()[f] *
             (explicit_part.values()[f] - implicit_part.values()[f] * velocity.values()[f]);
  }
  return force;
}

}  // namespace

void DragLedger::clear() {
  start(0);
}

void DragLedger::resize(std::size_t count) {
  id.resize(count);
  u_weights.resize(count);
  v_weights.resize(count);
  mass.resize(count);
  diameter.resize(count);
  gain.resize(count);
  offset.resize(count);
  gas_velocity.resize(count);
  side_velocity.resize(count);
  held.resize(count);
  survivor.resize(count);
}

void DragLedger::start(std::size_t count) {
  resize(count);
  self_disturbance_sum_m_s = 0.0;
  self_disturbance_limited = 0;
}

void DragLedger::set_place(std::size_t k, std::uint64_t particle_id,
                           const FaceWeights<UFaceIdx>& u_w, const FaceWeights<VFaceIdx>& v_w,
                           double particle_mass, double particle_diameter) {
  id[k] = particle_id;
  u_weights[k] = u_w;
  v_weights[k] = v_w;
  mass[k] = particle_mass;
  diameter[k] = particle_diameter;
  gain[k] = 0.0;
  offset[k] = {};
  gas_velocity[k] = {};
  side_velocity[k] = {};
  held[k] = 0;
  survivor[k] = -1;
}

void DragLedger::place(std::uint64_t particle_id, const FaceWeights<UFaceIdx>& u_w,
                       const FaceWeights<VFaceIdx>& v_w, double particle_mass,
                       double particle_diameter) {
  const std::size_t k = size();
  resize(k + 1);
  set_place(k, particle_id, u_w, v_w, particle_mass, particle_diameter);
}

void DragLedger::set_drag(std::size_t k, double drag_gain, Vec2 drag_offset,
                          Vec2 gas_velocity_at_particle, Vec2 sides_part) {
  gain[k] = drag_gain;
  offset[k] = drag_offset;
  gas_velocity[k] = gas_velocity_at_particle;
  side_velocity[k] = sides_part;
}

void compute_slab_depths(const DragLedger& ledger, const StaggeredGrid& grid, FaceDepths& depths) {
  depths.u.values().assign(static_cast<std::size_t>(grid.u_face_count()), 0.0);
  depths.u_weight.values().assign(static_cast<std::size_t>(grid.u_face_count()), 0.0);
  depths.v.values().assign(static_cast<std::size_t>(grid.v_face_count()), 0.0);
  depths.v_weight.values().assign(static_cast<std::size_t>(grid.v_face_count()), 0.0);
  for (std::size_t k = 0; k < ledger.size(); ++k) {
    add_diameter(ledger.u_weights[k], ledger.diameter[k], depths.u, depths.u_weight);
    add_diameter(ledger.v_weights[k], ledger.diameter[k], depths.v, depths.v_weight);
  }
  mean_diameter(depths.u, depths.u_weight);
  mean_diameter(depths.v, depths.v_weight);
}

void match_survivors(DragLedger& ledger, const ParticleStore& store) {
  std::size_t i = 0;
  for (std::size_t k = 0; k < ledger.size(); ++k) {
    if (i < store.size() && store.id[i] == ledger.id[k]) {
      ledger.survivor[k] = static_cast<std::int64_t>(i);
      ++i;
    } else {
      ledger.survivor[k] = -1;
    }
  }
}

void implicit_drag_coefficients(const DragLedger& ledger, double dt, const FaceDepths& depths,
                                CoupledParticles particles, UFaceField& u, VFaceField& v) {
  u.values().assign(depths.u.size(), 0.0);
  v.values().assign(depths.v.size(), 0.0);
  for (std::size_t k = 0; k < ledger.size(); ++k) {
    if (particles == CoupledParticles::survivors && ledger.survivor[k] < 0) continue;
    const double coefficient = ledger.mass[k] / dt * ledger.gain[k];
    spread_coefficient(ledger.u_weights[k], coefficient, u);
    spread_coefficient(ledger.v_weights[k], coefficient, v);
  }
  divide_by_depth(u, depths.u);
  divide_by_depth(v, depths.v);
}

void assemble_momentum_sources(const DragLedger& ledger, const StaggeredGrid& grid, double dt,
                               const FaceDepths& depths, MomentumSources& sources) {
  sources.u_explicit.values().assign(static_cast<std::size_t>(grid.u_face_count()), 0.0);
  sources.v_explicit.values().assign(static_cast<std::size_t>(grid.v_face_count()), 0.0);
  for (std::size_t k = 0; k < ledger.size(); ++k) {
    // Force on the gas = -m dv_drag / dt = -(m / dt) (gain u* + offset), with u* the solved
    // faces' part (implicit) plus the sides' part (fixed over the step).
    const double rate = ledger.mass[k] / dt;
    const bool survived = ledger.survivor[k] >= 0;
    const Vec2 explicit_part =
        survived ? -rate * (ledger.gain[k] * ledger.side_velocity[k] + ledger.offset[k])
                 : -rate * (ledger.gain[k] * ledger.gas_velocity[k] + ledger.offset[k]);
    spread_force(ledger.u_weights[k], explicit_part.x, sources.u_explicit);
    spread_force(ledger.v_weights[k], explicit_part.y, sources.v_explicit);
  }
  divide_by_depth(sources.u_explicit, depths.u);
  divide_by_depth(sources.v_explicit, depths.v);
  implicit_drag_coefficients(ledger, dt, depths, CoupledParticles::survivors, sources.u_implicit,
                             sources.v_implicit);
}

ExchangeReport reconcile_drag(const DragLedger& ledger, ParticleStore& store, const GasState& gas,
                              const MomentumSources& sources, const FaceDepths& depths, double dt) {
  ExchangeReport report;
  double magnitude = 0.0;
  for (std::size_t k = 0; k < ledger.size(); ++k) {
    const std::int64_t i = ledger.survivor[k];
    Vec2 gas_velocity = ledger.gas_velocity[k];
    if (i >= 0) {
      gas_velocity = solved_velocity_at(gas, ledger.u_weights[k], ledger.v_weights[k]) +
                     ledger.side_velocity[k];
      // A sleeper's supports take what its drag changes: one asleep at stage 1, which took no
      // drag, or one that fell asleep since, which must stay at rest.
      if (ledger.held[k] == 0 && store.asleep[static_cast<std::size_t>(i)] == 0) {
        store.velocity[static_cast<std::size_t>(i)] +=
            ledger.gain[k] * (gas_velocity - ledger.gas_velocity[k]);
      }
    }
    const Vec2 impulse = ledger.mass[k] * (ledger.gain[k] * gas_velocity + ledger.offset[k]);
    report.particle_impulse += impulse;
    magnitude += norm(impulse);
  }
  report.gas_impulse = {dt * gas_force(sources.u_explicit, sources.u_implicit, gas.u, depths.u),
                        dt * gas_force(sources.v_explicit, sources.v_implicit, gas.v, depths.v)};
  const double imbalance = norm(report.particle_impulse + report.gas_impulse);
  report.relative_imbalance = magnitude > 0.0 ? imbalance / magnitude : 0.0;
  return report;
}

}  // namespace riser
