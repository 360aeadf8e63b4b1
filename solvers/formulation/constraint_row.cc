#include "solvers/formulation/constraint_row.h"

#include <sstream>

namespace trajlab {
namespace {

const char* KindName(RowLabel::Kind kind) {
  switch (kind) {
    case RowLabel::Kind::kCorridor: return "corridor";
    case RowLabel::Kind::kVelocity: return "velocity";
    case RowLabel::Kind::kAcceleration: return "acceleration";
    case RowLabel::Kind::kJerk: return "jerk";
    case RowLabel::Kind::kStart: return "start";
    case RowLabel::Kind::kEnd: return "end";
    case RowLabel::Kind::kContinuity: return "continuity";
  }
  return "?";
}

}  // namespace

const char* AxisName(int axis) {
  static const char* const kNames[] = {"x", "y", "z"};
  return axis >= 0 && axis < 3 ? kNames[axis] : "axis";
}

std::string DescribeRow(const RowLabel& label) {
  std::ostringstream os;
  switch (label.kind) {
    case RowLabel::Kind::kCorridor:
    case RowLabel::Kind::kVelocity:
    case RowLabel::Kind::kAcceleration:
    case RowLabel::Kind::kJerk:
      os << "segment " << label.segment << ", " << KindName(label.kind) << " ";
      if (label.face >= 0 && label.kind != RowLabel::Kind::kCorridor) {
        os << "norm (polygon row " << label.face << ")";
      } else {
        os << AxisName(label.axis);
      }
      os << ", control point " << label.index;
      break;
    case RowLabel::Kind::kStart:
    case RowLabel::Kind::kEnd:
      os << KindName(label.kind) << " state, derivative " << label.index << ", "
         << AxisName(label.axis);
      break;
    case RowLabel::Kind::kContinuity:
      os << "joint " << label.segment << "|" << label.segment + 1 << ", continuity of order "
         << label.index << ", " << AxisName(label.axis);
      break;
  }
  return os.str();
}

}  // namespace trajlab
