#include "solvers/timing/time_optimizer.h"

#include <algorithm>
#include <numeric>
#include <sstream>

#include "core/stopwatch.h"

namespace trajlab {

std::vector<double> Scaled(const std::vector<double>& durations, double s) {
  std::vector<double> out = durations;
  for (double& d : out) d *= s;
  return out;
}

bool TimeOptimizer::Accepted(const TimeOptimizationProblem& problem,
                             const FormulationResult& result) {
  return result.status == Status::kSuccess && (!problem.accept || problem.accept(result));
}

FormulationResult TimeOptimizer::Solve(const TimeOptimizationProblem& problem,
                                       const std::vector<double>& durations,
                                       SolveLedger* ledger) {
  FormulationResult r =
      problem.formulation->Optimize(*problem.input, durations, *problem.solver, problem.settings);
  ++ledger->solves;
  ledger->build_time_s += r.build_time_s;
  ledger->solve_time_s += r.solve_time_s;
  return r;
}

bool TimeOptimizer::OutOfTime(const TimeOptimizationProblem& problem) {
  return problem.settings.deadline.Expired();
}

FormulationResult TimeOptimizer::TimeLimited(const TimeOptimizationProblem& problem,
                                             FormulationResult result, bool accepted,
                                             const std::string& optimizer,
                                             const SolveLedger& ledger) {
  std::ostringstream os;
  os << optimizer << ": the time limit of " << problem.settings.deadline.limit_s()
     << " s ran out after " << ledger.solves << (ledger.solves == 1 ? " solve" : " solves");
  if (accepted) {
    os << "; kept the best verified answer so far";
  } else {
    os << " without a verified answer";
    if (!result.message.empty()) os << " (last solve: " << result.message << ")";
    result.status = Status::kTimeLimit;
  }
  result.message = os.str();
  result.time_limited = true;
  return result;
}

FormulationResult TimeOptimizer::Optimize(const TimeOptimizationProblem& problem) const {
  const Stopwatch watch;
  SolveLedger ledger;
  FormulationResult r = DoOptimize(problem, &ledger);
  r.total_time_s = watch.Seconds();
  r.build_time_s = ledger.build_time_s;
  r.solve_time_s = ledger.solve_time_s;
  r.qp.tries += std::max(0, ledger.solves - 1);
  const double allocated =
      std::accumulate(problem.allocated.begin(), problem.allocated.end(), 0.0);
  const double used = std::accumulate(r.durations.begin(), r.durations.end(), 0.0);
  if (allocated > 0.0 && !r.durations.empty()) r.qp.time_scale = used / allocated;
  if (r.durations.size() == problem.allocated.size()) {
    r.qp.lengthened_segments = 0;
    for (std::size_t j = 0; j < r.durations.size(); ++j) {
      if (r.durations[j] > problem.allocated[j] * (1.0 + 1e-12)) ++r.qp.lengthened_segments;
    }
  }
  return r;
}

}  // namespace trajlab
