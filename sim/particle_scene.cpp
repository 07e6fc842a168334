#include "sim/particle_scene.hpp"

#include "sim/particles/initial_particles.hpp"

namespace riser {

ParticleScene::ParticleScene(const Case& c)
    : model_(c), sequence_(model_), feed_(c), dt_(c.time.dt_s) {
  place_initial_particles(c, store_);
  tally_.fed.assign(c.species.size(), 0);
  tally_.left.assign(c.species.size(), {0, 0});
}

FeedReport ParticleScene::begin_step() {
  if (store_.size() >= kSortFrom && steps_ % kSortInterval == 0) sequence_.sort_by_cell(store_);
  sequence_.begin_step(store_);
  return feed_.insert(sequence_, store_, time_, dt_, model_.collisions);
}

SequenceReport ParticleScene::run_sequence(bool velocities_changed) {
  return sequence_.run(store_, time_, dt_, velocities_changed);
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
  tally_.sleep_collisions += sequence.sleep_collisions;
  ++steps_;
  time_ = static_cast<double>(steps_) * dt_;
}

// One list of what a checkpoint holds, for writing (const scene) and reading alike.
template <typename Archive, typename Scene>
void ParticleScene::transfer(Archive& archive, Scene& scene) {
  auto& store = scene.store_;
  archive.values(store.position);
  archive.values(store.velocity);
  archive.values(store.spin);
  archive.values(store.radius);
  archive.values(store.inverse_mass);
  archive.values(store.species);
  archive.values(store.id);
  archive.values(store.origin);
  archive.values(store.removed);
  archive.values(store.asleep);
  archive.values(store.local_time);
  archive.values(store.last_collision_time);
  archive.values(store.event_count);
  archive.value(store.next_id);
  archive.values(scene.tally_.fed);
  archive.values(scene.tally_.left);
  archive.value(scene.tally_.dropped);
  archive.value(scene.tally_.pair_collisions);
  archive.value(scene.tally_.wall_collisions);
  archive.value(scene.tally_.sleep_collisions);
  archive.value(scene.time_);
  archive.value(scene.steps_);
}

void ParticleScene::save(BinaryWriter& out) const {
  transfer(out, *this);
  feed_.save(out);
  sequence_.save(out);
}

void ParticleScene::restore(BinaryReader& in) {
  transfer(in, *this);
  feed_.restore(in);
  sequence_.restore(in);
}

}  // namespace riser
