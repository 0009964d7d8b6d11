#pragma once
/// Tracking the footprint-aware path through tight passages. Where the refined path passes close
/// to obstacles (a door, a gap between posts), the path is the manoeuvre the Hybrid-A* proved
/// free for the chair's outline, and only following it closely gets the chair through: a local
/// planner scoring its own arcs toward a carrot cuts the corner the path swings wide for. There
/// the navigator drives a regulated pure pursuit on a short look-ahead, slowed to walking pace,
/// and turns on the spot where the path pivots (as Nav2 composes its rotation shim with Regulated
/// Pure Pursuit). Everywhere else the local planner (PSO, DWA, ...) drives.

#include "chairnav/footprint.hpp"
#include "chairnav/geometry.hpp"
#include "chairnav/kinematics.hpp"
#include "chairnav/world.hpp"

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

/// The tracker's look-ahead against the perceived obstacles (the bumper's world). A pure pursuit
/// cuts the corners its path swings wide for; in a passage the path clears by a few centimetres,
/// the cut ends against the bumper, and every later command of the tracker asks for the same
/// contact (doors-200/042: held 0.1 mm from a sensed cell, 2 cm off the path, until the run
/// ended stuck).
struct TrackGuard {
  /// Keep the footprint this clear [m]: the search's escape_margin, the least berth any refined
  /// path keeps on its raster, which blocks at least what the perceived world does, so that the
  /// path itself always passes the guard.
  double margin{0.005};
  double horizon{0.6};  ///< the command is held this long ahead, checked every control period [s]
  double turn_range{0.6};  ///< other turn rates tried, up to this far from the command's [rad/s]
  double turn_step{0.05};  ///< in steps of this [rad/s]
  /// Throws InvalidArgument naming the field (a horizon above 10 s or more than 1000 steps of
  /// turn_range are refused too: the work per call stays bounded).
  void validate() const;
};

/// `command` (of the tracker, after the chair's limits) if, held for guard.horizon, it keeps the
/// footprint at `pose` guard.margin clear of `perceived` (or no closer than it is now, where it
/// is closer already); else the nearest turn rate that does (nearest first, either side, at the
/// command's speed and then at half of it, each within the acceleration window around `last`);
/// else `command` itself, the bumper having the last word. A turn on the spot (v <= 0) passes
/// unchanged: the navigator checks that sweep itself. `changed`, if given, tells whether the
/// command was replaced. `dt` [s] is the control period, `integration` the chair's. Throws
/// InvalidArgument for bad guard fields or a non-positive dt.
Command keep_clear(const World& perceived, const Footprint& footprint, const Unicycle& unicycle,
                   const Pose2& pose, const Command& command, const Command& last, double dt,
                   Integration integration, const TrackGuard& guard = {}, bool* changed = nullptr);

}  // namespace chairnav
