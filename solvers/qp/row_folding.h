// Which inequality rows of a QP can leave the KKT system of a Newton or ADMM step: eliminating
// row i (its equation ties its multiplier to A_i x) adds w_i·A_iᵀA_i to the (1,1) block, which
// costs no fill when every pair of the row's columns is already a nonzero of P's pattern (a box
// row on one variable; a velocity or acceleration row inside one Bezier segment's dense
// Hessian block). Used by admm (weight ρ_i) and ipm (weight λ/s).
#pragma once

namespace trajlab {

// Rows with more nonzeros than this stay in the KKT system (the test is quadratic in them).
constexpr int kMaxFoldedRowNonzeros = 16;

// `p_colptr`, `p_rowind`: the upper triangle of P in CSC with sorted row indices (diagonal
// optional); `columns`: the `count` column indices of the row. True when the row has at most
// kMaxFoldedRowNonzeros entries and every pair of distinct columns (a < b) is stored in P.
bool RowFoldsWithoutFill(const int* p_colptr, const int* p_rowind, const int* columns, int count);

}  // namespace trajlab
