#include "bench/reproduce/reproduction_config.h"

#include <algorithm>
#include <set>

#include "core/config/config_reader.h"
#include "core/config/config_value.h"
#include "solvers/timing/time_optimizer_registry.h"

namespace trajlab {
namespace {

std::string DirectoryOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

std::string Resolve(const std::string& base_file, const std::string& target) {
  return !target.empty() && target[0] == '/' ? target : DirectoryOf(base_file) + target;
}

[[noreturn]] void Fail(const ConfigLocation& where, const std::string& what) {
  throw ConfigError(where.ToString() + ": " + what);
}

// Names become directory and file names: keep them to [a-z0-9_-].
void CheckName(const std::string& name, const ConfigLocation& where) {
  if (name.empty()) Fail(where, "`name` is required");
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    if (!ok) Fail(where, "`name` '" + name + "' may use only a-z, 0-9, '_' and '-'");
  }
}

const ConfigValue* RequiredScalar(const ConfigValue& root, const std::string& key) {
  const ConfigValue* value = root.Find(key);
  if (value == nullptr || value->kind() != ConfigValue::Kind::kScalar || value->scalar().empty()) {
    Fail(root.location(), "`" + key + "` (a file name) is required");
  }
  return value;
}

// `file`'s config with its timeopt section replaced by {type: timeopt}.
PipelineConfig WithTimeOptimizer(const std::string& file, const ConfigValue& timeopt) {
  ConfigValue tree = LoadConfigFile(file);
  tree.SetPath("timeopt", ConfigValue::Map(timeopt.location()));
  tree.SetPath("timeopt.type", timeopt);
  return ReadPipelineConfig(tree);
}

// claims.duration_timeopts: a list of time optimiser names, each at most once.
std::vector<TimingVariant> ReadDurationVariants(const ConfigValue& list,
                                                const std::string& planner_file,
                                                const std::string& uniform_file) {
  if (list.kind() != ConfigValue::Kind::kSequence) {
    Fail(list.location(), "`claims.duration_timeopts` must be a list of time optimiser names");
  }
  const std::vector<std::string> known = TimeOptimizerRegistry().Names();
  std::vector<TimingVariant> variants;
  std::set<std::string> seen;
  for (const ConfigValue& item : list.items()) {
    const std::string name = item.kind() == ConfigValue::Kind::kScalar ? item.scalar() : "";
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string names;
      for (const std::string& k : known) names += (names.empty() ? "" : ", ") + k;
      Fail(item.location(), "unknown time optimiser '" + name + "' in claims.duration_timeopts; "
                            "available: " + names);
    }
    if (!seen.insert(name).second) Fail(item.location(), "'" + name + "' is listed twice");
    TimingVariant v;
    v.timeopt = name;
    v.trapezoidal = WithTimeOptimizer(planner_file, item);
    v.uniform = WithTimeOptimizer(uniform_file, item);
    variants.push_back(std::move(v));
  }
  return variants;
}

}  // namespace

PaperEnvironmentConfig LoadPaperEnvironmentConfig(const std::string& path) {
  const ConfigValue root = LoadConfigFile(path);
  if (!root.is_map()) Fail(root.location(), "an environment config must be a map");
  PaperEnvironmentConfig env;
  env.source = path;
  ConfigReader top(&root, "");
  env.name = top.String("name", "", "environment name (data directory, figure files)");
  CheckName(env.name, root.location());
  env.title = top.String("title", env.name, "title of its figures");

  ConfigReader home = top.Section("home", "generated home (core/home_generator.h)");
  HomeGeneratorOptions& h = env.home;
  h.width_m = home.Number("width", h.width_m, NumberRange::Positive(), "m", "extent along x");
  h.height_m = home.Number("height", h.height_m, NumberRange::Positive(), "m", "extent along y");
  h.resolution =
      home.Number("resolution", h.resolution, NumberRange::Positive(), "m", "cell size");
  h.wall_thickness_m = home.Number("wall_thickness", h.wall_thickness_m,
                                   NumberRange::Positive(), "m", "wall thickness");
  h.rooms_x = home.Integer("rooms_x", h.rooms_x, 1, 20, "rooms per row");
  h.rooms_y = home.Integer("rooms_y", h.rooms_y, 1, 20, "rows of rooms");
  h.room_jitter =
      home.Number("room_jitter", h.room_jitter, NumberRange::Closed(0.0, 0.4), "", "wall jitter");
  h.door_width_m =
      home.Number("door_width", h.door_width_m, NumberRange::Positive(), "m", "door opening");
  h.doorway_margin_m = home.Number("doorway_margin", h.doorway_margin_m,
                                   NumberRange::NonNegative(), "m", "furniture-free door depth");
  h.obstacle_count = home.Integer("obstacles", h.obstacle_count, 0, 100000, "furniture pieces");
  h.furniture_min_size_m = home.Number("furniture_min_size", h.furniture_min_size_m,
                                       NumberRange::Positive(), "m", "smallest furniture side");
  h.furniture_max_size_m = home.Number("furniture_max_size", h.furniture_max_size_m,
                                       NumberRange::Positive(), "m", "largest furniture side");
  h.robot_radius_m = home.Number("robot_radius", h.robot_radius_m, NumberRange::NonNegative(),
                                 "m", "radius kept connected");
  h.seed = static_cast<std::uint64_t>(
      home.Integer("seed", static_cast<int>(h.seed), 0, 2147483647, "generator seed"));
  h.max_attempts = home.Integer("max_attempts", h.max_attempts, 1, 100000000, "placements");
  home.Finish();
  std::string why;
  if (!h.IsValid(&why)) Fail(root.location(), "home: " + why);

  ConfigReader query = top.Section("query", "start and goal across the home");
  env.query.clearance_m = query.Number("clearance", env.query.clearance_m,
                                       NumberRange::NonNegative(), "m", "start/goal clearance");
  query.Finish();
  if (!env.query.IsValid(&why)) Fail(root.location(), "query: " + why);

  ConfigReader paper = top.Section("paper", "what the paper reports");
  env.paper_figure = paper.Integer("figure", -1, -1, 100, "figure number");
  env.paper_steep_turns = paper.Integer("steep_turns", -1, -1, 1000, "A* steep turns");
  env.paper_smooth_turns = paper.Integer("smooth_turns", -1, -1, 1000, "trajectory turns");
  paper.Finish();
  top.Finish();
  return env;
}

ReproductionConfig LoadReproductionConfig(const std::string& path) {
  const ConfigValue root = LoadConfigFile(path);
  if (!root.is_map()) Fail(root.location(), "a reproduction config must be a map");
  ReproductionConfig config;
  config.source = path;

  const ConfigValue* environments = root.Find("environments");
  if (environments == nullptr || environments->kind() != ConfigValue::Kind::kSequence ||
      environments->items().empty()) {
    Fail(environments ? environments->location() : root.location(),
         "`environments` must be a non-empty list of environment files");
  }
  std::set<std::string> names;
  for (const ConfigValue& item : environments->items()) {
    if (item.kind() != ConfigValue::Kind::kScalar || item.scalar().empty()) {
      Fail(item.location(), "environment entries must be file names");
    }
    config.environments.push_back(LoadPaperEnvironmentConfig(Resolve(path, item.scalar())));
    if (!names.insert(config.environments.back().name).second) {
      Fail(item.location(), "duplicate environment name '" + config.environments.back().name + "'");
    }
  }
  const std::string planner_file = Resolve(path, RequiredScalar(root, "planner")->scalar());
  const std::string uniform_file = Resolve(path, RequiredScalar(root, "uniform")->scalar());
  config.planner = LoadPipelineConfig(planner_file);
  config.uniform = LoadPipelineConfig(uniform_file);
  config.min_snap = LoadPipelineConfig(Resolve(path, RequiredScalar(root, "min_snap")->scalar()));

  // The variants are meaningful only as changes of one thing each.
  if (config.planner.formulation.type != "bezier_corridor" ||
      config.uniform.formulation.type != "bezier_corridor") {
    Fail(root.location(), "`planner` and `uniform` must use formulation bezier_corridor");
  }
  if (config.min_snap.formulation.type != "min_snap") {
    Fail(root.location(), "`min_snap` must use formulation min_snap");
  }

  ConfigValue rest = root;  // `environments` (a list) was read above
  rest.Erase("environments");
  if (ConfigValue* claims = rest.FindMutable("claims"); claims && claims->is_map()) {
    if (const ConfigValue* list = claims->Find("duration_timeopts")) {
      config.duration_variants = ReadDurationVariants(*list, planner_file, uniform_file);
      claims->Erase("duration_timeopts");  // a list: read here, not by the ConfigReader
    }
  }
  ConfigReader top(&rest, "");
  top.String("planner", "", "the paper's pipeline config");
  top.String("uniform", "", "uniform time allocation variant");
  top.String("min_snap", "", "§2.2 variant");
  ConfigReader output = top.Section("output", "data written");
  config.trajectory_spacing_s = output.Number("trajectory_spacing", config.trajectory_spacing_s,
                                              NumberRange::Positive(), "s", "CSV row spacing");
  config.profile_samples =
      output.Integer("profile_samples", config.profile_samples, 2, 100000, "profile samples");
  output.Finish();
  ConfigReader claims = top.Section("claims", "claim thresholds");
  config.corridor_exit_tolerance_m =
      claims.Number("corridor_exit_tolerance", config.corridor_exit_tolerance_m,
                    NumberRange::NonNegative(), "m", "claim 5 corridor exit threshold");
  claims.Finish();
  top.Finish();
  return config;
}

}  // namespace trajlab
