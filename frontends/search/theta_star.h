// Theta* (Nash, Daniel, Koenig & Felner 2007): any-angle A*. When a node's parent sees a
// neighbour (line_of_sight.h), the neighbour is linked straight to that parent, so paths
// follow any angle instead of the 45° grid moves. The expansions use the same grid moves
// as astar, and a single grid move always has line of sight, so every node's cost is at
// most its grid (octile) distance and the path is never longer than A*'s. Costs are
// Euclidean (double), the heuristic is the Euclidean distance to the goal.
//
// SearchResult::cells holds the path's vertices (start, turning points, goal).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "frontends/search/open_list.h"
#include "frontends/search/path_search.h"
#include "frontends/search/search_grid.h"

namespace trajlab {

class ThetaStarSearch : public PathSearch {
 public:
  using PathSearch::PathSearch;
  std::string name() const override { return "theta_star"; }

 protected:
  SearchResult DoSearch(const GridMap& map, Cell start, Cell goal,
                        const Deadline& deadline) const override;

 private:
  struct Entry {  // open-list entry: f = g + h, ties to the smaller h
    double f;
    double h;
    std::int32_t node;
    std::int32_t id() const { return node; }
    friend bool operator<(const Entry& a, const Entry& b) {
      return a.f < b.f || (a.f == b.f && a.h < b.h);
    }
  };
  mutable SearchGrid grid_;
  mutable NodeTable<double> nodes_;
  mutable OpenList<Entry, double> open_;
  mutable std::vector<std::int32_t> ids_;
};

}  // namespace trajlab
