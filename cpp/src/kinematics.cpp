#include "chairnav/kinematics.hpp"

#include <algorithm>
#include <cmath>

#include "chairnav/errors.hpp"
#include "unicycle_step.hpp"

namespace chairnav {

namespace {
void check_step(const Pose2& p, double v, double w, double dt) {
  p.validate();
  require_finite(v, "v");
  require_finite(w, "w");
  require_finite(dt, "dt");
}
}  // namespace

void UnicycleLimits::validate() const {
  require_positive(max_linear_velocity, "max_linear_velocity");
  require_positive(max_angular_velocity, "max_angular_velocity");
  // Acceleration limits may be infinite (off) but must be positive and not NaN.
  if (std::isnan(max_linear_acceleration) || !(max_linear_acceleration > 0.0)) {
    throw InvalidArgument("max_linear_acceleration must be positive, got " +
                          format_number(max_linear_acceleration));
  }
  if (std::isnan(max_angular_acceleration) || !(max_angular_acceleration > 0.0)) {
    throw InvalidArgument("max_angular_acceleration must be positive, got " +
                          format_number(max_angular_acceleration));
  }
}

Unicycle::Unicycle(const UnicycleLimits& limits) : limits_(limits) { limits_.validate(); }

Command Unicycle::clamp(const Command& c) const {
  require_finite(c.v, "v");
  require_finite(c.w, "w");
  return {std::clamp(c.v, 0.0, limits_.max_linear_velocity),
          std::clamp(c.w, -limits_.max_angular_velocity, limits_.max_angular_velocity)};
}

Command Unicycle::limit(const Command& desired, const Command& previous, double dt) const {
  require_positive(dt, "dt");
  Command out = clamp(desired);
  const Command prev = clamp(previous);
  const double dv = limits_.max_linear_acceleration * dt;
  const double dw = limits_.max_angular_acceleration * dt;
  out.v = std::clamp(out.v, prev.v - dv, prev.v + dv);
  out.w = std::clamp(out.w, prev.w - dw, prev.w + dw);
  return out;
}

Pose2 Unicycle::step(const Pose2& pose, const Command& command, double dt,
                     Integration integration) const {
  pose.validate();
  require_positive(dt, "dt");
  const Command c = clamp(command);
  return integration == Integration::Euler ? step_euler(pose, c.v, c.w, dt)
                                           : step_exact(pose, c.v, c.w, dt);
}

Pose2 Unicycle::step_euler(const Pose2& p, double v, double w, double dt) {
  check_step(p, v, w, dt);
  return detail::euler_step(p, std::cos(p.theta), std::sin(p.theta), v, w, dt);
}

Pose2 Unicycle::step_exact(const Pose2& p, double v, double w, double dt) {
  check_step(p, v, w, dt);
  return detail::exact_step(p, std::cos(p.theta), std::sin(p.theta), v, w, dt);
}

double stopping_turn_rate(const UnicycleLimits& limits, double remaining, double top) {
  return std::min({top, limits.max_angular_velocity,
                   std::sqrt(2.0 * limits.max_angular_acceleration * std::abs(remaining))});
}

}  // namespace chairnav
