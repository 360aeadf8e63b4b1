#include "bench/runner/mpi_dispatch.h"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "bench/runner/mpi_world.h"

namespace trajlab {
namespace {

constexpr int kTagTask = 1;  // rank 0 -> worker: one task index (uint64)
constexpr int kTagStop = 2;  // rank 0 -> worker: nothing left (empty)
constexpr int kTagRow = 3;   // worker -> rank 0: task index, success byte, row text
constexpr auto kIdleWait = std::chrono::milliseconds(1);

using Finished = std::deque<std::pair<std::size_t, TaskResult>>;

std::string PackRow(std::size_t task, const TaskResult& result) {
  const std::uint64_t index = task;
  std::string bytes(sizeof(index) + 1, '\0');
  std::memcpy(&bytes[0], &index, sizeof(index));
  bytes[sizeof(index)] = result.success ? 1 : 0;
  return bytes + result.line;
}

void UnpackRow(const std::string& bytes, std::size_t* task, TaskResult* result) {
  std::uint64_t index = 0;
  std::memcpy(&index, bytes.data(), sizeof(index));
  *task = static_cast<std::size_t>(index);
  result->success = bytes[sizeof(index)] != 0;
  result->line = bytes.substr(sizeof(index) + 1);
}

// The next pending message with `tag` from `source` (MPI_ANY_SOURCE/TAG allowed), if any.
bool Pending(int source, int tag, MPI_Status* status) {
  int flag = 0;
  MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, status);
  return flag != 0;
}

// One rank's tasks, the threads that run them and what they finished, under one mutex.
class RankQueue {
 public:
  explicit RankQueue(std::deque<std::size_t> tasks, bool more_will_come)
      : tasks_(std::move(tasks)), stop_(!more_will_come) {}
  ~RankQueue() {
    Stop();
    for (std::thread& thread : threads_) thread.join();
  }

  // `threads` threads that run tasks until Stop() and no task is left.
  void Start(int threads, const RunTaskFunction& run) {
    for (int t = 0; t < threads; ++t) {
      threads_.emplace_back([this, &run, t] {
        std::size_t task = 0;
        while (TakeForThread(&task)) Finish(task, run(t, task));
      });
    }
  }
  void Push(std::size_t task) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      tasks_.push_back(task);
    }
    work_cv_.notify_one();
  }
  // No more tasks will be pushed: the threads end once the queue is empty.
  void Stop() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    work_cv_.notify_all();
  }
  // A task for another rank, if any is left.
  bool Pop(std::size_t* task) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (tasks_.empty()) return false;
    *task = tasks_.front();
    tasks_.pop_front();
    return true;
  }
  Finished TakeFinished() {
    Finished done;
    std::lock_guard<std::mutex> lock(mutex_);
    done.swap(finished_);
    return done;
  }
  // Nothing queued, running or finished and not yet taken.
  bool Idle() {
    std::lock_guard<std::mutex> lock(mutex_);
    return tasks_.empty() && running_ == 0 && finished_.empty();
  }
  // Sleeps until a task finishes, at most kIdleWait.
  void WaitForFinished() {
    std::unique_lock<std::mutex> lock(mutex_);
    finished_cv_.wait_for(lock, kIdleWait, [&] { return !finished_.empty(); });
  }

 private:
  bool TakeForThread(std::size_t* task) {
    std::unique_lock<std::mutex> lock(mutex_);
    work_cv_.wait(lock, [&] { return !tasks_.empty() || stop_; });
    if (tasks_.empty()) return false;
    *task = tasks_.front();
    tasks_.pop_front();
    ++running_;
    return true;
  }
  void Finish(std::size_t task, TaskResult result) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      finished_.emplace_back(task, std::move(result));
      --running_;
    }
    finished_cv_.notify_one();
  }

  std::mutex mutex_;
  std::condition_variable work_cv_;      // a task was pushed, or Stop()
  std::condition_variable finished_cv_;  // a task finished
  std::deque<std::size_t> tasks_;
  Finished finished_;
  int running_ = 0;
  bool stop_ = false;
  std::vector<std::thread> threads_;
};

DispatchStats RunRankZero(const std::vector<std::size_t>& todo, int jobs, int root_jobs,
                          int ranks, const RunTaskFunction& run,
                          const RecordRowFunction& record) {
  DispatchStats stats;
  stats.rows_by_rank.assign(ranks, 0);
  RankQueue queue(std::deque<std::size_t>(todo.begin(), todo.end()), /*more_will_come=*/false);
  auto send_task = [&](int rank) {
    std::size_t next = 0;
    if (!queue.Pop(&next)) return false;
    const std::uint64_t task = next;
    MPI_Send(&task, 1, MPI_UINT64_T, rank, kTagTask, MPI_COMM_WORLD);
    return true;
  };
  // Each other rank first gets its window, before rank 0's own threads start taking.
  int remote_in_flight = 0;
  for (int rank = 1; rank < ranks; ++rank) {
    for (int k = 0; k < jobs + 1 && send_task(rank); ++k) ++remote_in_flight;
  }
  queue.Start(root_jobs, run);

  while (true) {
    bool progressed = false;
    for (const auto& [task, result] : queue.TakeFinished()) {
      record(task, result, 0);
      ++stats.rows_by_rank[0];
      progressed = true;
    }
    MPI_Status status;
    while (Pending(MPI_ANY_SOURCE, kTagRow, &status)) {
      int size = 0;
      MPI_Get_count(&status, MPI_BYTE, &size);
      std::string bytes(static_cast<std::size_t>(size), '\0');
      const int source = status.MPI_SOURCE;
      MPI_Recv(&bytes[0], size, MPI_BYTE, source, kTagRow, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      std::size_t task = 0;
      TaskResult result;
      UnpackRow(bytes, &task, &result);
      --remote_in_flight;
      if (send_task(source)) ++remote_in_flight;  // before recording: keep the worker busy
      record(task, result, source);
      ++stats.rows_by_rank[source];
      progressed = true;
    }
    if (remote_in_flight == 0 && queue.Idle()) break;
    if (!progressed) queue.WaitForFinished();
  }
  for (int rank = 1; rank < ranks; ++rank) {
    MPI_Send(nullptr, 0, MPI_BYTE, rank, kTagStop, MPI_COMM_WORLD);
  }
  return stats;
}

void RunWorkerRank(int jobs, const RunTaskFunction& run) {
  RankQueue queue({}, /*more_will_come=*/true);
  queue.Start(jobs, run);
  bool stopped = false;
  while (!stopped) {
    bool progressed = false;
    MPI_Status status;
    while (Pending(0, MPI_ANY_TAG, &status)) {
      progressed = true;
      if (status.MPI_TAG == kTagTask) {
        std::uint64_t task = 0;
        MPI_Recv(&task, 1, MPI_UINT64_T, 0, kTagTask, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        queue.Push(static_cast<std::size_t>(task));
      } else {
        // Rank 0 stops a rank only once it has all of its rows: nothing is queued or running.
        MPI_Recv(nullptr, 0, MPI_BYTE, 0, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        stopped = true;
      }
    }
    for (const auto& [task, result] : queue.TakeFinished()) {
      std::string bytes = PackRow(task, result);
      MPI_Send(&bytes[0], static_cast<int>(bytes.size()), MPI_BYTE, 0, kTagRow, MPI_COMM_WORLD);
      progressed = true;
    }
    if (!progressed && !stopped) queue.WaitForFinished();
  }
}

}  // namespace

DispatchStats DispatchTasks(const std::vector<std::size_t>& todo, int jobs, int root_jobs,
                            const RunTaskFunction& run, const RecordRowFunction& record) {
  const int rank = MpiWorldRank();
  const int ranks = MpiWorldSize();
  if (rank == 0) {
    const int threads = ranks == 1 ? std::max(root_jobs, 1) : root_jobs;  // alone: it runs them
    return RunRankZero(todo, jobs, threads, ranks, run, record);
  }
  RunWorkerRank(jobs, run);
  return {};
}

}  // namespace trajlab
