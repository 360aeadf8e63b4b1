// Exact Euclidean distance field of a GridMap, and the signed clearance built on it.
//
// Blocked means "not kFree" (occupied or unknown). Distances are between CELL CENTRES and
// are exact (no chamfer or propagation approximation): they come from the separable
// lower-envelope-of-parabolas transform of Felzenszwalb & Huttenlocher (2012), over every
// column and then every row, in integer arithmetic, with squared distances kept as exact
// integers (in cell units) until the final square root. (On the binary column input the
// envelope keeps every site, so the column pass is done as two row-order sweeps that give
// the same values; see distance_field.cc.)
//
//   DistanceToBlocked(c) = min over blocked b of |centre(c) - centre(b)|   (0 if c blocked)
//   DistanceToFree(c)    = min over free f    of |centre(c) - centre(f)|   (0 if c free)
//   (+infinity when no such cell exists)
//
// The signed field, sampled at cell centres, with r = resolution:
//   free c:    S(c) = +(DistanceToBlocked'(c) - r/2)
//   blocked c: S(c) = -(DistanceToFree(c)     - r/2)
// where DistanceToBlocked' also counts the ring of cells just outside the map as blocked
// when options.outside_is_blocked (default), i.e. it is min(DistanceToBlocked(c), distance
// from the centre to the nearest centre outside the map). So S > 0 exactly on free cells,
// S < 0 exactly on blocked cells, and the zero level lies roughly on the boundary between
// them (the edge of the map included).
//
// Error bound: let D be the true signed distance to the boundary of the union of blocked
// cell squares (plus the map's exterior when outside_is_blocked). At a cell centre the
// nearest square of a cell whose centre is at distance d lies between d - r/sqrt(2)
// (its corner) and d - r/2 (its face), hence
//   free centres:    0 <= S - D <= (sqrt(2) - 1)/2 * r  (~0.21 r; S never underestimates)
//   blocked centres: 0 <= D - S <= (sqrt(2) - 1)/2 * r.
// Clearance(p) interpolates S bilinearly; D is 1-Lipschitz, so anywhere inside the map
//   |Clearance(p) - D(p)| <= (sqrt(2) - 1)/2 * r + r/sqrt(2)  (~0.92 r).
// The bound is for the grid's own squares; how well the grid describes the real obstacles
// is the map's business.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/cell.h"
#include "core/grid_map.h"

namespace trajlab {

struct DistanceFieldOptions {
  // Treat everything outside the map as blocked in the signed field (and so in
  // Clearance): a robot cannot plan beyond the map. Does not change DistanceToBlocked,
  // which only measures to blocked cells of the map itself.
  bool outside_is_blocked = true;

  bool IsValid(std::string* why) const;
};

class DistanceField {
 public:
  DistanceField() = default;
  explicit DistanceField(const GridMap& map, const DistanceFieldOptions& options = {});

  // (Re)computes the field for `map`, reusing the buffers when the size allows: calling it
  // again for a map of the same or smaller size allocates nothing.
  void Compute(const GridMap& map, const DistanceFieldOptions& options = {});

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  const Eigen::Vector2d& origin() const { return origin_; }
  bool empty() const { return width_ == 0 || height_ == 0; }
  bool outside_is_blocked() const { return outside_is_blocked_; }
  bool InBounds(const Cell& c) const {
    return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_;
  }

  // Per cell (unchecked: callers check InBounds), in metres; see the header comment.
  double DistanceToBlocked(const Cell& c) const;
  double DistanceToFree(const Cell& c) const;
  double SignedDistance(const Cell& c) const { return signed_[Index(c)]; }

  // Squared centre distances in cell units (exact integers as doubles, +infinity when no
  // blocked/free cell exists), row-major like GridMap: what inflation thresholds against.
  const std::vector<double>& squared_cells_to_blocked() const { return squared_to_blocked_; }
  const std::vector<double>& squared_cells_to_free() const { return squared_to_free_; }
  // The signed field S at the cell centres, metres, row-major.
  const std::vector<double>& signed_distances() const { return signed_; }

  // Signed clearance at a world point in metres (negative = inside an obstacle): bilinear
  // interpolation of S between the four surrounding cell centres. In the half-cell strip
  // along the map's edge the point is clamped onto the lattice of centres (constant
  // extension outward), and with outside_is_blocked the value is also capped by the point's
  // distance to the map's edge, so that it falls continuously to 0 there (the exterior is an
  // obstacle; without the cap it would drop by r/2 across the edge). A point outside the map
  // gets min(0, Clearance(nearest map point)) minus its distance to the map, which is
  // negative. An all-free field without
  // outside_is_blocked gives +infinity; an all-blocked one -infinity; an empty field or a
  // non-finite point -infinity.
  double Clearance(const Eigen::Vector2d& world_point) const;

 private:
  std::size_t Index(const Cell& c) const {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(c.x);
  }
  // Clearance for a point inside the closed map rectangle.
  double InterpolateInside(const Eigen::Vector2d& world_point) const;
  // Squared exact EDT (cell units) of the cells for which `is_site` holds, into `out`.
  template <typename IsSite>
  void Transform(const GridMap& map, IsSite is_site, std::vector<double>* out);

  int width_ = 0;
  int height_ = 0;
  double resolution_ = 1.0;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  // Same sign and magnitude everywhere (only infinities), so interpolation is skipped.
  bool uniform_infinite_ = false;
  bool outside_is_blocked_ = true;  // the options of the last Compute

  std::vector<double> squared_to_blocked_;
  std::vector<double> squared_to_free_;
  std::vector<double> signed_;

  // Work buffers, kept between calls.
  std::vector<int> envelope_sites_;
  std::vector<std::int64_t> site_height_;
  std::vector<std::int64_t> bound_num_;
  std::vector<std::int64_t> bound_den_;
  std::vector<std::int32_t> run_;          // per column, distance to the last site seen
  std::vector<std::int32_t> column_pass_;  // distance to the nearest site in the column
};

}  // namespace trajlab
