#pragma once
/// The navigator's footprint-aware layer between D* Lite and the local planner: a Hybrid-A*
/// (FootprintSearch) path for the chair's true outline through the part of the D* Lite path
/// ahead, and the carrot on it that every local planner steers to (path following instead of
/// way-point to way-point, so that the chair swings wide before a door because the path does).

#include <cstddef>
#include <string>
#include <vector>

#include "chairnav/footprint.hpp"
#include "chairnav/footprint_search.hpp"
#include "chairnav/geometry.hpp"
#include "chairnav/grid.hpp"

namespace chairnav {

/// Settings of RefinedPath (the navigator's refine_* and lookahead fields).
struct RefinementParams {
  bool enabled{true};
  double horizon{7.0};    ///< refine through this much of the D* Lite path ahead [m]
  double lookahead{0.8};  ///< the carrot's distance along the path ahead of the chair [m]
  /// Refine only on grids at least this fine [m/cell]: on the paper's 1 m cells the raster is
  /// far coarser than the chair, and the way-points stay as they were.
  double max_resolution{0.1};
  void validate() const;
};

/// A refined path and its carrot. Not thread-safe (the search reuses scratch buffers).
class RefinedPath {
 public:
  /// On `prior` (the raw prior map; sensed cells come through add_obstacles). Inactive when
  /// disabled or when the grid is coarser than max_resolution.
  RefinedPath(const Footprint& footprint, const OccupancyGrid& prior, const RefinementParams& p);

  bool active() const { return active_; }
  /// A refined path is being followed (the last refine() found one and nothing blocked it).
  bool valid() const { return valid_; }
  /// The last search's outcome.
  const FootprintPath& last() const { return last_; }
  const std::vector<Pose2>& poses() const { return last_.poses; }
  std::size_t searches() const { return searches_; }

  /// Newly sensed (raw) cells. Returns true when they block the refined path ahead.
  bool add_obstacles(const std::vector<Cell>& cells);
  /// Searches from `pose` toward the point `horizon` along `path` (cell centres of the D* path,
  /// chair to goal) or the goal itself when nearer; true when a path was found.
  bool refine(const Pose2& pose, const std::vector<Vec2>& path, const Vec2& goal);
  /// Cells of the D* path ahead (within the horizon) where no heading fits the footprint, grown
  /// into the neighbouring free cells of the same gap: truly impassable for the chair's axle.
  std::vector<Cell> impassable(const std::vector<Cell>& path) const;
  /// The carrot for a chair at `pose` [m]: lookahead along the path past the nearest pose (the
  /// goal itself once the path ends there). Advances monotonically along the path.
  Vec2 carrot(const Pose2& pose);
  /// The path should be searched again: the chair is near its end (and its end is not the goal)
  /// or has left it by more than `off_path` [m].
  bool needs_refresh(const Pose2& pose, double off_path = 0.4) const;
  void invalidate() { valid_ = false; }

 private:
  RefinementParams params_;
  bool active_{false};
  bool valid_{false};
  bool ends_at_goal_{false};
  Vec2 goal_{0.0, 0.0};
  FootprintSearch search_;
  FootprintPath last_;
  std::vector<double> along_;  // arc length of each pose from the path's start [m]
  std::size_t near_{0};        // index of the pose nearest the chair, last time asked
  std::size_t searches_{0};
};

}  // namespace chairnav
