#include "solvers/formulation/limit_polygon.h"

#include <algorithm>
#include <cmath>

namespace trajlab {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

Eigen::Vector2d LimitPolygonNormal(int sides, int face) {
  const int k = ((face % sides) + sides) % sides;
  const double angle = (2.0 * k + 1.0) * kPi / sides;
  return Eigen::Vector2d(std::cos(angle), std::sin(angle));
}

double LimitPolygonInradius(int sides) { return std::cos(kPi / sides); }

std::vector<LimitPolygonRow> LimitPolygonRows(int sides) {
  std::vector<LimitPolygonRow> rows;
  const bool even = sides % 2 == 0;
  const int count = even ? sides / 2 : sides;
  rows.reserve(count);
  for (int k = 0; k < count; ++k) rows.push_back({LimitPolygonNormal(sides, k), even});
  return rows;
}

double LimitPolygonRatio(int sides, double radius, const Eigen::Vector2d& h) {
  double largest = -INFINITY;
  for (int k = 0; k < sides; ++k) largest = std::max(largest, LimitPolygonNormal(sides, k).dot(h));
  return largest / (radius * LimitPolygonInradius(sides));
}

}  // namespace trajlab
