#include "chairnav/refined_path.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <unordered_set>

#include "chairnav/errors.hpp"

namespace chairnav {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

void RefinementParams::validate() const {
  require_positive(horizon, "refine_horizon");
  require_positive(lookahead, "lookahead");
  require_positive(max_resolution, "fine_grid_resolution");
  require_positive(goal_tolerance, "goal_tolerance");
  require_non_negative(pivot_threshold, "pivot_threshold");
  require_non_negative(pivot_reach, "pivot_reach");
  require_non_negative(pivot_done, "pivot_done");
  if (collision_subdivision < 1 || collision_subdivision > 16) {
    throw InvalidArgument("refine_subdivision must be in [1, 16], got " +
                          std::to_string(collision_subdivision));
  }
}

namespace {

// `prior` with every cell split into n x n subcells of its state.
OccupancyGrid split_cells(const OccupancyGrid& prior, int n) {
  OccupancyGrid fine(prior.rows() * n, prior.cols() * n, prior.resolution() / n, prior.origin());
  for (int r = 0; r < fine.rows(); ++r) {
    for (int c = 0; c < fine.cols(); ++c) {
      if (prior.blocked_unchecked(r / n, c / n)) fine.set_blocked({r, c}, true);
    }
  }
  return fine;
}

// `known` rasterised over exactly `prior`'s cells, each split into n x n.
OccupancyGrid finer_raster(const World& known, const OccupancyGrid& prior, int n) {
  const double res = prior.resolution() / n;
  // Bounds half a subcell short of the prior's far edges, so that rounding up to whole cells
  // gives exactly n times the prior's rows and columns.
  const Vec2 lo = prior.origin();
  const Vec2 hi = lo + Vec2((prior.cols() * n - 0.5) * res, (prior.rows() * n - 0.5) * res);
  OccupancyGrid fine = OccupancyGrid::from_world(known, Aabb2{lo, hi}, res, /*known_only=*/true);
  if (fine.rows() != prior.rows() * n || fine.cols() != prior.cols() * n) {
    return split_cells(prior, n);  // cannot happen with the bounds above; never a wrong shape
  }
  return fine;
}

}  // namespace

RefinedPath::RefinedPath(const Footprint& footprint, const OccupancyGrid& prior, const World* known,
                         const RefinementParams& p)
    : params_(p), search_(footprint, search_params(p)) {
  params_.validate();
  active_ = params_.enabled && prior.resolution() <= params_.max_resolution;
  if (!active_) return;
  const int n = params_.collision_subdivision;
  if (n == 1) {
    search_.set_grid(prior);
  } else {
    search_.set_grid(known != nullptr ? finer_raster(*known, prior, n) : split_cells(prior, n));
  }
}

FootprintSearchParams RefinedPath::search_params(const RefinementParams& p) {
  FootprintSearchParams s;
  // End where the navigator counts the run as arrived, with room for the tracking error. All
  // of that room: a goal in a pocket a chair's nose away from a wall is reached only with the
  // axle well off it (0.3 m, the search's own default, left such goals unreached).
  s.goal_tolerance = 0.8 * p.goal_tolerance;
  s.collision_subdivision = p.collision_subdivision;
  return s;
}

bool RefinedPath::add_obstacles(const std::vector<Cell>& cells) {
  if (!active_ || cells.empty()) return false;
  const int n = params_.collision_subdivision;
  hit_scratch_.clear();
  for (const Cell& c : cells) {
    search_.grid().check_in_bounds(c, "cell");
    for (int dr = 0; dr < n; ++dr) {
      for (int dc = 0; dc < n; ++dc) hit_scratch_.push_back({c.row * n + dr, c.col * n + dc});
    }
  }
  search_.update_cells(hit_scratch_);
  return blocks_ahead();
}

bool RefinedPath::add_hits(const Scan& scan) {
  if (!active_) return false;
  const OccupancyGrid& fine = search_.collision_grid();
  hit_scratch_.clear();
  for (std::size_t k = 0; k < scan.points.size(); ++k) {
    const Cell c = hit_cell(scan, k, fine);
    if (fine.in_bounds(c) && !fine.blocked_unchecked(c.row, c.col)) hit_scratch_.push_back(c);
  }
  if (hit_scratch_.empty()) return false;
  search_.update_cells(hit_scratch_);
  return blocks_ahead();
}

bool RefinedPath::blocks_ahead() {
  if (!valid_) return false;
  // Only the path still ahead matters; a pose is checked once per new batch of cells.
  for (std::size_t k = near_; k < last_.poses.size(); ++k) {
    if (search_.collides(last_.poses[k])) {
      valid_ = false;
      return true;
    }
  }
  return false;
}

RefinedPath::Target RefinedPath::target_of(const std::vector<Vec2>& path, const Vec2& goal) const {
  // The target: the first path point at least `horizon` of arc length ahead, else the goal.
  Target t{goal, true, 0.0};
  double s = 0.0;
  std::size_t end = path.size();
  for (std::size_t k = 1; k < path.size(); ++k) {
    s += (path[k] - path[k - 1]).norm();
    if (s >= params_.horizon && k + 1 < path.size()) {
      t.point = path[k];
      t.ends_at_goal = false;
      end = k;
      break;
    }
  }
  for (std::size_t k = end; k + 1 < path.size(); ++k) t.tail += (path[k + 1] - path[k]).norm();
  return t;
}

FootprintPath RefinedPath::from_nearby(const Pose2& pose, const Vec2& target,
                                       FootprintPath pinned) const {
  // The raster blocks whole cells, so a chair a few centimetres from an obstacle can overlap
  // its cell, or come within the sweep margin of one: search from the nearest pose a little
  // way off that keeps the margin instead (the tracker steers back onto the path from where
  // the chair really is). The nearest such pose may be pinned too (no heading bin it can
  // pivot to keeps the margin): then the next, until one is not (each such try fails at its
  // roots, at once).
  const double margin = search_.params().sweep_margin;
  for (double d : {0.03, 0.06, 0.1, 0.15}) {
    for (int i = 0; i < 8; ++i) {
      const double a = pose.theta + kPi + i * kPi / 4.0;  // straight back first
      const Pose2 from(pose.x + d * std::cos(a), pose.y + d * std::sin(a), pose.theta);
      if (search_.collides(from, margin)) continue;
      pinned = search_.plan(from, target);
      if (!pinned.pinned) return pinned;
    }
  }
  return pinned;
}

void RefinedPath::adopt(FootprintPath result, const Target& t, const Pose2& pose) {
  ++searches_;
  ends_at_goal_ = t.ends_at_goal;
  tail_ = t.tail;
  last_ = std::move(result);
  valid_ = last_.found;
  failed_ = !valid_;
  if (failed_) failed_at_ = pose;
  near_ = 0;
  pivoted_ = kNone;
  along_.assign(last_.poses.size(), 0.0);
  turned_.assign(last_.poses.size(), 0.0);
  for (std::size_t k = 1; k < last_.poses.size(); ++k) {
    const Pose2& a = last_.poses[k - 1];
    const Pose2& b = last_.poses[k];
    along_[k] = along_[k - 1] + (b.position() - a.position()).norm();
    turned_[k] = turned_[k - 1] + std::abs(angle_difference(b.theta, a.theta));
  }
}

bool RefinedPath::refine(const Pose2& pose, const std::vector<Vec2>& path, const Vec2& goal,
                         bool last_word) {
  if (!active_) return false;
  goal_ = goal;
  const Target t = target_of(path, goal);
  FootprintPath result = search_.plan(pose, t.point);  // (drops a search in slices)
  if (result.pinned) result = from_nearby(pose, t.point, std::move(result));
  if (!result.found && last_word && result.reason.rfind("exhausted", 0) == 0) {
    result = search_.plan_tight(pose, t.point);
  }
  adopt(std::move(result), t, pose);
  return valid_;
}

bool RefinedPath::begin_refine(const Pose2& pose, const std::vector<Vec2>& path, const Vec2& goal,
                               std::size_t budget, bool last_word) {
  if (!active_) return true;
  goal_ = goal;
  pending_ = target_of(path, goal);
  pending_pose_ = pose;
  pending_last_word_ = last_word;
  search_.begin(pose, pending_.point);
  return resume_refine(budget);
}

bool RefinedPath::resume_refine(std::size_t budget) {
  if (!search_.searching()) throw InvalidArgument("resume_refine: no search begun");
  if (!search_.resume(budget)) return false;
  FootprintPath result = search_.take();
  if (result.pinned) result = from_nearby(pending_pose_, pending_.point, std::move(result));
  if (!result.found && pending_last_word_ && result.reason.rfind("exhausted", 0) == 0) {
    pending_last_word_ = false;
    search_.begin_tight(pending_pose_, pending_.point);  // (the next slice runs it)
    return false;
  }
  if (result.found) {
    // Cells blocked between the slices were not there for the nodes expanded before them.
    for (const Pose2& q : result.poses) {
      if (!search_.collides(q)) continue;
      result.found = false;
      result.reason = "blocked while searching";
      result.poses.clear();
      break;
    }
  }
  adopt(std::move(result), pending_, pending_pose_);
  return true;
}

std::vector<Cell> RefinedPath::impassable(const std::vector<Cell>& path) const {
  std::vector<Cell> out;
  if (!active_ || path.empty()) return out;
  const OccupancyGrid& g = search_.grid();
  const double horizon_cells = params_.horizon / g.resolution();
  // Cells looked at (a set: a long gap visits hundreds, and this runs only when a search failed).
  std::unordered_set<int> seen;
  auto is_seen = [&](int idx) { return seen.count(idx) != 0; };
  double s = 0.0;
  for (std::size_t k = 0; k < path.size() && s <= horizon_cells; ++k) {
    if (k > 0) {
      s += std::hypot(path[k].row - path[k - 1].row, path[k].col - path[k - 1].col);
    }
    const Cell& c = path[k];
    if (g.blocked_unchecked(c.row, c.col) || search_.fits_some_heading(c) || is_seen(g.index(c))) {
      continue;
    }
    // Grow through the neighbouring free cells where nothing fits either: the rest of the gap
    // (bounded, so a long wall of near misses costs little).
    std::deque<Cell> queue{c};
    seen.insert(g.index(c));
    int grown = 0;
    while (!queue.empty() && grown < 400) {
      const Cell u = queue.front();
      queue.pop_front();
      out.push_back(u);
      ++grown;
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          const Cell n{u.row + dr, u.col + dc};
          if ((dr == 0 && dc == 0) || !g.in_bounds(n)) continue;
          const int idx = g.index(n);
          if (g.blocked_unchecked(n.row, n.col) || is_seen(idx)) continue;
          if (std::abs(n.row - c.row) > 12 || std::abs(n.col - c.col) > 12) continue;
          seen.insert(idx);
          if (!search_.fits_some_heading(n)) queue.push_back(n);
        }
      }
    }
  }
  return out;
}

namespace {

// Poses of a pivot on the spot share their position exactly (the search adds no offset).
bool same_spot(const Pose2& a, const Pose2& b) {
  return (a.position() - b.position()).squaredNorm() < 1e-18;
}

// How much a heading error weighs against a position error when finding the pose nearest the
// chair [m/rad]: enough to tell apart the poses of a pivot, little against a metre of path.
constexpr double kHeadingScale = 0.3;

}  // namespace

void RefinedPath::locate(const Pose2& pose) {
  const auto& poses = last_.poses;
  if (!valid_ || poses.empty()) return;
  // Searched forward from the last one over a bounded stretch (a path that doubles back must
  // not pull the carrot back).
  const Vec2 p = pose.position();
  auto gap = [&](std::size_t k) {
    const double a = kHeadingScale * angle_difference(poses[k].theta, pose.theta);
    return (poses[k].position() - p).squaredNorm() + a * a;
  };
  std::size_t best = near_;
  double best_d = gap(near_);
  for (std::size_t k = near_ + 1; k < poses.size() && along_[k] <= along_[near_] + 2.0; ++k) {
    const double d = gap(k);
    if (d < best_d) {
      best_d = d;
      best = k;
    }
  }
  near_ = best;
}

PathReference RefinedPath::reference(const Pose2& pose, double lookahead) const {
  PathReference ref;
  ref.carrot = goal_;
  const auto& poses = last_.poses;
  if (!valid_ || poses.empty()) return ref;
  const Vec2 p = pose.position();
  const std::size_t n = poses.size();
  const double want = along_[near_] + lookahead;
  // Walk ahead to the look-ahead point, stopping at a pivot the chair has not yet made.
  std::size_t k = near_;
  while (k + 1 < n && along_[k + 1] <= want) {
    if (!same_spot(poses[k], poses[k + 1])) {
      ++k;
      continue;
    }
    std::size_t first = k;  // the whole pivot, also when the chair is in the middle of it
    while (first > 0 && same_spot(poses[first - 1], poses[k])) --first;
    std::size_t last = k;
    while (last + 1 < n && same_spot(poses[last + 1], poses[k])) ++last;
    // The pivot's size, and what is left of it: signed, for the path may turn the long way
    // round (the short way can be blocked).
    const std::size_t from = std::max(first, std::min(near_, last));
    double turn = 0.0;
    double left = angle_difference(poses[from].theta, pose.theta);
    for (std::size_t j = first; j < last; ++j) {
      const double d = angle_difference(poses[j + 1].theta, poses[j].theta);
      turn += std::abs(d);
      if (j >= from) left += d;
    }
    const bool made = pivoted_ != kNone && last <= pivoted_;
    if (turn >= params_.pivot_threshold && std::abs(left) > params_.pivot_done && !made) {
      ref.carrot = poses[k].position();
      ref.carrot_heading = poses[k].theta;
      ref.stop = (p - ref.carrot).norm();
      ref.pivot_distance = ref.stop;
      if (ref.stop <= params_.pivot_reach) {
        ref.pivot = true;
        ref.pivot_end = last;
        ref.heading = poses[last].theta;
        ref.turn = left;
      }
      return ref;
    }
    k = last;
  }
  if (ends_at_goal_)
    ref.stop = along_.back() - along_[near_] + (poses[near_].position() - p).norm();
  if (want >= along_.back()) {
    // The path's end, not the goal: the search ends within its goal tolerance of the goal,
    // where the run counts as arrived, and the goal itself may be out of the outline's reach.
    ref.carrot = poses.back().position();
    ref.carrot_heading = poses.back().theta;
    return ref;
  }
  const auto it = std::lower_bound(along_.begin() + static_cast<long>(k), along_.end(), want);
  const std::size_t at = static_cast<std::size_t>(it - along_.begin());
  ref.carrot = poses[at].position();
  ref.carrot_heading = poses[at].theta;
  return ref;
}

double RefinedPath::remaining() const {
  if (!valid_) return std::numeric_limits<double>::infinity();
  return along_.back() - along_[near_] + kHeadingScale * (turned_.back() - turned_[near_]) + tail_;
}

bool RefinedPath::tight(double margin, double behind, double ahead) const {
  if (!valid_) return false;
  const auto& poses = last_.poses;
  const double from = along_[near_] - behind;
  const double to = along_[near_] + ahead;
  std::size_t k = near_;
  while (k > 0 && along_[k - 1] >= from) --k;
  for (; k < poses.size() && along_[k] <= to; ++k) {
    if (search_.collides(poses[k], margin)) return true;
  }
  return false;
}

double RefinedPath::tight_distance(double margin, double ahead) const {
  if (!valid_) return kInf;
  const auto& poses = last_.poses;
  const double to = along_[near_] + ahead;
  for (std::size_t k = near_; k < poses.size() && along_[k] <= to; ++k) {
    if (search_.collides(poses[k], margin)) return along_[k] - along_[near_];
  }
  return kInf;
}

bool RefinedPath::shifted_clear(const Vec2& offset, double ahead, double margin) const {
  if (!valid_) return true;
  const auto& poses = last_.poses;
  const double to = along_[near_] + ahead;
  for (std::size_t k = near_; k < poses.size() && along_[k] <= to; ++k) {
    const Pose2 q(poses[k].x + offset.x(), poses[k].y + offset.y(), poses[k].theta);
    if (search_.collides(q, margin)) return false;
  }
  return true;
}

bool RefinedPath::pivot_free(const Pose2& pose, double turn) const {
  if (!active_) return false;
  // As the search checks its own pivots: the footprint grown by the sweep margin.
  const double margin = search_.params().sweep_margin;
  return turn_sweeps_free(
      pose, turn, search_.footprint().bounding_radius() + margin, margin,
      [&](const Pose2& q) { return !search_.collides(q); },
      [&](const Pose2& q) { return !search_.collides(q, margin); });
}

bool RefinedPath::needs_refresh(const Pose2& pose, double off_path) const {
  if (!valid_) {
    // A search that failed is tried again once the chair has moved on from where it failed
    // (the local planner may have straightened it in a gap that was too tight to turn in).
    return failed_ && moved_on(failed_at_, pose);
  }
  // A valid path is active and has at least its start pose.
  const auto& poses = last_.poses;
  if ((poses[near_].position() - pose.position()).norm() > off_path) return true;
  return !ends_at_goal_ && along_.back() - along_[near_] < 0.4 * params_.horizon;
}

}  // namespace chairnav
