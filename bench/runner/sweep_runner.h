// The sweep: every (variant, map, query, repeat) of a suite on a pool of worker threads,
// one row per run appended to DIR/runs.jsonl as it ends (docs/benchmarks.md). What a run
// shares with the others (maps, prepared maps, pipelines, workspaces) is RunExecutor's
// (run_executor.h); the MPI sweep (mpi_sweep.h) uses the same output rules and run
// selection, declared here.
#pragma once

#include <cstddef>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "bench/runner/run_executor.h"
#include "bench/runner/run_filter.h"
#include "bench/runner/runs_file.h"
#include "bench/runner/shard.h"
#include "bench/runner/suite.h"
#include "bench/runner/sweep_manifest.h"
#include "core/status.h"

namespace trajlab {

struct SweepOptions {
  std::string out_dir;    // created if missing; rows go to out_dir/runs.jsonl
  int jobs = 1;           // worker threads (per rank under MPI), >= 1
  bool resume = false;    // skip the run ids already in runs.jsonl (else it must be empty)
  std::string filter;     // ECMAScript regex searched in each run id; "" = every run
  ShardSpec shard;        // --shard K/N: only the runs of shard K (shard.h)
  bool show_progress = true;
  bool progress_redraw = false;  // redraw one line (a terminal) instead of plain lines
  bool save_trajectories = false;  // also out_dir/trajectories.jsonl (trajectory_record.h)

  bool IsValid(std::string* why) const;
};

struct SweepResult {
  Status status = Status::kSuccess;  // kInvalidInput: the sweep could not start (message)
  std::string message;
  std::string runs_path;  // out_dir/runs.jsonl
  int total = 0;          // runs in the suite
  int already_recorded = 0;  // skipped by --resume
  int filtered_out = 0;      // not matched by --filter
  int other_shards = 0;      // not in --shard
  int ran = 0;               // run now (rows written or attempted)
  int succeeded = 0;         // of those, status success
  int write_errors = 0;      // rows that could not be appended
  double wall_time_s = 0.0;  // of the runs (preparation included)
  int rank = 0;              // MPI: this process's rank (only rank 0 writes and reports)
  int ranks = 1;             // MPI: the number of ranks
};

// Never throws for a run's failure (each is a row); setup problems (bad options, an
// unreadable map, a runs file that exists without resume) are a kInvalidInput result.
SweepResult RunSweep(const Suite& suite, const SweepOptions& options, std::ostream& log);

inline constexpr const char* kRunsFileName = "runs.jsonl";

// The output folder: created if missing; without resume a runs.jsonl holding rows is
// refused, with resume a partial last line is cut off and the recorded rows read into
// `recorded`; a sweep.json of another suite or shard is refused; then `manifest` is
// written. False with a message (bad input).
bool OpenSweepOutput(const SweepOptions& options, const SweepManifest& manifest,
                     std::ostream& log, std::string* runs_path, RecordedRuns* recorded,
                     std::string* message);

// The indices of the tasks to run now: not in `recorded`, accepted by `filter`, in
// `shard`; sets result->total and counts the others into result's skip counters.
std::vector<std::size_t> SelectRuns(const std::vector<SweepTask>& tasks,
                                    const std::set<std::string>& recorded,
                                    const RunFilter& filter, const ShardSpec& shard,
                                    SweepResult* result);

// Loads the executor and checks that its tasks are the manifest's run ids (the suite read
// the same way twice); false with a message.
bool LoadExecutor(const Suite& suite, const SweepManifest& manifest, int rank,
                  RunExecutor* executor, std::string* message);

}  // namespace trajlab
