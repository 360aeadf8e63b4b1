#include "solvers/qp/convexity_check.h"

#include <sstream>
#include <vector>

#include "solvers/qp/qp_solver.h"
#include "solvers/qp/quasidefinite_ldl.h"

namespace trajlab {

bool IsPositiveSemidefinite(const SparseMatrix& upper, std::string* why) {
  const int n = static_cast<int>(upper.cols());
  if (n == 0) return true;
  const double largest = MaxAbsEntry(upper);
  if (largest == 0.0) return true;  // a linear programme
  const double shift = kConvexityShift * largest;
  // Upper triangle of P + δI in CSC, every diagonal entry present (LDL needs them).
  std::vector<int> colptr(static_cast<std::size_t>(n) + 1, 0);
  std::vector<int> rowind;
  std::vector<double> values;
  rowind.reserve(static_cast<std::size_t>(upper.nonZeros()) + n);
  values.reserve(rowind.capacity());
  for (int col = 0; col < n; ++col) {
    double diagonal = shift;
    for (SparseMatrix::InnerIterator it(upper, col); it; ++it) {
      if (it.row() < col) {
        rowind.push_back(it.row());
        values.push_back(it.value());
      } else if (it.row() == col) {
        diagonal += it.value();
      }
    }
    rowind.push_back(col);
    values.push_back(diagonal);
    colptr[static_cast<std::size_t>(col) + 1] = static_cast<int>(rowind.size());
  }
  QuasiDefiniteLdl ldl;
  std::string error;
  if (!ldl.Analyze(n, colptr.data(), rowind.data(), &error)) {
    if (why) *why = "the convexity check could not analyse P: " + error;
    return false;
  }
  std::ostringstream os;
  if (!ldl.Factorize(values.data(), &error)) {
    // A zero pivot: P + δI is singular, so P has the eigenvalue −δ < 0.
    os << "P + " << shift << "·I has a zero pivot in its LDLᵀ factorisation";
    if (why) *why = os.str();
    return false;
  }
  const int positive = ldl.PositivePivots();
  if (positive == n) return true;
  os << "P + " << shift << "·I (shift " << kConvexityShift << " × max|P|) has " << n - positive
     << " non-positive pivot(s) of " << n << " in its LDLᵀ factorisation: P has a negative "
     << "eigenvalue below −" << shift;
  if (why) *why = os.str();
  return false;
}

}  // namespace trajlab
