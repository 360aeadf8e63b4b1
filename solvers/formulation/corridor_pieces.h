// Several Bezier pieces per corridor box (formulation[bezier_corridor].max_piece_length).
//
// The paper gives every box one segment (§2.3). A rest-to-rest segment of degree 7 with
// boundary order 3 has only its middle control points free, and eq. 8 bounds the hodograph's
// control points, not the curve: on a single straight segment the velocity hodograph is
// 7L/T·b_{6,3}(τ), whose control point 7L/T is 3.2× the curve's peak 2.19L/T. Long segments are
// therefore much slower than the limits allow. Splitting the segment of box j into k_j pieces
// that all stay in box j (same corridor rows, continuity at the new joints) gives the QP more
// control points where the speed profile needs them, and every guarantee still holds piece
// by piece (each piece in its box, each hodograph hull within the limits).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/corridor.h"

namespace trajlab {

struct CorridorPieces {
  Corridor corridor;        // box j of the given corridor repeated pieces[j] times
  Eigen::Matrix2Xd points;  // 2 × (pieces + 1): start, the piece end points, goal
  std::vector<int> pieces;  // per box of the given corridor, ≥ 1
};

// Box j's segment, from waypoint w_j to w_{j+1} (Corridor::Waypoints), becomes
// k_j = max(1, ⌈|w_{j+1} − w_j| / max_piece_length⌉) pieces whose end points divide the
// straight line evenly (inside box j: it is convex and holds w_j and w_{j+1}).
// max_piece_length ≤ 0 or +∞: one piece per box (the paper).
CorridorPieces SplitCorridor(const Corridor& corridor, const Eigen::Vector2d& start,
                             const Eigen::Vector2d& goal, double max_piece_length);

}  // namespace trajlab
