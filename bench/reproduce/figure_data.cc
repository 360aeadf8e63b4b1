#include "bench/reproduce/figure_data.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/build_info.h"
#include "bench/pipeline/plan_json.h"
#include "bench/pipeline/stage_options.h"
#include "timealloc/velocity_profile_samples.h"

namespace trajlab {
namespace {

nlohmann::json Point(const Eigen::Vector2d& p) { return {p.x(), p.y()}; }

nlohmann::json Box(const Eigen::AlignedBox2d& box) {
  return {{"min", Point(box.min())}, {"max", Point(box.max())}};
}

nlohmann::json Boxes(const std::vector<Eigen::AlignedBox2d>& boxes) {
  nlohmann::json list = nlohmann::json::array();
  for (const Eigen::AlignedBox2d& box : boxes) list.push_back(Box(box));
  return list;
}

// NaN / ∞ become null (JSON has neither).
nlohmann::json Number(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json Intervals(const std::vector<TimeInterval>& intervals) {
  nlohmann::json list = nlohmann::json::array();
  for (const TimeInterval& i : intervals) {
    list.push_back({{"begin_s", i.begin_s},
                    {"end_s", i.end_s},
                    {"worst_m", Number(i.worst)},
                    {"worst_point", Point(i.worst_point)}});
  }
  return list;
}

nlohmann::json HomeToJson(const EnvironmentRun& run) {
  const HomeEnvironment& home = run.generated.home;
  const GridMap& map = home.map;
  return {{"name", run.config.name},
          {"title", run.config.title},
          {"source", run.config.source},
          {"seed", run.config.home.seed},
          {"obstacle_count", home.obstacles.size()},
          {"width", map.width()},
          {"height", map.height()},
          {"resolution", map.resolution()},
          {"origin", Point(map.origin())},
          {"extent", {map.MinCorner().x(), map.MaxCorner().x(), map.MinCorner().y(),
                      map.MaxCorner().y()}},
          {"obstacles", Boxes(home.obstacles)},
          {"rooms", Boxes(home.rooms)},
          {"doorways", Boxes(home.doorways)},
          {"start", Point(run.query.start)},
          {"goal", Point(run.query.goal)},
          {"paper_figure", run.config.paper_figure}};
}

nlohmann::json ProfileToJson(const VelocityProfileSamples& s, const PlanResult& run) {
  return {{"type", s.allocation.allocator},
          {"status", ToString(s.status)},
          {"message", s.message},
          {"continuous", s.continuous},
          {"time", s.time},
          {"speed", s.speed},
          {"junction_times", s.junction_times},
          {"durations", s.allocation.durations},
          {"total_duration_s", s.allocation.total_duration},
          // The QP may have lengthened the allocation (time-scaling retry, docs/pipeline.md).
          {"final_time_scale", run.qp.time_scale},
          {"final_duration_s", Number(run.metrics.duration_s)}};
}

nlohmann::json ProfilesToJson(const ReproductionConfig& config, const EnvironmentRun& run) {
  nlohmann::json out = {{"segment_points", nlohmann::json::array()},
                        {"v_max", config.planner.robot.limits.v_max},
                        {"a_max", config.planner.robot.limits.a_max}};
  const Eigen::Matrix2Xd& points = run.planner.segment_points;
  for (Eigen::Index i = 0; i < points.cols(); ++i) out["segment_points"].push_back(Point(points.col(i)));
  if (points.cols() < 2) return out;
  const auto trapezoidal = CreateTimeAllocator(config.planner.timealloc);
  const auto uniform = CreateTimeAllocator(config.uniform.timealloc);
  out["trapezoidal"] = ProfileToJson(
      SampleVelocityProfile(*trapezoidal, points, config.planner.robot.limits,
                            config.profile_samples),
      run.planner);
  out["uniform"] = ProfileToJson(
      SampleVelocityProfile(*uniform, points, config.uniform.robot.limits, config.profile_samples),
      run.uniform);
  return out;
}

bool WriteFile(const std::filesystem::path& path, const std::string& bytes, std::string* message) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file << bytes;
  file.close();
  if (!file) {
    *message = "cannot write '" + path.string() + "'";
    return false;
  }
  return true;
}

std::string Mark(bool pass) { return pass ? "PASS" : "FAIL"; }

}  // namespace

std::string GridMapToPgm(const GridMap& map) {
  std::ostringstream out;
  out << "P5\n# trajlab reproduce paper\n" << map.width() << " " << map.height() << "\n255\n";
  std::string pixels(static_cast<std::size_t>(map.width()) * map.height(), '\0');
  std::size_t k = 0;
  for (int y = map.height() - 1; y >= 0; --y) {
    for (int x = 0; x < map.width(); ++x) {
      const Occupancy o = map.At(Cell{x, y});
      pixels[k++] = static_cast<char>(o == Occupancy::kFree ? 254 : o == Occupancy::kOccupied ? 0 : 205);
    }
  }
  out << pixels;
  return out.str();
}

nlohmann::json ExcursionToJson(const Excursion& e) {
  return {{"samples", e.samples},
          {"spacing_s", e.spacing_s},
          {"min_clearance_m", Number(e.min_clearance_m)},
          {"min_clearance_point", Point(e.min_clearance_point)},
          {"max_outside_corridor_m", e.max_outside_corridor_m},
          {"max_outside_point", Point(e.max_outside_point)},
          {"colliding_samples", e.colliding_samples},
          {"contact_samples", e.contact_samples},
          {"outside_samples", e.outside_samples},
          {"collisions", Intervals(e.collisions)},
          {"corridor_exits", Intervals(e.corridor_exits)}};
}

nlohmann::json ClaimsToJson(const PaperReproduction& r) {
  nlohmann::json claims = nlohmann::json::array();
  for (const ClaimCheck& c : r.claims) {
    claims.push_back({{"claim", c.number},
                      {"label", c.label},
                      {"environment", c.environment},
                      {"statement", c.statement},
                      {"paper", c.paper},
                      {"metric", c.metric},
                      {"measured", c.measured},
                      {"values", c.values},
                      {"pass", c.pass}});
  }
  return {{"status", ToString(r.status)},
          {"message", r.message},
          {"all_pass", r.AllClaimsPass()},
          {"build", BuildInfoLine()},
          {"claims", claims}};
}

std::string ClaimsMarkdown(const PaperReproduction& r) {
  std::ostringstream out;
  out << "| claim | environment | paper | measured (trajlab) | result |\n"
      << "| --- | --- | --- | --- | --- |\n";
  int passed = 0;
  for (const ClaimCheck& c : r.claims) {
    passed += c.pass;
    out << "| (" << c.label << ") " << c.statement << " | " << c.environment << " | "
        << (c.paper.empty() ? "-" : c.paper) << " | " << c.measured << " | " << Mark(c.pass)
        << " |\n";
  }
  out << "\n" << passed << " of " << r.claims.size() << " checks pass";
  if (!r.message.empty()) out << " (runs failed: " << r.message << ")";
  out << ".\n\nMetrics:\n\n";
  int last = 0;
  for (const ClaimCheck& c : r.claims) {
    if (c.number == last || c.metric.empty()) continue;
    last = c.number;
    out << "- (" << c.label << ") " << c.metric << "\n";
  }
  return out.str();
}

bool WriteReproductionData(const PaperReproduction& r, const std::string& out_dir,
                           std::vector<std::string>* written, std::string* message) {
  namespace fs = std::filesystem;
  const fs::path root(out_dir);
  auto put = [&](const std::string& relative, const std::string& bytes) {
    std::error_code ec;
    fs::create_directories((root / relative).parent_path(), ec);
    if (ec) {
      *message = "cannot create '" + (root / relative).parent_path().string() + "': " + ec.message();
      return false;
    }
    if (!WriteFile(root / relative, bytes, message)) return false;
    written->push_back(relative);
    return true;
  };
  auto dump = [](const nlohmann::json& j) { return j.dump(1) + "\n"; };

  nlohmann::json manifest = {{"build", BuildInfoLine()},
                             {"reproduction_config", r.config.source},
                             {"planner", {{"name", r.config.planner.name},
                                          {"file", r.config.planner.source},
                                          {"merged", r.config.planner.flow_text}}},
                             {"uniform", {{"name", r.config.uniform.name},
                                          {"file", r.config.uniform.source}}},
                             {"min_snap", {{"name", r.config.min_snap.name},
                                           {"file", r.config.min_snap.source}}},
                             {"robot_radius_m", r.config.planner.robot.radius},
                             {"status", ToString(r.status)},
                             {"message", r.message},
                             {"time_s", r.time_s},
                             {"environments", nlohmann::json::array()}};
  for (const EnvironmentRun& run : r.runs) {
    const std::string dir = "data/" + run.config.name + "/";
    nlohmann::json entry = {{"name", run.config.name},
                            {"title", run.config.title},
                            {"dir", dir},
                            {"status", ToString(run.status)},
                            {"message", run.message},
                            {"runs", nlohmann::json::array()}};
    if (run.generated.status == Status::kSuccess) {
      const GridMap& map = run.generated.home.map;
      std::ostringstream yaml;
      yaml << "image: map.pgm\nresolution: " << map.resolution() << "\norigin: ["
           << map.origin().x() << ", " << map.origin().y()
           << ", 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
      if (!put(dir + "map.pgm", GridMapToPgm(map)) || !put(dir + "map.yaml", yaml.str()) ||
          !put(dir + "home.json", dump(HomeToJson(run)))) {
        return false;
      }
    }
    if (run.query.status == Status::kSuccess) {
      const PlanResult& p = run.planner;
      if (p.stage("search").ran && !put(dir + "path.json", dump(PathToJson(p)))) return false;
      if (!put(dir + "corridor.json", dump(CorridorToJson(p)))) return false;
      // The timing variants of claim 6b as bezier_<timeopt> and uniform_<timeopt>.
      std::vector<std::pair<std::string, const PlanResult*>> runs = {
          {"bezier", &run.planner}, {"uniform", &run.uniform}, {"min_snap", &run.min_snap}};
      for (const TimingRun& t : run.timing) {
        runs.emplace_back("bezier_" + t.timeopt, &t.trapezoidal);
        runs.emplace_back("uniform_" + t.timeopt, &t.uniform);
      }
      for (const auto& [name, result] : runs) {
        if (!put(dir + "metrics_" + name + ".json", dump(PlanResultToJson(*result)))) return false;
        if (!result->has_trajectory()) continue;
        std::ostringstream csv;
        WriteTrajectoryCsv(result->trajectory, r.config.trajectory_spacing_s, csv);
        const nlohmann::json segments =
            TrajectoryToJson(result->trajectory, result->control_points.empty()
                                                          ? nullptr
                                                          : &result->control_points);
        if (!put(dir + "trajectory_" + name + ".csv", csv.str()) ||
            !put(dir + "trajectory_" + name + ".json", dump(segments))) {
          return false;
        }
        entry["runs"].push_back(name);
      }
      if (!put(dir + "profiles.json", dump(ProfilesToJson(r.config, run))) ||
          !put(dir + "excursion.json",
               dump({{"corridor_exit_tolerance_m", r.config.corridor_exit_tolerance_m},
                     {"robot_radius_m", r.config.planner.robot.radius},
                     {"min_snap", ExcursionToJson(run.min_snap_excursion)},
                     {"bezier", ExcursionToJson(run.bezier_excursion)}}))) {
        return false;
      }
    }
    manifest["environments"].push_back(entry);
  }
  return put("claims.json", dump(ClaimsToJson(r))) &&
         put("claims.md", "# Claims of the paper, reproduced by `trajlab reproduce paper`\n\n" +
                              ClaimsMarkdown(r)) &&
         put("manifest.json", dump(manifest));
}

}  // namespace trajlab
