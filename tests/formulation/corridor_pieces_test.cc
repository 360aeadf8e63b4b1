// Several Bezier pieces per corridor box (solvers/formulation/corridor_pieces.h): the split
// against its definition (counts by ⌈length / max⌉, evenly spaced points on the waypoint
// line, each piece in its own box), and the speed it buys against two closed forms of a
// one-box rest-to-rest line: one degree-7 piece needs T ≥ 7L/v_max (its only free velocity
// control point), while no trajectory within |v| ≤ v_max, |a| ≤ a_max can beat the bang-bang
// time L/v_max + v_max/a_max.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "solvers/formulation/bezier_corridor_formulation.h"
#include "solvers/formulation/corridor_pieces.h"
#include "solvers/qp/qp_registry.h"
#include "solvers/timing/time_optimizers.h"

namespace trajlab {
namespace {

Corridor MakeCorridor(const std::vector<Eigen::AlignedBox2d>& boxes) {
  Corridor c;
  c.boxes = boxes;
  c.cell_boxes.resize(boxes.size());
  return c;
}

Eigen::AlignedBox2d Box(double x0, double y0, double x1, double y1) {
  return Eigen::AlignedBox2d(Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y1));
}

TEST(CorridorPieces, SplitsEachBoxByItsLengthWithEvenPointsInsideTheBox) {
  const Corridor corridor = MakeCorridor({Box(0, 0, 3, 1), Box(2, 0, 3, 3), Box(2, 2, 6, 3)});
  const Eigen::Vector2d start(0.5, 0.5), goal(5.5, 2.5);
  const Eigen::Matrix2Xd w = corridor.Waypoints(start, goal);
  for (double max_length : {0.4, 0.7, 1.0, 2.5}) {
    const CorridorPieces p = SplitCorridor(corridor, start, goal, max_length);
    int total = 0;
    for (int j = 0; j < corridor.size(); ++j) {
      const double length = (w.col(j + 1) - w.col(j)).norm();
      EXPECT_EQ(p.pieces[j], std::max(1, static_cast<int>(std::ceil(length / max_length))))
          << "box " << j << " at " << max_length;
      total += p.pieces[j];
    }
    ASSERT_EQ(p.corridor.size(), total);
    ASSERT_EQ(p.points.cols(), total + 1);
    EXPECT_EQ(p.points.col(0), start);
    EXPECT_EQ(p.points.col(total), goal);
    int piece = 0;
    for (int j = 0; j < corridor.size(); ++j) {
      const double step = (w.col(j + 1) - w.col(j)).norm() / p.pieces[j];
      for (int i = 0; i < p.pieces[j]; ++i, ++piece) {
        EXPECT_TRUE(p.corridor.boxes[piece].isApprox(corridor.boxes[j]));
        // Both ends of the piece in its box, and the piece a step long on the line.
        EXPECT_TRUE(corridor.boxes[j].contains(p.points.col(piece)));
        EXPECT_TRUE(corridor.boxes[j].contains(p.points.col(piece + 1)));
        EXPECT_NEAR((p.points.col(piece + 1) - p.points.col(piece)).norm(), step, 1e-12);
        EXPECT_LE(step, max_length + 1e-12);
      }
    }
  }
  // 0 (and +∞) keep one segment per box: the paper's corridor unchanged.
  for (double off : {0.0, double(INFINITY)}) {
    const CorridorPieces p = SplitCorridor(corridor, start, goal, off);
    EXPECT_EQ(p.corridor.size(), corridor.size());
    EXPECT_TRUE(p.points.isApprox(w));
  }
}

TEST(CorridorPieces, PiecesBeatTheOneSegmentHullBoundAndRespectTheBangBangBound) {
  const double v = 0.25, a = 0.25, length = 3.0;
  Corridor corridor = MakeCorridor({Box(0, 0, 4, 1)});
  FormulationInput input;
  input.start = Eigen::Vector2d(0.5, 0.5);
  input.goal = Eigen::Vector2d(0.5 + length, 0.5);
  input.waypoints = Eigen::Matrix2Xd(2, 2);
  input.waypoints << input.start, input.goal;
  input.corridor = &corridor;
  input.limits.v_max = v;
  input.limits.a_max = a;
  const std::unique_ptr<QpSolver> solver = QpSolverRegistry().Create("ipm");
  const double one_segment = std::max(7.0 * length / v, std::sqrt(42.0 * length / a));  // 84 s
  const double bang_bang = length / v + v / a;                                          // 13 s
  for (double max_piece_length : {0.0, 1.0, 0.5}) {
    CorridorTrajectoryOptimizerOptions options;
    options.max_piece_length = max_piece_length;
    const BezierCorridorTrajectoryFormulation formulation(options);
    const int pieces = static_cast<int>(formulation.SegmentPoints(input).cols()) - 1;
    TimeOptimizationProblem problem;
    problem.formulation = &formulation;
    problem.input = &input;
    problem.solver = solver.get();
    problem.settings.eps_abs = problem.settings.eps_rel = 1e-8;
    problem.allocated.assign(static_cast<std::size_t>(pieces), 100.0 / pieces);
    const FormulationResult r = MinTime().Optimize(problem);
    ASSERT_EQ(r.status, Status::kSuccess) << r.message;
    double total = 0.0;
    for (double d : r.durations) total += d;
    std::printf("max_piece_length %.1f: %d pieces, %.2f s (one segment %.0f s, bang-bang %.0f s)\n",
                max_piece_length, pieces, total, one_segment, bang_bang);
    EXPECT_GE(total, bang_bang * (1.0 - 1e-9));
    if (pieces == 1) {
      EXPECT_NEAR(total, one_segment, 0.011 * one_segment);
    } else {
      EXPECT_LT(total, 0.5 * one_segment) << pieces << " pieces";
    }
  }
}

}  // namespace
}  // namespace trajlab
