#include "core/inflation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace trajlab {
namespace {

void CheckRadius(double radius_m) {
  if (!(radius_m >= 0.0) || !std::isfinite(radius_m)) {
    throw std::invalid_argument("InflateObstacles: radius must be a finite number >= 0, got " +
                                std::to_string(radius_m));
  }
}

// Squared gap (cells²) between the square of free cell (x, y) and the nearest blocked
// square: the smallest centre distance to a blocked cell from the cell or one of its 3×3
// neighbours (see InflationCriterion::kFootprint). Neighbours outside the map are skipped:
// the in-map neighbour next to one is at least as close to every cell of the map.
double SquaredGapToBlocked(const std::vector<double>& squared, int width, int height, int x,
                           int y) {
  double gap = squared[static_cast<std::size_t>(y) * width + x];
  for (int ny = std::max(y - 1, 0); ny <= std::min(y + 1, height - 1); ++ny) {
    const std::size_t row = static_cast<std::size_t>(ny) * width;
    for (int nx = std::max(x - 1, 0); nx <= std::min(x + 1, width - 1); ++nx) {
      gap = std::min(gap, squared[row + nx]);
    }
  }
  return gap;
}

}  // namespace

GridMap InflateObstacles(const GridMap& map, double radius_m, InflationCriterion criterion,
                         bool outside_is_blocked) {
  CheckRadius(radius_m);
  if (radius_m == 0.0 || map.empty()) return map;
  DistanceFieldOptions options;
  options.outside_is_blocked = outside_is_blocked;
  return InflateObstacles(map, DistanceField(map, options), radius_m, criterion);
}

GridMap InflateObstacles(const GridMap& map, const DistanceField& field, double radius_m,
                         InflationCriterion criterion) {
  CheckRadius(radius_m);
  if (field.width() != map.width() || field.height() != map.height()) {
    throw std::invalid_argument("InflateObstacles: distance field size " +
                                std::to_string(field.width()) + "x" +
                                std::to_string(field.height()) + " does not match the map's " +
                                std::to_string(map.width()) + "x" + std::to_string(map.height()));
  }
  GridMap out = map;
  if (radius_m == 0.0 || map.empty()) return out;
  const double radius_cells = radius_m / map.resolution();
  const std::vector<double>& squared = field.squared_cells_to_blocked();
  const std::vector<Occupancy>& cells = map.cells();
  const int w = map.width();
  const int h = map.height();
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      if (cells[i] != Occupancy::kFree) continue;  // blocked cells keep their own value
      bool inflate = false;
      if (criterion == InflationCriterion::kCellCentres) {
        inflate = WithinInflationRadius(squared[i], radius_cells);
      } else {
        // The exterior starts right at the map's border: the gap from cell x to column −1
        // is x cells.
        const double to_edge = std::min({x, w - 1 - x, y, h - 1 - y});
        inflate = FootprintOverlaps(SquaredGapToBlocked(squared, w, h, x, y), radius_cells) ||
                  (field.outside_is_blocked() && FootprintOverlaps(to_edge * to_edge, radius_cells));
      }
      if (inflate) out.Set(Cell{x, y}, Occupancy::kOccupied);
    }
  }
  return out;
}

}  // namespace trajlab
