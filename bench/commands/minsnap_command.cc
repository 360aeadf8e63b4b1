#include "bench/commands/minsnap_command.h"

#include <fstream>
#include <iomanip>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/commands/arg_parsing.h"
#include "bench/commands/exit_codes.h"
#include "core/overshoot.h"
#include "core/polynomial_trajectory.h"
#include "core/status.h"
#include "solvers/formulation/min_snap.h"
#include "solvers/formulation/min_snap_banded.h"
#include "solvers/qp/kkt_solver.h"
#include "solvers/qp/qp_report.h"

namespace trajlab {
namespace {

constexpr int kMaxOrder = 8;

nlohmann::json Rows(const Eigen::MatrixXd& m) {  // one JSON array per matrix row
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    std::vector<double> row(m.cols());
    for (Eigen::Index c = 0; c < m.cols(); ++c) row[c] = m(r, c);
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json Columns(const Eigen::MatrixXd& m) {  // one JSON array per matrix column
  return Rows(m.transpose());
}

}  // namespace

int RunMinsnapCommand(const MinsnapArgs& args, std::ostream& out, std::ostream& err) {
  Eigen::Matrix2Xd waypoints;
  std::vector<double> durations;
  std::string error;
  if (!ParsePointList(args.waypoints, 2, &waypoints, &error)) {
    err << "minsnap: --waypoints: " << error << "\n";
    return kExitBadInput;
  }
  if (!ParseNumberList(args.durations, &durations, &error)) {
    err << "minsnap: --durations: " << error << "\n";
    return kExitBadInput;
  }
  if (durations.size() + 1 != static_cast<std::size_t>(waypoints.cols())) {
    err << "minsnap: " << waypoints.cols() << " waypoints need " << waypoints.cols() - 1
        << " durations (one per segment), got " << durations.size() << "\n";
    return kExitBadInput;
  }
  for (std::size_t j = 0; j < durations.size(); ++j) {
    if (!(durations[j] > 0.0)) {
      err << "minsnap: --durations: duration " << j << " is " << durations[j]
          << " (must be > 0 s)\n";
      return kExitBadInput;
    }
  }
  if (args.order < 1 || args.order > kMaxOrder) {
    err << "minsnap: --order must be in 1.." << kMaxOrder << ", got " << args.order << "\n";
    return kExitBadInput;
  }
  const int degree = args.degree == 0 ? 2 * args.order - 1 : args.degree;
  if (args.solver != "kkt" && args.solver != "banded") {
    err << "minsnap: unknown --solver '" << args.solver << "'; available: kkt, banded\n";
    return kExitBadInput;
  }
  if (args.samples < 2) {
    err << "minsnap: --samples must be >= 2, got " << args.samples << "\n";
    return kExitBadInput;
  }

  MinSnapInput input;
  input.waypoints = waypoints;
  input.durations = Eigen::Map<const Eigen::VectorXd>(durations.data(),
                                                      static_cast<Eigen::Index>(durations.size()));
  input.options.derivative_order = args.order;
  input.options.degree = degree;
  if (!input.IsValid(&error)) {
    err << "minsnap: " << error << "\n";
    return kExitBadInput;
  }

  PolynomialTrajectory trajectory;
  Status status = Status::kSuccess;
  std::string message;
  std::string solver_line;
  if (args.solver == "kkt") {
    const MinSnapSolution solution = SolveMinSnap(input, KktSolver());
    status = solution.status;
    message = solution.message;
    trajectory = solution.trajectory;
    solver_line = "QP: " + BriefReport(solution.qp) + " (" + std::to_string(solution.qp.x.size()) +
                  " variables, " + std::to_string(solution.qp.y.size()) + " equality rows)";
  } else {
    status = SolveMinSnapBanded(input, &trajectory, &message);
    solver_line = "banded solve: " + std::string(ToString(status));
  }
  if (status != Status::kSuccess || trajectory.empty()) {
    err << "minsnap: " << ToString(status) << ": " << message << "\n";
    return kExitFailed;
  }

  const double cost = trajectory.DerivativeEnergy(args.order);
  const double length = trajectory.ArcLength();
  OvershootReport overshoot;
  MeasureOvershoot(trajectory, waypoints, nullptr, OvershootOptions{}, &overshoot, nullptr);
  const ContinuityReport continuity = trajectory.MeasureContinuity(2 * args.order - 2);

  out << std::setprecision(9);
  out << "minsnap: " << trajectory.num_segments() << " segments, order " << args.order
      << ", degree " << degree << ", solver " << args.solver << "\n";
  out << "cost " << cost << " (integral of |p^(" << args.order << ")|^2 dt)\n";
  out << "duration " << trajectory.total_duration() << " s, length " << length
      << " m, max distance from the waypoint polyline " << overshoot.max_polyline_distance
      << " m at t = " << overshoot.max_distance_time << " s\n";
  out << "max relative continuity jump (orders 0.." << 2 * args.order - 2 << ") "
      << continuity.max_relative << "\n";
  out << solver_line << "\n";

  if (!args.json_path.empty()) {
    nlohmann::json json;
    json["command"] = "minsnap";
    json["order"] = args.order;
    json["degree"] = degree;
    json["solver"] = args.solver;
    json["status"] = ToString(status);
    json["cost"] = cost;
    json["total_duration"] = trajectory.total_duration();
    json["arc_length"] = length;
    json["max_polyline_distance"] = overshoot.max_polyline_distance;
    json["max_relative_continuity_jump"] = continuity.max_relative;
    json["waypoints"] = Columns(waypoints);
    json["durations"] = durations;
    json["basis"] =
        "segment j: p(t) = sum_i coefficients[axis][i] * tau^i, tau = (t - start_time) / "
        "duration in [0, 1]; local_time_coefficients use s = t - start_time instead";
    nlohmann::json segments = nlohmann::json::array();
    for (int j = 0; j < trajectory.num_segments(); ++j) {
      segments.push_back({{"start_time", trajectory.start_time(j)},
                          {"duration", trajectory.duration(j)},
                          {"coefficients", Rows(trajectory.coefficients(j))},
                          {"local_time_coefficients", Rows(trajectory.LocalTimeCoefficients(j))}});
    }
    json["segments"] = segments;
    const Eigen::VectorXd times = trajectory.SampleTimes(args.samples);
    json["samples"] = {{"t", std::vector<double>(times.data(), times.data() + times.size())},
                       {"position", Columns(trajectory.Sample(times, 0))},
                       {"velocity", Columns(trajectory.Sample(times, 1))},
                       {"acceleration", Columns(trajectory.Sample(times, 2))}};
    std::ofstream file(args.json_path);
    if (!file) {
      err << "minsnap: cannot write '" << args.json_path << "'\n";
      return kExitBadInput;
    }
    file << json.dump(2) << "\n";
    if (!file) {
      err << "minsnap: writing '" << args.json_path << "' failed\n";
      return kExitBadInput;
    }
    out << "wrote " << args.json_path << "\n";
  }
  return kExitSuccess;
}

}  // namespace trajlab
