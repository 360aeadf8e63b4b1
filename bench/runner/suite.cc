#include "bench/runner/suite.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "core/config/config_reader.h"
#include "core/map_io/load_map.h"

namespace trajlab {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void Fail(const ConfigLocation& where, const std::string& what) {
  throw ConfigError(where.ToString() + ": " + what);
}

std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// ConfigReader handles scalar keys; sections that also hold lists check their keys here,
// with the same message shape as ConfigReader::Finish.
void CheckKeys(const ConfigValue& section, const std::string& path,
               std::vector<std::string> allowed) {
  if (!section.is_map()) {
    Fail(section.location(), "'" + path + "' must be a map of keys, got '" +
                                 section.ToFlowText() + "'");
  }
  std::sort(allowed.begin(), allowed.end());
  for (const auto& [key, value] : section.members()) {
    if (!std::binary_search(allowed.begin(), allowed.end(), key)) {
      Fail(value.location(), "unknown key '" + key + "' in " + path + "; allowed: " + Join(allowed));
    }
  }
}

const ConfigValue* Present(const ConfigValue& section, const std::string& key) {
  const ConfigValue* value = section.Find(key);
  return value != nullptr && !value->is_null() ? value : nullptr;
}

const std::vector<ConfigValue>& Sequence(const ConfigValue& value, const std::string& path,
                                         bool non_empty) {
  if (value.kind() != ConfigValue::Kind::kSequence) {
    Fail(value.location(), path + ": expected a list, got '" + value.ToFlowText() + "'");
  }
  if (non_empty && value.items().empty()) Fail(value.location(), path + ": the list is empty");
  return value.items();
}

std::string ScalarString(const ConfigValue& value, const std::string& path) {
  if (value.kind() != ConfigValue::Kind::kScalar || value.scalar().empty()) {
    Fail(value.location(), path + ": expected a string, got '" + value.ToFlowText() + "'");
  }
  return value.scalar();
}

double ScalarNumber(const ConfigValue& value, const std::string& path) {
  if (value.kind() == ConfigValue::Kind::kScalar && !value.scalar().empty()) {
    char* end = nullptr;
    errno = 0;
    const double parsed = std::strtod(value.scalar().c_str(), &end);
    if (*end == '\0' && errno != ERANGE && std::isfinite(parsed)) return parsed;
  }
  Fail(value.location(), path + ": expected a finite number, got '" + value.ToFlowText() + "'");
}

Eigen::Vector2d ReadPoint(const ConfigValue& value, const std::string& path) {
  const std::vector<ConfigValue>& items = Sequence(value, path, true);
  if (items.size() != 2) {
    Fail(value.location(), path + ": expected [x, y] in metres, got '" + value.ToFlowText() + "'");
  }
  return {ScalarNumber(items[0], path + "[0]"), ScalarNumber(items[1], path + "[1]")};
}

std::string Resolve(const std::string& base_dir, const std::string& file) {
  const fs::path p(file);
  return (p.is_absolute() ? p : fs::path(base_dir) / p).lexically_normal().string();
}

void CheckName(const std::string& name, const ConfigLocation& where, const std::string& what,
               std::set<std::string>* seen) {
  if (name.empty() || name.find('/') != std::string::npos) {
    Fail(where, what + " name '" + name + "' must be non-empty and contain no '/'");
  }
  if (!seen->insert(name).second) Fail(where, "duplicate " + what + " name '" + name + "'");
}

SuiteQueries ReadQueries(const ConfigValue& section, const std::string& path) {
  CheckKeys(section, path, {"pairs", "across_home", "random"});
  SuiteQueries q;
  if (const ConfigValue* pairs = Present(section, "pairs")) {
    const std::vector<ConfigValue>& items = Sequence(*pairs, path + ".pairs", true);
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string item_path = path + ".pairs[" + std::to_string(i) + "]";
      CheckKeys(items[i], item_path, {"start", "goal"});
      const ConfigValue* start = Present(items[i], "start");
      const ConfigValue* goal = Present(items[i], "goal");
      if (start == nullptr || goal == nullptr) {
        Fail(items[i].location(), item_path + ": needs both start and goal");
      }
      q.pairs.push_back({ReadPoint(*start, item_path + ".start"),
                         ReadPoint(*goal, item_path + ".goal")});
    }
  }
  ConfigReader reader(&section, path);  // unknown keys were checked above
  q.across_home = reader.Bool("across_home", false,
                              "generated maps: one query from the first to the last room");
  if (reader.Has("random")) {
    ConfigReader random = reader.Section("random", "random reachable queries");
    q.random_count = random.Integer("count", 1, 1, 100000, "queries per map");
    q.random_seed = static_cast<std::uint64_t>(
        random.Integer("seed", 1, 0, 2147483647, "seed of the draw (combined with the map name)"));
    q.random_min_distance_m = random.Number("min_distance", 1.0, NumberRange::NonNegative(), "m",
                                            "least straight-line distance start to goal");
    q.random_radius_m = random.Number("radius", -1.0, NumberRange::NonNegative(), "m",
                                      "inflation radius of the drawing map (default: the "
                                      "largest robot.radius of the variants)");
    random.Finish();
  }
  if (q.count() == 0) Fail(section.location(), path + ": no queries (give pairs, across_home or random)");
  return q;
}

HomeGeneratorOptions ReadGenerator(const ConfigValue& section, const std::string& path) {
  HomeGeneratorOptions o;
  const HomeGeneratorOptions d;
  ConfigReader r(&section, path);
  o.width_m = r.Number("width_m", d.width_m, NumberRange::Positive(), "m", "extent along x");
  o.height_m = r.Number("height_m", d.height_m, NumberRange::Positive(), "m", "extent along y");
  o.resolution = r.Number("resolution", d.resolution, NumberRange::Positive(), "m", "cell size");
  o.wall_thickness_m =
      r.Number("wall_thickness_m", d.wall_thickness_m, NumberRange::Positive(), "m", "walls");
  o.rooms_x = r.Integer("rooms_x", d.rooms_x, 1, 100, "rooms per row");
  o.rooms_y = r.Integer("rooms_y", d.rooms_y, 1, 100, "rows of rooms");
  o.room_jitter = r.Number("room_jitter", d.room_jitter, NumberRange::Closed(0.0, 0.4), "",
                           "interior wall jitter");
  o.door_width_m = r.Number("door_width_m", d.door_width_m, NumberRange::Positive(), "m", "doors");
  o.doorway_margin_m =
      r.Number("doorway_margin_m", d.doorway_margin_m, NumberRange::NonNegative(), "m", "");
  o.obstacle_count = r.Integer("obstacle_count", d.obstacle_count, 0, 100000, "furniture");
  o.furniture_min_size_m = r.Number("furniture_min_size_m", d.furniture_min_size_m,
                                    NumberRange::Positive(), "m", "");
  o.furniture_max_size_m = r.Number("furniture_max_size_m", d.furniture_max_size_m,
                                    NumberRange::Positive(), "m", "");
  o.robot_radius_m = r.Number("robot_radius_m", d.robot_radius_m, NumberRange::NonNegative(), "m",
                              "radius kept connected");
  o.max_attempts = r.Integer("max_attempts", d.max_attempts, 1, 100000000, "placement attempts");
  r.Finish();
  std::string why;
  if (!o.IsValid(&why)) Fail(section.location(), path + ": " + why);
  return o;
}

void ReadMaps(const ConfigValue& list, const std::string& base_dir, const ConfigValue* queries,
              Suite* suite) {
  std::set<std::string> names;
  const std::vector<ConfigValue>& items = Sequence(list, "maps", true);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const ConfigValue& item = items[i];
    const std::string path = "maps[" + std::to_string(i) + "]";
    CheckKeys(item, path, {"name", "file", "generator", "seeds", "queries"});
    const ConfigValue* file = Present(item, "file");
    const ConfigValue* generator = Present(item, "generator");
    if ((file == nullptr) == (generator == nullptr)) {
      Fail(item.location(), path + ": give exactly one of 'file' and 'generator'");
    }
    const ConfigValue* own_queries = Present(item, "queries");
    if (own_queries == nullptr && queries == nullptr) {
      Fail(item.location(), path + ": no queries (a suite-level or a map-level 'queries')");
    }
    SuiteMap entry;
    entry.where = item.location();
    entry.queries = own_queries ? ReadQueries(*own_queries, path + ".queries")
                                : ReadQueries(*queries, "queries");
    const ConfigValue* name = Present(item, "name");
    if (file != nullptr) {
      if (Present(item, "seeds")) Fail(item.location(), path + ": 'seeds' needs a generator");
      entry.file = Resolve(base_dir, ScalarString(*file, path + ".file"));
      const fs::path p(entry.file);
      entry.name = name ? ScalarString(*name, path + ".name")
                        : (p.stem() == "map" ? p.parent_path().filename() : p.stem()).string();
      CheckName(entry.name, item.location(), "map", &names);
      suite->maps.push_back(entry);
      continue;
    }
    entry.generated = true;
    entry.generator = ReadGenerator(*generator, path + ".generator");
    const std::string base =
        name ? ScalarString(*name, path + ".name")
             : "home" + std::to_string(entry.generator.obstacle_count);
    std::vector<std::uint64_t> seeds = {entry.generator.seed};
    if (const ConfigValue* s = Present(item, "seeds")) {
      seeds.clear();
      for (const ConfigValue& seed : Sequence(*s, path + ".seeds", true)) {
        const double v = ScalarNumber(seed, path + ".seeds");
        if (v < 0 || v != std::floor(v) || v > 9007199254740992.0) {
          Fail(seed.location(), path + ".seeds: " + seed.scalar() +
                                    " is out of range (allowed: integers in [0, 2^53])");
        }
        seeds.push_back(static_cast<std::uint64_t>(v));
      }
    }
    for (std::uint64_t seed : seeds) {
      SuiteMap one = entry;
      one.generator.seed = seed;
      one.name = base + "_s" + std::to_string(seed);
      CheckName(one.name, item.location(), "map", &names);
      suite->maps.push_back(one);
    }
  }
}

// `set: {dotted.path: value, …}` applied to a config tree.
void ApplyOverrides(const ConfigValue* set, const std::string& path, ConfigValue* tree,
                    std::string* flow) {
  if (set == nullptr) return;
  if (!set->is_map()) Fail(set->location(), path + ": expected a map of key paths to values");
  for (const auto& [key, value] : set->members()) {
    tree->SetPath(key, value);
    *flow += (flow->empty() ? "" : ", ") + key + ": " + value.ToFlowText();
  }
}

// Loads a variant's config, applies its overrides and validates it; errors say which variant.
SuiteVariant MakeVariant(const std::string& config_file, const ConfigLocation& where,
                         const std::vector<std::pair<std::string, ConfigValue>>& overrides,
                         const ConfigValue* set, const std::string& set_path) {
  SuiteVariant v;
  v.config_file = config_file;
  try {
    ConfigValue tree = LoadConfigFile(config_file);
    ApplyOverrides(set, set_path, &tree, &v.overrides);
    for (const auto& [key, value] : overrides) {
      tree.SetPath(key, value);
      v.overrides += (v.overrides.empty() ? "" : ", ") + key + ": " + value.ToFlowText();
    }
    v.config = ReadPipelineConfig(tree);
  } catch (const ConfigError& e) {
    Fail(where, "variant from '" + config_file + "': " + e.what());
  }
  if (!v.overrides.empty()) v.overrides = "{" + v.overrides + "}";
  return v;
}

void ReadVariants(const ConfigValue& list, const std::string& base_dir, Suite* suite) {
  const std::vector<ConfigValue>& items = Sequence(list, "variants", true);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const ConfigValue& item = items[i];
    const std::string path = "variants[" + std::to_string(i) + "]";
    CheckKeys(item, path, {"config", "name", "set"});
    const ConfigValue* config = Present(item, "config");
    if (config == nullptr) Fail(item.location(), path + ".config is required (a config file)");
    SuiteVariant v = MakeVariant(Resolve(base_dir, ScalarString(*config, path + ".config")),
                                 item.location(), {}, Present(item, "set"), path + ".set");
    const ConfigValue* name = Present(item, "name");
    v.name = name ? ScalarString(*name, path + ".name") : v.config.name;
    suite->variants.push_back(std::move(v));
  }
}

std::string AxisLabel(const std::string& key) {
  const std::string suffix = ".type";
  if (key.size() > suffix.size() && key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0) {
    return key.substr(0, key.size() - suffix.size());
  }
  return key;
}

void ReadAxesBlock(const ConfigValue& block, const std::string& path, const std::string& base_dir,
                   Suite* suite) {
  CheckKeys(block, path, {"base", "name", "set", "values"});
  const ConfigValue* base = Present(block, "base");
  const ConfigValue* values = Present(block, "values");
  if (base == nullptr) Fail(block.location(), path + ".base is required (a config file)");
  if (values == nullptr || !values->is_map() || values->members().empty()) {
    Fail(block.location(), path + ".values is required: a map of key paths to lists of values");
  }
  std::vector<std::pair<std::string, const std::vector<ConfigValue>*>> axes;
  for (const auto& [key, list] : values->members()) {
    axes.emplace_back(key, &Sequence(list, path + ".values." + key, true));
  }
  const std::string file = Resolve(base_dir, ScalarString(*base, path + ".base"));
  const ConfigValue* name = Present(block, "name");
  // Odometer over the axes, the last axis fastest.
  std::vector<std::size_t> index(axes.size(), 0);
  while (true) {
    std::vector<std::pair<std::string, ConfigValue>> overrides;
    std::string label;
    for (std::size_t a = 0; a < axes.size(); ++a) {
      const ConfigValue& value = (*axes[a].second)[index[a]];
      overrides.emplace_back(axes[a].first, value);
      label += "+" + AxisLabel(axes[a].first) + "=" + value.ToFlowText();
    }
    SuiteVariant v = MakeVariant(file, block.location(), overrides, Present(block, "set"),
                                 path + ".set");
    v.name = (name ? ScalarString(*name, path + ".name") : v.config.name) + label;
    suite->variants.push_back(std::move(v));
    std::size_t a = axes.size();
    while (a > 0 && ++index[a - 1] == axes[a - 1].second->size()) index[--a] = 0;
    if (a == 0) break;
  }
}

}  // namespace

Suite ReadSuite(const ConfigValue& root, const std::string& base_dir) {
  CheckKeys(root, "suite", {"name", "repeats", "maps", "queries", "variants", "axes"});
  Suite suite;
  suite.source = root.location().file;
  ConfigReader top(&root, "suite");
  suite.name = top.String("name", "", "suite name");
  if (suite.name.empty()) Fail(root.location(), "suite.name is required");
  suite.repeats = top.Integer("repeats", 1, 1, 1000, "runs of every (variant, map, query)");

  const ConfigValue* maps = Present(root, "maps");
  if (maps == nullptr) Fail(root.location(), "suite.maps is required (a list of maps)");
  const ConfigValue* queries = Present(root, "queries");
  ReadMaps(*maps, base_dir, queries, &suite);

  const ConfigValue* variants = Present(root, "variants");
  const ConfigValue* axes = Present(root, "axes");
  if (variants == nullptr && axes == nullptr) {
    Fail(root.location(), "suite needs 'variants' and/or 'axes'");
  }
  if (variants != nullptr) ReadVariants(*variants, base_dir, &suite);
  if (axes != nullptr) {
    if (axes->kind() == ConfigValue::Kind::kSequence) {
      for (std::size_t i = 0; i < axes->items().size(); ++i) {
        ReadAxesBlock(axes->items()[i], "axes[" + std::to_string(i) + "]", base_dir, &suite);
      }
    } else {
      ReadAxesBlock(*axes, "axes", base_dir, &suite);
    }
  }
  std::set<std::string> names;
  for (const SuiteVariant& v : suite.variants) {
    CheckName(v.name, variants ? variants->location() : axes->location(), "variant", &names);
  }
  // Random queries are drawn once per map for all variants: by default on the map inflated
  // by the largest radius, so that every variant can start and end there.
  double radius = 0.0;
  for (const SuiteVariant& v : suite.variants) radius = std::max(radius, v.config.robot.radius);
  for (SuiteMap& m : suite.maps) {
    if (m.queries.random_radius_m < 0.0) m.queries.random_radius_m = radius;
    if (m.queries.across_home && !m.generated) {
      Fail(m.where, "map '" + m.name + "': across_home queries need a generated map");
    }
  }
  return suite;
}

Suite LoadSuite(const std::string& path) {
  const ConfigValue root = LoadConfigFile(path);
  return ReadSuite(root, fs::path(path).parent_path().string());
}

bool BuildSuiteMap(const SuiteMap& entry, GridMap* map, HomeEnvironment* home,
                   std::string* message) {
  *home = HomeEnvironment();
  if (!entry.generated) {
    LoadMapOptions options;
    options.ros.keep_unknown = true;  // each variant's map.unknown decides (Pipeline::Prepare)
    ReadResult<GridMap> loaded = LoadMap(entry.file, options);
    if (!loaded.ok()) {
      *message = "map '" + entry.name + "': " + loaded.message;
      return false;
    }
    *map = std::move(loaded.value);
    return true;
  }
  HomeGeneratorResult generated = GenerateHome(entry.generator);
  if (generated.status != Status::kSuccess) {
    *message = "map '" + entry.name + "': generator: " + generated.message;
    return false;
  }
  *home = std::move(generated.home);
  *map = home->map;
  return true;
}

}  // namespace trajlab
