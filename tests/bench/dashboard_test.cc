// The dashboard's C++ side (`trajlab report --html`, docs/dashboard.md): box statistics and the
// Dolan–Moré performance profile against hand-computed values, the comparison of two sweeps,
// the saved trajectories, bad input, and the page written for a real small sweep. The page in
// a browser is tests/bench/dashboard_browser_test.py.
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bench/commands/bench_command.h"
#include "bench/commands/report_command.h"
#include "bench/runner/dashboard_aggregates.h"
#include "bench/runner/html_report.h"
#include "bench/runner/loaded_sweep.h"
#include "bench/runner/run_row.h"
#include "bench/runner/sweep_comparison.h"
#include "bench/runner/trajectory_record.h"
#include "core/polynomial_trajectory.h"
#include "tests/core/temp_dir.h"

namespace trajlab {
namespace {

using nlohmann::json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const std::string kSourceDir = TRAJLAB_SOURCE_DIR;

// Every field of a box against the hand-computed one.
void ExpectBox(const BoxStats& actual, const BoxStats& expected) {
  EXPECT_EQ(actual.count, expected.count);
  const std::pair<const char*, std::pair<double, double>> fields[] = {
      {"min", {actual.min, expected.min}},
      {"q1", {actual.q1, expected.q1}},
      {"median", {actual.median, expected.median}},
      {"q3", {actual.q3, expected.q3}},
      {"max", {actual.max, expected.max}},
      {"lower_whisker", {actual.lower_whisker, expected.lower_whisker}},
      {"upper_whisker", {actual.upper_whisker, expected.upper_whisker}}};
  for (const auto& [name, values] : fields) EXPECT_DOUBLE_EQ(values.first, values.second) << name;
}

TEST(BoxStats, QuartilesAndTukeyWhiskers) {
  // Sorted 1 2 3 4 100: quartiles at positions 1, 2, 3; IQR 2, so the upper reach is 4 + 3 = 7
  // and 100 lies beyond the whisker, which stops at 4.
  ExpectBox(BoxStatsOf({100.0, 3.0, kNaN, 1.0, 4.0, 2.0}),
            {/*count=*/5, /*min=*/1.0, /*q1=*/2.0, /*median=*/3.0, /*q3=*/4.0, /*max=*/100.0,
             /*lower_whisker=*/1.0, /*upper_whisker=*/4.0});
}

TEST(BoxStats, InterpolatedQuartiles) {
  // 1 2 3 4: q1 at position 0.75 → 1.75, median 2.5, q3 at 2.25 → 3.25; IQR 1.5, reach 2.25,
  // so -0.5 … 5.5 holds every value.
  ExpectBox(BoxStatsOf({4.0, 1.0, 3.0, 2.0}),
            {/*count=*/4, /*min=*/1.0, /*q1=*/1.75, /*median=*/2.5, /*q3=*/3.25, /*max=*/4.0,
             /*lower_whisker=*/1.0, /*upper_whisker=*/4.0});
}

TEST(BoxStats, EmptySampleIsNaN) {
  const BoxStats b = BoxStatsOf({kNaN});
  EXPECT_EQ(b.count, 0);
  EXPECT_TRUE(std::isnan(b.median));
  EXPECT_TRUE(std::isnan(b.upper_whisker));
}

TEST(PerformanceProfile, HandComputedStaircase) {
  // Times: p1 A 1, B 2; p2 A 2, B 1; p3 A 4 (B failed); p4 solved by nobody (left out).
  // Ratios to the best: A 1, 2, 1; B 2, 1, ∞.
  // ρ_A: τ ∈ [1, 2) → 2/3, τ ≥ 2 → 1.   ρ_B: [1, 2) → 1/3, τ ≥ 2 → 2/3 (p3 never).
  const std::map<std::string, std::map<std::string, double>> times = {
      {"p1", {{"A", 1.0}, {"B", 2.0}}}, {"p2", {{"A", 2.0}, {"B", 1.0}}},
      {"p3", {{"A", 4.0}}}, {"p4", {}}};
  const std::vector<PerformanceProfile> p = PerformanceProfiles({"A", "B"}, times);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].variant, "A");
  EXPECT_EQ(p[0].tau, (std::vector<double>{1.0, 2.0}));
  ASSERT_EQ(p[0].fraction.size(), 2u);
  EXPECT_DOUBLE_EQ(p[0].fraction[0], 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(p[0].fraction[1], 1.0);
  EXPECT_EQ(p[1].tau, (std::vector<double>{1.0, 2.0}));
  EXPECT_DOUBLE_EQ(p[1].fraction[0], 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(p[1].fraction[1], 2.0 / 3.0);
}

TEST(PerformanceProfile, ManyStepsAreResampledOnLogSpacedTau) {
  // Variant B is k times slower than A on instance k (k = 1..10): 10 distinct ratios, the
  // largest 10. With 3 points τ = 1, √10, 10: B is within τ on 1, 3 and 10 instances.
  std::map<std::string, std::map<std::string, double>> times;
  for (int k = 1; k <= 10; ++k) times["p" + std::to_string(k)] = {{"A", 1.0}, {"B", 1.0 * k}};
  const std::vector<PerformanceProfile> p = PerformanceProfiles({"A", "B"}, times, 3);
  ASSERT_EQ(p[1].tau.size(), 3u);
  EXPECT_DOUBLE_EQ(p[1].tau[0], 1.0);
  EXPECT_NEAR(p[1].tau[1], std::sqrt(10.0), 1e-12);
  EXPECT_DOUBLE_EQ(p[1].tau[2], 10.0);
  EXPECT_DOUBLE_EQ(p[1].fraction[0], 0.1);
  EXPECT_DOUBLE_EQ(p[1].fraction[1], 0.3);
  EXPECT_DOUBLE_EQ(p[1].fraction[2], 1.0);
  // A is the best everywhere: one step, at τ = 1, holding every instance.
  EXPECT_EQ(p[0].tau, (std::vector<double>{1.0}));
  EXPECT_EQ(p[0].fraction, (std::vector<double>{1.0}));
}

json Row(const std::string& variant, const std::string& instance, const std::string& status,
         double total_time_s, double snap_energy) {
  return {{"run_id", variant + "/" + instance},
          {"variant", variant},
          {"status", status},
          {"total_time_s", total_time_s},
          {"metrics", {{"snap_energy", snap_energy}}}};
}

TEST(SweepComparison, MatchesRunIdsAndNamesTheRest) {
  const std::vector<json> base = {Row("v", "m/q0/r0", "success", 2.0, 4.0),
                                  Row("v", "m/q1/r0", "success", 1.0, 1.0),
                                  Row("v", "m/q2/r0", "success", 1.0, 1.0)};
  const std::vector<json> other = {Row("v", "m/q1/r0", "success", 3.0, 0.5),
                                   Row("v", "m/q2/r0", "infeasible", 1.0, 1.0),
                                   Row("v", "m/q3/r0", "success", 1.0, 1.0)};
  const SweepComparison c = CompareSweeps(base, other);
  ASSERT_EQ(c.matched.size(), 2u);
  EXPECT_EQ(c.matched[0].run_id, "v/m/q1/r0");
  EXPECT_DOUBLE_EQ(c.matched[0].time_ratio, 3.0);
  EXPECT_DOUBLE_EQ(c.matched[0].snap_ratio, 0.5);
  EXPECT_EQ(c.matched[1].other_status, "infeasible");
  EXPECT_TRUE(std::isnan(c.matched[1].time_ratio));  // only where both succeeded
  EXPECT_EQ(c.only_in_base, (std::vector<std::string>{"v/m/q0/r0"}));
  EXPECT_EQ(c.only_in_other, (std::vector<std::string>{"v/m/q3/r0"}));
  ASSERT_EQ(c.variant_time_ratio.size(), 1u);
  EXPECT_DOUBLE_EQ(c.variant_time_ratio[0].second, 3.0);

  const json j = SweepComparisonJson(c, 1);
  EXPECT_EQ(j["matched"], 2);
  ASSERT_EQ(j["runs"].size(), 1u);  // max_listed, the largest ratio first
  EXPECT_EQ(j["runs"][0]["run_id"], "v/m/q1/r0");
  EXPECT_EQ(j["only_in_other_count"], 1);
}

TEST(TrajectoryRecord, MapIsRunLengthEncodedAndCoarsened) {
  GridMap map(3, 2, 0.1, Eigen::Vector2d(1.0, 2.0));
  map.Set({1, 0}, Occupancy::kOccupied);
  map.Set({2, 0}, Occupancy::kOccupied);
  map.Set({0, 1}, Occupancy::kUnknown);  // not free: drawn blocked
  const json r = MapRecordJson("m", map);
  EXPECT_EQ(r["width"], 3);
  EXPECT_EQ(r["height"], 2);
  // Row-major from the bottom row: free, blocked, blocked | blocked, free, free.
  EXPECT_EQ(r["blocked_runs"], (std::vector<int>{1, 3, 2}));
  EXPECT_DOUBLE_EQ(r["resolution"].get<double>(), 0.1);

  // 300 cells wide → every 2 × 2 cells become one, blocked when any of them is.
  GridMap wide(300, 3, 0.05, Eigen::Vector2d::Zero());
  wide.Set({299, 2}, Occupancy::kOccupied);
  const json w = MapRecordJson("w", wide);
  EXPECT_EQ(w["width"], 150);
  EXPECT_EQ(w["height"], 2);
  EXPECT_DOUBLE_EQ(w["resolution"].get<double>(), 0.1);
  EXPECT_EQ(w["blocked_runs"], (std::vector<int>{299, 1}));
}

TEST(TrajectoryRecord, SamplesPositionSpeedAndAcceleration) {
  // One 2 s segment x = τ², y = 0 in normalised time τ = t / 2: x = t²/4, v = t/2, a = 1/2.
  Eigen::MatrixXd coefficients = Eigen::MatrixXd::Zero(2, 3);
  coefficients(0, 2) = 1.0;
  PlanResult plan;
  plan.status = Status::kSuccess;
  plan.trajectory = PolynomialTrajectory({2.0}, {coefficients});
  plan.simplified.waypoints = {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1.00049, 0.0)};
  KinematicLimits limits;
  limits.v_max = 0.25;
  limits.a_max = 0.5;
  const json r = TrajectoryRecordJson("v/m/q0/r0", "v", "m", plan, limits);
  EXPECT_EQ(r["status"], "success");
  EXPECT_DOUBLE_EQ(r["v_max"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(r["duration_s"].get<double>(), 2.0);
  ASSERT_EQ(r["xy"].size(), static_cast<std::size_t>(kTrajectorySamples));
  EXPECT_DOUBLE_EQ(r["xy"].back()[0].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(r["speed"].back().get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(r["acceleration"][0].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(r["path"][1][0].get<double>(), 1.0);  // rounded to the millimetre
  EXPECT_TRUE(r["boxes"].empty());                       // no corridor in this plan
}

TEST(LoadSweep, BadInputGivesWarningsAndWhatIsReadable) {
  TempDir dir;
  LoadedSweep missing = LoadSweep(dir.Path("nowhere"));
  EXPECT_TRUE(missing.rows.empty());
  ASSERT_FALSE(missing.warnings.empty());
  EXPECT_NE(missing.warnings[0].find("no "), std::string::npos);

  dir.Write("empty/runs.jsonl", "");
  const LoadedSweep empty = LoadSweep(dir.Path("empty"));
  EXPECT_TRUE(empty.rows.empty());
  ASSERT_EQ(empty.warnings.size(), 1u);
  EXPECT_NE(empty.warnings[0].find("no readable rows"), std::string::npos);

  // A version-1 row (no schema_version), a current one, one of a future schema, one without
  // a status, a garbage line and a partial last line.
  json future = Row("v", "m/q2/r0", "success", 1.0, 1.0);
  future["schema_version"] = kRunSchemaVersion + 1;
  json current = Row("v", "m/q1/r0", "success", 1.0, 1.0);
  current["schema_version"] = kRunSchemaVersion;
  json no_status = Row("v", "m/q3/r0", "success", 1.0, 1.0);
  no_status.erase("status");
  dir.Write("mixed/runs.jsonl", Row("v", "m/q0/r0", "success", 1.0, 1.0).dump() + "\n" +
                                    current.dump() + "\n" + future.dump() + "\n" +
                                    no_status.dump() + "\nnot json\n{\"run_id\": \"v/m/q4");
  const LoadedSweep mixed = LoadSweep(dir.Path("mixed"));
  ASSERT_EQ(mixed.rows.size(), 2u);
  std::string all;
  for (const std::string& w : mixed.warnings) all += w + "\n";
  EXPECT_NE(all.find("partial last line"), std::string::npos) << all;
  EXPECT_NE(all.find("1 unreadable line"), std::string::npos) << all;
  EXPECT_NE(all.find("1 row(s) of schema version " + std::to_string(kRunSchemaVersion + 1)),
            std::string::npos) << all;
  EXPECT_NE(all.find("1 row(s) without variant or status"), std::string::npos) << all;
}

// The data object between the page's JSON script tags.
json PageData(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"dashboard-data\">";
  const std::size_t begin = html.find(open);
  EXPECT_NE(begin, std::string::npos);
  const std::size_t end = html.find("</script>", begin);
  return json::parse(html.substr(begin + open.size(), end - begin - open.size()));
}

TEST(HtmlReport, MissingLibraryIsAClearError) {
  TempDir dir;
  HtmlReportOptions options;
  options.out_path = dir.Path("page.html");
  options.library_path = dir.Path("no_such_library.js");
  std::string message;
  EXPECT_FALSE(WriteHtmlReport(LoadSweeps({dir.Path("sweep")}), options, &message));
  EXPECT_NE(message.find("install-deps.sh"), std::string::npos) << message;
}

TEST(HtmlReport, TextThatWouldCloseAnElementIsEscaped) {
  const json data = {{"sweeps", {{{"header", {{"suite", "</title><i>"}}}}}}, {"note", "</script><b>"}};
  const std::string html = DashboardHtml(data, "var library = 1;");
  EXPECT_EQ(html.find("</script><b>"), std::string::npos);
  EXPECT_EQ(html.find("</title><i>"), std::string::npos);
  EXPECT_NE(html.find("<title>trajlab benchmark dashboard: &lt;/title&gt;&lt;i&gt;</title>"),
            std::string::npos);
  EXPECT_EQ(PageData(html)["note"], "</script><b>");
}

std::string SmallSuite(const std::string& folder) {
  return "name: dashboard_small\n"
         "maps:\n"
         "  - name: flat\n"
         "    generator: {width_m: 6, height_m: 5, rooms_x: 2, rooms_y: 1, obstacle_count: 4}\n"
         "    seeds: [1]\n"
         "queries:\n"
         "  random: {count: 2, seed: 11, min_distance: 2.0}\n"
         "variants:\n"
         "  - {config: " + kSourceDir + "/configs/paper.yaml}\n"
         "  - {config: " + kSourceDir + "/configs/ablations/min_snap_waypoints.yaml}\n" +
         folder;
}

TEST(HtmlReport, PageOfARealSweepAndOfTwoCompared) {
  TempDir dir;
  const std::string suite = dir.Write("suite.yaml", SmallSuite(""));
  BenchArgs bench;
  bench.suite = suite;
  bench.out_dir = dir.Path("base");
  bench.no_progress = true;
  bench.save_trajectories = true;
  bench.html = dir.Path("base.html");
  std::ostringstream out, err;
  ASSERT_EQ(RunBenchCommand(bench, out, err), 0) << err.str();

  // trajectories.jsonl: the map, then one record per run (2 variants × 2 queries).
  std::istringstream lines(ReadBytes(dir.Path("base/trajectories.jsonl")));
  std::vector<json> records;
  for (std::string line; std::getline(lines, line);) records.push_back(json::parse(line));
  ASSERT_EQ(records.size(), 5u);
  EXPECT_EQ(records[0]["kind"], "map");
  for (std::size_t i = 1; i < records.size(); ++i) {
    EXPECT_EQ(records[i]["kind"], "run");
    EXPECT_EQ(records[i]["xy"].size(), static_cast<std::size_t>(kTrajectorySamples));
  }

  const json data = PageData(ReadBytes(dir.Path("base.html")));
  ASSERT_EQ(data["sweeps"].size(), 1u);
  const json& sweep = data["sweeps"][0];
  EXPECT_EQ(sweep["header"]["suite"], "dashboard_small");
  EXPECT_EQ(sweep["header"]["rows"], 4);
  ASSERT_EQ(sweep["overview"].size(), 2u);
  EXPECT_EQ(sweep["distributions"]["total_time_s"]["paper"]["n"],
            sweep["overview"][0]["successes"]);
  EXPECT_EQ(sweep["profile"].size(), 2u);
  ASSERT_EQ(data["drilldown"]["instances"].size(), 2u);
  EXPECT_EQ(data["drilldown"]["instances"][0]["runs"].size(), 2u);  // one per variant
  EXPECT_TRUE(data["drilldown"]["maps"].contains("flat_s1"));
  EXPECT_TRUE(data["comparisons"].empty());

  // A second sweep with only the first query: compared run by run with the first.
  bench.out_dir = dir.Path("other");
  bench.html.clear();
  bench.filter = "/q0/";
  ASSERT_EQ(RunBenchCommand(bench, out, err), 0) << err.str();
  ReportArgs report;
  report.dir = dir.Path("base");
  report.compare_dirs = {dir.Path("other"), dir.Path("nowhere")};
  report.html = dir.Path("compare.html");
  std::ostringstream report_out, report_err;
  EXPECT_EQ(RunReportCommand(report, report_out, report_err), 0) << report_err.str();
  EXPECT_NE(report_err.str().find("no runs.jsonl in"), std::string::npos) << report_err.str();
  const json compared = PageData(ReadBytes(dir.Path("compare.html")));
  ASSERT_EQ(compared["sweeps"].size(), 3u);
  EXPECT_EQ(compared["sweeps"][2]["label"], "nowhere");
  EXPECT_FALSE(compared["sweeps"][2]["warnings"].empty());
  ASSERT_EQ(compared["comparisons"].size(), 2u);
  const json& c = compared["comparisons"][0];
  EXPECT_EQ(c["base"], "base");
  EXPECT_EQ(c["other"], "other");
  EXPECT_EQ(c["matched"], 2);
  EXPECT_EQ(c["only_in_base_count"], 2);
  EXPECT_EQ(c["only_in_other_count"], 0);
  // The drill-down draws both sweeps' trajectories of an instance they share.
  EXPECT_EQ(compared["drilldown"]["instances"][0]["runs"].size(), 4u);
}

TEST(HtmlReport, FolderWithoutRowsStillGetsAPage) {
  TempDir dir;
  dir.Write("empty/runs.jsonl", "");
  ReportArgs report;
  report.dir = dir.Path("empty");
  report.html = dir.Path("page.html");
  std::ostringstream out, err;
  EXPECT_EQ(RunReportCommand(report, out, err), 2);
  EXPECT_NE(err.str().find("no readable rows"), std::string::npos) << err.str();
  const json data = PageData(ReadBytes(dir.Path("page.html")));
  EXPECT_EQ(data["sweeps"][0]["header"]["rows"], 0);
  EXPECT_FALSE(data["sweeps"][0]["warnings"].empty());
}

}  // namespace
}  // namespace trajlab
