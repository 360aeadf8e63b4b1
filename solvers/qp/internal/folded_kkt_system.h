// The reduced quasi-definite KKT system that admm's x-step and ipm's Newton step both solve
// (docs/qp.md, "Reduced KKT system"; docs/qp_ipm.md): inequality rows whose columns pairwise
// share a nonzero of P are eliminated into the (1,1) block as wᵢAᵢᵀAᵢ (wᵢ = ρᵢ for admm,
// λ/s for ipm; solvers/qp/row_folding.h), the other rows stay with a diagonal −dᵢ:
//
//   K = [P + reg_x·I + Σ_folded wᵢAᵢᵀAᵢ,  A_Kᵀ;  A_K,  −diag(d)].
//
// The pattern is fixed once; the backends rewrite the values (AssembleFolded, then their own
// diagonals) before each numeric factorisation.
#pragma once

#include <vector>

#include "solvers/qp/internal/sparse_kernels.h"

namespace trajlab {
namespace qp_internal {

// Upper triangle of [P + reg_x·I, A_Sᵀ; A_S, −diag(neg_diag)], A_S = the rows `rows` of A
// (`a_rows` is the CSC of Aᵀ, i.e. A by rows, with sorted indices). Column j < n holds P's
// off-diagonal rows then the diagonal; column n + s holds row rows[s] of A then its diagonal,
// whose value position is stored in (*diag_pos)[s].
Csc BuildKkt(const Csc& p_upper, const Csc& a_rows, const std::vector<int>& rows, double reg_x,
             const std::vector<double>& neg_diag, std::vector<int>* diag_pos);

class FoldedKktSystem {
 public:
  // Row i of A (column i of `a_rows`) folds when foldable[i] and RowFoldsWithoutFill on P's
  // pattern; the others are kept. `p_upper` must hold sorted row indices. The kept rows'
  // diagonal values start at 0: the caller sets them after every AssembleFolded.
  void Build(const Csc& p_upper, const Csc& a_rows, const std::vector<char>& foldable,
             double reg_x);

  int size() const { return matrix_.cols; }
  const std::vector<int>& kept_rows() const { return kept_rows_; }
  const std::vector<int>& folded_rows() const { return folded_rows_; }
  // n + the kept position of row i, or −1 when row i is folded.
  const std::vector<int>& system_index() const { return system_index_; }

  // The pattern (for QuasiDefiniteLdl::Analyze) and the current values.
  const Csc& matrix() const { return matrix_; }
  double* values() { return matrix_.values.data(); }
  // Value position of the diagonal of column j (rows are sorted, the diagonal comes last).
  int DiagonalPosition(int column) const { return matrix_.colptr[column + 1] - 1; }

  // values = the weight-free part + Σ_folded weight[i]·AᵢᵀAᵢ (weight indexed by row of A).
  void AssembleFolded(const double* weight);

 private:
  // weight[row]·coefficient lands at values[position], for every pair (a ≤ b) of a folded row.
  struct FoldedEntry {
    int position;
    int row;
    double coefficient;  // A_row,a · A_row,b
  };

  std::vector<int> kept_rows_;
  std::vector<int> folded_rows_;
  std::vector<int> system_index_;
  std::vector<FoldedEntry> folded_entries_;
  std::vector<double> base_values_;
  Csc matrix_;
};

}  // namespace qp_internal
}  // namespace trajlab
