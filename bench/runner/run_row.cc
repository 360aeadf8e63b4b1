#include "bench/runner/run_row.h"

#include "bench/runner/machine_info.h"
#include "core/build_info.h"
#include "bench/pipeline/plan_json.h"

namespace trajlab {
namespace {

nlohmann::json SeedJson(std::int64_t seed) {
  return seed < 0 ? nlohmann::json(nullptr) : nlohmann::json(seed);
}

bool EndsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

int RowSchemaVersion(const nlohmann::json& row) {
  const auto it = row.find("schema_version");
  return it != row.end() && it->is_number_integer() ? it->get<int>() : 1;
}

std::string RunId(const std::string& variant, const std::string& map, int query, int repeat) {
  return variant + "/" + map + "/q" + std::to_string(query) + "/r" + std::to_string(repeat);
}

nlohmann::json RunMetadataJson() {
  const BuildInfo& build = GetBuildInfo();
  const MachineInfo& machine = GetMachineInfo();
  return {{"trajlab_version", build.version}, {"git_hash", build.git_hash},
          {"compiler", build.compiler},       {"build_type", build.build_type},
          {"sanitized", build.sanitized},     {"cpu_model", machine.cpu_model},
          {"hardware_threads", machine.hardware_threads},
          {"hostname", machine.hostname}};
}

nlohmann::json MakeRunRow(const RunIdentity& id, const PlanResult& result) {
  nlohmann::json row;
  row["run_id"] = RunId(id.variant, id.map, id.query, id.repeat);
  row["schema_version"] = kRunSchemaVersion;
  row["suite"] = id.suite;
  row["variant"] = id.variant;
  row["config"] = {{"name", id.config_name}, {"file", id.config_file}, {"overrides", id.overrides}};
  row["map"] = {{"name", id.map},
                {"source", id.map_source},
                {"file", id.map_file},
                {"seed", SeedJson(id.map_seed)},
                {"width", id.map_width},
                {"height", id.map_height},
                {"resolution", id.map_resolution},
                {"prepare_time_s", id.prepare_time_s}};
  row["query"] = {{"index", id.query}, {"kind", id.query_kind}, {"seed", SeedJson(id.query_seed)}};
  row["repeat"] = id.repeat;
  nlohmann::json meta = RunMetadataJson();
  meta["date"] = UtcTimestamp();
  meta["rank"] = id.rank < 0 ? nlohmann::json(nullptr) : nlohmann::json(id.rank);
  row["meta"] = meta;
  const nlohmann::json plan = PlanResultToJson(result);
  for (auto it = plan.begin(); it != plan.end(); ++it) row[it.key()] = it.value();
  return row;
}

PlanResult UnplannedResult(const PipelineConfig& config, const Eigen::Vector2d& start,
                           const Eigen::Vector2d& goal, Status status,
                           const std::string& message) {
  PlanResult r;
  r.status = status;
  r.message = message;
  r.failed_stage = "runner";
  r.start = start;
  r.goal = goal;
  r.stages = NotRunStages(config);
  r.timeopt = config.timeopt.type;
  return r;
}

bool IsTimingKey(const std::string& key) {
  // time_limited: whether plan.time_limit cut a stage short depends on the wall clock.
  return key == "total_time_s" || key == "qp.solve_time_s" || key == "map.prepare_time_s" ||
         key == "meta.date" || key == "time_limited" ||
         (key.rfind("stages.", 0) == 0 && EndsWith(key, ".time_s"));
}

bool IsPlacementKey(const std::string& key) {
  return key == "meta.rank" || key == "meta.hostname" || key == "meta.cpu_model" ||
         key == "meta.hardware_threads";
}

}  // namespace trajlab
