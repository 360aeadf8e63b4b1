#include "bench/commands/bench_command.h"

#include <cstdio>
#include <filesystem>

#include "bench/commands/report_command.h"
#include "bench/runner/suite.h"
#include "bench/runner/sweep_runner.h"

namespace trajlab {

int RunBenchCommand(const BenchArgs& args, std::ostream& out, std::ostream& err) {
  Suite suite;
  try {
    suite = LoadSuite(args.suite);
  } catch (const ConfigError& e) {
    err << "bench: suite error: " << e.what() << "\n";
    return 2;
  }
  SweepOptions options;
  options.out_dir = args.out_dir;
  options.jobs = args.jobs;
  options.resume = args.resume;
  options.filter = args.filter;
  options.show_progress = !args.no_progress;
  options.progress_redraw = args.redraw;
  const SweepResult result = RunSweep(suite, options, err);
  if (result.status != Status::kSuccess) {
    err << "bench: " << result.message << "\n";
    return 2;
  }
  char timing[64];
  std::snprintf(timing, sizeof(timing), "%.2f s", result.wall_time_s);
  out << "bench: suite '" << suite.name << "': " << result.total << " runs ("
      << suite.variants.size() << " variants × " << suite.maps.size() << " maps × queries × "
      << suite.repeats << " repeats); ran " << result.ran << " (" << result.succeeded
      << " succeeded) in " << timing << " with " << args.jobs << " job(s)";
  if (result.already_recorded > 0) out << ", " << result.already_recorded << " already recorded";
  if (result.filtered_out > 0) out << ", " << result.filtered_out << " filtered out";
  out << "; rows in " << result.runs_path << "\n";
  if (result.write_errors > 0) {
    err << "bench: " << result.write_errors << " row(s) could not be written to "
        << result.runs_path << "\n";
    return 1;
  }
  ReportArgs report;
  report.dir = args.out_dir;
  if (!std::filesystem::exists(result.runs_path) || std::filesystem::file_size(result.runs_path) == 0) {
    out << "bench: no rows, no report\n";
    return 0;
  }
  return RunReportCommand(report, out, err) == 0 ? 0 : 1;
}

}  // namespace trajlab
