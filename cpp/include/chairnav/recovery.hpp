#pragma once
/// When the chair stops making progress: a progress checker, and recovery behaviours tried in
/// turn, as Nav2's behaviour tree does (progress checker, then spin / back up / wait): re-plan,
/// pivot on the spot where the footprint has room, reverse slowly along the recent trajectory
/// (the whole outline checked, the rear included), wait for something that may move. A run with
/// no progress for progress_timeout ends `stuck`, with a reason.

#include <limits>
#include <string>
#include <vector>

#include "chairnav/footprint.hpp"
#include "chairnav/geometry.hpp"
#include "chairnav/kinematics.hpp"
#include "chairnav/world.hpp"

namespace chairnav {

/// A recovery behaviour, as recorded per control step.
enum class RecoveryKind {
  None = 0,     ///< normal driving
  Replan = 1,   ///< D* Lite re-plans from the current pose (one step)
  Pivot = 2,    ///< turn on the spot toward the way-point, where the outline has room
  Reverse = 3,  ///< back up slowly along the recent trajectory (straight back without one)
  Wait = 4,     ///< stand still: an obstacle may move away
};

/// "none", "replan", "pivot", "reverse", "wait".
const char* to_string(RecoveryKind kind);

/// Parameters of the progress checker and the recoveries (fields of NavigatorParams).
struct RecoveryParams {
  bool enabled{true};  ///< try recoveries before giving up
  /// Progress is shortening the way left to the goal (along the plan) by this much below its
  /// best so far [m]: backing up and returning, or circling, is not progress.
  double progress_distance{0.25};
  double progress_timeout{30.0};  ///< no progress for this long: the run ends stuck [s]
  double after{5.0};              ///< no progress for this long starts the next recovery [s]
  bool allow_reverse{true};       ///< reversing is one of the recoveries
  double reverse_speed{0.2};      ///< [m/s], at most 0.2 (a passenger is aboard)
  double reverse_distance{1.0};   ///< the most one reverse recovery backs up [m]
  double pivot_speed{0.6};        ///< turn rate of a pivot [rad/s]
  double wait{2.0};               ///< how long a wait recovery stands still [s]

  /// Throws InvalidArgument naming a bad field (NaN or non-positive limits, reverse_speed > 0.2).
  void validate() const;
};

/// The progress checker and the active recovery behaviour.
class Recovery {
 public:
  /// Throws InvalidArgument naming a bad field (RecoveryParams::validate).
  Recovery(const RecoveryParams& params, const Footprint& footprint, double dt);

  /// The way left to the goal along the plan is `remaining` [m] at time `t` [s].
  void observe(double remaining, double t);
  /// A new plan: its way left becomes the best so far, without counting as progress.
  void rebase(double remaining) { best_ = remaining; }
  /// The navigator is searching at `t` [s] (a footprint search in slices): the next recovery is
  /// due `after` from the search's end at the earliest, not counting the time spent searching.
  /// progress_timeout still counts it.
  void hold(double t) { last_end_ = std::max(last_end_, t); }
  /// No progress for progress_timeout.
  bool stuck(double t) const;
  /// Seconds since the last progress [s].
  double stalled(double t) const { return t - progress_time_; }
  /// A recovery is due (enabled, none active, no progress for `after` since the last progress or
  /// the last recovery).
  bool due(double t) const;
  /// Starts the next recovery of the cycle and returns it (Replan is done by the caller at once).
  RecoveryKind start(double t);
  /// The same, the chair's axle at `at` [m]: cycles (their re-plans) that start while the chair
  /// has not been farther than kLoopLeave from where an earlier one started count as returns;
  /// kLoopReturns of them make looping() true (one return still gets through often: the
  /// cycle's pivot and reverse change the approach). Returns are counted wherever in that
  /// circle a cycle starts: a cycle begun 0.6 m from the last, after a reverse and a new path
  /// that counted as progress, is no way out either.
  RecoveryKind start(double t, const Vec2& at);
  /// Starts a reverse at once, outside the cycle (the chair is pinned where it stands); false,
  /// and nothing started, when recoveries or reversing are off. Counted as any reverse.
  bool start_reverse(double t);
  /// Where the chair is now [m] (each control step): leaving the spot of the last cycle by more
  /// than kLoopLeave forgets it.
  void moved_to(const Vec2& at);
  /// The recoveries brought the chair back where they began: every rebase of the way left (a
  /// re-plan while backing up) made the return look like progress, so the progress checker
  /// alone would never end the run. The navigator ends it stuck.
  bool looping() const { return loops_ >= kLoopReturns; }
  /// Where the looping cycles began [m].
  const Vec2& loop_spot() const { return spot_; }
  static constexpr double kLoopLeave = 1.5;  ///< [m] more than a reverse recovery backs up
  static constexpr int kLoopReturns = 2;
  /// The active behaviour (None when the planner drives).
  RecoveryKind active() const { return active_; }
  /// This step's command of the active behaviour, checked against the `perceived` obstacles; when
  /// the behaviour is over (done, or blocked) it ends and returns false. `past`: the positions
  /// driven so far [m], oldest first (what a reverse backs along).
  bool command(const Pose2& pose, const Vec2& waypoint, const std::vector<Vec2>& past,
               const World& perceived, double t, Command& out);
  /// Ends the active behaviour (e.g. on a re-plan).
  void end(double t);

  int count() const { return count_; }                    ///< recoveries started
  int reversals() const { return reversals_; }            ///< reverse recoveries that moved
  double reversed_distance() const { return reversed_; }  ///< [m] backed up in all
  /// What was tried, for a `stuck` reason: e.g. "2 re-plans, 2 pivots, 1 reverse, 1 wait".
  std::string summary() const;

 private:
  bool free_after(const Pose2& pose, const Command& cmd, const World& perceived) const;

  RecoveryParams params_;
  Footprint footprint_;
  double dt_;
  double best_{std::numeric_limits<double>::infinity()};
  double progress_time_{0.0};
  double last_end_{0.0};
  RecoveryKind active_{RecoveryKind::None};
  int cycle_{0};
  double started_{0.0};
  double turned_{0.0};     // pivot: how far it has turned [rad]
  double pivot_dir_{0.0};  // pivot: +1 / -1
  Vec2 reverse_target_{0.0, 0.0};
  double backed_{0.0};  // this reverse: how far [m]
  int count_{0};
  int tried_[5]{0, 0, 0, 0, 0};
  int reversals_{0};
  double reversed_{0.0};
  bool have_spot_{false};
  Vec2 spot_{0.0, 0.0};
  int loops_{0};
};

}  // namespace chairnav
