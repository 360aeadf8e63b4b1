// The summary statistics of the benchmark report (docs/benchmarks.md). NaN inputs are
// skipped; an empty sample gives NaN.
#pragma once

#include <vector>

namespace trajlab {

// Linear interpolation between order statistics (the "type 7" definition of R and numpy):
// q in [0, 1], position q·(n−1).
double Quantile(std::vector<double> values, double q);
inline double Median(std::vector<double> values) { return Quantile(std::move(values), 0.5); }

// exp(mean(ln(x_i + shift))) − shift (qpbenchmark's shifted geometric mean): a geometric mean
// that small values (below `shift`) cannot dominate. Values must be ≥ 0, shift > 0.
double ShiftedGeometricMean(const std::vector<double>& values, double shift);

// exp(mean(ln x_i)) of positive values (NaN when any is ≤ 0 or none is given).
double GeometricMean(const std::vector<double>& values);

double MaxOf(const std::vector<double>& values);
double MinOf(const std::vector<double>& values);

}  // namespace trajlab
