// `trajlab bench SUITE.yaml --out DIR [--jobs N] [--resume] [--filter REGEX]`: runs a suite
// (bench/runner/sweep_runner.h), appending one row per run to DIR/runs.jsonl, then writes
// DIR/summary.md and DIR/summary.csv (docs/benchmarks.md).
#pragma once

#include <ostream>
#include <string>

namespace trajlab {

struct BenchArgs {
  std::string suite;     // SUITE.yaml
  std::string out_dir;   // --out DIR
  int jobs = 1;          // --jobs N: worker threads, >= 1
  bool resume = false;   // --resume: skip the runs already in DIR/runs.jsonl
  std::string filter;    // --filter REGEX: only run ids matching it
  bool no_progress = false;  // --no-progress
  bool redraw = false;   // progress as one redrawn line (set by main when stderr is a TTY)
};

// Exit code: 0 the sweep ran and the report was written (failed runs are data, recorded with
// their status); 1 rows could not be written or the report failed; 2 bad input (suite or
// variant config error with file:line, unreadable map, runs.jsonl already holding rows
// without --resume, bad --jobs or --filter).
int RunBenchCommand(const BenchArgs& args, std::ostream& out, std::ostream& err);

}  // namespace trajlab
