#include "solvers/qp/internal/certificates.h"

#include <cmath>

namespace trajlab {
namespace qp_internal {

double BoxSupport(const Eigen::VectorXd& direction, double divisor, const Eigen::VectorXd& lower,
                  const Eigen::VectorXd& upper) {
  double support = 0.0;
  for (Eigen::Index i = 0; i < direction.size(); ++i) {
    const double dy = direction[i] / divisor;
    if (dy > 0.0) {
      if (!std::isfinite(upper[i])) return INFINITY;
      support += upper[i] * dy;
    } else if (dy < 0.0) {
      if (!std::isfinite(lower[i])) return INFINITY;
      support += lower[i] * dy;
    }
  }
  return support;
}

bool WithinRecessionCone(const Eigen::VectorXd& v, const Eigen::VectorXd& lower,
                         const Eigen::VectorXd& upper, double eps) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (std::isfinite(upper[i]) && v[i] > eps) return false;
    if (std::isfinite(lower[i]) && v[i] < -eps) return false;
  }
  return true;
}

}  // namespace qp_internal
}  // namespace trajlab
