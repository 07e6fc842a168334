#include "sim/step/resting_contacts.hpp"

#include <array>

#include "sim/models/collision/sleep.hpp"

namespace riser {
namespace {

// Collisions of one particle within one instant (kCascadeWindow of the step) after which its
// contact group is solved at once: a grain wedged between neighbours runs into the hundreds
// within 1e-12 of a step and then on without end, while a grain settling onto a bed meets a
// few neighbours at a time, microseconds apart.
constexpr std::int32_t kCascade = 32;
constexpr double kCascadeWindow = 1e-6;
constexpr int kGroupSweeps = 2000;
constexpr std::size_t kLargestGroup = 4096;
// Contacts approaching slower than this fraction of the sleep speed are at rest: over a step of
// 1 ms at the default 0.01 m/s they would close by 1e-14 m, a hundredth of what the overlap
// checks allow.
constexpr double kRestingApproach = 1e-9;

}  // namespace

RestingContacts::RestingContacts(const ContactGeometry& geometry)
    : geometry_(geometry),
      model_(geometry.model()),
      resting_approach_(kRestingApproach * model_.sleep.value().speed_m_s) {}

void RestingContacts::begin_step(ParticleStore& s, double dt) {
  const std::size_t n = s.size();
  dt_ = dt;
  counts_ = {};
  instant_.assign(n, -1.0);
  at_instant_.assign(n, 0);
  in_group_.assign(n, 0);
  body_slot_.assign(n, -1);
  // Until nothing changes: a sleeper pinched between two others loses its hold only when one of
  // them wakes, which may come later in the order.
  bool changed = true;
  while (changed) {
    changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (s.asleep[i] != 0 && !supported(s, i)) {
        wake(s, i);
        changed = true;
      }
    }
  }
}

bool RestingContacts::sleeper_holds(ParticleStore& s, std::size_t awake, std::size_t sleeper,
                                    Vec2 normal) {
  if (-dot(s.velocity[awake], normal) <= model_.sleep->wake_speed_m_s) return true;
  wake(s, sleeper);
  return false;
}

std::span<const std::size_t> RestingContacts::after_pair_collision(ParticleStore& s, std::size_t i,
                                                                   std::size_t j, double now,
                                                                   double run_time) {
  const bool i_stopped = stop_if_slow(s, i, nullptr, now);
  const bool j_stopped = stop_if_slow(s, j, nullptr, now);
  if (i_stopped || j_stopped) ++counts_.sleep_collisions;
  if (!in_cascade(i, now) && !in_cascade(j, now)) return {};
  resolve_contact_group(s, i, now, run_time);
  return group_;
}

std::span<const std::size_t> RestingContacts::after_fixed_collision(ParticleStore& s, std::size_t i,
                                                                    const Vec2* support,
                                                                    bool with_sleeper, double now,
                                                                    double run_time) {
  const bool stopped = stop_if_slow(s, i, support, now);
  if (with_sleeper || stopped) ++counts_.sleep_collisions;
  // A particle that fell asleep is fixed: it ends its cascade itself.
  if (s.asleep[i] != 0 || !in_cascade(i, now)) return {};
  resolve_contact_group(s, i, now, run_time);
  return group_;
}

bool RestingContacts::stop_if_slow(ParticleStore& s, std::size_t i, const Vec2* support,
                                   double now) {
  if (!slow_enough(s.velocity[i], model_.sleep->speed_m_s)) return false;
  // Slower than the sleep speed after a collision, it stops, and sleeps if its partner was a
  // fixed one below it. Wedged between partners, a particle would otherwise go on colliding with
  // them in turn at the same instant, ever slower but without end (measured: 10 000 collisions
  // of one grain at one instant, its speed down to 1e-72 m/s); stopped, it falls onto a support
  // at its next gravity kick.
  ContactGeometry::sync(s, i, now);
  s.velocity[i] = {};
  s.spin[i] = 0.0;
  if (support && within_support_cone(*support, model_.up)) s.asleep[i] = 1;
  return true;
}

void RestingContacts::wake(ParticleStore& s, std::size_t i) {
  std::vector<std::size_t>& pending = wake_stack_;
  pending.assign(1, i);
  s.asleep[i] = 0;
  while (!pending.empty()) {
    const std::size_t k = pending.back();
    pending.pop_back();
    // Sleepers are at rest, so their positions hold at any time of the step.
    geometry_.for_each_neighbour(k, [&](std::size_t j) {
      if (s.asleep[j] == 0 || !within_support_cone(geometry_.offset_at(s, j, k, 0.0), model_.up))
        return;
      if (!geometry_.touching(s, j, k, 0.0)) return;
      s.asleep[j] = 0;
      pending.push_back(j);
    });
  }
}

bool RestingContacts::supported(const ParticleStore& s, std::size_t i) const {
  // The normals of its contacts with fixed partners (walls at rest, sleepers), from them to it;
  // held by one below it within the support cone, or pinched by two facing each other with
  // friction, as a grain wedged between two neighbours is. Called between steps, when every
  // position is at the step's start.
  std::array<Vec2, 8> normals{};
  std::size_t contacts = 0;
  bool rough = false;
  bool held = false;
  const auto hold = [&](Vec2 normal, double friction) {
    if (within_support_cone(normal, model_.up)) held = true;
    for (std::size_t k = 0; k < contacts; ++k) {
      if ((rough || friction > 0.0) && dot(normals[k], normal) < 0.0) held = true;
    }
    if (contacts < normals.size()) normals[contacts++] = normal;
    rough = rough || friction > 0.0;
  };
  geometry_.for_each_wall_touching(s, i, [&](Side side, const SideBehaviour& wall) {
    if (wall.wall_velocity == Vec2{})
      hold(inward_normal(side), model_.contacts.wall(s.species[i]).friction);
  });
  geometry_.for_each_neighbour(i, [&](std::size_t j) {
    if (held || s.asleep[j] == 0 || !geometry_.touching(s, i, j, 0.0)) return;
    const Vec2 r = geometry_.offset_at(s, i, j, 0.0);
    hold(r / norm(r), model_.contacts.pair(s.species[i], s.species[j]).friction);
  });
  return held;
}

bool RestingContacts::in_cascade(std::size_t i, double now) {
  if (!(now - instant_[i] <= kCascadeWindow * dt_)) {
    instant_[i] = now;
    at_instant_[i] = 0;
  }
  return ++at_instant_[i] > kCascade;
}

void RestingContacts::resolve_contact_group(ParticleStore& s, std::size_t i, double now,
                                            double run_time) {
  // The awake particles touching i, and those touching them, in turn; sleepers and walls are
  // fixed partners at its edge. in_group_ and body_slot_ are reset before returning.
  std::vector<std::size_t>& group = group_;
  group.assign(1, i);
  in_group_[i] = 1;
  ContactGeometry::sync(s, i, now);
  for (std::size_t k = 0; k < group.size() && group.size() < kLargestGroup; ++k) {
    geometry_.for_each_neighbour(group[k], [&](std::size_t b) {
      if (in_group_[b] != 0 || s.asleep[b] != 0 || s.removed[b] != 0) return;
      if (!geometry_.touching(s, group[k], b, now)) return;
      ContactGeometry::sync(s, b, now);
      in_group_[b] = 1;
      group.push_back(b);
    });
  }
  // Bodies: the group's members, then the sleepers they touch.
  contacts_.clear();
  bodies_.clear();
  body_particle_.clear();
  std::vector<std::int64_t>& slot = body_slot_;
  const auto add_body = [&](std::size_t a, const GroupBody& body) {
    slot[a] = static_cast<std::int64_t>(bodies_.size());
    bodies_.push_back(body);
    body_particle_.push_back(a);
  };
  for (const std::size_t a : group)
    add_body(a, {s.velocity[a], s.spin[a], s.radius[a], s.inverse_mass[a]});
  for (const std::size_t a : group) {
    const auto index = static_cast<std::uint32_t>(slot[a]);
    geometry_.for_each_neighbour(a, [&](std::size_t b) {
      if (s.removed[b] != 0) return;
      // Awake particles beyond a group cut at kLargestGroup are left to the sequence.
      if (in_group_[b] == 0 && s.asleep[b] == 0) return;
      // Each pair of members once, from the lower index.
      if (in_group_[b] != 0 && b < a) return;
      if (!geometry_.touching(s, a, b, now)) return;
      if (slot[b] < 0) add_body(b, {{}, 0.0, s.radius[b], 0.0});
      const Vec2 r = geometry_.offset_at(s, a, b, now);
      contacts_.push_back({index,
                           slot[b],
                           r / norm(r),
                           {},
                           model_.contacts.pair(s.species[a], s.species[b]).friction});
    });
    geometry_.for_each_wall_touching(s, a, [&](Side side, const SideBehaviour& wall) {
      contacts_.push_back({index, -1, inward_normal(side), wall.wall_velocity,
                           model_.contacts.wall(s.species[a]).friction});
    });
  }
  const GroupSolveReport solve =
      solve_contact_group(bodies_, contacts_, impulses_, kGroupSweeps, resting_approach_);
  // A group jammed against fixed partners (a grain pressed into the gap between two) can leave
  // the sweeps converging too slowly to end the cascade (measured: 16 grains still approaching
  // at 1e-5 m/s after 20 000 sweeps); the only motion it allows is none, and it stops.
  const bool jammed = solve.largest_approach_m_s > resting_approach_;
  ++counts_.contact_groups;
  counts_.sleep_collisions += static_cast<std::int64_t>(contacts_.size());
  const double t = run_time + now;
  for (const std::size_t a : group) {
    const GroupBody& body = bodies_[static_cast<std::size_t>(slot[a])];
    s.velocity[a] = jammed ? Vec2{} : body.velocity;
    s.spin[a] = jammed ? 0.0 : body.spin;
    s.last_collision_time[a] = t;
    ++s.event_count[a];
    at_instant_[a] = 0;
    in_group_[a] = 0;
  }
  for (const std::size_t a : body_particle_)
    slot[a] = -1;
}

void RestingContacts::end_step(ParticleStore& s) {
  // The particles a collision stopped this step, then in layers: a stopped grain on a stopped
  // grain sleeps once the one below does.
  std::vector<std::size_t>& stopped = wake_stack_;
  stopped.clear();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.asleep[i] == 0 && s.removed[i] == 0 && s.velocity[i] == Vec2{} && s.spin[i] == 0.0)
      stopped.push_back(i);
  }
  bool changed = true;
  while (changed) {
    changed = false;
    for (const std::size_t i : stopped) {
      if (s.asleep[i] != 0 || !supported(s, i)) continue;
      s.asleep[i] = 1;
      changed = true;
    }
  }
}

}  // namespace riser
