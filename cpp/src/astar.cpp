// Plain A* with the rules of grid_moves.hpp: the reference D* Lite is tested against. Its open
// list holds one stack per distinct f value (key_stack_queue.hpp); equal f values come out
// last-in first-out, i.e. deepest first, which keeps A* from expanding whole plateaus of equally
// good cells.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "chairnav/dstar_lite.hpp"
#include "grid_moves.hpp"
#include "key_stack_queue.hpp"
#include "padded_grid.hpp"

namespace chairnav {

using detail::Cost;
using detail::kInfinity;

namespace {

// How g is stored. Both encode "unreached" as all zero bits, so that calloc's zeroed pages
// replace a fill pass, and decode it to a cost above every real one, so that one `cand < g` test
// also rejects closed vertices (their g is final under the consistent heuristic).
//
// StepCounts, tried first: 4 bytes, the numbers of orthogonal and diagonal steps (16 bits each),
// whose fixed-point cost is exact and computed on reading. Half the bytes of a cost kept the
// frontier's g in a nearer cache: 6% less time at 1000^2. A path needing more than 65534 steps
// of one kind cannot be held; the search then says so and runs again with FullCost.
struct StepCounts {
  using Word = std::uint32_t;
  static constexpr std::uint32_t kMaxCount = 0xFFFE;  // 0xFFFF in both halves means unreached
  static Cost decode(Word w) {
    const std::uint32_t x = ~w;
    return static_cast<Cost>(x & 0xFFFFu) * detail::kOrthogonal +
           static_cast<Cost>(x >> 16) * detail::kDiagonal;
  }
  static Word start() { return ~Word{0}; }
  static Word step(Word from, int move) { return ~(~from + (move < 4 ? Word{1} : Word{1} << 16)); }
  // True when a step out of `w` could not be counted.
  static bool full(Word w) {
    const std::uint32_t x = ~w;
    return (x & 0xFFFFu) >= kMaxCount || (x >> 16) >= kMaxCount;
  }
};

// FullCost: the 8-byte fixed-point cost itself, XOR kInfinity.
struct FullCost {
  using Word = Cost;
  static Cost decode(Word w) { return w ^ kInfinity; }
  static Word start() { return 0 ^ kInfinity; }
  static bool full(Word) { return false; }
};

struct FreeDeleter {
  void operator()(void* p) const { std::free(p); }
};

// Penalties of a weighted search (see CellCosts) in the padded layout; unused when unweighted.
struct Penalties {
  std::vector<std::uint8_t> q;
  Cost unit[8]{};
};

// The search proper; returns false (and no path) when G ran out of room. W: the moves carry the
// penalties `pen` (only with FullCost: weighted costs do not decompose into step counts).
template <class G, bool W = false>
bool search(const OccupancyGrid& grid, const Cell& start, const Cell& goal, GridPath& out,
            const Penalties* pen = nullptr) {
  detail::PaddedGrid pg(grid);
  const detail::MoveTable& moves = pg.moves();
  const std::uint8_t* q = W ? pen->q.data() : nullptr;
  // The cost of move k from u to w.
  auto move_cost = [&](int k, int u, int w) __attribute__((always_inline)) {
    if constexpr (W) {
      return moves.cost[k] + pen->unit[k] * (Cost{q[u]} + Cost{q[w]});
    } else {
      (void)u;
      (void)w;
      return moves.cost[k];
    }
  };
  const int width = pg.width();
  // One byte per vertex besides g: bit 0 blocked (the grid's flag), bit 1 closed. The byte array
  // stays in cache where g does not, so the move tests read it rather than g.
  constexpr std::uint8_t kBlocked = 1;
  constexpr std::uint8_t kClosed = 2;
  std::uint8_t* state = pg.mutable_data();
  using Word = typename G::Word;
  const std::unique_ptr<Word[], FreeDeleter> g_buf(
      static_cast<Word*>(std::calloc(pg.size(), sizeof(Word))));
  if (!g_buf) throw std::bad_alloc();
  Word* const g = g_buf.get();
  detail::KeyStackQueue open;

  const int s = pg.id(start);
  const int t = pg.id(goal);
  g[s] = G::start();
  // Each entry carries its vertex's row, sparing a division per pop.
  open.push(static_cast<std::uint64_t>(detail::octile(start.row, start.col, goal.row, goal.col)), s,
            start.row);
  std::size_t expanded = 0;
  bool found = false;
  while (!open.empty()) {
    const detail::KeyStackQueue::Entry top = open.pop();
    const int u = top.v;
    // Lazy deletion: a vertex pushed again with a lower cost leaves an older entry behind, which
    // comes out after the vertex is closed.
    if (state[u] & kClosed) continue;
    if (u == t) {
      found = true;
      break;
    }
    const Word wu = g[u];
    if (G::full(wu)) return false;
    state[u] |= kClosed;
    ++expanded;
    const int r = top.tag;
    const int c = u - (r + 1) * width - 1;
    const Cost gu = G::decode(wu);
    auto relax = [&](int k, int wr, int wc) __attribute__((always_inline)) {
      const int w = u + moves.offset[k];
      const Cost cand = gu + move_cost(k, u, w);
      if (cand >= G::decode(g[w])) return;
      if constexpr (std::is_same_v<G, FullCost>) {
        g[w] = cand ^ kInfinity;
      } else {
        g[w] = G::step(wu, k);
      }
      // w's expansion reads the rows above and below it, often far from anything touched lately.
      __builtin_prefetch(g + w - width);
      __builtin_prefetch(g + w + width);
      const Cost f = cand + detail::octile(wr, wc, goal.row, goal.col);
      open.push(static_cast<std::uint64_t>(f), w, wr);
    };
    // Unrolled, N, S, W, E, NW, NE, SW, SE; a diagonal needs both orthogonal cells beside it free.
    const bool n = !(state[u - width] & kBlocked);
    const bool so = !(state[u + width] & kBlocked);
    const bool we = !(state[u - 1] & kBlocked);
    const bool ea = !(state[u + 1] & kBlocked);
    if (n) relax(0, r - 1, c);
    if (so) relax(1, r + 1, c);
    if (we) relax(2, r, c - 1);
    if (ea) relax(3, r, c + 1);
    if (n && we && !(state[u - width - 1] & kBlocked)) relax(4, r - 1, c - 1);
    if (n && ea && !(state[u - width + 1] & kBlocked)) relax(5, r - 1, c + 1);
    if (so && we && !(state[u + width - 1] & kBlocked)) relax(6, r + 1, c - 1);
    if (so && ea && !(state[u + width + 1] & kBlocked)) relax(7, r + 1, c + 1);
  }
  out.expanded = expanded;
  if (!found) return true;
  // Back from the goal along exact equalities g(p) + c(p, v) = g(v): such a p lies on an optimal
  // path (g(p) >= its optimum and g(v) is optimal), so no per-vertex parent is kept.
  for (int v = t;;) {
    out.path.push_back(pg.cell(v));
    if (v == s) break;
    const Cost gv = G::decode(g[v]);
    const bool n = !(state[v - width] & kBlocked);
    const bool so = !(state[v + width] & kBlocked);
    const bool we = !(state[v - 1] & kBlocked);
    const bool ea = !(state[v + 1] & kBlocked);
    const bool legal[8] = {n,
                           so,
                           we,
                           ea,
                           n && we && !(state[v - width - 1] & kBlocked),
                           n && ea && !(state[v - width + 1] & kBlocked),
                           so && we && !(state[v + width - 1] & kBlocked),
                           so && ea && !(state[v + width + 1] & kBlocked)};
    int k = 0;
    while (k < 8 &&
           !(legal[k] &&
             G::decode(g[v + moves.offset[k]]) + move_cost(k, v + moves.offset[k], v) == gv)) {
      ++k;
    }
    // Unreachable while the search invariants hold; a bug must not walk off the grid.
    if (k == 8) throw std::logic_error("astar: no predecessor on an optimal path");
    v += moves.offset[k];
  }
  std::reverse(out.path.begin(), out.path.end());
  out.cost = W ? detail::fixed_to_cells(G::decode(g[t])) : detail::path_length_cells(out.path);
  return true;
}

}  // namespace

GridPath astar(const OccupancyGrid& grid, const Cell& start, const Cell& goal) {
  detail::check_free_endpoint(grid, start, "start");
  detail::check_free_endpoint(grid, goal, "goal");
  GridPath out;
  if (start == goal) {
    out.path = {start};
    out.cost = 0.0;
    return out;
  }
  if (search<StepCounts>(grid, start, goal, out)) return out;
  out = GridPath{};
  search<FullCost>(grid, start, goal, out);
  return out;
}

GridPath astar(const OccupancyGrid& grid, const Cell& start, const Cell& goal,
               const CellCosts& costs) {
  detail::check_free_endpoint(grid, start, "start");
  detail::check_free_endpoint(grid, goal, "goal");
  costs.validate(grid.rows(), grid.cols());
  if (!costs.active()) return astar(grid, start, goal);
  GridPath out;
  if (start == goal) {
    out.path = {start};
    out.cost = 0.0;
    return out;
  }
  Penalties pen;
  pen.q = detail::padded_costs(costs.cost, grid.rows(), grid.cols());
  for (int k = 0; k < 8; ++k) {
    pen.unit[k] =
        detail::penalty_unit(k < 4 ? detail::kOrthogonal : detail::kDiagonal, costs.weight);
  }
  search<FullCost, true>(grid, start, goal, out, &pen);
  return out;
}

}  // namespace chairnav
