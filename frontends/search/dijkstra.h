// Dijkstra's algorithm on the grid graph: the A* loop with h = 0. Expands every node
// cheaper than the goal, so it is the slow reference for the other searches.
#pragma once

#include <string>

#include "frontends/search/astar.h"
#include "frontends/search/path_search.h"

namespace trajlab {

class DijkstraSearch : public PathSearch {
 public:
  using PathSearch::PathSearch;
  std::string name() const override { return "dijkstra"; }

 protected:
  SearchResult DoSearch(const GridMap& map, Cell start, Cell goal,
                        const Deadline& deadline) const override;

 private:
  mutable GridSearchScratch scratch_;
};

}  // namespace trajlab
