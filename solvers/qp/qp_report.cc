#include "solvers/qp/qp_report.h"

#include <sstream>

namespace trajlab {

std::string BriefReport(const QpSolution& solution) {
  std::ostringstream os;
  os << (solution.backend.empty() ? "QP" : solution.backend) << ": " << ToString(solution.status)
     << ", " << solution.iterations << (solution.iterations == 1 ? " iteration" : " iterations");
  os.precision(10);
  os << ", objective " << solution.objective;
  os.precision(3);
  os << ", r_p " << solution.residuals.primal << ", r_d " << solution.residuals.dual << ", gap "
     << solution.residuals.gap;
  os.precision(4);
  os << ", " << solution.solve_time_s * 1e3 << " ms";
  if (solution.polish_attempted) os << ", polish " << (solution.polished ? "accepted" : "rejected");
  if (!solution.message.empty()) os << "; " << solution.message;
  return os.str();
}

std::string FullReport(const QpSolution& solution) {
  // Keys padded to one column ("iterations:" is the longest).
  std::ostringstream os;
  os << "backend:    " << solution.backend << "\n"
     << "status:     " << ToString(solution.status) << "\n";
  if (!solution.message.empty()) os << "message:    " << solution.message << "\n";
  os.precision(10);
  os << "objective:  " << solution.objective << "\n";
  os.precision(3);
  os << "r_p:        " << solution.residuals.primal << "\n"
     << "r_d:        " << solution.residuals.dual << "\n"
     << "gap:        " << solution.residuals.gap << "\n"
     << "iterations: " << solution.iterations << "\n";
  os.precision(4);
  os << "time:       " << solution.solve_time_s * 1e3 << " ms\n";
  if (solution.polish_attempted) os << "polish:     " << solution.polish_report << "\n";
  return os.str();
}

}  // namespace trajlab
