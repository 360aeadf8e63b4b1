#include "tests/qp/qp_test_support.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include <Eigen/Dense>

namespace trajlab {
namespace testing_util {

SparseMatrix Sparse(const Eigen::MatrixXd& dense) {
  SparseMatrix s = dense.sparseView();
  s.makeCompressed();
  return s;
}

QpProblem DenseQp(const Eigen::MatrixXd& P, const Eigen::VectorXd& q, const Eigen::MatrixXd& A,
                  const Eigen::VectorXd& l, const Eigen::VectorXd& u) {
  QpProblem problem;
  problem.P = UpperTriangle(P.sparseView());
  problem.q = q;
  problem.A = A.sparseView();
  problem.A.makeCompressed();
  problem.l = l;
  problem.u = u;
  return problem;
}

BruteForceOptimum BruteForce(const Eigen::MatrixXd& P, const Eigen::VectorXd& q,
                             const Eigen::MatrixXd& A, const Eigen::VectorXd& l,
                             const Eigen::VectorXd& u) {
  enum RowState { kInactive, kAtLower, kAtUpper, kEquality };
  const int n = static_cast<int>(q.size());
  const int m = static_cast<int>(A.rows());
  std::vector<std::vector<RowState>> choices(m);
  for (int i = 0; i < m; ++i) {
    if (l[i] == u[i]) {
      choices[i] = {kEquality};
      continue;
    }
    choices[i] = {kInactive};
    if (std::isfinite(l[i])) choices[i].push_back(kAtLower);
    if (std::isfinite(u[i])) choices[i].push_back(kAtUpper);
  }
  BruteForceOptimum best;
  std::vector<size_t> pick(m, 0);
  while (true) {
    std::vector<int> active;
    std::vector<double> target;
    for (int i = 0; i < m; ++i) {
      const RowState state = choices[i][pick[i]];
      if (state == kInactive) continue;
      active.push_back(i);
      target.push_back(state == kAtUpper ? u[i] : l[i]);
    }
    const int k = static_cast<int>(active.size());
    if (k <= n) {
      Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + k, n + k);
      Eigen::VectorXd rhs(n + k);
      K.topLeftCorner(n, n) = P;
      rhs.head(n) = -q;
      for (int a = 0; a < k; ++a) {
        K.block(n + a, 0, 1, n) = A.row(active[a]);
        K.block(0, n + a, n, 1) = A.row(active[a]).transpose();
        rhs[n + a] = target[a];
      }
      Eigen::FullPivLU<Eigen::MatrixXd> lu(K);
      if (lu.rank() == n + k) {
        const Eigen::VectorXd sol = lu.solve(rhs);
        const Eigen::VectorXd x = sol.head(n);
        const Eigen::VectorXd Ax = A * x;
        bool ok = true;
        for (int i = 0; i < m && ok; ++i) ok = Ax[i] >= l[i] - 1e-9 && Ax[i] <= u[i] + 1e-9;
        for (int a = 0; a < k && ok; ++a) {
          const RowState state = choices[active[a]][pick[active[a]]];
          if (state == kAtLower) ok = sol[n + a] <= 1e-9;
          if (state == kAtUpper) ok = sol[n + a] >= -1e-9;
        }
        const double objective = 0.5 * x.dot(P * x) + q.dot(x);
        if (ok && objective < best.objective) {
          best.found = true;
          best.x = x;
          best.objective = objective;
        }
      }
    }
    int i = 0;
    while (i < m && ++pick[i] == choices[i].size()) pick[i++] = 0;
    if (i == m) break;
  }
  return best;
}

RandomQp MakeRandomQp(std::mt19937* rng, int max_n, bool equality_only) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> margin(0.05, 1.0);
  const int n = std::uniform_int_distribution<int>(2, std::max(2, max_n))(*rng);
  const int num_eq = equality_only
                         ? std::uniform_int_distribution<int>(1, n - 1)(*rng)
                         : std::uniform_int_distribution<int>(0, std::min(2, n - 1))(*rng);
  const int num_general = equality_only ? 0 : std::uniform_int_distribution<int>(1, 3)(*rng);
  const int num_box =
      equality_only ? 0 : std::uniform_int_distribution<int>(0, std::min(2, n))(*rng);
  const int m = num_eq + num_general + num_box;
  RandomQp qp;
  Eigen::MatrixXd M(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) M(i, j) = unit(*rng);
  }
  qp.P = M.transpose() * M + 0.1 * Eigen::MatrixXd::Identity(n, n);
  qp.q.resize(n);
  for (int j = 0; j < n; ++j) qp.q[j] = 3.0 * unit(*rng);
  Eigen::VectorXd x_feasible(n);
  for (int j = 0; j < n; ++j) x_feasible[j] = unit(*rng);
  qp.A = Eigen::MatrixXd::Zero(m, n);
  qp.l.resize(m);
  qp.u.resize(m);
  int row = 0;
  for (int k = 0; k < num_eq + num_general; ++k, ++row) {
    for (int j = 0; j < n; ++j) qp.A(row, j) = unit(*rng);
    const double value = qp.A.row(row).dot(x_feasible);
    if (k < num_eq) {
      qp.l[row] = qp.u[row] = value;
      continue;
    }
    const int kind = std::uniform_int_distribution<int>(0, 2)(*rng);
    qp.l[row] = kind == 1 ? -INFINITY : value - margin(*rng);
    qp.u[row] = kind == 2 ? INFINITY : value + margin(*rng);
  }
  std::vector<int> vars(n);
  for (int j = 0; j < n; ++j) vars[j] = j;
  std::shuffle(vars.begin(), vars.end(), *rng);
  for (int k = 0; k < num_box; ++k, ++row) {
    const int j = vars[k];
    qp.A(row, j) = 1.0;
    qp.l[row] = x_feasible[j] - margin(*rng);
    qp.u[row] = x_feasible[j] + margin(*rng);
  }
  return qp;
}

std::map<std::string, double> PublishedMarosOptima() {
  std::map<std::string, double> optima;
  std::ifstream file(std::string(TRAJLAB_TEST_DATA_DIR) + "/maros_meszaros/optimal_values.csv");
  std::string line;
  std::getline(file, line);  // header: name,m,n,nz,qn,qnz,opt_pdf_1997,...
  while (std::getline(file, line)) {
    std::stringstream row(line);
    std::string cell, name;
    for (int column = 0; std::getline(row, cell, ','); ++column) {
      if (column == 0) name = cell;
      if (column == 6) optima[name] = std::stod(cell);
    }
  }
  return optima;
}

double MarosObjectiveTolerance(double published, double relative, double absolute) {
  return std::abs(published) > 1e-2 ? relative * std::abs(published) : absolute;
}

QpProblem MakeInfeasibleQp(std::mt19937* rng, int kind) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0.5, 2.0);
  const int n = std::uniform_int_distribution<int>(1, 5)(*rng);
  const int m = std::uniform_int_distribution<int>(1, 7)(*rng);
  auto random_matrix = [&](int rows, int cols) {
    Eigen::MatrixXd out(rows, cols);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j) out(i, j) = normal(*rng);
    return out;
  };
  const Eigen::MatrixXd r = random_matrix(n, n);
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(n, n);
  if (kind == 0) P = r * r.transpose();
  if (kind == 2) P = r.col(0) * r.col(0).transpose();
  const Eigen::VectorXd q = random_matrix(n, 1);
  const Eigen::VectorXd a = random_matrix(n, 1), b = random_matrix(n, 1);
  const bool pair = std::uniform_int_distribution<int>(0, 1)(*rng) == 0;
  const int extra = pair ? 2 : 3;
  Eigen::MatrixXd A(m + extra, n);
  A.topRows(m) = random_matrix(m, n);
  Eigen::VectorXd l(m + extra), u(m + extra);
  for (int i = 0; i < m; ++i) l[i] = -uniform(*rng), u[i] = uniform(*rng);
  if (pair) {
    A.row(m) = a.transpose();
    A.row(m + 1) = 2.0 * a.transpose();
    l[m] = 1.0, u[m] = INFINITY;
    l[m + 1] = -INFINITY, u[m + 1] = -1.0;
  } else {
    A.row(m) = a.transpose();
    A.row(m + 1) = b.transpose();
    A.row(m + 2) = (a + b).transpose();
    l[m] = l[m + 1] = 0.0, u[m] = u[m + 1] = INFINITY;
    l[m + 2] = -INFINITY, u[m + 2] = -0.5;
  }
  return DenseQp(P, q, A, l, u);
}

bool IsFarkasCertificate(const QpProblem& problem, const Eigen::VectorXd& y, double eps,
                         std::string* why) {
  std::ostringstream os;
  if (y.size() != problem.num_constraints()) {
    os << "y has " << y.size() << " entries for " << problem.num_constraints() << " rows";
    *why = os.str();
    return false;
  }
  const double norm = y.cwiseAbs().maxCoeff();
  if (!(norm > 0.0)) {
    *why = "y = 0";
    return false;
  }
  const double aty = (problem.A.transpose() * y).cwiseAbs().maxCoeff() / norm;
  double support = 0.0;
  for (int i = 0; i < problem.num_constraints(); ++i) {
    if (y[i] > 0.0) support += problem.u[i] * y[i];
    if (y[i] < 0.0) support += problem.l[i] * y[i];
  }
  support /= norm;  // +inf when y leans on an infinite bound
  if (aty <= eps && support <= -eps) return true;
  os << "‖Aᵀy‖∞/‖y‖∞ = " << aty << ", (uᵀy⁺ + lᵀy⁻)/‖y‖∞ = " << support << " (eps " << eps
     << ")";
  *why = os.str();
  return false;
}

InfeasibleSweep SweepInfeasibleQps(const QpSolver& solver, const QpSettings& settings,
                                   unsigned seed, int trials, double eps) {
  std::mt19937 rng(seed);
  InfeasibleSweep sweep;
  for (int trial = 0; trial < trials; ++trial) {
    const QpProblem problem = MakeInfeasibleQp(&rng, trial % 3);
    const QpSolution s = solver.Solve(problem, settings);
    if (s.status == Status::kSuccess) ++sweep.successes;
    if (s.status != Status::kInfeasible) continue;
    ++sweep.infeasible;
    std::string why;
    if (!IsFarkasCertificate(problem, s.y, eps, &why)) {
      sweep.bad_certificates.push_back("trial " + std::to_string(trial) + ": " + why);
    }
  }
  return sweep;
}

}  // namespace testing_util
}  // namespace trajlab
