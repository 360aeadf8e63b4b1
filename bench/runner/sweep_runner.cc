#include "bench/runner/sweep_runner.h"

#include <filesystem>
#include <mutex>

#include "bench/runner/progress.h"
#include "bench/runner/thread_pool.h"
#include "bench/runner/trajectory_record.h"
#include "core/stopwatch.h"

namespace trajlab {
namespace {

namespace fs = std::filesystem;

SweepResult Failure(SweepResult result, const std::string& message) {
  result.status = Status::kInvalidInput;
  result.message = message;
  return result;
}

std::string Describe(const SweepManifest& m) {
  return "shard " + m.shard.ToString() + " of suite '" + m.suite + "' (fingerprint " +
         m.fingerprint + ")";
}

}  // namespace

bool SweepOptions::IsValid(std::string* why) const {
  if (out_dir.empty()) {
    if (why) *why = "the output folder is empty";
    return false;
  }
  if (jobs < 1 || jobs > 1024) {
    if (why) *why = "jobs must be in [1, 1024], got " + std::to_string(jobs);
    return false;
  }
  return true;
}

bool OpenSweepOutput(const SweepOptions& options, const SweepManifest& manifest,
                     std::ostream& log, std::string* runs_path, RecordedRuns* recorded,
                     std::string* message) {
  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (ec) {
    *message = "cannot create '" + options.out_dir + "': " + ec.message();
    return false;
  }
  *runs_path = (fs::path(options.out_dir) / kRunsFileName).string();
  *recorded = RecordedRuns();
  if (options.resume) {
    SweepManifest before;
    bool found = false;
    if (!ReadSweepManifest(options.out_dir, &before, &found, message)) return false;
    if (found && (!before.SameSuite(manifest) || !(before.shard == manifest.shard))) {
      *message = "cannot resume '" + options.out_dir + "': it holds " + Describe(before) +
                 ", this sweep is " + Describe(manifest);
      return false;
    }
    bool cut = false;
    if (!RepairRunsFileTail(*runs_path, &cut, message)) return false;
    if (cut) log << "bench: removed a partial last line from " << *runs_path << "\n";
    if (!ReadRunsFile(*runs_path, recorded, message)) return false;
    if (recorded->bad_lines > 0) {
      log << "bench: " << recorded->bad_lines << " unreadable line(s) in " << *runs_path
          << " ignored (their runs are done again)\n";
    }
  } else if (fs::exists(*runs_path, ec) && fs::file_size(*runs_path, ec) > 0) {
    *message = *runs_path +
               " already holds runs: pass --resume to continue it, or choose another --out";
    return false;
  }
  return WriteSweepManifest(options.out_dir, manifest, message);
}

std::vector<std::size_t> SelectRuns(const std::vector<SweepTask>& tasks,
                                    const std::set<std::string>& recorded,
                                    const RunFilter& filter, const ShardSpec& shard,
                                    SweepResult* result) {
  std::vector<std::size_t> todo;
  result->total = static_cast<int>(tasks.size());
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const std::string& id = tasks[i].run_id;
    if (!InShard(id, shard)) {
      ++result->other_shards;
    } else if (recorded.count(id) != 0) {
      ++result->already_recorded;
    } else if (!filter.Accepts(id)) {
      ++result->filtered_out;
    } else {
      todo.push_back(i);
    }
  }
  return todo;
}

bool LoadExecutor(const Suite& suite, const SweepManifest& manifest, int rank,
                  RunExecutor* executor, std::string* message) {
  if (!executor->Load(suite, rank, message)) return false;
  const std::vector<SweepTask>& tasks = executor->tasks();
  bool same = tasks.size() == manifest.run_ids.size();
  for (std::size_t i = 0; same && i < tasks.size(); ++i) same = tasks[i].run_id == manifest.run_ids[i];
  if (!same) *message = "internal error: the suite's runs differ from its manifest's run ids";
  return same;
}

SweepResult RunSweep(const Suite& suite, const SweepOptions& options, std::ostream& log) {
  const Stopwatch wall;
  SweepResult result;
  std::string why;
  if (!options.IsValid(&why)) return Failure(result, why);
  RunFilter filter;
  if (!filter.Compile(options.filter, &why)) return Failure(result, why);

  const SweepManifest manifest = MakeSweepManifest(suite, options.shard);
  RecordedRuns recorded;
  if (!OpenSweepOutput(options, manifest, log, &result.runs_path, &recorded, &why)) {
    return Failure(result, why);
  }
  RunExecutor executor;
  if (!LoadExecutor(suite, manifest, /*rank=*/-1, &executor, &why)) return Failure(result, why);
  const std::vector<std::size_t> todo =
      SelectRuns(executor.tasks(), recorded.run_ids, filter, options.shard, &result);

  RunsWriter writer;
  if (!writer.Open(result.runs_path, /*append=*/true, &why)) return Failure(result, why);
  executor.Prepare(todo, options.jobs);
  RunsWriter trajectories;  // the dashboard's drill-down: a map line each, then a line per run
  if (options.save_trajectories) {
    const std::string path = (fs::path(options.out_dir) / kTrajectoriesFileName).string();
    bool cut = false;
    if ((options.resume && !RepairRunsFileTail(path, &cut, &why)) ||
        !trajectories.Open(path, /*append=*/options.resume, &why)) {
      return Failure(result, why);
    }
    for (const std::string& line : executor.MapRecordLines()) trajectories.AppendLine(line);
    executor.set_save_trajectories(true);
  }

  std::mutex count_mutex;
  SweepProgress progress(log, static_cast<int>(todo.size()), options.progress_redraw);
  RunParallel(options.jobs, todo.size(), [&](int worker, std::size_t item) {
    const TaskResult run = executor.Run(worker, todo[item]);
    bool written = writer.AppendLine(run.line);
    if (!run.trajectory_line.empty()) written = trajectories.AppendLine(run.trajectory_line) && written;
    {
      std::lock_guard<std::mutex> lock(count_mutex);
      ++result.ran;
      if (run.success) ++result.succeeded;
      if (!written) ++result.write_errors;
    }
    if (options.show_progress) progress.RunDone(run.success);
  });
  if (options.show_progress) progress.Finish();
  result.wall_time_s = wall.Seconds();
  return result;
}

}  // namespace trajlab
