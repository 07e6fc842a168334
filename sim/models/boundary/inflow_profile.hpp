#pragma once

// A velocity inlet's superficial inflow velocity along its side: uniform, or piecewise linear
// between profile points and constant beyond the first and last.

#include "sim/case/case.hpp"

namespace riser {

// Inflow velocity (m/s) at position s (m) along the side.
double inflow_velocity_at(const Boundary& inlet, double s_m);

// Volume inflow per unit depth (m^2/s): the integral of the inflow velocity over [0, length].
double inflow_volume_rate(const Boundary& inlet, double length_m);

}  // namespace riser
