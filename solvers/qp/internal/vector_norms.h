// ‖v‖∞ as every QP backend measures residuals and certificates (docs/qp.md, "Termination").
#pragma once

#include <Eigen/Core>

namespace trajlab {
namespace qp_internal {

// max |vᵢ|, 0 for an empty vector (Eigen's maxCoeff is undefined there).
inline double InfNorm(const Eigen::VectorXd& v) {
  return v.size() > 0 ? v.cwiseAbs().maxCoeff() : 0.0;
}

}  // namespace qp_internal
}  // namespace trajlab
