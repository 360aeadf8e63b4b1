// Formulation `bezier_corridor` (paper §2.3, eqs. 5–12) behind the TrajectoryFormulation
// interface: Bernstein control points kept in the corridor's boxes and within the limits'
// hodograph bounds, continuity up to jerk, solved by CorridorTrajectoryOptimizer (build →
// solve → recover, with its time_scaling_retry). Its segments join the corridor's junction
// centres (one segment per box, or max_piece_length pieces per box: corridor_pieces.h), and
// verification judges the boxes (exactly, on the control points) and the limits it enforces (per axis, or on the norm with robot.limits: euclidean:
// the hodograph control points' norms, an upper bound of the curve's).
#pragma once

#include "core/config/config_reader.h"
#include "solvers/formulation/corridor_pieces.h"
#include "solvers/formulation/corridor_trajectory_optimizer.h"
#include "solvers/formulation/trajectory_formulation.h"

namespace trajlab {

class BezierCorridorTrajectoryFormulation : public TrajectoryFormulation {
 public:
  explicit BezierCorridorTrajectoryFormulation(
      const CorridorTrajectoryOptimizerOptions& options = {});

  std::string name() const override { return "bezier_corridor"; }
  FormulationTraits traits() const override;
  const CorridorTrajectoryOptimizerOptions& options() const { return options_; }

  Eigen::Matrix2Xd SegmentPoints(const FormulationInput& input) const override;
  bool SupportsLimits(const KinematicLimits& limits, std::string* why) const override;
  Status BuildQp(const FormulationInput& input, const std::vector<double>& durations,
                 QpProblem* problem, std::string* message) const override;
  void PrepareVerification(const FormulationInput& input,
                           TrajectoryVerificationInput* verification,
                           VerificationTolerances* tolerances) const override;
  TrajectoryVerificationReport Verify(const PolynomialTrajectory& trajectory,
                                              const BezierTrajectory& control_points,
                                      const TrajectoryVerifier& verifier,
                                      const TrajectoryVerificationInput& input) const override;

 protected:
  FormulationResult DoOptimize(const FormulationInput& input,
                               const std::vector<double>& durations, const QpSolver& solver,
                               const QpSettings& settings) const override;

 private:
  // max_piece_length asks for pieces (else one segment per box, the paper).
  bool SplitsBoxes() const;
  // The input's corridor with box j repeated per piece, and the pieces' end points.
  CorridorPieces Pieces(const FormulationInput& input) const;
  // The corridor the QP sees: the input's itself without pieces (no copy on every solve), else
  // Pieces(input).corridor kept in *storage.
  const Corridor& QpCorridor(const FormulationInput& input, Corridor* storage) const;

  CorridorTrajectoryOptimizerOptions options_;
};

// The `formulation[bezier_corridor]` keys (with degree, minimize and the
// time_scaling_retry map), validated.
CorridorTrajectoryOptimizerOptions ReadBezierCorridorOptions(ConfigReader& reader);

}  // namespace trajlab
