#include "sim/gas/linear_solvers.hpp"

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <tuple>

namespace riser {
namespace {

struct Neighbours {
  std::int32_t east;
  std::int32_t west;
  std::int32_t north;
  std::int32_t south;  // -1 where there is none
};

Neighbours neighbours(const Stencil5System& a, std::int32_t i, std::int32_t j) {
  const auto index = [&a](std::int32_t x, std::int32_t y) { return y * a.nx + x; };
  Neighbours n{-1, -1, -1, -1};
  if (i + 1 < a.nx)
    n.east = index(i + 1, j);
  else if (a.periodic_x)
    n.east = index(0, j);
  if (i > 0)
    n.west = index(i - 1, j);
  else if (a.periodic_x)
    n.west = index(a.nx - 1, j);
  if (j + 1 < a.ny)
    n.north = index(i, j + 1);
  else if (a.periodic_y)
    n.north = index(i, 0);
  if (j > 0)
    n.south = index(i, j - 1);
  else if (a.periodic_y)
    n.south = index(i, a.ny - 1);
  return n;
}

double neighbour_sum(const Stencil5& row, const Neighbours& n, const std::vector<double>& x) {
  const auto value = [&x](std::int32_t k) { return k < 0 ? 0.0 : x[static_cast<std::size_t>(k)]; };
  return row.e * value(n.east) + row.w * value(n.west) + row.n * value(n.north) +
         row.s * value(n.south);
}

// out[k] = value(row k, x_k, its neighbours' sum a_E x_E + a_W x_W + a_N x_N + a_S x_S) of
// every row.
template <typename RowValue>
void each_row(const Stencil5System& a, const std::vector<double>& x, std::vector<double>& out,
              RowValue value) {
  out.resize(a.rows.size());
  for (std::int32_t j = 0; j < a.ny; ++j) {
    for (std::int32_t i = 0; i < a.nx; ++i) {
      const std::size_t k = static_cast<std::size_t>(j * a.nx + i);
      const Stencil5& row = a.rows[k];
      out[k] = value(row, x[k], neighbour_sum(row, neighbours(a, i, j), x));
    }
  }
}

// Thomas algorithm for -lower x[k-1] + diagonal x[k] - upper x[k+1] = rhs. With periodic
// lines the wrap-around terms are moved to the right-hand side (they lag by one sweep).
// `c` and `d` are scratch of the line's length.
void tdma(const std::vector<double>& lower, const std::vector<double>& diagonal,
          const std::vector<double>& upper, std::vector<double>& rhs, std::vector<double>& c,
          std::vector<double>& d) {
  const std::size_t m = rhs.size();
  if (m == 0) return;
  c[0] = upper[0] / diagonal[0];
  d[0] = rhs[0] / diagonal[0];
  for (std::size_t k = 1; k < m; ++k) {
    const double denominator = diagonal[k] - lower[k] * c[k - 1];
    c[k] = upper[k] / denominator;
    d[k] = (rhs[k] + lower[k] * d[k - 1]) / denominator;
  }
  rhs[m - 1] = d[m - 1];
  for (std::size_t k = m - 1; k-- > 0;)
    rhs[k] = d[k] + c[k] * rhs[k + 1];
}

// One sweep of TDMA along every row (along_x) or every column: the unknowns of a line are solved
// together with the neighbours off the line (and a periodic wrap) taken from the current x.
void sweep_lines(const Stencil5System& a, std::vector<double>& x, bool along_x,
                 LineTdmaSolver::Scratch& scratch) {
  const std::int32_t lines = along_x ? a.ny : a.nx;
  const std::int32_t length = along_x ? a.nx : a.ny;
  scratch.resize(static_cast<std::size_t>(length));
  std::vector<double>& lower = scratch.lower;
  std::vector<double>& diagonal = scratch.diagonal;
  std::vector<double>& upper = scratch.upper;
  std::vector<double>& rhs = scratch.rhs;
  const auto value = [&x](std::int32_t q) { return q < 0 ? 0.0 : x[static_cast<std::size_t>(q)]; };
  for (std::int32_t line = 0; line < lines; ++line) {
    for (std::int32_t k = 0; k < length; ++k) {
      const std::int32_t i = along_x ? k : line;
      const std::int32_t j = along_x ? line : k;
      const Stencil5& row = a.rows[static_cast<std::size_t>(j * a.nx + i)];
      const Neighbours n = neighbours(a, i, j);
      const double before = along_x ? row.w : row.s;  // coefficient of the previous on the line
      const double after = along_x ? row.e : row.n;
      const std::int32_t previous = along_x ? n.west : n.south;
      const std::int32_t next = along_x ? n.east : n.north;
      const double across = along_x ? row.n * value(n.north) + row.s * value(n.south)
                                    : row.e * value(n.east) + row.w * value(n.west);
      const auto slot = static_cast<std::size_t>(k);
      lower[slot] = k > 0 ? before : 0.0;
      upper[slot] = k + 1 < length ? after : 0.0;
      diagonal[slot] = row.p;
      rhs[slot] = row.b + across + (k == 0 ? before * value(previous) : 0.0) +
                  (k + 1 == length ? after * value(next) : 0.0);
    }
    tdma(lower, diagonal, upper, rhs, scratch.c, scratch.d);
    for (std::int32_t k = 0; k < length; ++k) {
      const std::int32_t i = along_x ? k : line;
      const std::int32_t j = along_x ? line : k;
      x[static_cast<std::size_t>(j * a.nx + i)] = rhs[static_cast<std::size_t>(k)];
    }
  }
}

LinearSolveReport finish(const Stencil5System& a, std::vector<double>& x,
                         const Eigen::VectorXd& solution) {
  for (Eigen::Index k = 0; k < solution.size(); ++k)
    x[static_cast<std::size_t>(k)] = solution[k];
  LinearSolveReport report;
  report.iterations = 1;
  report.residual = stencil5_residual(a, x);
  report.converged = std::isfinite(report.residual);
  return report;
}

LinearSolveReport solve_direct(const Stencil5System& a, std::vector<double>& x) {
  const auto size = static_cast<Eigen::Index>(a.rows.size());
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(a.rows.size() * 5);
  Eigen::VectorXd rhs(size);
  for (std::int32_t j = 0; j < a.ny; ++j) {
    for (std::int32_t i = 0; i < a.nx; ++i) {
      const std::int32_t k = j * a.nx + i;
      const Stencil5& row = a.rows[static_cast<std::size_t>(k)];
      const Neighbours n = neighbours(a, i, j);
      entries.emplace_back(k, k, row.p);
      if (n.east >= 0) entries.emplace_back(k, n.east, -row.e);
      if (n.west >= 0) entries.emplace_back(k, n.west, -row.w);
      if (n.north >= 0) entries.emplace_back(k, n.north, -row.n);
      if (n.south >= 0) entries.emplace_back(k, n.south, -row.s);
      rhs[k] = row.b;
    }
  }
  Eigen::SparseMatrix<double> matrix(size, size);
  matrix.setFromTriplets(entries.begin(), entries.end());  // sums duplicates (tiny periodic axes)
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(matrix);
  LinearSolveReport report;
  report.iterations = 1;
  if (lu.info() != Eigen::Success) {
    report.residual = stencil5_residual(a, x);
    return report;
  }
  return finish(a, x, lu.solve(rhs));
}

}  // namespace

// The matrix is factorised as P A P^T with the approximate minimum degree permutation P found
// once per shape, held in upper-triangular form, so that Eigen's factorisation reads it in place
// (with its own ordering it would copy and permute the matrix at every factorisation).
struct SymmetricStencil5Solver::Factorization {
  std::tuple<std::int32_t, std::int32_t, bool, bool> shape{-1, -1, false, false};
  std::vector<Eigen::Triplet<double>> entries;  // of A's lower triangle, in A's numbering
  std::vector<int> position;                    // new index of each unknown under P
  // Where each entry's value sits in the permuted matrix's storage, for refilling it in place.
  std::vector<Eigen::Index> slots;
  Eigen::SparseMatrix<double> matrix;  // P A P^T, upper triangle
  Eigen::VectorXd rhs;
  Eigen::VectorXd solution;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper, Eigen::NaturalOrdering<int>>
      ldlt;
  bool factorized = false;
  // What a factorisation costs in iterations of conjugate gradients (one substitution, one
  // product with the matrix), from the flop counts of the factor's columns: a deterministic
  // price, so that when to factorise again does not depend on the machine's load.
  double iterations_per_factorization = 0.0;
  std::vector<double> residual, preconditioned, direction, image;  // of conjugate gradients

  void price() {
    const auto& factor = ldlt.matrixL().nestedExpression();
    double factorization_flops = 0.0;
    for (Eigen::Index j = 0; j < factor.outerSize(); ++j) {
      const auto below =
          static_cast<double>(factor.outerIndexPtr()[j + 1] - factor.outerIndexPtr()[j]);
      factorization_flops += below * (below + 3.0);
    }
    const auto unknowns = static_cast<double>(factor.outerSize());
    const double iteration_flops = 4.0 * static_cast<double>(factor.nonZeros()) + 24.0 * unknowns;
    iterations_per_factorization = factorization_flops / iteration_flops;
  }

  void analyse(Eigen::Index size) {
    Eigen::SparseMatrix<double> lower(size, size);
    lower.setFromTriplets(entries.begin(), entries.end());
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> inverse;
    Eigen::AMDOrdering<int> amd;
    amd(lower.selfadjointView<Eigen::Lower>(), inverse);
    const Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> forward = inverse.inverse();
    position.assign(forward.indices().data(), forward.indices().data() + size);
    std::vector<Eigen::Triplet<double>> permuted;
    permuted.reserve(entries.size());
    for (const Eigen::Triplet<double>& e : entries) {
      const int r = position[static_cast<std::size_t>(e.row())];
      const int c = position[static_cast<std::size_t>(e.col())];
      permuted.emplace_back(std::min(r, c), std::max(r, c), e.value());
    }
    matrix.resize(size, size);
    matrix.setFromTriplets(permuted.begin(), permuted.end());
    slots.clear();
    // On an axis of one or two cells two entries can share a place; their values are summed.
    for (const Eigen::Triplet<double>& e : permuted)
      slots.push_back(&matrix.coeffRef(e.row(), e.col()) - matrix.valuePtr());
    ldlt.analyzePattern(matrix);
    rhs.resize(size);
    solution.resize(size);
  }
};

SymmetricStencil5Solver::SymmetricStencil5Solver()
    : factorization_(std::make_unique<Factorization>()) {}
SymmetricStencil5Solver::~SymmetricStencil5Solver() = default;
SymmetricStencil5Solver::SymmetricStencil5Solver(SymmetricStencil5Solver&&) noexcept = default;
SymmetricStencil5Solver& SymmetricStencil5Solver::operator=(SymmetricStencil5Solver&&) noexcept =
    default;

bool SymmetricStencil5Solver::factorize(const Stencil5System& a) {
  Factorization& f = *factorization_;
  const auto size = static_cast<Eigen::Index>(a.rows.size());
  // Every structural entry is kept, zero or not, so that the pattern depends on the shape alone.
  f.entries.clear();
  for (std::int32_t j = 0; j < a.ny; ++j) {
    for (std::int32_t i = 0; i < a.nx; ++i) {
      const std::int32_t k = j * a.nx + i;
      const Stencil5& row = a.rows[static_cast<std::size_t>(k)];
      const Neighbours n = neighbours(a, i, j);
      f.entries.emplace_back(k, k, row.p);
      const auto lower = [&](std::int32_t neighbour, double coefficient) {
        if (neighbour >= 0 && neighbour < k) f.entries.emplace_back(k, neighbour, -coefficient);
      };
      lower(n.east, row.e);
      lower(n.west, row.w);
      lower(n.north, row.n);
      lower(n.south, row.s);
    }
  }
  const auto shape = std::make_tuple(a.nx, a.ny, a.periodic_x, a.periodic_y);
  if (shape != f.shape) {
    f.analyse(size);
    f.shape = shape;
    f.iterations_per_factorization = 0.0;
  }
  double* values = f.matrix.valuePtr();
  std::fill(values, values + f.matrix.nonZeros(), 0.0);
  for (std::size_t e = 0; e < f.entries.size(); ++e)
    values[f.slots[e]] += f.entries[e].value();
  f.ldlt.factorize(f.matrix);
  f.factorized = f.ldlt.info() == Eigen::Success;
  factored_ = a;
  extra_iterations_ = 0;
  ++factorizations_;
  if (f.factorized && f.iterations_per_factorization == 0.0) f.price();
  return f.factorized;
}

void stencil5_apply(const Stencil5System& a, const std::vector<double>& x,
                    std::vector<double>& out) {
  each_row(a, x, out, [](const Stencil5& row, double own, double neighbours_part) {
    return row.p * own - neighbours_part;
  });
}

void SymmetricStencil5Solver::update(const Stencil5System& a) {
  const Factorization& f = *factorization_;
  const bool same_shape = f.shape == std::make_tuple(a.nx, a.ny, a.periodic_x, a.periodic_y);
  if (!f.factorized || !same_shape || extra_iterations_ >= f.iterations_per_factorization) {
    factorize(a);
  }
}

LinearSolveReport SymmetricStencil5Solver::solve(const Stencil5System& a, std::vector<double>& x) {
  LinearSolveReport report;
  if (!factorization_->factorized) {
    report.residual = stencil5_residual(a, x);
    return report;
  }
  int iterations = conjugate_gradients(a, x);
  if (iterations > kMaxIterations) {
    // The factor has drifted too far from the matrix: make it again, after which one iteration
    // solves to round-off.
    if (!factorize(a)) {
      report.residual = stencil5_residual(a, x);
      return report;
    }
    iterations = conjugate_gradients(a, x);
  }
  extra_iterations_ += std::max(0, iterations - 1);
  report.iterations = iterations;
  report.residual = stencil5_residual(a, x);
  report.converged = iterations <= kMaxIterations && std::isfinite(report.residual);
  return report;
}

void SymmetricStencil5Solver::save(BinaryWriter& out) const {
  const std::uint8_t has_factor = factorization_->factorized ? 1 : 0;
  out.value(has_factor);
  if (has_factor == 0) return;
  out.value(factored_.nx);
  out.value(factored_.ny);
  out.value(factored_.periodic_x);
  out.value(factored_.periodic_y);
  out.values(factored_.rows);
  out.value(extra_iterations_);
}

void SymmetricStencil5Solver::restore(BinaryReader& in) {
  if (in.value<std::uint8_t>() == 0) {
    factorization_->factorized = false;
    return;
  }
  Stencil5System factored;
  in.value(factored.nx);
  in.value(factored.ny);
  in.value(factored.periodic_x);
  in.value(factored.periodic_y);
  in.values(factored.rows);
  const double extra_iterations = in.value<double>();
  factorize(factored);
  extra_iterations_ = extra_iterations;
}

// Conjugate gradients on the present coefficients from x = 0, preconditioned with the kept
// factor: the number of iterations to kRelativeTolerance, or kMaxIterations + 1 when it does not
// get there (or the matrix is not positive definite, where p.q <= 0).
int SymmetricStencil5Solver::conjugate_gradients(const Stencil5System& a, std::vector<double>& x) {
  Factorization& f = *factorization_;
  const std::size_t n = a.rows.size();
  const auto precondition = [&f, n](const std::vector<double>& r, std::vector<double>& z) {
    for (std::size_t k = 0; k < n; ++k)
      f.rhs[f.position[k]] = r[k];
    f.solution = f.ldlt.solve(f.rhs);
    for (std::size_t k = 0; k < n; ++k)
      z[k] = f.solution[f.position[k]];
  };
  const auto dot = [n](const std::vector<double>& u, const std::vector<double>& v) {
    double sum = 0.0;
    for (std::size_t k = 0; k < n; ++k)
      sum += u[k] * v[k];
    return sum;
  };
  std::vector<double>& r = f.residual;
  std::vector<double>& z = f.preconditioned;
  std::vector<double>& p = f.direction;
  std::vector<double>& q = f.image;
  for (std::vector<double>* v : {&r, &z, &p, &q})
    v->resize(n);
  for (std::size_t k = 0; k < n; ++k)
    r[k] = a.rows[k].b;
  x.assign(n, 0.0);
  const double target = kRelativeTolerance * std::sqrt(dot(r, r));
  if (target == 0.0) return 0;
  precondition(r, z);
  p = z;
  double rz = dot(r, z);
  for (int iteration = 1; iteration <= kMaxIterations; ++iteration) {
    stencil5_apply(a, p, q);
    const double curvature = dot(p, q);
    if (!(curvature > 0.0)) break;
    const double alpha = rz / curvature;
    for (std::size_t k = 0; k < n; ++k) {
      x[k] += alpha * p[k];
      r[k] -= alpha * q[k];
    }
    if (std::sqrt(dot(r, r)) <= target) return iteration;
    precondition(r, z);
    const double next = dot(r, z);
    const double beta = next / rz;
    rz = next;
    for (std::size_t k = 0; k < n; ++k)
      p[k] = z[k] + beta * p[k];
  }
  return kMaxIterations + 1;
}

void pin_to_zero(Stencil5System& a, std::int32_t i, std::int32_t j) {
  const Neighbours n = neighbours(a, i, j);
  const std::int32_t k = j * a.nx + i;
  const auto release = [&a, k](std::int32_t neighbour) {
    if (neighbour < 0) return;
    Stencil5& row = a.rows[static_cast<std::size_t>(neighbour)];
    const Neighbours around = neighbours(a, neighbour % a.nx, neighbour / a.nx);
    if (around.east == k) row.e = 0.0;
    if (around.west == k) row.w = 0.0;
    if (around.north == k) row.n = 0.0;
    if (around.south == k) row.s = 0.0;
  };
  release(n.east);
  release(n.west);
  release(n.north);
  release(n.south);
  a.rows[static_cast<std::size_t>(k)] = Stencil5{1.0, 0.0, 0.0, 0.0, 0.0, 0.0};
}

double stencil5_residual(const Stencil5System& a, const std::vector<double>& x) {
  double residual = 0.0;
  double scale = 0.0;
  for (std::int32_t j = 0; j < a.ny; ++j) {
    for (std::int32_t i = 0; i < a.nx; ++i) {
      const std::size_t k = static_cast<std::size_t>(j * a.nx + i);
      const Stencil5& row = a.rows[k];
      const double balance = row.b + neighbour_sum(row, neighbours(a, i, j), x) - row.p * x[k];
      residual += std::fabs(balance);
      scale += std::fabs(row.b) + std::fabs(row.p * x[k]);
    }
  }
  return scale > 0.0 ? residual / scale : residual;
}

void stencil5_neighbour_average(const Stencil5System& a, const std::vector<double>& x,
                                std::vector<double>& out) {
  each_row(a, x, out, [](const Stencil5& row, double, double neighbours_part) {
    return neighbours_part / row.p;
  });
}

void LineTdmaSolver::Scratch::resize(std::size_t length) {
  for (std::vector<double>* v : {&lower, &diagonal, &upper, &rhs, &c, &d})
    v->resize(length);
}

LinearSolveReport LineTdmaSolver::solve(const Stencil5System& system, std::vector<double>& x,
                                        double relative_tolerance, double absolute_tolerance,
                                        int max_sweeps) {
  LinearSolveReport report;
  report.residual = stencil5_residual(system, x);
  const double target = std::max(absolute_tolerance, relative_tolerance * report.residual);
  while (report.residual > target && report.iterations < max_sweeps) {
    sweep_lines(system, x, true, scratch_);
    sweep_lines(system, x, false, scratch_);
    ++report.iterations;
    report.residual = stencil5_residual(system, x);
    if (!std::isfinite(report.residual)) break;
  }
  report.converged = report.residual <= target;
  return report;
}

LinearSolveReport solve_stencil5(const Stencil5System& system, std::vector<double>& x,
                                 LinearSolver solver, double tolerance, int max_sweeps) {
  if (solver == LinearSolver::sparse_lu) return solve_direct(system, x);
  LineTdmaSolver tdma;
  return tdma.solve(system, x, 0.0, tolerance, max_sweeps);
}

}  // namespace riser
