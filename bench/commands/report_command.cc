#include "bench/commands/report_command.h"

#include <filesystem>

#include "bench/runner/report.h"

namespace trajlab {

int RunReportCommand(const ReportArgs& args, std::ostream& out, std::ostream& err) {
  ReportOptions options;
  options.time_shift_s = args.time_shift_ms * 1e-3;
  std::string message;
  if (!options.IsValid(&message)) {
    err << "report: --time-shift: " << message << "\n";
    return 2;
  }
  if (!std::filesystem::exists(std::filesystem::path(args.dir) / "runs.jsonl")) {
    err << "report: no runs.jsonl in '" << args.dir << "'\n";
    return 2;
  }
  std::vector<VariantSummary> summaries;
  if (!WriteReport(args.dir, options, &summaries, &message)) {
    err << "report: " << message << "\n";
    return message.rfind("no runs", 0) == 0 ? 2 : 1;
  }
  const std::filesystem::path dir(args.dir);
  out << "report: " << summaries.size() << " variant(s); wrote " << (dir / "summary.md").string()
      << " and " << (dir / "summary.csv").string() << "\n";
  return 0;
}

}  // namespace trajlab
