// Interface of the corridor stage: grow free boxes along a dense grid path.
#pragma once

#include <string>
#include <vector>

#include "core/cell.h"
#include "core/grid_map.h"
#include "core/corridor.h"

namespace trajlab {

class CorridorGenerator {
 public:
  virtual ~CorridorGenerator() = default;
  virtual std::string name() const = 0;

  // `map` is the robot-inflated map the path was searched on; `path` the dense path (every
  // cell, consecutive cells 8-adjacent), start first. Validates the input, times the call,
  // runs DoGenerate and then verifies the corridor's guarantees (Corridor::Verify) so a
  // generator bug surfaces as kSolverError, never as a silently unsafe corridor.
  CorridorResult Generate(const GridMap& map, const std::vector<Cell>& path) const;

 protected:
  virtual CorridorResult DoGenerate(const GridMap& map, const std::vector<Cell>& path) const = 0;
};

}  // namespace trajlab
