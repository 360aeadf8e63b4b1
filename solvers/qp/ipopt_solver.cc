#include "solvers/qp/ipopt_solver.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <sstream>
#include <utility>
#include <vector>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include "solvers/qp/internal/ipopt_pass_through.h"
#include "solvers/qp/qp_row_split.h"

namespace trajlab {

namespace {

// Ipopt treats any bound at or beyond this magnitude as absent (its nlp_upper_bound_inf
// default, set explicitly below so the two cannot drift apart).
constexpr double kIpoptInfinity = 1e19;

double ToIpoptBound(double value) {
  return std::clamp(value, -kIpoptInfinity, kIpoptInfinity);
}

const char* IpoptStatusName(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "unknown Ipopt status";
}

// The QP as an Ipopt TNLP: variables x with the bounds taken from single-variable rows, the
// remaining rows g(x) = A_g x with g_L = l, g_U = u. All derivatives are constant.
class QpTnlp final : public Ipopt::TNLP {
 public:
  QpTnlp(const QpProblem& problem, const QpRowSplit& split, const Eigen::VectorXd* x0)
      : problem_(problem), split_(split), x0_(x0), Px_(problem.num_variables()) {
    const int n = problem.num_variables();
    const int k = static_cast<int>(split.general_rows.size());
    // A_g = the general rows of A, by a row-selection product (keeps CSC, keeps sparsity).
    SparseMatrix select(k, problem.num_constraints());
    std::vector<Eigen::Triplet<double, int>> picks;
    picks.reserve(k);
    for (int i = 0; i < k; ++i) picks.emplace_back(i, split.general_rows[i], 1.0);
    select.setFromTriplets(picks.begin(), picks.end());
    A_general_ = select * problem.A;
    A_general_.makeCompressed();
    for (int col = 0; col < n; ++col) {
      for (SparseMatrix::InnerIterator it(A_general_, col); it; ++it) {
        jac_rows_.push_back(it.row());
        jac_cols_.push_back(col);
        jac_values_.push_back(it.value());
      }
      // Ipopt wants the lower triangle: P's upper entry (r, c), r ≤ c, is entry (c, r).
      for (SparseMatrix::InnerIterator it(problem.P, col); it; ++it) {
        hess_rows_.push_back(col);
        hess_cols_.push_back(it.row());
        hess_values_.push_back(it.value());
      }
    }
  }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = problem_.num_variables();
    m = static_cast<Ipopt::Index>(split_.general_rows.size());
    nnz_jac_g = static_cast<Ipopt::Index>(jac_values_.size());
    nnz_h_lag = static_cast<Ipopt::Index>(hess_values_.size());
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override {
    for (Ipopt::Index j = 0; j < n; ++j) {
      x_l[j] = ToIpoptBound(split_.x_lower[j]);
      x_u[j] = ToIpoptBound(split_.x_upper[j]);
    }
    for (Ipopt::Index i = 0; i < m; ++i) {
      g_l[i] = ToIpoptBound(problem_.l[split_.general_rows[i]]);
      g_u[i] = ToIpoptBound(problem_.u[split_.general_rows[i]]);
    }
    return true;
  }

  bool get_constraints_linearity(Ipopt::Index m, LinearityType* types) override {
    std::fill(types, types + m, LINEAR);
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number*, Ipopt::Number*, Ipopt::Index, bool init_lambda,
                          Ipopt::Number*) override {
    if (!init_x || init_z || init_lambda) return false;  // we only ever provide x
    for (Ipopt::Index j = 0; j < n; ++j) x[j] = x0_ ? (*x0_)[j] : 0.0;
    return true;
  }

  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    const Eigen::Map<const Eigen::VectorXd> xv(x, n);
    MultiplyP(xv);
    f = 0.5 * xv.dot(Px_) + problem_.q.dot(xv) + problem_.c;
    return true;
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad) override {
    const Eigen::Map<const Eigen::VectorXd> xv(x, n);
    MultiplyP(xv);
    Eigen::Map<Eigen::VectorXd>(grad, n) = Px_ + problem_.q;
    return true;
  }

  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m,
              Ipopt::Number* g) override {
    Eigen::Map<Eigen::VectorXd> gv(g, m);
    gv.setZero();
    for (int col = 0; col < n; ++col) {
      for (SparseMatrix::InnerIterator it(A_general_, col); it; ++it) {
        gv[it.row()] += it.value() * x[col];
      }
    }
    return true;
  }

  bool eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index nele,
                  Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* values) override {
    if (values == nullptr) {
      std::copy(jac_rows_.begin(), jac_rows_.end(), rows);
      std::copy(jac_cols_.begin(), jac_cols_.end(), cols);
    } else {
      std::copy(jac_values_.begin(), jac_values_.begin() + nele, values);
    }
    return true;
  }

  bool eval_h(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Number obj_factor, Ipopt::Index,
              const Ipopt::Number*, bool, Ipopt::Index nele, Ipopt::Index* rows,
              Ipopt::Index* cols, Ipopt::Number* values) override {
    if (values == nullptr) {
      std::copy(hess_rows_.begin(), hess_rows_.end(), rows);
      std::copy(hess_cols_.begin(), hess_cols_.end(), cols);
    } else {
      // The constraints are linear, so the Lagrangian's Hessian is obj_factor·P alone.
      for (Ipopt::Index e = 0; e < nele; ++e) values[e] = obj_factor * hess_values_[e];
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number*, const Ipopt::Number* lambda, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    // Ipopt's stationarity is ∇f + A_gᵀλ − z_L + z_U = 0; trajlab's is Px + q + Aᵀy = 0.
    // So a general row's y is λ itself, and a bound row with coefficient a carries the bound
    // multiplier: a·y = z_U − z_L.
    y_ = Eigen::VectorXd::Zero(problem_.num_constraints());
    for (Ipopt::Index i = 0; i < m; ++i) y_[split_.general_rows[i]] = lambda[i];
    for (Ipopt::Index j = 0; j < n; ++j) {
      const int row = split_.bound_row[j];
      if (row >= 0) y_[row] = (z_U[j] - z_L[j]) / split_.bound_coefficient[j];
    }
    have_solution_ = true;
  }

  bool have_solution() const { return have_solution_; }
  Eigen::VectorXd& x() { return x_; }
  Eigen::VectorXd& y() { return y_; }

 private:
  void MultiplyP(const Eigen::Map<const Eigen::VectorXd>& x) {
    Px_.setZero();
    for (int col = 0; col < problem_.P.outerSize(); ++col) {
      for (SparseMatrix::InnerIterator it(problem_.P, col); it; ++it) {
        Px_[it.row()] += it.value() * x[col];
        if (it.row() != col) Px_[col] += it.value() * x[it.row()];
      }
    }
  }

  const QpProblem& problem_;
  const QpRowSplit& split_;
  const Eigen::VectorXd* x0_;  // starting point, or null for x = 0
  SparseMatrix A_general_;
  std::vector<Ipopt::Index> jac_rows_, jac_cols_, hess_rows_, hess_cols_;
  std::vector<double> jac_values_, hess_values_;
  Eigen::VectorXd Px_;  // preallocated P·x for eval_f / eval_grad_f
  Eigen::VectorXd x_, y_;
  bool have_solution_ = false;
};

// Sequential MUMPS keeps global state, so two Ipopt solves must never overlap in a process.
std::mutex& IpoptProcessMutex() {
  static std::mutex mutex;
  return mutex;
}

class IpoptQpSolver final : public QpSolver {
 public:
  explicit IpoptQpSolver(IpoptOptions options) : options_(std::move(options)) {}

  std::string name() const override { return "ipopt"; }

  QpCapabilities capabilities() const override {
    QpCapabilities caps;
    caps.sparse = true;
    caps.warm_start = false;  // x0 only seeds the starting point (see docs)
    caps.duals = true;
    caps.thread_safe = false;
    return caps;
  }

 protected:
  QpSolution DoSolve(const QpProblem& problem, const QpSettings& settings) const override {
    QpSolution solution;
    if (RejectInvalidOptions(options_, "ipopt", &solution)) return solution;
    const QpRowSplit split = SplitQpRows(problem, /*use_variable_bounds=*/true);
    const bool use_x0 = settings.warm_start && settings.x0.size() == problem.num_variables();
    Ipopt::SmartPtr<QpTnlp> tnlp = new QpTnlp(problem, split, use_x0 ? &settings.x0 : nullptr);

    const double base_tol = settings.eps_abs > 0.0 ? settings.eps_abs : settings.eps_rel;
    const double tol = options_.tolerance_factor * base_tol;
    const double acceptable = options_.acceptable_factor * tol;

    std::lock_guard<std::mutex> lock(IpoptProcessMutex());
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication();
    Ipopt::OptionsList& opts = *app->Options();
    bool ok = true;
    ok &= opts.SetStringValue("sb", settings.verbose ? "no" : "yes");
    ok &= opts.SetIntegerValue("print_level", settings.verbose ? options_.verbose_print_level : 0);
    ok &= opts.SetStringValue("linear_solver", "mumps");  // the only one Debian ships
    ok &= opts.SetStringValue("hessian_constant", "yes");
    ok &= opts.SetStringValue("jac_c_constant", "yes");
    ok &= opts.SetStringValue("jac_d_constant", "yes");
    ok &= opts.SetStringValue("mu_strategy", options_.mu_strategy);
    ok &= opts.SetNumericValue("nlp_lower_bound_inf", -kIpoptInfinity);
    ok &= opts.SetNumericValue("nlp_upper_bound_inf", kIpoptInfinity);
    ok &= opts.SetNumericValue("tol", tol);
    ok &= opts.SetNumericValue("dual_inf_tol", tol);
    ok &= opts.SetNumericValue("constr_viol_tol", tol);
    ok &= opts.SetNumericValue("compl_inf_tol", tol);
    ok &= opts.SetNumericValue("acceptable_tol", acceptable);
    ok &= opts.SetNumericValue("acceptable_dual_inf_tol", acceptable);
    ok &= opts.SetNumericValue("acceptable_constr_viol_tol", acceptable);
    ok &= opts.SetNumericValue("acceptable_compl_inf_tol", acceptable);
    ok &= opts.SetIntegerValue("max_iter", settings.max_iter);
    if (settings.time_limit > 0.0) {
      ok &= opts.SetNumericValue("max_cpu_time", settings.time_limit);
    }
    if (!ok) {
      solution.status = Status::kSolverError;
      solution.message = "ipopt rejected an option";
      return solution;
    }
    for (const auto& [option, text] : options_.ipopt_options) {  // the config's, last
      std::string why;
      if (!qp_internal::SetIpoptOption(*app, option, text, &why)) {
        solution.status = Status::kInvalidInput;
        solution.message = "ipopt options: " + why;
        return solution;
      }
    }
    // "" skips reading an ipopt.opt file from the working directory.
    if (app->Initialize("") != Ipopt::Solve_Succeeded) {
      solution.status = Status::kSolverError;
      solution.message = "ipopt failed to initialise";
      return solution;
    }
    const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(tnlp);
    Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
    if (Ipopt::IsValid(stats)) solution.iterations = stats->IterationCount();
    if (tnlp->have_solution()) {
      solution.x = std::move(tnlp->x());
      solution.y = std::move(tnlp->y());
    }
    MapStatus(status, problem, settings, &solution);
    return solution;
  }

 private:
  static void MapStatus(Ipopt::ApplicationReturnStatus status, const QpProblem& problem,
                        const QpSettings& settings, QpSolution* solution) {
    const std::string ipopt_says = std::string("Ipopt: ") + IpoptStatusName(status);
    solution->message = ipopt_says;
    switch (status) {
      case Ipopt::Solve_Succeeded:
        solution->status = Status::kSuccess;  // Solve() re-checks the residuals
        solution->message.clear();
        return;
      case Ipopt::Solved_To_Acceptable_Level:
        // Only the acceptable tolerances were met: a success only if trajlab agrees.
        solution->status =
            solution->x.size() == problem.num_variables() &&
                    ResidualsWithinTolerance(problem, solution->x, solution->y, settings)
                ? Status::kSuccess
                : Status::kApproximate;
        if (solution->status == Status::kSuccess) solution->message.clear();
        return;
      case Ipopt::Infeasible_Problem_Detected:
        // Linear constraints make the infeasibility measure convex: a local certificate is
        // a global one.
        solution->status = Status::kInfeasible;
        return;
      case Ipopt::Diverging_Iterates:
        solution->status = Status::kUnbounded;
        solution->message += " (iterates beyond 1e20: the objective is unbounded below)";
        return;
      case Ipopt::Maximum_Iterations_Exceeded:
        solution->status = Status::kIterationLimit;
        return;
      case Ipopt::Maximum_CpuTime_Exceeded:
        solution->status = Status::kTimeLimit;
        return;
      case Ipopt::Not_Enough_Degrees_Of_Freedom:
        // More equality rows than free variables, even when consistent: Ipopt cannot start.
        solution->status = Status::kUnsupported;
        solution->message += " (more equality rows than variables)";
        return;
      default:
        solution->status = Status::kSolverError;
        return;
    }
  }

  IpoptOptions options_;
};

}  // namespace

std::unique_ptr<QpSolver> MakeIpoptSolver(const IpoptOptions& options) {
  return std::make_unique<IpoptQpSolver>(options);
}

}  // namespace trajlab
