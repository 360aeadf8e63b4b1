// The explicit name -> factory tables of the path searches and the path simplifiers
// (config `search: {type: ...}` and `simplifier: {type: ...}`).
#pragma once

#include "core/registry.h"
#include "frontends/search/path_search.h"
#include "frontends/search/path_simplifier.h"

namespace trajlab {

// astar, dijkstra, jps, theta_star (default SearchOptions; set others with SetOptions).
Registry<PathSearch>& PathSearchRegistry();

// line_of_sight, none.
Registry<PathSimplifier>& PathSimplifierRegistry();

}  // namespace trajlab
