#include "solvers/qp/nlopt_solver.h"

#include <algorithm>
#include <cmath>
#include <new>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include <Eigen/QR>
#include <nlopt.hpp>

#include "solvers/qp/internal/nlopt_pass_through.h"
#include "solvers/qp/qp_row_split.h"

namespace trajlab {

namespace {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The QP as NLopt callbacks. Constraint blocks are dense row-major, the layout NLopt wants
// for the gradients of a vector-valued constraint (grad[i·n + j] = ∂c_i/∂x_j).
struct SlsqpData {
  const QpProblem* problem = nullptr;
  Eigen::VectorXd Px;      // preallocated P·x
  RowMajorMatrix A_eq;     // equality rows: c = A_eq x − b_eq = 0
  Eigen::VectorXd b_eq;
  RowMajorMatrix G;        // inequality sides: c = G x − h ≤ 0
  Eigen::VectorXd h;

  static double Objective(unsigned n, const double* x, double* grad, void* data) {
    SlsqpData& self = *static_cast<SlsqpData*>(data);
    const QpProblem& p = *self.problem;
    const Eigen::Map<const Eigen::VectorXd> xv(x, n);
    self.Px.setZero();
    for (int col = 0; col < p.P.outerSize(); ++col) {
      for (SparseMatrix::InnerIterator it(p.P, col); it; ++it) {
        self.Px[it.row()] += it.value() * xv[col];
        if (it.row() != col) self.Px[col] += it.value() * xv[it.row()];
      }
    }
    if (grad != nullptr) Eigen::Map<Eigen::VectorXd>(grad, n) = self.Px + p.q;
    return 0.5 * xv.dot(self.Px) + p.q.dot(xv) + p.c;
  }

  static void Affine(const RowMajorMatrix& M, const Eigen::VectorXd& offset, unsigned m,
                     double* result, unsigned n, const double* x, double* grad) {
    const Eigen::Map<const Eigen::VectorXd> xv(x, n);
    Eigen::Map<Eigen::VectorXd> values(result, m);
    values.noalias() = M * xv;  // straight into NLopt's buffer, no temporary
    values -= offset;
    if (grad != nullptr) std::copy(M.data(), M.data() + M.size(), grad);
  }

  static void Equalities(unsigned m, double* result, unsigned n, const double* x, double* grad,
                         void* data) {
    const SlsqpData& self = *static_cast<const SlsqpData*>(data);
    Affine(self.A_eq, self.b_eq, m, result, n, x, grad);
  }

  static void Inequalities(unsigned m, double* result, unsigned n, const double* x,
                           double* grad, void* data) {
    const SlsqpData& self = *static_cast<const SlsqpData*>(data);
    Affine(self.G, self.h, m, result, n, x, grad);
  }
};

// Sign a row's multiplier must have: +1 (y ≥ 0, at its upper bound), −1 (y ≤ 0, at its lower
// bound), 0 (free: an equality, or both bounds within reach).
struct ActiveRow {
  int row;
  int sign;
};

// NLopt returns no multipliers, so y is the least-squares solution of the stationarity
// condition Px + q + A_Sᵀ y_S = 0 over the rows S active at x, with y = 0 elsewhere. A row whose
// estimate has the wrong sign for its side is dropped from S (the most wrong first) and the
// system solved again, so the result has the convention's signs (see qp_solver.h).
Eigen::VectorXd EstimateDuals(const QpProblem& p, const Eigen::VectorXd& x, double active_tol) {
  const int m = p.num_constraints();
  const int n = p.num_variables();
  Eigen::VectorXd y = Eigen::VectorXd::Zero(m);
  if (m == 0) return y;
  const Eigen::VectorXd gradient = p.MultiplyP(x) + p.q;
  const Eigen::VectorXd Ax = p.A * x;
  std::vector<ActiveRow> active;
  for (int i = 0; i < m; ++i) {
    const bool at_upper =
        std::isfinite(p.u[i]) && p.u[i] - Ax[i] <= active_tol * (1.0 + std::abs(p.u[i]));
    const bool at_lower =
        std::isfinite(p.l[i]) && Ax[i] - p.l[i] <= active_tol * (1.0 + std::abs(p.l[i]));
    if (at_upper && at_lower) {
      active.push_back({i, 0});
    } else if (at_upper) {
      active.push_back({i, +1});
    } else if (at_lower) {
      active.push_back({i, -1});
    }
  }
  const SparseMatrix At = p.A.transpose();  // column i of Aᵀ is row i of A
  Eigen::MatrixXd M;
  Eigen::VectorXd y_active;
  while (!active.empty()) {
    M.setZero(n, static_cast<Eigen::Index>(active.size()));
    for (size_t k = 0; k < active.size(); ++k) {
      for (SparseMatrix::InnerIterator it(At, active[k].row); it; ++it) {
        M(it.row(), static_cast<Eigen::Index>(k)) = it.value();
      }
    }
    // Minimum-norm least squares: well defined when the active rows are dependent.
    y_active = M.completeOrthogonalDecomposition().solve(-gradient);
    size_t worst = active.size();
    double worst_violation = 0.0;
    for (size_t k = 0; k < active.size(); ++k) {
      const double violation = -active[k].sign * y_active[static_cast<Eigen::Index>(k)];
      if (active[k].sign != 0 && violation > worst_violation) {
        worst_violation = violation;
        worst = k;
      }
    }
    if (worst == active.size()) break;
    active.erase(active.begin() + static_cast<std::ptrdiff_t>(worst));
  }
  for (size_t k = 0; k < active.size(); ++k) {
    y[active[k].row] = y_active[static_cast<Eigen::Index>(k)];
  }
  return y;
}

const char* ResultName(nlopt::result result) {
  switch (result) {
    case nlopt::SUCCESS: return "success";
    case nlopt::FTOL_REACHED: return "ftol reached";
    case nlopt::XTOL_REACHED: return "xtol reached";
    case nlopt::ROUNDOFF_LIMITED: return "roundoff limited";
    default: return "other";
  }
}

class NloptQpSolver final : public QpSolver {
 public:
  explicit NloptQpSolver(NloptOptions options) : options_(std::move(options)) {}

  std::string name() const override { return "nlopt"; }

  QpCapabilities capabilities() const override {
    QpCapabilities caps;
    caps.sparse = false;
    caps.max_variables = options_.max_variables;
    caps.warm_start = false;  // x0 only seeds the starting point
    caps.duals = true;        // least-squares estimates, see EstimateDuals
    caps.thread_safe = true;  // each call owns its nlopt_opt; SLSQP keeps no global state
    return caps;
  }

 protected:
  QpSolution DoSolve(const QpProblem& problem, const QpSettings& settings) const override {
    QpSolution solution;
    if (RejectInvalidOptions(options_, "nlopt", &solution)) return solution;
    const int n = problem.num_variables();
    const QpRowSplit split = SplitQpRows(problem, /*use_variable_bounds=*/true);
    const int num_eq = static_cast<int>(split.equality_rows.size());
    const int num_ineq = static_cast<int>(split.inequality_sides.size());
    if (num_eq > n) {
      std::ostringstream os;
      os << "nlopt (SLSQP) accepts at most n = " << n << " equality rows, the problem has "
         << num_eq;
      solution.status = Status::kUnsupported;
      solution.message = os.str();
      return solution;
    }
    if (n == 0) {  // NLopt rejects a zero-dimensional problem; nothing to optimise
      solution.status = Status::kSuccess;
      solution.y = Eigen::VectorXd::Zero(problem.num_constraints());
      return solution;
    }

    SlsqpData data;
    data.problem = &problem;
    data.Px.resize(n);
    const Eigen::MatrixXd A_dense = Eigen::MatrixXd(problem.A);
    data.A_eq.resize(num_eq, n);
    data.b_eq.resize(num_eq);
    for (int k = 0; k < num_eq; ++k) {
      const int row = split.equality_rows[k];
      data.A_eq.row(k) = A_dense.row(row);
      data.b_eq[k] = problem.u[row];
    }
    data.G.resize(num_ineq, n);
    data.h.resize(num_ineq);
    for (int k = 0; k < num_ineq; ++k) {
      const QpInequalitySide& s = split.inequality_sides[k];
      data.G.row(k) = s.side * A_dense.row(s.row);
      data.h[k] = s.side * s.bound;
    }

    std::vector<double> x(n, 0.0);
    if (settings.warm_start && settings.x0.size() == n) {
      for (int j = 0; j < n; ++j) x[j] = settings.x0[j];
    }
    for (int j = 0; j < n; ++j) {  // NLopt requires a starting point inside the bounds
      x[j] = std::clamp(x[j], split.x_lower[j], split.x_upper[j]);
    }

    nlopt::algorithm algorithm = nlopt::LD_SLSQP;  // IsValid checked the config's choice
    qp_internal::NloptAlgorithmOf(options_.nlopt_options, &algorithm, nullptr);
    nlopt::opt opt(algorithm, static_cast<unsigned>(n));
    opt.set_min_objective(&SlsqpData::Objective, &data);
    opt.set_lower_bounds(std::vector<double>(split.x_lower.data(), split.x_lower.data() + n));
    opt.set_upper_bounds(std::vector<double>(split.x_upper.data(), split.x_upper.data() + n));
    if (num_eq > 0) {
      opt.add_equality_mconstraint(&SlsqpData::Equalities, &data,
                                   std::vector<double>(num_eq, options_.constraint_tolerance));
    }
    if (num_ineq > 0) {
      opt.add_inequality_mconstraint(&SlsqpData::Inequalities, &data,
                                     std::vector<double>(num_ineq, options_.constraint_tolerance));
    }
    opt.set_ftol_rel(options_.ftol_rel);
    opt.set_xtol_rel(options_.xtol_rel);
    opt.set_maxeval(settings.max_iter);
    if (settings.time_limit > 0.0) opt.set_maxtime(settings.time_limit);
    opt.set_stopval(options_.unbounded_objective);
    qp_internal::ApplyNloptOptions(options_.nlopt_options, &opt, nullptr);  // the config's, last

    double f = 0.0;
    nlopt::result result = nlopt::FAILURE;
    std::string failure;
    try {
      result = opt.optimize(x, f);
    } catch (const nlopt::roundoff_limited&) {
      result = nlopt::ROUNDOFF_LIMITED;
    } catch (const nlopt::forced_stop&) {
      result = nlopt::FORCED_STOP;
    } catch (const std::invalid_argument& e) {
      result = nlopt::INVALID_ARGS;
      failure = e.what();
    } catch (const std::bad_alloc&) {
      result = nlopt::OUT_OF_MEMORY;
    } catch (const std::runtime_error& e) {
      result = nlopt::FAILURE;
      failure = e.what();
    }
    solution.iterations = opt.get_numevals();
    // x holds NLopt's best point even when optimize() threw.
    solution.x = Eigen::Map<const Eigen::VectorXd>(x.data(), n);
    solution.y = EstimateDuals(problem, solution.x, options_.active_tolerance);
    MapResult(result, failure, problem, settings, &solution);
    return solution;
  }

 private:
  void MapResult(nlopt::result result, const std::string& failure, const QpProblem& problem,
                 const QpSettings& settings, QpSolution* solution) const {
    switch (result) {
      case nlopt::SUCCESS:
      case nlopt::FTOL_REACHED:
      case nlopt::XTOL_REACHED:
      case nlopt::ROUNDOFF_LIMITED: {
        // SLSQP stops on small steps also at an infeasible point (inconsistent constraints),
        // and ends "roundoff limited" at good points too: what decides is whether x is
        // feasible. A feasible x is a success, which Solve() then downgrades to kApproximate
        // when the dual residual misses the tolerance.
        if (ResidualsWithinTolerance(problem, solution->x, solution->y, settings,
                                     /*check_dual=*/false)) {
          solution->status = Status::kSuccess;
          return;
        }
        std::ostringstream os;
        os << "NLopt (" << ResultName(result) << ") stopped at an infeasible point, r_p = "
           << ComputeResiduals(problem, solution->x, solution->y).primal
           << "; the constraints may be inconsistent";
        solution->status = Status::kSolverError;
        solution->message = os.str();
        return;
      }
      case nlopt::STOPVAL_REACHED: {
        std::ostringstream os;
        os << "NLopt: a feasible objective value fell below " << options_.unbounded_objective
           << "; the objective is taken as unbounded below";
        solution->status = Status::kUnbounded;
        solution->message = os.str();
        return;
      }
      case nlopt::MAXEVAL_REACHED:
        solution->status = Status::kIterationLimit;
        solution->message = "NLopt: evaluation limit (max_iter) reached";
        return;
      case nlopt::MAXTIME_REACHED:
        solution->status = Status::kTimeLimit;
        solution->message = "NLopt: time limit reached";
        return;
      case nlopt::FORCED_STOP:
        solution->status = Status::kSolverError;
        solution->message = "NLopt: forced stop";
        return;
      case nlopt::OUT_OF_MEMORY:
        solution->status = Status::kSolverError;
        solution->message = "NLopt: out of memory";
        return;
      case nlopt::INVALID_ARGS:
        solution->status = Status::kSolverError;
        solution->message = "NLopt: invalid arguments: " + failure;
        return;
      default:
        solution->status = Status::kSolverError;
        solution->message = "NLopt failure: " + failure;
        return;
    }
  }

  NloptOptions options_;
};

}  // namespace

std::unique_ptr<QpSolver> MakeNloptSolver(const NloptOptions& options) {
  return std::make_unique<NloptQpSolver>(options);
}

}  // namespace trajlab
