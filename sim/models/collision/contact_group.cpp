#include "sim/models/collision/contact_group.hpp"

#include <algorithm>
#include <cmath>

namespace riser {
namespace {

// Inverse moment of inertia of a solid sphere, 1 / (2/5 m R^2), times R^2: 2.5 / m.
double rotational_inverse_mass(const GroupBody& body) {
  return 2.5 * body.inverse_mass;
}

}  // namespace

GroupSolveReport solve_contact_group(std::vector<GroupBody>& bodies,
                                     const std::vector<GroupContact>& contacts,
                                     std::vector<GroupImpulse>& impulse, int max_sweeps,
                                     double tolerance_m_s) {
  impulse.assign(contacts.size(), GroupImpulse{});
  GroupBody wall;
  GroupSolveReport report;
  const auto relative = [&](const GroupContact& c, const GroupBody& a, const GroupBody& b) {
    // Velocity of a's surface relative to b's at the contact (eq 4 of the collision operator).
    const Vec2 vb = c.b < 0 ? c.wall_velocity : b.velocity;
    return (a.velocity - vb) - cross(a.radius * a.spin + b.radius * b.spin, c.normal);
  };
  for (int sweep = 0; sweep < max_sweeps; ++sweep) {
    report.sweeps = sweep + 1;
    for (std::size_t k = 0; k < contacts.size(); ++k) {
      const GroupContact& c = contacts[k];
      GroupBody& a = bodies[c.a];
      GroupBody& b = c.b < 0 ? wall : bodies[static_cast<std::size_t>(c.b)];
      const double inverse_mass = a.inverse_mass + b.inverse_mass;
      if (inverse_mass == 0.0) continue;
      const Vec2 tangent{-c.normal.y, c.normal.x};
      const Vec2 v_c = relative(c, a, b);
      // Normal: no approach (a plastic, unilateral contact).
      const double normal_total =
          std::max(0.0, impulse[k].normal - dot(v_c, c.normal) / inverse_mass);
      const double normal_change = normal_total - impulse[k].normal;
      impulse[k].normal = normal_total;
      // Tangential: towards no slip, within the friction cone.
      const double rotational = rotational_inverse_mass(a) + rotational_inverse_mass(b);
      const double limit = c.friction * normal_total;
      const double tangential_total = std::clamp(
          impulse[k].tangential - dot(v_c, tangent) / (inverse_mass + rotational), -limit, limit);
      const double tangential_change = tangential_total - impulse[k].tangential;
      impulse[k].tangential = tangential_total;
      const Vec2 change = normal_change * c.normal + tangential_change * tangent;
      a.velocity += a.inverse_mass * change;
      b.velocity -= b.inverse_mass * change;
      // The tangential impulse at the contact point turns both bodies the same way (as in the
      // collision operator): cross(n, t) = 1.
      if (a.radius > 0.0) a.spin -= tangential_change * rotational_inverse_mass(a) / a.radius;
      if (b.radius > 0.0) b.spin -= tangential_change * rotational_inverse_mass(b) / b.radius;
    }
    report.largest_approach_m_s = 0.0;
    for (const GroupContact& c : contacts) {
      const GroupBody& a = bodies[c.a];
      const GroupBody& b = c.b < 0 ? wall : bodies[static_cast<std::size_t>(c.b)];
      if (a.inverse_mass + b.inverse_mass == 0.0) continue;
      report.largest_approach_m_s =
          std::max(report.largest_approach_m_s, -dot(relative(c, a, b), c.normal));
    }
    if (report.largest_approach_m_s <= tolerance_m_s) break;
  }
  return report;
}

}  // namespace riser
