#include "core/home_generator.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_map>
#include <utility>

#include "core/distance_field.h"
#include "core/inflation.h"
#include "core/split_mix64.h"
#include "core/stopwatch.h"

namespace trajlab {
namespace {

// What each cell is to the generator (the map itself only knows free/occupied).
enum class Label : std::uint8_t { kFree, kWall, kFurniture, kKeepFree };

// Half-open cell rectangle [x0, x1) x [y0, y1).
struct CellRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

int MetresToCells(double metres, double resolution) {
  return static_cast<int>(std::lround(metres / resolution));
}

Eigen::AlignedBox2d ToWorld(const CellRect& r, double resolution) {
  return Eigen::AlignedBox2d(Eigen::Vector2d(r.x0 * resolution, r.y0 * resolution),
                             Eigen::Vector2d(r.x1 * resolution, r.y1 * resolution));
}

// Floods the 4-connected free component of `seed` in `cells`, stamping `label` into
// `labels`; returns the component's size. Cells already carrying `label` count as visited,
// so one label buffer serves repeated checks (fresh label each time) and whole-map
// labelling alike. `queue` must hold cells.size() entries (each cell enters once).
std::size_t FillComponent(const std::vector<Occupancy>& cells, int width, int height,
                          std::size_t seed, std::uint32_t label,
                          std::vector<std::uint32_t>* labels, std::vector<std::size_t>* queue) {
  std::uint32_t* mark = labels->data();
  std::size_t* q = queue->data();
  const std::size_t w = static_cast<std::size_t>(width);
  std::size_t head = 0;
  std::size_t tail = 0;
  q[tail++] = seed;
  mark[seed] = label;
  auto visit = [&](std::size_t j) {
    if (cells[j] == Occupancy::kFree && mark[j] != label) {
      mark[j] = label;
      q[tail++] = j;
    }
  };
  while (head < tail) {
    const std::size_t i = q[head++];
    const std::size_t x = i % w;
    const std::size_t y = i / w;
    if (x > 0) visit(i - 1);
    if (x + 1 < w) visit(i + 1);
    if (y > 0) visit(i - w);
    if (y + 1 < static_cast<std::size_t>(height)) visit(i + w);
  }
  return tail;
}

// Interior wall starts along one axis of `cells` cells with outer walls of `t` cells:
// `rooms` rooms of equal nominal size, each inner wall shifted by a uniform integer in
// [-jitter * room, +jitter * room]. Returns the rooms' [lo, hi) spans along the axis.
std::vector<std::pair<int, int>> RoomSpans(int cells, int t, int rooms, double jitter,
                                           SplitMix64* rng) {
  const int usable = cells - 2 * t - (rooms - 1) * t;  // room cells along this axis
  const int max_shift = static_cast<int>(std::floor(jitter * usable / rooms));
  std::vector<int> wall_starts;
  for (int i = 1; i < rooms; ++i) {
    const int nominal = t + (i * usable) / rooms + (i - 1) * t;
    wall_starts.push_back(nominal + static_cast<int>(rng->UniformInt(-max_shift, max_shift)));
  }
  std::vector<std::pair<int, int>> spans;
  for (int r = 0; r < rooms; ++r) {
    const int lo = r == 0 ? t : wall_starts[r - 1] + t;
    const int hi = r == rooms - 1 ? cells - t : wall_starts[r];
    spans.emplace_back(lo, hi);
  }
  return spans;
}

// The generator's working state: the map, its robot-inflated twin (kept up to date
// incrementally), per-cell labels and the flood-fill buffers, all allocated once.
class HomeBuilder {
 public:
  explicit HomeBuilder(const HomeGeneratorOptions& o)
      : options_(o),
        res_(o.resolution),
        width_(MetresToCells(o.width_m, o.resolution)),
        height_(MetresToCells(o.height_m, o.resolution)),
        wall_(std::max(1, MetresToCells(o.wall_thickness_m, o.resolution))),
        door_(std::max(1, MetresToCells(o.door_width_m, o.resolution))),
        margin_(MetresToCells(o.doorway_margin_m, o.resolution)),
        min_side_(std::max(1, MetresToCells(o.furniture_min_size_m, o.resolution))),
        max_side_(std::max(min_side_, MetresToCells(o.furniture_max_size_m, o.resolution))),
        radius_cells_(o.robot_radius_m / o.resolution),
        rng_(o.seed),
        map_(width_, height_, res_, Eigen::Vector2d::Zero()),
        labels_(map_.size(), Label::kFree),
        fill_marks_(map_.size(), 0),
        fill_queue_(map_.size()) {}

  HomeGeneratorResult Run();

 private:
  std::size_t Index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(x);
  }
  void SetWall(const CellRect& r);
  void OpenDoor(const CellRect& opening, const CellRect& keep_free);
  bool BuildRooms(std::string* why);
  bool IsConnected(const GridMap& map, std::size_t free_cells);
  bool FreeSpaceConnected();
  bool FitsAt(const CellRect& r) const;
  void Place(const CellRect& r);
  void Remove(const CellRect& r);

  const HomeGeneratorOptions& options_;
  const double res_;
  const int width_, height_, wall_, door_, margin_, min_side_, max_side_;
  const double radius_cells_;
  SplitMix64 rng_;
  GridMap map_;
  GridMap inflated_;
  std::vector<Label> labels_;
  std::size_t free_cells_ = 0;
  std::size_t inflated_free_cells_ = 0;
  std::vector<std::uint32_t> fill_marks_;
  std::uint32_t fill_label_ = 0;
  std::vector<std::size_t> fill_queue_;
  std::vector<std::size_t> newly_inflated_;  // undo list of the last Place()
  HomeEnvironment home_;
};

void HomeBuilder::SetWall(const CellRect& r) {
  for (int y = r.y0; y < r.y1; ++y) {
    for (int x = r.x0; x < r.x1; ++x) {
      labels_[Index(x, y)] = Label::kWall;
      map_.Set(Cell{x, y}, Occupancy::kOccupied);
    }
  }
}

void HomeBuilder::OpenDoor(const CellRect& opening, const CellRect& keep_free) {
  for (int y = opening.y0; y < opening.y1; ++y) {
    for (int x = opening.x0; x < opening.x1; ++x) {
      labels_[Index(x, y)] = Label::kFree;
      map_.Set(Cell{x, y}, Occupancy::kFree);
    }
  }
  // Furniture may not enter the doorway or stand right in front of it on either side.
  for (int y = std::max(keep_free.y0, wall_); y < std::min(keep_free.y1, height_ - wall_); ++y) {
    for (int x = std::max(keep_free.x0, wall_); x < std::min(keep_free.x1, width_ - wall_); ++x) {
      if (labels_[Index(x, y)] == Label::kFree) labels_[Index(x, y)] = Label::kKeepFree;
    }
  }
  home_.doorways.push_back(ToWorld(opening, res_));
}

bool HomeBuilder::BuildRooms(std::string* why) {
  const int rx = options_.rooms_x;
  const int ry = options_.rooms_y;
  const auto columns = RoomSpans(width_, wall_, rx, options_.room_jitter, &rng_);
  const auto rows = RoomSpans(height_, wall_, ry, options_.room_jitter, &rng_);
  // A door sits at least one wall thickness away from the walls crossing its wall.
  const int needed = door_ + 2 * wall_;
  for (const auto& spans : {columns, rows}) {
    for (const auto& [lo, hi] : spans) {
      if (hi - lo < needed) {
        std::ostringstream m;
        m << "a room is only " << (hi - lo) * res_ << " m wide, less than the door ("
          << door_ * res_ << " m) plus a wall thickness on each side; use fewer rooms, a "
          << "larger home or less room_jitter";
        *why = m.str();
        return false;
      }
    }
  }
  SetWall({0, 0, width_, wall_});
  SetWall({0, height_ - wall_, width_, height_});
  SetWall({0, 0, wall_, height_});
  SetWall({width_ - wall_, 0, width_, height_});
  for (int c = 1; c < rx; ++c) SetWall({columns[c - 1].second, 0, columns[c].first, height_});
  for (int r = 1; r < ry; ++r) SetWall({0, rows[r - 1].second, width_, rows[r].first});
  // One door between every pair of neighbouring rooms, so the rooms are connected.
  for (int c = 1; c < rx; ++c) {
    const int x0 = columns[c - 1].second;
    const int x1 = columns[c].first;
    for (int r = 0; r < ry; ++r) {
      const int y0 = static_cast<int>(
          rng_.UniformInt(rows[r].first + wall_, rows[r].second - wall_ - door_));
      OpenDoor({x0, y0, x1, y0 + door_}, {x0 - margin_, y0, x1 + margin_, y0 + door_});
    }
  }
  for (int r = 1; r < ry; ++r) {
    const int y0 = rows[r - 1].second;
    const int y1 = rows[r].first;
    for (int c = 0; c < rx; ++c) {
      const int x0 = static_cast<int>(
          rng_.UniformInt(columns[c].first + wall_, columns[c].second - wall_ - door_));
      OpenDoor({x0, y0, x0 + door_, y1}, {x0, y0 - margin_, x0 + door_, y1 + margin_});
    }
  }
  for (int r = 0; r < ry; ++r) {
    for (int c = 0; c < rx; ++c) {
      home_.rooms.push_back(ToWorld(
          {columns[c].first, rows[r].first, columns[c].second, rows[r].second}, res_));
    }
  }
  return true;
}

bool HomeBuilder::IsConnected(const GridMap& map, std::size_t free_cells) {
  if (free_cells == 0) return false;
  const std::vector<Occupancy>& cells = map.cells();
  const std::size_t seed = static_cast<std::size_t>(
      std::find(cells.begin(), cells.end(), Occupancy::kFree) - cells.begin());
  ++fill_label_;
  return FillComponent(cells, width_, height_, seed, fill_label_, &fill_marks_, &fill_queue_) ==
         free_cells;
}

bool HomeBuilder::FreeSpaceConnected() {
  if (!IsConnected(map_, free_cells_)) return false;
  return radius_cells_ == 0.0 || IsConnected(inflated_, inflated_free_cells_);
}

bool HomeBuilder::FitsAt(const CellRect& r) const {
  // On free, non-doorway cells, and one free cell away from every other piece so that
  // each piece stays a separate obstacle.
  for (int y = std::max(r.y0 - 1, 0); y < std::min(r.y1 + 1, height_); ++y) {
    for (int x = std::max(r.x0 - 1, 0); x < std::min(r.x1 + 1, width_); ++x) {
      const Label label = labels_[Index(x, y)];
      const bool inside = x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1;
      if (inside ? label != Label::kFree : label == Label::kFurniture) return false;
    }
  }
  return true;
}

void HomeBuilder::Place(const CellRect& r) {
  for (int y = r.y0; y < r.y1; ++y) {
    for (int x = r.x0; x < r.x1; ++x) {
      labels_[Index(x, y)] = Label::kFurniture;
      map_.Set(Cell{x, y}, Occupancy::kOccupied);
    }
  }
  free_cells_ -= static_cast<std::size_t>(r.x1 - r.x0) * static_cast<std::size_t>(r.y1 - r.y0);
  // Inflating a union is the union of the inflations, so only the cells near the new
  // rectangle can change: those whose centre is within the radius of its nearest centre.
  newly_inflated_.clear();
  const int reach = static_cast<int>(std::ceil(radius_cells_)) + 1;
  for (int y = std::max(r.y0 - reach, 0); y < std::min(r.y1 + reach, height_); ++y) {
    const int dy = std::max({r.y0 - y, 0, y - (r.y1 - 1)});
    for (int x = std::max(r.x0 - reach, 0); x < std::min(r.x1 + reach, width_); ++x) {
      const int dx = std::max({r.x0 - x, 0, x - (r.x1 - 1)});
      const Cell c{x, y};
      if (inflated_.At(c) == Occupancy::kFree &&
          WithinInflationRadius(static_cast<double>(dx * dx + dy * dy), radius_cells_)) {
        inflated_.Set(c, Occupancy::kOccupied);
        newly_inflated_.push_back(Index(x, y));
      }
    }
  }
  inflated_free_cells_ -= newly_inflated_.size();
}

void HomeBuilder::Remove(const CellRect& r) {
  for (int y = r.y0; y < r.y1; ++y) {
    for (int x = r.x0; x < r.x1; ++x) {
      labels_[Index(x, y)] = Label::kFree;
      map_.Set(Cell{x, y}, Occupancy::kFree);
    }
  }
  free_cells_ += static_cast<std::size_t>(r.x1 - r.x0) * static_cast<std::size_t>(r.y1 - r.y0);
  for (std::size_t i : newly_inflated_) inflated_.Set(inflated_.CellOf(i), Occupancy::kFree);
  inflated_free_cells_ += newly_inflated_.size();
}

HomeGeneratorResult HomeBuilder::Run() {
  HomeGeneratorResult result;
  std::string why;
  if (!BuildRooms(&why)) {
    result.message = "home generator: " + why;
    return result;
  }
  inflated_ = InflateObstacles(map_, options_.robot_radius_m, InflationCriterion::kCellCentres);
  free_cells_ = map_.Count(Occupancy::kFree);
  inflated_free_cells_ = inflated_.Count(Occupancy::kFree);
  if (!FreeSpaceConnected()) {
    std::ostringstream m;
    m << "home generator: the empty home is not connected for a robot of radius "
      << options_.robot_radius_m << " m (doors " << door_ * res_
      << " m wide); widen the doors or reduce robot_radius_m";
    result.message = m.str();
    return result;
  }

  const int count = options_.obstacle_count;
  while (static_cast<int>(home_.obstacles.size()) < count) {
    if (result.attempts >= options_.max_attempts) {
      std::ostringstream m;
      m << "home generator: placed only " << home_.obstacles.size() << " of " << count
        << " furniture obstacles in " << result.attempts << " attempts (seed "
        << options_.seed << ", " << options_.width_m << " x " << options_.height_m
        << " m): every further piece overlapped something, blocked a doorway or "
        << "disconnected the free space; lower obstacle_count or the furniture size, "
        << "or raise max_attempts";
      result.status = Status::kInfeasible;
      result.message = m.str();
      return result;
    }
    ++result.attempts;
    const int w = static_cast<int>(rng_.UniformInt(min_side_, max_side_));
    const int h = static_cast<int>(rng_.UniformInt(min_side_, max_side_));
    if (w > width_ - 2 * wall_ || h > height_ - 2 * wall_) continue;
    const int x0 = static_cast<int>(rng_.UniformInt(wall_, width_ - wall_ - w));
    const int y0 = static_cast<int>(rng_.UniformInt(wall_, height_ - wall_ - h));
    const CellRect piece{x0, y0, x0 + w, y0 + h};
    if (!FitsAt(piece)) continue;
    Place(piece);
    if (FreeSpaceConnected()) {
      home_.obstacles.push_back(ToWorld(piece, res_));
    } else {
      Remove(piece);
    }
  }
  home_.rooms_x = options_.rooms_x;
  home_.rooms_y = options_.rooms_y;
  home_.map = std::move(map_);
  result.home = std::move(home_);
  result.status = Status::kSuccess;
  return result;
}

bool CheckPositive(double value, const char* name, std::string* why) {
  if (value > 0.0 && std::isfinite(value)) return true;
  if (why != nullptr) *why = std::string(name) + " must be a positive finite number of metres";
  return false;
}

}  // namespace

bool HomeGeneratorOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& message) {
    if (why != nullptr) *why = message;
    return false;
  };
  if (!CheckPositive(width_m, "width_m", why) || !CheckPositive(height_m, "height_m", why) ||
      !CheckPositive(resolution, "resolution", why) ||
      !CheckPositive(wall_thickness_m, "wall_thickness_m", why) ||
      !CheckPositive(door_width_m, "door_width_m", why) ||
      !CheckPositive(furniture_min_size_m, "furniture_min_size_m", why) ||
      !CheckPositive(furniture_max_size_m, "furniture_max_size_m", why)) {
    return false;
  }
  if (width_m / resolution > 20000.0 || height_m / resolution > 20000.0) {
    return fail("the home is more than 20000 cells on a side; use a coarser resolution");
  }
  if (rooms_x < 1 || rooms_y < 1) return fail("rooms_x and rooms_y must be at least 1");
  if (!(room_jitter >= 0.0 && room_jitter <= 0.4)) return fail("room_jitter must be in [0, 0.4]");
  if (!(doorway_margin_m >= 0.0) || !std::isfinite(doorway_margin_m)) {
    return fail("doorway_margin_m must be a finite number >= 0");
  }
  if (!(robot_radius_m >= 0.0) || !std::isfinite(robot_radius_m)) {
    return fail("robot_radius_m must be a finite number >= 0");
  }
  if (furniture_min_size_m > furniture_max_size_m) {
    return fail("furniture_min_size_m must not exceed furniture_max_size_m");
  }
  if (obstacle_count < 0) return fail("obstacle_count must be >= 0");
  if (max_attempts < 0) return fail("max_attempts must be >= 0");
  // The smallest room the jitter can produce must still take a door plus a wall thickness
  // on each side (checked again exactly, in cells, by the generator).
  const double room_x = (width_m - (rooms_x + 1) * wall_thickness_m) / rooms_x;
  const double room_y = (height_m - (rooms_y + 1) * wall_thickness_m) / rooms_y;
  const double smallest = std::min(room_x, room_y) * (1.0 - 2.0 * room_jitter);
  if (smallest < door_width_m + 2.0 * wall_thickness_m) {
    return fail("rooms can be as small as " + std::to_string(smallest) +
                " m, too small for a door of " + std::to_string(door_width_m) +
                " m plus a wall thickness on each side");
  }
  return true;
}

HomeGeneratorResult GenerateHome(const HomeGeneratorOptions& options) {
  Stopwatch stopwatch;
  std::string why;
  if (!options.IsValid(&why)) {
    HomeGeneratorResult result;
    result.message = "home generator: invalid options: " + why;
    return result;
  }
  HomeGeneratorResult result = HomeBuilder(options).Run();
  result.time_s = stopwatch.Seconds();
  return result;
}

bool StartGoalOptions::IsValid(std::string* why) const {
  if (clearance_m >= 0.0 && std::isfinite(clearance_m)) return true;
  if (why != nullptr) *why = "clearance_m must be a finite number >= 0";
  return false;
}

StartGoalResult PickStartGoalAcrossHome(const HomeEnvironment& home,
                                        const StartGoalOptions& options) {
  StartGoalResult result;
  std::string why;
  if (!options.IsValid(&why)) {
    result.message = "start/goal: invalid options: " + why;
    return result;
  }
  const GridMap& map = home.map;
  if (map.empty()) {
    result.message = "start/goal: the home has no map";
    return result;
  }
  // Regions: the first and the last room, or two opposite quarters of a single room.
  Eigen::AlignedBox2d start_region;
  Eigen::AlignedBox2d goal_region;
  if (home.rooms.size() >= 2) {
    start_region = home.rooms.front();
    goal_region = home.rooms.back();
  } else {
    const Eigen::AlignedBox2d whole = home.rooms.empty()
                                          ? Eigen::AlignedBox2d(map.MinCorner(), map.MaxCorner())
                                          : home.rooms.front();
    const Eigen::Vector2d middle = whole.center();
    start_region = Eigen::AlignedBox2d(whole.min(), middle);
    goal_region = Eigen::AlignedBox2d(middle, whole.max());
  }

  const DistanceField field(map);
  const GridMap inflated = InflateObstacles(map, field, options.clearance_m);
  // Components of the inflated free space: label 0 = blocked, 1.. = component ids.
  std::vector<std::uint32_t> component(map.size(), 0);
  std::vector<std::size_t> queue(map.size());
  std::uint32_t components = 0;
  for (std::size_t i = 0; i < map.size(); ++i) {
    if (inflated.cells()[i] == Occupancy::kFree && component[i] == 0) {
      FillComponent(inflated.cells(), map.width(), map.height(), i, ++components, &component,
                    &queue);
    }
  }

  const double min_centre_distance = options.clearance_m + map.resolution() * std::sqrt(0.5);
  // Qualifying cells of a region, nearest to its centre first (index breaks ties).
  auto candidates = [&](const Eigen::AlignedBox2d& region) {
    std::vector<std::pair<double, std::size_t>> out;
    const Eigen::Vector2d centre = region.center();
    for (std::size_t i = 0; i < map.size(); ++i) {
      const Cell c = map.CellOf(i);
      const Eigen::Vector2d p = map.CellCenter(c);
      if (!region.contains(p) || component[i] == 0) continue;
      if (field.DistanceToBlocked(c) < min_centre_distance) continue;
      out.emplace_back((p - centre).squaredNorm(), i);
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  const auto starts = candidates(start_region);
  const auto goals = candidates(goal_region);
  std::unordered_map<std::uint32_t, std::size_t> best_goal_of_component;
  for (const auto& [distance, i] : goals) best_goal_of_component.emplace(component[i], i);
  for (const auto& [distance, i] : starts) {
    const auto goal = best_goal_of_component.find(component[i]);
    if (goal == best_goal_of_component.end()) continue;
    result.start_cell = map.CellOf(i);
    result.goal_cell = map.CellOf(goal->second);
    result.start = map.CellCenter(result.start_cell);
    result.goal = map.CellCenter(result.goal_cell);
    result.status = Status::kSuccess;
    return result;
  }
  std::ostringstream m;
  m << "start/goal: no connected pair with clearance " << options.clearance_m << " m between "
    << "the start region (" << starts.size() << " candidate cells) and the goal region ("
    << goals.size() << " candidate cells)";
  result.status = Status::kInfeasible;
  result.message = m.str();
  return result;
}

}  // namespace trajlab
