#pragma once
/// D* Lite (Koenig & Likhachev 2002, the optimised version of their Fig. 4) on an 8-connected
/// occupancy grid, and plain A* with exactly the same rules as its reference.
///
/// Rules (shared by both): 8-connected moves costing 1 (orthogonal) and sqrt(2) (diagonal) in
/// cells; a diagonal move is allowed only when both orthogonal cells beside it are free (no corner
/// cutting); octile-distance heuristic. Costs are in cells (multiply by the resolution for metres).

#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

#include "chairnav/grid.hpp"

namespace chairnav {

/// Result of a one-shot grid search.
struct GridPath {
  std::vector<Cell> path;  ///< start..goal inclusive; empty when the goal is unreachable
  double cost{std::numeric_limits<double>::infinity()};  ///< [cells]; infinity when no path
  std::size_t expanded{0};  ///< nodes expanded
};

/// Plain A* from scratch: the reference for D* Lite. Start or goal outside the grid or blocked
/// throws InvalidArgument naming the cell; an unreachable goal returns an empty path.
GridPath astar(const OccupancyGrid& grid, const Cell& start, const Cell& goal);

/// Incremental planner: after `update_cells` / `move_start`, the next `plan()` repairs the
/// previous search instead of starting over.
class DStarLite {
 public:
  /// Plans on `grid` (its blocked flags are the configuration space) from `start` to `goal`.
  /// Throws InvalidArgument for a start/goal outside the grid or on a blocked cell.
  DStarLite(OccupancyGrid grid, const Cell& start, const Cell& goal);

  /// The optimal path start..goal inclusive; empty when the goal is unreachable.
  std::vector<Cell> plan();
  /// Cost of the last plan [cells]; infinity when there is no path.
  double path_cost() const;

  /// Blocks (or frees) `cells`. Out-of-bounds cells throw InvalidArgument. Blocking the cell the
  /// chair stands on or the goal is allowed: the next plan() then reports no path.
  void update_cells(const std::vector<Cell>& cells, bool blocked = true);
  /// Sets each cell to its own flag (`blocked.size()` must equal `cells.size()`).
  void update_cells(const std::vector<Cell>& cells, const std::vector<bool>& blocked);
  /// The chair moved to `start` (it need not be adjacent to the old start).
  void move_start(const Cell& start);

  const OccupancyGrid& grid() const;
  const Cell& start() const;
  const Cell& goal() const;
  /// Nodes expanded by the last plan().
  std::size_t expanded() const;
  /// Nodes expanded since construction.
  std::size_t total_expanded() const;

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;
};

}  // namespace chairnav
