// `trajlab report DIR [DIR2 …] [--html OUT.html]`: summary.md and summary.csv from each
// DIR/runs.jsonl (bench/runner/report.h, docs/benchmarks.md), and with --html the dashboard
// page of all the folders, the first the base of the comparisons (bench/runner/html_report.h,
// docs/dashboard.md).
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace trajlab {

struct ReportArgs {
  std::string dir;                        // DIR holding runs.jsonl
  std::vector<std::string> compare_dirs;  // DIR2 …: more sweeps, compared with DIR on the page
  double time_shift_ms = 1.0;             // --time-shift MS: shift of the shifted geometric mean, > 0
  std::string html;                       // --html OUT.html: write the dashboard ("" = none)
  int drill_down = 20;                    // --drill-down N: instances whose trajectories it embeds
};

// Exit code: 0 written; 2 a folder without runs.jsonl or rows, bad --time-shift or
// --drill-down; 1 cannot write, or the chart library is not installed. With --html the page
// shows what was readable, and a folder without rows is an error (2) only when no folder had
// rows.
int RunReportCommand(const ReportArgs& args, std::ostream& out, std::ostream& err);

}  // namespace trajlab
