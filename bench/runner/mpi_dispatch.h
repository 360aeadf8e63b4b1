// Dynamic hand-out of tasks over MPI_COMM_WORLD, for sweeps whose runs differ 100× in cost
// (so no static split). Rank 0 holds the queue of task indices and is a worker too: its
// `jobs` threads take tasks from the queue directly, while its main thread answers the
// other ranks. Every other rank keeps at most jobs + 1 tasks (one queued ahead of its
// threads, so that none waits a round trip) and asks for one more each time it returns a
// finished row. Rank 0 gets every row, its own and the others', on its main thread, in
// arrival order. All MPI calls are made by the main thread of each rank (MPI_THREAD_FUNNELED);
// when idle it sleeps in steps of at most 1 ms instead of spinning in MPI, so that it costs
// no core next to the workers on a small machine.
//
// A rank that dies takes the job down (OpenMPI's mpirun ends every rank when one exits
// abnormally): what it had in flight is not recorded, and `--resume` runs it again.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "bench/runner/run_executor.h"

namespace trajlab {

// Runs `task` on worker thread `thread` (< jobs) of this rank.
using RunTaskFunction = std::function<TaskResult(int thread, std::size_t task)>;
// Rank 0 only: a finished task, from `rank`.
using RecordRowFunction =
    std::function<void(std::size_t task, const TaskResult& result, int rank)>;

struct DispatchStats {
  std::vector<int> rows_by_rank;  // rank 0: rows each rank returned; elsewhere empty
};

// Collective: every rank calls it with the same `jobs` (>= 1; MPI initialised with at least
// MPI_THREAD_FUNNELED); `todo`, the tasks to hand out, and `root_jobs`, the threads of rank
// 0 that run tasks (the sweep: jobs; 0 makes rank 0 a pure dispatcher, for measuring how
// many rows it can take), are read on rank 0 only. Returns when every task is recorded
// (rank 0) or when rank 0 says there is nothing left (the others).
DispatchStats DispatchTasks(const std::vector<std::size_t>& todo, int jobs, int root_jobs,
                            const RunTaskFunction& run, const RecordRowFunction& record);

}  // namespace trajlab
