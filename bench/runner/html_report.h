// The benchmark dashboard (`trajlab report DIR [DIR2 …] --html OUT.html`, docs/dashboard.md):
// one self-contained HTML file, readable offline from file://, with the chart library (Plotly's
// cartesian bundle, installed by scripts/install-deps.sh) and the data inlined. The data are
// aggregates (dashboard_aggregates.h, sweep_comparison.h) and the saved trajectories of a few
// instances, so that the page's size does not grow with the number of runs.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/runner/loaded_sweep.h"
#include "bench/runner/report.h"

namespace trajlab {

struct HtmlReportOptions {
  std::string out_path;           // OUT.html
  std::string library_path;       // the chart library's JavaScript file, inlined
  int drill_down_instances = 20;  // (map, query) instances with saved trajectories embedded
  int max_listed = 500;           // compared runs and "only in" run ids listed per pair
  ReportOptions report;
};

// The page's data object (every sweep's aggregates, the drill-down, the comparisons).
nlohmann::json DashboardDataJson(const std::vector<LoadedSweep>& sweeps,
                                 const HtmlReportOptions& options);

// The whole page around `data` with the library's text inlined.
std::string DashboardHtml(const nlohmann::json& data, const std::string& library_js);

// Writes the page of `sweeps` (LoadSweeps: what each folder lacked is on the page too). False
// with a message when the library cannot be read or the page cannot be written.
bool WriteHtmlReport(const std::vector<LoadedSweep>& sweeps, const HtmlReportOptions& options,
                     std::string* message);

}  // namespace trajlab
