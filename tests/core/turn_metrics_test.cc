// Turn counts on curves whose turns are known by construction.
#include "core/turn_metrics.h"

#include <cmath>

#include <gtest/gtest.h>

namespace trajlab {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(SteepTurns, PolylineCorners) {
  Eigen::Matrix2Xd square(2, 5);  // three 90° corners, no turn at the ends
  square << 0, 1, 1, 0, 0,  //
      0, 0, 1, 1, 2;
  // (0,0)->(1,0)->(1,1)->(0,1)->(0,2): left, left, right.
  EXPECT_EQ(CountSteepTurns(square), 3);
  Eigen::Matrix2Xd gentle(2, 3);  // a 20° bend is not steep at the 30° threshold
  gentle << 0, 1, 1 + std::cos(20 * kPi / 180), 0, 0, std::sin(20 * kPi / 180);
  EXPECT_EQ(CountSteepTurns(gentle), 0);
  // A grid staircase: two 45° steps one cell apart are one 90° turn when merged.
  Eigen::Matrix2Xd stairs(2, 4);
  stairs << 0, 5, 6, 6, 0, 0, 1, 6;
  EXPECT_EQ(CountSteepTurns(stairs), 2);
  TurnOptions merge;
  merge.merge_distance = 1.5;
  EXPECT_EQ(CountSteepTurns(stairs, merge), 1);
  // A chain of four 20° vertices 1 m apart (each within 1.5 m of the previous one): one 80°
  // turn, though its first and last vertices are 3 m apart. Without merging: none is steep.
  Eigen::Matrix2Xd arc(2, 6);
  double heading = 0.0;
  arc.col(0) = Eigen::Vector2d::Zero();
  for (int i = 1; i < 6; ++i) {
    arc.col(i) = arc.col(i - 1) + Eigen::Vector2d(std::cos(heading), std::sin(heading));
    heading += 20 * kPi / 180;
  }
  EXPECT_EQ(CountSteepTurns(arc), 0);
  EXPECT_EQ(CountSteepTurns(arc, merge), 1);
  Eigen::Matrix2Xd repeated(2, 4);  // duplicates are ignored
  repeated << 0, 1, 1, 2, 0, 0, 0, 0;
  EXPECT_EQ(CountSteepTurns(repeated), 0);
}

// Velocity of a path of straight lines joined by circular arcs of radius r, driven at
// constant speed; `arcs` gives each arc's signed angle.
Eigen::Matrix2Xd ArcPathVelocities(const std::vector<double>& arcs, double r, double speed,
                                   double dt) {
  std::vector<Eigen::Vector2d> v;
  double heading = 0.0;
  auto straight = [&](double length) {
    for (double s = 0; s < length; s += speed * dt) {
      v.emplace_back(speed * std::cos(heading), speed * std::sin(heading));
    }
  };
  straight(1.0);
  for (double angle : arcs) {
    const double length = std::abs(angle) * r;
    const double rate = (angle > 0 ? 1 : -1) / r;  // dθ/ds
    for (double s = 0; s < length; s += speed * dt) {
      heading += rate * speed * dt;
      v.emplace_back(speed * std::cos(heading), speed * std::sin(heading));
    }
    straight(1.0);
  }
  Eigen::Matrix2Xd out(2, static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = v[i];
  return out;
}

TEST(SmoothTurns, ArcsAboveCurvatureAndAngleThresholds) {
  const double dt = 0.01;
  // Radius 0.5 m (κ = 2): left 90°, right 90°, left 10° (too small an angle).
  EXPECT_EQ(CountSmoothTurns(ArcPathVelocities({kPi / 2, -kPi / 2, 10 * kPi / 180}, 0.5, 0.25, dt),
                             dt),
            2);
  // Radius 5 m (κ = 0.2 < 0.5): a wide sweep is not a turn.
  EXPECT_EQ(CountSmoothTurns(ArcPathVelocities({kPi / 2}, 5.0, 0.25, dt), dt), 0);
  // A left arc directly followed by a right arc (an S-bend) is two turns.
  Eigen::Matrix2Xd s_bend = ArcPathVelocities({kPi / 3, -kPi / 3}, 0.5, 0.25, dt);
  EXPECT_EQ(CountSmoothTurns(s_bend, dt), 2);
  // Standing still has no heading: no turns.
  EXPECT_EQ(CountSmoothTurns(Eigen::Matrix2Xd::Zero(2, 100), dt), 0);
}

}  // namespace
}  // namespace trajlab
