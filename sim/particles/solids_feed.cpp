#include "sim/particles/solids_feed.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sim/core/simulation_error.hpp"
#include "sim/models/feed/feed_rate.hpp"

namespace riser {
SolidsFeed::SolidsFeed(const Case& c)
    : feed_(c.feed),
      species_(c.species),
      rng_(static_cast<std::uint64_t>(c.seed), static_cast<std::uint64_t>(RngStream::feed)) {
  if (!feed_) return;
  opening_ = Opening::on(feed_->side, feed_->from_m, feed_->to_m, c.domain);
  double running = 0.0;
  double mean_mass = 0.0;
  for (const Species& s : species_) {
    double fraction = 0.0;
    for (const auto& [name, value] : feed_->number_fractions) {
      if (name == s.name) fraction = value;
    }
    running += fraction;
    cumulative_fractions_.push_back(running);
    mean_mass += fraction * sphere_mass(s.diameter_m, s.density_kg_m3);
  }
  mean_mass_ = mean_mass;
  rate_ = rate_of(*feed_);
  anchor_s_ = feed_->start_s;
}

double SolidsFeed::rate_of(const Feed& feed) const {
  return feed.particles_per_s ? *feed.particles_per_s
                              : feed_particles_per_s(feed.mass_rate_kg_s_per_m.value_or(0.0),
                                                     opening_.to_m - opening_.from_m, mean_mass_);
}

void SolidsFeed::steer(const Case& next, double time_s) {
  if (!feed_ || !next.feed) return;
  const double active = std::min(time_s, feed_->end_s.value_or(time_s));
  if (active > anchor_s_) {
    anchor_due_ += rate_ * (active - anchor_s_);
    anchor_s_ = active;
  }
  feed_->particles_per_s = next.feed->particles_per_s;
  feed_->mass_rate_kg_s_per_m = next.feed->mass_rate_kg_s_per_m;
  feed_->velocity_m_s = next.feed->velocity_m_s;
  rate_ = rate_of(*feed_);
}

FeedReport SolidsFeed::insert(CollisionSequence& sequence, ParticleStore& store, double run_time,
                              double dt, bool check_overlap) {
  FeedReport report;
  report.fed_by_species.assign(species_.size(), 0);
  if (!feed_) return report;
  // Particles due since the feed started, from the absolute time so that no round-off
  // accumulates; 1e-9 of a particle absorbs the rounding of t = steps x dt.
  const double active_end = std::min(run_time + dt, feed_->end_s.value_or(run_time + dt));
  const double due = anchor_due_ + rate_ * std::max(0.0, active_end - anchor_s_);
  const auto due_so_far = static_cast<std::int64_t>(std::floor(due + 1e-9));
  const std::int64_t count = due_so_far - released_ + backlog_;
  released_ = due_so_far;
  backlog_ = 0;

  const double entry_speed = dot(feed_->velocity_m_s, opening_.normal);
  const double a = feed_->velocity_disturbance_m_s;
  for (std::int64_t k = 0; k < count; ++k) {
    const double draw = rng_.uniform() * cumulative_fractions_.back();
    const auto s = static_cast<std::size_t>(
        std::upper_bound(cumulative_fractions_.begin(), cumulative_fractions_.end(), draw) -
        cumulative_fractions_.begin());
    const std::size_t species = std::min(s, species_.size() - 1);
    const double radius = 0.5 * species_[species].diameter_m;
    NewParticle particle{.radius = radius,
                         .density = species_[species].density_kg_m3,
                         .species = static_cast<std::uint8_t>(species),
                         .origin = ParticleOrigin::fed};
    bool placed = false;
    for (int attempt = 0; attempt < kFeedAttempts && !placed; ++attempt) {
      const double position_along = rng_.uniform(opening_.from_m + radius, opening_.to_m - radius);
      // The strip swept in one step: a particle this deep came through the opening that share of
      // a step before the step starts.
      const double share_of_step = rng_.uniform();
      const double depth = radius + share_of_step * entry_speed * dt;
      particle.position = opening_.point(position_along, depth);
      particle.entered_s = run_time - share_of_step * dt;
      placed = !check_overlap || sequence.is_free(store, particle.position, radius);
    }
    if (!placed) {
      switch (feed_->when_blocked) {
        case FeedBlocked::defer:
          ++backlog_;
          break;
        case FeedBlocked::drop:
          ++report.dropped;
          break;
        case FeedBlocked::fail: {
          std::ostringstream message;
          message << "solids feed blocked at t = " << run_time
                  << " s: no free place in the feed opening after " << kFeedAttempts
                  << " attempts (feed.when_blocked is \"fail\"); lower the feed rate, widen the "
                     "opening or raise the entry speed";
          throw SimulationError(message.str());
        }
      }
      continue;
    }
    particle.velocity = feed_->velocity_m_s + Vec2{rng_.uniform(-a, a), rng_.uniform(-a, a)};
    sequence.insert(store, particle);
    ++report.fed;
    ++report.fed_by_species[species];
  }
  report.backlog = backlog_;
  return report;
}

void SolidsFeed::save(BinaryWriter& out) const {
  out.value(anchor_s_);
  out.value(anchor_due_);
  out.value(released_);
  out.value(backlog_);
  out.value(rng_.state());
}

void SolidsFeed::restore(BinaryReader& in) {
  in.value(anchor_s_);
  in.value(anchor_due_);
  in.value(released_);
  in.value(backlog_);
  rng_.set_state(in.value<std::array<std::uint64_t, 4>>());
}

}  // namespace riser
