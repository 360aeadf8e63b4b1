// Reader of ROS map_server maps: a YAML file naming a PGM image plus its geometry and
// occupancy thresholds. Conventions (docs/maps.md):
//  - image row 0 is the top of the map, so image row r, column c becomes cell (c, H-1-r);
//  - `origin` [x, y, yaw] is the world pose of the lower-left pixel's outer corner, which is
//    GridMap's origin; only yaw = 0 is supported (a rotated grid is rejected as unsupported);
//  - occupancy p = (255 - v) / 255 for pixel value v (v / 255 with `negate: 1`);
//    p > occupied_thresh -> occupied, p < free_thresh -> free, otherwise unknown;
//  - unknown cells then become occupied (or free) per RosMapOptions::unknown_policy.
#pragma once

#include <string>

#include <Eigen/Core>

#include "core/grid_map.h"
#include "core/map_io/map_limits.h"
#include "core/map_io/pgm_image.h"
#include "core/map_io/read_result.h"

namespace trajlab {

// map_server's `mode`. For planning all three are reduced to free / occupied / unknown:
//  trinary, scale: the thresholds above (scale's in-between grey levels are "unknown" here,
//    where map_server would publish a graded cost 1..99);
//  raw: map_server publishes q = v (255 - v with negate) itself as the occupancy value, so
//    q in 0..100 is read as the probability p = q / 100 and classified with the same
//    thresholds (q = 0 free, q = 100 occupied for the usual thresholds); q > 100 (255 is
//    ROS's -1) is unknown.
enum class RosMapMode { kTrinary, kScale, kRaw };
const char* ToString(RosMapMode mode);

// The YAML's content, validated.
struct RosMapYaml {
  std::string image;              // as written in the YAML
  std::string image_path;         // resolved against the YAML's folder unless absolute
  double resolution = 0.0;        // metres per cell, > 0
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // metres; yaw must be 0
  bool negate = false;            // true: white is occupied
  double occupied_thresh = 0.65;  // in [0, 1], > free_thresh
  double free_thresh = 0.196;     // in [0, 1]
  RosMapMode mode = RosMapMode::kTrinary;  // `mode` is optional; map_server's default
};

struct RosMapOptions {
  // "Unknown cells count as occupied unless the config says otherwise" (issue #2): a planner
  // must not route through space the map never observed.
  UnknownPolicy unknown_policy = UnknownPolicy::kOccupied;
  // true: return the raw trinary map with Occupancy::kUnknown cells kept (unknown_policy
  // is then not applied).
  bool keep_unknown = false;
  // Larger images are rejected before the grid is built (map_limits.h).
  std::int64_t max_cells = kDefaultMaxMapCells;

  bool IsValid(std::string* why) const;
};

// Reads and validates the YAML. Required keys: image, resolution, origin, negate,
// occupied_thresh, free_thresh; optional: mode. Other keys are ignored, as map_server does.
// Errors name the file, the key and (for a present but wrong value) its line and column.
ReadResult<RosMapYaml> ReadRosMapYaml(const std::string& yaml_path);
// Same from text; `yaml_path` names it in messages and anchors a relative image path.
ReadResult<RosMapYaml> ParseRosMapYaml(const std::string& text, const std::string& yaml_path);

// Trinary classification of one pixel value (0..maxval) per the YAML's mode and thresholds.
// maxval < 255 is first scaled to 8 bits as v * 255 / maxval (integer division).
Occupancy ClassifyRosPixel(int value, int maxval, const RosMapYaml& yaml);

// The trinary grid of an image under the YAML's geometry (y flipped: row r -> y = H-1-r).
GridMap RosImageToGridMap(const PgmImage& image, const RosMapYaml& yaml);

// YAML + image -> GridMap, with the unknown policy applied unless options.keep_unknown.
ReadResult<GridMap> ReadRosMap(const std::string& yaml_path, const RosMapOptions& options = {});

}  // namespace trajlab
