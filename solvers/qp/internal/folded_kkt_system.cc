#include "solvers/qp/internal/folded_kkt_system.h"

#include <algorithm>

#include "solvers/qp/row_folding.h"

namespace trajlab {
namespace qp_internal {

Csc BuildKkt(const Csc& p_upper, const Csc& a_rows, const std::vector<int>& rows, double reg_x,
             const std::vector<double>& neg_diag, std::vector<int>* diag_pos) {
  const int n = p_upper.cols;
  const int k = static_cast<int>(rows.size());
  Csc kkt;
  kkt.rows = kkt.cols = n + k;
  kkt.colptr.reserve(n + k + 1);
  std::size_t nnz = p_upper.rowind.size() + n + k;
  for (int row : rows) nnz += a_rows.colptr[row + 1] - a_rows.colptr[row];
  kkt.rowind.reserve(nnz);
  kkt.values.reserve(nnz);
  kkt.colptr.push_back(0);
  for (int col = 0; col < n; ++col) {
    double diagonal = reg_x;
    for (int p = p_upper.colptr[col]; p < p_upper.colptr[col + 1]; ++p) {
      const int row = p_upper.rowind[p];
      if (row == col) {
        diagonal += p_upper.values[p];
      } else {
        kkt.rowind.push_back(row);
        kkt.values.push_back(p_upper.values[p]);
      }
    }
    kkt.rowind.push_back(col);
    kkt.values.push_back(diagonal);
    kkt.colptr.push_back(static_cast<int>(kkt.rowind.size()));
  }
  diag_pos->assign(k, 0);
  for (int s = 0; s < k; ++s) {
    const int row = rows[s];
    for (int p = a_rows.colptr[row]; p < a_rows.colptr[row + 1]; ++p) {
      kkt.rowind.push_back(a_rows.rowind[p]);
      kkt.values.push_back(a_rows.values[p]);
    }
    (*diag_pos)[s] = static_cast<int>(kkt.rowind.size());
    kkt.rowind.push_back(n + s);
    kkt.values.push_back(-neg_diag[s]);
    kkt.colptr.push_back(static_cast<int>(kkt.rowind.size()));
  }
  return kkt;
}

void FoldedKktSystem::Build(const Csc& p_upper, const Csc& a_rows,
                            const std::vector<char>& foldable, double reg_x) {
  const int n = p_upper.cols;
  const int m = a_rows.cols;
  kept_rows_.clear();
  folded_rows_.clear();
  kept_rows_.reserve(m);
  system_index_.assign(m, -1);
  for (int i = 0; i < m; ++i) {
    const int begin = a_rows.colptr[i];
    const int end = a_rows.colptr[i + 1];
    const bool fold = foldable[i] && RowFoldsWithoutFill(p_upper.colptr.data(),
                                                         p_upper.rowind.data(),
                                                         a_rows.rowind.data() + begin,
                                                         end - begin);
    if (fold) {
      folded_rows_.push_back(i);
    } else {
      system_index_[i] = n + static_cast<int>(kept_rows_.size());
      kept_rows_.push_back(i);
    }
  }
  std::vector<int> unused;
  matrix_ = BuildKkt(p_upper, a_rows, kept_rows_, reg_x,
                     std::vector<double>(kept_rows_.size(), 0.0), &unused);
  base_values_ = matrix_.values;
  // Position of entry (a, b), a ≤ b, of the (1,1) block: column b holds P's off-diagonal rows
  // (sorted) and then the diagonal; folding guarantees that (a, b) is stored.
  auto position = [this](int a, int b) {
    const int begin = matrix_.colptr[b];
    const int diagonal = matrix_.colptr[b + 1] - 1;
    if (a == b) return diagonal;
    const int* found =
        std::lower_bound(matrix_.rowind.data() + begin, matrix_.rowind.data() + diagonal, a);
    return static_cast<int>(found - matrix_.rowind.data());
  };
  folded_entries_.clear();
  for (int i : folded_rows_) {
    for (int p = a_rows.colptr[i]; p < a_rows.colptr[i + 1]; ++p) {
      for (int r = p; r < a_rows.colptr[i + 1]; ++r) {
        const int a = a_rows.rowind[p];
        const int b = a_rows.rowind[r];
        // (AᵢᵀAᵢ)_ab = Aᵢₐ·Aᵢb; each pair a ≠ b once, at its upper-triangle place.
        folded_entries_.push_back({position(std::min(a, b), std::max(a, b)), i,
                                   a_rows.values[p] * a_rows.values[r]});
      }
    }
  }
}

void FoldedKktSystem::AssembleFolded(const double* weight) {
  std::copy(base_values_.begin(), base_values_.end(), matrix_.values.begin());
  for (const FoldedEntry& e : folded_entries_) {
    matrix_.values[e.position] += weight[e.row] * e.coefficient;
  }
}

}  // namespace qp_internal
}  // namespace trajlab
