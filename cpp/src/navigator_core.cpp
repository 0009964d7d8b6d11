#include "chairnav/navigator_core.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "chairnav/errors.hpp"
#include "chairnav/path_tracker.hpp"
#include "chairnav/planner_registry.hpp"
#include "chairnav/safety_stop.hpp"
#include "planner_support.hpp"

namespace chairnav {

std::string to_string(NavStatus status) {
  switch (status) {
    case NavStatus::Running:
      return "running";
    case NavStatus::Reached:
      return "reached";
    case NavStatus::Collision:
      return "collision";
    case NavStatus::NoPath:
      return "no_path";
    case NavStatus::Timeout:
      return "timeout";
    case NavStatus::Stuck:
      return "stuck";
  }
  return "unknown";
}

namespace {

// The navigator's refine_* fields and goal tolerance, for RefinedPath; `subdivision`: the
// collision raster's (refine_subdivision_for).
RefinementParams refinement_params(const NavigatorParams& np, int subdivision = 1) {
  RefinementParams r;
  r.enabled = np.use_global_planner && np.refine_path;
  r.horizon = np.refine_horizon;
  r.lookahead = np.lookahead;
  r.max_resolution = np.fine_grid_resolution;
  r.goal_tolerance = np.goal_tolerance;
  r.collision_subdivision = subdivision;
  return r;
}

// refine_subdivision, or with 0 the automatic one: collision cells at most 4 % of the
// footprint's width (a disc's diameter), 8 at most. A raster cell loses up to a cell of a gap on
// each side, so the finer it is beside the chair, the narrower the gaps that still pass: the
// 0.7 m chair on 5 cm cells gets 2 (2.5 cm), the 0.33 m field-test robot 4 (1.25 cm). Only
// where the refinement runs (else 1).
int refine_subdivision_for(const NavigatorParams& np, const Footprint& fp, double resolution) {
  if (!refinement_params(np).enabled || resolution > np.fine_grid_resolution) return 1;
  if (np.refine_subdivision > 0) return np.refine_subdivision;
  const double width = fp.shape() == Footprint::Shape::Circle ? 2.0 * fp.radius() : fp.width();
  const double n = std::ceil(resolution / (0.04 * width) - 1e-9);
  return static_cast<int>(std::clamp(n, 1.0, 8.0));
}

}  // namespace

void NavigatorParams::validate() const {
  require_positive(dt, "dt");
  limits.validate();
  require_positive(goal_tolerance, "goal_tolerance");
  require_non_negative(waypoint_radius, "waypoint_radius");
  require_finite(waypoint_lookahead, "waypoint_lookahead");  // negative: the planner's choice
  require_positive(max_time, "max_time");
  // The step count must fit its integer; a billion steps is already days of simulation.
  if (max_time / dt > 1e9) {
    throw InvalidArgument("max_time / dt must be at most 1e9 steps, got " +
                          format_number(max_time / dt));
  }
  // A negative radius selects the automatic one; NaN is a mistake.
  require_finite(inflation_radius, "inflation_radius");
  require_non_negative(inflation_margin, "inflation_margin");
  CostLayer{cost_weight, cost_scaling_factor, cost_radius}.validate();
  recovery_params().validate();
  refinement_params(*this).validate();
  if (refine_subdivision < 0 || refine_subdivision > 16) {
    throw InvalidArgument("refine_subdivision must be in [0, 16], got " +
                          std::to_string(refine_subdivision));
  }
  if (search_budget < 0) {
    throw InvalidArgument("search_budget must be at least 0, got " + std::to_string(search_budget));
  }
  require_non_negative(tight_clearance, "tight_clearance");
  TrackerParams{tight_speed}.validate();
  require_positive(tight_acceleration, "tight_acceleration");
  detail::require_positive_or_inf(tight_turn_acceleration, "tight_turn_acceleration");
  require_non_negative(tight_heading_lead, "tight_heading_lead");
  require_non_negative(tight_slow_ahead, "tight_slow_ahead");
  if (!(refine_divergence > 0.0)) {  // NaN too; infinity is allowed (never)
    throw InvalidArgument("refine_divergence must be positive, got " +
                          format_number(refine_divergence));
  }
  smoother.validate();
}

RecoveryParams NavigatorParams::recovery_params() const {
  RecoveryParams r;
  r.enabled = recovery;
  r.progress_distance = progress_distance;
  r.progress_timeout = progress_timeout;
  r.after = recovery_after;
  r.allow_reverse = allow_reverse_recovery;
  r.reverse_speed = reverse_speed;
  r.reverse_distance = reverse_distance;
  r.wait = recovery_wait;
  return r;
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string point_str(const Vec2& p) {
  return "(" + format_number(p.x()) + ", " + format_number(p.y()) + ")";
}

std::string bounds_str(const Aabb2& b) {
  return "((" + format_number(b.min.x()) + ", " + format_number(b.max.x()) + "), (" +
         format_number(b.min.y()) + ", " + format_number(b.max.y()) + "))";
}

double inflation_radius_for(const NavigatorParams& params, const Footprint& footprint) {
  if (params.inflation_radius >= 0.0) return params.inflation_radius;
  const double half =
      footprint.shape() == Footprint::Shape::Circle ? footprint.radius() : 0.5 * footprint.width();
  return half + params.inflation_margin;
}

void check_inside(const Vec2& p, const Aabb2& bounds, const char* what) {
  if (p.x() < bounds.min.x() || p.x() > bounds.max.x() || p.y() < bounds.min.y() ||
      p.y() > bounds.max.y()) {
    throw InvalidArgument(std::string(what) + " " + point_str(p) + " is outside the bounds " +
                          bounds_str(bounds));
  }
}

}  // namespace

struct NavigatorCore::Impl {
  Footprint footprint;
  Vec2 goal;
  NavigatorParams params;
  Unicycle unicycle;
  std::unique_ptr<LocalPlanner> planner;
  PerceivedMap map;
  GlobalPath global;
  RefinedPath refined;
  Recovery recovery;
  VelocitySmoother smoother;
  std::vector<Vec2> past;    // the poses driven, for a reverse recovery to back along
  std::vector<Cell> raised;  // scratch: cells whose penalty the last scan raised
  Pose2 pose;
  double t{0.0};
  Command last_command;
  double last_acceleration{0.0};  // of last_command [m/s^2]
  NavStatus status{NavStatus::Running};
  std::string reason;
  bool first{true};

  Impl(const World& known, const Aabb2& bounds, double resolution, const Footprint& fp,
       const Pose2& start, const Vec2& g, std::unique_ptr<LocalPlanner> lp,
       const NavigatorParams& np)
      : footprint(fp),
        goal(g),
        params(np),
        unicycle(np.limits),
        planner(std::move(lp)),
        map(known, bounds, resolution, inflation_radius_for(np, fp), np.use_global_planner,
            CostLayer{resolution <= np.fine_grid_resolution ? np.cost_weight : 0.0,
                      np.cost_scaling_factor, np.cost_radius},
            // The sensed boxes on the footprint search's raster, where it runs.
            refine_subdivision_for(np, fp, resolution)),
        global(map, g, {np.waypoint_radius, np.switch_on_line_of_sight, np.line_of_sight},
               np.use_global_planner),
        refined(fp, map.prior(), known,
                refinement_params(np, refine_subdivision_for(np, fp, resolution))),
        recovery(np.recovery_params(), fp, np.dt),
        smoother(np.smoother),
        pose(start) {
    tracker.speed = np.tight_speed;
  }

  std::string where() const { return point_str(pose.position()); }
  // Why the chair may be held where it stalls: the footprint search that last failed (its
  // path then is gone, and the local planner steers to a way-point the outline cannot reach).
  std::string search_verdict() const {
    if (!refined.active() || refined.valid() || refined.searches() == 0) return "";
    const std::string& why = refined.last().reason;
    return why.empty() ? "" : "; the last footprint search found no path: " + why;
  }
  std::string to_goal() const {
    return format_number((goal - pose.position()).norm()) + " m from the goal";
  }

  // The way left to the goal along the plan [m] (progress is shortening it): along the refined
  // path when there is one (its pivots count), else to the current way-point, then way-point to
  // way-point. Every new plan rebases the measure.
  double remaining() const {
    if (refined.valid()) return refined.remaining();
    const auto& wps = global.waypoints();
    if (wps.empty()) return (goal - pose.position()).norm();
    const int i = global.waypoint_index();
    double d = (wps[i] - pose.position()).norm();
    for (std::size_t j = static_cast<std::size_t>(i); j + 1 < wps.size(); ++j) {
      d += (wps[j + 1] - wps[j]).norm();
    }
    return d;
  }

  void replan() {
    const bool found = global.replan(pose, t);
    planner->reset();
    footprint_only = false;
    diverged = false;
    if (!found) no_grid_path("the perceived map from " + where());
    recovery.rebase(remaining());
  }

  // D* Lite found no way on its inflated grid. That grid is conservative: a cell is lethal when
  // any heading would touch, and the raster closes gaps a little wider than the chair. So the
  // run ends no_path only when the footprint search, with the chair's true outline on the
  // perceived map, finds no way to the goal either; else the chair follows that search's path.
  // `from`: which map, from where ("the prior map from the start (x, y)").
  void no_grid_path(const std::string& from) {
    if (refined.active() && search_to_goal()) {
      footprint_only = true;
      return;
    }
    if (back_out()) return;
    status = NavStatus::NoPath;
    reason = "no path on " + from + " to the goal";
    if (refined.active()) {
      reason +=
          " (the footprint search finds none either: " + refined.last().reason + backed_out() + ")";
    }
  }
  // `last_word`: where finding nothing ends the run no_path (FootprintSearch::plan_tight).
  bool search_to_goal(bool last_word = true) {
    return refined.refine(pose, {pose.position(), goal}, goal, last_word);
  }
  bool footprint_only{false};  // following a footprint path to the goal that D* Lite lacks

  // Before a footprint search that finds nothing ends the run no_path, the chair backs up along
  // its recent trajectory (free when it drove it) and the plan and the search run again from
  // there (step(), back_out_pending): the search's verdict can be about where the chair stands,
  // not about a way to the goal.
  // - Pinned: on the search's raster (cells finer than the map's, the known obstacles
  //   rasterised, every scan hit blocking its cell) the outline comes within escape_margin of a
  //   blocked cell at every heading it could turn to first. clutter-200/143 ended no_path 1 cm
  //   from the real post.
  // - Exhausted: the lattice has no reverse motions, so a chair that drove into a nook too
  //   narrow to turn in has no way out forward (clutter-200/175).
  // Not at the start (no trajectory to back along: an unreachable goal is no_path at once), nor
  // when the goal region has no free pose; at most kBackOuts times without leaving the spot of
  // the first (a re-search that finds a way back to the same spot counts on), and once only
  // for an exhausted search (a goal the sensor has found closed off mid-run is no_path after
  // one reverse, not three).
  bool back_out() {
    const FootprintPath& last = refined.last();
    if (last.found || past.empty() || last.reason.rfind("goal region", 0) == 0) return false;
    if (back_outs > 0 && (pose.position() - back_out_spot).norm() > Recovery::kLoopLeave) {
      back_outs = 0;
    }
    if (back_outs >= (last.pinned ? kBackOuts : 1) || !recovery.start_reverse(t)) return false;
    if (back_outs == 0) back_out_spot = pose.position();
    ++back_outs;
    back_out_pending = true;
    return true;
  }
  std::string backed_out() const {
    if (back_outs == 0) return "";
    return ", also after backing out " + std::to_string(back_outs) +
           (back_outs == 1 ? " time" : " times");
  }
  static constexpr int kBackOuts = 3;
  int back_outs{0};
  Vec2 back_out_spot{0.0, 0.0};
  bool back_out_pending{false};  // search again once the reverse is over

  // The local planner's target without a refined path: the current way-point (the goal
  // when D* Lite has none).
  Vec2 waypoint() const { return global.waypoints().empty() ? goal : global.current(); }
  // The local planner's target along the way-points: waypoint_lookahead [m] along the polyline
  // from the chair through the current way-point and the rest (the last one at most). Past the
  // current way-point it must be in view (GlobalPath::in_view): a carrot across an obstacle's
  // corner would pull the planner into it, so it moves back along the polyline, bisected, to
  // the farthest point in sight, and is the current way-point itself when that point's lane is
  // not clear.
  Vec2 waypoint_carrot() const {
    const auto& wps = global.waypoints();
    const double L = params.waypoint_lookahead >= 0.0 ? params.waypoint_lookahead
                                                      : planner->preferred_lookahead();
    if (wps.empty() || L <= 0.0 || !global.planning()) return waypoint();  // no path: the goal
    const Vec2 p = pose.position();
    const std::size_t first = static_cast<std::size_t>(global.waypoint_index());
    const double to_current = (wps[first] - p).norm();
    if (L <= to_current) return p + (L / to_current) * (wps[first] - p);
    auto along = [&](double s) {  // the point s [m] along the polyline from the chair
      Vec2 from = p;
      for (std::size_t k = first; k < wps.size(); ++k) {
        const double len = (wps[k] - from).norm();
        if (len >= s) return Vec2(from + (s / len) * (wps[k] - from));
        s -= len;
        from = wps[k];
      }
      return wps.back();
    };
    // The bisection asks the grid only (cheap); the lane, a query of the perceived obstacles,
    // is checked once, on the point chosen.
    double s = L;
    if (!global.in_sight(p, along(L))) {
      double lo = to_current, hi = L;
      for (int k = 0; k < 5; ++k) {
        const double mid = 0.5 * (lo + hi);
        (global.in_sight(p, along(mid)) ? lo : hi) = mid;
      }
      s = lo;
    }
    const Vec2 carrot = along(s);
    return global.in_view(p, carrot) ? carrot : wps[first];
  }

  // The D* Lite path from the cell nearest the chair on, as cell centres [m]; its cells in `ahead`.
  std::vector<Vec2> path_ahead(std::vector<Cell>& ahead) const {
    const auto& path = global.path();
    ahead.clear();
    std::vector<Vec2> pts;
    if (path.empty()) return pts;
    const OccupancyGrid& g = map.prior();
    std::size_t from = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < path.size(); ++k) {
      const double d = (g.cell_center(path[k]) - pose.position()).squaredNorm();
      if (d < best) {
        best = d;
        from = k;
      }
    }
    for (std::size_t k = from; k < path.size(); ++k) {
      ahead.push_back(path[k]);
      pts.push_back(g.cell_center(path[k]));
    }
    return pts;
  }

  // The footprint-aware path through the D* Lite path ahead. Where the chair's outline cannot
  // pass, the cells where no heading fits are blocked for D* Lite (true for any pose there), the
  // global path re-planned and the refinement tried again (three rounds at most). Without a
  // refined path the local planner follows the way-points, as without refinement.
  // `ended`: as search_ahead's (a search in slices has ended).
  void refine(int ended = -1) {
    if (!refined.active() || status != NavStatus::Running) return;
    if (footprint_only) {
      if (!search_to_goal() && !back_out()) {
        status = NavStatus::NoPath;
        reason = "no path for the chair's footprint from " + where() + " to the goal (" +
                 refined.last().reason + backed_out() + ")";
      }
    } else if (!global.path().empty()) {
      search_ahead(ended);
    }
    recovery.rebase(remaining());
  }
  // `ended`: the search of that round has ended in slices (refine_in_slices); the rounds after
  // it search in slices too. -1: every round searches at once.
  void search_ahead(int ended = -1) {
    diverged = false;
    std::vector<Cell> ahead;
    for (int round = std::max(0, ended); round < 3; ++round) {
      const std::vector<Vec2> pts = path_ahead(ahead);
      bool found;
      if (round == ended) {
        found = refined.valid();
      } else if (ended >= 0) {
        slice_job = SliceJob::Ahead;
        search_round = round;
        if (!begin_slices()) return;  // continue_search takes it from here
        found = refined.valid();
      } else {
        found = refined.refine(pose, pts, goal);
      }
      if (found) {
        diverged = strays_from(refined.poses(), pts, params.refine_divergence);
        return;
      }
      if (refined.last().reason.rfind("exhausted", 0) != 0) return;
      const std::vector<Cell> blocked = refined.impassable(ahead);
      if (blocked.empty()) {
        // Every cell on the way fits the outline at some heading, yet no manoeuvre links them
        // (the chair cannot turn where the path turns): search straight to the goal, around
        // the D* path, and follow that if there is one (at the sweep margin: finding none
        // here ends nothing, and a path at the escape margin only corners the chair where the
        // way-points would still get it through).
        if (ended >= 0) {
          slice_job = SliceJob::ToGoal;
          if (!begin_slices()) return;  // continue_search takes it from here
          if (refined.valid()) footprint_only = true;
        } else if (search_to_goal(/*last_word=*/false)) {
          footprint_only = true;
        }
        return;
      }
      impassable_cells += blocked.size();
      global.learn(blocked, {}, pose);
      replan();
      if (status != NavStatus::Running) {
        reason = "no path for the chair's footprint from " + where() +
                 " to the goal: the gaps on the way are narrower than the chair";
        return;
      }
    }
  }

  std::size_t impassable_cells{0};
  // The refined path leaves the D* Lite path by more than refine_divergence somewhere: the
  // search found D* Lite's way closed to the outline (a door the chair cannot turn into from
  // here, say) and went another, so the local planner follows the refined path.
  bool diverged{false};

  // Whether some pose of `poses` lies farther than `limit` [m] from the polyline `line`.
  static bool strays_from(const std::vector<Pose2>& poses, const std::vector<Vec2>& line,
                          double limit) {
    if (!std::isfinite(limit) || line.empty()) return false;
    const double limit2 = limit * limit;
    for (const Pose2& q : poses) {
      const Vec2 p = q.position();
      double best = (p - line.front()).squaredNorm();
      for (std::size_t j = 1; j < line.size() && best > limit2; ++j) {
        best =
            std::min(best, (p - closest_point_on_segment(p, line[j - 1], line[j])).squaredNorm());
      }
      if (best > limit2) return true;
    }
    return false;
  }

  // Fold a scan taken at the current pose into the map and the plan; returns the time spent [s].
  double sense(const Scan& scan) {
    const auto t0 = Clock::now();
    const std::vector<Cell> sensed = map.add_scan(scan, footprint, pose);
    if (!global.planning() || status != NavStatus::Running) return seconds_since(t0);
    // Every hit, also in map cells sensed before: the search's raster is finer than the map's.
    const bool refined_blocked = refined.add_hits(scan);
    if (sensed.empty() && !refined_blocked) return seconds_since(t0);
    bool affected = false;
    if (!sensed.empty()) {
      raised.clear();
      const std::vector<Cell> fresh = map.inflate_sensed(sensed, global.goal_cell(), &raised);
      affected = global.learn(fresh, raised, pose);
    }
    if (affected) replan();
    if (affected || refined_blocked) refine_in_slices();
    return seconds_since(t0);
  }

  // refine() within search_budget expansions per step, where a step's search ran long: after a
  // scan blocked the path ahead (66 of the 77 searches above 50 ms on mixed-400's first 100
  // worlds), also during a recovery (a reverse's scans took up to 1 s), a pivot made off its
  // spot, a path running short, the re-plan recovery. A search that ends within this step's
  // share is refine() as ever. A longer one goes on in the next steps (continue_search), and so
  // do the rounds after it: the chair drives on along the path it has, or a recovery drives it,
  // or it brakes on its arc (braking) and the search starts where it will stand (begin_slices).
  void refine_in_slices() {
    const std::size_t budget = static_cast<std::size_t>(params.search_budget);
    if (budget == 0 || !refined.active() || status != NavStatus::Running ||
        (!footprint_only && global.path().empty())) {
      refine();
      return;
    }
    search_round = 0;
    search_restarts = 0;
    slice_job = footprint_only ? SliceJob::FootprintOnly : SliceJob::Ahead;
    if (begin_slices()) finish_slices();
  }
  // A stall is not judged while a search in slices may still find the way (as a search within
  // one step would have before the check), for up to this long after progress_timeout [s]: a
  // search ends within max_expansions / search_budget steps (7 s at the defaults), but the
  // scans may start new ones.
  static constexpr double kSearchGrace = 10.0;
  // What a search in slices is for: a round of search_ahead(), its search straight to the goal
  // where no manoeuvre links the cells on the way, or the footprint-only mode's search.
  enum class SliceJob { Ahead, ToGoal, FootprintOnly };
  SliceJob slice_job{SliceJob::Ahead};
  int search_round{0};  // the round of search_ahead() whose search runs in slices
  bool sliced_this_step{false};
  int search_restarts{0};  // searches of one sliced re-search found blocked by the scans since

  // Begins slice_job's search; true when it has ended already. From the chair's pose, with this
  // step's share of the work, while it stands, has a path to follow or a recovery drives it; from
  // where braking() will stop it otherwise (after
  // trying this step's share from here: most searches need no more), or from here where that
  // pose is one the search would refuse (closer than the escape margin to a known cell; the
  // chair stops a few centimetres on, and the tracker steers back onto the path).
  bool begin_slices() {
    const bool to_goal = slice_job != SliceJob::Ahead;
    const bool last_word = slice_job == SliceJob::FootprintOnly;  // as search_to_goal()'s callers
    std::vector<Cell> ahead;
    const std::vector<Vec2> pts = to_goal ? std::vector<Vec2>{} : path_ahead(ahead);
    auto toward = [&](const Pose2& from) {
      return to_goal ? std::vector<Vec2>{from.position(), goal} : pts;
    };
    const std::size_t budget =
        sliced_this_step ? 0 : static_cast<std::size_t>(params.search_budget);
    // With a path to follow meanwhile (a refresh, a re-plan the path ahead survived) the chair
    // drives on along it, and the path found starts where the search did, on that path behind
    // the chair (RefinedPath::locate finds where it is on it). A recovery drives on as it would
    // (a reverse, a pivot, a wait; search_left_behind restarts a search it has driven from).
    const bool from_here = (last_command.v == 0.0 && last_command.w == 0.0) || refined.valid() ||
                           recovery.active() != RecoveryKind::None;
    if (from_here || budget > 0) {
      if (refined.begin_refine(pose, toward(pose), goal, budget, last_word)) return true;
      sliced_this_step = true;
      if (from_here) return false;
    }
    Pose2 from = stopping_pose();
    if (!refined.clear_at(from)) from = pose;
    return refined.begin_refine(from, toward(from), goal, 0, last_word);
  }

  // The next slice of a search in slices; once it ends, the rest of refine() from its outcome. A
  // path the scans blocked meanwhile is searched for again from here, at most twice; then it
  // counts as a failed search (retried once the chair has moved on, RefinedPath::needs_refresh).
  void continue_search() {
    if (sliced_this_step) return;
    if (!refined.resume_refine(static_cast<std::size_t>(params.search_budget))) return;
    sliced_this_step = true;
    if (refined.last().reason == "blocked while searching" && search_restarts < 2) {
      ++search_restarts;
      if (!begin_slices()) return;
    }
    finish_slices();
  }
  // What refine() does after the search that slice_job's has stood in for.
  void finish_slices() {
    switch (slice_job) {
      case SliceJob::Ahead:
        refine(search_round);
        return;
      case SliceJob::ToGoal:
        if (refined.valid()) footprint_only = true;
        break;
      case SliceJob::FootprintOnly:
        if (!refined.valid() && !back_out()) {
          status = NavStatus::NoPath;
          reason = "no path for the chair's footprint from " + where() + " to the goal (" +
                   refined.last().reason + backed_out() + ")";
        }
        break;
    }
    recovery.rebase(remaining());
  }

  // While a search in slices runs: brake at tight_acceleration on the same arc (a turn on the
  // spot eases off within the chair's limits).
  Command braking(const Command& c) const {
    if (c.v <= 0.0) return {0.0, 0.0};
    const double v = std::max(0.0, c.v - params.tight_acceleration * params.dt);
    return {v, c.w * (v / c.v)};
  }
  // Where braking() from the last command stops the chair: the same commands as the steps will
  // give, the bumper's among them.
  Pose2 stopping_pose() const {
    Pose2 q = pose;
    Command c = last_command;
    for (int i = 0; i < 1000 && (c.v != 0.0 || c.w != 0.0); ++i) {
      c = unicycle.limit(braking(c), c, params.dt);
      if (params.safety_stop) {
        c = safety_stop(map.perceived(), footprint, unicycle, q, c, params.dt, params.integration)
                .command;
      }
      q = unicycle.step(q, c, params.dt, params.integration);
    }
    return q;
  }

  bool at_goal() const { return (pose.position() - goal).norm() <= params.goal_tolerance; }

  // A recovery's command within the chair's limits: |w| <= w_max, the accelerations bounded.
  Command limited_recovery(const Command& c) const {
    const UnicycleLimits& l = params.limits;
    const double dv = l.max_linear_acceleration * params.dt;
    const double dw = l.max_angular_acceleration * params.dt;
    const double w = std::clamp(c.w, -l.max_angular_velocity, l.max_angular_velocity);
    return {std::clamp(c.v, last_command.v - dv, last_command.v + dv),
            std::clamp(w, last_command.w - dw, last_command.w + dw)};
  }

  NavStep step(const Pose2& now, double stamp, const Scan& scan) {
    NavStep out;
    if (status != NavStatus::Running) {
      out.status = status;
      return out;
    }
    now.validate("pose");
    if (!std::isfinite(stamp) || stamp < t) {
      throw InvalidArgument("stamp must be finite and not go back (last " + format_number(t) +
                            " s), got " + format_number(stamp));
    }
    if (!first) {
      past.push_back(pose.position());
    }
    pose = now;
    t = stamp;
    // 1. The scan into the map; a re-plan when the path ahead is blocked; the next way-point.
    sliced_this_step = false;
    out.global_time = sense(scan);
    if (status == NavStatus::Running && refined.refining()) {
      const auto t1 = Clock::now();
      continue_search();
      out.global_time += seconds_since(t1);
    }
    if (refined.refining()) recovery.hold(t);
    if (status == NavStatus::Running) {
      global.switch_waypoints(pose);
      // (A search under way while a recovery drives is begun again from where the chair has
      // got to, as a search that failed is retried: in doors-200/061 the search from where the
      // reverse began found nothing, one from half-way found the way.)
      if (refined.refining()
              ? recovery.active() != RecoveryKind::None && refined.search_left_behind(pose)
              : refined.needs_refresh(pose)) {
        const auto t1 = Clock::now();
        refine_in_slices();
        out.global_time += seconds_since(t1);
      }
    }
    if (first || last_recovery == RecoveryKind::None) recovery.observe(remaining(), t);
    recovery.moved_to(pose.position());
    const bool was_first = first;
    first = false;
    // 2. Has the run ended? (At the goal counts even when this scan's re-plan found no path.)
    if (at_goal() && (status == NavStatus::Running || !was_first)) {
      status = NavStatus::Reached;
      reason.clear();
    } else if (status == NavStatus::Running && recovery.stuck(t) &&
               (!refined.refining() ||
                recovery.stalled(t) > params.progress_timeout + kSearchGrace)) {
      status = NavStatus::Stuck;
      reason = "no progress for " + format_number(recovery.stalled(t)) + " s at " + where() + ", " +
               to_goal() + (params.recovery ? ", after " + recovery.summary() : "") +
               search_verdict();
    } else if (status == NavStatus::Running && recovery.looping()) {
      status = NavStatus::Stuck;
      reason = "no way past " + point_str(recovery.loop_spot()) +
               ": the recoveries came back there, now at " + where() + ", " + to_goal() +
               ", after " + recovery.summary() + search_verdict();
    }
    out.status = status;
    if (status != NavStatus::Running) {
      last_command = {};
      last_acceleration = 0.0;
      return out;
    }
    // 3. Stalled? The next recovery of the cycle (a re-plan happens at once).
    RecoveryKind kind = RecoveryKind::None;
    // (Not while a search runs in slices: the chair follows the path it has or brakes for the
    // new one, and a re-plan's search is under way.)
    if (!refined.refining() && recovery.due(t)) {
      kind = recovery.start(t, pose.position());
      if (kind == RecoveryKind::Replan) {
        if (global.planning()) {
          const auto t1 = Clock::now();
          replan();
          refine_in_slices();
          out.global_time += seconds_since(t1);
        }
        // (A search pinned where the chair stands has started a reverse instead.)
        if (recovery.active() == RecoveryKind::Replan) recovery.end(t);
        if (status != NavStatus::Running) {
          out.status = status;
          return out;
        }
      }
    }
    Command cmd;
    Command rc;
    // Path following: the carrot on the refined path (or a pivot it makes here), else the
    // current way-point.
    // Without a path to follow, the chair brakes while a search runs in slices.
    bool searching = false;
    Steer how = steer_unless_searching(searching);
    // A pivot made off its spot (the chair turns once within pivot_reach of it) leaves the
    // chair beside the path, whose next stretch may then pass an obstacle too close: search
    // again from where the chair stands when the stretch moved by that offset does. At most
    // once per kPivotResearchApart of the axle's travel, so that pivot, search and pivot again
    // cannot loop where every new path's way left counts as progress.
    if (searching) {
      // (The pivot bookkeeping waits for the path the search finds.)
    } else if (how.ref.pivot) {
      pivot_spot = how.ref.carrot;
      pivot_end = how.ref.pivot_end;
      pivot_search = refined.searches();
      pivoting = true;
    } else if (pivoting) {
      pivoting = false;
      if (refined.searches() == pivot_search) refined.pivot_made(pivot_end);
      const Vec2 offset = pose.position() - pivot_spot;
      if (offset.norm() > kPivotOffSpot && refined.valid() &&
          recovery.active() == RecoveryKind::None &&
          (pose.position() - researched_at).norm() >= kPivotResearchApart &&
          !refined.shifted_clear(offset, kPivotCheckAhead, kPivotCheckMargin)) {
        researched_at = pose.position();
        const auto t1 = Clock::now();
        refined.invalidate();  // the chair stands until the path from here is in
        refine_in_slices();
        out.global_time += seconds_since(t1);
        how = steer_unless_searching(searching);
      }
    }
    const PathReference& ref = how.ref;
    const Vec2 target = ref.carrot;
    if (recovery.active() != RecoveryKind::None &&
        recovery.command(pose, target, past, map.perceived(), t, rc)) {
      // 4a. A recovery drives: its own collision checks, the chair's limits.
      kind = recovery.active();
      cmd = limited_recovery(rc);
    } else if (back_out_pending) {
      // Backed out (or could not): plan and search again from here, standing still.
      back_out_pending = false;
      const auto t1 = Clock::now();
      if (global.planning()) replan();
      refine();
      out.global_time += seconds_since(t1);
      kind = RecoveryKind::Replan;
      cmd = limited_recovery({0.0, 0.0});
      out.status = status;
    } else {
      // 4b. The local planner toward the current way-point, among the perceived obstacles;
      // the chair's limits, then the bumper.
      const auto t0 = Clock::now();
      Command desired;
      if (searching) {
        desired = braking(last_command);
      } else if (ref.pivot) {
        desired = pivot_command(ref.turn);
      } else if (how.creep > 0.0) {
        // Straight on to the pivot's spot, slowing to stop on it (see Steer::creep).
        const double v = std::min({std::max(tracker.min_speed, tracker.approach * how.creep),
                                   how.creep / params.dt, tracker.speed});
        desired = comfortable({v, 0.0});
      } else if (how.track) {
        // Room to turn toward the carrot on the spot is looked up only when the tracker would.
        Vec2 aim = target;
        if (params.tight_heading_lead > 0.0 && std::isfinite(ref.carrot_heading)) {
          const double length = footprint.shape() == Footprint::Shape::Circle
                                    ? 2.0 * footprint.radius()
                                    : footprint.length();
          aim += params.tight_heading_lead * length *
                 Vec2(std::cos(ref.carrot_heading) - std::cos(pose.theta),
                      std::sin(ref.carrot_heading) - std::sin(pose.theta));
        }
        const Vec2 d = aim - pose.position();
        const double to = std::atan2(d.y(), d.x());
        const double bearing = angle_difference(to, pose.theta);
        const bool turn_free = std::abs(bearing) > tracker.align && pivot_clear(bearing);
        desired = track_path(pose, aim, ref.stop, turn_free, tracker, params.limits);
        desired = comfortable(desired);
      } else {
        desired =
            planner->compute({pose, last_command, last_acceleration}, target, map.perceived());
        if (desired.v > how.speed_cap) {
          desired = {how.speed_cap, desired.w * (how.speed_cap / desired.v)};
        }
      }
      out.tracked = ref.pivot || how.track;
      out.searching = refined.refining();
      out.local_time = seconds_since(t0);
      cmd = unicycle.limit(desired, last_command, params.dt);
      if (params.smooth_velocity && !searching)
        cmd = unicycle.clamp(smoother.smooth(cmd, last_command, params.dt));
      if (how.track && !ref.pivot && params.tight_guard) {
        cmd = keep_clear(map.perceived(), footprint, unicycle, pose, cmd, last_command, params.dt,
                         params.integration);
      }
      if (params.safety_stop) {
        const SafetyStopResult r = safety_stop(map.perceived(), footprint, unicycle, pose, cmd,
                                               params.dt, params.integration);
        cmd = r.command;
        out.safety_stop = r.stopped;
      }
    }
    last_recovery = kind;
    last_acceleration = (cmd.v - last_command.v) / params.dt;
    last_command = cmd;
    out.command = cmd;
    out.recovery = kind;
    out.waypoint = target;
    out.waypoint_index = global.waypoint_index();
    return out;
  }

  RecoveryKind last_recovery{RecoveryKind::None};
  bool pivoting{false};       // the last step pivoted where the path does
  Vec2 pivot_spot{0.0, 0.0};  // the path's pivot spot then [m]
  std::size_t pivot_end{0};   // and the index of its last pose on the path,
  std::size_t pivot_search{static_cast<std::size_t>(-1)};  // of the path of that search
  // Where the last search after an off-spot pivot ran [m] (none yet: infinitely far).
  Vec2 researched_at{std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::infinity()};
  static constexpr double kPivotOffSpot = 0.03;       // [m]
  static constexpr double kPivotResearchApart = 0.5;  // [m]
  static constexpr double kPivotCheckAhead = 1.5;     // [m] of the path after the pivot
  static constexpr double kPivotCheckMargin = 0.01;   // [m] half the default sweep margin
  TrackerParams tracker;

  // The tracker's command with its speed change held to tight_acceleration, on the same arc (w
  // scaled with v). Slowing gently must not make the arc's lateral acceleration v w exceed
  // tight_acceleration either: there it slows as the tracker asked, never below that. A turn
  // on the spot asked for at speed (the carrot lies far off the heading as the tracker takes
  // over) brakes at tight_acceleration while turning that way, within the lateral cap; the
  // bumper still stops it short of anything it perceives.
  Command comfortable(const Command& c) const {
    const double a = params.tight_acceleration;
    const double dv = a * params.dt;
    // The turn rate ramps at tight_turn_acceleration while the chair drives on (a_n = v w jumps
    // with w: the local planner's last w and the tracker's first differed by 0.66 rad/s at
    // 0.45 m/s in the depot, 2.8 m/s^3 of normal jerk in one step).
    auto ramped = [&](double w) {
      if (last_command.v <= 0.0 || !std::isfinite(params.tight_turn_acceleration)) return w;
      const double dw = params.tight_turn_acceleration * params.dt;
      return std::clamp(w, last_command.w - dw, last_command.w + dw);
    };
    if (c.v <= 0.0) {
      if (last_command.v <= dv) return c;
      const double v = last_command.v - dv;
      return {v, ramped(std::clamp(c.w, -a / v, a / v))};
    }
    const double lo = last_command.v - dv, hi = std::max(last_command.v, 0.0) + dv;
    double v = std::clamp(c.v, lo, hi);
    const double kappa = std::abs(c.w) / c.v;
    if (kappa > 0.0) {
      // Also where the tracker itself asks for more (a tight arc at its speed: 0.51 m/s^2 in
      // doors-200/172): slower on the same arc, never off it.
      const double cap = std::min(std::sqrt(a / kappa), params.limits.max_angular_velocity / kappa);
      v = std::min(v, cap);
    }
    const double w = ramped(c.w * (v / c.v));
    // The ramp can hold |w| above the arc's while a turn eases off: slower still.
    if (v * std::abs(w) > a) v = a / std::abs(w);
    return {v, w};
  }
  std::size_t pivot_retry_{static_cast<std::size_t>(-1)};  // searches() after the last retry

  // What drives this step and toward what: the local planner to the carrot on the refined path
  // (or the way-point), the tracker through a tight passage, or a pivot the path makes where the
  // chair is (the rotation shim: every local planner would rather arc than turn on the spot).
  // A pivot is kept only when the outline has room to turn here; else the search runs once
  // more from the actual pose, whose path then turns where it can.
  struct Steer {
    PathReference ref;
    bool track{false};
    // The local planner's top speed before a tight passage (tight_slow_ahead) [m/s].
    double speed_cap{std::numeric_limits<double>::infinity()};
    // > 0: the pivot's spot lies this far ahead of the axle [m], and the chair drives straight
    // on to it before it turns. A pivot made short of its spot leaves the chair beside the
    // path after it, where the path may pass an obstacle too close; the search from there then
    // often undoes the turn (tb3 sandbox, west -> north-west: 9 cm short, the new path turned
    // back left by 0.25 rad and pivoted right again, 1.7 s and 2.9 rad/s of Sigma|dw| more).
    double creep{0.0};
  };
  static constexpr double kTightAhead = 1.0;  // [m] the tracker takes over this far before
  Steer steer() {
    Steer out;
    out.ref.carrot = waypoint_carrot();
    if (!refined.valid()) return out;
    refined.locate(pose);  // the pose nearest the chair, for tight(), remaining(), reference()
    // One scan ahead serves both the tracker's kTightAhead and the slow-down's reach.
    const double d = params.track_tight
                         ? refined.tight_distance(params.tight_clearance,
                                                  std::max(kTightAhead, params.tight_slow_ahead))
                         : std::numeric_limits<double>::infinity();
    bool tight =
        params.track_tight && (d <= kTightAhead || refined.tight(params.tight_clearance, 0.3, 0.0));
    // A pivot ahead is the tracker's too: no local planner turns on the spot, and it needs
    // room to slow down for it (the PSO would drive up to it at full speed).
    if (params.track_tight && !tight) {
      tight = std::isfinite(refined.reference(pose, kTightAhead).pivot_distance);
    }
    if (!tight && std::isfinite(d)) {  // tight within tight_slow_ahead, beyond kTightAhead
      out.speed_cap = std::sqrt(params.tight_speed * params.tight_speed +
                                params.tight_acceleration * (d - kTightAhead));
    }
    if (!tight && !params.follow_refined_path && !footprint_only && !diverged) return out;
    for (int attempt = 0; attempt < 2; ++attempt) {
      if (attempt > 0) refined.locate(pose);  // a new path
      out.ref = refined.reference(pose, tight ? tracker.lookahead : refined.params().lookahead);
      out.track = tight;
      if (out.ref.pivot && approach_pivot(out.ref.carrot)) {
        out.ref.pivot = false;
        out.track = true;
        out.creep = (out.ref.carrot - pose.position()).dot(heading_of(pose));
        return out;
      }
      if (!out.ref.pivot || pivot_clear(out.ref.turn)) return out;
      if (attempt > 0 || pivot_retry_ == refined.searches()) break;
      refine();
      pivot_retry_ = refined.searches();
      if (!refined.valid()) {
        out = Steer{};
        out.ref.carrot = waypoint_carrot();
        return out;
      }
    }
    out.ref.pivot = false;
    return out;
  }

  // steer(), unless a search runs in slices with no path to follow (`searching`): then the
  // chair brakes, and the carrot is only the way-point's, for the record.
  Steer steer_unless_searching(bool& searching) {
    searching = refined.refining() && !refined.valid();
    if (!searching) return steer();
    Steer out;
    out.ref.carrot = waypoint_carrot();
    return out;
  }

  static Vec2 heading_of(const Pose2& p) { return {std::cos(p.theta), std::sin(p.theta)}; }

  // Whether to drive on to the pivot at `spot` before turning: it lies more than kPivotOffSpot
  // ahead, the path after it moved by the chair's offset from it does not keep clear (the test
  // that would search again after the turn), and every step since the chair reached pivot_reach
  // came closer (a chair held by the guard or the bumper turns where it stands). Once the chair
  // turns at a spot it does not drive on again there.
  bool approach_pivot(const Vec2& spot) {
    if ((spot - turn_at_).norm() < 1e-6) return false;
    const Vec2 offset = pose.position() - spot;
    const double ahead = -offset.dot(heading_of(pose));
    const bool same = (spot - creep_spot_).norm() < 1e-6 && t - creep_t_ <= 1.5 * params.dt;
    if (same && t == creep_t_) return true;  // asked again this step (a search since): as then
    const bool closer = !same || ahead < creep_ahead_ - 1e-3;
    creep_spot_ = spot;
    creep_t_ = t;
    creep_ahead_ = ahead;
    if (!closer || ahead <= kPivotOffSpot || offset.norm() <= kPivotOffSpot ||
        refined.shifted_clear(offset, kPivotCheckAhead, kPivotCheckMargin)) {
      turn_at_ = spot;
      return false;
    }
    return true;
  }
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  Vec2 turn_at_{kInf, kInf};     // the spot the chair last chose to turn at [m]
  Vec2 creep_spot_{kInf, kInf};  // the last approach_pivot's spot [m], time [s] and ahead [m]
  double creep_t_{-kInf};
  double creep_ahead_{kInf};

  // Room for the chair to turn by `turn` [rad] (signed) where it stands: the exact outline
  // against the perceived obstacles (the bumper's world; the search's raster is a cell coarser),
  // at poses close enough apart that each keeping a margin proves the sweep (no point moves
  // twice the margin between two); where it stands it need only be free (it may turn away from
  // a wall). An approved turn stays approved while the chair makes it at that spot.
  bool pivot_clear(double turn) {
    // The rest of an approved turn was part of the sweep checked (the heading moved along it).
    const bool same =
        approved_search_ == refined.searches() && (pose.position() - approved_at_).norm() < 0.01 &&
        turn * approved_turn_ > 0.0 && std::abs(turn) <= std::abs(approved_turn_) + 1e-9;
    if (same) return true;
    const World& world = map.perceived();
    auto sweeps_free = [&](double margin) {
      return turn_sweeps_free(
          pose, turn, footprint.bounding_radius(), margin,
          [&](const Pose2& q) { return !world.collides(footprint, q); },
          [&](const Pose2& q) { return world.clearance(footprint, q) > margin; });
    };
    // 1 cm, else 4 mm (more poses, the same proof): the search may have planned the turn at its
    // escape_margin (5 mm on its raster, which blocks at least what the perceived world does),
    // and a refused pivot holds the chair at its spot (clutter-200/175: 9.9 mm at 0.2 rad).
    if (!sweeps_free(0.01) && !sweeps_free(0.004)) return false;
    approved_search_ = refined.searches();
    approved_at_ = pose.position();
    approved_turn_ = turn;
    return true;
  }
  std::size_t approved_search_{static_cast<std::size_t>(-1)};
  Vec2 approved_at_{0.0, 0.0};
  double approved_turn_{0.0};

  // Turning on the spot by `error` [rad] (signed): at most the pivot rate, slowing so that the
  // angular acceleration limit can stop it there.
  Command pivot_command(double error) const {
    const double rate = std::min(stopping_turn_rate(params.limits, error, tracker.turn_rate),
                                 std::abs(error) / params.dt);
    return {0.0, error >= 0.0 ? rate : -rate};
  }
};

NavigatorCore::NavigatorCore(const World& known, const Aabb2& bounds, double resolution,
                             const Footprint& footprint, const Pose2& start, const Vec2& goal,
                             std::unique_ptr<LocalPlanner> planner, const NavigatorParams& params) {
  params.validate();
  if (!planner) throw InvalidArgument("planner must not be null");
  check_planner_fits(planner->dt(), planner->limits(), params.dt, params.limits);
  start.validate("start");
  require_finite(goal.x(), "goal x");
  require_finite(goal.y(), "goal y");
  const Pose2 wrapped(start.x, start.y, wrap_angle(start.theta));
  impl_ = std::make_unique<Impl>(known, bounds, resolution, footprint, wrapped, goal,
                                 std::move(planner), params);
  check_inside(start.position(), bounds, "start");
  check_inside(goal, bounds, "goal");
  Impl& m = *impl_;
  m.planner->reset();
  if (params.use_global_planner && !m.global.plan_initial(m.pose, 0.0)) {
    m.no_grid_path("the prior map from the start " + m.where());
  } else {
    m.refine();
  }
}

NavigatorCore::~NavigatorCore() = default;
NavigatorCore::NavigatorCore(NavigatorCore&&) noexcept = default;
NavigatorCore& NavigatorCore::operator=(NavigatorCore&&) noexcept = default;

NavStep NavigatorCore::step(const Pose2& pose, double stamp, const LaserScan& scan) {
  return impl_->step(pose, stamp, scan.to_scan(pose));
}
NavStep NavigatorCore::step(const Pose2& pose, double stamp, const Scan& scan) {
  return impl_->step(pose, stamp, scan);
}
void NavigatorCore::stop(NavStatus status, const std::string& reason) {
  if (impl_->status != NavStatus::Running) return;
  impl_->status = status;
  impl_->reason = reason;
}

NavStatus NavigatorCore::status() const { return impl_->status; }
const std::string& NavigatorCore::reason() const { return impl_->reason; }
const Vec2& NavigatorCore::goal() const { return impl_->goal; }
const Footprint& NavigatorCore::footprint() const { return impl_->footprint; }
const NavigatorParams& NavigatorCore::params() const { return impl_->params; }
const LocalPlanner& NavigatorCore::planner() const { return *impl_->planner; }
double NavigatorCore::inflation_radius() const { return impl_->map.radius(); }
const PlanRecord& NavigatorCore::initial_plan() const { return impl_->global.initial(); }
const std::vector<PlanRecord>& NavigatorCore::replans() const { return impl_->global.replans(); }
const std::vector<Cell>& NavigatorCore::path() const { return impl_->global.path(); }
const std::vector<Vec2>& NavigatorCore::waypoints() const { return impl_->global.waypoints(); }
int NavigatorCore::waypoint_index() const { return impl_->global.waypoint_index(); }
const std::vector<Pose2>& NavigatorCore::refined_path() const {
  static const std::vector<Pose2> kNone;
  return impl_->refined.valid() ? impl_->refined.poses() : kNone;
}
std::size_t NavigatorCore::refinements() const { return impl_->refined.searches(); }
std::size_t NavigatorCore::impassable_cells() const { return impl_->impassable_cells; }
const std::string& NavigatorCore::refinement_reason() const { return impl_->refined.last().reason; }
const World& NavigatorCore::perceived_world() const { return impl_->map.perceived(); }
const OccupancyGrid& NavigatorCore::prior_grid() const { return impl_->map.prior(); }
const OccupancyGrid& NavigatorCore::cspace_grid() const { return impl_->map.cspace(); }
const std::vector<Cell>& NavigatorCore::sensed_cells() const { return impl_->map.sensed_cells(); }
int NavigatorCore::recoveries() const { return impl_->recovery.count(); }
int NavigatorCore::reversals() const { return impl_->recovery.reversals(); }
double NavigatorCore::reversed_distance() const { return impl_->recovery.reversed_distance(); }

}  // namespace chairnav
