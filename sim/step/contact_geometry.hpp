#pragma once

// Where the particles of the collision sequence are at a time within the step, and which touch.
// Each particle's position is kept at its own local time and moved on only when it takes part
// in an event (sync), so positions at another time are extrapolated along straight lines.

#include <array>
#include <cstddef>
#include <cstdint>

#include "sim/core/vec2.hpp"
#include "sim/models/collision/sleep.hpp"
#include "sim/particles/neighbour_grid.hpp"
#include "sim/particles/particle_model.hpp"
#include "sim/particles/particle_store.hpp"

namespace riser {

class ContactGeometry {
 public:
  ContactGeometry(const ParticleModel& model, const NeighbourGrid& grid)
      : model_(model), grid_(grid) {}

  const ParticleModel& model() const { return model_; }
  const NeighbourGrid& grid() const { return grid_; }

  // Moves particle i on to `now` along its straight line.
  static void sync(ParticleStore& s, std::size_t i, double now) {
    s.position[i] += (now - s.local_time[i]) * s.velocity[i];
    s.local_time[i] = now;
  }
  static Vec2 position_at(const ParticleStore& s, std::size_t j, double now) {
    return s.position[j] + (now - s.local_time[j]) * s.velocity[j];
  }
  Vec2 minimum_image(Vec2 r) const { return model_.box().minimum_image(r); }

  // r_a - r_b at `now`, and whether a and b touch then (kTouchingGap).
  Vec2 offset_at(const ParticleStore& s, std::size_t a, std::size_t b, double now) const {
    return minimum_image(position_at(s, a, now) - position_at(s, b, now));
  }
  bool touching(const ParticleStore& s, std::size_t a, std::size_t b, double now) const {
    return norm(offset_at(s, a, b, now)) <= (s.radius[a] + s.radius[b]) * (1.0 + kTouchingGap);
  }

  // visit(j) for every particle j of the 3 x 3 block of cells around particle i, but i.
  template <typename Visit>
  void for_each_neighbour(std::size_t i, Visit&& visit) const {
    std::array<std::uint32_t, 9> cells{};
    const std::size_t count = grid_.neighbour_cells(grid_.cell_of(i), cells);
    for (std::size_t c = 0; c < count; ++c) {
      for (std::uint32_t j = grid_.first(cells[c]); j != NeighbourGrid::kNone; j = grid_.next(j)) {
        if (j != i) visit(j);
      }
    }
  }

  // visit(side, behaviour) for every reflecting side particle i touches (kTouchingGap), with
  // the particle at its local time.
  template <typename Visit>
  void for_each_wall_touching(const ParticleStore& s, std::size_t i, Visit&& visit) const {
    const Vec2 p = s.position[i];
    const std::array<double, 4> distance = {p.x, model_.width_m - p.x, p.y, model_.height_m - p.y};
    for (const Side side : kAllSides) {
      const auto k = static_cast<std::size_t>(side);
      if (model_.sides[k].action != SideAction::reflect) continue;
      if (distance[k] - s.radius[i] <= s.radius[i] * kTouchingGap) visit(side, model_.sides[k]);
    }
  }

 private:
  const ParticleModel& model_;
  const NeighbourGrid& grid_;
};

}  // namespace riser
