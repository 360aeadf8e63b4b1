// Sparse LDLᵀ factorisation of a symmetric quasi-definite matrix K = [H, Bᵀ; B, −G] with
// H, G positive definite (Vanderbei: such a K has an LDLᵀ factorisation for EVERY symmetric
// permutation, so the fill-reducing AMD ordering can be chosen once from the pattern alone).
// Used by the admm backend for its reduced KKT system and for solution polishing.
//
// The pattern is analysed once (AMD ordering + symbolic factorisation); the numeric
// factorisation can be repeated with new values on the same pattern (e.g. after a ρ update)
// without any allocation. Built on SuiteSparse LDL and AMD.
#pragma once

#include <string>
#include <vector>

namespace trajlab {

class QuasiDefiniteLdl {
 public:
  // `colptr` (size n+1), `rowind` (size colptr[n]) give the upper triangle, diagonal included,
  // of a symmetric n×n matrix in CSC form. Every diagonal entry must be present; rows within
  // a column need not be sorted. Computes the AMD ordering and the symbolic factorisation.
  // Returns false with a message when the pattern is unusable.
  bool Analyze(int n, const int* colptr, const int* rowind, std::string* error);

  // Numeric factorisation with `values` aligned with the `rowind` given to Analyze.
  // Returns false when a pivot is exactly zero (the matrix is not quasi-definite).
  bool Factorize(const double* values, std::string* error);

  // Solves K·x = b in place (rhs holds b on entry, x on exit). Requires Factorize.
  // Uses the object's preallocated workspace: one Solve at a time per object.
  void Solve(double* rhs);

  int size() const { return n_; }
  // Number of positive pivots of D: for K = [H, Bᵀ; B, −G] it equals dim(H).
  int PositivePivots() const;
  // min |D_kk| / max |D_kk| (0 for an empty matrix): near 0, the matrix is singular to
  // working precision.
  double MinPivotRatio() const;
  // Nonzeros of the factor L (strictly lower part), a measure of the solve cost.
  int FactorNonzeros() const { return n_ > 0 ? lp_[n_] : 0; }

 private:
  int n_ = 0;
  std::vector<int> perm_;            // new index k -> original index perm_[k]
  std::vector<int> inverse_perm_;    // original index -> new index
  // Upper triangle of perm(K) in CSC, and where each input entry lands in it.
  std::vector<int> colptr_;
  std::vector<int> rowind_;
  std::vector<double> values_;
  std::vector<int> destination_;
  // LDL symbolic and numeric data.
  std::vector<int> lp_, parent_, lnz_, li_, flag_, pattern_;
  std::vector<double> lx_, d_, y_work_;
  // L by rows (for the forward solve) and D⁻¹, refreshed by every Factorize.
  std::vector<int> row_ptr_, row_next_, row_col_;
  std::vector<double> row_val_, d_inv_;
  std::vector<double> permuted_rhs_;
  bool factorized_ = false;
};

}  // namespace trajlab
