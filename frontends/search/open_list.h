// Internal to frontends/search: per-node records in a flat array sized to the map, and the
// open list, an indexed 4-ary min-heap over node ids with decrease-key. Both are reused
// across queries: a generation counter marks which records belong to the current search,
// so nothing is cleared and nothing is allocated per expanded node (the heap can never hold
// more entries than there are nodes, and it reserves that once).
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace trajlab {

template <typename Cost>
struct SearchNode {
  // Plain data: all fields are written by Touch()'s caller before they are read.
  Cost g;                     // best known cost from the start
  std::int32_t parent;        // id of the predecessor on the best known path
  std::uint32_t generation;   // the search this record belongs to (0: none)
  std::int32_t heap_pos;      // index in the open list, or kClosed
  std::int32_t aux;           // algorithm-specific (JPS: direction of arrival)
};

inline constexpr std::int32_t kClosed = -1;

// Node records live in zero-filled memory from calloc: a record of all zero bytes is "not
// seen" (generation 0 is never current), so the table is never written when it is sized.
// Large calloc blocks come straight from the kernel's zero pages, which are mapped only
// when first touched, so a query pays for the pages it visits, not for the whole map
// (first-touch page faults of a 512x512 table cost ~20 ms on the sandboxed machines; see
// docs/path_search.md, "One-shot latency").
template <typename Cost>
class NodeTable {
  static_assert(std::is_trivially_copyable<SearchNode<Cost>>::value,
                "node records must be valid as zero bytes");

 public:
  NodeTable() = default;
  NodeTable(const NodeTable&) = delete;
  NodeTable& operator=(const NodeTable&) = delete;
  ~NodeTable() { std::free(nodes_); }

  // Starts a new search over `count` nodes: O(1) except when the size changes or the
  // 32-bit generation counter wraps.
  void Begin(std::size_t count) {
    if (count_ != count) {
      std::free(nodes_);
      nodes_ = static_cast<SearchNode<Cost>*>(std::calloc(count, sizeof(SearchNode<Cost>)));
      if (nodes_ == nullptr && count > 0) throw std::bad_alloc();
      count_ = count;
      generation_ = 0;
    }
    if (++generation_ == 0) {
      std::memset(static_cast<void*>(nodes_), 0, count_ * sizeof(SearchNode<Cost>));
      generation_ = 1;
    }
  }
  bool Seen(std::int32_t id) const { return nodes_[id].generation == generation_; }
  // Marks a node as belonging to this search (open-list position to be set by the caller).
  SearchNode<Cost>& Touch(std::int32_t id) {
    SearchNode<Cost>& node = nodes_[id];
    node.generation = generation_;
    return node;
  }
  SearchNode<Cost>& operator[](std::int32_t id) { return nodes_[id]; }
  const SearchNode<Cost>& operator[](std::int32_t id) const { return nodes_[id]; }

 private:
  SearchNode<Cost>* nodes_ = nullptr;
  std::size_t count_ = 0;
  std::uint32_t generation_ = 0;
};

// An indexed 4-ary min-heap of Entry records. Entry is plain data with `std::int32_t id()`
// (the node) and operator< (the priority); nodes provide heap_pos.
template <typename Entry, typename Cost>
class OpenList {
 public:
  void Begin(NodeTable<Cost>* nodes, std::size_t capacity) {
    nodes_ = nodes;
    heap_.clear();
    if (heap_.capacity() < capacity) heap_.reserve(capacity);
  }
  bool empty() const { return heap_.empty(); }

  // Inserts entry.id (not in the list).
  void Push(const Entry& entry) {
    heap_.push_back(entry);
    SiftUp(heap_.size() - 1, entry);
  }
  // Lowers the priority of entry.id (in the list).
  void Decrease(const Entry& entry) {
    SiftUp(static_cast<std::size_t>((*nodes_)[entry.id()].heap_pos), entry);
  }
  // Removes the minimum and marks it closed. Bottom-up: the hole at the root goes down to
  // a leaf along the smaller children (chosen without branches), then the last entry
  // sifts up from there; it usually belongs near the bottom, so this does about half the
  // comparisons of the textbook sift-down and none of its unpredictable exits.
  std::int32_t Pop() {
    const std::int32_t top = heap_[0].id();
    (*nodes_)[top].heap_pos = kClosed;
    const Entry last = heap_.back();
    heap_.pop_back();
    const std::size_t size = heap_.size();
    if (size == 0) return top;
    std::size_t hole = 0;
    for (;;) {
      const std::size_t first = hole * kArity + 1;
      if (first + kArity > size) break;
      const Entry* c = heap_.data() + first;
      const std::size_t a = c[1] < c[0];
      const std::size_t b = 2 + (c[3] < c[2]);
      const std::size_t pick = a ^ ((a ^ b) & (std::size_t{0} - (c[b] < c[a])));  // cmov
      const std::size_t best = first + pick;
      Place(hole, heap_[best]);
      hole = best;
    }
    const std::size_t first = hole * kArity + 1;
    if (first < size) {  // a last, partial group of children
      std::size_t best = first;
      for (std::size_t k = first + 1; k < size; ++k) {
        if (heap_[k] < heap_[best]) best = k;
      }
      Place(hole, heap_[best]);
      hole = best;
    }
    SiftUp(hole, last);
    return top;
  }

 private:
  static constexpr std::size_t kArity = 4;

  void Place(std::size_t pos, const Entry& entry) {
    heap_[pos] = entry;
    (*nodes_)[entry.id()].heap_pos = static_cast<std::int32_t>(pos);
  }
  // Puts `entry` at `pos` (whose old content is discarded) and sifts it up.
  void SiftUp(std::size_t pos, const Entry& entry) {
    while (pos > 0) {
      const std::size_t parent = (pos - 1) / kArity;
      if (!(entry < heap_[parent])) break;
      Place(pos, heap_[parent]);
      pos = parent;
    }
    Place(pos, entry);
  }

  NodeTable<Cost>* nodes_ = nullptr;
  std::vector<Entry> heap_;
};

// Open-list entry of the integer-cost grid searches: f = g + h, ties broken towards the
// smaller h (deeper nodes first), which on open maps cuts expansions along equal-f fronts;
// remaining ties by node id, so the order is fully deterministic. The three fields form
// one 128-bit number (f, h_rank, id) that compares in two instructions, and an entry is
// 16 bytes, so a node's four heap children share one or two cache lines.
class GridEntry {
 public:
  GridEntry(std::int32_t id, std::uint64_t g, std::uint64_t h)
      : low_((std::min<std::uint64_t>(h >> 24, 0xffffffffULL) << 32) |
             static_cast<std::uint32_t>(id)),
        f_(g + h) {}
  std::int32_t id() const { return static_cast<std::int32_t>(low_ & 0xffffffffULL); }
  std::uint64_t f() const { return f_; }
  friend bool operator<(const GridEntry& a, const GridEntry& b) {
    using u128 = unsigned __int128;
    return ((u128{a.f_} << 64) | a.low_) < ((u128{b.f_} << 64) | b.low_);
  }

 private:
  std::uint64_t low_;  // h_rank = h / 2^24 (1/256 cell, saturated) << 32 | id
  std::uint64_t f_;
};

}  // namespace trajlab

namespace trajlab {

// Ids of the path that ends at `last`, start first, by following parents.
template <typename Cost>
void TraceParents(const NodeTable<Cost>& nodes, std::int32_t last, std::vector<std::int32_t>* ids) {
  ids->clear();
  for (std::int32_t id = last; id >= 0; id = nodes[id].parent) ids->push_back(id);
  for (std::size_t i = 0, j = ids->size() - 1; i < j; ++i, --j) std::swap((*ids)[i], (*ids)[j]);
}

}  // namespace trajlab
