#include "solvers/qp/ipm_solver.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "core/stopwatch.h"
#include "solvers/qp/internal/certificates.h"
#include "solvers/qp/internal/folded_kkt_system.h"
#include "solvers/qp/internal/sparse_kernels.h"
#include "solvers/qp/internal/vector_norms.h"
#include "solvers/qp/quasidefinite_ldl.h"

namespace trajlab {

QpCapabilities IpmSolver::capabilities() const {
  QpCapabilities caps;
  caps.equality_constraints = true;
  caps.inequality_constraints = true;
  caps.sparse = true;
  caps.max_variables = 0;
  caps.warm_start = false;
  caps.duals = true;
  caps.thread_safe = true;
  return caps;
}

namespace {

using Eigen::VectorXd;
using qp_internal::InfNorm;

// Refinement stops once the residual of the unregularised system is this small relative to
// its right-hand side.
constexpr double kRefinementTolerance = 1e-13;
// An iterate whose merit max(r_p, r_d, complementarity) exceeds the best one by this factor
// means the end game broke down; an acceptable earlier point is then returned.
constexpr double kBreakdownGrowth = 10.0;
// The floor of δ_x on problems with a tiny curvature (PrimalRegularization).
constexpr double kMinPrimalRegularization = 1e-9;

// One Solve() call: the scaled kept rows, the fixed-pattern KKT system and the iterates.
class IpmRun {
 public:
  IpmRun(const QpProblem& problem, const QpSettings& settings, const IpmOptions& options)
      : problem_(problem), settings_(settings), options_(options) {}

  QpSolution Run();

 private:
  bool Setup(std::string* error);
  // Newton system values for the current iterate: (1,1) = P + δ_x I, rows −D.
  bool Factorize(std::string* error);
  // Solves K [dx; dy] = rhs in place, refined against the unregularised matrix.
  void SolveRefined(VectorXd* rhs);
  // Direction for the complementarity targets c_l = s_l λ_l − target_l (likewise u).
  void Direction(const VectorXd& c_l, const VectorXd& c_u);
  // Largest α ≤ 1 keeping v + α dv nonnegative on every finite side: the primal step with
  // (s, ds), the dual one with (λ, dλ).
  double MaxStep(const VectorXd& v_lo, const VectorXd& dv_lo, const VectorXd& v_hi,
                 const VectorXd& dv_hi) const;
  double MaxPrimalStep() const { return MaxStep(s_lo_, ds_lo_, s_hi_, ds_hi_); }
  double MaxDualStep() const { return MaxStep(z_lo_, dz_lo_, z_hi_, dz_hi_); }
  // Mehrotra's starting-point shift (Nocedal & Wright §16.6): after the affine direction of
  // the initial point, x += dx, y += dy on equality rows, and every slack and inequality
  // multiplier v becomes max(1, |v + dv|).
  void ShiftStart();
  // δ_x = primal_regularization × min(1, max|Pᵢⱼ|), at least kMinPrimalRegularization: large
  // enough to keep the pivots of variables without curvature (LP parts) away from rounding,
  // small against a problem's own small curvature, which two refinement steps must still
  // correct.
  double PrimalRegularization() const;
  void FullMultipliers(const VectorXd& y_rows, VectorXd* y) const;
  bool PrimalInfeasible();
  bool DualInfeasible();
  QpSolution Finish(Status status, const std::string& message);

  const QpProblem& problem_;
  const QpSettings& settings_;
  const IpmOptions& options_;
  Stopwatch watch_;

  int n_ = 0;
  int k_ = 0;                     // kept (not free) rows
  std::vector<int> rows_;         // kept row t -> row of A
  VectorXd scale_;                // E: row t of A is scaled by scale_[t]
  SparseMatrix a_;                // E·A restricted to the kept rows (k × n)
  SparseMatrix at_;               // its transpose (column t = row t), compressed
  VectorXd lo_, hi_;              // scaled bounds (±inf kept)
  std::vector<char> has_lo_, has_hi_, equality_;
  int sides_ = 0;                 // finite inequality sides (complementarity pairs)

  // The Newton system [P + Σ_folded W_t A_tᵀA_t + δI, A_Kᵀ; A_K, −D] (folded_kkt_system.h):
  // equality rows and the inequality rows that do not fold (solvers/qp/row_folding.h) stay;
  // system_index()[t] = n + position, or −1 for a folded row, whose W_t·A_tᵀA_t goes into the
  // (1,1) block instead.
  qp_internal::FoldedKktSystem kkt_;
  QuasiDefiniteLdl ldl_;
  VectorXd d_true_;               // D without regularisation (0 on equality rows)

  // Iterates (scaled rows) and residuals.
  VectorXd x_, y_, s_lo_, s_hi_, z_lo_, z_hi_;
  VectorXd w_, px_, aty_, r_d_, r_lo_, r_hi_, r_eq_, weight_;
  // Direction and work buffers.
  double p_max_ = 0.0;  // max |Pᵢⱼ|: the scale a recession direction's flatness is judged on
  VectorXd dx_, dy_, ds_lo_, ds_hi_, dz_lo_, dz_hi_, rhs_, rhs_copy_, work_, adx_, c_lo_, c_hi_,
      row_work_;
  // The last iterate that passed the residual test with complementarity within the residual
  // tolerance (but not yet gap_factor times it).
  VectorXd acceptable_x_, acceptable_y_;
  bool have_acceptable_ = false;
  int iterations_ = 0;
};

bool IpmRun::Setup(std::string* error) {
  n_ = problem_.num_variables();
  const int m = problem_.num_constraints();
  const double inf = options_.infinity;
  // Row norms of A.
  VectorXd row_norm = VectorXd::Zero(m);
  for (int col = 0; col < problem_.A.outerSize(); ++col) {
    for (SparseMatrix::InnerIterator it(problem_.A, col); it; ++it) {
      row_norm[it.row()] = std::max(row_norm[it.row()], std::abs(it.value()));
    }
  }
  std::vector<int> kept_of_row(m, -1);
  for (int i = 0; i < m; ++i) {
    const bool lo = problem_.l[i] > -inf;
    const bool hi = problem_.u[i] < inf;
    if (!lo && !hi) continue;
    if (row_norm[i] == 0.0) {
      // 0 ∈ [l, u] or the problem is infeasible; either way the row has no variable.
      if ((lo && problem_.l[i] > 0.0) || (hi && problem_.u[i] < 0.0)) {
        std::ostringstream os;
        os << "row " << i << " has no coefficients but excludes 0";
        *error = os.str();
        return false;
      }
      continue;
    }
    kept_of_row[i] = static_cast<int>(rows_.size());
    rows_.push_back(i);
  }
  k_ = static_cast<int>(rows_.size());
  scale_.resize(k_);
  lo_.resize(k_);
  hi_.resize(k_);
  has_lo_.assign(k_, 0);
  has_hi_.assign(k_, 0);
  equality_.assign(k_, 0);
  for (int t = 0; t < k_; ++t) {
    const int i = rows_[t];
    scale_[t] = 1.0 / row_norm[i];
    const bool lo = problem_.l[i] > -inf;
    const bool hi = problem_.u[i] < inf;
    lo_[t] = lo ? problem_.l[i] * scale_[t] : -INFINITY;
    hi_[t] = hi ? problem_.u[i] * scale_[t] : INFINITY;
    if (lo && hi && problem_.l[i] == problem_.u[i]) {
      equality_[t] = 1;
    } else {
      has_lo_[t] = lo;
      has_hi_[t] = hi;
      sides_ += (lo ? 1 : 0) + (hi ? 1 : 0);
    }
  }
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(problem_.A.nonZeros());
  for (int col = 0; col < problem_.A.outerSize(); ++col) {
    for (SparseMatrix::InnerIterator it(problem_.A, col); it; ++it) {
      const int t = kept_of_row[it.row()];
      if (t >= 0) entries.emplace_back(t, col, it.value() * scale_[t]);
    }
  }
  a_.resize(k_, n_);
  a_.setFromTriplets(entries.begin(), entries.end());
  at_ = a_.transpose();
  at_.makeCompressed();  // column t = row t of A

  // Which inequality rows fold into the (1,1) block (no fill: their columns pairwise in P).
  p_max_ = MaxAbsEntry(problem_.P);
  std::vector<char> foldable(k_, 0);
  for (int t = 0; t < k_; ++t) foldable[t] = !equality_[t];
  kkt_.Build(qp_internal::ToCsc(problem_.P), qp_internal::ToCsc(at_), foldable, 0.0);
  const int size = kkt_.size();
  const qp_internal::Csc& kkt = kkt_.matrix();
  if (!ldl_.Analyze(size, kkt.colptr.data(), kkt.rowind.data(), error)) return false;

  // Starting point: x = 0, slacks at least 1 away from their bounds, unit multipliers;
  // ShiftStart moves it after the first factorisation.
  x_ = VectorXd::Zero(n_);
  y_ = VectorXd::Zero(k_);
  s_lo_ = VectorXd::Ones(k_);
  s_hi_ = VectorXd::Ones(k_);
  z_lo_ = VectorXd::Zero(k_);
  z_hi_ = VectorXd::Zero(k_);
  for (int t = 0; t < k_; ++t) {
    if (has_lo_[t]) s_lo_[t] = std::max(1.0, -lo_[t]), z_lo_[t] = 1.0;
    if (has_hi_[t]) s_hi_[t] = std::max(1.0, hi_[t]), z_hi_[t] = 1.0;
    y_[t] = z_hi_[t] - z_lo_[t];
  }
  for (VectorXd* v : {&w_, &r_lo_, &r_hi_, &r_eq_, &weight_, &d_true_, &dy_, &ds_lo_, &ds_hi_,
                      &dz_lo_, &dz_hi_, &adx_, &c_lo_, &c_hi_}) {
    v->setZero(k_);
  }
  for (VectorXd* v : {&px_, &aty_, &r_d_, &dx_}) v->setZero(n_);
  rhs_.setZero(size);
  rhs_copy_.setZero(size);
  work_.setZero(size);
  row_work_.setZero(k_);
  return true;
}

bool IpmRun::Factorize(std::string* error) {
  // First with the exact D = 1/W. A zero pivot (rows dependent at an almost active set,
  // typical of infeasible problems) is retried with D kept ≥ δ_y, then with 100× both
  // regularisations, then relative to the block's diagonal; the refinement always works
  // against the exact D.
  for (int t = 0; t < k_; ++t) {
    if (equality_[t]) {
      d_true_[t] = 0.0;
      continue;
    }
    double w = 0.0;
    if (has_lo_[t]) w += z_lo_[t] / s_lo_[t];
    if (has_hi_[t]) w += z_hi_[t] / s_hi_[t];
    weight_[t] = w;
    d_true_[t] = 1.0 / w;
  }
  double regularization_x = PrimalRegularization();
  double floor_y = 0.0;
  for (int attempt = 0;; ++attempt) {
    kkt_.AssembleFolded(weight_.data());
    double* values = kkt_.values();
    double largest = 0.0;  // of the (1,1) block's diagonal
    for (int j = 0; j < n_; ++j) {
      largest = std::max(largest, std::abs(values[kkt_.DiagonalPosition(j)]));
      values[kkt_.DiagonalPosition(j)] += regularization_x;
    }
    for (int t = 0; t < k_; ++t) {
      const int index = kkt_.system_index()[t];
      if (index < 0) continue;
      const double d = equality_[t] ? options_.dual_regularization : d_true_[t];
      values[kkt_.DiagonalPosition(index)] = -std::max(d, floor_y);
    }
    if (ldl_.Factorize(values, error)) return true;
    if (attempt == 3) return false;
    if (attempt == 0) {
      floor_y = options_.dual_regularization;
    } else if (attempt == 1) {
      regularization_x *= 100.0;
      floor_y *= 100.0;
    } else {
      // Diverging multipliers (an infeasible problem) make W huge: regularise relative to the
      // block's own magnitude, which an absolute δ no longer reaches in double precision.
      regularization_x = std::max(regularization_x, 1e-10 * largest);
      floor_y = std::max(floor_y, 1e-10);
    }
  }
}

void IpmRun::SolveRefined(VectorXd* rhs) {
  VectorXd& b = rhs_copy_;
  b = *rhs;
  ldl_.Solve(rhs->data());
  for (int step = 0; step < options_.refinement_steps; ++step) {
    // work = b − K_true·z, K_true = [P + A_Fᵀ W A_F, A_Kᵀ; A_K, −D_true] (no δ).
    const auto zx = rhs->head(n_);
    row_work_.noalias() = a_ * zx;
    for (int t = 0; t < k_; ++t) {
      const int index = kkt_.system_index()[t];
      if (index < 0) {
        row_work_[t] *= weight_[t];  // folded: W_t·A_t z_x
      } else {
        work_[index] = row_work_[t] - d_true_[t] * (*rhs)[index];
        row_work_[t] = (*rhs)[index];  // kept: its multiplier
      }
    }
    work_.head(n_).noalias() = problem_.P.selfadjointView<Eigen::Upper>() * zx;
    work_.head(n_).noalias() += at_ * row_work_;
    work_ = b - work_;
    // Already exact to working precision: the regularisation did not matter here.
    if (InfNorm(work_) <= kRefinementTolerance * std::max(InfNorm(b), 1e-300)) break;
    ldl_.Solve(work_.data());
    *rhs += work_;
  }
}

void IpmRun::Direction(const VectorXd& c_lo, const VectorXd& c_hi) {
  // dy = g + W·A dx on inequality rows: a kept row's equation is A dx − W⁻¹dy = −g/W; a folded
  // one moves Aᵀ(g + W A dx) into the first block, i.e. −A_tᵀg_t onto its right-hand side.
  row_work_.setZero();
  for (int t = 0; t < k_; ++t) {
    const int index = kkt_.system_index()[t];
    if (equality_[t]) {
      rhs_[index] = -r_eq_[t];
      continue;
    }
    double g = 0.0;
    if (has_lo_[t]) g += (c_lo[t] + z_lo_[t] * r_lo_[t]) / s_lo_[t];
    if (has_hi_[t]) g += (-c_hi[t] + z_hi_[t] * r_hi_[t]) / s_hi_[t];
    if (index >= 0) {
      rhs_[index] = -g / weight_[t];
    } else {
      row_work_[t] = g;
    }
  }
  rhs_.head(n_).noalias() = -r_d_ - at_ * row_work_;
  SolveRefined(&rhs_);
  dx_ = rhs_.head(n_);
  adx_.noalias() = a_ * dx_;
  for (int t = 0; t < k_; ++t) {
    if (equality_[t]) {
      dy_[t] = rhs_[kkt_.system_index()[t]];
      continue;
    }
    ds_lo_[t] = dz_lo_[t] = ds_hi_[t] = dz_hi_[t] = 0.0;
    if (has_lo_[t]) {
      ds_lo_[t] = adx_[t] + r_lo_[t];
      dz_lo_[t] = (-c_lo[t] - z_lo_[t] * ds_lo_[t]) / s_lo_[t];
    }
    if (has_hi_[t]) {
      ds_hi_[t] = -r_hi_[t] - adx_[t];
      dz_hi_[t] = (-c_hi[t] - z_hi_[t] * ds_hi_[t]) / s_hi_[t];
    }
    dy_[t] = dz_hi_[t] - dz_lo_[t];
  }
}

double IpmRun::MaxStep(const VectorXd& v_lo, const VectorXd& dv_lo, const VectorXd& v_hi,
                       const VectorXd& dv_hi) const {
  double alpha = 1.0;
  for (int t = 0; t < k_; ++t) {
    if (has_lo_[t] && dv_lo[t] < 0.0) alpha = std::min(alpha, -v_lo[t] / dv_lo[t]);
    if (has_hi_[t] && dv_hi[t] < 0.0) alpha = std::min(alpha, -v_hi[t] / dv_hi[t]);
  }
  return alpha;
}

double IpmRun::PrimalRegularization() const {
  const double scale = p_max_ > 0.0 ? std::min(1.0, p_max_) : 1.0;
  return std::max(kMinPrimalRegularization, options_.primal_regularization * scale);
}

void IpmRun::ShiftStart() {
  x_ += dx_;
  for (int t = 0; t < k_; ++t) {
    if (equality_[t]) {
      y_[t] += dy_[t];
      continue;
    }
    if (has_lo_[t]) {
      s_lo_[t] = std::max(1.0, std::abs(s_lo_[t] + ds_lo_[t]));
      z_lo_[t] = std::max(1.0, std::abs(z_lo_[t] + dz_lo_[t]));
    }
    if (has_hi_[t]) {
      s_hi_[t] = std::max(1.0, std::abs(s_hi_[t] + ds_hi_[t]));
      z_hi_[t] = std::max(1.0, std::abs(z_hi_[t] + dz_hi_[t]));
    }
    y_[t] = z_hi_[t] - z_lo_[t];
  }
}

void IpmRun::FullMultipliers(const VectorXd& y_rows, VectorXd* y) const {
  if (y_rows.size() != k_) {  // Setup stopped before the iterates existed
    y->resize(0);
    return;
  }
  y->setZero(problem_.num_constraints());
  for (int t = 0; t < k_; ++t) (*y)[rows_[t]] = y_rows[t] * scale_[t];
}

// Farkas: δy with ‖Aᵀδy‖∞ ≤ ε‖δy‖∞ and uᵀδy⁺ + lᵀδy⁻ ≤ −ε‖δy‖∞ (no side of a missing bound),
// tested on y itself and on the last step's dy once ‖y‖ has grown by infeasibility_growth.
bool IpmRun::PrimalInfeasible() {
  // The start has unit multipliers (‖y‖∞ ≤ 1), so growth is measured against 1.
  if (!(InfNorm(y_) > options_.infeasibility_growth)) return false;
  auto certifies = [this](const VectorXd& direction) {
    const double norm = InfNorm(direction);
    if (!(norm > 0.0)) return false;
    const double eps = options_.eps_prim_inf;
    const double support = qp_internal::BoxSupport(direction, norm, lo_, hi_);
    if (!(support <= -eps)) return false;
    return InfNorm(at_ * direction) / norm <= eps;
  };
  if (certifies(y_)) return true;
  if (!certifies(dy_)) return false;
  y_ = dy_;  // the direction that certified is what Finish returns as y
  return true;
}

// Recession direction δx (x/‖x‖, or the last step dx/‖dx‖): qᵀδx ≤ −ε, ‖Pδx‖∞ ≤ ε and
// ≤ kFlatCurvature·max|P| (flat relative to the problem's own curvature, not only in absolute
// terms), Aδx within the rows' recession cones.
bool IpmRun::DualInfeasible() {
  if (!(InfNorm(x_) > options_.infeasibility_growth)) return false;  // the start is x = 0
  const double eps = options_.eps_dual_inf;
  const double flat = std::min(eps, kFlatCurvature * p_max_);
  auto certifies = [&](const VectorXd& direction) {
    const double norm = InfNorm(direction);
    if (!(norm > 0.0)) return false;
    const VectorXd dx = direction / norm;
    if (!(problem_.q.dot(dx) <= -eps)) return false;
    if (!(InfNorm(problem_.P.selfadjointView<Eigen::Upper>() * dx) <= flat)) return false;
    return qp_internal::WithinRecessionCone(a_ * dx, lo_, hi_, eps);
  };
  return certifies(x_) || certifies(dx_);
}

QpSolution IpmRun::Finish(Status status, const std::string& message) {
  QpSolution solution;
  solution.status = status;
  solution.message = message;
  solution.iterations = iterations_;
  solution.x = x_;
  FullMultipliers(y_, &solution.y);
  return solution;
}

QpSolution IpmRun::Run() {
  std::string error;
  if (!Setup(&error)) {
    if (error.find("excludes 0") != std::string::npos) {
      return Finish(Status::kInfeasible, "ipm: " + error);
    }
    return Finish(Status::kSolverError, "ipm setup: " + error);
  }
  double best_merit = INFINITY;
  int stalled = 0;
  VectorXd y_full;
  for (int iter = 0;; ++iter) {
    iterations_ = iter;
    // Residuals of the current iterate.
    w_.noalias() = a_ * x_;
    px_.noalias() = problem_.P.selfadjointView<Eigen::Upper>() * x_;
    aty_.noalias() = at_ * y_;
    r_d_ = px_ + problem_.q + aty_;
    double complementarity = 0.0;
    double primal = 0.0;
    for (int t = 0; t < k_; ++t) {
      if (equality_[t]) {
        r_eq_[t] = w_[t] - lo_[t];
        primal = std::max(primal, std::abs(r_eq_[t]));
        continue;
      }
      if (has_lo_[t]) {
        r_lo_[t] = w_[t] - s_lo_[t] - lo_[t];
        complementarity += s_lo_[t] * z_lo_[t];
        primal = std::max(primal, std::abs(r_lo_[t]));
      }
      if (has_hi_[t]) {
        r_hi_[t] = w_[t] + s_hi_[t] - hi_[t];
        complementarity += s_hi_[t] * z_hi_[t];
        primal = std::max(primal, std::abs(r_hi_[t]));
      }
    }
    // Termination on the gap, then on trajlab's own residuals of the unscaled problem (only
    // evaluated once the gap is small: it allocates).
    const double magnitude = std::max(std::abs(x_.dot(px_)), std::abs(problem_.q.dot(x_)));
    const double residual_tolerance = settings_.eps_abs + settings_.eps_rel * magnitude;
    if (complementarity <= residual_tolerance) {
      FullMultipliers(y_, &y_full);
      if (ResidualsWithinTolerance(problem_, x_, y_full, settings_)) {
        if (complementarity <= options_.gap_factor * residual_tolerance) {
          return Finish(Status::kSuccess, "");
        }
        // Acceptable but not yet strict: kept in case the end game breaks down (near μ = 0
        // the Newton systems of degenerate problems, LPs above all, lose their accuracy).
        acceptable_x_ = x_;
        acceptable_y_ = y_;
        have_acceptable_ = true;
      }
    }
    if (PrimalInfeasible()) {
      std::ostringstream os;
      os << "ipm: primal infeasibility certificate at iteration " << iter;
      return Finish(Status::kInfeasible, os.str());
    }
    if (DualInfeasible()) {
      std::ostringstream os;
      os << "ipm: dual infeasibility certificate (unbounded below) at iteration " << iter;
      return Finish(Status::kUnbounded, os.str());
    }
    const double merit = std::max({primal, InfNorm(r_d_), complementarity});
    if (have_acceptable_ && merit > kBreakdownGrowth * best_merit) {
      x_ = acceptable_x_;
      y_ = acceptable_y_;
      return Finish(Status::kSuccess, "");
    }
    if (merit < 0.99 * best_merit) {
      best_merit = merit;
      stalled = 0;
    } else if (have_acceptable_) {
      x_ = acceptable_x_;  // no more progress: the acceptable point is the answer
      y_ = acceptable_y_;
      return Finish(Status::kSuccess, "");
    } else if (++stalled >= options_.stall_iterations) {
      std::ostringstream os;
      os << "ipm: no progress for " << stalled << " iterations (r_p = " << primal
         << ", r_d = " << InfNorm(r_d_) << ", complementarity = " << complementarity
         << ", scaled)";
      return Finish(Status::kSolverError, os.str());
    }
    if (iter >= settings_.max_iter) {
      if (have_acceptable_) {
        x_ = acceptable_x_;
        y_ = acceptable_y_;
        return Finish(Status::kSuccess, "");
      }
      std::ostringstream os;
      os << "ipm: iteration limit of " << settings_.max_iter << " reached (r_p = " << primal
         << ", complementarity = " << complementarity << ", scaled)";
      return Finish(Status::kIterationLimit, os.str());
    }
    if (settings_.time_limit > 0.0 && watch_.Seconds() > settings_.time_limit) {
      if (have_acceptable_) {
        x_ = acceptable_x_;
        y_ = acceptable_y_;
        return Finish(Status::kSuccess, "");
      }
      std::ostringstream os;
      os << "ipm: time limit of " << settings_.time_limit << " s reached after " << iter
         << " iterations";
      return Finish(Status::kTimeLimit, os.str());
    }
    if (!Factorize(&error)) return Finish(Status::kSolverError, "ipm factorisation: " + error);

    // Predictor (affine scaling): complementarity targets 0.
    const double mu = sides_ > 0 ? complementarity / sides_ : 0.0;
    for (int t = 0; t < k_; ++t) {
      c_lo_[t] = has_lo_[t] ? s_lo_[t] * z_lo_[t] : 0.0;
      c_hi_[t] = has_hi_[t] ? s_hi_[t] * z_hi_[t] : 0.0;
    }
    Direction(c_lo_, c_hi_);
    if (iter == 0 && sides_ > 0) {
      // The first factorisation places the start instead of taking a step.
      ShiftStart();
      continue;
    }
    // μ_aff from the separate primal and dual affine step lengths (Mehrotra 1992; Nocedal &
    // Wright (14.32)); the step itself is common, P couples x to the dual residual.
    const double alpha_p = MaxPrimalStep();
    const double alpha_d = MaxDualStep();
    double alpha = std::min(alpha_p, alpha_d);
    if (sides_ > 0) {
      double mu_affine = 0.0;
      for (int t = 0; t < k_; ++t) {
        if (has_lo_[t]) {
          mu_affine += (s_lo_[t] + alpha_p * ds_lo_[t]) * (z_lo_[t] + alpha_d * dz_lo_[t]);
        }
        if (has_hi_[t]) {
          mu_affine += (s_hi_[t] + alpha_p * ds_hi_[t]) * (z_hi_[t] + alpha_d * dz_hi_[t]);
        }
      }
      mu_affine /= sides_;
      const double ratio = mu > 0.0 ? mu_affine / mu : 0.0;
      const double centering = ratio * ratio * ratio;
      // Corrector: targets σμ, with the second-order term of the predictor.
      for (int t = 0; t < k_; ++t) {
        if (has_lo_[t]) c_lo_[t] += ds_lo_[t] * dz_lo_[t] - centering * mu;
        if (has_hi_[t]) c_hi_[t] += ds_hi_[t] * dz_hi_[t] - centering * mu;
      }
      Direction(c_lo_, c_hi_);
      alpha = std::min(1.0, options_.step_fraction * std::min(MaxPrimalStep(), MaxDualStep()));
    }
    x_ += alpha * dx_;
    for (int t = 0; t < k_; ++t) {
      if (equality_[t]) {
        y_[t] += alpha * dy_[t];
        continue;
      }
      if (has_lo_[t]) s_lo_[t] += alpha * ds_lo_[t], z_lo_[t] += alpha * dz_lo_[t];
      if (has_hi_[t]) s_hi_[t] += alpha * ds_hi_[t], z_hi_[t] += alpha * dz_hi_[t];
      y_[t] = z_hi_[t] - z_lo_[t];
    }
  }
}

}  // namespace

QpSolution IpmSolver::DoSolve(const QpProblem& problem, const QpSettings& settings) const {
  QpSolution rejected;
  if (RejectInvalidOptions(options_, name(), &rejected)) return rejected;
  IpmRun run(problem, settings, options_);
  return run.Run();
}

}  // namespace trajlab
