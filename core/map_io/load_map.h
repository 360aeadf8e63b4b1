// One entry point for every map file the tools accept, chosen by the file's extension:
// .yaml / .yml -> ROS map_server map (YAML + PGM), .map -> MovingAI grid.
#pragma once

#include <string>

#include "core/grid_map.h"
#include "core/map_io/read_result.h"
#include "core/map_io/ros_map.h"

namespace trajlab {

enum class MapFormat { kRosYaml, kMovingAi };
const char* ToString(MapFormat format);  // "ros_yaml", "movingai"

// The format a path's extension names (case-insensitive); false with the supported kinds
// listed in *why for any other extension.
bool MapFormatOf(const std::string& path, MapFormat* format, std::string* why);

struct LoadMapOptions {
  // Options of the ROS reader (unknown policy, default: unknown cells are occupied).
  // MovingAI maps have no unknown cells, so they ignore it; its max_cells caps both kinds.
  RosMapOptions ros;

  bool IsValid(std::string* why) const { return ros.IsValid(why); }
};

// Reads `path` with the reader its extension names. Coordinates: ROS maps are in metres;
// MovingAI maps have resolution 1 and origin (0, 0), so world (x, y) lies in cell (x, y).
ReadResult<GridMap> LoadMap(const std::string& path, const LoadMapOptions& options = {});

}  // namespace trajlab
