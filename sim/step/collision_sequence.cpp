#include "sim/step/collision_sequence.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sim/core/parallel_chunks.hpp"
#include "sim/core/simulation_error.hpp"
#include "sim/models/collision/collision_operator.hpp"
#include "sim/models/collision/collision_time.hpp"
#include "sim/models/collision/inelastic_collapse.hpp"

namespace riser {
namespace {

// Cells of the search: at least the largest diameter (so that touching disks are neighbours),
// or the whole domain when there is no collision search.
double search_cell_size(const ParticleModel& model) {
  if (!model.collisions) return std::max(model.width_m, model.height_m);
  const double diameter = model.largest_diameter();
  if (diameter <= 0.0) return std::max(model.width_m, model.height_m);
  return std::max(1.0, model.cell_size_in_diameters) * diameter;
}

}  // namespace

CollisionSequence::CollisionSequence(const ParticleModel& model, int threads)
    : model_(model),
      threads_(threads),
      grid_(model.box(), search_cell_size(model)),
      geometry_(model, grid_) {
  if (model.sleep) resting_.emplace(geometry_);
  resting_approach_ = resting_ ? resting_->resting_approach() : 0.0;
}

void CollisionSequence::sort_by_cell(ParticleStore& store) {
  std::vector<std::pair<std::uint32_t, std::size_t>> keyed(store.size());
  for (std::size_t i = 0; i < store.size(); ++i)
    keyed[i] = {grid_.cell_at(store.position[i]), i};
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::size_t> order(store.size());
  for (std::size_t k = 0; k < keyed.size(); ++k)
    order[k] = keyed[k].second;
  store.reorder(order);
  predictions_kept_ = false;
}

void CollisionSequence::begin_step(const ParticleStore& store) {
  // Kept predictions come with their cell lists, updated by every crossing.
  if (predictions_kept_) return;
  grid_.clear(store.size());
  for (std::size_t i = 0; i < store.size(); ++i) {
    if (store.removed[i] == 0) grid_.insert(i, grid_.cell_at(store.position[i]));
  }
}

bool CollisionSequence::is_free(const ParticleStore& store, Vec2 position, double radius) const {
  std::array<std::uint32_t, 9> cells{};
  const std::size_t count = grid_.neighbour_cells(grid_.cell_at(position), cells);
  for (std::size_t c = 0; c < count; ++c) {
    for (std::uint32_t j = grid_.first(cells[c]); j != NeighbourGrid::kNone; j = grid_.next(j)) {
      const double contact = radius + store.radius[j];
      if (norm_squared(geometry_.minimum_image(position - store.position[j])) < contact * contact) {
        return false;
      }
    }
  }
  return true;
}

std::size_t CollisionSequence::insert(ParticleStore& store, const NewParticle& particle) {
  const std::size_t i = store.add(particle);
  grid_.insert(i, grid_.cell_at(particle.position));
  // A newcomer may lie in the path of any neighbour: predict them all again.
  predictions_kept_ = false;
  return i;
}

void CollisionSequence::predict(ParticleStore& s, std::size_t i, double now) {
  queue_.set(i, earliest_event(s, i, now));
}

Event CollisionSequence::earliest_event(ParticleStore& s, std::size_t i, double now) const {
  ContactGeometry::sync(s, i, now);
  const Vec2 p = s.position[i];
  const Vec2 v = s.velocity[i];
  const double speed = norm(v);
  Event best = earliest_own_event(s, i, now);
  if (!model_.collisions) return best;
  geometry_.for_each_neighbour(i, [&](std::size_t j) {
    const Vec2 r = geometry_.minimum_image(p - ContactGeometry::position_at(s, j, now));
    const Vec2 approach_velocity = v - s.velocity[j];
    if (dot(r, approach_velocity) >= 0.0) return;  // receding: no contact ahead
    const std::optional<double> delay =
        pair_collision_time(r, approach_velocity, s.radius[i] + s.radius[j],
                            speed + norm(s.velocity[j]), resting_approach_);
    if (delay && now + *delay < best.time) {
      best = Event{.time = now + *delay,
                   .kind = EventKind::pair,
                   .partner = static_cast<std::uint32_t>(j),
                   .partner_count = s.event_count[j]};
    }
  });
  return best;
}

void CollisionSequence::predict_all_by_pairs(ParticleStore& s) {
  const std::size_t n = s.size();
  first_events_.resize(n);
  parallel_chunks(n, threads_, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
      first_events_[i] = s.removed[i] == 0 ? earliest_own_event(s, i, 0.0) : Event{};
  });
  // All particles are at their positions of time 0, so a pair's contact time is the same from
  // either side: each pair of the search is met once, from the particle whose cell's forward
  // half holds the other's (or the one earlier in a shared cell), and offered to both.
  const auto meet = [&](std::size_t i, double speed_i, std::uint32_t j) {
    const Vec2 r = geometry_.minimum_image(s.position[i] - s.position[j]);
    const Vec2 approach_velocity = s.velocity[i] - s.velocity[j];
    if (dot(r, approach_velocity) >= 0.0) return;  // receding: no contact ahead
    const std::optional<double> delay =
        pair_collision_time(r, approach_velocity, s.radius[i] + s.radius[j],
                            speed_i + norm(s.velocity[j]), resting_approach_);
    if (!delay) return;
    if (*delay < first_events_[i].time) {
      first_events_[i] = Event{
          .time = *delay, .kind = EventKind::pair, .partner = j, .partner_count = s.event_count[j]};
    }
    if (*delay < first_events_[j].time) {
      first_events_[j] = Event{.time = *delay,
                               .kind = EventKind::pair,
                               .partner = static_cast<std::uint32_t>(i),
                               .partner_count = s.event_count[i]};
    }
  };
  std::array<std::uint32_t, 4> forward{};
  for (std::size_t i = 0; i < n; ++i) {
    if (s.removed[i] != 0) continue;
    const double speed_i = norm(s.velocity[i]);
    for (std::uint32_t j = grid_.next(i); j != NeighbourGrid::kNone; j = grid_.next(j))
      meet(i, speed_i, j);
    const std::size_t count = grid_.forward_cells(grid_.cell_of(i), forward);
    for (std::size_t c = 0; c < count; ++c) {
      for (std::uint32_t j = grid_.first(forward[c]); j != NeighbourGrid::kNone; j = grid_.next(j))
        meet(i, speed_i, j);
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    queue_.place(i, first_events_[i]);
}

Event CollisionSequence::earliest_own_event(const ParticleStore& s, std::size_t i,
                                            double now) const {
  const Vec2 p = ContactGeometry::position_at(s, i, now);
  const Vec2 v = s.velocity[i];
  Event best;
  const auto consider = [&best, now](std::optional<double> delay, const Event& candidate) {
    if (delay && now + *delay < best.time) {
      best = candidate;
      best.time = now + *delay;
    }
  };

  const std::array<double, 4> distance = {p.x, model_.width_m - p.x, p.y, model_.height_m - p.y};
  const std::array<double, 4> approach = {-v.x, v.x, -v.y, v.y};
  for (const Side side : kAllSides) {
    const auto k = static_cast<std::size_t>(side);
    const SideAction action = model_.sides[k].action;
    if (action == SideAction::periodic) continue;
    const bool reflect = action == SideAction::reflect;
    consider(plane_contact_time(distance[k], approach[k], reflect ? s.radius[i] : 0.0),
             Event{.kind = reflect ? EventKind::wall : EventKind::exit,
                   .detail = static_cast<std::uint8_t>(k)});
  }
  const CellExit exit = grid_.exit(grid_.cell_of(i), p, v);
  consider(exit.time, Event{.kind = EventKind::cell_crossing});
  return best;
}

void CollisionSequence::count_collision(const ParticleStore& s, std::size_t i, double now,
                                        double run_time) {
  const std::int64_t count = ++collisions_in_step_[i];
  report_.most_collisions_of_one_particle =
      std::max(report_.most_collisions_of_one_particle, count);
  if (count <= model_.max_collisions_per_particle) return;
  std::ostringstream message;
  message << "runaway collision sequence at t = " << run_time + now << " s: particle " << s.id[i]
          << " (species " << model_.species[s.species[i]].name << ", at (" << s.position[i].x
          << ", " << s.position[i].y << ") m) took part in more than "
          << model_.max_collisions_per_particle
          << " collisions within one time step; use a collapse remedy "
             "(collisions.collapse_remedy) or raise "
             "collisions.max_collisions_per_particle_per_step";
  throw SimulationError(message.str());
}

void CollisionSequence::collide_pair(ParticleStore& s, std::size_t i, std::size_t j, double now,
                                     double run_time) {
  ContactGeometry::sync(s, i, now);
  ContactGeometry::sync(s, j, now);
  const Vec2 r = geometry_.minimum_image(s.position[i] - s.position[j]);
  const Vec2 normal = r / norm(r);
  if (resting_ && (s.asleep[i] != 0 || s.asleep[j] != 0)) {
    // Two sleepers never approach: one of them is awake.
    const std::size_t sleeper = s.asleep[i] != 0 ? i : j;
    const std::size_t awake = sleeper == i ? j : i;
    if (resting_->sleeper_holds(s, awake, sleeper, sleeper == j ? normal : -normal)) {
      collide_with_sleeper(s, awake, sleeper, now, run_time);
      return;
    }
  }
  ContactCoefficients k = model_.contacts.pair(s.species[i], s.species[j]);
  const double t = run_time + now;
  const double approach = -dot(s.velocity[i] - s.velocity[j], normal);
  k.restitution = remedied_restitution(k.restitution, t - s.last_collision_time[i],
                                       t - s.last_collision_time[j], approach);
  const CollisionBody a{s.velocity[i], s.spin[i], s.radius[i], s.inverse_mass[i]};
  const CollisionBody b{s.velocity[j], s.spin[j], s.radius[j], s.inverse_mass[j]};
  const CollisionOutcome out =
      model_.spins ? collide(normal, a, b, k) : collide_smooth(normal, a, b, k.restitution);
  s.velocity[i] = out.velocity_a;
  s.velocity[j] = out.velocity_b;
  s.spin[i] = out.spin_a;
  s.spin[j] = out.spin_b;
  s.last_collision_time[i] = t;
  s.last_collision_time[j] = t;
  ++s.event_count[i];
  ++s.event_count[j];
  ++report_.pair_collisions;
  count_collision(s, i, now, run_time);
  count_collision(s, j, now, run_time);
  if (resting_ && predict_group(s, resting_->after_pair_collision(s, i, j, now, run_time), now)) {
    return;
  }
  predict(s, i, now);
  predict(s, j, now);
}

void CollisionSequence::collide_wall(ParticleStore& s, std::size_t i, Side side, double now,
                                     double run_time) {
  ContactGeometry::sync(s, i, now);
  const Vec2 normal = inward_normal(side);
  ContactCoefficients k = model_.contacts.wall(s.species[i]);
  const double since = run_time + now - s.last_collision_time[i];
  const Vec2 wall_velocity = model_.sides[static_cast<std::size_t>(side)].wall_velocity;
  const double approach = -dot(s.velocity[i] - wall_velocity, normal);
  k.restitution = remedied_restitution(k.restitution, since, since, approach);
  // A moving wall (a lid) holds no sleeper.
  collide_with_fixed(s, i, {normal, {wall_velocity, 0.0, 0.0, 0.0}, k, wall_velocity == Vec2{}},
                     now, run_time);
}

double CollisionSequence::remedied_restitution(double restitution, double since_a, double since_b,
                                               double approach_speed) {
  const double remedied =
      effective_restitution(model_.remedy, restitution, since_a, since_b, approach_speed);
  if (remedied != restitution) ++report_.remedy_collisions;
  return remedied;
}

void CollisionSequence::collide_with_sleeper(ParticleStore& s, std::size_t i, std::size_t j,
                                             double now, double run_time) {
  const Vec2 r = geometry_.minimum_image(s.position[i] - s.position[j]);
  // The case's restitution, without the collapse remedy: between fixed partners the times
  // between a particle's collisions grow as it slows, so they cannot collapse, and the TC
  // model's elastic collisions would trap it in the gap between two of them.
  collide_with_fixed(s, i,
                     {r / norm(r),
                      {{}, 0.0, s.radius[j], 0.0},
                      model_.contacts.pair(s.species[i], s.species[j]),
                      true,
                      true},
                     now, run_time);
}

void CollisionSequence::collide_with_fixed(ParticleStore& s, std::size_t i,
                                           const FixedPartner& partner, double now,
                                           double run_time) {
  const CollisionBody a{s.velocity[i], s.spin[i], s.radius[i], s.inverse_mass[i]};
  const ContactCoefficients& k = partner.contact;
  const CollisionOutcome out = model_.spins
                                   ? collide(partner.normal, a, partner.body, k)
                                   : collide_smooth(partner.normal, a, partner.body, k.restitution);
  s.velocity[i] = out.velocity_a;
  s.spin[i] = out.spin_a;
  s.last_collision_time[i] = run_time + now;
  ++s.event_count[i];
  ++(partner.sleeper ? report_.pair_collisions : report_.wall_collisions);
  count_collision(s, i, now, run_time);
  if (resting_ &&
      predict_group(s,
                    resting_->after_fixed_collision(s, i, partner.holds ? &partner.normal : nullptr,
                                                    partner.sleeper, now, run_time),
                    now)) {
    return;
  }
  predict(s, i, now);
}

bool CollisionSequence::predict_group(ParticleStore& s, std::span<const std::size_t> group,
                                      double now) {
  for (const std::size_t a : group)
    predict(s, a, now);
  return !group.empty();
}

void CollisionSequence::leave(ParticleStore& s, std::size_t i, Side side, double time_s) {
  report_.departures.push_back(Departure{.id = s.id[i],
                                         .species = s.species[i],
                                         .origin = s.origin[i],
                                         .side = side,
                                         .time_s = time_s,
                                         .entered_s = s.entered_s[i]});
  s.removed[i] = 1;
  ++s.event_count[i];
  grid_.erase(i);
  queue_.set(i, Event{});
  ++report_.left[s.species[i]][static_cast<std::size_t>(s.origin[i])];
}

void CollisionSequence::cross_cell(ParticleStore& s, std::size_t i, double now) {
  ContactGeometry::sync(s, i, now);
  const CellExit exit = grid_.exit(grid_.cell_of(i), s.position[i], s.velocity[i]);
  s.position[i] += exit.wrap;
  grid_.move(i, exit.cell);
  ++report_.cell_crossings;
  predict(s, i, now);
}

SequenceReport CollisionSequence::run(ParticleStore& s, double run_time, double dt,
                                      bool velocities_changed) {
  // Reset in place: the counters' storage is kept from step to step.
  std::vector<std::array<std::int64_t, kParticleOrigins>> left = std::move(report_.left);
  std::vector<Departure> departures = std::move(report_.departures);
  left.assign(model_.species.size(), {});
  departures.clear();
  report_ = SequenceReport{};
  report_.left = std::move(left);
  report_.departures = std::move(departures);
  const std::size_t n = s.size();
  collisions_in_step_.assign(n, 0);
  if (resting_) resting_->begin_step(s, dt);
  if (velocities_changed || !predictions_kept_ || queue_.size() != n) {
    // Every particle afresh: the events are written first and ordered once, in O(n).
    queue_.reset(n, dt);
    std::fill(s.local_time.begin(), s.local_time.end(), 0.0);
    if (model_.collisions && grid_.halves_cover_each_pair_once()) {
      predict_all_by_pairs(s);
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        if (s.removed[i] == 0) queue_.place(i, earliest_event(s, i, 0.0));
      }
    }
    queue_.order();
  } else {
    queue_.advance_clock(dt_of_kept_, dt);
  }
  // All events of the step (collisions, stale events, cell crossings) are bounded too, by the
  // guard times the particle count, so that no step can run for hours.
  const auto event_budget = static_cast<std::int64_t>(n) * model_.max_collisions_per_particle;
  std::int64_t events = 0;
  while (!queue_.empty()) {
    const std::size_t i = queue_.top();
    const Event event = queue_.event(i);
    if (!(event.time <= dt)) break;
    if (++events > event_budget) {
      std::ostringstream message;
      message << "runaway collision sequence at t = " << run_time + event.time << " s: more than "
              << event_budget << " events in one time step (particle " << s.id[i]
              << " is next); use a collapse remedy (collisions.collapse_remedy) or raise "
                 "collisions.max_collisions_per_particle_per_step";
      throw SimulationError(message.str());
    }
    switch (event.kind) {
      case EventKind::pair:
        if (s.removed[event.partner] != 0 || s.event_count[event.partner] != event.partner_count) {
          ++report_.stale_events;
          predict(s, i, event.time);
        } else {
          collide_pair(s, i, event.partner, event.time, run_time);
        }
        break;
      case EventKind::wall:
        collide_wall(s, i, static_cast<Side>(event.detail), event.time, run_time);
        break;
      case EventKind::exit:
        ContactGeometry::sync(s, i, event.time);
        leave(s, i, static_cast<Side>(event.detail), run_time + event.time);
        break;
      case EventKind::cell_crossing:
        cross_cell(s, i, event.time);
        break;
      case EventKind::none:
        queue_.set(i, Event{});
        break;
    }
  }
  bool removed = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (s.removed[i] == 0) {
      ContactGeometry::sync(s, i, dt);
    } else {
      removed = true;
    }
    s.local_time[i] = 0.0;
  }
  if (resting_) {
    resting_->end_step(s);
    report_.sleep_collisions = resting_->counts().sleep_collisions;
    report_.contact_groups = resting_->counts().contact_groups;
  }
  // Removal renumbers the particles, and with them every event's partner. The kept events'
  // clock is moved on only if the next step uses them.
  predictions_kept_ = !removed;
  dt_of_kept_ = dt;
  s.compact();
  if (resting_) report_.sleeping = std::count(s.asleep.begin(), s.asleep.end(), 1);
  return report_;
}

void CollisionSequence::save(BinaryWriter& out) const {
  out.value(predictions_kept_);
  if (!predictions_kept_) return;
  out.value(dt_of_kept_);
  EventQueue::transfer(out, queue_);
  NeighbourGrid::transfer(out, grid_);
}

void CollisionSequence::restore(BinaryReader& in) {
  in.value(predictions_kept_);
  if (!predictions_kept_) return;
  in.value(dt_of_kept_);
  EventQueue::transfer(in, queue_);
  NeighbourGrid::transfer(in, grid_);
}

}  // namespace riser
