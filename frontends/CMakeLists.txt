# trajlab_frontends: path search, path simplification and corridor generation.

# trajlab_corridor: safety corridors of free boxes along a dense path (paper §2.3, Fig. 2).
add_library(trajlab_corridor STATIC
  corridor/corridor_generator.cc
  corridor/box_inflation.cc
  corridor/corridor_registry.cc
)
target_link_libraries(trajlab_corridor PUBLIC trajlab_core)

# trajlab_frontends: grid path search (astar, dijkstra, jps, theta_star), line of sight and
# path simplification (docs/path_search.md).
add_library(trajlab_frontends STATIC
  search/path_search.cc
  search/search_grid.cc
  search/astar.cc
  search/dijkstra.cc
  search/jps.cc
  search/jump_stops.cc
  search/theta_star.cc
  search/line_of_sight.cc
  search/path_simplifier.cc
  search/search_registry.cc
)
target_link_libraries(trajlab_frontends PUBLIC trajlab_core)
