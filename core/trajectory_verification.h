// Verification of a produced trajectory (issue 5; definitions in docs/bezier_corridor.md):
// what the optimiser promised, measured on the trajectory itself, for any formulation
// (bezier_corridor or min_snap; the corridor, limit, map and boundary checks are each optional).
//
//  - Exact: every segment in the Bernstein basis (eq. 6). The control points of position,
//    velocity and acceleration bound the whole curve (convex hull), so their excess over a box
//    or a limit is an upper bound of the curve's, and zero excess proves the curve inside.
//  - Sampled: at equally spaced times no more than sample_spacing_s apart (ends included),
//    the per-axis and Euclidean ‖v‖ and ‖a‖, the distance outside the segment's own box and
//    outside the union of all boxes, and the clearance on a distance field (meant to be that
//    of the ORIGINAL map, not the robot-inflated one; negative = collision).
//  - Footprint (with a FootprintClearance): the exact distance from each segment's
//    position control points' bounding rectangle (which holds their convex hull, hence the
//    curve) to the blocked cell squares, and the same distance of every sample; the robot's
//    disc of radius ρ is safe when both are >= ρ.
//  - Continuity: the jump of derivatives 0..continuity_order at every joint.
//  - Boundary: the error of p^(r)(0) and p^(r)(T) against given states.
//
// Eq. 8 limits each axis: a curve within ±v_max per axis may reach √2·v_max in Euclidean norm
// (in 2-D). Both ratios are reported, never mixed; which one is JUDGED follows the limits'
// norm (KinematicLimits::norm): per axis (the paper), or the Euclidean norm
// (robot.limits: euclidean), where the exact check is max ‖hodograph control point‖ ≤ limit
// (an upper bound of the curve's norm by the convex hull) and the sampled ‖v(t)‖, ‖a(t)‖ are
// judged too.
#pragma once

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/bezier.h"
#include "core/bezier_trajectory.h"
#include "core/distance_field.h"
#include "core/footprint_clearance.h"
#include "core/kinematic_limits.h"
#include "core/polynomial_trajectory.h"
#include "core/status.h"

namespace trajlab {

struct TrajectoryVerificationOptions {
  double sample_spacing_s = 1e-3;  // > 0: largest time between two samples, s (issue: ≤ 1 ms)
  int continuity_order = 3;        // ≥ 0: jumps of derivatives 0..this at the joints
  bool sampled = true;             // run the sampled checks (the exact ones always run)

  bool IsValid(std::string* why) const;
};

// What to check against; every part is optional.
struct TrajectoryVerificationInput {
  KinematicLimits limits;            // v_max / a_max > 0 give ratios; 0 = not checked;
                                     // limits.norm says which ratio is judged
  std::vector<AxisAlignedBox> boxes;  // empty, or one per segment (segment j in box j)
  const DistanceField* field = nullptr;  // 2-D only; the map to measure clearance on
  const FootprintClearance* footprint = nullptr;  // 2-D only; the robot disc's obstacles
  double footprint_radius_m = 0.0;                // ρ >= 0 of that disc
  Eigen::MatrixXd start_state;       // empty or D×(b+1): column r = p^(r)(0), r = 0..b
  Eigen::MatrixXd end_state;         // empty or D×(b+1): column r = p^(r)(T)
};

// One kinematic quantity (velocity or acceleration) against its limit, per axis or on the
// Euclidean norm (`norm`, from the input's KinematicLimits).
struct LimitCheck {
  double limit = 0.0;     // the limit (0 = none given: ratios are 0)
  LimitNorm norm = LimitNorm::kAxis;  // what `limit` bounds: max_axis or max_norm
  double max_axis = 0.0;  // max |component| over axes (exact: over hodograph control points)
  double max_norm = 0.0;  // max Euclidean norm (exact: max norm of a control point, an upper
                          // bound by the convex hull; sampled: the sampled maximum)
  double time_s = 0.0;    // sampled: when max_axis occurs
  int segment = -1;       // where max_axis occurs
  double norm_time_s = 0.0;  // sampled: when max_norm occurs
  int norm_segment = -1;     // where max_norm occurs

  double axis_ratio() const { return limit > 0.0 ? max_axis / limit : 0.0; }
  double norm_ratio() const { return limit > 0.0 ? max_norm / limit : 0.0; }
  // The judged one of the two: axis_ratio() or norm_ratio() by `norm`.
  double ratio() const { return norm == LimitNorm::kEuclidean ? norm_ratio() : axis_ratio(); }
  int judged_segment() const { return norm == LimitNorm::kEuclidean ? norm_segment : segment; }
  double judged_time_s() const { return norm == LimitNorm::kEuclidean ? norm_time_s : time_s; }
  // max(max_axis − limit, 0): in the quantity's units.
  double axis_violation() const { return limit > 0.0 && max_axis > limit ? max_axis - limit : 0.0; }
  // max(judged maximum − limit, 0) in multiples of the limit (per axis or Euclidean by `norm`).
  double relative_violation() const { return limit > 0.0 ? std::max(ratio() - 1.0, 0.0) : 0.0; }
};

struct ExactChecks {
  // max over segments j and position control points of the per-axis distance outside box j
  // (max over axes of max(lo − c, c − hi, 0)), metres; 0 when no boxes were given.
  double corridor_violation_m = 0.0;
  int corridor_worst_segment = -1;
  LimitCheck velocity;      // from the control points of the velocity hodograph
  LimitCheck acceleration;  // from those of the acceleration hodograph
  // min over segments of the distance from the bounding rectangle of its position control
  // points to the blocked squares, metres (capped at ρ + 2 cells; +∞ without a footprint).
  double footprint_clearance_m = std::numeric_limits<double>::infinity();
  int footprint_worst_segment = -1;
};

struct SampledChecks {
  int samples = 0;
  double spacing_s = 0.0;  // the spacing used (≤ the option)
  LimitCheck velocity;
  LimitCheck acceleration;
  double corridor_distance_own_m = 0.0;    // max Euclidean distance outside box j of a sample
                                           // of segment j (a joint sample: the later segment)
  double corridor_distance_union_m = 0.0;  // max Euclidean distance outside every box
  // min over samples of field->Clearance, metres (+∞ without a field), and the first sample
  // attaining it.
  double min_clearance_m = std::numeric_limits<double>::infinity();
  double min_clearance_time_s = 0.0;
  Eigen::VectorXd min_clearance_point;     // where (empty without a field)
  // min over samples of the distance to the blocked squares (capped like the exact one).
  double footprint_clearance_m = std::numeric_limits<double>::infinity();
  double footprint_clearance_time_s = 0.0;
  // Every figure above is the extremum over ALL `samples`, but a sample is only evaluated
  // where some figure can change (Lipschitz bounds from the hodographs' convex hulls; see
  // SampleTrajectory in trajectory_verification.cc): the counts of evaluated samples and of
  // field lookups.
  int evaluated_samples = 0;
  int clearance_evaluations = 0;
};

struct TrajectoryVerificationReport {
  Status status = Status::kInvalidInput;  // kSuccess when every requested check ran
  std::string message;                    // why not
  bool has_boxes = false;
  bool has_field = false;
  bool has_footprint = false;
  double footprint_radius_m = 0.0;
  ExactChecks exact;
  SampledChecks sampled;
  ContinuityReport continuity;   // full table (see polynomial_trajectory.h)
  Eigen::VectorXd max_jump;      // per order r = 0..continuity_order: max absolute jump
                                 // over the joints, real-time units (0 without joints)
  Eigen::VectorXd start_error;   // per given order: ‖p^(r)(0) − start_state(:, r)‖∞
  Eigen::VectorXd end_error;     // per given order: ‖p^(r)(T) − end_state(:, r)‖∞
};

// Pass/fail thresholds for tests and metrics (issue 5's acceptance values as defaults).
struct VerificationTolerances {
  double corridor_m = 1e-5;        // exact corridor violation, metres
  double limit_relative = 1e-4;    // limit violation, multiples of the limit, judged per
                                   // axis or on the norm by the limits' norm: on the
                                   // hodograph control points (exact) and on the samples
  double min_clearance_m = 0.0;    // sampled clearance must be ≥ this (when a field is given)
  // Exact and sampled footprint distances must be ≥ ρ − this (with a footprint): the control
  // points may leave their boxes by corridor_m, so the default is the same.
  double footprint_m = 1e-5;
  double continuity = 1e-6;        // max jump of every order, real-time units
  double boundary = 1e-6;          // start / end errors of every order
};

class TrajectoryVerifier {
 public:
  explicit TrajectoryVerifier(const TrajectoryVerificationOptions& options = {})
      : options_(options) {}
  const TrajectoryVerificationOptions& options() const { return options_; }

  // Exact checks on the Bezier control points themselves.
  TrajectoryVerificationReport Verify(const BezierTrajectory& trajectory,
                                      const TrajectoryVerificationInput& input) const;
  // Exact checks on each segment's Bernstein form (eq. 6, MonomialToBernstein).
  TrajectoryVerificationReport Verify(const PolynomialTrajectory& trajectory,
                                      const TrajectoryVerificationInput& input) const;

 private:
  TrajectoryVerificationReport Run(const PolynomialTrajectory& trajectory,
                                   const std::vector<Eigen::MatrixXd>& control_points,
                                   const TrajectoryVerificationInput& input) const;

  TrajectoryVerificationOptions options_;
};

// True when every check in `report` meets `tolerances`; otherwise false and the first
// failure in *why (with the number). Checks that did not run are skipped.
bool PassesVerification(const TrajectoryVerificationReport& report,
                        const VerificationTolerances& tolerances, std::string* why);

}  // namespace trajlab
