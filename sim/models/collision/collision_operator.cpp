#include "sim/models/collision/collision_operator.hpp"

#include <cmath>

namespace riser {
namespace {

// Inverse moment of inertia of a solid sphere, 1 / (2/5 m R^2).
double inverse_inertia(const CollisionBody& body) {
  return body.radius > 0.0 ? 2.5 * body.inverse_mass / (body.radius * body.radius) : 0.0;
}

}  // namespace

Vec2 contact_velocity(Vec2 normal, const CollisionBody& a, const CollisionBody& b) {
  return (a.velocity - b.velocity) - cross(a.radius * a.spin + b.radius * b.spin, normal);
}

CollisionOutcome collide_smooth(Vec2 normal, const CollisionBody& a, const CollisionBody& b,
                                double restitution) {
  CollisionOutcome outcome{a.velocity, b.velocity, a.spin, b.spin, {}, false};
  const double normal_speed = dot(a.velocity - b.velocity, normal);
  if (normal_speed >= 0.0) return outcome;
  const double normal_impulse =
      -(1.0 + restitution) * normal_speed / (a.inverse_mass + b.inverse_mass);  // eq 7
  outcome.impulse = normal_impulse * normal;
  outcome.velocity_a = a.velocity + a.inverse_mass * outcome.impulse;
  outcome.velocity_b = b.velocity - b.inverse_mass * outcome.impulse;
  return outcome;
}

CollisionOutcome collide(Vec2 normal, const CollisionBody& a, const CollisionBody& b,
                         const ContactCoefficients& coefficients) {
  CollisionOutcome outcome{a.velocity, b.velocity, a.spin, b.spin, {}, false};
  const Vec2 v_c = contact_velocity(normal, a, b);
  // The spins add nothing along n; taking the normal speed from the centres keeps their
  // rounding out of the decision the collision times made.
  const double normal_speed = dot(a.velocity - b.velocity, normal);
  if (normal_speed >= 0.0) return outcome;

  const double b2 = a.inverse_mass + b.inverse_mass;  // B2 of eq 6
  const double b1 = 3.5 * b2;                         // B1 of eq 6
  const double normal_impulse = -(1.0 + coefficients.restitution) * normal_speed / b2;  // eq 7
  Vec2 impulse = normal_impulse * normal;
  double torque_arm = 0.0;  // n x J: only the tangential impulse has a moment about the centre

  const Vec2 slip = v_c - normal_speed * normal;
  const double slip_speed = norm(slip);
  if (slip_speed > 0.0) {
    const Vec2 tangent = slip / slip_speed;  // eq 5, with a difference where it prints a cross
    const double beta0 = coefficients.tangential_restitution;
    outcome.sticking = coefficients.friction * normal_impulse * b1 >= (1.0 + beta0) * slip_speed;
    const double tangential_impulse = outcome.sticking
                                          ? -(1.0 + beta0) * slip_speed / b1          // eq 9
                                          : -coefficients.friction * normal_impulse;  // eq 10
    impulse += tangential_impulse * tangent;
    torque_arm = tangential_impulse * cross(normal, tangent);
  }

  // Eqs 2 and 3: linear and angular momentum change by the impulse at the contact point.
  outcome.impulse = impulse;
  outcome.velocity_a = a.velocity + a.inverse_mass * impulse;
  outcome.velocity_b = b.velocity - b.inverse_mass * impulse;
  outcome.spin_a = a.spin - a.radius * torque_arm * inverse_inertia(a);
  outcome.spin_b = b.spin - b.radius * torque_arm * inverse_inertia(b);
  return outcome;
}

}  // namespace riser
