#include "frontends/search/search_grid.h"

#include <cstring>

namespace trajlab {

bool SearchGrid::Prepare(const GridMap& map) {
  const bool same = map.width() == width_ && map.height() == height_ &&
                    map.cells().size() == source_.size() &&
                    (source_.empty() ||
                     std::memcmp(map.cells().data(), source_.data(), source_.size()) == 0);
  if (same) return false;
  width_ = map.width();
  height_ = map.height();
  stride_ = width_ + 1;
  source_ = map.cells();
  free_.assign(static_cast<std::size_t>(stride_) * static_cast<std::size_t>(height_ + 2), 0);
  for (int y = 0; y < height_; ++y) {
    const Occupancy* row = source_.data() + static_cast<std::size_t>(y) * width_;
    std::uint8_t* out = free_.data() + static_cast<std::size_t>(y + 1) * stride_ + 1;
    for (int x = 0; x < width_; ++x) out[x] = row[x] == Occupancy::kFree ? 1 : 0;
  }
  for (int k = 0; k < 8; ++k) offsets_[k] = kDx[k] + kDy[k] * stride_;
  ++version_;
  return true;
}

}  // namespace trajlab
