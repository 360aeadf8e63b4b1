// A QP backend and a time allocator written outside trajlab, registered with one Add() call
// each, then used by configs/paper.yaml (from the installed trajlab) through the pipeline.
#include <atomic>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "bench/pipeline/pipeline.h"
#include "solvers/qp/qp_registry.h"
#include "timealloc/time_allocator_registry.h"

namespace {

std::atomic<int> allocations{0};
std::atomic<int> solves{0};

// The paper's trapezoidal times, every one stretched by `stretch` (slower, fewer retries).
class StretchedTrapezoidal final : public trajlab::TimeAllocatorWithOptions<trajlab::TimeAllocatorOptions> {
 public:
  explicit StretchedTrapezoidal(double stretch) : stretch_(stretch) {}
  std::string name() const override { return "stretched_trapezoidal"; }

 protected:
  void DoAllocate(const Eigen::Ref<const Eigen::MatrixXd>& waypoints,
                  const std::vector<double>& /*segment_lengths*/,
                  const trajlab::KinematicLimits& limits,
                  trajlab::AllocationResult* result) const override {
    ++allocations;
    const trajlab::AllocationResult base = trapezoidal_->Allocate(waypoints, limits);
    result->status = base.status;
    result->message = base.message;
    for (double duration : base.durations) result->durations.push_back(stretch_ * duration);
  }

 private:
  double stretch_;
  std::unique_ptr<trajlab::TimeAllocator> trapezoidal_ =
      trajlab::TimeAllocatorRegistry().Create("trapezoidal");
};

// Hands every problem to trajlab's interior-point backend and counts the solves.
class CountedIpm final : public trajlab::QpSolver {
 public:
  std::string name() const override { return "counted_ipm"; }
  trajlab::QpCapabilities capabilities() const override { return ipm_->capabilities(); }

 protected:
  trajlab::QpSolution DoSolve(const trajlab::QpProblem& problem,
                              const trajlab::QpSettings& settings) const override {
    ++solves;
    trajlab::QpSolution solution = ipm_->Solve(problem, settings);
    solution.backend = name();
    return solution;
  }

 private:
  std::unique_ptr<trajlab::QpSolver> ipm_ = trajlab::QpSolverRegistry().Create("ipm");
};

// A 6 m × 4 m room split by a wall with a 1 m doorway, at 0.05 m per cell.
trajlab::GridMap TwoRooms() {
  trajlab::GridMap map(120, 80, 0.05, Eigen::Vector2d::Zero());
  for (int y = 0; y < 80; ++y) {
    if (y < 30 || y >= 50) map.Set({60, y}, trajlab::Occupancy::kOccupied);
  }
  return map;
}

}  // namespace

int main() {
  trajlab::TimeAllocatorRegistry().Add(
      {"stretched_trapezoidal", "trapezoidal times × stretch",
       [](trajlab::ConfigReader& r) -> std::unique_ptr<trajlab::TimeAllocator> {
         const double stretch = r.Number("stretch", 1.2, trajlab::NumberRange::Positive(), "",
                                         "factor on every trapezoidal duration");
         return std::make_unique<StretchedTrapezoidal>(stretch);
       }});
  trajlab::QpSolverRegistry().Add({"counted_ipm", "ipm, counted",
                                   [](trajlab::ConfigReader&) -> std::unique_ptr<trajlab::QpSolver> {
                                     return std::make_unique<CountedIpm>();
                                   }});

  // paper.yaml with the two stages swapped (qp keeps the paper's shared eps/max_iter keys).
  const std::string config_path = "custom_paper.yaml";
  std::ofstream(config_path) << "include: " TRAJLAB_CONFIG_DIR "/paper.yaml\n"
                             << "name: custom_paper\n"
                             << "timealloc: {type: stretched_trapezoidal, stretch: 1.3}\n"
                             << "qp: {type: counted_ipm}\n";
  const trajlab::Pipeline pipeline = trajlab::Pipeline::FromFile(config_path);
  const trajlab::PreparedMap prepared = pipeline.Prepare(TwoRooms());
  const trajlab::PlanResult result =
      pipeline.Plan(prepared, Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d(5.0, 3.0));

  std::printf("custom_backend: %s, %s: %s, stretched_trapezoidal called %d time(s), "
              "counted_ipm solved %d QP(s), duration %.3f s, verification %s\n",
              pipeline.config().name.c_str(), trajlab::ToString(result.status),
              result.failed_stage.empty() ? "-" : result.failed_stage.c_str(), allocations.load(),
              solves.load(), result.metrics.duration_s,
              result.verification_passed ? "passed" : "failed");
  return result.status == trajlab::Status::kSuccess && result.verification_passed ? 0 : 1;
}
