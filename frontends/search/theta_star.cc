#include "frontends/search/theta_star.h"

#include <cmath>

#include "frontends/search/line_of_sight.h"

namespace trajlab {

SearchResult ThetaStarSearch::DoSearch(const GridMap& map, Cell start, Cell goal,
                                       const Deadline& deadline) const {
  grid_.Prepare(map);
  const SearchGrid& grid = grid_;
  const bool eight = options().connectivity == 8;
  const std::uint8_t* free = grid.free_data();
  const std::array<std::int32_t, 8>& offset = grid.offsets();
  const int stride = grid.stride();
  const std::int32_t from = grid.Id(start);
  const std::int32_t to = grid.Id(goal);
  const int goal_x = grid.PaddedX(to);
  const int goal_y = grid.PaddedY(to);
  const auto distance = [](int dx, int dy) {
    return std::sqrt(static_cast<double>(dx) * dx + static_cast<double>(dy) * dy);
  };
  // Padded coordinates: the walk stays between two in-map cells, never on the border.
  const auto padded_free = [free, stride](int x, int y) {
    return free[static_cast<std::size_t>(y) * stride + x] != 0;
  };

  nodes_.Begin(grid.node_count());
  open_.Begin(&nodes_, grid.node_count());
  SearchNode<double>& first = nodes_.Touch(from);
  first.g = 0.0;
  first.parent = -1;
  open_.Push(Entry{distance(start.x - goal.x, start.y - goal.y),
                   distance(start.x - goal.x, start.y - goal.y), from});

  SearchResult result;
  while (!open_.empty()) {
    if (DeadlineCheckDue(deadline, result.expansions)) {
      return TimeLimitResult(deadline, result.expansions);
    }
    const std::int32_t id = open_.Pop();
    if (id == to) break;
    ++result.expansions;
    const double g = nodes_[id].g;
    const std::int32_t parent = nodes_[id].parent;
    const int x = id % stride;
    const int y = id / stride;
    const int px = parent >= 0 ? parent % stride : x;
    const int py = parent >= 0 ? parent / stride : y;
    const double parent_g = parent >= 0 ? nodes_[parent].g : g;

    const auto relax = [&](std::int32_t next, int k) {
      const bool seen = nodes_.Seen(next);
      if (seen && nodes_[next].heap_pos == kClosed) return;
      const int nx = x + SearchGrid::kDx[k];
      const int ny = y + SearchGrid::kDy[k];
      double next_g;
      std::int32_t next_parent;
      if (parent >= 0 && SupercoverIsFree(px, py, nx, ny, padded_free)) {
        next_g = parent_g + distance(nx - px, ny - py);  // path 2: straight from the parent
        next_parent = parent;
      } else {
        next_g = g + (k < 4 ? 1.0 : std::sqrt(2.0));  // path 1: the grid move
        next_parent = id;
      }
      if (seen && next_g >= nodes_[next].g) return;
      SearchNode<double>& node = nodes_.Touch(next);
      node.g = next_g;
      node.parent = next_parent;
      const double h = distance(nx - goal_x, ny - goal_y);
      if (seen) {
        open_.Decrease(Entry{next_g + h, h, next});
      } else {
        open_.Push(Entry{next_g + h, h, next});
      }
    };

    bool cardinal_free[4];
    for (int k = 0; k < 4; ++k) {
      const std::int32_t next = id + offset[k];
      cardinal_free[k] = free[next] != 0;
      if (cardinal_free[k]) relax(next, k);
    }
    if (eight) {
      for (int i = 0; i < 4; ++i) {
        const std::int32_t next = id + offset[4 + i];
        if (cardinal_free[i] && cardinal_free[(i + 1) & 3] && free[next] != 0) relax(next, 4 + i);
      }
    }
  }

  if (!nodes_.Seen(to) || nodes_[to].heap_pos != kClosed) {
    result.status = Status::kInfeasible;
    result.message = "no path: the goal " + DescribeCell(map, goal) +
                     " is not reachable from the start " + DescribeCell(map, start);
    return result;
  }
  TraceParents(nodes_, to, &ids_);
  result.cells.reserve(ids_.size());
  for (std::int32_t id : ids_) result.cells.push_back(grid.CellOf(id));
  result.status = Status::kSuccess;
  return result;
}

}  // namespace trajlab
