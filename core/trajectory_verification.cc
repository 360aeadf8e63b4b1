#include "core/trajectory_verification.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace trajlab {

bool TrajectoryVerificationOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& text) {
    if (why) *why = text;
    return false;
  };
  if (!std::isfinite(sample_spacing_s) || !(sample_spacing_s > 0.0)) {
    return fail("sample_spacing_s must be finite and > 0 s");
  }
  if (continuity_order < 0) return fail("continuity_order must be >= 0");
  return true;
}

namespace {

// DistanceField::Clearance is Lipschitz with a constant ≤ √2 + 1 (bilinear interpolation of
// cell-centre values of which neighbours differ by at most one cell width: each partial
// derivative ≤ 1; beyond the map edge 1 more for the distance outside; with
// outside_is_blocked capped by the 1-Lipschitz distance to the edge, which makes it
// continuous there); 2.5 bounds it. Without outside_is_blocked it jumps at the map's edge
// (positive inside, negative outside), so there every sample that could reach the edge is
// evaluated.
constexpr double kClearanceLipschitz = 2.5;

// Distance from p to the edge of the field's map rectangle (≤ 0 outside it).
double DistanceToMapEdge(const DistanceField& field, const Eigen::Vector2d& p) {
  const Eigen::Vector2d high =
      field.origin() + field.resolution() * Eigen::Vector2d(field.width(), field.height());
  return std::min((p - field.origin()).minCoeff(), (high - p).minCoeff());
}

// Euclidean distance of p outside the box (0 inside or on it).
template <class Point>
double DistanceOutside(const AxisAlignedBox& box, const Point& p) {
  double squared = 0.0;
  for (Eigen::Index d = 0; d < p.size(); ++d) {
    const double out = std::max({box.min[d] - p[d], p[d] - box.max[d], 0.0});
    squared += out * out;
  }
  return std::sqrt(squared);
}

// Per-axis (Chebyshev) distance of p outside the box.
double AxisDistanceOutside(const AxisAlignedBox& box, const Eigen::Ref<const Eigen::VectorXd>& p) {
  double out = 0.0;
  for (Eigen::Index d = 0; d < p.size(); ++d) {
    out = std::max({out, box.min[d] - p[d], p[d] - box.max[d]});
  }
  return out;
}

// How far footprint distances are measured: a little beyond ρ, so that the reported value
// says by how much the disc clears the nearest square without scanning the whole map.
double FootprintSearchRadius(const FootprintClearance& footprint, double radius_m) {
  return radius_m + 2.0 * footprint.map().resolution();
}

template <class Value>
void Observe(LimitCheck* check, const Value& value, double time, int segment) {
  const double axis = value.cwiseAbs().maxCoeff();
  if (axis > check->max_axis || check->segment < 0) {
    check->max_axis = std::max(check->max_axis, axis);
    check->time_s = time;
    check->segment = segment;
  }
  const double norm = value.norm();
  if (norm > check->max_norm || check->norm_segment < 0) {
    check->max_norm = std::max(check->max_norm, norm);
    check->norm_time_s = time;
    check->norm_segment = segment;
  }
}

// Control points of the r-th real-time hodograph of one segment's control points (D×(n+1)):
// n!/(n−r)! T^(−r) Δ^r, into `out` (D×(n+1−r)).
void Hodograph(const Eigen::MatrixXd& points, double duration, int order, Eigen::MatrixXd* out) {
  Eigen::MatrixXd current = points;
  for (int r = 0; r < order; ++r) {
    const int n = static_cast<int>(current.cols()) - 1;
    if (n < 1) {
      current = Eigen::MatrixXd::Zero(points.rows(), 1);
      continue;
    }
    Eigen::MatrixXd next(points.rows(), n);
    for (int i = 0; i < n; ++i) next.col(i) = n * (current.col(i + 1) - current.col(i)) / duration;
    current.swap(next);
  }
  *out = std::move(current);
}

// Per segment, from the convex hull of its hodographs: bounds over the whole segment of the
// speed, and of the per-axis maximum and the norm of acceleration and jerk.
struct SegmentBounds {
  double speed_norm = 0.0;
  double acceleration_axis = 0.0, acceleration_norm = 0.0;
  double jerk_axis = 0.0, jerk_norm = 0.0;
};

// Signed Euclidean distance of p to the box: > 0 outside (the distance), ≤ 0 inside (minus
// the distance to the nearest face). 1-Lipschitz in p.
template <class Point>
double SignedDistance(const AxisAlignedBox& box, const Point& p) {
  const double outside = DistanceOutside(box, p);
  if (outside > 0.0) return outside;
  double inside = INFINITY;
  for (Eigen::Index d = 0; d < p.size(); ++d) {
    inside = std::min({inside, p[d] - box.min[d], box.max[d] - p[d]});
  }
  return -inside;
}

// The earliest time after t at which a quantity now `margin` below its running maximum can
// reach it, when it changes at most `rate` per second (+∞ for a constant one).
double NextDue(double t, double margin, double rate) {
  if (rate > 0.0) return t + margin / rate;
  return INFINITY;
}

// The sampled checks of TrajectoryVerifier (see SampledChecks), at the spacing `spacing_s`.
// Dim = D, or Eigen::Dynamic. Every extremum is that of evaluating all samples, but a sample is
// evaluated only when one of them can change there: each quantity is Lipschitz in t with a
// constant from `bounds` (|v_d| and ‖v‖ by the acceleration bounds, |a_d| and ‖a‖ by the jerk
// ones, the signed box distance and the clearance (× kClearanceLipschitz) by the speed), so after
// a sample it cannot pass its running extremum before NextDue. Bounds hold per segment, so
// every segment starts with an evaluated sample.
template <int Dim>
void SampleTrajectory(const PolynomialTrajectory& trajectory,
                      const TrajectoryVerificationInput& input, double spacing_s,
                      const std::vector<SegmentBounds>& bounds,
                      TrajectoryVerificationReport* report) {
  using Vector = Eigen::Matrix<double, Dim, 1>;
  using Coefficients = Eigen::Matrix<double, Dim, Eigen::Dynamic>;
  const int D = trajectory.dimension();
  const int h = trajectory.num_segments();
  SampledChecks& sampled = report->sampled;
  const double total = trajectory.total_duration();
  const long intervals = std::max(1L, static_cast<long>(std::ceil(total / spacing_s - 1e-9)));
  const double dt = total / static_cast<double>(intervals);
  sampled.spacing_s = dt;
  sampled.samples = static_cast<int>(intervals + 1);
  const int columns = trajectory.max_degree() + 1;
  Coefficients position(D, columns);
  Coefficients velocity(D, columns);
  Coefficients acceleration(D, columns);
  Vector p(D), v(D), a(D);
  if (report->has_field) sampled.min_clearance_point = Eigen::VectorXd::Zero(D);
  const bool need_position = report->has_boxes || report->has_field || report->has_footprint;
  const double footprint_cap =
      report->has_footprint ? FootprintSearchRadius(*input.footprint, input.footprint_radius_m) : 0.0;
  // Horner on the first `count` columns at τ.
  auto horner = [D](const Coefficients& c, int count, double tau, Vector* out) {
    for (int d = 0; d < D; ++d) {
      double value = 0.0;
      for (int i = count - 1; i >= 0; --i) value = value * tau + c(d, i);
      (*out)[d] = value;
    }
  };
  long sample = 0;
  for (int j = 0; j < h; ++j) {
    const Eigen::MatrixXd& coefficients = trajectory.coefficients(j);
    const int n = trajectory.degree(j);
    const double T = trajectory.duration(j);
    const double t0 = trajectory.start_time(j);
    const SegmentBounds& bound = bounds[static_cast<std::size_t>(j)];
    // The last sample (t = total) belongs to the last segment; a joint to the later one.
    const long last = j + 1 == h ? intervals
                                 : static_cast<long>(std::ceil(trajectory.start_time(j + 1) / dt)) - 1;
    position.leftCols(n + 1) = coefficients;
    const int nv = std::max(n, 1);
    const int na = std::max(n - 1, 1);
    velocity.leftCols(nv).setZero();
    acceleration.leftCols(na).setZero();
    for (int i = 1; i <= n; ++i) velocity.col(i - 1) = i * coefficients.col(i) / T;
    for (int i = 2; i <= n; ++i) {
      acceleration.col(i - 2) = i * (i - 1) * coefficients.col(i) / (T * T);
    }
    double due = -INFINITY;  // the first sample of every segment is evaluated
    for (; sample <= last; ++sample) {
      const double t = std::min(static_cast<double>(sample) * dt, total);
      if (t < due) continue;
      ++sampled.evaluated_samples;
      const double tau = std::clamp((t - t0) / T, 0.0, 1.0);
      horner(velocity, nv, tau, &v);
      horner(acceleration, na, tau, &a);
      Observe(&sampled.velocity, v, t, j);
      Observe(&sampled.acceleration, a, t, j);
      due = std::min({NextDue(t, sampled.velocity.max_axis - v.cwiseAbs().maxCoeff(),
                              bound.acceleration_axis),
                      NextDue(t, sampled.velocity.max_norm - v.norm(), bound.acceleration_norm),
                      NextDue(t, sampled.acceleration.max_axis - a.cwiseAbs().maxCoeff(),
                              bound.jerk_axis),
                      NextDue(t, sampled.acceleration.max_norm - a.norm(), bound.jerk_norm)});
      if (!need_position) continue;
      horner(position, n + 1, tau, &p);
      if (report->has_boxes) {
        const double signed_own = SignedDistance(input.boxes[j], p);
        const double own = std::max(signed_own, 0.0);
        sampled.corridor_distance_own_m = std::max(sampled.corridor_distance_own_m, own);
        if (own > 0.0) {
          double nearest = own;
          for (int b = 0; b < h && nearest > 0.0; ++b) {
            nearest = std::min(nearest, DistanceOutside(input.boxes[b], p));
          }
          sampled.corridor_distance_union_m = std::max(sampled.corridor_distance_union_m, nearest);
          due = t;  // outside its box: the union distance is evaluated at every sample
        } else {
          // The union distance (≤ the own-box one) can only be missed while its running
          // maximum is not exceeded, so that smaller maximum sets the margin for both.
          due = std::min(due, NextDue(t, sampled.corridor_distance_union_m - signed_own,
                                      bound.speed_norm));
        }
      }
      if (report->has_field) {
        const double clearance = input.field->Clearance(Eigen::Vector2d(p[0], p[1]));
        ++sampled.clearance_evaluations;
        if (clearance < sampled.min_clearance_m) {
          sampled.min_clearance_m = clearance;
          sampled.min_clearance_time_s = t;
          sampled.min_clearance_point = p;
        }
        due = std::min(due, NextDue(t, clearance - sampled.min_clearance_m,
                                    kClearanceLipschitz * bound.speed_norm));
        if (!input.field->outside_is_blocked()) {
          due = std::min(due, NextDue(t, DistanceToMapEdge(*input.field, Eigen::Vector2d(p[0], p[1])),
                                      bound.speed_norm));
        }
      }
      if (report->has_footprint) {
        // 1-Lipschitz in the position.
        const double distance =
            input.footprint->Distance(Eigen::Vector2d(p[0], p[1]), footprint_cap);
        if (distance < sampled.footprint_clearance_m) {
          sampled.footprint_clearance_m = distance;
          sampled.footprint_clearance_time_s = t;
        }
        due = std::min(due, NextDue(t, distance - sampled.footprint_clearance_m, bound.speed_norm));
      }
    }
  }
}

}  // namespace

TrajectoryVerificationReport TrajectoryVerifier::Verify(
    const BezierTrajectory& trajectory, const TrajectoryVerificationInput& input) const {
  if (trajectory.empty()) {
    TrajectoryVerificationReport report;
    report.message = "the trajectory is empty";
    return report;
  }
  std::vector<Eigen::MatrixXd> points;
  points.reserve(trajectory.num_segments());
  for (const BezierSegment& segment : trajectory.segments()) {
    points.push_back(segment.control_points());
  }
  return Run(trajectory.ToPolynomial(), points, input);
}

TrajectoryVerificationReport TrajectoryVerifier::Verify(
    const PolynomialTrajectory& trajectory, const TrajectoryVerificationInput& input) const {
  if (trajectory.empty()) {
    TrajectoryVerificationReport report;
    report.message = "the trajectory is empty";
    return report;
  }
  std::vector<Eigen::MatrixXd> points;
  points.reserve(trajectory.num_segments());
  for (const Eigen::MatrixXd& coefficients : trajectory.all_coefficients()) {
    points.push_back(MonomialToBernstein(coefficients));
  }
  return Run(trajectory, points, input);
}

TrajectoryVerificationReport TrajectoryVerifier::Run(
    const PolynomialTrajectory& trajectory, const std::vector<Eigen::MatrixXd>& control_points,
    const TrajectoryVerificationInput& input) const {
  TrajectoryVerificationReport report;
  auto fail = [&report](const std::string& text) {
    report.status = Status::kInvalidInput;
    report.message = text;
    return report;
  };
  std::string why;
  if (!options_.IsValid(&why)) return fail("verification options: " + why);
  const int D = trajectory.dimension();
  const int h = trajectory.num_segments();
  std::ostringstream os;
  if (!input.boxes.empty() && static_cast<int>(input.boxes.size()) != h) {
    os << input.boxes.size() << " boxes for " << h << " segments (need one per segment)";
    return fail(os.str());
  }
  for (std::size_t j = 0; j < input.boxes.size(); ++j) {
    if (input.boxes[j].min.size() != D || input.boxes[j].max.size() != D) {
      os << "box " << j << " is not " << D << "-dimensional";
      return fail(os.str());
    }
  }
  if (input.field != nullptr && D != 2) return fail("clearance needs a 2-D trajectory");
  if (input.footprint != nullptr && D != 2) return fail("the footprint needs a 2-D trajectory");
  if (!(input.footprint_radius_m >= 0.0) || !std::isfinite(input.footprint_radius_m)) {
    return fail("the footprint radius must be a finite number >= 0");
  }
  for (const Eigen::MatrixXd* state : {&input.start_state, &input.end_state}) {
    if (state->size() != 0 && state->rows() != D) {
      os << "a boundary state has " << state->rows() << " rows for a " << D
         << "-D trajectory";
      return fail(os.str());
    }
  }
  report.has_boxes = !input.boxes.empty();
  report.has_field = input.field != nullptr;
  report.has_footprint = input.footprint != nullptr;
  report.footprint_radius_m = input.footprint_radius_m;
  const double v_max = input.limits.v_max > 0.0 ? input.limits.v_max : 0.0;
  const double a_max = input.limits.a_max > 0.0 ? input.limits.a_max : 0.0;

  // Exact: control points of position, velocity and acceleration.
  ExactChecks& exact = report.exact;
  exact.velocity.limit = v_max;
  exact.acceleration.limit = a_max;
  exact.velocity.norm = exact.acceleration.norm = input.limits.norm;
  Eigen::MatrixXd velocity_points;
  Eigen::MatrixXd acceleration_points;
  Eigen::MatrixXd jerk_points;
  std::vector<SegmentBounds> bounds(static_cast<std::size_t>(h));
  for (int j = 0; j < h; ++j) {
    const Eigen::MatrixXd& points = control_points[j];
    const double T = trajectory.duration(j);
    if (report.has_boxes) {
      for (Eigen::Index i = 0; i < points.cols(); ++i) {
        const double out = AxisDistanceOutside(input.boxes[j], points.col(i));
        if (out > exact.corridor_violation_m || exact.corridor_worst_segment < 0) {
          exact.corridor_violation_m = std::max(exact.corridor_violation_m, out);
          exact.corridor_worst_segment = j;
        }
      }
    }
    if (report.has_footprint && D == 2 && points.cols() > 0) {
      // The curve lies in the convex hull of its control points, inside their bounding box.
      const double distance = input.footprint->Distance(
          points.rowwise().minCoeff(), points.rowwise().maxCoeff(),
          FootprintSearchRadius(*input.footprint, input.footprint_radius_m));
      if (distance < exact.footprint_clearance_m) {
        exact.footprint_clearance_m = distance;
        exact.footprint_worst_segment = j;
      }
    }
    Hodograph(points, T, 1, &velocity_points);
    Hodograph(velocity_points, T, 1, &acceleration_points);
    for (Eigen::Index i = 0; i < velocity_points.cols(); ++i) {
      Observe(&exact.velocity, velocity_points.col(i), 0.0, j);
    }
    for (Eigen::Index i = 0; i < acceleration_points.cols(); ++i) {
      Observe(&exact.acceleration, acceleration_points.col(i), 0.0, j);
    }
    Hodograph(acceleration_points, T, 1, &jerk_points);
    SegmentBounds& bound = bounds[static_cast<std::size_t>(j)];
    bound.speed_norm = velocity_points.colwise().norm().maxCoeff();
    bound.acceleration_axis = acceleration_points.cwiseAbs().maxCoeff();
    bound.acceleration_norm = acceleration_points.colwise().norm().maxCoeff();
    bound.jerk_axis = jerk_points.cwiseAbs().maxCoeff();
    bound.jerk_norm = jerk_points.colwise().norm().maxCoeff();
  }

  // Sampled: segment-wise Horner on preallocated real-time derivative coefficients, with
  // fixed-size vectors for the planar case.
  if (options_.sampled) {
    report.sampled.velocity.limit = v_max;
    report.sampled.acceleration.limit = a_max;
    report.sampled.velocity.norm = report.sampled.acceleration.norm = input.limits.norm;
    if (D == 2) {
      SampleTrajectory<2>(trajectory, input, options_.sample_spacing_s, bounds, &report);
    } else {
      SampleTrajectory<Eigen::Dynamic>(trajectory, input, options_.sample_spacing_s, bounds,
                                       &report);
    }
  }

  // Continuity and boundary states.
  report.continuity = trajectory.MeasureContinuity(options_.continuity_order);
  report.max_jump = Eigen::VectorXd::Zero(options_.continuity_order + 1);
  if (report.continuity.absolute.cols() > 0) {
    report.max_jump = report.continuity.absolute.rowwise().maxCoeff();
  }
  const double total = trajectory.total_duration();
  auto boundary_error = [&](const Eigen::MatrixXd& state, double t, Eigen::VectorXd* error) {
    *error = Eigen::VectorXd::Zero(state.cols());
    for (Eigen::Index r = 0; r < state.cols(); ++r) {
      (*error)[r] =
          (trajectory.Evaluate(t, static_cast<int>(r)) - state.col(r)).cwiseAbs().maxCoeff();
    }
  };
  boundary_error(input.start_state, 0.0, &report.start_error);
  boundary_error(input.end_state, total, &report.end_error);
  report.status = Status::kSuccess;
  return report;
}

bool PassesVerification(const TrajectoryVerificationReport& report,
                        const VerificationTolerances& tolerances, std::string* why) {
  std::ostringstream os;
  auto fail = [&]() {
    if (why) *why = os.str();
    return false;
  };
  if (report.status != Status::kSuccess) {
    os << "verification did not run: " << report.message;
    return fail();
  }
  const ExactChecks& exact = report.exact;
  if (report.has_boxes && exact.corridor_violation_m > tolerances.corridor_m) {
    os << "control points of segment " << exact.corridor_worst_segment << " lie "
       << exact.corridor_violation_m << " m outside its box";
    return fail();
  }
  for (const LimitCheck* check : {&exact.velocity, &exact.acceleration}) {
    if (check->relative_violation() > tolerances.limit_relative) {
      os << (check == &exact.velocity ? "velocity" : "acceleration")
         << " control points of segment " << check->judged_segment() << " reach "
         << check->ratio()
         << (check->norm == LimitNorm::kEuclidean ? " × the Euclidean limit (norm)"
                                                  : " × the per-axis limit");
      return fail();
    }
  }
  // The samples lie on the curve, inside the hulls: they cannot exceed the exact bound above,
  // and are judged too so that a sampled excess is always reported as one.
  if (report.sampled.samples > 0) {
    for (const LimitCheck* check : {&report.sampled.velocity, &report.sampled.acceleration}) {
      if (check->relative_violation() > tolerances.limit_relative) {
        os << "sampled " << (check == &report.sampled.velocity ? "velocity" : "acceleration")
           << " reaches " << check->ratio()
           << (check->norm == LimitNorm::kEuclidean ? " × the Euclidean limit (norm)"
                                                    : " × the per-axis limit")
           << " at t = " << check->judged_time_s() << " s";
        return fail();
      }
    }
  }
  const double footprint_floor = report.footprint_radius_m - tolerances.footprint_m;
  if (report.has_footprint && exact.footprint_clearance_m < footprint_floor) {
    os << "the control points of segment " << exact.footprint_worst_segment << " come within "
       << exact.footprint_clearance_m << " m of a blocked cell (robot radius "
       << report.footprint_radius_m << " m)";
    return fail();
  }
  if (report.has_footprint && report.sampled.samples > 0 &&
      report.sampled.footprint_clearance_m < footprint_floor) {
    os << "the robot's disc comes within " << report.sampled.footprint_clearance_m
       << " m of a blocked cell at t = " << report.sampled.footprint_clearance_time_s
       << " s (robot radius " << report.footprint_radius_m << " m)";
    return fail();
  }
  if (report.has_field && report.sampled.samples > 0 &&
      report.sampled.min_clearance_m < tolerances.min_clearance_m) {
    os << "clearance " << report.sampled.min_clearance_m << " m at t = "
       << report.sampled.min_clearance_time_s << " s";
    return fail();
  }
  for (Eigen::Index r = 0; r < report.max_jump.size(); ++r) {
    if (report.max_jump[r] > tolerances.continuity) {
      os << "derivative " << r << " jumps by " << report.max_jump[r] << " at a joint";
      return fail();
    }
  }
  for (const Eigen::VectorXd* error : {&report.start_error, &report.end_error}) {
    for (Eigen::Index r = 0; r < error->size(); ++r) {
      if ((*error)[r] > tolerances.boundary) {
        os << (error == &report.start_error ? "start" : "end") << " derivative " << r
           << " is off by " << (*error)[r];
        return fail();
      }
    }
  }
  return true;
}

}  // namespace trajlab
