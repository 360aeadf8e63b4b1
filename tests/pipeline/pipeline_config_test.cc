// Pipeline configs: every kind of config error names the file and line (and the allowed
// values or range), includes and overrides, the stage-combination rules, the generated key
// reference (docs/configs.md must equal it), and every shipped config under configs/.
#include <algorithm>
#include <filesystem>
#include <functional>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "bench/commands/config_command.h"
#include "bench/pipeline/pipeline_config.h"
#include "core/config/config_value.h"
#include "frontends/corridor/box_inflation.h"
#include "solvers/formulation/min_snap_formulation.h"
#include "solvers/qp/admm_solver.h"
#include "solvers/qp/ipm_solver.h"
#include "solvers/qp/kkt_solver.h"
#include "solvers/qp/qp_registry.h"
#include "tests/core/temp_dir.h"
#include "timealloc/refine_allocator.h"

namespace trajlab {
namespace {

// The options of a configured instance of concrete type `Type` (throws for another type).
template <typename Type, typename Interface>
auto OptionsOf(const std::unique_ptr<Interface>& instance) {
  const Type* typed = dynamic_cast<const Type*>(instance.get());
  if (typed == nullptr) throw std::logic_error("the instance is not of the expected type");
  return typed->options();
}

const std::string kSourceDir = TRAJLAB_SOURCE_DIR;

// A complete, valid config (the paper's stages), one key per line so lines are predictable.
const char* const kBase =
    "name: test\n"                     // 1
    "robot:\n"                         // 2
    "  radius: 0.2\n"                  // 3
    "  v_max: 0.25\n"                  // 4
    "  a_max: 0.25\n"                  // 5
    "search:\n"                        // 6
    "  type: astar\n"                  // 7
    "simplify:\n"                      // 8
    "  type: line_of_sight\n"          // 9
    "corridor:\n"                      // 10
    "  type: box_inflation\n"          // 11
    "timealloc:\n"                     // 12
    "  type: trapezoidal\n"            // 13
    "formulation:\n"                   // 14
    "  type: bezier_corridor\n"        // 15
    "qp:\n"                            // 16
    "  type: admm\n";                  // 17

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "<no error>";
}

// Parses kBase with `edits` applied as text replacements of whole lines.
std::string ErrorOfEdited(const std::string& from, const std::string& to) {
  std::string text = kBase;
  const std::size_t at = text.find(from);
  if (at == std::string::npos) return "<edit not found: " + from + ">";
  text.replace(at, from.size(), to);
  return ErrorOf([&] { ReadPipelineConfig(ParseConfigText(text, "cfg.yaml")); });
}

TEST(PipelineConfig, BaseConfigParsesWithDefaults) {
  const PipelineConfig c = ReadPipelineConfig(ParseConfigText(kBase, "cfg.yaml"));
  EXPECT_EQ(c.name, "test");
  EXPECT_EQ(c.search.type, "astar");
  EXPECT_EQ(c.search.options.connectivity, 8);
  const BoxInflationOptions box = OptionsOf<BoxInflationCorridor>(CreateCorridorGenerator(c.corridor));
  EXPECT_EQ(box.max_half_size, 2.0);
  EXPECT_EQ(box.min_overlap, 0.15);
  EXPECT_EQ(c.formulation.type, "bezier_corridor");
  const FormulationTraits traits = CreateFormulation(c.formulation)->traits();
  EXPECT_EQ(traits.degree, 7);
  EXPECT_EQ(traits.derivative_order, 4);
  EXPECT_EQ(traits.continuity_order, 3);
  EXPECT_EQ(c.qp.type, "admm");
  EXPECT_EQ(c.qp.settings.eps_abs, 1e-6);
  EXPECT_EQ(c.map.unknown, UnknownPolicy::kOccupied);
  EXPECT_EQ(c.verification.options.sample_spacing_s, 1e-3);
  EXPECT_EQ(c.robot.limits.j_max, 0.0);
}

TEST(PipelineConfig, UnknownTypeListsTheAllowedOnes) {
  EXPECT_EQ(ErrorOfEdited("  type: astar\n", "  type: bfs\n"),
            "cfg.yaml:7:9: search.type: unknown search type 'bfs'; allowed: astar, dijkstra, "
            "jps, theta_star");
  const std::string qp = ErrorOfEdited("  type: admm\n", "  type: osqp\n");
  EXPECT_EQ(qp, "cfg.yaml:17:9: qp.type: unknown qp type 'osqp'; allowed: " +
                    QpSolverRegistry().NameList());
  EXPECT_NE(ErrorOfEdited("  type: trapezoidal\n", "  type: trapezoid\n")
                .find("cfg.yaml:13:9: timealloc.type: unknown timealloc type 'trapezoid'; "
                      "allowed: uniform, equal, trapezoidal, cosine"),
            std::string::npos);
  EXPECT_EQ(ErrorOfEdited("  type: bezier_corridor\n", "  type: bezier\n"),
            "cfg.yaml:15:9: formulation.type: unknown formulation type 'bezier'; allowed: "
            "min_snap, bezier_corridor");
  EXPECT_EQ(ErrorOfEdited("  type: box_inflation\n", "  type: voronoi\n"),
            "cfg.yaml:11:9: corridor.type: unknown corridor type 'voronoi'; allowed: "
            "box_inflation, none");
}

// robot.limits (issue 15): axis by default (the paper), euclidean with its polygon; an
// unknown value lists the accepted ones, a polygon size out of range states the range.
TEST(PipelineConfig, RobotLimitsShapeAndPolygonSides) {
  const PipelineConfig base = ReadPipelineConfig(ParseConfigText(kBase, "cfg.yaml"));
  EXPECT_EQ(base.robot.limits.norm, LimitNorm::kAxis);
  EXPECT_EQ(base.robot.limits.polygon_sides, 16);
  std::string text = kBase;
  text.replace(text.find("  a_max: 0.25\n"), 14,
               "  a_max: 0.25\n  limits: euclidean\n  limit_polygon_sides: 32\n");
  const PipelineConfig euclidean = ReadPipelineConfig(ParseConfigText(text, "cfg.yaml"));
  EXPECT_EQ(euclidean.robot.limits.norm, LimitNorm::kEuclidean);
  EXPECT_EQ(euclidean.robot.limits.polygon_sides, 32);
  EXPECT_EQ(ErrorOfEdited("  a_max: 0.25\n", "  a_max: 0.25\n  limits: foo\n"),
            "cfg.yaml:6:11: robot.limits: unknown value 'foo'; allowed: axis, euclidean");
  EXPECT_EQ(ErrorOfEdited("  a_max: 0.25\n",
                          "  a_max: 0.25\n  limits: euclidean\n  limit_polygon_sides: 2\n"),
            "cfg.yaml:7:24: robot.limit_polygon_sides: 2 is out of range (allowed: [4, 1024])");
  EXPECT_NE(ErrorOfEdited("  a_max: 0.25\n", "  a_max: 0.25\n  limit_polygon_sides: 2000\n")
                .find("out of range (allowed: [4, 1024])"),
            std::string::npos);
  EXPECT_NE(ErrorOfEdited("  a_max: 0.25\n", "  a_max: 0.25\n  limit_polygon_sides: 8.5\n")
                .find("expected an integer"),
            std::string::npos);
}

TEST(PipelineConfig, UnknownKeyNamesFileLineAndAllowedKeys) {
  EXPECT_EQ(ErrorOfEdited("  type: admm\n", "  type: admm\n  rhoo: 2\n"),
            "cfg.yaml:18:9: unknown key 'rhoo' in qp; allowed: adaptive_rho, "
            "adaptive_rho_interval, adaptive_rho_tolerance, alpha, check_termination, eps_abs, "
            "eps_dual_inf, eps_prim_inf, eps_rel, equality_rho_factor, infinity, max_iter, "
            "polish, polish_delta, polish_refine_iter, rho, rho_max, rho_min, "
            "scaling_iterations, sigma, time_limit, type, variable_scaling, verbose, warm_start");
  // A key of another type is unknown for this one (admm's rho under kkt).
  const std::string kkt = ErrorOfEdited("  type: admm\n", "  type: kkt\n  rho: 0.1\n");
  EXPECT_EQ(kkt.rfind("cfg.yaml:18:8: unknown key 'rho' in qp; allowed: ", 0), 0u) << kkt;
  EXPECT_NE(kkt.find("equilibration_iterations"), std::string::npos) << kkt;
  const std::string text = std::string(kBase) + "verification:\n  sample_spacing: 0.001\n  spacing: 1\n";
  EXPECT_EQ(ErrorOf([&] { ReadPipelineConfig(ParseConfigText(text, "cfg.yaml")); }),
            "cfg.yaml:20:12: unknown key 'spacing' in verification; allowed: boundary_tolerance, "
            "continuity_order, continuity_tolerance, corridor_tolerance, footprint_tolerance, "
            "limit_tolerance, "
            "max_samples, min_clearance, sample_spacing, sampled");
  EXPECT_EQ(ErrorOfEdited("name: test\n", "name: test\nserch: {type: astar}\n"),
            "cfg.yaml:2:8: unknown section 'serch'; allowed: name, plan, map, robot, search, simplify, "
            "corridor, timealloc, formulation, qp, timeopt, verification, metrics");
  // Nested maps are checked too.
  EXPECT_EQ(ErrorOfEdited("  type: bezier_corridor\n",
                          "  type: bezier_corridor\n  time_scaling_retry: {factor: 2, tries: 3}\n"),
            "cfg.yaml:16:42: unknown key 'tries' in formulation.time_scaling_retry; allowed: "
            "factor, implicated_threshold, max_tries, on_primal_failure, scope");
}

TEST(PipelineConfig, WrongTypeAndOutOfRangeSayWhatIsAllowed) {
  EXPECT_EQ(ErrorOfEdited("  v_max: 0.25\n", "  v_max: fast\n"),
            "cfg.yaml:4:10: robot.v_max: expected a number, got 'fast'");
  EXPECT_EQ(ErrorOfEdited("  radius: 0.2\n", "  radius: -0.1\n"),
            "cfg.yaml:3:11: robot.radius: -0.1 is out of range (allowed: >= 0)");
  EXPECT_EQ(ErrorOfEdited("  type: astar\n", "  type: astar\n  connectivity: 16\n"),
            "cfg.yaml:8:17: search.connectivity: 16 is out of range (allowed: [4, 8])");
  EXPECT_EQ(ErrorOfEdited("  type: astar\n", "  type: astar\n  connectivity: 6\n"),
            "cfg.yaml:7:3: search: search connectivity must be 4 or 8, got 6");
  EXPECT_EQ(ErrorOfEdited("  type: admm\n", "  type: admm\n  alpha: 2\n"),
            "cfg.yaml:18:10: qp.alpha: 2 is out of range (allowed: (0, 2))");
  EXPECT_EQ(ErrorOfEdited("  type: admm\n", "  type: admm\n  polish: maybe\n"),
            "cfg.yaml:18:11: qp.polish: expected true or false, got 'maybe'");
  EXPECT_EQ(ErrorOfEdited("  type: bezier_corridor\n", "  type: bezier_corridor\n  degree: 6.5\n"),
            "cfg.yaml:16:11: formulation.degree: expected an integer, got '6.5'");
  EXPECT_EQ(ErrorOfEdited("  type: bezier_corridor\n",
                          "  type: bezier_corridor\n  minimize: crackle\n"),
            "cfg.yaml:16:13: formulation.minimize: unknown value 'crackle'; allowed: snap, jerk, "
            "acceleration");
  // A cross-key rule of the component's Options, reported at the section.
  EXPECT_EQ(ErrorOfEdited("  type: bezier_corridor\n", "  type: bezier_corridor\n  degree: 5\n"),
            "cfg.yaml:15:3: formulation: formulation: degree (n) = 5 is below 2k-1 = 7");
  EXPECT_EQ(ErrorOfEdited("robot:\n  radius: 0.2\n  v_max: 0.25\n  a_max: 0.25\n", "robot: 3\n"),
            "cfg.yaml:2:8: 'robot' must be a map of keys, got '3'");
}

TEST(PipelineConfig, StageTypesAreRequired) {
  EXPECT_EQ(ErrorOfEdited("qp:\n  type: admm\n", "qp:\n  eps_abs: 1.0e-6\n"),
            "cfg.yaml:17:3: qp.type is required; allowed: " + QpSolverRegistry().NameList());
  EXPECT_EQ(ErrorOfEdited("qp:\n  type: admm\n", ""),
            "cfg.yaml:1:1: missing section 'qp' (qp.type is required; allowed: " +
                QpSolverRegistry().NameList() + ")");
  EXPECT_EQ(ErrorOfEdited("simplify:\n  type: line_of_sight\n", ""),
            "cfg.yaml:1:1: missing section 'simplify' (simplify.type is required; allowed: "
            "line_of_sight, none)");
  EXPECT_EQ(ErrorOfEdited("name: test\n", ""),
            "cfg.yaml:1:1: missing key 'name' (names the configuration in reports)");
}

TEST(PipelineConfig, StageCombinationsThatCannotWork) {
  EXPECT_EQ(ErrorOfEdited("  type: box_inflation\n", "  type: none\n"),
            "cfg.yaml:15:9: formulation.type bezier_corridor needs a corridor, but "
            "corridor.type is none; allowed corridor types: box_inflation");
  EXPECT_EQ(ErrorOfEdited("  type: bezier_corridor\n", "  type: min_snap\n"),
            "cfg.yaml:11:9: corridor.type box_inflation: formulation.type min_snap runs through "
            "the waypoints and uses no corridor; set corridor.type: none");
  EXPECT_EQ(ErrorOfEdited("  type: admm\n", "  type: kkt\n"),
            "cfg.yaml:17:9: qp.type kkt solves equality-constrained QPs only, but "
            "bezier_corridor has inequality rows (corridor and limits); use it with "
            "formulation.type min_snap");
  EXPECT_EQ(ErrorOfEdited("  type: bezier_corridor\n", "  type: bezier_corridor\n  limit_jerk: true\n"),
            "cfg.yaml:15:9: formulation.limit_jerk needs robot.j_max > 0 (it is 0: no jerk "
            "limit)");
  // min_snap + no corridor + kkt is fine; its options come through.
  std::string text = kBase;
  text.replace(text.find("  type: box_inflation\n"), 22, "  type: none\n");
  text.replace(text.find("  type: bezier_corridor\n"), 24, "  type: min_snap\n  minimize: jerk\n  degree: 5\n");
  text.replace(text.find("  type: admm\n"), 13, "  type: kkt\n  max_refinement_steps: 7\n");
  const PipelineConfig c = ReadPipelineConfig(ParseConfigText(text, "cfg.yaml"));
  EXPECT_EQ(c.formulation.type, "min_snap");
  const MinSnapOptions min_snap =
      OptionsOf<MinSnapTrajectoryFormulation>(CreateFormulation(c.formulation));
  EXPECT_EQ(min_snap.derivative_order, 3);
  EXPECT_EQ(min_snap.degree, 5);
  EXPECT_EQ(CreateFormulation(c.formulation)->traits().continuity_order, 4);  // 2k − 2
  EXPECT_EQ(OptionsOf<KktSolver>(CreateQpSolver(c.qp)).max_refinement_steps, 7);

  // So do those of ipm and ceres, and an out-of-range one names its range.
  std::string ipm = kBase;
  ipm.replace(ipm.find("  type: admm\n"), 13, "  type: ipm\n  stall_iterations: 12\n");
  EXPECT_EQ(
      OptionsOf<IpmSolver>(CreateQpSolver(ReadPipelineConfig(ParseConfigText(ipm, "cfg.yaml")).qp))
          .stall_iterations,
      12);
  std::string ceres = kBase;
  ceres.replace(ceres.find("  type: admm\n"), 13, "  type: ceres\n  max_outer_iterations: 900\n");
  EXPECT_EQ(ErrorOf([&] { ReadPipelineConfig(ParseConfigText(ceres, "cfg.yaml")); }),
            "<no error>");
  ceres.replace(ceres.find("900"), 3, "0");
  EXPECT_NE(ErrorOf([&] { ReadPipelineConfig(ParseConfigText(ceres, "cfg.yaml")); })
                .find("max_outer_iterations"),
            std::string::npos);
}

TEST(PipelineConfig, IncludeAndOverride) {
  TempDir dir;
  dir.Write("base.yaml", kBase);
  dir.Write("sub/ablation.yaml",
            "include: ../base.yaml\n"
            "name: ablation\n"
            "qp: {eps_abs: 1.0e-4, rho: 0.5}\n"
            "timealloc: {type: refine, initial: uniform, max_evaluations: 9}\n");
  const PipelineConfig c = LoadPipelineConfig(dir.Path("sub/ablation.yaml"));
  EXPECT_EQ(c.name, "ablation");
  EXPECT_EQ(c.qp.type, "admm");  // from base.yaml
  EXPECT_EQ(c.qp.settings.eps_abs, 1e-4);
  EXPECT_EQ(c.qp.settings.eps_rel, 1e-6);
  EXPECT_EQ(OptionsOf<AdmmSolver>(CreateQpSolver(c.qp)).rho, 0.5);
  EXPECT_EQ(c.timealloc.type, "refine");
  const RefineAllocatorOptions refine = OptionsOf<RefineAllocator>(CreateTimeAllocator(c.timealloc));
  EXPECT_EQ(refine.initial, "uniform");
  EXPECT_EQ(refine.max_evaluations, 9);
  EXPECT_EQ(c.robot.limits.v_max, 0.25);
  EXPECT_EQ(c.source, dir.Path("sub/ablation.yaml"));

  // Errors name the file the offending line is in: the including file ...
  dir.Write("bad_top.yaml", "include: base.yaml\nname: x\nqp: {polish: sometimes}\n");
  EXPECT_EQ(ErrorOf([&] { LoadPipelineConfig(dir.Path("bad_top.yaml")); }),
            dir.Path("bad_top.yaml") + ":3:14: qp.polish: expected true or false, got "
                                       "'sometimes'");
  // ... or the included one.
  std::string broken = kBase;
  broken.replace(broken.find("  v_max: 0.25\n"), 14, "  v_max: 0\n");
  dir.Write("broken_base.yaml", broken);
  dir.Write("top.yaml", "include: broken_base.yaml\nname: top\n");
  EXPECT_EQ(ErrorOf([&] { LoadPipelineConfig(dir.Path("top.yaml")); }),
            dir.Path("broken_base.yaml") + ":4:10: robot.v_max: 0 is out of range (allowed: > 0)");
  // A type change replaces the section: admm's rho does not leak into kkt (and kkt with
  // bezier_corridor is then rejected for a reason that names kkt, not rho).
  dir.Write("kkt.yaml", "include: sub/ablation.yaml\nname: k\nqp: {type: kkt}\n");
  EXPECT_NE(ErrorOf([&] { LoadPipelineConfig(dir.Path("kkt.yaml")); })
                .find("qp.type kkt solves equality-constrained QPs only"),
            std::string::npos);
}

// Splits a schema label "qp[admm]" / "formulation[bezier_corridor].time_scaling_retry" into
// section, type and nested map.
struct Label {
  std::string section, type, nested;
};
Label ParseLabel(const std::string& label) {
  Label l;
  const std::size_t open = label.find('[');
  if (open == std::string::npos) {
    l.section = label;
    return l;
  }
  const std::size_t close = label.find(']');
  l.section = label.substr(0, open);
  l.type = label.substr(open + 1, close - open - 1);
  if (close + 1 < label.size()) l.nested = label.substr(close + 2);
  return l;
}

TEST(PipelineConfigSchema, DocumentsEveryTypeAndAcceptsEveryDocumentedKey) {
  const ConfigSchema schema = PipelineConfigSchema();
  std::set<std::string> labels;
  for (const ConfigKeyDoc& doc : schema.keys()) {
    labels.insert(doc.section);
    EXPECT_FALSE(doc.description.empty()) << doc.section << "." << doc.key;
    // A '|' would break the Markdown table of docs/configs.md.
    for (const std::string* text : {&doc.description, &doc.default_text, &doc.range, &doc.unit}) {
      EXPECT_EQ(text->find('|'), std::string::npos) << doc.section << "." << doc.key;
    }
  }
  for (const char* label : {"(top level)", "map", "robot", "search", "simplify", "corridor",
                            "corridor[box_inflation]", "timealloc", "timealloc[refine]",
                            "formulation", "formulation[bezier_corridor]",
                            "formulation[bezier_corridor].time_scaling_retry", "qp", "qp[admm]",
                            "qp[kkt]", "qp[ipm]", "qp[ceres]", "verification", "metrics"}) {
    EXPECT_EQ(labels.count(label), 1u) << label;
  }
  // Every registered type is listed as allowed.
  const std::string markdown = PipelineConfigMarkdown();
  for (const std::string& type : QpSolverRegistry().Names()) {
    EXPECT_NE(markdown.find(type), std::string::npos) << type;
  }

  // Independent check that the documentation matches the parser: setting any documented
  // key to its documented default is accepted (on a base config of the key's type).
  int checked = 0;
  for (const ConfigKeyDoc& doc : schema.keys()) {
    if (doc.section == "(top level)" || doc.key == "type" || doc.type == "map") continue;
    const Label l = ParseLabel(doc.section);
    ConfigValue root = ParseConfigText(kBase, "base.yaml");
    const ConfigLocation here{"doc.yaml", 1, 1};
    if (l.section == "qp" && l.type == "kkt") {  // kkt needs an equality-only formulation
      root.SetPath("corridor.type", ConfigValue::Scalar("none", here));
      root.SetPath("formulation.type", ConfigValue::Scalar("min_snap", here));
    }
    if (!l.type.empty()) root.SetPath(l.section + ".type", ConfigValue::Scalar(l.type, here));
    const std::string path =
        l.section + "." + (l.nested.empty() ? "" : l.nested + ".") + doc.key;
    root.SetPath(path, ConfigValue::Scalar(doc.default_text, here));
    EXPECT_EQ(ErrorOf([&] { ReadPipelineConfig(root); }), "<no error>") << path;
    ++checked;
  }
  EXPECT_GT(checked, 60);
}

// docs/configs.md holds the generated reference between its markers: regenerate it with
// `trajlab config-schema --update docs/configs.md` when this fails.
TEST(PipelineConfigSchema, DocsConfigsMdIsUpToDate) {
  const std::string path = kSourceDir + "/docs/configs.md";
  const std::string document = ReadBytes(path);
  std::string block;
  ASSERT_TRUE(ExtractGeneratedBlock(document, &block)) << path << " lacks the markers";
  EXPECT_EQ(block, PipelineConfigMarkdown())
      << path << " is out of date: run trajlab config-schema --update docs/configs.md";
}

TEST(ConfigSchemaCommand, PrintsChecksAndUpdates) {
  TempDir dir;
  const std::string stale = dir.Write(
      "doc.md", std::string("# intro\n") + kConfigSchemaBeginMarker + "\nold\n" +
                    kConfigSchemaEndMarker + "\ntail\n");
  std::ostringstream out, err;
  EXPECT_EQ(RunConfigSchemaCommand({}, out, err), 0);
  EXPECT_EQ(out.str(), PipelineConfigMarkdown());
  ConfigSchemaArgs check;
  check.check_path = stale;
  EXPECT_EQ(RunConfigSchemaCommand(check, out, err), 1);
  ConfigSchemaArgs update;
  update.update_path = stale;
  EXPECT_EQ(RunConfigSchemaCommand(update, out, err), 0) << err.str();
  EXPECT_EQ(RunConfigSchemaCommand(check, out, err), 0) << err.str();
  const std::string updated = ReadBytes(stale);
  EXPECT_EQ(updated.rfind("# intro\n", 0), 0u);
  EXPECT_NE(updated.find("\ntail\n"), std::string::npos);
  std::string block;
  ASSERT_TRUE(ExtractGeneratedBlock(updated, &block));
  EXPECT_EQ(block, PipelineConfigMarkdown());
  ConfigSchemaArgs missing;
  missing.update_path = dir.Write("plain.md", "no markers\n");
  EXPECT_EQ(RunConfigSchemaCommand(missing, out, err), 2);
  ConfigSchemaArgs both = check;
  both.update_path = stale;
  EXPECT_EQ(RunConfigSchemaCommand(both, out, err), 2);
}

// Every pipeline config shipped under configs/ (suites and the reproduction's environment
// files excepted: they are not pipeline configs) loads and validates; names are unique. A config naming a QP backend that is not
// registered yet is skipped with the backend's name.
TEST(ShippedConfigs, AllValidate) {
  std::vector<std::string> files;
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(kSourceDir + "/configs")) {
    const std::string path = entry.path().string();
    if (entry.is_regular_file() && entry.path().extension() == ".yaml" &&
        path.find("/configs/suites/") == std::string::npos) {
      files.push_back(path);
    }
  }
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 8u);
  std::set<std::string> names;
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    const ConfigValue tree = LoadConfigFile(file);
    // The reproduction's own files (configs/paper/reproduction.yaml and its environments)
    // are read by bench/reproduce/reproduction_config and checked by reproduce_test.
    if (tree.Find("environments") || tree.Find("home")) continue;
    PipelineConfig config;
    EXPECT_EQ(ErrorOf([&] { config = ReadPipelineConfig(tree); }), "<no error>");
    EXPECT_TRUE(names.insert(config.name).second) << "duplicate name " << config.name;
  }
  const PipelineConfig paper = LoadPipelineConfig(kSourceDir + "/configs/paper.yaml");
  EXPECT_EQ(paper.search.type, "astar");
  EXPECT_EQ(paper.corridor.type, "box_inflation");
  EXPECT_EQ(paper.timealloc.type, "trapezoidal");
  EXPECT_EQ(paper.formulation.type, "bezier_corridor");
  const FormulationTraits traits = CreateFormulation(paper.formulation)->traits();
  EXPECT_EQ(traits.degree, 7);
  EXPECT_EQ(traits.derivative_order, 4);
  EXPECT_EQ(traits.continuity_order, 3);
  EXPECT_EQ(paper.qp.type, "ipm");
  EXPECT_EQ(paper.qp.settings.eps_abs, 1e-8);
  EXPECT_EQ(paper.timeopt.type, "min_scale");
  EXPECT_EQ(paper.robot.limits.v_max, 0.25);
  EXPECT_EQ(paper.robot.limits.a_max, 0.25);
  EXPECT_EQ(paper.robot.limits.norm, LimitNorm::kAxis);  // eq. 8 as in the paper
  EXPECT_EQ(paper.map.unknown, UnknownPolicy::kOccupied);
  // The recommended planner: min_time durations under Euclidean limits (GCOPTER's setting).
  const PipelineConfig fast = LoadPipelineConfig(kSourceDir + "/configs/fast.yaml");
  EXPECT_EQ(fast.robot.limits.norm, LimitNorm::kEuclidean);
  EXPECT_EQ(fast.timeopt.type, "min_time");
  const PipelineConfig ablation =
      LoadPipelineConfig(kSourceDir + "/configs/ablations/limits_euclidean.yaml");
  EXPECT_EQ(ablation.robot.limits.norm, LimitNorm::kEuclidean);
  EXPECT_EQ(ablation.qp.type, paper.qp.type);
  EXPECT_EQ(ablation.timeopt.type, paper.timeopt.type);
}

}  // namespace
}  // namespace trajlab
