#include "bench/runner/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace trajlab {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<double> Finite(const std::vector<double>& values) {
  std::vector<double> out;
  out.reserve(values.size());
  for (double v : values) {
    if (!std::isnan(v)) out.push_back(v);
  }
  return out;
}

// mean(ln(x_i + shift)) back through exp; NaN when a shifted value is not positive.
double LogMean(const std::vector<double>& values, double shift) {
  const std::vector<double> x = Finite(values);
  if (x.empty()) return kNaN;
  double sum = 0.0;
  for (double v : x) {
    if (!(v + shift > 0.0)) return kNaN;
    sum += std::log(v + shift);
  }
  return std::exp(sum / static_cast<double>(x.size()));
}

}  // namespace

double Quantile(std::vector<double> values, double q) {
  values = Finite(values);
  if (values.empty() || !(q >= 0.0 && q <= 1.0)) return kNaN;
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const std::size_t lower = static_cast<std::size_t>(std::floor(position));
  const std::size_t upper = std::min(lower + 1, values.size() - 1);
  const double fraction = position - static_cast<double>(lower);
  return values[lower] + fraction * (values[upper] - values[lower]);
}

double ShiftedGeometricMean(const std::vector<double>& values, double shift) {
  // Equal values are their own mean (exp∘log would leave a rounding residue, e.g. 2e-16 for 0).
  const std::vector<double> x = Finite(values);
  if (!x.empty() && std::all_of(x.begin(), x.end(), [&](double v) { return v == x.front(); })) {
    return x.front() >= 0.0 ? x.front() : kNaN;
  }
  return LogMean(x, shift) - shift;
}

double GeometricMean(const std::vector<double>& values) { return LogMean(values, 0.0); }

double MaxOf(const std::vector<double>& values) {
  const std::vector<double> x = Finite(values);
  return x.empty() ? kNaN : *std::max_element(x.begin(), x.end());
}

double MinOf(const std::vector<double>& values) {
  const std::vector<double> x = Finite(values);
  return x.empty() ? kNaN : *std::min_element(x.begin(), x.end());
}

}  // namespace trajlab
