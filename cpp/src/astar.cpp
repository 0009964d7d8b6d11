// Plain A* with the rules of grid_moves.hpp: the reference D* Lite is tested against.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "chairnav/dstar_lite.hpp"
#include "chairnav/grid_moves.hpp"

namespace chairnav {

using detail::Cost;
using detail::kInfinity;

namespace {

struct OpenEntry {
  Cost f;
  Cost g;
  int v;
};

// std heaps keep the "largest" on top, so this orders by "worse". Among equal f the entry with the
// larger g (nearer the goal) wins: with the many exact ties of an 8-connected grid this keeps A*
// from expanding whole plateaus of equally good cells.
struct Worse {
  bool operator()(const OpenEntry& a, const OpenEntry& b) const {
    if (a.f != b.f) return a.f > b.f;
    if (a.g != b.g) return a.g < b.g;
    return a.v > b.v;
  }
};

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
  const int rows = grid.rows();
  const int cols = grid.cols();
  const std::uint8_t* blocked = grid.cells().data();
  const std::size_t n = grid.size();
  std::vector<Cost> g(n, kInfinity);
  std::vector<std::int32_t> parent(n, -1);
  std::vector<std::uint8_t> closed(n, 0);
  std::vector<OpenEntry> open;
  open.reserve(1024);

  const int s = grid.index(start);
  const int t = grid.index(goal);
  g[s] = 0;
  open.push_back({detail::octile(start.row, start.col, goal.row, goal.col), 0, s});
  std::size_t expanded = 0;
  bool found = false;
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), Worse{});
    const OpenEntry top = open.back();
    open.pop_back();
    // Lazy deletion: skip entries superseded by a cheaper push or already closed.
    if (closed[top.v] || top.g != g[top.v]) continue;
    if (top.v == t) {
      found = true;
      break;
    }
    closed[top.v] = 1;
    ++expanded;
    const int r = top.v / cols;
    const int c = top.v - r * cols;
    detail::for_each_move(blocked, rows, cols, r, c, [&](int w, int wr, int wc, Cost step) {
      const Cost cand = top.g + step;
      if (cand < g[w]) {
        g[w] = cand;
        parent[w] = top.v;
        open.push_back({cand + detail::octile(wr, wc, goal.row, goal.col), cand, w});
        std::push_heap(open.begin(), open.end(), Worse{});
      }
    });
  }
  out.expanded = expanded;
  if (!found) return out;
  for (int v = t; v != -1; v = parent[v]) out.path.push_back(grid.cell_of_index(v));
  std::reverse(out.path.begin(), out.path.end());
  out.cost = detail::path_length_cells(out.path);
  return out;
}

}  // namespace chairnav
