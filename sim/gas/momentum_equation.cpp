#include "sim/gas/momentum_equation.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "sim/gas/boundary_faces.hpp"
#include "sim/models/gas/convection_scheme.hpp"

namespace riser {
namespace {

// Upwind-plus-diffusion coefficients of one control-volume face (Patankar 1980, ch. 5): the
// neighbour on the + side gets D + max(-F, 0), the one on the - side D + max(F, 0).
double upwind_plus(double diffusion, double flux) {
  return diffusion + std::max(-flux, 0.0);
}
double upwind_minus(double diffusion, double flux) {
  return diffusion + std::max(flux, 0.0);
}

// The excess over upwind of the van Leer face value on a face between the points minus and
// plus, with flux F from minus to plus; `beyond_minus` and `beyond_plus` are the next points
// out, absent at a side (the face then stays upwind).
double face_excess(double flux, std::optional<double> beyond_minus, double minus, double plus,
                   std::optional<double> beyond_plus) {
  if (flux >= 0.0) return beyond_minus ? van_leer_excess(minus - *beyond_minus, plus - minus) : 0.0;
  return beyond_plus ? van_leer_excess(plus - *beyond_plus, minus - plus) : 0.0;
}

}  // namespace

template <typename Axis>
MomentumEquation<Axis>::MomentumEquation(const StaggeredGrid& grid)
    : grid_(grid),
      system_{Axis::system_nx(grid), Axis::system_ny(grid), grid.periodic_x(), grid.periodic_y(),
              std::vector<Stencil5>(static_cast<std::size_t>(Axis::system_nx(grid)) *
                                    static_cast<std::size_t>(Axis::system_ny(grid)))},
      d_(Axis::field(grid)) {
  const StaggeredGrid& g = grid_;
  const std::int32_t along_cells = Axis::along_cells(g);
  const std::int32_t across_cells = Axis::across_cells(g);
  const bool periodic_along = Axis::periodic_along(g);
  const bool periodic_across = Axis::periodic_across(g);
  const std::int32_t lines = periodic_along ? along_cells : along_cells + 1;
  const auto along = [&](std::int32_t a, std::int32_t c) {
    return !periodic_along && (a < 0 || a > along_cells) ? kNoFace : Axis::face(g, a, c);
  };
  const auto across = [&](std::int32_t a, std::int32_t c) {
    return !periodic_across && (c < 0 || c >= across_cells) ? kNoFace : Axis::face(g, a, c);
  };
  for (std::int32_t c = 0; c < across_cells; ++c) {
    for (std::int32_t a = 0; a < lines; ++a) {
      const std::size_t row = Axis::row(g, a, c);
      if (!periodic_along && (a == 0 || a == along_cells)) {
        prescribed_.emplace_back(row, Axis::face(g, a, c));
        continue;
      }
      const std::int32_t am = Axis::along_at(g, a - 1);
      const std::int32_t ap = a;
      solved_.push_back(Neighbourhood{
          .row = row,
          .face = Axis::face(g, a, c),
          .along_plus = Axis::face(g, a + 1, c),
          .along_minus = Axis::face(g, a - 1, c),
          .along_plus2 = along(a + 2, c),
          .along_minus2 = along(a - 2, c),
          .across_plus = across(a, c + 1),
          .across_minus = across(a, c - 1),
          .across_plus2 = across(a, c + 2),
          .across_minus2 = across(a, c - 2),
          .cross_plus_m = Axis::cross_face(g, am, c + 1),
          .cross_plus_p = Axis::cross_face(g, ap, c + 1),
          .cross_minus_m = Axis::cross_face(g, am, c),
          .cross_minus_p = Axis::cross_face(g, ap, c),
          .cell_minus = Axis::cell(g, am, c),
          .cell_plus = Axis::cell(g, ap, c),
          .cell_minus_up = Axis::cell(g, am, c + 1),
          .cell_plus_up = Axis::cell(g, ap, c + 1),
          .cell_minus_down = Axis::cell(g, am, c - 1),
          .cell_plus_down = Axis::cell(g, ap, c - 1),
      });
    }
  }
  porosity_.resize(solved_.size());
  x_.resize(system_.rows.size());
  increment_.resize(system_.rows.size());
  share_.resize(system_.rows.size());
}

template <typename Axis>
void MomentumEquation<Axis>::prepare(const GasState& state) {
  const CellField& eps = state.eps;
  for (std::size_t k = 0; k < solved_.size(); ++k) {
    const Neighbourhood& n = solved_[k];
    const double minus = eps[n.cell_minus];
    const double plus = eps[n.cell_plus];
    porosity_[k] = Porosity{
        .minus = minus,
        .plus = plus,
        .face = 0.5 * (minus + plus),
        .face_old = 0.5 * (state.eps_old[n.cell_minus] + state.eps_old[n.cell_plus]),
        .across_plus = 0.25 * (minus + plus + eps[n.cell_minus_up] + eps[n.cell_plus_up]),
        .across_minus = 0.25 * (minus + plus + eps[n.cell_minus_down] + eps[n.cell_plus_down]),
    };
  }
}

template <typename Axis>
void MomentumEquation<Axis>::assemble(const MomentumSettings& s, const MomentumFields<Axis>& f,
                                      const GasState& state, double dt, bool update_d) {
  const StaggeredGrid& g = grid_;
  const double h_along = Axis::along_spacing(g);
  const double h_across = Axis::across_spacing(g);
  const double volume = h_along * h_across;
  const double rho = s.density_kg_m3;
  const double mu = s.viscosity_pa_s;
  const double th = s.theta;
  const double alpha = s.relaxation;
  const double gravity_force = rho * Axis::component(s.gravity_m_s2) * volume;
  const double diffusion_along = mu * h_across / h_along;
  const double diffusion_across = mu * h_along / h_across;
  const double wall_diffusion = mu * h_along / (0.5 * h_across);
  // A side across imposes its tangential velocity through a half-cell diffusion (and the
  // convection into the domain), or nothing (an outlet: zero gradient).
  const std::optional<double> plus_wall = tangential_velocity((*s.boundaries)[Axis::plus_across]);
  const std::optional<double> minus_wall = tangential_velocity((*s.boundaries)[Axis::minus_across]);
  const auto& u = f.velocity;
  const auto& u_old = f.old_velocity;
  const auto& w = f.cross_velocity;
  const bool high_order = s.convection == ConvectionScheme::van_leer;
  const auto value = [](const typename Axis::Velocity& q, Face face) -> std::optional<double> {
    if (face == kNoFace) return std::nullopt;
    return q[face];
  };

  for (const auto& [row, face] : prescribed_) {
    system_.rows[row] = Stencil5{1.0, 0.0, 0.0, 0.0, 0.0, u[face]};
    if (update_d) d_[face] = 0.0;
  }
  for (std::size_t k = 0; k < solved_.size(); ++k) {
    const Neighbourhood& n = solved_[k];
    const Porosity& eps = porosity_[k];
    Stencil5& row = system_.rows[n.row];
    const Face face = n.face;
    const double f_ap = rho * eps.plus * 0.5 * (u[face] + u[n.along_plus]) * h_across;
    const double f_am = rho * eps.minus * 0.5 * (u[n.along_minus] + u[face]) * h_across;
    const double f_cp =
        rho * eps.across_plus * 0.5 * (w[n.cross_plus_m] + w[n.cross_plus_p]) * h_along;
    const double f_cm =
        rho * eps.across_minus * 0.5 * (w[n.cross_minus_m] + w[n.cross_minus_p]) * h_along;
    const double a_ap = upwind_plus(eps.plus * diffusion_along, f_ap);
    const double a_am = upwind_minus(eps.minus * diffusion_along, f_am);
    double a_cp = upwind_plus(eps.across_plus * diffusion_across, f_cp);
    double a_cm = upwind_minus(eps.across_minus * diffusion_across, f_cm);
    double neighbours_old = a_ap * u_old[n.along_plus] + a_am * u_old[n.along_minus];
    double sum = a_ap + a_am;
    double boundary = 0.0;  // Dirichlet neighbours: coefficient times value, implicit
    const auto across = [&](Face neighbour, const std::optional<double>& wall_velocity,
                            double& coefficient, double flux, double plus_sign) {
      if (neighbour != kNoFace) {
        neighbours_old += coefficient * u_old[neighbour];
        sum += coefficient;
        return;
      }
      if (wall_velocity) {
        const double wall = eps.face * wall_diffusion + std::max(-plus_sign * flux, 0.0);
        sum += wall;
        boundary += wall * *wall_velocity;
        neighbours_old += wall * *wall_velocity;
      }
      coefficient = 0.0;
    };
    across(n.across_plus, plus_wall, a_cp, f_cp, 1.0);
    across(n.across_minus, minus_wall, a_cm, f_cm, -1.0);
    Axis::plus_along_coefficient(row) = th * a_ap;
    Axis::minus_along_coefficient(row) = th * a_am;
    Axis::plus_across_coefficient(row) = th * a_cp;
    Axis::minus_across_coefficient(row) = th * a_cm;
    const double imbalance = f_ap - f_am + f_cp - f_cm;
    const double transient = rho * volume / dt;
    const double pressure_share = s.full_pressure_gradient ? 1.0 : eps.face;
    double a_p =
        th * sum + transient * eps.face + std::max(imbalance, 0.0) + f.implicit_source[face];
    double rhs = transient * eps.face_old * u_old[face] + std::max(-imbalance, 0.0) * u[face] +
                 th * boundary + (1.0 - th) * (neighbours_old - sum * u_old[face]) -
                 pressure_share * (state.p[n.cell_plus] - state.p[n.cell_minus]) * h_across +
                 eps.face * gravity_force + f.explicit_source[face];
    if (high_order) {
      // Net outflow of the excess over upwind, at the present iterate (weight theta) and at the
      // start of the step.
      const auto correction = [&](const typename Axis::Velocity& q) {
        const double here = q[face];
        double excess = -f_ap * face_excess(f_ap, value(q, n.along_minus), here, q[n.along_plus],
                                            value(q, n.along_plus2)) +
                        f_am * face_excess(f_am, value(q, n.along_minus2), q[n.along_minus], here,
                                           value(q, n.along_plus));
        if (n.across_plus != kNoFace) {
          excess -= f_cp * face_excess(f_cp, value(q, n.across_minus), here, q[n.across_plus],
                                       value(q, n.across_plus2));
        }
        if (n.across_minus != kNoFace) {
          excess += f_cm * face_excess(f_cm, value(q, n.across_minus2), q[n.across_minus], here,
                                       value(q, n.across_plus));
        }
        return excess;
      };
      rhs += th * correction(u) + (1.0 - th) * correction(u_old);
    }
    a_p /= alpha;
    rhs += (1.0 - alpha) * a_p * u[face];
    row.p = a_p;
    row.b = rhs;
    if (update_d) {
      const double neighbours = row.e + row.w + row.n + row.s;
      d_[face] = pressure_share * h_across / (s.consistent_correction ? a_p - neighbours : a_p);
    }
  }
}

template <typename Axis>
void MomentumEquation<Axis>::gather(const typename Axis::Velocity& velocity,
                                    std::vector<double>& x) const {
  for (std::int32_t j = 0; j < system_.ny; ++j) {
    for (std::int32_t i = 0; i < system_.nx; ++i) {
      x[static_cast<std::size_t>(j * system_.nx + i)] = velocity[Axis::grid_face(grid_, i, j)];
    }
  }
}

template <typename Axis>
void MomentumEquation<Axis>::scatter(const std::vector<double>& x,
                                     typename Axis::Velocity& velocity) const {
  for (std::int32_t j = 0; j < system_.ny; ++j) {
    for (std::int32_t i = 0; i < system_.nx; ++i) {
      velocity[Axis::grid_face(grid_, i, j)] = x[static_cast<std::size_t>(j * system_.nx + i)];
    }
  }
  grid_.follow_periodic_duplicates(velocity);
}

template <typename Axis>
LinearSolveReport MomentumEquation<Axis>::solve(typename Axis::Velocity& velocity,
                                                double relative_tolerance) {
  constexpr double kAbsoluteTolerance = 1e-12;
  constexpr int kMaxSweeps = 200;
  gather(velocity, x_);
  const LinearSolveReport report =
      tdma_.solve(system_, x_, relative_tolerance, kAbsoluteTolerance, kMaxSweeps);
  scatter(x_, velocity);
  return report;
}

template <typename Axis>
void MomentumEquation<Axis>::share_of_change(const typename Axis::Velocity& velocity,
                                             const typename Axis::Velocity& previous) {
  gather(velocity, x_);
  gather(previous, increment_);
  for (std::size_t k = 0; k < x_.size(); ++k)
    increment_[k] = x_[k] - increment_[k];
  stencil5_neighbour_average(system_, increment_, share_);
}

template <typename Axis>
void MomentumEquation<Axis>::add_neighbour_share(typename Axis::Velocity& velocity,
                                                 typename Axis::Velocity& previous) {
  share_of_change(velocity, previous);
  scatter(x_, previous);
  for (std::size_t k = 0; k < x_.size(); ++k)
    x_[k] += share_[k];
  scatter(x_, velocity);
}

template <typename Axis>
double MomentumEquation<Axis>::largest_neighbour_share(const typename Axis::Velocity& velocity,
                                                       const typename Axis::Velocity& previous) {
  share_of_change(velocity, previous);
  double largest = 0.0;
  for (const double share : share_)
    largest = std::max(largest, std::fabs(share));
  return largest;
}

template class MomentumEquation<XFaces>;
template class MomentumEquation<YFaces>;

}  // namespace riser
