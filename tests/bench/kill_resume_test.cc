// Issue 19: a sweep killed with SIGKILL at random moments, ten times, and resumed each time
// ends with every run exactly once, each row equal (timing aside) to the row of a sweep that
// was never interrupted. The real `trajlab bench` binary is run as a child process, so the
// kill lands wherever the process happens to be: mid-plan, mid-write, between rows.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fcntl.h>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bench/runner/run_row.h"
#include "bench/pipeline/plan_json.h"
#include "core/split_mix64.h"
#include "tests/core/temp_dir.h"

namespace trajlab {
namespace {

using nlohmann::json;
const std::string kSourceDir = TRAJLAB_SOURCE_DIR;
const std::string kTool = TRAJLAB_TOOL;

// Starts `trajlab bench SUITE --out DIR --resume --jobs 2`, output discarded.
pid_t StartBench(const std::string& suite, const std::string& out_dir) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    execl(kTool.c_str(), kTool.c_str(), "bench", suite.c_str(), "--out", out_dir.c_str(),
          "--resume", "--jobs", "2", static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

int Wait(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

// Rows by run id; counts every id (a duplicate is a failure of the test's claim).
std::map<std::string, json> Rows(const std::string& path, std::map<std::string, int>* counts) {
  std::map<std::string, json> rows;
  std::istringstream in(ReadBytes(path));
  for (std::string line; std::getline(in, line);) {
    json row = json::parse(line);  // throws (fails the test) on a torn line
    const std::string id = row["run_id"];
    ++(*counts)[id];
    json flat = FlattenJson(row);
    for (auto it = flat.begin(); it != flat.end();) {
      it = IsTimingKey(it.key()) ? flat.erase(it) : std::next(it);
    }
    rows[id] = flat;
  }
  return rows;
}

TEST(KillAndResume, TenRandomSigkillsLoseAndDuplicateNothing) {
  TempDir dir;
  const std::string suite = dir.Write(
      "suite.yaml",
      "name: killed\n"
      "maps:\n"
      "  - name: flat\n"
      "    generator: {width_m: 6, height_m: 5, rooms_x: 2, rooms_y: 1, obstacle_count: 4}\n"
      "    seeds: [1, 2]\n"
      "queries:\n"
      "  random: {count: 10, seed: 11, min_distance: 2.0}\n"
      "variants:\n"
      "  - {config: " + kSourceDir + "/configs/paper.yaml}\n"
      "  - {config: " + kSourceDir + "/configs/ablations/timeopt_scale_retry.yaml}\n");
  // The reference: one uninterrupted sweep.
  const auto started = std::chrono::steady_clock::now();
  ASSERT_EQ(Wait(StartBench(suite, dir.Path("reference"))), 0);
  const double full_ms = std::chrono::duration<double, std::milli>(
                             std::chrono::steady_clock::now() - started).count();
  std::map<std::string, int> reference_counts;
  const std::map<std::string, json> reference =
      Rows(dir.Path("reference/runs.jsonl"), &reference_counts);
  ASSERT_EQ(reference.size(), 40u);

  // Ten kills, each at a random moment after the sweep has written 1–3 rows more than the
  // last one left (polled every 0.2 ms, then 0–3 ms more: mid-plan, mid-write or between
  // rows), each run resuming the last.
  SplitMix64 rng(19);
  auto count_rows = [&] {
    std::ifstream in(dir.Path("killed/runs.jsonl"));
    int lines = 0;
    for (std::string line; std::getline(in, line);) ++lines;
    return lines;
  };
  int killed = 0;
  int partial = 0;
  for (int k = 0; k < 10; ++k) {
    const int target = count_rows() + 1 + static_cast<int>(rng.UniformInt(0, 2));
    const pid_t pid = StartBench(suite, dir.Path("killed"));
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (count_rows() < target && std::chrono::steady_clock::now() < deadline &&
           waitpid(pid, nullptr, WNOHANG) == 0) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    const double extra_ms = 3.0 * rng.UniformUnit();
    std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>(extra_ms * 1000)));
    killed += kill(pid, SIGKILL) == 0 ? 1 : 0;
    Wait(pid);
    const int lines = count_rows();
    if (lines > 0 && lines < 40) ++partial;
    std::cout << "[ kill " << k << " ] at row " << target << " + " << extra_ms << " ms: "
              << lines << " rows\n";
  }
  EXPECT_GE(killed, 5);   // most kills landed while the process was running
  EXPECT_GE(partial, 3);  // and several of them mid-sweep, with some rows written
  ASSERT_EQ(Wait(StartBench(suite, dir.Path("killed"))), 0);

  std::map<std::string, int> counts;
  const std::map<std::string, json> rows = Rows(dir.Path("killed/runs.jsonl"), &counts);
  ASSERT_EQ(rows.size(), reference.size());
  for (const auto& [id, row] : reference) {
    ASSERT_EQ(counts[id], 1) << id;
    EXPECT_EQ(rows.at(id), row) << id;
  }
}

}  // namespace
}  // namespace trajlab
