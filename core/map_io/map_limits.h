// What no map can be: the bounds every reader checks before it builds a GridMap, so that a
// degenerate file (resolution 1e-300, origin 1e308, 10¹⁰ cells) is bad input with the key
// named instead of a map on which every coordinate computation overflows or runs out of
// memory.
#pragma once

#include <cstdint>
#include <string>

namespace trajlab {

// Metres per cell: a micrometre to a kilometre.
inline constexpr double kMinMapResolution = 1e-6;
inline constexpr double kMaxMapResolution = 1e3;
// |origin| per axis, metres: 10⁸ m is beyond any Earth frame (UTM northings stay below 10⁷).
inline constexpr double kMaxMapOriginMagnitude = 1e8;
// Default cap on width × height (LoadMapOptions::max_cells, config map.max_cells).
inline constexpr std::int64_t kDefaultMaxMapCells = 100000000;

// Empty when width × height ≤ max_cells, else "W x H = N cells exceeds the limit of M
// cells (<key>)" naming `key`, the setting that raises it.
inline std::string CheckMapCells(std::int64_t width, std::int64_t height, std::int64_t max_cells,
                                 const std::string& key) {
  const std::int64_t cells = width * height;
  if (cells <= max_cells) return {};
  return "the map has " + std::to_string(width) + " x " + std::to_string(height) + " = " +
         std::to_string(cells) + " cells, above the limit of " + std::to_string(max_cells) +
         " cells (" + key + ")";
}

}  // namespace trajlab
