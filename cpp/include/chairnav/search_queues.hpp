#pragma once
/// Priority queues for the grid searches. Both exploit that the costs are exact integers
/// (grid_moves.hpp) and that a search with a consistent heuristic takes keys out in nondecreasing
/// order: radix heaps (Ahuja, Mehlhorn, Orlin & Tarjan 1990), where a push is O(1) and each entry
/// moves down at most 64 buckets in its lifetime, instead of O(log n) comparison-heap sifts.
/// Neither has a position index: outdated entries are left in and skipped by the owner.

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

/// Two-part priority [k1; k2], compared lexicographically (D* Lite's keys).
struct HeapKey {
  std::int64_t k1{0};
  std::int64_t k2{0};
  // Branch-free: heap sifts compare keys in an order no branch predictor can learn.
  bool operator<(const HeapKey& o) const {
    return static_cast<bool>((k1 < o.k1) | ((k1 == o.k1) & (k2 < o.k2)));
  }
  bool operator==(const HeapKey& o) const { return k1 == o.k1 && k2 == o.k2; }
};

/// D* Lite's queue U: entries (key [k1; k2], vertex, tag) in exact lexicographic key order. A
/// radix heap over the 128-bit key (k1, k2): bucket b holds the entries whose key first differs
/// from the last minimum at bit b (counting k2's bits as 1..64 and k1's as 65..128), so entries
/// in bucket 0 share the minimum key exactly. Within one ComputeShortestPath() the keys taken out
/// are nondecreasing (Koenig & Likhachev 2002), which is what a radix heap needs; a push below
/// the current minimum (after the map or the start changed) is still handled exactly, by
/// re-bucketing everything at the next top(), an O(n) step that happens about once per plan.
class KeyQueue {
 public:
  struct Entry {
    // Built in place: assembling it on the stack first costs a store-forwarding stall.
    Entry(const HeapKey& key_in, int v_in, int tag_in) : key(key_in), v(v_in), tag(tag_in) {}
    HeapKey key;
    int v;
    int tag;  ///< caller's data (D* Lite: the vertex's row)
  };

  bool empty() const { return size_ == 0; }
  /// Entries held, outdated ones included.
  std::size_t size() const { return size_; }

  void push(const HeapKey& key, int v, int tag) {
    if (key < last_) {
      below_.emplace_back(key, v, tag);
    } else {
      const int b = bucket_of(key);
      buckets_[b].emplace_back(key, v, tag);
      lowest_ = b > 0 && b < lowest_ ? b : lowest_;
    }
    ++size_;
  }

  /// An entry with the smallest key (the queue must not be empty).
  const Entry& top() {
    if (!below_.empty()) rebase();
    if (buckets_[0].empty()) refill();
    return buckets_[0].back();
  }

  /// Removes the entry top() returned.
  void pop() {
    buckets_[0].pop_back();
    --size_;
  }

  /// Keeps only the entries `keep(entry)` accepts.
  template <class Keep>
  void compact(Keep&& keep) {
    auto filter = [&](std::vector<Entry>& v) {
      std::size_t out = 0;
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (keep(v[i])) v[out++] = v[i];
      }
      v.erase(v.begin() + static_cast<std::ptrdiff_t>(out), v.end());
      return v.size();
    };
    size_ = filter(below_);
    lowest_ = kBuckets;
    for (int b = 0; b < kBuckets; ++b) {
      const std::size_t n = filter(buckets_[b]);
      if (n && b > 0 && b < lowest_) lowest_ = b;
      size_ += n;
    }
  }

  /// Bytes held by the entry buffers (their capacity).
  std::size_t memory_bytes() const {
    std::size_t n = below_.capacity();
    for (const auto& b : buckets_) n += b.capacity();
    return n * sizeof(Entry);
  }

 private:
  static constexpr int kBuckets = 129;

  int bucket_of(const HeapKey& key) const {
    const std::uint64_t hi =
        static_cast<std::uint64_t>(key.k1) ^ static_cast<std::uint64_t>(last_.k1);
    if (hi) return 128 - __builtin_clzll(hi);
    const std::uint64_t lo =
        static_cast<std::uint64_t>(key.k2) ^ static_cast<std::uint64_t>(last_.k2);
    return lo ? 64 - __builtin_clzll(lo) : 0;
  }

  // Moves `from`'s entries to the buckets for the new minimum `last_`.
  void scatter(std::vector<Entry>& from) {
    for (const Entry& e : from) {
      const int b = bucket_of(e.key);
      buckets_[b].push_back(e);
      lowest_ = b > 0 && b < lowest_ ? b : lowest_;
    }
    from.clear();
  }

  // Bucket 0 is empty: the smallest key of the first non-empty bucket becomes the minimum.
  void refill() {
    // No bucket below lowest_ holds anything (bucket 0 aside); a cheap hint instead of a bitmask
    // kept up to date on every push.
    int i = lowest_;
    while (buckets_[i].empty()) ++i;
    std::vector<Entry>& from = buckets_[i];
    HeapKey lo = from.front().key;
    for (const Entry& e : from) lo = e.key < lo ? e.key : lo;
    last_ = lo;
    lowest_ = i + 1;
    // Every entry of bucket i lands in a lower bucket, so `from` is not appended to meanwhile.
    scatter(from);
  }

  // Some entries lie below the current minimum: restart the buckets from the overall minimum.
  void rebase() {
    std::vector<Entry>& all = below_;
    for (int b = 0; b < kBuckets; ++b) {
      all.insert(all.end(), buckets_[b].begin(), buckets_[b].end());
      buckets_[b].clear();
    }
    lowest_ = kBuckets;
    HeapKey lo = all.front().key;
    for (const Entry& e : all) lo = e.key < lo ? e.key : lo;
    last_ = lo;
    scatter(all);
  }

  std::vector<Entry> below_;              // pushed below last_, awaiting a rebase
  std::vector<Entry> buckets_[kBuckets];  // see the class comment
  int lowest_{kBuckets};                  // no bucket in 1..lowest_-1 holds an entry
  HeapKey last_{};
  std::size_t size_{0};
};

}  // namespace chairnav::detail
