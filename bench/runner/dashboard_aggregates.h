// The aggregates behind the HTML dashboard (`trajlab report --html`, docs/dashboard.md): box
// statistics of each figure per variant and the Dolan–Moré performance profile. The page embeds
// these, never the rows, so that its size does not grow with the number of runs.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/runner/report.h"

namespace trajlab {

// Tukey box of a sample (NaN values skipped): quartiles by linear interpolation (R type 7,
// statistics.h) and whiskers at the most extreme values within 1.5 IQR of the quartiles.
struct BoxStats {
  int count = 0;  // values that are not NaN; the other fields are NaN when 0
  double min = 0.0;
  double q1 = 0.0;
  double median = 0.0;
  double q3 = 0.0;
  double max = 0.0;
  double lower_whisker = 0.0;
  double upper_whisker = 0.0;
};

BoxStats BoxStatsOf(const std::vector<double>& values);

// One variant's performance profile ρ(τ) = |{instances p : t(p, v) ≤ τ · min_w t(p, w)}| / |P|,
// as the steps of a right-continuous staircase: fraction[i] holds for τ in [tau[i], tau[i+1]).
// P holds the instances at least one variant solved; an instance the variant did not solve
// counts as never within τ, so ρ(∞) is its share of P.
struct PerformanceProfile {
  std::string variant;
  std::vector<double> tau;       // ascending, ≥ 1
  std::vector<double> fraction;  // non-decreasing, in [0, 1]
};

// times[instance][variant] = time of a successful run (instances and variants without a
// successful run are simply absent). One profile per entry of `variants`, in that order; a
// profile with more than `max_points` steps is evaluated at max_points log-spaced τ between 1
// and the largest ratio instead (the page stays small for 100 000 rows).
std::vector<PerformanceProfile> PerformanceProfiles(
    const std::vector<std::string>& variants,
    const std::map<std::string, std::map<std::string, double>>& times, int max_points = 256);

// A figure the dashboard draws per variant: where it is in a row, its title and unit, whether
// it is taken over successful runs only (costs, times) or over every run with a value
// (violations: a failing run shows by how much it misses).
struct DashboardFigure {
  std::string key;    // "total_time_s", "stages.qp.time_s", "metrics.snap_energy", ...
  std::string title;
  std::string unit;
  bool successes_only = true;
};

// total time, each stage's time, QP iterations, duration, snap energy, and every violation
// figure of ViolationFigures().
const std::vector<DashboardFigure>& DashboardFigures();

// Instance of a run: its run id without the variant ("<map>/q<query>/r<repeat>").
std::string InstanceOfRunId(const std::string& run_id);

// Everything the page shows of one sweep: header metadata, the overview table, per figure and
// variant a BoxStats, status counts, and the performance profile of total_time_s.
nlohmann::json SweepAggregatesJson(const std::vector<nlohmann::json>& rows,
                                   const std::vector<VariantSummary>& summaries,
                                   const ReportOptions& options);

}  // namespace trajlab
