#include "core/corridor.h"

#include <limits>
#include <sstream>

namespace trajlab {

Eigen::AlignedBox2d WorldBox(const GridMap& map, const CellBox& cells) {
  const Eigen::Vector2d lo(map.Border(0, cells.min_x), map.Border(1, cells.min_y));
  const Eigen::Vector2d hi(map.Border(0, cells.max_x + 1), map.Border(1, cells.max_y + 1));
  return Eigen::AlignedBox2d(lo, hi);
}

Eigen::Matrix2Xd Corridor::Waypoints(const Eigen::Vector2d& start,
                                     const Eigen::Vector2d& goal) const {
  Eigen::Matrix2Xd points(2, size() + 1);
  points.col(0) = start;
  for (int j = 0; j + 1 < size(); ++j) points.col(j + 1) = Junction(j).center();
  points.col(size()) = goal;
  return points;
}

double Corridor::MinJunctionWidth() const {
  double width = std::numeric_limits<double>::infinity();
  for (int j = 0; j + 1 < size(); ++j) width = std::min(width, Junction(j).sizes().minCoeff());
  return width;
}

std::string Corridor::Verify(const GridMap& map, const Eigen::Vector2d& start,
                             const Eigen::Vector2d& goal) const {
  std::ostringstream os;
  if (boxes.empty()) return "the corridor has no boxes";
  if (boxes.size() != cell_boxes.size()) return "cell and world boxes differ in number";
  for (std::size_t j = 0; j < cell_boxes.size(); ++j) {
    const CellBox& b = cell_boxes[j];
    if (b.width() <= 0 || b.height() <= 0 || !map.InBounds(b.min_x, b.min_y) ||
        !map.InBounds(b.max_x, b.max_y)) {
      os << "box " << j << " is empty or leaves the map";
      return os.str();
    }
    for (int y = b.min_y; y <= b.max_y; ++y) {
      for (int x = b.min_x; x <= b.max_x; ++x) {
        if (!map.IsFree(x, y)) {
          os << "box " << j << " contains the blocked cell (" << x << ", " << y << ")";
          return os.str();
        }
      }
    }
    if (j + 1 < boxes.size()) {
      const Eigen::AlignedBox2d junction = boxes[j].intersection(boxes[j + 1]);
      if (junction.isEmpty() || junction.volume() <= 0.0) {
        os << "boxes " << j << " and " << j + 1 << " do not overlap with positive area";
        return os.str();
      }
    }
  }
  if (!boxes.front().contains(start)) {
    os << "the start (" << start.x() << ", " << start.y() << ") is outside the first box";
    return os.str();
  }
  if (!boxes.back().contains(goal)) {
    os << "the goal (" << goal.x() << ", " << goal.y() << ") is outside the last box";
    return os.str();
  }
  return {};
}

}  // namespace trajlab
