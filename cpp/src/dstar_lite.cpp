// D* Lite, the optimised version of Koenig & Likhachev (2002), Fig. 4. (A* is in astar.cpp.)
#include "chairnav/dstar_lite.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "chairnav/errors.hpp"
#include "dstar_queue.hpp"
#include "grid_moves.hpp"
#include "padded_grid.hpp"

namespace chairnav {

using detail::Cost;
using detail::HeapKey;
using detail::kInfinity;

struct DStarLite::Impl {
  OccupancyGrid grid;            // the caller's view, kept current
  detail::PaddedGrid pg;         // the same flags with a blocked border: the search's view
  CellCosts costs;               // the caller's view of the penalties, kept current
  bool weighted;                 // costs.active(): the searches take the weighted move costs
  std::vector<std::uint8_t> pq;  // penalties in the padded layout (empty when unweighted)
  Cost unit[8];                  // fixed-point penalty per unit of q_u + q_v, per move
  Cell start;
  Cell goal;
  int width;  // padded row length; vertex ids index the padded grid
  int goal_id;
  // g: the current estimate of the cost to the goal; rhs: the one-step look-ahead, min over
  // successors of c + g. Side by side, since the search reads them together.
  struct Node {
    Cost g;
    Cost rhs;
  };
  std::vector<Node> node;
  // U, with stale-entry skipping: every UpdateVertex pushes the vertex's current key, and an entry
  // is outdated once its vertex is consistent or min(g, rhs) moved on from its k2. Each entry's
  // tag is its vertex's row, sparing divisions.
  detail::DStarQueue queue;
  std::size_t compact_at{kMinCompact};  // queue size that triggers dropping outdated entries
  Cost km{0};  // key modifier: sum of h(previous start, new start) over the chair's moves
  std::vector<int> touched;  // update_cells scratch, kept to avoid allocating per call
  std::size_t expanded{0};
  std::size_t total_expanded{0};
  std::size_t plans{0};
  double cost{std::numeric_limits<double>::infinity()};

  Impl(OccupancyGrid grid_in, const Cell& s, const Cell& t, CellCosts costs_in)
      : grid(std::move(grid_in)),
        pg(grid),
        costs(std::move(costs_in)),
        weighted(costs.active()),
        start(s),
        goal(t),
        width(pg.width()),
        goal_id(pg.id(t)),
        node(pg.size(), Node{kInfinity, kInfinity}) {
    if (weighted) pq = detail::padded_costs(costs.cost, grid.rows(), grid.cols());
    for (int k = 0; k < 8; ++k) {
      unit[k] = weighted ? detail::penalty_unit(pg.moves().cost[k], costs.weight) : 0;
    }
    // Initialize() of Fig. 4.
    node[goal_id].rhs = 0;
    queue.push({h(goal.row, goal.col), 0}, goal_id, goal.row);
  }

  static constexpr std::size_t kMinCompact = 4096;
  // Row and column steps of the moves in pg.moves() order (N, S, W, E, NW, NE, SW, SE).
  static constexpr int kMoveRow[8] = {-1, 1, 0, 0, -1, -1, 1, 1};
  static constexpr int kMoveCol[8] = {0, 0, -1, 1, -1, 1, -1, 1};

  Cost h(int r, int c) const { return detail::octile(start.row, start.col, r, c); }

  // CalculateKey(s) = [min(g, rhs) + h(start, s) + km; min(g, rhs)].
  HeapKey key(int v, int r, int c) const {
    const Cost m = std::min(node[v].g, node[v].rhs);
    if (m >= kInfinity) return {kInfinity, kInfinity};
    return {m + h(r, c) + km, m};
  }

  // An entry still stands for its vertex in U. (Of two live-looking entries for one vertex the
  // one with the lower key surfaces first; once the vertex is processed the other is outdated.)
  bool live(const detail::DStarQueue::Item& e) const {
    return node[e.v].g != node[e.v].rhs && e.k2 == std::min(node[e.v].g, node[e.v].rhs);
  }

  // UpdateVertex(v): a consistent vertex simply leaves its entries to go stale.
  [[gnu::always_inline]] inline void update_vertex(int v, int r, int c) {
    if (node[v].g == node[v].rhs) return;
    queue.push(key(v, r, c), v, r);
    if (queue.size() >= compact_at) compact();
  }

  // Drops the outdated entries once the queue has doubled since the last time, which bounds the
  // garbage to the live entries' number and costs O(1) per push, amortised.
  [[gnu::noinline]] void compact() {
    queue.compact([this](Cost, const detail::DStarQueue::Item& e) { return live(e); });
    compact_at = std::max(kMinCompact, 2 * queue.size());
  }

  // The cost of move k from u to its neighbour w.
  template <bool W>
  [[gnu::always_inline]] inline Cost move_cost(int k, int u, int w) const {
    if constexpr (W) {
      return pg.moves().cost[k] + unit[k] * (Cost{pq[u]} + Cost{pq[w]});
    } else {
      (void)u;
      (void)w;
      return pg.moves().cost[k];
    }
  }

  // Calls f(w, row, col, cost) for each legal move out of vertex u = (r, c), unrolled in the fixed
  // order N, S, W, E, NW, NE, SW, SE; a diagonal needs both orthogonal cells beside it free. The
  // moves are symmetric, so these are u's successors and its predecessors alike.
  template <bool W, class F>
  [[gnu::always_inline]] inline void for_moves(int u, int r, int c, F&& f) const {
    const std::uint8_t* b = pg.data();
    if (b[u]) return;
    const int w = width;
    const bool n = !b[u - w];
    const bool s = !b[u + w];
    const bool we = !b[u - 1];
    const bool e = !b[u + 1];
    if (n) f(u - w, r - 1, c, move_cost<W>(0, u, u - w));
    if (s) f(u + w, r + 1, c, move_cost<W>(1, u, u + w));
    if (we) f(u - 1, r, c - 1, move_cost<W>(2, u, u - 1));
    if (e) f(u + 1, r, c + 1, move_cost<W>(3, u, u + 1));
    if (n && we && !b[u - w - 1]) f(u - w - 1, r - 1, c - 1, move_cost<W>(4, u, u - w - 1));
    if (n && e && !b[u - w + 1]) f(u - w + 1, r - 1, c + 1, move_cost<W>(5, u, u - w + 1));
    if (s && we && !b[u + w - 1]) f(u + w - 1, r + 1, c - 1, move_cost<W>(6, u, u + w - 1));
    if (s && e && !b[u + w + 1]) f(u + w + 1, r + 1, c + 1, move_cost<W>(7, u, u + w + 1));
  }

  // The moves of for_moves() out of u that lower their target's rhs below g(u) + step, as bit k
  // for move k (offsets in pg.moves()). Branch-free: whether a neighbour is free and whether it
  // improves are coin tosses on a random map, and a mispredicted branch per neighbour cost more
  // than loading all eight rhs values (three short runs of adjacent memory).
  template <bool W>
  [[gnu::always_inline]] inline unsigned improving_moves(int u, Cost gu) const {
    const std::uint8_t* b = pg.data();
    const int w = width;
    const unsigned n = b[u - w] == 0;
    const unsigned s = b[u + w] == 0;
    const unsigned we = b[u - 1] == 0;
    const unsigned e = b[u + 1] == 0;
    const unsigned legal = n | s << 1 | we << 2 | e << 3 | (n & we & (b[u - w - 1] == 0)) << 4 |
                           (n & e & (b[u - w + 1] == 0)) << 5 |
                           (s & we & (b[u + w - 1] == 0)) << 6 | (s & e & (b[u + w + 1] == 0)) << 7;
    const detail::MoveTable& m = pg.moves();
    unsigned better = 0;
    for (int k = 0; k < 8; ++k) {
      better |= static_cast<unsigned>(gu + move_cost<W>(k, u, u + m.offset[k]) <
                                      node[u + m.offset[k]].rhs)
                << k;
    }
    return b[u] ? 0u : legal & better;
  }

  // min over successors s' of c(v, s') + g(s'); infinity for a blocked cell (it has no edges).
  template <bool W>
  Cost best_successor(int v, int r, int c) const {
    Cost best = kInfinity;
    for_moves<W>(v, r, c, [&](int w, int, int, Cost step) {
      if (node[w].g < kInfinity) best = std::min(best, node[w].g + step);
    });
    return best;
  }

  template <bool W>
  void compute_shortest_path() {
    const int s = pg.id(start);
    for (;;) {
      while (!queue.empty() && !live(queue.top())) queue.pop();
      if (queue.empty()) break;
      const detail::DStarQueue::Item top = queue.top();  // a copy: pushes below may reallocate
      const HeapKey top_key{queue.top_k1(), top.k2};
      if (!(top_key < key(s, start.row, start.col)) && !(node[s].rhs > node[s].g)) break;
      const int u = top.v;
      const int ur = top.tag;
      const int uc = u - (ur + 1) * width - 1;
      const HeapKey k_new = key(u, ur, uc);
      queue.pop();
      if (top_key < k_new) {
        // The key was computed for an earlier start: re-queue with the current one.
        queue.push(k_new, u, ur);
        continue;
      }
      ++expanded;
      if (node[u].g > node[u].rhs) {
        // Over-consistent: u's cost is final; relax its predecessors.
        node[u].g = node[u].rhs;
        const Cost gu = node[u].g;
        // (The goal needs no exclusion here or below: its rhs of 0 is never beaten nor matched
        // by g + step > 0.)
        const detail::MoveTable& m = pg.moves();
        for (unsigned moves = improving_moves<W>(u, gu); moves != 0; moves &= moves - 1) {
          const int k = __builtin_ctz(moves);
          const int p = u + m.offset[k];
          node[p].rhs = gu + move_cost<W>(k, u, p);
          // p is expanded later, reading the rhs of its neighbours; the rows above and below it
          // are often far from anything touched lately, and their latency showed in profiles.
          __builtin_prefetch(&node[p - width - 1]);
          __builtin_prefetch(&node[p - width + 1]);
          __builtin_prefetch(&node[p + width - 1]);
          __builtin_prefetch(&node[p + width + 1]);
          update_vertex(p, ur + kMoveRow[k], uc + kMoveCol[k]);
        }
      } else {
        // Under-consistent: u's old cost was too low; every predecessor that relied on it
        // recomputes its look-ahead.
        const Cost g_old = node[u].g;
        node[u].g = kInfinity;
        for_moves<W>(u, ur, uc, [&](int p, int pr, int pc, Cost step) {
          if (node[p].rhs == g_old + step) {
            node[p].rhs = best_successor<W>(p, pr, pc);
            update_vertex(p, pr, pc);
          }
        });
        update_vertex(u, ur, uc);
      }
    }
  }

  // Follows argmin c(s, s') + g(s') from the start, which Koenig & Likhachev prove is a shortest
  // path once compute_shortest_path() has returned with rhs(start) finite. Among equally good
  // successors it keeps the previous step's direction: fewer turns, fewer way-points.
  template <bool W>
  std::vector<Cell> extract_path(Cost& total) const {
    std::vector<Cell> path{start};
    int v = pg.id(start);
    int r = start.row;
    int c = start.col;
    int dr = 0;
    int dc = 0;
    const std::size_t limit = grid.size();
    total = 0;
    while (v != goal_id) {
      Cost best = kInfinity;
      Cost best_step = 0;
      int bv = -1, br = 0, bc = 0;
      for_moves<W>(v, r, c, [&](int w, int wr, int wc, Cost step) {
        if (node[w].g >= kInfinity) return;
        const Cost cand = node[w].g + step;
        if (cand < best || (cand == best && wr - r == dr && wc - c == dc)) {
          best = cand;
          best_step = step;
          bv = w;
          br = wr;
          bc = wc;
        }
      });
      total += best_step;
      // Both guards are unreachable when the search invariants hold; they turn a bug into
      // "no path" instead of an endless loop.
      if (bv < 0 || path.size() > limit) return {};
      dr = br - r;
      dc = bc - c;
      v = bv;
      r = br;
      c = bc;
      path.push_back({r, c});
    }
    return path;
  }

  std::vector<Cell> plan() {
    ++plans;
    expanded = 0;
    cost = std::numeric_limits<double>::infinity();
    // A blocked start or goal has no edges: no path, and nothing to search. The queue keeps the
    // pending changes for when it is freed.
    if (pg.blocked(pg.id(start)) || pg.blocked(goal_id)) return {};
    weighted ? compute_shortest_path<true>() : compute_shortest_path<false>();
    total_expanded += expanded;
    if (node[pg.id(start)].rhs >= kInfinity) return {};
    Cost total = 0;
    std::vector<Cell> path = weighted ? extract_path<true>(total) : extract_path<false>(total);
    // Unweighted: the exact sum of 1s and sqrt(2)s; weighted: the fixed-point sum the search
    // minimised (the rounding of sqrt(2) and of the penalty units is then part of the cost).
    cost = path.empty() ? std::numeric_limits<double>::infinity()
           : weighted   ? detail::fixed_to_cells(total)
                        : detail::path_length_cells(path);
    return path;
  }

  void set_cell(const Cell& cell, bool value) {
    const int v = pg.id(cell);
    if (pg.blocked(v) == value) return;
    pg.set(v, value);
    grid.cells()[grid.index(cell)] = value ? 1 : 0;
    // The cell's own edges and the diagonals between its orthogonal neighbours change, so the
    // cell and its 8 neighbours are the vertices whose outgoing edge costs changed (border
    // vertices among them are skipped in repair_touched).
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) touched.push_back(v + dr * width + dc);
    }
  }

  void repair_touched() {
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    const int rows = grid.rows();
    const int cols = grid.cols();
    for (const int v : touched) {
      if (v == goal_id) continue;
      const int r = v / width - 1;
      const int c = v - (r + 1) * width - 1;
      if (r < 0 || r >= rows || c < 0 || c >= cols) continue;  // the border
      node[v].rhs = weighted ? best_successor<true>(v, r, c) : best_successor<false>(v, r, c);
      update_vertex(v, r, c);
    }
    touched.clear();
  }

  void set_cost(const Cell& cell, std::uint8_t value) {
    const std::size_t i = static_cast<std::size_t>(grid.index(cell));
    if (costs.cost[i] == value) return;
    costs.cost[i] = value;
    const int v = pg.id(cell);
    pq[v] = value;
    // Every edge at the cell changes: the cell and its 8 neighbours have new outgoing costs.
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) touched.push_back(v + dr * width + dc);
    }
  }
};

void CellCosts::validate(int rows, int cols) const {
  require_finite(weight, "costs weight");
  if (weight < 0.0 || weight > kMaxWeight) {
    throw InvalidArgument("costs weight must be in [0, " + format_number(kMaxWeight) + "], got " +
                          format_number(weight));
  }
  if (cost.empty()) return;
  const std::size_t n = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  if (cost.size() != n) {
    throw InvalidArgument("costs has " + std::to_string(cost.size()) + " values for a " +
                          std::to_string(rows) + "x" + std::to_string(cols) + " grid");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (cost[i] > kMaxCost) {
      throw InvalidArgument(
          "cost " + std::to_string(cost[i]) + " of cell " +
          to_string(Cell{static_cast<int>(i / cols), static_cast<int>(i % cols)}) + " is above " +
          std::to_string(kMaxCost) + " (lethal cells are blocked cells, not costs)");
    }
  }
  if (active()) detail::check_cost_range(n, weight);
}

DStarLite::DStarLite(OccupancyGrid grid, const Cell& start, const Cell& goal)
    : DStarLite(std::move(grid), start, goal, CellCosts{}) {}

DStarLite::DStarLite(OccupancyGrid grid, const Cell& start, const Cell& goal, CellCosts costs) {
  detail::check_free_endpoint(grid, start, "start");
  detail::check_free_endpoint(grid, goal, "goal");
  costs.validate(grid.rows(), grid.cols());
  impl_ = std::make_unique<Impl>(std::move(grid), start, goal, std::move(costs));
}

DStarLite::~DStarLite() = default;
DStarLite::DStarLite(const DStarLite& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
DStarLite& DStarLite::operator=(const DStarLite& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
DStarLite::DStarLite(DStarLite&& other) noexcept = default;
DStarLite& DStarLite::operator=(DStarLite&& other) noexcept = default;

std::vector<Cell> DStarLite::plan() { return impl_->plan(); }
double DStarLite::path_cost() const { return impl_->cost; }

void DStarLite::update_cells(const std::vector<Cell>& cells, bool blocked) {
  for (const Cell& c : cells) impl_->grid.check_in_bounds(c, "cell");
  for (const Cell& c : cells) impl_->set_cell(c, blocked);
  impl_->repair_touched();
}

void DStarLite::update_cells(const std::vector<Cell>& cells, const std::vector<bool>& blocked) {
  if (blocked.size() != cells.size()) {
    throw InvalidArgument("blocked has " + std::to_string(blocked.size()) + " flags for " +
                          std::to_string(cells.size()) + " cells");
  }
  for (const Cell& c : cells) impl_->grid.check_in_bounds(c, "cell");
  for (std::size_t k = 0; k < cells.size(); ++k) impl_->set_cell(cells[k], blocked[k]);
  impl_->repair_touched();
}

void DStarLite::update_costs(const std::vector<Cell>& cells,
                             const std::vector<std::uint8_t>& costs) {
  if (impl_->costs.cost.empty()) {
    throw InvalidArgument("update_costs needs a planner built with costs");
  }
  if (costs.size() != cells.size()) {
    throw InvalidArgument("costs has " + std::to_string(costs.size()) + " values for " +
                          std::to_string(cells.size()) + " cells");
  }
  for (std::size_t k = 0; k < cells.size(); ++k) {
    impl_->grid.check_in_bounds(cells[k], "cell");
    if (costs[k] > CellCosts::kMaxCost) {
      throw InvalidArgument("cost " + std::to_string(costs[k]) + " of cell " + to_string(cells[k]) +
                            " is above " + std::to_string(CellCosts::kMaxCost));
    }
  }
  if (!impl_->weighted) {
    // Weight 0: the penalties are kept for the caller but cost nothing.
    for (std::size_t k = 0; k < cells.size(); ++k) {
      impl_->costs.cost[static_cast<std::size_t>(impl_->grid.index(cells[k]))] = costs[k];
    }
    return;
  }
  for (std::size_t k = 0; k < cells.size(); ++k) impl_->set_cost(cells[k], costs[k]);
  impl_->repair_touched();
}

void DStarLite::move_start(const Cell& start) {
  impl_->grid.check_in_bounds(start, "start");
  // Fig. 4 adds h(s_last, s_start) to km lazily, when edge costs change; doing it on every move
  // is equivalent and keeps the queue's keys valid lower bounds even if plan() is called after a
  // move with no change.
  impl_->km += detail::octile(impl_->start.row, impl_->start.col, start.row, start.col);
  impl_->start = start;
}

const OccupancyGrid& DStarLite::grid() const { return impl_->grid; }
const CellCosts& DStarLite::costs() const { return impl_->costs; }
const Cell& DStarLite::start() const { return impl_->start; }
const Cell& DStarLite::goal() const { return impl_->goal; }
std::size_t DStarLite::expanded() const { return impl_->expanded; }
std::size_t DStarLite::total_expanded() const { return impl_->total_expanded; }
std::size_t DStarLite::plans() const { return impl_->plans; }
std::size_t DStarLite::queue_size() const { return impl_->queue.size(); }

std::size_t DStarLite::memory_bytes() const {
  return impl_->node.capacity() * sizeof(Impl::Node) + impl_->queue.memory_bytes() +
         impl_->touched.capacity() * sizeof(int) + impl_->pq.capacity();
}

}  // namespace chairnav
