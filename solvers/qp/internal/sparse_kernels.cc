#include "solvers/qp/internal/sparse_kernels.h"

#include <algorithm>

namespace trajlab {
namespace qp_internal {

Csc ToCsc(const SparseMatrix& matrix) {
  SparseMatrix compressed;
  const SparseMatrix* source = &matrix;
  if (!matrix.isCompressed()) {
    compressed = matrix;
    compressed.makeCompressed();
    source = &compressed;
  }
  Csc out;
  out.rows = static_cast<int>(source->rows());
  out.cols = static_cast<int>(source->cols());
  const int nnz = static_cast<int>(source->nonZeros());
  out.colptr.assign(source->outerIndexPtr(), source->outerIndexPtr() + out.cols + 1);
  out.rowind.assign(source->innerIndexPtr(), source->innerIndexPtr() + nnz);
  out.values.assign(source->valuePtr(), source->valuePtr() + nnz);
  return out;
}

Csc Transpose(const Csc& a) {
  Csc t;
  t.rows = a.cols;
  t.cols = a.rows;
  t.colptr.assign(a.rows + 1, 0);
  for (int row : a.rowind) ++t.colptr[row + 1];
  for (int i = 0; i < a.rows; ++i) t.colptr[i + 1] += t.colptr[i];
  t.rowind.resize(a.rowind.size());
  t.values.resize(a.values.size());
  std::vector<int> next(t.colptr.begin(), t.colptr.end() - 1);
  for (int col = 0; col < a.cols; ++col) {
    for (int p = a.colptr[col]; p < a.colptr[col + 1]; ++p) {
      const int q = next[a.rowind[p]]++;
      t.rowind[q] = col;
      t.values[q] = a.values[p];
    }
  }
  return t;
}

void Multiply(const Csc& a, const double* x, double* out) {
  std::fill(out, out + a.rows, 0.0);
  for (int col = 0; col < a.cols; ++col) {
    const double xc = x[col];
    if (xc == 0.0) continue;
    for (int p = a.colptr[col]; p < a.colptr[col + 1]; ++p) out[a.rowind[p]] += a.values[p] * xc;
  }
}

void MultiplyTransposed(const Csc& a, const double* y, double* out) {
  for (int col = 0; col < a.cols; ++col) {
    double sum = 0.0;
    for (int p = a.colptr[col]; p < a.colptr[col + 1]; ++p) sum += a.values[p] * y[a.rowind[p]];
    out[col] = sum;
  }
}

void MultiplySymmetricUpper(const Csc& p_upper, const double* x, double* out) {
  std::fill(out, out + p_upper.rows, 0.0);
  for (int col = 0; col < p_upper.cols; ++col) {
    const double xc = x[col];
    double sum = 0.0;
    for (int p = p_upper.colptr[col]; p < p_upper.colptr[col + 1]; ++p) {
      const int row = p_upper.rowind[p];
      const double v = p_upper.values[p];
      out[row] += v * xc;
      if (row != col) sum += v * x[row];
    }
    out[col] += sum;
  }
}

}  // namespace qp_internal
}  // namespace trajlab
