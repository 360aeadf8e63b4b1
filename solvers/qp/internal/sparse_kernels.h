// Compressed-column (CSC) matrices in plain arrays, the form SuiteSparse LDL and AMD read, and
// the products the iterative backends need on them (docs/qp.md, "Source layout").
#pragma once

#include <vector>

#include "solvers/qp/qp_problem.h"

namespace trajlab {
namespace qp_internal {

// A rows × cols matrix in CSC: column c holds rowind/values[colptr[c], colptr[c + 1]).
struct Csc {
  int rows = 0;
  int cols = 0;
  std::vector<int> colptr;
  std::vector<int> rowind;
  std::vector<double> values;
};

// The stored entries of `matrix` (compressed first when it is not).
Csc ToCsc(const SparseMatrix& matrix);

// Aᵀ in CSC (i.e. A by rows); row indices come out sorted within each column.
Csc Transpose(const Csc& a);

// out = A·x (out has a.rows entries).
void Multiply(const Csc& a, const double* x, double* out);

// out = Aᵀ·y (out has a.cols entries).
void MultiplyTransposed(const Csc& a, const double* y, double* out);

// out = P·x for a symmetric P stored as its upper triangle.
void MultiplySymmetricUpper(const Csc& p_upper, const double* x, double* out);

}  // namespace qp_internal
}  // namespace trajlab
