#include "bench/runner/sweep_manifest.h"

#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bench/runner/run_row.h"
#include "bench/runner/text_hash.h"

namespace trajlab {
namespace {

std::string Path(const std::string& dir) {
  return (std::filesystem::path(dir) / kManifestFileName).string();
}

// Appends `text` and a separator no name contains.
std::uint64_t Mix(std::uint64_t hash, const std::string& text) {
  return Fnv1a64(std::string_view("\n", 1), Fnv1a64(text, hash));
}

std::string Number(double value) {
  char text[40];
  std::snprintf(text, sizeof(text), "%.17g", value);
  return text;
}

std::string Fingerprint(const Suite& suite, const std::vector<std::string>& run_ids) {
  std::uint64_t hash = Fnv1a64("");
  hash = Mix(hash, suite.name);
  for (const std::string& id : run_ids) hash = Mix(hash, id);
  for (const SuiteVariant& v : suite.variants) {
    hash = Mix(Mix(Mix(hash, v.name), v.config.name), v.overrides);
  }
  for (const SuiteMap& m : suite.maps) {
    const SuiteQueries& q = m.queries;
    hash = Mix(hash, m.name + (m.generated ? " generator" : " file ") +
                         std::filesystem::path(m.file).filename().string());
    if (m.generated) {
      hash = Mix(hash, std::to_string(m.generator.seed) + " " + Number(m.generator.width_m) +
                           " " + Number(m.generator.height_m) + " " +
                           Number(m.generator.resolution) + " " +
                           std::to_string(m.generator.obstacle_count));
    }
    hash = Mix(hash, std::to_string(q.pairs.size()) + " " + std::to_string(q.across_home) + " " +
                         std::to_string(q.random_count) + " " + std::to_string(q.random_seed) +
                         " " + Number(q.random_min_distance_m) + " " + Number(q.random_radius_m));
  }
  char text[20];
  std::snprintf(text, sizeof(text), "%016" PRIx64, hash);
  return text;
}

}  // namespace

SweepManifest MakeSweepManifest(const Suite& suite, const ShardSpec& shard) {
  SweepManifest manifest;
  manifest.suite = suite.name;
  manifest.shard = shard;
  for (const SuiteMap& m : suite.maps) {
    for (const SuiteVariant& v : suite.variants) {
      for (int q = 0; q < m.queries.count(); ++q) {
        for (int r = 0; r < suite.repeats; ++r) manifest.run_ids.push_back(RunId(v.name, m.name, q, r));
      }
    }
  }
  manifest.fingerprint = Fingerprint(suite, manifest.run_ids);
  return manifest;
}

bool WriteSweepManifest(const std::string& dir, const SweepManifest& manifest,
                        std::string* message) {
  const nlohmann::json json = {{"suite", manifest.suite},
                               {"fingerprint", manifest.fingerprint},
                               {"shard", manifest.shard.ToString()},
                               {"run_ids", manifest.run_ids}};
  // Written whole to a temporary file, then renamed: a crash never leaves half a manifest.
  const std::string path = Path(dir);
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << json.dump(1) << "\n";
    if (!out) {
      *message = "cannot write '" + temporary + "'";
      return false;
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    *message = "cannot write '" + path + "': " + ec.message();
    return false;
  }
  return true;
}

bool ReadSweepManifest(const std::string& dir, SweepManifest* manifest, bool* found,
                       std::string* message) {
  const std::string path = Path(dir);
  std::error_code ec;
  *found = std::filesystem::exists(path, ec);
  if (!*found) return true;
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json json = nlohmann::json::parse(text.str(), nullptr, false);
  const auto is_string = [&](const char* key) {
    return json.is_object() && json.contains(key) && json[key].is_string();
  };
  std::string why;
  if (!in || !is_string("suite") || !is_string("fingerprint") || !is_string("shard") ||
      !json.contains("run_ids") || !json["run_ids"].is_array() ||
      !ParseShard(json["shard"].get<std::string>(), &manifest->shard, &why)) {
    *message = "'" + path + "' is not a sweep manifest (suite, fingerprint, shard, run_ids)";
    return false;
  }
  manifest->suite = json["suite"].get<std::string>();
  manifest->fingerprint = json["fingerprint"].get<std::string>();
  manifest->run_ids.clear();
  for (const nlohmann::json& id : json["run_ids"]) {
    if (!id.is_string()) {
      *message = "'" + path + "': run_ids holds a non-string";
      return false;
    }
    manifest->run_ids.push_back(id.get<std::string>());
  }
  return true;
}

}  // namespace trajlab
