// Internal to frontends/search (jps): per-map bit tables that let a straight jump scan 64
// cells per step (the block-based scanning idea of Harabor & Grastien, ICAPS 2014).
//
// For each cardinal travel direction c, one bit per padded cell says whether a straight
// jump travelling along c must stop on entering that cell: the cell is blocked (the jump
// ends before it), or it has a forced neighbour for travel along c (a jump point; the
// rules for grids without corner cutting are derived in docs/path_search.md). East/west
// bits are packed row by row, 64 cells to a word; north/south bits column by column (the
// transposed copy), so every scan reads consecutive words. A jump is then "the first set
// bit after the start": count trailing zeros going east or north, leading zeros going west
// or south. Built once per map (O(cells)); a query only reads it.
#pragma once

#include <cstdint>
#include <vector>

#include "frontends/search/search_grid.h"

namespace trajlab {

class JumpStops {
 public:
  // Rebuilds from `grid` unless already built from this grid version. Returns true when
  // it rebuilt.
  bool Prepare(const SearchGrid& grid);

  // Along cardinal c (SearchGrid order E, N, W, S) from the padded cell (x, y), the padded
  // coordinate on the travel axis (x for E/W, y for N/S) of the first stop cell strictly
  // beyond the start. The blocked border guarantees one.
  int FirstStop(int c, int x, int y) const {
    switch (c) {
      case 0: return Forward(Line(0, y), x);
      case 1: return Forward(Line(1, x), y);
      case 2: return Backward(Line(2, y), x);
      default: return Backward(Line(3, x), y);
    }
  }

 private:
  // Bit b of a line is the cell at axis coordinate b - kPad: one word of stop bits pads
  // each side, so 64-bit windows never leave the line.
  static constexpr int kPad = 64;

  const std::uint64_t* Line(int c, int index) const {
    return bits_[c].data() + static_cast<std::size_t>(index) * words_[c & 1];
  }
  // 64 bits of `line` starting at bit b (b >= 0).
  static std::uint64_t Window(const std::uint64_t* line, int b) {
    const int k = b >> 6;
    const int r = b & 63;
    // (x << 1) << (63 - r) is x << (64 - r) without the undefined shift by 64 at r = 0.
    return (line[k] >> r) | ((line[k + 1] << 1) << (63 - r));
  }
  static int Forward(const std::uint64_t* line, int from) {
    for (int b = from + 1 + kPad;; b += 64) {
      const std::uint64_t w = Window(line, b);
      if (w != 0) return b + __builtin_ctzll(w) - kPad;
    }
  }
  static int Backward(const std::uint64_t* line, int from) {
    for (int e = from - 1 + kPad;; e -= 64) {  // window [e - 63, e], bit 63 = e
      const std::uint64_t w = Window(line, e - 63);
      if (w != 0) return e - __builtin_clzll(w) - kPad;
    }
  }

  std::uint64_t version_ = 0;  // of the grid built from; 0 = never built
  int words_[2] = {0, 0};      // words per row line (E/W) and per column line (N/S)
  std::vector<std::uint64_t> bits_[4];
};

}  // namespace trajlab
