#include "solvers/qp/ceres_solver.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

#include <Eigen/SparseCholesky>
#include <ceres/cost_function.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include "core/stopwatch.h"
#include "solvers/qp/internal/ceres_pass_through.h"
#include "solvers/qp/internal/certificates.h"
#include "solvers/qp/internal/vector_norms.h"
#include "solvers/qp/qp_row_split.h"

namespace trajlab {

namespace {

using RowMajorSparse = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

using qp_internal::InfNorm;

// One scalar residual r = scale·(aᵀx_S + shift) over the variables S of one row, optionally
// hinged: r = scale·max(0, aᵀx_S + shift). scale and shift are read through pointers so that
// the outer loop can move multipliers and penalty without rebuilding the Ceres problem.
class AffineRowCost final : public ceres::CostFunction {
 public:
  AffineRowCost(std::vector<double> coefficients, const double* shift, const double* scale,
                bool hinge)
      : coefficients_(std::move(coefficients)), shift_(shift), scale_(scale), hinge_(hinge) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->assign(coefficients_.size(), 1);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    double value = *shift_;
    for (size_t k = 0; k < coefficients_.size(); ++k) value += coefficients_[k] * parameters[k][0];
    const bool off = hinge_ && value <= 0.0;
    residuals[0] = off ? 0.0 : *scale_ * value;
    if (jacobians != nullptr) {
      for (size_t k = 0; k < coefficients_.size(); ++k) {
        if (jacobians[k] != nullptr) jacobians[k][0] = off ? 0.0 : *scale_ * coefficients_[k];
      }
    }
    return true;
  }

 private:
  std::vector<double> coefficients_;
  const double* shift_;
  const double* scale_;
  bool hinge_;
};

// The objective's square root: P + σI = Πᵀ L Lᵀ Π (Π the fill-reducing permutation), so that
// ½xᵀ(P + σI)x + gᵀx = ½‖Rx + d‖² − ½‖d‖² with R = LᵀΠ and d = L⁻¹Πg (Rᵀd = g).
class ObjectiveFactor {
 public:
  // Tries σ = 0 first; falls back to σ = proximal_weight·max(1, max P_jj) when the Cholesky
  // factorisation fails or its pivots spread beyond pd_threshold. False when even P + σI is
  // not positive definite (P is not positive semidefinite).
  bool Factor(const QpProblem& p, const CeresOptions& options) {
    const int n = p.num_variables();
    const SparseMatrix full = p.P.selfadjointView<Eigen::Upper>();
    double max_diagonal = 0.0;
    for (int j = 0; j < n; ++j) max_diagonal = std::max(max_diagonal, std::abs(full.coeff(j, j)));
    SparseMatrix identity(n, n);
    identity.setIdentity();
    auto attempt = [&](double sigma, bool check_spread) {
      llt_.compute(full + sigma * identity);
      if (llt_.info() != Eigen::Success) return false;
      const SparseMatrix L = llt_.matrixL();
      const Eigen::VectorXd pivots = L.diagonal().cwiseAbs2();
      if (!(pivots.minCoeff() > 0.0)) return false;
      if (check_spread && pivots.minCoeff() < options.pd_threshold * pivots.maxCoeff()) {
        return false;
      }
      const SparseMatrix Lt = L.transpose();
      R_ = RowMajorSparse(Lt * llt_.permutationP());
      sigma_ = sigma;
      return true;
    };
    if (attempt(0.0, /*check_spread=*/true)) return true;
    return attempt(options.proximal_weight * std::max(1.0, max_diagonal), false);
  }

  double sigma() const { return sigma_; }
  const RowMajorSparse& R() const { return R_; }

  // d with Rᵀd = g. d keeps its size, so Eigen keeps its buffer, which the objective's cost
  // functions point into.
  void Offset(const Eigen::VectorXd& g, Eigen::VectorXd* d) const {
    *d = llt_.matrixL().solve(llt_.permutationP() * g);
  }

 private:
  Eigen::SimplicialLLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>> llt_;
  RowMajorSparse R_;
  double sigma_ = 0.0;
};

// OSQP's primal infeasibility test on a multiplier step δy: Aᵀδy ≈ 0 and uᵀδy⁺ + lᵀδy⁻ < 0.
bool CertifiesPrimalInfeasibility(const QpProblem& p, const Eigen::VectorXd& dy, double eps) {
  const double norm = InfNorm(dy);
  if (!(norm > 0.0)) return false;
  if (InfNorm(p.A.transpose() * dy) > eps * norm) return false;
  return qp_internal::BoxSupport(dy, 1.0, p.l, p.u) < -eps * norm;
}

// OSQP's dual infeasibility test on an iterate step δx: Pδx ≈ 0, qᵀδx < 0 and Aδx in the
// recession cone of [l, u].
bool CertifiesUnboundedness(const QpProblem& p, const Eigen::VectorXd& dx, double eps) {
  const double norm = InfNorm(dx);
  if (!(norm > 0.0)) return false;
  if (InfNorm(p.MultiplyP(dx)) > eps * norm) return false;
  if (!(p.q.dot(dx) < -eps * norm)) return false;
  return qp_internal::WithinRecessionCone(p.A * dx, p.l, p.u, eps * norm);
}

std::vector<double> RowCoefficients(const RowMajorSparse& M, int row, double sign,
                                    std::vector<int>* columns) {
  std::vector<double> coefficients;
  columns->clear();
  for (RowMajorSparse::InnerIterator it(M, row); it; ++it) {
    if (it.value() == 0.0) continue;
    coefficients.push_back(sign * it.value());
    columns->push_back(static_cast<int>(it.col()));
  }
  return coefficients;
}

class CeresQpSolver final : public QpSolver {
 public:
  explicit CeresQpSolver(CeresOptions options) : options_(std::move(options)) {}

  std::string name() const override { return "ceres"; }

  QpCapabilities capabilities() const override {
    QpCapabilities caps;
    caps.sparse = true;
    caps.warm_start = true;
    caps.duals = true;
    caps.thread_safe = true;  // one ceres::Problem per call, single-threaded Ceres
    return caps;
  }

 protected:
  QpSolution DoSolve(const QpProblem& problem, const QpSettings& settings) const override;

 private:
  CeresOptions options_;
};

QpSolution CeresQpSolver::DoSolve(const QpProblem& p, const QpSettings& settings) const {
  Stopwatch watch;
  QpSolution solution;
  auto finish = [&solution](Status status, const std::string& message) {
    solution.status = status;
    solution.message = message;
    return solution;
  };
  std::string why;
  if (!options_.IsValid(&why)) return finish(Status::kInvalidInput, "ceres options: " + why);
  const int n = p.num_variables();
  const int m = p.num_constraints();
  if (n == 0) {
    solution.y = Eigen::VectorXd::Zero(m);
    return finish(Status::kSuccess, "");
  }
  ObjectiveFactor factor;
  if (!factor.Factor(p, options_)) {
    return finish(Status::kInvalidInput,
                  "ceres: P is not positive semidefinite (Cholesky of P + sigma I failed)");
  }
  const double sigma = factor.sigma();
  const QpRowSplit split = SplitQpRows(p, /*use_variable_bounds=*/false);
  const RowMajorSparse A_rows = p.A;
  const int num_eq = static_cast<int>(split.equality_rows.size());
  const int num_sides = static_cast<int>(split.inequality_sides.size());

  // State read by the cost functions through pointers: sized once, never reallocated.
  std::vector<double> x(n, 0.0);
  if (settings.warm_start && settings.x0.size() == n) {
    for (int j = 0; j < n; ++j) x[j] = settings.x0[j];
  }
  Eigen::VectorXd d(n);
  std::vector<double> shift_eq(num_eq, 0.0), shift_side(num_sides, 0.0);
  std::vector<double> lambda_eq(num_eq, 0.0), lambda_side(num_sides, 0.0);
  if (settings.warm_start && settings.y0.size() == m) {
    for (int k = 0; k < num_eq; ++k) lambda_eq[k] = settings.y0[split.equality_rows[k]];
    for (int k = 0; k < num_sides; ++k) {
      const QpInequalitySide& s = split.inequality_sides[k];
      lambda_side[k] = std::max(0.0, s.side * settings.y0[s.row]);
    }
  }
  const double one = 1.0;
  double sqrt_rho = 0.0;

  ceres::Problem least_squares;
  std::vector<double*> blocks;
  std::vector<int> columns;
  for (int j = 0; j < n; ++j) least_squares.AddParameterBlock(&x[j], 1);
  auto add_row = [&](std::vector<double> coefficients, const double* shift, const double* scale,
                     bool hinge) {
    if (coefficients.empty()) return;  // a row without variables is a constant: nothing to fit
    blocks.clear();
    for (int col : columns) blocks.push_back(&x[col]);
    least_squares.AddResidualBlock(new AffineRowCost(std::move(coefficients), shift, scale, hinge),
                                   nullptr, blocks);
  };
  for (int i = 0; i < n; ++i) {  // ½‖Rx + d‖²
    add_row(RowCoefficients(factor.R(), i, 1.0, &columns), &d[i], &one, false);
  }
  for (int k = 0; k < num_eq; ++k) {  // (ρ/2)(aᵀx − b + λ/ρ)²
    add_row(RowCoefficients(A_rows, split.equality_rows[k], 1.0, &columns), &shift_eq[k],
            &sqrt_rho, false);
  }
  for (int k = 0; k < num_sides; ++k) {  // (ρ/2)·max(0, s(aᵀx − β) + λ/ρ)²
    const QpInequalitySide& s = split.inequality_sides[k];
    add_row(RowCoefficients(A_rows, s.row, s.side, &columns), &shift_side[k], &sqrt_rho, true);
  }

  ceres::Solver::Options ceres_options;
  ceres_options.minimizer_type = ceres::TRUST_REGION;
  ceres_options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  ceres_options.linear_solver_type =
      n <= options_.dense_max_variables ? ceres::DENSE_QR : ceres::SPARSE_NORMAL_CHOLESKY;
  // Each subproblem is a convex piecewise quadratic whose hinge pattern changes along a step;
  // non-monotonic steps let LM cross several kinks at once instead of creeping (measured: the
  // first subproblem of a 150-variable box QP took > 100 LM iterations without, 50 with).
  ceres_options.use_nonmonotonic_steps = true;
  ceres_options.max_num_iterations = options_.max_inner_iterations;
  ceres_options.function_tolerance = 1e-15;
  ceres_options.gradient_tolerance = 1e-15;
  ceres_options.parameter_tolerance = 1e-14;
  ceres_options.num_threads = 1;
  ceres_options.logging_type = settings.verbose ? ceres::PER_MINIMIZER_ITERATION : ceres::SILENT;
  ceres_options.minimizer_progress_to_stdout = settings.verbose;
  if (!qp_internal::ApplyCeresOptions(options_.ceres_options, &ceres_options, &why)) {
    return finish(Status::kInvalidInput, "ceres options: " + why);  // the config's, last
  }

  const int max_outer = std::min(options_.max_outer_iterations, settings.max_iter);
  double rho = options_.initial_penalty;
  double previous_violation = INFINITY;
  int certificate_streak_infeasible = 0;
  int certificate_streak_unbounded = 0;
  Eigen::VectorXd x_center = Eigen::Map<const Eigen::VectorXd>(x.data(), n);
  Eigen::VectorXd xv = x_center, x_previous = x_center;
  Eigen::VectorXd y = Eigen::VectorXd::Zero(m), y_previous = y;
  Eigen::VectorXd Ax(m);
  ceres::Solver::Summary summary;

  for (int outer = 1; outer <= max_outer; ++outer) {
    solution.iterations = outer;
    if (settings.time_limit > 0.0) {
      const double remaining = settings.time_limit - watch.Seconds();
      if (remaining <= 0.0) {
        solution.x = xv;
        solution.y = y;
        return finish(Status::kTimeLimit, "ceres: time limit reached");
      }
      ceres_options.max_solver_time_in_seconds = remaining;
    }
    sqrt_rho = std::sqrt(rho);
    for (int k = 0; k < num_eq; ++k) shift_eq[k] = -p.u[split.equality_rows[k]] + lambda_eq[k] / rho;
    for (int k = 0; k < num_sides; ++k) {
      const QpInequalitySide& s = split.inequality_sides[k];
      shift_side[k] = -s.side * s.bound + lambda_side[k] / rho;
    }
    factor.Offset(p.q - sigma * x_center, &d);

    // The multiplier update is only sound at an (approximate) subproblem minimiser: when LM
    // runs out of iterations, continue it (up to kInnerRestarts times) before updating.
    constexpr int kInnerRestarts = 3;
    for (int attempt = 0; attempt <= kInnerRestarts; ++attempt) {
      ceres::Solve(ceres_options, &least_squares, &summary);
      if (summary.termination_type != ceres::NO_CONVERGENCE) break;
    }
    if (summary.termination_type == ceres::FAILURE ||
        summary.termination_type == ceres::USER_FAILURE) {
      solution.x = xv;
      solution.y = y;
      return finish(Status::kSolverError, "ceres: " + summary.message);
    }
    xv = Eigen::Map<const Eigen::VectorXd>(x.data(), n);

    // Multiplier updates (method of multipliers): λ ← λ + ρ·c for equalities,
    // λ ← max(0, λ + ρ·c) for the inequality sides c ≤ 0. Then y = λ for an equality row and
    // y = λ_upper − λ_lower for an inequality row (trajlab: Px + q + Aᵀy = 0).
    Ax = p.A * xv;
    y.setZero();
    for (int k = 0; k < num_eq; ++k) {
      const int row = split.equality_rows[k];
      lambda_eq[k] += rho * (Ax[row] - p.u[row]);
      y[row] = lambda_eq[k];
    }
    for (int k = 0; k < num_sides; ++k) {
      const QpInequalitySide& s = split.inequality_sides[k];
      lambda_side[k] = std::max(0.0, lambda_side[k] + rho * s.side * (Ax[s.row] - s.bound));
      y[s.row] += s.side * lambda_side[k];
    }

    if (ResidualsWithinTolerance(p, xv, y, settings)) {
      solution.x = xv;
      solution.y = y;
      return finish(Status::kSuccess, "");
    }
    const double violation = ComputeResiduals(p, xv, y).primal;
    const double eps = options_.certificate_tolerance;
    certificate_streak_infeasible =
        violation > settings.eps_abs && CertifiesPrimalInfeasibility(p, y - y_previous, eps)
            ? certificate_streak_infeasible + 1
            : 0;
    certificate_streak_unbounded =
        sigma > 0.0 && CertifiesUnboundedness(p, xv - x_previous, eps)
            ? certificate_streak_unbounded + 1
            : 0;
    // Two consecutive certificates: one can be a transient of the first outer iterations.
    if (certificate_streak_infeasible >= 2) {
      solution.x = xv;
      solution.y = y;
      return finish(Status::kInfeasible,
                    "ceres: the multiplier steps certify primal infeasibility");
    }
    if (certificate_streak_unbounded >= 2) {
      solution.x = xv;
      solution.y = y;
      return finish(Status::kUnbounded, "ceres: the iterate steps certify an unbounded objective");
    }
    if (violation > settings.eps_abs &&
        violation > options_.sufficient_decrease * previous_violation) {
      rho = std::min(rho * options_.penalty_growth, options_.max_penalty);
    }
    previous_violation = violation;
    x_previous = xv;
    y_previous = y;
    if (sigma > 0.0) x_center = xv;
  }
  solution.x = xv;
  solution.y = y;
  std::ostringstream os;
  os << "ceres: " << max_outer << " outer iterations without meeting the tolerances";
  return finish(Status::kIterationLimit, os.str());
}

}  // namespace

std::unique_ptr<QpSolver> MakeCeresSolver(const CeresOptions& options) {
  return std::make_unique<CeresQpSolver>(options);
}

}  // namespace trajlab
