// Ruiz equilibration of a QP in CSC form with cost scaling (OSQP paper §5.1, Algorithm 2;
// docs/qp.md, "Scaling"): P̄ = c·D·P·D, Ā = E·A·D, q̄ = c·D·q, with the bounds scaled by E by
// the caller. Used by admm; the deviations from the paper are explained in the .cc file.
#pragma once

#include <Eigen/Core>

#include "solvers/qp/internal/sparse_kernels.h"

namespace trajlab {
namespace qp_internal {

struct RuizScaling {
  Eigen::VectorXd d;        // D: variable scaling (n)
  Eigen::VectorXd e;        // E: row scaling (m)
  double cost_scale = 1.0;  // c
};

// Runs up to `passes` Ruiz passes on M = [P, Aᵀ; A, 0] (each divides every row/column by the
// square root of its ∞-norm; with variable_scaling = false D stays I and one exact pass sets
// E = diag(1/‖Aᵢ‖∞)), then scales the cost once. `p_upper` (P's upper triangle), `a` and `q`
// are scaled in place. passes = 0 leaves everything unscaled (D = I, E = I, c = 1).
RuizScaling RuizEquilibrate(int passes, bool variable_scaling, Csc* p_upper, Csc* a,
                            Eigen::VectorXd* q);

}  // namespace qp_internal
}  // namespace trajlab
