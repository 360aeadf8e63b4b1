#include "bench/runner/mpi_sweep.h"

#include <mpi.h>

#include <cstdint>
#include <vector>

#include "bench/runner/mpi_dispatch.h"
#include "bench/runner/mpi_world.h"
#include "bench/runner/progress.h"
#include "core/stopwatch.h"

namespace trajlab {
namespace {

// True on every rank when `ok` is true on every rank.
bool AllRanks(bool ok) {
  int mine = ok ? 1 : 0;
  int all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  return all == 1;
}

// Rank 0's task list to every rank; `ok` false on rank 0 makes every rank return false.
bool BroadcastTodo(bool ok, std::vector<std::size_t>* todo) {
  std::int64_t count = ok ? static_cast<std::int64_t>(todo->size()) : -1;
  MPI_Bcast(&count, 1, MPI_INT64_T, 0, MPI_COMM_WORLD);
  if (count < 0) return false;
  std::vector<std::uint64_t> indices(todo->begin(), todo->end());
  indices.resize(static_cast<std::size_t>(count));
  MPI_Bcast(indices.data(), static_cast<int>(count), MPI_UINT64_T, 0, MPI_COMM_WORLD);
  todo->assign(indices.begin(), indices.end());
  return true;
}

}  // namespace

SweepResult RunMpiSweep(const Suite& suite, const SweepOptions& options, std::ostream& log) {
  const Stopwatch wall;
  const MpiSession session;
  SweepResult result;
  result.rank = MpiWorldRank();
  result.ranks = MpiWorldSize();
  const bool root = result.rank == 0;
  auto fail = [&](const std::string& message) {
    result.status = Status::kInvalidInput;
    result.message = message;
    return result;
  };

  // ---- every rank: options, suite, maps, the run list
  std::string why;
  RunFilter filter;
  RunExecutor executor;
  const SweepManifest manifest = MakeSweepManifest(suite, options.shard);
  bool loaded = options.IsValid(&why) && filter.Compile(options.filter, &why);
  if (loaded && !session.funneled()) {
    why = "the MPI library does not provide MPI_THREAD_FUNNELED";
    loaded = false;
  }
  loaded = loaded && LoadExecutor(suite, manifest, result.rank, &executor, &why);
  if (!AllRanks(loaded)) {
    if (!loaded) return fail(result.ranks > 1 ? "rank " + std::to_string(result.rank) + ": " + why : why);
    return fail(root ? "the suite could not be loaded on another rank (its message above)" : "");
  }

  // ---- rank 0: the output folder and the runs to do, broadcast
  std::vector<std::size_t> todo;
  RunsWriter writer;
  bool opened = true;
  if (root) {
    RecordedRuns recorded;
    opened = OpenSweepOutput(options, manifest, log, &result.runs_path, &recorded, &why) &&
             writer.Open(result.runs_path, /*append=*/true, &why);
    if (opened) todo = SelectRuns(executor.tasks(), recorded.run_ids, filter, options.shard, &result);
  }
  if (!BroadcastTodo(opened, &todo)) return fail(root ? why : "");

  // ---- every rank: prepare, then run what rank 0 hands out
  executor.Prepare(todo, options.jobs);
  SweepProgress progress(log, static_cast<int>(todo.size()), options.progress_redraw);
  const DispatchStats stats = DispatchTasks(
      todo, options.jobs, options.jobs,
      [&](int thread, std::size_t task) { return executor.Run(thread, task); },
      [&](std::size_t, const TaskResult& run, int) {
        ++result.ran;
        if (run.success) ++result.succeeded;
        if (!writer.AppendLine(run.line)) ++result.write_errors;
        if (options.show_progress) progress.RunDone(run.success);
      });
  if (root && options.show_progress) progress.Finish();
  if (root && result.ranks > 1) {
    log << "bench: rows by rank:";
    for (std::size_t r = 0; r < stats.rows_by_rank.size(); ++r) log << " " << stats.rows_by_rank[r];
    log << "\n";
  }
  result.wall_time_s = wall.Seconds();
  return result;
}

}  // namespace trajlab
