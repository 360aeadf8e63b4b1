// `trajlab reproduce paper [--out DIR]`: reproduces the paper's figures and claims
// (issue 8, docs/reproduction.md). Runs bench/reproduce/paper_reproduction.h on
// configs/paper/reproduction.yaml, writes the data and claims (bench/reproduce/figure_data.h),
// prints the claims table, then draws the figures with bench/reproduce/plot_paper_figures.py
// under /usr/bin/python3 + matplotlib when they are available.
#pragma once

#include <ostream>
#include <string>

namespace trajlab {

struct ReproduceArgs {
  std::string what = "paper";            // positional: what to reproduce (only "paper")
  std::string out_dir = "reproduction";  // --out DIR (created if missing)
  std::string config;       // --config FILE; default: the source tree's configs/paper/reproduction.yaml
  std::string plot_script;  // --plot-script FILE; default: bench/reproduce/plot_paper_figures.py
  std::string python = "/usr/bin/python3";  // --python EXE (Debian's, with python3-matplotlib)
  std::string figures_dir;  // --figures DIR; default OUT/figures
  std::string formats = "png,pdf";  // --formats: figure file types (comma-separated)
  bool no_plots = false;    // --no-plots: data and claims only
  bool strict = false;      // --strict: exit 1 when a claim fails
};

// Exit code: 0 every run produced its trajectories and data and claims were written (claims
// may fail: they are findings, printed as FAIL; missing python/matplotlib only prints how to
// install it); 1 a run produced no trajectory, the plotting script failed, or (--strict) a
// claim failed; 2 bad input: unknown `what`, config not found or invalid, unwritable output.
int RunReproduceCommand(const ReproduceArgs& args, std::ostream& out, std::ostream& err);

// A file of trajlab's source tree by its relative path ("configs/paper/reproduction.yaml"):
// under the source directory this binary was configured from, else under the directories
// above the executable (a moved build tree), else under <exe>/../share/trajlab (an install).
// "" when none exists.
std::string FindSourceFile(const std::string& relative);

}  // namespace trajlab
