#include "solvers/qp/kkt_solver.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include <umfpack.h>

#include "solvers/qp/internal/vector_norms.h"
#include "solvers/qp/quasidefinite_ldl.h"

namespace trajlab {

QpCapabilities KktSolver::capabilities() const {
  QpCapabilities caps;
  caps.equality_constraints = true;
  caps.inequality_constraints = false;
  caps.sparse = true;
  caps.warm_start = false;
  caps.duals = true;
  caps.thread_safe = true;
  return caps;
}

namespace {

using qp_internal::InfNorm;

// K = [P Aᵀ; A 0] for the equality rows `rows` of A, stored in full (both triangles, sorted
// rows, as UMFPACK wants) with every diagonal entry present (explicit zeros in the constraint
// block, so that a regularisation has a slot).
SparseMatrix AssembleKkt(const QpProblem& problem, const std::vector<int>& rows,
                         std::vector<int>* diagonal) {
  using Triplet = Eigen::Triplet<double, int>;
  const int n = problem.num_variables();
  const int m = static_cast<int>(rows.size());
  std::vector<int> row_of(problem.num_constraints(), -1);
  for (int r = 0; r < m; ++r) row_of[rows[r]] = r;
  std::vector<Triplet> entries;
  entries.reserve(2 * (problem.P.nonZeros() + problem.A.nonZeros()) + n + m);
  for (int i = 0; i < n + m; ++i) entries.emplace_back(i, i, 0.0);
  for (int c = 0; c < n; ++c) {
    for (SparseMatrix::InnerIterator it(problem.P, c); it; ++it) {
      if (it.row() > c) continue;  // Solve() passes the upper triangle
      entries.emplace_back(it.row(), c, it.value());
      if (it.row() != c) entries.emplace_back(c, it.row(), it.value());
    }
    for (SparseMatrix::InnerIterator it(problem.A, c); it; ++it) {
      const int r = row_of[it.row()];
      if (r < 0) continue;  // a free row
      entries.emplace_back(n + r, c, it.value());
      entries.emplace_back(c, n + r, it.value());
    }
  }
  SparseMatrix K(n + m, n + m);
  K.setFromTriplets(entries.begin(), entries.end());
  K.makeCompressed();
  diagonal->assign(n + m, -1);
  for (int c = 0; c < n + m; ++c) {
    for (int p = K.outerIndexPtr()[c]; p < K.outerIndexPtr()[c + 1]; ++p) {
      if (K.innerIndexPtr()[p] == c) (*diagonal)[c] = p;
    }
  }
  return K;
}

// Ruiz equilibration of a symmetric matrix: returns S with S K S of unit row maxima and
// writes the scaled values.
std::vector<double> Equilibrate(const SparseMatrix& K, int iterations,
                                std::vector<double>* scaled) {
  const int size = static_cast<int>(K.rows());
  scaled->assign(K.valuePtr(), K.valuePtr() + K.nonZeros());
  std::vector<double> scale(size, 1.0);
  std::vector<double> factor(size);
  for (int iter = 0; iter < iterations; ++iter) {
    std::fill(factor.begin(), factor.end(), 0.0);
    for (int c = 0; c < size; ++c) {  // full storage: the column maxima are the row maxima
      for (int p = K.outerIndexPtr()[c]; p < K.outerIndexPtr()[c + 1]; ++p) {
        factor[c] = std::max(factor[c], std::abs((*scaled)[p]));
      }
    }
    bool balanced = true;
    for (int i = 0; i < size; ++i) {
      // An empty row (a variable absent from P and A) keeps its scale.
      factor[i] = factor[i] > 0.0 ? 1.0 / std::sqrt(factor[i]) : 1.0;
      balanced = balanced && std::abs(factor[i] - 1.0) < 1e-3;
      scale[i] *= factor[i];
    }
    for (int c = 0; c < size; ++c) {
      for (int p = K.outerIndexPtr()[c]; p < K.outerIndexPtr()[c + 1]; ++p) {
        (*scaled)[p] *= factor[K.innerIndexPtr()[p]] * factor[c];
      }
    }
    if (balanced) break;
  }
  return scale;
}

// UMFPACK's LU with threshold partial pivoting; frees its objects on destruction.
class UmfpackLu {
 public:
  UmfpackLu() {
    umfpack_di_defaults(control_);
    control_[UMFPACK_IRSTEP] = 0;                 // the caller refines in long double
    control_[UMFPACK_SCALE] = UMFPACK_SCALE_NONE;  // the matrix comes equilibrated
  }
  ~UmfpackLu() { Release(); }
  UmfpackLu(const UmfpackLu&) = delete;
  UmfpackLu& operator=(const UmfpackLu&) = delete;

  // UMFPACK's status: UMFPACK_OK, UMFPACK_WARNING_singular_matrix, or an error (< 0).
  int Factorize(const SparseMatrix& K, const std::vector<double>& values) {
    Release();
    colptr_ = K.outerIndexPtr();
    rowind_ = K.innerIndexPtr();
    values_ = values.data();
    const int size = static_cast<int>(K.rows());
    int status = umfpack_di_symbolic(size, size, colptr_, rowind_, values_, &symbolic_,
                                     control_, nullptr);
    if (status != UMFPACK_OK) return status;
    return umfpack_di_numeric(colptr_, rowind_, values_, symbolic_, &numeric_, control_,
                              nullptr);
  }
  int Solve(const double* b, double* x) const {
    return umfpack_di_solve(UMFPACK_A, colptr_, rowind_, values_, x, b, numeric_, control_,
                            nullptr);
  }

 private:
  void Release() {
    if (numeric_) umfpack_di_free_numeric(&numeric_);
    if (symbolic_) umfpack_di_free_symbolic(&symbolic_);
  }
  double control_[UMFPACK_CONTROL];
  void* symbolic_ = nullptr;
  void* numeric_ = nullptr;
  const int* colptr_ = nullptr;
  const int* rowind_ = nullptr;
  const double* values_ = nullptr;
};

// The regularised K̂ + diag(+δI, −δI), quasi-definite when P ⪰ 0 (so LDLᵀ exists for
// the AMD ordering, which keeps the band of trajectory KKT systems: linear time where the LU's
// column ordering fills in superlinearly). Used as the first, fast attempt; its solutions are
// refined against the exact K, which converges when δ is small against K̂'s conditioning.
class RegularizedLdl {
 public:
  // K̂'s upper triangle (K is stored in full with sorted rows) plus ±δ on the diagonal.
  bool Factorize(const SparseMatrix& K, const std::vector<double>& values, int n,
                 double delta) {
    const int size = static_cast<int>(K.rows());
    colptr_.assign(1, 0);
    rowind_.clear();
    upper_values_.clear();
    for (int c = 0; c < size; ++c) {
      for (int p = K.outerIndexPtr()[c]; p < K.outerIndexPtr()[c + 1]; ++p) {
        const int r = K.innerIndexPtr()[p];
        if (r > c) break;
        rowind_.push_back(r);
        upper_values_.push_back(values[p] + (r == c ? (c < n ? delta : -delta) : 0.0));
      }
      colptr_.push_back(static_cast<int>(rowind_.size()));
    }
    std::string error;
    return ldl_.Analyze(size, colptr_.data(), rowind_.data(), &error) &&
           ldl_.Factorize(upper_values_.data(), &error) && ldl_.PositivePivots() == n;
  }
  int Solve(const double* b, double* x) const {
    std::copy(b, b + ldl_.size(), x);
    ldl_.Solve(x);
    return 0;
  }

 private:
  std::vector<int> colptr_, rowind_;
  std::vector<double> upper_values_;
  mutable QuasiDefiniteLdl ldl_;  // Solve uses its workspace; one object per call
};

struct Refinement {
  std::vector<long double> z;  // the iterate with the smallest residual
  bool converged = false;
  double residual = INFINITY;        // ‖b − Kz‖∞
  double backward_error = INFINITY;  // max_i |b − Kz|_i / (|K||z| + |b|)_i
  int steps = 0;
};

// Mixed-precision iterative refinement z ← z + S F⁻¹ S (b − K z), with F the factorised
// (equilibrated, possibly regularised) matrix and the residual of the ORIGINAL K accumulated
// in long double, z kept in long double. The fixed point is the solution of the given system
// whenever F contracts the error, however ill-conditioned K is in double precision.
template <typename Factorization>
Refinement Refine(const SparseMatrix& K, const std::vector<long double>& rhs,
                  const std::vector<double>& scale, const Factorization& lu,
                  const KktSolverOptions& options) {
  const int size = static_cast<int>(K.rows());
  Refinement out;
  out.z.assign(size, 0.0L);
  std::vector<long double> z(size, 0.0L), residual(rhs), magnitude(size);
  std::vector<double> b(size), d(size);
  long double previous_correction = 0.0L;
  for (int step = 0; step <= options.max_refinement_steps; ++step) {
    out.steps = step;
    for (int i = 0; i < size; ++i) b[i] = static_cast<double>(residual[i]) * scale[i];
    if (lu.Solve(b.data(), d.data()) < 0) break;
    long double correction = 0.0L, z_norm = 0.0L;
    for (int i = 0; i < size; ++i) {
      const long double delta = static_cast<long double>(d[i]) * scale[i];
      z[i] += delta;
      correction = std::max(correction, std::abs(delta));
      z_norm = std::max(z_norm, std::abs(z[i]));
    }
    for (int i = 0; i < size; ++i) {
      residual[i] = rhs[i];
      magnitude[i] = std::abs(rhs[i]);
    }
    for (int c = 0; c < size; ++c) {
      for (int p = K.outerIndexPtr()[c]; p < K.outerIndexPtr()[c + 1]; ++p) {
        const long double term = static_cast<long double>(K.valuePtr()[p]) * z[c];
        residual[K.innerIndexPtr()[p]] -= term;
        magnitude[K.innerIndexPtr()[p]] += std::abs(term);
      }
    }
    double norm = 0.0, omega = 0.0;
    for (int i = 0; i < size; ++i) {
      const long double ri = std::abs(residual[i]);
      norm = std::max(norm, static_cast<double>(ri));
      if (magnitude[i] > 0.0L) omega = std::max(omega, static_cast<double>(ri / magnitude[i]));
    }
    if (!std::isfinite(norm)) break;
    if (norm < out.residual) {
      out.residual = norm;
      out.backward_error = omega;
      out.z = z;
    }
    // Converged once a step no longer moves z at the tolerance (forward convergence: a small
    // backward error alone is not enough on an ill-conditioned K), or once the corrections
    // stop contracting at the floor of the long-double residual if that floor is small. A
    // singular K stops contracting with large corrections: not converged.
    if (correction <= options.refinement_tolerance * z_norm) {
      out.converged = true;
      out.z = z;
      break;
    }
    if (step > 0 && correction > 0.5L * previous_correction) {
      out.converged = correction <= options.stagnation_tolerance * z_norm;
      if (out.converged) out.z = z;
      break;
    }
    previous_correction = correction;
  }
  return out;
}

}  // namespace

QpSolution KktSolver::DoSolve(const QpProblem& problem, const QpSettings& settings) const {
  QpSolution solution;
  if (RejectInvalidOptions(options_, "kkt", &solution)) return solution;
  const int n = problem.num_variables();
  std::vector<int> rows;  // the equality rows; Solve() rejected inequalities, free rows drop
  for (int i = 0; i < problem.num_constraints(); ++i) {
    if (problem.l[i] == problem.u[i]) rows.push_back(i);
  }
  const int m = static_cast<int>(rows.size());
  std::vector<int> diagonal;
  const SparseMatrix K = AssembleKkt(problem, rows, &diagonal);
  std::vector<double> scaled;
  const std::vector<double> scale = Equilibrate(K, options_.equilibration_iterations, &scaled);
  std::vector<long double> rhs(n + m);  // [−q; b]
  for (int i = 0; i < n; ++i) rhs[i] = -static_cast<long double>(problem.q[i]);
  for (int r = 0; r < m; ++r) rhs[n + r] = problem.u[rows[r]];

  // 0. The regularised quasi-definite LDLᵀ (fast, banded), refined against the exact K.
  // 1. The exact K by LU. 2. If it is singular or the refinement does not converge: the
  // regularised K + diag(+δI, −δI) by LU, still refined against the exact K (this converges
  // on consistent singular systems, e.g. repeated constraints).
  Refinement best;
  int factorizations = 0;
  {
    RegularizedLdl ldl;
    if (ldl.Factorize(K, scaled, n, options_.regularization)) {
      ++factorizations;
      best = Refine(K, rhs, scale, ldl, options_);
    }
  }
  for (int attempt = 0; attempt < 2 && !best.converged; ++attempt) {
    std::vector<double> values = scaled;
    if (attempt == 1) {
      for (int i = 0; i < n + m; ++i) {
        values[diagonal[i]] += i < n ? options_.regularization : -options_.regularization;
      }
    }
    UmfpackLu lu;
    const int status = lu.Factorize(K, values);
    if (status < 0) {
      std::ostringstream os;
      os << "kkt: UMFPACK failed with status " << status;
      solution.status = Status::kSolverError;
      solution.message = os.str();
      return solution;
    }
    ++factorizations;
    if (status == UMFPACK_WARNING_singular_matrix) continue;
    Refinement attempt_result = Refine(K, rhs, scale, lu, options_);
    if (attempt_result.converged || attempt_result.residual < best.residual) {
      best = std::move(attempt_result);
    }
  }
  solution.iterations = best.steps;
  if (best.z.empty()) best.z.assign(n + m, 0.0L);

  solution.x.resize(n);
  solution.y = Eigen::VectorXd::Zero(problem.num_constraints());
  for (int i = 0; i < n; ++i) solution.x[i] = static_cast<double>(best.z[i]);
  for (int r = 0; r < m; ++r) solution.y[rows[r]] = static_cast<double>(best.z[n + r]);
  if (!solution.x.allFinite() || !solution.y.allFinite()) {
    solution.status = Status::kSolverError;
    solution.message = "kkt: the solve produced non-finite values";
    return solution;
  }
  if (best.converged) {
    solution.status = Status::kSuccess;
    return solution;
  }

  // Not converged: judge with the caller's tolerances which block failed.
  const Eigen::VectorXd Ax = problem.A * solution.x;
  double primal = 0.0;
  double b_norm = 0.0;
  for (int r = 0; r < m; ++r) {
    primal = std::max(primal, std::abs(Ax[rows[r]] - problem.u[rows[r]]));
    b_norm = std::max(b_norm, std::abs(problem.u[rows[r]]));
  }
  const Eigen::VectorXd Px = problem.MultiplyP(solution.x);
  const Eigen::VectorXd Aty = problem.A.transpose() * solution.y;
  const double dual = InfNorm(Px + problem.q + Aty);
  const bool primal_ok =
      primal <= settings.eps_abs + settings.eps_rel * std::max(InfNorm(Ax), b_norm);
  const bool dual_ok =
      dual <= settings.eps_abs + settings.eps_rel * std::max({InfNorm(Px), InfNorm(problem.q),
                                                               InfNorm(Aty)});
  std::ostringstream os;
  if (!primal_ok) {
    solution.status = Status::kInfeasible;
    os << "kkt: the equality constraints Ax = b have no solution (or the KKT matrix is "
          "numerically singular): ‖Ax − b‖∞ = "
       << primal;
  } else if (!dual_ok) {
    solution.status = Status::kUnbounded;
    os << "kkt: no stationary point, the objective is unbounded below on Ax = b (P is singular "
          "on the null space of A and q is not orthogonal to it): ‖Px + q + Aᵀy‖∞ = "
       << dual;
  } else {
    // Within the caller's tolerances though not at working precision; Solve() re-checks.
    solution.status = Status::kSuccess;
    return solution;
  }
  os << " (componentwise backward error " << best.backward_error << ", " << factorizations
     << " factorisations)";
  solution.message = os.str();
  return solution;
}

}  // namespace trajlab
