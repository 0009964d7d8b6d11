#include "chairnav/waypoints.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <utility>

#include "chairnav/errors.hpp"

namespace chairnav {

namespace {

// Segments that pass within this distance [cells] of a cell count as touching it: centre-to-centre
// segments through a grid corner must see all four cells there whatever the rounding of the
// world -> cell conversion.
constexpr double kTouch = 1e-9;

// Line of sight in cell units: x grows with the column, y with the row, and cell (r, c) is the
// closed square [c, c+1] x [r, r+1]. Walks the column strips the segment spans and, in each, every
// row its y-range touches: the exact closed supercover, so corner contacts count.
bool clear_in_cells(const OccupancyGrid& grid, double x0, double y0, double x1, double y1) {
  if (x0 > x1) {
    std::swap(x0, x1);
    std::swap(y0, y1);
  }
  const int col_lo = static_cast<int>(std::ceil(x0 - kTouch)) - 1;
  const int col_hi = static_cast<int>(std::floor(x1 + kTouch));
  const double dx = x1 - x0;
  for (int c = col_lo; c <= col_hi; ++c) {
    const double xa = std::max(x0, c - kTouch);
    const double xb = std::min(x1, c + 1 + kTouch);
    if (xa > xb) continue;
    double ya = y0;
    double yb = y1;
    if (dx > 0.0) {
      ya = y0 + (y1 - y0) * ((xa - x0) / dx);
      yb = y0 + (y1 - y0) * ((xb - x0) / dx);
    }
    const double lo = std::min(ya, yb);
    const double hi = std::max(ya, yb);
    const int row_lo = static_cast<int>(std::ceil(lo - kTouch)) - 1;
    const int row_hi = static_cast<int>(std::floor(hi + kTouch));
    for (int r = row_lo; r <= row_hi; ++r) {
      if (r < 0 || r >= grid.rows() || c < 0 || c >= grid.cols()) return false;
      if (grid.blocked_unchecked(r, c)) return false;
    }
  }
  return true;
}

bool clear_between(const OccupancyGrid& grid, const Cell& a, const Cell& b) {
  return clear_in_cells(grid, a.col + 0.5, a.row + 0.5, b.col + 0.5, b.row + 0.5);
}

}  // namespace

bool line_of_sight(const OccupancyGrid& grid, const Vec2& a, const Vec2& b) {
  require_finite(a.x(), "a x");
  require_finite(a.y(), "a y");
  require_finite(b.x(), "b x");
  require_finite(b.y(), "b y");
  const double inv = 1.0 / grid.resolution();
  const Vec2& o = grid.origin();
  return clear_in_cells(grid, (a.x() - o.x()) * inv, (a.y() - o.y()) * inv, (b.x() - o.x()) * inv,
                        (b.y() - o.y()) * inv);
}

std::vector<Vec2> waypoints(const std::vector<Cell>& path, const OccupancyGrid& cspace,
                            bool line_of_sight) {
  // Validate and drop repeated cells (a caller may prepend the cell the chair stands on).
  std::vector<Cell> cells;
  cells.reserve(path.size());
  for (const Cell& cell : path) {
    cspace.check_in_bounds(cell, "path cell");
    if (!cells.empty()) {
      const Cell& prev = cells.back();
      if (cell == prev) continue;
      if (std::abs(cell.row - prev.row) > 1 || std::abs(cell.col - prev.col) > 1) {
        throw InvalidArgument("path steps from " + to_string(prev) + " to " + to_string(cell) +
                              ", which is not one of its 8 neighbours");
      }
      // The planners' rules: a path never enters a blocked cell or cuts a blocked corner. (Its
      // first cell may be blocked: the chair can stand inside an obstacle's c-space margin.)
      if (cspace.blocked_unchecked(cell.row, cell.col)) {
        throw InvalidArgument("path cell " + to_string(cell) + " is blocked");
      }
      if (cell.row != prev.row && cell.col != prev.col) {
        for (const Cell& side : {Cell{prev.row, cell.col}, Cell{cell.row, prev.col}}) {
          if (cspace.blocked_unchecked(side.row, side.col)) {
            throw InvalidArgument("path steps diagonally from " + to_string(prev) + " to " +
                                  to_string(cell) + " past the blocked cell " + to_string(side));
          }
        }
      }
    }
    cells.push_back(cell);
  }
  std::vector<Vec2> out;
  if (cells.empty()) return out;
  if (cells.size() == 1) {
    out.push_back(cspace.cell_center(cells.front()));
    return out;
  }

  // Turning points: where the step direction changes; then the goal.
  std::vector<std::size_t> keep;
  for (std::size_t k = 1; k + 1 < cells.size(); ++k) {
    const int dr0 = cells[k].row - cells[k - 1].row;
    const int dc0 = cells[k].col - cells[k - 1].col;
    const int dr1 = cells[k + 1].row - cells[k].row;
    const int dc1 = cells[k + 1].col - cells[k].col;
    if (dr0 != dr1 || dc0 != dc1) keep.push_back(k);
  }
  keep.push_back(cells.size() - 1);

  if (line_of_sight) {
    // Greedy: from the last kept point (first the start cell), jump to the furthest following
    // turning point that is still in plain sight; the next one is always kept, so a path that
    // starts inside an obstacle's c-space margin still yields its turning points.
    std::vector<std::size_t> shortcut;
    std::size_t anchor = 0;
    std::size_t i = 0;
    while (i < keep.size()) {
      std::size_t j = i;
      while (j + 1 < keep.size() && clear_between(cspace, cells[anchor], cells[keep[j + 1]])) ++j;
      shortcut.push_back(keep[j]);
      anchor = keep[j];
      i = j + 1;
    }
    keep.swap(shortcut);
  }
  out.reserve(keep.size());
  for (const std::size_t k : keep) out.push_back(cspace.cell_center(cells[k]));
  return out;
}

}  // namespace chairnav
