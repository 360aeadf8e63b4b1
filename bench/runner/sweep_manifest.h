// DIR/sweep.json, written by `trajlab bench` before its first run: which suite and shard the
// folder holds rows of, and every run id of that suite. With it `trajlab merge` refuses
// folders of different suites or a shard given twice and lists missing runs by id, and
// `--resume` refuses to continue a folder with another suite or shard (docs/cluster.md).
#pragma once

#include <string>
#include <vector>

#include "bench/runner/shard.h"
#include "bench/runner/suite.h"

namespace trajlab {

struct SweepManifest {
  std::string suite;        // the suite's name
  // 16 hex digits: FNV-1a over the run ids in sweep order and what defines each variant
  // (config name, overrides) and map (source, generator seed and size, query kinds), so
  // that two suites with the same name but other contents differ.
  std::string fingerprint;
  ShardSpec shard;
  std::vector<std::string> run_ids;  // every run of the suite in sweep order, all shards

  bool SameSuite(const SweepManifest& other) const {
    return suite == other.suite && fingerprint == other.fingerprint;
  }
};

inline constexpr const char* kManifestFileName = "sweep.json";

// The manifest of `suite` (its run ids from the query counts, no map is built).
SweepManifest MakeSweepManifest(const Suite& suite, const ShardSpec& shard);

// DIR/sweep.json. Write: false with a message when it cannot be written. Read: `found`
// false for a folder without one (true and false with a message when it is unreadable).
bool WriteSweepManifest(const std::string& dir, const SweepManifest& manifest,
                        std::string* message);
bool ReadSweepManifest(const std::string& dir, SweepManifest* manifest, bool* found,
                       std::string* message);

}  // namespace trajlab
