#include "chairnav/pso_planner.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "chairnav/errors.hpp"
#include "planner_support.hpp"
#include "unicycle_step.hpp"

namespace chairnav {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

PsoOptions PsoParams::default_swarm() {
  PsoOptions o;
  o.early_stop_patience = 5;
  return o;
}

PsoParams PsoParams::paper() {
  PsoParams p;
  p.swarm = PsoOptions::paper();
  p.horizon_steps = 1;
  p.integration = Integration::Euler;
  p.check_arc = false;
  p.influence_distance = kInf;
  p.safety_margin = 0.0;
  p.bearing_weight = 0.0;
  p.warm_start = false;
  p.brake_candidate = false;
  p.comfort_max_dv = kInf;
  p.comfort_max_dw = kInf;
  p.comfort_max_jerk = kInf;
  p.max_lateral_acceleration = kInf;
  p.comfort_turn_rate = kInf;
  p.rotate_first = kInf;
  p.speed_margin = 0.0;
  p.change_weight_v = 0.0;
  p.change_weight_w = 0.0;
  return p;
}

void PsoParams::validate() const {
  validate_base();
  swarm.validate();
  // One control step must fit a control period: a cap on the fitness evaluations per step.
  const long long evaluations = static_cast<long long>(swarm.particles) * swarm.iterations;
  if (evaluations > kMaxEvaluationsPerStep) {
    throw InvalidArgument(
        "particles x iterations must be at most " + std::to_string(kMaxEvaluationsPerStep) +
        " fitness evaluations per control step, got " + std::to_string(evaluations));
  }
  if (horizon_steps > kMaxHorizonSteps) {
    throw InvalidArgument("horizon_steps must be at most " + std::to_string(kMaxHorizonSteps) +
                          ", got " + std::to_string(horizon_steps));
  }
  require_non_negative(alpha1, "alpha1");
  require_non_negative(alpha2, "alpha2");
  require_non_negative(alpha3, "alpha3");
  detail::require_count(horizon_steps, "horizon_steps");
  if (integration != Integration::Euler && integration != Integration::ExactArc) {
    throw InvalidArgument("integration must be euler or exact-arc, got " +
                          std::to_string(static_cast<int>(integration)));
  }
  detail::require_positive_or_inf(influence_distance, "influence_distance");
  require_non_negative(bearing_weight, "bearing_weight");
  require_non_negative(change_weight_v, "change_weight_v");
  require_non_negative(change_weight_w, "change_weight_w");
  detail::require_positive_or_inf(comfort_max_dv, "comfort_max_dv");
  detail::require_positive_or_inf(comfort_max_dw, "comfort_max_dw");
  detail::require_positive_or_inf(comfort_max_jerk, "comfort_max_jerk");
  require_non_negative(jerk_clearance, "jerk_clearance");
  detail::require_positive_or_inf(max_lateral_acceleration, "max_lateral_acceleration");
  detail::require_positive_or_inf(comfort_turn_rate, "comfort_turn_rate");
  require_non_negative(turn_rate_weight, "turn_rate_weight");
  detail::require_positive_or_inf(rotate_first, "rotate_first");
  require_non_negative(rotate_done, "rotate_done");
  if (rotate_done >= rotate_first) {
    throw InvalidArgument("rotate_done must be below rotate_first (" + format_number(rotate_first) +
                          " rad), got " + format_number(rotate_done));
  }
  require_non_negative(speed_margin, "speed_margin");
}

PsoPlanner::PsoPlanner(const PsoParams& params, const Footprint& footprint)
    : params_(detail::validated(params)),
      unicycle_(params.limits),
      clearance_(footprint, params.clearance_backend),
      near_(footprint, params.clearance_backend),
      swarm_(2, params.swarm) {}

void PsoPlanner::reset() {
  swarm_.reseed(params_.swarm.seed);
  rotating_ = false;
}

void PsoPlanner::prepare(const PlannerState& state, const Vec2& waypoint, const World& world) {
  state.pose.validate("pose");
  if (!std::isfinite(waypoint.x()) || !std::isfinite(waypoint.y())) {
    throw InvalidArgument("waypoint must be finite, got (" + format_number(waypoint.x()) + ", " +
                          format_number(waypoint.y()) + ")");
  }
  pose_ = state.pose;
  waypoint_ = waypoint;
  last_ = state.last_command;
  window_ = CommandWindow::around(params_.limits, state.last_command, params_.dt,
                                  params_.comfort_max_dv, params_.comfort_max_dw);
  comfort_ = window_;
  if (std::isfinite(params_.comfort_max_jerk))
    require_finite(state.last_acceleration, "last_acceleration");
  const Vec2 to_goal = waypoint - pose_.position();
  has_bearing_ = to_goal.norm() > 1e-9;
  bearing_ = has_bearing_ ? std::atan2(to_goal.y(), to_goal.x()) : 0.0;
  // Everything the footprint can touch within the horizon, plus what can still cost something.
  // The braking fallback may leave the comfort window, never the acceleration window, so the
  // reach uses the latter.
  const CommandWindow hard = CommandWindow::around(params_.limits, state.last_command, params_.dt);
  const Footprint& fp = clearance_.footprint();
  const double T = prediction_time();
  const double v_reach = std::max(comfort_.v_max, hard.v_max);
  const double reach = v_reach * T + fp.bounding_radius() + params_.influence_distance +
                       params_.safety_margin + params_.speed_margin * v_reach;
  const Aabb2 region = square_region(pose_.position(), reach);
  // How far a footprint point can move within the horizon for a command of either window:
  // the reference point by at most v T (Euler steps or the arc's chord), a body point at b
  // by 2 |sin(dtheta / 2)| |b| <= min(|w| T, 2) |b| more from the turn; a disc only by its
  // centre. With the region smaller than 2 R plus the footprint nothing can be pruned.
  const double w_reach = std::max({std::abs(comfort_.w_min), std::abs(comfort_.w_max),
                                   std::abs(hard.w_min), std::abs(hard.w_max)});
  const double arm =
      fp.shape() == Footprint::Shape::Circle ? std::abs(fp.offset()) : fp.bounding_radius();
  const double R = v_reach * T + std::min(w_reach * T, 2.0) * arm;
  pruned_ = 2.0 * R + fp.bounding_radius() < reach;
  if (pruned_) near_.gather_near(world, region, pose_, R);
  // The arc check queries the full set (its poses are in reach too, but it is not ours).
  if (!pruned_ || params_.check_arc) clearance_.gather(world, region, pose_.position());
  start_clearance_ = clearance_at(pose_, kInf);
  // Only in the open (clearance above jerk_clearance): near obstacles the chair keeps the whole
  // comfort window to slow down or speed up as it must.
  if (std::isfinite(params_.comfort_max_jerk) && start_clearance_ > params_.jerk_clearance) {
    // The jerk limit: the acceleration within J dt of the last one, and no more than the jerk
    // can take back to 0 before v reaches v_max or 0, so that speeding up to the top speed or
    // slowing to a stop ends as gently as it began. From a = m J dt, taking a back by J dt per
    // step changes v by J dt^2 S(m), S(m) = m + (m - 1) + ... + (m - n) = (n + 1) (m - n / 2)
    // with n = floor(m): the most a for a change dv solves S(m) = dv / (J dt^2), piece by
    // piece (n + 1 steps; a last step of less than J dt then ends it within the jerk).
    // Clamping both ends into the comfort window keeps the window non-empty (an acceleration
    // far outside it, as after a hard stop, gives the window's nearest edge).
    const double J = params_.comfort_max_jerk, dt = params_.dt;
    auto taper = [&](double dv) {
      const double D = std::max(dv, 0.0) / (J * dt * dt);
      // m (m + 1) / 2 = D is within a step of the answer: start there, then settle the piece.
      double n = std::floor(0.5 * (std::sqrt(1.0 + 8.0 * D) - 1.0));
      auto m_of = [D](double k) { return (D + 0.5 * k * (k + 1.0)) / (k + 1.0); };
      while (n > 0.0 && m_of(n) < n) n -= 1.0;
      while (m_of(n) >= n + 1.0) n += 1.0;
      return m_of(n) * J * dt;
    };
    const double vm = params_.limits.max_linear_velocity;
    const double v0 = std::clamp(state.last_command.v, 0.0, vm);
    const double a0 = state.last_acceleration;
    const double a_hi = std::min(a0 + J * dt, taper(vm - v0));
    const double a_lo = std::max(a0 - J * dt, -taper(v0));
    window_.v_min = std::clamp(v0 + a_lo * dt, comfort_.v_min, comfort_.v_max);
    window_.v_max = std::clamp(v0 + std::max(a_lo, a_hi) * dt, comfort_.v_min, comfort_.v_max);
  }
  cos0_ = std::cos(pose_.theta);
  sin0_ = std::sin(pose_.theta);
}

PsoCandidate PsoPlanner::evaluate(const Command& command) const {
  require_finite(command.v, "v");
  require_finite(command.w, "w");
  return evaluate_below(command, kInf);
}

double PsoPlanner::clearance_at(const Pose2& pose, double cap) const {
  return pruned_ ? near_.clearance(pose, cap) : clearance_.clearance(pose, cap);
}

Pose2 PsoPlanner::predict(double v, double w) const {
  // Eq. (8): the pose after the horizon, the command held constant: Unicycle's step arithmetic
  // (unicycle_step.hpp) without its argument checks (prepare() checked the pose, the commands
  // are finite), the start heading's cosine and sine computed once per control step.
  const double dt = params_.dt;
  if (params_.integration == Integration::Euler) {
    Pose2 p = detail::euler_step(pose_, cos0_, sin0_, v, w, dt);
    for (int k = 1; k < params_.horizon_steps; ++k) p = Unicycle::step_euler(p, v, w, dt);
    return p;
  }
  return detail::exact_step(pose_, cos0_, sin0_, v, w, prediction_time());
}

PsoCandidate PsoPlanner::evaluate_below(const Command& command, double bound) const {
  PsoCandidate c;
  const double v = command.v, w = command.w;
  const double T = prediction_time();
  c.predicted = predict(v, w);
  // Eq. (9).
  const double dx = c.predicted.x - waypoint_.x(), dy = c.predicted.y - waypoint_.y();
  c.distance_term = params_.alpha1 * (dx * dx + dy * dy);
  c.heading_term = params_.alpha2 * std::abs(w) * T;
  if (params_.bearing_weight > 0.0 && has_bearing_) {
    c.bearing_term =
        params_.bearing_weight * std::abs(angle_difference(bearing_, c.predicted.theta));
  }
  // The clearance term is >= 0 and a collision is +inf: above the bound, the cheap terms are
  // already a valid answer (see ObjectiveRef).
  const double dv = v - last_.v, dw = w - last_.w;
  c.change_term = params_.change_weight_v * dv * dv + params_.change_weight_w * dw * dw;
  c.fitness = c.distance_term + c.heading_term + c.bearing_term + c.change_term;
  const double lateral = std::abs(v * w);
  if (lateral > params_.max_lateral_acceleration) {
    c.fitness += PsoParams::kLateralPenalty * (lateral - params_.max_lateral_acceleration);
  }
  if (std::abs(w) > params_.comfort_turn_rate) {
    c.fitness += params_.turn_rate_weight * (std::abs(w) - params_.comfort_turn_rate);
  }
  if (c.fitness > bound) return c;
  // rho: the footprint's clearance at the predicted pose. Only obstacles within the influence
  // distance matter when the term is saturated.
  const bool saturated = std::isfinite(params_.influence_distance);
  c.clearance = clearance_at(c.predicted, saturated ? params_.influence_distance : kInf);
  // The speed plan's berth (speed_margin 0: the fixed safety_margin).
  const double margin = detail::effective_margin(
      params_.safety_margin + params_.speed_margin * std::abs(v), start_clearance_);
  if (c.clearance <= margin) {
    c.collision = true;
    c.fitness = kInf;
    return c;
  }
  if (saturated) {
    c.clearance_term =
        std::isinf(c.clearance)
            ? 0.0
            : params_.alpha3 * (1.0 / c.clearance - 1.0 / params_.influence_distance);
  } else {
    c.clearance_term = params_.alpha3 / c.clearance;  // 0 for an empty world
  }
  c.fitness += c.clearance_term;
  if (c.fitness > bound || !params_.check_arc) return c;
  // The end of the arc is free for (rho - margin) / rate before T; a clearance beyond the query
  // cap is at least the cap.
  const double rate = clearance_.sweep_rate(v, w);
  const double end = std::isinf(c.clearance) ? params_.influence_distance : c.clearance;
  const double free_after = rate > 0.0 ? T - (end - margin) / rate : 0.0;
  if (free_after > 0.0) {
    // Any contact will do (its time does not matter here). Between checked poses the clearance
    // may dip to half the margin (never to contact); the pose reached after one period, where
    // the next step starts, is always checked, so it keeps the full margin.
    const ArcCheck arc =
        clearance_.check_arc(pose_, v, w, T,
                             {margin, start_clearance_, free_after, kArcQueryBudget, 0.0, false,
                              params_.dt, 0.5 * margin});
    if (arc.collision) {
      c.collision = true;
      c.fitness = kInf;
    }
  }
  return c;
}

const PsoResult& PsoPlanner::search(const CommandWindow& window, const Command& last) {
  const double lower[2] = {window.v_min, window.w_min};
  const double upper[2] = {window.v_max, window.w_max};
  double guesses[4];
  int n_guesses = 0;
  if (params_.brake_candidate) {
    const Command brake = window.clamp({0.0, 0.0});
    guesses[2 * n_guesses] = brake.v;
    guesses[2 * n_guesses + 1] = brake.w;
    ++n_guesses;
  }
  if (params_.warm_start) {
    const Command held = window.clamp(last);
    guesses[2 * n_guesses] = held.v;
    guesses[2 * n_guesses + 1] = held.w;
    ++n_guesses;
  }
  auto objective = [this](const double* x, double bound) {
    return evaluate_below({x[0], x[1]}, bound).fitness;
  };
  return swarm_.minimize(objective, lower, upper, guesses, n_guesses);
}

bool PsoPlanner::rotate_first(const PlannerState& state, Command& out, double& fitness) {
  const bool was = rotating_;
  rotating_ = false;
  if (!std::isfinite(params_.rotate_first) || !has_bearing_) return false;
  const double error = angle_difference(bearing_, pose_.theta);
  if (std::abs(error) <= (was ? params_.rotate_done : params_.rotate_first)) return false;
  if (!was && std::abs(state.last_command.v) > PsoParams::kAtRest) return false;
  const double rate = std::min(stopping_turn_rate(params_.limits, error, params_.comfort_turn_rate),
                               std::abs(error) / params_.dt);
  // At rest the comfort window holds v = 0 (the jerk window may not: it is left here).
  const Command turn = comfort_.clamp({0.0, std::copysign(rate, error)});
  const PsoCandidate c = evaluate(turn);
  if (c.collision) return false;
  rotating_ = true;
  out = turn;
  fitness = c.fitness;
  return true;
}

Command PsoPlanner::compute(const PlannerState& state, const Vec2& waypoint, const World& world) {
  prepare(state, waypoint, world);
  diagnostics_ = PlannerDiagnostics{};
  diagnostics_.gathered = static_cast<int>(pruned_ ? near_.gathered() : clearance_.gathered());
  Command out;
  double fitness = kInf;
  if (rotate_first(state, out, fitness)) {
    diagnostics_.rotating = true;
    diagnostics_.evaluations = 1;
  } else {
    const PsoResult* r = &search(window_, state.last_command);
    diagnostics_.iterations = r->iterations;
    diagnostics_.evaluations = r->evaluations;
    out = {swarm_.best()[0], swarm_.best()[1]};
    fitness = r->fitness;
    const bool jerk_limited = window_.v_min != comfort_.v_min || window_.v_max != comfort_.v_max;
    if (jerk_limited && (!std::isfinite(fitness) ||
                         std::abs(out.v * out.w) > params_.max_lateral_acceleration + 1e-9)) {
      // Nothing safe at the jerk limit, or nothing within the lateral cap: slow (or speed up)
      // harder, within the comfort window.
      r = &search(comfort_, state.last_command);
      diagnostics_.iterations += r->iterations;
      diagnostics_.evaluations += r->evaluations;
      diagnostics_.jerk_relaxed = r->fitness < fitness;
      if (diagnostics_.jerk_relaxed) {
        fitness = r->fitness;
        out = {swarm_.best()[0], swarm_.best()[1]};
      }
    }
  }
  diagnostics_.feasible = std::isfinite(fitness);
  if (!diagnostics_.feasible) {
    // Nothing safe inside the (comfort) window: stop as hard as the chair allows.
    out = unicycle_.limit({0.0, 0.0}, state.last_command, params_.dt);
  }
  const PsoCandidate best = evaluate(out);
  diagnostics_.fitness = diagnostics_.feasible ? fitness : best.fitness;
  diagnostics_.distance_term = best.distance_term;
  diagnostics_.heading_term = best.heading_term;
  diagnostics_.clearance_term = best.clearance_term;
  diagnostics_.bearing_term = best.bearing_term;
  diagnostics_.change_term = best.change_term;
  diagnostics_.clearance = best.clearance;
  return out;
}

}  // namespace chairnav
