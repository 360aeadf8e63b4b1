// libFuzzer target: the QP JSON loader (solvers/qp/qp_json.h) on arbitrary text. A success
// is structurally consistent, and validation then never throws.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "solvers/qp/qp_json.h"
#include "solvers/qp/qp_problem.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  trajlab::QpProblem problem;
  std::string error;
  if (!trajlab::QpProblemFromJson(text, &problem, &error)) {
    if (error.empty()) std::abort();
    return 0;
  }
  const int n = problem.num_variables();
  if (problem.P.rows() != n || problem.A.cols() != n) std::abort();
  if (problem.l.size() != problem.A.rows() || problem.u.size() != problem.A.rows()) std::abort();
  (void)trajlab::ValidateQpProblem(problem);
  return 0;
}
