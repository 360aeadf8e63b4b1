// `trajlab merge DIR… --out DIR`: the rows of a suite's shards (or separate sweeps of it) in
// one runs.jsonl, then its report (bench/runner/run_merge.h, docs/cluster.md).
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace trajlab {

struct MergeArgs {
  std::vector<std::string> inputs;  // sweep folders
  std::string out_dir;              // --out DIR
};

// Exit code: 0 merged, every run of the suite present, report written; 1 merged but runs
// are missing (listed, and in DIR/missing.txt), or a file could not be written; 2 refused
// (different suites, a folder or shard given twice, a run recorded with different results,
// a folder that is no sweep), nothing written.
int RunMergeCommand(const MergeArgs& args, std::ostream& out, std::ostream& err);

}  // namespace trajlab
