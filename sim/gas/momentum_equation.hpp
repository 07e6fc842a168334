#pragma once

// The discretised momentum equation of one face velocity (paper eq 18 with the corrections of
// docs/coupling.md): porosity-weighted transient, convection (upwind, optionally with a bounded
// second-order deferred correction), diffusion div(eps mu grad u), pressure gradient, gravity
// and the particles' momentum sources, time-weighted by theta (1 implicit Euler, 0.5
// Crank-Nicolson), on the control volume around each face (Patankar 1980, ch. 5-6). One
// template for u and v through the frame of face_axis.hpp; instantiated for XFaces and YFaces.

#include <utility>
#include <vector>

#include "sim/case/case.hpp"
#include "sim/gas/face_axis.hpp"
#include "sim/gas/gas_state.hpp"
#include "sim/gas/linear_solvers.hpp"

namespace riser {

struct MomentumSettings {
  const Boundaries* boundaries = nullptr;
  double density_kg_m3 = 0.0;
  double viscosity_pa_s = 0.0;
  double theta = 1.0;       // weight of the new time level
  double relaxation = 1.0;  // under-relaxation alpha of the momentum equation
  Vec2 gravity_m_s2{};
  ConvectionScheme convection = ConvectionScheme::upwind;
  // d = A / (a_P - sum a_nb) (SIMPLEC) instead of A / a_P (SIMPLE, PISO).
  bool consistent_correction = false;
  // -grad p on the face's volume instead of eq 18's -eps grad p (coupling.gas_pressure_gradient).
  bool full_pressure_gradient = false;
};

// What the assembly reads: the velocities at the present iterate and at the start of the step,
// the other component, and the particles' sources on this component's faces.
template <typename Axis>
struct MomentumFields {
  const typename Axis::Velocity& velocity;
  const typename Axis::Velocity& old_velocity;
  const typename Axis::Cross& cross_velocity;
  const typename Axis::Velocity& explicit_source;
  const typename Axis::Velocity& implicit_source;
};

template <typename Axis>
class MomentumEquation {
 public:
  // The neighbourhood of every face is found here, once per grid.
  explicit MomentumEquation(const StaggeredGrid& grid);

  // The porosities of every face's control volume and its sides, from state.eps and
  // state.eps_old: once per time step, before the assemblies of the step.
  void prepare(const GasState& state);

  // Assembles the system at the present state; with update_d also the velocity-correction
  // coefficients d = A / a_P of the pressure correction (0 on faces of prescribed velocity).
  void assemble(const MomentumSettings& settings, const MomentumFields<Axis>& fields,
                const GasState& state, double dt, bool update_d);

  // Solves the assembled system by line TDMA from the present velocity, until its residual has
  // fallen by relative_tolerance; periodic duplicate faces follow.
  LinearSolveReport solve(typename Axis::Velocity& velocity, double relative_tolerance);

  // PISO's later correctors: velocity += sum a_nb (velocity - previous)_nb / a_P, with the
  // coefficients of the last assembly; previous becomes the velocity before the addition.
  void add_neighbour_share(typename Axis::Velocity& velocity, typename Axis::Velocity& previous);

  // The largest share add_neighbour_share would add now (m/s): what PISO's correctors have left
  // unsolved of the assembled momentum equations, beyond the tolerance of the predictor's solve.
  double largest_neighbour_share(const typename Axis::Velocity& velocity,
                                 const typename Axis::Velocity& previous);

  const typename Axis::Velocity& d() const { return d_; }

 private:
  using Face = typename Axis::Face;
  using CrossFace = decltype(Axis::cross_face(std::declval<const StaggeredGrid&>(), 0, 0));
  static constexpr Face kNoFace{-1};
  // A solved face and the places its equation reads, as stored indices (wrapped through
  // periodic sides); kNoFace beyond a non-periodic side.
  struct Neighbourhood {
    std::size_t row = 0;  // in the linear system
    Face face;
    Face along_plus, along_minus, along_plus2, along_minus2;
    Face across_plus, across_minus, across_plus2, across_minus2;
    // The other component's faces on the across sides: at the minus and plus cells along.
    CrossFace cross_plus_m, cross_plus_p, cross_minus_m, cross_minus_p;
    CellIdx cell_minus, cell_plus;  // the cells either side along (pressure nodes)
    // The cells beside them across, for the porosity of the across sides.
    CellIdx cell_minus_up, cell_plus_up, cell_minus_down, cell_plus_down;
  };
  struct Porosity {
    double minus = 1.0, plus = 1.0;  // the cells either side along
    double face = 1.0, face_old = 1.0;
    double across_plus = 1.0, across_minus = 1.0;
  };

  void gather(const typename Axis::Velocity& velocity, std::vector<double>& x) const;
  // x_ = velocity, share_ = sum a_nb (velocity - previous)_nb / a_P, both in row order.
  void share_of_change(const typename Axis::Velocity& velocity,
                       const typename Axis::Velocity& previous);
  void scatter(const std::vector<double>& x, typename Axis::Velocity& velocity) const;

  StaggeredGrid grid_;
  std::vector<Neighbourhood> solved_;
  std::vector<std::pair<std::size_t, Face>> prescribed_;  // rows of faces on non-periodic sides
  std::vector<Porosity> porosity_;
  Stencil5System system_;
  typename Axis::Velocity d_;
  std::vector<double> x_;
  std::vector<double> increment_;
  std::vector<double> share_;
  LineTdmaSolver tdma_;
};

}  // namespace riser
