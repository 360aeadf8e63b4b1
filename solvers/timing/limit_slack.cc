#include "solvers/timing/limit_slack.h"

#include <algorithm>
#include <cmath>

#include "solvers/formulation/limit_polygon.h"

namespace trajlab {
namespace {

// max over the control points of a hodograph of their size relative to `limit`.
double Usage(const BezierSegment& hodograph, double limit, const KinematicLimits& limits) {
  if (!(limit > 0.0)) return 0.0;
  const Eigen::MatrixXd& points = hodograph.control_points();
  double usage = 0.0;
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    if (limits.euclidean() && points.rows() == 2) {
      usage = std::max(usage, LimitPolygonRatio(limits.polygon_sides, limit,
                                                Eigen::Vector2d(points(0, i), points(1, i))));
    } else {
      usage = std::max(usage, points.col(i).cwiseAbs().maxCoeff() / limit);
    }
  }
  return usage;
}

}  // namespace

std::vector<double> RetimingRatios(const BezierTrajectory& trajectory,
                                   const KinematicLimits& limits) {
  std::vector<double> ratios;
  ratios.reserve(trajectory.segments().size());
  for (const BezierSegment& segment : trajectory.segments()) {
    const BezierSegment velocity = segment.Hodograph();
    const BezierSegment acceleration = velocity.Hodograph();
    const double u_v = Usage(velocity, limits.v_max, limits);
    const double u_a = Usage(acceleration, limits.a_max, limits);
    ratios.push_back(std::max(u_v, std::sqrt(std::max(u_a, 0.0))));
  }
  return ratios;
}

}  // namespace trajlab
