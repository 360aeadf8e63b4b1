// The pipeline's config sections, read into each stage's choice of type and its shared
// options. A stage's `type` is checked against its registry (no silent default: every
// stage's type is required); the type's OWN keys are read by the registry's factory (beside
// the type's Options struct, e.g. ReadBoxInflationOptions in box_inflation.h), which every
// reader below calls once so that a bad key fails when the config is read, with file:line.
// Reading the same sections with a ConfigSchema attached documents every key of every
// registered type (docs/configs.md is generated from it), so the docs follow the registries.
//
// Sections: search, simplify, corridor, timealloc, formulation, qp (registry stages: shared
// keys under `section`, a type's own keys under `section[type]`), plan, robot, map,
// verification, metrics.
#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/config/config_reader.h"
#include "core/config/config_value.h"
#include "core/grid_map.h"
#include "core/kinematic_limits.h"
#include "core/overshoot.h"
#include "core/trajectory_verification.h"
#include "core/turn_metrics.h"
#include "frontends/corridor/corridor_generator.h"
#include "frontends/search/path_search.h"
#include "frontends/search/path_simplifier.h"
#include "solvers/formulation/trajectory_formulation.h"
#include "solvers/qp/qp_solver.h"
#include "solvers/timing/time_optimizer.h"
#include "timealloc/time_allocator.h"

namespace trajlab {

// `plan`: limits of one Plan() call (issue 19; docs/reliability.md, "Time limit").
struct PlanLimitsConfig {
  // s, ≥ 0; 0 or .inf = no limit. A plan still running after this ends with status
  // time_limit at the stage it was in (a time optimiser keeps a verified answer it has).
  double time_limit_s = 10.0;

  bool has_time_limit() const { return time_limit_s > 0.0 && std::isfinite(time_limit_s); }
};

// `map`: how the map is resolved before planning.
struct MapStageConfig {
  UnknownPolicy unknown = UnknownPolicy::kOccupied;  // unknown cells: occupied (default) or free
  bool outside_is_blocked = true;  // the exterior is an obstacle for the robot's footprint
  int max_cells = 100000000;       // larger maps are rejected when loaded (map_limits.h)
};

// `robot`: a disc robot and its limits (paper §3: v_max = a_max = 0.25), per axis (eq. 8)
// or on the Euclidean norm (`limits: euclidean`).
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

// A stage chosen by name: its registry type and its section as written, from which the
// registry's factory builds a configured instance whenever one is needed (the section was
// fully validated when the config was read, so building cannot fail).
struct StageChoice {
  std::string type;     // the registry name
  ConfigValue section;  // the stage's config section (its `type` and every key)
};

struct SearchStageConfig : StageChoice {
  SearchOptions options;  // shared by every search type
};

struct SimplifyStageConfig : StageChoice {
  SimplifierOptions options;  // shared by every simplifier type
};

// The corridor type "none" means: no corridor stage (a formulation that needs none).
inline constexpr const char* kNoCorridor = "none";

struct CorridorStageConfig : StageChoice {
  bool enabled() const { return type != kNoCorridor; }
};

struct TimeAllocStageConfig : StageChoice {
  double factor = 1.0;  // every allocator plans with factor·limits
};

struct FormulationStageConfig : StageChoice {};

// `timeopt` (optional; absent = single): how the allocated durations become the final ones.
struct TimeOptStageConfig : StageChoice {};

struct QpStageConfig : StageChoice {
  QpSettings settings;  // shared by every backend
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
PlanLimitsConfig ReadPlanSection(const ConfigValue* section, ConfigSchema* schema = nullptr);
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
TimeOptStageConfig ReadTimeOptSection(const ConfigValue* section, ConfigSchema* schema = nullptr);
VerificationStageConfig ReadVerificationSection(const ConfigValue* section,
                                                ConfigSchema* schema = nullptr);
MetricsConfig ReadMetricsSection(const ConfigValue* section, ConfigSchema* schema = nullptr);

// The allowed `type` values of each stage section (registry names; corridor adds "none").
std::vector<std::string> SearchTypes();
std::vector<std::string> SimplifyTypes();
std::vector<std::string> CorridorTypes();
std::vector<std::string> TimeAllocTypes();
std::vector<std::string> FormulationTypes();
std::vector<std::string> QpTypes();
std::vector<std::string> TimeOptTypes();

// Configured stage instances from validated configs, built by the registries' factories
// (one set per Plan() call or per PlanWorkspace: search instances hold scratch buffers, and
// refine's cost callback is per call).
std::unique_ptr<PathSearch> CreatePathSearch(const SearchStageConfig& config);
std::unique_ptr<PathSimplifier> CreatePathSimplifier(const SimplifyStageConfig& config);
// nullptr for type "none".
std::unique_ptr<CorridorGenerator> CreateCorridorGenerator(const CorridorStageConfig& config);
std::unique_ptr<TimeAllocator> CreateTimeAllocator(const TimeAllocStageConfig& config);
std::unique_ptr<TrajectoryFormulation> CreateFormulation(const FormulationStageConfig& config);
std::unique_ptr<QpSolver> CreateQpSolver(const QpStageConfig& config);
std::unique_ptr<TimeOptimizer> CreateTimeOptimizer(const TimeOptStageConfig& config);

}  // namespace trajlab
