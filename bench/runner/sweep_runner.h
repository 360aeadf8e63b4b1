// The sweep: every (variant, map, query, repeat) of a suite on a pool of worker threads,
// one row per run appended to DIR/runs.jsonl as it ends (docs/benchmarks.md).
//
// Sharing: each map is loaded or generated once, its queries drawn once, and prepared
// (Pipeline::Prepare) once per distinct (map, map.unknown, robot.radius) among the variants
// that still have runs to do; the PreparedMap and the Pipeline are shared read-only by all
// workers (pipeline.h's thread-safety note), and each worker keeps one PlanWorkspace per
// variant. Backends whose QpCapabilities::thread_safe is false (ipopt: MUMPS) run under
// one global mutex, so two of them never overlap, while the other runs go on in parallel.
#pragma once

#include <ostream>
#include <string>

#include "bench/runner/suite.h"
#include "core/status.h"

namespace trajlab {

struct SweepOptions {
  std::string out_dir;    // created if missing; rows go to out_dir/runs.jsonl
  int jobs = 1;           // worker threads, >= 1
  bool resume = false;    // skip the run ids already in runs.jsonl (else it must be empty)
  std::string filter;     // ECMAScript regex searched in each run id; "" = every run
  bool show_progress = true;
  bool progress_redraw = false;  // redraw one line (a terminal) instead of plain lines

  bool IsValid(std::string* why) const;
};

struct SweepResult {
  Status status = Status::kSuccess;  // kInvalidInput: the sweep could not start (message)
  std::string message;
  std::string runs_path;  // out_dir/runs.jsonl
  int total = 0;          // runs in the suite
  int already_recorded = 0;  // skipped by --resume
  int filtered_out = 0;      // not matched by --filter
  int ran = 0;               // run now (rows written or attempted)
  int succeeded = 0;         // of those, status success
  int write_errors = 0;      // rows that could not be appended
  double wall_time_s = 0.0;  // of the runs (preparation included)
};

// Never throws for a run's failure (each is a row); setup problems (bad options, an
// unreadable map, a runs file that exists without resume) are a kInvalidInput result.
SweepResult RunSweep(const Suite& suite, const SweepOptions& options, std::ostream& log);

inline constexpr const char* kRunsFileName = "runs.jsonl";

}  // namespace trajlab
