#pragma once
/// The closed loop of the paper's Fig. 1: prior map -> c-space grid -> D* Lite -> way-points ->
/// local planner -> unicycle step -> sensor scan of the true world -> D* Lite update and re-plan.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "chairnav/dstar_lite.hpp"
#include "chairnav/footprint.hpp"
#include "chairnav/geometry.hpp"
#include "chairnav/global_path.hpp"
#include "chairnav/grid.hpp"
#include "chairnav/kinematics.hpp"
#include "chairnav/local_planner.hpp"
#include "chairnav/metrics.hpp"
#include "chairnav/navigator_core.hpp"
#include "chairnav/sensor.hpp"
#include "chairnav/world.hpp"

namespace chairnav {

/// One control step, recorded when its command is computed. A run's last sample is the final
/// state: it repeats the last command (so that stopping is not counted as a jerk) and has NaN
/// compute times (nothing was computed there).
struct NavSample {
  double t{0.0};            ///< [s]
  Pose2 pose;               ///< pose at t [m, rad]
  Command command;          ///< command applied from t on, after the limits [m/s, rad/s]
  Vec2 waypoint{0.0, 0.0};  ///< way-point the local planner was steering to [m]
  int waypoint_index{0};    ///< its index in the current way-point list
  double clearance{0.0};    ///< footprint distance to the true world at `pose` [m]
  double local_time{0.0};   ///< local planner's compute time for this command [s]
  double global_time{0.0};  ///< map update and D* Lite time spent in this step [s]
  bool safety_stop{false};  ///< the planner's command was replaced by the safety stop
  RecoveryKind recovery{RecoveryKind::None};  ///< the recovery behaviour that gave the command
  bool tracked{false};    ///< the navigator tracked the refined path (NavStep::tracked)
  bool searching{false};  ///< a footprint search ran in slices (NavStep::searching)
};

/// The closed loop. The local planner and D* Lite see only the perceived world: the known
/// obstacles plus, for every cell a sensor beam has hit that the prior map did not block, a box
/// covering that cell (or, when such a box would overlap the chair where it stands -- possible on
/// grids coarser than the chair's distance to the obstacle -- a 5 cm box at the hit point). The
/// collision check and the sensor use the true world.
class Navigator {
 public:
  /// `world` is the true world (known + unknown obstacles); `bounds` [m] and `resolution`
  /// [m/cell] define the planning grid; `planner` must use the same dt and limits as `params`.
  /// Throws InvalidArgument for a start or goal outside the bounds or inside an obstacle (e.g.
  /// "start (1, 2) is inside an obstacle"), a chair footprint overlapping an obstacle at the
  /// start, a null planner or bad parameters.
  Navigator(World world, const Aabb2& bounds, double resolution, const Footprint& footprint,
            const Pose2& start, const Vec2& goal, std::unique_ptr<LocalPlanner> planner,
            const SensorParams& sensor = {}, const NavigatorParams& params = {});
  ~Navigator();
  Navigator(const Navigator&) = delete;
  Navigator& operator=(const Navigator&) = delete;
  Navigator(Navigator&&) noexcept;
  Navigator& operator=(Navigator&&) noexcept;

  /// One control period: command, motion, collision check, scan, map update, re-plan if the path
  /// is blocked, way-point switching. Returns the status afterwards (a no-op once finished).
  NavStatus step();
  /// Steps until the run ends (at the latest after max_time) and returns how it ended.
  NavStatus run();

  NavStatus status() const;
  /// Why the run ended, in a short sentence ("" while running or when reached).
  const std::string& reason() const;
  /// Recoveries started, reverse recoveries that moved, and how far they backed up [m].
  int recoveries() const;
  int reversals() const;
  double reversed_distance() const;
  double time() const;        ///< [s]
  const Pose2& pose() const;  ///< current pose [m, rad]
  const Vec2& goal() const;   ///< [m]
  const Footprint& footprint() const;
  const NavigatorParams& params() const;
  double inflation_radius() const;  ///< the radius in use [m]
  const LocalPlanner& planner() const;

  /// Samples of every step so far (plus the final state once the run has ended).
  const std::vector<NavSample>& samples() const;
  /// The plan made on the prior map before the chair moved (empty without a global planner).
  const PlanRecord& initial_plan() const;
  /// Every re-plan, in time order.
  const std::vector<PlanRecord>& replans() const;
  /// Current cell path and way-points, and the index of the way-point being steered to.
  const std::vector<Cell>& path() const;
  const std::vector<Vec2>& waypoints() const;
  int waypoint_index() const;

  const World& true_world() const;
  /// Known obstacles plus the sensed boxes.
  const World& perceived_world() const;
  /// The rasterised prior map (known obstacles only).
  const OccupancyGrid& prior_grid() const;
  /// The perceived c-space grid (prior map and sensed cells, inflated).
  const OccupancyGrid& cspace_grid() const;
  /// Cells the sensor found blocked that the prior map did not have, in order of discovery.
  const std::vector<Cell>& sensed_cells() const;
  /// The last scan.
  const Scan& last_scan() const;
  /// The navigation stack this simulation drives.
  const NavigatorCore& core() const;

  /// The run's figures (see compute_metrics), re-plans included.
  Metrics metrics() const;
  /// The samples as arrays (what compute_metrics takes).
  Trajectory trajectory() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace chairnav
