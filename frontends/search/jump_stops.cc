#include "frontends/search/jump_stops.h"

namespace trajlab {

namespace {

// Stop bits of one travel direction for a family of parallel lines (rows for E/W, columns
// for N/S), 64 cells a word. `free_lines` holds `lines` lines of `words` words, bit
// b = cell at axis coordinate b - 64 along the line, 1 = free. Travel along +axis
// (`forward`) into cell p of line i stops when p is blocked, or when a neighbouring line
// i±1 is free at p and blocked at the cell behind, p−1 (p+1 travelling backward): the
// side cell is then a forced neighbour. The first and last lines are the blocked border.
void BuildStops(const std::vector<std::uint64_t>& free_lines, std::size_t lines, int words,
                bool forward, std::vector<std::uint64_t>* stops) {
  stops->assign(lines * static_cast<std::size_t>(words), ~std::uint64_t{0});
  const auto line = [&](std::size_t i) { return free_lines.data() + i * words; };
  // Free at p and blocked at the cell behind p, for word k of line `side`.
  const auto forced = [&](const std::uint64_t* side, int k) {
    std::uint64_t behind;  // bit p = free bit of the cell behind p
    if (forward) {
      behind = (side[k] << 1) | (k > 0 ? side[k - 1] >> 63 : 0);
    } else {
      behind = (side[k] >> 1) | (k + 1 < words ? side[k + 1] << 63 : 0);
    }
    return side[k] & ~behind;
  };
  for (std::size_t i = 1; i + 1 < lines; ++i) {
    std::uint64_t* out = stops->data() + i * words;
    const std::uint64_t* here = line(i);
    for (int k = 0; k < words; ++k) {
      out[k] = ~here[k] | forced(line(i - 1), k) | forced(line(i + 1), k);
    }
  }
}

}  // namespace

bool JumpStops::Prepare(const SearchGrid& grid) {
  if (version_ == grid.version() && version_ != 0) return false;
  version_ = grid.version();
  const int width = grid.width();
  const int height = grid.height();
  const int stride = grid.stride();
  const std::uint8_t* free_bytes = grid.free_data();
  // Padded coordinates: x in [0, width + 1], y in [0, height + 1]; 0 and the last are border.
  const std::size_t rows = static_cast<std::size_t>(height) + 2;
  const std::size_t columns = static_cast<std::size_t>(width) + 2;
  words_[0] = ((width + 1 + kPad) >> 6) + 2;
  words_[1] = ((height + 1 + kPad) >> 6) + 2;
  std::vector<std::uint64_t> row_free(rows * words_[0], 0);
  std::vector<std::uint64_t> column_free(columns * words_[1], 0);
  for (int y = 1; y <= height; ++y) {
    const std::uint8_t* row = free_bytes + static_cast<std::size_t>(y) * stride;
    for (int x = 1; x <= width; ++x) {
      if (row[x] == 0) continue;
      const int bx = x + kPad;
      const int by = y + kPad;
      row_free[static_cast<std::size_t>(y) * words_[0] + (bx >> 6)] |= std::uint64_t{1} << (bx & 63);
      column_free[static_cast<std::size_t>(x) * words_[1] + (by >> 6)] |= std::uint64_t{1} << (by & 63);
    }
  }
  BuildStops(row_free, rows, words_[0], /*forward=*/true, &bits_[0]);      // E
  BuildStops(column_free, columns, words_[1], /*forward=*/true, &bits_[1]);  // N
  BuildStops(row_free, rows, words_[0], /*forward=*/false, &bits_[2]);     // W
  BuildStops(column_free, columns, words_[1], /*forward=*/false, &bits_[3]); // S
  return true;
}

}  // namespace trajlab
