// Independent truth shared by the QP test suites (qp_test and qp_backends_test): a dense
// builder, a brute-force active-set enumeration for tiny strictly convex QPs, a generator of
// such QPs with mixed rows, and the published Maros–Mészáros optima.
#pragma once

#include <map>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "solvers/qp/qp_problem.h"
#include "solvers/qp/qp_solver.h"

namespace trajlab {
namespace testing_util {

// A compressed sparse copy of a dense matrix.
SparseMatrix Sparse(const Eigen::MatrixXd& dense);

// A QpProblem from dense P (full symmetric), q, A, l, u.
QpProblem DenseQp(const Eigen::MatrixXd& P, const Eigen::VectorXd& q, const Eigen::MatrixXd& A,
                  const Eigen::VectorXd& l, const Eigen::VectorXd& u);

struct BruteForceOptimum {
  bool found = false;
  Eigen::VectorXd x;
  double objective = INFINITY;  // ½xᵀPx + qᵀx (no constant)
};

// Enumerates every assignment of the rows to {inactive, at lower, at upper} (equalities are
// always at their value), solves the KKT system of each densely, and keeps the feasible
// points whose multipliers have the right signs (y ≤ 0 at l, y ≥ 0 at u: Px + q + Aᵀy = 0).
// For a strictly convex QP that point is the unique optimum. Cost 3^m dense solves.
BruteForceOptimum BruteForce(const Eigen::MatrixXd& P, const Eigen::VectorXd& q,
                             const Eigen::MatrixXd& A, const Eigen::VectorXd& l,
                             const Eigen::VectorXd& u);

struct RandomQp {
  Eigen::MatrixXd P, A;
  Eigen::VectorXd q, l, u;
  QpProblem ToProblem() const { return DenseQp(P, q, A, l, u); }
};

// A strictly convex QP (P = MᵀM + 0.1·I) with n ∈ [2, max_n] built around a random point so
// that it is feasible: at most min(2, n − 1) equality rows, 1–3 general inequality rows
// (two-sided, upper-only or lower-only) and up to 2 single-variable box rows. With
// equality_only, 1..n−1 equality rows and nothing else.
RandomQp MakeRandomQp(std::mt19937* rng, int max_n = 4, bool equality_only = false);

// A QP that is primal infeasible by construction: random rows with room around 0, plus either
// a·x ≥ 1 with 2a·x ≤ −1, or a·x ≥ 0, b·x ≥ 0 with (a + b)·x ≤ −0.5. P is positive definite,
// zero or rank one (kind = trial % 3); n ∈ [1, 5].
QpProblem MakeInfeasibleQp(std::mt19937* rng, int kind);

// Whether y (size m) is a Farkas certificate of primal infeasibility of `problem`:
// ‖Aᵀy‖∞ ≤ eps·‖y‖∞ and uᵀy⁺ + lᵀy⁻ ≤ −eps·‖y‖∞ (no side of an infinite bound in use).
// `why` says which part fails.
bool IsFarkasCertificate(const QpProblem& problem, const Eigen::VectorXd& y, double eps,
                         std::string* why);

// `solver` on `trials` problems of MakeInfeasibleQp (seeded, kinds in turn): how many it called
// infeasible, how many success (a defect: none is feasible), and for every infeasible answer
// whose y is not a certificate at `eps`, "trial K: why".
struct InfeasibleSweep {
  int infeasible = 0;
  int successes = 0;
  std::vector<std::string> bad_certificates;
};
InfeasibleSweep SweepInfeasibleQps(const QpSolver& solver, const QpSettings& settings,
                                   unsigned seed, int trials, double eps);

// Column opt_pdf_1997 of tests/data/maros_meszaros/optimal_values.csv by problem name.
std::map<std::string, double> PublishedMarosOptima();

// Objective tolerance of the Maros–Mészáros tests: relative to |published| except for optima
// near 0 (HS51, TAME), which are judged absolutely.
double MarosObjectiveTolerance(double published, double relative, double absolute);

}  // namespace testing_util
}  // namespace trajlab
