#pragma once
/// Cell path -> way-points for the local planner (the paper's Fig. 1 "way-points"), in metres.

#include <vector>

#include "chairnav/geometry.hpp"
#include "chairnav/grid.hpp"

namespace chairnav {

/// Way-points [m] for a cell path (start..goal). Keeps the turning points of the path (cells where
/// the step direction changes) and the goal, dropping the start cell itself. With
/// `line_of_sight`, greedily skips way-points while the straight segment between the kept ones
/// crosses only free cells of `cspace` (the configuration-space grid). An empty path gives no
/// way-points; a one-cell path gives that cell's centre. Throws InvalidArgument naming the cells
/// for a cell outside `cspace`, a step that is not to one of the 8 neighbours, a blocked cell
/// after the first, or a diagonal step past a blocked corner.
std::vector<Vec2> waypoints(const std::vector<Cell>& path, const OccupancyGrid& cspace,
                            bool line_of_sight = true);

/// True when the segment a-b [m] crosses only free, in-bounds cells of `grid` (every cell the
/// segment touches, corners included).
bool line_of_sight(const OccupancyGrid& grid, const Vec2& a, const Vec2& b);

}  // namespace chairnav
