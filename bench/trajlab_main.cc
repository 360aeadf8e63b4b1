// The `trajlab` command-line tool: one executable, one subcommand per job. This is the only
// translation unit that includes CLI11 (slow to compile); each subcommand's work lives in
// bench/commands/<name>_command.{h,cc} as a plain function returning the exit code:
// 0 success, 1 a failed plan or solve, 2 bad input.
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "bench/commands/bench_command.h"
#include "bench/commands/config_command.h"
#include "bench/commands/corridor_command.h"
#include "bench/commands/merge_command.h"
#include "bench/commands/minsnap_command.h"
#include "bench/commands/plan_command.h"
#include "bench/commands/qp_bench_command.h"
#include "bench/commands/qp_command.h"
#include "bench/commands/report_command.h"
#include "bench/commands/reproduce_command.h"
#include "bench/commands/search_command.h"
#include "bench/commands/timealloc_command.h"
#include "bench/commands/exit_codes.h"
#include "core/build_info.h"
#include "frontends/search/search_registry.h"
#include "solvers/qp/qp_registry.h"
#include "timealloc/time_allocator_registry.h"

namespace {

void AddTimeallocCommand(CLI::App& app, int* exit_code) {
  static trajlab::TimeallocArgs args;
  CLI::App* cmd = app.add_subcommand(
      "timealloc", "Allocate segment durations along waypoints and write the speed profile");
  cmd->add_option("--waypoints", args.waypoints, "Waypoints \"x0,y0;x1,y1;...\" in metres")
      ->required();
  cmd->add_option("--type", args.type,
                  "Allocation type (" + trajlab::TimeAllocatorRegistry().NameList() + ")")
      ->required();
  cmd->add_option("--v-max", args.v_max, "Maximum speed, m/s")->required();
  cmd->add_option("--a-max", args.a_max, "Maximum acceleration, m/s^2")->required();
  cmd->add_option("--j-max", args.j_max, "Maximum jerk, m/s^3 (0 = none; used by cosine)");
  cmd->add_option("--factor", args.factor, "Scale of the limits the allocator plans with");
  cmd->add_option("--samples", args.samples, "Samples of a continuous speed profile");
  cmd->add_option("--json", args.json_path, "Write durations and speed profile to this JSON");
  cmd->callback([exit_code] {
    *exit_code = trajlab::RunTimeallocCommand(args, std::cout, std::cerr);
  });
}

void AddSearchCommands(CLI::App& app, int* exit_code) {
  static trajlab::SearchArgs search;
  CLI::App* cmd = app.add_subcommand("search", "Plan one grid path and print a summary");
  cmd->add_option("--map", search.map_path, "Map: ROS map_server .yaml or MovingAI .map")
      ->required();
  cmd->add_option("--start", search.start,
                  "Start X,Y: metres for ROS maps, cell column,row for MovingAI maps")
      ->required();
  cmd->add_option("--goal", search.goal, "Goal X,Y (same units as --start)")->required();
  cmd->add_option("--search", search.search, "Path search: " + trajlab::PathSearchRegistry().NameList())
      ->capture_default_str();
  cmd->add_option("--simplify", search.simplifier, "Path simplifier: line_of_sight, none")
      ->capture_default_str();
  cmd->add_option("--connectivity", search.connectivity, "Grid connectivity: 4 or 8")
      ->capture_default_str();
  cmd->add_option("--radius", search.radius, "Robot radius in metres to inflate obstacles by")
      ->capture_default_str();
  cmd->add_option("--json", search.json_path, "Write the full result to this JSON file");
  cmd->callback([exit_code] { *exit_code = trajlab::RunSearchCommand(search, std::cout, std::cerr); });

  static trajlab::ScenArgs scen;
  CLI::App* sc = app.add_subcommand(
      "scen", "Run a MovingAI scenario file and compare path lengths with the reference");
  sc->add_option("--map", scen.map_path, "MovingAI .map file")->required();
  sc->add_option("--scen", scen.scen_path, "MovingAI .scen file")->required();
  sc->add_option("--search", scen.search, "Path search: " + trajlab::PathSearchRegistry().NameList())
      ->required();
  sc->add_option("--max", scen.max, "Run only the first N scenarios (0 = all)");
  sc->add_option("--json", scen.json_path, "Write one record per scenario to this JSON file");
  sc->callback([exit_code] { *exit_code = trajlab::RunScenCommand(scen, std::cout, std::cerr); });
}

void AddCorridorCommand(CLI::App& app, int* exit_code) {
  static trajlab::CorridorArgs args;
  CLI::App* cmd = app.add_subcommand(
      "corridor", "Grow the safety corridor of boxes along the A* path (paper Fig. 2)");
  cmd->add_option("--map", args.map, "Map: ROS map_server .yaml or MovingAI .map")->required();
  cmd->add_option("--start", args.start, "Start X,Y in metres")->required();
  cmd->add_option("--goal", args.goal, "Goal X,Y in metres")->required();
  cmd->add_option("--radius", args.radius, "Robot radius in metres")->capture_default_str();
  cmd->add_option("--max-half-size", args.max_half_size,
                  "Largest growth of a box side from its seed, metres")
      ->capture_default_str();
  cmd->add_option("--json", args.json_path, "Write the corridor to this JSON file");
  cmd->callback([exit_code] { *exit_code = trajlab::RunCorridorCommand(args, std::cout, std::cerr); });
}

void AddQpCommand(CLI::App& app, int* exit_code) {
  static trajlab::QpArgs args;
  CLI::App* cmd = app.add_subcommand("qp", "Solve one QP (QPS or trajlab JSON) with a backend");
  CLI::Option* qps = cmd->add_option("--qps", args.qps_file, "QPS file (Maros-Meszaros format)");
  CLI::Option* json =
      cmd->add_option("--problem", args.problem_file, "QP in trajlab's JSON format");
  qps->excludes(json);
  cmd->add_option("--backend", args.backend, "QP backend: " + trajlab::QpSolverRegistry().NameList() + " (docs/qp.md)")->required();
  cmd->add_option("--eps-abs", args.eps_abs, "Absolute tolerance")->capture_default_str();
  cmd->add_option("--eps-rel", args.eps_rel, "Relative tolerance")->capture_default_str();
  cmd->add_option("--max-iter", args.max_iter, "Iteration limit")->capture_default_str();
  cmd->add_option("--json", args.json_path, "Write the solution to this JSON file");
  cmd->callback([exit_code] { *exit_code = trajlab::RunQpCommand(args, std::cout, std::cerr); });
}

void AddQpBenchCommand(CLI::App& app, int* exit_code) {
  static trajlab::QpBenchArgs args;
  CLI::App* cmd = app.add_subcommand(
      "qp-bench", "Compare the QP backends on Maros-Meszaros and trajectory QPs (docs/qp_benchmark.md)");
  cmd->add_option("--out", args.out, "Output prefix: writes PREFIX.md and PREFIX.csv")
      ->capture_default_str();
  cmd->add_option("--backends", args.backends, "Backends, comma-separated (default: all of " + trajlab::QpSolverRegistry().NameList() + ")")
      ->delimiter(',');
  cmd->add_option("--eps", args.eps, "eps_abs = eps_rel of every solve")->capture_default_str();
  cmd->add_option("--time-limit", args.time_limit, "Seconds per solve")->capture_default_str();
  cmd->add_option("--repeats", args.repeats, "Keep the fastest of N solves")->capture_default_str();
  cmd->add_option("--maros", args.maros_dir, "Directory of the Maros-Meszaros QPS files");
  cmd->add_option("--export", args.export_dir, "Also write every problem as JSON here");
  cmd->callback([exit_code] { *exit_code = trajlab::RunQpBenchCommand(args, std::cout, std::cerr); });
}

void AddMinsnapCommand(CLI::App& app, int* exit_code) {
  static trajlab::MinsnapArgs args;
  CLI::App* cmd = app.add_subcommand(
      "minsnap", "Minimum-snap trajectory through waypoints with given durations (paper 2.2)");
  cmd->add_option("--waypoints", args.waypoints, "Waypoints \"x0,y0;x1,y1;...\" in metres")
      ->required();
  cmd->add_option("--durations", args.durations, "Segment durations \"t1,t2,...\" in seconds")
      ->required();
  cmd->add_option("--order", args.order, "Minimised derivative: 4 = snap, 3 = jerk")
      ->capture_default_str();
  cmd->add_option("--degree", args.degree, "Polynomial degree (0 = 2*order-1)")
      ->capture_default_str();
  cmd->add_option("--solver", args.solver, "kkt (sparse KKT backend) or banded")
      ->capture_default_str();
  cmd->add_option("--samples", args.samples, "Samples of the trajectory in the JSON")
      ->capture_default_str();
  cmd->add_option("--json", args.json_path, "Write coefficients and samples to this JSON file");
  cmd->callback([exit_code] { *exit_code = trajlab::RunMinsnapCommand(args, std::cout, std::cerr); });
}

void AddPlanCommands(CLI::App& app, int* exit_code) {
  static trajlab::PlanArgs plan;
  CLI::App* cmd = app.add_subcommand(
      "plan", "Run one query through the whole configured pipeline (docs/pipeline.md)");
  cmd->add_option("--config", plan.config, "Pipeline config YAML (e.g. configs/paper.yaml)")
      ->required();
  cmd->add_option("--map", plan.map, "Map: ROS map_server .yaml or MovingAI .map")->required();
  cmd->add_option("--start", plan.start, "Start X,Y in world metres")->required();
  cmd->add_option("--goal", plan.goal, "Goal X,Y in world metres")->required();
  cmd->add_option("--out", plan.out_dir,
                  "Write trajectory.json/.csv, path.json, corridor.json, metrics.json here");
  cmd->add_option("--csv-spacing", plan.csv_spacing, "Seconds between trajectory.csv rows")
      ->capture_default_str();
  cmd->add_option("--export-qp", plan.export_qp,
                  "Write the final bezier_corridor QP as JSON (docs/qp_format.md)");
  cmd->callback([exit_code] { *exit_code = trajlab::RunPlanCommand(plan, std::cout, std::cerr); });

  static trajlab::ConfigSchemaArgs schema;
  CLI::App* sc = app.add_subcommand(
      "config-schema", "Print the reference of every config key (docs/configs.md)");
  sc->add_option("--check", schema.check_path, "Exit 1 when FILE's generated block is stale");
  sc->add_option("--update", schema.update_path, "Rewrite FILE's generated block in place");
  sc->callback(
      [exit_code] { *exit_code = trajlab::RunConfigSchemaCommand(schema, std::cout, std::cerr); });

  static trajlab::ConfigCheckArgs check;
  CLI::App* cc = app.add_subcommand("config-check", "Validate a pipeline config without running it");
  cc->add_option("config", check.config, "Config YAML file")->required();
  cc->callback(
      [exit_code] { *exit_code = trajlab::RunConfigCheckCommand(check, std::cout, std::cerr); });
}

void AddReproduceCommand(CLI::App& app, int* exit_code) {
  static trajlab::ReproduceArgs args;
  CLI::App* cmd = app.add_subcommand(
      "reproduce", "Reproduce the paper's figures and claims (docs/reproduction.md)");
  cmd->add_option("what", args.what, "What to reproduce: paper")->required();
  cmd->add_option("--out", args.out_dir, "Output directory (data, claims, figures)")
      ->capture_default_str();
  cmd->add_option("--config", args.config,
                  "Reproduction config (default: configs/paper/reproduction.yaml of the source tree)");
  cmd->add_option("--plot-script", args.plot_script,
                  "Plotting script (default: bench/reproduce/plot_paper_figures.py)");
  cmd->add_option("--python", args.python, "Python with matplotlib")->capture_default_str();
  cmd->add_option("--figures", args.figures_dir, "Figure directory (default: OUT/figures)");
  cmd->add_option("--formats", args.formats, "Figure formats, comma-separated")
      ->capture_default_str();
  cmd->add_flag("--no-plots", args.no_plots, "Write data and claims only");
  cmd->add_flag("--strict", args.strict, "Exit 1 when a claim of the paper fails");
  cmd->callback([exit_code] { *exit_code = trajlab::RunReproduceCommand(args, std::cout, std::cerr); });
}

void AddBenchCommands(CLI::App& app, int* exit_code) {
  static trajlab::BenchArgs bench;
  CLI::App* cmd = app.add_subcommand(
      "bench", "Run a benchmark suite: every (variant, map, query, repeat) -> DIR/runs.jsonl");
  cmd->add_option("suite", bench.suite, "Suite YAML (e.g. configs/suites/paper_ablation.yaml)")
      ->required();
  cmd->add_option("--out", bench.out_dir, "Output folder (runs.jsonl, summary.md, summary.csv)")
      ->required();
  cmd->add_option("--jobs", bench.jobs, "Worker threads")->capture_default_str();
  cmd->add_flag("--resume", bench.resume, "Skip the runs already recorded in DIR/runs.jsonl");
  cmd->add_option("--filter", bench.filter, "Only run ids matching this regex (variant/map/qK/rR)");
  cmd->add_option("--shard", bench.shard,
                  "Only shard K of N (K/N, 1-based; by a hash of the run id; docs/cluster.md)");
  cmd->add_flag("--mpi", bench.mpi,
                trajlab::BenchHasMpi()
                    ? "One sweep over the ranks of mpirun: rank 0 hands out runs, writes rows"
                    : "One sweep over the ranks of mpirun (not in this build: no MPI found)");
  cmd->add_flag("--no-progress", bench.no_progress, "No progress on stderr");
  cmd->add_flag("--save-trajectories", bench.save_trajectories,
                "Also write DIR/trajectories.jsonl (path, corridor, sampled trajectory per run)");
  cmd->add_option("--html", bench.html, "Also write the dashboard page (see `report --html`)");
  cmd->callback([exit_code] {
    bench.redraw = isatty(fileno(stderr)) != 0;
    *exit_code = trajlab::RunBenchCommand(bench, std::cout, std::cerr);
  });

  static trajlab::ReportArgs report;
  CLI::App* rc = app.add_subcommand(
      "report", "Write DIR/summary.md and summary.csv from DIR/runs.jsonl; --html: the dashboard");
  rc->add_option("dir", report.dir, "Folder holding runs.jsonl")->required();
  rc->add_option("compare", report.compare_dirs,
                 "More sweep folders: summarised too, and compared with DIR on the --html page");
  rc->add_option("--html", report.html, "Write the dashboard of the folders to this HTML file");
  rc->add_option("--drill-down", report.drill_down,
                 "Instances (map, query) whose saved trajectories the page embeds")
      ->capture_default_str();
  rc->add_option("--time-shift", report.time_shift_ms,
                 "Shift of the shifted geometric mean of times, ms")
      ->capture_default_str();
  rc->callback([exit_code] { *exit_code = trajlab::RunReportCommand(report, std::cout, std::cerr); });

  static trajlab::MergeArgs merge;
  CLI::App* mc = app.add_subcommand(
      "merge", "Merge the rows of a suite's shards: each run once, conflicts refused, missing listed");
  mc->add_option("dirs", merge.inputs, "Sweep folders (runs.jsonl + sweep.json)")->required();
  mc->add_option("--out", merge.out_dir, "Output folder (runs.jsonl, sweep.json, summary)")
      ->required();
  mc->callback([exit_code] { *exit_code = trajlab::RunMergeCommand(merge, std::cout, std::cerr); });
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"trajlab: corridor-constrained trajectory optimisation for mobile robots"};
  app.require_subcommand(1);
  app.set_version_flag("--version", trajlab::BuildInfoLine());

  int exit_code = 0;
  CLI::App* version = app.add_subcommand("version", "Print the version and build information");
  version->callback([&] { std::cout << trajlab::BuildInfoLine() << "\n"; });

  AddSearchCommands(app, &exit_code);
  AddCorridorCommand(app, &exit_code);
  AddTimeallocCommand(app, &exit_code);
  AddQpCommand(app, &exit_code);
  AddQpBenchCommand(app, &exit_code);
  AddMinsnapCommand(app, &exit_code);
  AddPlanCommands(app, &exit_code);
  AddBenchCommands(app, &exit_code);
  AddReproduceCommand(app, &exit_code);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message and the usage hint
    return trajlab::kExitBadInput;
  }
  return exit_code;
}
