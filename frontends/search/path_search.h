// The path-search interface of the planning front end (design note: PathSearch). Every
// algorithm searches the same graph: the free cells of a GridMap, 8-connected with cardinal
// cost 1 and diagonal cost √2, where a diagonal move needs BOTH side cells free (no corner
// cutting), or 4-connected with cardinal moves only. Lengths are in metres (cells × the
// map's resolution). docs/path_search.md gives the details.
//
// Thread safety: a search instance keeps mutable scratch buffers (node records, open list,
// a padded copy of the last map) that it reuses across queries, so one instance must not run
// two Search() calls at the same time: use one instance per thread. Distinct instances are
// independent.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/cell.h"
#include "core/deadline.h"
#include "core/grid_map.h"
#include "core/status.h"

namespace trajlab {

struct SearchOptions {
  // 8: cardinal and diagonal moves (cost 1 and √2 cells; a diagonal needs both side cells
  // free); 4: cardinal moves only (cost 1 cell). Heuristic: octile for 8, Manhattan for 4.
  int connectivity = 8;

  bool IsValid(std::string* why) const;
};

struct SearchResult {
  Status status = Status::kSolverError;
  std::string message;      // why, when status is not kSuccess
  // Grid searches: every cell of the path, start to goal, consecutive cells adjacent.
  // Any-angle searches (theta_star): only the vertices; each segment has line of sight.
  std::vector<Cell> cells;
  std::vector<Eigen::Vector2d> waypoints;  // centres of `cells` in world metres
  double length = 0.0;      // metres: Σ segment lengths in cells × resolution
  std::size_t expansions = 0;  // nodes taken off the open list and expanded
  double time_s = 0.0;      // wall time of the whole Search() call
};

class PathSearch {
 public:
  explicit PathSearch(const SearchOptions& options = SearchOptions()) : options_(options) {}
  virtual ~PathSearch() = default;

  // Registered name ("astar", "jps", ...).
  virtual std::string name() const = 0;

  const SearchOptions& options() const { return options_; }
  // Returns false, says why and keeps the old options when `options` is invalid.
  bool SetOptions(const SearchOptions& options, std::string* why);

  // The one entry point: validates start and goal (in the map and free, else kInvalidInput
  // naming which one and where), times the call, runs DoSearch, then fills the waypoints
  // and the length from the cells. No path: kInfeasible with a message. `deadline` (the
  // pipeline's plan.time_limit; default none): kTimeLimit, without a path, when it has passed
  // before the search or while it runs (the built-in searches check it before the first
  // expansion and at least every kDeadlineCheckInterval expansions; jps, whose expansions
  // scan whole runs, before every one).
  SearchResult Search(const GridMap& map, Cell start, Cell goal,
                      const Deadline& deadline = Deadline()) const;

  static constexpr std::size_t kDeadlineCheckInterval = 1024;

  // True every kDeadlineCheckInterval expansions (starting at 0) when the deadline passed
  // (public: the searches' free helper loops call it too).
  static bool DeadlineCheckDue(const Deadline& deadline, std::size_t expansions) {
    return expansions % kDeadlineCheckInterval == 0 && deadline.Expired();
  }

 protected:
  // Called with valid options, a non-empty map, start != goal, both free, and a deadline
  // that had not passed. Fills status, message, cells and expansions; Search() fills the
  // rest. A long search checks `deadline` (DeadlineCheckDue) and ends with
  // TimeLimitResult when it has passed.
  virtual SearchResult DoSearch(const GridMap& map, Cell start, Cell goal,
                                const Deadline& deadline) const = 0;


 private:
  SearchOptions options_;
};

// Length in cells of a polyline through cell centres (straight and diagonal runs are summed
// as integers times 1 and √2, so octile lengths come out exact to rounding of one product).
double PolylineLengthCells(const std::vector<Cell>& cells);

// Centres of `cells` in world metres.
std::vector<Eigen::Vector2d> CellCentres(const GridMap& map, const std::vector<Cell>& cells);

// The result of a search stopped by `deadline` after `expansions` (kTimeLimit, no path).
SearchResult TimeLimitResult(const Deadline& deadline, std::size_t expansions);

// "cell (3, 4) at (3.50, 4.50) m": for messages.
std::string DescribeCell(const GridMap& map, const Cell& cell);

}  // namespace trajlab
