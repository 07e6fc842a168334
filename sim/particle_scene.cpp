#include "sim/particle_scene.hpp"

#include "sim/particles/initial_particles.hpp"

namespace riser {

ParticleScene::ParticleScene(const Case& c, int threads)
    : model_(c), sequence_(model_, threads), feed_(c), return_leg_(c), dt_(c.time.dt_s) {
  place_initial_particles(c, store_);
  tally_.fed.assign(c.species.size(), 0);
  tally_.left.assign(c.species.size(), {});
  tally_.returned.assign(c.species.size(), 0);
}

void ParticleScene::steer(const Case& next, double time_s) {
  feed_.steer(next, time_s);
  return_leg_.steer(next);
}

ParticleScene::Entries ParticleScene::begin_step() {
  if (store_.size() >= kSortFrom && steps_ % kSortInterval == 0) sequence_.sort_by_cell(store_);
  sequence_.begin_step(store_);
  Entries entries;
  // The loop's particles first: they were due before the make-up feed's.
  entries.returned = return_leg_.insert(sequence_, store_, time_, dt_, model_.collisions);
  entries.feed = feed_.insert(sequence_, store_, time_, dt_, model_.collisions);
  return entries;
}

SequenceReport ParticleScene::run_sequence(bool velocities_changed) {
  return sequence_.run(store_, time_, dt_, velocities_changed);
}

void ParticleScene::end_step(const FeedReport& feed, const ReturnReport& returned,
                             const SequenceReport& sequence) {
  for (std::size_t s = 0; s < tally_.fed.size(); ++s) {
    tally_.fed[s] += feed.fed_by_species[s];
    tally_.returned[s] += returned.returned_by_species[s];
    for (std::size_t origin = 0; origin < kParticleOrigins; ++origin)
      tally_.left[s][origin] += sequence.left[s][origin];
  }
  tally_.dropped += feed.dropped;
  tally_.return_dropped += returned.dropped;
  if (return_leg_.closed_loop()) tally_.left_the_loop += return_leg_.take(sequence.departures);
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
  archive.values(store.entered_s);
  archive.values(store.removed);
  archive.values(store.asleep);
  archive.values(store.local_time);
  archive.values(store.last_collision_time);
  archive.values(store.event_count);
  archive.value(store.next_id);
  archive.values(scene.tally_.fed);
  archive.values(scene.tally_.left);
  archive.values(scene.tally_.returned);
  archive.value(scene.tally_.dropped);
  archive.value(scene.tally_.return_dropped);
  archive.value(scene.tally_.left_the_loop);
  archive.value(scene.tally_.pair_collisions);
  archive.value(scene.tally_.wall_collisions);
  archive.value(scene.tally_.sleep_collisions);
  archive.value(scene.time_);
  archive.value(scene.steps_);
}

void ParticleScene::save(BinaryWriter& out) const {
  transfer(out, *this);
  feed_.save(out);
  return_leg_.save(out);
  sequence_.save(out);
}

void ParticleScene::restore(BinaryReader& in) {
  transfer(in, *this);
  feed_.restore(in);
  return_leg_.restore(in);
  sequence_.restore(in);
}

}  // namespace riser
