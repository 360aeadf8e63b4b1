#include "core/map_io/movingai_map.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string_view>
#include <system_error>
#include <utility>

namespace trajlab {
namespace {

// Upper bound on each side: the benchmark's largest maps are a few thousand cells wide;
// this only guards against absurd headers before any allocation.
constexpr int kMaxSide = 1 << 16;

// Walks a text line by line, with 1-based line numbers; strips one trailing '\r' (CRLF).
class LineCursor {
 public:
  explicit LineCursor(const std::string& text) : text_(text) {}

  bool Next(std::string_view* line) {
    if (pos_ >= text_.size()) return false;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    std::string_view out = text_.substr(pos_, end - pos_);
    if (!out.empty() && out.back() == '\r') out.remove_suffix(1);
    pos_ = end + 1;
    ++line_number_;
    *line = out;
    return true;
  }
  int line_number() const { return line_number_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_number_ = 0;
};

bool IsBlank(std::string_view s) {
  for (char c : s) {
    if (c != ' ' && c != '\t') return false;
  }
  return true;
}

// Splits on runs of spaces and tabs.
std::vector<std::string_view> SplitFields(std::string_view s) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < s.size() && s[i] != ' ' && s[i] != '\t') ++i;
    if (i > start) fields.push_back(s.substr(start, i - start));
  }
  return fields;
}

bool ParseInt(std::string_view s, int* value) {
  if (s.empty()) return false;
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, *value);
  return ec == std::errc() && ptr == end;
}

bool ParseDouble(std::string_view s, double* value) {
  if (s.empty()) return false;
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, *value);
  return ec == std::errc() && ptr == end && std::isfinite(*value);
}

// Visible form of a character for messages: 'x', or a code for control bytes.
std::string Printable(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x20 && u < 0x7f) return std::string("'") + c + "'";
  static const char* kHex = "0123456789abcdef";
  return std::string("byte 0x") + kHex[u >> 4] + kHex[u & 15];
}

std::string Quote(std::string_view s) {
  constexpr std::size_t kMax = 40;
  std::string out(s.substr(0, kMax));
  if (s.size() > kMax) out += "...";
  return "'" + out + "'";
}

std::string At(const std::string& source, int line) {
  return source + ":" + std::to_string(line) + ": ";
}
std::string At(const std::string& source, int line, std::size_t column) {
  return source + ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
}

// Classifies one map character; false for a character outside the format.
bool MapCharOccupancy(char c, Occupancy* occupancy) {
  switch (c) {
    case '.':
    case 'G':
    case 'S':
      *occupancy = Occupancy::kFree;
      return true;
    case '@':
    case 'O':
    case 'T':  // trees and water are blocked for a ground robot
    case 'W':
      *occupancy = Occupancy::kOccupied;
      return true;
    default:
      return false;
  }
}

}  // namespace

ReadResult<GridMap> ParseMovingAiMap(const std::string& text, const std::string& source,
                                     std::int64_t max_cells) {
  using Result = ReadResult<GridMap>;
  LineCursor cursor(text);
  std::string_view line;

  // Header: `type octile`, `height H`, `width W` (height and width in either order), `map`.
  bool saw_type = false;
  int height = -1;
  int width = -1;
  bool saw_map = false;
  while (!saw_map && cursor.Next(&line)) {
    if (IsBlank(line)) continue;
    const std::vector<std::string_view> fields = SplitFields(line);
    const std::string_view key = fields[0];
    const int n = cursor.line_number();
    if (!saw_type) {
      if (key != "type" || fields.size() != 2) {
        return Result::Failure(Status::kInvalidInput,
                               At(source, n) + "expected the header line 'type octile', found " +
                                   Quote(line));
      }
      if (fields[1] != "octile") {
        return Result::Failure(Status::kUnsupported,
                               At(source, n) + "unsupported map type " + Quote(fields[1]) +
                                   "; only 'type octile' is supported");
      }
      saw_type = true;
    } else if (key == "height" || key == "width") {
      int value = 0;
      if (fields.size() != 2 || !ParseInt(fields[1], &value) || value <= 0 || value > kMaxSide) {
        return Result::Failure(Status::kInvalidInput,
                               At(source, n) + "expected '" + std::string(key) +
                                   " N' with an integer 1 <= N <= " + std::to_string(kMaxSide) +
                                   ", found " + Quote(line));
      }
      (key == "height" ? height : width) = value;
    } else if (key == "map" && fields.size() == 1) {
      if (height < 0 || width < 0) {
        return Result::Failure(Status::kInvalidInput,
                               At(source, n) + "'map' line before both 'height' and 'width'" +
                                   " were given");
      }
      const std::string too_large = CheckMapCells(width, height, max_cells, "max_cells");
      if (!too_large.empty()) return Result::Failure(Status::kInvalidInput, At(source, n) + too_large);
      saw_map = true;
    } else {
      return Result::Failure(Status::kInvalidInput,
                             At(source, n) + "expected a header line 'height N', 'width N' " +
                                 "or 'map', found " + Quote(line));
    }
  }
  if (!saw_map) {
    return Result::Failure(Status::kInvalidInput,
                           source + ": the file ends inside the header (expected 'type octile', " +
                               "'height N', 'width N', 'map')");
  }

  // The rows are read before the grid is allocated, so that a header claiming a large map
  // costs no more memory than the text actually holds.
  std::vector<Occupancy> cells;
  cells.reserve(std::min(static_cast<std::size_t>(width) * static_cast<std::size_t>(height),
                         text.size()));
  for (int row = 0; row < height; ++row) {
    if (!cursor.Next(&line)) {
      return Result::Failure(Status::kInvalidInput,
                             source + ": the file ends after " + std::to_string(row) + " of " +
                                 std::to_string(height) + " map rows");
    }
    const int n = cursor.line_number();
    if (line.size() != static_cast<std::size_t>(width)) {
      return Result::Failure(Status::kInvalidInput,
                             At(source, n) + "map row " + std::to_string(row) + " has " +
                                 std::to_string(line.size()) + " characters, expected width " +
                                 std::to_string(width));
    }
    for (int x = 0; x < width; ++x) {
      Occupancy occupancy;
      if (!MapCharOccupancy(line[static_cast<std::size_t>(x)], &occupancy)) {
        return Result::Failure(
            Status::kInvalidInput,
            At(source, n, static_cast<std::size_t>(x) + 1) + "unknown map character " +
                Printable(line[static_cast<std::size_t>(x)]) +
                " (expected one of . G S passable, @ O T W blocked)");
      }
      cells.push_back(occupancy);
    }
  }
  while (cursor.Next(&line)) {
    if (!IsBlank(line)) {
      return Result::Failure(Status::kInvalidInput,
                             At(source, cursor.line_number()) + "expected the end of the file " +
                                 "after " + std::to_string(height) + " map rows, found " +
                                 Quote(line));
    }
  }
  GridMap map(width, height, 1.0, Eigen::Vector2d::Zero());
  for (int row = 0; row < height; ++row) {
    for (int x = 0; x < width; ++x) {
      map.Set(Cell{x, row}, cells[static_cast<std::size_t>(row) * width + x]);
    }
  }
  return Result::Success(std::move(map));
}

ReadResult<GridMap> ReadMovingAiMap(const std::string& path, std::int64_t max_cells) {
  ReadResult<std::string> file = ReadWholeFile(path, "MovingAI map");
  if (!file.ok()) return ReadResult<GridMap>::FailureFrom(file);
  return ParseMovingAiMap(file.value, path, max_cells);
}

ReadResult<std::vector<MovingAiScenario>> ParseMovingAiScenarios(const std::string& text,
                                                                 const std::string& source) {
  using Result = ReadResult<std::vector<MovingAiScenario>>;
  LineCursor cursor(text);
  std::string_view line;

  bool saw_version = false;
  while (!saw_version && cursor.Next(&line)) {
    if (IsBlank(line)) continue;
    const std::vector<std::string_view> fields = SplitFields(line);
    double version = 0.0;
    if (fields.size() != 2 || fields[0] != "version" || !ParseDouble(fields[1], &version)) {
      return Result::Failure(Status::kInvalidInput,
                             At(source, cursor.line_number()) +
                                 "expected the first line 'version 1', found " + Quote(line));
    }
    if (version != 1.0) {
      return Result::Failure(Status::kUnsupported,
                             At(source, cursor.line_number()) + "unsupported scenario version " +
                                 Quote(fields[1]) + "; only 'version 1' is supported");
    }
    saw_version = true;
  }
  if (!saw_version) {
    return Result::Failure(Status::kInvalidInput,
                           source + ": empty scenario file (expected the first line 'version 1')");
  }

  std::vector<MovingAiScenario> scenarios;
  while (cursor.Next(&line)) {
    if (IsBlank(line)) continue;
    const int n = cursor.line_number();
    const std::vector<std::string_view> f = SplitFields(line);
    if (f.size() != 9) {
      return Result::Failure(Status::kInvalidInput,
                             At(source, n) + "expected 9 fields 'bucket map width height " +
                                 "start_x start_y goal_x goal_y optimal_length', found " +
                                 std::to_string(f.size()));
    }
    MovingAiScenario s;
    s.line = n;
    s.map_name = std::string(f[1]);
    struct IntField {
      std::size_t index;
      const char* name;
      int* target;
    };
    const IntField int_fields[] = {
        {0, "bucket", &s.bucket},    {2, "width", &s.map_width}, {3, "height", &s.map_height},
        {4, "start_x", &s.start.x},  {5, "start_y", &s.start.y}, {6, "goal_x", &s.goal.x},
        {7, "goal_y", &s.goal.y},
    };
    for (const IntField& field : int_fields) {
      if (!ParseInt(f[field.index], field.target) || *field.target < 0) {
        return Result::Failure(Status::kInvalidInput,
                               At(source, n) + "field " + std::to_string(field.index + 1) + " (" +
                                   field.name + ") must be a non-negative integer, found " +
                                   Quote(f[field.index]));
      }
    }
    if (!ParseDouble(f[8], &s.optimal_length) || s.optimal_length < 0.0) {
      return Result::Failure(Status::kInvalidInput,
                             At(source, n) + "field 9 (optimal_length) must be a non-negative " +
                                 "number, found " + Quote(f[8]));
    }
    if (s.map_width == 0 || s.map_height == 0 || s.start.x >= s.map_width ||
        s.goal.x >= s.map_width || s.start.y >= s.map_height || s.goal.y >= s.map_height) {
      return Result::Failure(Status::kInvalidInput,
                             At(source, n) + "start and goal must lie inside the declared " +
                                 std::to_string(s.map_width) + "x" +
                                 std::to_string(s.map_height) + " map");
    }
    scenarios.push_back(std::move(s));
  }
  return Result::Success(std::move(scenarios));
}

ReadResult<std::vector<MovingAiScenario>> ReadMovingAiScenarios(const std::string& path) {
  ReadResult<std::string> file = ReadWholeFile(path, "MovingAI scenario file");
  if (!file.ok()) return ReadResult<std::vector<MovingAiScenario>>::FailureFrom(file);
  return ParseMovingAiScenarios(file.value, path);
}

bool ScenarioFitsMap(const MovingAiScenario& scenario, const GridMap& map, std::string* why) {
  const std::string where = "scenario at line " + std::to_string(scenario.line) + ": ";
  if (scenario.map_width != map.width() || scenario.map_height != map.height()) {
    if (why != nullptr) {
      *why = where + "declares a " + std::to_string(scenario.map_width) + "x" +
             std::to_string(scenario.map_height) + " map, but the map is " +
             std::to_string(map.width()) + "x" + std::to_string(map.height());
    }
    return false;
  }
  if (!map.InBounds(scenario.start) || !map.InBounds(scenario.goal)) {
    if (why != nullptr) *why = where + "start or goal outside the map";
    return false;
  }
  return true;
}

}  // namespace trajlab
