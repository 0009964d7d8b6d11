#include "chairnav/path_tracker.hpp"

#include <algorithm>
#include <cmath>

#include "chairnav/errors.hpp"

namespace chairnav {

void TrackerParams::validate() const {
  require_positive(speed, "tight_speed");
  require_positive(lookahead, "tight lookahead");
  require_non_negative(align, "tight align");
  require_positive(approach, "tight approach");
  require_non_negative(min_speed, "tight min_speed");
  require_positive(turn_rate, "tight turn_rate");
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
