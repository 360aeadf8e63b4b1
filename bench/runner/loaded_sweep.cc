#include "bench/runner/loaded_sweep.h"

#include <filesystem>
#include <map>
#include <set>

#include "bench/runner/run_row.h"
#include "bench/runner/runs_file.h"
#include "bench/runner/sweep_runner.h"

namespace trajlab {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

bool HasText(const json& row, const char* key) {
  return row.contains(key) && row[key].is_string();
}

// The folder's name ("results/ablation/" -> "ablation"), made unique with a suffix.
std::string SweepLabel(const std::string& dir, const std::set<std::string>& taken) {
  fs::path path = fs::path(dir).lexically_normal();
  if (path.filename().empty()) path = path.parent_path();
  std::string base = path.filename().string();
  if (base.empty() || base == ".") base = fs::absolute(path).lexically_normal().filename().string();
  std::string label = base;
  for (int i = 2; taken.count(label) != 0; ++i) label = base + " (" + std::to_string(i) + ")";
  return label;
}

}  // namespace

LoadedSweep LoadSweep(const std::string& dir) {
  LoadedSweep sweep;
  sweep.dir = dir;
  const fs::path path = fs::path(dir) / kRunsFileName;
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    sweep.warnings.push_back("no runs.jsonl in '" + dir + "'");
    return sweep;
  }
  RecordedRuns runs;
  std::string why;
  if (!ReadRunsFile(path.string(), &runs, &why)) {
    sweep.warnings.push_back(why);
    return sweep;
  }
  if (runs.partial_tail) sweep.warnings.push_back(path.string() + ": a partial last line ignored");
  if (runs.bad_lines > 0) {
    sweep.warnings.push_back(path.string() + ": " + std::to_string(runs.bad_lines) +
                             " unreadable line(s) ignored");
  }
  std::map<int, int> newer;  // schema version -> rows skipped
  int incomplete = 0;
  for (json& row : runs.rows) {
    const int version = RowSchemaVersion(row);
    if (version > kRunSchemaVersion) {
      ++newer[version];
    } else if (!HasText(row, "variant") || !HasText(row, "status")) {
      ++incomplete;
    } else {
      sweep.rows.push_back(std::move(row));
    }
  }
  for (const auto& [version, count] : newer) {
    sweep.warnings.push_back(path.string() + ": " + std::to_string(count) + " row(s) of schema " +
                             "version " + std::to_string(version) + " skipped (this trajlab reads "
                             "versions 1 to " + std::to_string(kRunSchemaVersion) + ")");
  }
  if (incomplete > 0) {
    sweep.warnings.push_back(path.string() + ": " + std::to_string(incomplete) +
                             " row(s) without variant or status skipped");
  }
  if (sweep.rows.empty()) sweep.warnings.push_back(path.string() + ": no readable rows");
  return sweep;
}

std::vector<LoadedSweep> LoadSweeps(const std::vector<std::string>& dirs) {
  std::vector<LoadedSweep> sweeps;
  std::set<std::string> labels;
  for (const std::string& dir : dirs) {
    LoadedSweep sweep = LoadSweep(dir);
    sweep.label = SweepLabel(dir, labels);
    labels.insert(sweep.label);
    sweeps.push_back(std::move(sweep));
  }
  return sweeps;
}

}  // namespace trajlab
