// How much shorter each segment of a Bezier trajectory could be with the same shape, to first
// order: the slack of its hodograph control points against the kinematic limits (eq. 8).
//
// Scaling the duration of one segment by σ with the same control points c multiplies its
// velocity hodograph's control points n(c_{i+1} − c_i)/T by 1/σ and the acceleration
// hodograph's by 1/σ². So with u_v = max_i |v_i| / v_max and u_a = max_i |a_i| / a_max (per
// axis, or the limit polygon's ratio with Euclidean limits) the segment keeps its limits for
// every σ ≥ max(u_v, √u_a): that σ is its retiming ratio. It ignores what couples the
// segments (continuity, eq. 10) and that the QP re-shapes the curve at new durations, so it is
// a proposal that a solve must confirm, not a guarantee (TimeOptimizer min_time).
#pragma once

#include <vector>

#include "core/bezier_trajectory.h"
#include "core/kinematic_limits.h"

namespace trajlab {

// One ratio per segment, ≥ 0: max(u_v, √u_a) as above (a limit ≤ 0 is not used). A value
// above 1 means the segment already exceeds a limit.
std::vector<double> RetimingRatios(const BezierTrajectory& trajectory,
                                   const KinematicLimits& limits);

}  // namespace trajlab
