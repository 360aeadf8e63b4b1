#include "bench/runner/html_report.h"

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "bench/runner/dashboard_aggregates.h"
#include "bench/runner/dashboard_page_js.h"
#include "bench/runner/sweep_comparison.h"
#include "bench/runner/trajectory_record.h"

namespace trajlab {
namespace {

using nlohmann::json;

// The first `count` instances of repeat 0, in row order.
std::vector<std::string> DrillDownInstances(const std::vector<json>& rows, int count) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const json& row : rows) {
    if (static_cast<int>(out.size()) >= count) break;
    const std::string instance = InstanceOfRunId(row.value("run_id", std::string()));
    if (instance.size() < 3 || instance.compare(instance.size() - 3, 3, "/r0") != 0) continue;
    if (seen.insert(instance).second) out.push_back(instance);
  }
  return out;
}

json DrillDownJson(const std::vector<LoadedSweep>& sweeps, int count) {
  std::vector<std::string> instances;
  for (const LoadedSweep& s : sweeps) {
    if (!s.rows.empty()) {
      instances = DrillDownInstances(s.rows, count);
      break;
    }
  }
  const std::set<std::string> wanted(instances.begin(), instances.end());
  json maps = json::object();
  std::map<std::string, json> runs_by_instance;
  std::vector<std::string> without;  // sweeps that saved no trajectories
  for (const LoadedSweep& s : sweeps) {
    if (wanted.empty()) break;  // --drill-down 0, or no rows: nothing to look for
    SavedTrajectories saved = ReadSavedTrajectories(s.dir, wanted);
    if (saved.runs.empty()) without.push_back(s.label);
    for (auto it = saved.maps.begin(); it != saved.maps.end(); ++it) {
      if (!maps.contains(it.key())) maps[it.key()] = it.value();
    }
    for (json& run : saved.runs) {
      run["sweep"] = s.label;
      runs_by_instance[InstanceOfRunId(run["run_id"].get<std::string>())].push_back(std::move(run));
    }
  }
  json list = json::array();
  for (const std::string& instance : instances) {
    const auto found = runs_by_instance.find(instance);
    if (found == runs_by_instance.end()) continue;
    list.push_back({{"instance", instance},
                    {"map", found->second.front().value("map", "")},
                    {"runs", found->second}});
  }
  return {{"maps", maps}, {"instances", list}, {"sweeps_without_trajectories", without}};
}

// The few characters that are markup in HTML text.
std::string HtmlText(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

json DashboardDataJson(const std::vector<LoadedSweep>& sweeps, const HtmlReportOptions& options) {
  json data;
  data["figures"] = json::array();
  for (const DashboardFigure& f : DashboardFigures()) {
    data["figures"].push_back({{"key", f.key},
                               {"title", f.title},
                               {"unit", f.unit},
                               {"successes_only", f.successes_only}});
  }
  data["sweeps"] = json::array();
  for (const LoadedSweep& s : sweeps) {
    json sweep = SweepAggregatesJson(s.rows, SummariseRuns(s.rows, options.report), options.report);
    sweep["label"] = s.label;
    sweep["dir"] = s.dir;
    sweep["warnings"] = s.warnings;
    data["sweeps"].push_back(std::move(sweep));
  }
  data["drilldown"] = DrillDownJson(sweeps, options.drill_down_instances);
  data["comparisons"] = json::array();
  for (std::size_t i = 1; i < sweeps.size(); ++i) {
    json c = SweepComparisonJson(CompareSweeps(sweeps[0].rows, sweeps[i].rows), options.max_listed);
    c["base"] = sweeps[0].label;
    c["other"] = sweeps[i].label;
    data["comparisons"].push_back(std::move(c));
  }
  return data;
}

std::string DashboardHtml(const json& data, const std::string& library_js) {
  // Inside <script>, "</" could end the element early: JSON allows "<\/" for it.
  std::string data_text = data.dump(-1, ' ', false, json::error_handler_t::replace);
  for (std::size_t at = data_text.find("</"); at != std::string::npos; at = data_text.find("</", at + 3)) {
    data_text.insert(at + 1, "\\");
  }
  std::string title = "trajlab benchmark dashboard";
  const json::json_pointer first_suite("/sweeps/0/header/suite");
  if (data.contains(first_suite) && data.at(first_suite).is_string()) {
    title += ": " + data.at(first_suite).get<std::string>();
  }
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
       << HtmlText(title) << "</title>\n<style>\n"
       << "body{font-family:sans-serif;margin:1em 2em;color:#222}"
          "h1{font-size:1.5em}h2{font-size:1.2em;margin-top:1.6em;border-bottom:1px solid #ccc}"
          "table{border-collapse:collapse;font-size:.85em;margin:.5em 0}"
          "th,td{border:1px solid #ccc;padding:2px 6px;text-align:right}"
          "th{background:#f0f0f0;cursor:pointer}td:first-child,th:first-child{text-align:left}"
          ".warning{color:#a00}.charts{display:flex;flex-wrap:wrap}"
          ".chart{width:460px;height:320px;margin:4px}.wide{width:940px;height:420px}"
          ".column{display:flex;flex-direction:column}section{padding-bottom:.8em}"
          ".note{color:#555;font-size:.85em}\n"
       << "</style>\n</head>\n<body>\n<div id=\"dashboard\"></div>\n"
       << "<script>\n" << library_js << "\n</script>\n"
       << "<script type=\"application/json\" id=\"dashboard-data\">" << data_text << "</script>\n"
       << "<script>\n" << kDashboardPageJs << "\n</script>\n</body>\n</html>\n";
  return html.str();
}

bool WriteHtmlReport(const std::vector<LoadedSweep>& sweeps, const HtmlReportOptions& options,
                     std::string* message) {
  if (!options.report.IsValid(message)) return false;
  std::ifstream library(options.library_path, std::ios::binary);
  if (!library) {
    *message = "the chart library is not at '" + options.library_path +
               "' (Plotly's cartesian bundle: scripts/install-deps.sh installs it; configure "
               "with -DTRAJLAB_PLOTLY_JS=FILE for another copy)";
    return false;
  }
  std::string library_js((std::istreambuf_iterator<char>(library)), std::istreambuf_iterator<char>());
  for (std::size_t at = library_js.find("</script"); at != std::string::npos;
       at = library_js.find("</script", at + 2)) {
    library_js.insert(at + 1, "\\");  // "<\/script" means the same inside JavaScript text
  }
  const std::string page = DashboardHtml(DashboardDataJson(sweeps, options), library_js);
  std::ofstream out(options.out_path, std::ios::binary | std::ios::trunc);
  out << page;
  if (!out) {
    *message = "cannot write '" + options.out_path + "'";
    return false;
  }
  return true;
}

}  // namespace trajlab
