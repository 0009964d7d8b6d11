#pragma once
/// The local planner interface: every control step, a command (v, w) that drives the chair from
/// its pose toward the next way-point, seeing only the perceived obstacles.

#include <string>

#include "chairnav/geometry.hpp"
#include "chairnav/kinematics.hpp"
#include "chairnav/world.hpp"

namespace chairnav {

/// What a local planner knows of the chair at a control step.
struct PlannerState {
  Pose2 pose;            ///< current pose [m, rad]
  Command last_command;  ///< command applied during the previous step (acceleration limits, warm start)
};

/// Diagnostics of the last compute(). Fields a planner does not use stay at their defaults.
struct PlannerDiagnostics {
  double fitness{0.0};         ///< best objective value found (PSO: Eq. (10))
  double distance_term{0.0};   ///< PSO: alpha1 * d_f
  double heading_term{0.0};    ///< PSO: alpha2 * |dtheta_f|
  double clearance_term{0.0};  ///< PSO: alpha3 / rho
  double clearance{0.0};       ///< predicted clearance of the chosen command [m]
  int iterations{0};           ///< optimiser iterations run
  int evaluations{0};          ///< objective evaluations
  bool feasible{true};         ///< false when every candidate was predicted to collide (the
                               ///< returned command is then a stop)
};

/// A local motion planner (PSO, potential field, DWA). Implementations hold their own parameters,
/// including the control period dt [s] and the chair's UnicycleLimits.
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
  /// Short name: "pso", "potential-field", "dwa".
  virtual std::string name() const = 0;

 protected:
  PlannerDiagnostics diagnostics_;
};

}  // namespace chairnav
