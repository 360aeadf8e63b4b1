// A safety corridor (paper §2.3, Fig. 2): a chain of axis-aligned boxes of free space, one
// per trajectory segment, where consecutive boxes overlap. The Bezier formulation keeps
// segment j's control points inside box j (eq. 7), so by the convex-hull property the whole
// segment stays inside it.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/cell.h"
#include "core/grid_map.h"
#include "core/status.h"

namespace trajlab {

// Inclusive cell range [min_x, max_x] × [min_y, max_y] of a grid map.
struct CellBox {
  int min_x = 0;
  int min_y = 0;
  int max_x = -1;
  int max_y = -1;

  bool Contains(const Cell& c) const {
    return c.x >= min_x && c.x <= max_x && c.y >= min_y && c.y <= max_y;
  }
  bool Contains(const CellBox& other) const {
    return other.min_x >= min_x && other.max_x <= max_x && other.min_y >= min_y &&
           other.max_y <= max_y;
  }
  int width() const { return max_x - min_x + 1; }
  int height() const { return max_y - min_y + 1; }
  friend bool operator==(const CellBox& a, const CellBox& b) {
    return a.min_x == b.min_x && a.min_y == b.min_y && a.max_x == b.max_x && a.max_y == b.max_y;
  }
};

// The cells two boxes share (empty, width() ≤ 0 or height() ≤ 0, when they are disjoint).
inline CellBox Intersection(const CellBox& a, const CellBox& b) {
  return CellBox{std::max(a.min_x, b.min_x), std::max(a.min_y, b.min_y),
                 std::min(a.max_x, b.max_x), std::min(a.max_y, b.max_y)};
}

// The world rectangle covered by a cell range (cell borders, not centres).
Eigen::AlignedBox2d WorldBox(const GridMap& map, const CellBox& cells);

struct Corridor {
  std::vector<CellBox> cell_boxes;          // on the map the corridor was grown on
  std::vector<Eigen::AlignedBox2d> boxes;   // the same boxes in world metres

  int size() const { return static_cast<int>(boxes.size()); }

  // Junction j is the intersection of boxes j and j+1 (size() - 1 of them).
  Eigen::AlignedBox2d Junction(int j) const { return boxes[j].intersection(boxes[j + 1]); }

  // The segment end points time allocation uses (2 × (size() + 1)): start, the centre of each
  // junction region, goal.
  Eigen::Matrix2Xd Waypoints(const Eigen::Vector2d& start, const Eigen::Vector2d& goal) const;

  // The smallest side of any junction region, metres (+∞ for a single box).
  double MinJunctionWidth() const;

  // Checks the guarantees the formulation relies on: every box free on `map`, consecutive
  // boxes overlap with positive area, start in the first box, goal in the last. Returns an
  // empty string when they hold, else what is violated and where.
  std::string Verify(const GridMap& map, const Eigen::Vector2d& start,
                     const Eigen::Vector2d& goal) const;
};

struct CorridorResult {
  Status status = Status::kSolverError;
  std::string message;
  Corridor corridor;
  int candidate_boxes = 0;  // boxes grown before the chain was selected (generator-specific)
  double time_s = 0.0;
};

}  // namespace trajlab
