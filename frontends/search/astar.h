// A* on the grid graph (the paper's path search, §2.1): octile heuristic for 8-connectivity,
// Manhattan for 4, both consistent, so the first time the goal leaves the open list its
// cost is optimal and no node is ever reopened. Ties of f go to the smaller h.
//
// The best-first loop here is shared: dijkstra runs it with no heuristic, and jps falls back
// to it for 4-connectivity.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "frontends/search/open_list.h"
#include "frontends/search/path_search.h"
#include "frontends/search/search_grid.h"

namespace trajlab {

// Mutable per-instance buffers of the integer-cost grid searches, all sized to the map.
struct GridSearchScratch {
  SearchGrid grid;
  NodeTable<std::uint64_t> nodes;
  OpenList<GridEntry, std::uint64_t> open;
  std::vector<std::int32_t> ids;  // path ids while tracing
};

// Runs best-first search from start to goal (both free, distinct) over the grid moves.
// Fills result->status (kSuccess, kInfeasible or, when `deadline` passes, kTimeLimit),
// message, dense cells and expansions.
void RunGridBestFirst(const GridMap& map, Cell start, Cell goal, bool eight_connected,
                      bool use_heuristic, const Deadline& deadline, GridSearchScratch* scratch,
                      SearchResult* result);

class AStarSearch : public PathSearch {
 public:
  using PathSearch::PathSearch;
  std::string name() const override { return "astar"; }

 protected:
  SearchResult DoSearch(const GridMap& map, Cell start, Cell goal,
                        const Deadline& deadline) const override;

 private:
  mutable GridSearchScratch scratch_;
};

}  // namespace trajlab
