#include "core/kinematic_limits.h"

#include <cmath>
#include <sstream>

namespace trajlab {
namespace {

std::string Describe(const char* name, double value, const char* requirement) {
  std::ostringstream text;
  text << name << " must be " << requirement << ", got " << value;
  return text.str();
}

}  // namespace

const char* LimitNormName(LimitNorm norm) {
  return norm == LimitNorm::kEuclidean ? "euclidean" : "axis";
}

const std::vector<std::string>& LimitNormNames() {
  static const std::vector<std::string> names = {"axis", "euclidean"};
  return names;
}

bool ParseLimitNorm(const std::string& name, LimitNorm* norm) {
  if (name == "axis") {
    *norm = LimitNorm::kAxis;
  } else if (name == "euclidean") {
    *norm = LimitNorm::kEuclidean;
  } else {
    return false;
  }
  return true;
}

KinematicLimits KinematicLimits::Scaled(double factor) const {
  KinematicLimits scaled = *this;
  scaled.v_max *= factor;
  scaled.a_max *= factor;
  scaled.j_max *= factor;  // 0 (unset) stays 0
  return scaled;
}

bool KinematicLimits::IsValid(std::string* why) const {
  std::string reason;
  if (!std::isfinite(v_max) || v_max <= 0.0) {
    reason = Describe("v_max", v_max, "positive and finite");
  } else if (!std::isfinite(a_max) || a_max <= 0.0) {
    reason = Describe("a_max", a_max, "positive and finite");
  } else if (!std::isfinite(j_max) || j_max < 0.0) {
    reason = Describe("j_max", j_max, "positive and finite, or 0 for no jerk limit");
  } else if (polygon_sides < kMinPolygonSides || polygon_sides > kMaxPolygonSides) {
    std::ostringstream text;
    text << "polygon_sides must lie in " << kMinPolygonSides << ".." << kMaxPolygonSides
         << ", got " << polygon_sides;
    reason = text.str();
  }
  if (reason.empty()) return true;
  if (why != nullptr) *why = reason;
  return false;
}

}  // namespace trajlab
