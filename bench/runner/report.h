// The report of a sweep (`trajlab report DIR`, also written at the end of `trajlab bench`):
// DIR/summary.md and DIR/summary.csv from DIR/runs.jsonl, one entry per variant
// (docs/benchmarks.md, "Reading the summary").
//
// Per variant: runs, successes and statuses; each stage's time and the total as median and
// shifted geometric mean over the SUCCESSFUL runs; cost figures (snap and jerk energy,
// duration, length, turns) as median with the interquartile range over successful runs;
// the worst violation of every verification figure over all runs that produced a
// trajectory; QP iterations and worst residuals; and, qpbenchmark style, the time relative
// to the fastest variant (ratio of total-time shifted geometric means) and the cost relative
// to the best (geometric mean over the instances the variant solved of its snap energy over
// the lowest snap energy any variant reached on that instance).
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace trajlab {

struct ReportOptions {
  double time_shift_s = 1e-3;  // s, > 0: shift of the shifted geometric mean of times

  bool IsValid(std::string* why) const;
};

// Median and spread of one figure.
struct FigureSummary {
  double median = 0.0;  // NaN when no value
  double q1 = 0.0;      // 25 % quantile
  double q3 = 0.0;      // 75 % quantile
  double min = 0.0;
  double max = 0.0;
};

struct VariantSummary {
  std::string variant;
  std::string types;   // "astar/line_of_sight/box_inflation/trapezoidal/bezier_corridor/ipm/min_scale"
  int runs = 0;
  int successes = 0;
  std::map<std::string, int> statuses;  // status name -> rows
  // The most frequent (failed stage, status) among the failures, with its first message:
  // "qp iteration_limit, e.g. qp: admm: iteration limit of 10000 reached (…)".
  std::string common_failure;
  int common_failure_count = 0;
  // stage name ("search", ..., and "total") -> {median, shifted geometric mean}, seconds.
  std::map<std::string, std::pair<double, double>> times;
  std::map<std::string, FigureSummary> figures;  // "snap_energy", "duration_s", ... (successes)
  std::map<std::string, double> worst;           // violation figure -> worst value
  double time_relative = 0.0;  // ≥ 1, NaN without successes
  double cost_relative = 0.0;  // ≥ 1, NaN without successes

  double success_rate() const { return runs > 0 ? static_cast<double>(successes) / runs : 0.0; }
};

// Summaries of `rows` (runs.jsonl rows), variants in order of first appearance.
std::vector<VariantSummary> SummariseRuns(const std::vector<nlohmann::json>& rows,
                                          const ReportOptions& options);

std::string SummaryMarkdown(const std::vector<nlohmann::json>& rows,
                            const std::vector<VariantSummary>& summaries,
                            const ReportOptions& options);
std::string SummaryCsv(const std::vector<VariantSummary>& summaries);

// Writes dir/summary.md and dir/summary.csv of `rows` (dir's runs.jsonl, read by LoadSweep,
// loaded_sweep.h). False with a message when there is no row or a file cannot be written.
bool WriteReport(const std::string& dir, const std::vector<nlohmann::json>& rows,
                 const ReportOptions& options, std::vector<VariantSummary>* summaries,
                 std::string* message);

// The worst-violation figures in report order: {metrics key, how "worst" is taken}.
// "max" for excesses, "min" for min_clearance_m.
const std::vector<std::pair<std::string, std::string>>& ViolationFigures();

// The number at a dotted path of a row ("metrics.snap_energy"); NaN when absent or not a number.
double RowNumber(const nlohmann::json& row, const std::string& dotted_path);

// The distinct values of meta.<key> over the rows, in order of appearance, "; "-separated
// ("unknown" when no row has it).
std::string DistinctMetaValues(const std::vector<nlohmann::json>& rows, const std::string& key);

// The earliest and latest meta.date of the rows ("unknown" when none has one).
std::pair<std::string, std::string> RunDateRange(const std::vector<nlohmann::json>& rows);

// The distinct suite names of the rows, sorted, ", "-separated.
std::string SuiteNames(const std::vector<nlohmann::json>& rows);

}  // namespace trajlab
