#include "bench/pipeline/plan_json.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <vector>

namespace trajlab {
namespace {

using nlohmann::json;

// A measured number, or null when it was not measured (NaN) or is unbounded (±∞): JSON has
// no NaN, and a stored NaN would compare unequal to itself in readers.
json Num(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

json Point(const Eigen::Vector2d& p) { return json::array({p.x(), p.y()}); }

json Vector(const Eigen::VectorXd& v) {
  json out = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(Num(v[i]));
  return out;
}

json Cells(const std::vector<Cell>& cells) {
  json out = json::array();
  for (const Cell& c : cells) out.push_back(json::array({c.x, c.y}));
  return out;
}

json Points(const std::vector<Eigen::Vector2d>& points) {
  json out = json::array();
  for (const Eigen::Vector2d& p : points) out.push_back(Point(p));
  return out;
}

json Columns(const Eigen::Matrix2Xd& points) {
  json out = json::array();
  for (Eigen::Index j = 0; j < points.cols(); ++j) out.push_back(Point(points.col(j)));
  return out;
}

// Rows of a D×(n+1) matrix, keyed x, y, z (then axis3, ...).
json AxisRows(const Eigen::MatrixXd& m) {
  static const char* const kAxes[] = {"x", "y", "z"};
  json out = json::object();
  for (Eigen::Index d = 0; d < m.rows(); ++d) {
    const std::string key = d < 3 ? kAxes[d] : "axis" + std::to_string(d);
    out[key] = Vector(m.row(d).transpose());
  }
  return out;
}

json LimitJson(const LimitCheck& check) {
  return {{"judged", LimitNormName(check.norm)},
          {"axis_ratio", Num(check.axis_ratio())},
          {"norm_ratio", Num(check.norm_ratio())},
          {"max_axis", Num(check.max_axis)},
          {"max_norm", Num(check.max_norm)}};
}

void Flatten(const json& value, const std::string& prefix, json* out) {
  if (value.is_object()) {
    for (auto it = value.begin(); it != value.end(); ++it) {
      Flatten(it.value(), prefix.empty() ? it.key() : prefix + "." + it.key(), out);
    }
  } else {
    (*out)[prefix] = value;
  }
}

}  // namespace

nlohmann::json PlanResultToJson(const PlanResult& r) {
  json j;
  j["status"] = ToString(r.status);
  j["message"] = r.message;
  j["failed_stage"] = r.failed_stage;
  j["time_limited"] = r.time_limited;
  j["timeopt"] = {{"type", r.timeopt}};
  j["total_time_s"] = r.total_time_s;
  j["start"] = Point(r.start);
  j["goal"] = Point(r.goal);

  json stages = json::object();
  for (const StageRecord& s : r.stages) {
    stages[s.stage] = {{"type", s.type},
                       {"ran", s.ran},
                       {"status", s.ran ? ToString(s.status) : "not_run"},
                       {"message", s.message},
                       {"time_s", s.time_s}};
  }
  j["stages"] = stages;

  j["search"] = {{"cells", r.search.cells.size()},
                 {"length_m", r.search.length},
                 {"expansions", r.search.expansions}};
  j["simplify"] = {{"waypoints", r.simplified.waypoints.size()},
                   {"length_m", r.simplified.length}};
  j["corridor"] = {{"boxes", r.has_corridor() ? r.corridor.corridor.size() : 0},
                   {"boxes_generated", r.corridor_boxes_generated}};
  double allocated = 0.0;
  for (double d : r.allocation.durations) allocated += d;
  j["timealloc"] = {{"segments", r.allocation.durations.size()},
                    {"total_duration_s", allocated},
                    {"cost_evaluations", r.allocation.cost_evaluations}};

  const QpSolution& qp = r.qp.solution;
  json tightest = json::array();
  for (const TightConstraint& t : r.qp.tightest) {
    tightest.push_back({{"row", t.row},
                        {"description", t.description},
                        {"weight", t.weight},
                        {"violation", t.violation}});
  }
  const bool solved = !qp.backend.empty();
  j["qp"] = {{"backend", qp.backend},
             {"status", solved ? ToString(qp.status) : "not_run"},
             {"message", qp.message},
             {"iterations", qp.iterations},
             {"variables", r.qp.variables},
             {"constraints", r.qp.constraints},
             {"objective", Num(solved ? qp.objective : PlanMetrics::kNaN)},
             {"primal_residual", Num(solved ? qp.residuals.primal : PlanMetrics::kNaN)},
             {"dual_residual", Num(solved ? qp.residuals.dual : PlanMetrics::kNaN)},
             {"duality_gap", Num(solved ? qp.residuals.gap : PlanMetrics::kNaN)},
             {"solve_time_s", qp.solve_time_s},
             {"tries", r.qp.tries},
             {"time_scale", r.qp.time_scale},
             {"lengthened_segments", r.qp.lengthened_segments},
             {"infeasibility", r.qp.infeasibility},
             {"tightest", tightest}};

  const TrajectoryVerificationReport& v = r.verification;
  json verification = {{"ran", r.verified},
                       {"status", r.verified ? ToString(v.status) : "not_run"},
                       {"message", v.message},
                       {"passed", r.verification_passed},
                       {"failure", r.verification_failure}};
  if (r.verified && v.status == Status::kSuccess) {
    verification["exact_corridor_violation_m"] =
        Num(v.has_boxes ? v.exact.corridor_violation_m : PlanMetrics::kNaN);
    verification["exact_corridor_worst_segment"] = v.exact.corridor_worst_segment;
    verification["exact_velocity"] = LimitJson(v.exact.velocity);
    verification["exact_acceleration"] = LimitJson(v.exact.acceleration);
    verification["sampled_samples"] = v.sampled.samples;
    verification["sampled_spacing_s"] = v.sampled.spacing_s;
    verification["sampled_velocity"] = LimitJson(v.sampled.velocity);
    verification["sampled_acceleration"] = LimitJson(v.sampled.acceleration);
    verification["sampled_corridor_distance_own_m"] =
        Num(v.has_boxes ? v.sampled.corridor_distance_own_m : PlanMetrics::kNaN);
    verification["sampled_corridor_distance_union_m"] =
        Num(v.has_boxes ? v.sampled.corridor_distance_union_m : PlanMetrics::kNaN);
    const bool clearance = v.has_field && v.sampled.samples > 0;
    verification["sampled_min_clearance_m"] =
        Num(clearance ? v.sampled.min_clearance_m : PlanMetrics::kNaN);
    verification["sampled_min_clearance_time_s"] =
        Num(clearance ? v.sampled.min_clearance_time_s : PlanMetrics::kNaN);
    verification["exact_footprint_clearance_m"] =
        Num(v.has_footprint ? v.exact.footprint_clearance_m : PlanMetrics::kNaN);
    verification["sampled_footprint_clearance_m"] =
        Num(v.has_footprint && v.sampled.samples > 0 ? v.sampled.footprint_clearance_m
                                                     : PlanMetrics::kNaN);
    verification["continuity_max_jump"] = Vector(v.max_jump);
    verification["continuity_max_relative"] = v.continuity.max_relative;
    verification["start_error"] = Vector(v.start_error);
    verification["end_error"] = Vector(v.end_error);
  }
  j["verification"] = verification;

  const PlanMetrics& m = r.metrics;
  j["metrics"] = {{"cost", Num(m.cost)},
                  {"cost_order", m.cost_order},
                  {"snap_energy", Num(m.snap_energy)},
                  {"jerk_energy", Num(m.jerk_energy)},
                  {"duration_s", Num(m.duration_s)},
                  {"reference_duration_s", Num(m.reference_duration_s)},
                  {"length_m", Num(m.length_m)},
                  {"path_length_m", Num(m.path_length_m)},
                  {"simplified_length_m", Num(m.simplified_length_m)},
                  {"segments", m.segments},
                  {"steep_turns", m.steep_turns},
                  {"smooth_turns", m.smooth_turns},
                  {"overshoot_m", Num(m.overshoot_m)},
                  {"min_clearance_m", Num(m.min_clearance_m)},
                  {"corridor_violation_m", Num(m.corridor_violation_m)},
                  {"corridor_distance_m", Num(m.corridor_distance_m)},
                  {"velocity_axis_ratio", Num(m.velocity_axis_ratio)},
                  {"velocity_norm_ratio", Num(m.velocity_norm_ratio)},
                  {"acceleration_axis_ratio", Num(m.acceleration_axis_ratio)},
                  {"acceleration_norm_ratio", Num(m.acceleration_norm_ratio)},
                  {"velocity_axis_ratio_exact", Num(m.velocity_axis_ratio_exact)},
                  {"acceleration_axis_ratio_exact", Num(m.acceleration_axis_ratio_exact)},
                  {"velocity_norm_ratio_exact", Num(m.velocity_norm_ratio_exact)},
                  {"acceleration_norm_ratio_exact", Num(m.acceleration_norm_ratio_exact)},
                  {"continuity_jumps", Vector(m.continuity_jumps)},
                  {"continuity_max_jump", Num(m.continuity_max_jump)},
                  {"boundary_error", Num(m.boundary_error)}};
  return j;
}

nlohmann::json FlattenJson(const nlohmann::json& nested) {
  json out = json::object();
  Flatten(nested, "", &out);
  return out;
}

nlohmann::json TrajectoryToJson(const PolynomialTrajectory& trajectory,
                                const BezierTrajectory* bezier) {
  json j;
  j["dimension"] = trajectory.dimension();
  j["num_segments"] = trajectory.num_segments();
  j["total_duration_s"] = trajectory.total_duration();
  j["time_basis"] = "tau = (t - start_time_s) / duration_s in [0, 1]; p = sum_i a_i tau^i";
  json segments = json::array();
  for (int s = 0; s < trajectory.num_segments(); ++s) {
    json segment = {{"index", s},
                    {"start_time_s", trajectory.start_time(s)},
                    {"duration_s", trajectory.duration(s)},
                    {"degree", trajectory.degree(s)},
                    {"coefficients", AxisRows(trajectory.coefficients(s))}};
    if (bezier != nullptr && s < bezier->num_segments()) {
      segment["control_points"] = AxisRows(bezier->segment(s).control_points());
    }
    segments.push_back(segment);
  }
  j["segments"] = segments;
  return j;
}

bool WriteTrajectoryCsv(const PolynomialTrajectory& trajectory, double spacing_s,
                        std::ostream& out) {
  if (trajectory.empty() || trajectory.dimension() != 2 || !(spacing_s > 0.0) ||
      !std::isfinite(spacing_s)) {
    return false;
  }
  const double total = trajectory.total_duration();
  // Equal steps of at most spacing_s so that the final time is a sample too.
  const long long steps = std::max(1LL, static_cast<long long>(std::ceil(total / spacing_s - 1e-9)));
  Eigen::Vector2d p, v, a;
  out << "t,x,y,vx,vy,ax,ay\n" << std::setprecision(10);
  for (long long i = 0; i <= steps; ++i) {
    const double t = i == steps ? total : static_cast<double>(i) * spacing_s;
    trajectory.Evaluate(t, 0, p);
    trajectory.Evaluate(t, 1, v);
    trajectory.Evaluate(t, 2, a);
    out << t << ',' << p.x() << ',' << p.y() << ',' << v.x() << ',' << v.y() << ',' << a.x()
        << ',' << a.y() << '\n';
  }
  return static_cast<bool>(out);
}

nlohmann::json PathToJson(const PlanResult& r) {
  json j;
  j["start"] = Point(r.start);
  j["goal"] = Point(r.goal);
  j["search"] = {{"type", r.stage("search").type},
                 {"cells", Cells(r.search.cells)},
                 {"waypoints", Points(r.search.waypoints)},
                 {"length_m", r.search.length}};
  j["dense_path"] = Cells(r.dense_path);
  j["simplified"] = {{"type", r.stage("simplify").type},
                     {"cells", Cells(r.simplified.cells)},
                     {"waypoints", Points(r.simplified.waypoints)},
                     {"length_m", r.simplified.length}};
  j["segment_points"] = Columns(r.segment_points);
  return j;
}

nlohmann::json CorridorToJson(const PlanResult& r) {
  json j;
  j["type"] = r.stage("corridor").type;
  json boxes = json::array();
  if (r.has_corridor()) {
    const Corridor& c = r.corridor.corridor;
    for (int b = 0; b < c.size(); ++b) {
      const CellBox& cells = c.cell_boxes[b];
      boxes.push_back({{"min", Point(c.boxes[b].min())},
                       {"max", Point(c.boxes[b].max())},
                       {"cells", {cells.min_x, cells.min_y, cells.max_x, cells.max_y}}});
    }
    j["waypoints"] = Columns(c.Waypoints(r.start, r.goal));
  } else {
    j["waypoints"] = json::array();
  }
  j["boxes"] = boxes;
  j["boxes_generated"] = r.corridor_boxes_generated;
  return j;
}

}  // namespace trajlab
