#include "solvers/qp/qp_solver.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <sstream>

#include "core/stopwatch.h"
#include "solvers/qp/internal/vector_norms.h"
#include "solvers/qp/convexity_check.h"

namespace trajlab {

namespace {

using qp_internal::InfNorm;

// The residuals and the magnitudes their tolerances scale with, from one pass of products.
struct Evaluation {
  QpResiduals residuals;
  double primal_scale = 0.0;  // max(‖Ax‖∞, ‖Π(Ax)‖∞), Π = projection onto [l, u]
  double dual_scale = 0.0;    // max(‖Px‖∞, ‖Aᵀy‖∞, ‖q‖∞)
  double gap_scale = 0.0;     // max(|xᵀPx|, |qᵀx|, |uᵀy⁺ + lᵀy⁻|)
};

Evaluation Evaluate(const QpProblem& p, const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
  Evaluation e;
  QpResiduals& r = e.residuals;
  if (x.size() != p.num_variables()) {
    r.primal = r.dual = r.gap = r.objective = INFINITY;
    e.primal_scale = e.dual_scale = e.gap_scale = INFINITY;
    return e;
  }
  const Eigen::VectorXd Px = p.MultiplyP(x);
  const Eigen::VectorXd Ax = p.A * x;
  r.objective = 0.5 * x.dot(Px) + p.q.dot(x) + p.c;
  double primal = 0.0;
  for (Eigen::Index i = 0; i < Ax.size(); ++i) {
    primal = std::max(primal, std::max(Ax[i] - p.u[i], p.l[i] - Ax[i]));
    const double projected = std::min(std::max(Ax[i], p.l[i]), p.u[i]);
    e.primal_scale = std::max(e.primal_scale, std::max(std::abs(Ax[i]), std::abs(projected)));
  }
  r.primal = primal;
  e.dual_scale = std::max(InfNorm(Px), InfNorm(p.q));
  const bool have_y = y.size() == p.num_constraints();
  Eigen::VectorXd stationarity = Px + p.q;
  if (have_y && y.size() > 0) {
    const Eigen::VectorXd Aty = p.A.transpose() * y;
    stationarity += Aty;
    e.dual_scale = std::max(e.dual_scale, InfNorm(Aty));
  }
  r.dual = have_y ? InfNorm(stationarity) : INFINITY;
  if (have_y) {
    double support = 0.0;  // uᵀy⁺ + lᵀy⁻ with 0·∞ = 0
    for (Eigen::Index i = 0; i < y.size(); ++i) {
      if (y[i] > 0.0) support += std::isinf(p.u[i]) ? INFINITY : p.u[i] * y[i];
      if (y[i] < 0.0) support += std::isinf(p.l[i]) ? INFINITY : p.l[i] * y[i];
    }
    const double xPx = x.dot(Px);
    const double qx = p.q.dot(x);
    r.gap = std::abs(xPx + qx + support);
    e.gap_scale = std::max({std::abs(xPx), std::abs(qx), std::abs(support)});
  } else {
    r.gap = INFINITY;
  }
  if (std::isnan(r.gap)) r.gap = INFINITY;
  return e;
}

// OSQP's scaled criteria: r_p ≤ eps_abs + eps_rel·max(‖Ax‖, ‖z‖) with z = Π(Ax), and
// r_d ≤ eps_abs + eps_rel·max(‖Px‖, ‖Aᵀy‖, ‖q‖). With duals also the gap, as in OSQP 1.0 and
// qpbenchmark: small r_p and r_d alone still allow an objective far from the optimum when
// the objective is small against ‖Px‖∞, ‖q‖∞ (issue 15).
double PrimalTolerance(const Evaluation& e, const QpSettings& s) {
  return s.eps_abs + s.eps_rel * e.primal_scale;
}
double DualTolerance(const Evaluation& e, const QpSettings& s) {
  return s.eps_abs + s.eps_rel * e.dual_scale;
}
// gap ≤ eps_abs + eps_rel·max(|xᵀPx|, |qᵀx|, |uᵀy⁺ + lᵀy⁻|): the terms whose cancellation
// the gap measures, so the test is relative to the objective's own magnitude.
double GapTolerance(const Evaluation& e, const QpSettings& s) {
  return s.eps_abs + s.eps_rel * e.gap_scale;
}

bool WithinTolerance(const Evaluation& e, const QpSettings& s, bool check_dual) {
  const QpResiduals& r = e.residuals;
  if (!(r.primal <= PrimalTolerance(e, s))) return false;
  return !check_dual || (r.dual <= DualTolerance(e, s) && r.gap <= GapTolerance(e, s));
}

}  // namespace

double MaxAbsEntry(const SparseMatrix& matrix) {
  double largest = 0.0;
  for (int col = 0; col < matrix.outerSize(); ++col) {  // compressed or not
    for (SparseMatrix::InnerIterator it(matrix, col); it; ++it) {
      largest = std::max(largest, std::abs(it.value()));
    }
  }
  return largest;
}

QpResiduals ComputeResiduals(const QpProblem& p, const Eigen::VectorXd& x,
                             const Eigen::VectorXd& y) {
  return Evaluate(p, x, y).residuals;
}

bool ResidualsWithinTolerance(const QpProblem& p, const Eigen::VectorXd& x,
                              const Eigen::VectorXd& y, const QpSettings& s, bool check_dual) {
  return WithinTolerance(Evaluate(p, x, y), s, check_dual);
}

QpSolution QpSolver::Solve(const QpProblem& problem, const QpSettings& settings) const {
  Stopwatch watch;
  QpSolution solution;
  solution.backend = name();
  auto finish = [&](Status status, const std::string& message) {
    solution.status = status;
    solution.message = message;
    solution.solve_time_s = watch.Seconds();
    return solution;
  };
  std::string why;
  if (!settings.IsValid(&why)) return finish(Status::kInvalidInput, "QP settings: " + why);
  why = ValidateQpProblem(problem);
  if (!why.empty()) return finish(Status::kInvalidInput, "QP problem: " + why);
  // Every backend assumes a convex QP; P is symmetric here, so its upper triangle is P.
  if (!IsPositiveSemidefinite(problem.P, &why)) {
    return finish(Status::kInvalidInput, "P is not positive semidefinite: " + why);
  }
  if (settings.warm_start) {
    if (settings.x0.size() != 0 && settings.x0.size() != problem.num_variables()) {
      return finish(Status::kInvalidInput, "warm start x0 has the wrong size");
    }
    if (settings.y0.size() != 0 && settings.y0.size() != problem.num_constraints()) {
      return finish(Status::kInvalidInput, "warm start y0 has the wrong size");
    }
  }

  const QpCapabilities caps = capabilities();
  int equalities = 0;
  int inequalities = 0;
  for (int i = 0; i < problem.num_constraints(); ++i) {
    if (problem.l[i] == problem.u[i]) {
      ++equalities;
    } else if (std::isfinite(problem.l[i]) || std::isfinite(problem.u[i])) {
      ++inequalities;
    }
  }
  if (equalities > 0 && !caps.equality_constraints) {
    return finish(Status::kUnsupported, name() + " does not handle equality constraints");
  }
  if (inequalities > 0 && !caps.inequality_constraints) {
    std::ostringstream os;
    os << name() << " handles equality constraints only, but the problem has " << inequalities
       << " inequality rows";
    return finish(Status::kUnsupported, os.str());
  }
  if (caps.max_variables > 0 && problem.num_variables() > caps.max_variables) {
    std::ostringstream os;
    os << name() << " is limited to " << caps.max_variables << " variables, the problem has "
       << problem.num_variables();
    return finish(Status::kUnsupported, os.str());
  }

  // Backends see P as its upper triangle; copy the problem only when P has lower entries.
  QpProblem upper_copy;
  const bool already_upper = IsUpperTriangular(problem.P);
  if (!already_upper) {
    upper_copy = problem;
    upper_copy.P = UpperTriangle(problem.P);
  }
  const QpProblem& normalized = already_upper ? problem : upper_copy;
  // The caller's deadline becomes (a tighter) time_limit of this solve.
  QpSettings limited;
  const bool deadline_binds =
      settings.deadline.has_limit() &&
      (settings.time_limit <= 0.0 || settings.deadline.Remaining() < settings.time_limit);
  if (deadline_binds) {
    const double remaining = settings.deadline.Remaining();
    if (remaining <= 0.0) {
      std::ostringstream os;
      os << name() << ": the deadline of " << settings.deadline.limit_s()
         << " s had passed before the solve";
      return finish(Status::kTimeLimit, os.str());
    }
    limited = settings;
    limited.time_limit = remaining;
  }
  const QpSettings& effective = deadline_binds ? limited : settings;
  try {
    solution = DoSolve(normalized, effective);
  } catch (const std::exception& e) {
    solution = QpSolution{};
    solution.backend = name();
    return finish(Status::kSolverError, std::string(name()) + " threw: " + e.what());
  }
  solution.backend = name();
  if (solution.x.size() == problem.num_variables()) {
    const Evaluation evaluation = Evaluate(normalized, solution.x, solution.y);
    solution.residuals = evaluation.residuals;
    solution.objective = solution.residuals.objective;
    const bool check_dual = caps.duals || solution.y.size() > 0;
    if (solution.status == Status::kSuccess &&
        !WithinTolerance(evaluation, settings, check_dual)) {
      const QpResiduals& r = solution.residuals;
      std::ostringstream os;
      os << name() << " reported success but trajlab's ";
      if (r.primal <= PrimalTolerance(evaluation, settings) &&
          (!check_dual || r.dual <= DualTolerance(evaluation, settings))) {
        os << "duality gap " << r.gap << " exceeds its tolerance "
           << GapTolerance(evaluation, settings) << " (r_p = " << r.primal
           << ", r_d = " << r.dual << ")";
      } else {
        os << "residuals are r_p = " << r.primal << ", r_d = " << r.dual;
        if (check_dual) os << ", gap = " << r.gap;
      }
      solution.status = Status::kApproximate;
      solution.message = os.str();
    }
  } else if (solution.status == Status::kSuccess) {
    solution.status = Status::kSolverError;
    solution.message = name() + " reported success without a solution vector";
  }
  solution.solve_time_s = watch.Seconds();
  return solution;
}

}  // namespace trajlab
