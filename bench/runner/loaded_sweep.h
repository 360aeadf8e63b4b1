// The sweeps a report reads (`trajlab report DIR [DIR2 …]`): each folder's runs.jsonl rows
// that this trajlab can read, and in words what it could not, so that a report shows what is
// readable instead of failing on a partial file, rows of a newer schema or a folder without rows.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace trajlab {

// What a folder gave: its rows (schema-checked) and what could not be read, in words.
struct LoadedSweep {
  std::string dir;
  std::string label;                   // the folder's name, made unique among the sweeps
  std::vector<nlohmann::json> rows;
  std::vector<std::string> warnings;   // "partial last line ignored", "3 rows of schema 9 …"
};

// Reads dir/runs.jsonl; never fails: a missing or empty file is a sweep without rows and a
// warning, unreadable lines, a partial tail and rows of an unknown schema version or without
// variant/status are skipped with a warning.
LoadedSweep LoadSweep(const std::string& dir);

// LoadSweep of each folder, labels unique among them, in the given order.
std::vector<LoadedSweep> LoadSweeps(const std::vector<std::string>& dirs);

}  // namespace trajlab
