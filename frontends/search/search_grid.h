// Internal to frontends/search: the map as the searches see it. A copy of the passability
// with a one-cell blocked border (one shared border column: the cell right of a row's last
// cell is the border cell left of the next row's first), so neighbours and jumps never need
// bounds checks, and node ids are plain indices into flat arrays.
//
// Prepare() rebuilds only when the map's size or content differs from the last one (a
// memcmp of the occupancy bytes), so repeated queries on one map pay nothing but that check.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/cell.h"
#include "core/grid_map.h"

namespace trajlab {

// Exact-enough integer move costs: one cell = 2^32 units, so √2 is rounded to 1 part in
// 2^33 and ties between equal paths are exact (doubles would break ties at random).
inline constexpr std::uint64_t kCardinalCost = std::uint64_t{1} << 32;
inline constexpr std::uint64_t kDiagonalCost = 6074001000ULL;  // round(2^32 · √2)

class SearchGrid {
 public:
  // Returns true when it rebuilt (the map differs from the previous one).
  bool Prepare(const GridMap& map);
  // Changes at every rebuild: per-map tables derived from this grid (jps) keep the version
  // they were built from, so a rebuild through any caller is noticed.
  std::uint64_t version() const { return version_; }

  int width() const { return width_; }    // of the map, cells
  int height() const { return height_; }
  int stride() const { return stride_; }  // id difference between vertically adjacent cells
  std::size_t node_count() const { return free_.size(); }

  std::int32_t Id(const Cell& c) const { return (c.y + 1) * stride_ + c.x + 1; }
  // Padded coordinates (map coordinates + 1); the searches only need their differences.
  int PaddedX(std::int32_t id) const { return id % stride_; }
  int PaddedY(std::int32_t id) const { return id / stride_; }
  Cell CellOf(std::int32_t id) const { return Cell{id % stride_ - 1, id / stride_ - 1}; }

  bool Free(std::int32_t id) const { return free_[static_cast<std::size_t>(id)] != 0; }
  const std::uint8_t* free_data() const { return free_.data(); }

  // The 8 moves as (dx, dy) and id offsets. Order: E, N, W, S, then NE, NW, SW, SE, so
  // diagonal k = 4 + i lies between cardinals i and (i + 1) % 4.
  static constexpr std::array<int, 8> kDx = {1, 0, -1, 0, 1, -1, -1, 1};
  static constexpr std::array<int, 8> kDy = {0, 1, 0, -1, 1, 1, -1, -1};
  const std::array<std::int32_t, 8>& offsets() const { return offsets_; }

 private:
  int width_ = 0;
  int height_ = 0;
  int stride_ = 0;
  std::vector<Occupancy> source_;   // the map's cells this grid was built from
  std::vector<std::uint8_t> free_;  // 1 = free, 0 = blocked or border; (width+1)·(height+2)
  std::array<std::int32_t, 8> offsets_{};
  std::uint64_t version_ = 0;
};

// Octile (8-connected) or Manhattan (4-connected) distance in integer cost units between
// cells |dx|, |dy| apart: the exact cost of an obstacle-free path, hence consistent.
inline std::uint64_t GridDistance(int dx, int dy, bool eight_connected) {
  const std::uint64_t ax = static_cast<std::uint64_t>(dx < 0 ? -dx : dx);
  const std::uint64_t ay = static_cast<std::uint64_t>(dy < 0 ? -dy : dy);
  if (!eight_connected) return (ax + ay) * kCardinalCost;
  const std::uint64_t lo = ax < ay ? ax : ay;
  const std::uint64_t hi = ax < ay ? ay : ax;
  return (hi - lo) * kCardinalCost + lo * kDiagonalCost;
}

}  // namespace trajlab
