// The time-allocation interface (paper Fig. 3): given the segment end points of a path
// (the A* waypoints for min_snap, the junction centres for bezier_corridor) and the robot's
// limits, return one duration per segment. Allocate() is the one entry point: it validates
// the input and the options, applies the safety factor to the limits, times the call and
// checks the result, then calls the type's DoAllocate().
#pragma once

#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/kinematic_limits.h"
#include "core/status.h"
#include "timealloc/speed_profile.h"

namespace trajlab {

// Options every allocation type has (types with more options derive from it).
struct TimeAllocatorOptions {
  // Safety margin: the allocator plans with factor·(v_max, a_max, j_max). Typically ≤ 1
  // (e.g. 0.6, as some Bezier corridor planners do); must be positive and finite.
  double factor = 1.0;

  bool IsValid(std::string* why) const;
};

struct AllocationResult {
  Status status = Status::kSolverError;
  std::string message;                  // why, when status is not kSuccess (or a note)
  std::string allocator;                // registered name of the type that produced it
  std::vector<double> durations;        // s, one per segment, all > 0 on success
  std::vector<double> segment_lengths;  // m, Euclidean length of each segment
  double total_duration = 0.0;          // s, sum of durations
  double time_s = 0.0;                  // wall time of the whole Allocate() call
  // Filled by types that evaluate a trajectory cost (refine); NaN / 0 for the others.
  int cost_evaluations = 0;
  double initial_objective = std::numeric_limits<double>::quiet_NaN();
  double objective = std::numeric_limits<double>::quiet_NaN();
};

// Trajectory cost of a duration vector (e.g. a formulation's snap energy after its solve);
// an empty optional means the solve failed at those durations.
using TrajectoryCost = std::function<std::optional<double>(const std::vector<double>&)>;

// Segments shorter than this (m) count as repeated consecutive waypoints.
constexpr double kMinSegmentLength = 1e-9;

class TimeAllocator {
 public:
  virtual ~TimeAllocator() = default;

  virtual std::string name() const = 0;

  // The safety factor of the type's Options (see TimeAllocatorOptions::factor).
  virtual double factor() const = 0;
  virtual void set_factor(double factor) = 0;
  // Validates the type's Options.
  virtual bool OptionsValid(std::string* why) const = 0;

  // Types that optimise over a trajectory cost (refine) need one before Allocate().
  virtual bool needs_trajectory_cost() const { return false; }
  // ρ: the price of one second of total duration that such a type adds to the trajectory
  // cost it minimises (0 for the others).
  virtual double time_weight() const { return 0.0; }
  void set_trajectory_cost(TrajectoryCost cost) { trajectory_cost_ = std::move(cost); }
  const TrajectoryCost& trajectory_cost() const { return trajectory_cost_; }

  // `waypoints` is D×N (one column per point, any dimension D ≥ 1, e.g. Matrix2Xd), N ≥ 2,
  // finite, no two consecutive points closer than kMinSegmentLength. `limits` are the
  // robot's (the factor is applied here). Bad input or options → kInvalidInput with a
  // message saying which.
  AllocationResult Allocate(const Eigen::Ref<const Eigen::MatrixXd>& waypoints,
                            const KinematicLimits& limits) const;

  // The rest-to-rest profile the type runs along a path of `length` (m) under `limits`
  // (factor applied), for Fig. 3; nullptr for types that plan segment by segment or when
  // the input is invalid.
  std::unique_ptr<SpeedProfile> WholePathProfile(double length,
                                                 const KinematicLimits& limits) const;

 protected:
  // Called with validated input: `segment_lengths` (each ≥ kMinSegmentLength) and
  // `planning_limits` = limits·factor (valid). `result` arrives with status kSuccess and the
  // segment lengths filled; implementations fill the durations (and may set a failure
  // status and message). Allocate() checks that every duration is finite and positive.
  virtual void DoAllocate(const Eigen::Ref<const Eigen::MatrixXd>& waypoints,
                          const std::vector<double>& segment_lengths,
                          const KinematicLimits& planning_limits,
                          AllocationResult* result) const = 0;

  virtual std::unique_ptr<SpeedProfile> DoWholePathProfile(
      double /*length*/, const KinematicLimits& /*planning_limits*/) const {
    return nullptr;
  }

 private:
  TrajectoryCost trajectory_cost_;
};

// Holds a type's Options and answers the generic option queries from them, so every
// concrete type writes only its planning rule. OptionsT must have `factor` and IsValid().
template <typename OptionsT>
class TimeAllocatorWithOptions : public TimeAllocator {
 public:
  using Options = OptionsT;

  TimeAllocatorWithOptions() = default;
  explicit TimeAllocatorWithOptions(const Options& options) : options_(options) {}

  const Options& options() const { return options_; }
  void set_options(const Options& options) { options_ = options; }

  double factor() const final { return options_.factor; }
  void set_factor(double factor) final { options_.factor = factor; }
  bool OptionsValid(std::string* why) const final { return options_.IsValid(why); }

 private:
  Options options_;
};

// Euclidean length of each segment between consecutive columns.
std::vector<double> SegmentLengths(const Eigen::Ref<const Eigen::MatrixXd>& waypoints);

}  // namespace trajlab
