#include "core/map_io/movingai_map.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/map_io/load_map.h"
#include "tests/core/temp_dir.h"

namespace trajlab {
namespace {

const std::string kDir = std::string(TRAJLAB_TEST_DATA_DIR) + "/movingai/";
const char* const kMaps[] = {"8room_000", "maze512-1-0", "random512-10-0"};

// The grid as the test reads it itself: the lines after the `map` line, '\r' stripped.
std::vector<std::string> GridRows(const std::string& bytes) {
  std::istringstream in(bytes);
  std::vector<std::string> rows;
  std::string line;
  bool in_grid = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (in_grid) rows.push_back(line);
    if (line == "map") in_grid = true;
  }
  return rows;
}

bool IsBlockedChar(char c) { return c == '@' || c == 'O' || c == 'T' || c == 'W'; }

TEST(MovingAiMap, BenchmarkMapsMatchTheirCharacters) {
  for (const char* name : kMaps) {
    SCOPED_TRACE(name);
    const std::string path = kDir + name + ".map";
    const ReadResult<GridMap> result = ReadMovingAiMap(path);
    ASSERT_TRUE(result.ok()) << result.message;
    const GridMap& map = result.value;
    EXPECT_EQ(map.width(), 512);
    EXPECT_EQ(map.height(), 512);
    EXPECT_EQ(map.resolution(), 1.0);
    EXPECT_EQ(map.origin(), Eigen::Vector2d::Zero());

    const std::vector<std::string> rows = GridRows(ReadBytes(path));
    ASSERT_EQ(rows.size(), 512u);
    std::size_t blocked = 0;
    for (int y = 0; y < 512; ++y) {
      ASSERT_EQ(rows[y].size(), 512u);
      for (int x = 0; x < 512; ++x) {
        const bool b = IsBlockedChar(rows[y][x]);
        blocked += b ? 1 : 0;
        // y = row: the file's row y is the grid's row y.
        ASSERT_EQ(map.At(Cell{x, y}), b ? Occupancy::kOccupied : Occupancy::kFree)
            << "cell " << x << "," << y;
      }
    }
    EXPECT_EQ(map.Count(Occupancy::kOccupied), blocked);
    EXPECT_EQ(map.Count(Occupancy::kUnknown), 0u);
    EXPECT_GT(blocked, 0u);
  }
}

TEST(MovingAiMap, BlockedCountsAreTheFileCharacterCounts) {
  // Counted once with `tail -n +5 X.map | tr -cd '@OTW' | wc -c`.
  const std::size_t expected[] = {55502, 131073, 26244};
  for (int i = 0; i < 3; ++i) {
    const ReadResult<GridMap> result = ReadMovingAiMap(kDir + kMaps[i] + ".map");
    ASSERT_TRUE(result.ok()) << result.message;
    EXPECT_EQ(result.value.Count(Occupancy::kOccupied), expected[i]) << kMaps[i];
  }
}

TEST(MovingAiMap, ScenariosLoadAndTheirEndpointsAreFree) {
  for (const char* name : kMaps) {
    SCOPED_TRACE(name);
    const std::string map_path = kDir + name + ".map";
    const std::string scen_path = map_path + ".scen";
    const ReadResult<GridMap> map = ReadMovingAiMap(map_path);
    const ReadResult<std::vector<MovingAiScenario>> scen = ReadMovingAiScenarios(scen_path);
    ASSERT_TRUE(map.ok()) << map.message;
    ASSERT_TRUE(scen.ok()) << scen.message;

    // One scenario per line after `version 1` (the files have no blank lines).
    const std::string bytes = ReadBytes(scen_path);
    const auto lines = static_cast<std::size_t>(std::count(bytes.begin(), bytes.end(), '\n'));
    EXPECT_EQ(scen.value.size(), lines - 1);
    for (const MovingAiScenario& s : scen.value) {
      std::string why;
      ASSERT_TRUE(ScenarioFitsMap(s, map.value, &why)) << why;
      // The benchmark only poses queries between passable cells: with x = column and
      // y = row this holds for every row, which a transposed reader would break.
      ASSERT_TRUE(map.value.IsFree(s.start)) << "line " << s.line;
      ASSERT_TRUE(map.value.IsFree(s.goal)) << "line " << s.line;
      // The octile distance is a lower bound of the optimal length (the files print ~6
      // significant digits, hence the 1e-5 relative slack).
      const double dx = std::abs(s.start.x - s.goal.x);
      const double dy = std::abs(s.start.y - s.goal.y);
      const double octile = std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy);
      ASSERT_GE(s.optimal_length, octile * (1 - 1e-5)) << "line " << s.line;
    }
  }
}

TEST(MovingAiMap, ScenarioFieldsAsWritten) {
  const ReadResult<std::vector<MovingAiScenario>> scen =
      ReadMovingAiScenarios(kDir + "random512-10-0.map.scen");
  ASSERT_TRUE(scen.ok()) << scen.message;
  // First row: "1 maps/random/random512-10-0.map 512 512 299 465 305 461 7.65685".
  const MovingAiScenario& s = scen.value.front();
  EXPECT_EQ(s.bucket, 1);
  EXPECT_EQ(s.map_name, "maps/random/random512-10-0.map");
  EXPECT_EQ(s.map_width, 512);
  EXPECT_EQ(s.map_height, 512);
  EXPECT_EQ(s.start, (Cell{299, 465}));
  EXPECT_EQ(s.goal, (Cell{305, 461}));
  EXPECT_DOUBLE_EQ(s.optimal_length, 7.65685);
  EXPECT_EQ(s.line, 2);
  // Last row: "167 ... 19 44 509 436 668.188".
  EXPECT_EQ(scen.value.back().bucket, 167);
  EXPECT_EQ(scen.value.back().goal, (Cell{509, 436}));
  EXPECT_DOUBLE_EQ(scen.value.back().optimal_length, 668.188);
}

std::string ToCrlf(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '\n') out += '\r';
    out += c;
  }
  return out;
}

TEST(MovingAiMap, CrlfLoadsIdentically) {
  TempDir dir;
  const std::string original = ReadBytes(kDir + "8room_000.map");
  const std::string crlf = ToCrlf(original);
  ASSERT_NE(crlf.find("\r\n"), std::string::npos);
  const ReadResult<GridMap> a = ReadMovingAiMap(kDir + "8room_000.map");
  const ReadResult<GridMap> b = ReadMovingAiMap(dir.Write("crlf.map", crlf));
  ASSERT_TRUE(a.ok()) << a.message;
  ASSERT_TRUE(b.ok()) << b.message;
  EXPECT_EQ(a.value.width(), b.value.width());
  EXPECT_EQ(a.value.height(), b.value.height());
  EXPECT_EQ(a.value.cells(), b.value.cells());

  const ReadResult<std::vector<MovingAiScenario>> s1 =
      ReadMovingAiScenarios(kDir + "8room_000.map.scen");
  const ReadResult<std::vector<MovingAiScenario>> s2 =
      ReadMovingAiScenarios(dir.Write("crlf.scen", ToCrlf(ReadBytes(kDir + "8room_000.map.scen"))));
  ASSERT_TRUE(s1.ok()) << s1.message;
  ASSERT_TRUE(s2.ok()) << s2.message;
  ASSERT_EQ(s1.value.size(), s2.value.size());
  for (std::size_t i = 0; i < s1.value.size(); ++i) {
    EXPECT_EQ(s1.value[i].map_name, s2.value[i].map_name);
    EXPECT_EQ(s1.value[i].goal, s2.value[i].goal);
    EXPECT_EQ(s1.value[i].optimal_length, s2.value[i].optimal_length);
  }
}

TEST(MovingAiMap, SmallMapOrientationAndCharacters) {
  TempDir dir;
  // Row 0 (y = 0) first. G, S passable; O, T, W blocked like @.
  const ReadResult<GridMap> r = ReadMovingAiMap(
      dir.Write("small.map", "type octile\nheight 3\nwidth 4\nmap\n.@GS\nOTW.\n....\n"));
  ASSERT_TRUE(r.ok()) << r.message;
  const GridMap& m = r.value;
  EXPECT_EQ(m.width(), 4);
  EXPECT_EQ(m.height(), 3);
  EXPECT_TRUE(m.IsFree(0, 0));
  EXPECT_FALSE(m.IsFree(1, 0));
  EXPECT_TRUE(m.IsFree(2, 0));
  EXPECT_TRUE(m.IsFree(3, 0));
  EXPECT_FALSE(m.IsFree(0, 1));
  EXPECT_FALSE(m.IsFree(1, 1));
  EXPECT_FALSE(m.IsFree(2, 1));
  EXPECT_TRUE(m.IsFree(3, 1));
  EXPECT_EQ(m.Count(Occupancy::kOccupied), 4u);
  // World coordinates equal cell indices (resolution 1, origin 0).
  EXPECT_EQ(m.WorldToCell(Eigen::Vector2d(1.5, 0.5)), (Cell{1, 0}));

  // LoadMap dispatches .map here.
  const ReadResult<GridMap> via_load = LoadMap(dir.Path("small.map"));
  ASSERT_TRUE(via_load.ok()) << via_load.message;
  EXPECT_EQ(via_load.value.cells(), m.cells());
}

// Each malformed input: the status and the pieces the message must contain.
struct BadInput {
  const char* label;
  const char* text;
  Status status;
  std::vector<std::string> message_parts;
};

void ExpectMapError(const BadInput& bad, bool scenario) {
  SCOPED_TRACE(bad.label);
  TempDir dir;
  const std::string path = dir.Write(scenario ? "bad.map.scen" : "bad.map", bad.text);
  Status status;
  std::string message;
  if (scenario) {
    const auto result = ReadMovingAiScenarios(path);
    status = result.status;
    message = result.message;
  } else {
    const auto result = ReadMovingAiMap(path);
    status = result.status;
    message = result.message;
  }
  EXPECT_EQ(status, bad.status) << message;
  EXPECT_NE(message.find(path), std::string::npos) << message;  // names the file
  for (const std::string& part : bad.message_parts) {
    EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
  }
}

TEST(MovingAiMap, MalformedMapsGiveSpecificErrors) {
  const BadInput cases[] = {
      {"no type line", "height 2\nwidth 2\nmap\n..\n..\n", Status::kInvalidInput,
       {":1: ", "expected the header line 'type octile'", "'height 2'"}},
      {"unsupported type", "type hex\nheight 2\nwidth 2\nmap\n..\n..\n", Status::kUnsupported,
       {":1: ", "'hex'"}},
      {"misspelt key", "type octile\nheigth 2\nwidth 2\nmap\n..\n..\n", Status::kInvalidInput,
       {":2: ", "expected a header line", "'heigth 2'"}},
      {"height not a number", "type octile\nheight two\nwidth 2\nmap\n..\n..\n",
       Status::kInvalidInput, {":2: ", "expected 'height N'", "'height two'"}},
      {"width zero", "type octile\nheight 2\nwidth 0\nmap\n..\n..\n", Status::kInvalidInput,
       {":3: ", "expected 'width N'"}},
      {"map before width", "type octile\nheight 2\nmap\n..\n..\n", Status::kInvalidInput,
       {":3: ", "before both 'height' and 'width'"}},
      {"header only", "type octile\nheight 2\nwidth 2\n", Status::kInvalidInput,
       {"ends inside the header"}},
      {"row too short", "type octile\nheight 2\nwidth 3\nmap\n...\n..\n", Status::kInvalidInput,
       {":6: ", "map row 1 has 2 characters, expected width 3"}},
      {"row too long", "type octile\nheight 2\nwidth 3\nmap\n....\n...\n", Status::kInvalidInput,
       {":5: ", "map row 0 has 4 characters, expected width 3"}},
      {"unknown character", "type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n",
       Status::kInvalidInput, {":6:2: ", "unknown map character 'x'"}},
      {"tab in a row", "type octile\nheight 1\nwidth 3\nmap\n.\t.\n", Status::kInvalidInput,
       {":5:2: ", "byte 0x09"}},
      {"missing rows", "type octile\nheight 3\nwidth 2\nmap\n..\n..\n", Status::kInvalidInput,
       {"ends after 2 of 3 map rows"}},
      {"extra rows", "type octile\nheight 1\nwidth 2\nmap\n..\n..\n", Status::kInvalidInput,
       {":6: ", "expected the end of the file after 1 map rows"}},
      // Issue 19, found 6: 65 536² cells pass the side limits but not the cell limit (10⁸),
      // which is checked before the grid is allocated.
      {"too many cells", "type octile\nheight 65536\nwidth 65536\nmap\n", Status::kInvalidInput,
       {":4: ", "65536 x 65536 = 4294967296 cells, above the limit of 100000000 cells (max_cells)"}},
  };
  for (const BadInput& bad : cases) ExpectMapError(bad, false);
}

TEST(MovingAiMap, MalformedScenariosGiveSpecificErrors) {
  const char* good_row = "0\tm.map\t4\t3\t0\t0\t3\t2\t3.82843\n";
  const BadInput cases[] = {
      {"no version", "0\tm.map\t4\t3\t0\t0\t3\t2\t3.8\n", Status::kInvalidInput,
       {":1: ", "expected the first line 'version 1'"}},
      {"version 2", "version 2\n", Status::kUnsupported, {":1: ", "'2'"}},
      {"empty file", "", Status::kInvalidInput, {"empty scenario file"}},
      {"eight fields", "version 1\n0\tm.map\t4\t3\t0\t0\t3\t2\n", Status::kInvalidInput,
       {":2: ", "expected 9 fields", "found 8"}},
      {"bad start_y", "version 1\n0\tm.map\t4\t3\t0\ty\t3\t2\t3.8\n", Status::kInvalidInput,
       {":2: ", "field 6 (start_y)", "'y'"}},
      {"negative goal", "version 1\n0\tm.map\t4\t3\t0\t0\t-3\t2\t3.8\n", Status::kInvalidInput,
       {":2: ", "field 7 (goal_x)", "'-3'"}},
      {"bad length", "version 1\n0\tm.map\t4\t3\t0\t0\t3\t2\tlong\n", Status::kInvalidInput,
       {":2: ", "field 9 (optimal_length)", "'long'"}},
      {"outside declared size", "version 1\n0\tm.map\t4\t3\t0\t3\t3\t2\t3.8\n",
       Status::kInvalidInput, {":2: ", "inside the declared 4x3 map"}},
  };
  for (const BadInput& bad : cases) ExpectMapError(bad, true);

  // A good file for contrast, with a blank line, spaces instead of tabs on one row.
  TempDir dir;
  const std::string text = std::string("version 1\n") + good_row + "\n1 m.map 4 3 1 1 2 2 1.41421\n";
  const ReadResult<std::vector<MovingAiScenario>> ok =
      ReadMovingAiScenarios(dir.Write("good.scen", text));
  ASSERT_TRUE(ok.ok()) << ok.message;
  ASSERT_EQ(ok.value.size(), 2u);
  EXPECT_EQ(ok.value[1].line, 4);
  EXPECT_EQ(ok.value[1].start, (Cell{1, 1}));
}

TEST(MovingAiMap, ScenarioSizeMismatchIsReported) {
  GridMap map(4, 4, 1.0, Eigen::Vector2d::Zero());
  MovingAiScenario s;
  s.map_width = 4;
  s.map_height = 3;
  s.line = 7;
  std::string why;
  EXPECT_FALSE(ScenarioFitsMap(s, map, &why));
  EXPECT_NE(why.find("line 7"), std::string::npos) << why;
  EXPECT_NE(why.find("4x3"), std::string::npos) << why;
  s.map_height = 4;
  EXPECT_TRUE(ScenarioFitsMap(s, map, &why));
}

TEST(MovingAiMap, MissingFileIsReported) {
  const ReadResult<GridMap> r = ReadMovingAiMap(kDir + "no_such.map");
  EXPECT_EQ(r.status, Status::kInvalidInput);
  EXPECT_NE(r.message.find("cannot open MovingAI map"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("no_such.map"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace trajlab
