// The one place where a config section becomes a stage's options, and a stage's options
// become a stage instance. Every key is read through a ConfigReader with its default (taken
// from the component's own Options struct, so code and docs share one default), unit, range
// and description; `type` values are checked against the stage's registry (no silent default:
// every stage's type is required). Reading the same sections with a ConfigSchema attached
// documents every key of every type (docs/configs.md is generated from it).
//
// Sections and their type-specific keys (schema labels): search, simplify, corridor
// (+ corridor[box_inflation]), timealloc (+ timealloc[refine]), formulation
// (+ formulation[min_snap], formulation[bezier_corridor] and its time_scaling_retry map),
// qp (+ qp[admm], qp[kkt], qp[ipm], qp[ceres]; other backends run with their registry defaults), robot, map,
// verification, metrics.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/config/config_reader.h"
#include "core/grid_map.h"
#include "core/kinematic_limits.h"
#include "core/overshoot.h"
#include "core/trajectory_verification.h"
#include "core/turn_metrics.h"
#include "frontends/corridor/box_inflation.h"
#include "frontends/corridor/corridor_generator.h"
#include "frontends/search/path_search.h"
#include "frontends/search/path_simplifier.h"
#include "solvers/formulation/corridor_trajectory_optimizer.h"
#include "solvers/formulation/min_snap.h"
#include "solvers/qp/admm_solver.h"
#include "solvers/qp/ceres_solver.h"
#include "solvers/qp/ipm_solver.h"
#include "solvers/qp/kkt_solver.h"
#include "solvers/qp/qp_solver.h"
#include "timealloc/refine_allocator.h"
#include "timealloc/time_allocator.h"

namespace trajlab {

// `map`: how the map is resolved before planning.
struct MapStageConfig {
  UnknownPolicy unknown = UnknownPolicy::kOccupied;  // unknown cells: occupied (default) or free
};

// `robot`: a disc robot and its per-axis limits (paper §3: v_max = a_max = 0.25).
struct RobotConfig {
  double radius = 0.2;  // m, ≥ 0: the map is inflated by this before search and corridor
  KinematicLimits limits = [] {
    KinematicLimits l;
    l.v_max = 0.25;  // m/s
    l.a_max = 0.25;  // m/s²
    l.j_max = 0.0;   // m/s³, 0 = no jerk limit
    return l;
  }();
};

struct SearchStageConfig {
  std::string type;  // PathSearchRegistry name
  SearchOptions options;
};

struct SimplifyStageConfig {
  std::string type;  // PathSimplifierRegistry name
  SimplifierOptions options;
};

// The corridor type "none" means: no corridor stage (min_snap through waypoints).
inline constexpr const char* kNoCorridor = "none";

struct CorridorStageConfig {
  std::string type;  // CorridorGeneratorRegistry name, or "none"
  BoxInflationOptions box_inflation;

  bool enabled() const { return type != kNoCorridor; }
};

struct TimeAllocStageConfig {
  std::string type;      // TimeAllocatorRegistry name
  double factor = 1.0;   // the allocator plans with factor·limits
  RefineAllocatorOptions refine;  // used when type == "refine" (its factor is `factor`)
};

enum class FormulationType { kMinSnap, kBezierCorridor };
const char* ToString(FormulationType type);  // "min_snap", "bezier_corridor"
std::vector<std::string> FormulationNames();

struct FormulationStageConfig {
  FormulationType type = FormulationType::kBezierCorridor;
  // Shared by both: degree n and the minimised derivative k (minimize: snap 4, jerk 3,
  // acceleration 2) are copied into both option structs below.
  MinSnapOptions min_snap;
  CorridorTrajectoryOptimizerOptions bezier;

  int degree() const;
  int derivative_order() const;
  // Derivatives 0..this are continuous by construction (bezier: continuity; min_snap: 2k−2).
  int continuity_order() const;
  // Derivatives 0..this are fixed at start and goal (bezier: boundary_order; min_snap: k−1).
  int boundary_order() const;
};

struct QpStageConfig {
  std::string type;  // QpSolverRegistry name
  QpSettings settings;
  AdmmOptions admm;      // used when type == "admm"
  KktSolverOptions kkt;  // used when type == "kkt"
  IpmOptions ipm;        // used when type == "ipm"
  CeresOptions ceres;    // used when type == "ceres"
};

// `verification`: how the final trajectory is checked and what counts as passing.
struct VerificationStageConfig {
  TrajectoryVerificationOptions options;  // sample spacing, sampled on/off, continuity order
  VerificationTolerances tolerances;
  // Cap on the samples of any sampled check or metric (verification, smooth turns): for a
  // very long trajectory (absurd limits) the spacing is raised to duration / max_samples
  // and the verification record says so, instead of sampling for hours.
  int max_samples = 2000000;
};

// `metrics`: parameters of the paper's smoothness figures and the overshoot.
struct MetricsConfig {
  TurnOptions turns;
  OvershootOptions overshoot;
};

// Section readers. Each reads every key of its section (and of the chosen type), validates
// the resulting Options and calls Finish(); errors are ConfigError with file:line. A null
// `section` means the section is absent (defaults; a required `type` is then an error).
MapStageConfig ReadMapSection(const ConfigValue* section, ConfigSchema* schema = nullptr);
RobotConfig ReadRobotSection(const ConfigValue* section, ConfigSchema* schema = nullptr);
SearchStageConfig ReadSearchSection(const ConfigValue* section, ConfigSchema* schema = nullptr);
SimplifyStageConfig ReadSimplifySection(const ConfigValue* section,
                                        ConfigSchema* schema = nullptr);
CorridorStageConfig ReadCorridorSection(const ConfigValue* section,
                                        ConfigSchema* schema = nullptr);
TimeAllocStageConfig ReadTimeAllocSection(const ConfigValue* section,
                                          ConfigSchema* schema = nullptr);
FormulationStageConfig ReadFormulationSection(const ConfigValue* section,
                                              ConfigSchema* schema = nullptr);
QpStageConfig ReadQpSection(const ConfigValue* section, ConfigSchema* schema = nullptr);
VerificationStageConfig ReadVerificationSection(const ConfigValue* section,
                                                ConfigSchema* schema = nullptr);
MetricsConfig ReadMetricsSection(const ConfigValue* section, ConfigSchema* schema = nullptr);

// The allowed `type` values of each stage section (registry names; corridor adds "none").
std::vector<std::string> SearchTypes();
std::vector<std::string> SimplifyTypes();
std::vector<std::string> CorridorTypes();
std::vector<std::string> TimeAllocTypes();
std::vector<std::string> QpTypes();

// Fresh stage instances from validated configs (one set per Plan() call: search instances
// hold scratch buffers, and refine's cost callback is per call). Throw std::invalid_argument
// for a config that did not come from the readers above (a programming error).
std::unique_ptr<PathSearch> CreatePathSearch(const SearchStageConfig& config);
std::unique_ptr<PathSimplifier> CreatePathSimplifier(const SimplifyStageConfig& config);
// nullptr for type "none".
std::unique_ptr<CorridorGenerator> CreateCorridorGenerator(const CorridorStageConfig& config);
std::unique_ptr<TimeAllocator> CreateTimeAllocator(const TimeAllocStageConfig& config);
std::unique_ptr<QpSolver> CreateQpSolver(const QpStageConfig& config);

}  // namespace trajlab
