#include "sim/models/boundary/inflow_profile.hpp"

#include <algorithm>

namespace riser {
namespace {

double interpolate(const ProfilePoint& a, const ProfilePoint& b, double s) {
  const double weight = (s - a.position_m) / (b.position_m - a.position_m);
  return a.inflow_velocity_m_s + weight * (b.inflow_velocity_m_s - a.inflow_velocity_m_s);
}

}  // namespace

double inflow_velocity_at(const Boundary& inlet, double s_m) {
  if (inlet.inflow_velocity_m_s) return *inlet.inflow_velocity_m_s;
  const std::vector<ProfilePoint>& profile = inlet.inflow_profile;
  if (profile.empty()) return 0.0;
  if (s_m <= profile.front().position_m) return profile.front().inflow_velocity_m_s;
  if (s_m >= profile.back().position_m) return profile.back().inflow_velocity_m_s;
  const auto after =
      std::upper_bound(profile.begin(), profile.end(), s_m,
                       [](double s, const ProfilePoint& point) { return s < point.position_m; });
  return interpolate(*(after - 1), *after, s_m);
}

double inflow_volume_rate(const Boundary& inlet, double length_m) {
  if (inlet.inflow_velocity_m_s) return *inlet.inflow_velocity_m_s * length_m;
  const std::vector<ProfilePoint>& profile = inlet.inflow_profile;
  if (profile.empty()) return 0.0;
  // Trapezoids between points inside [0, length], constant ends outside the points.
  std::vector<ProfilePoint> points;
  points.push_back({0.0, inflow_velocity_at(inlet, 0.0)});
  for (const ProfilePoint& point : profile) {
    if (point.position_m > 0.0 && point.position_m < length_m) points.push_back(point);
  }
  points.push_back({length_m, inflow_velocity_at(inlet, length_m)});
  double rate = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    rate += 0.5 * (points[i].inflow_velocity_m_s + points[i - 1].inflow_velocity_m_s) *
            (points[i].position_m - points[i - 1].position_m);
  }
  return rate;
}

}  // namespace riser
