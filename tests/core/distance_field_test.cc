// The distance field and inflation against brute force: every expected value here comes
// from a direct minimum over cells (or over cell squares), never from the transform.
#include "core/distance_field.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "core/inflation.h"
#include "core/split_mix64.h"

namespace trajlab {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// (sqrt(2) - 1) / 2: how far a cell square can reach beyond its inscribed disc.
const double kCentreBound = (std::sqrt(2.0) - 1.0) / 2.0;

// A random map with the given blocked fraction; a third of the blocked cells are unknown.
GridMap RandomMap(int width, int height, double blocked_fraction, double resolution,
                  SplitMix64* rng) {
  GridMap map(width, height, resolution, Eigen::Vector2d(-0.3, 1.7));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (rng->UniformUnit() < blocked_fraction) {
        map.Set({x, y}, rng->UniformInt(0, 2) == 0 ? Occupancy::kUnknown : Occupancy::kOccupied);
      }
    }
  }
  return map;
}

// min over cells b with want(b) of |centre(c) - centre(b)|, by enumeration.
template <typename Want>
double BruteCentreDistance(const GridMap& map, const Cell& c, Want want) {
  double best = kInf;
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (!want(map.At({x, y}))) continue;
      best = std::min(best, std::hypot(x - c.x, y - c.y) * map.resolution());
    }
  }
  return best;
}
bool IsBlocked(Occupancy o) { return o != Occupancy::kFree; }
bool IsFreeCell(Occupancy o) { return o == Occupancy::kFree; }

// Euclidean distance from p to the axis-aligned square of cell (x, y).
double DistanceToSquare(const GridMap& map, int x, int y, const Eigen::Vector2d& p) {
  const Eigen::Vector2d lo = map.origin() + map.resolution() * Eigen::Vector2d(x, y);
  const Eigen::Vector2d hi = lo + Eigen::Vector2d::Constant(map.resolution());
  const Eigen::Vector2d nearest = p.cwiseMax(lo).cwiseMin(hi);
  return (p - nearest).norm();
}

// True signed distance of p (inside the map) to the boundary between the free cells and
// the blocked cells plus the map's exterior: positive in free space.
double TrueSignedDistance(const GridMap& map, const Eigen::Vector2d& p) {
  const Cell home = map.WorldToCell(p);
  const bool in_free = map.IsFree(home);
  double best = kInf;
  if (in_free) {
    const Eigen::Vector2d lo = map.MinCorner();
    const Eigen::Vector2d hi = map.MaxCorner();
    best = std::min({p.x() - lo.x(), hi.x() - p.x(), p.y() - lo.y(), hi.y() - p.y()});
  }
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (IsFreeCell(map.At({x, y})) == in_free) continue;
      best = std::min(best, DistanceToSquare(map, x, y, p));
    }
  }
  return in_free ? best : -best;
}

TEST(DistanceField, MatchesBruteForceOnRandomMaps) {
  SplitMix64 rng(11);
  for (int trial = 0; trial < 60; ++trial) {
    const int w = static_cast<int>(rng.UniformInt(1, 23));
    const int h = static_cast<int>(rng.UniformInt(1, 23));
    const double fraction = trial < 3 ? 0.0 : (trial < 6 ? 1.0 : rng.UniformUnit());
    const GridMap map = RandomMap(w, h, fraction, 0.05 + 0.01 * trial, &rng);
    const DistanceField field(map);
    ASSERT_EQ(field.width(), w);
    ASSERT_EQ(field.height(), h);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const Cell c{x, y};
        const double to_blocked = BruteCentreDistance(map, c, IsBlocked);
        const double to_free = BruteCentreDistance(map, c, IsFreeCell);
        if (std::isinf(to_blocked)) {
          EXPECT_EQ(field.DistanceToBlocked(c), kInf);
        } else {
          EXPECT_NEAR(field.DistanceToBlocked(c), to_blocked, 1e-12) << "trial " << trial;
        }
        if (std::isinf(to_free)) {
          EXPECT_EQ(field.DistanceToFree(c), kInf);
        } else {
          EXPECT_NEAR(field.DistanceToFree(c), to_free, 1e-12) << "trial " << trial;
        }
      }
    }
  }
}

TEST(DistanceField, ExactOverLongDistancesOnSparseLargeMap) {
  // Few sites far apart: long parabola envelopes, cheap brute force over the site list.
  SplitMix64 rng(5);
  GridMap map(301, 187, 0.05, Eigen::Vector2d::Zero());
  std::vector<Cell> sites;
  for (int i = 0; i < 9; ++i) {
    sites.push_back(Cell{static_cast<int>(rng.UniformInt(0, 300)),
                         static_cast<int>(rng.UniformInt(0, 186))});
    map.Set(sites.back(), Occupancy::kOccupied);
  }
  const DistanceField field(map);
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      double best = kInf;
      for (const Cell& s : sites) best = std::min(best, std::hypot(x - s.x, y - s.y) * 0.05);
      ASSERT_NEAR(field.DistanceToBlocked({x, y}), best, 1e-12) << x << "," << y;
    }
  }
}

TEST(DistanceField, RecomputeReusesTheObjectForOtherSizes) {
  SplitMix64 rng(3);
  DistanceField field;
  EXPECT_TRUE(field.empty());
  for (int size : {20, 7, 31}) {
    const GridMap map = RandomMap(size, size + 3, 0.2, 0.1, &rng);
    field.Compute(map);
    for (int y = 0; y < map.height(); ++y) {
      for (int x = 0; x < map.width(); ++x) {
        const double expected = BruteCentreDistance(map, {x, y}, IsBlocked);
        if (!std::isinf(expected)) {
          ASSERT_NEAR(field.DistanceToBlocked({x, y}), expected, 1e-12);
        }
      }
    }
  }
}

TEST(DistanceField, SignedFieldDefinitionAndSign) {
  SplitMix64 rng(21);
  for (int trial = 0; trial < 30; ++trial) {
    const int w = static_cast<int>(rng.UniformInt(2, 19));
    const int h = static_cast<int>(rng.UniformInt(2, 19));
    const GridMap map = RandomMap(w, h, 0.05 + 0.6 * rng.UniformUnit(), 0.05, &rng);
    for (bool outside_is_blocked : {true, false}) {
      DistanceFieldOptions options;
      options.outside_is_blocked = outside_is_blocked;
      const DistanceField field(map, options);
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
          const Cell c{x, y};
          const double s = field.SignedDistance(c);
          if (map.IsFree(c)) {
            double to_blocked = BruteCentreDistance(map, c, IsBlocked);
            if (outside_is_blocked) {  // nearest centre of the ring just outside the map
              for (int oy = -1; oy <= h; ++oy) {
                for (int ox = -1; ox <= w; ++ox) {
                  if (ox >= 0 && oy >= 0 && ox < w && oy < h) continue;
                  to_blocked = std::min(to_blocked, std::hypot(ox - x, oy - y) * 0.05);
                }
              }
            }
            EXPECT_GT(s, 0.0);
            if (!std::isinf(to_blocked)) {
              EXPECT_NEAR(s, to_blocked - 0.025, 1e-12);
            }
          } else {
            const double to_free = BruteCentreDistance(map, c, IsFreeCell);
            EXPECT_LT(s, 0.0);
            if (!std::isinf(to_free)) {
              EXPECT_NEAR(s, -(to_free - 0.025), 1e-12);
            }
          }
        }
      }
    }
  }
}

TEST(DistanceField, ClearanceAtCentresAndLinearBetweenThem) {
  SplitMix64 rng(8);
  const GridMap map = RandomMap(17, 13, 0.25, 0.1, &rng);
  const DistanceField field(map);
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      EXPECT_NEAR(field.Clearance(map.CellCenter({x, y})), field.SignedDistance({x, y}), 1e-12);
    }
  }
  // Along the segment between two neighbouring centres the value is the linear blend,
  // and inside a square of four centres it is bilinear (linear along x and along y).
  for (int trial = 0; trial < 200; ++trial) {
    const int x = static_cast<int>(rng.UniformInt(0, map.width() - 2));
    const int y = static_cast<int>(rng.UniformInt(0, map.height() - 2));
    const double t = rng.UniformUnit();
    const double u = rng.UniformUnit();
    const Eigen::Vector2d c00 = map.CellCenter({x, y});
    const double s00 = field.SignedDistance({x, y});
    const double s10 = field.SignedDistance({x + 1, y});
    const double s01 = field.SignedDistance({x, y + 1});
    const double s11 = field.SignedDistance({x + 1, y + 1});
    EXPECT_NEAR(field.Clearance(c00 + Eigen::Vector2d(t * 0.1, 0.0)), (1 - t) * s00 + t * s10,
                1e-12);
    EXPECT_NEAR(field.Clearance(c00 + Eigen::Vector2d(0.0, t * 0.1)), (1 - t) * s00 + t * s01,
                1e-12);
    const double bottom = (1 - t) * s00 + t * s10;
    const double top = (1 - t) * s01 + t * s11;
    EXPECT_NEAR(field.Clearance(c00 + Eigen::Vector2d(t * 0.1, u * 0.1)),
                (1 - u) * bottom + u * top, 1e-12);
  }
}

TEST(DistanceField, ClearanceWithinTheDocumentedErrorOfTheTrueDistance) {
  SplitMix64 rng(99);
  for (int trial = 0; trial < 12; ++trial) {
    const double res = 0.05;
    const GridMap map = RandomMap(14, 11, 0.1 + 0.4 * rng.UniformUnit(), res, &rng);
    const DistanceField field(map);
    // At cell centres: S never underestimates free clearance, never overestimates depth.
    for (int y = 0; y < map.height(); ++y) {
      for (int x = 0; x < map.width(); ++x) {
        const double truth = TrueSignedDistance(map, map.CellCenter({x, y}));
        const double s = field.SignedDistance({x, y});
        if (map.IsFree(x, y)) {
          EXPECT_GE(s - truth, -1e-12);
          EXPECT_LE(s - truth, kCentreBound * res + 1e-12);
        } else {
          EXPECT_GE(truth - s, -1e-12);
          EXPECT_LE(truth - s, kCentreBound * res + 1e-12);
        }
      }
    }
    // Anywhere in the map (border strips included).
    const Eigen::Vector2d lo = map.MinCorner();
    const Eigen::Vector2d span = map.MaxCorner() - lo;
    double worst = 0.0;
    for (int i = 0; i < 400; ++i) {
      const Eigen::Vector2d p =
          lo + Eigen::Vector2d(rng.UniformUnit() * span.x(), rng.UniformUnit() * span.y());
      worst = std::max(worst, std::abs(field.Clearance(p) - TrueSignedDistance(map, p)));
    }
    EXPECT_LE(worst, (kCentreBound + std::sqrt(0.5)) * res + 1e-12);
  }
}

TEST(DistanceField, OutsideTheMapIsNegativeAndTheEdgeStripFallsToZero) {
  GridMap map(10, 8, 0.1, Eigen::Vector2d(1.0, -2.0));
  const DistanceField field(map);  // all free: only the exterior bounds the clearance
  // Border cell centres are half a cell from the edge; in the strip between them and the
  // edge the (blocked) exterior is nearer than the repeated centre value: the distance to
  // the edge, 0 on it, so Clearance is continuous across the edge.
  const double y = map.CellCenter({0, 4}).y();
  EXPECT_NEAR(field.Clearance(map.CellCenter({0, 4})), 0.05, 1e-12);
  EXPECT_NEAR(field.Clearance(Eigen::Vector2d(1.02, y)), 0.02, 1e-12);
  EXPECT_NEAR(field.Clearance(Eigen::Vector2d(1.0, y)), 0.0, 1e-12);
  EXPECT_NEAR(field.Clearance(Eigen::Vector2d(1.0 - 1e-9, y)), -1e-9, 1e-12);
  EXPECT_NEAR(field.Clearance(map.CellCenter({4, 4})), 0.35, 1e-12);  // 4 cells to the top edge
  EXPECT_NEAR(field.Clearance(Eigen::Vector2d(0.7, map.CellCenter({0, 4}).y())), -0.3, 1e-12);
  EXPECT_LT(field.Clearance(Eigen::Vector2d(1.5, -2.0001)), 0.0);
  EXPECT_EQ(field.Clearance(Eigen::Vector2d(NAN, 0.0)), -kInf);

  // An obstacle touching the edge: outside values continue from its negative depth.
  map.Set({0, 4}, Occupancy::kOccupied);
  const DistanceField with_wall(map);
  const double inside = with_wall.Clearance(Eigen::Vector2d(1.0, map.CellCenter({0, 4}).y()));
  EXPECT_LT(inside, 0.0);
  EXPECT_NEAR(with_wall.Clearance(Eigen::Vector2d(0.8, map.CellCenter({0, 4}).y())),
              inside - 0.2, 1e-12);
}

TEST(DistanceField, DegenerateFields) {
  DistanceFieldOptions unbounded;
  unbounded.outside_is_blocked = false;
  const GridMap all_free(6, 4, 0.5, Eigen::Vector2d::Zero());
  const DistanceField free_field(all_free, unbounded);
  EXPECT_EQ(free_field.Clearance(Eigen::Vector2d(1.0, 1.0)), kInf);
  EXPECT_EQ(free_field.DistanceToBlocked({2, 2}), kInf);
  EXPECT_LT(free_field.Clearance(Eigen::Vector2d(-1.0, 1.0)), 0.0);

  const GridMap all_blocked(6, 4, 0.5, Eigen::Vector2d::Zero(), Occupancy::kUnknown);
  const DistanceField blocked_field(all_blocked);
  EXPECT_EQ(blocked_field.Clearance(Eigen::Vector2d(1.0, 1.0)), -kInf);
  EXPECT_EQ(blocked_field.DistanceToBlocked({1, 1}), 0.0);

  // One free cell: its centre value 0.5, capped by the distance to the nearest edge (0.1).
  const GridMap one_cell(1, 1, 1.0, Eigen::Vector2d::Zero());
  EXPECT_NEAR(DistanceField(one_cell).Clearance(Eigen::Vector2d(0.3, 0.9)), 0.1, 1e-12);
  EXPECT_NEAR(DistanceField(one_cell).Clearance(Eigen::Vector2d(0.5, 0.5)), 0.5, 1e-12);

  EXPECT_EQ(DistanceField(GridMap()).Clearance(Eigen::Vector2d::Zero()), -kInf);
}

// ---------------------------------------------------------------- inflation

GridMap BruteInflate(const GridMap& map, double radius_m) {
  GridMap out = map;
  const double radius_cells = radius_m / map.resolution();
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (!map.IsFree(x, y)) continue;
      for (int by = 0; by < map.height(); ++by) {
        for (int bx = 0; bx < map.width(); ++bx) {
          if (map.IsFree(bx, by)) continue;
          const double squared = (bx - x) * (bx - x) + (by - y) * (by - y);
          if (squared <= radius_cells * radius_cells * (1.0 + 1e-9)) {
            out.Set({x, y}, Occupancy::kOccupied);
          }
        }
      }
    }
  }
  return out;
}

TEST(Inflation, EqualsBruteForceDiscTest) {
  SplitMix64 rng(17);
  for (int trial = 0; trial < 40; ++trial) {
    const int w = static_cast<int>(rng.UniformInt(1, 25));
    const int h = static_cast<int>(rng.UniformInt(1, 25));
    const GridMap map = RandomMap(w, h, 0.15 * rng.UniformUnit(), 0.05, &rng);
    const double radius = 0.4 * rng.UniformUnit();
    const GridMap inflated = InflateObstacles(map, radius, InflationCriterion::kCellCentres);
    EXPECT_EQ(inflated.cells(), BruteInflate(map, radius).cells()) << "trial " << trial;
    // Unknown cells stay unknown; nothing blocked becomes free.
    for (std::size_t i = 0; i < map.size(); ++i) {
      if (map.cells()[i] != Occupancy::kFree) {
        EXPECT_EQ(inflated.cells()[i], map.cells()[i]);
      }
    }
  }
}

TEST(Inflation, DecimalRadiusIncludesCellsAtExactlyThatDistance) {
  // 0.15 / 0.05 is 2.9999999999999996 in binary; the cell 3 cells away must be inflated.
  GridMap map(11, 11, 0.05, Eigen::Vector2d::Zero());
  map.Set({5, 5}, Occupancy::kOccupied);
  const GridMap inflated = InflateObstacles(map, 0.15, InflationCriterion::kCellCentres);
  EXPECT_EQ(inflated.At({8, 5}), Occupancy::kOccupied);
  EXPECT_EQ(inflated.At({5, 2}), Occupancy::kOccupied);
  EXPECT_EQ(inflated.At({9, 5}), Occupancy::kFree);
  EXPECT_EQ(inflated.At({7, 8}), Occupancy::kFree);  // sqrt(13) > 3
  EXPECT_EQ(inflated.At({7, 7}), Occupancy::kOccupied);  // sqrt(8) < 3
  // The disc of radius 3 cells holds 29 lattice points (Gauss circle problem, r = 3).
  EXPECT_EQ(inflated.Count(Occupancy::kOccupied), 29u);
}

TEST(Inflation, ZeroRadiusCopiesAndBadRadiusThrows) {
  SplitMix64 rng(2);
  const GridMap map = RandomMap(12, 9, 0.3, 0.05, &rng);
  const GridMap copy = InflateObstacles(map, 0.0);
  EXPECT_EQ(copy.cells(), map.cells());
  EXPECT_EQ(copy.origin(), map.origin());
  EXPECT_THROW(InflateObstacles(map, -0.1), std::invalid_argument);
  EXPECT_THROW(InflateObstacles(map, kInf), std::invalid_argument);
  const DistanceField wrong_size(RandomMap(5, 5, 0.3, 0.05, &rng));
  EXPECT_THROW(InflateObstacles(map, wrong_size, 0.1), std::invalid_argument);
  // The overload taking a precomputed field agrees with the one computing it.
  const DistanceField field(map);
  EXPECT_EQ(InflateObstacles(map, field, 0.12).cells(), InflateObstacles(map, 0.12).cells());
}

}  // namespace
}  // namespace trajlab
