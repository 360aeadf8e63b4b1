// The exact distance from a point or an axis-aligned rectangle to the blocked part of a grid
// map: the union of its blocked cell squares (not centres), plus the map's exterior when it
// counts as blocked. What the robot's footprint guarantee is checked against: a disc of
// radius ρ centred anywhere in a rectangle misses every blocked square exactly when the
// rectangle's distance is >= ρ.
#pragma once

#include <Eigen/Core>

#include "core/grid_map.h"

namespace trajlab {

class FootprintClearance {
 public:
  // `map` is the resolved (unknown = blocked) map and must outlive this object.
  FootprintClearance(const GridMap& map, bool outside_is_blocked)
      : map_(map), outside_is_blocked_(outside_is_blocked) {}

  // min(search_radius_m, the Euclidean distance from the closed rectangle [lo, hi] to the
  // nearest blocked square or the exterior), metres; 0 when they overlap or touch. Only the
  // cells within search_radius_m of the rectangle are read, so the cost is the number of
  // cells of the rectangle grown by that radius. Non-finite input gives 0.
  double Distance(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                  double search_radius_m) const;
  double Distance(const Eigen::Vector2d& point, double search_radius_m) const {
    return Distance(point, point, search_radius_m);
  }
  const GridMap& map() const { return map_; }

 private:
  const GridMap& map_;
  bool outside_is_blocked_;
};

}  // namespace trajlab
