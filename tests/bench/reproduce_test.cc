// `trajlab reproduce paper` (issue 8): the reproduction on configs/paper/, its data files and
// the claims of the paper that it confirms, each checked against truth computed here from the
// written files and the trajectories themselves (map cells, brute-force turn counts,
// derivative jumps at the joints, corridor boxes), not from the metrics that produced the
// claims. Claims the reproduction does not confirm (docs/reproduction.md) are not asserted.
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bench/commands/reproduce_command.h"
#include "bench/reproduce/figure_data.h"
#include "bench/reproduce/paper_reproduction.h"
#include "bench/reproduce/reproduction_config.h"
#include "core/config/config_value.h"
#include "core/map_io/load_map.h"
#include "tests/support/gauss_legendre.h"

namespace trajlab {
namespace {

namespace fs = std::filesystem;

const std::string kSourceDir = TRAJLAB_SOURCE_DIR;
const std::string kConfig = kSourceDir + "/configs/paper/reproduction.yaml";

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("trajlab_reproduce_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

nlohmann::json ReadJson(const fs::path& path) { return nlohmann::json::parse(ReadText(path)); }

// One reproduction for the whole suite, written once.
struct Fixture {
  PaperReproduction reproduction;
  fs::path out;
  std::vector<std::string> written;
};

const Fixture& TheReproduction() {
  static const Fixture fixture = [] {
    Fixture f;
    f.reproduction = RunPaperReproduction(LoadReproductionConfig(kConfig));
    f.out = TempDir("data");
    std::string message;
    if (!WriteReproductionData(f.reproduction, f.out.string(), &f.written, &message)) {
      throw std::runtime_error(message);
    }
    return f;
  }();
  return fixture;
}

const EnvironmentRun& RunOf(const std::string& name) {
  for (const EnvironmentRun& run : TheReproduction().reproduction.runs) {
    if (run.config.name == name) return run;
  }
  throw std::runtime_error("no environment " + name);
}

const ClaimCheck& Claim(const std::string& label, const std::string& environment) {
  for (const ClaimCheck& c : TheReproduction().reproduction.claims) {
    if (c.label == label && c.environment == environment) return c;
  }
  throw std::runtime_error("no claim " + label + " for " + environment);
}

// Steep turns by the definition of docs/metrics.md (merge distance 0): inner vertices of the
// polyline start, waypoints, goal whose heading changes by at least 30°.
int BruteForceSteepTurns(const nlohmann::json& points) {
  int turns = 0;
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    const double ax = points[i][0].get<double>() - points[i - 1][0].get<double>();
    const double ay = points[i][1].get<double>() - points[i - 1][1].get<double>();
    const double bx = points[i + 1][0].get<double>() - points[i][0].get<double>();
    const double by = points[i + 1][1].get<double>() - points[i][1].get<double>();
    if (std::abs(std::atan2(ax * by - ay * bx, ax * bx + ay * by)) >= M_PI / 6.0 - 1e-12) ++turns;
  }
  return turns;
}

// Smooth turns from the exact curvature κ = (ẋÿ − ẏẍ)/‖ṗ‖³ (the definition's continuous form):
// maximal one-signed arcs with |κ| ≥ 0.5 1/m whose heading change ∫κ‖ṗ‖dt reaches 30°.
int CurvatureTurns(const PolynomialTrajectory& t, double dt) {
  int turns = 0;
  int sign = 0;
  double heading = 0.0;
  auto close_arc = [&] {
    if (sign != 0 && std::abs(heading) >= M_PI / 6.0) ++turns;
    sign = 0;
    heading = 0.0;
  };
  for (double time = 0.0; time <= t.total_duration(); time += dt) {
    const Eigen::VectorXd v = t.Evaluate(time, 1);
    const Eigen::VectorXd a = t.Evaluate(time, 2);
    const double speed = v.norm();
    if (speed < 1e-3) {
      close_arc();
      continue;
    }
    const double kappa = (v.x() * a.y() - v.y() * a.x()) / (speed * speed * speed);
    const int s = std::abs(kappa) >= 0.5 ? (kappa > 0 ? 1 : -1) : 0;
    if (s != sign) close_arc();
    sign = s;
    if (s != 0) heading += kappa * speed * dt;
  }
  close_arc();
  return turns;
}

// The columns of a trajectory CSV by name.
std::map<std::string, std::vector<double>> ReadCsv(const fs::path& path) {
  std::istringstream in(ReadText(path));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (std::size_t i = 0; i < names.size() && std::getline(row, cell, ','); ++i) {
      columns[names[i]].push_back(std::stod(cell));
    }
  }
  return columns;
}

TEST(ReproduceConfigTest, EnvironmentsAreThePapersStandIns) {
  const ReproductionConfig config = LoadReproductionConfig(kConfig);
  ASSERT_EQ(config.environments.size(), 2u);
  const PaperEnvironmentConfig& simple = config.environments[0];
  const PaperEnvironmentConfig& complex = config.environments[1];
  EXPECT_EQ(simple.name, "simple");
  EXPECT_EQ(complex.name, "complex");
  EXPECT_EQ(simple.home.obstacle_count, 24);  // §3
  EXPECT_EQ(complex.home.obstacle_count, 49);
  EXPECT_EQ(simple.home.seed, complex.home.seed);  // the complex home extends the simple one
  EXPECT_EQ(simple.paper_steep_turns, 7);
  EXPECT_EQ(simple.paper_smooth_turns, 2);
  EXPECT_EQ(complex.paper_steep_turns, 12);
  EXPECT_EQ(complex.paper_smooth_turns, 3);
  EXPECT_DOUBLE_EQ(config.planner.robot.limits.v_max, 0.25);  // §3
  EXPECT_DOUBLE_EQ(config.planner.robot.limits.a_max, 0.25);
  EXPECT_EQ(config.planner.timealloc.type, "trapezoidal");
  EXPECT_EQ(config.uniform.timealloc.type, "uniform");
  EXPECT_EQ(config.min_snap.formulation.type, "min_snap");
  EXPECT_FALSE(config.min_snap.corridor.enabled());
}

TEST(ReproduceConfigTest, BadConfigsNameTheFileAndKey) {
  const fs::path dir = TempDir("config");
  fs::create_directories(dir);
  std::ofstream(dir / "env.yaml") << "name: Bad Name\n";
  std::ofstream(dir / "typo.yaml") << "name: ok\nhome: {obstacels: 3}\n";
  try {
    LoadPaperEnvironmentConfig((dir / "env.yaml").string());
    ADD_FAILURE() << "no error for a bad name";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("may use only"), std::string::npos) << e.what();
  }
  try {
    LoadPaperEnvironmentConfig((dir / "typo.yaml").string());
    ADD_FAILURE() << "no error for an unknown key";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("obstacels"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("typo.yaml:2"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

void HomeMatchesItsFilesAndTheSeedRule(const std::string& param) {
  const EnvironmentRun& run = RunOf(param);
  ASSERT_EQ(run.status, Status::kSuccess) << run.message;
  const HomeEnvironment& home = run.generated.home;
  EXPECT_EQ(static_cast<int>(home.obstacles.size()), run.config.home.obstacle_count);
  EXPECT_EQ(home.map.width(), 200);  // 10 m at 0.05 m
  EXPECT_EQ(home.map.height(), 200);
  // Start and goal across the home: in the first and the last room.
  EXPECT_TRUE(home.rooms.front().contains(run.query.start));
  EXPECT_TRUE(home.rooms.back().contains(run.query.goal));

  // map.yaml + map.pgm read back by the ROS reader give the same cells.
  const fs::path dir = TheReproduction().out / "data" / param;
  const ReadResult<GridMap> loaded = LoadMap((dir / "map.yaml").string());
  ASSERT_TRUE(loaded.ok()) << loaded.message;
  ASSERT_EQ(loaded.value.width(), home.map.width());
  ASSERT_EQ(loaded.value.height(), home.map.height());
  EXPECT_DOUBLE_EQ(loaded.value.resolution(), home.map.resolution());
  EXPECT_TRUE(loaded.value.cells() == home.map.cells());
  const nlohmann::json json = ReadJson(dir / "home.json");
  EXPECT_EQ(json["obstacles"].size(), home.obstacles.size());
  EXPECT_DOUBLE_EQ(json["start"][0].get<double>(), run.query.start.x());
}

void EveryDataFileExistsAndParses(const std::string& param) {
  const fs::path dir = TheReproduction().out / "data" / param;
  for (const char* name : {"home.json", "path.json", "corridor.json", "profiles.json",
                           "excursion.json", "metrics_bezier.json", "metrics_uniform.json",
                           "metrics_min_snap.json", "trajectory_bezier.json",
                           "trajectory_uniform.json", "trajectory_min_snap.json"}) {
    EXPECT_NO_THROW(ReadJson(dir / name)) << name;
  }
  for (const char* run : {"bezier", "uniform", "min_snap"}) {
    const auto csv = ReadCsv(dir / (std::string("trajectory_") + run + ".csv"));
    for (const char* column : {"t", "x", "y", "vx", "vy", "ax", "ay"}) {
      ASSERT_TRUE(csv.count(column)) << run << " has no column " << column;
      EXPECT_GT(csv.at(column).size(), 100u) << run;
    }
  }
  const nlohmann::json profiles = ReadJson(dir / "profiles.json");
  for (const char* type : {"uniform", "trapezoidal"}) {
    const nlohmann::json& p = profiles[type];
    EXPECT_EQ(p["status"], "success") << type;
    ASSERT_EQ(p["time"].size(), p["speed"].size()) << type;
    // Fig. 3: both profiles cover the same corridor length at most v_max fast.
    double length = 0.0;
    for (std::size_t i = 1; i < p["time"].size(); ++i) {
      const double dt = p["time"][i].get<double>() - p["time"][i - 1].get<double>();
      length += 0.5 * dt * (p["speed"][i].get<double>() + p["speed"][i - 1].get<double>());
      EXPECT_LE(p["speed"][i].get<double>(), 0.25 + 1e-12);
    }
    double polyline = 0.0;
    const nlohmann::json& points = profiles["segment_points"];
    for (std::size_t i = 1; i < points.size(); ++i) {
      polyline += std::hypot(points[i][0].get<double>() - points[i - 1][0].get<double>(),
                             points[i][1].get<double>() - points[i - 1][1].get<double>());
    }
    EXPECT_NEAR(length, polyline, 1e-3 * polyline) << type;
  }
  const nlohmann::json claims = ReadJson(TheReproduction().out / "claims.json");
  EXPECT_EQ(claims["claims"].size(), TheReproduction().reproduction.claims.size());
  EXPECT_NE(ReadText(TheReproduction().out / "claims.md").find("| (6b)"), std::string::npos);
  EXPECT_EQ(ReadJson(TheReproduction().out / "manifest.json")["environments"].size(), 2u);
}

// Claim (1) is asserted for the complex environment only: on the simple one the trajectory
// has more smooth turns than the path has steep turns (docs/reproduction.md).
void TurnCountsFollowTheirDefinitions(const std::string& param) {
  const EnvironmentRun& run = RunOf(param);
  const ClaimCheck& claim = Claim("1", param);
  const nlohmann::json path = ReadJson(TheReproduction().out / "data" / param / "path.json");
  nlohmann::json polyline = path["simplified"]["waypoints"];
  polyline.front() = path["start"];
  polyline.back() = path["goal"];
  EXPECT_EQ(claim.values["steep_turns"].get<int>(), BruteForceSteepTurns(polyline));
  EXPECT_EQ(claim.values["smooth_turns"].get<int>(), CurvatureTurns(run.planner.trajectory, 0.01));
  if (param == "complex") {
    EXPECT_TRUE(claim.pass) << claim.measured;
    EXPECT_LT(claim.values["smooth_turns"].get<int>(), claim.values["steep_turns"].get<int>());
  }
}

// Claim (2): every sample of the Bezier trajectory lies in a free cell of the map and inside
// the union of the corridor boxes written to corridor.json.
void TrajectoryIsCollisionFreeAndInsideTheCorridor(const std::string& param) {
  const EnvironmentRun& run = RunOf(param);
  EXPECT_TRUE(Claim("2", param).pass) << Claim("2", param).measured;
  const fs::path dir = TheReproduction().out / "data" / param;
  const nlohmann::json corridor = ReadJson(dir / "corridor.json");
  ASSERT_FALSE(corridor["boxes"].empty());
  const PolynomialTrajectory& t = run.planner.trajectory;
  const GridMap& map = run.generated.home.map;
  for (double time = 0.0; time <= t.total_duration(); time += 0.01) {
    const Eigen::Vector2d p = t.Evaluate(time).head<2>();
    ASSERT_TRUE(map.IsFree(map.WorldToCell(p))) << "t = " << time;
    bool inside = false;
    for (const nlohmann::json& box : corridor["boxes"]) {
      inside = inside || (p.x() >= box["min"][0].get<double>() - 1e-6 &&
                          p.x() <= box["max"][0].get<double>() + 1e-6 &&
                          p.y() >= box["min"][1].get<double>() - 1e-6 &&
                          p.y() <= box["max"][1].get<double>() + 1e-6);
    }
    ASSERT_TRUE(inside) << "t = " << time << " at (" << p.x() << ", " << p.y() << ")";
  }
}

// Claim (3): per-axis speed and acceleration of the CSV samples within v_max and a_max.
void TrajectoryRespectsTheLimits(const std::string& param) {
  EXPECT_TRUE(Claim("3", param).pass) << Claim("3", param).measured;
  const auto csv = ReadCsv(TheReproduction().out / "data" / param / "trajectory_bezier.csv");
  for (std::size_t i = 0; i < csv.at("t").size(); ++i) {
    EXPECT_LE(std::abs(csv.at("vx")[i]), 0.25 * (1 + 1e-4)) << i;
    EXPECT_LE(std::abs(csv.at("vy")[i]), 0.25 * (1 + 1e-4)) << i;
    EXPECT_LE(std::abs(csv.at("ax")[i]), 0.25 * (1 + 1e-4)) << i;
    EXPECT_LE(std::abs(csv.at("ay")[i]), 0.25 * (1 + 1e-4)) << i;
  }
}

// Claim (4): the derivatives 0..3 of consecutive segments agree at every joint (1e-6, real
// time), on both environments.
void TrajectoryIsContinuousToJerk(const std::string& param) {
  EXPECT_TRUE(Claim("4", param).pass) << Claim("4", param).measured;
  const double tolerance = 1e-6;
  const PolynomialTrajectory& t = RunOf(param).planner.trajectory;
  for (int s = 0; s + 1 < t.num_segments(); ++s) {
    for (int r = 0; r <= 3; ++r) {
      const Eigen::VectorXd end = t.EvaluateSegment(s, t.duration(s), r);
      const Eigen::VectorXd begin = t.EvaluateSegment(s + 1, 0.0, r);
      EXPECT_LE((end - begin).lpNorm<Eigen::Infinity>(), tolerance)
          << "joint " << s << " order " << r;
    }
  }
}

// Claim (6a): the trapezoidal allocation's trajectory has the lower snap energy, recomputed
// here by Gauss-Legendre quadrature (5 points per segment are exact for the squared snap of
// degree-7 segments). Confirmed on the simple home. NOT confirmed on the complex one since the
// exact footprint inflation (issue 19): uniform needs one more time-scaling retry (5 against
// 4, its durations ×1.5 longer: 633.7 s against 427.5 s) and snap scales as T^-7, so its
// energy is lower (1.5e-07 against 1.8e-06 m²/s⁷); the test asserts that measured truth, the
// claims table reports FAIL (docs/reproduction.md). 6b (duration) is not asserted.
void TrapezoidalHasLowerSnapEnergy(const std::string& param) {
  const bool confirmed = param != "complex";
  EXPECT_EQ(Claim("6a", param).pass, confirmed) << Claim("6a", param).measured;
  auto energy = [](const PolynomialTrajectory& t) {
    std::vector<double> x, w;
    GaussLegendreUnit(5, &x, &w);
    double total = 0.0;
    for (int s = 0; s < t.num_segments(); ++s) {
      for (int i = 0; i < 5; ++i) {
        total += t.duration(s) * w[i] *
                 t.EvaluateSegment(s, x[i] * t.duration(s), 4).squaredNorm();
      }
    }
    return total;
  };
  const EnvironmentRun& run = RunOf(param);
  const double trapezoidal = energy(run.planner.trajectory);
  const double uniform = energy(run.uniform.trajectory);
  EXPECT_NEAR(trapezoidal, Claim("6a", param).values["trapezoidal_snap_energy"].get<double>(),
              1e-9 * trapezoidal);
  EXPECT_NEAR(uniform, Claim("6a", param).values["uniform_snap_energy"].get<double>(),
              1e-9 * uniform);
  if (confirmed) {
    EXPECT_LT(trapezoidal, uniform);
  } else {
    EXPECT_GT(trapezoidal, uniform);
  }
}

// Claim (5), complex environment (on the simple one the §2.2 trajectory stays within a cell of
// the corridor and off the obstacles: not confirmed, docs/reproduction.md): the reported
// collisions are real, i.e. their deepest points lie in occupied cells of the map.
void MinSnapCollisionsAreReal(const std::string& param) {
  const EnvironmentRun& run = RunOf(param);
  const Excursion& e = run.min_snap_excursion;
  const GridMap& map = run.generated.home.map;
  for (const TimeInterval& collision : e.collisions) {
    EXPECT_FALSE(map.IsFree(map.WorldToCell(collision.worst_point)));
    const Eigen::Vector2d p =
        run.min_snap.trajectory.Evaluate(0.5 * (collision.begin_s + collision.end_s)).head<2>();
    EXPECT_LT(run.prepared.field.Clearance(p), 0.05);  // inside or at the edge of an obstacle
  }
  EXPECT_EQ(run.bezier_excursion.colliding_samples, 0);
  if (param == "complex") {
    EXPECT_TRUE(Claim("5", param).pass) << Claim("5", param).measured;
    EXPECT_FALSE(e.collisions.empty());
    EXPECT_GT(e.max_outside_corridor_m, 0.05);
  }
}

// One test per environment (each ctest process runs the reproduction once, so the checks
// share it instead of repeating it per check).
class ReproduceTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ReproduceTest, ConfirmedClaimsAndDataFiles) {
  {
    SCOPED_TRACE("HomeMatchesItsFilesAndTheSeedRule");
    HomeMatchesItsFilesAndTheSeedRule(GetParam());
  }
  {
    SCOPED_TRACE("EveryDataFileExistsAndParses");
    EveryDataFileExistsAndParses(GetParam());
  }
  {
    SCOPED_TRACE("TurnCountsFollowTheirDefinitions");
    TurnCountsFollowTheirDefinitions(GetParam());
  }
  {
    SCOPED_TRACE("TrajectoryIsCollisionFreeAndInsideTheCorridor");
    TrajectoryIsCollisionFreeAndInsideTheCorridor(GetParam());
  }
  {
    SCOPED_TRACE("TrajectoryRespectsTheLimits");
    TrajectoryRespectsTheLimits(GetParam());
  }
  {
    SCOPED_TRACE("TrajectoryIsContinuousToJerk");
    TrajectoryIsContinuousToJerk(GetParam());
  }
  {
    SCOPED_TRACE("MinSnapCollisionsAreReal");
    MinSnapCollisionsAreReal(GetParam());
  }
  {
    SCOPED_TRACE("TrapezoidalHasLowerSnapEnergy");
    TrapezoidalHasLowerSnapEnergy(GetParam());
  }
}

INSTANTIATE_TEST_SUITE_P(Paper, ReproduceTest, ::testing::Values("simple", "complex"),
                         [](const auto& info) { return info.param; });

// The command end to end on the simple environment alone, plotting when matplotlib is here.
TEST(ReproduceCommandTest, WritesDataClaimsAndFigures) {
  const fs::path dir = TempDir("command");
  fs::create_directories(dir);
  const std::string paper = kSourceDir + "/configs/paper/";
  std::ofstream(dir / "one.yaml") << "environments: [" << paper << "simple_home.yaml]\n"
                                  << "planner: " << paper << "planner.yaml\n"
                                  << "uniform: " << paper << "uniform_timealloc.yaml\n"
                                  << "min_snap: " << paper << "min_snap_waypoints.yaml\n";
  const int python = std::system("/usr/bin/python3 -c 'import matplotlib, numpy' >/dev/null 2>&1");
  const bool can_plot = python != -1 && WIFEXITED(python) && WEXITSTATUS(python) == 0;
  ReproduceArgs args;
  args.config = (dir / "one.yaml").string();
  args.out_dir = (dir / "out").string();
  args.formats = "png";
  args.no_plots = !can_plot;
  std::ostringstream out, err;
  EXPECT_EQ(RunReproduceCommand(args, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("| (1) "), std::string::npos) << out.str();
  EXPECT_TRUE(fs::exists(dir / "out" / "claims.md"));
  EXPECT_TRUE(fs::exists(dir / "out" / "data" / "simple" / "map.pgm"));
  if (can_plot) {
    for (const char* name : {"fig4_simple.png", "fig3_simple.png", "overshoot_simple.png"}) {
      const std::string png = ReadText(dir / "out" / "figures" / name);
      ASSERT_GT(png.size(), 8u) << name;
      EXPECT_EQ(png.substr(1, 3), "PNG") << name;
    }
  } else {
    std::cout << "[ SKIPPED ] plotting: /usr/bin/python3 cannot import matplotlib\n";
  }
  args.what = "thesis";
  EXPECT_EQ(RunReproduceCommand(args, out, err), 2);
  args.what = "paper";
  args.config = (dir / "missing.yaml").string();
  EXPECT_EQ(RunReproduceCommand(args, out, err), 2);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace trajlab
