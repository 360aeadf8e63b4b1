// Path search, line of sight and simplification against independent truth: Floyd–Warshall
// and BFS written here over the same move set, a geometric segment/square intersection
// test for line of sight, and the published optimal lengths of the MovingAI scenarios.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <queue>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/deadline.h"
#include "core/map_io/movingai_map.h"
#include "frontends/search/line_of_sight.h"
#include "frontends/search/path_search.h"
#include "frontends/search/path_simplifier.h"
#include "frontends/search/search_registry.h"

namespace trajlab {
namespace {

const std::vector<std::string> kGridSearches = {"astar", "dijkstra", "jps"};
// Every registered search: a type added to the registry is tested by every test below.
const std::vector<std::string> kAllSearches = PathSearchRegistry().Names();

std::unique_ptr<PathSearch> MakeSearch(const std::string& name, int connectivity = 8) {
  std::unique_ptr<PathSearch> search = PathSearchRegistry().Create(name);
  SearchOptions options;
  options.connectivity = connectivity;
  std::string why;
  EXPECT_TRUE(search->SetOptions(options, &why)) << why;
  return search;
}

// Random map with the given obstacle density; raw mt19937 output keeps it identical on
// every standard library.
GridMap RandomMap(int width, int height, double density, std::uint32_t seed) {
  std::mt19937 rng(seed);
  GridMap map(width, height, 1.0, Eigen::Vector2d::Zero());
  const std::uint32_t threshold = static_cast<std::uint32_t>(density * 4294967295.0);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (rng() < threshold) map.Set(Cell{x, y}, Occupancy::kOccupied);
    }
  }
  return map;
}

GridMap FromRows(const std::vector<std::string>& rows) {  // rows[0] is y = 0, '#' blocked
  GridMap map(static_cast<int>(rows[0].size()), static_cast<int>(rows.size()), 1.0,
              Eigen::Vector2d::Zero());
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (rows[y][x] == '#') map.Set(Cell{x, y}, Occupancy::kOccupied);
    }
  }
  return map;
}

bool Free(const GridMap& map, int x, int y) {
  return x >= 0 && y >= 0 && x < map.width() && y < map.height() &&
         map.At(Cell{x, y}) == Occupancy::kFree;
}

// All-pairs shortest path lengths (cells) by Floyd–Warshall, written from the rules: 8
// moves, diagonal √2 allowed only when both side cells are free; 4 moves when !eight.
std::vector<double> AllPairs(const GridMap& map, bool eight) {
  const int n = static_cast<int>(map.size());
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> d(static_cast<std::size_t>(n) * n, inf);
  for (int i = 0; i < n; ++i) {
    const int x = i % map.width();
    const int y = i / map.width();
    if (!Free(map, x, y)) continue;
    d[static_cast<std::size_t>(i) * n + i] = 0.0;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || !Free(map, x + dx, y + dy)) continue;
        const bool diagonal = dx != 0 && dy != 0;
        if (diagonal && (!eight || !Free(map, x + dx, y) || !Free(map, x, y + dy))) continue;
        const int j = (y + dy) * map.width() + x + dx;
        d[static_cast<std::size_t>(i) * n + j] = diagonal ? std::sqrt(2.0) : 1.0;
      }
    }
  }
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < n; ++i) {
      const double dik = d[static_cast<std::size_t>(i) * n + k];
      if (dik == inf) continue;
      for (int j = 0; j < n; ++j) {
        const double via = dik + d[static_cast<std::size_t>(k) * n + j];
        double& dij = d[static_cast<std::size_t>(i) * n + j];
        if (via < dij) dij = via;
      }
    }
  }
  return d;
}

// 4-connected BFS distances (steps) from `source`; -1 when unreachable.
std::vector<int> Bfs(const GridMap& map, Cell source) {
  std::vector<int> dist(map.size(), -1);
  std::queue<Cell> queue;
  dist[map.Index(source)] = 0;
  queue.push(source);
  const int dx[4] = {1, -1, 0, 0};
  const int dy[4] = {0, 0, 1, -1};
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop();
    for (int k = 0; k < 4; ++k) {
      const Cell n{c.x + dx[k], c.y + dy[k]};
      if (!Free(map, n.x, n.y) || dist[map.Index(n)] >= 0) continue;
      dist[map.Index(n)] = dist[map.Index(c)] + 1;
      queue.push(n);
    }
  }
  return dist;
}

// Independent line of sight: the segment between the centres touches a cell when it meets
// the closed unit square of that cell (Liang–Barsky clipping); corner touches included.
bool SegmentMeetsSquare(double x0, double y0, double x1, double y1, double sx, double sy) {
  double t0 = 0.0;
  double t1 = 1.0;
  const double p[4] = {-(x1 - x0), x1 - x0, -(y1 - y0), y1 - y0};
  const double q[4] = {x0 - sx, sx + 1.0 - x0, y0 - sy, sy + 1.0 - y0};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;
    } else {
      const double t = q[k] / p[k];
      if (p[k] < 0.0) {
        t0 = std::max(t0, t);
      } else {
        t1 = std::min(t1, t);
      }
    }
  }
  return t0 <= t1;
}

bool BruteLineOfSight(const GridMap& map, Cell a, Cell b) {
  const double x0 = a.x + 0.5, y0 = a.y + 0.5, x1 = b.x + 0.5, y1 = b.y + 0.5;
  for (int y = std::min(a.y, b.y) - 1; y <= std::max(a.y, b.y) + 1; ++y) {
    for (int x = std::min(a.x, b.x) - 1; x <= std::max(a.x, b.x) + 1; ++x) {
      if (SegmentMeetsSquare(x0, y0, x1, y1, x, y) && !Free(map, x, y)) return false;
    }
  }
  return true;
}

// A dense grid path: starts and ends right, every cell free, every step a legal move.
void ExpectValidGridPath(const GridMap& map, const SearchResult& r, Cell start, Cell goal,
                         bool eight) {
  ASSERT_FALSE(r.cells.empty());
  EXPECT_EQ(r.cells.front(), start);
  EXPECT_EQ(r.cells.back(), goal);
  double length = 0.0;
  for (std::size_t i = 0; i < r.cells.size(); ++i) {
    const Cell c = r.cells[i];
    ASSERT_TRUE(Free(map, c.x, c.y)) << "cell " << i;
    if (i == 0) continue;
    const int dx = c.x - r.cells[i - 1].x;
    const int dy = c.y - r.cells[i - 1].y;
    ASSERT_LE(std::abs(dx), 1);
    ASSERT_LE(std::abs(dy), 1);
    ASSERT_FALSE(dx == 0 && dy == 0);
    if (dx != 0 && dy != 0) {
      ASSERT_TRUE(eight);
      ASSERT_TRUE(Free(map, c.x - dx, c.y) && Free(map, c.x, c.y - dy)) << "corner cut at " << i;
      length += std::sqrt(2.0);
    } else {
      length += 1.0;
    }
  }
  EXPECT_NEAR(r.length, length * map.resolution(), 1e-9 * (1.0 + length));
  ASSERT_EQ(r.waypoints.size(), r.cells.size());
  for (std::size_t i = 0; i < r.cells.size(); ++i) {
    EXPECT_NEAR(r.waypoints[i].x(), map.origin().x() + (r.cells[i].x + 0.5) * map.resolution(),
                1e-12);
    EXPECT_NEAR(r.waypoints[i].y(), map.origin().y() + (r.cells[i].y + 0.5) * map.resolution(),
                1e-12);
  }
}

// Any-angle path: right ends, every segment seen by the brute-force check.
void ExpectValidAnyAnglePath(const GridMap& map, const SearchResult& r, Cell start, Cell goal) {
  ASSERT_FALSE(r.cells.empty());
  EXPECT_EQ(r.cells.front(), start);
  EXPECT_EQ(r.cells.back(), goal);
  double length = 0.0;
  for (std::size_t i = 1; i < r.cells.size(); ++i) {
    ASSERT_TRUE(BruteLineOfSight(map, r.cells[i - 1], r.cells[i])) << "segment " << i;
    length += std::hypot(r.cells[i].x - r.cells[i - 1].x, r.cells[i].y - r.cells[i - 1].y);
  }
  EXPECT_NEAR(r.length, length * map.resolution(), 1e-9 * (1.0 + length));
}

// ---------------------------------------------------------------- small random maps

TEST(PathSearchBruteForce, EightConnectedLengthsEqualFloydWarshall) {
  std::vector<std::unique_ptr<PathSearch>> searches;
  for (const std::string& name : kAllSearches) searches.push_back(MakeSearch(name));
  int compared = 0;
  int infeasible = 0;
  for (std::uint32_t seed = 1; seed <= 8; ++seed) {
    const int width = 9 + static_cast<int>(seed % 5) * 2;
    const int height = 8 + static_cast<int>(seed % 3) * 3;
    const double density = 0.1 + 0.05 * (seed % 5);
    const GridMap map = RandomMap(width, height, density, seed);
    const std::vector<double> d = AllPairs(map, true);
    const int n = static_cast<int>(map.size());
    std::mt19937 rng(seed * 7919u);
    for (int q = 0; q < 150; ++q) {
      const Cell start = map.CellOf(rng() % map.size());
      const Cell goal = map.CellOf(rng() % map.size());
      if (!Free(map, start.x, start.y) || !Free(map, goal.x, goal.y)) continue;
      const double truth = d[map.Index(start) * n + map.Index(goal)];
      for (const auto& search : searches) {
        SCOPED_TRACE(search->name() + " seed " + std::to_string(seed));
        const SearchResult r = search->Search(map, start, goal);
        if (std::isinf(truth)) {
          EXPECT_EQ(r.status, Status::kInfeasible);
          EXPECT_NE(r.message.find("no path"), std::string::npos) << r.message;
          EXPECT_TRUE(r.cells.empty());
          ++infeasible;
          continue;
        }
        ASSERT_EQ(r.status, Status::kSuccess) << r.message;
        if (search->name() == "theta_star") {
          EXPECT_LE(r.length, truth + 1e-9);
          ExpectValidAnyAnglePath(map, r, start, goal);
        } else {
          EXPECT_NEAR(r.length, truth, 1e-9 * (1.0 + truth));
          ExpectValidGridPath(map, r, start, goal, true);
        }
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 2000);
  EXPECT_GT(infeasible, 20);  // the densest maps must exercise the no-path branch
}

TEST(PathSearchBruteForce, FourConnectedLengthsEqualBfs) {
  std::vector<std::unique_ptr<PathSearch>> searches;
  for (const std::string& name : kAllSearches) searches.push_back(MakeSearch(name, 4));
  int compared = 0;
  for (std::uint32_t seed = 11; seed <= 16; ++seed) {
    const GridMap map = RandomMap(17, 13, 0.25, seed);
    std::mt19937 rng(seed);
    for (int q = 0; q < 60; ++q) {
      const Cell start = map.CellOf(rng() % map.size());
      const Cell goal = map.CellOf(rng() % map.size());
      if (!Free(map, start.x, start.y) || !Free(map, goal.x, goal.y)) continue;
      const int truth = Bfs(map, start)[map.Index(goal)];
      for (const auto& search : searches) {
        SCOPED_TRACE(search->name());
        const SearchResult r = search->Search(map, start, goal);
        if (truth < 0) {
          EXPECT_EQ(r.status, Status::kInfeasible);
          continue;
        }
        ASSERT_EQ(r.status, Status::kSuccess) << r.message;
        if (search->name() == "theta_star") {
          EXPECT_LE(r.length, truth + 1e-9);
          ExpectValidAnyAnglePath(map, r, start, goal);
        } else {
          EXPECT_DOUBLE_EQ(r.length, truth);
          ExpectValidGridPath(map, r, start, goal, false);
        }
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 600);
}

TEST(PathSearchBruteForce, ReusedInstanceSeesMapChanges) {
  // The padded grid and jump tables are cached per map: a changed map must be noticed.
  GridMap map(12, 5, 1.0, Eigen::Vector2d::Zero());
  for (const std::string& name : kAllSearches) {
    SCOPED_TRACE(name);
    auto search = MakeSearch(name);
    GridMap local = map;
    const SearchResult open = search->Search(local, Cell{0, 2}, Cell{11, 2});
    ASSERT_EQ(open.status, Status::kSuccess);
    EXPECT_NEAR(open.length, 11.0, 1e-12);
    for (int y = 0; y < 5; ++y) local.Set(Cell{6, y}, Occupancy::kOccupied);  // a full wall
    EXPECT_EQ(search->Search(local, Cell{0, 2}, Cell{11, 2}).status, Status::kInfeasible);
    local.Set(Cell{6, 4}, Occupancy::kFree);  // a gap at the top: detour
    const SearchResult detour = search->Search(local, Cell{0, 2}, Cell{11, 2});
    ASSERT_EQ(detour.status, Status::kSuccess);
    EXPECT_GT(detour.length, 11.0 + 0.5);
  }
}

// Single-source shortest path lengths (cells) by a textbook Dijkstra over doubles, written
// from the same rules as AllPairs, for maps too large for Floyd–Warshall; inf = unreachable.
std::vector<double> SingleSource(const GridMap& map, Cell source) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> d(map.size(), inf);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  d[map.Index(source)] = 0.0;
  queue.push({0.0, map.Index(source)});
  while (!queue.empty()) {
    const auto [du, u] = queue.top();
    queue.pop();
    if (du > d[u]) continue;
    const Cell c = map.CellOf(u);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || !Free(map, c.x + dx, c.y + dy)) continue;
        const bool diagonal = dx != 0 && dy != 0;
        if (diagonal && (!Free(map, c.x + dx, c.y) || !Free(map, c.x, c.y + dy))) continue;
        const std::size_t v = map.Index(Cell{c.x + dx, c.y + dy});
        const double dv = du + (diagonal ? std::sqrt(2.0) : 1.0);
        if (dv < d[v]) {
          d[v] = dv;
          queue.push({dv, v});
        }
      }
    }
  }
  return d;
}

// Dense obstacle fields (30-45 % blocked) are where jump point search's forced-neighbour
// rules matter most: narrow diagonal gaps, pockets, dead ends. Every pair kind is asked:
// random pairs, start = goal, the goal one move away (cardinal and diagonal), and pairs
// with no path.
TEST(PathSearchBruteForce, JpsOnDenseRandomMapsEqualsFloydWarshall) {
  auto jps = MakeSearch("jps");
  int compared = 0, infeasible = 0, adjacent = 0, same = 0, blocked_diagonal = 0;
  for (std::uint32_t seed = 101; seed <= 112; ++seed) {
    std::mt19937 rng(seed);  // sizes 8..17 x 7..15, 30..45 % blocked
    const GridMap map = RandomMap(8 + static_cast<int>(rng() % 10), 7 + static_cast<int>(rng() % 9),
                                  0.30 + 0.05 * (seed % 4), seed);
    const std::vector<double> d = AllPairs(map, true);
    const std::size_t n = map.size();
    std::vector<Cell> free_cells;
    for (std::size_t i = 0; i < n; ++i) {
      if (map.At(map.CellOf(i)) == Occupancy::kFree) free_cells.push_back(map.CellOf(i));
    }
    std::vector<std::pair<Cell, Cell>> queries;
    for (int q = 0; q < 120; ++q) {
      queries.push_back({free_cells[rng() % free_cells.size()], free_cells[rng() % free_cells.size()]});
    }
    for (const Cell& c : free_cells) {
      if (rng() % 4 == 0) queries.push_back({c, c});
      for (int k = 0; k < 9; ++k) {  // free neighbours, including corner-cut ones
        const int dx = (k % 3) - 1, dy = (k / 3) - 1;
        if ((dx != 0 || dy != 0) && Free(map, c.x + dx, c.y + dy) && rng() % 3 == 0) {
          queries.push_back({c, Cell{c.x + dx, c.y + dy}});
        }
      }
    }
    for (const auto& [start, goal] : queries) {
      SCOPED_TRACE("seed " + std::to_string(seed) + " (" + std::to_string(start.x) + "," +
                   std::to_string(start.y) + ") -> (" + std::to_string(goal.x) + "," +
                   std::to_string(goal.y) + ")");
      const double truth = d[map.Index(start) * n + map.Index(goal)];
      const SearchResult r = jps->Search(map, start, goal);
      if (std::isinf(truth)) {
        ASSERT_EQ(r.status, Status::kInfeasible) << r.message;
        EXPECT_TRUE(r.cells.empty());
        ++infeasible;
        continue;
      }
      ASSERT_EQ(r.status, Status::kSuccess) << r.message;
      ASSERT_NEAR(r.length, truth, 1e-9 * (1.0 + truth));
      ExpectValidGridPath(map, r, start, goal, true);
      ++compared;
      const int dx = std::abs(goal.x - start.x), dy = std::abs(goal.y - start.y);
      if (start == goal) ++same;
      if (std::max(dx, dy) == 1) ++adjacent;
      if (dx == 1 && dy == 1 && truth > std::sqrt(2.0) + 1e-9) ++blocked_diagonal;
    }
  }
  EXPECT_GT(compared, 1500);
  EXPECT_GT(infeasible, 300);
  EXPECT_GT(same, 50);
  EXPECT_GT(adjacent, 300);
  EXPECT_GT(blocked_diagonal, 50);  // diagonal neighbours reachable only around a corner
}

// Long rows and columns: straight jumps scan 64 cells a word, so runs that cross word
// boundaries, start or stop next to one, and maps whose width is not a multiple of 64 are
// compared with a single-source Dijkstra (jps and astar).
TEST(PathSearchBruteForce, LongRunsAcrossBitWordsEqualDijkstra) {
  auto jps = MakeSearch("jps");
  auto astar = MakeSearch("astar");
  int compared = 0;
  const int sizes[][2] = {{200, 4}, {4, 200}, {131, 67}, {64, 65}, {129, 3}};
  std::uint32_t seed = 200;
  for (const auto& size : sizes) {
    for (const double density : {0.02, 0.12}) {
      const GridMap map = RandomMap(size[0], size[1], density, ++seed);
      std::mt19937 rng(seed);
      for (int s = 0; s < 4; ++s) {
        const Cell start = map.CellOf(rng() % map.size());
        if (!Free(map, start.x, start.y)) continue;
        const std::vector<double> d = SingleSource(map, start);
        for (int q = 0; q < 25; ++q) {
          const Cell goal = map.CellOf(rng() % map.size());
          if (!Free(map, goal.x, goal.y)) continue;
          const double truth = d[map.Index(goal)];
          for (const auto* search : {jps.get(), astar.get()}) {
            SCOPED_TRACE(search->name() + " seed " + std::to_string(seed));
            const SearchResult r = search->Search(map, start, goal);
            if (std::isinf(truth)) {
              EXPECT_EQ(r.status, Status::kInfeasible);
              continue;
            }
            ASSERT_EQ(r.status, Status::kSuccess) << r.message;
            ASSERT_NEAR(r.length, truth, 1e-9 * (1.0 + truth));
            ++compared;
          }
        }
      }
    }
  }
  EXPECT_GT(compared, 600);
}

TEST(PathSearchBruteForce, JpsTablesFollowMapAndConnectivityChanges) {
  // One instance alternates maps and 4-/8-connectivity (the 4-connected fallback rebuilds
  // the shared grid); every answer must match the brute force of the map it was given.
  auto jps = MakeSearch("jps");
  const GridMap a = RandomMap(15, 11, 0.2, 301);
  const GridMap b = RandomMap(15, 11, 0.2, 302);
  const std::vector<double> da = AllPairs(a, true), db = AllPairs(b, true);
  std::mt19937 rng(303);
  int compared = 0;
  for (int q = 0; q < 200; ++q) {
    const bool use_a = q % 3 != 0;
    const GridMap& map = use_a ? a : b;
    SearchOptions options;
    options.connectivity = q % 5 == 0 ? 4 : 8;
    std::string why;
    ASSERT_TRUE(jps->SetOptions(options, &why)) << why;
    const Cell start = map.CellOf(rng() % map.size());
    const Cell goal = map.CellOf(rng() % map.size());
    if (!Free(map, start.x, start.y) || !Free(map, goal.x, goal.y)) continue;
    const SearchResult r = jps->Search(map, start, goal);
    if (options.connectivity == 4) {
      const int steps = Bfs(map, start)[map.Index(goal)];
      EXPECT_EQ(r.status, steps < 0 ? Status::kInfeasible : Status::kSuccess);
      if (steps >= 0) {
        EXPECT_DOUBLE_EQ(r.length, steps);
      }
      continue;
    }
    const double truth = (use_a ? da : db)[map.Index(start) * map.size() + map.Index(goal)];
    if (std::isinf(truth)) {
      EXPECT_EQ(r.status, Status::kInfeasible);
      continue;
    }
    ASSERT_EQ(r.status, Status::kSuccess) << r.message;
    EXPECT_NEAR(r.length, truth, 1e-9 * (1.0 + truth)) << "query " << q;
    ++compared;
  }
  EXPECT_GT(compared, 80);
}

// ---------------------------------------------------------------- contract

TEST(PathSearchContract, InvalidEndpointsNameWhichAndWhere) {
  GridMap map(10, 8, 0.05, Eigen::Vector2d(-1.0, 2.0));
  map.Set(Cell{3, 4}, Occupancy::kOccupied);
  map.Set(Cell{5, 5}, Occupancy::kUnknown);
  for (const std::string& name : kAllSearches) {
    SCOPED_TRACE(name);
    auto search = MakeSearch(name);
    SearchResult r = search->Search(map, Cell{-1, 3}, Cell{1, 1});
    EXPECT_EQ(r.status, Status::kInvalidInput);
    EXPECT_NE(r.message.find("start cell (-1, 3)"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("(-1.025, 2.175) m"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("outside the 10x8 map"), std::string::npos) << r.message;
    r = search->Search(map, Cell{1, 1}, Cell{3, 4});
    EXPECT_EQ(r.status, Status::kInvalidInput);
    EXPECT_NE(r.message.find("goal cell (3, 4)"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("(-0.825, 2.225) m is occupied"), std::string::npos) << r.message;
    r = search->Search(map, Cell{5, 5}, Cell{1, 1});
    EXPECT_EQ(r.status, Status::kInvalidInput);
    EXPECT_NE(r.message.find("start cell (5, 5)"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("unknown"), std::string::npos) << r.message;
    r = search->Search(map, Cell{1, 1}, Cell{10, 0});
    EXPECT_EQ(r.status, Status::kInvalidInput);
    EXPECT_NE(r.message.find("goal cell (10, 0)"), std::string::npos) << r.message;
    EXPECT_TRUE(r.cells.empty());
    EXPECT_GE(r.time_s, 0.0);
  }
}

TEST(PathSearchContract, EnclosedGoalAndCornerGapsAreInfeasible) {
  // The goal at (4, 2) sits in a ring of walls; (0, 5) touches the open area only
  // diagonally (through the corner to (1, 4)), and corner cutting is not allowed.
  const GridMap map = FromRows({
      ".......",
      "...###.",
      "...#.#.",
      "...###.",
      "#......",
      ".#.....",
  });
  for (const std::string& name : kAllSearches) {
    SCOPED_TRACE(name);
    auto search = MakeSearch(name);
    SearchResult r = search->Search(map, Cell{0, 0}, Cell{4, 2});
    EXPECT_EQ(r.status, Status::kInfeasible);
    EXPECT_NE(r.message.find("no path"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("goal cell (4, 2)"), std::string::npos) << r.message;
    EXPECT_TRUE(r.cells.empty());
    EXPECT_GT(r.expansions, 0u);
    r = search->Search(map, Cell{0, 0}, Cell{0, 5});  // only a corner cut reaches (0, 5)
    EXPECT_EQ(r.status, Status::kInfeasible) << "corner cut";
  }
}

TEST(PathSearchContract, StartEqualsGoalAndOptions) {
  GridMap map(4, 4, 0.5, Eigen::Vector2d::Zero());
  for (const std::string& name : kAllSearches) {
    auto search = MakeSearch(name);
    const SearchResult r = search->Search(map, Cell{2, 1}, Cell{2, 1});
    EXPECT_EQ(r.status, Status::kSuccess);
    ASSERT_EQ(r.cells.size(), 1u);
    EXPECT_EQ(r.length, 0.0);
    ASSERT_EQ(r.waypoints.size(), 1u);
    EXPECT_DOUBLE_EQ(r.waypoints[0].x(), 1.25);
    SearchOptions bad;
    bad.connectivity = 6;
    std::string why;
    EXPECT_FALSE(search->SetOptions(bad, &why));
    EXPECT_NE(why.find("4 or 8, got 6"), std::string::npos) << why;
    EXPECT_EQ(search->options().connectivity, 8);
  }
}

// A serpentine: walls at x = 20, 40, ... with a one-cell gap alternately at the top and the
// bottom, so that every search expands most of the map before it reaches the far corner.
GridMap Serpentine(int size) {
  GridMap map(size, size, 0.05, Eigen::Vector2d::Zero());
  int wall = 0;
  for (int x = 20; x < size - 1; x += 20, ++wall) {
    const int gap = wall % 2 == 0 ? size - 1 : 0;
    for (int y = 0; y < size; ++y) {
      if (y != gap) map.Set(Cell{x, y}, Occupancy::kOccupied);
    }
  }
  return map;
}

// A clock that moves 1 ms at every reading: a deadline of 4.5 ms has passed at the fifth
// reading after it was made, however fast the machine is.
Deadline::Clock::time_point g_ticking{};
Deadline::Clock::time_point TickingNow() {
  g_ticking += std::chrono::milliseconds(1);
  return g_ticking;
}

TEST(PathSearchContract, ADeadlineEndsEverySearchWithTimeLimitAndNoPath) {
  const GridMap map = Serpentine(200);
  const Cell start{0, 0}, goal{199, 199};
  for (const std::string& name : kAllSearches) {
    auto search = MakeSearch(name);
    const SearchResult full = search->Search(map, start, goal);
    ASSERT_EQ(full.status, Status::kSuccess) << name << ": " << full.message;
    ASSERT_GT(full.expansions, 4u) << name;

    const SearchResult cut = search->Search(map, start, goal, Deadline::After(4.5e-3, &TickingNow));
    EXPECT_EQ(cut.status, Status::kTimeLimit) << name << ": " << cut.message;
    EXPECT_TRUE(cut.cells.empty()) << name;
    EXPECT_LT(cut.expansions, full.expansions) << name;
    // At most one reading per check interval (jps: per expansion) before the fifth.
    EXPECT_LE(cut.expansions, 4 * PathSearch::kDeadlineCheckInterval) << name;
    EXPECT_NE(cut.message.find("time limit of 0.0045 s reached after"), std::string::npos)
        << name << ": " << cut.message;

    // Expired before it starts: no expansion at all.
    const SearchResult none = search->Search(map, start, goal, Deadline::After(0.0));
    EXPECT_EQ(none.status, Status::kTimeLimit) << name;
    EXPECT_EQ(none.expansions, 0u) << name;
    // A deadline far away changes nothing.
    const SearchResult later = search->Search(map, start, goal, Deadline::After(3600.0));
    EXPECT_EQ(later.status, Status::kSuccess) << name;
    EXPECT_EQ(later.cells, full.cells) << name;
  }
}

TEST(PathSearchContract, LengthUsesResolution) {
  GridMap map(20, 10, 0.05, Eigen::Vector2d(3.0, -4.0));
  for (const std::string& name : kGridSearches) {
    auto search = MakeSearch(name);
    const SearchResult r = search->Search(map, Cell{1, 1}, Cell{15, 5});
    ASSERT_EQ(r.status, Status::kSuccess);
    EXPECT_NEAR(r.length, (10.0 + 4.0 * std::sqrt(2.0)) * 0.05, 1e-12) << name;
  }
}

TEST(SearchRegistry, ListsEveryAlgorithmAndRejectsUnknownNames) {
  // The paper's search and the ablations' are built in (others may be added).
  for (const std::string& name : {"astar", "dijkstra", "jps", "theta_star"}) {
    EXPECT_TRUE(PathSearchRegistry().Contains(name)) << name;
  }
  for (const std::string& name : kAllSearches) {
    EXPECT_EQ(PathSearchRegistry().Create(name)->name(), name);
  }
  try {
    PathSearchRegistry().Create("bfs");
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("available: " + PathSearchRegistry().NameList()),
              std::string::npos);
  }
  for (const std::string& name : {"line_of_sight", "none"}) {
    EXPECT_TRUE(PathSimplifierRegistry().Contains(name)) << name;
  }
}

// ---------------------------------------------------------------- line of sight

TEST(LineOfSight, MatchesGeometricSupercoverOnRandomMaps) {
  int seen = 0;
  int blocked = 0;
  for (std::uint32_t seed = 21; seed <= 26; ++seed) {
    const GridMap map = RandomMap(23, 19, 0.12, seed);
    std::mt19937 rng(seed);
    for (int q = 0; q < 800; ++q) {
      const Cell a = map.CellOf(rng() % map.size());
      const Cell b = map.CellOf(rng() % map.size());
      const bool truth = BruteLineOfSight(map, a, b);
      ASSERT_EQ(LineOfSight(map, a, b), truth)
          << "(" << a.x << "," << a.y << ") -> (" << b.x << "," << b.y << ") seed " << seed;
      ASSERT_EQ(LineOfSight(map, b, a), truth);  // symmetric
      (truth ? seen : blocked)++;
    }
  }
  EXPECT_GT(seen, 200);
  EXPECT_GT(blocked, 200);
}

TEST(LineOfSight, CornerCrossingsNeedBothSideCells) {
  // The segment (0,0) -> (2,2) passes exactly through the corners at (1,1) and (2,2).
  GridMap map(3, 3, 1.0, Eigen::Vector2d::Zero());
  EXPECT_TRUE(LineOfSight(map, Cell{0, 0}, Cell{2, 2}));
  map.Set(Cell{1, 0}, Occupancy::kOccupied);  // one side cell of the first corner
  EXPECT_FALSE(LineOfSight(map, Cell{0, 0}, Cell{2, 2}));
  EXPECT_TRUE(LineOfSight(map, Cell{0, 1}, Cell{0, 2}));
  // (0,0) -> (2,1) touches (0,0), (1,0), (1,1), (2,1) and no corner: (0,1) may be blocked.
  GridMap other(3, 2, 1.0, Eigen::Vector2d::Zero());
  other.Set(Cell{0, 1}, Occupancy::kOccupied);
  other.Set(Cell{2, 0}, Occupancy::kOccupied);
  EXPECT_TRUE(LineOfSight(other, Cell{0, 0}, Cell{2, 1}));
  other.Set(Cell{1, 0}, Occupancy::kOccupied);
  EXPECT_FALSE(LineOfSight(other, Cell{0, 0}, Cell{2, 1}));
  EXPECT_FALSE(LineOfSight(other, Cell{0, 0}, Cell{3, 1}));  // outside the map
}

// ---------------------------------------------------------------- simplifier

void ExpectValidSimplification(const GridMap& map, const std::vector<Cell>& path,
                               const SimplifiedPath& s) {
  ASSERT_EQ(s.status, Status::kSuccess) << s.message;
  ASSERT_FALSE(s.cells.empty());
  EXPECT_EQ(s.cells.front(), path.front());
  EXPECT_EQ(s.cells.back(), path.back());
  EXPECT_LE(s.cells.size(), path.size());
  ASSERT_EQ(s.waypoints.size(), s.cells.size());
  // Kept cells are path cells in path order, each segment visible.
  std::size_t at = 0;
  for (std::size_t i = 0; i < s.cells.size(); ++i) {
    while (at < path.size() && path[at] != s.cells[i]) ++at;
    ASSERT_LT(at, path.size()) << "waypoint " << i << " is not a later path cell";
    if (i > 0) {
      ASSERT_TRUE(BruteLineOfSight(map, s.cells[i - 1], s.cells[i])) << i;
    }
  }
}

TEST(PathSimplifier, LineOfSightKeepsEndsAndVisibleSegments) {
  auto astar = MakeSearch("astar");
  auto pruning = PathSimplifierRegistry().Create("line_of_sight");
  auto none = PathSimplifierRegistry().Create("none");
  int reduced = 0;
  for (std::uint32_t seed = 31; seed <= 36; ++seed) {
    const GridMap map = RandomMap(30, 24, 0.15, seed);
    std::mt19937 rng(seed);
    for (int q = 0; q < 40; ++q) {
      const Cell start = map.CellOf(rng() % map.size());
      const Cell goal = map.CellOf(rng() % map.size());
      const SearchResult r = astar->Search(map, start, goal);
      if (r.status != Status::kSuccess) continue;
      const SimplifiedPath s = pruning->Simplify(map, r.cells);
      ExpectValidSimplification(map, r.cells, s);
      EXPECT_LE(s.length, r.length + 1e-9);
      // Greedy farthest: no path cell after the next waypoint is visible from a waypoint.
      std::size_t index = 0;
      for (std::size_t i = 0; i + 1 < s.cells.size(); ++i) {
        while (r.cells[index] != s.cells[i]) ++index;
        std::size_t next = index;
        while (r.cells[next] != s.cells[i + 1]) ++next;
        for (std::size_t k = next + 1; k < r.cells.size(); ++k) {
          ASSERT_FALSE(BruteLineOfSight(map, s.cells[i], r.cells[k])) << "not the farthest";
        }
      }
      if (s.cells.size() < r.cells.size()) ++reduced;
      const SimplifiedPath all = none->Simplify(map, r.cells);
      ASSERT_EQ(all.status, Status::kSuccess);
      EXPECT_EQ(all.cells, r.cells);
      EXPECT_NEAR(all.length, r.length, 1e-12);
    }
  }
  EXPECT_GT(reduced, 50);
}

TEST(PathSimplifier, MaxSegmentLengthAndInvalidInput) {
  GridMap map(40, 3, 0.1, Eigen::Vector2d::Zero());
  std::vector<Cell> straight;
  for (int x = 0; x < 40; ++x) straight.push_back(Cell{x, 1});
  LineOfSightSimplifier pruning;
  SimplifiedPath s = pruning.Simplify(map, straight);
  ASSERT_EQ(s.status, Status::kSuccess);
  EXPECT_EQ(s.cells.size(), 2u);
  EXPECT_NEAR(s.length, 3.9, 1e-12);
  SimplifierOptions options;
  options.max_segment_length = 1.0;  // 10 cells
  std::string why;
  ASSERT_TRUE(pruning.SetOptions(options, &why)) << why;
  s = pruning.Simplify(map, straight);
  ASSERT_EQ(s.status, Status::kSuccess);
  EXPECT_EQ(s.cells.size(), 5u);  // 0, 10, 20, 30, 39
  for (std::size_t i = 1; i < s.waypoints.size(); ++i) {
    EXPECT_LE((s.waypoints[i] - s.waypoints[i - 1]).norm(), 1.0 + 1e-12);
  }
  options.max_segment_length = -1.0;
  EXPECT_FALSE(pruning.SetOptions(options, &why));
  EXPECT_EQ(pruning.Simplify(map, {}).status, Status::kInvalidInput);
  map.Set(Cell{5, 1}, Occupancy::kOccupied);
  s = pruning.Simplify(map, straight);
  EXPECT_EQ(s.status, Status::kInvalidInput);
  EXPECT_NE(s.message.find("path segment 4 -> 5"), std::string::npos) << s.message;
  s = pruning.Simplify(map, {Cell{0, 0}, Cell{0, 3}});
  EXPECT_EQ(s.status, Status::kInvalidInput);
  EXPECT_NE(s.message.find("outside the map"), std::string::npos) << s.message;
}

// ---------------------------------------------------------------- MovingAI benchmark

struct Benchmark {
  GridMap map;
  std::vector<MovingAiScenario> scenarios;
};

Benchmark LoadBenchmark(const std::string& name) {
  const std::string dir = std::string(TRAJLAB_TEST_DATA_DIR) + "/movingai/";
  Benchmark b;
  ReadResult<GridMap> map = ReadMovingAiMap(dir + name + ".map");
  EXPECT_TRUE(map.ok()) << map.message;
  ReadResult<std::vector<MovingAiScenario>> scen = ReadMovingAiScenarios(dir + name + ".map.scen");
  EXPECT_TRUE(scen.ok()) << scen.message;
  b.map = std::move(map.value);
  b.scenarios = std::move(scen.value);
  return b;
}

std::vector<std::vector<const MovingAiScenario*>> ByBucket(const Benchmark& b) {
  std::vector<std::vector<const MovingAiScenario*>> buckets;
  for (const MovingAiScenario& s : b.scenarios) {
    if (static_cast<std::size_t>(s.bucket) >= buckets.size()) buckets.resize(s.bucket + 1);
    buckets[static_cast<std::size_t>(s.bucket)].push_back(&s);
  }
  buckets.erase(std::remove_if(buckets.begin(), buckets.end(),
                               [](const auto& bucket) { return bucket.empty(); }),
                buckets.end());
  return buckets;
}

// `count` scenarios spread over the buckets (query lengths): with at most `count` buckets,
// round-robin (one from each bucket, then a second from each, ...); with more, one from
// each of `count` evenly spaced buckets, first and last included. `offset` shifts the pick
// inside each bucket.
std::vector<const MovingAiScenario*> Sample(const Benchmark& b, std::size_t count,
                                            std::size_t offset) {
  const auto buckets = ByBucket(b);
  std::vector<const MovingAiScenario*> picked;
  count = std::min(count, b.scenarios.size());
  if (buckets.size() > count) {
    for (std::size_t k = 0; k < count; ++k) {
      const auto& bucket = buckets[k * (buckets.size() - 1) / (count - 1)];
      picked.push_back(bucket[offset % bucket.size()]);
    }
    return picked;
  }
  for (std::size_t round = 0; picked.size() < count; ++round) {
    for (const auto& bucket : buckets) {
      if (round < bucket.size() && picked.size() < count) {
        picked.push_back(bucket[(round + offset) % bucket.size()]);
      }
    }
  }
  return picked;
}

class MovingAiScenarios : public ::testing::TestWithParam<std::string> {};

// Largest number of consecutive non-empty buckets that `picked` skips (0 = all sampled).
std::size_t LargestBucketGap(const Benchmark& b, const std::vector<const MovingAiScenario*>& picked) {
  const auto buckets = ByBucket(b);
  std::size_t gap = 0;
  std::size_t run = 0;
  for (const auto& bucket : buckets) {
    const bool hit = std::any_of(picked.begin(), picked.end(), [&](const MovingAiScenario* s) {
      return s->bucket == bucket.front()->bucket;
    });
    run = hit ? 0 : run + 1;
    gap = std::max(gap, run);
  }
  return std::max(gap, run);
}

// 300 scenarios per map over every bucket (every bucket when there are at most 300 of
// them, else 300 evenly spaced ones: maze512-1-0 has 1197), deterministic; `offset` picks
// which scenario of a bucket. Each length must match the published optimum within 1e-5.
std::vector<const MovingAiScenario*> CheckedSample(const Benchmark& b, std::size_t offset) {
  const auto picked = Sample(b, 300, offset);
  EXPECT_EQ(picked.size(), 300u);
  EXPECT_LE(LargestBucketGap(b, picked), ByBucket(b).size() / 300);
  EXPECT_TRUE(std::any_of(picked.begin(), picked.end(), [&](const MovingAiScenario* s) {
    return s->bucket == b.scenarios.back().bucket;  // the longest queries are in
  }));
  return picked;
}

void ExpectPublishedLengths(const Benchmark& b, const std::vector<const MovingAiScenario*>& picked,
                            PathSearch* search) {
  SCOPED_TRACE(search->name());
  for (const MovingAiScenario* s : picked) {
    const SearchResult r = search->Search(b.map, s->start, s->goal);
    ASSERT_EQ(r.status, Status::kSuccess) << "line " << s->line << ": " << r.message;
    EXPECT_NEAR(r.length, s->optimal_length, 1e-5 * s->optimal_length) << "line " << s->line;
  }
}

TEST_P(MovingAiScenarios, AStarMatchesPublishedOptimalLengths) {
  const Benchmark b = LoadBenchmark(GetParam());
  ASSERT_FALSE(b.scenarios.empty());
  ExpectPublishedLengths(b, CheckedSample(b, 0), MakeSearch("astar").get());
}

TEST_P(MovingAiScenarios, JpsMatchesPublishedOptimalLengths) {
  const Benchmark b = LoadBenchmark(GetParam());
  ASSERT_FALSE(b.scenarios.empty());
  ExpectPublishedLengths(b, CheckedSample(b, 0), MakeSearch("jps").get());
}

// Dijkstra expands most of a 512x512 map on a long query, so its sample takes other
// scenarios of the same buckets (offset 7) and is also checked against A*.
TEST_P(MovingAiScenarios, DijkstraMatchesPublishedLengthsAndAStar) {
  const Benchmark b = LoadBenchmark(GetParam());
  ASSERT_FALSE(b.scenarios.empty());
  const auto picked = CheckedSample(b, 7);
  auto dijkstra = MakeSearch("dijkstra");
  ExpectPublishedLengths(b, picked, dijkstra.get());
  auto astar = MakeSearch("astar");
  for (std::size_t i = 0; i < picked.size(); i += 10) {  // every 10th: A* is a subset
    const MovingAiScenario* s = picked[i];
    const SearchResult r = dijkstra->Search(b.map, s->start, s->goal);
    const SearchResult a = astar->Search(b.map, s->start, s->goal);
    EXPECT_NEAR(r.length, a.length, 1e-9 * a.length) << "line " << s->line;
    EXPECT_GE(r.expansions, a.expansions);  // h = 0 can only widen the search
  }
}

TEST_P(MovingAiScenarios, ThetaStarNeverLongerThanAStarAndSegmentsVisible) {
  const Benchmark b = LoadBenchmark(GetParam());
  auto astar = MakeSearch("astar");
  auto theta = MakeSearch("theta_star");
  int shorter = 0;
  const auto picked = Sample(b, 30, 3);
  for (const MovingAiScenario* s : picked) {
    const SearchResult grid = astar->Search(b.map, s->start, s->goal);
    const SearchResult any = theta->Search(b.map, s->start, s->goal);
    ASSERT_EQ(grid.status, Status::kSuccess);
    ASSERT_EQ(any.status, Status::kSuccess) << any.message;
    EXPECT_LE(any.length, grid.length * (1.0 + 1e-9)) << "line " << s->line;
    ExpectValidAnyAnglePath(b.map, any, s->start, s->goal);
    if (any.length < grid.length - 1e-6) ++shorter;
  }
  // Width-1 maze corridors leave no room for shortcuts; elsewhere any-angle paths are
  // usually strictly shorter.
  if (GetParam() != "maze512-1-0") {
    EXPECT_GT(shorter, static_cast<int>(picked.size()) / 4);
  }
}

TEST_P(MovingAiScenarios, SimplifiedScenarioPathsStayVisible) {
  const Benchmark b = LoadBenchmark(GetParam());
  auto jps = MakeSearch("jps");
  LineOfSightSimplifier pruning;
  for (const MovingAiScenario* s : Sample(b, 30, 5)) {
    const SearchResult r = jps->Search(b.map, s->start, s->goal);
    ASSERT_EQ(r.status, Status::kSuccess);
    ExpectValidGridPath(b.map, r, s->start, s->goal, true);
    ExpectValidSimplification(b.map, r.cells, pruning.Simplify(b.map, r.cells));
  }
}

INSTANTIATE_TEST_SUITE_P(Maps, MovingAiScenarios,
                         ::testing::Values("8room_000", "maze512-1-0", "random512-10-0"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
}  // namespace trajlab
