#include "core/pipeline/pipeline.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <stdexcept>
#include <utility>

#include "core/inflation.h"
#include "core/overshoot.h"
#include "core/stopwatch.h"
#include "core/turn_metrics.h"
#include "frontends/search/line_of_sight.h"
#include "solvers/formulation/corridor_trajectory_optimizer.h"
#include "solvers/formulation/min_snap.h"

namespace trajlab {
namespace {

std::string FormatPoint(const Eigen::Vector2d& p) {
  char text[96];
  std::snprintf(text, sizeof(text), "(%.6g, %.6g) m", p.x(), p.y());
  return text;
}

// Rest-to-rest boundary state of `point`: column r = p^(r), r = 0..order.
Eigen::MatrixXd RestState(const Eigen::Vector2d& point, int order) {
  Eigen::MatrixXd state = Eigen::MatrixXd::Zero(2, order + 1);
  state.col(0) = point;
  return state;
}

bool IsDense(const std::vector<Cell>& cells) {
  for (std::size_t i = 1; i < cells.size(); ++i) {
    if (std::abs(cells[i].x - cells[i - 1].x) > 1 || std::abs(cells[i].y - cells[i - 1].y) > 1) {
      return false;
    }
  }
  return true;
}

// Start, the inner simplified waypoints, goal: the waypoint polyline of min_snap (eq. 4) and
// the reference of the steep-turn count and the overshoot.
Eigen::Matrix2Xd WaypointPolyline(const SimplifiedPath& simplified, const Eigen::Vector2d& start,
                                  const Eigen::Vector2d& goal) {
  const int inner = std::max(0, static_cast<int>(simplified.waypoints.size()) - 2);
  Eigen::Matrix2Xd points(2, inner + 2);
  points.col(0) = start;
  for (int i = 0; i < inner; ++i) points.col(i + 1) = simplified.waypoints[i + 1];
  points.col(inner + 1) = goal;
  return points;
}

// Checks the query against the prepared map; empty string when it is fine.
std::string CheckQuery(const PreparedMap& prepared, double radius, const Eigen::Vector2d& start,
                       const Eigen::Vector2d& goal) {
  if (prepared.map.empty()) return "the prepared map is empty";
  for (const auto& [name, point] : {std::pair<const char*, const Eigen::Vector2d*>{"start", &start},
                                    std::pair<const char*, const Eigen::Vector2d*>{"goal", &goal}}) {
    const Eigen::Vector2d& p = *point;
    if (!p.allFinite()) return std::string(name) + " " + FormatPoint(p) + " is not a finite point";
    if (!prepared.map.ContainsWorld(p)) {
      const Eigen::Vector2d lo = prepared.map.MinCorner();
      const Eigen::Vector2d hi = prepared.map.MaxCorner();
      char box[160];
      std::snprintf(box, sizeof(box), "[%.6g, %.6g] × [%.6g, %.6g] m", lo.x(), hi.x(), lo.y(),
                    hi.y());
      return std::string(name) + " " + FormatPoint(p) + " lies outside the map " + box;
    }
    const Cell cell = prepared.map.WorldToCell(p);
    if (!prepared.inflated.IsFree(cell)) {
      char r[64];
      std::snprintf(r, sizeof(r), "%.6g m", radius);
      return std::string(name) + " " + FormatPoint(p) + " in " + DescribeCell(prepared.map, cell) +
             (prepared.map.IsFree(cell)
                  ? std::string(" is within the robot radius (") + r + ") of an obstacle"
                  : std::string(" is inside an obstacle"));
    }
  }
  if ((goal - start).norm() < kMinSegmentLength) {
    return "start and goal coincide at " + FormatPoint(start);
  }
  return "";
}

// Records a stage's outcome.
class StageLog {
 public:
  explicit StageLog(PlanResult* result) : result_(result) {}

  StageRecord& Record(const std::string& stage, Status status, std::string message,
                      double time_s) {
    StageRecord& record = Find(stage);
    record.ran = true;
    record.status = status;
    record.message = std::move(message);
    record.time_s = time_s;
    return record;
  }

 private:
  StageRecord& Find(const std::string& stage) {
    for (StageRecord& record : result_->stages) {
      if (record.stage == stage) return record;
    }
    throw std::logic_error("unknown pipeline stage '" + stage + "'");
  }
  PlanResult* result_;
};

double MaxOf(const Eigen::VectorXd& v) { return v.size() ? v.maxCoeff() : 0.0; }

}  // namespace

bool DensifyPath(const GridMap& map, const std::vector<Cell>& vertices, std::vector<Cell>* cells,
                 std::string* message) {
  cells->clear();
  if (vertices.empty()) return true;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    if (!map.InBounds(vertices[i])) {
      if (message) *message = "path vertex " + std::to_string(i) + " lies outside the map";
      return false;
    }
  }
  cells->push_back(vertices.front());
  for (std::size_t i = 1; i < vertices.size(); ++i) {
    const Cell& a = vertices[i - 1];
    const Cell& b = vertices[i];
    // The walk visits every cell of the segment's supercover in order (at a corner
    // crossing: both side cells, then the diagonal cell), so consecutive visited cells are
    // 8-adjacent and no diagonal step cuts a blocked corner.
    const bool free = SupercoverIsFree(a.x, a.y, b.x, b.y, [&](int x, int y) {
      const Cell c{x, y};
      if (c != cells->back()) cells->push_back(c);
      return map.IsFree(c);
    });
    if (!free) {
      if (message) {
        *message = "segment " + std::to_string(i - 1) + " of the path, from " +
                   DescribeCell(map, a) + " to " + DescribeCell(map, b) +
                   ", has no line of sight";
      }
      return false;
    }
  }
  return true;
}

std::string StageType(const PipelineConfig& c, const std::string& stage) {
  if (stage == "search") return c.search.type;
  if (stage == "simplify") return c.simplify.type;
  if (stage == "corridor") return c.corridor.type;
  if (stage == "timealloc") return c.timealloc.type;
  if (stage == "formulation") return ToString(c.formulation.type);
  if (stage == "qp") return c.qp.type;
  return "";
}

std::vector<StageRecord> NotRunStages(const PipelineConfig& config) {
  std::vector<StageRecord> stages;
  for (const std::string& name : StageNames()) {
    StageRecord record;
    record.stage = name;
    record.type = StageType(config, name);
    stages.push_back(record);
  }
  return stages;
}

const StageRecord& PlanResult::stage(const std::string& name) const {
  for (const StageRecord& record : stages) {
    if (record.stage == name) return record;
  }
  throw std::invalid_argument("unknown pipeline stage '" + name + "'");
}

PlanWorkspace::PlanWorkspace() = default;
PlanWorkspace::~PlanWorkspace() = default;

Pipeline::Pipeline(PipelineConfig config) : config_(std::move(config)) {
  static std::atomic<std::uint64_t> next_id{1};
  id_ = next_id.fetch_add(1);
}

Pipeline Pipeline::FromConfig(const ConfigValue& root) {
  return Pipeline(ReadPipelineConfig(root));
}

Pipeline Pipeline::FromFile(const std::string& path) { return Pipeline(LoadPipelineConfig(path)); }

PreparedMap Pipeline::Prepare(const GridMap& map) const {
  const Stopwatch total;
  PreparedMap prepared;
  Stopwatch watch;
  prepared.map = map.ResolveUnknown(config_.map.unknown);
  prepared.resolve_time_s = watch.Seconds();
  if (!prepared.map.empty()) {
    watch.Restart();
    prepared.field.Compute(prepared.map);
    prepared.field_time_s = watch.Seconds();
    watch.Restart();
    prepared.inflated = InflateObstacles(prepared.map, prepared.field, config_.robot.radius);
    prepared.inflate_time_s = watch.Seconds();
  }
  prepared.time_s = total.Seconds();
  return prepared;
}

bool Pipeline::BuildFinalQp(const PlanResult& result, QpProblem* problem,
                            std::string* error) const {
  const PipelineConfig& c = config_;
  if (c.formulation.type != FormulationType::kBezierCorridor) {
    *error = "only the bezier_corridor formulation solves one QP per plan (config '" + c.name +
             "' uses another formulation)";
    return false;
  }
  if (!result.has_corridor || result.qp.solution.backend.empty() || result.durations.empty()) {
    *error = "the plan has no QP solve (it failed at stage '" + result.failed_stage + "')";
    return false;
  }
  // The optimizer's last attempt: its durations are result.durations (after any retries).
  const BezierCorridorInput input =
      MakeBezierCorridorInput(result.corridor.corridor, result.start, result.goal,
                              result.durations, c.robot.limits, c.formulation.bezier.formulation);
  BezierCorridorFormulation formulation;
  return formulation.Build(input, problem, error) == Status::kSuccess;
}

PlanResult Pipeline::Plan(const PreparedMap& prepared, const Eigen::Vector2d& start,
                          const Eigen::Vector2d& goal, PlanWorkspace* workspace) const {
  const Stopwatch total;
  const PipelineConfig& c = config_;
  // The stage instances of this call: the workspace's (rebuilt when it served another
  // pipeline), or fresh ones.
  PlanWorkspace local;
  PlanWorkspace& w = workspace != nullptr ? *workspace : local;
  if (w.pipeline_id_ != id_) {
    w.search_ = CreatePathSearch(c.search);
    w.simplifier_ = CreatePathSimplifier(c.simplify);
    w.corridor_ = CreateCorridorGenerator(c.corridor);
    w.solver_ = CreateQpSolver(c.qp);
    w.pipeline_id_ = id_;
  }
  const bool bezier = c.formulation.type == FormulationType::kBezierCorridor;
  PlanResult r;
  r.start = start;
  r.goal = goal;
  r.stages = NotRunStages(c);
  StageLog log(&r);
  // The overall status is that of the first stage that ran and did not succeed.
  auto finish = [&]() -> PlanResult {
    r.status = Status::kSuccess;
    for (const StageRecord& record : r.stages) {
      if (record.ran && record.status != Status::kSuccess) {
        r.status = record.status;
        r.message = record.stage + ": " + record.message;
        r.failed_stage = record.stage;
        break;
      }
    }
    r.total_time_s = total.Seconds();
    return std::move(r);
  };

  // ---- input
  {
    const std::string problem = CheckQuery(prepared, c.robot.radius, start, goal);
    log.Record("input", problem.empty() ? Status::kSuccess : Status::kInvalidInput, problem, 0.0);
    if (!problem.empty()) return finish();
  }
  const GridMap& inflated = prepared.inflated;

  // ---- search (on the inflated map: the robot is a point there)
  r.search = w.search_->Search(inflated, prepared.map.WorldToCell(start),
                               prepared.map.WorldToCell(goal));
  log.Record("search", r.search.status, r.search.message, r.search.time_s);
  if (r.search.status != Status::kSuccess) return finish();

  // ---- simplify
  r.simplified = w.simplifier_->Simplify(inflated, r.search.cells);
  log.Record("simplify", r.simplified.status, r.simplified.message, r.simplified.time_s);
  if (r.simplified.status != Status::kSuccess) return finish();

  // ---- corridor (on the dense path, before simplification: paper Fig. 2)
  if (c.corridor.enabled()) {
    const Stopwatch watch;
    std::string message;
    Status status = Status::kSuccess;
    if (IsDense(r.search.cells)) {
      r.dense_path = r.search.cells;
    } else if (!DensifyPath(inflated, r.search.cells, &r.dense_path, &message)) {
      status = Status::kInvalidInput;
    }
    if (status == Status::kSuccess) {
      r.corridor = w.corridor_->Generate(inflated, r.dense_path);
      status = r.corridor.status;
      message = r.corridor.message;
      r.corridor_boxes_generated = r.corridor.candidate_boxes;
      r.has_corridor = status == Status::kSuccess;
    }
    log.Record("corridor", status, message, watch.Seconds());
    if (status != Status::kSuccess) return finish();
  }

  // ---- timealloc (on the segment end points)
  r.segment_points = bezier ? r.corridor.corridor.Waypoints(start, goal)
                            : WaypointPolyline(r.simplified, start, goal);
  const QpSolver* solver = w.solver_.get();
  const KinematicLimits& limits = c.robot.limits;
  MinSnapInput min_snap_input;
  min_snap_input.waypoints = r.segment_points;
  min_snap_input.options = c.formulation.min_snap;
  auto to_vector = [](const std::vector<double>& d) {
    return Eigen::VectorXd(
        Eigen::Map<const Eigen::VectorXd>(d.data(), static_cast<Eigen::Index>(d.size())));
  };
  {
    const std::unique_ptr<TimeAllocator> allocator = CreateTimeAllocator(c.timealloc);
    if (allocator->needs_trajectory_cost()) {
      // refine: the cost of a duration vector T is the formulation's optimum reached from T.
      // For bezier_corridor that includes the time-scaling retries (the final solve from the
      // chosen T repeats them, deterministically), and ρ·(ΣT_used − ΣT) is added so that refine's
      // J = cost + ρ·ΣT is the objective of the trajectory actually produced.
      if (bezier) {
        const Corridor& corridor = r.corridor.corridor;
        const double time_weight = c.timealloc.refine.time_weight;
        allocator->set_trajectory_cost(
            [&, time_weight](const std::vector<double>& durations) -> std::optional<double> {
              const CorridorTrajectoryResult result =
                  CorridorTrajectoryOptimizer(*solver, c.qp.settings, c.formulation.bezier)
                      .Optimize(corridor, start, goal, durations, limits);
              if (result.status != Status::kSuccess) return std::nullopt;
              double given = 0.0, used = 0.0;
              for (double d : durations) given += d;
              for (double d : result.durations) used += d;
              return result.cost + time_weight * (used - given);
            });
      } else {
        allocator->set_trajectory_cost(
            [&](const std::vector<double>& durations) -> std::optional<double> {
              MinSnapInput input = min_snap_input;
              input.durations = to_vector(durations);
              const MinSnapSolution solution = SolveMinSnap(input, *solver, c.qp.settings);
              if (solution.status != Status::kSuccess) return std::nullopt;
              return solution.cost;
            });
      }
    }
    r.allocation = allocator->Allocate(r.segment_points, limits);
    log.Record("timealloc", r.allocation.status, r.allocation.message, r.allocation.time_s);
    if (r.allocation.status != Status::kSuccess) return finish();
  }

  // ---- formulation + qp
  const int k = c.formulation.derivative_order();
  if (bezier) {
    const CorridorTrajectoryResult result =
        CorridorTrajectoryOptimizer(*solver, c.qp.settings, c.formulation.bezier)
            .Optimize(r.corridor.corridor, start, goal, r.allocation.durations, limits);
    const bool solved = !result.qp.backend.empty();
    log.Record("formulation", solved ? Status::kSuccess : result.status,
               solved ? std::string() : result.message,
               std::max(0.0, result.total_time_s - result.solve_time_s));
    if (solved) log.Record("qp", result.status, result.message, result.solve_time_s);
    r.qp.solution = result.qp;
    r.qp.variables = result.num_variables;
    r.qp.constraints = result.num_constraints;
    r.qp.tries = result.tries;
    r.qp.time_scale = result.time_scale;
    r.qp.lengthened_segments = result.lengthened_segments;
    r.qp.infeasibility = result.infeasibility;
    r.qp.tightest = result.tightest;
    r.durations = result.durations;
    if (!result.trajectory.empty()) {
      r.has_trajectory = r.has_bezier = true;
      r.bezier = result.trajectory;
      r.trajectory = result.polynomial;
      r.metrics.cost = result.cost;
    }
  } else {
    min_snap_input.durations = to_vector(r.allocation.durations);
    const MinSnapSolution solution = SolveMinSnap(min_snap_input, *solver, c.qp.settings);
    const bool solved = !solution.qp.backend.empty();
    log.Record("formulation", solved ? Status::kSuccess : solution.status,
               solved ? std::string() : solution.message,
               std::max(0.0, solution.total_time_s - solution.qp.solve_time_s));
    if (solved) log.Record("qp", solution.status, solution.message, solution.qp.solve_time_s);
    r.qp.solution = solution.qp;
    if (solved) {
      r.qp.variables = min_snap_input.num_segments() * min_snap_input.dimension() *
                       (min_snap_input.options.degree + 1);
      r.qp.constraints = min_snap_input.dimension() *
                         BuildMinSnapRows(min_snap_input.durations, min_snap_input.options)
                             .num_rows();
    }
    r.durations = r.allocation.durations;
    if (!solution.trajectory.empty()) {
      r.has_trajectory = true;
      r.trajectory = solution.trajectory;
      r.metrics.cost = solution.cost;
    }
  }
  r.metrics.cost_order = k;
  if (!r.has_trajectory) return finish();

  // ---- verification: judge what the formulation promises, measure everything
  {
    const Stopwatch watch;
    TrajectoryVerificationOptions options = c.verification.options;
    options.continuity_order = std::min(options.continuity_order,
                                        c.formulation.continuity_order());
    std::string note;
    const double duration = r.trajectory.total_duration();
    if (options.sampled && duration > options.sample_spacing_s * c.verification.max_samples) {
      options.sample_spacing_s = duration / c.verification.max_samples;
      char text[160];
      std::snprintf(text, sizeof(text),
                    "sample spacing raised to %.6g s to stay within max_samples = %d",
                    options.sample_spacing_s, c.verification.max_samples);
      note = text;
    }
    const int b = c.formulation.boundary_order();
    TrajectoryVerificationInput input;
    input.limits = limits;
    input.field = &prepared.field;
    input.start_state = RestState(start, b);
    input.end_state = RestState(goal, b);
    VerificationTolerances tolerances = c.verification.tolerances;
    const TrajectoryVerifier verifier(options);
    if (bezier) {
      for (const Eigen::AlignedBox2d& box : r.corridor.corridor.boxes) {
        input.boxes.push_back(AxisAlignedBox{box.min(), box.max()});
      }
      const BezierCorridorOptions& f = c.formulation.bezier.formulation;
      if (!(f.limit_velocity && f.limit_acceleration)) tolerances.limit_relative = INFINITY;
      r.verification = verifier.Verify(r.bezier, input);
    } else {
      // min_snap promises neither limits nor clearance (the paper's point, §2.3): they are
      // measured, not judged.
      tolerances.limit_relative = INFINITY;
      tolerances.min_clearance_m = -INFINITY;
      r.verification = verifier.Verify(r.trajectory, input);
    }
    r.verified = true;
    r.verification_passed = PassesVerification(r.verification, tolerances,
                                               &r.verification_failure);
    Status status = Status::kSuccess;
    std::string message = note;
    if (r.verification.status != Status::kSuccess) {
      status = r.verification.status;
      message = r.verification.message;
    } else if (!r.verification_passed) {
      status = Status::kApproximate;
      message = r.verification_failure + (note.empty() ? "" : " (" + note + ")");
    }
    log.Record("verification", status, message, watch.Seconds());
  }

  // ---- metrics
  {
    const Stopwatch watch;
    PlanMetrics& m = r.metrics;
    const PolynomialTrajectory& t = r.trajectory;
    m.snap_energy = t.DerivativeEnergy(4);
    m.jerk_energy = t.DerivativeEnergy(3);
    m.duration_s = t.total_duration();
    m.length_m = t.ArcLength();
    m.path_length_m = r.search.length;
    m.simplified_length_m = r.simplified.length;
    m.segments = t.num_segments();
    const Eigen::Matrix2Xd polyline = WaypointPolyline(r.simplified, start, goal);
    m.steep_turns = CountSteepTurns(polyline, c.metrics.turns);
    TurnOptions turns = c.metrics.turns;
    turns.sample_spacing = std::max(turns.sample_spacing,
                                    m.duration_s / c.verification.max_samples);
    m.smooth_turns = CountSmoothTurns(t, turns);
    OvershootReport overshoot;
    std::string message;
    const Status status =
        MeasureOvershoot(t, polyline, {}, c.metrics.overshoot, &overshoot, &message);
    if (status == Status::kSuccess) m.overshoot_m = overshoot.max_polyline_distance;
    const TrajectoryVerificationReport& v = r.verification;
    if (v.status == Status::kSuccess) {
      if (v.has_boxes) m.corridor_violation_m = v.exact.corridor_violation_m;
      m.velocity_axis_ratio_exact = v.exact.velocity.axis_ratio();
      m.acceleration_axis_ratio_exact = v.exact.acceleration.axis_ratio();
      if (v.sampled.samples > 0) {
        if (v.has_boxes) m.corridor_distance_m = v.sampled.corridor_distance_own_m;
        if (v.has_field) m.min_clearance_m = v.sampled.min_clearance_m;
        m.velocity_axis_ratio = v.sampled.velocity.axis_ratio();
        m.velocity_norm_ratio = v.sampled.velocity.norm_ratio();
        m.acceleration_axis_ratio = v.sampled.acceleration.axis_ratio();
        m.acceleration_norm_ratio = v.sampled.acceleration.norm_ratio();
      }
      m.continuity_jumps = v.max_jump;
      m.continuity_max_jump = MaxOf(v.max_jump);
      m.boundary_error = std::max(MaxOf(v.start_error), MaxOf(v.end_error));
    }
    log.Record("metrics", status, message, watch.Seconds());
  }
  return finish();
}

}  // namespace trajlab
