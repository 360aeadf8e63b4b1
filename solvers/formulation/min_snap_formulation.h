// Formulation `min_snap` (paper §2.2) behind the TrajectoryFormulation interface: the
// minimum-snap piecewise polynomial through the simplified waypoints (solvers/formulation/
// min_snap.h builds and recovers the QP). Its segments join the waypoints, it needs no
// corridor, its QP has equality rows only, and it promises neither the limits nor clearance
// (the overshoot of §2.3 is what the corridor formulation fixes): verification measures
// them without judging.
#pragma once

#include "core/config/config_reader.h"
#include "solvers/formulation/min_snap.h"
#include "solvers/formulation/trajectory_formulation.h"

namespace trajlab {

class MinSnapTrajectoryFormulation : public TrajectoryFormulation {
 public:
  explicit MinSnapTrajectoryFormulation(const MinSnapOptions& options = {});

  std::string name() const override { return "min_snap"; }
  FormulationTraits traits() const override;
  const MinSnapOptions& options() const { return options_; }

  Eigen::Matrix2Xd SegmentPoints(const FormulationInput& input) const override;
  Status BuildQp(const FormulationInput& input, const std::vector<double>& durations,
                 QpProblem* problem, std::string* message) const override;
  void PrepareVerification(const FormulationInput& input,
                           TrajectoryVerificationInput* verification,
                           VerificationTolerances* tolerances) const override;

 protected:
  FormulationResult DoOptimize(const FormulationInput& input,
                               const std::vector<double>& durations, const QpSolver& solver,
                               const QpSettings& settings) const override;

 private:
  MinSnapInput MakeInput(const FormulationInput& input,
                         const std::vector<double>& durations) const;

  MinSnapOptions options_;
};

// The `formulation[min_snap]` keys (degree and minimize, validated).
MinSnapOptions ReadMinSnapOptions(ConfigReader& reader);

}  // namespace trajlab
