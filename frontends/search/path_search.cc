#include "frontends/search/path_search.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/stopwatch.h"

namespace trajlab {

bool SearchOptions::IsValid(std::string* why) const {
  if (connectivity != 4 && connectivity != 8) {
    if (why != nullptr) {
      *why = "search connectivity must be 4 or 8, got " + std::to_string(connectivity);
    }
    return false;
  }
  return true;
}

bool PathSearch::SetOptions(const SearchOptions& options, std::string* why) {
  if (!options.IsValid(why)) return false;
  options_ = options;
  return true;
}

std::string DescribeCell(const GridMap& map, const Cell& cell) {
  const Eigen::Vector2d centre = map.CellCenter(cell);
  char text[160];
  std::snprintf(text, sizeof(text), "cell (%d, %d) at (%.6g, %.6g) m", cell.x, cell.y,
                centre.x(), centre.y());
  return text;
}

namespace {

// Empty string when `cell` can be a path end; otherwise what is wrong with it.
std::string EndpointProblem(const GridMap& map, const Cell& cell, const char* which) {
  const std::string where = std::string(which) + " " + DescribeCell(map, cell);
  if (!map.InBounds(cell)) {
    return where + " is outside the " + std::to_string(map.width()) + "x" +
           std::to_string(map.height()) + " map";
  }
  switch (map.At(cell)) {
    case Occupancy::kFree: return "";
    case Occupancy::kOccupied: return where + " is occupied";
    case Occupancy::kUnknown: return where + " is unknown (resolve unknown cells first)";
  }
  return where + " has an invalid occupancy value";
}

}  // namespace

SearchResult TimeLimitResult(const Deadline& deadline, std::size_t expansions) {
  SearchResult result;
  result.status = Status::kTimeLimit;
  char text[160];
  std::snprintf(text, sizeof(text), "time limit of %.6g s reached after %zu expansions",
                deadline.limit_s(), expansions);
  result.message = text;
  result.expansions = expansions;
  return result;
}

SearchResult PathSearch::Search(const GridMap& map, Cell start, Cell goal,
                                const Deadline& deadline) const {
  const Stopwatch stopwatch;
  SearchResult result;
  std::string why;
  if (!options_.IsValid(&why)) {
    result.status = Status::kInvalidInput;
    result.message = why;
  } else if (map.empty()) {
    result.status = Status::kInvalidInput;
    result.message = "the map is empty";
  } else if (std::string problem = EndpointProblem(map, start, "start"); !problem.empty()) {
    result.status = Status::kInvalidInput;
    result.message = problem;
  } else if (problem = EndpointProblem(map, goal, "goal"); !problem.empty()) {
    result.status = Status::kInvalidInput;
    result.message = problem;
  } else if (start == goal) {
    result.status = Status::kSuccess;
    result.cells = {start};
  } else if (deadline.Expired()) {
    result = TimeLimitResult(deadline, 0);
  } else {
    result = DoSearch(map, start, goal, deadline);
  }
  if (result.status == Status::kSuccess) {
    result.waypoints = CellCentres(map, result.cells);
    result.length = PolylineLengthCells(result.cells) * map.resolution();
  } else {
    result.cells.clear();
  }
  result.time_s = stopwatch.Seconds();
  return result;
}

double PolylineLengthCells(const std::vector<Cell>& cells) {
  long long straight = 0;  // cells of axis-aligned runs
  long long diagonal = 0;  // cells of 45° runs
  double other = 0.0;      // any-angle segments
  for (std::size_t i = 1; i < cells.size(); ++i) {
    const long long dx = std::llabs(static_cast<long long>(cells[i].x) - cells[i - 1].x);
    const long long dy = std::llabs(static_cast<long long>(cells[i].y) - cells[i - 1].y);
    if (dx == 0 || dy == 0) {
      straight += dx + dy;
    } else if (dx == dy) {
      diagonal += dx;
    } else {
      other += std::hypot(static_cast<double>(dx), static_cast<double>(dy));
    }
  }
  return static_cast<double>(straight) + static_cast<double>(diagonal) * std::sqrt(2.0) + other;
}

std::vector<Eigen::Vector2d> CellCentres(const GridMap& map, const std::vector<Cell>& cells) {
  std::vector<Eigen::Vector2d> centres;
  centres.reserve(cells.size());
  for (const Cell& cell : cells) centres.push_back(map.CellCenter(cell));
  return centres;
}

}  // namespace trajlab
