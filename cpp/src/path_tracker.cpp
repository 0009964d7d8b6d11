#include "chairnav/path_tracker.hpp"

#include <algorithm>
#include <cmath>

#include "chairnav/errors.hpp"
#include "planner_support.hpp"

namespace chairnav {

void TrackerParams::validate() const {
  require_positive(speed, "tight_speed");
  require_positive(lookahead, "tight lookahead");
  require_non_negative(align, "tight align");
  require_positive(approach, "tight approach");
  require_non_negative(min_speed, "tight min_speed");
  require_positive(turn_rate, "tight turn_rate");
}

void TrackGuard::validate() const {
  require_non_negative(margin, "guard margin");
  require_positive(horizon, "guard horizon");
  require_non_negative(turn_range, "guard turn_range");
  require_positive(turn_step, "guard turn_step");
  // Bounded work per call: at most 100 periods of 0.1 s, 2001 turn rates.
  if (horizon > 10.0) {
    throw InvalidArgument("guard horizon must be at most 10 s, got " + format_number(horizon));
  }
  if (turn_range > 1000.0 * turn_step) {
    throw InvalidArgument("guard turn_range must be at most 1000 turn_steps, got " +
                          format_number(turn_range / turn_step));
  }
}

Command keep_clear(const World& perceived, const Footprint& footprint, const Unicycle& unicycle,
                   const Pose2& pose, const Command& command, const Command& last, double dt,
                   Integration integration, const TrackGuard& guard, bool* changed) {
  guard.validate();  // a zero step or period would never end the search below
  require_positive(dt, "dt");
  if (changed) *changed = false;
  if (command.v <= 0.0) return command;
  // A chair already closer than the margin must not come closer still; it may keep its distance.
  const double now = perceived.clearance(footprint, pose);
  if (now <= 0.0) return command;  // in contact with a coarse cell: only the bumper can judge
  const double need = detail::effective_margin(guard.margin, now);
  const int steps = std::max(1, static_cast<int>(std::ceil(guard.horizon / dt - 1e-9)));
  auto keeps_clear = [&](const Command& c) {
    Pose2 q = pose;
    for (int i = 0; i < steps; ++i) {
      q = unicycle.step(q, c, dt, integration);
      if (perceived.clearance(footprint, q) < need) return false;
    }
    return true;
  };
  if (keeps_clear(command)) return command;
  const int n = static_cast<int>(std::floor(guard.turn_range / guard.turn_step + 1e-9));
  for (const double v : {command.v, 0.5 * command.v}) {
    for (int k = (v == command.v ? 1 : 0); k <= n; ++k) {
      for (const double sign : {1.0, -1.0}) {
        if (k == 0 && sign < 0.0) continue;
        const Command c = unicycle.limit({v, command.w + sign * k * guard.turn_step}, last, dt);
        if (c.v <= 0.0 || !keeps_clear(c)) continue;
        if (changed) *changed = true;
        return c;
      }
    }
  }
  return command;
}

Command track_path(const Pose2& pose, const Vec2& carrot, double stop, bool turn_free,
                   const TrackerParams& params, const UnicycleLimits& limits) {
  const Vec2 d = carrot - pose.position();
  const double dist = d.norm();
  if (dist < 1e-6) return {0.0, 0.0};
  const double bearing = angle_difference(std::atan2(d.y(), d.x()), pose.theta);
  if (std::abs(bearing) > params.align && turn_free) {
    const double rate =
        std::min({params.turn_rate, limits.max_angular_velocity, 2.0 * std::abs(bearing)});
    return {0.0, bearing >= 0.0 ? rate : -rate};
  }
  // Regulated pure pursuit: the arc through the carrot, its speed cut by the heading error and
  // near a stop, then by the turn rate the arc needs.
  double v = std::min(params.speed, limits.max_linear_velocity) * std::max(0.0, std::cos(bearing));
  if (std::isfinite(stop)) v = std::min(v, std::max(params.min_speed, params.approach * stop));
  const double curvature = 2.0 * std::sin(bearing) / dist;
  double w = curvature * v;
  if (std::abs(w) > limits.max_angular_velocity) {
    w = std::copysign(limits.max_angular_velocity, w);
    v = std::abs(w / curvature);
  }
  return {v, w};
}

}  // namespace chairnav
