// The home generator's guarantees, each checked independently of its implementation
// (own flood fill, own geometry checks), and the PRNG against published values.
#include "core/home_generator.h"

#include <cmath>
#include <cstdint>
#include <queue>
#include <vector>

#include <gtest/gtest.h>

#include "core/inflation.h"
#include "core/split_mix64.h"

namespace trajlab {
namespace {

// Number of free cells 4-reachable from `from` (a plain std::queue BFS).
std::size_t ReachableFreeCells(const GridMap& map, const Cell& from) {
  if (!map.IsFree(from)) return 0;
  std::vector<char> seen(map.size(), 0);
  std::queue<Cell> open;
  open.push(from);
  seen[map.Index(from)] = 1;
  std::size_t count = 0;
  while (!open.empty()) {
    const Cell c = open.front();
    open.pop();
    ++count;
    const Cell next[4] = {{c.x + 1, c.y}, {c.x - 1, c.y}, {c.x, c.y + 1}, {c.x, c.y - 1}};
    for (const Cell& n : next) {
      if (map.IsFree(n) && !seen[map.Index(n)]) {
        seen[map.Index(n)] = 1;
        open.push(n);
      }
    }
  }
  return count;
}

bool FreeSpaceIsOneRegion(const GridMap& map) {
  for (std::size_t i = 0; i < map.size(); ++i) {
    if (map.cells()[i] == Occupancy::kFree) {
      return ReachableFreeCells(map, map.CellOf(i)) == map.Count(Occupancy::kFree);
    }
  }
  return false;  // no free cell at all
}

// Cells whose centre lies inside a world box.
std::vector<Cell> CellsIn(const GridMap& map, const Eigen::AlignedBox2d& box) {
  std::vector<Cell> cells;
  for (std::size_t i = 0; i < map.size(); ++i) {
    const Cell c = map.CellOf(i);
    if (box.contains(map.CellCenter(c))) cells.push_back(c);
  }
  return cells;
}

HomeGeneratorOptions Options(int obstacles, std::uint64_t seed) {
  HomeGeneratorOptions options;
  options.obstacle_count = obstacles;
  options.seed = seed;
  return options;
}

std::uint64_t Fnv1a(const GridMap& map) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (Occupancy o : map.cells()) {
    hash ^= static_cast<std::uint64_t>(o);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

TEST(SplitMix64, MatchesPublishedSequence) {
  // Reference outputs of SplitMix64 for seed 1234567 (Rosetta Code "Pseudo-random
  // numbers/Splitmix64") and for seed 0.
  SplitMix64 rng(1234567);
  EXPECT_EQ(rng.Next(), 6457827717110365317ULL);
  EXPECT_EQ(rng.Next(), 3203168211198807973ULL);
  EXPECT_EQ(rng.Next(), 9817491932198370423ULL);
  EXPECT_EQ(rng.Next(), 4593380528125082431ULL);
  EXPECT_EQ(rng.Next(), 16408922859458223821ULL);
  EXPECT_EQ(SplitMix64(0).Next(), 0xe220a8397b1dcdafULL);
}

TEST(SplitMix64, UniformIntCoversItsInclusiveRangeEvenly) {
  SplitMix64 rng(4);
  std::vector<int> hits(7, 0);
  const int draws = 70000;
  for (int i = 0; i < draws; ++i) {
    const std::int64_t v = rng.UniformInt(-3, 3);
    ASSERT_GE(v, -3);
    ASSERT_LE(v, 3);
    ++hits[static_cast<std::size_t>(v + 3)];
  }
  // Chi-square with 6 degrees of freedom; 22.5 is its 0.999 quantile.
  double chi2 = 0.0;
  for (int h : hits) chi2 += (h - draws / 7.0) * (h - draws / 7.0) / (draws / 7.0);
  EXPECT_LT(chi2, 22.5);
  EXPECT_EQ(rng.UniformInt(5, 5), 5);
  for (int i = 0; i < 100; ++i) {
    const double u = rng.UniformUnit();
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
}

TEST(HomeGenerator, SameSeedSameHomeDifferentSeedDifferentHome) {
  for (int count : {24, 49}) {
    const HomeGeneratorResult a = GenerateHome(Options(count, 7));
    const HomeGeneratorResult b = GenerateHome(Options(count, 7));
    const HomeGeneratorResult c = GenerateHome(Options(count, 8));
    ASSERT_EQ(a.status, Status::kSuccess) << a.message;
    ASSERT_EQ(b.status, Status::kSuccess) << b.message;
    ASSERT_EQ(c.status, Status::kSuccess) << c.message;
    EXPECT_EQ(a.home.map.cells(), b.home.map.cells());
    ASSERT_EQ(a.home.obstacles.size(), b.home.obstacles.size());
    for (std::size_t i = 0; i < a.home.obstacles.size(); ++i) {
      EXPECT_EQ(a.home.obstacles[i].min(), b.home.obstacles[i].min());
      EXPECT_EQ(a.home.obstacles[i].max(), b.home.obstacles[i].max());
    }
    EXPECT_EQ(a.attempts, b.attempts);
    EXPECT_NE(a.home.map.cells(), c.home.map.cells());
  }
}

TEST(HomeGenerator, PinnedHomeForSeedOne) {
  // Guards "the same seed gives the same map on every machine": these values were
  // produced by this implementation; a different platform or a change in the draw order
  // shows up here.
  const HomeGeneratorResult home = GenerateHome(Options(24, 1));
  ASSERT_EQ(home.status, Status::kSuccess) << home.message;
  EXPECT_EQ(Fnv1a(home.home.map), 8043544748687802429ULL);
  EXPECT_EQ(home.attempts, 34);
  ASSERT_EQ(home.home.obstacles.size(), 24u);
  EXPECT_NEAR(home.home.obstacles[0].min().x(), 5.20, 1e-12);
  EXPECT_NEAR(home.home.obstacles[0].min().y(), 7.05, 1e-12);
  EXPECT_NEAR(home.home.obstacles[0].max().x(), 5.50, 1e-12);
  EXPECT_NEAR(home.home.obstacles[0].max().y(), 7.90, 1e-12);
}

TEST(HomeGenerator, MoreObstaclesWithTheSameSeedExtendTheSmallerHome) {
  // The draws are the same until the smaller count is reached, so the complex home holds
  // the simple one: the paper's 24- and 49-obstacle stand-ins share their first 24 pieces.
  const HomeGeneratorResult simple = GenerateHome(Options(24, 6));
  const HomeGeneratorResult complex = GenerateHome(Options(49, 6));
  ASSERT_EQ(simple.status, Status::kSuccess) << simple.message;
  ASSERT_EQ(complex.status, Status::kSuccess) << complex.message;
  for (std::size_t i = 0; i < 24; ++i) {
    EXPECT_EQ(simple.home.obstacles[i].min(), complex.home.obstacles[i].min());
    EXPECT_EQ(simple.home.obstacles[i].max(), complex.home.obstacles[i].max());
  }
  for (std::size_t i = 0; i < simple.home.map.size(); ++i) {
    if (!simple.home.map.IsFree(simple.home.map.CellOf(i))) {
      EXPECT_FALSE(complex.home.map.IsFree(complex.home.map.CellOf(i)));
    }
  }
}

TEST(HomeGenerator, ObstacleCountHonouredAndRectanglesAreTheOccupiedFurniture) {
  for (int count : {24, 49}) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const HomeGeneratorOptions options = Options(count, seed);
      const HomeGeneratorResult result = GenerateHome(options);
      ASSERT_EQ(result.status, Status::kSuccess) << result.message;
      const HomeEnvironment& home = result.home;
      ASSERT_EQ(static_cast<int>(home.obstacles.size()), count);
      const GridMap& map = home.map;
      EXPECT_EQ(map.width(), 200);
      EXPECT_EQ(map.height(), 200);
      EXPECT_DOUBLE_EQ(map.resolution(), 0.05);
      for (std::size_t i = 0; i < home.obstacles.size(); ++i) {
        const Eigen::AlignedBox2d& box = home.obstacles[i];
        const Eigen::Vector2d size = box.sizes();
        EXPECT_GE(size.x(), options.furniture_min_size_m - 1e-9);
        EXPECT_LE(size.x(), options.furniture_max_size_m + 1e-9);
        EXPECT_GE(size.y(), options.furniture_min_size_m - 1e-9);
        EXPECT_LE(size.y(), options.furniture_max_size_m + 1e-9);
        for (const Cell& c : CellsIn(map, box)) EXPECT_FALSE(map.IsFree(c));
        // Pairwise separated: grown by less than one cell they still do not intersect.
        for (std::size_t j = i + 1; j < home.obstacles.size(); ++j) {
          Eigen::AlignedBox2d grown = box;
          grown.extend(box.min() - Eigen::Vector2d::Constant(0.04));
          grown.extend(box.max() + Eigen::Vector2d::Constant(0.04));
          EXPECT_FALSE(grown.intersects(home.obstacles[j])) << i << " and " << j;
        }
        // Furniture stands inside one room and clear of every doorway.
        int rooms_holding = 0;
        for (const auto& room : home.rooms) rooms_holding += room.contains(box) ? 1 : 0;
        EXPECT_EQ(rooms_holding, 1);
        for (const auto& door : home.doorways) {
          // The keep-free zone: the opening extended across the wall by the margin.
          const bool vertical_wall = door.sizes().y() > door.sizes().x();
          const Eigen::Vector2d reach =
              (options.doorway_margin_m - 0.01) *
              (vertical_wall ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 1));
          const Eigen::AlignedBox2d zone(door.min() - reach, door.max() + reach);
          const Eigen::AlignedBox2d overlap = zone.intersection(box);
          EXPECT_TRUE(overlap.isEmpty() || overlap.volume() == 0.0) << "furniture " << i;
        }
      }
    }
  }
}

TEST(HomeGenerator, FreeSpaceConnectedForPointAndRobot) {
  for (int count : {24, 49}) {
    for (std::uint64_t seed : {1u, 5u, 9u, 13u}) {
      const HomeGeneratorOptions options = Options(count, seed);
      const HomeGeneratorResult result = GenerateHome(options);
      ASSERT_EQ(result.status, Status::kSuccess) << result.message;
      EXPECT_TRUE(FreeSpaceIsOneRegion(result.home.map)) << "seed " << seed;
      EXPECT_TRUE(FreeSpaceIsOneRegion(InflateObstacles(result.home.map, options.robot_radius_m,
                                                        InflationCriterion::kCellCentres)))
          << "seed " << seed;
    }
  }
}

TEST(HomeGenerator, OuterWallsInteriorWallsAndDoorways) {
  const HomeGeneratorOptions options = Options(24, 3);
  const HomeGeneratorResult result = GenerateHome(options);
  ASSERT_EQ(result.status, Status::kSuccess) << result.message;
  const HomeEnvironment& home = result.home;
  const GridMap& map = home.map;
  const int wall = 2;  // 0.10 m at 0.05 m/cell
  for (int i = 0; i < map.width(); ++i) {
    for (int k = 0; k < wall; ++k) {
      EXPECT_FALSE(map.IsFree(i, k));
      EXPECT_FALSE(map.IsFree(i, map.height() - 1 - k));
      EXPECT_FALSE(map.IsFree(k, i));
      EXPECT_FALSE(map.IsFree(map.width() - 1 - k, i));
    }
  }
  ASSERT_EQ(home.rooms.size(), 4u);
  // 2 x 2 rooms: one door in each of the four wall segments between neighbours.
  ASSERT_EQ(home.doorways.size(), 4u);
  for (const auto& door : home.doorways) {
    const std::vector<Cell> cells = CellsIn(map, door);
    ASSERT_FALSE(cells.empty());
    for (const Cell& c : cells) EXPECT_TRUE(map.IsFree(c));
    const bool vertical_wall = door.sizes().y() > door.sizes().x();
    EXPECT_NEAR(vertical_wall ? door.sizes().y() : door.sizes().x(), options.door_width_m, 1e-9);
    // The wall continues on both ends of the opening, and both sides are open.
    const Eigen::Vector2d c = door.center();
    const Eigen::Vector2d along = vertical_wall ? Eigen::Vector2d(0, 1) : Eigen::Vector2d(1, 0);
    const Eigen::Vector2d across = vertical_wall ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 1);
    const double half_door = options.door_width_m / 2;
    EXPECT_FALSE(map.IsFree(map.WorldToCell(c + along * (half_door + 0.025))));
    EXPECT_FALSE(map.IsFree(map.WorldToCell(c - along * (half_door + 0.025))));
    EXPECT_TRUE(map.IsFree(map.WorldToCell(c + across * 0.3)));
    EXPECT_TRUE(map.IsFree(map.WorldToCell(c - across * 0.3)));
  }
  // Each room is enclosed: every cell just outside it is a wall or a doorway cell.
  for (const auto& room : home.rooms) {
    Eigen::AlignedBox2d ring = room;
    ring.extend(room.min() - Eigen::Vector2d::Constant(0.05));
    ring.extend(room.max() + Eigen::Vector2d::Constant(0.05));
    for (const Cell& c : CellsIn(map, ring)) {
      if (room.contains(map.CellCenter(c)) || map.At(c) != Occupancy::kFree) continue;
      bool in_door = false;
      for (const auto& door : home.doorways) in_door = in_door || door.contains(map.CellCenter(c));
      EXPECT_TRUE(in_door) << "gap in the wall at " << c.x << "," << c.y;
    }
  }
  // Removing the furniture leaves exactly the walls: rooms' interiors hold only furniture.
  std::size_t furniture_cells = 0;
  for (const auto& box : home.obstacles) furniture_cells += CellsIn(map, box).size();
  std::size_t blocked_in_rooms = 0;
  for (const auto& room : home.rooms) {
    for (const Cell& c : CellsIn(map, room)) blocked_in_rooms += map.IsFree(c) ? 0 : 1;
  }
  EXPECT_EQ(blocked_in_rooms, furniture_cells);
}

TEST(HomeGenerator, StartAndGoalAcrossTheHomeAreConnectedAndClear) {
  for (int count : {24, 49}) {
    for (std::uint64_t seed : {1u, 2u}) {
      const HomeGeneratorResult result = GenerateHome(Options(count, seed));
      ASSERT_EQ(result.status, Status::kSuccess) << result.message;
      const HomeEnvironment& home = result.home;
      StartGoalOptions options;
      options.clearance_m = 0.2;
      const StartGoalResult pick = PickStartGoalAcrossHome(home, options);
      ASSERT_EQ(pick.status, Status::kSuccess) << pick.message;
      EXPECT_TRUE(home.rooms.front().contains(pick.start));
      EXPECT_TRUE(home.rooms.back().contains(pick.goal));
      EXPECT_EQ(home.map.WorldToCell(pick.start), pick.start_cell);
      EXPECT_EQ(home.map.WorldToCell(pick.goal), pick.goal_cell);
      // Clearance: the disc of radius clearance_m around each point misses every blocked
      // cell square (checked against the squares directly).
      for (const Eigen::Vector2d& p : {pick.start, pick.goal}) {
        for (std::size_t i = 0; i < home.map.size(); ++i) {
          if (home.map.cells()[i] == Occupancy::kFree) continue;
          const Eigen::Vector2d lo = home.map.CellCenter(home.map.CellOf(i)) -
                                     Eigen::Vector2d::Constant(0.025);
          const Eigen::Vector2d nearest =
              p.cwiseMax(lo).cwiseMin(lo + Eigen::Vector2d::Constant(0.05));
          ASSERT_GE((p - nearest).norm(), options.clearance_m);
        }
      }
      // Connected on the map inflated by the clearance (own flood fill).
      const GridMap inflated = InflateObstacles(home.map, options.clearance_m);
      const std::size_t from_start = ReachableFreeCells(inflated, pick.start_cell);
      ASSERT_GT(from_start, 0u);
      // Reachable sets are equal iff goal is inside start's component: flood from goal too.
      EXPECT_EQ(ReachableFreeCells(inflated, pick.goal_cell), from_start);
      // Far apart: the opposite rooms' centres of a 2 x 2 home are about half the
      // diagonal (7.1 m) apart; the picks stay near them.
      EXPECT_GT((pick.goal - pick.start).norm(), 0.4 * std::hypot(10.0, 10.0));
    }
  }
}

TEST(HomeGenerator, SingleRoomUsesOppositeQuarters) {
  HomeGeneratorOptions options = Options(6, 4);
  options.width_m = 4.0;
  options.height_m = 3.0;
  options.rooms_x = 1;
  options.rooms_y = 1;
  const HomeGeneratorResult result = GenerateHome(options);
  ASSERT_EQ(result.status, Status::kSuccess) << result.message;
  EXPECT_TRUE(result.home.doorways.empty());
  EXPECT_EQ(result.home.obstacles.size(), 6u);
  const StartGoalResult pick = PickStartGoalAcrossHome(result.home);
  ASSERT_EQ(pick.status, Status::kSuccess) << pick.message;
  const Eigen::Vector2d middle = result.home.rooms.front().center();
  EXPECT_TRUE((pick.start.array() <= middle.array()).all());
  EXPECT_TRUE((pick.goal.array() >= middle.array()).all());
}

TEST(HomeGenerator, ImpossibleRequestFailsWithMessage) {
  HomeGeneratorOptions options = Options(500, 1);
  options.width_m = 2.0;
  options.height_m = 2.0;
  options.rooms_x = 1;
  options.rooms_y = 1;
  options.max_attempts = 3000;
  const HomeGeneratorResult result = GenerateHome(options);
  EXPECT_EQ(result.status, Status::kInfeasible);
  EXPECT_NE(result.message.find("placed only"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("of 500"), std::string::npos) << result.message;
  EXPECT_EQ(result.attempts, 3000);
}

TEST(HomeGenerator, InvalidOptionsAndUnreachableLayoutsAreReported) {
  HomeGeneratorOptions options;
  options.resolution = 0.0;
  HomeGeneratorResult result = GenerateHome(options);
  EXPECT_EQ(result.status, Status::kInvalidInput);
  EXPECT_NE(result.message.find("resolution"), std::string::npos) << result.message;

  options = HomeGeneratorOptions();
  options.furniture_min_size_m = 2.0;
  options.furniture_max_size_m = 1.0;
  result = GenerateHome(options);
  EXPECT_EQ(result.status, Status::kInvalidInput);
  EXPECT_NE(result.message.find("furniture_min_size_m"), std::string::npos) << result.message;

  options = HomeGeneratorOptions();
  options.rooms_x = 12;  // rooms narrower than a door
  result = GenerateHome(options);
  EXPECT_EQ(result.status, Status::kInvalidInput);
  EXPECT_NE(result.message.find("door"), std::string::npos) << result.message;

  options = HomeGeneratorOptions();
  options.door_width_m = 0.3;  // a 0.2 m robot does not pass a 0.3 m door
  result = GenerateHome(options);
  EXPECT_EQ(result.status, Status::kInvalidInput);
  EXPECT_NE(result.message.find("not connected"), std::string::npos) << result.message;

  StartGoalOptions pick_options;
  pick_options.clearance_m = -1.0;
  EXPECT_EQ(PickStartGoalAcrossHome(GenerateHome(Options(0, 1)).home, pick_options).status,
            Status::kInvalidInput);
  pick_options.clearance_m = 3.0;  // no point of a 10 m home is 3 m from every wall
  const StartGoalResult pick = PickStartGoalAcrossHome(GenerateHome(Options(0, 1)).home,
                                                       pick_options);
  EXPECT_EQ(pick.status, Status::kInfeasible);
  EXPECT_NE(pick.message.find("no connected pair"), std::string::npos) << pick.message;
}

}  // namespace
}  // namespace trajlab
