// Two sweeps side by side (`trajlab report BASE OTHER --html`, docs/dashboard.md): the runs
// they share, matched by run id, with the per-run ratios other / base of total time and snap
// energy, and the run ids that exist in only one of them.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace trajlab {

struct MatchedRun {
  std::string run_id;
  std::string base_status;
  std::string other_status;
  double time_ratio = 0.0;  // other total_time_s / base total_time_s; NaN unless both succeeded
  double snap_ratio = 0.0;  // other snap energy / base snap energy; NaN unless both succeeded
};

struct SweepComparison {
  std::vector<MatchedRun> matched;         // in the base sweep's row order
  std::vector<std::string> only_in_base;   // run ids, in row order
  std::vector<std::string> only_in_other;
  // Per variant, the geometric mean of time_ratio over the matched runs both solved.
  std::vector<std::pair<std::string, double>> variant_time_ratio;
};

SweepComparison CompareSweeps(const std::vector<nlohmann::json>& base_rows,
                              const std::vector<nlohmann::json>& other_rows);

// The comparison as the page embeds it: every count, at most `max_listed` matched runs (those
// with the largest time ratio first: the regressions) and run ids of each "only in" list.
nlohmann::json SweepComparisonJson(const SweepComparison& comparison, int max_listed);

}  // namespace trajlab
