// `trajlab qp-bench`: a qpbenchmark-style comparison of the QP backends (docs/qp_benchmark.md)
// over the bundled Maros–Mészáros problems and trajectory QPs generated deterministically at
// run time by the project's own formulations. Every (problem, backend) pair is solved
// serially (ipopt is not thread-safe); a backend that fails or refuses a problem is a row with
// its status, never a crash. Writes <out>.md (summary + per-problem tables) and <out>.csv
// (one row per problem and backend). The problems come from bench/problems/qp_problem_set.h.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace trajlab {

struct QpBenchArgs {
  std::string out = "docs/qp_benchmark";  // --out PREFIX: writes PREFIX.md and PREFIX.csv
  std::vector<std::string> backends;      // --backends a,b,...; empty = every registered one
  double eps = 1e-6;                      // --eps: eps_abs = eps_rel of every solve
  double time_limit = 10.0;               // --time-limit, seconds per solve (also the time a
                                          // failure is charged in the geometric mean)
  int repeats = 1;                        // --repeats: the fastest of this many solves counts
  std::string maros_dir;                  // --maros DIR; empty = the bundled tests/data copy
  std::string export_dir;                 // --export DIR: also write every problem as JSON
                                          // (DIR is created when missing)
};

// Exit code: 0 report written, 1 a problem could not be built, 2 bad arguments (unknown
// backend, eps or time limit not positive, repeats < 1) or unwritable output.
int RunQpBenchCommand(const QpBenchArgs& args, std::ostream& out, std::ostream& err);

}  // namespace trajlab
