// The pieces of the infeasibility certificates (OSQP paper §3.4, eqs. 13–14; docs/qp.md,
// "Infeasibility") that admm, ipm and ceres test alike on their own iterates:
//  - primal infeasibility: a direction δy with Aᵀδy ≈ 0 and support σ(δy) < 0 (Farkas);
//  - dual infeasibility (unboundedness): δx with Pδx ≈ 0, qᵀδx < 0 and Aδx in the recession
//    cone of [l, u].
// How each backend forms δy, δx and scales ε stays with its algorithm.
#pragma once

#include <Eigen/Core>

namespace trajlab {
namespace qp_internal {

// Support function of the box [lower, upper] at δy = direction / divisor,
//   σ(δy) = Σ upperᵢ·δyᵢ⁺ + lowerᵢ·δyᵢ⁻,
// or +∞ when a component pushes against an infinite side (δyᵢ > 0 with upperᵢ = +∞, δyᵢ < 0
// with lowerᵢ = −∞): no Farkas certificate then. divisor = 1 tests `direction` itself.
double BoxSupport(const Eigen::VectorXd& direction, double divisor, const Eigen::VectorXd& lower,
                  const Eigen::VectorXd& upper);

// True when every component of v = Aδx lies in the recession cone of [lowerᵢ, upperᵢ] up to
// eps: vᵢ ≤ eps where upperᵢ is finite, vᵢ ≥ −eps where lowerᵢ is finite.
bool WithinRecessionCone(const Eigen::VectorXd& v, const Eigen::VectorXd& lower,
                         const Eigen::VectorXd& upper, double eps);

}  // namespace qp_internal
}  // namespace trajlab
