// Human-readable reports of a QP solve, written once for every command that prints one (the
// house version of Ceres' Summary::BriefReport / FullReport).
#pragma once

#include <string>

#include "solvers/qp/qp_solver.h"

namespace trajlab {

// One line: "admm: success, 12 iterations, objective -99.96, r_p 1.2e-09, r_d 3.4e-10,
// gap 5.6e-09, 1.234 ms" (", polish accepted" / ", polish rejected" when polishing ran,
// "; <message>" when there is one). No trailing newline.
std::string BriefReport(const QpSolution& solution);

// A table of "key: value" lines, each ending in '\n': backend, status, message (when not
// empty), objective (10 significant digits), r_p, r_d, gap (3 digits), iterations, time (ms,
// 4 digits) and polish (its report, when polishing ran).
std::string FullReport(const QpSolution& solution);

}  // namespace trajlab
