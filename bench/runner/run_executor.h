// The runs of a suite, ready to execute one at a time from any number of worker threads:
// each map is built (loaded or generated) once and its queries drawn once; each distinct
// (map, map.unknown, robot.radius) among the runs to do is prepared (Pipeline::Prepare)
// once and shared read-only, with the Pipelines, by all workers (pipeline.h's thread-safety
// note); each worker keeps one PlanWorkspace per variant. Backends whose
// QpCapabilities::thread_safe is false (ipopt: MUMPS) run under one mutex, so two of them
// never overlap while the other runs go on in parallel.
//
// Used by the local sweep (sweep_runner.h) and by every rank of an MPI sweep
// (mpi_sweep.h), which build the same task list from the same suite and so agree on what a
// task index means.
#pragma once

#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "bench/runner/query_sampler.h"
#include "bench/runner/suite.h"
#include "bench/pipeline/pipeline.h"

namespace trajlab {

// One run of the suite.
struct SweepTask {
  int variant = 0;
  int map = 0;
  int query = 0;
  int repeat = 0;
  int prepared = 0;    // which prepared map it plans on
  std::string run_id;  // RunId(variant, map, query, repeat)
};

// A finished run: its row as one line of runs.jsonl (no newline) and whether it succeeded.
struct TaskResult {
  std::string line;
  bool success = false;
  std::string trajectory_line;  // its drill-down record (trajectory_record.h) when saving them
};

class RunExecutor {
 public:
  // Builds every map and its queries and lists every run in sweep order (map, variant,
  // query, repeat). `rank` is recorded in each row as meta.rank (-1: null, not an MPI run).
  // False with a message when a map cannot be built or its queries cannot be drawn.
  bool Load(const Suite& suite, int rank, std::string* message);

  const std::vector<SweepTask>& tasks() const { return tasks_; }

  // Whether Run() also writes each run's trajectory record (`bench --save-trajectories`).
  void set_save_trajectories(bool save) { save_trajectories_ = save; }
  // One MapRecordJson line per map of the suite, for the dashboard's drill-down.
  std::vector<std::string> MapRecordLines() const;

  // Prepares, on `jobs` threads, the maps that the tasks in `todo` plan on, and makes room
  // for `jobs` workers. Call before Run().
  void Prepare(const std::vector<std::size_t>& todo, int jobs);

  // Runs task `index` (one of Prepare's `todo`) as worker `worker` (< jobs). Thread-safe
  // across distinct workers; a run that throws is a solver_error row, never an exception.
  TaskResult Run(int worker, std::size_t index);

 private:
  struct LoadedMap {
    GridMap map;
    std::vector<SuiteQuery> queries;
  };

  const Suite* suite_ = nullptr;
  int rank_ = -1;
  bool save_trajectories_ = false;
  std::vector<LoadedMap> maps_;
  std::vector<SweepTask> tasks_;
  std::vector<int> prepared_map_;        // prepared index -> map index
  std::vector<int> prepared_by_;         // prepared index -> a variant with its key
  std::vector<PreparedMap> prepared_;
  std::vector<Pipeline> pipelines_;      // per variant
  std::vector<bool> serialised_;         // per variant: its backend is not thread-safe
  std::mutex serial_backend_;            // held around every run of such a backend
  std::vector<std::vector<std::unique_ptr<PlanWorkspace>>> workspaces_;  // [worker][variant]
};

}  // namespace trajlab
