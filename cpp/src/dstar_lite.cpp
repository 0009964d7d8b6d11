// D* Lite, the optimised version of Koenig & Likhachev (2002), Fig. 4. (A* is in astar.cpp.)
#include "chairnav/dstar_lite.hpp"

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "chairnav/errors.hpp"
#include "chairnav/grid_moves.hpp"
#include "chairnav/indexed_heap.hpp"

namespace chairnav {

using detail::Cost;
using detail::HeapKey;
using detail::kInfinity;

struct DStarLite::Impl {
  OccupancyGrid grid;
  Cell start;
  Cell goal;
  int rows;
  int cols;
  int goal_index;
  std::vector<Cost> g;    // current estimate of the cost to the goal
  std::vector<Cost> rhs;  // one-step look-ahead: min over successors of c + g
  detail::IndexedHeap queue;
  Cost km{0};  // key modifier: sum of h(previous start, new start) over the chair's moves
  std::vector<int> touched;  // update_cells scratch, kept to avoid allocating per call
  std::size_t expanded{0};
  std::size_t total_expanded{0};
  std::size_t plans{0};
  double cost{std::numeric_limits<double>::infinity()};

  Impl(OccupancyGrid grid_in, const Cell& s, const Cell& t)
      : grid(std::move(grid_in)),
        start(s),
        goal(t),
        rows(grid.rows()),
        cols(grid.cols()),
        goal_index(grid.index(t)),
        g(grid.size(), kInfinity),
        rhs(grid.size(), kInfinity),
        queue(grid.size()) {
    // Initialize() of Fig. 4.
    rhs[goal_index] = 0;
    queue.push(goal_index, {h(goal.row, goal.col), 0});
  }

  const std::uint8_t* blocked() const { return grid.cells().data(); }

  Cost h(int r, int c) const { return detail::octile(start.row, start.col, r, c); }

  // CalculateKey(s) = [min(g, rhs) + h(start, s) + km; min(g, rhs)].
  HeapKey key(int v, int r, int c) const {
    const Cost m = std::min(g[v], rhs[v]);
    if (m >= kInfinity) return {kInfinity, kInfinity};
    return {m + h(r, c) + km, m};
  }

  void update_vertex(int v, int r, int c) {
    if (g[v] != rhs[v]) {
      queue.push_or_update(v, key(v, r, c));
    } else if (queue.contains(v)) {
      queue.remove(v);
    }
  }

  // min over successors s' of c(v, s') + g(s'); infinity for a blocked cell (it has no edges).
  Cost best_successor(int r, int c) const {
    Cost best = kInfinity;
    detail::for_each_move(blocked(), rows, cols, r, c, [&](int w, int, int, Cost step) {
      if (g[w] < kInfinity) best = std::min(best, g[w] + step);
    });
    return best;
  }

  void compute_shortest_path() {
    const int s = grid.index(start);
    while (!queue.empty()) {
      const HeapKey start_key = key(s, start.row, start.col);
      if (!(queue.top_key() < start_key) && !(rhs[s] > g[s])) break;
      const int u = queue.top();
      const int ur = u / cols;
      const int uc = u - ur * cols;
      const HeapKey k_old = queue.top_key();
      const HeapKey k_new = key(u, ur, uc);
      if (k_old < k_new) {
        // The key was computed for an earlier start: re-queue with the current one.
        queue.update(u, k_new);
        continue;
      }
      ++expanded;
      if (g[u] > rhs[u]) {
        // Over-consistent: u's cost is final; relax its predecessors.
        g[u] = rhs[u];
        queue.remove(u);
        const Cost gu = g[u];
        detail::for_each_move(blocked(), rows, cols, ur, uc, [&](int p, int pr, int pc, Cost step) {
          if (p != goal_index && gu + step < rhs[p]) {
            rhs[p] = gu + step;
            update_vertex(p, pr, pc);
          }
        });
      } else {
        // Under-consistent: u's old cost was too low; every predecessor that relied on it
        // recomputes its look-ahead.
        const Cost g_old = g[u];
        g[u] = kInfinity;
        detail::for_each_move(blocked(), rows, cols, ur, uc, [&](int p, int pr, int pc, Cost step) {
          if (p != goal_index && rhs[p] == g_old + step) {
            rhs[p] = best_successor(pr, pc);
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
  std::vector<Cell> extract_path() const {
    std::vector<Cell> path{start};
    int v = grid.index(start);
    int r = start.row;
    int c = start.col;
    int dr = 0;
    int dc = 0;
    const std::size_t limit = grid.size();
    while (v != goal_index) {
      Cost best = kInfinity;
      int bv = -1, br = 0, bc = 0;
      detail::for_each_move(blocked(), rows, cols, r, c, [&](int w, int wr, int wc, Cost step) {
        if (g[w] >= kInfinity) return;
        const Cost cand = g[w] + step;
        if (cand < best || (cand == best && wr - r == dr && wc - c == dc)) {
          best = cand;
          bv = w;
          br = wr;
          bc = wc;
        }
      });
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
    const int s = grid.index(start);
    // A blocked start or goal has no edges: no path, and nothing to search. The queue keeps the
    // pending changes for when it is freed.
    if (blocked()[s] || blocked()[goal_index]) return {};
    compute_shortest_path();
    total_expanded += expanded;
    if (rhs[s] >= kInfinity) return {};
    std::vector<Cell> path = extract_path();
    cost = detail::path_length_cells(path);
    return path;
  }

  void set_cell(const Cell& cell, bool value) {
    const int i = grid.index(cell);
    const std::uint8_t flag = value ? 1 : 0;
    if (grid.cells()[i] == flag) return;
    grid.cells()[i] = flag;
    // The cell's own edges and the diagonals between its orthogonal neighbours change, so the
    // cell and its 8 neighbours are the vertices whose outgoing edge costs changed.
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const int r = cell.row + dr;
        const int c = cell.col + dc;
        if (r >= 0 && r < rows && c >= 0 && c < cols) touched.push_back(r * cols + c);
      }
    }
  }

  void repair_touched() {
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    for (const int v : touched) {
      if (v == goal_index) continue;
      const int r = v / cols;
      const int c = v - r * cols;
      rhs[v] = best_successor(r, c);
      update_vertex(v, r, c);
    }
    touched.clear();
  }
};

DStarLite::DStarLite(OccupancyGrid grid, const Cell& start, const Cell& goal) {
  detail::check_free_endpoint(grid, start, "start");
  detail::check_free_endpoint(grid, goal, "goal");
  impl_ = std::make_unique<Impl>(std::move(grid), start, goal);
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

void DStarLite::move_start(const Cell& start) {
  impl_->grid.check_in_bounds(start, "start");
  // Fig. 4 adds h(s_last, s_start) to km lazily, when edge costs change; doing it on every move
  // is equivalent and keeps the queue's keys valid lower bounds even if plan() is called after a
  // move with no change.
  impl_->km += detail::octile(impl_->start.row, impl_->start.col, start.row, start.col);
  impl_->start = start;
}

const OccupancyGrid& DStarLite::grid() const { return impl_->grid; }
const Cell& DStarLite::start() const { return impl_->start; }
const Cell& DStarLite::goal() const { return impl_->goal; }
std::size_t DStarLite::expanded() const { return impl_->expanded; }
std::size_t DStarLite::total_expanded() const { return impl_->total_expanded; }
std::size_t DStarLite::plans() const { return impl_->plans; }
std::size_t DStarLite::queue_size() const { return impl_->queue.size(); }

std::size_t DStarLite::memory_bytes() const {
  return impl_->g.capacity() * sizeof(Cost) + impl_->rhs.capacity() * sizeof(Cost) +
         impl_->queue.memory_bytes() + impl_->touched.capacity() * sizeof(int);
}

}  // namespace chairnav
