#include "frontends/corridor/box_inflation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace trajlab {

bool BoxInflationOptions::IsValid(std::string* why) const {
  if (!(max_half_size > 0.0) || !std::isfinite(max_half_size)) {
    if (why) *why = "box_inflation.max_half_size must be a positive number of metres";
    return false;
  }
  if (!(min_overlap >= 0.0) || !std::isfinite(min_overlap)) {
    if (why) *why = "box_inflation.min_overlap must be a finite number of metres >= 0";
    return false;
  }
  return true;
}

BoxInflationCorridor::BoxInflationCorridor(const BoxInflationOptions& options)
    : options_(options) {
  std::string why;
  if (!options_.IsValid(&why)) throw std::invalid_argument(why);
}

namespace {

bool RowFree(const GridMap& map, int y, int x0, int x1) {
  for (int x = x0; x <= x1; ++x) {
    if (!map.IsFree(x, y)) return false;
  }
  return true;
}

bool ColumnFree(const GridMap& map, int x, int y0, int y1) {
  for (int y = y0; y <= y1; ++y) {
    if (!map.IsFree(x, y)) return false;
  }
  return true;
}

bool BoxFree(const GridMap& map, const CellBox& b) {
  for (int y = b.min_y; y <= b.max_y; ++y) {
    if (!RowFree(map, y, b.min_x, b.max_x)) return false;
  }
  return true;
}

// Grows `box` one cell per side per round, sides in the order +x, +y, −x, −y, until every
// side is blocked or has reached `reach` cells beyond the seed.
CellBox Grow(const GridMap& map, CellBox box, int reach) {
  const CellBox seed = box;
  bool grow_px = true, grow_py = true, grow_nx = true, grow_ny = true;
  while (grow_px || grow_py || grow_nx || grow_ny) {
    if (grow_px) {
      const int x = box.max_x + 1;
      grow_px = x - seed.max_x <= reach && x < map.width() &&
                ColumnFree(map, x, box.min_y, box.max_y);
      if (grow_px) box.max_x = x;
    }
    if (grow_py) {
      const int y = box.max_y + 1;
      grow_py = y - seed.max_y <= reach && y < map.height() &&
                RowFree(map, y, box.min_x, box.max_x);
      if (grow_py) box.max_y = y;
    }
    if (grow_nx) {
      const int x = box.min_x - 1;
      grow_nx = seed.min_x - x <= reach && x >= 0 && ColumnFree(map, x, box.min_y, box.max_y);
      if (grow_nx) box.min_x = x;
    }
    if (grow_ny) {
      const int y = box.min_y - 1;
      grow_ny = seed.min_y - y <= reach && y >= 0 && RowFree(map, y, box.min_x, box.max_x);
      if (grow_ny) box.min_y = y;
    }
  }
  return box;
}

// The best chain ending in a box so far: fewest narrow junctions, then fewest boxes, then
// the widest narrowest junction (cells). Lexicographic and monotone under extension, so
// Dijkstra's rule (settle the best unsettled box) finds the optimum.
struct ChainCost {
  int narrow = 0;
  int boxes = 0;
  int narrowest = 0;
  bool BetterThan(const ChainCost& other) const {
    if (narrow != other.narrow) return narrow < other.narrow;
    if (boxes != other.boxes) return boxes < other.boxes;
    return narrowest > other.narrowest;
  }
};

// Candidates contained in another one (for equal boxes: in an earlier one) are dropped:
// the container holds every cell and every overlap the contained box had.
std::vector<CellBox> WithoutContainedBoxes(const std::vector<CellBox>& candidates) {
  std::vector<CellBox> kept;
  kept.reserve(candidates.size());
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    bool contained = false;
    for (std::size_t l = 0; l < candidates.size() && !contained; ++l) {
      contained = l != k && candidates[l].Contains(candidates[k]) &&
                  (l < k || !(candidates[l] == candidates[k]));
    }
    if (!contained) kept.push_back(candidates[k]);
  }
  return kept;
}

// The best chain (see the header) from a box holding `start` to one holding `goal` in the
// graph of `boxes` whose edges are the overlaps of positive area. One exists: the candidates
// in path order form one (consecutive candidates share a cell), and replacing a dropped box
// by its container keeps every overlap.
std::vector<CellBox> BestChain(const std::vector<CellBox>& boxes, const Cell& start,
                               const Cell& goal, int min_width) {
  const int count = static_cast<int>(boxes.size());
  std::vector<ChainCost> cost(count);
  std::vector<int> parent(count, -1);
  std::vector<char> reached(count, 0);
  std::vector<char> settled(count, 0);
  for (int b = 0; b < count; ++b) {
    if (boxes[b].Contains(start)) {
      reached[b] = 1;
      cost[b] = ChainCost{0, 1, std::numeric_limits<int>::max()};
    }
  }
  for (;;) {
    int u = -1;
    for (int b = 0; b < count; ++b) {
      if (reached[b] && !settled[b] && (u < 0 || cost[b].BetterThan(cost[u]))) u = b;
    }
    if (u < 0) return {};
    if (boxes[u].Contains(goal)) {
      std::vector<CellBox> chain;
      for (int v = u; v >= 0; v = parent[v]) chain.push_back(boxes[v]);
      std::reverse(chain.begin(), chain.end());
      return chain;
    }
    settled[u] = 1;
    for (int v = 0; v < count; ++v) {
      if (settled[v]) continue;
      const CellBox overlap = Intersection(boxes[u], boxes[v]);
      const int width = std::min(overlap.width(), overlap.height());
      if (width <= 0) continue;
      const ChainCost extended{cost[u].narrow + (width < min_width ? 1 : 0), cost[u].boxes + 1,
                               std::min(cost[u].narrowest, width)};
      if (!reached[v] || extended.BetterThan(cost[v])) {
        reached[v] = 1;
        cost[v] = extended;
        parent[v] = u;
      }
    }
  }
}

}  // namespace

CorridorResult BoxInflationCorridor::DoGenerate(const GridMap& map,
                                                const std::vector<Cell>& path) const {
  CorridorResult result;
  // + 1e-9: 0.3 / 0.1 is 2.9999999999999996 in floating point, and means 3 cells.
  const int reach =
      static_cast<int>(std::floor(options_.max_half_size / map.resolution() + 1e-9));
  const int min_width =
      std::max(1, static_cast<int>(std::ceil(options_.min_overlap / map.resolution() - 1e-9)));
  std::vector<CellBox> candidates;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Cell& c = path[i];
    if (!candidates.empty() && candidates.back().Contains(c)) continue;
    CellBox seed{c.x, c.y, c.x, c.y};
    if (i > 0) {
      const Cell& prev = path[i - 1];
      seed = CellBox{std::min(c.x, prev.x), std::min(c.y, prev.y), std::max(c.x, prev.x),
                     std::max(c.y, prev.y)};
      if (!BoxFree(map, seed)) {
        std::ostringstream os;
        const Eigen::Vector2d w = map.CellCenter(c);
        os << "box_inflation: the path cuts a corner between cells (" << prev.x << ", " << prev.y
           << ") and (" << c.x << ", " << c.y << ") near (" << w.x() << ", " << w.y()
           << ") m, so consecutive boxes cannot overlap there";
        result.status = Status::kInfeasible;
        result.message = os.str();
        return result;
      }
    }
    candidates.push_back(Grow(map, seed, reach));
  }
  result.candidate_boxes = static_cast<int>(candidates.size());

  const std::vector<CellBox> chain =
      BestChain(WithoutContainedBoxes(candidates), path.front(), path.back(), min_width);
  if (chain.empty()) {  // impossible (see BestChain); never an unsafe corridor
    result.status = Status::kSolverError;
    result.message = "box_inflation: no chain of boxes joins the start to the goal (a generator bug)";
    return result;
  }
  result.corridor.cell_boxes = chain;
  result.corridor.boxes.reserve(chain.size());
  for (const CellBox& box : chain) result.corridor.boxes.push_back(WorldBox(map, box));
  result.status = Status::kSuccess;
  return result;
}

BoxInflationOptions ReadBoxInflationOptions(ConfigReader& r) {
  BoxInflationOptions o;
  o.max_half_size = r.Number("max_half_size", o.max_half_size, NumberRange::Positive(), "m",
                             "largest growth of a box side from its seed");
  o.min_overlap = r.Number("min_overlap", o.min_overlap, NumberRange::NonNegative(), "m",
                           "junctions at least this wide in x and y wherever the map allows");
  r.RequireValid(o);
  return o;
}

}  // namespace trajlab
