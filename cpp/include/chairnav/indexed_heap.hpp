#pragma once
/// An indexed min-priority queue over the vertices 0..n-1 with two-part lexicographic keys, as
/// D* Lite's queue U needs (Koenig & Likhachev 2002): insert, update (either direction), remove
/// and top, each O(log n), with O(1) membership. A 4-ary heap: shallower than a binary heap and
/// its children share cache lines, which pays off on large grids.
///
/// Memory: 4 bytes per vertex for the position index, plus 24 bytes per queued entry. Nothing is
/// allocated per operation once the entry buffer has grown to the largest queue seen.

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace chairnav::detail {

/// Two-part priority [k1; k2], compared lexicographically.
struct HeapKey {
  std::int64_t k1{0};
  std::int64_t k2{0};
  bool operator<(const HeapKey& o) const { return k1 < o.k1 || (k1 == o.k1 && k2 < o.k2); }
  bool operator==(const HeapKey& o) const { return k1 == o.k1 && k2 == o.k2; }
};

/// Indexed 4-ary min-heap of vertices keyed by HeapKey.
class IndexedHeap {
 public:
  IndexedHeap() = default;
  /// A queue over the vertices 0..n-1, all absent.
  explicit IndexedHeap(std::size_t n) : pos_(n, kAbsent) {}

  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  bool contains(int v) const { return pos_[v] != kAbsent; }

  /// Vertex with the smallest key (queue must not be empty).
  int top() const { return heap_.front().v; }
  /// The smallest key (queue must not be empty).
  const HeapKey& top_key() const { return heap_.front().key; }

  /// Inserts an absent vertex.
  void push(int v, const HeapKey& key) {
    pos_[v] = static_cast<std::int32_t>(heap_.size());
    heap_.push_back({key, v});
    sift_up(heap_.size() - 1);
  }

  /// Changes the key of a queued vertex.
  void update(int v, const HeapKey& key) {
    const std::size_t i = static_cast<std::size_t>(pos_[v]);
    const bool up = key < heap_[i].key;
    heap_[i].key = key;
    if (up) {
      sift_up(i);
    } else {
      sift_down(i);
    }
  }

  /// Inserts `v` or changes its key.
  void push_or_update(int v, const HeapKey& key) {
    if (contains(v)) {
      update(v, key);
    } else {
      push(v, key);
    }
  }

  /// Removes a queued vertex.
  void remove(int v) {
    const std::size_t i = static_cast<std::size_t>(pos_[v]);
    pos_[v] = kAbsent;
    const std::size_t last = heap_.size() - 1;
    if (i != last) {
      const Entry moved = heap_[last];
      heap_.pop_back();
      place(i, moved);
      // The moved entry came from a leaf: it may belong above or below its new slot.
      if (i > 0 && moved.key < heap_[parent(i)].key) {
        sift_up(i);
      } else {
        sift_down(i);
      }
    } else {
      heap_.pop_back();
    }
  }

  /// Removes the top vertex.
  void pop() { remove(heap_.front().v); }

  /// Empties the queue (keeps the buffers).
  void clear() {
    for (const Entry& e : heap_) pos_[e.v] = kAbsent;
    heap_.clear();
  }

  /// Bytes held: the position index and the entry buffer's capacity.
  std::size_t memory_bytes() const {
    return pos_.capacity() * sizeof(std::int32_t) + heap_.capacity() * sizeof(Entry);
  }

 private:
  struct Entry {
    HeapKey key;
    int v;
  };
  static constexpr std::int32_t kAbsent = -1;
  static constexpr std::size_t kArity = 4;

  static std::size_t parent(std::size_t i) { return (i - 1) / kArity; }

  void place(std::size_t i, const Entry& e) {
    heap_[i] = e;
    pos_[e.v] = static_cast<std::int32_t>(i);
  }

  void sift_up(std::size_t i) {
    const Entry e = heap_[i];
    while (i > 0) {
      const std::size_t p = parent(i);
      if (!(e.key < heap_[p].key)) break;
      place(i, heap_[p]);
      i = p;
    }
    place(i, e);
  }

  void sift_down(std::size_t i) {
    const Entry e = heap_[i];
    const std::size_t n = heap_.size();
    for (;;) {
      const std::size_t first = i * kArity + 1;
      if (first >= n) break;
      const std::size_t end = first + kArity < n ? first + kArity : n;
      std::size_t best = first;
      for (std::size_t c = first + 1; c < end; ++c) {
        if (heap_[c].key < heap_[best].key) best = c;
      }
      if (!(heap_[best].key < e.key)) break;
      place(i, heap_[best]);
      i = best;
    }
    place(i, e);
  }

  std::vector<std::int32_t> pos_;
  std::vector<Entry> heap_;
};

}  // namespace chairnav::detail
