#include "bench/commands/report_command.h"

#include <filesystem>

#include "bench/commands/exit_codes.h"
#include "bench/runner/html_report.h"
#include "bench/runner/loaded_sweep.h"
#include "bench/runner/report.h"

namespace trajlab {

int RunReportCommand(const ReportArgs& args, std::ostream& out, std::ostream& err) {
  ReportOptions options;
  options.time_shift_s = args.time_shift_ms * 1e-3;
  std::string message;
  if (!options.IsValid(&message)) {
    err << "report: --time-shift: " << message << "\n";
    return kExitBadInput;
  }
  if (args.drill_down < 0) {
    err << "report: --drill-down must be ≥ 0, got " << args.drill_down << "\n";
    return kExitBadInput;
  }
  std::vector<std::string> dirs = {args.dir};
  dirs.insert(dirs.end(), args.compare_dirs.begin(), args.compare_dirs.end());
  // Each folder is read once, for its summary and for the page.
  const std::vector<LoadedSweep> sweeps = LoadSweeps(dirs);
  bool no_rows = false, write_failed = false, any_rows = false;
  for (const LoadedSweep& sweep : sweeps) {
    for (const std::string& w : sweep.warnings) err << "report: " << w << "\n";
    if (sweep.rows.empty()) {
      no_rows = true;
      continue;
    }
    any_rows = true;
    std::vector<VariantSummary> summaries;
    if (!WriteReport(sweep.dir, sweep.rows, options, &summaries, &message)) {
      err << "report: " << message << "\n";
      write_failed = true;
      continue;
    }
    const std::filesystem::path folder(sweep.dir);
    out << "report: " << summaries.size() << " variant(s); wrote "
        << (folder / "summary.md").string() << " and " << (folder / "summary.csv").string() << "\n";
  }
  if (!args.html.empty()) {
    HtmlReportOptions html;
    html.out_path = args.html;
    html.library_path = TRAJLAB_PLOTLY_JS;
    html.drill_down_instances = args.drill_down;
    html.report = options;
    if (!WriteHtmlReport(sweeps, html, &message)) {
      err << "report: --html: " << message << "\n";
      return kExitFailed;
    }
    out << "report: wrote " << args.html << " (" << std::filesystem::file_size(args.html)
        << " bytes, " << sweeps.size() << " sweep(s))\n";
    // The page shows what was readable: a folder without rows fails only when all are.
    no_rows = !any_rows;
  }
  return write_failed ? 1 : no_rows ? 2 : 0;
}

}  // namespace trajlab
