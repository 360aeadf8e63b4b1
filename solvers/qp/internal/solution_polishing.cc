#include "solvers/qp/internal/solution_polishing.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "solvers/qp/internal/folded_kkt_system.h"
#include "solvers/qp/internal/vector_norms.h"
#include "solvers/qp/quasidefinite_ldl.h"

namespace trajlab {
namespace qp_internal {
namespace {

using Eigen::VectorXd;

// The constraint part of the refinement residual g − K·t for K = [H, A_Sᵀ; A_S, 0]:
// residual[0, n) −= A_Sᵀ·t_y (its first block must already hold g_x − H·t_x) and
// residual[n + s] = targets[s] − (A_S·t_x)_s. A_S = the rows `rows` of A, given by rows.
void SubtractConstraintTerms(const Csc& a_rows, const std::vector<int>& rows, int n,
                             const VectorXd& t, const double* targets, VectorXd* residual) {
  for (std::size_t s = 0; s < rows.size(); ++s) {
    const int row = rows[s];
    double a_x = 0.0;
    for (int p = a_rows.colptr[row]; p < a_rows.colptr[row + 1]; ++p) {
      (*residual)[a_rows.rowind[p]] -= a_rows.values[p] * t[n + s];
      a_x += a_rows.values[p] * t[a_rows.rowind[p]];
    }
    (*residual)[n + s] = targets[s] - a_x;
  }
}

}  // namespace

SolutionPolisher::SolutionPolisher(const ScaledQp& qp, const QpSettings& settings,
                                   const PolishOptions& options, const VectorXd& x,
                                   const VectorXd& z, const VectorXd& y)
    : problem_(qp.problem),
      p_(qp.p),
      a_(qp.a),
      a_rows_(qp.a_rows),
      q_(qp.q),
      l_(qp.l),
      u_(qp.u),
      d_(qp.d),
      e_(qp.e),
      e_inv_(qp.e_inv),
      cost_scale_(qp.cost_scale),
      equality_(qp.equality),
      settings_(settings),
      options_(options),
      x_(x),
      z_(z),
      y_(y),
      n_(p_.cols),
      m_(a_.rows) {}

void SolutionPolisher::Unscale(const VectorXd& xs, const VectorXd& ys, VectorXd* x,
                               VectorXd* y) const {
  *x = xs.cwiseProduct(d_);
  *y = ys.cwiseProduct(e_) / cost_scale_;
}

// Solution polishing (paper §4.1): guess the active set from (z, y), solve the equality-
// constrained QP on it through the regularised KKT system [P + δI, A_Sᵀ; A_S, −δI] with
// iterative refinement against the unregularised one (PolishSolve), and keep the result only
// when it is at least as good as the ADMM solution and its multipliers have the right signs.
// At moderate accuracy the guess misses weakly active rows (on the 100-segment corridor QP at
// 1e-4 it finds 2 of them, and the polished point leaves the corridor by metres), so the guess
// is corrected like an active-set method: rows the polished point violates join the set at
// the violated bound, rows whose multiplier has the wrong sign leave it, and the equality QP
// is solved again, at most polish_max_corrections times.
bool SolutionPolisher::Polish(QpSolution* solution, std::string* outcome) {
  // state: 0 inactive, −1 at l, +1 at u; equality rows are always active.
  std::vector<int> state(m_, 0);
  for (int i = 0; i < m_; ++i) {
    if (equality_[i]) continue;
    if (z_[i] - l_[i] < -y_[i]) state[i] = -1;
    else if (u_[i] - z_[i] < y_[i]) state[i] = +1;
  }
  // Thresholds in the scaled problem: a violation (or a wrong-sign multiplier) smaller than
  // the acceptance tolerance is no reason to change the set.
  const double sign_tolerance =
      settings_.eps_abs + settings_.eps_rel * std::max(InfNorm(solution->y), InfNorm(problem_.q));
  VectorXd xs(n_), ys(m_), ax(m_);
  std::vector<int> active;
  std::string error;
  int rounds = 0;
  for (;; ++rounds) {
    active.clear();
    for (int i = 0; i < m_; ++i) {
      if (equality_[i] || state[i] != 0) active.push_back(i);
    }
    if (!PolishSolve(active, state, &xs, &ys, &error)) {
      *outcome = "rejected: " + error;
      return false;
    }
    if (rounds == options_.max_corrections) break;
    Multiply(a_, xs.data(), ax.data());
    bool changed = false;
    for (int i = 0; i < m_; ++i) {
      if (equality_[i]) continue;
      const double unscale = e_inv_[i];
      if (state[i] == 0) {
        if (unscale * (l_[i] - ax[i]) > settings_.eps_abs) state[i] = -1, changed = true;
        else if (unscale * (ax[i] - u_[i]) > settings_.eps_abs) state[i] = +1, changed = true;
      } else {
        const double multiplier = ys[i] * e_[i] / cost_scale_;  // unscaled y
        if ((state[i] < 0 && multiplier > sign_tolerance) ||
            (state[i] > 0 && multiplier < -sign_tolerance)) {
          state[i] = 0;
          changed = true;
        }
      }
    }
    if (!changed) break;
  }

  VectorXd x, y;
  Unscale(xs, ys, &x, &y);
  const QpResiduals before = ComputeResiduals(problem_, solution->x, solution->y);
  const QpResiduals after = ComputeResiduals(problem_, x, y);
  std::ostringstream os;
  os << "r_p " << before.primal << " -> " << after.primal << ", r_d " << before.dual << " -> "
     << after.dual << " (" << active.size() << " active rows, " << rounds
     << " active-set corrections)";
  // A multiplier of the wrong sign means the active set is still wrong: the point would be
  // feasible and stationary for the equality QP, but not optimal for the inequality QP.
  for (int i : active) {
    if (equality_[i]) continue;
    if ((state[i] < 0 && y[i] > sign_tolerance) || (state[i] > 0 && y[i] < -sign_tolerance)) {
      std::ostringstream why;
      why << "rejected: multiplier " << y[i] << " of row " << i
          << " has the wrong sign for its active bound; " << os.str();
      *outcome = why.str();
      return false;
    }
  }
  constexpr double kFloor = 1e-10;  // below this, residuals are all equally good
  if (!(after.primal <= std::max(before.primal, kFloor) &&
        after.dual <= std::max(before.dual, kFloor)) ||
      !ResidualsWithinTolerance(problem_, x, y, settings_)) {
    *outcome = "rejected: " + os.str();
    return false;
  }
  *outcome = "accepted: " + os.str();
  solution->x = std::move(x);
  solution->y = std::move(y);
  return true;
}

void SolutionPolisher::RefineKktSolution(const std::vector<int>& rows, const VectorXd& g_x,
                                         const double* targets, double proximal,
                                         QuasiDefiniteLdl* ldl, VectorXd* t) const {
  VectorXd residual(t->size());
  VectorXd px(n_);
  for (int step = 0; step <= options_.refine_iter; ++step) {
    MultiplySymmetricUpper(p_, t->data(), px.data());
    residual.head(n_) = g_x - px - proximal * t->head(n_);
    SubtractConstraintTerms(a_rows_, rows, n_, *t, targets, &residual);
    ldl->Solve(residual.data());
    *t += residual;
  }
}

// Fallback when polishing is rejected: the closest point to the ADMM solution (scaled
// variables, Euclidean metric) on which every equality row holds exactly,
//   min ½‖x̄ − x̄ₐ‖²  s.t.  Ā_E x̄ = b̄_E   via   [I, Ā_Eᵀ; Ā_E, −δI] and refinement against δ = 0.
// The step is of the size of the equality residual, so the other rows and r_d move by as
// little; it is kept only when the point still passes the acceptance test. Degenerate QPs
// need it: on the corridor QP the optimum lies on a nearly flat face (snap cost), the
// equality QP of any guessed active set is far away, and without it continuity would hold
// only to the ADMM tolerance.
bool SolutionPolisher::RestoreEqualities(QpSolution* solution, std::string* report) {
  std::vector<int> rows;
  for (int i = 0; i < m_; ++i) {
    if (equality_[i]) rows.push_back(i);
  }
  const int k = static_cast<int>(rows.size());
  auto equality_violation = [&](const VectorXd& x) {
    const VectorXd ax = problem_.A * x;
    double worst = 0.0;
    for (int i : rows) worst = std::max(worst, std::abs(ax[i] - problem_.l[i]));
    return worst;
  };
  const double before = equality_violation(solution->x);
  if (k == 0 || before == 0.0) return false;
  // Scaled problem: min ½x̄ᵀP̄x̄ + (q̄ + Ā_Iᵀȳ_I)ᵀx̄ + ½‖x̄ − x̄ₐ‖² s.t. Ā_E x̄ = b̄_E, the other
  // rows' multipliers ȳ_I held at their ADMM values. Its stationarity leaves
  // P̄x̄ + q̄ + Āᵀȳ = x̄ₐ − x̄ (the step), so r_d moves by no more than the step.
  std::vector<int> unused;
  const double delta = options_.delta;
  const Csc kkt = BuildKkt(p_, a_rows_, rows, 1.0, std::vector<double>(k, delta), &unused);
  QuasiDefiniteLdl ldl;
  std::string error;
  if (!ldl.Analyze(kkt.cols, kkt.colptr.data(), kkt.rowind.data(), &error) ||
      !ldl.Factorize(kkt.values.data(), &error)) {
    *report = "equality projection failed: " + error;
    return false;
  }
  const VectorXd& anchor = x_;
  std::vector<double> targets(k);
  for (int s = 0; s < k; ++s) targets[s] = l_[rows[s]];
  VectorXd y_other = y_;
  for (int i : rows) y_other[i] = 0.0;
  VectorXd g_x(n_);
  MultiplyTransposed(a_, y_other.data(), g_x.data());
  g_x = anchor - q_ - g_x;
  VectorXd t = VectorXd::Zero(n_ + k);
  t.head(n_) = anchor;
  for (int s = 0; s < k; ++s) t[n_ + s] = y_[rows[s]];
  RefineKktSolution(rows, g_x, targets.data(), /*proximal=*/1.0, &ldl, &t);
  VectorXd ys = y_other;
  for (int s = 0; s < k; ++s) ys[rows[s]] = t[n_ + s];
  VectorXd x, y;
  Unscale(t.head(n_), ys, &x, &y);
  const double after = equality_violation(x);
  std::ostringstream os;
  os << "max equality-row violation " << before << " -> " << after;
  if (!(after < before) || !ResidualsWithinTolerance(problem_, x, y, settings_)) {
    *report = "equality projection rejected: " + os.str();
    return false;
  }
  *report = "equality rows projected: " + os.str();
  solution->x = std::move(x);
  solution->y = std::move(y);
  return true;
}

// One polishing solve on the rows `active` (scaled problem), each at the bound its state
// names (equality rows at l = u): g = (−q̄, b_S), iterative refinement t ← t + K_δ⁻¹(g − K t)
// against the exact K, started from the ADMM point (x̄, ȳ_S). Each step is then a proximal-
// point step, so directions the active set leaves undetermined (singular P, degenerate
// vertices) stay at the ADMM values instead of being pulled to 0 by the regularisation.
bool SolutionPolisher::PolishSolve(const std::vector<int>& active,
                                   const std::vector<int>& state, VectorXd* xs, VectorXd* ys,
                                   std::string* error) {
  const int k = static_cast<int>(active.size());
  const double delta = options_.delta;
  std::vector<int> unused;
  const Csc kkt = BuildKkt(p_, a_rows_, active, delta, std::vector<double>(k, delta), &unused);
  QuasiDefiniteLdl ldl;
  if (!ldl.Analyze(kkt.cols, kkt.colptr.data(), kkt.rowind.data(), error) ||
      !ldl.Factorize(kkt.values.data(), error)) {
    return false;
  }
  VectorXd g(n_ + k);
  for (int j = 0; j < n_; ++j) g[j] = -q_[j];
  for (int s = 0; s < k; ++s) {
    const int i = active[s];
    g[n_ + s] = state[i] > 0 ? u_[i] : l_[i];
  }
  VectorXd t(n_ + k);
  t.head(n_) = x_;
  for (int s = 0; s < k; ++s) t[n_ + s] = y_[active[s]];
  RefineKktSolution(active, g.head(n_), g.data() + n_, /*proximal=*/0.0, &ldl, &t);
  *xs = t.head(n_);
  ys->setZero(m_);
  for (int s = 0; s < k; ++s) (*ys)[active[s]] = t[n_ + s];
  return true;
}

}  // namespace qp_internal
}  // namespace trajlab
