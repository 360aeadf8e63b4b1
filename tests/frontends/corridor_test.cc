// Box inflation corridor (paper Fig. 2) checked by brute force on random maps: every box is
// free, consecutive boxes overlap with positive area, the start is in the first box and the
// goal in the last, no box contains another, every box side is maximal (blocked, at the map
// border, or at max_half_size), and the chain is as short as a breadth-first search over the
// test's own implementation of the paper's candidate boxes finds.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "frontends/corridor/box_inflation.h"
#include "frontends/corridor/corridor_registry.h"

namespace trajlab {
namespace {

// A shortest 8-connected path without corner cutting by breadth-first search on unit
// moves (the test's own search, independent of frontends/search).
std::vector<Cell> BfsPath(const GridMap& map, Cell start, Cell goal) {
  std::vector<int> parent(map.size(), -1);
  std::deque<Cell> queue{start};
  parent[map.Index(start)] = static_cast<int>(map.Index(start));
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    if (c == goal) break;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const Cell n{c.x + dx, c.y + dy};
        if ((dx == 0 && dy == 0) || !map.IsFree(n)) continue;
        if (dx != 0 && dy != 0 && (!map.IsFree(c.x + dx, c.y) || !map.IsFree(c.x, c.y + dy))) {
          continue;
        }
        if (parent[map.Index(n)] >= 0) continue;
        parent[map.Index(n)] = static_cast<int>(map.Index(c));
        queue.push_back(n);
      }
    }
  }
  if (parent[map.Index(goal)] < 0) return {};
  std::vector<Cell> path{goal};
  while (!(path.back() == start)) path.push_back(map.CellOf(parent[map.Index(path.back())]));
  std::reverse(path.begin(), path.end());
  return path;
}

GridMap RandomMap(std::mt19937* rng, int width, int height, double density) {
  GridMap map(width, height, 0.05, Eigen::Vector2d(-1.0, 0.5));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (u(*rng) < density) map.Set({x, y}, Occupancy::kOccupied);
    }
  }
  return map;
}

// A random map with a random start and goal (made free) and the BFS path between them
// (empty when there is none).
struct RandomQuery {
  GridMap map;
  Cell start;
  Cell goal;
  std::vector<Cell> path;
};

RandomQuery MakeRandomQuery(std::mt19937* rng, int width, int height, double density) {
  RandomQuery q{RandomMap(rng, width, height, density), {}, {}, {}};
  std::uniform_int_distribution<int> ux(0, width - 1), uy(0, height - 1);
  q.start = Cell{ux(*rng), uy(*rng)};
  q.goal = Cell{ux(*rng), uy(*rng)};
  q.map.Set(q.start, Occupancy::kFree);
  q.map.Set(q.goal, Occupancy::kFree);
  q.path = BfsPath(q.map, q.start, q.goal);
  return q;
}

bool SideMaximal(const GridMap& map, const CellBox& b, int reach_cells, int dx, int dy) {
  // The strip one cell beyond the side must be outside the map, contain a blocked cell, or
  // the side must already be at least `reach_cells` from wherever the seed was (we only know
  // the box, so accept a side whose extent already reaches 2·reach+2 cells: never larger).
  CellBox strip = b;
  if (dx > 0) strip.min_x = strip.max_x = b.max_x + 1;
  if (dx < 0) strip.min_x = strip.max_x = b.min_x - 1;
  if (dy > 0) strip.min_y = strip.max_y = b.max_y + 1;
  if (dy < 0) strip.min_y = strip.max_y = b.min_y - 1;
  if (!map.InBounds(strip.min_x, strip.min_y) || !map.InBounds(strip.max_x, strip.max_y)) {
    return true;
  }
  for (int y = strip.min_y; y <= strip.max_y; ++y) {
    for (int x = strip.min_x; x <= strip.max_x; ++x) {
      if (!map.IsFree(x, y)) return true;
    }
  }
  const int extent = dx != 0 ? b.width() : b.height();
  return extent >= reach_cells;  // limited by max_half_size on both sides of a seed
}

TEST(BoxInflation, PropertiesOnRandomMaps) {
  std::mt19937 rng(12345);
  const BoxInflationCorridor generator(BoxInflationOptions{0.5});
  const int reach = 10;  // cells: 0.5 m / 0.05 m
  int corridors = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const RandomQuery q = MakeRandomQuery(&rng, 40 + trial % 7, 35, 0.08 + 0.004 * (trial % 10));
    const GridMap& map = q.map;
    const Cell& start = q.start;
    const Cell& goal = q.goal;
    const std::vector<Cell>& path = q.path;
    if (path.empty()) continue;
    const CorridorResult result = generator.Generate(map, path);
    ASSERT_EQ(result.status, Status::kSuccess) << result.message;
    const Corridor& corridor = result.corridor;
    ASSERT_GE(corridor.size(), 1);
    ++corridors;
    for (int j = 0; j < corridor.size(); ++j) {
      const CellBox& b = corridor.cell_boxes[j];
      for (int y = b.min_y; y <= b.max_y; ++y) {
        for (int x = b.min_x; x <= b.max_x; ++x) ASSERT_TRUE(map.IsFree(x, y));
      }
      EXPECT_TRUE(SideMaximal(map, b, reach, 1, 0));
      EXPECT_TRUE(SideMaximal(map, b, reach, -1, 0));
      EXPECT_TRUE(SideMaximal(map, b, reach, 0, 1));
      EXPECT_TRUE(SideMaximal(map, b, reach, 0, -1));
      EXPECT_LE(b.width(), 2 * reach + 2);
      EXPECT_LE(b.height(), 2 * reach + 2);
      if (j + 1 < corridor.size()) {
        EXPECT_GT(corridor.Junction(j).volume(), 0.0) << "boxes " << j << ", " << j + 1;
      }
      if (j > 0) {  // no box contained in its neighbour
        EXPECT_FALSE(corridor.cell_boxes[j - 1].Contains(b));
        EXPECT_FALSE(b.Contains(corridor.cell_boxes[j - 1]));
      }
    }
    for (int j = 0; j < corridor.size(); ++j) {
      for (int k = 0; k < corridor.size(); ++k) {
        if (j != k) {
          EXPECT_FALSE(corridor.cell_boxes[j].Contains(corridor.cell_boxes[k]));
        }
      }
    }
    EXPECT_TRUE(corridor.cell_boxes.front().Contains(start));
    EXPECT_TRUE(corridor.cell_boxes.back().Contains(goal));
    const Eigen::Matrix2Xd waypoints =
        corridor.Waypoints(map.CellCenter(start), map.CellCenter(goal));
    ASSERT_EQ(waypoints.cols(), corridor.size() + 1);
    for (int j = 0; j < corridor.size(); ++j) {  // both ends of segment j lie in box j
      EXPECT_TRUE(corridor.boxes[j].contains(waypoints.col(j)));
      EXPECT_TRUE(corridor.boxes[j].contains(waypoints.col(j + 1)));
    }
  }
  EXPECT_GE(corridors, 30);
}

// The paper's candidates (Fig. 2), written here from the spec: a new box wherever the path
// leaves the last one, seeded on the current and previous cell, grown one cell per side per
// round in the order +x, +y, −x, −y, a side stopping at a blocked cell or `reach` cells.
std::vector<CellBox> OwnCandidates(const GridMap& map, const std::vector<Cell>& path, int reach) {
  auto free_box = [&](const CellBox& b) {
    for (int y = b.min_y; y <= b.max_y; ++y) {
      for (int x = b.min_x; x <= b.max_x; ++x) {
        if (!map.IsFree(x, y)) return false;
      }
    }
    return true;
  };
  std::vector<CellBox> boxes;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (!boxes.empty() && boxes.back().Contains(path[i])) continue;
    const Cell prev = i > 0 ? path[i - 1] : path[i];
    const CellBox seed{std::min(prev.x, path[i].x), std::min(prev.y, path[i].y),
                       std::max(prev.x, path[i].x), std::max(prev.y, path[i].y)};
    CellBox box = seed;
    bool open[4] = {true, true, true, true};
    while (open[0] || open[1] || open[2] || open[3]) {
      for (int side = 0; side < 4; ++side) {
        if (!open[side]) continue;
        CellBox grown = box;
        if (side == 0) ++grown.max_x;
        if (side == 1) ++grown.max_y;
        if (side == 2) --grown.min_x;
        if (side == 3) --grown.min_y;
        const bool within = grown.max_x - seed.max_x <= reach && grown.max_y - seed.max_y <= reach &&
                            seed.min_x - grown.min_x <= reach && seed.min_y - grown.min_y <= reach;
        open[side] = within && free_box(grown);
        if (open[side]) box = grown;
      }
    }
    boxes.push_back(box);
  }
  return boxes;
}

// Fewest boxes of a chain from a box holding `start` to one holding `goal`, consecutive
// boxes overlapping with positive area (breadth-first search over all candidates).
int FewestBoxes(const std::vector<CellBox>& boxes, const Cell& start, const Cell& goal) {
  const int count = static_cast<int>(boxes.size());
  std::vector<int> depth(count, -1);
  std::deque<int> queue;
  for (int b = 0; b < count; ++b) {
    if (boxes[b].Contains(start)) {
      depth[b] = 1;
      queue.push_back(b);
    }
  }
  while (!queue.empty()) {
    const int u = queue.front();
    queue.pop_front();
    if (boxes[u].Contains(goal)) return depth[u];
    for (int v = 0; v < count; ++v) {
      const bool overlap = std::max(boxes[u].min_x, boxes[v].min_x) <= std::min(boxes[u].max_x, boxes[v].max_x) &&
                           std::max(boxes[u].min_y, boxes[v].min_y) <= std::min(boxes[u].max_y, boxes[v].max_y);
      if (depth[v] < 0 && overlap) {
        depth[v] = depth[u] + 1;
        queue.push_back(v);
      }
    }
  }
  return -1;
}

TEST(BoxInflation, ChainIsTheShortestOverThePapersCandidates) {
  std::mt19937 rng(777);
  // min_overlap 0: every overlap qualifies, so the generator's first criterion is the count.
  const BoxInflationCorridor generator(BoxInflationOptions{0.6, 0.0});
  const int reach = 12;  // cells: 0.6 m / 0.05 m (in floating point 11.999…: the generator rounds)
  int compared = 0;
  int shortened = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const RandomQuery q = MakeRandomQuery(&rng, 60, 45, 0.06 + 0.003 * (trial % 10));
    if (q.path.empty()) continue;
    const CorridorResult result = generator.Generate(q.map, q.path);
    ASSERT_EQ(result.status, Status::kSuccess) << result.message;
    const std::vector<CellBox> candidates = OwnCandidates(q.map, q.path, reach);
    EXPECT_EQ(result.candidate_boxes, static_cast<int>(candidates.size()));
    EXPECT_EQ(result.corridor.size(), FewestBoxes(candidates, q.start, q.goal)) << "trial " << trial;
    for (const CellBox& box : result.corridor.cell_boxes) {  // every box is a candidate
      EXPECT_NE(std::find(candidates.begin(), candidates.end(), box), candidates.end());
    }
    ++compared;
    shortened += result.corridor.size() < static_cast<int>(candidates.size());
  }
  EXPECT_GE(compared, 20);
  EXPECT_GE(shortened, compared / 2);  // the selection really drops boxes
}

TEST(BoxInflation, OpenMapGivesOneBoxLimitedByHalfSize) {
  GridMap map(100, 100, 0.1, Eigen::Vector2d::Zero());
  std::vector<Cell> path;
  for (int x = 50; x <= 55; ++x) path.push_back({x, 50});
  const CorridorResult result = BoxInflationCorridor(BoxInflationOptions{1.0}).Generate(map, path);
  ASSERT_EQ(result.status, Status::kSuccess) << result.message;
  ASSERT_EQ(result.corridor.size(), 1);
  // Seed (50, 50) grown 10 cells each way: cells 40..60 → [4.0, 6.1] m.
  EXPECT_EQ(result.corridor.cell_boxes[0], (CellBox{40, 40, 60, 60}));
  EXPECT_NEAR(result.corridor.boxes[0].min().x(), 4.0, 1e-12);
  EXPECT_NEAR(result.corridor.boxes[0].max().y(), 6.1, 1e-12);
}

TEST(BoxInflation, LShapedCorridorAroundAWall) {
  // A wall fills x < 10, y >= 5 except a gap; the path goes along y = 2 then up x = 12.
  GridMap map(20, 20, 1.0, Eigen::Vector2d::Zero());
  for (int y = 5; y < 20; ++y) {
    for (int x = 0; x < 10; ++x) map.Set({x, y}, Occupancy::kOccupied);
  }
  std::vector<Cell> path;
  for (int x = 2; x <= 12; ++x) path.push_back({x, 2});
  for (int y = 3; y <= 15; ++y) path.push_back({12, y});
  const CorridorResult result = BoxInflationCorridor(BoxInflationOptions{50.0}).Generate(map, path);
  ASSERT_EQ(result.status, Status::kSuccess) << result.message;
  EXPECT_EQ(result.corridor.size(), 2);
  EXPECT_EQ(result.corridor.cell_boxes[0], (CellBox{0, 0, 19, 4}));
  EXPECT_EQ(result.corridor.cell_boxes[1], (CellBox{10, 0, 19, 19}));
}

TEST(BoxInflation, FailuresAreStatuses) {
  GridMap map(10, 10, 1.0, Eigen::Vector2d::Zero());
  map.Set({3, 3}, Occupancy::kOccupied);
  const BoxInflationCorridor generator;
  CorridorResult r = generator.Generate(map, {{2, 3}, {3, 3}});
  EXPECT_EQ(r.status, Status::kInfeasible);
  EXPECT_NE(r.message.find("path cell 1 (3, 3)"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("occupied on the inflated map"), std::string::npos) << r.message;
  r = generator.Generate(map, {{0, 0}, {5, 5}});
  EXPECT_EQ(r.status, Status::kInvalidInput);
  EXPECT_NE(r.message.find("not adjacent"), std::string::npos) << r.message;
  r = generator.Generate(map, {});
  EXPECT_EQ(r.status, Status::kInvalidInput);
  r = generator.Generate(map, {{0, 0}, {-1, 0}});
  EXPECT_EQ(r.status, Status::kInvalidInput);
  EXPECT_NE(r.message.find("outside the map"), std::string::npos) << r.message;
  // A diagonal step that cuts a corner cannot give overlapping boxes.
  map.Set({5, 6}, Occupancy::kOccupied);
  r = generator.Generate(map, {{5, 5}, {6, 6}});
  EXPECT_EQ(r.status, Status::kInfeasible);
  EXPECT_NE(r.message.find("cuts a corner"), std::string::npos) << r.message;
}

TEST(BoxInflation, RegistryAndOptions) {
  EXPECT_TRUE(CorridorGeneratorRegistry().Contains("box_inflation"));
  EXPECT_EQ(CorridorGeneratorRegistry().Create("box_inflation")->name(), "box_inflation");
  try {
    CorridorGeneratorRegistry().Create("spheres");
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("available: box_inflation"), std::string::npos);
  }
  std::string why;
  EXPECT_FALSE(BoxInflationOptions{0.0}.IsValid(&why));
  EXPECT_NE(why.find("max_half_size"), std::string::npos);
  EXPECT_FALSE((BoxInflationOptions{1.0, -0.1}.IsValid(&why)));
  EXPECT_NE(why.find("min_overlap"), std::string::npos);
}

}  // namespace
}  // namespace trajlab
