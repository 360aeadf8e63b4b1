// What one row of a trajectory QP constrains (corridor, a limit on a hodograph, a boundary
// state, continuity at a joint), and a row that an infeasibility's evidence points at: the
// vocabulary of messages and of the infeasibility report, shared by every formulation and
// by whatever lengthens durations from that evidence.
#pragma once

#include <string>

namespace trajlab {

struct RowLabel {
  enum class Kind { kCorridor, kVelocity, kAcceleration, kJerk, kStart, kEnd, kContinuity };
  Kind kind = Kind::kCorridor;
  int segment = 0;  // segment j (for kContinuity: the joint between j and j + 1)
  int axis = 0;     // d
  int index = 0;    // control point i (corridor, hodographs) or derivative order r
  // A hodograph row of a Euclidean limit (robot.limits: euclidean): which row of the
  // limit polygon (solvers/formulation/limit_polygon.h) it is; `axis` is then unused.
  // -1: a per-axis row (or not a hodograph row).
  int face = -1;
  bool is_equality() const {
    return kind == Kind::kStart || kind == Kind::kEnd || kind == Kind::kContinuity;
  }
};

// "x", "y", "z" ("axis" beyond three dimensions).
const char* AxisName(int axis);

// "segment 3, velocity y, control point 2", "segment 3, velocity norm (polygon row 5),
// control point 2", "joint 4|5, continuity of order 1, x", ...
std::string DescribeRow(const RowLabel& label);

// One row of an infeasible QP that the evidence points at.
struct TightConstraint {
  int row = 0;
  RowLabel label;
  double weight = 0.0;     // |y_row| / max |y| over the inequality rows (certificate), or 0
  double violation = 0.0;  // how far the returned x violates the row, in the row's units (m)
  std::string description;  // DescribeRow(label)
};

}  // namespace trajlab
