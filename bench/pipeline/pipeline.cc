#include "bench/pipeline/pipeline.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <stdexcept>
#include <utility>

#include "core/deadline.h"
#include "core/inflation.h"
#include "core/overshoot.h"
#include "core/stopwatch.h"
#include "core/turn_metrics.h"
#include "timealloc/time_allocator_registry.h"
#include "frontends/search/line_of_sight.h"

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
                  ? std::string(" is within the robot radius (") + r +
                        ") of an obstacle or the map's edge"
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

// The message of a stage ended by the plan's time limit: the limit, the time spent, and what
// the stage said (`detail`, e.g. where the search stopped).
std::string PlanTimeLimitMessage(const Deadline& deadline, const std::string& detail) {
  char text[160];
  std::snprintf(text, sizeof(text), "plan.time_limit of %.6g s reached after %.6g s",
                deadline.limit_s(), deadline.Elapsed());
  return std::string(text) + (detail.empty() ? "" : ": " + detail);
}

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
  if (stage == "formulation") return c.formulation.type;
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

Pipeline::Pipeline(PipelineConfig config)
    : config_(std::move(config)),
      formulation_(CreateFormulation(config_.formulation)),
      time_optimizer_(CreateTimeOptimizer(config_.timeopt)) {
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
    DistanceFieldOptions field_options;
    field_options.outside_is_blocked = config_.map.outside_is_blocked;
    prepared.field.Compute(prepared.map, field_options);
    prepared.field_time_s = watch.Seconds();
    watch.Restart();
    prepared.inflated = InflateObstacles(prepared.map, prepared.field, config_.robot.radius);
    prepared.inflate_time_s = watch.Seconds();
  }
  prepared.time_s = total.Seconds();
  return prepared;
}

TrajectoryVerificationInput Pipeline::VerificationInputFor(const FormulationInput& input,
                                                           const FormulationTraits& traits,
                                                           const DistanceField* field,
                                                           const FootprintClearance* footprint,
                                                           VerificationTolerances* tolerances) const {
  TrajectoryVerificationInput verification;
  verification.limits = config_.robot.limits;
  verification.field = field;
  verification.footprint = footprint;
  verification.footprint_radius_m = config_.robot.radius;
  verification.start_state = RestState(input.start, traits.boundary_order);
  verification.end_state = RestState(input.goal, traits.boundary_order);
  formulation_->PrepareVerification(input, &verification, tolerances);
  return verification;
}

FormulationInput Pipeline::MakeFormulationInput(const PlanResult& r) const {
  FormulationInput input;
  input.start = r.start;
  input.goal = r.goal;
  input.waypoints = WaypointPolyline(r.simplified, r.start, r.goal);
  input.corridor = r.has_corridor() ? &r.corridor.corridor : nullptr;
  input.limits = config_.robot.limits;
  return input;
}

bool Pipeline::BuildFinalQp(const PlanResult& result, QpProblem* problem,
                            std::string* error) const {
  if (result.qp.solution.backend.empty() || result.durations.empty()) {
    *error = "the plan has no QP solve (it failed at stage '" + result.failed_stage + "')";
    return false;
  }
  // The formulation's last solve: its durations are result.durations (after any retries).
  return formulation_->BuildQp(MakeFormulationInput(result), result.durations, problem, error) ==
         Status::kSuccess;
}

PlanResult Pipeline::Plan(const PreparedMap& prepared, const Eigen::Vector2d& start,
                          const Eigen::Vector2d& goal, PlanWorkspace* workspace) const {
  const Stopwatch total;
  const PipelineConfig& c = config_;
  const Deadline deadline =
      c.plan.has_time_limit() ? Deadline::After(c.plan.time_limit_s) : Deadline();
  // The stage instances of this call: the workspace's (rebuilt when it served another
  // pipeline), or fresh ones.
  PlanWorkspace local;
  PlanWorkspace& w = workspace != nullptr ? *workspace : local;
  if (w.pipeline_id_ != id_) {
    w.search_ = CreatePathSearch(c.search);
    w.simplifier_ = CreatePathSimplifier(c.simplify);
    w.corridor_ = CreateCorridorGenerator(c.corridor);
    w.allocator_ = CreateTimeAllocator(c.timealloc);
    w.solver_ = CreateQpSolver(c.qp);
    w.pipeline_id_ = id_;
  }
  const TrajectoryFormulation& formulation = *formulation_;
  const FormulationTraits traits = formulation.traits();
  PlanResult r;
  r.start = start;
  r.goal = goal;
  r.stages = NotRunStages(c);
  r.timeopt = c.timeopt.type;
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
  // Ends the plan at `stage`, before it starts, when the time limit has passed.
  auto out_of_time = [&](const char* stage) {
    if (!deadline.Expired()) return false;
    log.Record(stage, Status::kTimeLimit,
               PlanTimeLimitMessage(deadline, "the stage did not start"), 0.0);
    r.time_limited = true;
    return true;
  };
  // A stage that ended kTimeLimit because of the plan's deadline (not, e.g., a QP's own
  // qp.time_limit) says so.
  auto attribute = [&](StageRecord& record) {
    if (record.status == Status::kTimeLimit && deadline.Expired()) {
      record.message = PlanTimeLimitMessage(deadline, record.message);
      r.time_limited = true;
    }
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
                               prepared.map.WorldToCell(goal), deadline);
  attribute(log.Record("search", r.search.status, r.search.message, r.search.time_s));
  if (r.search.status != Status::kSuccess) return finish();

  // ---- simplify
  if (out_of_time("simplify")) return finish();
  r.simplified = w.simplifier_->Simplify(inflated, r.search.cells);
  log.Record("simplify", r.simplified.status, r.simplified.message, r.simplified.time_s);
  if (r.simplified.status != Status::kSuccess) return finish();

  // ---- corridor (on the dense path, before simplification: paper Fig. 2)
  if (traits.needs_corridor) {
    if (out_of_time("corridor")) return finish();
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
    }
    log.Record("corridor", status, message, watch.Seconds());
    if (status != Status::kSuccess) return finish();
  }

  // ---- timealloc (on the formulation's segment end points)
  const FormulationInput input = MakeFormulationInput(r);
  r.segment_points = formulation.SegmentPoints(input);
  const QpSolver& solver = *w.solver_;
  QpSettings settings = c.qp.settings;
  settings.deadline = deadline;  // every QP solve of this plan gets at most the time left
  {
    if (out_of_time("timealloc")) return finish();
    TimeAllocator& allocator = *w.allocator_;
    bool costs_cut_short = false;  // a cost evaluation found the time limit passed
    if (allocator.needs_trajectory_cost()) {
      // refine: the cost of a duration vector T is the formulation's optimum reached from T,
      // including any re-solves it makes (the final solve from the chosen T repeats them,
      // deterministically); ρ·(ΣT_used − ΣT) is added so that refine's J = cost + ρ·ΣT is
      // the objective of the trajectory actually produced.
      const double time_weight = allocator.time_weight();
      allocator.set_trajectory_cost(
          [&, time_weight](const std::vector<double>& durations) -> std::optional<double> {
            if (deadline.Expired()) {
              costs_cut_short = true;
              return std::nullopt;
            }
            const FormulationResult result =
                formulation.Optimize(input, durations, solver, settings);
            if (result.status != Status::kSuccess) return std::nullopt;
            double given = 0.0, used = 0.0;
            for (double d : durations) given += d;
            for (double d : result.durations) used += d;
            return result.cost + time_weight * (used - given);
          });
    }
    r.allocation = allocator.Allocate(r.segment_points, c.robot.limits);
    allocator.set_trajectory_cost(nullptr);  // it refers to this call's locals
    if (costs_cut_short && r.allocation.status == Status::kSuccess) {
      // Its search over durations was cut short: the plan ends here.
      r.allocation.status = Status::kTimeLimit;
      r.allocation.message = allocator.name() + " stopped evaluating trajectory costs after " +
                             std::to_string(r.allocation.cost_evaluations) + " evaluations";
    }
    attribute(log.Record("timealloc", r.allocation.status, r.allocation.message,
                         r.allocation.time_s));
    if (r.allocation.status != Status::kSuccess) return finish();
  }

  // ---- formulation + qp
  // The robot disc's obstacles (the blocked squares, the exterior when map.outside blocks),
  // judged by the time optimisers' accept check and by the final verification.
  const FootprintClearance footprint(prepared.map, prepared.field.outside_is_blocked());
  {
    if (out_of_time("formulation")) return finish();
    TimeOptimizationProblem problem;
    problem.formulation = &formulation;
    problem.input = &input;
    problem.solver = &solver;
    problem.settings = settings;
    problem.allocated = r.allocation.durations;
    // An answer is kept only when the exact (hull) part of the final verification passes it:
    // limits, corridor boxes and the footprint on each segment's control-point rectangle
    // (FootprintClearance reads the map, not the distance field, so it is exact here too).
    problem.accept = [&](const FormulationResult& candidate) {
      TrajectoryVerificationOptions exact = c.verification.options;
      exact.sampled = false;
      exact.continuity_order = std::min(exact.continuity_order, traits.continuity_order);
      VerificationTolerances tolerances = c.verification.tolerances;
      const TrajectoryVerificationInput verification =
          VerificationInputFor(input, traits, nullptr, &footprint, &tolerances);
      const TrajectoryVerificationReport report = formulation.Verify(
          candidate.trajectory, candidate.control_points, TrajectoryVerifier(exact), verification);
      return report.status == Status::kSuccess && PassesVerification(report, tolerances, nullptr);
    };
    FormulationResult result = time_optimizer_->Optimize(problem);
    const bool solved = result.solved();
    attribute(log.Record("formulation", solved ? Status::kSuccess : result.status,
                         solved ? std::string() : result.message,
                         std::max(0.0, result.total_time_s - result.solve_time_s)));
    if (solved) attribute(log.Record("qp", result.status, result.message, result.solve_time_s));
    if (result.time_limited) r.time_limited = true;  // (success: a kept verified answer)
    r.qp = std::move(result.qp);
    r.durations = std::move(result.durations);
    r.trajectory = std::move(result.trajectory);
    r.control_points = std::move(result.control_points);
    if (r.has_trajectory()) r.metrics.cost = result.cost;
  }
  r.metrics.cost_order = traits.derivative_order;
  if (!r.has_trajectory()) return finish();

  // ---- verification: judge what the formulation promises, measure everything
  {
    const Stopwatch watch;
    TrajectoryVerificationOptions options = c.verification.options;
    options.continuity_order = std::min(options.continuity_order, traits.continuity_order);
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
    VerificationTolerances tolerances = c.verification.tolerances;
    const TrajectoryVerificationInput verification =
        VerificationInputFor(input, traits, &prepared.field, &footprint, &tolerances);
    r.verification = formulation.Verify(r.trajectory, r.control_points,
                                        TrajectoryVerifier(options), verification);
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
    const AllocationResult reference =
        TimeAllocatorRegistry().Create("trapezoidal")->Allocate(r.segment_points, c.robot.limits);
    if (reference.status == Status::kSuccess) m.reference_duration_s = reference.total_duration;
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
      m.velocity_norm_ratio_exact = v.exact.velocity.norm_ratio();
      m.acceleration_norm_ratio_exact = v.exact.acceleration.norm_ratio();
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
