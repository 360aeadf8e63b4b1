#include "frontends/search/search_registry.h"

#include <memory>

#include "frontends/search/astar.h"
#include "frontends/search/dijkstra.h"
#include "frontends/search/jps.h"
#include "frontends/search/theta_star.h"

namespace trajlab {

Registry<PathSearch>& PathSearchRegistry() {
  static Registry<PathSearch> registry(
      "path search",
      {
          {"astar", "A* with the octile heuristic (paper)", [](ConfigReader&) { return std::unique_ptr<PathSearch>(new AStarSearch()); }},
          {"dijkstra", "uniform-cost search", [](ConfigReader&) { return std::unique_ptr<PathSearch>(new DijkstraSearch()); }},
          {"jps", "jump point search", [](ConfigReader&) { return std::unique_ptr<PathSearch>(new JumpPointSearch()); }},
          {"theta_star", "any-angle Theta*", [](ConfigReader&) { return std::unique_ptr<PathSearch>(new ThetaStarSearch()); }},
      });
  return registry;
}

Registry<PathSimplifier>& PathSimplifierRegistry() {
  static Registry<PathSimplifier> registry(
      "path simplifier",
      {
          {"line_of_sight", "drop waypoints while the line of sight stays free (paper §2.2)",
           [](ConfigReader&) { return std::unique_ptr<PathSimplifier>(new LineOfSightSimplifier()); }},
          {"none", "keep every search cell", [](ConfigReader&) { return std::unique_ptr<PathSimplifier>(new NoSimplifier()); }},
      });
  return registry;
}

}  // namespace trajlab
