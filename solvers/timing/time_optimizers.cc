#include "solvers/timing/time_optimizers.h"

#include <algorithm>

#include <cmath>
#include <numeric>
#include <sstream>
#include <utility>

#include "solvers/timing/limit_slack.h"

namespace trajlab {
namespace {

bool Fail(std::string* why, const char* text) {
  if (why) *why = text;
  return false;
}

// A failure that other durations cannot change: the input breaks a contract, or the backend
// cannot take the problem (too many variables, not built). Searching over factors after it
// only repeats it.
bool DurationIndependent(Status status) {
  return status == Status::kInvalidInput || status == Status::kUnsupported ||
         status == Status::kNotAvailable;
}

}  // namespace

// ---------------------------------------------------------------- single

FormulationResult SingleSolve::DoOptimize(const TimeOptimizationProblem& problem,
                                          SolveLedger* ledger) const {
  FormulationResult r = Solve(problem, problem.allocated, ledger);
  if (r.status == Status::kTimeLimit && OutOfTime(problem)) {
    return TimeLimited(problem, std::move(r), /*accepted=*/false, name(), *ledger);
  }
  return r;
}

// ---------------------------------------------------------------- scale_retry

bool ScaleRetryOptions::IsValid(std::string* why) const {
  if (!(std::isfinite(factor) && factor > 1.0)) return Fail(why, "factor must be > 1");
  if (max_tries < 0) return Fail(why, "max_tries must be >= 0");
  return true;
}

ScaleRetryOptions ReadScaleRetryOptions(ConfigReader& r) {
  ScaleRetryOptions o;
  o.factor = r.Number("factor", o.factor, {1.0, INFINITY, true, true}, "",
                      "every duration is multiplied by this after an infeasible solve");
  o.max_tries = r.Integer("max_tries", o.max_tries, 0, 1000, "retries after the first solve");
  r.RequireValid(o);
  return o;
}

FormulationResult ScaleRetry::DoOptimize(const TimeOptimizationProblem& problem,
                                         SolveLedger* ledger) const {
  double s = 1.0;
  FormulationResult r = Solve(problem, problem.allocated, ledger);
  for (int tries = 0; !Accepted(problem, r) && !DurationIndependent(r.status) &&
                      tries < options_.max_tries;
       ++tries) {
    if (OutOfTime(problem)) break;
    s *= options_.factor;
    r = Solve(problem, Scaled(problem.allocated, s), ledger);
  }
  if (!Accepted(problem, r) && !DurationIndependent(r.status) && OutOfTime(problem)) {
    return TimeLimited(problem, std::move(r), /*accepted=*/false, name(), *ledger);
  }
  return r;
}

// ---------------------------------------------------------------- min_scale

bool MinScaleOptions::IsValid(std::string* why) const {
  if (!(std::isfinite(tolerance) && tolerance > 0.0)) return Fail(why, "tolerance must be > 0");
  if (!(std::isfinite(growth) && growth > 1.0)) return Fail(why, "growth must be > 1");
  if (!(std::isfinite(min_factor) && min_factor > 0.0 && min_factor <= 1.0)) {
    return Fail(why, "min_factor must lie in (0, 1]");
  }
  if (!(std::isfinite(max_factor) && max_factor >= 1.0)) return Fail(why, "max_factor must be >= 1");
  return true;
}

namespace {

// The min_scale keys under `reader` (shared by min_time, whose start is min_scale's answer).
MinScaleOptions ReadMinScaleKeys(ConfigReader& r, const MinScaleOptions& defaults) {
  MinScaleOptions o = defaults;
  o.tolerance = r.Number("tolerance", o.tolerance, NumberRange::Positive(), "",
                         "the bracket [infeasible, feasible] factor is narrowed to 1 + this");
  o.growth = r.Number("growth", o.growth, {1.0, INFINITY, true, true}, "",
                      "bracketing step of the global factor");
  o.min_factor = r.Number("min_factor", o.min_factor, {0.0, 1.0, true, false}, "",
                          "the factor is never below this");
  o.max_factor = r.Number("max_factor", o.max_factor, NumberRange::AtLeast(1.0), "",
                          "infeasible when even this factor is");
  return o;
}

}  // namespace

MinScaleOptions ReadMinScaleOptions(ConfigReader& r) {
  const MinScaleOptions o = ReadMinScaleKeys(r, MinScaleOptions{});
  r.RequireValid(o);
  return o;
}

FormulationResult MinScale::DoOptimize(const TimeOptimizationProblem& problem,
                                       SolveLedger* ledger) const {
  const MinScaleOptions& o = options_;
  auto solve_at = [&](double s) { return Solve(problem, Scaled(problem.allocated, s), ledger); };
  FormulationResult best = solve_at(1.0);
  if (DurationIndependent(best.status)) return best;
  double feasible = 1.0, infeasible = 1.0;
  if (Accepted(problem, best)) {
    // Down from 1 until infeasible (or the floor, which is then the answer).
    for (double s = 1.0 / o.growth;; s /= o.growth) {
      if (s < o.min_factor) return best;  // feasible all the way down
      if (OutOfTime(problem)) return TimeLimited(problem, std::move(best), true, name(), *ledger);
      FormulationResult r = solve_at(s);
      if (!Accepted(problem, r)) {
        infeasible = s;
        break;
      }
      feasible = s;
      best = std::move(r);
    }
  } else {
    FormulationResult last = std::move(best);
    bool found = false;
    for (double s = o.growth; s <= o.max_factor * (1.0 + 1e-12); s *= o.growth) {
      if (OutOfTime(problem)) break;
      FormulationResult r = solve_at(s);
      if (Accepted(problem, r)) {
        feasible = s;
        best = std::move(r);
        found = true;
        break;
      }
      infeasible = s;
      last = std::move(r);
      if (DurationIndependent(last.status)) return last;  // longer durations cannot help
    }
    if (!found && OutOfTime(problem)) {
      return TimeLimited(problem, std::move(last), /*accepted=*/false, name(), *ledger);
    }
    if (!found) {
      std::ostringstream os;
      os << "min_scale: no feasible, verified solve up to factor " << o.max_factor << " (the last: "
         << ToString(last.status) << (last.message.empty() ? "" : ", " + last.message) << ")";
      last.message = os.str();
      return last;
    }
  }
  // Bisection in log s keeps [infeasible, feasible] a bracket of the feasibility threshold.
  while (feasible > infeasible * (1.0 + o.tolerance)) {
    if (OutOfTime(problem)) return TimeLimited(problem, std::move(best), true, name(), *ledger);
    const double mid = std::sqrt(feasible * infeasible);
    FormulationResult r = solve_at(mid);
    if (Accepted(problem, r)) {
      feasible = mid;
      best = std::move(r);
    } else {
      infeasible = mid;
    }
  }
  return best;
}

// ---------------------------------------------------------------- min_time

bool MinTimeOptions::IsValid(std::string* why) const {
  if (!start.IsValid(why)) return false;
  if (!(std::isfinite(time_weight) && time_weight >= 0.0)) return Fail(why, "time_weight must be >= 0");
  if (!(initial_step > 0.0 && initial_step < 1.0)) return Fail(why, "initial_step must lie in (0, 1)");
  if (!(min_step > 0.0 && min_step <= initial_step)) {
    return Fail(why, "min_step must lie in (0, initial_step]");
  }
  if (max_solves < 1) return Fail(why, "max_solves must be >= 1");
  if (retime_rounds < 0) return Fail(why, "retime_rounds must be >= 0");
  if (!(max_retime_shrink > 0.0 && max_retime_shrink < 1.0)) {
    return Fail(why, "max_retime_shrink must lie in (0, 1)");
  }
  return true;
}

MinTimeOptions ReadMinTimeOptions(ConfigReader& r) {
  MinTimeOptions o;
  o.start = ReadMinScaleKeys(r, o.start);
  o.time_weight = r.Number("time_weight", o.time_weight, NumberRange::NonNegative(), "s/cost",
                           "ρ in ΣT + ρ·J (0: minimum time)");
  o.initial_step = r.Number("initial_step", o.initial_step, {0.0, 1.0, true, true}, "",
                            "first relative change tried on one duration");
  o.min_step = r.Number("min_step", o.min_step, {0.0, 1.0, true, true}, "",
                        "finest relative change; the answer is locally optimal to it");
  o.max_solves = r.Integer("max_solves", o.max_solves, 1, 100000000,
                           "QP solves allowed (the best feasible answer is kept)");
  o.retime_rounds = r.Integer("retime_rounds", o.retime_rounds, 0, 1000000,
                              "rounds of slack retiming (all segments by their limit slack) "
                              "before the coordinate descent (0 = none)");
  o.max_retime_shrink = r.Number("max_retime_shrink", o.max_retime_shrink, {0.0, 1.0, true, true},
                                 "", "largest relative shortening of a segment in one round");
  r.RequireValid(o);
  return o;
}

FormulationResult MinTime::DoOptimize(const TimeOptimizationProblem& problem,
                                      SolveLedger* ledger) const {
  const MinTimeOptions& o = options_;
  FormulationResult best = MinScale(o.start).Optimize(problem);  // its own ledger
  ledger->solves += best.qp.tries + 1;
  ledger->build_time_s += best.build_time_s;
  ledger->solve_time_s += best.solve_time_s;
  if (!Accepted(problem, best)) return best;  // (time_limited when the deadline stopped it)
  if (best.time_limited) {  // min_scale's search was cut short: nothing left for min_time
    best.qp.tries = 0;
    best.message = "min_time: " + best.message;
    return best;
  }
  auto objective = [&](const FormulationResult& r) {
    return std::accumulate(r.durations.begin(), r.durations.end(), 0.0) + o.time_weight * r.cost;
  };
  // The durations keep min_scale's answer's tries/time_scale out of the final record: the
  // caller's Optimize() recomputes them against the allocation.
  best.qp.tries = 0;
  double f_best = objective(best);
  const std::size_t segments = best.durations.size();
  // One trial point of either phase: solved, and kept when accepted and F drops; the budget
  // and the deadline are checked first.
  enum class Trial { kKept, kRejected, kOutOfBudget, kOutOfTime };
  auto try_point = [&](const std::vector<double>& durations) {
    if (ledger->solves >= o.max_solves) return Trial::kOutOfBudget;
    if (OutOfTime(problem)) return Trial::kOutOfTime;
    FormulationResult r = Solve(problem, durations, ledger);
    if (!Accepted(problem, r) || !(objective(r) < f_best)) return Trial::kRejected;
    f_best = objective(r);
    best = std::move(r);
    return Trial::kKept;
  };
  // The answer when a trial could not run: the best so far (marked time-limited by a deadline).
  auto stop = [&](Trial t) {
    if (t == Trial::kOutOfTime) {
      return TimeLimited(problem, std::move(best), /*accepted=*/true, name(), *ledger);
    }
    return std::move(best);
  };
  // 1. Slack retiming (needs the Bernstein form: formulations that optimise control points).
  for (int round = 0; round < o.retime_rounds && !best.control_points.empty(); ++round) {
    std::vector<double> ratio = RetimingRatios(best.control_points, problem.input->limits);
    bool any = false;
    for (double& s : ratio) {
      s = std::clamp(s, 1.0 - o.max_retime_shrink, 1.0);
      any = any || s < 1.0 - o.min_step;
    }
    if (!any) break;  // no segment has slack worth a solve
    bool kept = false;
    for (const double lambda : {1.0, 0.5, 0.25}) {
      std::vector<double> durations = best.durations;
      for (std::size_t j = 0; j < segments; ++j) durations[j] *= std::pow(ratio[j], lambda);
      const Trial t = try_point(durations);
      if (t == Trial::kOutOfBudget || t == Trial::kOutOfTime) return stop(t);
      if (t == Trial::kKept) {
        kept = true;
        break;
      }
    }
    if (!kept) break;
  }
  // 2. Coordinate descent.
  for (double step = o.initial_step;; step = std::max(step / 2.0, o.min_step)) {
    bool kept = true;
    while (kept) {  // sweep at this step until nothing is kept
      kept = false;
      for (std::size_t j = 0; j < segments; ++j) {
        for (const double change : {-step, +step}) {
          if (change > 0.0 && o.time_weight == 0.0) continue;  // longer never lowers ΣT
          std::vector<double> durations = best.durations;
          durations[j] *= 1.0 + change;
          const Trial t = try_point(durations);
          if (t == Trial::kOutOfBudget || t == Trial::kOutOfTime) return stop(t);
          if (t == Trial::kKept) {
            kept = true;
            break;
          }
        }
      }
    }
    if (step <= o.min_step) break;
  }
  return best;
}

}  // namespace trajlab
