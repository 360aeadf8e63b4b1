#include "bench/pipeline/stage_options.h"

#include <cmath>
#include <functional>
#include <stdexcept>

#include "frontends/corridor/corridor_registry.h"
#include "frontends/search/search_registry.h"
#include "solvers/formulation/formulation_registry.h"
#include "solvers/qp/qp_registry.h"
#include "solvers/timing/time_optimizer_registry.h"
#include "timealloc/time_allocator_registry.h"

namespace trajlab {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A reader over the section a StageChoice keeps (null when the section was absent).
ConfigReader StageReader(const StageChoice& choice, const std::string& stage) {
  return ConfigReader(choice.section.is_null() ? nullptr : &choice.section, stage);
}

// The type's own keys, read and validated by its registry factory now (so a bad key fails
// while the config is read, with file:line) and documented under "stage[type]".
template <typename Interface>
std::unique_ptr<Interface> ReadTypeKeys(const Registry<Interface>& registry, ConfigReader& r,
                                        const std::string& type) {
  const std::string shared = r.schema_section();
  r.SetSchemaSection(r.path() + "[" + type + "]");
  std::unique_ptr<Interface> instance = registry.Create(type, r);
  r.SetSchemaSection(shared);
  return instance;
}

// One registry stage's section: its required `type`, then `keys` (the keys every type of the
// stage shares and the type's own, through ReadTypeKeys); an unread key fails. The section is
// kept to build instances later.
template <typename Config>
Config ReadStageSection(const ConfigValue* section, const char* stage, ConfigSchema* schema,
                        const std::vector<std::string>& types, const char* description,
                        const std::function<void(ConfigReader&, Config&)>& keys) {
  ConfigReader r(section, stage, schema);
  Config config;
  config.type = r.RequiredChoice("type", types, description);
  keys(r, config);
  r.Finish();
  config.section = section != nullptr ? *section : ConfigValue();
  return config;
}

}  // namespace

std::vector<std::string> SearchTypes() { return PathSearchRegistry().Names(); }
std::vector<std::string> SimplifyTypes() { return PathSimplifierRegistry().Names(); }
std::vector<std::string> CorridorTypes() {
  std::vector<std::string> names = CorridorGeneratorRegistry().Names();
  names.push_back(kNoCorridor);
  return names;
}
std::vector<std::string> TimeAllocTypes() { return TimeAllocatorRegistry().Names(); }
std::vector<std::string> FormulationTypes() { return FormulationRegistry().Names(); }
std::vector<std::string> QpTypes() { return QpSolverRegistry().Names(); }
std::vector<std::string> TimeOptTypes() { return TimeOptimizerRegistry().Names(); }

// ---------------------------------------------------------------- section readers

PlanLimitsConfig ReadPlanSection(const ConfigValue* section, ConfigSchema* schema) {
  ConfigReader r(section, "plan", schema);
  PlanLimitsConfig config;
  config.time_limit_s =
      r.Number("time_limit", config.time_limit_s, NumberRange::NonNegative(), "s",
               "wall-time limit of one plan (search to verification; 0 or .inf = none): a plan "
               "still running ends with status time_limit at the stage it was in, a time "
               "optimiser with a verified answer returns it (docs/reliability.md)");
  r.Finish();
  return config;
}

MapStageConfig ReadMapSection(const ConfigValue* section, ConfigSchema* schema) {
  ConfigReader r(section, "map", schema);
  MapStageConfig config;
  const std::string unknown =
      r.Choice("unknown", "occupied", {"occupied", "free"},
               "what unknown cells of the map become before planning (occupied: never plan "
               "through space the map did not observe)");
  config.unknown = unknown == "free" ? UnknownPolicy::kFree : UnknownPolicy::kOccupied;
  const std::string outside =
      r.Choice("outside", "occupied", {"occupied", "free"},
               "what lies beyond the map's edge for inflation, clearance and the footprint "
               "check (occupied: the robot's disc never leaves the map)");
  config.outside_is_blocked = outside == "occupied";
  config.max_cells = r.Integer("max_cells", config.max_cells, 1, 2000000000,
                               "maps with more cells (width × height) are rejected when "
                               "trajlab plan loads them (suites use the default)");
  r.Finish();
  return config;
}

RobotConfig ReadRobotSection(const ConfigValue* section, ConfigSchema* schema) {
  ConfigReader r(section, "robot", schema);
  RobotConfig config;
  config.radius = r.Number("radius", config.radius, NumberRange::NonNegative(), "m",
                           "radius of the disc robot; obstacles are inflated by it before "
                           "search and corridor generation");
  KinematicLimits& l = config.limits;
  l.v_max = r.Number("v_max", l.v_max, NumberRange::Positive(), "m/s",
                     "speed limit, per axis or on the norm by `limits` (eq. 8; paper §3: 0.25)");
  l.a_max = r.Number("a_max", l.a_max, NumberRange::Positive(), "m/s²",
                     "acceleration limit, per axis or on the norm by `limits` (eq. 8; paper "
                     "§3: 0.25)");
  l.j_max = r.Number("j_max", l.j_max, NumberRange::NonNegative(), "m/s³",
                     "jerk limit (0 = none): used by the cosine allocator and by "
                     "formulation.limit_jerk");
  const std::string norm = r.Choice(
      "limits", LimitNormName(l.norm), LimitNormNames(),
      "what v_max, a_max (and j_max) bound: axis = every component (eq. 8, the paper); "
      "euclidean = the norm ‖v‖, ‖a‖ (2-D; bezier_corridor keeps the hodograph control "
      "points in the inscribed limit_polygon_sides-gon: conservative by cos(π/K))");
  ParseLimitNorm(norm, &l.norm);
  l.polygon_sides = r.Integer(
      "limit_polygon_sides", l.polygon_sides, KinematicLimits::kMinPolygonSides,
      KinematicLimits::kMaxPolygonSides,
      "limits: euclidean: sides K of the regular polygon inscribed in each limit's disc that "
      "bezier_corridor's rows keep every hodograph control point in (K/2 rows per point for "
      "even K; ignored with limits: axis)");
  r.RequireValid(l);
  r.Finish();
  return config;
}

SearchStageConfig ReadSearchSection(const ConfigValue* section, ConfigSchema* schema) {
  return ReadStageSection<SearchStageConfig>(
      section, "search", schema, SearchTypes(),
      "grid path search on the inflated map (paper: astar)",
      [](ConfigReader& r, SearchStageConfig& config) {
        config.options.connectivity =
            r.Integer("connectivity", config.options.connectivity, 4, 8,
                      "4 (cardinal moves) or 8 (cardinal and diagonal, no corner cutting)");
        r.RequireValid(config.options);
        ReadTypeKeys(PathSearchRegistry(), r, config.type);
      });
}

SimplifyStageConfig ReadSimplifySection(const ConfigValue* section, ConfigSchema* schema) {
  return ReadStageSection<SimplifyStageConfig>(
      section, "simplify", schema, SimplifyTypes(),
      "dense path to sparse waypoints (on the inflated map)",
      [](ConfigReader& r, SimplifyStageConfig& config) {
        config.options.max_segment_length = r.Number(
            "max_segment_length", config.options.max_segment_length, NumberRange::NonNegative(),
            "m", "longest simplified segment (0 = no limit)");
        r.RequireValid(config.options);
        ReadTypeKeys(PathSimplifierRegistry(), r, config.type);
      });
}

CorridorStageConfig ReadCorridorSection(const ConfigValue* section, ConfigSchema* schema) {
  return ReadStageSection<CorridorStageConfig>(
      section, "corridor", schema, CorridorTypes(),
      "safety corridor along the dense path (paper Fig. 2); none = no corridor (min_snap)",
      [](ConfigReader& r, CorridorStageConfig& config) {
        if (config.enabled()) ReadTypeKeys(CorridorGeneratorRegistry(), r, config.type);
      });
}

TimeAllocStageConfig ReadTimeAllocSection(const ConfigValue* section, ConfigSchema* schema) {
  return ReadStageSection<TimeAllocStageConfig>(
      section, "timealloc", schema, TimeAllocTypes(),
      "segment durations from the waypoints and the limits (paper Fig. 3: trapezoidal)",
      [](ConfigReader& r, TimeAllocStageConfig& config) {
        config.factor = r.Number("factor", config.factor, NumberRange::Positive(), "",
                                 "the allocator plans with factor × (v_max, a_max, j_max)");
        std::unique_ptr<TimeAllocator> allocator =
            ReadTypeKeys(TimeAllocatorRegistry(), r, config.type);
        allocator->set_factor(config.factor);
        std::string why;
        if (!allocator->OptionsValid(&why)) r.Invalid(why);
      });
}

FormulationStageConfig ReadFormulationSection(const ConfigValue* section, ConfigSchema* schema) {
  return ReadStageSection<FormulationStageConfig>(
      section, "formulation", schema, FormulationTypes(),
      "min_snap: through the waypoints (§2.2); bezier_corridor: in the corridor (§2.3)",
      [](ConfigReader& r, FormulationStageConfig& config) {
        ReadTypeKeys(FormulationRegistry(), r, config.type);
      });
}

QpStageConfig ReadQpSection(const ConfigValue* section, ConfigSchema* schema) {
  return ReadStageSection<QpStageConfig>(
      section, "qp", schema, QpTypes(), "QP backend (no default backend)",
      [](ConfigReader& r, QpStageConfig& config) {
        config.settings = ReadQpSettings(r);
        ReadTypeKeys(QpSolverRegistry(), r, config.type);
      });
}

TimeOptStageConfig ReadTimeOptSection(const ConfigValue* section, ConfigSchema* schema) {
  // Optional: an absent section is one solve at the allocated durations.
  ConfigReader r(section, "timeopt", schema);
  TimeOptStageConfig config;
  config.type = r.Choice("type", "single", TimeOptTypes(),
                         "how the allocated durations become the final ones: single (one "
                         "solve), scale_retry, min_scale, min_time (docs/time_optimization.md)");
  ReadTypeKeys(TimeOptimizerRegistry(), r, config.type);
  r.Finish();
  config.section = section != nullptr ? *section : ConfigValue();
  return config;
}

VerificationStageConfig ReadVerificationSection(const ConfigValue* section,
                                                ConfigSchema* schema) {
  ConfigReader r(section, "verification", schema);
  VerificationStageConfig config;
  TrajectoryVerificationOptions& o = config.options;
  o.sample_spacing_s = r.Number("sample_spacing", o.sample_spacing_s, NumberRange::Positive(),
                                "s", "largest time between two samples of the sampled checks");
  o.sampled = r.Bool("sampled", o.sampled,
                     "run the sampled checks (speed, corridor distance, clearance)");
  o.continuity_order = r.Integer("continuity_order", o.continuity_order, 0, 39,
                                 "check jumps of derivatives 0..this (capped at what the "
                                 "formulation imposes)");
  config.max_samples = r.Integer("max_samples", config.max_samples, 2, 1000000000,
                                 "cap on the samples of any sampled check or metric; longer "
                                 "trajectories are sampled more coarsely (with a note)");
  VerificationTolerances& t = config.tolerances;
  t.corridor_m = r.Number("corridor_tolerance", t.corridor_m, NumberRange::NonNegative(), "m",
                          "exact corridor violation allowed (bezier_corridor)");
  t.limit_relative = r.Number("limit_tolerance", t.limit_relative, NumberRange::NonNegative(),
                              "× limit", "limit violation allowed, per axis or on the "
                                         "norm by robot.limits, on the hodograph control "
                                         "points (exact) and the samples (bezier_corridor)");
  t.min_clearance_m = r.Number("min_clearance", t.min_clearance_m, NumberRange::Any(), "m",
                               "sampled clearance on the original map must be ≥ this "
                               "(bezier_corridor)");
  t.footprint_m = r.Number("footprint_tolerance", t.footprint_m, NumberRange::NonNegative(), "m",
                           "the robot's disc may come this much closer than robot.radius to a "
                           "blocked cell square (exact on the control points and sampled; "
                           "bezier_corridor)");
  t.continuity = r.Number("continuity_tolerance", t.continuity, NumberRange::NonNegative(),
                          "", "largest jump of any checked derivative at a joint");
  t.boundary = r.Number("boundary_tolerance", t.boundary, NumberRange::NonNegative(), "",
                        "largest start/goal state error");
  r.RequireValid(o);
  r.Finish();
  return config;
}

MetricsConfig ReadMetricsSection(const ConfigValue* section, ConfigSchema* schema) {
  ConfigReader r(section, "metrics", schema);
  MetricsConfig config;
  TurnOptions& t = config.turns;
  t.min_turn_angle = r.Number("turn_angle", t.min_turn_angle * 180.0 / kPi,
                              {0.0, 180.0, true, false}, "°",
                              "a steep or smooth turn changes the heading by at least this") *
                     kPi / 180.0;
  t.merge_distance = r.Number("turn_merge_distance", t.merge_distance,
                              NumberRange::NonNegative(), "m",
                              "path vertices closer than this are one steep turn");
  t.min_curvature = r.Number("turn_min_curvature", t.min_curvature, NumberRange::Positive(),
                             "1/m", "a smooth turn keeps a curvature magnitude ≥ this throughout");
  t.min_speed = r.Number("turn_min_speed", t.min_speed, NumberRange::NonNegative(), "m/s",
                         "samples slower than this have no heading");
  t.sample_spacing = r.Number("turn_sample_spacing", t.sample_spacing, NumberRange::Positive(),
                              "s", "trajectory sampling step of the smooth-turn count");
  OvershootOptions& o = config.overshoot;
  o.samples_per_segment = r.Integer("overshoot_samples_per_segment", o.samples_per_segment, 2,
                                    1000000, "samples per segment of the overshoot metric");
  r.RequireValid(o);
  r.Finish();
  return config;
}

// ---------------------------------------------------------------- instances

std::unique_ptr<PathSearch> CreatePathSearch(const SearchStageConfig& config) {
  ConfigReader r = StageReader(config, "search");
  std::unique_ptr<PathSearch> search = PathSearchRegistry().Create(config.type, r);
  std::string why;
  if (!search->SetOptions(config.options, &why)) throw std::invalid_argument("search: " + why);
  return search;
}

std::unique_ptr<PathSimplifier> CreatePathSimplifier(const SimplifyStageConfig& config) {
  ConfigReader r = StageReader(config, "simplify");
  std::unique_ptr<PathSimplifier> simplifier = PathSimplifierRegistry().Create(config.type, r);
  std::string why;
  if (!simplifier->SetOptions(config.options, &why)) {
    throw std::invalid_argument("simplify: " + why);
  }
  return simplifier;
}

std::unique_ptr<CorridorGenerator> CreateCorridorGenerator(const CorridorStageConfig& config) {
  if (!config.enabled()) return nullptr;
  ConfigReader r = StageReader(config, "corridor");
  return CorridorGeneratorRegistry().Create(config.type, r);
}

std::unique_ptr<TimeAllocator> CreateTimeAllocator(const TimeAllocStageConfig& config) {
  ConfigReader r = StageReader(config, "timealloc");
  std::unique_ptr<TimeAllocator> allocator = TimeAllocatorRegistry().Create(config.type, r);
  allocator->set_factor(config.factor);
  std::string why;
  if (!allocator->OptionsValid(&why)) throw std::invalid_argument("timealloc: " + why);
  return allocator;
}

std::unique_ptr<TrajectoryFormulation> CreateFormulation(const FormulationStageConfig& config) {
  ConfigReader r = StageReader(config, "formulation");
  return FormulationRegistry().Create(config.type, r);
}

std::unique_ptr<TimeOptimizer> CreateTimeOptimizer(const TimeOptStageConfig& config) {
  ConfigReader r = StageReader(config, "timeopt");
  return TimeOptimizerRegistry().Create(config.type, r);
}

std::unique_ptr<QpSolver> CreateQpSolver(const QpStageConfig& config) {
  ConfigReader r = StageReader(config, "qp");
  return QpSolverRegistry().Create(config.type, r);
}

}  // namespace trajlab
