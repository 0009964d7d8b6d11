#pragma once
/// Regulated Pure Pursuit (Macenski, Singh, Martin & Gines 2023, "Regulated Pure Pursuit for
/// Robot Path Tracking", the ROS 2 Nav2 controller) as a fourth local planner: steer on the arc
/// through a look-ahead point, k = 2 sin(alpha) / L, at a linear velocity regulated down on tight
/// curvature, near obstacles and near the way-point, turning on the spot when the way-point lies
/// too far off the heading, and braking when the commanded arc is predicted to collide.
///
/// chairnav's planners steer toward one way-point, not along a path: the look-ahead point
/// ("carrot") is on the segment from the chair's reference point to the way-point, at the
/// look-ahead distance, or the way-point itself when it is nearer. Field names follow Nav2's RPP
/// parameters where the meaning is the same; every difference is said at the field.

#include <limits>
#include <string>

#include "chairnav/footprint.hpp"
#include "chairnav/kinematics.hpp"
#include "chairnav/local_planner.hpp"

namespace chairnav {

/// Parameters of PurePursuitPlanner. The defaults are Nav2's RPP defaults scaled to the chair:
/// Nav2's desired_linear_vel is 0.5 m/s, ours 0.8 m/s (the chair's v_max), so the speeds and the
/// distances that go with a speed (look-ahead, minimum radius, proximity distance) are Nav2's
/// times 0.8 / 0.5 = 1.6; times, angles and gains are Nav2's.
struct PurePursuitParams : PlannerParamsBase {
  /// Velocity and acceleration limits. Nav2's max_angular_accel (3.2 rad/s^2) is the angular
  /// acceleration; Nav2's RPP leaves the linear acceleration to its velocity smoother, here the
  /// chair's comfortable 1 m/s^2 (as DwaParams). The braking of the collision check uses both.
  PurePursuitParams() { limits = {0.8, 1.5, 1.0, 3.2}; }
  double desired_linear_vel{0.8};  ///< speed before regulation [m/s] (Nav2: 0.5)

  // --- look-ahead ----------------------------------------------------------------------------
  /// L when use_velocity_scaled_lookahead_dist is false [m] (Nav2: 0.6; 0.6 * 1.6).
  double lookahead_dist{0.96};
  /// Nav2's adaptive look-ahead: L = clamp(|v| * lookahead_time, min_lookahead_dist,
  /// max_lookahead_dist), v the last command's speed (Nav2: the odometry's). Off by default, as
  /// in Nav2.
  bool use_velocity_scaled_lookahead_dist{false};
  double min_lookahead_dist{0.48};  ///< [m] (Nav2: 0.3)
  double max_lookahead_dist{1.44};  ///< [m] (Nav2: 0.9)
  double lookahead_time{1.5};       ///< [s] (Nav2: 1.5)

  // --- regulation ----------------------------------------------------------------------------
  /// Curvature heuristic: on an arc of radius r < regulated_linear_scaling_min_radius the speed
  /// is desired_linear_vel * r / regulated_linear_scaling_min_radius (Nav2's
  /// v (1 - |r - r_min| / r_min)).
  bool use_regulated_linear_velocity_scaling{true};
  double regulated_linear_scaling_min_radius{1.44};  ///< r_min [m] (Nav2: 0.9)
  /// Floor of the curvature and proximity regulations [m/s] (Nav2: 0.25). The approach
  /// regulation and the collision check can still go below it.
  double regulated_linear_scaling_min_speed{0.4};
  /// Proximity heuristic: within cost_scaling_dist of a perceived obstacle the speed is
  /// desired_linear_vel * cost_scaling_gain * d / cost_scaling_dist, d the clearance of the
  /// footprint at the current pose. Nav2 recovers a distance from the inflated costmap's cost
  /// at the robot's centre; we have the exact footprint distance, so d is measured from the
  /// chair's outline, not its centre. On by default (Nav2's default is off in recent releases):
  /// slowing down beside furniture is what a chair's user expects.
  bool use_cost_regulated_linear_velocity_scaling{true};
  double cost_scaling_dist{0.48};  ///< [m] (Nav2: 0.3)
  double cost_scaling_gain{1.0};   ///< in [0, 1] [1] (Nav2: 1.0)
  /// Approach regulation: within approach_velocity_scaling_dist of the way-point the speed is
  /// scaled by distance / approach_velocity_scaling_dist, but not below
  /// min_approach_linear_velocity. Nav2 does this near the end of its path; the planner sees
  /// only the current way-point and cannot tell the goal from an intermediate one, so it slows
  /// toward each. The navigator switches way-points 0.5 m out (or earlier, on line of sight),
  /// so an intermediate one costs at most its last 0.1 m at >= 83 % speed; the distance is
  /// therefore Nav2's 0.6 m unscaled.
  double min_approach_linear_velocity{0.08};   ///< [m/s] (Nav2: 0.05)
  double approach_velocity_scaling_dist{0.6};  ///< [m] (0: off) (Nav2: 0.6)

  // --- rotate to heading ---------------------------------------------------------------------
  /// When the bearing of the way-point differs from the heading by more than
  /// rotate_to_heading_min_angle, turn on the spot toward it (v = 0: the chair never reverses,
  /// so Nav2's allow_reversing has no counterpart) at rotate_to_heading_angular_vel (at most
  /// w_max), slowed as Nav2's rotateToHeading does so that it can stop within the remaining
  /// angle. Nav2's rotation to the goal's heading has no counterpart: a way-point has none.
  /// Off, the chair still turns on the spot to a way-point behind it (bearing beyond pi/2):
  /// pure pursuit's arc would drive it away, and it cannot reverse.
  bool use_rotate_to_heading{true};
  double rotate_to_heading_min_angle{0.785};  ///< [rad] (Nav2: 0.785)
  double rotate_to_heading_angular_vel{1.5};  ///< [rad/s] (Nav2: 1.8, above the chair's w_max)

  // --- collision check -----------------------------------------------------------------------
  /// Checks the footprint along the commanded arc for max_allowed_time_to_collision (longer
  /// when the chair needs longer to stop). Nav2 (max_allowed_time_to_collision_up_to_carrot)
  /// also stops the projection at the carrot and, on a predicted collision, fails the
  /// controller; here the whole stopping distance is checked (a carrot nearer than it would
  /// leave part of the stop unchecked) and the command is scaled down, on the same arc, to the
  /// fastest one from which the chair can still stop before the contact. Where that leaves less
  /// than min_approach_linear_velocity (the arc is blocked), the chair turns on the spot, toward
  /// the carrot when that turn is free, else away from it: chairnav has no recovery behaviours
  /// to stand in for Nav2's failing controller, and a blocked arc would otherwise hold the chair
  /// for good.
  bool use_collision_detection{true};
  double max_allowed_time_to_collision{1.0};  ///< [s] (Nav2: 1.0)

  /// Throws InvalidArgument naming the first bad field.
  void validate() const;
};

/// What the last compute() of a PurePursuitPlanner did, step by step (for tests and plots).
struct PurePursuitStep {
  double lookahead{0.0};        ///< L in use [m]
  Vec2 carrot{0.0, 0.0};        ///< look-ahead point [m]
  double carrot_distance{0.0};  ///< distance to the carrot [m] (the L of the curvature)
  double bearing{0.0};          ///< alpha: carrot direction minus heading [rad]
  double curvature{0.0};        ///< k = 2 sin(alpha) / carrot_distance [1/m]
  bool rotating{false};         ///< turning on the spot (rotate to heading)
  /// Speed after each regulation [m/s] (desired_linear_vel where it did not apply).
  double curvature_velocity{0.0};
  double proximity_velocity{0.0};
  double approach_velocity{0.0};
  /// Regulated speed before the acceleration window and the collision check [m/s].
  double regulated_velocity{0.0};
  double start_clearance{0.0};  ///< footprint clearance at the pose [m] (+inf: none near)
  /// First predicted contact along the commanded arc [s]; +inf when none (or not checked).
  double collision_time{std::numeric_limits<double>::infinity()};
  /// Factor (in [0, 1]) the collision check scaled the command by; 1 when it did not brake.
  double braking_scale{1.0};
  /// The braked arc was blocked (below min_approach_linear_velocity) and the chair turns on the
  /// spot instead (see PurePursuitParams::use_collision_detection).
  bool unblocking{false};
};

/// Regulated Pure Pursuit local planner (Macenski et al. 2023, Nav2's RPP), v >= 0.
class PurePursuitPlanner : public LocalPlanner {
 public:
  /// Throws InvalidArgument for bad parameters.
  explicit PurePursuitPlanner(const PurePursuitParams& params = {},
                              const Footprint& footprint = Footprint::rectangle());

  /// The regulated pure-pursuit command, inside the acceleration window around the last
  /// command. diagnostics().feasible is false when a contact is predicted on the commanded arc
  /// that the chair cannot brake for within the window (the command is then the window's
  /// closest to the braking one); diagnostics().clearance is the smallest clearance seen at the
  /// pose (exact, whatever the distance; +inf when no obstacle is in the gathered region around
  /// the chair) and along the checked arc (tracked up to cost_scaling_dist).
  Command compute(const PlannerState& state, const Vec2& waypoint, const World& world) override;
  static constexpr const char* kName = "pure-pursuit";  ///< registry name
  using Params = PurePursuitParams;
  std::string name() const override { return kName; }
  const PlannerParamsBase& base_params() const override { return params_; }
  /// The way-point itself: pure pursuit puts its own look-ahead point on the way to it, and a
  /// carrot beyond a corner made it cut into the corner it regulates its speed for (stuck on
  /// paper-fig1).
  double preferred_lookahead() const override { return 0.0; }

  const PurePursuitParams& params() const { return params_; }
  const Footprint& footprint() const { return clearance_.footprint(); }
  /// The acceleration window of the last compute().
  const CommandWindow& window() const { return window_; }
  /// The look-ahead, curvature and regulations of the last compute().
  const PurePursuitStep& last_step() const { return step_; }

 private:
  PurePursuitParams params_;
  LocalClearance clearance_;
  CommandWindow window_;
  PurePursuitStep step_;
};

}  // namespace chairnav
