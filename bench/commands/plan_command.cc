#include "bench/commands/plan_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bench/commands/arg_parsing.h"
#include "core/build_info.h"
#include "core/map_io/load_map.h"
#include "core/pipeline/pipeline.h"
#include "core/pipeline/plan_json.h"
#include "solvers/qp/qp_json.h"

namespace trajlab {
namespace {

constexpr int kExitSuccess = 0;
constexpr int kExitFailed = 1;
constexpr int kExitBadInput = 2;

std::string Number(double value, int precision = 4) {
  if (std::isnan(value)) return "n/a";
  std::ostringstream os;
  os << std::setprecision(precision) << value;
  return os.str();
}

std::string Millis(double seconds) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3f ms", seconds * 1e3);
  return text;
}

void PrintReport(const PlanArgs& args, const PipelineConfig& config, const PreparedMap& prepared,
                 const PlanResult& r, std::ostream& out) {
  out << "plan: config '" << config.name << "' (" << args.config << "), map " << args.map << " ("
      << prepared.map.width() << "×" << prepared.map.height() << " cells at "
      << prepared.map.resolution() << " m), start (" << r.start.x() << ", " << r.start.y()
      << "), goal (" << r.goal.x() << ", " << r.goal.y() << ")\n";
  out << "prepare: " << Millis(prepared.time_s) << " (distance field "
      << Millis(prepared.field_time_s) << ", inflation by " << config.robot.radius << " m "
      << Millis(prepared.inflate_time_s) << ")\n";
  for (const StageRecord& s : r.stages) {
    out << "  " << std::left << std::setw(13) << s.stage << std::setw(17)
        << (s.type.empty() ? "-" : s.type) << std::setw(16)
        << (s.ran ? ToString(s.status) : "not run") << std::right << std::setw(12)
        << (s.ran ? Millis(s.time_s) : "") << (s.message.empty() ? "" : "  " + s.message)
        << "\n";
  }
  out << "total: " << Millis(r.total_time_s) << "\n";
  const PlanMetrics& m = r.metrics;
  if (r.has_trajectory) {
    static const char* const kOrderNames[] = {"position", "velocity", "acceleration", "jerk",
                                              "snap"};
    const char* order = m.cost_order >= 0 && m.cost_order <= 4 ? kOrderNames[m.cost_order] : "?";
    out << "cost: " << Number(m.cost, 6) << " (∫‖p^(" << m.cost_order << ")‖² dt, " << order
        << "); snap energy " << Number(m.snap_energy) << ", jerk energy "
        << Number(m.jerk_energy) << "; duration " << Number(m.duration_s) << " s, length "
        << Number(m.length_m) << " m, " << m.segments << " segments\n";
    out << "violations: corridor " << Number(m.corridor_violation_m, 3)
        << " m (exact), v/v_max " << Number(m.velocity_axis_ratio_exact) << " per axis (exact), "
        << Number(m.velocity_norm_ratio) << " Euclidean; a/a_max "
        << Number(m.acceleration_axis_ratio_exact) << " per axis (exact), "
        << Number(m.acceleration_norm_ratio) << " Euclidean; min clearance "
        << Number(m.min_clearance_m) << " m; continuity jump " << Number(m.continuity_max_jump, 3)
        << "; boundary error " << Number(m.boundary_error, 3) << "\n";
    out << "shape: " << m.steep_turns << " steep turns (path), " << m.smooth_turns
        << " smooth turns (trajectory), overshoot " << Number(m.overshoot_m) << " m\n";
    if (r.qp.tries > 0) {
      out << "qp: " << r.qp.tries << " time-scaling retries (durations × "
          << Number(r.qp.time_scale) << ")\n";
    }
  }
  out << "status: " << ToString(r.status)
      << (r.failed_stage.empty() ? "" : " (stage " + r.failed_stage + ")") << "\n";
}

bool WriteText(const std::filesystem::path& path, const std::string& text, std::ostream& err) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file << text;
  if (!file) {
    err << "plan: cannot write '" << path.string() << "'\n";
    return false;
  }
  return true;
}

// Writes every output file that has content; false when a file cannot be written.
bool WriteOutputs(const PlanArgs& args, const PipelineConfig& config, const PreparedMap& prepared,
                  const PlanResult& r, std::ostream& out, std::ostream& err) {
  const std::filesystem::path dir(args.out_dir);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    err << "plan: cannot create '" << args.out_dir << "': " << ec.message() << "\n";
    return false;
  }
  nlohmann::json metrics = PlanResultToJson(r);
  metrics["config"] = {{"name", config.name}, {"file", args.config}, {"merged", config.flow_text}};
  metrics["map"] = {{"file", args.map},
                    {"width", prepared.map.width()},
                    {"height", prepared.map.height()},
                    {"resolution", prepared.map.resolution()},
                    {"prepare_time_s", prepared.time_s},
                    {"field_time_s", prepared.field_time_s},
                    {"inflate_time_s", prepared.inflate_time_s}};
  metrics["build"] = BuildInfoLine();
  std::vector<std::string> written;
  auto write = [&](const char* name, const std::string& text) {
    if (!WriteText(dir / name, text, err)) return false;
    written.push_back(name);
    return true;
  };
  if (!write("metrics.json", metrics.dump(2) + "\n")) return false;
  if (r.stage("search").ran && !write("path.json", PathToJson(r).dump(2) + "\n")) return false;
  if (!write("corridor.json", CorridorToJson(r).dump(2) + "\n")) return false;
  if (r.has_trajectory) {
    const nlohmann::json trajectory =
        TrajectoryToJson(r.trajectory, r.has_bezier ? &r.bezier : nullptr);
    if (!write("trajectory.json", trajectory.dump(2) + "\n")) return false;
    // At most kMaxCsvRows rows, whatever the duration (absurd limits give absurd durations).
    constexpr double kMaxCsvRows = 1e6;
    const double spacing = std::max(args.csv_spacing, r.trajectory.total_duration() / kMaxCsvRows);
    if (spacing > args.csv_spacing) {
      out << "note: trajectory.csv spacing raised to " << spacing << " s (at most "
          << kMaxCsvRows << " rows)\n";
    }
    std::ostringstream csv;
    WriteTrajectoryCsv(r.trajectory, spacing, csv);
    if (!write("trajectory.csv", csv.str())) return false;
  }
  out << "wrote";
  for (const std::string& name : written) out << " " << (dir / name).string();
  out << "\n";
  return true;
}

}  // namespace

int RunPlanCommand(const PlanArgs& args, std::ostream& out, std::ostream& err) {
  Eigen::Vector2d start, goal;
  std::string error;
  if (!ParsePoint2(args.start, &start, &error)) {
    err << "plan: --start: " << error << "\n";
    return kExitBadInput;
  }
  if (!ParsePoint2(args.goal, &goal, &error)) {
    err << "plan: --goal: " << error << "\n";
    return kExitBadInput;
  }
  if (!(args.csv_spacing > 0.0) || !std::isfinite(args.csv_spacing)) {
    err << "plan: --csv-spacing must be a finite number of seconds > 0, got " << args.csv_spacing
        << "\n";
    return kExitBadInput;
  }
  PipelineConfig config;
  try {
    config = LoadPipelineConfig(args.config);
  } catch (const ConfigError& e) {
    err << "plan: config error: " << e.what() << "\n";
    return kExitBadInput;
  }
  LoadMapOptions map_options;
  map_options.ros.keep_unknown = true;  // the config's map.unknown decides (Prepare)
  const ReadResult<GridMap> loaded = LoadMap(args.map, map_options);
  if (!loaded.ok()) {
    err << "plan: --map: " << loaded.message << "\n";
    return kExitBadInput;
  }
  const Pipeline pipeline(config);
  const PreparedMap prepared = pipeline.Prepare(loaded.value);
  const PlanResult result = pipeline.Plan(prepared, start, goal);
  PrintReport(args, config, prepared, result, out);
  if (!args.out_dir.empty() && !WriteOutputs(args, config, prepared, result, out, err)) {
    return kExitBadInput;
  }
  if (!args.export_qp.empty()) {
    QpProblem problem;
    if (!pipeline.BuildFinalQp(result, &problem, &error)) {
      err << "plan: --export-qp: nothing written: " << error << "\n";
      // Asking for the QP of a formulation that has none is bad input; a plan that failed
      // before its QP is reported as that failure below.
      if (config.formulation.type != FormulationType::kBezierCorridor) return kExitBadInput;
    } else {
      problem.name = "plan " + config.name + " " + args.map + " " + args.start + " -> " + args.goal;
      if (!WriteQpProblemJson(problem, args.export_qp, &error)) {
        err << "plan: --export-qp: " << error << "\n";
        return kExitBadInput;
      }
      out << "wrote " << args.export_qp << " (n = " << problem.num_variables()
          << ", m = " << problem.num_constraints() << ")\n";
    }
  }
  if (result.status == Status::kSuccess) return kExitSuccess;
  err << "plan: stage '" << result.failed_stage << "' failed (" << ToString(result.status)
      << "): " << result.stage(result.failed_stage).message << "\n";
  return result.failed_stage == "input" ? kExitBadInput : kExitFailed;
}

}  // namespace trajlab
