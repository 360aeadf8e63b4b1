// The paper's planner as one configurable pipeline (Fig. 1; docs/pipeline.md):
//
//   Prepare(map):  unknown policy → inflation by the robot radius → distance field of the
//                  (resolved) ORIGINAL map, for clearance;
//   Plan(start, goal):
//     input        start and goal inside the map and free on the inflated map;
//     search       on the inflated map (dense cells; theta_star gives vertices);
//     simplify     the search cells → sparse waypoints (paper §2.2);
//     corridor     on the dense path (theta_star's vertices are first densified into an
//                  8-adjacent cell chain along their line-of-sight segments), when the
//                  formulation needs one (FormulationTraits::needs_corridor);
//     timealloc    on the formulation's segment end points (TrajectoryFormulation::
//                  SegmentPoints: min_snap → start, the inner simplified waypoints, goal;
//                  bezier_corridor → start, junction centres, goal);
//     formulation  + qp: TrajectoryFormulation::Optimize with the configured backend
//                  (min_snap §2.2; bezier_corridor §2.3 with its time_scaling_retry);
//     verification TrajectoryVerifier, judging what the formulation promises
//                  (PrepareVerification: boxes, limits), clearance on the original map's
//                  distance field, continuity, rest-to-rest boundary;
//     metrics      costs, length, turns, overshoot, clearance, limit ratios (docs/metrics.md).
//
// Failures are statuses, never exceptions: the result names the first stage that did not
// succeed and carries its message; every stage that ran keeps its output.
//
// Time limit (plan.time_limit, docs/reliability.md): the plan keeps a Deadline from the start
// of Plan(). It is checked before search, simplify, corridor, timealloc and formulation (an
// expired one ends the plan there with status time_limit), inside the path search, and by
// the time optimiser before each QP solve (each solve gets the time remaining as its QP time
// limit; refine's cost evaluations too). A time optimiser stopped with a verified answer
// returns it: the plan goes on and may succeed, with PlanResult::time_limited set and the qp
// stage's message saying so. Verification and metrics, bounded by verification.max_samples,
// always run on a trajectory that was produced. A stage that ends
// with a trajectory that is only approximate (a QP within its iteration limit, residuals
// above tolerance) still lets verification and metrics run, so a failing row still shows
// what was produced.
//
// Thread safety: Plan() is const and, without a PlanWorkspace, creates its own stage
// instances on every call (path searches keep scratch buffers; refine's cost callback is per
// call), so one Pipeline and one PreparedMap may serve any number of threads at once. A
// PlanWorkspace (one per thread) keeps the instances between calls for speed. Whether the QP
// backend itself may run concurrently is its QpCapabilities::thread_safe (the sweep runner's
// business).
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/bezier_trajectory.h"
#include "core/cell.h"
#include "core/config/config_value.h"
#include "core/corridor.h"
#include "core/distance_field.h"
#include "core/grid_map.h"
#include "bench/pipeline/pipeline_config.h"
#include "core/polynomial_trajectory.h"
#include "core/status.h"
#include "core/trajectory_verification.h"
#include "frontends/corridor/corridor_generator.h"
#include "frontends/search/path_search.h"
#include "frontends/search/path_simplifier.h"
#include "solvers/formulation/trajectory_formulation.h"
#include "solvers/qp/qp_solver.h"
#include "timealloc/time_allocator.h"

namespace trajlab {

// A map made ready for planning once, then shared by every query on it.
struct PreparedMap {
  GridMap map;          // the input with unknown cells resolved by map.unknown
  GridMap inflated;     // `map` inflated by robot.radius: what search and corridor use
  DistanceField field;  // of `map` (not inflated): clearance of the final trajectory
  double resolve_time_s = 0.0;
  double field_time_s = 0.0;
  double inflate_time_s = 0.0;
  double time_s = 0.0;  // the whole Prepare() call
};

// One stage of one Plan() call. Every stage of kStageNames has a record, in that order.
struct StageRecord {
  std::string stage;    // "input", "search", ... (kStageNames)
  std::string type;     // the configured type ("astar", "admm", ...; "" for input/metrics)
  bool ran = false;     // false: skipped (an earlier stage failed, or corridor type none)
  Status status = Status::kSuccess;  // meaningful when ran
  std::string message;  // why, when not success (or a note, e.g. time-scaling retries)
  double time_s = 0.0;  // wall time of the stage (formulation: build + recovery; qp: solves)
};

inline const std::vector<std::string>& StageNames() {
  static const std::vector<std::string> names = {"input",    "search",      "simplify",
                                                 "corridor", "timealloc",   "formulation",
                                                 "qp",       "verification", "metrics"};
  return names;
}

// The configured type of a stage of StageNames() ("astar", "admm", ...; "" for input,
// verification and metrics): what StageRecord::type holds, also for runs that never planned.
std::string StageType(const PipelineConfig& config, const std::string& stage);
// One not-run record per StageNames() entry with its configured type: what Plan() starts
// from, and the stages of a row for a run that never planned (the sweep runner).
std::vector<StageRecord> NotRunStages(const PipelineConfig& config);

// The figures of one run (docs/metrics.md). NaN (null in JSON) when not measured.
struct PlanMetrics {
  // Cost.
  double cost = kNaN;         // Σ∫‖p⁽ᵏ⁾‖²dt for the formulation's k (m²/s^(2k−1))
  int cost_order = 0;         // k
  double snap_energy = kNaN;  // ∫‖p⁽⁴⁾‖² dt, m²/s⁷
  double jerk_energy = kNaN;  // ∫‖p⁽³⁾‖² dt, m²/s⁵
  double duration_s = kNaN;   // total duration of the trajectory
  double length_m = kNaN;     // arc length ∫‖ṗ‖ dt of the trajectory
  double path_length_m = kNaN;        // the search path's length
  double simplified_length_m = kNaN;  // the simplified polyline's length
  int segments = 0;           // trajectory segments
  // Paper §3 smoothness figures (core/turn_metrics.h).
  int steep_turns = -1;       // of the simplified path polyline (start … goal)
  int smooth_turns = -1;      // of the trajectory
  // Overshoot: largest distance of the trajectory from the waypoint polyline (start,
  // simplified waypoints, goal), m (core/overshoot.h).
  double overshoot_m = kNaN;
  // Verification figures (core/trajectory_verification.h).
  double min_clearance_m = kNaN;          // sampled, on the original map (< 0: collision)
  double corridor_violation_m = kNaN;     // exact, control points outside their box
  double corridor_distance_m = kNaN;      // sampled, outside the segment's own box
  double velocity_axis_ratio = kNaN;      // sampled max |v_d| / v_max (per axis)
  double velocity_norm_ratio = kNaN;      // sampled max ‖v‖ / v_max (Euclidean; ≤ √2 with
                                          // per-axis limits, ≤ 1 with euclidean ones)
  double acceleration_axis_ratio = kNaN;  // sampled max |a_d| / a_max
  double acceleration_norm_ratio = kNaN;  // sampled max ‖a‖ / a_max
  double velocity_axis_ratio_exact = kNaN;      // hodograph control points (upper bound)
  double acceleration_axis_ratio_exact = kNaN;
  double velocity_norm_ratio_exact = kNaN;      // max ‖hodograph control point‖ / v_max: an
  double acceleration_norm_ratio_exact = kNaN;  // upper bound of the sampled norm ratio (what
                                                // robot.limits: euclidean keeps ≤ 1)
  Eigen::VectorXd continuity_jumps;  // per order 0..c: max jump at a joint (real time)
  double continuity_max_jump = kNaN;  // max of continuity_jumps
  double boundary_error = kNaN;       // max start/goal state error (all checked orders)
  // The paper's trapezoidal allocation of the same segment points at the robot's limits (not
  // scaled by timealloc.factor), s: the reference every variant's duration is measured against.
  double reference_duration_s = kNaN;

  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
};

struct PlanResult {
  Status status = Status::kSolverError;
  std::string message;       // the failing stage's message ("" on success)
  std::string failed_stage;  // "" on success
  std::vector<StageRecord> stages;  // one per StageNames(), in order
  const StageRecord& stage(const std::string& name) const;  // throws for an unknown name
  // The configured time optimiser (timeopt.type): it runs inside the formulation stage, so
  // the stage records do not name it.
  std::string timeopt;

  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  SearchResult search;
  std::vector<Cell> dense_path;    // the corridor's input (theta_star: densified)
  SimplifiedPath simplified;
  CorridorResult corridor;         // the corridor the formulation used (status not run
                                   // = kSolverError with no boxes when it needs none)
  int corridor_boxes_generated = 0;  // candidate boxes grown before the chain was selected
  Eigen::Matrix2Xd segment_points;   // time allocation's input (segment end points)
  AllocationResult allocation;
  std::vector<double> durations;   // s, the durations of the final trajectory
  FormulationQpRecord qp;          // what the QP stage did (the last solve after retries)
  PolynomialTrajectory trajectory;  // τ-monomial form (every formulation); empty = none
  BezierTrajectory control_points;  // the Bernstein form, for formulations that optimise it
                                    // (bezier_corridor); empty otherwise
  bool verified = false;            // verification ran
  TrajectoryVerificationReport verification;
  bool verification_passed = false;
  std::string verification_failure;  // PassesVerification's reason when not passed
  // plan.time_limit cut a stage short: the status is time_limit, or (a time optimiser that
  // kept its best verified answer) the plan went on with a valid, only slower, trajectory.
  bool time_limited = false;
  PlanMetrics metrics;
  double total_time_s = 0.0;

  bool has_corridor() const { return corridor.status == Status::kSuccess; }
  bool has_trajectory() const { return !trajectory.empty(); }
};

class Pipeline;

// Stage instances kept between Plan() calls on ONE thread, so that repeated queries reuse
// the path search's scratch buffers (node table, open list, padded map copy: allocating
// them costs more than a whole A* query on a large map) and the QP backend object. Bound to
// the Pipeline that used it last: passing it to another Pipeline rebuilds the instances.
// Not thread-safe: one workspace per thread.
class PlanWorkspace {
 public:
  PlanWorkspace();
  ~PlanWorkspace();
  PlanWorkspace(const PlanWorkspace&) = delete;
  PlanWorkspace& operator=(const PlanWorkspace&) = delete;

 private:
  friend class Pipeline;
  std::uint64_t pipeline_id_ = 0;  // 0: empty
  std::unique_ptr<PathSearch> search_;
  std::unique_ptr<PathSimplifier> simplifier_;
  std::unique_ptr<CorridorGenerator> corridor_;
  std::unique_ptr<TimeAllocator> allocator_;
  std::unique_ptr<QpSolver> solver_;
};

class Pipeline {
 public:
  explicit Pipeline(PipelineConfig config);
  // Parse + validate (throws ConfigError before anything runs).
  static Pipeline FromConfig(const ConfigValue& root);
  static Pipeline FromFile(const std::string& path);

  const PipelineConfig& config() const { return config_; }
  // The configured formulation (immutable; shared by copies and threads).
  const TrajectoryFormulation& formulation() const { return *formulation_; }

  // Resolve unknowns, inflate, distance field. A map that GridMap itself accepted cannot fail.
  PreparedMap Prepare(const GridMap& map) const;

  // One query, start and goal in world metres. Never throws for a planning failure.
  // Without a workspace every stage instance is created for this call (safe from any number
  // of threads); with one, the instances in it are reused (the results are the same).
  PlanResult Plan(const PreparedMap& prepared, const Eigen::Vector2d& start,
                  const Eigen::Vector2d& goal, PlanWorkspace* workspace = nullptr) const;

  // The QP of the plan's final solve, rebuilt from `result` (its corridor, start, goal and
  // final durations) with this configuration's limits and formulation options: the same
  // problem the backend was given, so it can be exported (solvers/qp/qp_json.h) and studied
  // or solved elsewhere. False with a message when `result` has no final QP solve (a stage
  // before the QP failed).
  bool BuildFinalQp(const PlanResult& result, QpProblem* problem, std::string* error) const;

 private:
  // The formulation's view of a query: what Optimize(), SegmentPoints() and the
  // verification read.
  FormulationInput MakeFormulationInput(const PlanResult& result) const;
  // What verification checks a trajectory of `input` against (rest-to-rest boundary states,
  // the robot's limits, the clearance `field` or none, the robot disc's `footprint` of radius
  // robot.radius or none) and, through the formulation, which tolerances it judges.
  TrajectoryVerificationInput VerificationInputFor(const FormulationInput& input,
                                                   const FormulationTraits& traits,
                                                   const DistanceField* field,
                                                   const FootprintClearance* footprint,
                                                   VerificationTolerances* tolerances) const;

  PipelineConfig config_;
  std::shared_ptr<const TrajectoryFormulation> formulation_;
  std::shared_ptr<const TimeOptimizer> time_optimizer_;
  std::uint64_t id_;  // identifies this configuration to a PlanWorkspace (copies share it)
};

// The 8-adjacent cell chain along the line-of-sight segments between consecutive `vertices`
// (their supercover; at an exact corner crossing both side cells are included, so no step
// cuts a corner). Returns false with a message naming the segment when a segment is blocked
// on `map` or a vertex is outside it.
bool DensifyPath(const GridMap& map, const std::vector<Cell>& vertices, std::vector<Cell>* cells,
                 std::string* message);

}  // namespace trajlab
