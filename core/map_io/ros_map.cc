#include "core/map_io/ros_map.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <utility>

#include <yaml-cpp/yaml.h>

namespace trajlab {
namespace {

// Raised inside the YAML parser only, turned into a ReadResult before returning.
struct YamlError {
  Status status;
  std::string message;
};

std::string Where(const std::string& source, const YAML::Mark& mark) {
  if (mark.is_null() || mark.line < 0) return source + ": ";
  return source + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1) +
         ": ";
}

const char* KindOf(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "an empty value";
    case YAML::NodeType::Scalar:
      return "a scalar";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    default:
      return "nothing";
  }
}

class YamlReader {
 public:
  YamlReader(const YAML::Node& root, const std::string& source) : root_(root), source_(source) {}

  // The node under `key`, or throws YamlError naming the key and what it should hold.
  YAML::Node Require(const char* key, const char* expected) const {
    const YAML::Node node = root_[key];
    if (!node.IsDefined()) {
      throw YamlError{Status::kInvalidInput, source_ + ": missing required key '" + key +
                                                 "' (expected " + expected + ")"};
    }
    return node;
  }

  [[noreturn]] void Fail(const YAML::Node& node, const std::string& what) const {
    throw YamlError{Status::kInvalidInput, Where(source_, node.Mark()) + what};
  }

  double Number(const YAML::Node& node, const std::string& name) const {
    double value = 0.0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
      Fail(node, "key '" + name + "' must be a finite number, found " + Describe(node));
    }
    return value;
  }

  std::string Describe(const YAML::Node& node) const {
    if (node.IsScalar()) return "'" + node.Scalar() + "'";
    if (node.IsSequence()) return "a list of " + std::to_string(node.size());
    return KindOf(node);
  }

 private:
  const YAML::Node& root_;
  const std::string& source_;
};

RosMapYaml ParseYamlOrThrow(const std::string& text, const std::string& yaml_path) {
  const YAML::Node root = YAML::Load(text);
  if (!root.IsMap()) {
    throw YamlError{Status::kInvalidInput,
                    Where(yaml_path, root.Mark()) + "expected a YAML mapping with the keys image, " +
                        "resolution, origin, negate, occupied_thresh, free_thresh, found " +
                        KindOf(root)};
  }
  const YamlReader reader(root, yaml_path);
  RosMapYaml yaml;

  const YAML::Node image = reader.Require("image", "the image file name");
  if (!image.IsScalar() || image.Scalar().empty()) {
    reader.Fail(image, "key 'image' must be a file name, found " + reader.Describe(image));
  }
  yaml.image = image.Scalar();
  const std::filesystem::path image_path(yaml.image);
  yaml.image_path =
      image_path.is_absolute()
          ? image_path.lexically_normal().string()
          : (std::filesystem::path(yaml_path).parent_path() / image_path).lexically_normal().string();

  const YAML::Node resolution = reader.Require("resolution", "metres per cell, a number > 0");
  yaml.resolution = reader.Number(resolution, "resolution");
  if (!(yaml.resolution >= kMinMapResolution && yaml.resolution <= kMaxMapResolution)) {
    std::ostringstream os;
    os << "key 'resolution' must be between " << kMinMapResolution << " and "
       << kMaxMapResolution << " metres per cell, found " << reader.Describe(resolution);
    reader.Fail(resolution, os.str());
  }

  const YAML::Node origin = reader.Require("origin", "a list [x, y, yaw] in metres and radians");
  if (!origin.IsSequence() || origin.size() != 3) {
    reader.Fail(origin, "key 'origin' must be a list of 3 numbers [x, y, yaw], found " +
                            reader.Describe(origin));
  }
  const double x = reader.Number(origin[0], "origin[0] (x)");
  const double y = reader.Number(origin[1], "origin[1] (y)");
  for (int axis = 0; axis < 2; ++axis) {
    const double value = axis == 0 ? x : y;
    if (std::abs(value) > kMaxMapOriginMagnitude) {
      std::ostringstream os;
      os << "key 'origin' must have |x|, |y| <= " << kMaxMapOriginMagnitude
         << " m, found origin[" << axis << "] = " << reader.Describe(origin[axis]);
      reader.Fail(origin[axis], os.str());
    }
  }
  const double yaw = reader.Number(origin[2], "origin[2] (yaw)");
  if (yaw != 0.0) {
    throw YamlError{Status::kUnsupported,
                    Where(yaml_path, origin[2].Mark()) + "origin yaw " + origin[2].Scalar() +
                        " rad is not supported: trajlab grids are axis-aligned (yaw must be 0)"};
  }
  yaml.origin = Eigen::Vector2d(x, y);

  const YAML::Node negate = reader.Require("negate", "0 or 1");
  int negate_value = -1;
  bool negate_bool = false;
  if (negate.IsScalar() && YAML::convert<int>::decode(negate, negate_value) &&
      (negate_value == 0 || negate_value == 1)) {
    yaml.negate = negate_value == 1;
  } else if (negate.IsScalar() && YAML::convert<bool>::decode(negate, negate_bool)) {
    yaml.negate = negate_bool;
  } else {
    reader.Fail(negate, "key 'negate' must be 0 or 1, found " + reader.Describe(negate));
  }

  const YAML::Node occupied = reader.Require("occupied_thresh", "a number in [0, 1]");
  const YAML::Node free = reader.Require("free_thresh", "a number in [0, 1]");
  yaml.occupied_thresh = reader.Number(occupied, "occupied_thresh");
  yaml.free_thresh = reader.Number(free, "free_thresh");
  const auto check_unit_interval = [&reader](const YAML::Node& node, double value,
                                              const char* name) {
    if (value < 0.0 || value > 1.0) {
      reader.Fail(node, std::string("key '") + name + "' must lie in [0, 1], found " +
                            reader.Describe(node));
    }
  };
  check_unit_interval(occupied, yaml.occupied_thresh, "occupied_thresh");
  check_unit_interval(free, yaml.free_thresh, "free_thresh");
  if (!(yaml.free_thresh < yaml.occupied_thresh)) {
    reader.Fail(free, "free_thresh (" + free.Scalar() + ") must be smaller than occupied_thresh (" +
                          occupied.Scalar() + ")");
  }

  const YAML::Node mode = root["mode"];
  if (mode.IsDefined() && !mode.IsNull()) {
    const std::string name = mode.IsScalar() ? mode.Scalar() : std::string();
    if (name == "trinary") {
      yaml.mode = RosMapMode::kTrinary;
    } else if (name == "scale") {
      yaml.mode = RosMapMode::kScale;
    } else if (name == "raw") {
      yaml.mode = RosMapMode::kRaw;
    } else {
      reader.Fail(mode, "key 'mode' must be one of trinary, scale, raw, found " +
                            reader.Describe(mode));
    }
  }
  return yaml;
}

}  // namespace

const char* ToString(RosMapMode mode) {
  switch (mode) {
    case RosMapMode::kTrinary:
      return "trinary";
    case RosMapMode::kScale:
      return "scale";
    case RosMapMode::kRaw:
      return "raw";
  }
  return "unknown";
}

bool RosMapOptions::IsValid(std::string* why) const {
  if (unknown_policy != UnknownPolicy::kOccupied && unknown_policy != UnknownPolicy::kFree) {
    if (why != nullptr) *why = "RosMapOptions: unknown_policy must be occupied or free";
    return false;
  }
  if (max_cells <= 0) {
    if (why != nullptr) *why = "RosMapOptions: max_cells must be positive";
    return false;
  }
  return true;
}

ReadResult<RosMapYaml> ParseRosMapYaml(const std::string& text, const std::string& yaml_path) {
  try {
    return ReadResult<RosMapYaml>::Success(ParseYamlOrThrow(text, yaml_path));
  } catch (const YamlError& e) {
    return ReadResult<RosMapYaml>::Failure(e.status, e.message);
  } catch (const YAML::Exception& e) {
    // Syntax errors and anything else yaml-cpp reports, with its position.
    return ReadResult<RosMapYaml>::Failure(Status::kInvalidInput,
                                           Where(yaml_path, e.mark) + "YAML error: " + e.msg);
  }
}

ReadResult<RosMapYaml> ReadRosMapYaml(const std::string& yaml_path) {
  ReadResult<std::string> file = ReadWholeFile(yaml_path, "ROS map YAML");
  if (!file.ok()) return ReadResult<RosMapYaml>::FailureFrom(file);
  return ParseRosMapYaml(file.value, yaml_path);
}

Occupancy ClassifyRosPixel(int value, int maxval, const RosMapYaml& yaml) {
  const int v8 = maxval == 255 ? value : value * 255 / maxval;
  const int q = yaml.negate ? 255 - v8 : v8;
  double p = 0.0;
  if (yaml.mode == RosMapMode::kRaw) {
    if (q > 100) return Occupancy::kUnknown;  // not an occupancy percentage (255 is ROS's -1)
    p = q / 100.0;
  } else {
    p = (255 - q) / 255.0;
  }
  if (p > yaml.occupied_thresh) return Occupancy::kOccupied;
  if (p < yaml.free_thresh) return Occupancy::kFree;
  return Occupancy::kUnknown;
}

GridMap RosImageToGridMap(const PgmImage& image, const RosMapYaml& yaml) {
  // A 256-entry table: classification depends only on the pixel value.
  std::array<Occupancy, 256> table{};
  for (int v = 0; v <= image.maxval; ++v) table[v] = ClassifyRosPixel(v, image.maxval, yaml);
  GridMap map(image.width, image.height, yaml.resolution, yaml.origin);
  for (int row = 0; row < image.height; ++row) {
    const int y = image.height - 1 - row;  // image row 0 is the top (largest y)
    for (int x = 0; x < image.width; ++x) map.Set(Cell{x, y}, table[image.At(x, row)]);
  }
  return map;
}

ReadResult<GridMap> ReadRosMap(const std::string& yaml_path, const RosMapOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) return ReadResult<GridMap>::Failure(Status::kInvalidInput, why);
  const ReadResult<RosMapYaml> yaml = ReadRosMapYaml(yaml_path);
  if (!yaml.ok()) return ReadResult<GridMap>::FailureFrom(yaml);
  ReadResult<PgmImage> image = ReadPgm(yaml.value.image_path);
  if (!image.ok()) {
    return ReadResult<GridMap>::Failure(
        image.status, image.message + " (the image named by '" + yaml_path + "')");
  }
  const std::string too_large = CheckMapCells(image.value.width, image.value.height,
                                              options.max_cells, "max_cells");
  if (!too_large.empty()) {
    return ReadResult<GridMap>::Failure(
        Status::kInvalidInput, yaml.value.image_path + ": " + too_large + " (the image named by '" +
                                   yaml_path + "')");
  }
  GridMap map = RosImageToGridMap(image.value, yaml.value);
  if (!options.keep_unknown) map = map.ResolveUnknown(options.unknown_policy);
  return ReadResult<GridMap>::Success(std::move(map));
}

}  // namespace trajlab
