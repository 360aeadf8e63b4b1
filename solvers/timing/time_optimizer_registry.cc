#include "solvers/timing/time_optimizer_registry.h"

#include <memory>

#include "solvers/timing/time_optimizers.h"

namespace trajlab {

Registry<TimeOptimizer>& TimeOptimizerRegistry() {
  static Registry<TimeOptimizer> registry(
      "time optimiser",
      {
          {"single", "one solve at the allocated durations",
           [](ConfigReader&) { return std::make_unique<SingleSolve>(); }},
          {"scale_retry", "every duration × factor until the QP is feasible",
           [](ConfigReader& r) { return std::make_unique<ScaleRetry>(ReadScaleRetryOptions(r)); }},
          {"min_scale", "the smallest global factor that makes the QP feasible",
           [](ConfigReader& r) { return std::make_unique<MinScale>(ReadMinScaleOptions(r)); }},
          {"min_time", "per-segment durations minimising ΣT + ρ·J, every iterate feasible",
           [](ConfigReader& r) { return std::make_unique<MinTime>(ReadMinTimeOptions(r)); }},
      });
  return registry;
}

}  // namespace trajlab
