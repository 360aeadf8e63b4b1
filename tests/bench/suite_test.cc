// Suite YAML (bench/runner/suite.h): parsing, axes expansion, every kind of config error with
// its file:line; the queries drawn on a map (checked against an independent flood fill and
// inflation); the report's statistics against closed forms; runs.jsonl reading.
#include <cmath>
#include <deque>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bench/runner/query_sampler.h"
#include "bench/runner/runs_file.h"
#include "bench/runner/statistics.h"
#include "bench/runner/suite.h"
#include "core/inflation.h"
#include "tests/core/temp_dir.h"

namespace trajlab {
namespace {

const std::string kSourceDir = TRAJLAB_SOURCE_DIR;

std::string ErrorOf(const std::string& path) {
  try {
    LoadSuite(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// A suite whose variants are the paper config and its uniform ablation, by absolute path.
std::string SuiteText(const std::string& extra_variant = "") {
  return "name: t\n"
         "maps:\n"
         "  - {name: h, generator: {obstacle_count: 3, width_m: 5, height_m: 5, rooms_x: 1, "
         "rooms_y: 1}, seeds: [4, 5]}\n"
         "queries:\n"
         "  random: {count: 2, seed: 3, min_distance: 1.0}\n"
         "variants:\n"
         "  - config: " + kSourceDir + "/configs/paper.yaml\n"
         "  - {config: " + kSourceDir + "/configs/ablations/uniform_timealloc.yaml, name: uni}\n" +
         extra_variant;
}

TEST(Suite, ReadsMapsQueriesVariantsAndAxes) {
  TempDir dir;
  const std::string text = SuiteText() +
                           "axes:\n"
                           "  base: " + kSourceDir + "/configs/paper.yaml\n"
                           "  set: {robot.v_max: 0.5}\n"
                           "  values:\n"
                           "    timealloc.type: [trapezoidal, uniform]\n"
                           "    qp.type: [admm, ipopt]\n";
  const Suite suite = LoadSuite(dir.Write("s.yaml", text));
  EXPECT_EQ(suite.name, "t");
  EXPECT_EQ(suite.repeats, 1);
  ASSERT_EQ(suite.maps.size(), 2u);
  EXPECT_EQ(suite.maps[0].name, "h_s4");
  EXPECT_EQ(suite.maps[1].name, "h_s5");
  EXPECT_EQ(suite.maps[1].generator.seed, 5u);
  EXPECT_EQ(suite.maps[0].generator.obstacle_count, 3);
  EXPECT_EQ(suite.maps[0].queries.random_count, 2);
  // Default drawing radius: the largest robot.radius of the variants (all 0.2 m here).
  EXPECT_DOUBLE_EQ(suite.maps[0].queries.random_radius_m, 0.2);

  ASSERT_EQ(suite.variants.size(), 6u);  // 2 named + 2 × 2 from the axes
  EXPECT_EQ(suite.variants[0].name, "paper");
  EXPECT_EQ(suite.variants[1].name, "uni");
  EXPECT_EQ(suite.variants[1].config.timealloc.type, "uniform");
  const char* expected[4][3] = {{"paper+timealloc=trapezoidal+qp=admm", "trapezoidal", "admm"},
                                {"paper+timealloc=trapezoidal+qp=ipopt", "trapezoidal", "ipopt"},
                                {"paper+timealloc=uniform+qp=admm", "uniform", "admm"},
                                {"paper+timealloc=uniform+qp=ipopt", "uniform", "ipopt"}};
  for (int i = 0; i < 4; ++i) {
    const SuiteVariant& v = suite.variants[2 + i];
    EXPECT_EQ(v.name, expected[i][0]);
    EXPECT_EQ(v.config.timealloc.type, expected[i][1]);
    EXPECT_EQ(v.config.qp.type, expected[i][2]);
    EXPECT_DOUBLE_EQ(v.config.robot.limits.v_max, 0.5);  // the block's common override
    EXPECT_NE(v.overrides.find("qp.type: " + std::string(expected[i][2])), std::string::npos)
        << v.overrides;
  }
}

TEST(Suite, PathsAreRelativeToTheSuiteFileAndMapNamesDefault) {
  // The shipped suite: relative config and map paths, the ROS map named after its folder.
  const Suite suite = LoadSuite(kSourceDir + "/configs/suites/paper_ablation.yaml");
  ASSERT_EQ(suite.maps.size(), 3u);
  EXPECT_EQ(suite.maps[2].name, "turtlebot3_world");
  EXPECT_FALSE(suite.maps[2].generated);
  EXPECT_EQ(suite.maps[0].generator.obstacle_count, 24);
  EXPECT_EQ(suite.maps[1].generator.obstacle_count, 49);
  EXPECT_GE(suite.variants.size(), 8u);
  for (const SuiteVariant& v : suite.variants) EXPECT_EQ(v.name, v.config.name);
}

TEST(Suite, ErrorsNameFileLineKeyAndAllowedValues) {
  TempDir dir;
  // Unknown key, at its line (line 2, column 3 of the map entry).
  std::string path = dir.Write("unknown_key.yaml",
                               "name: t\nmaps:\n  - {name: h, generator: {obstacle_count: 3}, "
                               "sed: [1]}\nqueries: {random: {count: 1}}\nvariants: []\n");
  std::string error = ErrorOf(path);
  EXPECT_NE(error.find(path + ":3:"), std::string::npos) << error;
  EXPECT_NE(error.find("unknown key 'sed' in maps[0]"), std::string::npos) << error;
  EXPECT_NE(error.find("allowed: file, generator, name, queries, seeds"), std::string::npos)
      << error;

  // Unknown key inside a generator (ConfigReader's message, with the line).
  path = dir.Write("gen_key.yaml", "name: t\nmaps:\n  - generator:\n      obstacles: 3\n"
                                   "queries: {random: {count: 1}}\n"
                                   "variants: [{config: " + kSourceDir + "/configs/paper.yaml}]\n");
  error = ErrorOf(path);
  EXPECT_NE(error.find(path + ":4:"), std::string::npos) << error;
  EXPECT_NE(error.find("unknown key 'obstacles'"), std::string::npos) << error;

  // Unknown stage type in an override: the pipeline's message lists the allowed types.
  path = dir.Write("type.yaml", SuiteText("  - {config: " + kSourceDir +
                                          "/configs/paper.yaml, name: x, set: {qp.type: osqp}}\n"));
  error = ErrorOf(path);
  EXPECT_NE(error.find("unknown qp type 'osqp'"), std::string::npos) << error;
  EXPECT_NE(error.find("allowed: "), std::string::npos) << error;
  EXPECT_NE(error.find("admm"), std::string::npos) << error;
  EXPECT_NE(error.find("ipopt"), std::string::npos) << error;
  EXPECT_NE(error.find(path + ":9:"), std::string::npos) << error;  // the override's line

  // Out of range: repeats and random.count, with the range.
  path = dir.Write("range.yaml", "name: t\nrepeats: 0\n" + SuiteText().substr(8));
  error = ErrorOf(path);
  EXPECT_NE(error.find(path + ":2:"), std::string::npos) << error;
  EXPECT_NE(error.find("suite.repeats: 0 is out of range (allowed: [1, 1000])"), std::string::npos)
      << error;
  std::string text = SuiteText();
  text.replace(text.find("count: 2"), 8, "count: -1");
  path = dir.Write("count.yaml", text);
  error = ErrorOf(path);
  EXPECT_NE(error.find(path + ":5:"), std::string::npos) << error;
  EXPECT_NE(error.find("count: -1 is out of range (allowed: [1, 100000])"), std::string::npos)
      << error;

  // Structural errors.
  path = dir.Write("both.yaml", "name: t\nmaps:\n  - {file: a.yaml, generator: {}}\n"
                                "queries: {random: {count: 1}}\nvariants: []\n");
  EXPECT_NE(ErrorOf(path).find("exactly one of 'file' and 'generator'"), std::string::npos);
  path = dir.Write("dup.yaml", SuiteText("  - {config: " + kSourceDir +
                                         "/configs/paper.yaml}\n"));
  EXPECT_NE(ErrorOf(path).find("duplicate variant name 'paper'"), std::string::npos);
  path = dir.Write("missing.yaml", SuiteText("  - {config: nowhere.yaml, name: z}\n"));
  error = ErrorOf(path);
  EXPECT_NE(error.find("cannot open config file"), std::string::npos) << error;
  EXPECT_NE(error.find(path + ":9:"), std::string::npos) << error;
}

// Independent truths for the drawn queries: the map inflated here, a 4-connected flood fill.
bool Reachable(const GridMap& inflated, const Cell& a, const Cell& b) {
  std::vector<char> seen(inflated.size(), 0);
  std::deque<Cell> open = {a};
  seen[inflated.Index(a)] = 1;
  while (!open.empty()) {
    const Cell c = open.front();
    open.pop_front();
    if (c == b) return true;
    for (const Cell& n : {Cell{c.x + 1, c.y}, Cell{c.x - 1, c.y}, Cell{c.x, c.y + 1},
                          Cell{c.x, c.y - 1}}) {
      if (inflated.IsFree(n) && !seen[inflated.Index(n)]) {
        seen[inflated.Index(n)] = 1;
        open.push_back(n);
      }
    }
  }
  return false;
}

TEST(SuiteQueries, RandomPairsAreFreeReachableFarApartAndDeterministic) {
  const Suite suite = LoadSuite(kSourceDir + "/configs/suites/paper_ablation.yaml");
  for (const SuiteMap& entry : suite.maps) {
    SCOPED_TRACE(entry.name);
    GridMap map;
    HomeEnvironment home;
    std::string message;
    ASSERT_TRUE(BuildSuiteMap(entry, &map, &home, &message)) << message;
    std::vector<SuiteQuery> queries, again;
    ASSERT_TRUE(MakeSuiteQueries(entry, map, home, &queries, &message)) << message;
    ASSERT_TRUE(MakeSuiteQueries(entry, map, home, &again, &message)) << message;
    ASSERT_EQ(static_cast<int>(queries.size()), entry.queries.count());
    const GridMap inflated = InflateObstacles(map.ResolveUnknown(UnknownPolicy::kOccupied), 0.2);
    for (std::size_t i = 0; i < queries.size(); ++i) {
      const SuiteQuery& q = queries[i];
      EXPECT_EQ(q.index, static_cast<int>(i));
      EXPECT_EQ(q.start, again[i].start);
      EXPECT_EQ(q.goal, again[i].goal);
      if (q.kind != "random") continue;
      const Cell a = inflated.WorldToCell(q.start), b = inflated.WorldToCell(q.goal);
      EXPECT_TRUE(inflated.IsFree(a));
      EXPECT_TRUE(inflated.IsFree(b));
      EXPECT_GE((q.goal - q.start).norm(), entry.queries.random_min_distance_m);
      EXPECT_TRUE(Reachable(inflated, a, b)) << i;
    }
    // Another seed, other pairs.
    SuiteMap other = entry;
    other.queries.random_seed += 1;
    ASSERT_TRUE(MakeSuiteQueries(other, map, home, &again, &message)) << message;
    bool differs = false;
    for (std::size_t i = 0; i < queries.size(); ++i) differs |= queries[i].start != again[i].start;
    EXPECT_TRUE(differs);
  }
}

TEST(SuiteQueries, ImpossibleDistanceIsAMessageNotAHang) {
  SuiteMap entry;
  entry.name = "tiny";
  entry.generated = true;
  entry.generator.width_m = 3.0;
  entry.generator.height_m = 3.0;
  entry.generator.rooms_x = entry.generator.rooms_y = 1;
  entry.generator.obstacle_count = 0;
  entry.queries.random_count = 1;
  entry.queries.random_min_distance_m = 100.0;
  entry.queries.random_radius_m = 0.2;
  GridMap map;
  HomeEnvironment home;
  std::string message;
  ASSERT_TRUE(BuildSuiteMap(entry, &map, &home, &message)) << message;
  std::vector<SuiteQuery> queries;
  EXPECT_FALSE(MakeSuiteQueries(entry, map, home, &queries, &message));
  EXPECT_NE(message.find("at least 100 m apart"), std::string::npos) << message;
}

TEST(Statistics, QuantilesAndShiftedGeometricMeanMatchClosedForms) {
  EXPECT_DOUBLE_EQ(Median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_DOUBLE_EQ(Median({4.0, 1.0, 2.0, 3.0}), 2.5);
  // numpy.quantile([1, 2, 3, 4, 10], 0.25) = 2, 0.75 → 4, 0.9 → 7.6.
  EXPECT_DOUBLE_EQ(Quantile({10.0, 1.0, 3.0, 2.0, 4.0}, 0.25), 2.0);
  EXPECT_DOUBLE_EQ(Quantile({10.0, 1.0, 3.0, 2.0, 4.0}, 0.75), 4.0);
  EXPECT_NEAR(Quantile({10.0, 1.0, 3.0, 2.0, 4.0}, 0.9), 7.6, 1e-12);
  EXPECT_TRUE(std::isnan(Median({})));
  EXPECT_DOUBLE_EQ(Median({std::nan(""), 5.0}), 5.0);  // NaN skipped
  // sgm({1, 3}, shift 1) = sqrt(2·4) − 1.
  EXPECT_NEAR(ShiftedGeometricMean({1.0, 3.0}, 1.0), std::sqrt(8.0) - 1.0, 1e-14);
  EXPECT_DOUBLE_EQ(ShiftedGeometricMean({0.0, 0.0}, 1e-3), 0.0);
  EXPECT_NEAR(GeometricMean({2.0, 8.0}), 4.0, 1e-14);
  EXPECT_TRUE(std::isnan(GeometricMean({1.0, 0.0})));
  EXPECT_DOUBLE_EQ(MaxOf({1.0, std::nan(""), 3.0}), 3.0);
  EXPECT_DOUBLE_EQ(MinOf({1.0, std::nan(""), 3.0}), 1.0);
}

TEST(RunsFile, ToleratesATruncatedTailAndBadLines) {
  TempDir dir;
  const std::string path = dir.Write(
      "runs.jsonl", "{\"run_id\": \"a\", \"x\": 1}\nnot json\n{\"run_id\": \"b\"}\n"
                    "{\"run_id\": \"a\", \"x\": 2}\n{\"run_id\": \"c\", \"x\"");
  RecordedRuns runs;
  std::string message;
  ASSERT_TRUE(ReadRunsFile(path, &runs, &message)) << message;
  EXPECT_TRUE(runs.partial_tail);
  EXPECT_EQ(runs.bad_lines, 1);
  ASSERT_EQ(runs.rows.size(), 2u);  // a (the later copy), b
  EXPECT_EQ(runs.rows[0]["x"], 2);
  EXPECT_EQ(runs.run_ids, (std::set<std::string>{"a", "b"}));
  bool cut = false;
  ASSERT_TRUE(RepairRunsFileTail(path, &cut, &message)) << message;
  EXPECT_TRUE(cut);
  const std::string bytes = ReadBytes(path);
  EXPECT_EQ(bytes.back(), '\n');
  EXPECT_EQ(bytes.find("\"c\""), std::string::npos);
  ASSERT_TRUE(RepairRunsFileTail(path, &cut, &message));
  EXPECT_FALSE(cut);
  ASSERT_TRUE(ReadRunsFile(dir.Path("absent.jsonl"), &runs, &message));
  EXPECT_TRUE(runs.rows.empty());
}

}  // namespace
}  // namespace trajlab
