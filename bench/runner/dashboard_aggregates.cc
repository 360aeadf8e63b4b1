#include "bench/runner/dashboard_aggregates.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bench/runner/statistics.h"
#include "bench/pipeline/pipeline.h"

namespace trajlab {
namespace {

using nlohmann::json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfinity = std::numeric_limits<double>::infinity();

std::string Text(const json& node, const std::string& key) {
  return node.is_object() && node.contains(key) && node[key].is_string()
             ? node[key].get<std::string>()
             : std::string();
}

// NaN and ±inf are not JSON: the page reads null as "no value".
json Number(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

json BoxJson(const BoxStats& b) {
  return {{"n", b.count},       {"min", Number(b.min)},
          {"q1", Number(b.q1)}, {"median", Number(b.median)},
          {"q3", Number(b.q3)}, {"max", Number(b.max)},
          {"lower_whisker", Number(b.lower_whisker)},
          {"upper_whisker", Number(b.upper_whisker)}};
}

json HeaderJson(const std::vector<json>& rows) {
  const auto [first_date, last_date] = RunDateRange(rows);
  return {{"suite", SuiteNames(rows)},
          {"trajlab_version", DistinctMetaValues(rows, "trajlab_version")},
          {"git_hash", DistinctMetaValues(rows, "git_hash")},
          {"compiler", DistinctMetaValues(rows, "compiler")},
          {"build_type", DistinctMetaValues(rows, "build_type")},
          {"sanitized", DistinctMetaValues(rows, "sanitized")},
          {"cpu_model", DistinctMetaValues(rows, "cpu_model")},
          {"hardware_threads", DistinctMetaValues(rows, "hardware_threads")},
          {"hostname", DistinctMetaValues(rows, "hostname")},
          {"first_date", first_date},
          {"last_date", last_date},
          {"rows", rows.size()}};
}

json OverviewJson(const VariantSummary& s) {
  json worst = json::object();
  for (const auto& [key, value] : s.worst) worst[key] = Number(value);
  return {{"variant", s.variant},
          {"types", s.types},
          {"runs", s.runs},
          {"successes", s.successes},
          {"success_rate", s.success_rate()},
          {"total_median_s", Number(s.times.at("total").first)},
          {"total_sgm_s", Number(s.times.at("total").second)},
          {"time_relative", Number(s.time_relative)},
          {"snap_energy_median", Number(s.figures.at("snap_energy").median)},
          {"duration_median_s", Number(s.figures.at("duration_s").median)},
          {"qp_iterations_median", Number(s.figures.at("qp_iterations").median)},
          {"cost_relative", Number(s.cost_relative)},
          {"common_failure", s.common_failure},
          {"common_failure_count", s.common_failure_count},
          {"worst", worst}};
}

}  // namespace

BoxStats BoxStatsOf(const std::vector<double>& values) {
  std::vector<double> v;
  for (double x : values) {
    if (!std::isnan(x)) v.push_back(x);
  }
  BoxStats b;
  b.count = static_cast<int>(v.size());
  if (v.empty()) {
    b.min = b.q1 = b.median = b.q3 = b.max = b.lower_whisker = b.upper_whisker = kNaN;
    return b;
  }
  std::sort(v.begin(), v.end());
  b.min = v.front();
  b.max = v.back();
  b.q1 = Quantile(v, 0.25);
  b.median = Quantile(v, 0.5);
  b.q3 = Quantile(v, 0.75);
  const double reach = 1.5 * (b.q3 - b.q1);
  b.lower_whisker = *std::lower_bound(v.begin(), v.end(), b.q1 - reach);
  b.upper_whisker = *(std::upper_bound(v.begin(), v.end(), b.q3 + reach) - 1);
  return b;
}

std::vector<PerformanceProfile> PerformanceProfiles(
    const std::vector<std::string>& variants,
    const std::map<std::string, std::map<std::string, double>>& times, int max_points) {
  // Ratios to the instance's best time; an unsolved instance is +inf for that variant.
  std::map<std::string, std::vector<double>> ratios;
  int instances = 0;
  for (const auto& [instance, by_variant] : times) {
    double best = kInfinity;
    for (const auto& [variant, t] : by_variant) best = std::min(best, t);
    if (!(best < kInfinity)) continue;
    ++instances;
    for (const std::string& variant : variants) {
      const auto it = by_variant.find(variant);
      double ratio = kInfinity;
      if (it != by_variant.end()) {
        // A zero best time (a clock too coarse) makes equal times ratio 1, others unbounded.
        ratio = best > 0.0 ? it->second / best : (it->second == best ? 1.0 : kInfinity);
      }
      ratios[variant].push_back(ratio);
    }
  }
  double largest = 1.0;
  for (auto& [variant, r] : ratios) {
    std::sort(r.begin(), r.end());
    for (double x : r) {
      if (x < kInfinity) largest = std::max(largest, x);
    }
  }

  std::vector<PerformanceProfile> out;
  for (const std::string& variant : variants) {
    PerformanceProfile p;
    p.variant = variant;
    const std::vector<double>& r = ratios[variant];
    const auto finite_end = std::lower_bound(r.begin(), r.end(), kInfinity);
    std::vector<double> steps(r.begin(), finite_end);
    steps.erase(std::unique(steps.begin(), steps.end()), steps.end());
    if (static_cast<int>(steps.size()) > max_points && max_points >= 2) {
      steps.clear();
      for (int i = 0; i < max_points; ++i) {
        steps.push_back(std::pow(largest, static_cast<double>(i) / (max_points - 1)));
      }
    }
    for (double tau : steps) {
      const auto within = std::upper_bound(r.begin(), r.end(), tau) - r.begin();
      p.tau.push_back(tau);
      p.fraction.push_back(static_cast<double>(within) / instances);
    }
    out.push_back(std::move(p));
  }
  return out;
}

const std::vector<DashboardFigure>& DashboardFigures() {
  static const std::vector<DashboardFigure> figures = [] {
    std::vector<DashboardFigure> f = {{"total_time_s", "total time", "s", true}};
    for (const std::string& stage : StageNames()) {
      f.push_back({"stages." + stage + ".time_s", stage + " time", "s", true});
    }
    f.push_back({"qp.iterations", "QP iterations", "", true});
    f.push_back({"metrics.duration_s", "trajectory duration", "s", true});
    f.push_back({"metrics.snap_energy", "snap energy", "m²/s⁷", true});
    const std::map<std::string, std::pair<std::string, std::string>> violation_names = {
        {"corridor_violation_m", {"corridor excess, exact", "m"}},
        {"corridor_distance_m", {"corridor excess, sampled", "m"}},
        {"min_clearance_m", {"min clearance", "m"}},
        {"velocity_axis_ratio_exact", {"v / v_max per axis, exact", ""}},
        {"velocity_norm_ratio", {"‖v‖ / v_max", ""}},
        {"acceleration_axis_ratio_exact", {"a / a_max per axis, exact", ""}},
        {"acceleration_norm_ratio", {"‖a‖ / a_max", ""}},
        {"continuity_max_jump", {"continuity jump", ""}},
        {"boundary_error", {"boundary error", "m"}}};
    for (const auto& [key, how] : ViolationFigures()) {
      const auto named = violation_names.find(key);
      const std::string title = named != violation_names.end() ? named->second.first : key;
      const std::string unit = named != violation_names.end() ? named->second.second : "";
      f.push_back({"metrics." + key, title, unit, false});
    }
    return f;
  }();
  return figures;
}

std::string InstanceOfRunId(const std::string& run_id) {
  const std::size_t slash = run_id.find('/');
  return slash == std::string::npos ? run_id : run_id.substr(slash + 1);
}

json SweepAggregatesJson(const std::vector<json>& rows,
                         const std::vector<VariantSummary>& summaries,
                         const ReportOptions& options) {
  std::vector<std::string> variants;
  for (const VariantSummary& s : summaries) variants.push_back(s.variant);

  // figure key -> variant -> values
  std::map<std::string, std::map<std::string, std::vector<double>>> samples;
  std::map<std::string, std::map<std::string, double>> total_times;  // instance -> variant
  for (const json& row : rows) {
    const std::string variant = Text(row, "variant");
    const bool success = Text(row, "status") == "success";
    for (const DashboardFigure& f : DashboardFigures()) {
      if (success || !f.successes_only) samples[f.key][variant].push_back(RowNumber(row, f.key));
    }
    if (success) {
      const double t = RowNumber(row, "total_time_s");
      if (!std::isnan(t)) total_times[InstanceOfRunId(Text(row, "run_id"))][variant] = t;
    }
  }

  json out;
  out["header"] = HeaderJson(rows);
  out["time_shift_s"] = options.time_shift_s;
  out["overview"] = json::array();
  out["statuses"] = json::object();
  for (const VariantSummary& s : summaries) {
    out["overview"].push_back(OverviewJson(s));
    out["statuses"][s.variant] = s.statuses;
  }
  out["distributions"] = json::object();
  for (const DashboardFigure& f : DashboardFigures()) {
    json per_variant = json::object();
    for (const std::string& variant : variants) {
      per_variant[variant] = BoxJson(BoxStatsOf(samples[f.key][variant]));
    }
    out["distributions"][f.key] = per_variant;
  }
  out["profile"] = json::array();
  for (const PerformanceProfile& p : PerformanceProfiles(variants, total_times)) {
    out["profile"].push_back({{"variant", p.variant}, {"tau", p.tau}, {"fraction", p.fraction}});
  }
  out["profile_instances"] = total_times.size();
  return out;
}

}  // namespace trajlab
