#include "frontends/search/jps.h"

namespace trajlab {

namespace {

// Direction indices follow SearchGrid: 0..3 cardinal (E, N, W, S), 4 + i the diagonal
// between cardinals i and (i + 1) % 4.
constexpr int kNoDirection = -1;
// heap_pos of a node generated with f equal to the minimum of the open list: it waits on
// the `ready` stack instead of the heap (its g is already optimal, the heuristic being
// consistent), so it costs no heap push and pop.
constexpr std::int32_t kReady = -2;

class Jumper {
 public:
  Jumper(const SearchGrid& grid, const JumpStops& stops, std::int32_t goal)
      : free_(grid.free_data()),
        offset_(grid.offsets()),
        stops_(stops),
        goal_(goal),
        goal_x_(grid.PaddedX(goal)),
        goal_y_(grid.PaddedY(goal)) {}

  // Jumps from `id` (padded (x, y)) along cardinal c; returns the first jump point (a cell
  // with a forced neighbour, or the goal) and its distance in steps, or -1 when an obstacle
  // ends the run first. One bit scan finds the first stop cell (jump_stops.h).
  std::int32_t Jump(std::int32_t id, int x, int y, int c, int* steps) const {
    const bool horizontal = (c & 1) == 0;
    const int from = horizontal ? x : y;
    const int stop = stops_.FirstStop(c, x, y);
    const int n = c < 2 ? stop - from : from - stop;
    if (horizontal ? y == goal_y_ : x == goal_x_) {  // the goal on this line, before the stop
      const int ahead = c < 2 ? (horizontal ? goal_x_ : goal_y_) - from
                              : from - (horizontal ? goal_x_ : goal_y_);
      if (ahead > 0 && ahead <= n) {
        *steps = ahead;
        return goal_;
      }
    }
    const std::int32_t at = id + n * offset_[c];
    if (free_[at] == 0) return -1;
    *steps = n;
    return at;
  }

  // A forced neighbour on side `side` of n reached by `step`: n+side is free, n−step+side
  // is blocked.
  bool Forced(std::int32_t n, std::int32_t step, std::int32_t side) const {
    return free_[n + side] != 0 && free_[n - step + side] == 0;
  }

 private:
  const std::uint8_t* free_;
  const std::array<std::int32_t, 8>& offset_;
  const JumpStops& stops_;
  std::int32_t goal_;
  int goal_x_;
  int goal_y_;
};

// What a node's `aux` field records about the jump that reached it: the direction of
// arrival (0..7), and for a straight jump point found during a diagonal sweep from the
// parent, the sweep's diagonal (0..3) and its number of diagonal steps before the turn.
struct Arrival {
  int direction;
  int diagonal;
  int diagonal_steps;
};
inline std::int32_t EncodeArrival(int direction, int diagonal, int diagonal_steps) {
  return direction | (diagonal << 3) | (diagonal_steps << 5);
}
inline Arrival DecodeArrival(std::int32_t aux) {
  return Arrival{aux & 7, (aux >> 3) & 3, aux >> 5};
}

// Jump search proper; returns the expansions. The goal is reached when it is closed.
//
// Intermediate diagonal jump points are never put on the open list (Harabor & Grastien
// 2014): a diagonal sweep continues to its end, and every straight jump point found from a
// cell of it becomes a direct successor, with the sweep's turning cell recorded in `aux`.
// Without corner cutting a diagonally reached cell has exactly the successors {diagonal,
// its two straight components}, which is what the sweep generates, so the search graph is
// JPS's with the diagonal nodes contracted away and lengths stay optimal. Only the start
// and straight-arrived jump points are expanded.
std::size_t JumpSearch(const SearchGrid& grid, const JumpStops& stops, std::int32_t start,
                       std::int32_t goal, const Deadline& deadline,
                       NodeTable<std::uint64_t>& nodes, OpenList<GridEntry, std::uint64_t>& open,
                       std::vector<std::int32_t>& ready, bool* timed_out) {
  const Jumper jumper(grid, stops, goal);
  const std::uint8_t* free = grid.free_data();
  const std::array<std::int32_t, 8>& offset = grid.offsets();
  const int stride = grid.stride();
  const int goal_x = grid.PaddedX(goal);
  const int goal_y = grid.PaddedY(goal);

  nodes.Begin(grid.node_count());
  open.Begin(&nodes, grid.node_count());
  SearchNode<std::uint64_t>& first = nodes.Touch(start);
  first.g = 0;
  first.parent = -1;
  first.aux = kNoDirection;
  open.Push(GridEntry(start, 0, GridDistance(grid.PaddedX(start) - goal_x,
                                                 grid.PaddedY(start) - goal_y, true)));

  std::int32_t parent = -1;
  std::uint64_t parent_f = 0;
  ready.clear();
  const auto relax = [&](std::int32_t next, std::uint64_t next_g, int nx, int ny,
                         std::int32_t aux) {
    const bool seen = nodes.Seen(next);
    // Closed and ready nodes (heap_pos < 0) already have their optimal g.
    if (seen && (nodes[next].heap_pos < 0 || next_g >= nodes[next].g)) return;
    SearchNode<std::uint64_t>& node = nodes.Touch(next);
    node.g = next_g;
    node.parent = parent;
    node.aux = aux;
    const GridEntry entry =
        GridEntry(next, next_g, GridDistance(nx - goal_x, ny - goal_y, true));
    if (seen) {
      open.Decrease(entry);
    } else if (entry.f() == parent_f) {
      // f equals the open list's minimum: expandable now, so it skips the heap.
      node.heap_pos = kReady;
      ready.push_back(next);
    } else {
      open.Push(entry);
    }
  };
  // Straight jump from `from` (at g, padded (x, y)) along cardinal c.
  const auto straight = [&](std::int32_t from, std::uint64_t g, int x, int y, int c,
                            std::int32_t aux_high) {
    int steps = 0;
    const std::int32_t next = jumper.Jump(from, x, y, c, &steps);
    if (next < 0) return;
    relax(next, g + static_cast<std::uint64_t>(steps) * kCardinalCost,
          x + steps * SearchGrid::kDx[c], y + steps * SearchGrid::kDy[c], c | aux_high);
  };
  // Diagonal sweep from the expanded node along diagonal 4 + i.
  const auto sweep = [&](std::int32_t from, std::uint64_t g, int x, int y, int i) {
    const int a = i;
    const int b = (i + 1) & 3;
    const std::int32_t step_a = offset[a];
    const std::int32_t step_b = offset[b];
    std::int32_t at = from;
    for (int k = 1;; ++k) {
      if (free[at + step_a] == 0 || free[at + step_b] == 0 || free[at + step_a + step_b] == 0) {
        return;
      }
      at += step_a + step_b;
      const std::uint64_t at_g = g + static_cast<std::uint64_t>(k) * kDiagonalCost;
      const int at_x = x + k * SearchGrid::kDx[4 + i];
      const int at_y = y + k * SearchGrid::kDy[4 + i];
      if (at == goal) {
        relax(at, at_g, at_x, at_y, EncodeArrival(4 + i, i, k));
        return;
      }
      const std::int32_t aux_high = EncodeArrival(0, i, k);
      straight(at, at_g, at_x, at_y, a, aux_high);
      straight(at, at_g, at_x, at_y, b, aux_high);
    }
  };

  std::size_t expansions = 0;
  *timed_out = false;
  while (!ready.empty() || !open.empty()) {
    // Every expansion: one may scan whole rows and columns (jump_stops.h).
    if (deadline.Expired()) {
      *timed_out = true;
      break;
    }
    std::int32_t id;
    if (!ready.empty()) {
      id = ready.back();
      ready.pop_back();
      nodes[id].heap_pos = kClosed;
    } else {
      id = open.Pop();
    }
    if (id == goal) break;
    ++expansions;
    parent = id;
    const std::uint64_t g = nodes[id].g;
    const int x = id % stride;
    const int y = id / stride;
    parent_f = g + GridDistance(x - goal_x, y - goal_y, true);
    if (nodes[id].aux == kNoDirection) {
      for (int c = 0; c < 4; ++c) straight(id, g, x, y, c, 0);
      for (int i = 0; i < 4; ++i) sweep(id, g, x, y, i);
      continue;
    }
    // Every expanded node other than the start arrived along a cardinal.
    const int arrival = DecodeArrival(nodes[id].aux).direction;
    straight(id, g, x, y, arrival, 0);
    const int left = (arrival + 1) & 3;   // cardinal 90° counter-clockwise
    const int right = (arrival + 3) & 3;  // cardinal 90° clockwise
    if (jumper.Forced(id, offset[arrival], offset[left])) {
      straight(id, g, x, y, left, 0);
      sweep(id, g, x, y, arrival);  // diagonal between arrival and left
    }
    if (jumper.Forced(id, offset[arrival], offset[right])) {
      straight(id, g, x, y, right, 0);
      sweep(id, g, x, y, right);  // diagonal between right and arrival
    }
  }
  return expansions;
}

}  // namespace

SearchResult JumpPointSearch::DoSearch(const GridMap& map, Cell start, Cell goal,
                                       const Deadline& deadline) const {
  SearchResult result;
  if (options().connectivity != 8) {
    RunGridBestFirst(map, start, goal, /*eight_connected=*/false, /*use_heuristic=*/true,
                     deadline, &scratch_, &result);
    return result;
  }
  SearchGrid& grid = scratch_.grid;
  grid.Prepare(map);
  stops_.Prepare(grid);
  const std::int32_t from = grid.Id(start);
  const std::int32_t to = grid.Id(goal);
  bool timed_out = false;
  result.expansions = JumpSearch(grid, stops_, from, to, deadline, scratch_.nodes,
                                 scratch_.open, ready_, &timed_out);
  if (timed_out) return TimeLimitResult(deadline, result.expansions);
  if (!scratch_.nodes.Seen(to) || scratch_.nodes[to].heap_pos != kClosed) {
    result.status = Status::kInfeasible;
    result.message = "no path: the goal " + DescribeCell(map, goal) +
                     " is not reachable from the start " + DescribeCell(map, start) +
                     " (8-connected, no corner cutting)";
    return result;
  }
  // Expand each jump (diagonal part, then straight part) into its cells.
  TraceParents(scratch_.nodes, to, &scratch_.ids);
  Cell at = grid.CellOf(scratch_.ids.front());
  result.cells.push_back(at);
  for (std::size_t i = 1; i < scratch_.ids.size(); ++i) {
    const Arrival arrival = DecodeArrival(scratch_.nodes[scratch_.ids[i]].aux);
    for (int k = 0; k < arrival.diagonal_steps; ++k) {
      at.x += SearchGrid::kDx[4 + arrival.diagonal];
      at.y += SearchGrid::kDy[4 + arrival.diagonal];
      result.cells.push_back(at);
    }
    const Cell next = grid.CellOf(scratch_.ids[i]);
    const int sx = (next.x > at.x) - (next.x < at.x);
    const int sy = (next.y > at.y) - (next.y < at.y);
    while (at != next) {
      at.x += sx;
      at.y += sy;
      result.cells.push_back(at);
    }
  }
  result.status = Status::kSuccess;
  return result;
}

}  // namespace trajlab
