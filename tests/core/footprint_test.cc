// The robot's footprint (issue 19): exact inflation by the distance between cell squares,
// the map's exterior as an obstacle, and FootprintClearance, each against a brute-force
// enumeration of rectangle distances computed here in world coordinates.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "core/footprint_clearance.h"
#include "core/grid_map.h"
#include "core/inflation.h"
#include "core/split_mix64.h"

namespace trajlab {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

GridMap RandomMap(int width, int height, double blocked_fraction, SplitMix64* rng) {
  GridMap map(width, height, 0.05, Eigen::Vector2d(-0.3, 1.7));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (rng->UniformUnit() < blocked_fraction) {
        map.Set({x, y}, rng->UniformInt(0, 2) == 0 ? Occupancy::kUnknown : Occupancy::kOccupied);
      }
    }
  }
  return map;
}

// Distance between the closed intervals [a0, a1] and [b0, b1].
double Gap(double a0, double a1, double b0, double b1) { return std::max({b0 - a1, a0 - b1, 0.0}); }

// Brute force: distance from the rectangle [lo, hi] to every blocked square and (optionally)
// to the exterior of the map rectangle, cell squares taken as origin + index·r.
double BruteDistance(const GridMap& map, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                     bool outside_is_blocked) {
  const double r = map.resolution();
  const Eigen::Vector2d o = map.origin();
  double best = kInf;
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (map.At({x, y}) == Occupancy::kFree) continue;
      best = std::min(best, std::hypot(Gap(lo.x(), hi.x(), o.x() + x * r, o.x() + (x + 1) * r),
                                       Gap(lo.y(), hi.y(), o.y() + y * r, o.y() + (y + 1) * r)));
    }
  }
  if (outside_is_blocked) {
    const Eigen::Vector2d top = o + r * Eigen::Vector2d(map.width(), map.height());
    best = std::min({best, std::max(0.0, lo.x() - o.x()), std::max(0.0, lo.y() - o.y()),
                     std::max(0.0, top.x() - hi.x()), std::max(0.0, top.y() - hi.y())});
  }
  return best;
}

Eigen::Vector2d CellLo(const GridMap& map, int x, int y) {
  return map.origin() + map.resolution() * Eigen::Vector2d(x, y);
}
Eigen::Vector2d CellHi(const GridMap& map, int x, int y) {
  return map.origin() + map.resolution() * Eigen::Vector2d(x + 1, y + 1);
}

TEST(FootprintInflation, FreeExactlyWhenTheSquareClearsEveryBlockedSquare) {
  SplitMix64 rng(19);
  for (int trial = 0; trial < 60; ++trial) {
    const int w = static_cast<int>(rng.UniformInt(1, 22));
    const int h = static_cast<int>(rng.UniformInt(1, 22));
    const GridMap map = RandomMap(w, h, 0.12 * rng.UniformUnit(), &rng);
    // Radii off the lattice of cell distances, so brute force needs no slack.
    const double radius = 0.4 * rng.UniformUnit() + 1e-7;
    const bool outside = trial % 2 == 0;
    const GridMap inflated =
        InflateObstacles(map, radius, InflationCriterion::kFootprint, outside);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const Occupancy before = map.At({x, y});
        if (before != Occupancy::kFree) {
          EXPECT_EQ(inflated.At({x, y}), before);  // blocked cells keep their value
          continue;
        }
        const double d = BruteDistance(map, CellLo(map, x, y), CellHi(map, x, y), outside);
        EXPECT_EQ(inflated.IsFree(x, y), d >= radius)
            << "trial " << trial << " cell (" << x << ", " << y << ") distance " << d
            << " radius " << radius;
      }
    }
  }
}

TEST(FootprintInflation, DecimalRadiusLetsTheDiscTouch) {
  // 0.2 m = 4 cells of 0.05 m: a cell whose square is exactly 4 cells from the blocked
  // square stays free (the disc touches, distance = ρ), one 3 cells away is inflated.
  GridMap map(21, 21, 0.05, Eigen::Vector2d(-12.5, 3.1));
  map.Set({10, 10}, Occupancy::kOccupied);
  const GridMap inflated = InflateObstacles(map, 0.2, InflationCriterion::kFootprint, false);
  EXPECT_TRUE(inflated.IsFree(15, 10));    // gap 4
  EXPECT_FALSE(inflated.IsFree(14, 10));   // gap 3
  EXPECT_FALSE(inflated.IsFree(13, 13));   // gap (2, 2): 2.83 < 4
  EXPECT_TRUE(inflated.IsFree(14, 14));    // gap (3, 3): 4.24
  // Under the old centre criterion (13, 13) is 4.24 centres away and stays free, though its
  // square is only 0.141 m from the obstacle's.
  EXPECT_TRUE(InflateObstacles(map, 0.2, InflationCriterion::kCellCentres).IsFree(13, 13));
}

TEST(FootprintInflation, MapEdgeIsAnObstacleUnlessSaidOtherwise) {
  const GridMap map(40, 30, 0.05, Eigen::Vector2d::Zero());  // every cell free
  const GridMap inflated = InflateObstacles(map, 0.2);
  // A disc of 0.2 m centred in column 3 (x ∈ [0.15, 0.2]) reaches past x = 0.
  // Each pair: the last inflated cell and the first free one, inward from an edge.
  for (const auto& [blocked, free] : {std::pair<Cell, Cell>{{3, 15}, {4, 15}},
                                      {{36, 15}, {35, 15}}, {{20, 26}, {20, 25}}}) {
    EXPECT_FALSE(inflated.IsFree(blocked)) << blocked.x << ", " << blocked.y;
    EXPECT_TRUE(inflated.IsFree(free)) << free.x << ", " << free.y;
  }
  EXPECT_EQ(inflated.Count(Occupancy::kFree), static_cast<std::size_t>((40 - 8) * (30 - 8)));
  const GridMap unbounded = InflateObstacles(map, 0.2, InflationCriterion::kFootprint, false);
  EXPECT_EQ(unbounded.Count(Occupancy::kFree), map.size());
}

TEST(FootprintClearance, EqualsBruteForceForPointsAndRectangles) {
  SplitMix64 rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    const GridMap map = RandomMap(15, 12, 0.1, &rng);
    const bool outside = trial % 3 != 0;
    const FootprintClearance footprint(map, outside);
    // Points and rectangles around (and partly beyond) the map, some on cell borders.
    auto coordinate = [&](int axis) {
      const double extent = axis == 0 ? 15 * 0.05 : 12 * 0.05;
      const double t = rng.UniformUnit() * 1.2 - 0.1;
      if (rng.UniformInt(0, 3) == 0) return map.Border(axis, static_cast<int>(t * 20));
      return map.origin()[axis] + t * extent;
    };
    Eigen::Vector2d a(coordinate(0), coordinate(1));
    Eigen::Vector2d b = trial % 2 ? a : Eigen::Vector2d(coordinate(0), coordinate(1));
    const Eigen::Vector2d lo = a.cwiseMin(b), hi = a.cwiseMax(b);
    const double cap = 0.3 * rng.UniformUnit();
    const double expected = std::min(cap, BruteDistance(map, lo, hi, outside));
    EXPECT_NEAR(footprint.Distance(lo, hi, cap), expected, 1e-12) << "trial " << trial;
  }
}

TEST(FootprintClearance, EveryFreeCellOfTheInflatedMapClearsTheRadius) {
  // The guarantee the corridor relies on, checked through the other implementation.
  SplitMix64 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const GridMap map = RandomMap(30, 25, 0.05, &rng);
    const GridMap inflated = InflateObstacles(map, 0.2);
    const FootprintClearance footprint(map, true);
    for (int y = 0; y < 25; ++y) {
      for (int x = 0; x < 30; ++x) {
        if (!inflated.IsFree(x, y)) continue;
        EXPECT_GE(footprint.Distance(CellLo(map, x, y), CellHi(map, x, y), 1.0), 0.2 - 1e-12);
      }
    }
  }
}

}  // namespace
}  // namespace trajlab
