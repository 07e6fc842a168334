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
    if (store_.size() >= kSortFrom && steps_ % kSortInterval == 0) sequence_.sort_by_cell(store_);
    sequence_.begin_step(store_);
    report.feed = feed_.insert(sequence_, store_, time_, dt_, model_.collisions);
  }
  {
    const StageTimer timer(report.forces_s);
    apply_gravity(store_, model_.gravity_m_s2, dt_);
  }
  {
    const StageTimer timer(report.collisions_s);
    report.sequence = sequence_.run(store_, time_, dt_);
  }
  for (std::size_t s = 0; s < tally_.fed.size(); ++s) {
    tally_.fed[s] += report.feed.fed_by_species[s];
    tally_.left[s][0] += report.sequence.left[s][0];
    tally_.left[s][1] += report.sequence.left[s][1];
  }
  tally_.dropped += report.feed.dropped;
  tally_.pair_collisions += report.sequence.pair_collisions;
  tally_.wall_collisions += report.sequence.wall_collisions;
  ++steps_;
  time_ = static_cast<double>(steps_) * dt_;
  return report;
}

}  // namespace riser
