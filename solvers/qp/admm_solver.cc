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
#include "solvers/qp/quasidefinite_ldl.h"
#include "solvers/qp/row_folding.h"

namespace trajlab {

bool AdmmOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& text) {
    if (why) *why = text;
    return false;
  };
  auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  if (!positive(rho)) return fail("rho must be > 0");
  if (!positive(sigma)) return fail("sigma must be > 0");
  if (!(alpha > 0.0 && alpha < 2.0)) return fail("alpha must lie in (0, 2)");
  if (!positive(rho_min) || !positive(rho_max) || rho_min > rho_max) {
    return fail("need 0 < rho_min <= rho_max");
  }
  if (!(rho >= rho_min && rho <= rho_max)) return fail("rho must lie in [rho_min, rho_max]");
  if (!(equality_rho_factor >= 1.0) || !std::isfinite(equality_rho_factor)) {
    return fail("equality_rho_factor must be >= 1");
  }
  if (adaptive_rho_interval <= 0) return fail("adaptive_rho_interval must be positive");
  if (!(adaptive_rho_tolerance > 1.0) || !std::isfinite(adaptive_rho_tolerance)) {
    return fail("adaptive_rho_tolerance must be > 1");
  }
  if (scaling_iterations < 0) return fail("scaling_iterations must be >= 0");
  if (check_termination <= 0) return fail("check_termination must be positive");
  if (!positive(polish_delta)) return fail("polish_delta must be > 0");
  if (polish_refine_iter < 0) return fail("polish_refine_iter must be >= 0");
  if (polish_max_corrections < 0) return fail("polish_max_corrections must be >= 0");
  if (!positive(eps_prim_inf)) return fail("eps_prim_inf must be > 0");
  if (!positive(eps_dual_inf)) return fail("eps_dual_inf must be > 0");
  if (!(infinity > 0.0)) return fail("infinity must be > 0");
  return true;
}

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

// Compressed sparse column matrix in plain arrays (the form LDL and the kernels want).
struct Csc {
  int rows = 0;
  int cols = 0;
  std::vector<int> colptr;
  std::vector<int> rowind;
  std::vector<double> values;
};

Csc ToCsc(const SparseMatrix& matrix) {
  SparseMatrix compressed;
  const SparseMatrix* source = &matrix;
  if (!matrix.isCompressed()) {
    compressed = matrix;
    compressed.makeCompressed();
    source = &compressed;
  }
  Csc out;
  out.rows = static_cast<int>(source->rows());
  out.cols = static_cast<int>(source->cols());
  const int nnz = static_cast<int>(source->nonZeros());
  out.colptr.assign(source->outerIndexPtr(), source->outerIndexPtr() + out.cols + 1);
  out.rowind.assign(source->innerIndexPtr(), source->innerIndexPtr() + nnz);
  out.values.assign(source->valuePtr(), source->valuePtr() + nnz);
  return out;
}

Csc Transpose(const Csc& a) {
  Csc t;
  t.rows = a.cols;
  t.cols = a.rows;
  t.colptr.assign(a.rows + 1, 0);
  for (int row : a.rowind) ++t.colptr[row + 1];
  for (int i = 0; i < a.rows; ++i) t.colptr[i + 1] += t.colptr[i];
  t.rowind.resize(a.rowind.size());
  t.values.resize(a.values.size());
  std::vector<int> next(t.colptr.begin(), t.colptr.end() - 1);
  for (int col = 0; col < a.cols; ++col) {
    for (int p = a.colptr[col]; p < a.colptr[col + 1]; ++p) {
      const int q = next[a.rowind[p]]++;
      t.rowind[q] = col;
      t.values[q] = a.values[p];
    }
  }
  return t;
}

// out = A·x
void Multiply(const Csc& a, const double* x, double* out) {
  std::fill(out, out + a.rows, 0.0);
  for (int col = 0; col < a.cols; ++col) {
    const double xc = x[col];
    if (xc == 0.0) continue;
    for (int p = a.colptr[col]; p < a.colptr[col + 1]; ++p) out[a.rowind[p]] += a.values[p] * xc;
  }
}

// out = Aᵀ·y
void MultiplyTransposed(const Csc& a, const double* y, double* out) {
  for (int col = 0; col < a.cols; ++col) {
    double sum = 0.0;
    for (int p = a.colptr[col]; p < a.colptr[col + 1]; ++p) sum += a.values[p] * y[a.rowind[p]];
    out[col] = sum;
  }
}

// out = P·x for a symmetric P stored as its upper triangle.
void MultiplySymmetricUpper(const Csc& p_upper, const double* x, double* out) {
  std::fill(out, out + p_upper.rows, 0.0);
  for (int col = 0; col < p_upper.cols; ++col) {
    const double xc = x[col];
    double sum = 0.0;
    for (int p = p_upper.colptr[col]; p < p_upper.colptr[col + 1]; ++p) {
      const int row = p_upper.rowind[p];
      const double v = p_upper.values[p];
      out[row] += v * xc;
      if (row != col) sum += v * x[row];
    }
    out[col] += sum;
  }
}

double InfNorm(const VectorXd& v) { return v.size() > 0 ? v.cwiseAbs().maxCoeff() : 0.0; }

// What the bounds of a row allow; decides its ρ and its infeasibility tests.
enum class RowKind : std::uint8_t { kFree, kLowerOnly, kUpperOnly, kRange, kEquality };

// Builds the upper triangle of the quasi-definite matrix
//   [P + reg_x·I, A_Sᵀ; A_S, −diag(neg_diag)]
// where A_S are the rows `rows` of A (given as the CSC of Aᵀ, i.e. A by rows). Records the
// value position of each constraint diagonal in `diag_pos` so ρ can be changed in place.
Csc BuildKkt(const Csc& p_upper, const Csc& a_rows, const std::vector<int>& rows, double reg_x,
             const std::vector<double>& neg_diag, std::vector<int>* diag_pos) {
  const int n = p_upper.cols;
  const int k = static_cast<int>(rows.size());
  Csc kkt;
  kkt.rows = kkt.cols = n + k;
  kkt.colptr.reserve(n + k + 1);
  std::size_t nnz = p_upper.rowind.size() + n + k;
  for (int row : rows) nnz += a_rows.colptr[row + 1] - a_rows.colptr[row];
  kkt.rowind.reserve(nnz);
  kkt.values.reserve(nnz);
  kkt.colptr.push_back(0);
  for (int col = 0; col < n; ++col) {
    double diagonal = reg_x;
    for (int p = p_upper.colptr[col]; p < p_upper.colptr[col + 1]; ++p) {
      const int row = p_upper.rowind[p];
      if (row == col) {
        diagonal += p_upper.values[p];
      } else {
        kkt.rowind.push_back(row);
        kkt.values.push_back(p_upper.values[p]);
      }
    }
    kkt.rowind.push_back(col);
    kkt.values.push_back(diagonal);
    kkt.colptr.push_back(static_cast<int>(kkt.rowind.size()));
  }
  diag_pos->assign(k, 0);
  for (int s = 0; s < k; ++s) {
    const int row = rows[s];
    for (int p = a_rows.colptr[row]; p < a_rows.colptr[row + 1]; ++p) {
      kkt.rowind.push_back(a_rows.rowind[p]);
      kkt.values.push_back(a_rows.values[p]);
    }
    (*diag_pos)[s] = static_cast<int>(kkt.rowind.size());
    kkt.rowind.push_back(n + s);
    kkt.values.push_back(-neg_diag[s]);
    kkt.colptr.push_back(static_cast<int>(kkt.rowind.size()));
  }
  return kkt;
}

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

// Ruiz equilibration (paper §5.1, Algorithm 2) clamps each norm to this range so that
// empty or tiny columns are left alone instead of being blown up.
constexpr double kMinScalingNorm = 1e-4;
constexpr double kMaxScalingNorm = 1e4;
constexpr double kScalingTolerance = 1e-3;
constexpr double kTiny = 1e-30;  // guards divisions and "is this vector nonzero"

double LimitScalingNorm(double norm) {
  if (norm < kMinScalingNorm) return 1.0;
  return std::min(norm, kMaxScalingNorm);
}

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
    // Scaled problem: the adaptive-ρ ratio.
    double primal_s = 0.0, primal_scale_s = 0.0, dual_s = 0.0, dual_scale_s = 0.0;
  };

  bool Setup(std::string* error);
  void Equilibrate();
  void SetRowRhos();
  void SplitRows();
  bool BuildKktSystem(std::string* error);
  void AssembleKktValues();
  void Iterate();
  void ComputeIterateResiduals(Residuals* r);
  bool Converged(const Residuals& r) const;
  bool PrimalInfeasible();
  bool DualInfeasible();
  bool MaybeUpdateRho(const Residuals& r, std::string* error);
  void Unscale(const VectorXd& xs, const VectorXd& ys, VectorXd* x, VectorXd* y) const;
  bool Polish(QpSolution* solution, std::string* outcome);
  bool RestoreEqualities(QpSolution* solution, std::string* report);
  // polish_refine_iter + 1 steps of iterative refinement of t against the unregularised
  // K = [P̄ + proximal·I, Ā_Sᵀ; Ā_S, 0] (S = `rows`) with right-hand side (g_x, targets), each
  // solved with the regularised factorisation `ldl`.
  void RefineKktSolution(const std::vector<int>& rows, const VectorXd& g_x,
                         const double* targets, double proximal, QuasiDefiniteLdl* ldl,
                         VectorXd* t) const;
  bool PolishSolve(const std::vector<int>& active, const std::vector<int>& state, VectorXd* xs,
                   VectorXd* ys, std::string* error);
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

  // Row partition of the x-step (see SplitRows): rows kept in the KKT system, and inequality
  // rows folded into its (1,1) block as ρᵢ·AᵢᵀAᵢ because that adds no nonzero to P's pattern.
  std::vector<int> kept_rows_;
  std::vector<int> folded_rows_;
  // ρᵢ·coefficient lands at kkt_.values[position] for every pair (j, k) of a folded row.
  struct FoldedEntry {
    int position;
    int row;
    double coefficient;  // Āᵢⱼ·Āᵢₖ
  };
  std::vector<FoldedEntry> folded_entries_;
  std::vector<double> kkt_base_values_;  // kkt_ values without any ρ-dependent term

  Csc kkt_;
  std::vector<int> kkt_rho_pos_;  // value position of the diagonal of kept row t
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
  d_ = VectorXd::Ones(n_);
  e_ = VectorXd::Ones(m_);
  cost_scale_ = 1.0;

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

  Equilibrate();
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
  SplitRows();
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
  rhs_.resize(n_ + static_cast<int>(kept_rows_.size()));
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

// Ruiz equilibration of M = [P, Aᵀ; A, 0] with cost scaling (paper §5.1, Algorithm 2):
// each pass divides every row/column of M by the square root of its ∞-norm, then scales the
// cost by γ = 1 / max(mean_j ‖P̄_j‖∞, ‖q̄‖∞).
void AdmmRun::Equilibrate() {
  VectorXd& col_norm = work_n_;
  VectorXd& row_norm = work_m_;
  col_norm.resize(n_);
  row_norm.resize(m_);
  for (int pass = 0; pass < options_.scaling_iterations; ++pass) {
    col_norm.setZero();
    row_norm.setZero();
    for (int col = 0; col < n_; ++col) {
      for (int p = p_.colptr[col]; p < p_.colptr[col + 1]; ++p) {
        const double v = std::abs(p_.values[p]);
        col_norm[col] = std::max(col_norm[col], v);
        col_norm[p_.rowind[p]] = std::max(col_norm[p_.rowind[p]], v);
      }
      for (int p = a_.colptr[col]; p < a_.colptr[col + 1]; ++p) {
        const double v = std::abs(a_.values[p]);
        col_norm[col] = std::max(col_norm[col], v);
        row_norm[a_.rowind[p]] = std::max(row_norm[a_.rowind[p]], v);
      }
    }
    // With D fixed to I the Ruiz fixed point E = diag(1/‖Aᵢ‖∞) is reached in one exact step
    // (no square root, no further pass).
    const bool rows_only = !options_.variable_scaling;
    for (int j = 0; j < n_; ++j) {
      col_norm[j] = rows_only ? 1.0 : 1.0 / std::sqrt(LimitScalingNorm(col_norm[j]));
    }
    for (int i = 0; i < m_; ++i) {
      const double norm = LimitScalingNorm(row_norm[i]);
      row_norm[i] = rows_only ? 1.0 / norm : 1.0 / std::sqrt(norm);
    }
    // The paper's stopping test ‖1 − δ‖∞ ≤ ε: a pass that changes nothing ends the loop.
    double change = 0.0;
    for (int j = 0; j < n_; ++j) change = std::max(change, std::abs(1.0 - col_norm[j]));
    for (int i = 0; i < m_; ++i) change = std::max(change, std::abs(1.0 - row_norm[i]));
    if (change <= kScalingTolerance) break;
    for (int col = 0; col < n_; ++col) {
      for (int p = p_.colptr[col]; p < p_.colptr[col + 1]; ++p) {
        p_.values[p] *= col_norm[p_.rowind[p]] * col_norm[col];
      }
      for (int p = a_.colptr[col]; p < a_.colptr[col + 1]; ++p) {
        a_.values[p] *= row_norm[a_.rowind[p]] * col_norm[col];
      }
    }
    q_.array() *= col_norm.array();
    d_.array() *= col_norm.array();
    e_.array() *= row_norm.array();
    if (rows_only) break;
  }
  if (options_.scaling_iterations == 0) return;
  // Cost scaling, once after the passes. Done inside every pass (as the paper's Algorithm 2
  // writes it) it fights the column scaling when P is singular with dominant columns (the
  // minimum-snap Hessian): each pass grows c and shrinks D, Ruiz never settles and the scaled
  // problem becomes badly conditioned.
  VectorXd& col_norm_p = work_n_;
  col_norm_p.setZero();
  for (int col = 0; col < n_; ++col) {
    for (int p = p_.colptr[col]; p < p_.colptr[col + 1]; ++p) {
      const double v = std::abs(p_.values[p]);
      col_norm_p[col] = std::max(col_norm_p[col], v);
      col_norm_p[p_.rowind[p]] = std::max(col_norm_p[p_.rowind[p]], v);
    }
  }
  const double mean_p = n_ > 0 ? col_norm_p.mean() : 0.0;
  const double gamma = 1.0 / LimitScalingNorm(std::max(mean_p, InfNorm(q_)));
  for (double& v : p_.values) v *= gamma;
  q_ *= gamma;
  cost_scale_ *= gamma;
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

// Which rows stay in the KKT system. Eliminating row i from [P + σI, Aᵀ; A, −R⁻¹] (its
// second-block equation gives νᵢ = ρᵢ(Āᵢx̃ − zᵢ) + yᵢ) adds ρᵢĀᵢᵀĀᵢ to the (1,1) block;
// when every pair of Āᵢ's columns is already a nonzero of P (a box row on one variable, a
// velocity or acceleration row inside one segment's dense Hessian block) that costs no fill,
// and the KKT system loses a row: on the 100-segment corridor QP it shrinks from 6410 to
// 2210 rows. Equality rows stay (their ρ is 1e3 times larger and would swamp P).
void AdmmRun::SplitRows() {
  kept_rows_.clear();
  folded_rows_.clear();
  kept_rows_.reserve(m_);
  for (int i = 0; i < m_; ++i) {
    const int begin = a_rows_.colptr[i];
    const int end = a_rows_.colptr[i + 1];
    const bool fold = options_.fold_rows && kind_[i] != RowKind::kEquality &&
                      RowFoldsWithoutFill(p_.colptr.data(), p_.rowind.data(),
                                          a_rows_.rowind.data() + begin, end - begin);
    (fold ? folded_rows_ : kept_rows_).push_back(i);
  }
  std::vector<char> folded(m_, 0);
  for (int i : folded_rows_) folded[i] = 1;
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
}

// Builds the pattern of the reduced KKT system, the positions of the folded terms, and
// factorises it (AMD + symbolic once, then numeric).
bool AdmmRun::BuildKktSystem(std::string* error) {
  const int k = static_cast<int>(kept_rows_.size());
  std::vector<double> neg_diag(k);
  for (int t = 0; t < k; ++t) neg_diag[t] = rho_row_inv_[kept_rows_[t]];
  kkt_ = BuildKkt(p_, a_rows_, kept_rows_, options_.sigma, neg_diag, &kkt_rho_pos_);
  kkt_base_values_ = kkt_.values;
  // Position of entry (a, b), a ≤ b, of the (1,1) block: column b holds P's off-diagonal
  // rows (sorted) and then the diagonal.
  auto position = [this](int a, int b) {
    const int begin = kkt_.colptr[b];
    const int diagonal = kkt_.colptr[b + 1] - 1;
    if (a == b) return diagonal;
    const int* found =
        std::lower_bound(kkt_.rowind.data() + begin, kkt_.rowind.data() + diagonal, a);
    return static_cast<int>(found - kkt_.rowind.data());
  };
  folded_entries_.clear();
  for (int i : folded_rows_) {
    for (int p = a_rows_.colptr[i]; p < a_rows_.colptr[i + 1]; ++p) {
      for (int r = p; r < a_rows_.colptr[i + 1]; ++r) {
        const int a = a_rows_.rowind[p];
        const int b = a_rows_.rowind[r];
        // (ĀᵢᵀĀᵢ)_ab = Āᵢₐ·Āᵢb; each pair a ≠ b once, at its upper-triangle place.
        folded_entries_.push_back({position(std::min(a, b), std::max(a, b)), i,
                                   a_rows_.values[p] * a_rows_.values[r]});
      }
    }
  }
  AssembleKktValues();
  setup_ms_[1] = watch_.Seconds() * 1e3;
  if (!ldl_.Analyze(kkt_.cols, kkt_.colptr.data(), kkt_.rowind.data(), error)) return false;
  setup_ms_[2] = watch_.Seconds() * 1e3;
  if (!ldl_.Factorize(kkt_.values.data(), error)) return false;
  setup_ms_[3] = watch_.Seconds() * 1e3;
  return true;
}

// kkt_.values for the current ρ: the ρ-free part, ρᵢ·ĀᵢⱼĀᵢₖ of every folded row, and
// −1/ρᵢ on the diagonal of every kept row.
void AdmmRun::AssembleKktValues() {
  std::copy(kkt_base_values_.begin(), kkt_base_values_.end(), kkt_.values.begin());
  for (const FoldedEntry& e : folded_entries_) {
    kkt_.values[e.position] += rho_row_[e.row] * e.coefficient;
  }
  for (std::size_t t = 0; t < kept_rows_.size(); ++t) {
    kkt_.values[kkt_rho_pos_[t]] = -rho_row_inv_[kept_rows_[t]];
  }
}

// One ADMM iteration (paper Algorithm 1, steps 3-7), in the scaled variables, on the reduced
// KKT system of SplitRows: the folded rows move to the right-hand side as Āᵢᵀ(ρᵢzᵢ − yᵢ)
// and their z̃ᵢ = Āᵢx̃ is computed directly.
void AdmmRun::Iterate() {
  const double alpha = options_.alpha;
  const double sigma = options_.sigma;
  double* __restrict rhs = rhs_.data();
  for (int j = 0; j < n_; ++j) rhs[j] = sigma * x_[j] - q_[j];
  const int* row_begin = a_rows_.colptr.data();
  const int* cols = a_rows_.rowind.data();
  const double* values = a_rows_.values.data();
  if (!folded_rows_.empty()) {
    // rhs += Ā_Fᵀ(R_F z_F − y_F), column by column (a gather, no store-to-load chains).
    double* __restrict w = folded_w_.data();
    const double* rho = rho_row_.data();
    const double* z = z_.data();
    const double* y = y_.data();
    for (int i : folded_rows_) w[i] = rho[i] * z[i] - y[i];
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
  const int k = static_cast<int>(kept_rows_.size());
  for (int t = 0; t < k; ++t) {
    const int i = kept_rows_[t];
    rhs[n_ + t] = z_[i] - rho_row_inv_[i] * y_[i];
  }
  ldl_.Solve(rhs);  // rhs = (x̃, ν_kept)
  // z̃ = Āx̃: from ν on kept rows, directly on folded rows (x̃ is still in rhs).
  for (int t = 0; t < k; ++t) {
    const int i = kept_rows_[t];
    z_tilde_[i] = z_[i] + rho_row_inv_[i] * (rhs[n_ + t] - y_[i]);
  }
  double* __restrict z_tilde = z_tilde_.data();
  for (int i : folded_rows_) {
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
}

bool AdmmRun::Converged(const Residuals& r) const {
  return r.primal <= settings_.eps_abs + settings_.eps_rel * r.primal_scale &&
         r.dual <= settings_.eps_abs + settings_.eps_rel * r.dual_scale;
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
  double support = 0.0;
  for (int i = 0; i < m_; ++i) {
    const double dy = delta_m_[i];
    if (dy > 0.0) support += u_[i] * dy;
    if (dy < 0.0) support += l_[i] * dy;
  }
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
  for (int i = 0; i < m_; ++i) {
    const double v = e_inv_[i] * work_m_[i];
    switch (kind_[i]) {
      case RowKind::kFree: break;
      case RowKind::kLowerOnly: if (v < -eps) return false; break;
      case RowKind::kUpperOnly: if (v > eps) return false; break;
      default: if (std::abs(v) > eps) return false; break;
    }
  }
  return true;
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
  return ldl_.Factorize(kkt_.values.data(), error);
}

void AdmmRun::Unscale(const VectorXd& xs, const VectorXd& ys, VectorXd* x, VectorXd* y) const {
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
bool AdmmRun::Polish(QpSolution* solution, std::string* outcome) {
  // state: 0 inactive, −1 at l, +1 at u; equality rows are always active.
  std::vector<int> state(m_, 0);
  for (int i = 0; i < m_; ++i) {
    if (kind_[i] == RowKind::kEquality) continue;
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
      if (kind_[i] == RowKind::kEquality || state[i] != 0) active.push_back(i);
    }
    if (!PolishSolve(active, state, &xs, &ys, &error)) {
      *outcome = "rejected: " + error;
      return false;
    }
    if (rounds == options_.polish_max_corrections) break;
    Multiply(a_, xs.data(), ax.data());
    bool changed = false;
    for (int i = 0; i < m_; ++i) {
      if (kind_[i] == RowKind::kEquality) continue;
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
  const QpResiduals before = trajlab::ComputeResiduals(problem_, solution->x, solution->y);
  const QpResiduals after = trajlab::ComputeResiduals(problem_, x, y);
  std::ostringstream os;
  os << "r_p " << before.primal << " -> " << after.primal << ", r_d " << before.dual << " -> "
     << after.dual << " (" << active.size() << " active rows, " << rounds
     << " active-set corrections)";
  // A multiplier of the wrong sign means the active set is still wrong: the point would be
  // feasible and stationary for the equality QP, but not optimal for the inequality QP.
  for (int i : active) {
    if (kind_[i] == RowKind::kEquality) continue;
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

// Fallback when polishing is rejected: the closest point to the ADMM solution (scaled
// variables, Euclidean metric) on which every equality row holds exactly,
//   min ½‖x̄ − x̄ₐ‖²  s.t.  Ā_E x̄ = b̄_E   via   [I, Ā_Eᵀ; Ā_E, −δI] and refinement against δ = 0.
// The step is of the size of the equality residual, so the other rows and r_d move by as
// little; it is kept only when the point still passes the acceptance test. Degenerate QPs
// need it: on the corridor QP the optimum lies on a nearly flat face (snap cost), the
// equality QP of any guessed active set is far away, and without it continuity would hold
// only to the ADMM tolerance.
void AdmmRun::RefineKktSolution(const std::vector<int>& rows, const VectorXd& g_x,
                                const double* targets, double proximal, QuasiDefiniteLdl* ldl,
                                VectorXd* t) const {
  VectorXd residual(t->size());
  VectorXd px(n_);
  for (int step = 0; step <= options_.polish_refine_iter; ++step) {
    MultiplySymmetricUpper(p_, t->data(), px.data());
    residual.head(n_) = g_x - px - proximal * t->head(n_);
    SubtractConstraintTerms(a_rows_, rows, n_, *t, targets, &residual);
    ldl->Solve(residual.data());
    *t += residual;
  }
}

bool AdmmRun::RestoreEqualities(QpSolution* solution, std::string* report) {
  std::vector<int> rows;
  for (int i = 0; i < m_; ++i) {
    if (kind_[i] == RowKind::kEquality) rows.push_back(i);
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
  const double delta = options_.polish_delta;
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
bool AdmmRun::PolishSolve(const std::vector<int>& active, const std::vector<int>& state,
                          VectorXd* xs, VectorXd* ys, std::string* error) {
  const int k = static_cast<int>(active.size());
  const double delta = options_.polish_delta;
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
              << ", numeric " << setup_ms_[3] - setup_ms_[2] << "), " << kept_rows_.size()
              << " rows kept in the KKT system, " << folded_rows_.size() << " folded\n";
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
                  << "  rho " << rho_ << "\n";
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
            solution.polished = Polish(&solution, &outcome);
            solution.polish_report = outcome;
            std::string restored;
            if (!solution.polished && options_.polish_restore_equalities) {
              RestoreEqualities(&solution, &restored);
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
         << " iterations (r_p = " << residuals.primal << ", r_d = " << residuals.dual << ")";
      return Finish(Status::kTimeLimit, os.str());
    }
  }
  std::ostringstream os;
  os << "admm: iteration limit of " << settings_.max_iter << " reached (r_p = "
     << residuals.primal << ", r_d = " << residuals.dual << ")";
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
