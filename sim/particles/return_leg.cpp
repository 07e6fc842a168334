#include "sim/particles/return_leg.hpp"

#include <algorithm>
#include <sstream>

#include "sim/core/simulation_error.hpp"
#include "sim/particles/solids_feed.hpp"

namespace riser {

ReturnLeg::ReturnLeg(const Case& c)
    : solids_return_(c.solids_return),
      species_(c.species),
      outlet_sides_(kAllSides.size(), 0),
      rng_(static_cast<std::uint64_t>(c.seed),
           static_cast<std::uint64_t>(RngStream::solids_return)) {
  if (!solids_return_) return;
  for (const Side side : kAllSides)
    outlet_sides_[static_cast<std::size_t>(side)] = removes_as_outlet(c.boundaries[side]) ? 1 : 0;
  opening_ =
      Opening::on(solids_return_->side, solids_return_->from_m, solids_return_->to_m, c.domain);
}

void ReturnLeg::steer(const Case& next) {
  if (solids_return_ && next.solids_return) solids_return_->delay_s = next.solids_return->delay_s;
}

bool ReturnLeg::returns_through(Side side) const {
  return solids_return_ && outlet_sides_[static_cast<std::size_t>(side)] != 0;
}

std::int64_t ReturnLeg::take(std::span<const Departure> departures) {
  std::int64_t left_the_loop = 0;
  for (const Departure& d : departures) {
    if (!returns_through(d.side)) {
      ++left_the_loop;
      continue;
    }
    transit_.push_back(
        InTransit{.id = d.id, .species = d.species, .due_s = d.time_s + solids_return_->delay_s});
  }
  return left_the_loop;
}

ReturnReport ReturnLeg::insert(CollisionSequence& sequence, ParticleStore& store, double run_time,
                               double dt, bool check_overlap) {
  ReturnReport report;
  report.returned_by_species.assign(species_.size(), 0);
  if (!solids_return_) return report;
  const SolidsReturn& back = *solids_return_;
  const double a = back.velocity_disturbance_m_s;
  waiting_.clear();
  while (!transit_.empty() && transit_.front().due_s <= run_time) {
    const InTransit particle = transit_.front();
    transit_.pop_front();
    const auto species_index = static_cast<std::uint8_t>(particle.species);
    const Species& species = species_[species_index];
    const double radius = 0.5 * species.diameter_m;
    const Vec2 velocity = back.velocity_m_s + Vec2{rng_.uniform(-a, a), rng_.uniform(-a, a)};
    // Come through the opening at due_s, or, after waiting for room, within the last step.
    const double since_entry = std::min(run_time - particle.due_s, dt);
    const double depth = radius + dot(velocity, opening_.normal) * since_entry;
    NewParticle entering{.velocity = velocity,
                         .radius = radius,
                         .density = species.density_kg_m3,
                         .species = species_index,
                         .origin = ParticleOrigin::returned,
                         .entered_s = run_time - since_entry,
                         .id = particle.id};
    bool placed = false;
    for (int attempt = 0; attempt < kFeedAttempts && !placed; ++attempt) {
      entering.position =
          opening_.point(rng_.uniform(opening_.from_m + radius, opening_.to_m - radius), depth);
      placed = !check_overlap || sequence.is_free(store, entering.position, radius);
    }
    if (placed) {
      sequence.insert(store, entering);
      ++report.returned;
      ++report.returned_by_species[species_index];
      continue;
    }
    switch (back.when_blocked) {
      case FeedBlocked::defer:
        waiting_.push_back(particle);
        break;
      case FeedBlocked::drop:
        ++report.dropped;
        break;
      case FeedBlocked::fail: {
        std::ostringstream message;
        message << "solids return blocked at t = " << run_time << " s: no free place in the "
                << "return opening for particle " << particle.id << " after " << kFeedAttempts
                << " attempts (solids_return.when_blocked is \"fail\"); widen the opening, move "
                   "it or raise the entry speed";
        throw SimulationError(message.str());
      }
    }
  }
  report.backlog = static_cast<std::int64_t>(waiting_.size());
  transit_.insert(transit_.begin(), waiting_.begin(), waiting_.end());
  return report;
}

void ReturnLeg::save(BinaryWriter& out) const {
  const std::vector<InTransit> transit(transit_.begin(), transit_.end());
  out.values(transit);
  out.value(rng_.state());
}

void ReturnLeg::restore(BinaryReader& in) {
  std::vector<InTransit> transit;
  in.values(transit);
  transit_.assign(transit.begin(), transit.end());
  rng_.set_state(in.value<std::array<std::uint64_t, 4>>());
}

}  // namespace riser
