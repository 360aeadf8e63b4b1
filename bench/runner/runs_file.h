// DIR/runs.jsonl: one JSON row per finished run, appended and flushed as each run ends, so a
// crash or Ctrl-C loses nothing already finished. Readers tolerate what an interrupted
// writer leaves behind: a truncated last line (no newline) is ignored, and RepairTail cuts
// it off before new rows are appended.
#pragma once

#include <cstdio>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace trajlab {

struct RecordedRuns {
  std::vector<nlohmann::json> rows;  // in file order; a run id recorded twice keeps the last
  std::set<std::string> run_ids;
  int bad_lines = 0;         // complete lines that are not a JSON object with a run_id
  bool partial_tail = false; // the file ended inside a line
};

// Reads `path`; a missing file is no runs. False with a message only when it exists and
// cannot be read.
bool ReadRunsFile(const std::string& path, RecordedRuns* runs, std::string* message);

// Cuts a partial last line off `path` (so that the next appended row starts a line).
// `cut` says whether anything was removed. A missing file is fine.
bool RepairRunsFileTail(const std::string& path, bool* cut, std::string* message);

// Appends rows to a runs file from any number of threads; each row is written whole
// (one line) and flushed before Append returns.
class RunsWriter {
 public:
  RunsWriter() = default;
  ~RunsWriter();
  RunsWriter(const RunsWriter&) = delete;
  RunsWriter& operator=(const RunsWriter&) = delete;

  // Opens for appending (creating the file), or truncates it when `append` is false.
  bool Open(const std::string& path, bool append, std::string* message);
  // False when the write failed (disk full, ...); the row is then not recorded.
  bool Append(const nlohmann::json& row);
  // The same for a row already serialised by RowToLine (no newline).
  bool AppendLine(const std::string& line);

 private:
  std::mutex mutex_;
  std::FILE* file_ = nullptr;
};

// Serialises a row as one line (invalid UTF-8 in messages replaced, not thrown).
std::string RowToLine(const nlohmann::json& row);

}  // namespace trajlab
