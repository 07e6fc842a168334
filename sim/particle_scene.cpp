#include "sim/particle_scene.hpp"

#include "sim/core/stage_timer.hpp"
#include "sim/particles/initial_particles.hpp"
#include "sim/step/particle_forces.hpp"

namespace riser {

ParticleScene::ParticleScene(const Case& c)
    : model_(c), sequence_(model_), feed_(c), dt_(c.time.dt_s) {
  place_initial_particles(c, store_);
  tally_.fed.assign(c.species.size(), 0);
  tally_.left.assign(c.species.size(), {0, 0});
}

ParticleStepReport ParticleScene::step() {
  ParticleStepReport report;
  {
    // Fed particles enter first, so that they feel the forces of their first step too.
    const StageTimer timer(report.collisions_s);
    report.feed = begin_step();
  }
  {
    const StageTimer timer(report.forces_s);
    apply_gravity(store_, model_.gravity_m_s2, dt_);
  }
  {
    const StageTimer timer(report.collisions_s);
    report.sequence = run_sequence();
  }
  end_step(report.feed, report.sequence);
  return report;
}

FeedReport ParticleScene::begin_step() {
  if (store_.size() >= kSortFrom && steps_ % kSortInterval == 0) sequence_.sort_by_cell(store_);
  sequence_.begin_step(store_);
  return feed_.insert(sequence_, store_, time_, dt_, model_.collisions);
}

SequenceReport ParticleScene::run_sequence() {
  return sequence_.run(store_, time_, dt_);
}

void ParticleScene::end_step(const FeedReport& feed, const SequenceReport& sequence) {
  for (std::size_t s = 0; s < tally_.fed.size(); ++s) {
    tally_.fed[s] += feed.fed_by_species[s];
    tally_.left[s][0] += sequence.left[s][0];
    tally_.left[s][1] += sequence.left[s][1];
  }
  tally_.dropped += feed.dropped;
  tally_.pair_collisions += sequence.pair_collisions;
  tally_.wall_collisions += sequence.wall_collisions;
  ++steps_;
  time_ = static_cast<double>(steps_) * dt_;
}

void ParticleScene::save(BinaryWriter& out) const {
  out.values(store_.position);
  out.values(store_.velocity);
  out.values(store_.spin);
  out.values(store_.radius);
  out.values(store_.inverse_mass);
  out.values(store_.species);
  out.values(store_.id);
  out.values(store_.origin);
  out.values(store_.removed);
  out.values(store_.local_time);
  out.values(store_.last_collision_time);
  out.values(store_.event_count);
  out.value(store_.next_id);
  feed_.save(out);
  out.values(tally_.fed);
  out.values(tally_.left);
  out.value(tally_.dropped);
  out.value(tally_.pair_collisions);
  out.value(tally_.wall_collisions);
  out.value(time_);
  out.value(steps_);
}

void ParticleScene::restore(BinaryReader& in) {
  in.values(store_.position);
  in.values(store_.velocity);
  in.values(store_.spin);
  in.values(store_.radius);
  in.values(store_.inverse_mass);
  in.values(store_.species);
  in.values(store_.id);
  in.values(store_.origin);
  in.values(store_.removed);
  in.values(store_.local_time);
  in.values(store_.last_collision_time);
  in.values(store_.event_count);
  in.value(store_.next_id);
  feed_.restore(in);
  in.values(tally_.fed);
  in.values(tally_.left);
  in.value(tally_.dropped);
  in.value(tally_.pair_collisions);
  in.value(tally_.wall_collisions);
  in.value(time_);
  in.value(steps_);
}

}  // namespace riser
