#include "timealloc/refine_allocator.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <utility>

#include <nlopt.h>

#include "timealloc/time_allocator_registry.h"

namespace trajlab {
namespace {

const std::vector<std::pair<std::string, nlopt_algorithm>>& Algorithms() {
  static const std::vector<std::pair<std::string, nlopt_algorithm>> algorithms{
      {"bobyqa", NLOPT_LN_BOBYQA},
      {"cobyla", NLOPT_LN_COBYLA},
      {"mma", NLOPT_LD_MMA},
      {"lbfgs", NLOPT_LD_LBFGS},
  };
  return algorithms;
}

bool FindAlgorithm(const std::string& name, nlopt_algorithm* algorithm) {
  for (const auto& [text, value] : Algorithms()) {
    if (text == name) {
      *algorithm = value;
      return true;
    }
  }
  return false;
}

bool UsesGradient(nlopt_algorithm algorithm) {
  return algorithm == NLOPT_LD_MMA || algorithm == NLOPT_LD_LBFGS;
}

const char* DescribeNloptResult(nlopt_result code) {
  switch (code) {
    case NLOPT_SUCCESS:
      return "success";
    case NLOPT_STOPVAL_REACHED:
      return "stopval reached";
    case NLOPT_FTOL_REACHED:
      return "ftol reached";
    case NLOPT_XTOL_REACHED:
      return "xtol reached";
    case NLOPT_MAXEVAL_REACHED:
      return "max evaluations reached";
    case NLOPT_MAXTIME_REACHED:
      return "max time reached";
    case NLOPT_FAILURE:
      return "generic failure";
    case NLOPT_INVALID_ARGS:
      return "invalid arguments";
    case NLOPT_OUT_OF_MEMORY:
      return "out of memory";
    case NLOPT_ROUNDOFF_LIMITED:
      return "roundoff limited";
    case NLOPT_FORCED_STOP:
      return "evaluation budget reached";
    default:
      return "unknown result";
  }
}

struct NloptDeleter {
  void operator()(nlopt_opt opt) const { nlopt_destroy(opt); }
};

// J(x) = cost(x ∘ T⁰) + ρ·Σ x_j T⁰_j with the evaluation budget, the failure penalty and
// the best point seen. Buffers are sized once: no allocation per evaluation.
class RefineObjective {
 public:
  RefineObjective(const TrajectoryCost& cost, std::vector<double> initial_durations,
                  double time_weight, int max_evaluations, double fd_step, double upper_bound)
      : cost_(cost),
        initial_(std::move(initial_durations)),
        time_weight_(time_weight),
        max_evaluations_(max_evaluations),
        fd_step_(fd_step),
        upper_bound_(upper_bound),
        durations_(initial_.size()),
        probe_(initial_.size()),
        best_durations_(initial_) {}

  // Evaluates the initial guess (x = 1) first; false when the cost fails there.
  bool EvaluateInitial() {
    std::fill(probe_.begin(), probe_.end(), 1.0);
    bool failed = false;
    initial_objective_ = Evaluate(probe_.data(), &failed);
    if (failed) return false;
    penalty_ = initial_objective_ + 1e3 * (1.0 + std::abs(initial_objective_));
    best_objective_ = initial_objective_;
    return true;
  }

  // NLopt callback: objective and, when asked, its forward-difference gradient.
  double operator()(unsigned n, const double* x, double* gradient) {
    const int needed = gradient != nullptr ? static_cast<int>(n) + 1 : 1;
    if (evaluations_ + needed > max_evaluations_) {
      budget_exhausted_ = true;
      nlopt_force_stop(opt_);
      return best_objective_;
    }
    bool failed = false;
    const double value = Evaluate(x, &failed);
    if (gradient != nullptr) {
      std::copy(x, x + n, probe_.begin());
      for (unsigned j = 0; j < n; ++j) {
        // Step up unless that leaves the box; keep the same magnitude either way.
        double step = fd_step_ * std::max(1.0, std::abs(x[j]));
        if (x[j] + step > upper_bound_) step = -step;
        probe_[j] = x[j] + step;
        bool probe_failed = false;
        const double shifted = Evaluate(probe_.data(), &probe_failed);
        gradient[j] = (shifted - value) / step;
        probe_[j] = x[j];
      }
    }
    return value;
  }

  void set_opt(nlopt_opt opt) { opt_ = opt; }
  int evaluations() const { return evaluations_; }
  bool budget_exhausted() const { return budget_exhausted_; }
  double initial_objective() const { return initial_objective_; }
  double best_objective() const { return best_objective_; }
  const std::vector<double>& best_durations() const { return best_durations_; }
  int failed_evaluations() const { return failed_evaluations_; }

 private:
  double Evaluate(const double* x, bool* failed) {
    ++evaluations_;
    double total_time = 0.0;
    for (std::size_t j = 0; j < initial_.size(); ++j) {
      durations_[j] = x[j] * initial_[j];
      total_time += durations_[j];
    }
    std::optional<double> cost;
    try {
      cost = cost_(durations_);
    } catch (const std::exception&) {
      cost.reset();  // a throwing cost counts as a failed solve at these durations
    }
    if (!cost || !std::isfinite(*cost)) {
      *failed = true;
      ++failed_evaluations_;
      return penalty_;
    }
    const double value = *cost + time_weight_ * total_time;
    if (value < best_objective_) {
      best_objective_ = value;
      best_durations_ = durations_;
    }
    return value;
  }

  const TrajectoryCost& cost_;
  const std::vector<double> initial_;
  const double time_weight_;
  const int max_evaluations_;
  const double fd_step_;
  const double upper_bound_;
  std::vector<double> durations_;
  std::vector<double> probe_;
  std::vector<double> best_durations_;
  nlopt_opt opt_ = nullptr;
  int evaluations_ = 0;
  int failed_evaluations_ = 0;
  bool budget_exhausted_ = false;
  double initial_objective_ = std::numeric_limits<double>::infinity();
  double best_objective_ = std::numeric_limits<double>::infinity();
  double penalty_ = std::numeric_limits<double>::max();
};

double NloptCallback(unsigned n, const double* x, double* gradient, void* data) {
  return (*static_cast<RefineObjective*>(data))(n, x, gradient);
}

}  // namespace

std::vector<std::string> RefineAllocator::AlgorithmNames() {
  std::vector<std::string> names;
  for (const auto& entry : Algorithms()) names.push_back(entry.first);
  return names;
}

bool RefineAllocatorOptions::IsValid(std::string* why) const {
  if (!TimeAllocatorOptions::IsValid(why)) return false;
  std::ostringstream text;
  nlopt_algorithm algorithm_value;
  if (initial == "refine" || !TimeAllocatorRegistry().Contains(initial)) {
    text << "initial must name a time allocation type other than refine, got '" << initial
         << "'; available: " << TimeAllocatorRegistry().NameList();
  } else if (!std::isfinite(time_weight) || time_weight < 0.0) {
    text << "time_weight must be finite and >= 0, got " << time_weight;
  } else if (max_evaluations < 1) {
    text << "max_evaluations must be >= 1, got " << max_evaluations;
  } else if (!(min_fraction > 0.0 && min_fraction < 1.0)) {
    text << "min_fraction must be in (0, 1), got " << min_fraction;
  } else if (!std::isfinite(max_fraction) || !(max_fraction > 1.0)) {
    text << "max_fraction must be finite and > 1, got " << max_fraction;
  } else if (!FindAlgorithm(algorithm, &algorithm_value)) {
    text << "algorithm must be one of bobyqa, cobyla, mma, lbfgs, got '" << algorithm << "'";
  } else if (!std::isfinite(relative_tolerance) || !(relative_tolerance > 0.0)) {
    text << "relative_tolerance must be finite and > 0, got " << relative_tolerance;
  } else if (!(fd_step > 0.0 && fd_step <= 0.1)) {
    text << "fd_step must be in (0, 0.1], got " << fd_step;
  } else {
    return true;
  }
  if (why != nullptr) *why = text.str();
  return false;
}

void RefineAllocator::DoAllocate(const Eigen::Ref<const Eigen::MatrixXd>& waypoints,
                                 const std::vector<double>& /*segment_lengths*/,
                                 const KinematicLimits& planning_limits,
                                 AllocationResult* result) const {
  const Options& opts = options();
  // The initial type plans with factor 1 on the limits refine already scaled.
  const std::unique_ptr<TimeAllocator> initial_allocator =
      TimeAllocatorRegistry().Create(opts.initial);
  const AllocationResult initial = initial_allocator->Allocate(waypoints, planning_limits);
  if (!Succeeded(initial.status)) {
    result->status = initial.status;
    result->message = "initial allocation failed: " + initial.message;
    return;
  }
  const std::size_t n = initial.durations.size();

  RefineObjective objective(trajectory_cost(), initial.durations, opts.time_weight,
                            opts.max_evaluations, opts.fd_step, opts.max_fraction);
  result->durations = initial.durations;
  if (!objective.EvaluateInitial()) {
    result->status = Status::kSolverError;
    result->cost_evaluations = objective.evaluations();
    result->message = "the trajectory cost failed at the initial allocation (" + opts.initial +
                      "): nothing to refine from";
    return;
  }

  std::string note;
  nlopt_algorithm algorithm = NLOPT_LN_BOBYQA;
  FindAlgorithm(opts.algorithm, &algorithm);
  // Powell's BOBYQA needs at least two variables; COBYLA is its one-dimensional stand-in.
  if (algorithm == NLOPT_LN_BOBYQA && n < 2) algorithm = NLOPT_LN_COBYLA;
  if (opts.max_evaluations > 1) {
    const std::unique_ptr<nlopt_opt_s, NloptDeleter> opt(
        nlopt_create(algorithm, static_cast<unsigned>(n)));
    if (!opt) {
      result->status = Status::kSolverError;
      result->message = "NLopt could not create the optimiser";
      return;
    }
    objective.set_opt(opt.get());
    const std::vector<double> lower(n, opts.min_fraction);
    const std::vector<double> upper(n, opts.max_fraction);
    std::vector<double> x(n, 1.0);
    const int per_call = UsesGradient(algorithm) ? static_cast<int>(n) + 1 : 1;
    nlopt_set_min_objective(opt.get(), &NloptCallback, &objective);
    nlopt_set_lower_bounds(opt.get(), lower.data());
    nlopt_set_upper_bounds(opt.get(), upper.data());
    nlopt_set_xtol_rel(opt.get(), opts.relative_tolerance);
    nlopt_set_maxeval(opt.get(), std::max(1, (opts.max_evaluations - 1) / per_call));
    if (!UsesGradient(algorithm)) {
      nlopt_set_initial_step1(opt.get(), std::min(0.25, 0.5 * (1.0 - opts.min_fraction)));
    }
    double final_value = 0.0;
    const nlopt_result code = nlopt_optimize(opt.get(), x.data(), &final_value);
    note = std::string("NLopt: ") + DescribeNloptResult(code);
    if (code == NLOPT_INVALID_ARGS || code == NLOPT_OUT_OF_MEMORY) {
      result->status = Status::kSolverError;
    }
  } else {
    note = "max_evaluations = 1: initial allocation kept";
  }

  // Never worse than the initial guess: best_durations starts as T⁰ and only changes on a
  // strictly lower objective.
  result->durations = objective.best_durations();
  result->cost_evaluations = objective.evaluations();
  result->initial_objective = objective.initial_objective();
  result->objective = objective.best_objective();
  std::ostringstream message;
  message << note << "; " << objective.evaluations() << " cost evaluations";
  if (objective.failed_evaluations() > 0) {
    message << " (" << objective.failed_evaluations() << " failed solves)";
  }
  result->message = message.str();
}

RefineAllocatorOptions ReadRefineAllocatorOptions(ConfigReader& r) {
  RefineAllocatorOptions o;
  std::vector<std::string> initial_types;
  for (const std::string& name : TimeAllocatorRegistry().Names()) {
    if (name != "refine") initial_types.push_back(name);
  }
  o.initial = r.Choice("initial", o.initial, initial_types, "type of the initial guess");
  o.time_weight = r.Number("time_weight", o.time_weight, NumberRange::NonNegative(),
                           "cost/s", "ρ: price of one second of total duration");
  o.max_evaluations = r.Integer("max_evaluations", o.max_evaluations, 1, 1000000,
                                "budget of trajectory-cost evaluations");
  o.min_fraction = r.Number("min_fraction", o.min_fraction, {0.0, 1.0, true, true}, "",
                            "lower box on T_j / T⁰_j");
  o.max_fraction = r.Number("max_fraction", o.max_fraction, {1.0, INFINITY, true, true}, "",
                            "upper box on T_j / T⁰_j");
  o.algorithm = r.Choice("algorithm", o.algorithm, RefineAllocator::AlgorithmNames(),
                         "NLopt method (bobyqa, cobyla: derivative-free; mma, lbfgs: "
                         "finite-difference gradients)");
  o.relative_tolerance = r.Number("relative_tolerance", o.relative_tolerance,
                                  NumberRange::Positive(), "",
                                  "stop when a step changes every scaled duration by less");
  o.fd_step = r.Number("fd_step", o.fd_step, {0.0, 0.1, true, false}, "",
                       "finite-difference step on the scaled durations");
  r.RequireValid(o);
  return o;
}

}  // namespace trajlab
