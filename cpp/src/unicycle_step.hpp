#pragma once
// The unicycle's one-step arithmetic without argument checks, with the start heading's cosine and
// sine passed in: Unicycle::step_euler / step_exact run it after checking their arguments, and
// the PSO's prediction runs it per particle with the cosine and sine computed once per control
// step (the same operations, so the same bits). Internal.

#include <cmath>

#include "chairnav/geometry.hpp"

namespace chairnav::detail {

inline Pose2 euler_step(const Pose2& p, double cos_theta, double sin_theta, double v, double w,
                        double dt) {
  return {p.x + v * cos_theta * dt, p.y + v * sin_theta * dt, wrap_angle(p.theta + w * dt)};
}

inline Pose2 exact_step(const Pose2& p, double cos_theta, double sin_theta, double v, double w,
                        double dt) {
  const double dtheta = w * dt;
  if (std::abs(dtheta) < 1e-9) {
    // Second-order expansion of the arc avoids dividing by a vanishing w.
    const double mid = p.theta + 0.5 * dtheta;
    return {p.x + v * dt * std::cos(mid), p.y + v * dt * std::sin(mid),
            wrap_angle(p.theta + dtheta)};
  }
  const double r = v / w;
  const double th1 = p.theta + dtheta;
  return {p.x + r * (std::sin(th1) - sin_theta), p.y - r * (std::cos(th1) - cos_theta),
          wrap_angle(th1)};
}

}  // namespace chairnav::detail
