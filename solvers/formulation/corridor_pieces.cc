#include "solvers/formulation/corridor_pieces.h"

#include <algorithm>
#include <cmath>

namespace trajlab {

CorridorPieces SplitCorridor(const Corridor& corridor, const Eigen::Vector2d& start,
                             const Eigen::Vector2d& goal, double max_piece_length) {
  CorridorPieces out;
  const Eigen::Matrix2Xd waypoints = corridor.Waypoints(start, goal);
  const bool split = max_piece_length > 0.0 && std::isfinite(max_piece_length);
  const int boxes = corridor.size();
  out.pieces.assign(static_cast<std::size_t>(boxes), 1);
  int total = 0;
  for (int j = 0; j < boxes; ++j) {
    if (split) {
      const double length = (waypoints.col(j + 1) - waypoints.col(j)).norm();
      out.pieces[j] = std::max(1, static_cast<int>(std::ceil(length / max_piece_length - 1e-9)));
    }
    total += out.pieces[j];
  }
  if (total == boxes) {  // nothing split: the corridor as it is
    out.corridor = corridor;
    out.points = waypoints;
    return out;
  }
  out.points.resize(2, total + 1);
  out.corridor.boxes.reserve(total);
  out.corridor.cell_boxes.reserve(total);
  int column = 0;
  for (int j = 0; j < boxes; ++j) {
    const int k = out.pieces[j];
    for (int i = 0; i < k; ++i) {
      const double f = static_cast<double>(i) / k;
      out.points.col(column++) = (1.0 - f) * waypoints.col(j) + f * waypoints.col(j + 1);
      out.corridor.boxes.push_back(corridor.boxes[j]);
      if (j < static_cast<int>(corridor.cell_boxes.size())) {
        out.corridor.cell_boxes.push_back(corridor.cell_boxes[j]);
      }
    }
  }
  out.points.col(column) = waypoints.col(boxes);
  return out;
}

}  // namespace trajlab
