#pragma once
/// A*'s priority queue (D* Lite's is in dstar_queue.hpp). It exploits that the costs are exact
/// integers (grid_moves.hpp) and that a search with a consistent heuristic takes keys out in
/// nondecreasing order: a radix heap (Ahuja, Mehlhorn, Orlin & Tarjan 1990), where a push is O(1)
/// and each entry moves down at most 64 buckets in its lifetime, instead of O(log n) comparison-heap
/// sifts. It has no position index: outdated entries are left in and skipped by the owner.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace chairnav::detail {

/// A* open list: a radix heap over non-negative integer keys. Every push must be >= the last
/// popped key. Entries with equal keys come out last-in first-out, which breaks A*'s ties toward
/// the deepest (most recently reached) node.
class RadixHeap {
 public:
  struct Entry {
    // Built in place: assembling it on the stack first costs a store-forwarding stall per push.
    Entry(std::uint64_t key_in, int v_in, int tag_in) : key(key_in), v(v_in), tag(tag_in) {}
    std::uint64_t key;
    int v;
    int tag;  ///< caller's data carried along for free (it fills the padding)
  };

  bool empty() const { return size_ == 0; }

  void push(std::uint64_t key, int v, int tag = 0) {
    buckets_[bucket_of(key)].emplace_back(key, v, tag);
    ++size_;
  }

  /// Removes and returns an entry with the smallest key (the queue must not be empty).
  Entry pop() {
    if (buckets_[0].empty()) {
      int i = 1;
      while (buckets_[i].empty()) ++i;
      std::vector<Entry>& from = buckets_[i];
      std::uint64_t lo = from.front().key;
      for (const Entry& e : from) lo = e.key < lo ? e.key : lo;
      last_ = lo;
      for (const Entry& e : from) buckets_[bucket_of(e.key)].emplace_back(e.key, e.v, e.tag);
      from.clear();
    }
    const Entry e = buckets_[0].back();
    buckets_[0].pop_back();
    --size_;
    return e;
  }

 private:
  int bucket_of(std::uint64_t key) const {
    const std::uint64_t x = key ^ last_;
    return x == 0 ? 0 : 64 - __builtin_clzll(x);
  }

  std::vector<Entry> buckets_[65];
  std::uint64_t last_{0};
  std::size_t size_{0};
};

}  // namespace chairnav::detail
