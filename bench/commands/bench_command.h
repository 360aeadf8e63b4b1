// `trajlab bench SUITE.yaml --out DIR [--jobs N] [--resume] [--filter REGEX] [--shard K/N]
// [--mpi] [--save-trajectories] [--html OUT.html]`: runs a suite (bench/runner/sweep_runner.h;
// with --mpi over the ranks of an mpirun job, bench/runner/mpi_sweep.h), appending one row per
// run to DIR/runs.jsonl, then writes DIR/summary.md and DIR/summary.csv (docs/benchmarks.md,
// docs/cluster.md) and, with --html, the dashboard (docs/dashboard.md).
#pragma once

#include <ostream>
#include <string>

namespace trajlab {

struct BenchArgs {
  std::string suite;     // SUITE.yaml
  std::string out_dir;   // --out DIR
  int jobs = 1;          // --jobs N: worker threads (per rank with --mpi), >= 1
  bool resume = false;   // --resume: skip the runs already in DIR/runs.jsonl
  std::string filter;    // --filter REGEX: only run ids matching it
  std::string shard;     // --shard K/N: only shard K of N ("" = the whole suite)
  bool mpi = false;      // --mpi: one sweep over the ranks of MPI_COMM_WORLD
  bool no_progress = false;  // --no-progress
  bool save_trajectories = false;  // --save-trajectories: DIR/trajectories.jsonl for the dashboard
  std::string html;          // --html OUT.html: the dashboard page after the report
  bool redraw = false;   // progress as one redrawn line (set by main when stderr is a TTY)
};

// True when this trajlab was built with MPI (`--mpi` available).
bool BenchHasMpi();

// Exit code: 0 the sweep ran and the report was written (failed runs are data, recorded with
// their status); 1 rows could not be written or the report failed; 2 bad input (suite or
// variant config error with file:line, unreadable map, runs.jsonl already holding rows
// without --resume, a folder of another suite or shard with --resume, bad --jobs, --filter
// or --shard, --mpi in a build without MPI). With --mpi only rank 0 prints and reports.
int RunBenchCommand(const BenchArgs& args, std::ostream& out, std::ostream& err);

}  // namespace trajlab
