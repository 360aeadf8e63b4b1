// Formulation `bezier_corridor` (paper §2.3, eqs. 5–12): the piecewise Bezier curve whose
// segment j stays in corridor box j for its duration T_j, inside the robot's velocity and
// acceleration limits (per axis as in eq. 8, or on the Euclidean norm), that minimises Σ_j ∫ ‖p^(k)(t)‖² dt (k = 4: snap), as one sparse QP
// in the common form of solvers/qp/qp_problem.h.
//
// Segment j is p(t) = Σ_i c_{j,·,i} b_{n,i}(τ), τ = (t − t_j)/T_j ∈ [0, 1] (eq. 5), with
// control points c IN METRES (real positions, not the paper's scaled control points;
// docs/bezier_corridor.md gives the mapping c = m_j·d with m_j = T_j).
//
// Variables. Every control point is c_{j,d,i} = r_{j,d,i} + δ_{j,d,i} + Σ_k E_{(j,d,i),k} x_k,
// an affine function of the QP variables x (metres), around reference control points r that
// run linearly (r_{j,i} = w_j + (i/n)(w_{j+1} − w_j)) along the polyline w through the start,
// the centres of the junctions (box j ∩ box j+1) and the goal (for k = 1, r_j is the constant
// midpoint). Δ^k r = 0, so r costs nothing, and the solver works on numbers of the size of
// the deviation from that polyline instead of the size of the map (with P entries up to
// ~T^(−7)·10^6, ½xᵀPx of absolute positions loses most of its digits to cancellation).
//  - eliminate_equalities (needs n ≥ 2·max(b, c) + 1): the equalities of eqs. 9–10
//    hold BY CONSTRUCTION. The first b+1 points of segment 0 and the last b+1 of segment h−1
//    are constants of the boundary states; for j ≥ 1 the first c+1 points of segment j are
//    the linear function of the last c+1 of segment j−1 that equates derivatives 0..c at the
//    joint (from Δ^s c_{j,0} = ρ^s Δ^s c_{j−1,n−s}, ρ = T_j/T_{j−1}, and c_r = Σ_s C(r,s) Δ^s c_0):
//        c_{j,r} = Σ_{t=0}^{r} (−1)^t [Σ_{s=t}^{r} C(r,s) C(s,t) ρ^s] c_{j−1,n−t},  r = 0..c.
//    The other points are free: x = their offsets c − r. There are no equality rows; the
//    corridor and limit rows of eliminated points become general rows on the free points of
//    the previous segment; rows with no free point left are checked at build and dropped.
//  - otherwise (the default, or n too small): every point is free (x = c − r, E = I, δ = 0),
//    and eqs. 9–10 are equality rows (below).
// Real-time derivatives are hodographs with control points
//   c^(r)_i = n!/(n−r)! · T_j^(−r) · Δ^r c_i,   Δ^r c_i = Σ_l (−1)^(r−l) C(r, l) c_{i+l},
// so every constraint of eqs. 7–10 is linear in c with small integer coefficients; the
// bounds below are those on c, each moved by the same row applied to r + δ.
//
// Objective (eq. 12): ½cᵀP_c c with P_c = 2·blockdiag(H_j)/objective_scale per segment and
// axis,
//   H_j = T_j^(1−2k) (n!/(n−k)!)² · Δ_kᵀ G_{n−k} Δ_k,
//   G_m(i, l) = ∫_0^1 b_{m,i} b_{m,l} dτ = C(m, i) C(m, l) / ((2m + 1) C(2m, i + l)),
// where Δ_k is the (n−k+1)×(n+1) k-th forward-difference matrix; in x: P = EᵀP_cE,
// q = EᵀP_cδ, constant ½δᵀP_cδ (P_c r = 0). So the QP objective × objective_scale is exactly
// the real-time cost (no quadrature, no basis change); objective_scale is 1 unless
// options.normalize_objective.
//
// Rows, in this order (RowLabel says which is which), each scaled so its coefficients on c
// are O(1) integers (or ratios ≤ 1) and its bounds are in metres:
//   corridor (eq. 7):      lo_{j,d} + margin ≤ c_{j,d,i} ≤ hi_{j,d} − margin,   i = 0..n,
//                          except that the joint point c_{j,n} = c_{j+1,0} has one row, in
//                          box j ∩ box j+1 (the same set; no duplicated active rows);
//   velocity (eq. 8):      |Δ c_i|   ≤ v_max·T_j / n,               i = 0..n−1;
//   acceleration (eq. 8):  |Δ² c_i|  ≤ a_max·T_j² / (n(n−1)),       i = 0..n−2;
//   jerk (optional):       |Δ³ c_i|  ≤ j_max·T_j³ / (n(n−1)(n−2)),  i = 0..n−3;
//                          (with elimination, the order-r ≤ c row of point 0 of segment
//                          j ≥ 1 is omitted: it is the last order-r row of segment j−1 times
//                          ρ^r, bound included)
//   Euclidean limits (limits.norm = euclidean, 2-D; solvers/formulation/limit_polygon.h):
//                          instead of the per-axis rows of each order r, after both axes'
//                          corridor rows of segment j, for every point i (same omission) and
//                          every row f of the K-gon inscribed in the disc of radius limit_r:
//                          n_f·Δ^r c_i ≤ limit_r cos(π/K) T^r (n−r)!/n! (two-sided for even K),
//                          so ‖p^(r)(t)‖ ≤ limit_r on the whole segment (convex hull),
//                          conservative by at most the factor cos(π/K);
//   start/end (eq. 9):     Δ^r c_0 (of segment 0) = g0_r · T_0^r (n−r)!/n!, r = 0..b,
//                          and the same with the last r+1 control points of segment h−1;
//   continuity (eq. 10):   (T̄/T_j)^r Δ^r c_{j,n−r} − (T̄/T_{j+1})^r Δ^r c_{j+1,0} = 0,
//                          r = 0..c, T̄ = min(T_j, T_{j+1}) (real-time equality × T̄^r (n−r)!/n!);
//                          start/end and continuity rows exist only without elimination.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/bezier.h"
#include "core/bezier_trajectory.h"
#include "core/kinematic_limits.h"
#include "core/polynomial_trajectory.h"
#include "core/status.h"
#include "solvers/formulation/constraint_row.h"
#include "solvers/qp/qp_problem.h"
#include "solvers/qp/qp_solver.h"

namespace trajlab {

struct BezierCorridorOptions {
  int degree = 7;            // n: Bernstein degree of every segment (7 in the paper); n ≥ 2k−1
  int derivative_order = 4;  // k ≥ 1: minimise ∫‖p^(k)‖² dt (4 = snap, 3 = jerk)
  int continuity_order = 3;  // c: derivatives 0..c equal at every joint (3 = up to jerk,
                             // eq. 10); 0 ≤ c ≤ n − 1 (n ≥ 4 for a non-constant jerk)
  int boundary_order = 3;    // b: derivatives 0..b fixed at the start and the goal (3 = up to
                             // jerk, eq. 9); 0 ≤ b ≤ n − 1
  double margin = 0.0;       // m ≥ 0: every box is shrunk by this on every side (eq. 7)
  bool limit_velocity = true;      // eq. 8, first line (needs limits.v_max)
  bool limit_acceleration = true;  // eq. 8, second line (needs limits.a_max)
  bool limit_jerk = false;         // the same on the jerk hodograph (needs limits.j_max > 0)
  // Divide the objective by objective_scale = (n!/(n−k)!)² T̄^(1−2k) (T̄ = mean duration),
  // so that it is O(1) whatever the durations: the real-time cost spans many decades
  // (∝ T^(1−2k)) and the backends' absolute tolerances would otherwise be meaningless.
  // The optimum is unchanged; cost = objective × objective_scale. false: P is the real cost.
  bool normalize_objective = true;
  // Make eqs. 9–10 exact by construction (see the header comment): the boundary and
  // continuity equalities are not rows but eliminate the points they determine. Used when
  // n ≥ 2·max(b, c) + 1 (the paper's n = 7, b = c = 3 qualifies); otherwise, or when false,
  // they are equality rows, met only to the backend's tolerance. Off by default: Ipopt
  // solves both forms to the same optimum, but admm converges far worse on the eliminated
  // one (its rows carry ρ^c = (T_j/T_{j−1})^c and its linear term is large; measured in
  // docs/bezier_corridor.md), while with rows and polishing it meets them to ~1e-11.
  bool eliminate_equalities = false;

  bool IsValid(std::string* why) const;
};

struct BezierCorridorInput {
  std::vector<AxisAlignedBox> boxes;  // h boxes, metres, each D-dimensional: box j holds
                                      // segment j
  Eigen::VectorXd durations;          // h segment durations T_j, seconds, finite and > 0
  Eigen::VectorXd start;              // D: p(0), metres (must lie in box 0 after the margin)
  Eigen::VectorXd goal;               // D: p(T), metres (in box h−1 after the margin)
  Eigen::MatrixXd start_derivatives;  // D×b: column r−1 = p^(r)(0), r = 1..b; empty = rest
  Eigen::MatrixXd end_derivatives;    // D×b: the same at the final time; empty = rest
  KinematicLimits limits;             // the bounds of eq. 8 (only those enabled), per axis
                                      // or, with limits.norm = euclidean (D = 2 only), on
                                      // the norm through the limits.polygon_sides-gon
  BezierCorridorOptions options;

  int dimension() const { return static_cast<int>(start.size()); }
  int num_segments() const { return static_cast<int>(durations.size()); }
  Eigen::MatrixXd StartDerivatives() const;  // empty expanded to zeros (D×b)
  Eigen::MatrixXd EndDerivatives() const;

  // The contract: options valid, D ≥ 1, h ≥ 1, as many boxes as durations, every box of
  // dimension D with min ≤ max, finite values, boundary matrices empty or D×b, the limits
  // that the enabled constraints need valid, and D = 2 with a valid polygon_sides for
  // Euclidean limits. A geometric impossibility (start outside box 0,
  // a box emptied by the margin) is not a contract violation: Build reports it as infeasible.
  bool IsValid(std::string* why) const;
};

class BezierCorridorFormulation {
 public:
  // Index of c_{j,d,i} among all control points, for the given dimension and degree (also
  // its variable index when nothing is eliminated).
  static int PointIndex(int dimension, int degree, int segment, int axis, int point) {
    return (segment * dimension + axis) * (degree + 1) + point;
  }

  // Builds the QP of `input` and the row-label table. kInvalidInput when the input breaks the
  // contract, kInfeasible (with where) when it is geometrically impossible before any solve:
  // start or goal outside its box, a box with no room left after the margin, a boundary
  // velocity or acceleration beyond an enabled limit, or two consecutive boxes (after the
  // margin) that do not intersect. (With Euclidean limits a boundary derivative is beyond
  // the limit when it lies outside the limit polygon.)
  Status Build(const BezierCorridorInput& input, QpProblem* problem, std::string* message);

  // The trajectory of a solution x of the last built QP (size num_variables()):
  // c = r + δ + E x.
  Status Recover(const Eigen::VectorXd& x, BezierTrajectory* trajectory,
                 std::string* message) const;

  // After a failed solve: the inequality rows the evidence points at, at most `count`.
  // With duals of the right size (admm and ipm return the primal infeasibility certificate
  // δy as y), rows ranked by |y|; otherwise by the
  // violation at x (Ipopt stops at a point of locally minimal infeasibility). Empty when
  // neither is available.
  std::vector<TightConstraint> TightestConstraints(const QpProblem& problem,
                                                   const QpSolution& solution,
                                                   int count) const;

  // The reference control point r_{j,d,i} and Δ^r r_{j,d,first} of the last build (exact:
  // r is linear in i).
  double ReferencePoint(int segment, int axis, int point) const;
  double ReferenceDifference(int segment, int axis, int first, int order) const;
  // D×(h+1): start, junction centres (after the margin), goal.
  const Eigen::MatrixXd& reference_waypoints() const { return waypoints_; }

  // Real-time cost = QP objective × objective_scale() (1 without normalize_objective).
  double objective_scale() const { return objective_scale_; }

  const std::vector<RowLabel>& row_labels() const { return labels_; }
  // Whether the last build eliminated eqs. 9–10 (see the header comment).
  bool eliminated() const { return eliminated_; }
  int num_variables() const { return num_variables_; }
  // After Build returned kInfeasible: true when the reason may go away with other durations
  // (a row without free points, fixed by nonzero boundary derivatives and the durations,
  // violated), false when it is purely geometric (the time-scaling retry cannot help).
  bool infeasibility_depends_on_durations() const { return duration_dependent_; }

  // Control point p (PointIndex) of the last build is r_p + δ_p + Σ coefficient·x[column]:
  // appends weight × its terms to *terms and adds weight·δ_p to *offset.
  struct Term {
    int column = 0;
    double coefficient = 0.0;
  };
  void AddPointTerms(int point, double weight, std::vector<Term>* terms, double* offset) const;

  int num_segments() const { return num_segments_; }
  int dimension() const { return dimension_; }
  int degree() const { return degree_; }
  const std::vector<double>& durations() const { return durations_; }

 private:
  std::vector<RowLabel> labels_;
  std::vector<double> durations_;
  std::vector<Term> terms_;       // of all points, in point order
  std::vector<int> term_begin_;   // size h·D·(n+1) + 1
  std::vector<double> delta_;
  bool eliminated_ = false;
  bool duration_dependent_ = false;
  int num_variables_ = 0;
  Eigen::MatrixXd waypoints_;
  bool linear_reference_ = true;
  double objective_scale_ = 1.0;
  int num_segments_ = 0;
  int dimension_ = 0;
  int degree_ = 0;
};

// The exact cost matrix of one segment and axis (see the header comment):
// ∫_0^T (p^(k)(t))² dt = cᵀ H c for control points c (n+1), degree n ≥ k ≥ 0, T > 0.
Eigen::MatrixXd BernsteinEnergyHessian(int degree, int order, double duration);

}  // namespace trajlab
