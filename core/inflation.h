// Robot-footprint inflation of an occupancy grid (a disc robot of radius ρ becomes a point
// on the inflated map), computed from the exact distance field of distance_field.h.
//
// Kept apart from DistanceField because it is a different operation (map -> map) that the
// search and corridor stages call on their own; it only reads the field's squared
// distances, and callers that already hold a field can pass it in to avoid a recompute.
#pragma once

#include "core/distance_field.h"
#include "core/grid_map.h"

namespace trajlab {

// Relative slack on the radius so that a radius that is a whole number of cells in
// decimal (0.15 m at 0.05 m/cell: 0.15 / 0.05 = 2.9999999999999996 in binary) behaves as
// written. Far below any physical meaning (1e-10 m on a 0.2 m radius).
inline constexpr double kInflationRadiusSlack = 1e-9;

// What "within the radius" means for a free cell.
enum class InflationCriterion {
  // The footprint guarantee: the free cell stays free only when a disc of radius ρ centred
  // ANYWHERE in its square (borders included) is at distance >= ρ from every blocked
  // cell's square (and from the map's exterior when the field counts it as blocked). The
  // gap between two cell squares whose cells differ by (dx, dy) is
  // (max(|dx| − 1, 0), max(|dy| − 1, 0)) cells, i.e. the centre distance from a 3×3
  // neighbour of the cell to the blocked cell.
  kFootprint,
  // Centre to centre: a free cell whose centre lies within ρ of a blocked centre. Looser by
  // up to a cell; only the home generator's connectivity guarantee is stated with it.
  kCellCentres,
};

// True when a squared distance (cells²) falls short of the radius (cells) for
// kFootprint: touching (distance exactly ρ) is allowed.
inline bool FootprintOverlaps(double squared_gap_cells, double radius_cells) {
  return squared_gap_cells < radius_cells * radius_cells * (1.0 - kInflationRadiusSlack);
}

// True when a squared centre distance (cells²) lies within the radius (cells) for
// kCellCentres. The one definition shared with the generator's incremental inflation.
inline bool WithinInflationRadius(double squared_cells, double radius_cells) {
  return squared_cells <= radius_cells * radius_cells * (1.0 + kInflationRadiusSlack);
}

// A copy of `map` in which every free cell that fails the criterion for `radius_m` becomes
// kOccupied (blocked = not kFree, so unknown counts as blocked). Blocked cells keep their
// value, so radius 0 returns an exact copy. With kFootprint the exterior of the map counts
// as blocked unless `outside_is_blocked` is false. A negative or non-finite radius is a
// programming error (callers validate their options) and throws std::invalid_argument.
GridMap InflateObstacles(const GridMap& map, double radius_m,
                         InflationCriterion criterion = InflationCriterion::kFootprint,
                         bool outside_is_blocked = true);

// The same with a field already computed for `map` (same size; throws
// std::invalid_argument otherwise); the exterior is blocked when the field says so.
GridMap InflateObstacles(const GridMap& map, const DistanceField& field, double radius_m,
                         InflationCriterion criterion = InflationCriterion::kFootprint);

}  // namespace trajlab
