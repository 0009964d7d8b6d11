#pragma once
/// Tracking the footprint-aware path through tight passages. Where the refined path passes close
/// to obstacles (a door, a gap between posts), the path is the manoeuvre the Hybrid-A* proved
/// free for the chair's outline, and only following it closely gets the chair through: a local
/// planner scoring its own arcs toward a carrot cuts the corner the path swings wide for. There
/// the navigator drives a regulated pure pursuit on a short look-ahead, slowed to walking pace,
/// and turns on the spot where the path pivots (as Nav2 composes its rotation shim with Regulated
/// Pure Pursuit). Everywhere else the local planner (PSO, DWA, ...) drives.

#include "chairnav/geometry.hpp"
#include "chairnav/kinematics.hpp"

namespace chairnav {

/// Settings of the tight-passage tracker (the navigator's tight_* fields).
struct TrackerParams {
  double speed{0.45};      ///< the top speed in a tight passage [m/s]
  double lookahead{0.35};  ///< the carrot's distance along the path [m]
  double align{0.6};       ///< turn on the spot first when the carrot's bearing exceeds this [rad]
  double approach{0.8};    ///< slow to at most this times the distance left to a stop [1/s]
  double min_speed{0.05};  ///< but not below this while the stop is ahead [m/s]
  /// Turns on the spot (toward the carrot, and the pivots the path makes) at most this fast, as
  /// the recovery pivot [rad/s].
  double turn_rate{0.6};
  void validate() const;
};

/// The tracker's command for a chair at `pose` steering to `carrot` [m] along the path;
/// `stop` [m] is the distance to where the path makes the chair stop (a pivot, the goal), or
/// infinity. Turns on the spot (v = 0) when the carrot lies more than `align` off the heading:
/// `turn_free` tells whether the outline has room for that. Within `limits` (not the
/// acceleration window: the navigator applies that, then the bumper).
Command track_path(const Pose2& pose, const Vec2& carrot, double stop, bool turn_free,
                   const TrackerParams& params, const UnicycleLimits& limits);

}  // namespace chairnav
