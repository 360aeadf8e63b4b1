#include "bench/commands/qp_bench_command.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <sstream>

#include "core/home_generator.h"
#include "core/inflation.h"
#include "core/polynomial_trajectory.h"
#include "core/stopwatch.h"
#include "frontends/corridor/box_inflation.h"
#include "frontends/search/astar.h"
#include "solvers/formulation/bezier_corridor.h"
#include "solvers/formulation/corridor_trajectory_optimizer.h"
#include "solvers/formulation/min_snap.h"
#include "solvers/qp/admm_solver.h"
#include "solvers/qp/qp_json.h"
#include "solvers/qp/qp_registry.h"
#include "solvers/qp/qps_reader.h"
#include "timealloc/time_allocator_registry.h"

#ifndef TRAJLAB_MAROS_DIR
#define TRAJLAB_MAROS_DIR "tests/data/maros_meszaros"
#endif

namespace trajlab {

namespace {

// qpbenchmark's shifted geometric mean: exp(mean(ln(t + s))) − s, s = 10 ms; a failure is
// charged the time limit.
constexpr double kShiftMs = 10.0;

const char* const kMarosProblems[] = {"GENHS28", "HS21", "HS35", "HS51",
                                      "HS76",    "QAFIRO", "QPTEST", "TAME"};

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
  const AdmmSolver admm;
  CorridorTrajectoryOptimizerOptions optimizer_options;
  optimizer_options.time_scaling_retry.max_tries = 8;
  const CorridorTrajectoryResult result =
      CorridorTrajectoryOptimizer(admm, QpSettings{}, optimizer_options)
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

std::string Scientific(double value, int digits = 2) {
  if (!std::isfinite(value)) return value > 0 ? "inf" : (value < 0 ? "-inf" : "nan");
  std::ostringstream os;
  os << std::scientific << std::setprecision(digits) << value;
  return os.str();
}

std::string Fixed(double value, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << value;
  return os.str();
}

std::string CsvQuote(const std::string& text) {
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return quoted + "\"";
}

std::string LoadAverage() {
  std::ifstream file("/proc/loadavg");
  std::string one;
  return file >> one ? one : "unknown";
}

struct Outcome {
  Status status = Status::kSolverError;
  std::string message;
  double time_ms = 0.0;
  int iterations = 0;
  double objective = 0.0;
  QpResiduals residuals;
  bool success() const { return status == Status::kSuccess; }
};

struct Summary {
  std::string backend;
  int solved = 0;
  int unsupported = 0;
  double shifted_gm_ms = 0.0;
  double max_primal = 0.0;  // over the solved problems
  double max_dual = 0.0;
};

}  // namespace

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
  const std::string dir = maros_dir.empty() ? std::string(TRAJLAB_MAROS_DIR) : maros_dir;
  for (const char* name : kMarosProblems) {
    QpsModel model;
    if (!ReadQpsFile(dir + "/" + name + ".QPS", {}, &model, error)) return false;
    problems->push_back({name, "maros_meszaros", model.problem});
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

int RunQpBenchCommand(const QpBenchArgs& args, std::ostream& out, std::ostream& err) {
  if (!(args.eps > 0.0) || !(args.time_limit > 0.0) || args.repeats < 1) {
    err << "qp-bench: --eps and --time-limit must be > 0 and --repeats >= 1\n";
    return 2;
  }
  const Registry<QpSolver>& registry = QpSolverRegistry();
  const std::vector<std::string> backends = args.backends.empty() ? registry.Names() : args.backends;
  for (const std::string& name : backends) {
    if (!registry.Contains(name)) {
      err << "qp-bench: unknown backend '" << name << "' (available: " << registry.NameList()
          << ")\n";
      return 2;
    }
  }
  std::vector<QpBenchProblem> problems;
  std::string error;
  if (!BuildQpBenchProblems(args.maros_dir, &problems, &error)) {
    err << "qp-bench: " << error << "\n";
    return 1;
  }
  if (!args.export_dir.empty()) {
    std::error_code made;
    std::filesystem::create_directories(args.export_dir, made);
    if (made) {
      err << "qp-bench: cannot create " << args.export_dir << ": " << made.message() << "\n";
      return 2;
    }
    for (const QpBenchProblem& p : problems) {
      std::string file = p.name;
      for (char& c : file) c = (c == ' ' || c == '=') ? '_' : c;
      if (!WriteQpProblemJson(p.problem, args.export_dir + "/" + file + ".json", &error)) {
        err << "qp-bench: " << error << "\n";
        return 2;
      }
    }
  }
  const std::string load_before = LoadAverage();

  QpSettings settings;
  settings.eps_abs = settings.eps_rel = args.eps;
  settings.time_limit = args.time_limit;
  settings.max_iter = 100000;
  // outcomes[b][p], serial: ipopt is not thread-safe, and timings must not compete.
  std::vector<std::vector<Outcome>> outcomes(backends.size());
  for (std::size_t b = 0; b < backends.size(); ++b) {
    const std::unique_ptr<QpSolver> solver = registry.Create(backends[b]);
    for (const QpBenchProblem& p : problems) {
      Outcome best;
      for (int r = 0; r < args.repeats; ++r) {
        const QpSolution s = solver->Solve(p.problem, settings);
        Outcome o;
        o.status = s.status;
        o.message = s.message;
        o.time_ms = s.solve_time_s * 1e3;
        o.iterations = s.iterations;
        o.objective = s.objective;
        o.residuals = s.residuals;
        if (r == 0 || o.time_ms < best.time_ms) best = o;
      }
      out << backends[b] << "  " << std::left << std::setw(24) << p.name << std::right << " "
          << std::setw(16) << ToString(best.status) << " " << Fixed(best.time_ms, 3) << " ms\n";
      outcomes[b].push_back(best);
    }
  }

  std::vector<Summary> summaries;
  for (std::size_t b = 0; b < backends.size(); ++b) {
    Summary s;
    s.backend = backends[b];
    double log_sum = 0.0;
    for (const Outcome& o : outcomes[b]) {
      if (o.status == Status::kUnsupported) ++s.unsupported;
      const double t = o.success() ? o.time_ms : args.time_limit * 1e3;
      log_sum += std::log(t + kShiftMs);
      if (!o.success()) continue;
      ++s.solved;
      s.max_primal = std::max(s.max_primal, o.residuals.primal);
      s.max_dual = std::max(s.max_dual, o.residuals.dual);
    }
    s.shifted_gm_ms = std::exp(log_sum / problems.size()) - kShiftMs;
    summaries.push_back(s);
  }
  double best_time = INFINITY, best_primal = INFINITY, best_dual = INFINITY;
  for (const Summary& s : summaries) {
    best_time = std::min(best_time, s.shifted_gm_ms);
    if (s.solved == 0) continue;
    // A residual of exactly 0 would make every other ratio infinite: floor at 1e-16.
    best_primal = std::min(best_primal, std::max(s.max_primal, 1e-16));
    best_dual = std::min(best_dual, std::max(s.max_dual, 1e-16));
  }

  std::ofstream csv(args.out + ".csv");
  std::ofstream md(args.out + ".md");
  if (!csv || !md) {
    err << "qp-bench: cannot write " << args.out << ".csv / .md\n";
    return 2;
  }
  csv << "problem,family,n,m,backend,status,success,time_ms,iterations,objective,r_p,r_d,gap,"
         "message\n";
  for (std::size_t b = 0; b < backends.size(); ++b) {
    for (std::size_t p = 0; p < problems.size(); ++p) {
      const Outcome& o = outcomes[b][p];
      csv << CsvQuote(problems[p].name) << "," << problems[p].family << ","
          << problems[p].problem.num_variables() << "," << problems[p].problem.num_constraints()
          << "," << backends[b] << "," << ToString(o.status) << "," << (o.success() ? 1 : 0)
          << "," << Fixed(o.time_ms, 4) << "," << o.iterations << ","
          << std::setprecision(12) << o.objective << "," << Scientific(o.residuals.primal, 3)
          << "," << Scientific(o.residuals.dual, 3) << "," << Scientific(o.residuals.gap, 3)
          << "," << CsvQuote(o.message) << "\n";
    }
  }

  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  md << "# QP backends benchmark\n\n"
     << "Generated by `trajlab qp-bench --out " << args.out << " --eps " << args.eps
     << " --time-limit " << args.time_limit << " --repeats " << args.repeats
     << "` (regenerate with that command from the repository root; `--backends a,b` selects "
        "backends, `--repeats N` keeps the fastest of N solves). "
     << date << ", load average " << load_before << " before / " << LoadAverage()
     << " after the run (2 cores; timings under load are inflated).\n\n"
     << "Problems (" << problems.size() << ", generated deterministically at run time, "
     << "`--export DIR` writes them as JSON, docs/qp_format.md): the 8 bundled Maros–Mészáros "
        "problems; `min_snap` (equality-only, formulation min_snap, 2-D, degree 7) and "
        "`min_snap_ineq` (the same in monomials with box rows on p(1/4), p(1/2), p(3/4) of "
        "every segment) through a seeded random walk of 10/50/100 segments; "
        "`bezier_corridor` QPs of three generated homes (seeds 1–3: A* path, box_inflation "
        "corridor, trapezoidal times lengthened until admm finds the "
        "QP feasible, v_max = a_max = 0.25).\n\n"
     << "Settings: eps_abs = eps_rel = " << args.eps << ", time limit " << args.time_limit
     << " s, max_iter 100000, every backend with its default options, solved serially. "
        "**Success** = status `success`, i.e. trajlab's own residuals r_p, r_d within the "
        "tolerance (docs/qp.md). **Time**: shifted geometric mean of the wall time of "
        "`QpSolver::Solve` (validation, setup, solve, residuals), shift "
     << kShiftMs << " ms, unit ms, a failure charged the time limit; relative = divided by "
        "the best backend's. An `unsupported` problem is a failure too (as in qpbenchmark), "
        "so `kkt`, equality-only by design, ranks last on time although it is fast on the "
        "problems it accepts (see the per-problem table). **Residuals**: the largest r_p and r_d over the problems the "
        "backend solved, relative to the smallest such maximum (floored at 1e-16).\n\n";
  md << "| backend | success rate | unsupported | shifted GM time (ms) | time rel. | max r_p | "
        "r_p rel. | max r_d | r_d rel. |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const Summary& s : summaries) {
    md << "| " << s.backend << " | " << Fixed(100.0 * s.solved / problems.size(), 1) << " % ("
       << s.solved << "/" << problems.size() << ") | " << s.unsupported << " | "
       << Fixed(s.shifted_gm_ms, 3) << " | " << Fixed(s.shifted_gm_ms / best_time, 2) << " | ";
    if (s.solved == 0) {
      md << "— | — | — | — |\n";
      continue;
    }
    md << Scientific(s.max_primal) << " | "
       << Scientific(std::max(s.max_primal, 1e-16) / best_primal, 1) << " | "
       << Scientific(s.max_dual) << " | "
       << Scientific(std::max(s.max_dual, 1e-16) / best_dual, 1) << " |\n";
  }
  md << "\n## Per problem\n\nStatus and wall time (ms) of each solve; the CSV ("
     << args.out << ".csv) adds iterations, objective, r_p, r_d, gap and the message.\n\n"
     << "| problem | n | m |";
  for (const std::string& b : backends) md << " " << b << " |";
  md << "\n|---|---|---|";
  for (std::size_t b = 0; b < backends.size(); ++b) md << "---|";
  md << "\n";
  for (std::size_t p = 0; p < problems.size(); ++p) {
    md << "| " << problems[p].name << " | " << problems[p].problem.num_variables() << " | "
       << problems[p].problem.num_constraints() << " |";
    for (std::size_t b = 0; b < backends.size(); ++b) {
      const Outcome& o = outcomes[b][p];
      md << " " << (o.success() ? "ok" : ToString(o.status));
      if (o.status != Status::kUnsupported) md << " " << Fixed(o.time_ms, 3);
      md << " |";
    }
    md << "\n";
  }
  out << "wrote " << args.out << ".md and " << args.out << ".csv\n";
  return 0;
}

}  // namespace trajlab
