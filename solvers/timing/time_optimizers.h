// The built-in time optimisers (solvers/timing/time_optimizer.h, docs/time_optimization.md).
#pragma once

#include "core/config/config_reader.h"
#include "solvers/timing/time_optimizer.h"

namespace trajlab {

// `single`: one solve at the allocated durations.
class SingleSolve final : public TimeOptimizer {
 public:
  std::string name() const override { return "single"; }

 protected:
  FormulationResult DoOptimize(const TimeOptimizationProblem& problem,
                               SolveLedger* ledger) const override;
};

struct ScaleRetryOptions {
  double factor = 1.5;  // > 1: every duration is multiplied by this after an infeasible solve
  int max_tries = 6;    // ≥ 0: retries after the first solve

  bool IsValid(std::string* why) const;
};
ScaleRetryOptions ReadScaleRetryOptions(ConfigReader& reader);

// `scale_retry`: T, factor·T, factor²·T, ... until feasible (at most max_tries retries).
class ScaleRetry final : public TimeOptimizer {
 public:
  explicit ScaleRetry(const ScaleRetryOptions& options = {}) : options_(options) {}
  std::string name() const override { return "scale_retry"; }
  const ScaleRetryOptions& options() const { return options_; }

 protected:
  FormulationResult DoOptimize(const TimeOptimizationProblem& problem,
                               SolveLedger* ledger) const override;

 private:
  ScaleRetryOptions options_;
};

struct MinScaleOptions {
  double tolerance = 0.01;  // > 0: stop when the infeasible and feasible factors are within
                            // (1 + tolerance) of each other
  double growth = 1.5;      // > 1: bracketing step of the factor
  double min_factor = 0.01; // > 0: never scale below this (a bracket that reaches it stops)
  double max_factor = 100;  // ≥ 1: give up (infeasible) when even this factor is infeasible

  bool IsValid(std::string* why) const;
};
MinScaleOptions ReadMinScaleOptions(ConfigReader& reader);

// `min_scale`: the smallest s in [min_factor, max_factor] with s·T feasible, to `tolerance`:
// bracket [infeasible s, feasible s] by steps of `growth` from s = 1 (down when 1 is
// feasible, up when not), then bisect in log s. Returns the solve at the feasible end.
class MinScale final : public TimeOptimizer {
 public:
  explicit MinScale(const MinScaleOptions& options = {}) : options_(options) {}
  std::string name() const override { return "min_scale"; }
  const MinScaleOptions& options() const { return options_; }

 protected:
  FormulationResult DoOptimize(const TimeOptimizationProblem& problem,
                               SolveLedger* ledger) const override;

 private:
  MinScaleOptions options_;
};

struct MinTimeOptions {
  MinScaleOptions start;       // the feasible starting point (min_scale's answer)
  double time_weight = 0.0;    // ρ ≥ 0: F(T) = ΣT_j + ρ·J(T), J = the formulation's cost
  double initial_step = 0.32;  // in (0, 1): first relative change tried on one duration
  double min_step = 0.01;      // in (0, initial_step]: the last (and finest) relative change;
                               // at the end no single duration changed by this lowers F
  int max_solves = 5000;       // ≥ 1: budget; when spent the best feasible answer is returned
  // Rounds of slack retiming before the coordinate descent (0 = none): every segment's
  // duration times its retiming ratio (solvers/timing/limit_slack.h), one solve per try.
  int retime_rounds = 20;
  double max_retime_shrink = 0.5;  // in (0, 1): a round shortens a segment by at most this

  bool IsValid(std::string* why) const;
};
MinTimeOptions ReadMinTimeOptions(ConfigReader& reader);

// `min_time`: from min_scale's durations,
//  1. slack retiming: all segments at once, T_j·σ_j^λ with σ_j the segment's retiming ratio
//     (how much shorter its current shape may be within the limits, limit_slack.h) and
//     λ = 1, ½, ¼ until a solve is feasible and lowers F; repeated while it does, up to
//     retime_rounds — a min_scale answer is bound by its tightest segment, so most segments
//     have slack that one joint move takes;
//  2. multiplicative coordinate descent on F: for each segment try T_j·(1 − step) (and
//     T_j·(1 + step) when ρ > 0), keep it when the solve is feasible and F drops; halve the
//     step when a sweep over all segments kept nothing, down to min_step.
// Every kept point is a feasible solve, so the answer is never slower than min_scale's and,
// at the end, locally optimal to min_step in every single duration.
class MinTime final : public TimeOptimizer {
 public:
  explicit MinTime(const MinTimeOptions& options = {}) : options_(options) {}
  std::string name() const override { return "min_time"; }
  const MinTimeOptions& options() const { return options_; }

 protected:
  FormulationResult DoOptimize(const TimeOptimizationProblem& problem,
                               SolveLedger* ledger) const override;

 private:
  MinTimeOptions options_;
};

}  // namespace trajlab
