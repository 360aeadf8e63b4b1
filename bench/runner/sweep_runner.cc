#include "bench/runner/sweep_runner.h"

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <tuple>
#include <vector>

#include "bench/runner/progress.h"
#include "bench/runner/query_sampler.h"
#include "bench/runner/run_filter.h"
#include "bench/runner/run_row.h"
#include "bench/runner/runs_file.h"
#include "bench/runner/thread_pool.h"
#include "core/pipeline/pipeline.h"
#include "core/pipeline/stage_options.h"
#include "core/stopwatch.h"

namespace trajlab {
namespace {

namespace fs = std::filesystem;

struct LoadedMap {
  GridMap map;
  std::vector<SuiteQuery> queries;
};

struct Task {
  int variant = 0;
  int map = 0;
  int query = 0;
  int repeat = 0;
  int prepared = 0;  // index into the prepared maps
};

// What a prepared map depends on: the map and the two config keys Prepare() reads.
using PrepareKey = std::tuple<int, int, double>;  // map, map.unknown, robot.radius

SweepResult Failure(SweepResult result, const std::string& message) {
  result.status = Status::kInvalidInput;
  result.message = message;
  return result;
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

SweepResult RunSweep(const Suite& suite, const SweepOptions& options, std::ostream& log) {
  const Stopwatch wall;
  SweepResult result;
  std::string why;
  if (!options.IsValid(&why)) return Failure(result, why);
  RunFilter filter;
  if (!filter.Compile(options.filter, &why)) return Failure(result, why);

  // ---- output file
  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (ec) return Failure(result, "cannot create '" + options.out_dir + "': " + ec.message());
  result.runs_path = (fs::path(options.out_dir) / kRunsFileName).string();
  RecordedRuns recorded;
  if (options.resume) {
    bool cut = false;
    if (!RepairRunsFileTail(result.runs_path, &cut, &why)) return Failure(result, why);
    if (cut) log << "bench: removed a partial last line from " << result.runs_path << "\n";
    if (!ReadRunsFile(result.runs_path, &recorded, &why)) return Failure(result, why);
    if (recorded.bad_lines > 0) {
      log << "bench: " << recorded.bad_lines << " unreadable line(s) in " << result.runs_path
          << " ignored (their runs are done again)\n";
    }
  } else if (fs::exists(result.runs_path, ec) && fs::file_size(result.runs_path, ec) > 0) {
    return Failure(result, result.runs_path +
                               " already holds runs: pass --resume to continue it, or choose "
                               "another --out");
  }

  // ---- maps and their queries (once per map, for every variant)
  std::vector<LoadedMap> maps(suite.maps.size());
  for (std::size_t m = 0; m < suite.maps.size(); ++m) {
    HomeEnvironment home;
    if (!BuildSuiteMap(suite.maps[m], &maps[m].map, &home, &why) ||
        !MakeSuiteQueries(suite.maps[m], maps[m].map, home, &maps[m].queries, &why)) {
      return Failure(result, why);
    }
  }

  // ---- the runs still to do, and the prepared maps they need
  std::vector<Task> tasks;
  std::map<PrepareKey, int> prepared_index;
  std::vector<PrepareKey> prepared_keys;
  for (std::size_t m = 0; m < suite.maps.size(); ++m) {
    for (std::size_t v = 0; v < suite.variants.size(); ++v) {
      const PipelineConfig& config = suite.variants[v].config;
      for (const SuiteQuery& q : maps[m].queries) {
        for (int r = 0; r < suite.repeats; ++r) {
          ++result.total;
          const std::string id = RunId(suite.variants[v].name, suite.maps[m].name, q.index, r);
          if (recorded.run_ids.count(id) != 0) {
            ++result.already_recorded;
            continue;
          }
          if (!filter.Accepts(id)) {
            ++result.filtered_out;
            continue;
          }
          const PrepareKey key{static_cast<int>(m), static_cast<int>(config.map.unknown),
                               config.robot.radius};
          auto [it, inserted] = prepared_index.emplace(key, static_cast<int>(prepared_keys.size()));
          if (inserted) prepared_keys.push_back(key);
          tasks.push_back({static_cast<int>(v), static_cast<int>(m), q.index, r, it->second});
        }
      }
    }
  }

  RunsWriter writer;
  if (!writer.Open(result.runs_path, /*append=*/true, &why)) return Failure(result, why);

  std::vector<Pipeline> pipelines;
  std::vector<bool> serialised;  // the variant's backend is not thread-safe
  for (const SuiteVariant& v : suite.variants) {
    pipelines.emplace_back(v.config);
    serialised.push_back(!CreateQpSolver(v.config.qp)->capabilities().thread_safe);
  }

  // Prepare() depends on the variant only through map.unknown and robot.radius: any variant
  // with that key prepares it.
  std::vector<PreparedMap> prepared(prepared_keys.size());
  std::vector<const Pipeline*> preparer(prepared_keys.size(), nullptr);
  for (const Task& t : tasks) {
    if (preparer[t.prepared] == nullptr) preparer[t.prepared] = &pipelines[t.variant];
  }
  RunParallel(options.jobs, prepared.size(), [&](int, std::size_t i) {
    prepared[i] = preparer[i]->Prepare(maps[std::get<0>(prepared_keys[i])].map);
  });

  // ---- the runs
  std::mutex serial_backend;  // held around every run of a non-thread-safe backend
  std::vector<std::vector<std::unique_ptr<PlanWorkspace>>> workspaces(
      std::max(1, options.jobs));
  for (auto& per_worker : workspaces) per_worker.resize(suite.variants.size());
  std::mutex count_mutex;
  SweepProgress progress(log, static_cast<int>(tasks.size()), options.progress_redraw);
  RunParallel(options.jobs, tasks.size(), [&](int worker, std::size_t item) {
    const Task& t = tasks[item];
    const SuiteVariant& variant = suite.variants[t.variant];
    const SuiteMap& entry = suite.maps[t.map];
    const SuiteQuery& query = maps[t.map].queries[t.query];
    const PreparedMap& map = prepared[t.prepared];
    std::unique_ptr<PlanWorkspace>& workspace = workspaces[worker][t.variant];
    if (!workspace) workspace = std::make_unique<PlanWorkspace>();

    PlanResult plan;
    try {
      std::unique_lock<std::mutex> lock(serial_backend, std::defer_lock);
      if (serialised[t.variant]) lock.lock();
      plan = pipelines[t.variant].Plan(map, query.start, query.goal, workspace.get());
    } catch (const std::exception& e) {
      plan = UnplannedResult(variant.config, query.start, query.goal, Status::kSolverError,
                             std::string("exception: ") + e.what());
      workspace.reset();  // its instances may be in any state
    }
    RunIdentity id;
    id.suite = suite.name;
    id.variant = variant.name;
    id.config_name = variant.config.name;
    id.config_file = variant.config_file;
    id.overrides = variant.overrides;
    id.map = entry.name;
    id.map_source = entry.generated ? "generator" : "file";
    id.map_file = entry.file;
    id.map_seed = entry.generated ? static_cast<std::int64_t>(entry.generator.seed) : -1;
    id.map_width = map.map.width();
    id.map_height = map.map.height();
    id.map_resolution = map.map.resolution();
    id.prepare_time_s = map.time_s;
    id.query = query.index;
    id.query_kind = query.kind;
    id.query_seed = query.seed;
    id.repeat = t.repeat;
    const bool written = writer.Append(MakeRunRow(id, plan));
    const bool success = plan.status == Status::kSuccess;
    {
      std::lock_guard<std::mutex> lock(count_mutex);
      ++result.ran;
      if (success) ++result.succeeded;
      if (!written) ++result.write_errors;
    }
    if (options.show_progress) progress.RunDone(success);
  });
  if (options.show_progress) progress.Finish();
  result.wall_time_s = wall.Seconds();
  return result;
}

}  // namespace trajlab
