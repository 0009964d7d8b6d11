#pragma once
/// D* Lite (Koenig & Likhachev 2002, the optimised version of their Fig. 4) on an 8-connected
/// occupancy grid, and plain A* with exactly the same rules as its reference.
///
/// Rules (shared by both): 8-connected moves costing 1 (orthogonal) and sqrt(2) (diagonal) in
/// cells; a diagonal move is allowed only when both orthogonal cells beside it are free (no corner
/// cutting); octile-distance heuristic. Costs are in cells (multiply by the resolution for metres).
/// With `CellCosts` the moves cost more near obstacles (a weighted grid); the heuristic stays the
/// octile distance, which is still admissible and consistent since no move gets cheaper.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "chairnav/grid.hpp"

namespace chairnav {

/// Result of a one-shot grid search.
struct GridPath {
  std::vector<Cell> path;  ///< start..goal inclusive; empty when the goal is unreachable
  double cost{std::numeric_limits<double>::infinity()};  ///< [cells]; infinity when no path
  std::size_t expanded{0};                               ///< nodes expanded
};

/// Per-cell traversal penalties on Nav2's cost scale: 0 (free space) .. 252 (next to the lethal
/// c-space); lethal cells are the grid's blocked flags, not costs. The move between 8-neighbours
/// u and v of length s [cells] costs s * (1 + weight * (q_u + q_v) / 504): symmetric, so a
/// backward search (D* Lite) and a forward one (A*) see the same graph, and a path through
/// penalty-free cells costs its length. Held in fixed point as s + round(s * weight / 504) *
/// (q_u + q_v), so every comparison stays exact and A* and D* Lite agree bit for bit.
struct CellCosts {
  static constexpr int kMaxCost = 252;  ///< Nav2's highest non-lethal cost
  static constexpr double kMaxWeight = 50.0;
  std::vector<std::uint8_t> cost;  ///< row-major, rows*cols; empty: no penalties
  double weight{1.0};              ///< penalty scale (dimensionless), 0 .. kMaxWeight

  /// Throws InvalidArgument unless `cost` is empty or rows*cols values <= kMaxCost and `weight`
  /// is finite in [0, kMaxWeight] (larger weights could overflow the fixed-point path costs).
  void validate(int rows, int cols) const;
  bool active() const { return !cost.empty() && weight > 0.0; }
};

/// Plain A* from scratch: the reference for D* Lite. Start or goal outside the grid or blocked
/// throws InvalidArgument naming the cell; an unreachable goal returns an empty path.
GridPath astar(const OccupancyGrid& grid, const Cell& start, const Cell& goal);
/// A* on the weighted grid of `costs` (see CellCosts); the reference for a weighted D* Lite.
GridPath astar(const OccupancyGrid& grid, const Cell& start, const Cell& goal,
               const CellCosts& costs);

/// Incremental planner: after `update_cells` / `move_start`, the next `plan()` repairs the
/// previous search instead of starting over.
///
/// The optimised D* Lite of Koenig & Likhachev (2002), Fig. 4: a backward search from the goal,
/// priorities [min(g, rhs) + h(start, s) + km; min(g, rhs)] with the key modifier km, in exact
/// lexicographic order. g and rhs live in one flat array; the queue (dstar_queue.hpp) groups its
/// entries by their exact k1 and skips stale entries (no allocation per node once its buffers
/// have grown).
/// A changed cell updates the rhs of itself and its 8 neighbours: those are exactly the vertices
/// whose edges it alters, including the diagonals between its orthogonal neighbours whose
/// corner-cutting status it decides.
///
/// Memory: 16 bytes per cell (g, rhs) plus 16 bytes per queue entry, plus 2 bytes per cell for
/// the grid and its padded search copy. Copies are independent planners (deep copies).
///
/// Not thread-safe: one planner serves one thread at a time (const members included: plan()
/// changes the search). Different planners share nothing. The Python class serialises its calls.
class DStarLite {
 public:
  /// Plans on `grid` (its blocked flags are the configuration space) from `start` to `goal`.
  /// Throws InvalidArgument for a start/goal outside the grid or on a blocked cell, e.g.
  /// "start (12, 40) is outside the 10x10 grid" or "goal (3, 4) is blocked".
  DStarLite(OccupancyGrid grid, const Cell& start, const Cell& goal);
  /// The same on the weighted grid of `costs` (validated; InvalidArgument names the problem).
  DStarLite(OccupancyGrid grid, const Cell& start, const Cell& goal, CellCosts costs);
  ~DStarLite();
  DStarLite(const DStarLite& other);
  DStarLite& operator=(const DStarLite& other);
  DStarLite(DStarLite&& other) noexcept;
  DStarLite& operator=(DStarLite&& other) noexcept;

  /// The optimal path start..goal inclusive; empty when the goal is unreachable.
  std::vector<Cell> plan();
  /// Cost of the last plan [cells]; infinity when there is no path.
  double path_cost() const;

  /// Blocks (or frees) `cells`. Out-of-bounds cells throw InvalidArgument (before anything
  /// changes). Blocking the cell the chair stands on or the goal is allowed: plan() then reports
  /// no path until it is freed again. Cells already in the requested state cost nothing.
  void update_cells(const std::vector<Cell>& cells, bool blocked = true);
  /// Sets each cell to its own flag (`blocked.size()` must equal `cells.size()`); a cell listed
  /// twice takes its last flag.
  void update_cells(const std::vector<Cell>& cells, const std::vector<bool>& blocked);
  /// Sets the penalty of each cell (values <= CellCosts::kMaxCost; `costs.size()` must equal
  /// `cells.size()`). Throws InvalidArgument on a planner built without costs, on out-of-bounds
  /// cells or bad values, before anything changes. Like update_cells, the next plan() repairs.
  void update_costs(const std::vector<Cell>& cells, const std::vector<std::uint8_t>& costs);
  /// The chair moved to `start` (it need not be adjacent to the old start). Out of bounds throws;
  /// a blocked cell is accepted (plan() then reports no path), as for update_cells.
  void move_start(const Cell& start);

  /// The grid with every update applied.
  const OccupancyGrid& grid() const;
  /// The penalties with every update applied (empty cost vector: an unweighted planner).
  const CellCosts& costs() const;
  const Cell& start() const;
  const Cell& goal() const;
  /// Nodes expanded by the last plan() (0 when nothing changed since the plan before).
  std::size_t expanded() const;
  /// Nodes expanded since construction.
  std::size_t total_expanded() const;
  /// Number of plan() calls so far.
  std::size_t plans() const;
  /// Entries in the priority queue now (outdated ones included until they surface or are
  /// dropped; the queue is compacted whenever it doubles).
  std::size_t queue_size() const;
  /// Bytes held by the search state: g, rhs, the queue's entries (capacity) and the update
  /// scratch buffer; excludes the grid and its padded copy (about 2 bytes per cell).
  std::size_t memory_bytes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace chairnav
