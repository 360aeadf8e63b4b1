#include "core/map_io/load_map.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/map_io/movingai_map.h"

namespace trajlab {

const char* ToString(MapFormat format) {
  switch (format) {
    case MapFormat::kRosYaml:
      return "ros_yaml";
    case MapFormat::kMovingAi:
      return "movingai";
  }
  return "unknown";
}

bool MapFormatOf(const std::string& path, MapFormat* format, std::string* why) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".yaml" || extension == ".yml") {
    *format = MapFormat::kRosYaml;
    return true;
  }
  if (extension == ".map") {
    *format = MapFormat::kMovingAi;
    return true;
  }
  if (why != nullptr) {
    *why = "cannot tell the map format of '" + path + "' from its extension '" + extension +
           "'; supported: .yaml/.yml (ROS map_server YAML + PGM image), .map (MovingAI grid)";
  }
  return false;
}

ReadResult<GridMap> LoadMap(const std::string& path, const LoadMapOptions& options) {
  std::string why;
  MapFormat format;
  if (!MapFormatOf(path, &format, &why)) {
    return ReadResult<GridMap>::Failure(Status::kInvalidInput, why);
  }
  if (!options.IsValid(&why)) return ReadResult<GridMap>::Failure(Status::kInvalidInput, why);
  switch (format) {
    case MapFormat::kRosYaml:
      return ReadRosMap(path, options.ros);
    case MapFormat::kMovingAi:
      return ReadMovingAiMap(path, options.ros.max_cells);
  }
  return ReadResult<GridMap>::Failure(Status::kInvalidInput, "unhandled map format");
}

}  // namespace trajlab
