// `trajlab qp-bench`: a qpbenchmark-style comparison of the QP backends (docs/qp_benchmark.md)
// over the bundled Maros–Mészáros problems and trajectory QPs generated deterministically at
// run time by the project's own formulations. Every (problem, backend) pair is solved
// serially (ipopt is not thread-safe); a backend that fails or refuses a problem is a row with
// its status, never a crash. Writes <out>.md (summary + per-problem tables) and <out>.csv
// (one row per problem and backend).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "solvers/qp/qp_problem.h"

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

// One problem of the benchmark set.
struct QpBenchProblem {
  std::string name;    // e.g. "HS21", "min_snap_ineq h=50", "bezier_corridor seed=2"
  std::string family;  // "maros_meszaros", "min_snap", "min_snap_ineq", "bezier_corridor"
  QpProblem problem;
};

// The monomial minimum-snap QP with inequality rows (2-D, degree 7, 16·segments variables):
// waypoints of a seeded random walk, T_j = 0.5 + step length, equality rows for the waypoints
// and for continuity of derivatives 1..3 (rest at both ends), and box rows keeping p(τ) for
// τ = 1/4, 1/2, 3/4 inside the bounding box of the segment's end waypoints grown by 0.1 m.
QpProblem MinSnapWithInequalitiesQp(int segments);

// The whole set: the eight Maros–Mészáros problems, min_snap (equality-only, formulation
// min_snap) and min_snap_ineq at 10/50/100 segments, and bezier_corridor QPs of three
// generated homes (seeds 1..3, A* path, box_inflation corridor, trapezoidal times lengthened
// by the optimiser's retry until admm finds the QP feasible). False with a message when a
// file cannot be read or a generator fails.
bool BuildQpBenchProblems(const std::string& maros_dir, std::vector<QpBenchProblem>* problems,
                          std::string* error);

// Exit code: 0 report written, 1 a problem could not be built, 2 bad arguments (unknown
// backend, eps or time limit not positive, repeats < 1) or unwritable output.
int RunQpBenchCommand(const QpBenchArgs& args, std::ostream& out, std::ostream& err);

}  // namespace trajlab
