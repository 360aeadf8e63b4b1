#include "solvers/qp/equality_projection.h"

#include <vector>

#include <Eigen/SparseCore>

#include "solvers/qp/quasidefinite_ldl.h"

namespace trajlab {

EqualityProjection ProjectOntoEqualityRows(const QpProblem& problem, Eigen::VectorXd* x) {
  EqualityProjection out;
  std::vector<int> rows;
  for (int i = 0; i < problem.num_constraints(); ++i) {
    if (problem.l[i] == problem.u[i]) rows.push_back(i);
  }
  if (rows.empty()) {
    out.message = "no equality rows";
    return out;
  }
  // A_E (equality rows only), row-major so that selecting rows is cheap.
  const Eigen::SparseMatrix<double, Eigen::RowMajor> a_rows(problem.A);
  Eigen::SparseMatrix<double, Eigen::RowMajor> a_e(static_cast<int>(rows.size()),
                                                   problem.num_variables());
  Eigen::VectorXd b(rows.size());
  {
    std::vector<Eigen::Triplet<double>> entries;
    for (std::size_t r = 0; r < rows.size(); ++r) {
      for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(a_rows, rows[r]); it;
           ++it) {
        entries.emplace_back(static_cast<int>(r), it.col(), it.value());
      }
      b[static_cast<Eigen::Index>(r)] = problem.u[rows[r]];
    }
    a_e.setFromTriplets(entries.begin(), entries.end());
  }
  // The Gram matrix A_E A_Eᵀ is positive definite exactly when the rows are independent: its
  // LDLᵀ (SuiteSparse, AMD ordering; upper triangle) then has only positive pivots.
  Eigen::SparseMatrix<double> gram = a_e * a_e.transpose();
  gram = gram.triangularView<Eigen::Upper>();
  gram.makeCompressed();
  Eigen::VectorXd residual = a_e * (*x) - b;
  out.residual_before = out.residual_after = residual.cwiseAbs().maxCoeff();
  QuasiDefiniteLdl ldl;
  std::string error;
  const int m = static_cast<int>(rows.size());
  const bool factored =
      ldl.Analyze(m, gram.outerIndexPtr(), gram.innerIndexPtr(), &error) &&
      ldl.Factorize(gram.valuePtr(), &error) && ldl.PositivePivots() == m &&
      ldl.MinPivotRatio() > 1e-12;  // a pivot zero up to rounding: dependent rows
  if (!factored) {
    out.message = "the equality rows are linearly dependent (A_E A_Eᵀ is singular)";
    return out;
  }
  auto solve = [&ldl](const Eigen::VectorXd& rhs) {
    Eigen::VectorXd z = rhs;
    ldl.Solve(z.data());
    return z;
  };
  Eigen::VectorXd projected = *x;
  for (int pass = 0; pass < 2; ++pass) {  // the second pass removes the first one's rounding
    projected -= a_e.transpose() * solve(residual);
    residual = a_e * projected - b;
  }
  const double after = residual.cwiseAbs().maxCoeff();
  if (!projected.allFinite() || !(after < out.residual_before)) {
    out.message = "the projection did not reduce the equality residual";
    return out;
  }
  out.applied = true;
  out.residual_after = after;
  out.step = (projected - *x).cwiseAbs().maxCoeff();
  *x = projected;
  return out;
}

}  // namespace trajlab
