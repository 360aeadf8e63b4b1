// The robot's kinematic limits, shared by every stage that plans with them (time allocation,
// corridor, trajectory formulations, verification). The paper's robot: v_max = a_max = 0.25
// (§3), each bounding every axis (eq. 8). With norm = kEuclidean the same numbers bound the
// Euclidean norm of the velocity, acceleration (and jerk) vector instead.
#pragma once

#include <string>
#include <vector>

namespace trajlab {

// What a limit bounds: each component, or the length of the vector.
enum class LimitNorm {
  kAxis,       // |v_d| ≤ v_max on every axis d (eq. 8 as in the paper); a 2-D curve may then
               // reach √2·v_max in norm along a diagonal
  kEuclidean,  // ‖v‖₂ ≤ v_max (2-D only). Linear formulations enforce it conservatively: see
               // polygon_sides and solvers/formulation/limit_polygon.h
};

// "axis" / "euclidean": the config values of robot.limits.
const char* LimitNormName(LimitNorm norm);
const std::vector<std::string>& LimitNormNames();
// false when `name` is none of LimitNormNames().
bool ParseLimitNorm(const std::string& name, LimitNorm* norm);

struct KinematicLimits {
  double v_max = 0.0;  // maximum speed, m/s; must be > 0
  double a_max = 0.0;  // maximum acceleration, m/s²; must be > 0
  double j_max = 0.0;  // maximum jerk, m/s³; 0 = unset (no jerk limit), otherwise > 0
  LimitNorm norm = LimitNorm::kAxis;  // what each limit bounds (per axis or the norm)
  // norm = kEuclidean: a formulation with linear rows keeps each hodograph control point in
  // the regular polygon with this many sides INSCRIBED in the disc of radius limit (convex
  // hull ⇒ the whole curve's norm ≤ limit), which gives up at most a factor cos(π/K) of the
  // limit in the directions of the faces' midpoints (K = 16: 1.9 %). Ignored with kAxis.
  int polygon_sides = 16;

  static constexpr int kMinPolygonSides = 4;     // the smallest polygon symmetric about the
                                                 // origin (the triangle keeps only half the
                                                 // limit in three directions)
  static constexpr int kMaxPolygonSides = 1024;  // cos(π/1024) = 1 − 4.7e-6: finer buys nothing

  bool has_jerk_limit() const { return j_max > 0.0; }
  bool euclidean() const { return norm == LimitNorm::kEuclidean; }

  // Every limit multiplied by `factor` (an unset jerk limit stays unset; norm and polygon
  // unchanged).
  KinematicLimits Scaled(double factor) const;

  // Returns false and says which limit is wrong (non-finite, non-positive, negative j_max,
  // polygon_sides outside kMinPolygonSides..kMaxPolygonSides).
  bool IsValid(std::string* why) const;
};

}  // namespace trajlab
