// Jump point search (Harabor & Grastien 2011) in its variant for grids WITHOUT corner
// cutting (the move set of Harabor & Grastien 2014): A* over "jump points" only, found by
// scanning straight and diagonal runs instead of pushing every cell on the open list.
// Returns the same optimal lengths as astar with far fewer open-list operations.
//
// Rules (travel direction d; a diagonal step needs both side cells free):
//  - Straight run along d: stops at a cell n with a forced neighbour, i.e. a side cell
//    n+s that is free while the cell behind it, n−d+s, is blocked (the optimal way to
//    n+s then goes through n). Successors of n: d, plus s and the diagonal d+s for each
//    forced side s.
//  - Diagonal run along (dx, dy): stops at a cell from which the straight run along dx or
//    along dy finds a jump point. Without corner cutting a diagonal move has no forced
//    neighbours. Successors: the diagonal and its two straight components.
//  - The goal is a jump point; the start expands all 8 directions.
// Intermediate diagonal jump points are contracted away: a diagonal sweep runs to its end
// and each straight jump point found from one of its cells becomes a direct successor, so
// only the start and straight-arrived jump points are expanded. Straight jumps scan 64
// cells a step on per-map bit tables of "stop here" cells (jump_stops.h), built once per
// map, never per query. Successors whose f equals the expanded node's skip the heap.
// For 4-connectivity the pruning rules differ; this implementation falls back to astar's
// best-first loop there (same results as astar, same speed).
//
// SearchResult::cells is the dense path (each jump segment expanded into its cells).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "frontends/search/astar.h"
#include "frontends/search/jump_stops.h"
#include "frontends/search/path_search.h"

namespace trajlab {

class JumpPointSearch : public PathSearch {
 public:
  using PathSearch::PathSearch;
  std::string name() const override { return "jps"; }

 protected:
  SearchResult DoSearch(const GridMap& map, Cell start, Cell goal,
                        const Deadline& deadline) const override;

 private:
  mutable GridSearchScratch scratch_;
  mutable JumpStops stops_;  // per-map straight-jump bit tables, rebuilt with the grid
  mutable std::vector<std::int32_t> ready_;  // nodes to expand before the heap's minimum
};

}  // namespace trajlab
