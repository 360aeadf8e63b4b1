#include "solvers/qp/row_folding.h"

#include <algorithm>

namespace trajlab {

bool RowFoldsWithoutFill(const int* p_colptr, const int* p_rowind, const int* columns, int count) {
  if (count > kMaxFoldedRowNonzeros) return false;
  for (int p = 0; p < count; ++p) {
    for (int r = p + 1; r < count; ++r) {
      const int a = std::min(columns[p], columns[r]);
      const int b = std::max(columns[p], columns[r]);
      if (a == b) continue;
      const int* begin = p_rowind + p_colptr[b];
      const int* end = p_rowind + p_colptr[b + 1];
      if (!std::binary_search(begin, end, a)) return false;
    }
  }
  return true;
}

}  // namespace trajlab
