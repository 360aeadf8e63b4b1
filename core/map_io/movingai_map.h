// Readers of the MovingAI grid path-finding benchmark (Sturtevant 2012): `.map` grids and
// `.scen` scenario lists. Format: tests/data/README.md and docs/maps.md.
//
// A `.map` becomes a GridMap with y = row (row 0 of the file is y = 0), x = column,
// resolution 1 and origin (0, 0), so a scenario's (x, y) is directly a Cell of that map.
// Passable: '.' 'G' 'S'; blocked: '@' 'O' 'T' 'W'. CRLF line endings are accepted.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/cell.h"
#include "core/grid_map.h"
#include "core/map_io/map_limits.h"
#include "core/map_io/read_result.h"

namespace trajlab {

// One row of a `.scen` file: `bucket map W H sx sy gx gy optimal_length`.
struct MovingAiScenario {
  int bucket = 0;
  std::string map_name;   // as written, e.g. "maps/mazes/maze512-1-0.map"
  int map_width = 0;      // cells; must equal the .map's width
  int map_height = 0;     // cells; must equal the .map's height
  Cell start;             // x = column, y = row, 0-based
  Cell goal;
  double optimal_length = 0.0;  // 8-connected octile length, diagonal √2, no corner cutting
  int line = 0;                 // 1-based line in the .scen file, for reports
};

// Reads a `.map` file. Errors (status kInvalidInput) name the file, line and column.
// A map of more than max_cells cells is rejected after its header (map_limits.h).
ReadResult<GridMap> ReadMovingAiMap(const std::string& path,
                                    std::int64_t max_cells = kDefaultMaxMapCells);
// Same from text already in memory; `source` names it in messages.
ReadResult<GridMap> ParseMovingAiMap(const std::string& text, const std::string& source,
                                     std::int64_t max_cells = kDefaultMaxMapCells);

// Reads a `.scen` file (first line `version 1`; blank lines are skipped).
ReadResult<std::vector<MovingAiScenario>> ReadMovingAiScenarios(const std::string& path);
ReadResult<std::vector<MovingAiScenario>> ParseMovingAiScenarios(const std::string& text,
                                                                 const std::string& source);

// True when the scenario's declared size equals the map's and its start and goal are in
// bounds; otherwise false with the reason (naming the scenario's line) in *why.
bool ScenarioFitsMap(const MovingAiScenario& scenario, const GridMap& map, std::string* why);

}  // namespace trajlab
