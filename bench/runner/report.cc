#include "bench/runner/report.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "bench/runner/statistics.h"
#include "bench/pipeline/pipeline.h"

namespace trajlab {
namespace {

using nlohmann::json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// row[key], or null when absent (operator[] on a const json must not see a missing key).
const json& Child(const json& node, const std::string& key) {
  static const json kNull;
  return node.is_object() && node.contains(key) ? node[key] : kNull;
}

std::string Text(const json& row, const std::string& key) {
  return row.contains(key) && row[key].is_string() ? row[key].get<std::string>() : std::string();
}

// The figures summarised over successful runs: {row path, column name}.
const std::vector<std::pair<std::string, std::string>>& CostFigures() {
  static const std::vector<std::pair<std::string, std::string>> figures = {
      {"metrics.snap_energy", "snap_energy"},   {"metrics.jerk_energy", "jerk_energy"},
      {"metrics.duration_s", "duration_s"},     {"metrics.length_m", "length_m"},
      {"metrics.steep_turns", "steep_turns"},   {"metrics.smooth_turns", "smooth_turns"},
      {"metrics.overshoot_m", "overshoot_m"},   {"qp.iterations", "qp_iterations"},
      {"qp.tries", "qp_retries"}};
  return figures;
}

std::string Format(double value, const char* format = "%.4g") {
  if (std::isnan(value)) return "—";
  char text[64];
  std::snprintf(text, sizeof(text), format, value);
  return text;
}

std::string Ms(double seconds) { return Format(seconds * 1e3, "%.3g"); }

std::string Spread(const FigureSummary& f) {
  if (std::isnan(f.median)) return "—";
  return Format(f.median) + " [" + Format(f.q1) + ", " + Format(f.q3) + "]";
}

std::string CsvCell(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// Round-trip precision: the CSV is data for further analysis, and a median of two samples
// printed with 9 digits was off by up to 5e-9 relative from the value it summarises.
std::string CsvNumber(double value) {
  if (std::isnan(value)) return "";
  char text[64];
  std::snprintf(text, sizeof(text), "%.17g", value);
  return text;
}

}  // namespace

double RowNumber(const json& row, const std::string& path) {
  const json* node = &row;
  std::size_t begin = 0;
  while (begin <= path.size()) {
    const std::size_t dot = std::min(path.find('.', begin), path.size());
    const std::string key = path.substr(begin, dot - begin);
    if (!node->is_object() || !node->contains(key)) return kNaN;
    node = &(*node)[key];
    begin = dot + 1;
  }
  return node->is_number() ? node->get<double>() : kNaN;
}

std::string DistinctMetaValues(const std::vector<json>& rows, const std::string& key) {
  std::vector<std::string> seen;
  for (const json& row : rows) {
    const json& v = Child(Child(row, "meta"), key);
    if (v.is_null()) continue;
    const std::string text = v.is_string() ? v.get<std::string>() : v.dump();
    if (std::find(seen.begin(), seen.end(), text) == seen.end()) seen.push_back(text);
  }
  std::string out;
  for (const std::string& s : seen) out += (out.empty() ? "" : "; ") + s;
  return out.empty() ? "unknown" : out;
}

std::pair<std::string, std::string> RunDateRange(const std::vector<json>& rows) {
  std::string first = "unknown", last = "unknown";
  for (const json& row : rows) {
    const std::string date = Text(Child(row, "meta"), "date");
    if (date.empty()) continue;
    if (first == "unknown" || date < first) first = date;
    if (last == "unknown" || date > last) last = date;
  }
  return {first, last};
}

std::string SuiteNames(const std::vector<json>& rows) {
  std::set<std::string> suites;
  for (const json& row : rows) suites.insert(Text(row, "suite"));
  std::string names;
  for (const std::string& s : suites) names += (names.empty() ? "" : ", ") + s;
  return names;
}

bool ReportOptions::IsValid(std::string* why) const {
  if (!(time_shift_s > 0.0) || !std::isfinite(time_shift_s)) {
    if (why) *why = "time_shift_s must be a finite number > 0";
    return false;
  }
  return true;
}

const std::vector<std::pair<std::string, std::string>>& ViolationFigures() {
  static const std::vector<std::pair<std::string, std::string>> figures = {
      {"corridor_violation_m", "max"},          {"corridor_distance_m", "max"},
      {"min_clearance_m", "min"},               {"velocity_axis_ratio_exact", "max"},
      {"velocity_norm_ratio", "max"},           {"acceleration_axis_ratio_exact", "max"},
      {"acceleration_norm_ratio", "max"},       {"continuity_max_jump", "max"},
      {"boundary_error", "max"}};
  return figures;
}

std::vector<VariantSummary> SummariseRuns(const std::vector<json>& rows,
                                          const ReportOptions& options) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<const json*>> by_variant;
  for (const json& row : rows) {
    const std::string variant = Text(row, "variant");
    if (by_variant.find(variant) == by_variant.end()) order.push_back(variant);
    by_variant[variant].push_back(&row);
  }
  std::vector<std::string> stages = StageNames();
  stages.push_back("total");
  // Instance (map/query/repeat) -> variant -> snap energy of its successful run.
  std::map<std::string, std::map<std::string, double>> instance_cost;

  std::vector<VariantSummary> out;
  for (const std::string& variant : order) {
    VariantSummary s;
    s.variant = variant;
    std::map<std::string, std::vector<double>> stage_times, figures, worst;
    std::map<std::string, int> failures;
    std::map<std::string, std::string> failure_example;
    for (const json* row : by_variant[variant]) {
      ++s.runs;
      const std::string status = Text(*row, "status");
      ++s.statuses[status];
      if (s.types.empty()) {
        for (const char* stage : {"search", "simplify", "corridor", "timealloc", "formulation", "qp"}) {
          s.types += (s.types.empty() ? "" : "/") + Text(Child(Child(*row, "stages"), stage), "type");
        }
        // The time optimiser (rows before it was recorded have none).
        const std::string timeopt = Text(Child(*row, "timeopt"), "type");
        if (!timeopt.empty()) s.types += "/" + timeopt;
      }
      const bool success = status == "success";
      // Failures grouped by stage and status (messages carry numbers); one message quoted.
      if (!success) {
        const std::string group = Text(*row, "failed_stage") + " " + status;
        if (failures[group]++ == 0) failure_example[group] = Text(*row, "message");
      }
      // Violations: every run with a trajectory (a failing verification shows by how much).
      for (const auto& [key, how] : ViolationFigures()) {
        worst[key].push_back(RowNumber(*row, "metrics." + key));
      }
      worst["qp_primal_residual"].push_back(RowNumber(*row, "qp.primal_residual"));
      worst["qp_dual_residual"].push_back(RowNumber(*row, "qp.dual_residual"));
      if (!success) continue;
      ++s.successes;
      for (const std::string& stage : stages) {
        stage_times[stage].push_back(stage == "total" ? RowNumber(*row, "total_time_s")
                                                      : RowNumber(*row, "stages." + stage + ".time_s"));
      }
      for (const auto& [path, name] : CostFigures()) figures[name].push_back(RowNumber(*row, path));
      const std::string instance = Text(Child(*row, "map"), "name") + "/q" +
                                   Child(Child(*row, "query"), "index").dump();
      instance_cost[instance].emplace(variant, RowNumber(*row, "metrics.snap_energy"));
    }
    for (const std::string& stage : stages) {
      s.times[stage] = {Median(stage_times[stage]),
                        ShiftedGeometricMean(stage_times[stage], options.time_shift_s)};
    }
    for (const auto& [path, name] : CostFigures()) {
      const std::vector<double>& v = figures[name];
      s.figures[name] = {Median(v), Quantile(v, 0.25), Quantile(v, 0.75), MinOf(v), MaxOf(v)};
    }
    for (const auto& [key, how] : ViolationFigures()) {
      s.worst[key] = how == "min" ? MinOf(worst[key]) : MaxOf(worst[key]);
    }
    s.worst["qp_primal_residual"] = MaxOf(worst["qp_primal_residual"]);
    s.worst["qp_dual_residual"] = MaxOf(worst["qp_dual_residual"]);
    for (const auto& [failure, count] : failures) {
      if (count > s.common_failure_count) {
        s.common_failure = failure + ", e.g. " + failure_example[failure];
        s.common_failure_count = count;
      }
    }
    out.push_back(std::move(s));
  }

  // qpbenchmark-style relative figures.
  double best_time = kNaN;
  for (const VariantSummary& s : out) {
    const double t = s.times.at("total").second;
    if (!std::isnan(t) && (std::isnan(best_time) || t < best_time)) best_time = t;
  }
  for (VariantSummary& s : out) {
    s.time_relative = s.times.at("total").second / best_time;
    std::vector<double> ratios;
    for (const auto& [instance, costs] : instance_cost) {
      const auto mine = costs.find(s.variant);
      if (mine == costs.end()) continue;
      double best = kNaN;
      for (const auto& [v, c] : costs) {
        if (!std::isnan(c) && (std::isnan(best) || c < best)) best = c;
      }
      ratios.push_back(best > 0.0 ? mine->second / best : (mine->second == best ? 1.0 : kNaN));
    }
    s.cost_relative = GeometricMean(ratios);
  }
  return out;
}

std::string SummaryMarkdown(const std::vector<json>& rows,
                            const std::vector<VariantSummary>& summaries,
                            const ReportOptions& options) {
  std::ostringstream md;
  const std::string suite_names = SuiteNames(rows);
  const auto [first_date, last_date] = RunDateRange(rows);
  md << "# Benchmark summary: " << suite_names << "\n\n"
     << "| | |\n| --- | --- |\n"
     << "| trajlab | " << DistinctMetaValues(rows, "trajlab_version") << " (git "
     << DistinctMetaValues(rows, "git_hash") << ") |\n"
     << "| build | " << DistinctMetaValues(rows, "compiler") << ", " << DistinctMetaValues(rows, "build_type")
     << (DistinctMetaValues(rows, "sanitized") == "true" ? ", asan+ubsan" : "") << " |\n"
     << "| CPU | " << DistinctMetaValues(rows, "cpu_model") << " ("
     << DistinctMetaValues(rows, "hardware_threads") << " hardware threads) |\n"
     << "| host | " << DistinctMetaValues(rows, "hostname") << " |\n"
     << "| runs ended | " << first_date << " to " << last_date << " |\n"
     << "| rows | " << rows.size() << " |\n\n";
  md << "Times are wall-clock (steady clock), in ms, over the **successful** runs: median and "
        "shifted geometric mean exp(mean(ln(t + s))) − s with s = "
     << Format(options.time_shift_s * 1e3) << " ms. Time vs best: ratio of the total time's "
        "shifted geometric mean to the fastest variant's. Cost vs best: geometric mean, over "
        "the instances (map, query) the variant solved, of its snap energy over the lowest "
        "snap energy any variant reached there (1 = best everywhere). Spreads are "
        "median [25 %, 75 %].\n\n";

  md << "## Overview\n\n| variant | stages | runs | success | total median (ms) | total sgm (ms) "
        "| time vs best | snap energy (m²/s⁷) | cost vs best |\n"
     << "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const VariantSummary& s : summaries) {
    md << "| " << s.variant << " | " << s.types << " | " << s.runs << " | " << s.successes
       << " (" << Format(100.0 * s.success_rate(), "%.0f") << " %) | " << Ms(s.times.at("total").first)
       << " | " << Ms(s.times.at("total").second) << " | " << Format(s.time_relative, "%.2f")
       << " | " << Spread(s.figures.at("snap_energy")) << " | " << Format(s.cost_relative, "%.3f")
       << " |\n";
  }

  md << "\n## Stage times (ms): median / shifted geometric mean\n\n| variant |";
  for (const std::string& stage : StageNames()) md << " " << stage << " |";
  md << " total |\n| --- |";
  for (std::size_t i = 0; i <= StageNames().size(); ++i) md << " --- |";
  md << "\n";
  for (const VariantSummary& s : summaries) {
    md << "| " << s.variant << " |";
    for (const auto& stage : StageNames()) {
      md << " " << Ms(s.times.at(stage).first) << " / " << Ms(s.times.at(stage).second) << " |";
    }
    md << " " << Ms(s.times.at("total").first) << " / " << Ms(s.times.at("total").second) << " |\n";
  }

  md << "\n## Cost and shape (successful runs): median [25 %, 75 %]\n\n"
        "| variant | snap energy (m²/s⁷) | jerk energy (m²/s⁵) | duration (s) | length (m) | "
        "steep turns | smooth turns | overshoot (m) | QP iterations | time-scaling retries |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const VariantSummary& s : summaries) {
    md << "| " << s.variant << " |";
    for (const auto& [path, name] : CostFigures()) md << " " << Spread(s.figures.at(name)) << " |";
    md << "\n";
  }

  md << "\n## Worst violations (every run with a trajectory)\n\n"
        "| variant | corridor, exact (m) | corridor, sampled (m) | min clearance (m) | "
        "v/v_max per axis (exact) | ‖v‖/v_max | a/a_max per axis (exact) | ‖a‖/a_max | "
        "continuity jump | boundary error | QP r_p | QP r_d |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const VariantSummary& s : summaries) {
    md << "| " << s.variant << " |";
    for (const auto& [key, how] : ViolationFigures()) md << " " << Format(s.worst.at(key)) << " |";
    md << " " << Format(s.worst.at("qp_primal_residual")) << " | "
       << Format(s.worst.at("qp_dual_residual")) << " |\n";
  }

  md << "\n## Statuses\n\n| variant | statuses | most frequent failure |\n| --- | --- | --- |\n";
  for (const VariantSummary& s : summaries) {
    std::string statuses;
    for (const auto& [status, count] : s.statuses) {
      statuses += (statuses.empty() ? "" : ", ") + status + " " + std::to_string(count);
    }
    std::string failure = s.common_failure;
    if (failure.size() > 200) failure = failure.substr(0, 200) + "…";
    for (char& c : failure) {
      if (c == '|' || c == '\n') c = ' ';
    }
    md << "| " << s.variant << " | " << statuses << " | "
       << (s.common_failure_count > 0 ? "(" + std::to_string(s.common_failure_count) + "×) " + failure
                                      : std::string("—"))
       << " |\n";
  }
  return md.str();
}

std::string SummaryCsv(const std::vector<VariantSummary>& summaries) {
  std::ostringstream csv;
  csv << "variant,stages,runs,successes,success_rate";
  for (const auto& stage : StageNames()) csv << "," << stage << "_median_s," << stage << "_sgm_s";
  csv << ",total_median_s,total_sgm_s,time_relative,cost_relative";
  for (const auto& [path, name] : CostFigures()) {
    csv << "," << name << "_median," << name << "_q1," << name << "_q3," << name << "_min,"
        << name << "_max";
  }
  for (const auto& [key, how] : ViolationFigures()) csv << "," << how << "_" << key;
  csv << ",max_qp_primal_residual,max_qp_dual_residual\n";
  for (const VariantSummary& s : summaries) {
    csv << CsvCell(s.variant) << "," << CsvCell(s.types) << "," << s.runs << "," << s.successes
        << "," << CsvNumber(s.success_rate());
    for (const auto& stage : StageNames()) {
      csv << "," << CsvNumber(s.times.at(stage).first) << "," << CsvNumber(s.times.at(stage).second);
    }
    csv << "," << CsvNumber(s.times.at("total").first) << ","
        << CsvNumber(s.times.at("total").second) << "," << CsvNumber(s.time_relative) << ","
        << CsvNumber(s.cost_relative);
    for (const auto& [path, name] : CostFigures()) {
      const FigureSummary& f = s.figures.at(name);
      csv << "," << CsvNumber(f.median) << "," << CsvNumber(f.q1) << "," << CsvNumber(f.q3) << ","
          << CsvNumber(f.min) << "," << CsvNumber(f.max);
    }
    for (const auto& [key, how] : ViolationFigures()) csv << "," << CsvNumber(s.worst.at(key));
    csv << "," << CsvNumber(s.worst.at("qp_primal_residual")) << ","
        << CsvNumber(s.worst.at("qp_dual_residual")) << "\n";
  }
  return csv.str();
}

bool WriteReport(const std::string& dir, const std::vector<json>& rows,
                 const ReportOptions& options, std::vector<VariantSummary>* summaries,
                 std::string* message) {
  if (!options.IsValid(message)) return false;
  const std::filesystem::path folder(dir);
  if (rows.empty()) {
    *message = "no runs in '" + (folder / "runs.jsonl").string() + "'";
    return false;
  }
  std::vector<VariantSummary> computed = SummariseRuns(rows, options);
  const std::pair<const char*, std::string> files[] = {
      {"summary.md", SummaryMarkdown(rows, computed, options)},
      {"summary.csv", SummaryCsv(computed)}};
  for (const auto& [name, text] : files) {
    std::ofstream out(folder / name, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) {
      *message = "cannot write '" + (folder / name).string() + "'";
      return false;
    }
  }
  if (summaries != nullptr) *summaries = std::move(computed);
  return true;
}

}  // namespace trajlab
