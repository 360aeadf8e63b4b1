#include "solvers/qp/equality_projection.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/SparseCore>

#include "solvers/qp/quasidefinite_ldl.h"

namespace trajlab {

EqualityProjection ProjectOntoEqualityRows(const QpProblem& problem, Eigen::VectorXd* x) {
  EqualityProjection out;
  std::vector<int> rows;
  for (int i = 0; i < problem.num_constraints(); ++i) {
    if (problem.l[i] == problem.u[i]) rows.push_back(i);
  }
  if (rows.empty()) {
    out.message = "no equality rows";
    return out;
  }
  // A_E (equality rows only), row-major so that selecting rows is cheap.
  const Eigen::SparseMatrix<double, Eigen::RowMajor> a_rows(problem.A);
  Eigen::SparseMatrix<double, Eigen::RowMajor> a_e(static_cast<int>(rows.size()),
                                                   problem.num_variables());
  Eigen::VectorXd b(rows.size());
  {
    std::vector<Eigen::Triplet<double>> entries;
    for (std::size_t r = 0; r < rows.size(); ++r) {
      for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(a_rows, rows[r]); it;
           ++it) {
        entries.emplace_back(static_cast<int>(r), it.col(), it.value());
      }
      b[static_cast<Eigen::Index>(r)] = problem.u[rows[r]];
    }
    a_e.setFromTriplets(entries.begin(), entries.end());
  }
  // The Gram matrix A_E A_Eᵀ is positive definite exactly when the rows are independent: its
  // LDLᵀ (SuiteSparse, AMD ordering; upper triangle) then has only positive pivots.
  Eigen::SparseMatrix<double> gram = a_e * a_e.transpose();
  gram = gram.triangularView<Eigen::Upper>();
  gram.makeCompressed();
  Eigen::VectorXd residual = a_e * (*x) - b;
  out.residual_before = out.residual_after = residual.cwiseAbs().maxCoeff();
  QuasiDefiniteLdl ldl;
  std::string error;
  const int m = static_cast<int>(rows.size());
  const bool factored =
      ldl.Analyze(m, gram.outerIndexPtr(), gram.innerIndexPtr(), &error) &&
      ldl.Factorize(gram.valuePtr(), &error) && ldl.PositivePivots() == m &&
      ldl.MinPivotRatio() > 1e-12;  // a pivot zero up to rounding: dependent rows
  if (!factored) {
    out.message = "the equality rows are linearly dependent (A_E A_Eᵀ is singular)";
    return out;
  }
  auto solve = [&ldl](const Eigen::VectorXd& rhs) {
    Eigen::VectorXd z = rhs;
    ldl.Solve(z.data());
    return z;
  };
  Eigen::VectorXd projected = *x;
  for (int pass = 0; pass < 2; ++pass) {  // the second pass removes the first one's rounding
    projected -= a_e.transpose() * solve(residual);
    residual = a_e * projected - b;
  }
  const double after = residual.cwiseAbs().maxCoeff();
  if (!projected.allFinite() || !(after < out.residual_before)) {
    out.message = "the projection did not reduce the equality residual";
    return out;
  }
  out.applied = true;
  out.method = "euclidean";
  out.residual_after = after;
  out.step = (projected - *x).cwiseAbs().maxCoeff();
  *x = projected;
  return out;
}

namespace {

// max over the rows not in `skip` of their violation of [l, u] at A x.
double InequalityViolation(const QpProblem& problem, const Eigen::VectorXd& ax,
                           const std::vector<char>& skip) {
  double worst = 0.0;
  for (int i = 0; i < problem.num_constraints(); ++i) {
    if (skip[i]) continue;
    worst = std::max({worst, ax[i] - problem.u[i], problem.l[i] - ax[i]});
  }
  return worst;
}

}  // namespace

EqualityProjection ProjectOntoEqualityRows(const QpProblem& problem, Eigen::VectorXd* x,
                                           Eigen::VectorXd* y) {
  const int n = problem.num_variables();
  const int m = problem.num_constraints();
  if (y == nullptr || y->size() != m) return ProjectOntoEqualityRows(problem, x);
  const Eigen::VectorXd ax = problem.A * (*x);
  // S = E (equality rows, target −residual) then H (held rows, target 0).
  std::vector<int> rows;
  std::vector<double> targets;
  std::vector<char> is_equality(m, 0);
  double before = 0.0, b_norm = 0.0;
  for (int i = 0; i < m; ++i) {
    if (problem.l[i] != problem.u[i]) continue;
    is_equality[i] = 1;
    rows.push_back(i);
    targets.push_back(problem.u[i] - ax[i]);
    before = std::max(before, std::abs(ax[i] - problem.u[i]));
    b_norm = std::max(b_norm, std::abs(problem.u[i]));
  }
  if (rows.empty() || before == 0.0) return ProjectOntoEqualityRows(problem, x);
  for (int i = 0; i < m; ++i) {
    if (is_equality[i]) continue;
    // Active at the bound the multiplier's sign names (its distance to it no more than the
    // equality residual would move it, or rounding).
    const double multiplier = (*y)[i];
    if (multiplier == 0.0) continue;
    const double bound = multiplier > 0.0 ? problem.u[i] : problem.l[i];
    const double inside = multiplier > 0.0 ? bound - ax[i] : ax[i] - bound;  // < 0: beyond it
    if (inside <= std::max(before, 1e-12 * (1.0 + std::abs(bound)))) {
      rows.push_back(i);
      targets.push_back(0.0);
    }
  }
  const int k = static_cast<int>(rows.size());
  // K = [P + μI, A_Sᵀ; A_S, −δI], upper triangle in CSC: column j < n holds P's column j
  // (upper part, with the diagonal), column n + s holds row rows[s] of A and −δ.
  const double p_max = n > 0 ? problem.P.diagonal().cwiseAbs().maxCoeff() : 0.0;
  const double mu = 1e-9 * std::max(1.0, p_max);
  // δ only makes the system quasi-definite; far below the Schur complement's scale
  // (~σ(A_S)²/‖P + μI‖), and removed by the refinement against δ = 0 below.
  const double delta = 1e-6 / std::max(1.0, p_max + mu);
  const Eigen::SparseMatrix<double, Eigen::RowMajor> a_rows(problem.A);
  std::vector<Eigen::Triplet<double>> entries;
  for (int j = 0; j < problem.P.outerSize(); ++j) {
    for (SparseMatrix::InnerIterator it(problem.P, j); it; ++it) {
      if (it.row() <= j) entries.emplace_back(static_cast<int>(it.row()), j, it.value());
    }
    entries.emplace_back(j, j, mu);
  }
  for (int s = 0; s < k; ++s) {
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(a_rows, rows[s]); it;
         ++it) {
      entries.emplace_back(static_cast<int>(it.col()), n + s, it.value());
    }
    entries.emplace_back(n + s, n + s, -delta);
  }
  SparseMatrix kkt(n + k, n + k);
  kkt.setFromTriplets(entries.begin(), entries.end());  // duplicates (P's diagonal + μ) summed
  kkt.makeCompressed();
  QuasiDefiniteLdl ldl;
  std::string error;
  if (!ldl.Analyze(n + k, kkt.outerIndexPtr(), kkt.innerIndexPtr(), &error) ||
      !ldl.Factorize(kkt.valuePtr(), &error)) {
    return ProjectOntoEqualityRows(problem, x);
  }
  // Refinement t ← t + K_δ⁻¹(g − K₀t) against the δ = 0 system, g = (0, targets).
  Eigen::VectorXd t = Eigen::VectorXd::Zero(n + k);
  Eigen::VectorXd residual(n + k);
  const SparseMatrix p_full = problem.P.selfadjointView<Eigen::Upper>();
  for (int step = 0; step < 4; ++step) {
    residual.head(n) = -(p_full * t.head(n)) - mu * t.head(n);
    for (int s = 0; s < k; ++s) {
      double a_dx = 0.0;
      for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(a_rows, rows[s]); it;
           ++it) {
        residual[it.col()] -= it.value() * t[n + s];
        a_dx += it.value() * t[it.col()];
      }
      residual[n + s] = targets[s] - a_dx;
    }
    ldl.Solve(residual.data());
    t += residual;
  }
  const Eigen::VectorXd projected = *x + t.head(n);
  const Eigen::VectorXd ax_after = problem.A * projected;
  double after = 0.0;
  for (int i = 0; i < m; ++i) {
    if (is_equality[i]) after = std::max(after, std::abs(ax_after[i] - problem.u[i]));
  }
  const bool exact = projected.allFinite() && t.allFinite() && after <= 1e-10 * (1.0 + b_norm);
  if (!exact || InequalityViolation(problem, ax_after, is_equality) >
                    InequalityViolation(problem, ax, is_equality) + before) {
    return ProjectOntoEqualityRows(problem, x);
  }
  EqualityProjection out;
  out.applied = true;
  out.method = "objective_metric";
  out.residual_before = before;
  out.residual_after = after;
  out.step = t.head(n).cwiseAbs().maxCoeff();
  *x = projected;
  // (P + μI)Δx + A_Sᵀλ = 0, so with y_S + λ the residual Px + q + Aᵀy moves by −μΔx only.
  for (int s = 0; s < k; ++s) (*y)[rows[s]] += t[n + s];
  return out;
}

}  // namespace trajlab
