// `trajlab plan`: the report, the output files and the exit codes (0 success, 1 a failed
// stage, 2 bad input).
#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bench/commands/config_command.h"
#include "bench/commands/plan_command.h"
#include "solvers/qp/qp_json.h"
#include "tests/core/temp_dir.h"

namespace trajlab {
namespace {

const std::string kSourceDir = TRAJLAB_SOURCE_DIR;
const std::string kTurtlebot =
    std::string(TRAJLAB_TEST_DATA_DIR) + "/rosmaps/turtlebot3_world/map.yaml";

PlanArgs TurtlebotArgs() {
  PlanArgs args;
  args.config = kSourceDir + "/configs/paper.yaml";
  args.map = kTurtlebot;
  args.start = "-1.6,-0.6";  // open floor of turtlebot3_world, ≥ 0.3 m from obstacles
  args.goal = "1.6,0.6";
  return args;
}

int RunPlan(const PlanArgs& args, std::string* out, std::string* err) {
  std::ostringstream o, e;
  const int code = RunPlanCommand(args, o, e);
  *out = o.str();
  *err = e.str();
  return code;
}

TEST(PlanCommand, WritesEveryOutputAndReportsStages) {
  TempDir dir;
  PlanArgs args = TurtlebotArgs();
  args.out_dir = dir.Path("out");
  std::string out, err;
  ASSERT_EQ(RunPlan(args, &out, &err), 0) << out << err;
  for (const char* stage : {"search", "simplify", "corridor", "timealloc", "formulation", "qp",
                            "verification"}) {
    EXPECT_NE(out.find(stage), std::string::npos) << stage << "\n" << out;
  }
  EXPECT_NE(out.find("cost:"), std::string::npos) << out;
  EXPECT_NE(out.find("violations:"), std::string::npos) << out;
  EXPECT_NE(out.find("status: success"), std::string::npos) << out;

  const nlohmann::json metrics = nlohmann::json::parse(ReadBytes(dir.Path("out/metrics.json")));
  EXPECT_EQ(metrics["status"], "success");
  EXPECT_EQ(metrics["config"]["name"], "paper");
  EXPECT_GT(metrics["metrics"]["cost"].get<double>(), 0.0);
  const nlohmann::json trajectory =
      nlohmann::json::parse(ReadBytes(dir.Path("out/trajectory.json")));
  const nlohmann::json corridor = nlohmann::json::parse(ReadBytes(dir.Path("out/corridor.json")));
  const nlohmann::json path = nlohmann::json::parse(ReadBytes(dir.Path("out/path.json")));
  EXPECT_EQ(trajectory["num_segments"].get<std::size_t>(), corridor["boxes"].size());
  EXPECT_EQ(metrics["metrics"]["segments"], trajectory["num_segments"]);
  EXPECT_EQ(path["start"][0].get<double>(), -1.6);
  const std::string csv = ReadBytes(dir.Path("out/trajectory.csv"));
  EXPECT_EQ(csv.rfind("t,x,y,vx,vy,ax,ay\n", 0), 0u);
  // Default spacing 0.01 s: about duration / 0.01 + 2 lines.
  const double duration = trajectory["total_duration_s"].get<double>();
  const auto lines = static_cast<double>(std::count(csv.begin(), csv.end(), '\n'));
  EXPECT_NEAR(lines, duration / 0.01 + 2.0, 2.0);
}

TEST(PlanCommand, ExitCodesForBadInputAndFailedStages) {
  TempDir dir;
  std::string out, err;
  // A config error names the file and line: 2.
  const std::string bad = dir.Write(
      "bad.yaml", "include: " + kSourceDir + "/configs/paper.yaml\nname: bad\nqp: {rhoo: 1}\n");
  PlanArgs args = TurtlebotArgs();
  args.config = bad;
  EXPECT_EQ(RunPlan(args, &out, &err), 2);
  EXPECT_NE(err.find(bad + ":3:12: unknown key 'rhoo' in qp"), std::string::npos) << err;
  // Unreadable map, malformed point, bad spacing: 2.
  args = TurtlebotArgs();
  args.map = dir.Path("missing.yaml");
  EXPECT_EQ(RunPlan(args, &out, &err), 2);
  EXPECT_NE(err.find("--map"), std::string::npos) << err;
  args = TurtlebotArgs();
  args.goal = "1.6;0.6";
  EXPECT_EQ(RunPlan(args, &out, &err), 2);
  args = TurtlebotArgs();
  args.csv_spacing = 0.0;
  EXPECT_EQ(RunPlan(args, &out, &err), 2);
  // Start in an obstacle (outside the arena's wall ring, unknown = occupied): 2.
  args = TurtlebotArgs();
  args.start = "-9.5,-9.5";
  EXPECT_EQ(RunPlan(args, &out, &err), 2);
  EXPECT_NE(err.find("stage 'input'"), std::string::npos) << err;
  EXPECT_NE(err.find("start (-9.5, -9.5) m"), std::string::npos) << err;
  // A failed planning stage: 1, with the stage's message; the files still describe the run.
  const std::string impossible = dir.Write(
      "impossible.yaml", "include: " + kSourceDir +
                             "/configs/paper.yaml\nname: impossible\ntimealloc: {factor: 50}\n"
                             "timeopt: {type: single}\n");
  args = TurtlebotArgs();
  args.config = impossible;
  args.out_dir = dir.Path("failed");
  EXPECT_EQ(RunPlan(args, &out, &err), 1) << out << err;
  EXPECT_NE(err.find("stage 'qp' failed (infeasible)"), std::string::npos) << err;
  const nlohmann::json metrics = nlohmann::json::parse(ReadBytes(dir.Path("failed/metrics.json")));
  EXPECT_EQ(metrics["failed_stage"], "qp");
  EXPECT_EQ(metrics["stages"]["verification"]["status"], "not_run");
}

// Issue 19, found 4: a plan that fails with a solution vector (here admm stopped after 20
// iterations: the trajectory exists and is verified, but breaks its limits) writes no
// trajectory file, and removes one that an earlier successful run left in the same folder.
TEST(PlanCommand, AFailedPlanWritesNoTrajectory) {
  TempDir dir;
  std::string out, err;
  PlanArgs args = TurtlebotArgs();
  args.out_dir = dir.Path("out");
  ASSERT_EQ(RunPlan(args, &out, &err), 0) << out << err;
  ASSERT_TRUE(std::ifstream(dir.Path("out/trajectory.json")).good());
  const std::string stopped = dir.Write(
      "stopped.yaml", "include: " + kSourceDir +
                          "/configs/ablations/qp_admm.yaml\nname: stopped\nqp: {max_iter: 20}\n"
                          "formulation: {time_scaling_retry: {max_tries: 0}}\n");
  args.config = stopped;
  EXPECT_EQ(RunPlan(args, &out, &err), 1) << out << err;
  const nlohmann::json metrics = nlohmann::json::parse(ReadBytes(dir.Path("out/metrics.json")));
  EXPECT_NE(metrics["status"], "success");
  EXPECT_EQ(metrics["stages"]["verification"]["ran"], true);  // it had a trajectory
  EXPECT_FALSE(std::ifstream(dir.Path("out/trajectory.json")).good());
  EXPECT_FALSE(std::ifstream(dir.Path("out/trajectory.csv")).good());
  EXPECT_NE(out.find("no trajectory.json / trajectory.csv written"), std::string::npos) << out;
}

// --export-qp writes the final QP in the JSON format (read back here); asking for it with the
// min_snap formulation is bad input (2), and nothing is written.
TEST(PlanCommand, ExportsTheFinalQp) {
  TempDir dir;
  std::string out, err;
  PlanArgs args = TurtlebotArgs();
  args.export_qp = dir.Path("final_qp.json");
  ASSERT_EQ(RunPlan(args, &out, &err), 0) << out << err;
  QpProblem problem;
  std::string error;
  ASSERT_TRUE(ReadQpProblemJson(args.export_qp, &problem, &error)) << error;
  const std::string metrics_line = "wrote " + args.export_qp + " (n = " +
                                   std::to_string(problem.num_variables()) + ", m = " +
                                   std::to_string(problem.num_constraints()) + ")";
  EXPECT_NE(out.find(metrics_line), std::string::npos) << out;
  // Degree 7, two axes: 16 control points per segment, one segment per corridor box.
  args.out_dir = dir.Path("out");
  ASSERT_EQ(RunPlan(args, &out, &err), 0) << out << err;
  const nlohmann::json corridor = nlohmann::json::parse(ReadBytes(dir.Path("out/corridor.json")));
  EXPECT_EQ(problem.num_variables(), 16 * static_cast<int>(corridor["boxes"].size()));

  args = TurtlebotArgs();
  args.config = kSourceDir + "/configs/ablations/min_snap_waypoints.yaml";
  args.export_qp = dir.Path("min_snap.json");
  EXPECT_EQ(RunPlan(args, &out, &err), 0) << out << err;
  // min_snap's QP: 2 axes × 8 coefficients per segment, equality rows only.
  ASSERT_TRUE(ReadQpProblemJson(args.export_qp, &problem, &error)) << error;
  EXPECT_EQ(problem.num_variables() % 16, 0);
  EXPECT_EQ(problem.l, problem.u);
  // A plan that fails before its QP (goal outside the map) writes nothing.
  args = TurtlebotArgs();
  args.goal = "-50,-50";
  args.export_qp = dir.Path("none.json");
  EXPECT_EQ(RunPlan(args, &out, &err), 2) << out << err;  // the input stage: bad input
  EXPECT_NE(err.find("--export-qp: nothing written"), std::string::npos) << err;
  EXPECT_FALSE(std::ifstream(args.export_qp).good());
}

TEST(ConfigCheckCommand, ValidatesWithoutRunning) {
  std::ostringstream out, err;
  ConfigCheckArgs args;
  args.config = kSourceDir + "/configs/ablations/min_snap_waypoints.yaml";
  EXPECT_EQ(RunConfigCheckCommand(args, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("formulation min_snap"), std::string::npos) << out.str();
  args.config = kSourceDir + "/configs/absent.yaml";
  EXPECT_EQ(RunConfigCheckCommand(args, out, err), 2);
}

}  // namespace
}  // namespace trajlab
