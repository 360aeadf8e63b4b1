#include "frontends/search/astar.h"

namespace trajlab {

namespace {

// Returns the number of expansions; the goal is reached when nodes[goal] is closed.
// *timed_out: the deadline passed first.
template <bool kEight, bool kHeuristic>
std::size_t BestFirst(const SearchGrid& grid, std::int32_t start, std::int32_t goal,
                      const Deadline& deadline, NodeTable<std::uint64_t>& nodes,
                      OpenList<GridEntry, std::uint64_t>& open, bool* timed_out) {
  const std::uint8_t* free = grid.free_data();
  const std::array<std::int32_t, 8>& offset = grid.offsets();
  const int stride = grid.stride();
  const int goal_x = grid.PaddedX(goal);
  const int goal_y = grid.PaddedY(goal);
  const auto heuristic = [&](int x, int y) -> std::uint64_t {
    return kHeuristic ? GridDistance(x - goal_x, y - goal_y, kEight) : 0;
  };

  nodes.Begin(grid.node_count());
  open.Begin(&nodes, grid.node_count());
  SearchNode<std::uint64_t>& first = nodes.Touch(start);
  first.g = 0;
  first.parent = -1;
  open.Push(GridEntry(start, 0, heuristic(grid.PaddedX(start), grid.PaddedY(start))));

  std::size_t expansions = 0;
  *timed_out = false;
  while (!open.empty()) {
    if (PathSearch::DeadlineCheckDue(deadline, expansions)) {
      *timed_out = true;
      break;
    }
    const std::int32_t id = open.Pop();
    if (id == goal) break;
    ++expansions;
    const std::uint64_t g = nodes[id].g;
    const int x = id % stride;
    const int y = id / stride;

    const auto relax = [&](std::int32_t next, std::uint64_t cost, int k) {
      const std::uint64_t next_g = g + cost;
      if (!nodes.Seen(next)) {
        SearchNode<std::uint64_t>& node = nodes.Touch(next);
        node.g = next_g;
        node.parent = id;
        open.Push(GridEntry(next, next_g,
                                heuristic(x + SearchGrid::kDx[k], y + SearchGrid::kDy[k])));
        return;
      }
      SearchNode<std::uint64_t>& node = nodes[next];
      if (node.heap_pos == kClosed || next_g >= node.g) return;
      node.g = next_g;
      node.parent = id;
      open.Decrease(GridEntry(next, next_g,
                                  heuristic(x + SearchGrid::kDx[k], y + SearchGrid::kDy[k])));
    };

    bool cardinal_free[4];
    for (int k = 0; k < 4; ++k) {
      const std::int32_t next = id + offset[k];
      cardinal_free[k] = free[next] != 0;
      if (cardinal_free[k]) relax(next, kCardinalCost, k);
    }
    if (kEight) {
      // No corner cutting: a diagonal needs both cardinal cells beside it free.
      for (int i = 0; i < 4; ++i) {
        const int k = 4 + i;
        const std::int32_t next = id + offset[k];
        if (cardinal_free[i] && cardinal_free[(i + 1) & 3] && free[next] != 0) {
          relax(next, kDiagonalCost, k);
        }
      }
    }
  }
  return expansions;
}

}  // namespace

void RunGridBestFirst(const GridMap& map, Cell start, Cell goal, bool eight_connected,
                      bool use_heuristic, const Deadline& deadline, GridSearchScratch* scratch,
                      SearchResult* result) {
  SearchGrid& grid = scratch->grid;
  grid.Prepare(map);
  const std::int32_t from = grid.Id(start);
  const std::int32_t to = grid.Id(goal);
  auto run = eight_connected
                 ? (use_heuristic ? &BestFirst<true, true> : &BestFirst<true, false>)
                 : (use_heuristic ? &BestFirst<false, true> : &BestFirst<false, false>);
  bool timed_out = false;
  result->expansions = run(grid, from, to, deadline, scratch->nodes, scratch->open, &timed_out);
  if (timed_out) {
    *result = TimeLimitResult(deadline, result->expansions);
    return;
  }
  if (!scratch->nodes.Seen(to) || scratch->nodes[to].heap_pos != kClosed) {
    result->status = Status::kInfeasible;
    result->message = "no path: the goal " + DescribeCell(map, goal) +
                      " is not reachable from the start " + DescribeCell(map, start) + " (" +
                      std::to_string(eight_connected ? 8 : 4) + "-connected, no corner cutting)";
    return;
  }
  TraceParents(scratch->nodes, to, &scratch->ids);
  result->cells.clear();
  result->cells.reserve(scratch->ids.size());
  for (std::int32_t id : scratch->ids) result->cells.push_back(grid.CellOf(id));
  result->status = Status::kSuccess;
}

SearchResult AStarSearch::DoSearch(const GridMap& map, Cell start, Cell goal,
                                   const Deadline& deadline) const {
  SearchResult result;
  RunGridBestFirst(map, start, goal, options().connectivity == 8, /*use_heuristic=*/true,
                   deadline, &scratch_, &result);
  return result;
}

}  // namespace trajlab
