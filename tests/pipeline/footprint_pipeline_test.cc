// Issue 19 end to end: queries on cell borders plan (found 1), every planned trajectory keeps
// the robot's whole disc off the blocked cell squares (found 2) and inside the map (found 3).
// Truth: a brute-force distance from samples of the trajectory to every blocked square.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "core/config/config_value.h"
#include "core/map_io/load_map.h"
#include "bench/pipeline/pipeline.h"
#include "core/split_mix64.h"

namespace trajlab {
namespace {

const std::string kSourceDir = TRAJLAB_SOURCE_DIR;
const std::string kTurtlebot =
    std::string(TRAJLAB_TEST_DATA_DIR) + "/rosmaps/turtlebot3_world/map.yaml";

Pipeline FromFile(const std::string& name, const std::string& extra_path = "",
                  const std::string& extra_value = "") {
  ConfigValue tree = LoadConfigFile(kSourceDir + "/configs/" + name);
  if (!extra_path.empty()) {
    tree.SetPath(extra_path, ConfigValue::Scalar(extra_value, {"test", 0, 0}));
  }
  return Pipeline::FromConfig(tree);
}

GridMap Turtlebot() {
  LoadMapOptions options;
  options.ros.keep_unknown = true;
  ReadResult<GridMap> map = LoadMap(kTurtlebot, options);
  if (!map.ok()) throw std::runtime_error(map.message);
  return map.value;
}

// min(0.5 m, the distance from p to a blocked square of `map` or to the exterior), by
// enumerating every cell within 0.5 m.
double BruteFootprintDistance(const GridMap& map, const Eigen::Vector2d& p) {
  const double r = map.resolution();
  const Eigen::Vector2d o = map.origin();
  const Eigen::Vector2d top = o + r * Eigen::Vector2d(map.width(), map.height());
  double best = std::min({0.5, (p - o).minCoeff(), (top - p).minCoeff()});
  const int reach = static_cast<int>(std::ceil(0.5 / r)) + 1;
  const int cx = static_cast<int>(std::floor((p.x() - o.x()) / r));
  const int cy = static_cast<int>(std::floor((p.y() - o.y()) / r));
  for (int y = std::max(0, cy - reach); y <= std::min(map.height() - 1, cy + reach); ++y) {
    const double dy = std::max({o.y() + y * r - p.y(), p.y() - (o.y() + (y + 1) * r), 0.0});
    if (dy >= best) continue;
    for (int x = std::max(0, cx - reach); x <= std::min(map.width() - 1, cx + reach); ++x) {
      if (map.At({x, y}) == Occupancy::kFree) continue;
      const double dx = std::max({o.x() + x * r - p.x(), p.x() - (o.x() + (x + 1) * r), 0.0});
      best = std::min(best, std::hypot(dx, dy));
    }
  }
  return best;
}

void ExpectDiscClear(const PlanResult& r, const PreparedMap& prepared, double radius) {
  ASSERT_TRUE(r.has_trajectory());
  const PolynomialTrajectory& t = r.trajectory;
  const int samples = static_cast<int>(t.total_duration() / 0.05) + 2;
  for (int i = 0; i < samples; ++i) {
    const Eigen::Vector2d p = t.Evaluate(t.total_duration() * i / (samples - 1));
    ASSERT_GE(BruteFootprintDistance(prepared.map, p), radius - 1e-5)
        << "start " << r.start.transpose() << " goal " << r.goal.transpose() << " at "
        << p.transpose();
  }
  EXPECT_GE(r.verification.exact.footprint_clearance_m, radius - 1e-5);
  EXPECT_GE(r.verification.sampled.footprint_clearance_m, radius - 1e-5);
}

TEST(FootprintPipeline, TheIssuesBorderQueryPlans) {
  // turtlebot3_world, configs/paper.yaml: the goal (1.9, 0.05) was "outside box 3 (after the
  // margin)" although it lies on a border of free cells.
  const Pipeline pipeline = FromFile("paper.yaml");
  const PreparedMap prepared = pipeline.Prepare(Turtlebot());
  const PlanResult r = pipeline.Plan(prepared, Eigen::Vector2d(-0.525, 1.725),
                                     Eigen::Vector2d(1.9, 0.05));
  EXPECT_EQ(r.status, Status::kSuccess) << r.message;
  ExpectDiscClear(r, prepared, 0.2);
}

TEST(FootprintPipeline, QueriesOnCellBordersPlanAndKeepTheDiscClear) {
  // Starts and goals rounded to 0.1 m (every one on a cell border at 0.05 m) on free floor of
  // turtlebot3_world, with the paper config (ipm).
  const Pipeline pipeline = FromFile("paper.yaml");
  const PreparedMap prepared = pipeline.Prepare(Turtlebot());
  SplitMix64 rng(19);
  int planned = 0, tried = 0;
  while (tried < 40) {
    auto pick = [&]() {
      return Eigen::Vector2d(std::round((rng.UniformUnit() * 4.4 - 2.2) * 10.0) / 10.0,
                             std::round((rng.UniformUnit() * 4.4 - 2.2) * 10.0) / 10.0);
    };
    const Eigen::Vector2d start = pick(), goal = pick();
    const bool usable = [&] {
      for (const Eigen::Vector2d& p : {start, goal}) {
        // Both cells that share the border must be free, else the point is rightly refused.
        for (double dx : {-1e-9, 0.0}) {
          for (double dy : {-1e-9, 0.0}) {
            if (!prepared.inflated.IsFree(prepared.map.WorldToCell(p + Eigen::Vector2d(dx, dy)))) {
              return false;
            }
          }
        }
      }
      return (goal - start).norm() > 0.5;
    }();
    if (!usable) continue;
    ++tried;
    const PlanResult r = pipeline.Plan(prepared, start, goal);
    if (r.status == Status::kInfeasible && r.failed_stage == "search") continue;  // walls
    ASSERT_EQ(r.status, Status::kSuccess)
        << start.transpose() << " -> " << goal.transpose() << ": " << r.message;
    ++planned;
    ExpectDiscClear(r, prepared, 0.2);
  }
  EXPECT_GE(planned, 20);
}

TEST(FootprintPipeline, TheMapEdgeIsAnObstacleForTheDisc) {
  const GridMap open_floor(60, 40, 0.05, Eigen::Vector2d(-1.0, 2.0));  // every cell free
  const Eigen::Vector2d start(-1.0 + 0.01, 3.0), goal(1.5, 3.0);
  const Pipeline bounded = FromFile("paper.yaml");
  const PlanResult refused = bounded.Plan(bounded.Prepare(open_floor), start, goal);
  EXPECT_EQ(refused.status, Status::kInvalidInput);
  EXPECT_EQ(refused.failed_stage, "input");
  EXPECT_NE(refused.message.find("within the robot radius"), std::string::npos) << refused.message;
  // 0.25 m from the edge the disc fits, and the plan keeps it inside the map.
  const PreparedMap prepared = bounded.Prepare(open_floor);
  const PlanResult inside = bounded.Plan(prepared, Eigen::Vector2d(-0.75, 2.25),
                                         Eigen::Vector2d(1.75, 3.75));
  ASSERT_EQ(inside.status, Status::kSuccess) << inside.message;
  ExpectDiscClear(inside, prepared, 0.2);
  // map.outside: free says the exterior is open floor.
  const Pipeline open = FromFile("paper.yaml", "map.outside", "free");
  const PlanResult allowed = open.Plan(open.Prepare(open_floor), start, goal);
  EXPECT_EQ(allowed.status, Status::kSuccess) << allowed.message;
}

}  // namespace
}  // namespace trajlab
