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

/// D* Lite's queue U: entries (key [k1; k2], vertex, tag) in exact lexicographic key order.
///
/// A radix heap over the 128-bit key (k1, k2): bucket b >= 1 holds the entries whose key first
/// differs from `bound_` at bit b (k2's bits counting 1..64, k1's 65..128), so lower buckets hold
/// lower keys. The entries at or below `bound_` form the `run_`, sorted, which pop() takes from.
/// When the run is empty, the lowest non-empty bucket becomes the next run: sorted outright when
/// small (D* Lite's keys are nearly all distinct, so buckets near the minimum hold a handful),
/// else split by its minimum in the radix-heap way. Within one ComputeShortestPath() the keys
/// taken out are nondecreasing (Koenig & Likhachev 2002), so pushes land above the run or inside
/// it (a short sorted insert). A push below the current minimum (after the map or the start
/// changed) still comes out in exact order: into the run while that is short, otherwise held
/// aside and merged by re-bucketing everything at the next top(), about once per plan.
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
    ++size_;
    if (bound_ < key) {
      const int b = bucket_of(key);
      buckets_[b].emplace_back(key, v, tag);
      lowest_ = b < lowest_ ? b : lowest_;
    } else if (run_.size() < kRunMax) {
      insert_into_run(Entry(key, v, tag));
    } else {
      aside_.emplace_back(key, v, tag);
    }
  }

  /// An entry with the smallest key (the queue must not be empty).
  const Entry& top() {
    if (!aside_.empty()) rebase();
    if (run_.empty()) refill();
    return run_.back();
  }

  /// Removes the entry top() returned.
  void pop() {
    run_.pop_back();
    --size_;
  }

  /// Keeps only the entries `keep(entry)` accepts (order and buckets stay valid).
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
    size_ = filter(aside_) + filter(run_);
    lowest_ = kBuckets;
    for (int b = 1; b < kBuckets; ++b) {
      const std::size_t n = filter(buckets_[b]);
      if (n && b < lowest_) lowest_ = b;
      size_ += n;
    }
  }

  /// Bytes held by the entry buffers (their capacity).
  std::size_t memory_bytes() const {
    std::size_t n = aside_.capacity() + run_.capacity();
    for (const auto& b : buckets_) n += b.capacity();
    return n * sizeof(Entry);
  }

 private:
  static constexpr int kBuckets = 129;
  static constexpr std::size_t kSortBelow = 48;  // a bucket this small is sorted, not split
  static constexpr std::size_t kRunMax = 128;    // beyond this, pushes into the run wait aside

  // For a key above bound_: the highest bit where they differ (1..128).
  int bucket_of(const HeapKey& key) const {
    const std::uint64_t hi =
        static_cast<std::uint64_t>(key.k1) ^ static_cast<std::uint64_t>(bound_.k1);
    if (hi) return 128 - __builtin_clzll(hi);
    const std::uint64_t lo =
        static_cast<std::uint64_t>(key.k2) ^ static_cast<std::uint64_t>(bound_.k2);
    return 64 - __builtin_clzll(lo);
  }

  // run_ is sorted by decreasing key, so its back is the minimum.
  void insert_into_run(const Entry& e) {
    run_.push_back(e);
    std::size_t i = run_.size() - 1;
    while (i > 0 && run_[i - 1].key < e.key) {
      run_[i] = run_[i - 1];
      --i;
    }
    run_[i] = e;
  }

  static void sort_decreasing(std::vector<Entry>& v) {
    std::sort(v.begin(), v.end(), [](const Entry& a, const Entry& b) { return b.key < a.key; });
  }

  // The run is empty: the lowest non-empty bucket supplies the next one. Any key of bucket i
  // makes a valid new bound for the buckets above i (they still differ from it first at their
  // own bit), and the max of bucket i bounds everything in it.
  void refill() {
    int i = lowest_;
    while (buckets_[i].empty()) ++i;
    std::vector<Entry>& from = buckets_[i];
    lowest_ = i + 1;
    if (from.size() <= kSortBelow) {
      sort_decreasing(from);
      bound_ = from.front().key;
      run_.swap(from);
      return;
    }
    HeapKey lo = from.front().key;
    for (const Entry& e : from) lo = e.key < lo ? e.key : lo;
    bound_ = lo;
    // Every entry of bucket i lands in the run or a lower bucket, so `from` is not appended to.
    for (const Entry& e : from) place(e);
    from.clear();
  }

  void place(const Entry& e) {
    if (bound_ < e.key) {
      const int b = bucket_of(e.key);
      buckets_[b].push_back(e);
      lowest_ = b < lowest_ ? b : lowest_;
    } else {
      run_.push_back(e);  // equal to bound_, the minimum: no order needed among them
    }
  }

  // Entries wait aside: restart from the overall minimum.
  void rebase() {
    std::vector<Entry>& all = aside_;
    all.insert(all.end(), run_.begin(), run_.end());
    run_.clear();
    for (int b = 1; b < kBuckets; ++b) {
      all.insert(all.end(), buckets_[b].begin(), buckets_[b].end());
      buckets_[b].clear();
    }
    lowest_ = kBuckets;
    HeapKey lo = all.front().key;
    for (const Entry& e : all) lo = e.key < lo ? e.key : lo;
    bound_ = lo;
    for (const Entry& e : all) place(e);
    all.clear();
  }

  std::vector<Entry> aside_;              // pushed below the run while it was full
  std::vector<Entry> run_;                // keys <= bound_, by decreasing key
  std::vector<Entry> buckets_[kBuckets];  // keys > bound_, see the class comment (0 unused)
  int lowest_{kBuckets};                  // buckets 1..lowest_-1 are empty
  HeapKey bound_{};
  std::size_t size_{0};
};

}  // namespace chairnav::detail
