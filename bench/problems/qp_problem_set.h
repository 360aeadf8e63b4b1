// The QP problems trajlab benchmarks and tests its backends on: the bundled Maros–Mészáros
// problems (tests/data/maros_meszaros) and trajectory QPs generated deterministically by the
// project's own formulations. Used by `trajlab qp-bench` (docs/qp_benchmark.md), the
// qp_benchmark program and the QP test suites; no command-line code here.
#pragma once

#include <string>
#include <vector>

#include "solvers/qp/qp_problem.h"

namespace trajlab {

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

// The eight bundled Maros–Mészáros problems: GENHS28, HS21, HS35, HS51, HS76, QAFIRO,
// QPTEST, TAME.
const std::vector<std::string>& MarosMeszarosProblemNames();

// The source tree's tests/data/maros_meszaros (compiled in).
std::string BundledMarosMeszarosDir();

// Reads `dir`/`name`.QPS into `problem` (qps_reader.h); false with a message otherwise.
bool LoadMarosMeszarosProblem(const std::string& dir, const std::string& name,
                              QpProblem* problem, std::string* error);

}  // namespace trajlab
