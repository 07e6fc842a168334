#include "sim/simulation.hpp"

#include <cmath>

#include "sim/case/step_count.hpp"
#include "sim/core/stage_timer.hpp"
#include "sim/step/particle_forces.hpp"

namespace riser {

StageTimes& StageTimes::operator+=(const StageTimes& other) {
  forces_s += other.forces_s;
  collisions_s += other.collisions_s;
  sources_s += other.sources_s;
  gas_s += other.gas_s;
  observers_s += other.observers_s;
  return *this;
}

Simulation::Simulation(const Case& c, int threads)
    : case_(c), threads_(threads), scene_(c, threads), porosity_settings_(porosity_settings(c)) {
  if (!c.gas) return;
  gas_.emplace(c, threads);
  const StaggeredGrid& grid = gas_->grid();
  faces_.emplace(grid, c.boundaries);
  drag_ = drag_settings(c);
  StepReport initial;
  update_porosity(initial);
  if (gas_sees_particles()) gas_->state().eps_old = porosity_;
}

bool Simulation::gas_sees_particles() const {
  return gas_.has_value() && case_.coupling.mode == CouplingMode::two_way;
}

std::int64_t Simulation::total_steps() const {
  return step_count(case_.time);
}

bool Simulation::finished() const {
  return steps() >= total_steps();
}

void Simulation::steer(const Case& next) {
  case_ = next;
  scene_.steer(next, time());
  if (gas_) gas_->steer(next.boundaries);
}

void Simulation::update_porosity(StepReport& report) {
  if (case_.coupling.mode == CouplingMode::none) {
    porosity_ = gas_->grid().cell_field(1.0);
    solids_area_fraction_ = gas_->grid().cell_field(0.0);
    return;
  }
  report.porosity = compute_porosity(scene_.particles(), gas_->grid(), porosity_settings_,
                                     solids_area_fraction_, porosity_);
  drag_porosity_factors(porosity_, drag_.porosity_exponent, drag_porosity_factor_);
  if (gas_sees_particles()) gas_->state().eps = porosity_;
}

StepReport Simulation::step() {
  StepReport report;
  {
    // Fed particles enter first, so that they feel the forces of their first step too.
    const StageTimer timer(report.times.collisions_s);
    ParticleScene::Entries entries = scene_.begin_step();
    report.feed = std::move(entries.feed);
    report.returned = std::move(entries.returned);
  }
  const bool drag = gas_ && case_.coupling.mode != CouplingMode::none;
  const bool gravity = case_.gravity_m_s2 != Vec2{};
  {
    const StageTimer timer(report.times.forces_s);
    ParticleStore& store = scene_.mutable_particles();
    if (drag) {
      apply_drag_and_gravity(store, *gas_, porosity_, drag_porosity_factor_, *faces_, drag_, dt(),
                             threads_, ledger_, depths_, drag_work_);
    } else {
      ledger_.clear();
      if (gravity) apply_gravity(store, case_.gravity_m_s2, dt());
    }
  }
  {
    const StageTimer timer(report.times.collisions_s);
    report.sequence = scene_.run_sequence(drag || gravity);
  }
  scene_.end_step(report.feed, report.returned, report.sequence);
  if (!gas_) return report;
  {
    const StageTimer timer(report.times.sources_s);
    update_porosity(report);
    if (gas_sees_particles()) {
      match_survivors(ledger_, scene_.particles());
      assemble_momentum_sources(ledger_, gas_->grid(), dt(), depths_, gas_->sources());
    }
  }
  {
    const StageTimer timer(report.times.gas_s);
    report.gas = gas_->step(dt());
    if (gas_sees_particles()) {
      report.exchange = reconcile_drag(ledger_, scene_.mutable_particles(), gas_->state(),
                                       gas_->sources(), depths_, dt());
    }
  }
  return report;
}

std::vector<Vec2> Simulation::momentum_source_at_cells() const {
  if (!gas_) return {};
  const StaggeredGrid& grid = gas_->grid();
  std::vector<Vec2> force(static_cast<std::size_t>(grid.cell_count()));
  if (!gas_sees_particles()) return force;
  const GasState& state = gas_->state();
  const MomentumSources& s = gas_->sources();
  const auto face_force = [](double explicit_part, double implicit_part, double velocity) {
    return explicit_part - implicit_part * velocity;
  };
  const double volume = grid.dx() * grid.dy();
  for (std::int32_t j = 0; j < grid.ny(); ++j) {
    for (std::int32_t i = 0; i < grid.nx(); ++i) {
      const UFaceIdx w = grid.west(i, j);
      const UFaceIdx e = grid.east(i, j);
      const VFaceIdx so = grid.south(i, j);
      const VFaceIdx n = grid.north(i, j);
      // Half of each face's control volume lies in each of its two cells.
      const double fx = 0.5 * (face_force(s.u_explicit[w], s.u_implicit[w], state.u[w]) +
                               face_force(s.u_explicit[e], s.u_implicit[e], state.u[e]));
      const double fy = 0.5 * (face_force(s.v_explicit[so], s.v_implicit[so], state.v[so]) +
                               face_force(s.v_explicit[n], s.v_implicit[n], state.v[n]));
      force[static_cast<std::size_t>(grid.cell(i, j).value)] = Vec2{fx, fy} / volume;
    }
  }
  return force;
}

void Simulation::save(BinaryWriter& out) const {
  scene_.save(out);
  if (!gas_) return;
  gas_->save(out);
  out.values(porosity_.values());
  out.values(solids_area_fraction_.values());
}

void Simulation::restore(BinaryReader& in) {
  scene_.restore(in);
  if (!gas_) return;
  gas_->restore(in);
  in.values(porosity_.values());
  in.values(solids_area_fraction_.values());
  if (case_.coupling.mode != CouplingMode::none)
    drag_porosity_factors(porosity_, drag_.porosity_exponent, drag_porosity_factor_);
}

}  // namespace riser
