#pragma once

// Remedies for inelastic collapse: with e < 1 an event-driven sequence can need infinitely many
// collisions in finite time (a resting bed, a dense cluster). Both remedies make such
// collisions elastic in the normal direction; friction and tangential restitution still act.
//
// - TC model (Luding and McNamara 1998, Granular Matter 1, 113-128): a collision is elastic
//   when either partner collided less than the contact duration t_c before.
// - Restitution threshold (e.g. Goldhirsch, Tan and Zanetti 1993, J. Sci. Comput. 8, 1):
//   a collision whose normal approach speed is below a small threshold is elastic.

#include <cmath>

#include "sim/case/case.hpp"

namespace riser {

// Restitution to apply: `restitution` unless the remedy makes this collision elastic.
// `since_a` and `since_b` are the times since each partner's previous collision (a wall has
// none: pass `since_a` twice); `approach_speed` is |v_c . n|.
inline double effective_restitution(const CollapseRemedy& remedy, double restitution,
                                    double since_a, double since_b, double approach_speed) {
  switch (remedy.kind) {
    case CollapseRemedyKind::tc_model:
      return since_a < remedy.contact_duration_s || since_b < remedy.contact_duration_s
                 ? 1.0
                 : restitution;
    case CollapseRemedyKind::restitution_threshold:
      return approach_speed < remedy.normal_velocity_m_s ? 1.0 : restitution;
    case CollapseRemedyKind::none:
      return restitution;
  }
  return restitution;
}

}  // namespace riser
