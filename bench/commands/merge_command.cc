#include "bench/commands/merge_command.h"

#include <algorithm>

#include "bench/commands/exit_codes.h"
#include "bench/commands/report_command.h"
#include "bench/runner/run_merge.h"

namespace trajlab {
namespace {

constexpr std::size_t kListedMissing = 20;  // on the terminal; all of them in missing.txt

}  // namespace

int RunMergeCommand(const MergeArgs& args, std::ostream& out, std::ostream& err) {
  const MergeResult result = MergeRuns(args.inputs, args.out_dir, err);
  for (const std::string& conflict : result.conflicts) err << "merge: " << conflict << "\n";
  if (result.status != Status::kSuccess) {
    err << "merge: refused: " << result.message << "\n";
    return kExitBadInput;
  }
  out << "merge: suite '" << result.suite << "': " << result.rows << " of " << result.suite_runs
      << " runs from " << args.inputs.size() << " folder(s)";
  if (result.identical_duplicates > 0) {
    out << " (" << result.identical_duplicates << " recorded twice with the same results, kept once)";
  }
  out << "; rows in " << result.runs_path << "\n";
  if (result.write_error) {
    err << "merge: could not write every file in '" << args.out_dir << "'\n";
    return kExitFailed;
  }
  int code = 0;
  if (!result.missing.empty()) {
    err << "merge: " << result.missing.size() << " run(s) missing (all in " << args.out_dir << "/"
        << kMissingFileName << "; `trajlab bench SUITE --out " << args.out_dir
        << " --resume` runs them):\n";
    const std::size_t listed = std::min(result.missing.size(), kListedMissing);
    for (std::size_t i = 0; i < listed; ++i) err << "  " << result.missing[i] << "\n";
    if (listed < result.missing.size()) err << "  … and " << result.missing.size() - listed << " more\n";
    code = 1;
  }
  if (result.rows == 0) return code;
  ReportArgs report;
  report.dir = args.out_dir;
  return RunReportCommand(report, out, err) == 0 ? code : 1;
}

}  // namespace trajlab
