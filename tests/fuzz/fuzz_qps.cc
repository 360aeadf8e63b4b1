// libFuzzer target: the QPS reader (solvers/qp/qps_reader.h) on arbitrary text. A success is
// a structurally valid QP (ValidateQpProblem finds nothing wrong with its shapes).
#include <cstdint>
#include <cstdlib>
#include <string>

#include "solvers/qp/qps_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  trajlab::QpsModel model;
  std::string error;
  if (!trajlab::ParseQps(text, "fuzz.qps", trajlab::QpsReaderOptions{}, &model, &error)) {
    if (error.empty()) std::abort();
    return 0;
  }
  const trajlab::QpProblem& p = model.problem;
  const int n = p.num_variables();
  if (p.P.rows() != n || p.P.cols() != n || p.A.cols() != n) std::abort();
  if (p.l.size() != p.A.rows() || p.u.size() != p.A.rows()) std::abort();
  if (static_cast<int>(model.variable_names.size()) != n) std::abort();
  return 0;
}
