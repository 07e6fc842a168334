#pragma once

// Solvers for the five-point systems of the finite-volume gas equations (Patankar 1980):
//   a_P x_P = a_E x_E + a_W x_W + a_N x_N + a_S x_S + b
// on an nx x ny block of unknowns, with neighbours wrapping along periodic axes. Three solvers:
// a direct sparse LU (Eigen), Patankar's line-by-line TDMA, alternating sweeps along rows and
// columns until the residual falls below the tolerance, and for symmetric systems (the pressure
// correction) conjugate gradients preconditioned with a sparse LDLT factor that is kept while it
// pays.

#include <cstdint>
#include <memory>
#include <vector>

#include "sim/core/binary_archive.hpp"

namespace riser {

struct Stencil5 {
  double p = 1.0;
  double e = 0.0;
  double w = 0.0;
  double n = 0.0;
  double s = 0.0;
  double b = 0.0;
};

struct Stencil5System {
  std::int32_t nx = 0;
  std::int32_t ny = 0;
  bool periodic_x = false;
  bool periodic_y = false;
  std::vector<Stencil5> rows;  // row j * nx + i

  Stencil5& at(std::int32_t i, std::int32_t j) {
    return rows[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) +
                static_cast<std::size_t>(i)];
  }
};

enum class LinearSolver { sparse_lu, line_tdma };

struct LinearSolveReport {
  int iterations = 0;     // sweeps of line_tdma; 1 for sparse_lu
  double residual = 0.0;  // |b + sum a_nb x_nb - a_P x_P| summed, over the same sum of |b|
  bool converged = false;
};

// Solves in place, starting from x; line_tdma stops at `tolerance` or after `max_sweeps`.
LinearSolveReport solve_stencil5(const Stencil5System& system, std::vector<double>& x,
                                 LinearSolver solver, double tolerance = 1e-10,
                                 int max_sweeps = 10000);

// Patankar's line-by-line TDMA with its work arrays kept between solves, so that a solve
// allocates nothing once the first has sized them.
class LineTdmaSolver {
 public:
  struct Scratch {
    std::vector<double> lower, diagonal, upper, rhs, c, d;
    void resize(std::size_t length);
  };

  // Sweeps from x until the residual is at most max(absolute_tolerance, relative_tolerance times
  // the residual of the starting x), or max_sweeps; converged says whether it got there.
  LinearSolveReport solve(const Stencil5System& system, std::vector<double>& x,
                          double relative_tolerance, double absolute_tolerance, int max_sweeps);

 private:
  Scratch scratch_;
};

// out[k] = (a_E x_E + a_W x_W + a_N x_N + a_S x_S) / a_P of every row: the neighbours' share of
// an increment, as the second and later correctors of PISO add it.
void stencil5_neighbour_average(const Stencil5System& system, const std::vector<double>& x,
                                std::vector<double>& out);

// The relative residual of x, as LinearSolveReport::residual.
double stencil5_residual(const Stencil5System& system, const std::vector<double>& x);

// Fixes unknown (i, j) at zero: its row becomes x = 0 and its neighbours lose their coupling to
// it (a known zero contributes nothing), so a symmetric system stays symmetric.
void pin_to_zero(Stencil5System& system, std::int32_t i, std::int32_t j);

// (A x)_k = a_P x_P - sum a_nb x_nb of every row: the matrix of the system times x.
void stencil5_apply(const Stencil5System& system, const std::vector<double>& x,
                    std::vector<double>& out);

// A solver for symmetric positive definite five-point systems, a_E of a cell being a_W of its
// east neighbour and a_N that of its north neighbour's a_S: the pressure correction. Conjugate
// gradients preconditioned with a sparse LDLT factor (Eigen, approximate minimum degree
// ordering) of a recent matrix, which a slowly changing matrix (the pressure correction's, from
// one time step to the next) lets serve many solves: with the factor of the present matrix one
// iteration solves to round-off, with an older one a few more. The factor is made again when
// the iterations it has cost beyond the first since it was made add up to what a factorisation
// costs (counted in flops, so the choice is the same on every machine): a factorisation is paid
// for only when it pays, which on 22 x 44 cells is every step or two and on finer grids far
// less often. The ordering and the symbolic factorisation depend only on the grid's shape, so
// they are made once per shape and later factorisations refill the permuted matrix in place. Only
// the coefficients to lower-numbered neighbours are read, the others being their mirror images.
class SymmetricStencil5Solver {
 public:
  // Relative 2-norm residual at which conjugate gradients stop, and the iterations after which
  // a solve factorises the present matrix and starts again.
  static constexpr double kRelativeTolerance = 1e-12;
  static constexpr int kMaxIterations = 30;

  SymmetricStencil5Solver();
  ~SymmetricStencil5Solver();
  SymmetricStencil5Solver(SymmetricStencil5Solver&&) noexcept;
  SymmetricStencil5Solver& operator=(SymmetricStencil5Solver&&) noexcept;

  // Factorises the coefficients (p, e, w, n, s) of `system` now; false when it is not positive
  // definite.
  bool factorize(const Stencil5System& system);

  // The coefficients of `system` are those of the next solves: factorises them when there is no
  // factor of this shape yet or when a new one pays (above).
  void update(const Stencil5System& system);

  // Solves for the right-hand sides b of `system` with its present coefficients, from x = 0;
  // iterations counts those of conjugate gradients; converged is false when the matrix cannot
  // be factorised.
  LinearSolveReport solve(const Stencil5System& system, std::vector<double>& x);

  // Factorisations made so far (update, solve and restore count alike).
  std::int64_t factorizations() const { return factorizations_; }

  // The factor's state for a checkpoint: the coefficients it was made from and the iterations
  // it has cost since, so that a resumed run factorises the same matrix again and goes on bit
  // for bit as if it had not stopped.
  void save(BinaryWriter& out) const;
  void restore(BinaryReader& in);

 private:
  struct Factorization;
  int conjugate_gradients(const Stencil5System& system, std::vector<double>& x);

  std::unique_ptr<Factorization> factorization_;
  Stencil5System factored_;        // the coefficients of the present factor
  double extra_iterations_ = 0.0;  // beyond one per solve, since the last factorisation
  std::int64_t factorizations_ = 0;
};

}  // namespace riser
