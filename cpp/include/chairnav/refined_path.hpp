#pragma once
/// The navigator's footprint-aware layer between D* Lite and the local planner: a Hybrid-A*
/// (FootprintSearch) path for the chair's true outline through the part of the D* Lite path
/// ahead, and the carrot on it that every local planner steers to (path following instead of
/// way-point to way-point, so that the chair swings wide before a door because the path does).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "chairnav/footprint.hpp"
#include "chairnav/footprint_search.hpp"
#include "chairnav/geometry.hpp"
#include "chairnav/grid.hpp"
#include "chairnav/sensor.hpp"
#include "chairnav/world.hpp"

namespace chairnav {

/// Settings of RefinedPath (the navigator's refine_* and lookahead fields).
struct RefinementParams {
  bool enabled{true};
  double horizon{7.0};    ///< refine through this much of the D* Lite path ahead [m]
  double lookahead{0.8};  ///< the carrot's distance along the path ahead of the chair [m]
  /// Refine only on grids at least this fine [m/cell]: on the paper's 1 m cells the raster is
  /// far coarser than the chair, and the way-points stay as they were.
  double max_resolution{0.1};
  /// A spot where the path turns on the spot by at least this much is a pivot the chair makes
  /// there (Nav2's rotation shim): the carrot stops at it, and the chair turns in place once its
  /// axle is near [rad]. Smaller turns are left to the local planner's steering.
  double pivot_threshold{0.35};
  double pivot_reach{0.1};  ///< the chair pivots once its axle is this close to the spot [m]
  double pivot_done{0.05};  ///< the pivot ends this close to the path's heading [rad]
  /// The navigator's goal tolerance [m]: the path ends within 0.8 times it of the goal.
  double goal_tolerance{0.5};
  /// The search's collision raster is this many times finer per axis than the prior map
  /// (FootprintSearchParams::collision_subdivision), the known obstacles rasterised again on it.
  int collision_subdivision{2};
  void validate() const;
};

/// What the chair tracks on the refined path (RefinedPath::follow).
struct PathReference {
  Vec2 carrot{0.0, 0.0};  ///< the point to steer to [m]
  /// Turn on the spot to `heading` before driving on: the path pivots where the chair is.
  bool pivot{false};
  double heading{0.0};  ///< the heading to pivot to [rad] (when `pivot`)
  /// The turn left to make to it, signed (counter-clockwise positive; the path may turn the long
  /// way round) [rad] (when `pivot`).
  double turn{0.0};
  /// How far the chair is from where the path makes it stop [m]: the pivot the carrot stops at,
  /// or the goal when the path ends there; infinity otherwise.
  double stop{std::numeric_limits<double>::infinity()};
  /// How far the pivot the carrot stops at is [m]; infinity when none lies within the
  /// look-ahead.
  double pivot_distance{std::numeric_limits<double>::infinity()};
  /// The path's heading at the carrot [rad] (the pose it was taken from; NaN without a path).
  double carrot_heading{std::numeric_limits<double>::quiet_NaN()};
  /// The index of the pivot's last pose on the path (when `pivot`), for RefinedPath::pivot_made.
  std::size_t pivot_end{static_cast<std::size_t>(-1)};
};

/// A refined path and its carrot. Not thread-safe (the search reuses scratch buffers).
class RefinedPath {
 public:
  /// On `prior` (the raw prior map; sensed cells come through add_obstacles or add_hits).
  /// Inactive when disabled or when the grid is coarser than max_resolution. The search's
  /// collision raster is `known` (the obstacles `prior` was rasterised from) rasterised again at
  /// the prior's resolution / collision_subdivision; without `known`, `prior` split into
  /// subcells (no finer than the prior, as for a map image).
  RefinedPath(const Footprint& footprint, const OccupancyGrid& prior, const World* known,
              const RefinementParams& p);
  RefinedPath(const Footprint& footprint, const OccupancyGrid& prior, const RefinementParams& p)
      : RefinedPath(footprint, prior, nullptr, p) {}
  RefinedPath(const Footprint& footprint, const OccupancyGrid& prior, const World& known,
              const RefinementParams& p)
      : RefinedPath(footprint, prior, &known, p) {}

  bool active() const { return active_; }
  const RefinementParams& params() const { return params_; }
  /// A refined path is being followed (the last refine() found one and nothing blocked it).
  bool valid() const { return valid_; }
  /// The last search's outcome.
  const FootprintPath& last() const { return last_; }
  const std::vector<Pose2>& poses() const { return last_.poses; }
  std::size_t searches() const { return searches_; }

  /// Newly sensed (raw) cells of the prior's grid, every subcell blocked. Returns true when they
  /// block the refined path ahead.
  bool add_obstacles(const std::vector<Cell>& cells);
  /// A scan's hits, each blocking the collision raster's cell it lies in (hit_cell): the finer
  /// raster keeps what a prior cell would round away. Returns true when they block the refined
  /// path ahead.
  bool add_hits(const Scan& scan);
  /// Searches from `pose` toward the point `horizon` along `path` (cell centres of the D* path,
  /// chair to goal) or the goal itself when nearer; true when a path was found.
  /// `last_word`: a search that finds no way is tried once more at the search's escape_margin
  /// everywhere (FootprintSearch::plan_tight) before it counts as none, as it must before a
  /// navigator ends a run no_path.
  bool refine(const Pose2& pose, const std::vector<Vec2>& path, const Vec2& goal,
              bool last_word = false);
  /// refine() in slices of at most `budget` expansions each
  /// (FootprintSearch::begin), so that a control step can bound its share of a long search:
  /// begin_refine() sets the search up and runs the first slice, resume_refine() the next. Each
  /// returns true once the search has ended; valid(), last() and searches() then tell its outcome
  /// as after refine(). Until then the path followed stays as it was (valid() unless a scan blocks
  /// it). A path found is checked against the cells scans blocked meanwhile: one that meets them
  /// counts as none, "blocked while searching". A pinned start falls back to refine()'s nearby
  /// starts within the last slice; `last_word`'s search at the escape margin runs in slices
  /// after the first. refine() drops a search begun here; resume_refine() without one throws
  /// InvalidArgument. Inactive: begin_refine() ends at once, finding nothing.
  bool begin_refine(const Pose2& pose, const std::vector<Vec2>& path, const Vec2& goal,
                    std::size_t budget, bool last_word = false);
  bool resume_refine(std::size_t budget);
  /// The footprint at `pose` keeps the search's escape margin from every cell it knows blocked:
  /// a start the search does not refuse at once (one within the sweep margin escapes at the
  /// escape margin).
  bool clear_at(const Pose2& pose) const {
    return active_ && !search_.collides(pose, search_.params().escape_margin);
  }
  /// A search begun by begin_refine() has not ended yet.
  bool refining() const { return search_.searching(); }
  /// Cells of the D* path ahead (within the horizon) where no heading fits the footprint, grown
  /// into the neighbouring free cells of the same gap: truly impassable for the chair's axle.
  std::vector<Cell> impassable(const std::vector<Cell>& path) const;
  /// The reference for a chair at `pose`: the carrot lookahead along the path past the nearest
  /// pose (nearest in position and heading; the path's end once it is nearer), cut short
  /// at the next pivot of at least pivot_threshold, and the pivot itself once the axle is within
  /// pivot_reach of it (until the heading is within pivot_done of the path's). Advances
  /// monotonically along the path.
  PathReference follow(const Pose2& pose) { return follow(pose, params_.lookahead); }
  /// The same with another look-ahead [m] (the tight-passage tracker's).
  PathReference follow(const Pose2& pose, double lookahead) {
    locate(pose);
    return reference(pose, lookahead);
  }
  /// Finds the pose of the path nearest the chair at `pose` (in position and heading, searched
  /// forward from the last one), which tight(), remaining() and reference() start from.
  void locate(const Pose2& pose);
  /// follow() from the pose found by the last locate(), without searching for it again.
  PathReference reference(const Pose2& pose, double lookahead) const;
  /// follow(pose).carrot [m].
  Vec2 carrot(const Pose2& pose) { return follow(pose).carrot; }
  /// The chair made the pivot whose last pose is `end` (PathReference::pivot_end): reference()
  /// passes it from now on, also when the heading drifts more than pivot_done off the path's
  /// while the axle is still within pivot_reach of the spot (the chair would stop again to turn
  /// by the few hundredths of a radian left). Until the next search.
  void pivot_made(std::size_t end) {
    if (end < last_.poses.size() && (pivoted_ == kNone || end > pivoted_)) pivoted_ = end;
  }
  /// True when the footprint grown by `margin` [m] meets a blocked cell at a pose of the path
  /// from `behind` [m] before the pose nearest the chair (as of the last locate()) to `ahead` [m]
  /// after it: a tight passage, where the chair must keep to the path. False without a path.
  bool tight(double margin, double behind, double ahead) const;
  /// How far along the path, from the pose nearest the chair (as of the last locate()), the
  /// first pose within `ahead` [m] lies whose footprint grown by `margin` [m] meets a blocked
  /// cell [m]; infinity when none does or without a path.
  double tight_distance(double margin, double ahead) const;
  /// True when the path's poses from the one nearest the chair (as of the last locate()) to
  /// `ahead` [m] after it, each moved by `offset` [m], keep the footprint grown by `margin` [m]
  /// clear of every blocked cell: a chair beside the path by `offset` (a pivot made off its
  /// spot) can drive it as it is. True without a path.
  bool shifted_clear(const Vec2& offset, double ahead, double margin) const;
  /// The way left to the goal along the path from the pose nearest the chair (as of the last
  /// locate()) [m]: its arc length, its turning on the spot weighed at 0.3 m/rad (a pivot is
  /// progress too), then the D* path beyond the search's target. Infinity without a path.
  double remaining() const;
  /// True when the footprint turning on the spot at `pose` by `turn` [rad] (signed,
  /// counter-clockwise positive) stays clear of every cell the search knows blocked: `pose`
  /// itself free, the turn checked as the search checks its pivots (poses close enough apart,
  /// the footprint grown by the sweep margin).
  bool pivot_free(const Pose2& pose, double turn) const;
  /// The path should be searched again: the chair is near its end (and its end is not the goal)
  /// or has left it by more than `off_path` [m]; or the last search failed and the chair has
  /// since moved kRetryDistance or turned kRetryTurn from where it was then.
  bool needs_refresh(const Pose2& pose, double off_path = 0.4) const;
  /// A search begun by begin_refine() runs from a pose the chair has since left by
  /// kRetryDistance or kRetryTurn (a recovery drives while it runs).
  bool search_left_behind(const Pose2& pose) const {
    return refining() && moved_on(pending_pose_, pose);
  }
  static constexpr double kRetryDistance = 0.25;  ///< [m]
  static constexpr double kRetryTurn = 0.25;      ///< [rad]
  /// `to` lies kRetryDistance or more from `from`, or turned kRetryTurn or more.
  static bool moved_on(const Pose2& from, const Pose2& to) {
    return (to.position() - from.position()).norm() >= kRetryDistance ||
           std::abs(angle_difference(to.theta, from.theta)) >= kRetryTurn;
  }
  void invalidate() { valid_ = false; }

 private:
  static FootprintSearchParams search_params(const RefinementParams& p);
  // Where a search aims: a point of the D* path `horizon` ahead (or the goal), and the D* path's
  // length beyond it [m].
  struct Target {
    Vec2 point{0.0, 0.0};
    bool ends_at_goal{true};
    double tail{0.0};
  };
  Target target_of(const std::vector<Vec2>& path, const Vec2& goal) const;
  // The search again from poses a little way off a pinned start (see refine()).
  FootprintPath from_nearby(const Pose2& pose, const Vec2& target, FootprintPath pinned) const;
  void adopt(FootprintPath result, const Target& t, const Pose2& pose);  // a search's outcome
  Target pending_;                 // the search in slices: its target,
  Pose2 pending_pose_;             // and where it started
  bool pending_last_word_{false};  // the search at the escape margin is still to come
  bool blocks_ahead();             // a pose of the path ahead collides: invalidates it
  RefinementParams params_;
  bool active_{false};
  bool valid_{false};
  bool failed_{false};  // the last search found no path
  Pose2 failed_at_{};   // where the chair was then
  bool ends_at_goal_{false};
  Vec2 goal_{0.0, 0.0};
  FootprintSearch search_;
  FootprintPath last_;
  std::vector<double> along_;   // arc length of each pose from the path's start [m]
  std::vector<double> turned_;  // turning (|dtheta| summed) of each pose from the start [rad]
  double tail_{0.0};            // the D* path's length beyond the search's target [m]
  std::size_t near_{0};         // index of the pose nearest the chair, last time asked
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::size_t pivoted_{kNone};  // the last pose of the last pivot made (pivot_made), or kNone
  std::size_t searches_{0};
  std::vector<Cell> hit_scratch_;  // add_hits' cells (reused: no allocation per scan)
};

/// Whether a footprint of bounding radius `rho` [m] (about the axle) turning on the spot at
/// `pose` by `turn` [rad] (signed) sweeps free: `free_at(pose)` where it stands (it may turn away
/// from an obstacle it is close to), then `clear_by(q)` -- the footprint at q keeps `margin`
/// [m] -- at poses close enough apart that no point moves more than 2 margin between two, which
/// proves every pose in between free.
template <class FreeAt, class ClearBy>
bool turn_sweeps_free(const Pose2& pose, double turn, double rho, double margin, FreeAt free_at,
                      ClearBy clear_by) {
  if (!std::isfinite(turn) || !free_at(pose)) return false;
  const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(turn) * rho / (2.0 * margin))));
  for (int i = 1; i <= steps; ++i) {
    if (!clear_by(Pose2(pose.x, pose.y, pose.theta + turn * i / steps))) return false;
  }
  return true;
}

}  // namespace chairnav
