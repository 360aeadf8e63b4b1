#include "bench/runner/run_executor.h"

#include <algorithm>
#include <map>
#include <tuple>

#include "bench/runner/run_row.h"
#include "bench/runner/runs_file.h"
#include "bench/runner/thread_pool.h"
#include "bench/runner/trajectory_record.h"
#include "bench/pipeline/stage_options.h"

namespace trajlab {
namespace {

// What a prepared map depends on: the map and the two config keys Prepare() reads.
using PrepareKey = std::tuple<int, int, double>;  // map, map.unknown, robot.radius

}  // namespace

bool RunExecutor::Load(const Suite& suite, int rank, std::string* message) {
  suite_ = &suite;
  rank_ = rank;
  maps_.assign(suite.maps.size(), LoadedMap());
  for (std::size_t m = 0; m < suite.maps.size(); ++m) {
    HomeEnvironment home;
    if (!BuildSuiteMap(suite.maps[m], &maps_[m].map, &home, message) ||
        !MakeSuiteQueries(suite.maps[m], maps_[m].map, home, &maps_[m].queries, message)) {
      return false;
    }
  }
  tasks_.clear();
  prepared_map_.clear();
  prepared_by_.clear();
  std::map<PrepareKey, int> prepared_index;
  for (std::size_t m = 0; m < suite.maps.size(); ++m) {
    for (std::size_t v = 0; v < suite.variants.size(); ++v) {
      const PipelineConfig& config = suite.variants[v].config;
      const PrepareKey key{static_cast<int>(m), static_cast<int>(config.map.unknown),
                           config.robot.radius};
      const auto [it, inserted] =
          prepared_index.emplace(key, static_cast<int>(prepared_map_.size()));
      if (inserted) {
        prepared_map_.push_back(static_cast<int>(m));
        prepared_by_.push_back(static_cast<int>(v));  // Prepare() reads only the key
      }
      for (const SuiteQuery& q : maps_[m].queries) {
        for (int r = 0; r < suite.repeats; ++r) {
          tasks_.push_back({static_cast<int>(v), static_cast<int>(m), q.index, r, it->second,
                            RunId(suite.variants[v].name, suite.maps[m].name, q.index, r)});
        }
      }
    }
  }
  pipelines_.clear();
  serialised_.clear();
  for (const SuiteVariant& v : suite.variants) {
    pipelines_.emplace_back(v.config);
    serialised_.push_back(!CreateQpSolver(v.config.qp)->capabilities().thread_safe);
  }
  return true;
}

void RunExecutor::Prepare(const std::vector<std::size_t>& todo, int jobs) {
  prepared_.assign(prepared_map_.size(), PreparedMap());
  std::vector<char> needed(prepared_map_.size(), 0);
  for (std::size_t index : todo) needed[tasks_[index].prepared] = 1;
  std::vector<int> to_prepare;
  for (std::size_t p = 0; p < needed.size(); ++p) {
    if (needed[p]) to_prepare.push_back(static_cast<int>(p));
  }
  RunParallel(jobs, to_prepare.size(), [&](int, std::size_t i) {
    const int p = to_prepare[i];
    prepared_[p] = pipelines_[prepared_by_[p]].Prepare(maps_[prepared_map_[p]].map);
  });
  workspaces_.clear();
  workspaces_.resize(std::max(1, jobs));
  for (auto& per_worker : workspaces_) per_worker.resize(suite_->variants.size());
}

TaskResult RunExecutor::Run(int worker, std::size_t index) {
  const SweepTask& t = tasks_[index];
  const SuiteVariant& variant = suite_->variants[t.variant];
  const SuiteMap& entry = suite_->maps[t.map];
  const SuiteQuery& query = maps_[t.map].queries[t.query];
  const PreparedMap& map = prepared_[t.prepared];
  std::unique_ptr<PlanWorkspace>& workspace = workspaces_[worker][t.variant];
  if (!workspace) workspace = std::make_unique<PlanWorkspace>();

  PlanResult plan;
  try {
    std::unique_lock<std::mutex> lock(serial_backend_, std::defer_lock);
    if (serialised_[t.variant]) lock.lock();
    plan = pipelines_[t.variant].Plan(map, query.start, query.goal, workspace.get());
  } catch (const std::exception& e) {
    plan = UnplannedResult(variant.config, query.start, query.goal, Status::kSolverError,
                           std::string("exception: ") + e.what());
    workspace.reset();  // its instances may be in any state
  }
  RunIdentity id;
  id.suite = suite_->name;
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
  id.rank = rank_;
  TaskResult result{RowToLine(MakeRunRow(id, plan)), plan.status == Status::kSuccess, ""};
  if (save_trajectories_) {
    result.trajectory_line = RowToLine(
        TrajectoryRecordJson(t.run_id, id.variant, id.map, plan, variant.config.robot.limits));
  }
  return result;
}

std::vector<std::string> RunExecutor::MapRecordLines() const {
  std::vector<std::string> lines;
  for (std::size_t m = 0; m < maps_.size(); ++m) {
    lines.push_back(RowToLine(MapRecordJson(suite_->maps[m].name, maps_[m].map)));
  }
  return lines;
}

}  // namespace trajlab
