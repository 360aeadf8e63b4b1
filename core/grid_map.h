// Occupancy grid: the map every planner stage works on.
//
// Storage is row-major with cell (x, y) at index y * width + x. Cell (0, 0)'s lower-left
// corner sits at the world point `origin` (metres); cell (x, y) covers
// [origin.x + x*res, origin.x + (x+1)*res) x [origin.y + y*res, origin.y + (y+1)*res).
// ROS maps put image row 0 at the top, so their reader stores image row r as y = H-1-r;
// MovingAI maps are stored with y = row (their scenario files use row indices), with
// resolution 1 and origin (0, 0), so a cell's world coordinates equal its indices.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/cell.h"

namespace trajlab {

enum class Occupancy : std::uint8_t { kFree = 0, kOccupied = 1, kUnknown = 2 };

// What unknown cells become when a map is resolved for planning.
enum class UnknownPolicy { kOccupied, kFree };

class GridMap {
 public:
  GridMap() = default;
  // Throws std::invalid_argument for non-positive sizes or resolution, or non-finite origin.
  GridMap(int width, int height, double resolution, const Eigen::Vector2d& origin,
          Occupancy fill = Occupancy::kFree);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  const Eigen::Vector2d& origin() const { return origin_; }
  std::size_t size() const { return cells_.size(); }
  bool empty() const { return cells_.empty(); }

  bool InBounds(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  bool InBounds(const Cell& c) const { return InBounds(c.x, c.y); }
  std::size_t Index(const Cell& c) const {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(c.x);
  }
  Cell CellOf(std::size_t index) const {
    return Cell{static_cast<int>(index % static_cast<std::size_t>(width_)),
                static_cast<int>(index / static_cast<std::size_t>(width_))};
  }

  // Unchecked access (callers check InBounds); At() of an out-of-bounds cell is a bug.
  Occupancy At(const Cell& c) const { return cells_[Index(c)]; }
  void Set(const Cell& c, Occupancy value) { cells_[Index(c)] = value; }
  // Only kFree cells are traversable; resolve unknown cells first with ResolveUnknown.
  bool IsFree(const Cell& c) const { return InBounds(c) && At(c) == Occupancy::kFree; }
  bool IsFree(int x, int y) const { return IsFree(Cell{x, y}); }

  const std::vector<Occupancy>& cells() const { return cells_; }

  // World coordinate of cell border `index` along `axis` (0 = x, 1 = y): origin + index·r.
  // The one formula for cell edges: WorldToCell, WorldBox and every box edge use it, so a
  // point and the world box of its cell agree exactly (no tolerance: 1.9 m is compared with
  // the border as computed, not with its decimal value).
  double Border(int axis, std::int64_t index) const {
    return origin_[axis] + static_cast<double>(index) * resolution_;
  }
  // World <-> cell. CellCenter is the centre of the cell. WorldToCell returns the cell c with
  // Border(c) <= p < Border(c + 1) on each axis, so a point on a border belongs to the cell
  // above/right of it. It does not check bounds; coordinates beyond ±2^30 cells (or NaN)
  // are clamped to ±2^30, which is outside every map.
  Eigen::Vector2d CellCenter(const Cell& c) const;
  Cell WorldToCell(const Eigen::Vector2d& p) const;
  bool ContainsWorld(const Eigen::Vector2d& p) const;
  // World extent [min corner, max corner] of the whole map.
  Eigen::Vector2d MinCorner() const { return origin_; }
  Eigen::Vector2d MaxCorner() const;

  std::size_t Count(Occupancy value) const;

  // A copy in which every unknown cell is replaced according to the policy.
  GridMap ResolveUnknown(UnknownPolicy policy) const;

 private:
  int width_ = 0;
  int height_ = 0;
  double resolution_ = 1.0;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  std::vector<Occupancy> cells_;
};

}  // namespace trajlab
