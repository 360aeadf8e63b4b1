#include "bench/commands/reproduce_command.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include <sys/wait.h>

#include "bench/commands/exit_codes.h"
#include "bench/pipeline/plan_report.h"
#include "bench/reproduce/figure_data.h"
#include "bench/reproduce/paper_reproduction.h"
#include "bench/reproduce/reproduction_config.h"
#include "core/config/config_value.h"

#ifndef TRAJLAB_SOURCE_DIR
#define TRAJLAB_SOURCE_DIR ""
#endif

namespace trajlab {
namespace {

namespace fs = std::filesystem;

constexpr const char* kConfigPath = "configs/paper/reproduction.yaml";
constexpr const char* kPlotScriptPath = "bench/reproduce/plot_paper_figures.py";

// Single-quoted for /bin/sh: ' becomes '\''.
std::string ShellQuote(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

int RunShell(const std::string& command) {
  const int status = std::system(command.c_str());
  if (status == -1) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Draws the figures; returns the exit code contribution (0, or kExitFailed if the script ran
// and failed).
int Plot(const ReproduceArgs& args, std::ostream& out, std::ostream& err) {
  const std::string install =
      "install it with: sudo apt-get install python3-matplotlib python3-numpy "
      "(or scripts/install-deps.sh)";
  const std::string script = args.plot_script.empty() ? FindSourceFile(kPlotScriptPath)
                                                      : args.plot_script;
  if (script.empty() || !fs::exists(script)) {
    err << "reproduce: plotting script " << (script.empty() ? kPlotScriptPath : script)
        << " not found (pass --plot-script); data and claims are written, figures are not\n";
    return kExitFailed;
  }
  if (RunShell(ShellQuote(args.python) + " -c 'import matplotlib, numpy' >/dev/null 2>&1") != 0) {
    out << "reproduce: no figures: " << args.python
        << " cannot import matplotlib and numpy; " << install
        << ", then run this command again (data and claims are written)\n";
    return kExitSuccess;
  }
  const std::string figures =
      args.figures_dir.empty() ? (fs::path(args.out_dir) / "figures").string() : args.figures_dir;
  const std::string command = ShellQuote(args.python) + " " + ShellQuote(script) + " " +
                              ShellQuote(args.out_dir) + " --figures " + ShellQuote(figures) +
                              " --formats " + ShellQuote(args.formats);
  std::fflush(stdout);
  const int code = RunShell(command);
  if (code != 0) {
    err << "reproduce: the plotting script failed (exit " << code << "): " << command << "\n";
    return kExitFailed;
  }
  out << "figures: " << figures << "\n";
  return kExitSuccess;
}

}  // namespace

std::string FindSourceFile(const std::string& relative) {
  std::vector<fs::path> roots;
  const std::string configured = TRAJLAB_SOURCE_DIR;
  if (!configured.empty()) roots.emplace_back(configured);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    fs::path dir = exe.parent_path();
    for (int up = 0; up < 4 && !dir.empty(); ++up, dir = dir.parent_path()) roots.push_back(dir);
    roots.push_back(exe.parent_path().parent_path() / "share" / "trajlab");
  }
  for (const fs::path& root : roots) {
    const fs::path candidate = root / relative;
    if (fs::is_regular_file(candidate, ec)) return candidate.string();
  }
  return "";
}

int RunReproduceCommand(const ReproduceArgs& args, std::ostream& out, std::ostream& err) {
  if (args.what != "paper") {
    err << "reproduce: unknown target '" << args.what << "'; available: paper\n";
    return kExitBadInput;
  }
  if (args.out_dir.empty()) {
    err << "reproduce: --out must name a directory\n";
    return kExitBadInput;
  }
  const std::string config_path = args.config.empty() ? FindSourceFile(kConfigPath) : args.config;
  if (config_path.empty()) {
    err << "reproduce: " << kConfigPath
        << " not found next to this build or its source tree; pass --config FILE\n";
    return kExitBadInput;
  }
  ReproductionConfig config;
  try {
    config = LoadReproductionConfig(config_path);
  } catch (const ConfigError& e) {
    err << "reproduce: config error: " << e.what() << "\n";
    return kExitBadInput;
  }
  out << "reproduce paper: " << config_path << " (" << config.environments.size()
      << " environments; planner '" << config.planner.name << "', variants '"
      << config.uniform.name << "' and '" << config.min_snap.name << "')\n";
  const PaperReproduction reproduction = RunPaperReproduction(config);
  for (const EnvironmentRun& run : reproduction.runs) {
    out << "  " << run.config.name << ": ";
    if (run.generated.status != Status::kSuccess || run.query.status != Status::kSuccess) {
      out << run.message << "\n";
      continue;
    }
    out << run.generated.home.obstacles.size() << " obstacles, seed " << run.config.home.seed
        << ", start (" << run.query.start.x() << ", " << run.query.start.y() << "), goal ("
        << run.query.goal.x() << ", " << run.query.goal.y() << ")\n"
        << "    bezier:   " << BriefReport(run.planner) << "\n"
        << "    uniform:  " << BriefReport(run.uniform) << "\n"
        << "    min_snap: " << BriefReport(run.min_snap) << "\n";
  }
  std::vector<std::string> written;
  std::string message;
  if (!WriteReproductionData(reproduction, args.out_dir, &written, &message)) {
    err << "reproduce: " << message << "\n";
    return kExitBadInput;
  }
  out << "\n" << ClaimsMarkdown(reproduction) << "\n";
  out << "data: " << written.size() << " files under " << args.out_dir << " (claims.md, "
      << "claims.json, manifest.json, data/<environment>/...); runs took " << reproduction.time_s
      << " s\n";
  int code = kExitSuccess;
  if (reproduction.status != Status::kSuccess) {
    err << "reproduce: " << reproduction.message << "\n";
    code = kExitFailed;
  }
  if (!args.no_plots && Plot(args, out, err) != kExitSuccess) code = kExitFailed;
  if (args.strict && !reproduction.AllClaimsPass()) {
    err << "reproduce: --strict: some claims fail (see claims.md)\n";
    code = kExitFailed;
  }
  return code;
}

}  // namespace trajlab
