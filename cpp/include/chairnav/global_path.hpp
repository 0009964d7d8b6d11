#pragma once
/// The navigator's global layer: D* Lite on the perceived c-space grid, the way-points derived
/// from its path, which way-point the chair steers to, and when the path must be re-planned.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "chairnav/dstar_lite.hpp"
#include "chairnav/geometry.hpp"
#include "chairnav/grid.hpp"
#include "chairnav/perceived_map.hpp"

namespace chairnav {

/// A global plan: the initial one, or a re-plan after the sensor blocked the path.
struct PlanRecord {
  double t{0.0};                ///< [s]
  std::vector<Cell> path;       ///< D* Lite cell path, chair's cell .. goal cell; empty: no path
  std::vector<Vec2> waypoints;  ///< way-points derived from it [m]; the last is the goal itself
  double cost{0.0};             ///< path cost [cells]; infinity when no path
  std::size_t expanded{0};      ///< nodes D* Lite expanded for this plan
  double compute_time{0.0};     ///< [s]
  std::size_t new_cells{0};     ///< newly blocked c-space cells since the previous plan
};

/// How way-points are made and switched (the navigator's parameters of the same names).
struct PathFollowing {
  double waypoint_radius{0.5};         ///< switch within this distance [m]
  bool switch_on_line_of_sight{true};  ///< switch once the next way-point is in clear view
  bool line_of_sight{true};            ///< way-points skip turning points in line of sight
};

/// D* Lite plus way-points. Cells in the inflated margin around the chair and the goal are opened
/// for D* Lite along an escape lane to the nearest c-space-free cell (a chair nearer a wall than
/// the inflation radius would otherwise find itself walled in).
class GlobalPath {
 public:
  /// Plans on `map` (which must outlive this) toward `goal` [m]. Without `plan` the goal is the
  /// only way-point and no search runs.
  GlobalPath(const PerceivedMap& map, const Vec2& goal, const PathFollowing& following, bool plan);

  /// The plan from `pose` at time `t` [s] on the prior map; false when there is none.
  bool plan_initial(const Pose2& pose, double t);
  /// A new plan from `pose` at `t` [s]; false (and no path) when there is none.
  bool replan(const Pose2& pose, double t);
  /// Tells D* Lite about newly blocked c-space cells and the cells whose penalty rose (see
  /// PerceivedMap::inflate_sensed); true when the path still ahead of the chair at `pose`
  /// crosses a newly blocked cell (a re-plan is due).
  bool learn(const std::vector<Cell>& fresh, const std::vector<Cell>& raised, const Pose2& pose);
  /// Moves to the next way-point while the chair at `pose` has reached, passed or (with
  /// switch_on_line_of_sight) sees the following one along a lane clear of perceived obstacles.
  void switch_waypoints(const Pose2& pose);
  /// Whether the chair can drive straight from `a` to `b` [m]: a line of sight on the c-space
  /// grid and a lane of half-width inflation radius clear of the perceived obstacles (always
  /// true without planning).
  bool in_view(const Vec2& a, const Vec2& b) const;
  /// The first half of in_view, the cheap one: a line of sight on the c-space grid.
  bool in_sight(const Vec2& a, const Vec2& b) const;

  bool planning() const { return dstar_.has_value(); }
  const Cell& goal_cell() const { return goal_cell_; }
  const std::vector<Cell>& path() const { return path_; }
  const std::vector<Vec2>& waypoints() const { return waypoints_; }
  int waypoint_index() const { return wp_index_; }
  /// The way-point being steered to [m].
  const Vec2& current() const { return waypoints_[wp_index_]; }
  const PlanRecord& initial() const { return initial_; }
  const std::vector<PlanRecord>& replans() const { return replans_; }

 private:
  std::vector<Cell> escape_lane(const Cell& src);
  std::vector<Cell> forced_cells(const Cell& chair);
  OccupancyGrid dstar_grid(const std::vector<Cell>& open) const;
  void prepare_dstar(const Pose2& pose);
  void adopt(const PlanRecord& rec, const Pose2& pose);
  PlanRecord make_plan(double t);
  bool plan_blocked(const std::vector<Cell>& fresh, const Pose2& pose) const;
  bool lane_is_clear(const Vec2& a, const Vec2& b) const;

  const PerceivedMap& map_;
  Vec2 goal_;
  Cell goal_cell_;
  PathFollowing following_;
  std::optional<DStarLite> dstar_;
  std::vector<Cell> forced_;  // c-space-blocked cells opened for D* Lite around chair and goal
  std::vector<Cell> path_;
  std::vector<int> wp_path_index_;  // path index each way-point came from
  std::vector<Vec2> waypoints_;
  int wp_index_{0};
  Vec2 plan_origin_{0.0, 0.0};
  PlanRecord initial_;
  std::vector<PlanRecord> replans_;
  std::size_t cells_since_plan_{0};
  std::vector<std::uint8_t> mark_;       // scratch per cell
  mutable std::vector<int> candidates_;  // scratch for broadphase queries
};

}  // namespace chairnav
