#pragma once
// The Python fields of every parameter struct, each written once. params_binding.hpp generates
// the constructor, properties, repr, to_dict and pickle from these lists.

#include <tuple>

#include "chairnav/dwa_planner.hpp"
#include "chairnav/kinematics.hpp"
#include "chairnav/navigator.hpp"
#include "chairnav/planner_params.hpp"
#include "chairnav/potential_field_planner.hpp"
#include "chairnav/pso.hpp"
#include "chairnav/pso_planner.hpp"
#include "chairnav/pure_pursuit_planner.hpp"
#include "chairnav/sensor.hpp"
#include "chairnav/velocity_smoother.hpp"
#include "params_binding.hpp"

namespace chairnav_py {

using namespace chairnav;

template <>
struct FieldList<UnicycleLimits> {
  static constexpr const char* name = "UnicycleLimits";
  static auto fields() {
    using L = UnicycleLimits;
    return std::make_tuple(
        desc("max_linear_velocity", &L::max_linear_velocity, "v_max [m/s]"),
        desc("max_angular_velocity", &L::max_angular_velocity, "w_max [rad/s]"),
        desc("max_linear_acceleration", &L::max_linear_acceleration, "[m/s^2] (inf: off)"),
        desc("max_angular_acceleration", &L::max_angular_acceleration, "[rad/s^2] (inf: off)"));
  }
};

template <>
struct FieldList<PsoOptions> {
  static constexpr const char* name = "PsoOptions";
  static auto fields() {
    using O = PsoOptions;
    return std::make_tuple(
        desc("particles", &O::particles, "N (the paper's 100)"),
        desc("iterations", &O::iterations, "swarm evaluations per run"),
        desc("variant", &O::variant, "'paper' (Eq. (4)) | 'inertia' | 'constriction'"),
        desc("inertia", &O::inertia, "w of the inertia variant"),
        desc("cognitive", &O::cognitive, "c1 of Eq. (4)"),
        desc("social", &O::social, "c2 of Eq. (4)"),
        desc("max_velocity_fraction", &O::max_velocity_fraction,
             "velocity clamp, fraction of the box (inf: off)"),
        desc("early_stop_patience", &O::early_stop_patience,
             "stop after this many non-improving iterations (0: off)"),
        desc("early_stop_tolerance", &O::early_stop_tolerance, "improvement that still counts"),
        desc("seed", &O::seed, "seed of the random stream"));
  }
};

/// dt, limits first, the margin and backend last: the fields every planner shares.
inline auto planner_head_fields() {
  using B = PlannerParamsBase;
  return std::make_tuple(desc("dt", &B::dt, "control period dT [s]"),
                         desc("limits", &B::limits, "velocity and acceleration limits"));
}
inline auto planner_tail_fields() {
  using B = PlannerParamsBase;
  return std::make_tuple(
      desc("safety_margin", &B::safety_margin, "clearance that counts as contact [m]"),
      desc("clearance_backend", &B::clearance_backend, "'analytic' | 'fcl'"));
}

template <>
struct FieldList<PsoParams> {
  static constexpr const char* name = "PsoParams";
  static auto fields() {
    using P = PsoParams;
    return std::tuple_cat(
        planner_head_fields(), flatten(&P::swarm, FieldList<PsoOptions>::fields()),
        std::make_tuple(
            desc("alpha1", &P::alpha1, "weight of d_f, Eq. (10) [1/m^2]"),
            desc("alpha2", &P::alpha2, "weight of |dtheta_f|, Eq. (10) [1/rad]"),
            desc("alpha3", &P::alpha3, "weight of 1/rho, Eq. (10) [m]"),
            desc("horizon_steps", &P::horizon_steps, "prediction horizon [periods]"),
            desc("integration", &P::integration, "'euler' (Eq. (8)) | 'exact-arc'"),
            desc("check_arc", &P::check_arc, "continuous collision check along the arc"),
            desc("influence_distance", &P::influence_distance,
                 "saturation of the clearance term [m] (inf: the paper's alpha3/rho)"),
            desc("bearing_weight", &P::bearing_weight, "weight of the bearing error [1/rad]"),
            desc("warm_start", &P::warm_start, "one particle starts at the last command"),
            desc("brake_candidate", &P::brake_candidate,
                 "one particle starts at the strongest braking command"),
            desc("comfort_max_dv", &P::comfort_max_dv, "[m/s per step] (inf: off)"),
            desc("comfort_max_dw", &P::comfort_max_dw, "[rad/s per step] (inf: off)"),
            desc("comfort_max_jerk", &P::comfort_max_jerk,
                 "longitudinal jerk limit [m/s^3] (inf: off)"),
            desc("jerk_clearance", &P::jerk_clearance,
                 "the jerk limit holds only where the clearance exceeds this [m]"),
            desc("max_lateral_acceleration", &P::max_lateral_acceleration,
                 "lateral comfort cap |v w| [m/s^2], a penalty beyond it (inf: off)"),
            desc("comfort_turn_rate", &P::comfort_turn_rate,
                 "comfort turn rate |w| [rad/s], a penalty beyond it (inf: off)"),
            desc("turn_rate_weight", &P::turn_rate_weight,
                 "the penalty per rad/s above comfort_turn_rate [1/(rad/s)]"),
            desc("rotate_first", &P::rotate_first,
                 "at rest, turn on the spot first toward a way-point this far off the heading "
                 "[rad] (inf: off)"),
            desc("rotate_done", &P::rotate_done, "... until within this of it [rad]"),
            desc("speed_margin", &P::speed_margin,
                 "the hard margin grows by this times the speed [s] (0: fixed safety_margin)"),
            desc("change_weight_v", &P::change_weight_v,
                 "command-change penalty on (v - v_last)^2 [1/(m/s)^2] (0: off)"),
            desc("change_weight_w", &P::change_weight_w,
                 "command-change penalty on (w - w_last)^2 [1/(rad/s)^2] (0: off)")),
        planner_tail_fields());
  }
};

template <>
struct FieldList<PotentialFieldParams> {
  static constexpr const char* name = "PotentialFieldParams";
  static auto fields() {
    using P = PotentialFieldParams;
    return std::tuple_cat(
        planner_head_fields(),
        std::make_tuple(desc("speed", &P::speed, "constant v [m/s]"),
                        desc("attraction_gain", &P::attraction_gain, "[1]"),
                        desc("repulsion_gain", &P::repulsion_gain, "eta [m^3]"),
                        desc("influence_distance", &P::influence_distance, "d0 [m]"),
                        desc("heading_gain", &P::heading_gain, "[1/s]"),
                        desc("slow_down_radius", &P::slow_down_radius, "[m] (0: off)")),
        planner_tail_fields());
  }
};

template <>
struct FieldList<DwaParams> {
  static constexpr const char* name = "DwaParams";
  static auto fields() {
    using P = DwaParams;
    return std::tuple_cat(
        planner_head_fields(),
        std::make_tuple(desc("horizon", &P::horizon, "rollout time [s]"),
                        desc("v_samples", &P::v_samples, "samples of v across the window"),
                        desc("w_samples", &P::w_samples, "samples of w across the window"),
                        desc("heading_weight", &P::heading_weight, "alpha"),
                        desc("clearance_weight", &P::clearance_weight, "beta"),
                        desc("velocity_weight", &P::velocity_weight, "gamma"),
                        desc("clearance_cap", &P::clearance_cap, "[m]"),
                        desc("braking_deceleration", &P::braking_deceleration, "[m/s^2]")),
        planner_tail_fields());
  }
};

template <>
struct FieldList<PurePursuitParams> {
  static constexpr const char* name = "PurePursuitParams";
  static auto fields() {
    using P = PurePursuitParams;
    return std::tuple_cat(
        planner_head_fields(),
        std::make_tuple(
            desc("desired_linear_vel", &P::desired_linear_vel, "[m/s]"),
            desc("lookahead_dist", &P::lookahead_dist, "[m]"),
            desc("use_velocity_scaled_lookahead_dist", &P::use_velocity_scaled_lookahead_dist),
            desc("min_lookahead_dist", &P::min_lookahead_dist, "[m]"),
            desc("max_lookahead_dist", &P::max_lookahead_dist, "[m]"),
            desc("lookahead_time", &P::lookahead_time, "[s]"),
            desc("use_regulated_linear_velocity_scaling",
                 &P::use_regulated_linear_velocity_scaling),
            desc("regulated_linear_scaling_min_radius", &P::regulated_linear_scaling_min_radius,
                 "[m]"),
            desc("regulated_linear_scaling_min_speed", &P::regulated_linear_scaling_min_speed,
                 "[m/s]"),
            desc("use_cost_regulated_linear_velocity_scaling",
                 &P::use_cost_regulated_linear_velocity_scaling),
            desc("cost_scaling_dist", &P::cost_scaling_dist, "[m]"),
            desc("cost_scaling_gain", &P::cost_scaling_gain, "[1]"),
            desc("min_approach_linear_velocity", &P::min_approach_linear_velocity, "[m/s]"),
            desc("approach_velocity_scaling_dist", &P::approach_velocity_scaling_dist, "[m]"),
            desc("use_rotate_to_heading", &P::use_rotate_to_heading),
            desc("rotate_to_heading_min_angle", &P::rotate_to_heading_min_angle, "[rad]"),
            desc("rotate_to_heading_angular_vel", &P::rotate_to_heading_angular_vel, "[rad/s]"),
            desc("use_collision_detection", &P::use_collision_detection),
            desc("max_allowed_time_to_collision", &P::max_allowed_time_to_collision, "[s]")),
        planner_tail_fields());
  }
};

template <>
struct FieldList<SensorParams> {
  static constexpr const char* name = "SensorParams";
  static auto fields() {
    using S = SensorParams;
    return std::make_tuple(
        desc("beams", &S::beams, "number of beams"),
        desc("field_of_view", &S::field_of_view, "angular span centred on the heading [rad]"),
        desc("max_range", &S::max_range, "[m]"),
        desc("range_noise_std", &S::range_noise_std, "Gaussian noise on each hit range [m]"),
        desc("mounting", &S::mounting, "sensor pose in the body frame [m, rad]"),
        desc("seed", &S::seed, "seed of the noise"));
  }
};

template <>
struct FieldList<VelocitySmootherParams> {
  static constexpr const char* name = "VelocitySmootherParams";
  static auto fields() {
    using P = VelocitySmootherParams;
    return std::make_tuple(
        desc("max_linear_velocity", &P::max_linear_velocity, "[m/s], > 0"),
        desc("min_linear_velocity", &P::min_linear_velocity, "[m/s], <= 0 (0: never reverse)"),
        desc("max_angular_velocity", &P::max_angular_velocity, "[rad/s], > 0"),
        desc("min_angular_velocity", &P::min_angular_velocity, "[rad/s], <= 0"),
        desc("max_linear_accel", &P::max_linear_accel, "speeding up [m/s^2]"),
        desc("max_linear_decel", &P::max_linear_decel, "slowing down, a magnitude [m/s^2]"),
        desc("max_angular_accel", &P::max_angular_accel, "[rad/s^2]"),
        desc("max_angular_decel", &P::max_angular_decel, "a magnitude [rad/s^2]"),
        desc("max_linear_jerk", &P::max_linear_jerk, "[m/s^3] (inf: off)"),
        desc("max_angular_jerk", &P::max_angular_jerk, "[rad/s^3] (inf: off)"),
        desc("linear_deadband", &P::linear_deadband, "|v| below it is sent as 0 [m/s]"),
        desc("angular_deadband", &P::angular_deadband, "|w| below it is sent as 0 [rad/s]"),
        desc("scale_velocities", &P::scale_velocities,
             "one factor for both axes' change: keeps the curvature (Nav2's scale_velocities)"));
  }
};

template <>
struct FieldList<NavigatorParams> {
  static constexpr const char* name = "NavigatorParams";
  static auto fields() {
    using N = NavigatorParams;
    return std::make_tuple(
        desc("dt", &N::dt, "control period [s]"), desc("limits", &N::limits, "the chair's limits"),
        desc("integration", &N::integration, "'euler' | 'exact-arc'"),
        desc("goal_tolerance", &N::goal_tolerance, "[m]"),
        desc("waypoint_radius", &N::waypoint_radius, "[m]"), desc("max_time", &N::max_time, "[s]"),
        desc("use_global_planner", &N::use_global_planner, "False: the goal is the only way-point"),
        desc("inflation_radius", &N::inflation_radius, "[m]; < 0: automatic"),
        desc("inflation_margin", &N::inflation_margin, "[m]"),
        desc("line_of_sight", &N::line_of_sight, "way-points skip turning points in view"),
        desc("cost_weight", &N::cost_weight,
             "D* Lite's penalty near obstacles (Nav2 inflation costs); 0: off"),
        desc("cost_scaling_factor", &N::cost_scaling_factor,
             "decay of the costs with distance [1/m]"),
        desc("cost_radius", &N::cost_radius, "costs end this far beyond inflation_radius [m]"),
        desc("refine_path", &N::refine_path,
             "footprint-aware Hybrid-A* through the D* Lite path ahead; blocks gaps too narrow"),
        desc("follow_refined_path", &N::follow_refined_path,
             "steer to a carrot on the refined path instead of the way-points"),
        desc("refine_divergence", &N::refine_divergence,
             "follow the refined path where it strays this far from D* Lite's [m] (inf: never)"),
        desc("refine_horizon", &N::refine_horizon, "refine this much of the path ahead [m]"),
        desc("refine_subdivision", &N::refine_subdivision,
             "the footprint search's collision raster is this many times finer per axis "
             "(0: cells at most 4 % of the footprint's width)"),
        desc("search_budget", &N::search_budget,
             "a step's share of a footprint search [expansions]; longer ones go on in the next "
             "steps, the chair braking when it has no path to follow (0: all within one step)"),
        desc("lookahead", &N::lookahead, "the carrot's distance along the path [m]"),
        desc("waypoint_lookahead", &N::waypoint_lookahead,
             "steer to the point this far along the way-points (0: the way-point; negative: "
             "the planner's choice) [m]"),
        desc("fine_grid_resolution", &N::fine_grid_resolution,
             "costs and refinement only on grids at least this fine [m/cell]"),
        desc("track_tight", &N::track_tight,
             "track the refined path through tight passages instead of the local planner"),
        desc("tight_clearance", &N::tight_clearance,
             "a passage is tight where the path's outline comes this close to an obstacle [m]"),
        desc("tight_speed", &N::tight_speed, "top speed in a tight passage [m/s]"),
        desc("tight_acceleration", &N::tight_acceleration,
             "the tracker's speed changes by at most this, except to stop, and its v w stays "
             "within it [m/s^2]"),
        desc("tight_turn_acceleration", &N::tight_turn_acceleration,
             "the tracker's turn rate changes by at most this while driving on [rad/s^2]"),
        desc("tight_heading_lead", &N::tight_heading_lead,
             "the tracker pursues a point ahead of the axle, this times the footprint's length"),
        desc("tight_guard", &N::tight_guard,
             "the tracker's commands keep the outline 5 mm clear 0.6 s ahead where a turn can"),
        desc("tight_slow_ahead", &N::tight_slow_ahead,
             "slow the local planner within this of a tight passage [m] (<= 1: off)"),
        desc("switch_on_line_of_sight", &N::switch_on_line_of_sight,
             "switch once the next way-point is in straight view"),
        desc("safety_stop", &N::safety_stop, "the chair's bumper"),
        desc("recovery", &N::recovery,
             "try recoveries (re-plan, pivot, reverse, wait) when stalled"),
        desc("progress_distance", &N::progress_distance, "moving this far is progress [m]"),
        desc("progress_timeout", &N::progress_timeout, "no progress this long: stuck [s]"),
        desc("recovery_after", &N::recovery_after, "no progress this long: next recovery [s]"),
        desc("allow_reverse_recovery", &N::allow_reverse_recovery,
             "reversing (slowly, outline checked) is one of the recoveries"),
        desc("reverse_speed", &N::reverse_speed, "[m/s], at most 0.2"),
        desc("reverse_distance", &N::reverse_distance, "[m] per reverse recovery"),
        desc("recovery_wait", &N::recovery_wait, "how long a wait recovery stands still [s]"),
        desc("smooth_velocity", &N::smooth_velocity,
             "pass commands through the velocity smoother (acceleration and jerk limits)"),
        desc("smoother", &N::smoother, "the velocity smoother's limits (VelocitySmootherParams)"));
  }
};

}  // namespace chairnav_py
