// Eq. 8 for Euclidean limits (robot.limits: euclidean, KinematicLimits::kEuclidean) as
// linear rows: the disc ‖h‖ ≤ L in which every control point h of the velocity (acceleration,
// jerk) hodograph must lie is replaced by the regular K-gon INSCRIBED in it,
//
//   face k = 0..K−1:  n_k·h ≤ L·cos(π/K),   n_k = (cos θ_k, sin θ_k),  θ_k = (2k+1)π/K,
//
// whose vertices lie on the circle of radius L at the angles 2kπ/K (on both axes when 4 | K,
// and on the diagonals when 8 | K, the directions a grid path mostly takes). By the convex
// hull property of Bezier curves the whole hodograph then lies in the polygon, inside the
// disc: ‖v(t)‖ ≤ L for all t. It is conservative: in the direction of a face's midpoint only
// L·cos(π/K) is allowed (K = 16: 0.981 L; K = 32: 0.995 L), and the control points, not the
// curve, are bounded (the same conservatism as the per-axis form of eq. 8).
//
// For even K, faces k and k + K/2 are opposite (n_{k+K/2} = −n_k): they form ONE two-sided row
// −L cos(π/K) ≤ n_k·h ≤ L cos(π/K), so an even K costs K/2 rows per control point; an odd K
// costs K one-sided rows.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace trajlab {

struct LimitPolygonRow {
  Eigen::Vector2d normal;  // n_k, unit length
  bool two_sided = false;  // also −n_k·h ≤ L cos(π/K) (face k + K/2; every row when K is even)
};

// The rows of the K-gon, K ≥ 3: faces 0..K/2−1 two-sided for even K, faces 0..K−1 one-sided
// for odd K.
std::vector<LimitPolygonRow> LimitPolygonRows(int sides);

// n_k of face k (any integer k, taken modulo K).
Eigen::Vector2d LimitPolygonNormal(int sides, int face);

// cos(π/K): the polygon's inradius as a fraction of its circumradius L (the row bound / L).
double LimitPolygonInradius(int sides);

// max_k n_k·h / (L cos(π/K)) over the K faces: ≤ 1 exactly when h lies in the K-gon of
// circumradius L = `radius` > 0.
double LimitPolygonRatio(int sides, double radius, const Eigen::Vector2d& h);

}  // namespace trajlab
