#include "chairnav/pure_pursuit_planner.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "chairnav/errors.hpp"
#include "planner_support.hpp"

namespace chairnav {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;
// Below this distance to the way-point [m] there is no direction to steer in: stop.
constexpr double kAtWaypoint = 1e-9;
}  // namespace

void PurePursuitParams::validate() const {
  validate_base();
  require_positive(desired_linear_vel, "desired_linear_vel");
  require_positive(lookahead_dist, "lookahead_dist");
  require_positive(min_lookahead_dist, "min_lookahead_dist");
  require_positive(max_lookahead_dist, "max_lookahead_dist");
  if (max_lookahead_dist < min_lookahead_dist) {
    throw InvalidArgument("max_lookahead_dist must be at least min_lookahead_dist (" +
                          format_number(min_lookahead_dist) + "), got " +
                          format_number(max_lookahead_dist));
  }
  require_positive(lookahead_time, "lookahead_time");
  require_positive(regulated_linear_scaling_min_radius, "regulated_linear_scaling_min_radius");
  require_non_negative(regulated_linear_scaling_min_speed, "regulated_linear_scaling_min_speed");
  require_positive(cost_scaling_dist, "cost_scaling_dist");
  require_non_negative(cost_scaling_gain, "cost_scaling_gain");
  if (cost_scaling_gain > 1.0) {
    // Nav2 rejects it too: a gain above 1 would speed the chair up near obstacles.
    throw InvalidArgument("cost_scaling_gain must be at most 1, got " +
                          format_number(cost_scaling_gain));
  }
  require_non_negative(min_approach_linear_velocity, "min_approach_linear_velocity");
  require_non_negative(approach_velocity_scaling_dist, "approach_velocity_scaling_dist");
  require_positive(rotate_to_heading_min_angle, "rotate_to_heading_min_angle");
  if (rotate_to_heading_min_angle > kPi) {
    throw InvalidArgument("rotate_to_heading_min_angle must be at most pi, got " +
                          format_number(rotate_to_heading_min_angle));
  }
  require_positive(rotate_to_heading_angular_vel, "rotate_to_heading_angular_vel");
  require_positive(max_allowed_time_to_collision, "max_allowed_time_to_collision");
}

namespace {
// Time [s] to bring (v, w) to a stop at the acceleration limits (0 when they are off).
double stop_time(const UnicycleLimits& l, double v, double w) {
  return std::max(v / l.max_linear_acceleration, std::abs(w) / l.max_angular_acceleration);
}
}  // namespace

PurePursuitPlanner::PurePursuitPlanner(const PurePursuitParams& params, const Footprint& footprint)
    : params_(detail::validated(params)), clearance_(footprint, params.clearance_backend) {}

Command PurePursuitPlanner::compute(const PlannerState& state, const Vec2& waypoint,
                                    const World& world) {
  const Pose2& pose = state.pose;
  pose.validate("pose");
  if (!std::isfinite(waypoint.x()) || !std::isfinite(waypoint.y())) {
    throw InvalidArgument("waypoint must be finite, got (" + format_number(waypoint.x()) + ", " +
                          format_number(waypoint.y()) + ")");
  }
  const PurePursuitParams& p = params_;
  const UnicycleLimits& lim = p.limits;
  window_ = CommandWindow::around(lim, state.last_command, p.dt);

  // Obstacles the step can meet: the longest arc the check may follow (at the window's top
  // speed, for the horizon or the time to stop), plus the proximity distance.
  const double longest =
      std::max(p.max_allowed_time_to_collision,
               p.dt + stop_time(lim, window_.v_max,
                                std::max(std::abs(window_.w_min), std::abs(window_.w_max))));
  const double reach = clearance_.footprint().bounding_radius() + window_.v_max * longest +
                       std::max(p.cost_scaling_dist, p.safety_margin);
  clearance_.gather(world, square_region(pose.position(), reach), pose.position());
  const double start_clearance = clearance_.clearance(pose);

  diagnostics_ = PlannerDiagnostics{};
  diagnostics_.gathered = static_cast<int>(clearance_.gathered());
  diagnostics_.iterations = 1;
  diagnostics_.evaluations = 1;
  step_ = PurePursuitStep{};
  step_.start_clearance = start_clearance;
  const double v_des = p.desired_linear_vel;
  step_.curvature_velocity = step_.proximity_velocity = step_.approach_velocity = v_des;

  // Look-ahead: Nav2's getLookAheadDistance, on the last command's speed (the chair's odometry).
  const double last_v = std::clamp(state.last_command.v, 0.0, lim.max_linear_velocity);
  step_.lookahead =
      p.use_velocity_scaled_lookahead_dist
          ? std::clamp(last_v * p.lookahead_time, p.min_lookahead_dist, p.max_lookahead_dist)
          : p.lookahead_dist;

  const Vec2 to_wp = waypoint - pose.position();
  const double d_wp = to_wp.norm();
  Command cmd{0.0, 0.0};
  if (d_wp > kAtWaypoint) {
    step_.carrot_distance = std::min(step_.lookahead, d_wp);
    step_.carrot = pose.position() + to_wp * (step_.carrot_distance / d_wp);
    step_.bearing = angle_difference(std::atan2(to_wp.y(), to_wp.x()), pose.theta);
    // The circle through the chair, tangent to its heading, and through the carrot (the carrot
    // lies in the robot frame at (L cos a, L sin a): Nav2's k = 2 y / L^2).
    step_.curvature = 2.0 * std::sin(step_.bearing) / step_.carrot_distance;
    const double k = step_.curvature;

    // A way-point behind the chair (|bearing| > pi/2) is turned to on the spot even with
    // use_rotate_to_heading off: the arc k = 2 sin(a) / L flattens toward a = pi and would drive
    // the chair away from it, and a chair can neither reverse nor call Nav2's recoveries.
    const bool behind = std::abs(step_.bearing) > kPi / 2;
    if ((p.use_rotate_to_heading && std::abs(step_.bearing) > p.rotate_to_heading_min_angle) ||
        behind) {
      // Nav2's rotateToHeading: on the spot, at most as fast as lets it stop within the
      // remaining angle at the angular acceleration limit (sqrt(2 alpha_max |a|)).
      step_.rotating = true;
      step_.regulated_velocity = 0.0;
      const double speed = stopping_turn_rate(lim, step_.bearing, p.rotate_to_heading_angular_vel);
      cmd = window_.clamp({0.0, std::copysign(speed, step_.bearing)});
    } else {
      // Nav2's applyConstraints: the lower of the curvature and proximity speeds, floored at
      // regulated_linear_scaling_min_speed; then the approach speed; then [0, desired].
      double v_curv = v_des, v_prox = v_des;
      if (p.use_regulated_linear_velocity_scaling && std::abs(k) > 0.0) {
        const double radius = 1.0 / std::abs(k);
        const double r_min = p.regulated_linear_scaling_min_radius;
        if (radius < r_min) v_curv = v_des * radius / r_min;
      }
      if (p.use_cost_regulated_linear_velocity_scaling && start_clearance < p.cost_scaling_dist) {
        v_prox = v_des * p.cost_scaling_gain * std::max(start_clearance, 0.0) / p.cost_scaling_dist;
      }
      double v = std::max(std::min(v_curv, v_prox), p.regulated_linear_scaling_min_speed);
      double v_app = v;
      if (d_wp < p.approach_velocity_scaling_dist) {
        v_app =
            std::max(v * d_wp / p.approach_velocity_scaling_dist, p.min_approach_linear_velocity);
        v = std::min(v, v_app);
      }
      v = std::clamp(v, 0.0, v_des);
      step_.curvature_velocity = v_curv;
      step_.proximity_velocity = v_prox;
      step_.approach_velocity = v_app;
      step_.regulated_velocity = v;

      // Into the acceleration window, keeping the curvature where the window allows: when w = v k
      // is outside it, slow down to the v that the clamped w gives on the same arc (never speed
      // up past the regulated v: the window's w_min/w_max then bend the arc instead).
      v = std::clamp(v, window_.v_min, window_.v_max);
      double w = v * k;
      if (w < window_.w_min || w > window_.w_max) {
        w = std::clamp(w, window_.w_min, window_.w_max);
        // (The window need not hold w = 0: after a fast turn it may not.)
        // (w / k > 0, not >= 0: a w clamped to 0 cannot follow the arc at any speed, so the
        // regulated speed stands, on either side; with k < 0 the quotient would also be -0.0,
        // which clamp hands back as a negative zero that stalls the chair for a step.)
        if (k != 0.0 && w / k > 0.0) v = std::clamp(w / k, window_.v_min, v);
      }
      cmd = {v, w};
    }
  } else {
    cmd = window_.clamp({0.0, 0.0});
  }

  // Collision check of the commanded arc. Every command (lambda v, lambda w), lambda in (0, 1],
  // follows the same curve, so the contact found at time t_c for lambda = 1 is reached at
  // t_c / lambda. Braking keeps the curve: progress (in seconds of the full command) decelerates
  // at beta = min(a_max / v, alpha_max / |w|). The chair stops before the contact when
  // lambda dt + lambda^2 / (2 beta) <= t_c: the largest such lambda is
  // beta (sqrt(dt^2 + 2 t_c / beta) - dt), computed as 2 t_c / (dt + sqrt(dt^2 + 2 t_c / beta)),
  // which does not cancel when beta is large and is t_c / dt when the accelerations are
  // unlimited (beta = inf).
  diagnostics_.clearance = start_clearance;
  if (p.use_collision_detection && (cmd.v > 0.0 || cmd.w != 0.0)) {
    const double margin = detail::effective_margin(p.safety_margin, start_clearance);
    const double duration =
        std::max(p.max_allowed_time_to_collision, p.dt + stop_time(lim, cmd.v, cmd.w));
    ArcCheckOptions check;
    check.margin = margin;
    check.start_clearance = start_clearance;
    check.track_cap = p.cost_scaling_dist;
    const ArcCheck arc = clearance_.check_arc(pose, cmd.v, cmd.w, duration, check);
    diagnostics_.evaluations += arc.queries;
    diagnostics_.clearance = std::min(start_clearance, arc.min_clearance);
    if (arc.collision) {
      step_.collision_time = arc.time;
      const double beta =
          std::min(cmd.v > 0.0 ? lim.max_linear_acceleration / cmd.v : kInf,
                   cmd.w != 0.0 ? lim.max_angular_acceleration / std::abs(cmd.w) : kInf);
      const double t_c = std::max(arc.time, 0.0);
      const double lambda =
          std::clamp(2.0 * t_c / (p.dt + std::sqrt(p.dt * p.dt + 2.0 * t_c / beta)), 0.0, 1.0);
      step_.braking_scale = lambda;
      const Command braked{lambda * cmd.v, lambda * cmd.w};
      // Outside the window the chair cannot slow down enough this period: it brakes as hard as
      // it can and the step is reported infeasible.
      diagnostics_.feasible = window_.contains(braked);
      cmd = window_.clamp(braked);
      // Blocked: the arc leaves less than min_approach_linear_velocity (Nav2's "progress"
      // speed). Nav2 would fail the controller here and leave it to its recovery behaviours;
      // the chair has none, and a chair entering a door slightly askew stops with a front
      // corner at the margin of the jamb, the pure-pursuit arc forever blocked. So it turns on
      // the spot instead, toward the carrot when that is free, else away from it (either
      // re-aims the arc); when neither is free it stays braked.
      if (!step_.rotating && cmd.v < p.min_approach_linear_velocity && step_.bearing != 0.0) {
        const double speed =
            stopping_turn_rate(lim, step_.bearing, p.rotate_to_heading_angular_vel);
        // Toward the carrot first; if that swings the footprint into something, away from it.
        for (const double side : {1.0, -1.0}) {
          const double wanted = side * std::copysign(speed, step_.bearing);
          const Command turn = window_.clamp({0.0, wanted});
          // After a fast turn the window may not reach the wanted side at all: the clamped
          // command would then turn the other way, which the other candidate covers.
          if (turn.w == 0.0 || (turn.w > 0.0) != (wanted > 0.0)) continue;
          // Checked until it faces the carrot (the next steps re-aim the arc), and at least for
          // a period and the stop after it: a longer check would turn past the carrot into
          // what lies beyond, e.g. the other jamb.
          const double aligned =
              turn.w != 0.0 ? std::abs(step_.bearing / turn.w) : p.max_allowed_time_to_collision;
          const double turn_duration = std::max(std::min(p.max_allowed_time_to_collision, aligned),
                                                p.dt + stop_time(lim, turn.v, turn.w));
          const ArcCheck spin = clearance_.check_arc(pose, turn.v, turn.w, turn_duration, check);
          diagnostics_.evaluations += spin.queries;
          if (!spin.collision) {
            cmd = turn;
            step_.unblocking = true;
            diagnostics_.feasible = true;
            diagnostics_.clearance = std::min(start_clearance, spin.min_clearance);
            break;
          }
        }
      }
    }
  }
  return cmd;
}

}  // namespace chairnav
