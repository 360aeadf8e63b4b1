#include "solvers/qp/admm_solver.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <utility>
#include <vector>

#include "core/stopwatch.h"
#include "solvers/qp/internal/certificates.h"
#include "solvers/qp/internal/folded_kkt_system.h"
#include "solvers/qp/internal/ruiz_scaling.h"
#include "solvers/qp/internal/solution_polishing.h"
#include "solvers/qp/internal/sparse_kernels.h"
#include "solvers/qp/quasidefinite_ldl.h"

namespace trajlab {

QpCapabilities AdmmSolver::capabilities() const {
  QpCapabilities caps;
  caps.equality_constraints = true;
  caps.inequality_constraints = true;
  caps.sparse = true;
  caps.max_variables = 0;
  caps.warm_start = true;
  caps.duals = true;
  caps.thread_safe = true;
  return caps;
}

namespace {

using Eigen::VectorXd;
using qp_internal::Csc;
using qp_internal::FoldedKktSystem;
using qp_internal::Multiply;
using qp_internal::MultiplySymmetricUpper;
using qp_internal::MultiplyTransposed;
using qp_internal::ToCsc;
using qp_internal::Transpose;

// What the bounds of a row allow; decides its ρ and its infeasibility tests.
enum class RowKind : std::uint8_t { kFree, kLowerOnly, kUpperOnly, kRange, kEquality };

constexpr double kTiny = 1e-30;  // guards divisions and "is this vector nonzero"

// Per-call state of the algorithm. Everything is sized in Setup(); Iterate() and the
// checks only read and write these buffers.
class AdmmRun {
 public:
  AdmmRun(const QpProblem& problem, const QpSettings& settings, const AdmmOptions& options)
      : problem_(problem), settings_(settings), options_(options) {}

  QpSolution Run();

 private:
  struct Residuals {
    // Unscaled (the problem's units): termination.
    double primal = 0.0, primal_scale = 0.0, dual = 0.0, dual_scale = 0.0;
    double gap = 0.0, gap_scale = 0.0;
    // Scaled problem: the adaptive-ρ ratio.
    double primal_s = 0.0, primal_scale_s = 0.0, dual_s = 0.0, dual_scale_s = 0.0;
  };

  bool Setup(std::string* error);
  void SetRowRhos();
  bool BuildKktSystem(std::string* error);
  void AssembleKktValues();
  void Iterate();
  void ComputeIterateResiduals(Residuals* r);
  bool Converged(const Residuals& r) const;
  bool PrimalInfeasible();
  bool DualInfeasible();
  bool MaybeUpdateRho(const Residuals& r, std::string* error);
  void Unscale(const VectorXd& xs, const VectorXd& ys, VectorXd* x, VectorXd* y) const;
  QpSolution Finish(Status status, const std::string& message);

  const QpProblem& problem_;
  const QpSettings& settings_;
  const AdmmOptions& options_;
  Stopwatch watch_;

  int n_ = 0;
  int m_ = 0;
  // Scaled data: P̄ = c·D·P·D (upper), Ā = E·A·D, q̄ = c·D·q, l̄ = E·l, ū = E·u.
  Csc p_;
  Csc a_;
  Csc a_rows_;  // Āᵀ in CSC, i.e. Ā by rows
  VectorXd q_, l_, u_;
  VectorXd d_, e_, d_inv_, e_inv_;
  double cost_scale_ = 1.0;
  double p_max_ = 0.0;  // max |P̄ᵢⱼ| (scaled)
  std::vector<RowKind> kind_;
  std::vector<char> equality_;  // kind_ == kEquality, as polishing reads it

  // ADMM iterates (scaled) and buffers.
  double rho_ = 0.1;
  VectorXd rho_row_, rho_row_inv_;
  VectorXd x_, z_, y_, x_prev_, y_prev_;
  VectorXd rhs_;  // n + m: right-hand side, then (x̃, ν)
  VectorXd ax_, px_, aty_;  // products Āx̄, P̄x̄, Āᵀȳ
  VectorXd z_tilde_;  // Āx̃ of the current x-step
  VectorXd folded_w_;  // ρᵢzᵢ − yᵢ of the folded rows
  Csc a_folded_;       // Ā restricted to the folded rows (by columns; other rows empty)
  VectorXd work_n_, work_m_, delta_n_, delta_m_;

  // The reduced KKT system of the x-step (BuildKktSystem): rows kept in it, and inequality
  // rows folded into its (1,1) block as ρᵢ·ĀᵢᵀĀᵢ because that adds no nonzero to P's pattern.
  FoldedKktSystem kkt_;
  QuasiDefiniteLdl ldl_;
  int rho_updates_ = 0;
  int iterations_ = 0;
  // Verbose log: ms since the start when scaling, KKT assembly, AMD + symbolic analysis and
  // the first numeric factorisation were done.
  double setup_ms_[4] = {0, 0, 0, 0};
};

bool AdmmRun::Setup(std::string* error) {
  n_ = problem_.num_variables();
  m_ = problem_.num_constraints();
  p_ = ToCsc(problem_.P);
  a_ = ToCsc(problem_.A);
  q_ = problem_.q;
  l_ = problem_.l;
  u_ = problem_.u;
  kind_.assign(m_, RowKind::kFree);
  for (int i = 0; i < m_; ++i) {
    const bool has_lower = l_[i] > -options_.infinity;
    const bool has_upper = u_[i] < options_.infinity;
    if (has_lower && has_upper) {
      kind_[i] = l_[i] == u_[i] ? RowKind::kEquality : RowKind::kRange;
    } else if (has_lower) {
      kind_[i] = RowKind::kLowerOnly;
    } else if (has_upper) {
      kind_[i] = RowKind::kUpperOnly;
    }
    // Sides beyond the "infinity" threshold become real infinities for the projection.
    if (!has_lower) l_[i] = -INFINITY;
    if (!has_upper) u_[i] = INFINITY;
  }

  qp_internal::RuizScaling scaling = qp_internal::RuizEquilibrate(
      options_.scaling_iterations, options_.variable_scaling, &p_, &a_, &q_);
  d_ = std::move(scaling.d);
  e_ = std::move(scaling.e);
  cost_scale_ = scaling.cost_scale;
  equality_.assign(m_, 0);
  for (int i = 0; i < m_; ++i) equality_[i] = kind_[i] == RowKind::kEquality;
  p_max_ = 0.0;  // of the scaled P̄, for the flatness test of DualInfeasible
  for (double v : p_.values) p_max_ = std::max(p_max_, std::abs(v));
  d_inv_ = d_.cwiseInverse();
  e_inv_ = e_.cwiseInverse();
  for (int i = 0; i < m_; ++i) {
    l_[i] *= e_[i];
    u_[i] *= e_[i];
  }
  a_rows_ = Transpose(a_);

  rho_ = options_.rho;
  rho_row_.resize(m_);
  rho_row_inv_.resize(m_);
  SetRowRhos();

  setup_ms_[0] = watch_.Seconds() * 1e3;
  if (!BuildKktSystem(error)) return false;

  x_ = VectorXd::Zero(n_);
  z_ = VectorXd::Zero(m_);
  y_ = VectorXd::Zero(m_);
  if (settings_.warm_start) {
    if (settings_.x0.size() == n_) x_ = settings_.x0.cwiseProduct(d_inv_);
    if (settings_.y0.size() == m_) y_ = settings_.y0.cwiseProduct(e_inv_) * cost_scale_;
  }
  x_prev_ = x_;
  y_prev_ = y_;
  rhs_.resize(kkt_.size());
  ax_.resize(m_);
  px_.resize(n_);
  aty_.resize(n_);
  work_n_.resize(n_);
  work_m_.resize(m_);
  z_tilde_.resize(m_);
  folded_w_.setZero(m_);
  delta_n_.resize(n_);
  delta_m_.resize(m_);
  // z starts on the box at Āx̄ (its value only enters the first right-hand side).
  Multiply(a_, x_.data(), ax_.data());
  z_ = ax_.cwiseMax(l_).cwiseMin(u_);
  return true;
}

// ρ per row (paper §5.2): free rows get ρ_min (their multiplier must stay 0), equality rows
// a much larger ρ (their multiplier is free), everything else the current ρ.
void AdmmRun::SetRowRhos() {
  for (int i = 0; i < m_; ++i) {
    switch (kind_[i]) {
      case RowKind::kFree: rho_row_[i] = options_.rho_min; break;
      case RowKind::kEquality: rho_row_[i] = options_.equality_rho_factor * rho_; break;
      default: rho_row_[i] = rho_; break;
    }
    rho_row_inv_[i] = 1.0 / rho_row_[i];
  }
}

// The reduced KKT system [P̄ + σI + Σ_F ρᵢĀᵢᵀĀᵢ, Ā_Kᵀ; Ā_K, −R_K⁻¹] (folded_kkt_system.h).
// Eliminating row i from [P + σI, Aᵀ; A, −R⁻¹] (its second-block equation gives
// νᵢ = ρᵢ(Āᵢx̃ − zᵢ) + yᵢ) adds ρᵢĀᵢᵀĀᵢ to the (1,1) block; when every pair of Āᵢ's columns is
// already a nonzero of P (a box row on one variable, a velocity or acceleration row inside one
// segment's dense Hessian block) that costs no fill, and the KKT system loses a row: on the
// 100-segment corridor QP it shrinks from 6410 to 2210 rows. Equality rows stay (their ρ is
// 1e3 times larger and would swamp P). Builds the pattern, Ā of the folded rows by columns
// (for the x-step's right-hand side), and factorises (AMD + symbolic once, then numeric).
bool AdmmRun::BuildKktSystem(std::string* error) {
  std::vector<char> foldable(m_, 0);
  for (int i = 0; i < m_; ++i) foldable[i] = options_.fold_rows && kind_[i] != RowKind::kEquality;
  kkt_.Build(p_, a_rows_, foldable, options_.sigma);
  std::vector<char> folded(m_, 0);
  for (int i : kkt_.folded_rows()) folded[i] = 1;
  a_folded_.rows = m_;
  a_folded_.cols = n_;
  a_folded_.colptr.assign(n_ + 1, 0);
  a_folded_.rowind.clear();
  a_folded_.values.clear();
  for (int col = 0; col < n_; ++col) {
    for (int p = a_.colptr[col]; p < a_.colptr[col + 1]; ++p) {
      if (!folded[a_.rowind[p]]) continue;
      a_folded_.rowind.push_back(a_.rowind[p]);
      a_folded_.values.push_back(a_.values[p]);
    }
    a_folded_.colptr[col + 1] = static_cast<int>(a_folded_.rowind.size());
  }
  AssembleKktValues();
  setup_ms_[1] = watch_.Seconds() * 1e3;
  const Csc& kkt = kkt_.matrix();
  if (!ldl_.Analyze(kkt.cols, kkt.colptr.data(), kkt.rowind.data(), error)) return false;
  setup_ms_[2] = watch_.Seconds() * 1e3;
  if (!ldl_.Factorize(kkt.values.data(), error)) return false;
  setup_ms_[3] = watch_.Seconds() * 1e3;
  return true;
}

// The KKT values for the current ρ: the ρ-free part, ρᵢ·ĀᵢⱼĀᵢₖ of every folded row, and
// −1/ρᵢ on the diagonal of every kept row.
void AdmmRun::AssembleKktValues() {
  kkt_.AssembleFolded(rho_row_.data());
  const std::vector<int>& kept = kkt_.kept_rows();
  double* values = kkt_.values();
  for (std::size_t t = 0; t < kept.size(); ++t) {
    values[kkt_.DiagonalPosition(n_ + static_cast<int>(t))] = -rho_row_inv_[kept[t]];
  }
}

// One ADMM iteration (paper Algorithm 1, steps 3-7), in the scaled variables, on the reduced
// KKT system of BuildKktSystem: the folded rows move to the right-hand side as Āᵢᵀ(ρᵢzᵢ − yᵢ)
// and their z̃ᵢ = Āᵢx̃ is computed directly.
void AdmmRun::Iterate() {
  const std::vector<int>& kept_rows = kkt_.kept_rows();
  const std::vector<int>& folded_rows = kkt_.folded_rows();
  const double alpha = options_.alpha;
  const double sigma = options_.sigma;
  double* __restrict rhs = rhs_.data();
  for (int j = 0; j < n_; ++j) rhs[j] = sigma * x_[j] - q_[j];
  const int* row_begin = a_rows_.colptr.data();
  const int* cols = a_rows_.rowind.data();
  const double* values = a_rows_.values.data();
  if (!folded_rows.empty()) {
    // rhs += Ā_Fᵀ(R_F z_F − y_F), column by column (a gather, no store-to-load chains).
    double* __restrict w = folded_w_.data();
    const double* rho = rho_row_.data();
    const double* z = z_.data();
    const double* y = y_.data();
    for (int i : folded_rows) w[i] = rho[i] * z[i] - y[i];
    const int* col_begin = a_folded_.colptr.data();
    const int* rows = a_folded_.rowind.data();
    const double* folded_values = a_folded_.values.data();
    for (int j = 0; j < n_; ++j) {
      double sum = rhs[j];
      const int end = col_begin[j + 1];
      for (int p = col_begin[j]; p < end; ++p) sum += folded_values[p] * w[rows[p]];
      rhs[j] = sum;
    }
  }
  const int k = static_cast<int>(kept_rows.size());
  for (int t = 0; t < k; ++t) {
    const int i = kept_rows[t];
    rhs[n_ + t] = z_[i] - rho_row_inv_[i] * y_[i];
  }
  ldl_.Solve(rhs);  // rhs = (x̃, ν_kept)
  // z̃ = Āx̃: from ν on kept rows, directly on folded rows (x̃ is still in rhs).
  for (int t = 0; t < k; ++t) {
    const int i = kept_rows[t];
    z_tilde_[i] = z_[i] + rho_row_inv_[i] * (rhs[n_ + t] - y_[i]);
  }
  double* __restrict z_tilde = z_tilde_.data();
  for (int i : folded_rows) {
    double sum = 0.0;
    const int end = row_begin[i + 1];
    for (int p = row_begin[i]; p < end; ++p) sum += values[p] * rhs[cols[p]];
    z_tilde[i] = sum;
  }
  for (int j = 0; j < n_; ++j) x_[j] = alpha * rhs[j] + (1.0 - alpha) * x_[j];
  for (int i = 0; i < m_; ++i) {
    const double z_tilde = z_tilde_[i];
    const double z_relaxed = alpha * z_tilde + (1.0 - alpha) * z_[i];
    const double v = z_relaxed + rho_row_inv_[i] * y_[i];
    const double z_new = std::min(std::max(v, l_[i]), u_[i]);
    // y + ρ(z_relaxed − z_new) written as ρ(v − z_new): exactly 0 when the projection is
    // inactive, so y never takes the sign an infinite bound forbids through rounding.
    y_[i] = rho_row_[i] * (v - z_new);
    z_[i] = z_new;
  }
}

void AdmmRun::ComputeIterateResiduals(Residuals* r) {
  Multiply(a_, x_.data(), ax_.data());
  MultiplySymmetricUpper(p_, x_.data(), px_.data());
  MultiplyTransposed(a_, y_.data(), aty_.data());
  *r = Residuals{};
  for (int i = 0; i < m_; ++i) {
    const double ax = ax_[i];
    const double z = z_[i];
    r->primal_s = std::max(r->primal_s, std::abs(ax - z));
    r->primal_scale_s = std::max(r->primal_scale_s, std::max(std::abs(ax), std::abs(z)));
    // Unscaled: residual Ax − z, scale max(‖Ax‖, ‖Π(Ax)‖) as trajlab's own acceptance test.
    const double unscale = e_inv_[i];
    const double projected = std::min(std::max(ax, l_[i]), u_[i]);
    r->primal = std::max(r->primal, unscale * std::abs(ax - z));
    r->primal_scale =
        std::max(r->primal_scale, unscale * std::max(std::abs(ax), std::abs(projected)));
  }
  const double cost_unscale = 1.0 / cost_scale_;
  for (int j = 0; j < n_; ++j) {
    const double px = px_[j];
    const double aty = aty_[j];
    const double q = q_[j];
    const double stationarity = std::abs(px + q + aty);
    const double scale = std::max(std::abs(px), std::max(std::abs(aty), std::abs(q)));
    r->dual_s = std::max(r->dual_s, stationarity);
    r->dual_scale_s = std::max(r->dual_scale_s, scale);
    const double unscale = d_inv_[j] * cost_unscale;
    r->dual = std::max(r->dual, unscale * stationarity);
    r->dual_scale = std::max(r->dual_scale, unscale * scale);
  }
  // Duality gap xᵀPx + qᵀx + uᵀy⁺ + lᵀy⁻ (trajlab's, qp_solver.h): every term is c times its
  // unscaled value, and the support term equals zᵀy since yᵢ ≠ 0 only where zᵢ sits on the
  // bound of yᵢ's sign (Iterate), which also keeps 0·∞ out.
  const double xPx = x_.dot(px_) * cost_unscale;
  const double qx = q_.dot(x_) * cost_unscale;
  const double support = z_.dot(y_) * cost_unscale;
  r->gap = std::abs(xPx + qx + support);
  r->gap_scale = std::max({std::abs(xPx), std::abs(qx), std::abs(support)});
}

// OSQP 1.0's test: r_p, r_d and the duality gap. Without the gap, eps 1e-4 stopped on the
// qp-bench corridor QPs at objectives several percent above the optimum (issue 15).
bool AdmmRun::Converged(const Residuals& r) const {
  const double eps_abs = settings_.eps_abs;
  const double eps_rel = settings_.eps_rel;
  return r.primal <= eps_abs + eps_rel * r.primal_scale &&
         r.dual <= eps_abs + eps_rel * r.dual_scale &&
         r.gap <= eps_abs + eps_rel * r.gap_scale;
}

// Primal infeasibility (paper §3.4, eq. 13): δy = yᵏ − yᵏ⁻¹ certifies infeasibility when
// ‖Aᵀδy‖∞ ≤ ε‖δy‖∞ and uᵀ(δy)⁺ + lᵀ(δy)⁻ ≤ −ε‖δy‖∞ (unscaled δy = E·δȳ/c; c cancels).
bool AdmmRun::PrimalInfeasible() {
  if (m_ == 0) return false;
  double norm = 0.0;
  for (int i = 0; i < m_; ++i) {
    double dy = y_[i] - y_prev_[i];
    // A certificate lies in the polar of the recession cone of [l, u]: no positive part on
    // a row without upper bound, no negative part on a row without lower bound.
    if (kind_[i] == RowKind::kFree || kind_[i] == RowKind::kLowerOnly) dy = std::min(dy, 0.0);
    if (kind_[i] == RowKind::kFree || kind_[i] == RowKind::kUpperOnly) dy = std::max(dy, 0.0);
    delta_m_[i] = dy;
    norm = std::max(norm, std::abs(e_[i] * dy));
  }
  if (norm < kTiny) return false;
  const double eps = options_.eps_prim_inf * norm;
  const double support = qp_internal::BoxSupport(delta_m_, 1.0, l_, u_);
  if (!(support <= -eps)) return false;
  MultiplyTransposed(a_, delta_m_.data(), work_n_.data());
  for (int j = 0; j < n_; ++j) {
    if (std::abs(d_inv_[j] * work_n_[j]) > eps) return false;
  }
  return true;
}

// Dual infeasibility (paper §3.4, eq. 14): δx = xᵏ − xᵏ⁻¹ certifies unboundedness when
// ‖Pδx‖∞ ≤ ε‖δx‖∞, qᵀδx ≤ −ε‖δx‖∞ and (Aδx)ᵢ lies in the recession cone of [lᵢ, uᵢ] up
// to ε‖δx‖∞ (unscaled δx = D·δx̄).
bool AdmmRun::DualInfeasible() {
  double norm = 0.0;
  for (int j = 0; j < n_; ++j) {
    delta_n_[j] = x_[j] - x_prev_[j];
    norm = std::max(norm, std::abs(d_[j] * delta_n_[j]));
  }
  if (norm < kTiny) return false;
  const double eps = options_.eps_dual_inf * norm;
  const double cost_unscale = 1.0 / cost_scale_;
  if (!(q_.dot(delta_n_) * cost_unscale <= -eps)) return false;
  MultiplySymmetricUpper(p_, delta_n_.data(), work_n_.data());
  // Also flat relative to the problem's own curvature (kFlatCurvature, qp_solver.h), in the
  // scaled problem: a small positive curvature passes the absolute test above.
  double step_norm = 0.0, curvature = 0.0;
  for (int j = 0; j < n_; ++j) step_norm = std::max(step_norm, std::abs(delta_n_[j]));
  for (int j = 0; j < n_; ++j) {
    if (std::abs(d_inv_[j] * work_n_[j]) * cost_unscale > eps) return false;
    curvature = std::max(curvature, std::abs(work_n_[j]));
  }
  if (curvature > kFlatCurvature * p_max_ * step_norm) return false;
  Multiply(a_, delta_n_.data(), work_m_.data());
  for (int i = 0; i < m_; ++i) work_m_[i] *= e_inv_[i];  // unscaled Aδx
  return qp_internal::WithinRecessionCone(work_m_, l_, u_, eps);
}

// Adaptive ρ (paper §5.2): ρ ← ρ·sqrt((‖r_p‖/max(‖Āx̄‖,‖z̄‖)) / (‖r_d‖/max(‖P̄x̄‖,‖Āᵀȳ‖,‖q̄‖)))
// on the scaled residuals; only the numeric factorisation is redone.
bool AdmmRun::MaybeUpdateRho(const Residuals& r, std::string* error) {
  if (m_ == 0) return true;
  const double primal_ratio = r.primal_s / (r.primal_scale_s + kTiny);
  const double dual_ratio = r.dual_s / (r.dual_scale_s + kTiny);
  double estimate = rho_ * std::sqrt(primal_ratio / (dual_ratio + kTiny));
  estimate = std::min(std::max(estimate, options_.rho_min), options_.rho_max);
  const double tolerance = options_.adaptive_rho_tolerance;
  if (!(estimate > rho_ * tolerance || estimate < rho_ / tolerance)) return true;
  rho_ = estimate;
  SetRowRhos();
  AssembleKktValues();
  ++rho_updates_;
  return ldl_.Factorize(kkt_.values(), error);
}

void AdmmRun::Unscale(const VectorXd& xs, const VectorXd& ys, VectorXd* x, VectorXd* y) const {
  *x = xs.cwiseProduct(d_);
  *y = ys.cwiseProduct(e_) / cost_scale_;
}

QpSolution AdmmRun::Finish(Status status, const std::string& message) {
  QpSolution solution;
  solution.status = status;
  solution.message = message;
  solution.iterations = iterations_;
  Unscale(x_, y_, &solution.x, &solution.y);
  return solution;
}

QpSolution AdmmRun::Run() {
  std::string error;
  if (!Setup(&error)) return Finish(Status::kSolverError, "admm setup: " + error);
  const bool verbose = settings_.verbose;
  if (verbose) {
    std::clog << "admm: n = " << n_ << ", m = " << m_ << ", nnz(L) = " << ldl_.FactorNonzeros()
              << ", setup " << watch_.Seconds() * 1e3 << " ms (scaling " << setup_ms_[0] << ", kkt "
              << setup_ms_[1] - setup_ms_[0] << ", amd + symbolic " << setup_ms_[2] - setup_ms_[1]
              << ", numeric " << setup_ms_[3] - setup_ms_[2] << "), " << kkt_.kept_rows().size()
              << " rows kept in the KKT system, " << kkt_.folded_rows().size() << " folded\n";
  }
  const int check_every = options_.check_termination;
  Residuals residuals;
  for (int iter = 1; iter <= settings_.max_iter; ++iter) {
    iterations_ = iter;
    const bool check = iter % check_every == 0 || iter == settings_.max_iter;
    const bool adapt = options_.adaptive_rho && iter % options_.adaptive_rho_interval == 0;
    if (check) {
      x_prev_ = x_;
      y_prev_ = y_;
    }
    Iterate();
    if (check || adapt) ComputeIterateResiduals(&residuals);
    if (check) {
      if (verbose) {
        std::clog << "admm: iter " << std::setw(6) << iter << "  r_p " << std::setw(11)
                  << residuals.primal << "  r_d " << std::setw(11) << residuals.dual
                  << "  gap " << std::setw(11) << residuals.gap << "  rho " << rho_ << "\n";
      }
      if (Converged(residuals)) {
        QpSolution solution = Finish(Status::kSuccess, "");
        // The same acceptance test Solve() applies afterwards, on the unscaled problem:
        // rounding in the scaled computation must not let a borderline point through.
        if (ResidualsWithinTolerance(problem_, solution.x, solution.y, settings_)) {
          if (options_.polish) {
            std::string outcome;
            const double polish_start = watch_.Seconds();
            solution.polish_attempted = true;
            const qp_internal::ScaledQp scaled{problem_, p_, a_, a_rows_, q_,           l_,
                                               u_,       d_, e_, e_inv_,  cost_scale_, equality_};
            const qp_internal::PolishOptions polish{options_.polish_delta,
                                                    options_.polish_refine_iter,
                                                    options_.polish_max_corrections};
            qp_internal::SolutionPolisher polisher(scaled, settings_, polish, x_, z_, y_);
            solution.polished = polisher.Polish(&solution, &outcome);
            solution.polish_report = outcome;
            std::string restored;
            if (!solution.polished && options_.polish_restore_equalities) {
              polisher.RestoreEqualities(&solution, &restored);
              if (!restored.empty()) solution.polish_report += "; " + restored;
            }
            if (verbose) {
              std::clog << "admm: iterations done at " << polish_start * 1e3 << " ms; polish "
                        << solution.polish_report << " in " << (watch_.Seconds() - polish_start) * 1e3
                        << " ms\n";
            }
          }
          if (verbose) std::clog << "admm: " << rho_updates_ << " rho updates, iterations "
                                 << watch_.Seconds() * 1e3 - setup_ms_[3] << " ms\n";
          return solution;
        }
      }
      if (PrimalInfeasible()) {
        y_ = delta_m_;  // the certificate δy (not the diverging iterate) is returned as y
        std::ostringstream os;
        os << "admm: primal infeasibility certificate at iteration " << iter;
        return Finish(Status::kInfeasible, os.str());
      }
      if (DualInfeasible()) {
        std::ostringstream os;
        os << "admm: dual infeasibility certificate (unbounded below) at iteration " << iter;
        return Finish(Status::kUnbounded, os.str());
      }
    }
    if (adapt && !MaybeUpdateRho(residuals, &error)) {
      return Finish(Status::kSolverError, "admm refactorisation: " + error);
    }
    if (settings_.time_limit > 0.0 && watch_.Seconds() > settings_.time_limit) {
      std::ostringstream os;
      os << "admm: time limit of " << settings_.time_limit << " s reached after " << iter
         << " iterations (r_p = " << residuals.primal << ", r_d = " << residuals.dual
       << ", gap = " << residuals.gap << ")";
      return Finish(Status::kTimeLimit, os.str());
    }
  }
  std::ostringstream os;
  os << "admm: iteration limit of " << settings_.max_iter << " reached (r_p = "
     << residuals.primal << ", r_d = " << residuals.dual << ", gap = " << residuals.gap << ")";
  return Finish(Status::kIterationLimit, os.str());
}

}  // namespace

QpSolution AdmmSolver::DoSolve(const QpProblem& problem, const QpSettings& settings) const {
  QpSolution rejected;
  if (RejectInvalidOptions(options_, name(), &rejected)) return rejected;
  AdmmRun run(problem, settings, options_);
  return run.Run();
}

}  // namespace trajlab
