#include "bench/problems/qp_problem_set.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>

#include "core/home_generator.h"
#include "core/inflation.h"
#include "core/polynomial_trajectory.h"
#include "frontends/corridor/box_inflation.h"
#include "frontends/search/astar.h"
#include "solvers/formulation/bezier_corridor.h"
#include "solvers/formulation/corridor_trajectory_optimizer.h"
#include "solvers/formulation/min_snap.h"
#include "solvers/qp/ipm_solver.h"
#include "solvers/qp/qps_reader.h"
#include "timealloc/time_allocator_registry.h"

#ifndef TRAJLAB_MAROS_DIR
#define TRAJLAB_MAROS_DIR "tests/data/maros_meszaros"
#endif

namespace trajlab {

namespace {

// Seeded random walk of `segments` unit-ish steps in 2-D, durations 0.5 + step length.
void RandomWalk(int segments, std::uint32_t seed, Eigen::Matrix2Xd* w, Eigen::VectorXd* T) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> step(-1.0, 1.0);
  w->resize(2, segments + 1);
  w->col(0).setZero();
  T->resize(segments);
  for (int j = 1; j <= segments; ++j) {
    w->col(j) = w->col(j - 1) + Eigen::Vector2d(step(rng), step(rng));
    (*T)[j - 1] = 0.5 + (w->col(j) - w->col(j - 1)).norm();
  }
}

bool MinSnapQp(int segments, QpProblem* problem, std::string* error) {
  Eigen::Matrix2Xd w;
  Eigen::VectorXd T;
  RandomWalk(segments, 7, &w, &T);
  MinSnapInput input;
  input.waypoints = w;
  input.durations = T;
  std::string message;
  if (BuildMinSnapQp(input, problem, &message) != Status::kSuccess) {
    *error = "min_snap h=" + std::to_string(segments) + ": " + message;
    return false;
  }
  return true;
}

// A home of seed `seed`, the query across it, A*, box corridor, trapezoidal times lengthened
// until the bezier_corridor QP is feasible, and that QP.
bool BezierCorridorHomeQp(std::uint64_t seed, QpProblem* problem, std::string* error) {
  const std::string where = "bezier_corridor seed=" + std::to_string(seed) + ": ";
  HomeGeneratorOptions options;
  options.seed = seed;
  const HomeGeneratorResult home = GenerateHome(options);
  if (home.status != Status::kSuccess) return *error = where + home.message, false;
  const StartGoalResult query = PickStartGoalAcrossHome(home.home);
  if (query.status != Status::kSuccess) return *error = where + query.message, false;
  const GridMap inflated = InflateObstacles(home.home.map, options.robot_radius_m);
  const SearchResult path = AStarSearch().Search(inflated, query.start_cell, query.goal_cell);
  if (path.status != Status::kSuccess) return *error = where + path.message, false;
  CorridorResult corridor = BoxInflationCorridor().Generate(inflated, path.cells);
  if (corridor.status != Status::kSuccess) return *error = where + corridor.message, false;
  KinematicLimits limits;
  limits.v_max = 0.25;  // the paper's robot
  limits.a_max = 0.25;
  const AllocationResult allocation = TimeAllocatorRegistry().Create("trapezoidal")->Allocate(
      corridor.corridor.Waypoints(query.start, query.goal), limits);
  if (allocation.status != Status::kSuccess) return *error = where + allocation.message, false;
  // ipm decides feasibility (an infeasibility certificate triggers the next retry); admm can
  // stop at its iteration limit on an infeasible QP, which ends the retries too early.
  const IpmSolver ipm;
  CorridorTrajectoryOptimizerOptions optimizer_options;
  optimizer_options.time_scaling_retry.max_tries = 8;
  const CorridorTrajectoryResult result =
      CorridorTrajectoryOptimizer(ipm, QpSettings{}, optimizer_options)
          .Optimize(corridor.corridor, query.start, query.goal, allocation.durations, limits);
  if (result.durations.empty()) return *error = where + result.message, false;
  BezierCorridorFormulation formulation;
  std::string message;
  const BezierCorridorInput input = MakeBezierCorridorInput(
      corridor.corridor, query.start, query.goal, result.durations, limits);
  if (formulation.Build(input, problem, &message) != Status::kSuccess) {
    return *error = where + message, false;
  }
  return true;
}

}  // namespace

const std::vector<std::string>& MarosMeszarosProblemNames() {
  static const std::vector<std::string> names = {"GENHS28", "HS21",   "HS35",   "HS51",
                                                 "HS76",    "QAFIRO", "QPTEST", "TAME"};
  return names;
}

std::string BundledMarosMeszarosDir() { return TRAJLAB_MAROS_DIR; }

bool LoadMarosMeszarosProblem(const std::string& dir, const std::string& name,
                              QpProblem* problem, std::string* error) {
  QpsModel model;
  if (!ReadQpsFile(dir + "/" + name + ".QPS", {}, &model, error)) return false;
  *problem = std::move(model.problem);
  return true;
}

QpProblem MinSnapWithInequalitiesQp(int segments) {
  constexpr int kDegree = 7;
  constexpr int kCoeffs = kDegree + 1;
  Eigen::Matrix2Xd w;
  Eigen::VectorXd T;
  RandomWalk(segments, 7, &w, &T);
  auto index = [](int j, int d, int i) { return (j * 2 + d) * kCoeffs + i; };
  const int n = segments * 2 * kCoeffs;
  std::vector<Eigen::Triplet<double>> p_entries, a_entries;
  std::vector<double> lower, upper;
  int row = 0;
  auto add_row = [&](double lo, double hi) {
    lower.push_back(lo);
    upper.push_back(hi);
    return row++;
  };
  // d^r/dτ^r of τ^i at τ: i!/(i−r)! τ^(i−r).
  auto derivative = [](int i, int r, double tau) {
    if (i < r) return 0.0;
    double factor = 1.0;
    for (int k = 0; k < r; ++k) factor *= i - k;
    return factor * std::pow(tau, i - r);
  };
  for (int j = 0; j < segments; ++j) {
    const Eigen::MatrixXd H = MonomialEnergyHessian(kDegree, 4, T[j]);
    for (int d = 0; d < 2; ++d) {
      for (int a = 0; a < kCoeffs; ++a) {
        for (int b = a; b < kCoeffs; ++b) {
          if (H(a, b) != 0.0) p_entries.emplace_back(index(j, d, a), index(j, d, b), 2.0 * H(a, b));
        }
      }
      const int r0 = add_row(w(d, j), w(d, j));
      a_entries.emplace_back(r0, index(j, d, 0), 1.0);
      const int r1 = add_row(w(d, j + 1), w(d, j + 1));
      for (int i = 0; i < kCoeffs; ++i) a_entries.emplace_back(r1, index(j, d, i), 1.0);
      for (double tau : {0.25, 0.5, 0.75}) {
        const int r = add_row(std::min(w(d, j), w(d, j + 1)) - 0.1,
                              std::max(w(d, j), w(d, j + 1)) + 0.1);
        for (int i = 0; i < kCoeffs; ++i) a_entries.emplace_back(r, index(j, d, i), std::pow(tau, i));
      }
    }
  }
  // Real-time derivative r at a knot, written in units of metres (times T̄^r).
  for (int d = 0; d < 2; ++d) {
    for (int order = 1; order <= 3; ++order) {
      const int start = add_row(0.0, 0.0);
      a_entries.emplace_back(start, index(0, d, order), derivative(order, order, 0.0));
      const int end = add_row(0.0, 0.0);
      for (int i = 0; i < kCoeffs; ++i) {
        a_entries.emplace_back(end, index(segments - 1, d, i), derivative(i, order, 1.0));
      }
      for (int j = 0; j + 1 < segments; ++j) {
        const double shorter = std::min(T[j], T[j + 1]);
        const int r = add_row(0.0, 0.0);
        for (int i = 0; i < kCoeffs; ++i) {
          a_entries.emplace_back(r, index(j, d, i),
                                 derivative(i, order, 1.0) * std::pow(shorter / T[j], order));
        }
        a_entries.emplace_back(r, index(j + 1, d, order),
                               -derivative(order, order, 0.0) * std::pow(shorter / T[j + 1], order));
      }
    }
  }
  QpProblem problem;
  problem.name = "min_snap_ineq h=" + std::to_string(segments);
  problem.P.resize(n, n);
  problem.P.setFromTriplets(p_entries.begin(), p_entries.end());
  problem.q = Eigen::VectorXd::Zero(n);
  problem.A.resize(row, n);
  problem.A.setFromTriplets(a_entries.begin(), a_entries.end());
  problem.l = Eigen::Map<Eigen::VectorXd>(lower.data(), row);
  problem.u = Eigen::Map<Eigen::VectorXd>(upper.data(), row);
  return problem;
}

bool BuildQpBenchProblems(const std::string& maros_dir, std::vector<QpBenchProblem>* problems,
                          std::string* error) {
  problems->clear();
  const std::string dir = maros_dir.empty() ? BundledMarosMeszarosDir() : maros_dir;
  for (const std::string& name : MarosMeszarosProblemNames()) {
    QpBenchProblem p{name, "maros_meszaros", {}};
    if (!LoadMarosMeszarosProblem(dir, name, &p.problem, error)) return false;
    problems->push_back(std::move(p));
  }
  for (int segments : {10, 50, 100}) {
    QpBenchProblem p{"min_snap h=" + std::to_string(segments), "min_snap", {}};
    if (!MinSnapQp(segments, &p.problem, error)) return false;
    problems->push_back(std::move(p));
  }
  for (int segments : {10, 50, 100}) {
    problems->push_back({"min_snap_ineq h=" + std::to_string(segments), "min_snap_ineq",
                         MinSnapWithInequalitiesQp(segments)});
  }
  for (std::uint64_t seed : {1, 2, 3}) {
    QpBenchProblem p{"bezier_corridor seed=" + std::to_string(seed), "bezier_corridor", {}};
    if (!BezierCorridorHomeQp(seed, &p.problem, error)) return false;
    problems->push_back(std::move(p));
  }
  for (QpBenchProblem& p : *problems) p.problem.name = p.name;
  return true;
}

}  // namespace trajlab
