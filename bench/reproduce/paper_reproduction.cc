#include "bench/reproduce/paper_reproduction.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/stopwatch.h"
#include "core/turn_metrics.h"

namespace trajlab {
namespace {

std::string Fixed(double value, int digits = 3) {
  if (!std::isfinite(value)) return "n/a";
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", digits, value);
  return text;
}

std::string Sci(double value) {
  if (!std::isfinite(value)) return "n/a";
  char text[64];
  std::snprintf(text, sizeof(text), "%.1e", value);
  return text;
}

double DistanceOutsideUnion(const std::vector<Eigen::AlignedBox2d>& boxes,
                            const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::AlignedBox2d& box : boxes) {
    best = std::min(best, box.exteriorDistance(p));
    if (best == 0.0) break;
  }
  return best;
}

// Appends sample i to the open interval of `intervals` (or opens one) when `active`; the worst
// value is the smallest (clearance, `minimise`) or largest (exit distance).
void Track(bool active, bool was_active, double t, double value, const Eigen::Vector2d& p,
           bool minimise, std::vector<TimeInterval>* intervals) {
  if (!active) return;
  if (!was_active) intervals->push_back({t, t, value, p});
  TimeInterval& last = intervals->back();
  last.end_s = t;
  if (minimise ? value < last.worst : value > last.worst) {
    last.worst = value;
    last.worst_point = p;
  }
}

bool Produced(const PlanResult& r) { return r.has_trajectory(); }

}  // namespace

Excursion MeasureExcursion(const PolynomialTrajectory& trajectory, const PreparedMap& prepared,
                           const std::vector<Eigen::AlignedBox2d>& boxes, double robot_radius_m,
                           double exit_tolerance_m, double spacing_s) {
  Excursion e;
  if (trajectory.empty() || trajectory.dimension() != 2 || !(spacing_s > 0.0)) return e;
  const double duration = trajectory.total_duration();
  const int intervals = std::max(1, static_cast<int>(std::ceil(duration / spacing_s)));
  e.samples = intervals + 1;
  e.spacing_s = duration / intervals;
  e.min_clearance_m = std::numeric_limits<double>::infinity();
  bool was_colliding = false;
  bool was_outside = false;
  Eigen::VectorXd point(2);
  for (int i = 0; i <= intervals; ++i) {
    const double t = i == intervals ? duration : i * e.spacing_s;
    trajectory.Evaluate(t, 0, point);
    const Eigen::Vector2d p = point.head<2>();
    const double clearance = prepared.field.Clearance(p);
    if (clearance < e.min_clearance_m) {
      e.min_clearance_m = clearance;
      e.min_clearance_point = p;
    }
    const bool colliding = clearance < 0.0;
    e.colliding_samples += colliding;
    e.contact_samples += clearance < robot_radius_m;
    Track(colliding, was_colliding, t, clearance, p, true, &e.collisions);
    was_colliding = colliding;
    if (!boxes.empty()) {
      const double outside = DistanceOutsideUnion(boxes, p);
      if (outside > e.max_outside_corridor_m) {
        e.max_outside_corridor_m = outside;
        e.max_outside_point = p;
      }
      const bool exits = outside > exit_tolerance_m;
      e.outside_samples += exits;
      Track(exits, was_outside, t, outside, p, false, &e.corridor_exits);
      was_outside = exits;
    }
  }
  return e;
}

bool PaperReproduction::AllClaimsPass() const {
  return !claims.empty() &&
         std::all_of(claims.begin(), claims.end(), [](const ClaimCheck& c) { return c.pass; });
}

PaperReproduction RunPaperReproduction(const ReproductionConfig& config) {
  const Stopwatch watch;
  PaperReproduction out;
  out.config = config;
  const Pipeline planner(config.planner);
  const Pipeline uniform(config.uniform);
  const Pipeline min_snap(config.min_snap);
  std::string failures;
  for (const PaperEnvironmentConfig& env : config.environments) {
    EnvironmentRun run;
    run.config = env;
    run.generated = GenerateHome(env.home);
    if (run.generated.status != Status::kSuccess) {
      run.status = run.generated.status;
      run.message = "home generation: " + run.generated.message;
    } else {
      run.query = PickStartGoalAcrossHome(run.generated.home, env.query);
      if (run.query.status != Status::kSuccess) {
        run.status = run.query.status;
        run.message = "start/goal: " + run.query.message;
      }
    }
    if (run.generated.status == Status::kSuccess && run.query.status == Status::kSuccess) {
      // One prepared map serves the three configs: Prepare depends only on the map and robot
      // sections, which the variants do not change.
      run.prepared = planner.Prepare(run.generated.home.map);
      run.planner = planner.Plan(run.prepared, run.query.start, run.query.goal);
      run.uniform = uniform.Plan(run.prepared, run.query.start, run.query.goal);
      run.min_snap = min_snap.Plan(run.prepared, run.query.start, run.query.goal);
      for (const TimingVariant& v : config.duration_variants) {
        TimingRun timing;
        timing.timeopt = v.timeopt;
        timing.trapezoidal =
            Pipeline(v.trapezoidal).Plan(run.prepared, run.query.start, run.query.goal);
        timing.uniform = Pipeline(v.uniform).Plan(run.prepared, run.query.start, run.query.goal);
        run.timing.push_back(std::move(timing));
      }
      const std::vector<Eigen::AlignedBox2d>& boxes = run.planner.corridor.corridor.boxes;
      const double radius = config.planner.robot.radius;
      if (Produced(run.min_snap) && run.planner.has_corridor()) {
        run.min_snap_excursion = MeasureExcursion(run.min_snap.trajectory, run.prepared, boxes,
                                                  radius, config.corridor_exit_tolerance_m);
      }
      if (Produced(run.planner) && run.planner.has_corridor()) {
        run.bezier_excursion = MeasureExcursion(run.planner.trajectory, run.prepared, boxes,
                                                radius, config.corridor_exit_tolerance_m);
      }
      if (!run.planner.dense_path.empty()) {
        Eigen::Matrix2Xd cells(2, static_cast<Eigen::Index>(run.planner.dense_path.size()));
        for (std::size_t i = 0; i < run.planner.dense_path.size(); ++i) {
          cells.col(static_cast<Eigen::Index>(i)) =
              run.prepared.map.CellCenter(run.planner.dense_path[i]);
        }
        run.dense_path_turns = CountSteepTurns(cells, config.planner.metrics.turns);
      }
      std::string missing;
      if (!Produced(run.planner)) missing += " planner (" + run.planner.message + ")";
      if (!Produced(run.uniform)) missing += " uniform (" + run.uniform.message + ")";
      if (!Produced(run.min_snap)) missing += " min_snap (" + run.min_snap.message + ")";
      for (const TimingRun& t : run.timing) {
        if (!Produced(t.trapezoidal)) missing += " " + t.timeopt + " (" + t.trapezoidal.message + ")";
        if (!Produced(t.uniform)) missing += " " + t.timeopt + "_uniform (" + t.uniform.message + ")";
      }
      if (!run.planner.has_corridor()) missing += " planner corridor";
      run.status = missing.empty() ? Status::kSuccess : Status::kSolverError;
      run.message = missing.empty() ? "" : "no trajectory from" + missing;
    }
    if (run.status != Status::kSuccess) {
      failures += (failures.empty() ? "" : "; ") + env.name + ": " + run.message;
    }
    out.runs.push_back(std::move(run));
  }
  out.claims = EvaluateClaims(config, out.runs);
  out.status = failures.empty() ? Status::kSuccess : Status::kSolverError;
  out.message = failures;
  out.time_s = watch.Seconds();
  return out;
}

namespace {

// Claim (6b) under the time optimiser `timeopt`: the final trajectory's duration, trapezoidal
// <= uniform, both verified. `base` is the environment's claim 6 record; `suffix` tells the
// planner's own optimiser ("") from the other evaluated ones ("-min_time").
ClaimCheck DurationClaim(const ClaimCheck& base, const std::string& timeopt,
                         const std::string& suffix, const PlanResult& p, const PlanResult& u) {
  ClaimCheck c = base;
  c.label = "6b" + suffix;
  c.statement = "trapezoidal time allocation gives a trajectory at least as good as uniform: "
                "duration, time optimiser " + timeopt;
  c.metric.clear();  // stated once, with 6a
  if (!p.has_trajectory() || !u.has_trajectory()) {
    c.measured = "no trajectory (trapezoidal: " + std::string(ToString(p.status)) +
                 ", uniform: " + std::string(ToString(u.status)) + ")";
    c.pass = false;
    return c;
  }
  const double tp = p.metrics.duration_s, tu = u.metrics.duration_s;
  c.values = {{"timeopt", timeopt},
              {"trapezoidal_duration_s", tp},
              {"uniform_duration_s", tu},
              {"trapezoidal_allocated_s", p.allocation.total_duration},
              {"uniform_allocated_s", u.allocation.total_duration},
              {"trapezoidal_time_scale", p.qp.time_scale},
              {"uniform_time_scale", u.qp.time_scale},
              {"trapezoidal_qp_solves", p.qp.tries + 1},
              {"uniform_qp_solves", u.qp.tries + 1},
              {"trapezoidal_verified", p.verification_passed},
              {"uniform_verified", u.verification_passed}};
  c.measured = "trapezoidal " + Fixed(tp, 1) + " s, uniform " + Fixed(tu, 1) + " s (allocated " +
               Fixed(p.allocation.total_duration, 1) + " s and " +
               Fixed(u.allocation.total_duration, 1) + " s; QP solves " +
               std::to_string(p.qp.tries + 1) + " and " + std::to_string(u.qp.tries + 1) + ")";
  c.pass = p.verification_passed && u.verification_passed && tp <= tu * (1.0 + 1e-9);
  return c;
}

}  // namespace

std::vector<ClaimCheck> EvaluateClaims(const ReproductionConfig& config,
                                       const std::vector<EnvironmentRun>& runs) {
  std::vector<ClaimCheck> claims;
  const VerificationTolerances& tol = config.planner.verification.tolerances;
  const double turn_deg = config.planner.metrics.turns.min_turn_angle * 180.0 / M_PI;
  const double kappa = config.planner.metrics.turns.min_curvature;
  auto add = [&](int number, const EnvironmentRun& run) -> ClaimCheck& {
    ClaimCheck c;
    c.number = number;
    c.label = std::to_string(number);
    c.environment = run.config.name;
    claims.push_back(std::move(c));
    return claims.back();
  };
  for (int number = 1; number <= 6; ++number) {
    for (const EnvironmentRun& run : runs) {
      ClaimCheck& c = add(number, run);
      const PlanResult& p = run.planner;
      const PlanMetrics& m = p.metrics;
      if (run.status != Status::kSuccess) {
        c.statement = "(not evaluated)";
        c.measured = "run failed: " + run.message;
        c.pass = false;
        continue;
      }
      switch (number) {
        case 1: {
          c.statement = "the optimised trajectory has fewer turns than the A* path has steep turns";
          if (run.config.paper_steep_turns >= 0) {
            c.paper = std::to_string(run.config.paper_steep_turns) + " -> " +
                      std::to_string(run.config.paper_smooth_turns);
          }
          c.metric = "steep turns: vertices of the A* waypoint polyline turning >= " +
                     Fixed(turn_deg, 0) + " deg; smooth turns: one-signed arcs with |kappa| >= " +
                     Fixed(kappa, 2) + " 1/m turning >= " + Fixed(turn_deg, 0) + " deg";
          c.measured = std::to_string(m.steep_turns) + " -> " + std::to_string(m.smooth_turns) +
                       " (" + std::to_string(p.simplified.waypoints.size()) +
                       " A* waypoints; raw A* cell chain: " + std::to_string(run.dense_path_turns) +
                       " heading changes)";
          c.values = {{"steep_turns", m.steep_turns},
                      {"smooth_turns", m.smooth_turns},
                      {"paper_steep_turns", run.config.paper_steep_turns},
                      {"paper_smooth_turns", run.config.paper_smooth_turns},
                      {"waypoints", p.simplified.waypoints.size()},
                      {"dense_path_turns", run.dense_path_turns}};
          c.pass = m.steep_turns >= 0 && m.smooth_turns >= 0 && m.smooth_turns < m.steep_turns;
          break;
        }
        case 2: {
          c.statement = "the optimised trajectory is collision-free and inside the corridor";
          c.metric = "min clearance on the original map (sampled, 1 ms) >= 0; control points "
                     "outside their box (exact) <= " + Sci(tol.corridor_m) + " m";
          c.measured = "min clearance " + Fixed(m.min_clearance_m) + " m, corridor violation " +
                       Sci(m.corridor_violation_m) + " m, sampled distance outside own box " +
                       Sci(m.corridor_distance_m) + " m";
          c.values = {{"min_clearance_m", m.min_clearance_m},
                      {"corridor_violation_m", m.corridor_violation_m},
                      {"corridor_distance_m", m.corridor_distance_m},
                      {"robot_radius_m", config.planner.robot.radius}};
          c.pass = m.min_clearance_m >= tol.min_clearance_m &&
                   m.corridor_violation_m <= tol.corridor_m;
          break;
        }
        case 3: {
          c.statement = "it respects v_max and a_max";
          c.paper = "v_max = a_max = 0.25";
          c.metric = "eq. 8 per axis: max |v_d| / v_max and max |a_d| / a_max over the hodograph "
                     "control points (exact bounds) <= 1 + " + Sci(tol.limit_relative);
          c.measured = "v/v_max " + Fixed(m.velocity_axis_ratio_exact) + ", a/a_max " +
                       Fixed(m.acceleration_axis_ratio_exact) + " per axis (Euclidean, sampled: " +
                       Fixed(m.velocity_norm_ratio) + ", " + Fixed(m.acceleration_norm_ratio) + ")";
          c.values = {{"velocity_axis_ratio_exact", m.velocity_axis_ratio_exact},
                      {"acceleration_axis_ratio_exact", m.acceleration_axis_ratio_exact},
                      {"velocity_norm_ratio", m.velocity_norm_ratio},
                      {"acceleration_norm_ratio", m.acceleration_norm_ratio},
                      {"v_max", config.planner.robot.limits.v_max},
                      {"a_max", config.planner.robot.limits.a_max}};
          c.pass = m.velocity_axis_ratio_exact <= 1.0 + tol.limit_relative &&
                   m.acceleration_axis_ratio_exact <= 1.0 + tol.limit_relative;
          break;
        }
        case 4: {
          c.statement = "it is continuous up to jerk";
          c.metric = "max jump of p, v, a, j at the joints (real time) <= " + Sci(tol.continuity);
          const Eigen::VectorXd& jumps = m.continuity_jumps;
          std::vector<double> list(jumps.data(), jumps.data() + jumps.size());
          double worst = 0.0;
          for (int r = 0; r <= 3 && r < jumps.size(); ++r) worst = std::max(worst, jumps[r]);
          c.measured = "max jump " + Sci(worst) + " over " + std::to_string(m.segments - 1) +
                       " joints (orders checked: " + std::to_string(jumps.size()) + ")";
          c.values = {{"continuity_jumps", list}, {"max_jump", worst}, {"joints", m.segments - 1}};
          c.pass = jumps.size() >= 4 && worst <= tol.continuity;
          break;
        }
        case 5: {
          const Excursion& s = run.min_snap_excursion;
          const Excursion& b = run.bezier_excursion;
          c.statement = "the §2.2 minimum-snap trajectory overshoots (leaves the corridor and/or "
                        "collides), the Bezier one does not";
          c.metric = "sampled (1 ms): distance outside the union of the corridor's boxes > " +
                     Fixed(config.corridor_exit_tolerance_m, 2) +
                     " m, or clearance on the original map < 0";
          c.measured = "min_snap: " + Fixed(s.max_outside_corridor_m) + " m outside, clearance " +
                       Fixed(s.min_clearance_m) + " m (" + std::to_string(s.collisions.size()) +
                       " collisions, " + std::to_string(s.corridor_exits.size()) +
                       " exits); Bezier: " + Fixed(b.max_outside_corridor_m) +
                       " m outside, clearance " + Fixed(b.min_clearance_m) + " m";
          const bool snap_overshoots =
              s.max_outside_corridor_m > config.corridor_exit_tolerance_m || s.min_clearance_m < 0.0;
          const bool bezier_clean =
              b.max_outside_corridor_m <= config.corridor_exit_tolerance_m && b.min_clearance_m >= 0.0;
          c.values = {{"min_snap_outside_m", s.max_outside_corridor_m},
                      {"min_snap_min_clearance_m", s.min_clearance_m},
                      {"min_snap_collisions", s.collisions.size()},
                      {"min_snap_colliding_samples", s.colliding_samples},
                      {"min_snap_contact_samples", s.contact_samples},
                      {"min_snap_corridor_exits", s.corridor_exits.size()},
                      {"min_snap_overshoot_m", run.min_snap.metrics.overshoot_m},
                      {"bezier_outside_m", b.max_outside_corridor_m},
                      {"bezier_min_clearance_m", b.min_clearance_m},
                      {"bezier_overshoot_m", m.overshoot_m},
                      {"min_snap_overshoots", snap_overshoots},
                      {"bezier_clean", bezier_clean}};
          c.pass = snap_overshoots && bezier_clean;
          break;
        }
        case 6:
          break;  // two checks, below
      }
      if (number != 6) continue;
      // Claim 6 has no metric in the paper; two are checked, each at equal limits with both
      // trajectories verified: (6a) the paper's objective, the snap energy of eqs. 2 and 12;
      // (6b) the duration of the final trajectory (after any time-scaling retries).
      const PlanResult& u = run.uniform;
      const PlanMetrics& um = u.metrics;
      const std::string retries = " (QP solves: trapezoidal " + std::to_string(p.qp.tries + 1) +
                                  ", uniform " + std::to_string(u.qp.tries + 1) + ")";
      c.values = {{"trapezoidal_duration_s", m.duration_s},
                  {"uniform_duration_s", um.duration_s},
                  {"trapezoidal_retries", p.qp.tries},
                  {"uniform_retries", u.qp.tries},
                  {"trapezoidal_allocated_s", p.allocation.total_duration},
                  {"uniform_allocated_s", u.allocation.total_duration},
                  {"trapezoidal_snap_energy", m.snap_energy},
                  {"uniform_snap_energy", um.snap_energy},
                  {"trapezoidal_jerk_energy", m.jerk_energy},
                  {"uniform_jerk_energy", um.jerk_energy},
                  {"trapezoidal_acceleration_ratio", m.acceleration_axis_ratio_exact},
                  {"uniform_acceleration_ratio", um.acceleration_axis_ratio_exact},
                  {"trapezoidal_qp_iterations", p.qp.solution.iterations},
                  {"uniform_qp_iterations", u.qp.solution.iterations},
                  {"trapezoidal_verified", p.verification_passed},
                  {"uniform_verified", u.verification_passed}};
      const bool verified = p.verification_passed && u.verification_passed;
      c.label = "6a";
      c.statement = "trapezoidal time allocation gives a trajectory at least as good as uniform: "
                    "snap energy";
      c.metric = "snap energy ∫‖p⁽⁴⁾‖² dt (the objective of eqs. 2, 12), trapezoidal <= "
                 "uniform; (6b) duration of the final trajectory, trapezoidal <= uniform; "
                 "equal limits, both trajectories verified";
      c.measured = "trapezoidal " + Sci(m.snap_energy) + ", uniform " + Sci(um.snap_energy) +
                   " m²/s⁷" + retries;
      c.pass = verified && m.snap_energy <= um.snap_energy;
      // A copy: `c` refers into `claims`, which the push_backs below may reallocate.
      const ClaimCheck snap = c;
      claims.push_back(DurationClaim(snap, config.planner.timeopt.type, "", p, u));
      for (const TimingRun& timing : run.timing) {
        claims.push_back(DurationClaim(snap, timing.timeopt, "-" + timing.timeopt,
                                       timing.trapezoidal, timing.uniform));
      }
    }
  }
  return claims;
}

}  // namespace trajlab
