#include "bench/commands/qp_bench_command.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <sstream>

#include "bench/commands/exit_codes.h"
#include "bench/problems/qp_problem_set.h"
#include "solvers/qp/qp_json.h"
#include "solvers/qp/qp_registry.h"

namespace trajlab {

namespace {

// qpbenchmark's shifted geometric mean: exp(mean(ln(t + s))) − s, s = 10 ms; a failure is
// charged the time limit.
constexpr double kShiftMs = 10.0;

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

int RunQpBenchCommand(const QpBenchArgs& args, std::ostream& out, std::ostream& err) {
  if (!(args.eps > 0.0) || !(args.time_limit > 0.0) || args.repeats < 1) {
    err << "qp-bench: --eps and --time-limit must be > 0 and --repeats >= 1\n";
    return kExitBadInput;
  }
  const Registry<QpSolver>& registry = QpSolverRegistry();
  const std::vector<std::string> backends = args.backends.empty() ? registry.Names() : args.backends;
  for (const std::string& name : backends) {
    if (!registry.Contains(name)) {
      err << "qp-bench: unknown backend '" << name << "' (available: " << registry.NameList()
          << ")\n";
      return kExitBadInput;
    }
  }
  std::vector<QpBenchProblem> problems;
  std::string error;
  if (!BuildQpBenchProblems(args.maros_dir, &problems, &error)) {
    err << "qp-bench: " << error << "\n";
    return kExitFailed;
  }
  if (!args.export_dir.empty()) {
    std::error_code made;
    std::filesystem::create_directories(args.export_dir, made);
    if (made) {
      err << "qp-bench: cannot create " << args.export_dir << ": " << made.message() << "\n";
      return kExitBadInput;
    }
    for (const QpBenchProblem& p : problems) {
      std::string file = p.name;
      for (char& c : file) c = (c == ' ' || c == '=') ? '_' : c;
      if (!WriteQpProblemJson(p.problem, args.export_dir + "/" + file + ".json", &error)) {
        err << "qp-bench: " << error << "\n";
        return kExitBadInput;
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
    return kExitBadInput;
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
        "corridor, trapezoidal times lengthened until ipm finds the "
        "QP feasible, v_max = a_max = 0.25).\n\n"
     << "Settings: eps_abs = eps_rel = " << args.eps << ", time limit " << args.time_limit
     << " s, max_iter 100000, every backend with its default options, solved serially. "
        "**Success** = status `success`, i.e. trajlab's own residuals r_p, r_d and duality gap "
        "within the tolerance (docs/qp.md). **Time**: shifted geometric mean of the wall time of "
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
