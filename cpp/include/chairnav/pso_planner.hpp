#pragma once
/// The paper's motion planner (Section 3): every control step a particle swarm searches the
/// command (v, w) whose predicted pose minimises the fitness of Eq. (10).
///
/// Fitness, Eq. (10):  f = alpha1 d_f + alpha2 |dtheta_f| + alpha3 / rho, with
///  - the predicted pose by Eq. (8) (Euler, one period dt) or, as an option, over a horizon of
///    several periods with the command held constant;
///  - d_f = (x' - x_w)^2 + (y' - y_w)^2 [m^2] and dtheta_f = theta' - theta = w T [rad], Eq. (9),
///    T the prediction time (dt for the paper);
///  - rho [m]: the paper writes "distance from the current position of the wheelchair to the
///    nearest obstacle", which would be the same for every particle and so could not steer; we
///    use the clearance of the chair's footprint at the *predicted* pose against the perceived
///    obstacles: the exact footprint-to-obstacle distance, by FCL through ClearanceQuery by
///    default (ClearanceBackend::Fcl), or optionally in closed form (ClearanceBackend::Analytic,
///    checked against FCL to 1e-6 m in the tests; faster at 1000 obstacles, see
///    benchmarks/bench_control_step.py). A predicted collision (rho <= safety_margin) has
///    infinite fitness.
///
/// Per control step: the obstacles the chair can reach within the horizon plus the influence
/// distance are gathered once; each fitness call then evaluates the cheap terms first and skips
/// the clearance and arc checks when the particle cannot beat its personal best anyway (exact:
/// the swarm's run is unchanged, see ObjectiveRef). When the influence distance is large (the
/// paper's unsaturated alpha3 / rho against every obstacle), the fitness scans only the obstacles
/// that can be the nearest one at some predicted pose: no footprint point moves farther than
/// the reach R (from the command windows and the horizon) within a step, so an obstacle farther
/// than d0 + 2 R from the footprint now, d0 the nearest one's distance, is never the nearest
/// (triangle inequality). Exact: every clearance is the same number as against all obstacles.
///
/// Note on the paper's exact formula: with Eq. (8) over one period the predicted position does
/// not depend on w at all, so d_f cannot turn the chair toward a way-point and |dtheta_f| always
/// prefers w = 0; only the clearance of a non-circular footprint depends on the heading. The
/// paper preset reproduces that faithfully. The default adds, each as its own parameter: a
/// prediction horizon (so the turn rate moves the predicted position), the exact arc, a bearing
/// term toward the way-point, a saturated clearance term, a continuous collision check along the
/// arc, a warm start, a braking candidate and comfort limits. See PsoParams.

#include <cstdint>
#include <limits>
#include <string>

#include "chairnav/footprint.hpp"
#include "chairnav/kinematics.hpp"
#include "chairnav/local_planner.hpp"
#include "chairnav/pso.hpp"

namespace chairnav {

/// Parameters of PsoPlanner. The defaults are the improved planner (our choices where the paper
/// is open, and the options beyond it switched on); `PsoParams::paper()` is the paper's planner
/// exactly, with the same weights. Units: the three terms of Eq. (10) have different units
/// (m^2, rad, 1/m), so the weights carry the inverse units and scale them to comparable sizes:
/// at the defaults, 0.5 m^2 of d_f ~ 1 rad of bearing error ~ 4 rad of heading change ~ the
/// clearance term 0.1 m from an obstacle. The defaults were chosen on closed-loop runs (gap in a
/// wall, L-shaped corridor of small boxes, slalom, free tour, narrow corridor): the chair reaches
/// way-points with an acceptance radius of 0.3 m, ramps w by at most comfort_max_dw per step and
/// keeps the safety margin. A larger alpha3 keeps it farther from obstacles but holds it back from
/// way-points next to them (near a way-point d_f's pull, 2 alpha1 D, is weak).
struct PsoParams : PlannerParamsBase {
  PsoParams() = default;
  /// The most fitness evaluations (particles x iterations) one control step may take: 100x the
  /// default, already seconds per step.
  static constexpr long long kMaxEvaluationsPerStep = 300000;
  static constexpr int kMaxHorizonSteps = 1000;  ///< the longest prediction horizon [periods]

  /// The swarm, Eqs. (4)-(7): N = 100 particles (the paper's), at most 30 iterations (particles x
  /// iterations fitness calls per step), the constriction update (Clerc & Kennedy 2002), which
  /// converges; the paper's rule (no inertia) is PsoVariant::Paper. Its seed is the planner's
  /// random stream; reset() restarts it. The swarm stops early once its best has not improved
  /// for 5 iterations (paper(): never, all 30 run): on all 400 worlds of mixed-400 that gave 333
  /// arrivals against 332 with all 30 iterations, at 0.72 against 1.04 ms per control step
  /// (median); a patience of 3 gave 327 (`chairnav bench mixed-400 --param
  /// pso.early_stop_patience=0,3,5 --max-time 120`).
  PsoOptions swarm{default_swarm()};

  // --- the fitness, Eq. (10) ------------------------------------------------------------------
  /// alpha1, weight of d_f [1/m^2]. The paper gives no values for alpha1..alpha3; ours make d_f of
  /// the order of the other terms for way-points a few metres away.
  double alpha1{2.0};
  double alpha2{0.25};  ///< alpha2, weight of |dtheta_f| [1/rad]: smoothness (less turning)
  double alpha3{0.1};   ///< alpha3, weight of 1/rho [m]: safety

  // --- options beyond the paper (paper() turns every one off) -------------------------------
  /// Prediction horizon in control periods, the command held constant (paper: 1, i.e. Eq. (8)).
  /// With one period the turn rate barely moves the predicted position (see the file comment);
  /// 15 periods (1.5 s, 1.2 m at v_max) did best in the closed-loop runs (10: stuck at obstacles
  /// a longer look-ahead steers around; 20: slower).
  int horizon_steps{15};
  /// Integration of the prediction: the paper's Euler step, Eq. (8), applied horizon_steps times,
  /// or the exact arc of constant (v, w) (what Unicycle::step does by default).
  Integration integration{Integration::ExactArc};
  /// Check collisions continuously along the predicted motion (conservative advancement, see
  /// LocalClearance::check_arc), not only at its end (paper: the end pose only). The check follows
  /// the exact arc of the held command, also when the prediction integrates with Euler; every
  /// checked pose keeps the safety margin, the pose after one period (where the chair will be)
  /// always among them, and between them the clearance stays above half of it (that slack halves
  /// the work along obstacles); an arc skimming an obstacle for the whole horizon within a few
  /// centimetres of the margin counts as colliding (query budget).
  bool check_arc{true};
  /// Influence distance d_i [m]: with a finite value the clearance term is saturated,
  /// alpha3 (1/rho - 1/d_i) for rho < d_i and 0 beyond, so far obstacles cost nothing and only
  /// obstacles within reach + d_i are gathered. Infinity: the paper's alpha3 / rho against every
  /// obstacle of the world.
  double influence_distance{1.0};
  /// Weight of the bearing error [1/rad] (not in the paper; 0 turns it off): |angle from the
  /// chair's position to the way-point - predicted heading|. Without it a way-point beside or
  /// behind the chair is never turned to: standing still minimises Eq. (10) there.
  double bearing_weight{1.0};
  /// Warm start: one particle starts at the last command (the swarm's previous answer).
  bool warm_start{true};
  /// One particle starts at the strongest braking command of the window (v as low as allowed,
  /// w as near 0 as allowed): a collision-free candidate whenever the current pose is free.
  bool brake_candidate{true};
  /// Comfort limits per control step [m/s] and [rad/s] (infinity = off): |v - v_last| and
  /// |w - w_last|, on top of the acceleration limits. When no command inside them is safe, the
  /// planner brakes with the acceleration limits alone.
  /// [m/s] per step: 0.05 is 0.5 m/s^2 at dt = 0.1 s, the longitudinal comfort cap. Without it
  /// the swarm changes v every step (tangential jerk RMS ~5 m/s^3 on the paper's rooms; with it
  /// ~1 m/s^3, and the paths get shorter, not longer: benchmarks/bench_comfort.py).
  double comfort_max_dv{0.05};
  double comfort_max_dw{0.3};  ///< [rad/s] per step (3 rad/s^2 at dt = 0.1 s)
  /// Longitudinal jerk limit [m/s^3] (infinity = off): the next step's acceleration stays within
  /// comfort_max_jerk * dt of the last one (PlannerState::last_acceleration), inside the comfort
  /// window, and the acceleration tapers before v_max and 0 so that it can reach 0 at the same
  /// jerk. When nothing there is safe, or nothing within the lateral cap, the swarm searches the
  /// comfort window without it (diagnostics().jerk_relaxed), then the planner brakes with the
  /// acceleration limits alone. Without it the swarm steps its acceleration between -0.5 and
  /// +0.5 m/s^2 from one period to the next, and that tangential jerk was most of PSO's
  /// discomfort on the paper's rooms (paper-case1: 32 of 58 s). mixed-400, PSO: 1 m/s^3 gave 393
  /// of 400 arrivals, 2 gave 398, 3 gave 394 (`chairnav bench mixed-400 --planners pso --param
  /// pso.comfort_max_jerk=1,2,3 --max-time 120`); on paper-case1 1 gave a discomfort of 33 s,
  /// 2 gave 39 (DWA: 44).
  double comfort_max_jerk{2.0};
  /// The jerk limit holds only where the chair's clearance exceeds this [m] (0: wherever it is
  /// not touching). Near obstacles a larger value leaves the chair the whole comfort window;
  /// 0.3 and 0.5 m made paper-fig1's discomfort 62 s against 36 (at 1 m/s^3).
  double jerk_clearance{0.0};
  /// Lateral comfort cap |v w| [m/s^2] (infinity = off): a command above it is penalised by
  /// kLateralPenalty per m/s^2 of excess, so the swarm turns tightly only when slow. A penalty,
  /// not a hard limit: when every command exceeds it (turning fast already), the least does.
  double max_lateral_acceleration{0.5};
  static constexpr double kLateralPenalty = 100.0;  ///< [1 / (m/s^2)]
  /// Comfort turn rate |w| [rad/s] (infinity = off): a command turning faster is penalised by
  /// turn_rate_weight per rad/s of excess, so that the chair turns in wide arcs where it can and
  /// faster only where nothing slower is safe (a penalty, as the lateral cap). The passenger
  /// feels the yaw rate even at walking pace, where v w is small. With it the w band of the
  /// paper's rooms went from 1.00 / 1.10 rad/s to 0.80 / 0.80 (paper-case1 / paper-fig1; at
  /// 1 m/s^3 of jerk), with no change in arrivals on mixed-400 (392 of 400 with and without).
  double comfort_turn_rate{0.4};
  /// The penalty per rad/s above comfort_turn_rate [1/(rad/s)]. It must outweigh what turning
  /// faster at full speed gains on d_f over slowing down on the same arc: at 3 the swarm turned
  /// at 0.62-0.67 rad/s at 0.8 m/s (bands 1.07 and 1.02 rad/s on paper-case2 and paper-fig1),
  /// at 10 it slows and turns at 0.4.
  double turn_rate_weight{10.0};
  /// Turn on the spot first, as Nav2's rotation shim and pure pursuit's rotate-to-heading do:
  /// at rest (last v at most kAtRest), with the way-point more than rotate_first off the
  /// heading, the planner turns toward it on the spot at up to comfort_turn_rate (w_max when
  /// that is off), slowing to stop there, while that turn is predicted free over the horizon,
  /// until it is within rotate_done; then the swarm drives. The swarm itself never turns on the
  /// spot: Eq. (10) rewards moving toward the way-point, so facing away from its path at the
  /// start of paper-case2 it arced toward the U's arm and into the cup. Infinity: off. On fine
  /// grids the navigator's refined path makes such turns itself (a pivot): mixed-400 gave 392
  /// arrivals at 1.0, 1.2 and off alike (at 1 m/s^3, before tight_slow_ahead); 1.0 turned the tb3
  /// sandbox's robot on the spot at its start (1.05 rad off) and that run then needed recoveries
  /// (37 s against 11 s at 1.2).
  double rotate_first{1.2};                ///< [rad]
  double rotate_done{0.3};                 ///< [rad]
  static constexpr double kAtRest = 0.05;  ///< [m/s]
  /// The speed plan: a berth that grows with speed [s]. A command of speed v counts as
  /// colliding when its predicted clearance is at most safety_margin + speed_margin * v (the
  /// chair already closer: no closer than now), so the swarm keeps wider of obstacles at speed
  /// (0.10 m at 0.8 m/s) and comes within safety_margin only at walking pace, slowing where a
  /// passage is narrow. One default for the paper's open rooms and the apartment's 0.9 m doors,
  /// in place of the 15 cm margin and alpha3 0.3 the paper scenarios' files used to set:
  /// mixed-400, PSO: 0 gave 391 of 400 arrivals, 0.0625 392, 0.125 392; on the paper scenarios
  /// 0.125 made paper-case1's path longer than the potential field's and its discomfort 106
  /// against 58 (benchmarks in the README). 0: the fixed safety_margin (paper()).
  double speed_margin{0.0625};
  /// Command-change penalty (0 = off): change_weight_v (v - v_last)^2 + change_weight_w
  /// (w - w_last)^2 is added to the fitness, so that among commands of nearly equal Eq. (10)
  /// the swarm keeps the one closest to what the chair is doing, not a new one every step.
  /// change_weight_v in [1 / (m/s)^2], change_weight_w in [1 / (rad/s)^2].
  double change_weight_v{0.0};
  double change_weight_w{0.0};

  /// The paper's planner exactly: Eq. (4) without inertia (c1 = c2 = 1), Eq. (8) one Euler
  /// period, Eq. (10) with alpha3 / rho against every obstacle, no option beyond the paper;
  /// 100 particles, 30 iterations, dt 0.1 s, the default weights.
  static PsoParams paper();
  /// The default swarm: PsoOptions' defaults with early_stop_patience 5.
  static PsoOptions default_swarm();
  /// Throws InvalidArgument naming the first bad field.
  void validate() const;
};

/// One candidate command scored by Eq. (10) (and the options).
struct PsoCandidate {
  double fitness{std::numeric_limits<double>::infinity()};  ///< Eq. (10) + bearing term
  double distance_term{0.0};                                ///< alpha1 d_f
  double heading_term{0.0};                                 ///< alpha2 |dtheta_f|
  double clearance_term{0.0};  ///< alpha3 / rho (or its saturated form)
  double bearing_term{0.0};    ///< bearing_weight |bearing error|
  double change_term{0.0};     ///< the command-change penalty
  double clearance{std::numeric_limits<double>::infinity()};  ///< rho at the predicted pose [m]
  bool collision{false};  ///< predicted collision (end pose or along the arc)
  Pose2 predicted;        ///< predicted pose after the horizon
};

/// The paper's PSO motion planner (Section 3, Eqs. (4)-(10)). Allocates nothing per compute()
/// after construction (unless more obstacles are gathered than ever before).
class PsoPlanner : public LocalPlanner {
 public:
  /// Throws InvalidArgument for bad parameters.
  explicit PsoPlanner(const PsoParams& params = {},
                      const Footprint& footprint = Footprint::rectangle());

  /// One control step: gathers the obstacles the chair can reach within the horizon (plus the
  /// influence distance), runs the swarm over the command window, and returns the best command;
  /// a braking command (diagnostics().feasible == false) when every candidate collides.
  Command compute(const PlannerState& state, const Vec2& waypoint, const World& world) override;
  /// Restarts the random stream from the seed.
  void reset() override;
  static constexpr const char* kName = "pso";  ///< registry name
  using Params = PsoParams;
  std::string name() const override { return kName; }
  const PlannerParamsBase& base_params() const override { return params_; }

  const PsoParams& params() const { return params_; }
  const Footprint& footprint() const { return clearance_.footprint(); }

  /// Sets up a step without optimising: the command window and the gathered obstacles, as
  /// compute() does first. Then evaluate() scores any command (e.g. for a grid-search reference).
  void prepare(const PlannerState& state, const Vec2& waypoint, const World& world);
  /// The command window of the last prepare() / compute(): the comfort window narrowed by the
  /// jerk limit, where the swarm searches first.
  const CommandWindow& window() const { return window_; }
  /// The comfort window of the last prepare() / compute() without the jerk limit, which the
  /// swarm searches when nothing in window() is safe or within the lateral cap.
  const CommandWindow& comfort_window() const { return comfort_; }
  /// Eq. (10) for `command` at the state of the last prepare() / compute(). The obstacles are
  /// those that matter to the commands of the step's acceleration window (which holds the comfort
  /// window and every command compute() returns); score commands inside it. Throws
  /// InvalidArgument for a NaN or infinite command.
  PsoCandidate evaluate(const Command& command) const;

 private:
  double prediction_time() const { return params_.dt * params_.horizon_steps; }
  // The rotation at rest (PsoParams::rotate_first) into `out`, its fitness into `fitness`,
  // when it applies and is free.
  bool rotate_first(const PlannerState& state, Command& out, double& fitness);
  // The swarm over `window`, seeded with the braking and warm-start candidates.
  const PsoResult& search(const CommandWindow& window, const Command& last);
  // evaluate(), exact when the fitness is <= bound; above it may stop at a lower bound > bound.
  PsoCandidate evaluate_below(const Command& command, double bound) const;
  // Eq. (8) over the horizon for a finite command.
  Pose2 predict(double v, double w) const;
  // rho at `pose`: the pruned set when the step has one.
  double clearance_at(const Pose2& pose, double cap) const;
  // Clearance queries one arc check may spend: an arc skimming an obstacle for the whole horizon
  // within ~(v + R w) T / budget of the margin counts as colliding (a few centimetres).
  static constexpr int kArcQueryBudget = 64;

  PsoParams params_;
  Unicycle unicycle_;
  LocalClearance clearance_;  // every obstacle near the chair (the arc check's)
  // The obstacles that can be the nearest one at a predicted pose (see the file comment), used
  // for rho when the step is `pruned_`.
  LocalClearance near_;
  bool pruned_{false};
  ParticleSwarm swarm_;
  // Context of the current step.
  Pose2 pose_;
  Vec2 waypoint_{0.0, 0.0};
  double bearing_{0.0};  // from the chair's position to the way-point [rad]
  Command last_;         // the command the chair is executing
  bool has_bearing_{false};
  double start_clearance_{0.0};
  double cos0_{1.0}, sin0_{0.0};  // of pose_.theta: the first prediction step's, once per step
  CommandWindow window_;          // the step's commands: the comfort window at the jerk limit
  CommandWindow comfort_;         // the comfort window alone
  bool rotating_{false};          // the last step turned on the spot (rotate_first)
};

}  // namespace chairnav
