#include "bench/runner/run_merge.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "bench/runner/run_row.h"
#include "bench/runner/runs_file.h"
#include "bench/runner/sweep_manifest.h"
#include "bench/runner/sweep_runner.h"
#include "bench/pipeline/plan_json.h"

namespace trajlab {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Input {
  std::string dir;
  SweepManifest manifest;
  RecordedRuns runs;
};

MergeResult Refuse(MergeResult result, const std::string& message) {
  result.status = Status::kInvalidInput;
  result.message = message;
  return result;
}

std::string Canonical(const std::string& dir) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(dir, ec);
  return ec ? fs::path(dir).lexically_normal().string() : canonical.string();
}

// The results of a row: every flattened key except timing and meta.* (build, machine,
// rank, date), which may differ between two recordings of the same run.
json Results(const json& row) {
  json flat = FlattenJson(row);
  for (auto it = flat.begin(); it != flat.end();) {
    const bool drop = IsTimingKey(it.key()) || it.key().rfind("meta.", 0) == 0;
    it = drop ? flat.erase(it) : std::next(it);
  }
  return flat;
}

// The first key where two result sets differ, with both values.
std::string FirstDifference(const json& a, const json& b) {
  for (auto it = a.begin(); it != a.end(); ++it) {
    if (!b.contains(it.key())) return it.key() + " (only in the first)";
    if (b[it.key()] != it.value()) {
      return it.key() + ": " + it.value().dump() + " vs " + b[it.key()].dump();
    }
  }
  for (auto it = b.begin(); it != b.end(); ++it) {
    if (!a.contains(it.key())) return it.key() + " (only in the second)";
  }
  return "";
}

bool ReadInput(const std::string& dir, std::ostream& log, Input* input, std::string* message) {
  input->dir = dir;
  bool found = false;
  if (!ReadSweepManifest(dir, &input->manifest, &found, message)) return false;
  if (!found) {
    *message = "'" + dir + "' has no " + kManifestFileName +
               ": not a folder written by trajlab bench";
    return false;
  }
  const std::string runs_path = (fs::path(dir) / kRunsFileName).string();
  if (!ReadRunsFile(runs_path, &input->runs, message)) return false;
  if (input->runs.partial_tail) log << "merge: " << runs_path << ": partial last line ignored\n";
  if (input->runs.bad_lines > 0) {
    log << "merge: " << runs_path << ": " << input->runs.bad_lines
        << " unreadable line(s) ignored\n";
  }
  return true;
}

// Refusals about the set of inputs: the same folder or shard twice, other suites, other
// shard counts, the output among the inputs. "" when none.
std::string CheckInputs(const std::vector<Input>& inputs, const std::string& out_dir) {
  std::map<std::string, std::string> folders;  // canonical path -> as given
  std::map<int, std::string> shards;           // shard index -> folder
  const SweepManifest& first = inputs.front().manifest;
  const std::string out = Canonical(out_dir);
  for (const Input& input : inputs) {
    const SweepManifest& m = input.manifest;
    const std::string canonical = Canonical(input.dir);
    if (canonical == out) return "the output folder '" + out_dir + "' is also an input";
    if (!folders.emplace(canonical, input.dir).second) {
      return "folder '" + input.dir + "' given twice (as '" + folders[canonical] + "')";
    }
    if (!m.SameSuite(first)) {
      return "folders of different suites: '" + inputs.front().dir + "' holds suite '" +
             first.suite + "' (fingerprint " + first.fingerprint + "), '" + input.dir +
             "' holds suite '" + m.suite + "' (fingerprint " + m.fingerprint + ")";
    }
    if (m.shard.count != first.shard.count) {
      return "shards of different splits: '" + inputs.front().dir + "' is shard " +
             first.shard.ToString() + ", '" + input.dir + "' is shard " + m.shard.ToString();
    }
    if (!shards.emplace(m.shard.index, input.dir).second) {
      return "shard " + m.shard.ToString() + " given twice: '" + shards[m.shard.index] +
             "' and '" + input.dir + "'";
    }
  }
  return "";
}

}  // namespace

MergeResult MergeRuns(const std::vector<std::string>& dirs, const std::string& out_dir,
                      std::ostream& log) {
  MergeResult result;
  if (dirs.empty()) return Refuse(result, "no input folders");
  std::vector<Input> inputs(dirs.size());
  std::string why;
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    if (!ReadInput(dirs[i], log, &inputs[i], &why)) return Refuse(result, why);
  }
  why = CheckInputs(inputs, out_dir);
  if (!why.empty()) return Refuse(result, why);
  const SweepManifest& suite = inputs.front().manifest;
  result.suite = suite.suite;
  result.suite_runs = static_cast<int>(suite.run_ids.size());
  const std::set<std::string> suite_ids(suite.run_ids.begin(), suite.run_ids.end());

  // Every run id once: the first recording, later identical ones counted, different ones
  // reported.
  struct Chosen {
    const json* row;
    const std::string* dir;
  };
  std::map<std::string, Chosen> chosen;
  for (const Input& input : inputs) {
    for (const json& row : input.runs.rows) {
      const std::string id = row["run_id"].get<std::string>();
      if (suite_ids.count(id) == 0 || !row.contains("suite") || row["suite"] != suite.suite) {
        return Refuse(result, "'" + input.dir + "': row '" + id + "' is not a run of suite '" +
                                  suite.suite + "'");
      }
      const auto [it, inserted] = chosen.emplace(id, Chosen{&row, &input.dir});
      if (inserted) continue;
      const std::string difference = FirstDifference(Results(*it->second.row), Results(row));
      if (difference.empty()) {
        ++result.identical_duplicates;
      } else {
        result.conflicts.push_back(id + ": '" + *it->second.dir + "' and '" + input.dir +
                                   "' differ at " + difference);
      }
    }
  }
  if (!result.conflicts.empty()) {
    return Refuse(result, std::to_string(result.conflicts.size()) +
                              " run(s) recorded with different results (not merged; remove "
                              "one of each pair)");
  }

  // The output: rows in suite order.
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) return Refuse(result, "cannot create '" + out_dir + "': " + ec.message());
  result.runs_path = (fs::path(out_dir) / kRunsFileName).string();
  if (fs::exists(result.runs_path, ec) && fs::file_size(result.runs_path, ec) > 0) {
    return Refuse(result, result.runs_path + " already holds runs: choose an empty --out");
  }
  SweepManifest merged = suite;
  merged.shard = ShardSpec();
  if (!WriteSweepManifest(out_dir, merged, &why)) return Refuse(result, why);
  RunsWriter writer;
  if (!writer.Open(result.runs_path, /*append=*/false, &why)) return Refuse(result, why);
  for (const std::string& id : suite.run_ids) {
    const auto found = chosen.find(id);
    if (found == chosen.end()) {
      result.missing.push_back(id);
    } else if (writer.Append(*found->second.row)) {
      ++result.rows;
    } else {
      result.write_error = true;
    }
  }
  const std::string missing_path = (fs::path(out_dir) / kMissingFileName).string();
  fs::remove(missing_path, ec);
  if (!result.missing.empty()) {
    std::ofstream out(missing_path);
    for (const std::string& id : result.missing) out << id << "\n";
    if (!out) result.write_error = true;
  }
  return result;
}

}  // namespace trajlab
