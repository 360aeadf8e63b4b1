// `trajlab report DIR`: summary.md and summary.csv from DIR/runs.jsonl
// (bench/runner/report.h, docs/benchmarks.md).
#pragma once

#include <ostream>
#include <string>

namespace trajlab {

struct ReportArgs {
  std::string dir;               // DIR holding runs.jsonl
  double time_shift_ms = 1.0;    // --time-shift MS: shift of the shifted geometric mean, > 0
};

// Exit code: 0 written; 2 no runs.jsonl / no rows / bad --time-shift; 1 cannot write.
int RunReportCommand(const ReportArgs& args, std::ostream& out, std::ostream& err);

}  // namespace trajlab
