#include "bench/commands/qp_command.h"

#include <cmath>
#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>

#include "bench/commands/exit_codes.h"
#include "solvers/qp/qp_json.h"
#include "solvers/qp/qp_registry.h"
#include "solvers/qp/qp_report.h"
#include "solvers/qp/qps_reader.h"

namespace trajlab {

namespace {


// Same encoding of non-finite numbers as the problem format: strings "inf", "-inf", "nan".
nlohmann::json Number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

nlohmann::json Vector(const Eigen::VectorXd& v) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(Number(v[i]));
  return out;
}

}  // namespace

int RunQpCommand(const QpArgs& args, std::ostream& out, std::ostream& err) {
  if (args.qps_file.empty() == args.problem_file.empty()) {
    err << "trajlab qp: give exactly one of --qps FILE or --problem FILE.json\n";
    return kExitBadInput;
  }
  const Registry<QpSolver>& registry = QpSolverRegistry();
  if (args.backend.empty() || !registry.Contains(args.backend)) {
    err << "trajlab qp: unknown QP backend '" << args.backend
        << "'; available: " << registry.NameList() << "\n";
    return kExitBadInput;
  }
  QpSettings settings;
  settings.eps_abs = args.eps_abs;
  settings.eps_rel = args.eps_rel;
  settings.max_iter = args.max_iter;
  std::string why;
  if (!settings.IsValid(&why)) {
    err << "trajlab qp: " << why << "\n";
    return kExitBadInput;
  }

  QpProblem problem;
  std::string error;
  if (!args.qps_file.empty()) {
    QpsModel model;
    if (!ReadQpsFile(args.qps_file, QpsReaderOptions{}, &model, &error)) {
      err << "trajlab qp: " << error << "\n";
      return kExitBadInput;
    }
    problem = std::move(model.problem);
  } else if (!ReadQpProblemJson(args.problem_file, &problem, &error)) {
    err << "trajlab qp: " << error << "\n";
    return kExitBadInput;
  }

  const std::unique_ptr<QpSolver> solver = registry.Create(args.backend);
  const QpSolution solution = solver->Solve(problem, settings);
  if (solution.status == Status::kInvalidInput) {
    err << "trajlab qp: " << solution.message << "\n";
    return kExitBadInput;
  }

  out << "problem:    " << (problem.name.empty() ? "(unnamed)" : problem.name) << " (n = "
      << problem.num_variables() << ", m = " << problem.num_constraints() << ")\n"
      << FullReport(solution);

  if (!args.json_path.empty()) {
    nlohmann::json report;
    report["problem"] = problem.name;
    report["n"] = problem.num_variables();
    report["m"] = problem.num_constraints();
    report["backend"] = solution.backend;
    report["status"] = ToString(solution.status);
    report["message"] = solution.message;
    report["objective"] = Number(solution.objective);
    report["r_p"] = Number(solution.residuals.primal);
    report["r_d"] = Number(solution.residuals.dual);
    report["gap"] = Number(solution.residuals.gap);
    report["iterations"] = solution.iterations;
    report["solve_time_s"] = solution.solve_time_s;
    report["eps_abs"] = settings.eps_abs;
    report["eps_rel"] = settings.eps_rel;
    report["x"] = Vector(solution.x);
    report["y"] = Vector(solution.y);
    std::ofstream file(args.json_path);
    file << report.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    file.close();
    if (!file) {
      err << "trajlab qp: cannot write " << args.json_path << "\n";
      return kExitBadInput;
    }
  }
  return solution.status == Status::kSuccess ? kExitSuccess : kExitFailed;
}

}  // namespace trajlab
