// `refine` — an optimiser over the durations in the style of Richter, Bry & Roy (2016):
// minimise  J(T) = cost(T) + ρ·Σ_j T_j  starting from another type's allocation T⁰, where
// cost(T) is the trajectory cost the formulation reaches with durations T (set with
// set_trajectory_cost; an empty optional = the solve failed there). NLopt works on the
// scaled durations x_j = T_j/T⁰_j inside the box [min_fraction, max_fraction]; the gradient
// methods get forward finite differences over the cost. The result is never worse than T⁰:
// the best evaluated allocation is returned, and T⁰ itself when nothing beat it.
#pragma once

#include <string>
#include <vector>

#include "core/config/config_reader.h"
#include "timealloc/time_allocator.h"

namespace trajlab {

struct RefineAllocatorOptions : TimeAllocatorOptions {
  // Registered type of the initial guess (any type but refine); it plans with the limits
  // already scaled by `factor`.
  std::string initial = "trapezoidal";
  // ρ, the price of time: cost units per second of total duration; ≥ 0.
  double time_weight = 1.0;
  // Budget of trajectory-cost calls, counting the initial guess and every finite-difference
  // evaluation; ≥ 1 (1 = just evaluate the initial guess).
  int max_evaluations = 200;
  // Box on each duration relative to its initial value: min_fraction·T⁰_j ≤ T_j ≤
  // max_fraction·T⁰_j; 0 < min_fraction < 1 < max_fraction.
  double min_fraction = 0.05;
  double max_fraction = 20.0;
  // NLopt method: "bobyqa" (LN_BOBYQA, default) and "cobyla" (LN_COBYLA) are
  // derivative-free; "mma" (LD_MMA) and "lbfgs" (LD_LBFGS) use finite-difference gradients.
  std::string algorithm = "bobyqa";
  // Stop when a step changes every scaled duration by less than this (NLopt xtol_rel); > 0.
  double relative_tolerance = 1e-8;
  // Forward finite-difference step on the scaled durations (gradient methods); in (0, 0.1].
  double fd_step = 1e-6;

  bool IsValid(std::string* why) const;
};

// The `timealloc[refine]` keys, validated (its factor is the stage's `factor`).
RefineAllocatorOptions ReadRefineAllocatorOptions(ConfigReader& reader);

class RefineAllocator final : public TimeAllocatorWithOptions<RefineAllocatorOptions> {
 public:
  using TimeAllocatorWithOptions<RefineAllocatorOptions>::TimeAllocatorWithOptions;
  std::string name() const override { return "refine"; }
  bool needs_trajectory_cost() const override { return true; }
  double time_weight() const override { return options().time_weight; }

  // The algorithm names accepted in Options::algorithm.
  static std::vector<std::string> AlgorithmNames();

 protected:
  // Fills durations, cost_evaluations, initial_objective and objective; a note on why
  // NLopt stopped goes into the message.
  void DoAllocate(const Eigen::Ref<const Eigen::MatrixXd>& waypoints,
                  const std::vector<double>& segment_lengths,
                  const KinematicLimits& planning_limits, AllocationResult* result) const override;
};

}  // namespace trajlab
