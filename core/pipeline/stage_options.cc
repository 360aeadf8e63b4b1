#include "core/pipeline/stage_options.h"

#include <cmath>
#include <stdexcept>

#include "frontends/corridor/corridor_registry.h"
#include "frontends/search/search_registry.h"
#include "solvers/qp/qp_registry.h"
#include "timealloc/time_allocator_registry.h"

namespace trajlab {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A validation failure of options read from `reader`'s section (cross-key rules that the
// per-key ranges cannot express, e.g. degree ≥ 2k − 1).
[[noreturn]] void Invalid(const ConfigReader& reader, const std::string& why) {
  throw ConfigError(reader.location().ToString() + ": " + reader.path() + ": " + why);
}

template <typename Options>
void Validate(const ConfigReader& reader, const Options& options) {
  std::string why;
  if (!options.IsValid(&why)) Invalid(reader, why);
}

}  // namespace

const char* ToString(FormulationType type) {
  switch (type) {
    case FormulationType::kMinSnap:
      return "min_snap";
    case FormulationType::kBezierCorridor:
      return "bezier_corridor";
  }
  return "unknown";
}

std::vector<std::string> FormulationNames() { return {"min_snap", "bezier_corridor"}; }

int FormulationStageConfig::degree() const {
  return type == FormulationType::kMinSnap ? min_snap.degree : bezier.formulation.degree;
}

int FormulationStageConfig::derivative_order() const {
  return type == FormulationType::kMinSnap ? min_snap.derivative_order
                                           : bezier.formulation.derivative_order;
}

int FormulationStageConfig::continuity_order() const {
  return type == FormulationType::kMinSnap ? 2 * min_snap.derivative_order - 2
                                           : bezier.formulation.continuity_order;
}

int FormulationStageConfig::boundary_order() const {
  return type == FormulationType::kMinSnap ? min_snap.derivative_order - 1
                                           : bezier.formulation.boundary_order;
}

std::vector<std::string> SearchTypes() { return PathSearchRegistry().Names(); }
std::vector<std::string> SimplifyTypes() { return PathSimplifierRegistry().Names(); }
std::vector<std::string> CorridorTypes() {
  std::vector<std::string> names = CorridorGeneratorRegistry().Names();
  names.push_back(kNoCorridor);
  return names;
}
std::vector<std::string> TimeAllocTypes() { return TimeAllocatorRegistry().Names(); }
std::vector<std::string> QpTypes() { return QpSolverRegistry().Names(); }

// ---------------------------------------------------------------- section readers

MapStageConfig ReadMapSection(const ConfigValue* section, ConfigSchema* schema) {
  ConfigReader r(section, "map", schema);
  MapStageConfig config;
  const std::string unknown =
      r.Choice("unknown", "occupied", {"occupied", "free"},
               "what unknown cells of the map become before planning (occupied: never plan "
               "through space the map did not observe)");
  config.unknown = unknown == "free" ? UnknownPolicy::kFree : UnknownPolicy::kOccupied;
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
                     "per-axis speed limit (eq. 8; paper §3: 0.25)");
  l.a_max = r.Number("a_max", l.a_max, NumberRange::Positive(), "m/s²",
                     "per-axis acceleration limit (eq. 8; paper §3: 0.25)");
  l.j_max = r.Number("j_max", l.j_max, NumberRange::NonNegative(), "m/s³",
                     "jerk limit (0 = none): used by the cosine allocator and by "
                     "formulation.limit_jerk");
  Validate(r, l);
  r.Finish();
  return config;
}

SearchStageConfig ReadSearchSection(const ConfigValue* section, ConfigSchema* schema) {
  ConfigReader r(section, "search", schema);
  SearchStageConfig config;
  config.type = r.RequiredChoice("type", SearchTypes(),
                                 "grid path search on the inflated map (paper: astar)");
  config.options.connectivity =
      r.Integer("connectivity", config.options.connectivity, 4, 8,
                "4 (cardinal moves) or 8 (cardinal and diagonal, no corner cutting)");
  Validate(r, config.options);
  r.Finish();
  return config;
}

SimplifyStageConfig ReadSimplifySection(const ConfigValue* section, ConfigSchema* schema) {
  ConfigReader r(section, "simplify", schema);
  SimplifyStageConfig config;
  config.type = r.RequiredChoice("type", SimplifyTypes(),
                                 "dense path to sparse waypoints (on the inflated map)");
  config.options.max_segment_length =
      r.Number("max_segment_length", config.options.max_segment_length,
               NumberRange::NonNegative(), "m", "longest simplified segment (0 = no limit)");
  Validate(r, config.options);
  r.Finish();
  return config;
}

CorridorStageConfig ReadCorridorSection(const ConfigValue* section, ConfigSchema* schema) {
  ConfigReader r(section, "corridor", schema);
  CorridorStageConfig config;
  config.type = r.RequiredChoice(
      "type", CorridorTypes(),
      "safety corridor along the dense path (paper Fig. 2); none = no corridor (min_snap)");
  if (config.type == "box_inflation") {
    r.SetSchemaSection("corridor[box_inflation]");
    BoxInflationOptions& o = config.box_inflation;
    o.max_half_size = r.Number("max_half_size", o.max_half_size, NumberRange::Positive(), "m",
                               "largest growth of a box side from its seed");
    o.min_overlap = r.Number("min_overlap", o.min_overlap, NumberRange::NonNegative(), "m",
                             "junctions at least this wide in x and y wherever the map allows");
    Validate(r, o);
  }
  r.Finish();
  return config;
}

TimeAllocStageConfig ReadTimeAllocSection(const ConfigValue* section, ConfigSchema* schema) {
  ConfigReader r(section, "timealloc", schema);
  TimeAllocStageConfig config;
  config.type = r.RequiredChoice("type", TimeAllocTypes(),
                                 "segment durations from the waypoints and the limits "
                                 "(paper Fig. 3: trapezoidal)");
  config.factor = r.Number("factor", config.factor, NumberRange::Positive(), "",
                           "the allocator plans with factor × (v_max, a_max, j_max)");
  if (config.type == "refine") {
    r.SetSchemaSection("timealloc[refine]");
    RefineAllocatorOptions& o = config.refine;
    std::vector<std::string> initial_types;
    for (const std::string& name : TimeAllocTypes()) {
      if (name != "refine") initial_types.push_back(name);
    }
    o.initial = r.Choice("initial", o.initial, initial_types, "type of the initial guess");
    o.time_weight = r.Number("time_weight", o.time_weight, NumberRange::NonNegative(),
                             "cost/s", "ρ: price of one second of total duration");
    o.max_evaluations = r.Integer("max_evaluations", o.max_evaluations, 1, 1000000,
                                  "budget of trajectory-cost evaluations");
    o.min_fraction = r.Number("min_fraction", o.min_fraction, {0.0, 1.0, true, true}, "",
                              "lower box on T_j / T⁰_j");
    o.max_fraction = r.Number("max_fraction", o.max_fraction, {1.0, INFINITY, true, true}, "",
                              "upper box on T_j / T⁰_j");
    o.algorithm = r.Choice("algorithm", o.algorithm, RefineAllocator::AlgorithmNames(),
                           "NLopt method (bobyqa, cobyla: derivative-free; mma, lbfgs: "
                           "finite-difference gradients)");
    o.relative_tolerance = r.Number("relative_tolerance", o.relative_tolerance,
                                    NumberRange::Positive(), "",
                                    "stop when a step changes every scaled duration by less");
    o.fd_step = r.Number("fd_step", o.fd_step, {0.0, 0.1, true, false}, "",
                         "finite-difference step on the scaled durations");
    o.factor = config.factor;
    Validate(r, o);
  } else {
    TimeAllocatorOptions o;
    o.factor = config.factor;
    Validate(r, o);
  }
  r.Finish();
  return config;
}

FormulationStageConfig ReadFormulationSection(const ConfigValue* section, ConfigSchema* schema) {
  ConfigReader r(section, "formulation", schema);
  FormulationStageConfig config;
  const std::string type = r.RequiredChoice(
      "type", FormulationNames(),
      "min_snap: through the waypoints (§2.2); bezier_corridor: in the corridor (§2.3)");
  config.type = type == "min_snap" ? FormulationType::kMinSnap : FormulationType::kBezierCorridor;
  const int degree = r.Integer("degree", config.min_snap.degree, 1, 40,
                               "polynomial / Bernstein degree n of every segment (paper: 7); "
                               "n ≥ 2k − 1");
  const std::string minimize =
      r.Choice("minimize", "snap", {"snap", "jerk", "acceleration"},
               "minimised derivative: ∫‖p⁽ᵏ⁾‖² dt with k = 4, 3, 2 (eqs. 2, 12)");
  const int k = minimize == "snap" ? 4 : minimize == "jerk" ? 3 : 2;
  if (config.type == FormulationType::kMinSnap) {
    r.SetSchemaSection("formulation[min_snap]");
    config.min_snap.degree = degree;
    config.min_snap.derivative_order = k;
    Validate(r, config.min_snap);
  } else {
    r.SetSchemaSection("formulation[bezier_corridor]");
    BezierCorridorOptions& o = config.bezier.formulation;
    o.degree = degree;
    o.derivative_order = k;
    o.continuity_order = r.Integer("continuity", o.continuity_order, 0, 39,
                                   "derivatives 0..c equal at every joint (eq. 10; 3 = jerk)");
    o.boundary_order = r.Integer("boundary_order", o.boundary_order, 0, 39,
                                 "derivatives 0..b fixed (at rest) at start and goal (eq. 9)");
    o.margin = r.Number("margin", o.margin, NumberRange::NonNegative(), "m",
                        "every box is shrunk by this on every side (eq. 7)");
    o.limit_velocity = r.Bool("limit_velocity", o.limit_velocity,
                              "velocity hodograph within ±v_max per axis (eq. 8)");
    o.limit_acceleration = r.Bool("limit_acceleration", o.limit_acceleration,
                                  "acceleration hodograph within ±a_max per axis (eq. 8)");
    o.limit_jerk = r.Bool("limit_jerk", o.limit_jerk,
                          "jerk hodograph within ±j_max per axis (needs robot.j_max > 0)");
    o.normalize_objective =
        r.Bool("normalize_objective", o.normalize_objective,
               "divide the objective by its scale so backend tolerances mean something");
    config.bezier.tightest_count =
        r.Integer("tightest_count", config.bezier.tightest_count, 0, 1000,
                  "how many tight constraints an infeasible result names");
    ConfigReader retry = r.Section(
        "time_scaling_retry",
        "after an infeasible QP, lengthen the durations (all, or the implicated segments') by `factor` and solve again");
    retry.SetSchemaSection("formulation[bezier_corridor].time_scaling_retry");
    TimeScalingRetry& t = config.bezier.time_scaling_retry;
    t.factor = retry.Number("factor", t.factor, {1.0, INFINITY, true, true}, "",
                            "the durations in scope are multiplied by this on each retry");
    t.max_tries = retry.Integer("max_tries", t.max_tries, 0, 1000,
                                "retries after an infeasible QP (0 = off)");
    const std::string scope =
        retry.Choice("scope", t.scope == TimeScalingRetry::Scope::kAll ? "all" : "implicated",
                     {"all", "implicated"},
                     "which durations a retry lengthens: every one, or only those of the "
                     "segments the infeasibility evidence points at");
    t.scope = scope == "all" ? TimeScalingRetry::Scope::kAll : TimeScalingRetry::Scope::kImplicated;
    t.implicated_threshold =
        retry.Number("implicated_threshold", t.implicated_threshold, {0.0, 1.0, true, false}, "",
                     "scope implicated: a segment is lengthened when its rows carry at least "
                     "this fraction of the largest evidence (certificate multiplier, else violation)");
    t.on_primal_failure =
        retry.Bool("on_primal_failure", t.on_primal_failure,
                   "also retry when the backend failed without an infeasibility certificate "
                   "at a point violating the constraints (nlopt's SLSQP)");
    retry.Finish();
    Validate(r, config.bezier);
  }
  r.Finish();
  return config;
}

// The keys admm and ipm share: the tolerances of their infeasibility certificates and the
// magnitude from which a bound counts as infinite.
template <typename Options>
void ReadCertificateKeys(ConfigReader* r, Options* o) {
  o->eps_prim_inf = r->Number("eps_prim_inf", o->eps_prim_inf, NumberRange::Positive(), "",
                              "tolerance of the primal infeasibility certificate");
  o->eps_dual_inf = r->Number("eps_dual_inf", o->eps_dual_inf, NumberRange::Positive(), "",
                              "tolerance of the dual infeasibility certificate");
  o->infinity = r->Number("infinity", o->infinity, NumberRange::Positive(), "",
                          "a bound of at least this magnitude counts as ±∞");
}

QpStageConfig ReadQpSection(const ConfigValue* section, ConfigSchema* schema) {
  ConfigReader r(section, "qp", schema);
  QpStageConfig config;
  config.type = r.RequiredChoice("type", QpTypes(), "QP backend (no default backend)");
  QpSettings& s = config.settings;
  s.eps_abs = r.Number("eps_abs", s.eps_abs, NumberRange::NonNegative(), "",
                       "absolute tolerance of the primal and dual residuals");
  s.eps_rel = r.Number("eps_rel", s.eps_rel, NumberRange::NonNegative(), "",
                       "relative tolerance (scaled by the problem's magnitudes)");
  s.max_iter = r.Integer("max_iter", s.max_iter, 1, 100000000,
                         "iteration limit (backend's own unit)");
  s.time_limit = r.Number("time_limit", s.time_limit, NumberRange::NonNegative(), "s",
                          "wall-time limit of one solve (0 = none)");
  s.verbose = r.Bool("verbose", s.verbose, "let the backend print its log");
  s.warm_start = r.Bool("warm_start", s.warm_start,
                        "use a warm start when one is given (the pipeline gives none)");
  Validate(r, s);
  if (config.type == "admm") {
    r.SetSchemaSection("qp[admm]");
    AdmmOptions& o = config.admm;
    o.rho = r.Number("rho", o.rho, NumberRange::Positive(), "", "initial ADMM step ρ");
    o.sigma = r.Number("sigma", o.sigma, NumberRange::Positive(), "",
                       "σ: x-step regularisation");
    o.alpha = r.Number("alpha", o.alpha, {0.0, 2.0, true, true}, "", "over-relaxation α");
    o.rho_min = r.Number("rho_min", o.rho_min, NumberRange::Positive(), "",
                         "ρ of free rows; lower clamp of ρ");
    o.rho_max = r.Number("rho_max", o.rho_max, NumberRange::Positive(), "",
                         "upper clamp of the adaptive ρ");
    o.equality_rho_factor = r.Number("equality_rho_factor", o.equality_rho_factor,
                                     NumberRange::AtLeast(1.0), "",
                                     "equality rows use this × ρ");
    o.adaptive_rho = r.Bool("adaptive_rho", o.adaptive_rho,
                            "rebalance ρ from the residual ratio (refactorises)");
    o.adaptive_rho_interval = r.Integer("adaptive_rho_interval", o.adaptive_rho_interval, 1,
                                        1000000, "iterations between ρ estimates");
    o.adaptive_rho_tolerance =
        r.Number("adaptive_rho_tolerance", o.adaptive_rho_tolerance,
                 {1.0, INFINITY, true, true}, "", "refactorise only when ρ changes by more");
    o.scaling_iterations = r.Integer("scaling_iterations", o.scaling_iterations, 0, 1000,
                                     "Ruiz equilibration passes (0 = none)");
    o.variable_scaling = r.Bool("variable_scaling", o.variable_scaling,
                                "Ruiz passes also scale the variables");
    o.check_termination = r.Integer("check_termination", o.check_termination, 1, 1000000,
                                    "iterations between termination checks");
    o.polish = r.Bool("polish", o.polish, "polish the converged solution");
    o.polish_delta = r.Number("polish_delta", o.polish_delta, NumberRange::Positive(), "",
                              "δ: regularisation of the polishing system");
    o.polish_refine_iter = r.Integer("polish_refine_iter", o.polish_refine_iter, 0, 1000,
                                     "iterative-refinement steps of polishing");
    ReadCertificateKeys(&r, &o);
    Validate(r, o);
  } else if (config.type == "kkt") {
    r.SetSchemaSection("qp[kkt]");
    KktSolverOptions& o = config.kkt;
    o.equilibration_iterations = r.Integer("equilibration_iterations",
                                           o.equilibration_iterations, 0, 1000,
                                           "Ruiz passes on the KKT matrix (0 = none)");
    o.regularization = r.Number("regularization", o.regularization, NumberRange::Positive(), "",
                                "δ of the fallback factorisation");
    o.max_refinement_steps = r.Integer("max_refinement_steps", o.max_refinement_steps, 0,
                                       100000, "iterative-refinement steps");
    o.refinement_tolerance = r.Number("refinement_tolerance", o.refinement_tolerance,
                                      NumberRange::Positive(), "",
                                      "refinement converged below this fraction of ‖z‖∞");
    o.stagnation_tolerance = r.Number("stagnation_tolerance", o.stagnation_tolerance,
                                      NumberRange::Positive(), "",
                                      "... or when corrections stagnate below this");
    Validate(r, o);
  } else if (config.type == "ipm") {
    r.SetSchemaSection("qp[ipm]");
    IpmOptions& o = config.ipm;
    o.step_fraction = r.Number("step_fraction", o.step_fraction, {0.0, 1.0, true, true}, "",
                               "fraction of the way to the boundary of s, λ ≥ 0 per step");
    o.primal_regularization =
        r.Number("primal_regularization", o.primal_regularization, NumberRange::Positive(), "",
                 "δ_x added to the diagonal of P in the Newton system");
    o.dual_regularization =
        r.Number("dual_regularization", o.dual_regularization, NumberRange::Positive(), "",
                 "δ_y: least (2,2) diagonal of the Newton system (equality rows)");
    o.refinement_steps = r.Integer("refinement_steps", o.refinement_steps, 0, 1000,
                                   "iterative-refinement steps per solve");
    o.gap_factor = r.Number("gap_factor", o.gap_factor, NumberRange::Positive(), "",
                            "complementarity tolerance relative to the residual tolerance");
    o.infeasibility_growth =
        r.Number("infeasibility_growth", o.infeasibility_growth, {1.0, INFINITY, true, true}, "",
                 "growth of the multipliers (or of x) before certificates are tested");
    o.stall_iterations = r.Integer("stall_iterations", o.stall_iterations, 1, 1000000,
                                   "iterations without progress before giving up");
    ReadCertificateKeys(&r, &o);
    Validate(r, o);
  } else if (config.type == "ceres") {
    r.SetSchemaSection("qp[ceres]");
    CeresOptions& o = config.ceres;
    o.initial_penalty = r.Number("initial_penalty", o.initial_penalty, NumberRange::Positive(),
                                 "", "initial augmented-Lagrangian penalty ρ");
    o.penalty_growth = r.Number("penalty_growth", o.penalty_growth, {1.0, INFINITY, true, true},
                                "", "ρ grows by this when the violation did not shrink enough");
    o.max_penalty = r.Number("max_penalty", o.max_penalty, NumberRange::Positive(), "",
                             "cap of ρ (≥ initial_penalty)");
    o.sufficient_decrease = r.Number("sufficient_decrease", o.sufficient_decrease,
                                     {0.0, 1.0, true, true}, "",
                                     "required shrink factor of the violation per outer iteration");
    o.max_outer_iterations =
        r.Integer("max_outer_iterations", o.max_outer_iterations, 1, 100000000,
                  "multiplier updates (also capped by qp.max_iter)");
    o.max_inner_iterations = r.Integer("max_inner_iterations", o.max_inner_iterations, 1,
                                       100000000, "Levenberg-Marquardt iterations per update");
    o.proximal_weight = r.Number("proximal_weight", o.proximal_weight, NumberRange::Positive(), "",
                                 "proximal weight when P is singular, relative to max P_jj");
    Validate(r, o);
  }
  r.Finish();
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
                              "× limit", "exact per-axis limit violation allowed "
                                         "(bezier_corridor)");
  t.min_clearance_m = r.Number("min_clearance", t.min_clearance_m, NumberRange::Any(), "m",
                               "sampled clearance on the original map must be ≥ this "
                               "(bezier_corridor)");
  t.continuity = r.Number("continuity_tolerance", t.continuity, NumberRange::NonNegative(),
                          "", "largest jump of any checked derivative at a joint");
  t.boundary = r.Number("boundary_tolerance", t.boundary, NumberRange::NonNegative(), "",
                        "largest start/goal state error");
  Validate(r, o);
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
  Validate(r, o);
  r.Finish();
  return config;
}

// ---------------------------------------------------------------- instances

std::unique_ptr<PathSearch> CreatePathSearch(const SearchStageConfig& config) {
  std::unique_ptr<PathSearch> search = PathSearchRegistry().Create(config.type);
  std::string why;
  if (!search->SetOptions(config.options, &why)) throw std::invalid_argument("search: " + why);
  return search;
}

std::unique_ptr<PathSimplifier> CreatePathSimplifier(const SimplifyStageConfig& config) {
  std::unique_ptr<PathSimplifier> simplifier = PathSimplifierRegistry().Create(config.type);
  std::string why;
  if (!simplifier->SetOptions(config.options, &why)) {
    throw std::invalid_argument("simplify: " + why);
  }
  return simplifier;
}

std::unique_ptr<CorridorGenerator> CreateCorridorGenerator(const CorridorStageConfig& config) {
  if (!config.enabled()) return nullptr;
  if (config.type == "box_inflation") {
    return std::make_unique<BoxInflationCorridor>(config.box_inflation);
  }
  return CorridorGeneratorRegistry().Create(config.type);
}

std::unique_ptr<TimeAllocator> CreateTimeAllocator(const TimeAllocStageConfig& config) {
  std::unique_ptr<TimeAllocator> allocator = TimeAllocatorRegistry().Create(config.type);
  if (auto* refine = dynamic_cast<RefineAllocator*>(allocator.get())) {
    refine->set_options(config.refine);
  }
  allocator->set_factor(config.factor);
  std::string why;
  if (!allocator->OptionsValid(&why)) throw std::invalid_argument("timealloc: " + why);
  return allocator;
}

std::unique_ptr<QpSolver> CreateQpSolver(const QpStageConfig& config) {
  if (!QpSolverRegistry().Contains(config.type)) {
    throw std::invalid_argument("unknown QP backend '" + config.type +
                                "'; available: " + QpSolverRegistry().NameList());
  }
  // The registry builds every backend with its default options; the four whose options the
  // config sets are built here with them.
  if (config.type == "admm") return std::make_unique<AdmmSolver>(config.admm);
  if (config.type == "kkt") return std::make_unique<KktSolver>(config.kkt);
  if (config.type == "ipm") return std::make_unique<IpmSolver>(config.ipm);
  if (config.type == "ceres") return MakeCeresSolver(config.ceres);
  return QpSolverRegistry().Create(config.type);
}

}  // namespace trajlab
