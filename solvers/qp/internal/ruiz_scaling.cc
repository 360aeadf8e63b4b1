#include "solvers/qp/internal/ruiz_scaling.h"

#include <algorithm>
#include <cmath>

#include "solvers/qp/internal/vector_norms.h"

namespace trajlab {
namespace qp_internal {
namespace {

using Eigen::VectorXd;

// Each norm is clamped to this range so that empty or tiny columns are left alone instead of
// being blown up.
constexpr double kMinScalingNorm = 1e-4;
constexpr double kMaxScalingNorm = 1e4;
constexpr double kScalingTolerance = 1e-3;

double LimitScalingNorm(double norm) {
  if (norm < kMinScalingNorm) return 1.0;
  return std::min(norm, kMaxScalingNorm);
}

// Folds the stored entries of column `col` of P's upper triangle into the ∞-norms of the
// columns of the full symmetric P (each entry counts for its column and its mirror).
void AccumulateSymmetricColumn(const Csc& p, int col, VectorXd* col_norm) {
  for (int k = p.colptr[col]; k < p.colptr[col + 1]; ++k) {
    const double v = std::abs(p.values[k]);
    (*col_norm)[col] = std::max((*col_norm)[col], v);
    (*col_norm)[p.rowind[k]] = std::max((*col_norm)[p.rowind[k]], v);
  }
}

}  // namespace

RuizScaling RuizEquilibrate(int passes, bool variable_scaling, Csc* p_upper, Csc* a,
                            VectorXd* q) {
  Csc& p = *p_upper;
  const int n = p.cols;
  const int m = a->rows;
  RuizScaling scaling;
  scaling.d = VectorXd::Ones(n);
  scaling.e = VectorXd::Ones(m);
  VectorXd col_norm(n);
  VectorXd row_norm(m);
  for (int pass = 0; pass < passes; ++pass) {
    col_norm.setZero();
    row_norm.setZero();
    for (int col = 0; col < n; ++col) {
      AccumulateSymmetricColumn(p, col, &col_norm);
      for (int k = a->colptr[col]; k < a->colptr[col + 1]; ++k) {
        const double v = std::abs(a->values[k]);
        col_norm[col] = std::max(col_norm[col], v);
        row_norm[a->rowind[k]] = std::max(row_norm[a->rowind[k]], v);
      }
    }
    // With D fixed to I the Ruiz fixed point E = diag(1/‖Aᵢ‖∞) is reached in one exact step
    // (no square root, no further pass).
    const bool rows_only = !variable_scaling;
    for (int j = 0; j < n; ++j) {
      col_norm[j] = rows_only ? 1.0 : 1.0 / std::sqrt(LimitScalingNorm(col_norm[j]));
    }
    for (int i = 0; i < m; ++i) {
      const double norm = LimitScalingNorm(row_norm[i]);
      row_norm[i] = rows_only ? 1.0 / norm : 1.0 / std::sqrt(norm);
    }
    // The paper's stopping test ‖1 − δ‖∞ ≤ ε: a pass that changes nothing ends the loop.
    double change = 0.0;
    for (int j = 0; j < n; ++j) change = std::max(change, std::abs(1.0 - col_norm[j]));
    for (int i = 0; i < m; ++i) change = std::max(change, std::abs(1.0 - row_norm[i]));
    if (change <= kScalingTolerance) break;
    for (int col = 0; col < n; ++col) {
      for (int k = p.colptr[col]; k < p.colptr[col + 1]; ++k) {
        p.values[k] *= col_norm[p.rowind[k]] * col_norm[col];
      }
      for (int k = a->colptr[col]; k < a->colptr[col + 1]; ++k) {
        a->values[k] *= row_norm[a->rowind[k]] * col_norm[col];
      }
    }
    q->array() *= col_norm.array();
    scaling.d.array() *= col_norm.array();
    scaling.e.array() *= row_norm.array();
    if (rows_only) break;
  }
  if (passes == 0) return scaling;
  // Cost scaling, once after the passes. Done inside every pass (as the paper's Algorithm 2
  // writes it) it fights the column scaling when P is singular with dominant columns (the
  // minimum-snap Hessian): each pass grows c and shrinks D, Ruiz never settles and the scaled
  // problem becomes badly conditioned.
  VectorXd& col_norm_p = col_norm;
  col_norm_p.setZero();
  for (int col = 0; col < n; ++col) AccumulateSymmetricColumn(p, col, &col_norm_p);
  const double mean_p = n > 0 ? col_norm_p.mean() : 0.0;
  const double gamma = 1.0 / LimitScalingNorm(std::max(mean_p, InfNorm(*q)));
  for (double& v : p.values) v *= gamma;
  *q *= gamma;
  scaling.cost_scale *= gamma;
  return scaling;
}

}  // namespace qp_internal
}  // namespace trajlab
