#pragma once
/// The navigation stack a chair runs, fed by the chair's own data: each control cycle takes the
/// pose (odometry or localisation) with its time stamp and a laser scan in the layout of ROS
/// sensor_msgs/LaserScan, and returns the command, the status and the current plan. It holds
/// the perceived map (prior map + what the scans found), the global path (D* Lite + way-points),
/// the local planner, the safety stop, and the progress checker with its recoveries. The
/// simulated closed loop (navigator.hpp) is one driver of it; a real chair is another.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "chairnav/footprint.hpp"
#include "chairnav/geometry.hpp"
#include "chairnav/global_path.hpp"
#include "chairnav/grid.hpp"
#include "chairnav/kinematics.hpp"
#include "chairnav/local_planner.hpp"
#include "chairnav/recovery.hpp"
#include "chairnav/refined_path.hpp"
#include "chairnav/sensor.hpp"
#include "chairnav/velocity_smoother.hpp"
#include "chairnav/world.hpp"

namespace chairnav {

/// How a navigation stands. Every run ends in one of the last four.
enum class NavStatus {
  Running,    ///< not finished: call step() again
  Reached,    ///< the reference point is within goal_tolerance of the goal
  Collision,  ///< the chair's footprint touched an obstacle of the true world
  NoPath,     ///< D* Lite found no path on the perceived c-space grid
  Timeout,    ///< max_time elapsed
  Stuck,      ///< no progress for progress_timeout, the recoveries tried
};

/// "running", "reached", "collision", "no_path", "timeout", "stuck".
std::string to_string(NavStatus status);

/// Parameters of the loop.
///
/// Configuration space. D* Lite plans for the reference point, on a grid where a cell is blocked
/// when an obstacle overlaps it (the rasterised map: no wall is ever crossed, however coarse the
/// grid) or when the cell's centre lies within `inflation_radius` of an obstacle (exact distances
/// to the obstacle shapes, not to the blocked cells, so that inflating does not add up to a cell
/// of pessimism on top of the rasterisation). The automatic radius is half the chair's width (or
/// its radius) plus `inflation_margin`: what it takes to pass a door straight on. It is not the
/// radius swept when turning on the spot (0.92 m for the default chair), which would close the
/// apartment's 0.9 m doors and, on the paper's 1 m grid, most passages; the local planner keeps
/// the exact footprint clear of obstacles. On the paper's 1 m grid a centre is 0.5 m from any
/// obstacle not overlapping its cell, so 0.37 m adds nothing to the rasterised map; on the
/// apartment's 0.1 m grid a 0.9 m door keeps a free lane of 0.16 m for the centre, at least one
/// cell wide wherever the door's edges fall.
struct NavigatorParams {
  double dt{0.1};                                  ///< control period Delta T, Eq. (8) [s]
  UnicycleLimits limits{};                         ///< the chair's limits, applied to every command
  Integration integration{Integration::ExactArc};  ///< how the chair's motion is integrated
  /// Reached when the reference point is this close to the goal [m]: half a cell of the
  /// paper's grid, about half the chair's length.
  double goal_tolerance{0.5};
  double waypoint_radius{0.5};  ///< switch to the next way-point within this distance [m]
  /// Also switch as soon as the next way-point is in straight view: the c-space grid shows a
  /// line of sight from the chair's position and a lane of half-width inflation_radius along it
  /// is clear of the perceived obstacles (besides switching within waypoint_radius, or once the
  /// chair has passed the current way-point). A rectangular chair cannot always reach a
  /// way-point beside a wall (its front overhangs the axle), so waiting to come within the
  /// radius can stall it there.
  bool switch_on_line_of_sight{true};
  /// Without a refined path to follow, the local planner steers to the point this far along the
  /// way-points' polyline from the chair (through the current way-point and on) instead of to
  /// the current way-point itself, so that switching way-points is not a step in its target
  /// [m]; 0: the way-point; negative: the local planner's preference
  /// (LocalPlanner::preferred_lookahead: 1.5 m, pure pursuit 0). With 1.5 m (PSO, seed 0)
  /// paper-case1's w band went from 1.26 to 1.00 rad/s and its path from 19.62 to 19.31 m,
  /// paper-fig1's band from 1.24 to 1.07; on all 400 worlds of mixed-400 PSO reached 334
  /// against 331 with 0 and 326 with 2 m.
  double waypoint_lookahead{-1.0};
  double max_time{300.0};         ///< a run ends with timeout after this long [s]
  bool use_global_planner{true};  ///< false: no D* Lite; the goal is the only way-point
  double inflation_radius{-1.0};  ///< c-space inflation [m]; negative: automatic (see above)
  double inflation_margin{0.02};  ///< added to the half width by the automatic radius [m]
  bool line_of_sight{true};       ///< way-points skip turning points in line of sight
  /// Costs beyond the lethal c-space for D* Lite (CostLayer, Nav2's inflation layer): the plan
  /// keeps to the middle of corridors and doors where there is room. cost_weight 0 turns them
  /// off. Applied only on grids of at most fine_grid_resolution: on the paper's 1 m cells every
  /// cell next to an obstacle is already 0.5 m from it and the costs would only push the path a
  /// whole cell out (paper-case1: 8.6 % longer for PSO when tried).
  double cost_weight{1.0};
  double cost_scaling_factor{3.0};  ///< [1/m]
  double cost_radius{1.0};          ///< costs end this far beyond inflation_radius [m]
  /// Footprint-aware refinement (refined_path.hpp): a Hybrid-A* search for the chair's outline
  /// through the next refine_horizon of the D* Lite path, re-run as the chair nears its end,
  /// leaves it or the sensor blocks it. Where the outline cannot pass, the cells where no heading
  /// fits are blocked for D* Lite and the global path goes around; where D* Lite's conservative
  /// grid has no way at all, the run ends no_path only if the search finds none to the goal
  /// either (else the chair follows the search's path). With follow_refined_path the local
  /// planner steers to a carrot `lookahead` along the refined path instead of the way-points,
  /// and turns on the spot where the path does: off by default, because tracking the tight
  /// passages (track_tight) is what gets the chair through, and in the open the way-points ride
  /// as well (measured on generated worlds, see the README). Only on grids of at most
  /// fine_grid_resolution.
  bool refine_path{true};
  bool follow_refined_path{false};
  /// Where the refined path strays farther than this [m] from the D* Lite path it refines (the
  /// search found D* Lite's way closed to the chair's outline, such as a door it cannot turn
  /// into from where it comes, and took another to the same point), the local planner follows
  /// the refined path until the next refinement, as with follow_refined_path; else it would
  /// drive D* Lite's way into the door and stall there. Infinity: never.
  double refine_divergence{1.0};
  double refine_horizon{7.0};        ///< [m]
  double lookahead{0.8};             ///< [m]
  double fine_grid_resolution{0.1};  ///< [m/cell] costs and refinement only on grids this fine
  /// The footprint search checks collisions on a raster this many times finer per axis than the
  /// map's (the known obstacles rasterised again, every scan hit marked): a 5 cm raster loses up
  /// to 5 cm of a gap on each side, which closed the gaps of 1.1-1.6 chair widths the post
  /// fields have (FootprintSearchParams::collision_subdivision). Its states stay on the map's
  /// cells. 1: the map's raster; 0 (the default): automatic, cells at most 4 % of the footprint's
  /// width (2 for the 1.1 x 0.7 m chair on 5 cm cells, 4 for the 0.33 m wide field-test robot).
  int refine_subdivision{0};
  /// A control step's share of a footprint search [expansions, about 3 us each here; a search
  /// capped at 200 000 took 0.5-0.7 s in one step]. A search that needs more goes on in the next
  /// steps (FootprintSearch::begin): the searches after a scan blocked the path or changed the
  /// D* Lite path (also during a recovery), of a path running short, after a pivot made off its
  /// spot and in the re-plan recovery, the rounds after one, and the footprint-only mode's. With
  /// a refined path to follow meanwhile the chair drives on along it, a recovery drives on as it
  /// would; otherwise the chair brakes at tight_acceleration on its arc (the bumper still
  /// watching) and the search runs from the pose it will stop at, so that the path found starts
  /// where it stands. No recovery starts while a search runs, and a stall is judged once it has
  /// ended (progress_timeout counts the time; at most 10 s late). Still whole within one step: the
  /// constructor's first plan, the retry when a pivot on the path has no room, the search after
  /// backing out, and the search to the goal when D* Lite finds no way. 0: every search within one
  /// step.
  int search_budget{3000};
  /// Tight passages (path_tracker.hpp): where the refined path's outline, grown by
  /// tight_clearance, meets an obstacle within 1 m ahead of the chair (or 0.3 m behind), or the
  /// path turns on the spot within 1 m, the navigator tracks that path itself at up to
  /// tight_speed, turning on the spot where it pivots, instead of the local planner; the local
  /// planner drives everywhere else. Needs the refinement (refine_path, a fine grid).
  bool track_tight{true};
  double tight_clearance{0.15};  ///< [m]
  double tight_speed{0.45};      ///< [m/s]
  /// The tracker changes speed by at most this [m/s^2], as the local planners' comfort caps
  /// do (PsoParams.comfort_max_dv), except to stop: to turn on the spot it brakes at once. Its
  /// lateral acceleration v w stays within it too: on a tighter arc it drives slower.
  double tight_acceleration{0.5};
  /// While driving on, the tracker's turn rate changes by at most this [rad/s^2] (infinity:
  /// off), the local planners' comfort_max_dw: a_n = v w jumps with w, at the hand-over from the
  /// local planner above all.
  double tight_turn_acceleration{3.0};
  /// The tracker steers to its carrot shifted by l (e(path heading there) - e(chair heading)),
  /// l = tight_heading_lead times the footprint's length (a disc's diameter) [-]: a point l ahead
  /// of the axle on the chair is pursued toward the same point on the path, so the chair turns
  /// toward the path's heading as well as its position (a pure pursuit of the axle alone lets a
  /// long chair's nose swing into a jamb). 0: off. mixed-400, PSO: 0 gave 367 of 400 arrivals,
  /// 0.18 372, 0.27 373, 0.5 m for every footprint 351; the larger, the more the tracker turns
  /// (median sum |dw| 5.86, 7.24, 8.37 rad/s).
  double tight_heading_lead{0.18};
  /// The tracker looks 0.6 s ahead (path_tracker.hpp, keep_clear): a command that would bring
  /// the outline within 5 mm of a perceived obstacle gives way to the nearest turn rate that
  /// does not, so that cutting a corner of its path does not end against the bumper.
  bool tight_guard{true};
  /// Slow before a tight passage: where the refined path turns tight (as for track_tight)
  /// within tight_slow_ahead [m] but beyond the 1 m where the tracker takes over, the local
  /// planner's speed is held to sqrt(tight_speed^2 + tight_acceleration (d - 1 m)) at a
  /// distance d to it (its turn rate scaled alike, the same arc): the speed from which slowing
  /// at half tight_acceleration arrives at tight_speed where the tracker starts. Without it
  /// the local planner drives up at full speed and the tracker brakes at once (small house:
  /// 0.8 to 0.5 m/s in one step). 0 or at most 1: off.
  double tight_slow_ahead{2.5};
  /// The chair's bumper: a command whose next step would bring the footprint into contact with
  /// a perceived obstacle (one the chair knows of) is replaced by turning on the spot, or by
  /// standing still when that touches too. The stop ignores the acceleration limits, as an
  /// emergency stop does. It is not applied while the chair already touches a perceived
  /// obstacle (a coarse sensed cell can overlap a chair that is clear of the real obstacle).
  /// Without it a planner at constant speed, like the paper's potential field, runs into what it
  /// cannot steer around; with it, it is held (and a trapped run ends in timeout).
  bool safety_stop{true};

  // --- progress checker and recovery (recovery.hpp) --------------------------------------------
  /// No progress (moving progress_distance) for recovery_after starts a recovery, in turn:
  /// re-plan, pivot on the spot, reverse slowly along the recent trajectory, wait. Off: the
  /// chair waits for the timeout (or progress_timeout), as before recoveries existed. Also,
  /// before a footprint search that finds nothing ends the run no_path, the chair reverses
  /// along its trajectory and plans again (up to 3 times where the search could not leave the
  /// chair's pose, once where it found no way; the reason says so): the search has no reverse
  /// motions and its raster blocks more than the real obstacles, so its verdict can be about
  /// where the chair stands. Needs allow_reverse_recovery.
  bool recovery{true};
  double progress_distance{0.25};  ///< moving this far counts as progress [m]
  double progress_timeout{30.0};   ///< no progress for this long ends the run `stuck` [s]
  double recovery_after{5.0};      ///< no progress for this long starts the next recovery [s]
  /// Reversing is one of the recoveries: slowly (reverse_speed), at most reverse_distance per
  /// attempt, the whole outline (the rear too) checked against the perceived obstacles. Normal
  /// driving never reverses.
  bool allow_reverse_recovery{true};
  double reverse_speed{0.2};     ///< [m/s], at most 0.2
  double reverse_distance{1.0};  ///< [m] per reverse recovery
  double recovery_wait{2.0};     ///< how long a wait recovery stands still [s]

  // --- optional last stage ---------------------------------------------------------------------
  /// Pass the local planner's command through a velocity smoother (Nav2's velocity_smoother:
  /// acceleration and jerk limits) before the safety stop. Off by default, so that a planner's
  /// own smoothness is what the comparisons measure.
  bool smooth_velocity{false};
  VelocitySmootherParams smoother{};  ///< its limits

  /// The recovery part as RecoveryParams.
  RecoveryParams recovery_params() const;
  /// Throws InvalidArgument naming the first bad field.
  void validate() const;
};

/// What one control cycle decided.
struct NavStep {
  Command command;  ///< send this to the chair until the next cycle [m/s, rad/s]
  NavStatus status{NavStatus::Running};
  Vec2 waypoint{0.0, 0.0};  ///< way-point steered to [m]
  int waypoint_index{0};    ///< its index in the current way-points
  bool safety_stop{false};  ///< the planner's command was replaced by the safety stop
  RecoveryKind recovery{RecoveryKind::None};  ///< the recovery that gave the command, if any
  /// The navigator tracked the refined path itself (a tight passage or a pivot on the path)
  /// instead of asking the local planner.
  bool tracked{false};
  /// A footprint search runs in slices (NavigatorParams::search_budget); without a refined path
  /// to follow the chair brakes to a stop where the search starts.
  bool searching{false};
  double local_time{0.0};   ///< the local planner's compute time [s]
  double global_time{0.0};  ///< map update and D* Lite time [s]
};

/// The navigation stack, fed step by step. Not thread-safe (one object, one thread).
class NavigatorCore {
 public:
  /// `known` holds the obstacles of the prior map (a World; unknown ones are ignored); `bounds`
  /// [m] and `resolution` [m/cell] define the planning grid; the chair starts at `start` toward
  /// `goal` [m]; `planner` must use the same dt and limits as `params`. Plans at once. Throws
  /// InvalidArgument for a start or goal outside the bounds, a null planner or bad parameters.
  NavigatorCore(const World& known, const Aabb2& bounds, double resolution,
                const Footprint& footprint, const Pose2& start, const Vec2& goal,
                std::unique_ptr<LocalPlanner> planner, const NavigatorParams& params = {});
  ~NavigatorCore();
  NavigatorCore(const NavigatorCore&) = delete;
  NavigatorCore& operator=(const NavigatorCore&) = delete;
  NavigatorCore(NavigatorCore&&) noexcept;
  NavigatorCore& operator=(NavigatorCore&&) noexcept;

  /// One control cycle: the chair is at `pose` at time `stamp` [s] (stamps must not go back) and
  /// `scan` was taken there. Folds the scan into the map, re-plans when the path is blocked,
  /// switches way-points, checks progress and the goal, and returns the next command (a stop
  /// once the run has ended).
  NavStep step(const Pose2& pose, double stamp, const LaserScan& scan);
  /// The same with the scan's returns as world points (the simulator's RangeSensor).
  NavStep step(const Pose2& pose, double stamp, const Scan& scan);
  /// Ends the run from outside (the driver saw a collision, say).
  void stop(NavStatus status, const std::string& reason);

  NavStatus status() const;
  const std::string& reason() const;  ///< why the run ended ("" while running or reached)
  const Vec2& goal() const;
  const Footprint& footprint() const;
  const NavigatorParams& params() const;
  const LocalPlanner& planner() const;
  double inflation_radius() const;
  const PlanRecord& initial_plan() const;
  const std::vector<PlanRecord>& replans() const;
  const std::vector<Cell>& path() const;
  const std::vector<Vec2>& waypoints() const;
  int waypoint_index() const;
  /// The refined (footprint-aware) path being followed, axle poses [m, rad]; empty when none.
  const std::vector<Pose2>& refined_path() const;
  /// Footprint searches run so far, and cells the refinement blocked for D* Lite.
  std::size_t refinements() const;
  std::size_t impassable_cells() const;
  /// Why the last footprint search found nothing ("" when it found a path).
  const std::string& refinement_reason() const;
  const World& perceived_world() const;
  const OccupancyGrid& prior_grid() const;
  const OccupancyGrid& cspace_grid() const;
  const std::vector<Cell>& sensed_cells() const;
  int recoveries() const;
  int reversals() const;
  double reversed_distance() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace chairnav
