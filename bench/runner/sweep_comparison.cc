#include "bench/runner/sweep_comparison.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <unordered_map>

#include "bench/runner/report.h"
#include "bench/runner/statistics.h"

namespace trajlab {
namespace {

using nlohmann::json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string Text(const json& row, const std::string& key) {
  return row.contains(key) && row[key].is_string() ? row[key].get<std::string>() : std::string();
}

double Ratio(double other, double base) {
  return std::isnan(other) || std::isnan(base) || !(base > 0.0) ? kNaN : other / base;
}

json Number(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

json FirstIds(const std::vector<std::string>& ids, int max_listed) {
  const std::size_t n = std::min(ids.size(), static_cast<std::size_t>(std::max(0, max_listed)));
  return json(std::vector<std::string>(ids.begin(), ids.begin() + n));
}

}  // namespace

SweepComparison CompareSweeps(const std::vector<json>& base_rows,
                              const std::vector<json>& other_rows) {
  std::unordered_map<std::string, const json*> other_by_id;
  for (const json& row : other_rows) other_by_id[Text(row, "run_id")] = &row;

  SweepComparison c;
  std::vector<std::string> variants;
  std::map<std::string, std::vector<double>> ratios_by_variant;
  std::unordered_map<std::string, bool> in_base;
  for (const json& base : base_rows) {
    const std::string id = Text(base, "run_id");
    in_base[id] = true;
    const auto found = other_by_id.find(id);
    if (found == other_by_id.end()) {
      c.only_in_base.push_back(id);
      continue;
    }
    const json& other = *found->second;
    MatchedRun m;
    m.run_id = id;
    m.base_status = Text(base, "status");
    m.other_status = Text(other, "status");
    const bool both = m.base_status == "success" && m.other_status == "success";
    m.time_ratio = both ? Ratio(RowNumber(other, "total_time_s"), RowNumber(base, "total_time_s"))
                        : kNaN;
    m.snap_ratio = both ? Ratio(RowNumber(other, "metrics.snap_energy"),
                                RowNumber(base, "metrics.snap_energy"))
                        : kNaN;
    const std::string variant = Text(base, "variant");
    if (ratios_by_variant.find(variant) == ratios_by_variant.end()) variants.push_back(variant);
    ratios_by_variant[variant].push_back(m.time_ratio);
    c.matched.push_back(std::move(m));
  }
  for (const json& row : other_rows) {
    const std::string id = Text(row, "run_id");
    if (in_base.find(id) == in_base.end()) c.only_in_other.push_back(id);
  }
  for (const std::string& variant : variants) {
    c.variant_time_ratio.emplace_back(variant, GeometricMean(ratios_by_variant[variant]));
  }
  return c;
}

json SweepComparisonJson(const SweepComparison& c, int max_listed) {
  std::vector<const MatchedRun*> order;
  for (const MatchedRun& m : c.matched) order.push_back(&m);
  // Largest time ratio first; runs without a ratio last.
  std::stable_sort(order.begin(), order.end(), [](const MatchedRun* a, const MatchedRun* b) {
    const double ka = std::isnan(a->time_ratio) ? -1.0 : a->time_ratio;
    const double kb = std::isnan(b->time_ratio) ? -1.0 : b->time_ratio;
    return ka > kb;
  });
  json runs = json::array();
  for (std::size_t i = 0; i < order.size() && static_cast<int>(i) < max_listed; ++i) {
    runs.push_back({{"run_id", order[i]->run_id},
                    {"base_status", order[i]->base_status},
                    {"other_status", order[i]->other_status},
                    {"time_ratio", Number(order[i]->time_ratio)},
                    {"snap_ratio", Number(order[i]->snap_ratio)}});
  }
  json variants = json::array();
  for (const auto& [variant, ratio] : c.variant_time_ratio) {
    variants.push_back({{"variant", variant}, {"time_ratio", Number(ratio)}});
  }
  return {{"matched", c.matched.size()},
          {"runs", runs},
          {"only_in_base_count", c.only_in_base.size()},
          {"only_in_base", FirstIds(c.only_in_base, max_listed)},
          {"only_in_other_count", c.only_in_other.size()},
          {"only_in_other", FirstIds(c.only_in_other, max_listed)},
          {"variants", variants}};
}

}  // namespace trajlab
