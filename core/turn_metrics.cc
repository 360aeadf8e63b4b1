#include "core/turn_metrics.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/polynomial_trajectory.h"

namespace trajlab {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Heading change from direction a to direction b in (−π, π].
double TurnAngle(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
}

}  // namespace

int CountSteepTurns(const Eigen::Matrix2Xd& polyline, const TurnOptions& options) {
  std::vector<Eigen::Vector2d> points;
  for (Eigen::Index i = 0; i < polyline.cols(); ++i) {
    if (points.empty() || (polyline.col(i) - points.back()).norm() > 1e-12) {
      points.push_back(polyline.col(i));
    }
  }
  int turns = 0;
  double pending = 0.0;         // heading change of the turn being accumulated
  double pending_start = -1.0;  // arc length of its last vertex (−1: no pending turn)
  double arc = 0.0;
  auto close_pending = [&] {
    if (pending_start >= 0.0 && std::abs(pending) >= options.min_turn_angle) ++turns;
    pending = 0.0;
    pending_start = -1.0;
  };
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    arc += (points[i] - points[i - 1]).norm();
    const double angle = TurnAngle(points[i] - points[i - 1], points[i + 1] - points[i]);
    if (std::abs(angle) < 1e-9) continue;
    // Merged with the pending turn when within merge_distance of its LAST vertex (consecutive
    // vertices closer than that are one turn, however long the chain).
    if (pending_start >= 0.0 && arc - pending_start > options.merge_distance) close_pending();
    pending_start = arc;
    pending += angle;
  }
  close_pending();
  return turns;
}

int CountSmoothTurns(const Eigen::Matrix2Xd& velocities, double dt, const TurnOptions& options) {
  int turns = 0;
  double accumulated = 0.0;  // heading change along the current arc
  int arc_sign = 0;          // sign of the curvature along it (0: not in an arc)
  bool have_previous = false;
  Eigen::Vector2d previous = Eigen::Vector2d::Zero();
  auto close_arc = [&] {
    if (arc_sign != 0 && std::abs(accumulated) >= options.min_turn_angle) ++turns;
    arc_sign = 0;
    accumulated = 0.0;
  };
  for (Eigen::Index i = 0; i < velocities.cols(); ++i) {
    const Eigen::Vector2d v = velocities.col(i);
    const double speed = v.norm();
    if (speed < options.min_speed) {
      close_arc();
      have_previous = false;
      continue;
    }
    if (have_previous) {
      const double dtheta = TurnAngle(previous, v);
      const double ds = 0.5 * (speed + previous.norm()) * dt;
      const double curvature = ds > 0.0 ? dtheta / ds : 0.0;
      const int sign = curvature > 0.0 ? 1 : -1;
      if (std::abs(curvature) >= options.min_curvature) {
        if (arc_sign != 0 && sign != arc_sign) close_arc();
        arc_sign = sign;
        accumulated += dtheta;
      } else {
        close_arc();
      }
    }
    previous = v;
    have_previous = true;
  }
  close_arc();
  return turns;
}

int CountSmoothTurns(const PolynomialTrajectory& trajectory, const TurnOptions& options) {
  if (trajectory.empty() || trajectory.dimension() != 2) return 0;
  const double total = trajectory.total_duration();
  const int count = std::max(2, static_cast<int>(std::ceil(total / options.sample_spacing)) + 1);
  const Eigen::MatrixXd v = trajectory.Sample(count, 1);
  return CountSmoothTurns(Eigen::Matrix2Xd(v), total / (count - 1), options);
}

}  // namespace trajlab
