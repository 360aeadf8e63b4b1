#include "core/grid_map.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace trajlab {
namespace {

TEST(GridMap, WorldCellRoundTrip) {
  GridMap map(40, 30, 0.05, Eigen::Vector2d(-1.0, 2.0));
  EXPECT_EQ(map.size(), 1200u);
  const Cell c{7, 11};
  const Eigen::Vector2d centre = map.CellCenter(c);
  EXPECT_NEAR(centre.x(), -1.0 + 7.5 * 0.05, 1e-12);
  EXPECT_NEAR(centre.y(), 2.0 + 11.5 * 0.05, 1e-12);
  EXPECT_EQ(map.WorldToCell(centre), c);
  // The lower-left corner of a cell belongs to that cell.
  EXPECT_EQ(map.WorldToCell(Eigen::Vector2d(-1.0 + 0.05 * 7 + 1e-9, 2.0 + 0.05 * 11 + 1e-9)), c);
  EXPECT_TRUE(map.ContainsWorld(Eigen::Vector2d(-1.0, 2.0)));
  EXPECT_FALSE(map.ContainsWorld(Eigen::Vector2d(-1.0001, 2.0)));
  EXPECT_FALSE(map.ContainsWorld(map.MaxCorner()));
  EXPECT_EQ(map.CellOf(map.Index(c)), c);
}

// Issue 19, found 1: floor((5.7 + 12.5) / 0.05) = 363 but cell 363's upper border is
// −12.5 + 364·0.05 = 5.699999999999999 < 5.7, so the point fell outside its own cell's box.
TEST(GridMap, WorldToCellAgreesWithTheBordersExactly) {
  const GridMap map(600, 600, 0.05, Eigen::Vector2d(-12.5, -12.5));
  const Cell c = map.WorldToCell(Eigen::Vector2d(5.7, 5.7));
  EXPECT_LE(map.Border(0, c.x), 5.7);
  EXPECT_LT(5.7, map.Border(0, c.x + 1));
  // Every decimal coordinate with two digits on a range of maps: the cell's own borders
  // bracket the point (independent truth: the definition of the cell, half-open).
  for (const double origin : {-12.5, -10.0, -0.3, 0.0, 1.7, 3.1}) {
    for (const double resolution : {0.05, 0.1, 0.025, 0.03}) {
      const GridMap m(4000, 4000, resolution, Eigen::Vector2d(origin, origin));
      for (int k = 0; k < 4000; ++k) {
        const double p = origin + k / 100.0;  // typed as a two-digit decimal
        const Cell cell = m.WorldToCell(Eigen::Vector2d(p, p));
        ASSERT_LE(m.Border(0, cell.x), p) << origin << " " << resolution << " " << p;
        ASSERT_LT(p, m.Border(0, cell.x + 1)) << origin << " " << resolution << " " << p;
        ASSERT_LE(m.Border(1, cell.y), p);
        ASSERT_LT(p, m.Border(1, cell.y + 1));
      }
    }
  }
  // Far and non-finite points are outside, without undefined behaviour.
  EXPECT_FALSE(map.ContainsWorld(Eigen::Vector2d(1e300, 0.0)));
  EXPECT_FALSE(map.ContainsWorld(Eigen::Vector2d(-1e300, 0.0)));
  EXPECT_FALSE(map.InBounds(map.WorldToCell(Eigen::Vector2d(NAN, 0.0))));
}

TEST(GridMap, BoundsAndOccupancy) {
  GridMap map(3, 2, 1.0, Eigen::Vector2d::Zero());
  EXPECT_TRUE(map.InBounds(2, 1));
  EXPECT_FALSE(map.InBounds(3, 1));
  EXPECT_FALSE(map.InBounds(-1, 0));
  map.Set({1, 1}, Occupancy::kOccupied);
  map.Set({0, 1}, Occupancy::kUnknown);
  EXPECT_FALSE(map.IsFree(1, 1));
  EXPECT_FALSE(map.IsFree(0, 1));
  EXPECT_FALSE(map.IsFree(5, 5));
  EXPECT_TRUE(map.IsFree(0, 0));
  EXPECT_EQ(map.Count(Occupancy::kFree), 4u);
  EXPECT_EQ(map.ResolveUnknown(UnknownPolicy::kFree).Count(Occupancy::kFree), 5u);
  EXPECT_EQ(map.ResolveUnknown(UnknownPolicy::kOccupied).Count(Occupancy::kOccupied), 2u);
}

TEST(GridMap, RejectsBadGeometry) {
  EXPECT_THROW(GridMap(0, 5, 1.0, Eigen::Vector2d::Zero()), std::invalid_argument);
  EXPECT_THROW(GridMap(5, 5, -0.1, Eigen::Vector2d::Zero()), std::invalid_argument);
  EXPECT_THROW(GridMap(5, 5, 0.1, Eigen::Vector2d(NAN, 0)), std::invalid_argument);
}

}  // namespace
}  // namespace trajlab
