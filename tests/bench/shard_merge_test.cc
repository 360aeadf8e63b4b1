// `trajlab bench --shard K/N` and `trajlab merge`: shards chosen by the run id's hash (the
// expected shards below were computed by a separate FNV-1a in Python), three shards merged
// equal to one --jobs 1 sweep except timing, and every refusal: a shard or folder given
// twice, folders of different suites, a run recorded twice with different results, a row of
// another suite, --resume with another shard; missing runs listed and filled by --resume.
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bench/commands/merge_command.h"
#include "bench/runner/shard.h"
#include "tests/bench/sweep_test_support.h"
#include "tests/core/temp_dir.h"

namespace trajlab {
namespace {

using namespace sweep_test;
namespace fs = std::filesystem;

int Merge(const std::vector<std::string>& inputs, const std::string& out_dir, std::string* log) {
  MergeArgs args;
  args.inputs = inputs;
  args.out_dir = out_dir;
  std::ostringstream out, err;
  const int code = RunMergeCommand(args, out, err);
  *log = out.str() + err.str();
  return code;
}

// The shards of the small suite's 12 runs among 3, from Python:
// fnv1a64(id.encode()) % 3 + 1 with offset 0xcbf29ce484222325 and prime 0x100000001b3.
const std::map<std::string, int> kExpectedShard = {
    {"paper/flat_s1/q0/r0", 2},             {"paper/flat_s1/q1/r0", 3},
    {"paper/flat_s1/q2/r0", 1},             {"uniform_timealloc/flat_s1/q0/r0", 1},
    {"uniform_timealloc/flat_s1/q1/r0", 1}, {"uniform_timealloc/flat_s1/q2/r0", 3},
    {"paper/flat_s2/q0/r0", 2},             {"paper/flat_s2/q1/r0", 3},
    {"paper/flat_s2/q2/r0", 3},             {"uniform_timealloc/flat_s2/q0/r0", 3},
    {"uniform_timealloc/flat_s2/q1/r0", 1}, {"uniform_timealloc/flat_s2/q2/r0", 3}};

TEST(Shard, ParsesKOverNAndRejectsTheRest) {
  ShardSpec shard;
  std::string message;
  ASSERT_TRUE(ParseShard("2/3", &shard, &message));
  EXPECT_EQ(shard.index, 2);
  EXPECT_EQ(shard.count, 3);
  EXPECT_EQ(shard.ToString(), "2/3");
  for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0", "1/100001", "-1/3", "1/3/4", "", "/"}) {
    SCOPED_TRACE(bad);
    EXPECT_FALSE(ParseShard(bad, &shard, &message));
    EXPECT_NE(message.find(std::string("--shard '") + bad + "'"), std::string::npos) << message;
  }
  EXPECT_EQ(ShardOfRun("paper/flat_s1/q0/r0", 1), 1);
  for (const auto& [id, expected] : kExpectedShard) EXPECT_EQ(ShardOfRun(id, 3), expected) << id;
}

TEST(Shard, ManyRunsAreSpreadEvenly) {
  std::vector<int> counts(8, 0);
  for (int v = 0; v < 20; ++v) {
    for (int q = 0; q < 400; ++q) {
      ++counts[ShardOfRun("variant" + std::to_string(v) + "/map/q" + std::to_string(q) + "/r0", 8) - 1];
    }
  }
  for (int c : counts) EXPECT_NEAR(c, 1000, 100);  // 8000 runs over 8 shards
}

class ShardMerge : public ::testing::Test {
 protected:
  void SetUp() override {
    suite_ = dir_.Write("small.yaml", SmallSuite(kTwoVariants));
    std::string log;
    ASSERT_EQ(Bench(suite_, dir_.Path("whole"), 1, false, &log), 0) << log;
    whole_ = Rows(dir_.Path("whole"));
    ASSERT_EQ(whole_.size(), 12u);
    for (int k = 1; k <= 3; ++k) {
      ASSERT_EQ(Bench(suite_, Shard(k), 1, false, &log, "", std::to_string(k) + "/3"), 0) << log;
    }
  }
  std::string Shard(int k) const { return dir_.Path("shard" + std::to_string(k)); }

  TempDir dir_;
  std::string suite_;
  std::map<std::string, json> whole_;
};

TEST_F(ShardMerge, ThreeShardsMergedEqualOneSweep) {
  for (int k = 1; k <= 3; ++k) {
    for (const auto& [id, row] : Rows(Shard(k))) EXPECT_EQ(kExpectedShard.at(id), k) << id;
  }
  std::string log;
  ASSERT_EQ(Merge({Shard(3), Shard(1), Shard(2)}, dir_.Path("merged"), &log), 0) << log;
  const std::map<std::string, json> merged = Rows(dir_.Path("merged"));
  ASSERT_EQ(merged.size(), whole_.size());
  for (const auto& [id, row] : whole_) {
    ASSERT_EQ(merged.count(id), 1u) << id;
    EXPECT_EQ(WithoutTiming(merged.at(id), true), WithoutTiming(row, true)) << id;
  }
  // In suite order, like the single sweep with one job.
  std::vector<std::string> merged_order, whole_order;
  for (const std::string& line : Lines(dir_.Path("merged/runs.jsonl"))) merged_order.push_back(json::parse(line)["run_id"]);
  for (const std::string& line : Lines(dir_.Path("whole/runs.jsonl"))) whole_order.push_back(json::parse(line)["run_id"]);
  EXPECT_EQ(merged_order, whole_order);
  EXPECT_TRUE(fs::exists(dir_.Path("merged/summary.md")));
  EXPECT_FALSE(fs::exists(dir_.Path("merged/missing.txt")));
  EXPECT_NE(log.find("12 of 12 runs from 3 folder(s)"), std::string::npos) << log;
}

TEST_F(ShardMerge, AShardOrFolderGivenTwiceIsRefused) {
  std::string log;
  EXPECT_EQ(Merge({Shard(1), Shard(2), Shard(1)}, dir_.Path("twice"), &log), 2);
  EXPECT_NE(log.find("given twice"), std::string::npos) << log;
  fs::copy(Shard(2), dir_.Path("copy_of_2"));
  EXPECT_EQ(Merge({Shard(1), Shard(2), dir_.Path("copy_of_2"), Shard(3)}, dir_.Path("copy"), &log), 2);
  EXPECT_NE(log.find("shard 2/3 given twice"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir_.Path("twice/runs.jsonl")));  // nothing written
  EXPECT_FALSE(fs::exists(dir_.Path("copy/runs.jsonl")));
  // Two whole sweeps of the suite are shard 1/1 twice.
  std::string unused;
  ASSERT_EQ(Bench(suite_, dir_.Path("whole_again"), 1, false, &unused), 0);
  EXPECT_EQ(Merge({dir_.Path("whole"), dir_.Path("whole_again")}, dir_.Path("wholes"), &log), 2);
  EXPECT_NE(log.find("shard 1/1 given twice"), std::string::npos) << log;
}

TEST_F(ShardMerge, ShardsOfDifferentSuitesAreRefused) {
  std::string log;
  // Another name; then the same name with other map seeds (same run count).
  const std::string renamed =
      dir_.Write("renamed.yaml", SmallSuite(kTwoVariants, "[1, 2]", 3, "other"));
  const std::string reseeded = dir_.Write("reseeded.yaml", SmallSuite(kTwoVariants, "[1, 3]"));
  const std::string reseeded_dir = dir_.Path("reseeded2");
  ASSERT_EQ(Bench(renamed, dir_.Path("renamed2"), 1, false, &log, "", "2/3"), 0) << log;
  ASSERT_EQ(Bench(reseeded, reseeded_dir, 1, false, &log, "", "2/3"), 0) << log;
  EXPECT_EQ(Merge({Shard(1), dir_.Path("renamed2"), Shard(3)}, dir_.Path("m1"), &log), 2);
  EXPECT_NE(log.find("different suites"), std::string::npos) << log;
  EXPECT_NE(log.find("'other'"), std::string::npos) << log;
  EXPECT_EQ(Merge({Shard(1), reseeded_dir, Shard(3)}, dir_.Path("m2"), &log), 2);
  EXPECT_NE(log.find("different suites"), std::string::npos) << log;
  // Shards of other splits.
  ASSERT_EQ(Bench(suite_, dir_.Path("half"), 1, false, &log, "", "2/2"), 0) << log;
  EXPECT_EQ(Merge({Shard(1), dir_.Path("half")}, dir_.Path("m3"), &log), 2);
  EXPECT_NE(log.find("different splits"), std::string::npos) << log;
  // --resume into a folder of another shard.
  EXPECT_EQ(Bench(suite_, Shard(1), 1, true, &log, "", "2/3"), 2);
  EXPECT_NE(log.find("cannot resume"), std::string::npos) << log;
  EXPECT_NE(log.find("shard 1/3"), std::string::npos) << log;
}

TEST_F(ShardMerge, ARunRecordedTwiceIsKeptOnceWhenEqualAndRefusedWhenNot) {
  // Shard 2's folder also holds shard 1's first row: once with another timing (the same
  // results), once with another snap energy.
  const std::vector<std::string> shard1 = Lines(Shard(1) + "/runs.jsonl");
  json same = json::parse(shard1.at(0));
  same["total_time_s"] = 12.5;
  same["meta"]["hostname"] = "elsewhere";
  json different = json::parse(shard1.at(0));
  ASSERT_TRUE(different["metrics"]["snap_energy"].is_number());
  different["metrics"]["snap_energy"] = different["metrics"]["snap_energy"].get<double>() * 2.0;
  const std::string id = same["run_id"];
  fs::copy(Shard(2), dir_.Path("with_same"));
  fs::copy(Shard(2), dir_.Path("with_different"));
  std::ofstream(dir_.Path("with_same/runs.jsonl"), std::ios::app) << same.dump() << "\n";
  std::ofstream(dir_.Path("with_different/runs.jsonl"), std::ios::app) << different.dump() << "\n";

  std::string log;
  ASSERT_EQ(Merge({Shard(1), dir_.Path("with_same"), Shard(3)}, dir_.Path("ok"), &log), 0) << log;
  EXPECT_NE(log.find("1 recorded twice with the same results"), std::string::npos) << log;
  EXPECT_EQ(Rows(dir_.Path("ok")).size(), 12u);  // Rows fails on a duplicate id
  EXPECT_EQ(Merge({Shard(1), dir_.Path("with_different"), Shard(3)}, dir_.Path("bad"), &log), 2);
  EXPECT_NE(log.find(id + ": '" + Shard(1) + "' and '" + dir_.Path("with_different") +
                     "' differ at metrics.snap_energy"),
            std::string::npos)
      << log;
  EXPECT_FALSE(fs::exists(dir_.Path("bad/runs.jsonl")));

  // A row that is no run of the suite.
  fs::copy(Shard(3), dir_.Path("foreign"));
  json foreign = json::parse(shard1.at(0));
  foreign["run_id"] = "paper/elsewhere/q0/r0";
  std::ofstream(dir_.Path("foreign/runs.jsonl"), std::ios::app) << foreign.dump() << "\n";
  EXPECT_EQ(Merge({Shard(1), Shard(2), dir_.Path("foreign")}, dir_.Path("f"), &log), 2);
  EXPECT_NE(log.find("row 'paper/elsewhere/q0/r0' is not a run of suite 'small'"), std::string::npos) << log;
  // A folder that is no sweep.
  EXPECT_EQ(Merge({Shard(1), dir_.Path("nowhere")}, dir_.Path("n"), &log), 2);
  EXPECT_NE(log.find("has no sweep.json"), std::string::npos) << log;
}

TEST_F(ShardMerge, MissingRunsAreListedAndResumeFillsThem) {
  std::string log;
  EXPECT_EQ(Merge({Shard(1), Shard(2)}, dir_.Path("partial"), &log), 1);
  std::set<std::string> expected_missing;
  for (const auto& [id, shard] : kExpectedShard) {
    if (shard == 3) expected_missing.insert(id);
  }
  const std::vector<std::string> listed = Lines(dir_.Path("partial/missing.txt"));
  EXPECT_EQ(std::set<std::string>(listed.begin(), listed.end()), expected_missing);
  EXPECT_EQ(listed.size(), expected_missing.size());
  for (const std::string& id : expected_missing) EXPECT_NE(log.find("  " + id + "\n"), std::string::npos) << log;
  EXPECT_EQ(Rows(dir_.Path("partial")).size(), 12u - expected_missing.size());

  // The merged folder is the whole suite: --resume runs exactly the missing runs.
  ASSERT_EQ(Bench(suite_, dir_.Path("partial"), 2, true, &log), 0) << log;
  EXPECT_NE(log.find("ran " + std::to_string(expected_missing.size()) + " "), std::string::npos) << log;
  const std::map<std::string, json> filled = Rows(dir_.Path("partial"));
  ASSERT_EQ(filled.size(), whole_.size());
  for (const auto& [id, row] : whole_) EXPECT_EQ(WithoutTiming(filled.at(id)), WithoutTiming(row)) << id;
}

}  // namespace
}  // namespace trajlab
