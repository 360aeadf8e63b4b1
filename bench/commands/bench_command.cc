#include "bench/commands/bench_command.h"

#include <cstdio>
#include <filesystem>

#include "bench/commands/exit_codes.h"
#include "bench/commands/report_command.h"
#include "bench/runner/suite.h"
#include "bench/runner/sweep_runner.h"
#ifdef TRAJLAB_WITH_MPI
#include "bench/runner/mpi_sweep.h"
#endif

namespace trajlab {

bool BenchHasMpi() {
#ifdef TRAJLAB_WITH_MPI
  return true;
#else
  return false;
#endif
}

int RunBenchCommand(const BenchArgs& args, std::ostream& out, std::ostream& err) {
  SweepOptions options;
  options.out_dir = args.out_dir;
  options.jobs = args.jobs;
  options.resume = args.resume;
  options.filter = args.filter;
  options.show_progress = !args.no_progress;
  options.progress_redraw = args.redraw;
  options.save_trajectories = args.save_trajectories;
  std::string why;
  if (!args.shard.empty() && !ParseShard(args.shard, &options.shard, &why)) {
    err << "bench: " << why << "\n";
    return kExitBadInput;
  }
  if (args.mpi && args.save_trajectories) {
    err << "bench: --save-trajectories is not available with --mpi yet (rank 0 writes rows "
           "only); run the sweep for the dashboard's drill-down without --mpi\n";
    return kExitBadInput;
  }
  if (args.mpi && !BenchHasMpi()) {
    err << "bench: --mpi: this trajlab was built without MPI (install libopenmpi-dev and "
           "openmpi-bin, then configure again; docs/building.md)\n";
    return kExitBadInput;
  }
  Suite suite;
  try {
    suite = LoadSuite(args.suite);
  } catch (const ConfigError& e) {
    err << "bench: suite error: " << e.what() << "\n";
    return kExitBadInput;
  }
#ifdef TRAJLAB_WITH_MPI
  const SweepResult result = args.mpi ? RunMpiSweep(suite, options, err) : RunSweep(suite, options, err);
#else
  const SweepResult result = RunSweep(suite, options, err);
#endif
  if (result.status != Status::kSuccess) {
    if (!result.message.empty()) err << "bench: " << result.message << "\n";
    return kExitBadInput;
  }
  if (result.rank != 0) return 0;  // rank 0 reports for the whole MPI job
  char timing[64];
  std::snprintf(timing, sizeof(timing), "%.2f s", result.wall_time_s);
  out << "bench: suite '" << suite.name << "': " << result.total << " runs ("
      << suite.variants.size() << " variants × " << suite.maps.size() << " maps × queries × "
      << suite.repeats << " repeats); ran " << result.ran << " (" << result.succeeded
      << " succeeded) in " << timing << " with " << args.jobs << " job(s)";
  if (result.ranks > 1) out << " on each of " << result.ranks << " ranks";
  if (result.already_recorded > 0) out << ", " << result.already_recorded << " already recorded";
  if (result.filtered_out > 0) out << ", " << result.filtered_out << " filtered out";
  if (result.other_shards > 0) {
    out << ", " << result.other_shards << " in other shards than " << options.shard.ToString();
  }
  out << "; rows in " << result.runs_path << "\n";
  if (result.write_errors > 0) {
    err << "bench: " << result.write_errors << " row(s) could not be written to "
        << result.runs_path << "\n";
    return kExitFailed;
  }
  ReportArgs report;
  report.dir = args.out_dir;
  report.html = args.html;
  if (!std::filesystem::exists(result.runs_path) || std::filesystem::file_size(result.runs_path) == 0) {
    out << "bench: no rows, no report\n";
    return 0;
  }
  return RunReportCommand(report, out, err) == kExitSuccess ? kExitSuccess : kExitFailed;
}

}  // namespace trajlab
