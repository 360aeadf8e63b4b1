#include "solvers/qp/quasidefinite_ldl.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <amd.h>
extern "C" {  // ldl.h has no extern "C" guard of its own
#include <ldl.h>
}

namespace trajlab {

bool QuasiDefiniteLdl::Analyze(int n, const int* colptr, const int* rowind, std::string* error) {
  auto fail = [error](const std::string& text) {
    if (error) *error = text;
    return false;
  };
  factorized_ = false;
  n_ = n;
  if (n < 0) return fail("negative matrix size");
  const int nnz = n > 0 ? colptr[n] : 0;
  // Check the pattern: upper triangle, indices in range, a diagonal in every column.
  for (int col = 0; col < n; ++col) {
    if (colptr[col + 1] < colptr[col]) return fail("column pointers are not monotone");
    bool has_diagonal = false;
    for (int p = colptr[col]; p < colptr[col + 1]; ++p) {
      const int row = rowind[p];
      if (row < 0 || row > col) {
        std::ostringstream os;
        os << "entry (" << row << ", " << col << ") is not in the upper triangle";
        return fail(os.str());
      }
      has_diagonal = has_diagonal || row == col;
    }
    if (!has_diagonal) {
      std::ostringstream os;
      os << "column " << col << " has no diagonal entry";
      return fail(os.str());
    }
  }

  perm_.assign(n, 0);
  inverse_perm_.assign(n, 0);
  if (n > 0) {
    double control[AMD_CONTROL];
    double info[AMD_INFO];
    amd_defaults(control);
    const int status = amd_order(n, colptr, rowind, perm_.data(), control, info);
    if (status != AMD_OK && status != AMD_OK_BUT_JUMBLED) {
      return fail(status == AMD_OUT_OF_MEMORY ? "AMD ran out of memory"
                                              : "AMD rejected the matrix pattern");
    }
  }
  for (int k = 0; k < n; ++k) inverse_perm_[perm_[k]] = k;

  // Upper triangle of the permuted matrix: entry (r, c) moves to (min, max) of the new indices.
  colptr_.assign(n + 1, 0);
  for (int col = 0; col < n; ++col) {
    for (int p = colptr[col]; p < colptr[col + 1]; ++p) {
      const int a = inverse_perm_[rowind[p]];
      const int b = inverse_perm_[col];
      ++colptr_[std::max(a, b) + 1];
    }
  }
  for (int col = 0; col < n; ++col) colptr_[col + 1] += colptr_[col];
  rowind_.assign(nnz, 0);
  values_.assign(nnz, 0.0);
  destination_.assign(nnz, 0);
  std::vector<int> next(colptr_.begin(), colptr_.end() - (n > 0 ? 1 : 0));
  for (int col = 0; col < n; ++col) {
    for (int p = colptr[col]; p < colptr[col + 1]; ++p) {
      const int a = inverse_perm_[rowind[p]];
      const int b = inverse_perm_[col];
      const int q = next[std::max(a, b)]++;
      rowind_[q] = std::min(a, b);
      destination_[p] = q;
    }
  }

  lp_.assign(n + 1, 0);
  parent_.assign(n, 0);
  lnz_.assign(n, 0);
  flag_.assign(n, 0);
  pattern_.assign(n, 0);
  d_.assign(n, 0.0);
  y_work_.assign(n, 0.0);
  permuted_rhs_.assign(n, 0.0);
  if (n > 0) {
    ldl_symbolic(n, colptr_.data(), rowind_.data(), lp_.data(), parent_.data(), lnz_.data(),
                 flag_.data(), nullptr, nullptr);
  }
  li_.assign(std::max(1, lp_[n]), 0);
  lx_.assign(std::max(1, lp_[n]), 0.0);
  d_inv_.assign(n, 0.0);
  row_ptr_.assign(n + 1, 0);
  row_next_.assign(n + 1, 0);
  row_col_.assign(std::max(1, lp_[n]), 0);
  row_val_.assign(std::max(1, lp_[n]), 0.0);
  return true;
}

bool QuasiDefiniteLdl::Factorize(const double* values, std::string* error) {
  factorized_ = false;
  const int nnz = n_ > 0 ? static_cast<int>(destination_.size()) : 0;
  for (int p = 0; p < nnz; ++p) values_[destination_[p]] = values[p];
  if (n_ == 0) {
    factorized_ = true;
    return true;
  }
  const int done = ldl_numeric(n_, colptr_.data(), rowind_.data(), values_.data(), lp_.data(),
                               parent_.data(), lnz_.data(), li_.data(), lx_.data(), d_.data(),
                               y_work_.data(), pattern_.data(), flag_.data(), nullptr, nullptr);
  if (done != n_) {
    if (error) {
      std::ostringstream os;
      os << "LDL factorisation hit a zero pivot at (permuted) column " << done
         << ": the KKT matrix is not quasi-definite";
      *error = os.str();
    }
    return false;
  }
  // The solves below read L by rows in the forward pass and by columns in the backward one,
  // so that both are gathers (a running sum in a register) instead of LDL's column-wise
  // scatter in the forward pass, whose stores the next column reloads. D is applied as D⁻¹.
  std::fill(row_ptr_.begin(), row_ptr_.end(), 0);
  for (int p = 0; p < lp_[n_]; ++p) ++row_ptr_[li_[p] + 1];
  for (int k = 0; k < n_; ++k) row_ptr_[k + 1] += row_ptr_[k];
  std::copy(row_ptr_.begin(), row_ptr_.end() - 1, row_next_.begin());
  for (int col = 0; col < n_; ++col) {
    for (int p = lp_[col]; p < lp_[col + 1]; ++p) {
      const int q = row_next_[li_[p]]++;
      row_col_[q] = col;
      row_val_[q] = lx_[p];
    }
  }
  for (int k = 0; k < n_; ++k) d_inv_[k] = 1.0 / d_[k];
  factorized_ = true;
  return true;
}

void QuasiDefiniteLdl::Solve(double* rhs) {
  if (n_ == 0) return;
  double* work = permuted_rhs_.data();
  for (int k = 0; k < n_; ++k) work[k] = rhs[perm_[k]];
  // L·w = b, row k of L (strictly lower) holds the columns < k.
  const int* row_ptr = row_ptr_.data();
  const int* row_col = row_col_.data();
  const double* row_val = row_val_.data();
  for (int k = 0; k < n_; ++k) {
    double sum = work[k];
    for (int p = row_ptr[k]; p < row_ptr[k + 1]; ++p) sum -= row_val[p] * work[row_col[p]];
    work[k] = sum;
  }
  // Lᵀ·x = D⁻¹w, column k of L holds the rows > k, already final when k is reached.
  const int* lp = lp_.data();
  const int* li = li_.data();
  const double* lx = lx_.data();
  const double* d_inv = d_inv_.data();
  for (int k = n_ - 1; k >= 0; --k) {
    double sum = work[k] * d_inv[k];
    for (int p = lp[k]; p < lp[k + 1]; ++p) sum -= lx[p] * work[li[p]];
    work[k] = sum;
  }
  for (int k = 0; k < n_; ++k) rhs[perm_[k]] = work[k];
}

int QuasiDefiniteLdl::PositivePivots() const {
  int count = 0;
  for (int k = 0; k < n_; ++k) count += d_[k] > 0.0 ? 1 : 0;
  return count;
}

double QuasiDefiniteLdl::MinPivotRatio() const {
  if (n_ == 0) return 0.0;
  double smallest = INFINITY, largest = 0.0;
  for (int k = 0; k < n_; ++k) {
    smallest = std::min(smallest, std::abs(d_[k]));
    largest = std::max(largest, std::abs(d_[k]));
  }
  return largest > 0.0 ? smallest / largest : 0.0;
}

}  // namespace trajlab
