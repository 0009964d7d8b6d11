#pragma once
/// Unicycle kinematics of a non-holonomic chair, the paper's Eqs. (1)-(3), (6)-(8).

#include <limits>

#include "chairnav/geometry.hpp"

namespace chairnav {

/// A velocity command: v forward [m/s] (never negative: the chair does not reverse), w [rad/s].
struct Command {
  double v{0.0};  ///< translational velocity [m/s]
  double w{0.0};  ///< angular velocity [rad/s], counter-clockwise positive
};

/// Velocity and comfort limits. The paper leaves v_max open; 0.8 m/s is a comfortable indoor
/// power-chair speed. w_max = 1.5 rad/s covers the (-1.4, 1.3) rad/s the paper's potential field
/// reached. Acceleration limits are off (infinite) unless set.
struct UnicycleLimits {
  double max_linear_velocity{0.8};   ///< v_max, Eq. (3) [m/s]
  double max_angular_velocity{1.5};  ///< w_max, Eq. (3) [rad/s]
  double max_linear_acceleration{std::numeric_limits<double>::infinity()};  ///< a_max [m/s^2]
  double max_angular_acceleration{
      std::numeric_limits<double>::infinity()};  ///< alpha_max [rad/s^2]

  /// Throws InvalidArgument naming the first bad field (non-positive or NaN).
  void validate() const;
};

/// The fastest turn on the spot toward a heading `remaining` [rad] away (either sign) [rad/s,
/// non-negative]: at most `top` and w_max, and slow enough that alpha_max can still stop the
/// turn there, sqrt(2 alpha_max |remaining|) (Nav2's rotateToHeading).
double stopping_turn_rate(const UnicycleLimits& limits, double remaining, double top);

/// How `Unicycle::step` integrates Eq. (1) over one sampling period.
enum class Integration {
  Euler,     ///< the paper's Eq. (8): heading held at its start value during the step
  ExactArc,  ///< the closed-form circular arc of constant (v, w)
};

/// The chair's kinematic model with its limits.
class Unicycle {
 public:
  explicit Unicycle(const UnicycleLimits& limits = {});

  const UnicycleLimits& limits() const { return limits_; }

  /// Clamps a command into the velocity limits, Eqs. (6)-(7): v to [0, v_max], w to
  /// [-w_max, w_max]. NaN components throw InvalidArgument.
  Command clamp(const Command& command) const;

  /// Clamps `desired` into the velocity limits and into the acceleration window around
  /// `previous` for a period `dt` [s]: |dv| <= a_max*dt, |dw| <= alpha_max*dt.
  Command limit(const Command& desired, const Command& previous, double dt) const;

  /// Advances `pose` by the clamped command for `dt` [s] with the chosen integration.
  Pose2 step(const Pose2& pose, const Command& command, double dt,
             Integration integration = Integration::ExactArc) const;

  /// Eq. (8) as written, without clamping: x += v cos(theta) dt, y += v sin(theta) dt,
  /// theta += w dt (wrapped).
  static Pose2 step_euler(const Pose2& pose, double v, double w, double dt);
  /// Exact integration of Eq. (1) for constant (v, w) over `dt`: a circular arc of radius v/w
  /// (a straight segment when w is ~0). Not clamped.
  static Pose2 step_exact(const Pose2& pose, double v, double w, double dt);

 private:
  UnicycleLimits limits_;
};

}  // namespace chairnav
