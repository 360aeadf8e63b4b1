// One benchmark row: the identity of a run (suite, variant, map, query, repeat, seeds), the
// metadata of the binary and the machine, and the PlanResult in plan_json's serialisation
// (the same keys as `trajlab plan`'s metrics.json). The schema is in docs/benchmarks.md.
#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "bench/pipeline/pipeline.h"

namespace trajlab {

struct RunIdentity {
  std::string suite;
  std::string variant;
  std::string config_name;  // the pipeline config's `name`
  std::string config_file;
  std::string overrides;    // flow text of the suite's overrides ("" for none)
  std::string map;          // suite map name
  std::string map_source;   // "file" or "generator"
  std::string map_file;     // "" for generated maps
  std::int64_t map_seed = -1;    // generator seed, -1 for files
  int map_width = 0;             // cells
  int map_height = 0;
  double map_resolution = 0.0;   // m per cell
  double prepare_time_s = 0.0;   // Pipeline::Prepare of this map for this variant (shared)
  int query = 0;                 // index in the map's query list
  std::string query_kind;        // "pair", "across_home", "random"
  std::int64_t query_seed = -1;  // random.seed, -1 for other kinds
  int repeat = 0;
  int rank = -1;                 // MPI rank that ran it (meta.rank), -1 outside --mpi (null)
};

// The version of the row schema MakeRunRow writes, in every row as `schema_version`. Rows
// without the key are version 1 (the schema before the key existed, otherwise the same).
// Readers skip rows of a version newer than this one, naming them.
inline constexpr int kRunSchemaVersion = 2;
int RowSchemaVersion(const nlohmann::json& row);

// "<variant>/<map>/q<query>/r<repeat>": unique in a suite (names contain no '/').
std::string RunId(const std::string& variant, const std::string& map, int query, int repeat);

// The build (core/build_info) and machine (machine_info) metadata, without the date.
nlohmann::json RunMetadataJson();

// The row: run_id, schema_version, identity fields, meta (RunMetadataJson + date), then every key of
// PlanResultToJson(result).
nlohmann::json MakeRunRow(const RunIdentity& identity, const PlanResult& result);

// A complete result for a run that could not plan at all (an exception, a map that failed
// to load): every stage listed with its configured type and not run, `status` and `message`
// as given, failed_stage "runner".
PlanResult UnplannedResult(const PipelineConfig& config, const Eigen::Vector2d& start,
                           const Eigen::Vector2d& goal, Status status, const std::string& message);

// True for the keys (FlattenJson form) that measure wall-clock time or the date: the fields
// that legitimately differ between two runs of the same suite with the same seeds.
bool IsTimingKey(const std::string& flat_key);

// True for the keys (FlattenJson form) that say where a run ran: meta.rank, meta.hostname,
// meta.cpu_model, meta.hardware_threads. They differ between the ranks or shards of one
// sweep on a cluster; the results do not.
bool IsPlacementKey(const std::string& flat_key);

}  // namespace trajlab
