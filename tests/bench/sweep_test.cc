// The sweep runner and the report end to end (`trajlab bench`, `trajlab report`): row count
// and identities, rows equal to direct Pipeline::Plan calls, summary figures recomputed from
// the rows, resume after a killed run, determinism, a failing variant, --jobs 2 with ipopt.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bench/commands/bench_command.h"
#include "bench/commands/report_command.h"
#include "bench/runner/query_sampler.h"
#include "bench/runner/run_row.h"
#include "bench/runner/suite.h"
#include "bench/pipeline/pipeline.h"
#include "bench/pipeline/plan_json.h"
#include "bench/pipeline/stage_options.h"
#include "tests/bench/sweep_test_support.h"
#include "tests/core/temp_dir.h"

namespace trajlab {
namespace {

using namespace sweep_test;

std::map<std::string, std::map<std::string, std::string>> ReadCsv(const std::string& path) {
  std::map<std::string, std::map<std::string, std::string>> table;
  const std::vector<std::string> lines = Lines(path);
  auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') {
        quoted = !quoted;
      } else if (c == ',' && !quoted) {
        cells.push_back(cell);
        cell.clear();
      } else {
        cell += c;
      }
    }
    cells.push_back(cell);
    return cells;
  };
  const std::vector<std::string> header = split(lines.at(0));
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> cells = split(lines[i]);
    EXPECT_EQ(cells.size(), header.size());
    for (std::size_t c = 0; c < header.size() && c < cells.size(); ++c) {
      table[cells[0]][header[c]] = cells[c];
    }
  }
  return table;
}

double MedianByHand(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

TEST(Sweep, SmallSuiteEndToEnd) {
  TempDir dir;
  const std::string suite_path = dir.Write("small.yaml", SmallSuite(kTwoVariants));
  std::string log;
  ASSERT_EQ(Bench(suite_path, dir.Path("out"), 2, false, &log), 0) << log;
  const std::map<std::string, json> rows = Rows(dir.Path("out"));

  // Every (variant, map, query, repeat) exactly once.
  std::set<std::string> expected;
  for (const char* v : {"paper", "uniform_timealloc"}) {
    for (const char* m : {"flat_s1", "flat_s2"}) {
      for (int q = 0; q < 3; ++q) expected.insert(std::string(v) + "/" + m + "/q" + std::to_string(q) + "/r0");
    }
  }
  std::set<std::string> got;
  for (const auto& [id, row] : rows) got.insert(id);
  EXPECT_EQ(got, expected);

  // Each row equals a direct Plan() of the same variant, map and query.
  const Suite suite = LoadSuite(suite_path);
  int successes = 0;
  std::map<std::string, std::vector<double>> totals;
  for (const SuiteMap& entry : suite.maps) {
    GridMap map;
    HomeEnvironment home;
    std::vector<SuiteQuery> queries;
    std::string message;
    ASSERT_TRUE(BuildSuiteMap(entry, &map, &home, &message));
    ASSERT_TRUE(MakeSuiteQueries(entry, map, home, &queries, &message));
    for (const SuiteVariant& variant : suite.variants) {
      const Pipeline pipeline(variant.config);
      const PreparedMap prepared = pipeline.Prepare(map);
      for (const SuiteQuery& q : queries) {
        const std::string id = RunId(variant.name, entry.name, q.index, 0);
        SCOPED_TRACE(id);
        ASSERT_EQ(rows.count(id), 1u);
        const json& row = rows.at(id);
        const PlanResult direct = pipeline.Plan(prepared, q.start, q.goal);
        EXPECT_EQ(row["status"], ToString(direct.status));
        EXPECT_EQ(row["message"], direct.message);
        EXPECT_EQ(WithoutTiming(row["metrics"]), WithoutTiming(PlanResultToJson(direct)["metrics"]));
        EXPECT_EQ(row["start"][0].get<double>(), q.start.x());
        EXPECT_EQ(row["goal"][1].get<double>(), q.goal.y());
        // Identity and metadata.
        EXPECT_EQ(row["suite"], "small");
        EXPECT_EQ(row["variant"], variant.name);
        EXPECT_EQ(row["map"]["name"], entry.name);
        EXPECT_EQ(row["map"]["seed"], entry.generator.seed);
        EXPECT_EQ(row["map"]["width"], map.width());
        EXPECT_EQ(row["query"]["index"], q.index);
        EXPECT_EQ(row["query"]["kind"], "random");
        EXPECT_EQ(row["query"]["seed"], 11);
        EXPECT_EQ(row["repeat"], 0);
        EXPECT_EQ(row["stages"]["timealloc"]["type"], variant.config.timealloc.type);
        EXPECT_EQ(row["stages"]["qp"]["type"], "ipm");
        for (const char* key : {"trajlab_version", "git_hash", "compiler", "build_type",
                                "cpu_model", "hostname", "date"}) {
          EXPECT_TRUE(row["meta"][key].is_string() && !row["meta"][key].get<std::string>().empty())
              << key;
        }
        for (const char* key : {"snap_energy", "jerk_energy", "duration_s", "length_m",
                                "steep_turns", "smooth_turns", "min_clearance_m",
                                "velocity_norm_ratio", "boundary_error"}) {
          EXPECT_TRUE(row["metrics"].contains(key)) << key;
        }
        for (const char* key : {"status", "iterations", "primal_residual", "dual_residual"}) {
          EXPECT_TRUE(row["qp"].contains(key)) << key;
        }
        if (row["status"] == "success") {
          ++successes;
          totals[variant.name].push_back(row["total_time_s"].get<double>());
        }
      }
    }
  }
  EXPECT_GE(successes, 6);  // these easy homes: most runs plan

  // The summary: success counts and the median total time recomputed from the rows.
  const auto csv = ReadCsv(dir.Path("out/summary.csv"));
  ASSERT_EQ(csv.size(), 2u);
  for (const auto& [variant, times] : totals) {
    SCOPED_TRACE(variant);
    EXPECT_EQ(std::stoi(csv.at(variant).at("runs")), 6);
    EXPECT_EQ(std::stoi(csv.at(variant).at("successes")), static_cast<int>(times.size()));
    EXPECT_NEAR(std::stod(csv.at(variant).at("total_median_s")), MedianByHand(times),
                1e-9 * MedianByHand(times));
    EXPECT_GE(std::stod(csv.at(variant).at("time_relative")), 1.0 - 1e-12);
    EXPECT_GE(std::stod(csv.at(variant).at("cost_relative")), 1.0 - 1e-12);
  }
  const std::string md = ReadBytes(dir.Path("out/summary.md"));
  for (const char* text : {"# Benchmark summary: small", "| paper |", "| uniform_timealloc |",
                           "shifted geometric mean", "s = 1 ms", "## Worst violations",
                           "| CPU |", "| trajlab |", "| host |"}) {
    EXPECT_NE(md.find(text), std::string::npos) << text;
  }

  // `trajlab report` on the folder rewrites the same summary.
  const std::string before = ReadBytes(dir.Path("out/summary.csv"));
  ReportArgs report;
  report.dir = dir.Path("out");
  std::ostringstream out, err;
  EXPECT_EQ(RunReportCommand(report, out, err), 0) << err.str();
  EXPECT_EQ(ReadBytes(dir.Path("out/summary.csv")), before);

  // A second sweep into the same folder without --resume is refused, and --filter selects.
  EXPECT_EQ(Bench(suite_path, dir.Path("out"), 1, false, &log), 2);
  EXPECT_NE(log.find("--resume"), std::string::npos) << log;
  ASSERT_EQ(Bench(suite_path, dir.Path("filtered"), 1, false, &log, "^uniform.*/q1/"), 0) << log;
  const std::map<std::string, json> filtered = Rows(dir.Path("filtered"));
  EXPECT_EQ(filtered.size(), 2u);
  for (const auto& [id, row] : filtered) EXPECT_EQ(id.rfind("uniform_timealloc/", 0), 0u) << id;
}

TEST(Sweep, ResumeAfterAKilledRunLosesNothingAndDuplicatesNothing) {
  TempDir dir;
  const std::string suite_path = dir.Write("small.yaml", SmallSuite(kTwoVariants));
  ASSERT_EQ(Bench(suite_path, dir.Path("full"), 1, false), 0);
  const std::map<std::string, json> full = Rows(dir.Path("full"));
  ASSERT_EQ(full.size(), 12u);
  const std::vector<std::string> lines = Lines(dir.Path("full/runs.jsonl"));

  // Killed mid-write: 7 whole rows and half of the 8th.
  std::string killed;
  for (int i = 0; i < 7; ++i) killed += lines[i] + "\n";
  killed += lines[7].substr(0, lines[7].size() / 2);
  dir.Write("killed/runs.jsonl", killed);
  // Killed between rows: the last 4 rows never written.
  std::string cut;
  for (int i = 0; i < 8; ++i) cut += lines[i] + "\n";
  dir.Write("cut/runs.jsonl", cut);

  for (const char* name : {"killed", "cut"}) {
    SCOPED_TRACE(name);
    std::string log;
    ASSERT_EQ(Bench(suite_path, dir.Path(name), 2, true, &log), 0) << log;
    const std::vector<std::string> resumed_lines = Lines(dir.Path(std::string(name) + "/runs.jsonl"));
    EXPECT_EQ(resumed_lines.size(), 12u);
    const int kept = std::string(name) == "killed" ? 7 : 8;
    for (int i = 0; i < kept; ++i) EXPECT_EQ(resumed_lines[i], lines[i]);  // untouched
    const std::map<std::string, json> resumed = Rows(dir.Path(name));  // no duplicate
    ASSERT_EQ(resumed.size(), full.size());
    for (const auto& [id, row] : full) {
      ASSERT_EQ(resumed.count(id), 1u) << id;
      EXPECT_EQ(WithoutTiming(resumed.at(id)), WithoutTiming(row)) << id;
    }
    // Resuming a complete sweep runs nothing.
    ASSERT_EQ(Bench(suite_path, dir.Path(name), 1, true, &log), 0) << log;
    EXPECT_EQ(Lines(dir.Path(std::string(name) + "/runs.jsonl")).size(), 12u);
  }
}

TEST(Sweep, SameSuiteAndSeedsGiveIdenticalRowsExceptTiming) {
  TempDir dir;
  const std::string suite_path = dir.Write("small.yaml", SmallSuite(kTwoVariants));
  ASSERT_EQ(Bench(suite_path, dir.Path("a"), 2, false), 0);
  ASSERT_EQ(Bench(suite_path, dir.Path("b"), 1, false), 0);
  const std::map<std::string, json> a = Rows(dir.Path("a"));
  const std::map<std::string, json> b = Rows(dir.Path("b"));
  ASSERT_EQ(a.size(), 12u);
  ASSERT_EQ(b.size(), a.size());
  for (const auto& [id, row] : a) {
    ASSERT_EQ(b.count(id), 1u) << id;
    EXPECT_EQ(WithoutTiming(row), WithoutTiming(b.at(id))) << id;
  }
}

TEST(Sweep, AFailingVariantGivesFailureRowsAndTheSweepContinues) {
  TempDir dir;
  // Durations planned for 50× the limits and a retry far too small to recover: infeasible.
  const std::string impossible =
      "  - {config: " + kSourceDir + "/configs/paper.yaml, name: impossible, set: "
      "{timealloc.factor: 50, timeopt.type: single, formulation.time_scaling_retry.factor: 1.01, "
      "formulation.time_scaling_retry.max_tries: 1}}\n";
  const std::string suite_path =
      dir.Write("fail.yaml", SmallSuite(impossible + Variant("paper.yaml")));
  std::string log;
  ASSERT_EQ(Bench(suite_path, dir.Path("out"), 2, false, &log), 0) << log;
  const std::map<std::string, json> rows = Rows(dir.Path("out"));
  ASSERT_EQ(rows.size(), 12u);
  int paper_successes = 0;
  for (const auto& [id, row] : rows) {
    if (row["variant"] == "impossible") {
      EXPECT_NE(row["status"], "success") << id;
      EXPECT_EQ(row["failed_stage"], "qp") << id;
      EXPECT_NE(row["message"].get<std::string>().find("infeasible"), std::string::npos) << id;
      EXPECT_EQ(row["stages"]["verification"]["status"], "not_run") << id;
      EXPECT_TRUE(row["metrics"]["snap_energy"].is_null()) << id;
      EXPECT_EQ(row["config"]["overrides"].get<std::string>().find("timealloc.factor: 50"), 1u);
    } else {
      paper_successes += row["status"] == "success";
    }
  }
  EXPECT_GE(paper_successes, 3);
  const auto csv = ReadCsv(dir.Path("out/summary.csv"));
  EXPECT_EQ(csv.at("impossible").at("successes"), "0");
  EXPECT_EQ(csv.at("impossible").at("time_relative"), "");  // no successful run to time
  EXPECT_NE(ReadBytes(dir.Path("out/summary.md")).find("infeasible 6"), std::string::npos);
}

TEST(Sweep, TwoJobsWithIpoptAreSerialisedAndMatchOneJob) {
  QpStageConfig ipopt;
  ipopt.type = "ipopt";
  ASSERT_FALSE(CreateQpSolver(ipopt)->capabilities().thread_safe);  // what the runner guards
  TempDir dir;
  // ipopt twice (two variants), so that two workers would run MUMPS at once if unguarded.
  const std::string variants = Variant("ablations/qp_ipopt.yaml") +
                               Variant("ablations/qp_ipopt.yaml", ", name: ipopt_again") +
                               Variant("paper.yaml");
  const std::string suite_path = dir.Write("ipopt.yaml", SmallSuite(variants, "[1]", 2));
  std::string log;
  ASSERT_EQ(Bench(suite_path, dir.Path("two"), 2, false, &log), 0) << log;
  ASSERT_EQ(Bench(suite_path, dir.Path("one"), 1, false, &log), 0) << log;
  const std::map<std::string, json> two = Rows(dir.Path("two"));
  const std::map<std::string, json> one = Rows(dir.Path("one"));
  ASSERT_EQ(two.size(), 6u);
  int ipopt_successes = 0;
  for (const auto& [id, row] : two) {
    EXPECT_EQ(WithoutTiming(row), WithoutTiming(one.at(id))) << id;
    if (row["stages"]["qp"]["type"] == "ipopt") {
      EXPECT_EQ(row["qp"]["backend"] == "ipopt" || row["qp"]["status"] == "not_run", true) << id;
      ipopt_successes += row["status"] == "success";
    }
  }
  EXPECT_GE(ipopt_successes, 2);
}

TEST(Sweep, BadInputIsExitTwoWithTheReason) {
  TempDir dir;
  std::string log;
  const std::string bad = dir.Write("bad.yaml", "name: x\nmapz: []\n");
  EXPECT_EQ(Bench(bad, dir.Path("o"), 1, false, &log), 2);
  EXPECT_NE(log.find("unknown key 'mapz'"), std::string::npos) << log;
  EXPECT_NE(log.find(bad + ":2:"), std::string::npos) << log;
  const std::string suite_path = dir.Write("small.yaml", SmallSuite(kTwoVariants));
  EXPECT_EQ(Bench(suite_path, dir.Path("o"), 0, false, &log), 2);
  EXPECT_NE(log.find("jobs"), std::string::npos) << log;
  EXPECT_EQ(Bench(suite_path, dir.Path("o"), 1, false, &log, "(unclosed"), 2);
  EXPECT_NE(log.find("--filter"), std::string::npos) << log;
  ReportArgs report;
  report.dir = dir.Path("nowhere");
  std::ostringstream out, err;
  EXPECT_EQ(RunReportCommand(report, out, err), 2);
}

}  // namespace
}  // namespace trajlab
