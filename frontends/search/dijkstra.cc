#include "frontends/search/dijkstra.h"

namespace trajlab {

SearchResult DijkstraSearch::DoSearch(const GridMap& map, Cell start, Cell goal,
                                      const Deadline& deadline) const {
  SearchResult result;
  RunGridBestFirst(map, start, goal, options().connectivity == 8, /*use_heuristic=*/false,
                   deadline, &scratch_, &result);
  return result;
}

}  // namespace trajlab
