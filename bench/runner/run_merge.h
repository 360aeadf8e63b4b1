// `trajlab merge DIR… --out DIR`: the rows of the shards of one suite (or of separate runs
// of it) in one runs.jsonl, losslessly: every run id once, in suite order. Refused, with
// nothing written: folders of different suites, the same folder or shard given twice,
// shards of different counts (1/3 with 1/2), a row that is no run of the suite, and a run
// recorded twice with different results (what differs is reported; rows that differ only
// in timing and metadata count once). Runs in no input are listed by id
// (docs/cluster.md). Refusals are decided before anything is written.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "core/status.h"

namespace trajlab {

struct MergeResult {
  Status status = Status::kSuccess;  // kInvalidInput: refused (message), nothing written
  std::string message;
  std::string runs_path;                 // out/runs.jsonl
  std::string suite;
  int suite_runs = 0;                    // runs in the suite
  int rows = 0;                          // rows written
  int identical_duplicates = 0;          // rows recorded again with the same results
  std::vector<std::string> missing;      // suite run ids in no input, in suite order
  std::vector<std::string> conflicts;    // "<run id>: <dir> and <dir> differ at <key>: …"
  bool write_error = false;              // out/runs.jsonl could not be written completely
};

// Inputs are sweep folders (runs.jsonl and sweep.json of `trajlab bench`). Writes
// out/runs.jsonl, out/sweep.json (the whole suite, shard 1/1, so `bench --resume` can
// fill the missing runs) and, when runs are missing, out/missing.txt (one id a line).
MergeResult MergeRuns(const std::vector<std::string>& inputs, const std::string& out_dir,
                      std::ostream& log);

inline constexpr const char* kMissingFileName = "missing.txt";

}  // namespace trajlab
