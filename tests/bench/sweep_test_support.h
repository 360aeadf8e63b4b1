// What the sweep, shard and merge tests share: a small generated suite, running
// `trajlab bench` in-process, and reading rows with nlohmann directly (independently of the
// runner's own readers).
#pragma once

#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bench/commands/bench_command.h"
#include "bench/runner/run_row.h"
#include "bench/pipeline/plan_json.h"
#include "tests/core/temp_dir.h"

namespace trajlab::sweep_test {

using nlohmann::json;
inline const std::string kSourceDir = TRAJLAB_SOURCE_DIR;

// 2 small generated homes × 3 random queries; the variants are given by the test.
inline std::string SmallSuite(const std::string& variants, const std::string& seeds = "[1, 2]",
                              int queries = 3, const std::string& name = "small") {
  return "name: " + name + "\n"
         "maps:\n"
         "  - name: flat\n"
         "    generator: {width_m: 6, height_m: 5, rooms_x: 2, rooms_y: 1, obstacle_count: 4}\n"
         "    seeds: " + seeds + "\n"
         "queries:\n"
         "  random: {count: " + std::to_string(queries) + ", seed: 11, min_distance: 2.0}\n"
         "variants:\n" + variants;
}

inline std::string Variant(const std::string& config, const std::string& extra = "") {
  return "  - {config: " + kSourceDir + "/configs/" + config + extra + "}\n";
}

inline const std::string kTwoVariants =
    Variant("paper.yaml") + Variant("ablations/uniform_timealloc.yaml");

inline int Bench(const std::string& suite, const std::string& out_dir, int jobs, bool resume,
                 std::string* log = nullptr, const std::string& filter = "",
                 const std::string& shard = "") {
  BenchArgs args;
  args.suite = suite;
  args.out_dir = out_dir;
  args.jobs = jobs;
  args.resume = resume;
  args.filter = filter;
  args.shard = shard;
  std::ostringstream out, err;
  const int code = RunBenchCommand(args, out, err);
  if (log) *log = out.str() + err.str();
  return code;
}

inline std::vector<std::string> Lines(const std::string& path) {
  std::vector<std::string> lines;
  std::istringstream in(ReadBytes(path));
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Rows by run id, parsed by the test (nlohmann directly), failing on a duplicate id.
inline std::map<std::string, json> Rows(const std::string& dir) {
  std::map<std::string, json> rows;
  for (const std::string& line : Lines(dir + "/runs.jsonl")) {
    json row = json::parse(line);
    const std::string id = row["run_id"];
    EXPECT_EQ(rows.count(id), 0u) << "duplicate row " << id;
    rows[id] = row;
  }
  return rows;
}

// The fields that measure wall-clock time or the date (or depend on it, like whether
// plan.time_limit cut a stage short), by the test's own list.
inline bool TestTimingKey(const std::string& key) {
  auto ends = [&](const std::string& s) {
    return key.size() >= s.size() && key.compare(key.size() - s.size(), s.size(), s) == 0;
  };
  return key == "total_time_s" || key == "qp.solve_time_s" || key == "map.prepare_time_s" ||
         key == "meta.date" || key == "time_limited" ||
         (key.rfind("stages.", 0) == 0 && ends(".time_s"));
}

// Where a run ran (rank, host), by the test's own list.
inline bool TestPlacementKey(const std::string& key) {
  return key == "meta.rank" || key == "meta.hostname" || key == "meta.cpu_model" ||
         key == "meta.hardware_threads";
}

// The row flattened, without timing keys (and without placement keys when asked); checks
// on the way that the runner's IsTimingKey and IsPlacementKey agree with the test's lists.
inline json WithoutTiming(const json& row, bool drop_placement = false) {
  json flat = FlattenJson(row);
  for (auto it = flat.begin(); it != flat.end();) {
    EXPECT_EQ(IsTimingKey(it.key()), TestTimingKey(it.key())) << it.key();
    EXPECT_EQ(IsPlacementKey(it.key()), TestPlacementKey(it.key())) << it.key();
    const bool drop = TestTimingKey(it.key()) || (drop_placement && TestPlacementKey(it.key()));
    it = drop ? flat.erase(it) : std::next(it);
  }
  return flat;
}

}  // namespace trajlab::sweep_test
