#include "core/distance_field.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace trajlab {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr std::int64_t kNoSite = std::numeric_limits<std::int64_t>::max();

// One-dimensional squared distance transform (Felzenszwalb & Huttenlocher, "Distance
// Transforms of Sampled Functions", 2012, Algorithm 1): d[q] = min_p (q - p)^2 + f[p],
// the lower envelope of the parabolas rooted at the sites p. Here f[p] = g[p]^2 with g the
// distance (cells) to the nearest site within column p, and g[p] = no_site marks a column
// without any site, which contributes no parabola.
// Integer arithmetic throughout: the envelope's interval bounds are kept as fractions
// num/den (den > 0) and compared by cross-multiplication, so there is no division and no
// rounding (products stay below 2^63 for maps up to ~10^5 cells a side). d is +infinity
// everywhere when there is no site. `sites`, `site_height`, `bound_num` and `bound_den`
// need n entries each.
void SquaredDistance1D(const std::int32_t* g, int n, std::int32_t no_site, double* d,
                       int* sites, std::int64_t* site_height, std::int64_t* bound_num,
                       std::int64_t* bound_den) {
  int k = -1;  // index of the right-most parabola of the envelope
  for (int q = 0; q < n; ++q) {
    if (g[q] == no_site) continue;
    const std::int64_t f_q = static_cast<std::int64_t>(g[q]) * g[q];
    const std::int64_t root_q = f_q + static_cast<std::int64_t>(q) * q;
    std::int64_t num = 0;
    std::int64_t den = 1;
    while (k >= 0) {
      const std::int64_t p = sites[k];
      num = root_q - (site_height[k] + p * p);  // parabolas p and q intersect
      den = 2 * (q - p);                        // at num / den
      // Parabola k's interval starts at bound k (-infinity for k = 0); if the intersection
      // is not right of it, q hides p everywhere and p leaves the envelope.
      if (k == 0 || num * bound_den[k] > bound_num[k] * den) break;
      --k;
    }
    ++k;
    sites[k] = q;
    site_height[k] = f_q;
    bound_num[k] = num;
    bound_den[k] = den;
  }
  if (k < 0) {
    std::fill(d, d + n, kInfinity);
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (j < k && bound_num[j + 1] < static_cast<std::int64_t>(q) * bound_den[j + 1]) ++j;
    const std::int64_t offset = q - sites[j];
    d[q] = static_cast<double>(offset * offset + site_height[j]);
  }
}

}  // namespace

bool DistanceFieldOptions::IsValid(std::string* why) const {
  (void)why;  // every combination of the options is meaningful
  return true;
}

DistanceField::DistanceField(const GridMap& map, const DistanceFieldOptions& options) {
  Compute(map, options);
}

template <typename IsSite>
void DistanceField::Transform(const GridMap& map, IsSite is_site, std::vector<double>* out) {
  const std::vector<Occupancy>& cells = map.cells();
  const std::size_t w = static_cast<std::size_t>(width_);
  const std::size_t h = static_cast<std::size_t>(height_);
  std::int32_t* run = run_.data();
  std::int32_t* column = column_pass_.data();
  // Column pass. Its input is binary (f = 0 at sites, no parabola elsewhere), and for
  // parabolas of equal height none is ever hidden: the 1-D lower envelope of Algorithm 1
  // keeps every site, with breakpoints at the midpoints between consecutive sites, so its
  // value is the squared distance to the nearest site above or below. That is computed
  // here for all columns at once by an upward and a downward sweep over the rows, which
  // reads and writes memory in storage order instead of striding down each column.
  // Distances within a column never reach `far`, which therefore means "no site";
  // saturating at it keeps the sweeps branch-free (and vectorisable).
  const std::int32_t far = height_ + 1;
  std::fill(run, run + w, far);
  for (std::size_t y = 0; y < h; ++y) {
    const Occupancy* cell_row = cells.data() + y * w;
    std::int32_t* column_row = column + y * w;
    for (std::size_t x = 0; x < w; ++x) {
      run[x] = is_site(cell_row[x]) ? 0 : std::min(run[x] + 1, far);
      column_row[x] = run[x];
    }
  }
  std::fill(run, run + w, far);
  for (std::size_t y = h; y-- > 0;) {
    const Occupancy* cell_row = cells.data() + y * w;
    std::int32_t* column_row = column + y * w;
    for (std::size_t x = 0; x < w; ++x) {
      run[x] = is_site(cell_row[x]) ? 0 : std::min(run[x] + 1, far);
      column_row[x] = std::min(column_row[x], run[x]);
    }
  }
  // Row pass, the general Algorithm 1: min over x' of (x - x')^2 + column(x', y)^2.
  out->resize(cells.size());
  for (std::size_t y = 0; y < h; ++y) {
    SquaredDistance1D(column + y * w, width_, far, out->data() + y * w, envelope_sites_.data(),
                      site_height_.data(), bound_num_.data(), bound_den_.data());
  }
}

void DistanceField::Compute(const GridMap& map, const DistanceFieldOptions& options) {
  width_ = map.width();
  height_ = map.height();
  resolution_ = map.resolution();
  origin_ = map.origin();
  if (map.empty()) {
    width_ = height_ = 0;
    squared_to_blocked_.clear();
    squared_to_free_.clear();
    signed_.clear();
    uniform_infinite_ = false;
    return;
  }
  // The 1-D envelope runs along rows only; the column pass needs one counter per column.
  const std::size_t w = static_cast<std::size_t>(width_);
  run_.resize(w);
  envelope_sites_.resize(w);
  site_height_.resize(w);
  bound_num_.resize(w);
  bound_den_.resize(w);
  column_pass_.resize(map.size());

  Transform(map, [](Occupancy o) { return o != Occupancy::kFree; }, &squared_to_blocked_);
  Transform(map, [](Occupancy o) { return o == Occupancy::kFree; }, &squared_to_free_);

  // S = +(d_blocked - r/2) on free cells, -(d_free - r/2) on blocked cells (header).
  const std::vector<Occupancy>& cells = map.cells();
  signed_.resize(cells.size());
  const double res = resolution_;
  const bool bounded = options.outside_is_blocked;
  outside_is_blocked_ = bounded;
  for (int y = 0; y < height_; ++y) {
    // Cells outside the map are at whole-cell offsets, so the nearest outside centre is
    // straight across the nearest edge: min(x + 1, W - x, y + 1, H - y) cells away.
    const int to_row_edge = std::min(y + 1, height_ - y);
    const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(width_);
    for (int x = 0; x < width_; ++x) {
      const std::size_t i = row + static_cast<std::size_t>(x);
      const bool free = cells[i] == Occupancy::kFree;
      // One square root per cell: distance to blocked for free cells, to free otherwise.
      const double cells_away = std::sqrt(free ? squared_to_blocked_[i] : squared_to_free_[i]);
      const double to_edge =
          bounded ? static_cast<double>(std::min({x + 1, width_ - x, to_row_edge})) : kInfinity;
      signed_[i] = free ? (std::min(cells_away, to_edge) - 0.5) * res : (0.5 - cells_away) * res;
    }
  }
  // Either every value is finite or all are the same infinity (no blocked cell at all, or
  // no free cell at all): see the header.
  uniform_infinite_ = !std::isfinite(signed_[0]);
}

double DistanceField::DistanceToBlocked(const Cell& c) const {
  return std::sqrt(squared_to_blocked_[Index(c)]) * resolution_;
}

double DistanceField::DistanceToFree(const Cell& c) const {
  return std::sqrt(squared_to_free_[Index(c)]) * resolution_;
}

double DistanceField::InterpolateInside(const Eigen::Vector2d& p) const {
  if (uniform_infinite_) return signed_[0];
  // Continuous cell coordinates with integers at cell centres, clamped onto the lattice.
  const double u = std::clamp((p.x() - origin_.x()) / resolution_ - 0.5, 0.0, width_ - 1.0);
  const double v = std::clamp((p.y() - origin_.y()) / resolution_ - 0.5, 0.0, height_ - 1.0);
  const int x0 = std::max(0, std::min(static_cast<int>(std::floor(u)), width_ - 2));
  const int y0 = std::max(0, std::min(static_cast<int>(std::floor(v)), height_ - 2));
  const int x1 = std::min(x0 + 1, width_ - 1);
  const int y1 = std::min(y0 + 1, height_ - 1);
  const double tx = u - x0;  // 0 when the map is one cell wide
  const double ty = v - y0;
  const double bottom = (1.0 - tx) * signed_[Index(Cell{x0, y0})] + tx * signed_[Index(Cell{x1, y0})];
  const double top = (1.0 - tx) * signed_[Index(Cell{x0, y1})] + tx * signed_[Index(Cell{x1, y1})];
  return (1.0 - ty) * bottom + ty * top;
}

double DistanceField::Clearance(const Eigen::Vector2d& world_point) const {
  if (empty() || !world_point.allFinite()) return -kInfinity;
  const Eigen::Vector2d max_corner =
      origin_ + resolution_ * Eigen::Vector2d(width_, height_);
  const Eigen::Vector2d nearest = world_point.cwiseMax(origin_).cwiseMin(max_corner);
  const double outside_by = (world_point - nearest).norm();
  double inside_value = InterpolateInside(nearest);
  if (outside_by == 0.0 && outside_is_blocked_) {
    const Eigen::Vector2d to_low = world_point - origin_;
    const Eigen::Vector2d to_high = max_corner - world_point;
    inside_value = std::min(inside_value, std::min(to_low.minCoeff(), to_high.minCoeff()));
  }
  if (outside_by == 0.0) return inside_value;
  return std::min(0.0, inside_value) - outside_by;
}

}  // namespace trajlab
