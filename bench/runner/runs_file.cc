#include "bench/runner/runs_file.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace trajlab {
namespace {

// The whole file; a missing file is empty text. False only when it exists and cannot be read.
bool ReadText(const std::string& path, std::string* text, std::string* message) {
  text->clear();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return true;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *message = "cannot read '" + path + "'";
    return false;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  *text = buffer.str();
  return true;
}

}  // namespace

bool ReadRunsFile(const std::string& path, RecordedRuns* runs, std::string* message) {
  *runs = RecordedRuns();
  std::string text;
  if (!ReadText(path, &text, message)) return false;
  std::map<std::string, std::size_t> position;  // run id -> index in rows
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) {  // an interrupted write: not a row
      runs->partial_tail = true;
      break;
    }
    const std::string line = text.substr(begin, end - begin);
    begin = end + 1;
    if (line.empty()) continue;
    nlohmann::json row = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (!row.is_object() || !row.contains("run_id") || !row["run_id"].is_string()) {
      ++runs->bad_lines;
      continue;
    }
    const std::string id = row["run_id"].get<std::string>();
    const auto found = position.find(id);
    if (found != position.end()) {
      runs->rows[found->second] = std::move(row);
    } else {
      position[id] = runs->rows.size();
      runs->rows.push_back(std::move(row));
      runs->run_ids.insert(id);
    }
  }
  return true;
}

bool RepairRunsFileTail(const std::string& path, bool* cut, std::string* message) {
  *cut = false;
  std::string text;
  if (!ReadText(path, &text, message)) return false;
  if (text.empty() || text.back() == '\n') return true;
  const std::size_t last_newline = text.find_last_of('\n');
  const std::uintmax_t keep = last_newline == std::string::npos ? 0 : last_newline + 1;
  std::error_code ec;
  std::filesystem::resize_file(path, keep, ec);
  if (ec) {
    *message = "cannot truncate '" + path + "': " + ec.message();
    return false;
  }
  *cut = true;
  return true;
}

RunsWriter::~RunsWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

bool RunsWriter::Open(const std::string& path, bool append, std::string* message) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (file_ != nullptr) std::fclose(file_);
  file_ = std::fopen(path.c_str(), append ? "ab" : "wb");
  if (file_ == nullptr) {
    *message = "cannot open '" + path + "' for writing";
    return false;
  }
  return true;
}

bool RunsWriter::Append(const nlohmann::json& row) { return AppendLine(RowToLine(row)); }

bool RunsWriter::AppendLine(const std::string& row_line) {
  const std::string line = row_line + "\n";
  std::lock_guard<std::mutex> lock(mutex_);
  if (file_ == nullptr) return false;
  const bool written = std::fwrite(line.data(), 1, line.size(), file_) == line.size();
  return std::fflush(file_) == 0 && written;
}

std::string RowToLine(const nlohmann::json& row) {
  return row.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace trajlab
