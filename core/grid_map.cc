#include "core/grid_map.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace trajlab {

GridMap::GridMap(int width, int height, double resolution, const Eigen::Vector2d& origin,
                 Occupancy fill)
    : width_(width), height_(height), resolution_(resolution), origin_(origin) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("GridMap: size must be positive, got " + std::to_string(width) +
                                "x" + std::to_string(height));
  }
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw std::invalid_argument("GridMap: resolution must be a positive number of metres per cell");
  }
  if (!origin.allFinite()) throw std::invalid_argument("GridMap: origin must be finite");
  cells_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill);
}

Eigen::Vector2d GridMap::CellCenter(const Cell& c) const {
  return origin_ + resolution_ * Eigen::Vector2d(c.x + 0.5, c.y + 0.5);
}

namespace {

// Far outside any map (sizes are at most 65 536 cells a side) yet safe to add 1 to.
constexpr double kFarCell = 1073741824.0;  // 2^30

}  // namespace

Cell GridMap::WorldToCell(const Eigen::Vector2d& p) const {
  int index[2];
  for (int axis = 0; axis < 2; ++axis) {
    // The quotient can be off by one in either direction next to a border (e.g.
    // (5.7 + 12.5) / 0.05 floors to 363 while Border(364) = 5.699999999999999 <= 5.7), so
    // the floor is corrected against Border itself.
    double q = std::floor((p[axis] - origin_[axis]) / resolution_);
    if (!(q > -kFarCell)) q = -kFarCell;  // NaN too
    if (q > kFarCell) q = kFarCell;
    std::int64_t c = static_cast<std::int64_t>(q);
    if (q > -kFarCell && q < kFarCell) {
      if (p[axis] < Border(axis, c)) --c;
      else if (p[axis] >= Border(axis, c + 1)) ++c;
    }
    index[axis] = static_cast<int>(c);
  }
  return Cell{index[0], index[1]};
}

bool GridMap::ContainsWorld(const Eigen::Vector2d& p) const {
  return p.allFinite() && InBounds(WorldToCell(p));
}

Eigen::Vector2d GridMap::MaxCorner() const {
  return Eigen::Vector2d(Border(0, width_), Border(1, height_));
}

std::size_t GridMap::Count(Occupancy value) const {
  return static_cast<std::size_t>(std::count(cells_.begin(), cells_.end(), value));
}

GridMap GridMap::ResolveUnknown(UnknownPolicy policy) const {
  GridMap out = *this;
  const Occupancy replacement =
      policy == UnknownPolicy::kOccupied ? Occupancy::kOccupied : Occupancy::kFree;
  std::replace(out.cells_.begin(), out.cells_.end(), Occupancy::kUnknown, replacement);
  return out;
}

}  // namespace trajlab
