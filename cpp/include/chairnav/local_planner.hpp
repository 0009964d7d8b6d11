#pragma once
/// The local planner interface: every control step, a command (v, w) that drives the chair from
/// its pose toward the next way-point, seeing only the perceived obstacles. Also the clearance
/// helper the planners share.

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "chairnav/footprint.hpp"
#include "chairnav/geometry.hpp"
#include "chairnav/kinematics.hpp"
#include "chairnav/planner_params.hpp"
#include "chairnav/world.hpp"

namespace chairnav {

/// What a local planner knows of the chair at a control step.
struct PlannerState {
  Pose2 pose;  ///< current pose [m, rad]
  Command
      last_command;  ///< command applied during the previous step (acceleration limits, warm start)
  /// Longitudinal acceleration of the previous step [m/s^2]: (last_command.v - the v before it)
  /// / dt. A jerk limit keeps the next one near it; 0 (the default) is steady driving.
  double last_acceleration{0.0};
};

/// Diagnostics of the last compute(). Fields a planner does not use stay at their defaults.
struct PlannerDiagnostics {
  double fitness{0.0};         ///< best objective value found (PSO: Eq. (10), lower is better;
                               ///< DWA: its score, higher is better; potential field: |F|)
  double distance_term{0.0};   ///< PSO: alpha1 * d_f
  double heading_term{0.0};    ///< PSO: alpha2 * |dtheta_f|; DWA: weighted heading score
  double clearance_term{0.0};  ///< PSO: alpha3 / rho; DWA: weighted clearance score
  double clearance{0.0};       ///< predicted clearance of the chosen command [m] (+inf when no
                               ///< obstacle is within the planner's range)
  int iterations{0};           ///< optimiser iterations run
  int evaluations{0};          ///< objective evaluations
  /// false when every candidate was predicted to collide: PSO and DWA then return the hardest
  /// stop the window allows, pure pursuit the window's command closest to its braking one (the
  /// potential field predicts nothing and always reports true)
  bool feasible{true};
  double bearing_term{0.0};   ///< PSO option beyond the paper: bearing_weight * |bearing error|
  double velocity_term{0.0};  ///< DWA: weighted velocity score
  double change_term{0.0};    ///< PSO option: the command-change penalty
  int gathered{0};            ///< obstacles gathered near the chair for this step
  /// PSO: the jerk limit gave way this step (nothing at it was safe, or within the lateral cap),
  /// so the command came from the whole comfort window.
  bool jerk_relaxed{false};
  /// PSO: this step turns on the spot toward the way-point (PsoParams::rotate_first), no swarm.
  bool rotating{false};
};

/// A local motion planner (PSO, potential field, DWA, Regulated Pure Pursuit). Implementations hold
/// their own parameters, including the control period dt [s] and the chair's UnicycleLimits.
class LocalPlanner {
 public:
  virtual ~LocalPlanner() = default;
  /// The command for the next control period: v in [0, v_max], |w| <= w_max (and within the
  /// acceleration window when limits are set). `world` holds the perceived obstacles only.
  virtual Command compute(const PlannerState& state, const Vec2& waypoint, const World& world) = 0;
  /// Diagnostics of the last compute().
  const PlannerDiagnostics& diagnostics() const { return diagnostics_; }
  /// Forgets any warm-start state (a new run, or a re-plan).
  virtual void reset() {}
  /// The registry name ("pso", "potential-field", "dwa", "pure-pursuit"; see planner_registry.hpp).
  virtual std::string name() const = 0;
  /// The parameters shared by every planner (dt, limits, safety margin, clearance backend).
  virtual const PlannerParamsBase& base_params() const = 0;
  /// How far along the way-points this planner's target should lie [m] when the navigator
  /// leaves that to the planner (NavigatorParams.waypoint_lookahead < 0): a carrot 1.5 m along
  /// for a planner that scores its own commands (PSO, DWA, the potential field), 0 (the
  /// way-point itself) for one that looks ahead by itself (pure pursuit).
  virtual double preferred_lookahead() const { return 1.5; }
  /// Control period the planner plans for [s]; the navigator steps with the same.
  double dt() const { return base_params().dt; }
  /// Limits the planner's commands keep; the navigator's may not be tighter.
  const UnicycleLimits& limits() const { return base_params().limits; }
  /// Keeps `owner` alive until the next hold(): a language binding passes what owns the world of
  /// the last step, which the planner reads after compute() (the FCL backend, evaluate()).
  void hold(std::shared_ptr<const void> owner) { held_ = std::move(owner); }

 protected:
  PlannerDiagnostics diagnostics_;

 private:
  std::shared_ptr<const void> held_;
};

/// The commands a planner may return at one step: the velocity limits, Eqs. (3), (6)-(7) (v never
/// negative), intersected with the acceleration window around the last command (|dv| <= a_max dt,
/// |dw| <= alpha_max dt) and optional per-step comfort limits. Never empty.
struct CommandWindow {
  double v_min{0.0};  ///< [m/s]
  double v_max{0.0};  ///< [m/s]
  double w_min{0.0};  ///< [rad/s]
  double w_max{0.0};  ///< [rad/s]

  /// The window for `limits` around `last` (clamped into the velocity limits first) over a period
  /// `dt` [s], further narrowed by the comfort limits |dv| <= max_dv [m/s], |dw| <= max_dw
  /// [rad/s] per step (infinity = off).
  static CommandWindow around(const UnicycleLimits& limits, const Command& last, double dt,
                              double max_dv = std::numeric_limits<double>::infinity(),
                              double max_dw = std::numeric_limits<double>::infinity());
  /// `c` clamped into the window.
  Command clamp(const Command& c) const;
  /// True when `c` lies in the window, up to `tolerance`.
  bool contains(const Command& c, double tolerance = 1e-12) const;
};

/// Result of a continuous collision check along an arc of constant (v, w).
struct ArcCheck {
  bool collision{false};  ///< the footprint comes within the margin of an obstacle
  double time{0.0};       ///< first time of contact [s] (the arc's duration when free)
  int queries{0};         ///< clearance queries spent
  /// Smallest clearance seen at the poses the check visited [m] (the start included); +inf when
  /// none was below the query caps (see check_arc's `track_cap`).
  double min_clearance{std::numeric_limits<double>::infinity()};
};

class ClearanceSource;

/// Options of LocalClearance::check_arc.
struct ArcCheckOptions {
  double margin{0.0};  ///< clearance that counts as contact [m]
  /// The clearance at the start when known (NaN: computed) [m].
  double start_clearance{std::numeric_limits<double>::quiet_NaN()};
  /// The part of the arc after this time is known free (e.g. from the end pose's clearance) [s].
  double free_after{std::numeric_limits<double>::infinity()};
  int max_queries{64};  ///< query budget; an arc needing more counts as colliding
  /// Queries are capped at what the rest of the sweep can reach, but at least at this [m], so
  /// that ArcCheck::min_clearance reports clearances up to it.
  double track_cap{0.0};
  /// false: stop at the first contact found (ArcCheck::time is then a contact, not necessarily
  /// the first).
  bool first_contact{true};
  /// A time to probe before the others (e.g. where a similar arc hit) [s], NaN: none; it changes
  /// the work, not the answer (up to the contact tolerance and, with slack, the slack band).
  double probe_first{std::numeric_limits<double>::quiet_NaN()};
  /// The clearance may dip up to this much below the margin between the checked poses (which all
  /// keep the margin) [m]; 0 is exact, a little slack saves many steps along obstacles.
  double slack{0.0};
};

/// Clearance of one footprint against the obstacles near the chair, for the many poses a planner
/// tries within one control step. `gather()` selects once per step the obstacles whose bounding
/// box overlaps the region the chair can reach (a linear bounding-box scan, sorted by distance to
/// the chair so that queries can stop at the first obstacle that provably cannot be nearer);
/// the queries then run exact distances against those only. With the Analytic backend nothing is
/// allocated after the gathered set has reached its largest size.
class LocalClearance {
 public:
  explicit LocalClearance(const Footprint& footprint,
                          ClearanceBackend backend = ClearanceBackend::Fcl);
  ~LocalClearance();
  LocalClearance(LocalClearance&&) noexcept;
  LocalClearance& operator=(LocalClearance&&) noexcept;
  LocalClearance(const LocalClearance&) = delete;
  LocalClearance& operator=(const LocalClearance&) = delete;

  const Footprint& footprint() const { return footprint_; }
  ClearanceBackend backend() const { return backend_; }

  /// Selects every obstacle of `world` (known or not: the planner's world is the perceived one)
  /// whose bounding box overlaps `region` [m]; `anchor` [m] (the chair's position) orders them.
  /// An infinite region takes every obstacle. The world must outlive the following queries.
  void gather(const World& world, const Aabb2& region, const Vec2& anchor);
  /// Of the obstacles whose bounding box overlaps `region` (centred on `pose`'s position), selects
  /// at least those that can be the nearest one to the footprint at any pose none of whose
  /// footprint points lies farther than `reach` [m] from where it is at `pose`: those within
  /// d0 + 2 reach of the footprint at `pose`, d0 the nearest one's distance (triangle
  /// inequality). For every such pose clearance() then returns what it would after gather().
  void gather_near(const World& world, const Aabb2& region, const Pose2& pose, double reach);
  /// Keeps `owner` alive until the next hold(): what owns the world of the last gather().
  void hold(std::shared_ptr<const void> owner) { held_ = std::move(owner); }
  /// Number of obstacles gathered.
  std::size_t gathered() const;
  /// World index of the k-th gathered obstacle (nearest first).
  int obstacle_index(std::size_t k) const;

  /// Distance [m] from the footprint at `pose` to the nearest gathered obstacle; <= 0 on contact
  /// (minus the penetration depth); +infinity when none is nearer than `cap` [m].
  double clearance(const Pose2& pose, double cap = std::numeric_limits<double>::infinity()) const;
  /// Exact distance and nearest points from the footprint at `pose` to the k-th gathered obstacle.
  DistanceResult distance_to(std::size_t k, const Pose2& pose) const;

  /// Continuous collision check of the footprint moving from `start` along the exact arc of
  /// constant (v, w) [m/s, rad/s] for `duration` [s], by conservative advancement (after up to
  /// seven probes along the arc, which catch most collisions in a query or two): with clearance
  /// d at time t, no footprint point moves faster than sweep_rate(v, w), so nothing can be hit
  /// before t + (d - margin) / sweep_rate(v, w). Exact up to 1 mm (where the advancement creeps
  /// toward a contact; the start and the probes are exact: clearance <= margin); an arc that
  /// needs more than `options.max_queries` steps (it skims an obstacle for its whole length)
  /// counts as a collision. Throws InvalidArgument for a NaN or infinite pose, command or
  /// duration, or a NaN margin.
  ArcCheck check_arc(const Pose2& start, double v, double w, double duration,
                     const ArcCheckOptions& options = {}) const;
  /// Fastest speed of any footprint point for the command (v, w) [m/s]: the rate of the
  /// conservative advancement (|v| + r |w| for a disc, the outer front or back corner's speed
  /// for a rectangle).
  double sweep_rate(double v, double w) const;

 private:
  Footprint footprint_;
  ClearanceBackend backend_;
  std::unique_ptr<ClearanceSource> source_;  // the backend (clearance_source.hpp, internal)
  std::shared_ptr<const void> held_;
};

/// A region [m] around `center` with half-width `radius` [m] (any region when radius is infinite):
/// what LocalClearance::gather takes.
Aabb2 square_region(const Vec2& center, double radius);

}  // namespace chairnav
