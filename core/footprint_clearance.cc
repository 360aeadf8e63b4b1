#include "core/footprint_clearance.h"

#include <algorithm>
#include <cmath>

namespace trajlab {

double FootprintClearance::Distance(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                                    double search_radius_m) const {
  if (!lo.allFinite() || !hi.allFinite() || map_.empty()) return 0.0;
  const double cap = std::max(search_radius_m, 0.0);
  double best = cap;
  const Eigen::Vector2d map_lo = map_.MinCorner();
  const Eigen::Vector2d map_hi = map_.MaxCorner();
  if (outside_is_blocked_) {
    // The exterior: 0 when the rectangle reaches past the edge, else the gap to the edge.
    const double to_edge =
        std::min((lo - map_lo).minCoeff(), (map_hi - hi).minCoeff());
    best = std::min(best, std::max(to_edge, 0.0));
    if (best <= 0.0) return 0.0;
  }
  // Every cell whose square can be closer than `best`: those meeting [lo − best, hi + best].
  const Cell first = map_.WorldToCell(lo - Eigen::Vector2d::Constant(best));
  const Cell last = map_.WorldToCell(hi + Eigen::Vector2d::Constant(best));
  const int x0 = std::max(first.x, 0);
  const int y0 = std::max(first.y, 0);
  const int x1 = std::min(last.x, map_.width() - 1);
  const int y1 = std::min(last.y, map_.height() - 1);
  double best_squared = best * best;
  for (int y = y0; y <= y1; ++y) {
    const double cell_lo_y = map_.Border(1, y);
    const double cell_hi_y = map_.Border(1, y + 1);
    const double dy = std::max({cell_lo_y - hi.y(), lo.y() - cell_hi_y, 0.0});
    if (dy * dy >= best_squared) continue;
    for (int x = x0; x <= x1; ++x) {
      if (map_.At(Cell{x, y}) == Occupancy::kFree) continue;
      const double dx =
          std::max({map_.Border(0, x) - hi.x(), lo.x() - map_.Border(0, x + 1), 0.0});
      best_squared = std::min(best_squared, dx * dx + dy * dy);
    }
  }
  return std::sqrt(best_squared);
}

}  // namespace trajlab
