#include "core/map_io/ros_map.h"

#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/map_io/load_map.h"
#include "core/map_io/pgm_image.h"
#include "tests/core/temp_dir.h"

namespace trajlab {
namespace {

const std::string kWorldDir = std::string(TRAJLAB_TEST_DATA_DIR) + "/rosmaps/turtlebot3_world/";
const std::string kWorldYaml = kWorldDir + "map.yaml";
const std::string kWorldPgm = kWorldDir + "map.pgm";
constexpr int kSide = 384;

// The raster of an 8-bit single-image P5 file is its last W*H bytes: read that way, the
// test does not depend on the header parser under test.
std::vector<std::uint8_t> WorldRaster() {
  const std::string bytes = ReadBytes(kWorldPgm);
  const std::size_t n = static_cast<std::size_t>(kSide) * kSide;
  EXPECT_GT(bytes.size(), n);
  EXPECT_EQ(bytes.substr(0, 2), "P5");
  return std::vector<std::uint8_t>(bytes.end() - static_cast<long>(n), bytes.end());
}

// map.yaml's thresholds, applied by hand: p = (255 - v) / 255.
Occupancy ByHand(std::uint8_t v, bool negate = false) {
  const double p = negate ? v / 255.0 : (255 - v) / 255.0;
  if (p > 0.65) return Occupancy::kOccupied;
  if (p < 0.196) return Occupancy::kFree;
  return Occupancy::kUnknown;
}

TEST(RosMap, TurtlebotWorldGeometryAndCounts) {
  RosMapOptions trinary;
  trinary.keep_unknown = true;
  const ReadResult<GridMap> r = ReadRosMap(kWorldYaml, trinary);
  ASSERT_TRUE(r.ok()) << r.message;
  const GridMap& map = r.value;
  EXPECT_EQ(map.width(), 384);
  EXPECT_EQ(map.height(), 384);
  EXPECT_DOUBLE_EQ(map.resolution(), 0.05);
  EXPECT_DOUBLE_EQ(map.origin().x(), -10.0);
  EXPECT_DOUBLE_EQ(map.origin().y(), -10.0);
  EXPECT_NEAR(map.MaxCorner().x(), -10.0 + 384 * 0.05, 1e-12);

  // Independent count from the raw bytes, and every cell at its flipped place.
  const std::vector<std::uint8_t> raster = WorldRaster();
  std::size_t counts[3] = {0, 0, 0};
  for (int row = 0; row < kSide; ++row) {
    for (int col = 0; col < kSide; ++col) {
      const Occupancy expected = ByHand(raster[static_cast<std::size_t>(row) * kSide + col]);
      ++counts[static_cast<int>(expected)];
      ASSERT_EQ(map.At(Cell{col, kSide - 1 - row}), expected) << "image row " << row << " col " << col;
    }
  }
  EXPECT_EQ(map.Count(Occupancy::kFree), counts[0]);
  EXPECT_EQ(map.Count(Occupancy::kOccupied), counts[1]);
  EXPECT_EQ(map.Count(Occupancy::kUnknown), counts[2]);
  // The same numbers computed once with numpy (pixel values 0: 870, 205: 138683, 254: 7903):
  //   a = frombuffer(data[-384*384:], uint8); p = (255 - a) / 255
  //   (p > 0.65).sum() = 870, (p < 0.196).sum() = 7903, the rest 138683.
  EXPECT_EQ(map.Count(Occupancy::kOccupied), 870u);
  EXPECT_EQ(map.Count(Occupancy::kFree), 7903u);
  EXPECT_EQ(map.Count(Occupancy::kUnknown), 138683u);

  // The first black pixel in file order is image row 132, column 178 (numpy argwhere):
  // it is the cell (178, 383 - 132) and its centre is at world (x, y) below.
  EXPECT_EQ(raster[132 * kSide + 178], 0);
  EXPECT_EQ(map.At(Cell{178, 251}), Occupancy::kOccupied);
  const Eigen::Vector2d centre = map.CellCenter(Cell{178, 251});
  EXPECT_NEAR(centre.x(), -10.0 + 178.5 * 0.05, 1e-12);
  EXPECT_NEAR(centre.y(), -10.0 + 251.5 * 0.05, 1e-12);
}

TEST(RosMap, UnknownPolicy) {
  const ReadResult<GridMap> by_default = ReadRosMap(kWorldYaml);
  ASSERT_TRUE(by_default.ok()) << by_default.message;
  EXPECT_EQ(by_default.value.Count(Occupancy::kUnknown), 0u);
  EXPECT_EQ(by_default.value.Count(Occupancy::kOccupied), 870u + 138683u);
  EXPECT_EQ(by_default.value.Count(Occupancy::kFree), 7903u);

  RosMapOptions optimistic;
  optimistic.unknown_policy = UnknownPolicy::kFree;
  const ReadResult<GridMap> free = ReadRosMap(kWorldYaml, optimistic);
  ASSERT_TRUE(free.ok()) << free.message;
  EXPECT_EQ(free.value.Count(Occupancy::kOccupied), 870u);
  EXPECT_EQ(free.value.Count(Occupancy::kFree), 7903u + 138683u);

  // LoadMap dispatches .yaml and passes the options through.
  LoadMapOptions load;
  load.ros = optimistic;
  const ReadResult<GridMap> via_load = LoadMap(kWorldYaml, load);
  ASSERT_TRUE(via_load.ok()) << via_load.message;
  EXPECT_EQ(via_load.value.cells(), free.value.cells());
}

std::string WorldYamlWith(const std::string& image, const std::string& extra_lines) {
  return "image: " + image + "\nresolution: 0.05\norigin: [-10.0, -10.0, 0.0]\n" +
         extra_lines;
}

TEST(RosMap, NegateAndRelativeOrAbsoluteImagePaths) {
  TempDir dir;
  // Absolute image path, negate: 1 (white is occupied).
  const std::string yaml = dir.Write(
      "negate.yaml",
      WorldYamlWith(kWorldPgm, "negate: 1\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"));
  RosMapOptions trinary;
  trinary.keep_unknown = true;
  const ReadResult<GridMap> r = ReadRosMap(yaml, trinary);
  ASSERT_TRUE(r.ok()) << r.message;
  const std::vector<std::uint8_t> raster = WorldRaster();
  std::size_t occupied = 0;
  for (std::uint8_t v : raster) occupied += ByHand(v, true) == Occupancy::kOccupied ? 1 : 0;
  EXPECT_EQ(r.value.Count(Occupancy::kOccupied), occupied);
  EXPECT_EQ(r.value.Count(Occupancy::kFree), 870u);  // the black pixels

  // A path relative to the YAML's folder, not to the working directory.
  dir.Write("images/copy.pgm", ReadBytes(kWorldPgm));
  const std::string nested = dir.Write(
      "maps/nested.yaml",
      WorldYamlWith("../images/copy.pgm", "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"));
  const ReadResult<RosMapYaml> meta = ReadRosMapYaml(nested);
  ASSERT_TRUE(meta.ok()) << meta.message;
  EXPECT_EQ(meta.value.image_path, dir.Path("images/copy.pgm"));
  const ReadResult<GridMap> relative = ReadRosMap(nested, trinary);
  ASSERT_TRUE(relative.ok()) << relative.message;
  EXPECT_EQ(relative.value.Count(Occupancy::kOccupied), 870u);
}

// A 3x2 image as P5 and as P2 (with comments wherever the header allows them).
const std::uint8_t kSmallPixels[6] = {0, 128, 255, 254, 205, 10};

std::string SmallP5() {
  std::string s = "P5\n# a comment\n3 2\n255\n";
  for (std::uint8_t v : kSmallPixels) s += static_cast<char>(v);
  return s;
}

TEST(RosMap, AsciiAndBinaryPgmAgree) {
  TempDir dir;
  const std::string p2 =
      "P2 # after the magic\n# own line\n3 # between width and height\n2\n#before maxval\n255\n"
      "0 128 255\n254\t205 10\n";
  const ReadResult<PgmImage> a = ReadPgm(dir.Write("a.pgm", p2));
  const ReadResult<PgmImage> b = ReadPgm(dir.Write("b.pgm", SmallP5()));
  ASSERT_TRUE(a.ok()) << a.message;
  ASSERT_TRUE(b.ok()) << b.message;
  EXPECT_EQ(a.value.width, 3);
  EXPECT_EQ(a.value.height, 2);
  EXPECT_EQ(a.value.pixels, b.value.pixels);
  EXPECT_EQ(b.value.pixels, std::vector<std::uint8_t>(kSmallPixels, kSmallPixels + 6));
  EXPECT_EQ(b.value.At(1, 1), 205);

  // Through a YAML: top image row is y = 1.
  const std::string yaml =
      dir.Write("small.yaml", "image: a.pgm\nresolution: 0.5\norigin: [1, 2, 0]\nnegate: 0\n"
                              "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  RosMapOptions trinary;
  trinary.keep_unknown = true;
  const ReadResult<GridMap> m = ReadRosMap(yaml, trinary);
  ASSERT_TRUE(m.ok()) << m.message;
  EXPECT_EQ(m.value.At({0, 1}), Occupancy::kOccupied);  // v = 0
  EXPECT_EQ(m.value.At({1, 1}), Occupancy::kUnknown);   // p = 0.498
  EXPECT_EQ(m.value.At({2, 1}), Occupancy::kFree);      // v = 255
  EXPECT_EQ(m.value.At({0, 0}), Occupancy::kFree);      // v = 254, p = 0.0039
  EXPECT_EQ(m.value.At({1, 0}), Occupancy::kUnknown);   // v = 205, p = 0.196: not < 0.196
  EXPECT_EQ(m.value.At({2, 0}), Occupancy::kOccupied);  // v = 10, p = 0.96
  EXPECT_EQ(m.value.WorldToCell(Eigen::Vector2d(1.1, 2.9)), (Cell{0, 1}));
}

TEST(RosMap, ModesAndMaxval) {
  RosMapYaml yaml;  // thresholds 0.65 / 0.196
  // trinary and scale classify alike.
  for (RosMapMode mode : {RosMapMode::kTrinary, RosMapMode::kScale}) {
    yaml.mode = mode;
    EXPECT_EQ(ClassifyRosPixel(0, 255, yaml), Occupancy::kOccupied);
    EXPECT_EQ(ClassifyRosPixel(100, 255, yaml), Occupancy::kUnknown);  // p = 0.608
    EXPECT_EQ(ClassifyRosPixel(89, 255, yaml), Occupancy::kOccupied);  // p = 0.651
    EXPECT_EQ(ClassifyRosPixel(250, 255, yaml), Occupancy::kFree);
  }
  // raw: the value is an occupancy percentage; above 100 is unknown.
  yaml.mode = RosMapMode::kRaw;
  EXPECT_EQ(ClassifyRosPixel(0, 255, yaml), Occupancy::kFree);
  EXPECT_EQ(ClassifyRosPixel(19, 255, yaml), Occupancy::kFree);      // 0.19 < 0.196
  EXPECT_EQ(ClassifyRosPixel(50, 255, yaml), Occupancy::kUnknown);
  EXPECT_EQ(ClassifyRosPixel(66, 255, yaml), Occupancy::kOccupied);  // 0.66 > 0.65
  EXPECT_EQ(ClassifyRosPixel(100, 255, yaml), Occupancy::kOccupied);
  EXPECT_EQ(ClassifyRosPixel(101, 255, yaml), Occupancy::kUnknown);
  EXPECT_EQ(ClassifyRosPixel(255, 255, yaml), Occupancy::kUnknown);
  yaml.negate = true;  // q = 255 - v
  EXPECT_EQ(ClassifyRosPixel(255, 255, yaml), Occupancy::kFree);
  EXPECT_EQ(ClassifyRosPixel(155, 255, yaml), Occupancy::kOccupied);
  // maxval 15 scales to 8 bits: 15 -> 255 (white), 0 -> 0.
  yaml = RosMapYaml();
  EXPECT_EQ(ClassifyRosPixel(15, 15, yaml), Occupancy::kFree);
  EXPECT_EQ(ClassifyRosPixel(0, 15, yaml), Occupancy::kOccupied);
  EXPECT_EQ(ClassifyRosPixel(8, 15, yaml), Occupancy::kUnknown);  // 136 -> p = 0.467

  TempDir dir;
  dir.Write("raw.pgm", "P2\n5 1\n255\n0 50 100 101 255\n");
  const std::string raw = dir.Write(
      "raw.yaml", "image: raw.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\n"
                  "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: raw\n");
  RosMapOptions trinary;
  trinary.keep_unknown = true;
  const ReadResult<GridMap> m = ReadRosMap(raw, trinary);
  ASSERT_TRUE(m.ok()) << m.message;
  const Occupancy expected[] = {Occupancy::kFree, Occupancy::kUnknown, Occupancy::kOccupied,
                                Occupancy::kUnknown, Occupancy::kUnknown};
  for (int x = 0; x < 5; ++x) EXPECT_EQ(m.value.At({x, 0}), expected[x]) << x;
}

// --- malformed inputs -----------------------------------------------------------------

void ExpectContains(const std::string& message, const std::vector<std::string>& parts) {
  for (const std::string& part : parts) {
    EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
  }
}

struct BadPgm {
  const char* label;
  std::string bytes;
  Status status;
  std::vector<std::string> parts;
};

TEST(RosMap, MalformedPgmGivesSpecificErrors) {
  std::string truncated = SmallP5();
  truncated.pop_back();
  const BadPgm cases[] = {
      {"bad magic", "P6\n3 2\n255\n" + std::string(18, 'x'), Status::kUnsupported,
       {"byte 0", "expected the PGM magic number 'P5' (binary) or 'P2' (ASCII)", "'P' '6'",
        "only grayscale"}},
      {"not netpbm", "GIF89a...", Status::kInvalidInput, {"byte 0", "'G' 'I'"}},
      {"empty", "", Status::kInvalidInput, {"an empty file"}},
      {"truncated binary", truncated, Status::kInvalidInput,
       {"truncated pixel data", "3x2 = 6 bytes", "found 5"}},
      {"maxval 65535", "P5\n3 2\n65535\n" + std::string(12, '\0'), Status::kUnsupported,
       {"line 3", "maxval 65535 > 255", "8-bit"}},
      {"maxval 0", "P5\n3 2\n0\n" + std::string(6, '\0'), Status::kInvalidInput,
       {"maxval 0 is outside"}},
      {"width not a number", "P5\n# c\nabc 2\n255\n", Status::kInvalidInput,
       {"line 3", "expected the image width (a decimal integer), found 'a'"}},
      {"missing height", "P5\n3", Status::kInvalidInput,
       {"the file ends where the image height was expected"}},
      {"no raster", "P5\n3 2\n255", Status::kInvalidInput, {"ends right after maxval"}},
      {"value above maxval", "P2\n2 1\n15\n3 16\n", Status::kInvalidInput,
       {"byte 12", "pixel value 16 exceeds maxval 15"}},
      {"junk in ascii raster", "P2\n2 1\n255\n3 x\n", Status::kInvalidInput,
       {"byte 13", "expected a pixel value (a decimal integer), found 'x'"}},
  };
  TempDir dir;
  for (const BadPgm& bad : cases) {
    SCOPED_TRACE(bad.label);
    const std::string path = dir.Write("bad.pgm", bad.bytes);
    const ReadResult<PgmImage> r = ReadPgm(path);
    EXPECT_EQ(r.status, bad.status) << r.message;
    EXPECT_NE(r.message.find(path), std::string::npos) << r.message;
    ExpectContains(r.message, bad.parts);
  }
  // Truncated ASCII data: 5 of 6 values.
  const std::string path = dir.Write("short.pgm", "P2\n3 2\n255\n1 2 3 4 5            \n");
  const ReadResult<PgmImage> r = ReadPgm(path);
  EXPECT_EQ(r.status, Status::kInvalidInput);
  ExpectContains(r.message, {"truncated pixel data: found 5 of the expected 6"});
  // Too short to hold the values at all.
  const ReadResult<PgmImage> tiny = ReadPgm(dir.Write("tiny.pgm", "P2\n300 300\n255\n1 2 3\n"));
  EXPECT_EQ(tiny.status, Status::kInvalidInput);
  ExpectContains(tiny.message, {"truncated pixel data", "90000"});
}

const char* const kRequiredKeys[] = {"image",  "resolution",      "origin",
                                     "negate", "occupied_thresh", "free_thresh"};

std::string GoodYaml(const std::string& skip_key = "") {
  const std::pair<const char*, const char*> lines[] = {
      {"image", "image: tiny.pgm"},          {"resolution", "resolution: 0.05"},
      {"origin", "origin: [-1.0, -2.0, 0.0]"}, {"negate", "negate: 0"},
      {"occupied_thresh", "occupied_thresh: 0.65"}, {"free_thresh", "free_thresh: 0.196"}};
  std::string out;
  for (const auto& [key, line] : lines) {
    if (skip_key != key) out += std::string(line) + "\n";
  }
  return out;
}

// GoodYaml() with one line replaced by `replacement` (the key's line number is kept).
std::string YamlWithLine(const std::string& key, const std::string& replacement) {
  std::string yaml = GoodYaml();
  const std::size_t start = yaml.find(key + ":");
  const std::size_t end = yaml.find('\n', start);
  return yaml.replace(start, end - start, replacement);
}

TEST(RosMap, MapsAboveTheCellLimitAreRejectedNamingTheKey) {
  TempDir dir;
  dir.Write("tiny.pgm", SmallP5());
  const std::string path = dir.Write("tiny.yaml", GoodYaml());
  const ReadResult<GridMap> fits = ReadRosMap(path);
  ASSERT_TRUE(fits.ok()) << fits.message;
  RosMapOptions options;
  options.max_cells = static_cast<std::int64_t>(fits.value.size()) - 1;
  const ReadResult<GridMap> r = ReadRosMap(path, options);
  EXPECT_EQ(r.status, Status::kInvalidInput);
  ExpectContains(r.message, {"cells, above the limit of " + std::to_string(options.max_cells) +
                                 " cells (max_cells)"});
  options.max_cells = static_cast<std::int64_t>(fits.value.size());
  EXPECT_TRUE(ReadRosMap(path, options).ok());
}

TEST(RosMap, MissingKeysAreNamed) {
  TempDir dir;
  dir.Write("tiny.pgm", SmallP5());
  ASSERT_TRUE(ReadRosMap(dir.Write("good.yaml", GoodYaml())).ok());
  for (const char* key : kRequiredKeys) {
    SCOPED_TRACE(key);
    const std::string path = dir.Write("missing.yaml", GoodYaml(key));
    const ReadResult<GridMap> r = ReadRosMap(path);
    EXPECT_EQ(r.status, Status::kInvalidInput);
    ExpectContains(r.message, {path + ": ", std::string("missing required key '") + key + "'"});
  }
}

struct BadYaml {
  const char* label;
  std::string text;
  Status status;
  std::vector<std::string> parts;
};

TEST(RosMap, MalformedYamlGivesSpecificErrors) {
  const BadYaml cases[] = {
      // Line numbers: image 1, resolution 2, origin 3, negate 4, occupied 5, free 6.
      {"resolution not a number", YamlWithLine("resolution", "resolution: \"abc\""),
       Status::kInvalidInput, {":2:13: ", "key 'resolution' must be a finite number", "'abc'"}},
      {"resolution negative", YamlWithLine("resolution", "resolution: -0.05"),
       Status::kInvalidInput, {":2:", "must be between 1e-06 and 1000 metres per cell"}},
      // Issue 19, found 6: what no map can be.
      {"resolution 1e-300", YamlWithLine("resolution", "resolution: 1e-300"),
       Status::kInvalidInput, {":2:13: ", "key 'resolution' must be between 1e-06 and 1000", "'1e-300'"}},
      {"resolution 1e4", YamlWithLine("resolution", "resolution: 1e4"),
       Status::kInvalidInput, {":2:", "key 'resolution'", "'1e4'"}},
      {"origin 1e308", YamlWithLine("origin", "origin: [1e308, -2.0, 0.0]"),
       Status::kInvalidInput, {":3:", "key 'origin' must have |x|, |y| <= 1e+08 m", "origin[0] = '1e308'"}},
      {"origin y -1e9", YamlWithLine("origin", "origin: [0.0, -1e9, 0.0]"),
       Status::kInvalidInput, {":3:", "origin[1] = '-1e9'"}},
      {"resolution a list", YamlWithLine("resolution", "resolution: [1, 2]"),
       Status::kInvalidInput, {":2:", "found a list of 2"}},
      {"origin with 2 entries", YamlWithLine("origin", "origin: [-1.0, -2.0]"),
       Status::kInvalidInput, {":3:9: ", "key 'origin' must be a list of 3 numbers", "a list of 2"}},
      {"origin a scalar", YamlWithLine("origin", "origin: 5"), Status::kInvalidInput,
       {":3:", "list of 3 numbers", "found '5'"}},
      {"origin entry text", YamlWithLine("origin", "origin: [-1.0, south, 0.0]"),
       Status::kInvalidInput, {":3:", "origin[1] (y)", "'south'"}},
      {"origin yaw", YamlWithLine("origin", "origin: [-1.0, -2.0, 0.5]"), Status::kUnsupported,
       {":3:", "yaw 0.5", "not supported"}},
      {"negate 2", YamlWithLine("negate", "negate: 2"), Status::kInvalidInput,
       {":4:", "key 'negate' must be 0 or 1", "'2'"}},
      {"free above occupied", YamlWithLine("free_thresh", "free_thresh: 0.7"),
       Status::kInvalidInput, {":6:", "free_thresh (0.7) must be smaller than occupied_thresh (0.65)"}},
      {"free equals occupied", YamlWithLine("free_thresh", "free_thresh: 0.65"),
       Status::kInvalidInput, {"must be smaller than occupied_thresh"}},
      {"occupied above 1", YamlWithLine("occupied_thresh", "occupied_thresh: 1.5"),
       Status::kInvalidInput, {":5:", "key 'occupied_thresh' must lie in [0, 1]", "'1.5'"}},
      {"free below 0", YamlWithLine("free_thresh", "free_thresh: -0.1"), Status::kInvalidInput,
       {":6:", "key 'free_thresh' must lie in [0, 1]", "'-0.1'"}},
      {"threshold text", YamlWithLine("occupied_thresh", "occupied_thresh: high"),
       Status::kInvalidInput, {":5:", "occupied_thresh", "'high'"}},
      {"unknown mode", GoodYaml() + "mode: fancy\n", Status::kInvalidInput,
       {":7:", "key 'mode' must be one of trinary, scale, raw", "'fancy'"}},
      {"image a list", YamlWithLine("image", "image: [a, b]"), Status::kInvalidInput,
       {":1:", "key 'image' must be a file name"}},
      {"not a mapping", "- just\n- a list\n", Status::kInvalidInput,
       {"expected a YAML mapping", "found a list"}},
      {"syntax error", YamlWithLine("origin", "origin: [1, 2, 0"), Status::kInvalidInput,
       {"YAML error"}},
  };
  TempDir dir;
  dir.Write("tiny.pgm", SmallP5());
  for (const BadYaml& bad : cases) {
    SCOPED_TRACE(bad.label);
    const std::string path = dir.Write("bad.yaml", bad.text);
    const ReadResult<GridMap> r = ReadRosMap(path);
    EXPECT_EQ(r.status, bad.status) << r.message;
    EXPECT_EQ(r.message.rfind(path, 0), 0u) << "message must start with the file: " << r.message;
    ExpectContains(r.message, bad.parts);
  }
}

TEST(RosMap, MissingFilesAreNamed) {
  TempDir dir;
  const std::string yaml = dir.Write("map.yaml", YamlWithLine("image", "image: nowhere.pgm"));
  const ReadResult<GridMap> r = ReadRosMap(yaml);
  EXPECT_EQ(r.status, Status::kInvalidInput);
  ExpectContains(r.message, {"cannot open PGM image '" + dir.Path("nowhere.pgm") + "'",
                             "No such file", "the image named by '" + yaml + "'"});

  const ReadResult<GridMap> no_yaml = ReadRosMap(dir.Path("absent.yaml"));
  EXPECT_EQ(no_yaml.status, Status::kInvalidInput);
  ExpectContains(no_yaml.message, {"cannot open ROS map YAML", "absent.yaml"});

  // A broken image below a good YAML: the PGM's own message, then which YAML named it.
  dir.Write("tiny.pgm", "P5\n3 2\n255\nab");
  const ReadResult<GridMap> broken = ReadRosMap(dir.Write("good.yaml", GoodYaml()));
  EXPECT_EQ(broken.status, Status::kInvalidInput);
  ExpectContains(broken.message, {"tiny.pgm", "truncated pixel data", "good.yaml"});
}

TEST(LoadMap, RejectsUnknownExtensions) {
  const ReadResult<GridMap> r = LoadMap("maps/office.png");
  EXPECT_EQ(r.status, Status::kInvalidInput);
  ExpectContains(r.message, {"'maps/office.png'", "'.png'", ".yaml/.yml", ".map"});
  MapFormat format;
  EXPECT_TRUE(MapFormatOf("A/B.YML", &format, nullptr));
  EXPECT_EQ(format, MapFormat::kRosYaml);
  EXPECT_TRUE(MapFormatOf("x.map", &format, nullptr));
  EXPECT_EQ(format, MapFormat::kMovingAi);
  std::string why;
  EXPECT_FALSE(MapFormatOf("noextension", &format, &why));
  EXPECT_NE(why.find("supported"), std::string::npos);
}

}  // namespace
}  // namespace trajlab
