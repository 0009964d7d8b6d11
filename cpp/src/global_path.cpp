#include "chairnav/global_path.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>

#include "chairnav/waypoints.hpp"
#include "obstacle_distance.hpp"

namespace chairnav {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
}  // namespace

GlobalPath::GlobalPath(const PerceivedMap& map, const Vec2& goal, const PathFollowing& following,
                       bool plan)
    : map_(map), goal_(goal), goal_cell_(map.cell_of(goal)), following_(following) {
  mark_.assign(map.prior().size(), 0);
  if (!plan) {
    waypoints_ = {goal};
    wp_path_index_ = {0};
  }
}

// Cells around `src` that D* Lite must see free for a plan to start (or end) there: `src` itself
// and, when `src` lies in the inflated margin, the shortest 4-connected lane through cells no
// obstacle occupies to the nearest c-space-free cell.
std::vector<Cell> GlobalPath::escape_lane(const Cell& src) {
  if (!map_.cspace_blocked(src)) return {src};
  const OccupancyGrid& raw = map_.prior();
  const int reach = static_cast<int>(std::ceil(map_.radius() / raw.resolution())) + 2;
  std::vector<int> parent_of;
  std::vector<int> visited;
  std::deque<int> queue;
  auto visit = [&](int idx, int parent) {
    mark_[idx] = 1;
    visited.push_back(idx);
    parent_of.push_back(parent);
    queue.push_back(static_cast<int>(visited.size()) - 1);
  };
  visit(raw.index(src), -1);
  int found = -1;
  const int dr[4] = {1, -1, 0, 0}, dc[4] = {0, 0, 1, -1};
  while (!queue.empty() && found < 0) {
    const int k = queue.front();
    queue.pop_front();
    const Cell c = raw.cell_of_index(visited[k]);
    for (int m = 0; m < 4; ++m) {
      const Cell n{c.row + dr[m], c.col + dc[m]};
      if (!raw.in_bounds(n) || std::abs(n.row - src.row) > reach ||
          std::abs(n.col - src.col) > reach) {
        continue;
      }
      const int idx = raw.index(n);
      if (mark_[idx] || map_.prior_blocked(n) || map_.sensed(n)) continue;
      visit(idx, k);
      if (!map_.cspace_blocked(n)) {
        found = static_cast<int>(visited.size()) - 1;
        break;
      }
    }
  }
  for (int idx : visited) mark_[idx] = 0;
  if (found < 0) return {src};
  std::vector<Cell> lane;
  for (int k = found; k >= 0; k = parent_of[k]) lane.push_back(raw.cell_of_index(visited[k]));
  std::reverse(lane.begin(), lane.end());
  return lane;
}

std::vector<Cell> GlobalPath::forced_cells(const Cell& chair) {
  std::vector<Cell> out = escape_lane(chair);
  if (!map_.sensed(goal_cell_)) {
    for (const Cell& c : escape_lane(goal_cell_)) out.push_back(c);
  }
  return out;
}

// The grid D* Lite plans on: the c-space with the forced cells opened.
OccupancyGrid GlobalPath::dstar_grid(const std::vector<Cell>& open) const {
  OccupancyGrid g = map_.cspace();
  for (const Cell& c : open) g.cells()[g.index(c)] = 0;
  return g;
}

// Before a plan: tell D* Lite where the chair is and re-derive the opened cells.
void GlobalPath::prepare_dstar(const Pose2& pose) {
  const OccupancyGrid& raw = map_.prior();
  const Cell chair = map_.cell_of(pose.position());
  std::vector<Cell> now = forced_cells(chair);
  for (const Cell& c : now) mark_[raw.index(c)] = 1;
  std::vector<Cell> close, open;
  for (const Cell& c : forced_) {
    if (!mark_[raw.index(c)] && map_.cspace_blocked(c)) close.push_back(c);
  }
  for (const Cell& c : now) {
    mark_[raw.index(c)] = 0;
    if (map_.cspace_blocked(c)) open.push_back(c);
  }
  dstar_->move_start(chair);
  if (!close.empty()) dstar_->update_cells(close, true);
  if (!open.empty()) dstar_->update_cells(open, false);
  forced_ = std::move(now);
}

void GlobalPath::adopt(const PlanRecord& rec, const Pose2& pose) {
  path_ = rec.path;
  waypoints_ = rec.waypoints;
  wp_index_ = 0;
  plan_origin_ = pose.position();
  // Way-points are path cell centres (the last one the goal): remember which, so that "the rest
  // of the path" can be cut at the way-point left behind.
  const OccupancyGrid& raw = map_.prior();
  wp_path_index_.assign(waypoints_.size(), static_cast<int>(path_.size()) - 1);
  std::size_t k = 0;
  for (std::size_t j = 0; j + 1 < waypoints_.size(); ++j) {
    const Cell c = raw.world_to_cell(waypoints_[j]);
    while (k < path_.size() && path_[k] != c) ++k;
    wp_path_index_[j] = k < path_.size() ? static_cast<int>(k) : static_cast<int>(path_.size()) - 1;
  }
}

PlanRecord GlobalPath::make_plan(double t) {
  const auto t0 = Clock::now();
  PlanRecord rec;
  rec.t = t;
  rec.new_cells = cells_since_plan_;
  cells_since_plan_ = 0;
  rec.path = dstar_->plan();
  rec.cost = dstar_->path_cost();
  rec.expanded = dstar_->expanded();
  if (!rec.path.empty()) {
    rec.waypoints = chairnav::waypoints(rec.path, dstar_->grid(), following_.line_of_sight);
    // The goal itself, not its cell's centre, ends the list.
    if (rec.waypoints.empty()) rec.waypoints.push_back(goal_);
    rec.waypoints.back() = goal_;
  }
  rec.compute_time = seconds_since(t0);
  return rec;
}

bool GlobalPath::plan_initial(const Pose2& pose, double t) {
  const Cell chair = map_.cell_of(pose.position());
  forced_ = forced_cells(chair);
  if (map_.costs().empty()) {
    dstar_.emplace(dstar_grid(forced_), chair, goal_cell_);
  } else {
    dstar_.emplace(dstar_grid(forced_), chair, goal_cell_,
                   CellCosts{map_.costs(), map_.cost_layer().weight});
  }
  initial_ = make_plan(t);
  if (initial_.path.empty()) return false;
  adopt(initial_, pose);
  return true;
}

bool GlobalPath::replan(const Pose2& pose, double t) {
  prepare_dstar(pose);
  replans_.push_back(make_plan(t));
  if (replans_.back().path.empty()) {
    path_.clear();
    return false;
  }
  adopt(replans_.back(), pose);
  return true;
}

bool GlobalPath::learn(const std::vector<Cell>& fresh, const std::vector<Cell>& raised,
                       const Pose2& pose) {
  const OccupancyGrid& raw = map_.prior();
  cells_since_plan_ += fresh.size();
  if (!raised.empty() && !map_.costs().empty()) {
    // Higher penalties alone never block the plan: D* Lite folds them into the next plan.
    std::vector<std::uint8_t> values(raised.size());
    for (std::size_t k = 0; k < raised.size(); ++k) values[k] = map_.costs()[raw.index(raised[k])];
    dstar_->update_costs(raised, values);
  }
  // D* Lite learns every new cell at once, except those opened for the chair or the goal:
  // prepare_dstar() settles those before the next plan.
  for (const Cell& c : forced_) mark_[raw.index(c)] = 1;
  std::vector<Cell> to_dstar;
  for (const Cell& c : fresh) {
    if (!mark_[raw.index(c)]) to_dstar.push_back(c);
  }
  for (const Cell& c : forced_) mark_[raw.index(c)] = 0;
  if (!to_dstar.empty()) dstar_->update_cells(to_dstar, true);

  for (const Cell& c : fresh) mark_[raw.index(c)] = 1;
  const bool affected = !path_.empty() && plan_blocked(fresh, pose);
  for (const Cell& c : fresh) mark_[raw.index(c)] = 0;
  return affected;
}

// Does the part of the plan still ahead use one of the `fresh` cells (flagged in `mark_`)?
bool GlobalPath::plan_blocked(const std::vector<Cell>& fresh, const Pose2& pose) const {
  const OccupancyGrid& raw = map_.prior();
  const int from = wp_index_ > 0 ? wp_path_index_[wp_index_ - 1] : 0;
  for (std::size_t k = static_cast<std::size_t>(std::max(0, from)); k < path_.size(); ++k) {
    if (mark_[raw.index(path_[k])]) return true;
  }
  const double h = 0.5 * raw.resolution();
  auto crosses = [&](const Vec2& a, const Vec2& b) {
    for (const Cell& c : fresh) {
      const Vec2 m = raw.cell_center(c);
      if (detail::segment_hits_box(a, b, {m - Vec2(h, h), m + Vec2(h, h)})) return true;
    }
    return false;
  };
  if (crosses(pose.position(), waypoints_[wp_index_])) return true;
  for (std::size_t j = wp_index_; j + 1 < waypoints_.size(); ++j) {
    if (crosses(waypoints_[j], waypoints_[j + 1])) return true;
  }
  return false;
}

// Whether a lane of half-width `radius` along a-b is clear of the perceived obstacles. The grid
// line of sight alone says little for the chair on a coarse grid (on the paper's 1 m cells the
// c-space adds no margin), so a shortcut must also leave room for the chair's width.
bool GlobalPath::lane_is_clear(const Vec2& a, const Vec2& b) const {
  const double radius = map_.radius();
  const World& perceived = map_.perceived();
  const Aabb2 box = Aabb2{a.cwiseMin(b), a.cwiseMax(b)}.inflated(radius);
  perceived.query_region(box, ObstacleFilter::All, candidates_);
  for (int i : candidates_) {
    if (detail::segment_obstacle_distance(a, b, perceived.obstacle(i)) < radius) return false;
  }
  return true;
}

bool GlobalPath::in_sight(const Vec2& a, const Vec2& b) const {
  return !dstar_ || line_of_sight(dstar_->grid(), a, b);
}

bool GlobalPath::in_view(const Vec2& a, const Vec2& b) const {
  return in_sight(a, b) && (!dstar_ || lane_is_clear(a, b));
}

void GlobalPath::switch_waypoints(const Pose2& pose) {
  const Vec2 p = pose.position();
  while (wp_index_ + 1 < static_cast<int>(waypoints_.size())) {
    const Vec2& wp = waypoints_[wp_index_];
    const double d = (p - wp).norm();
    bool next = d <= following_.waypoint_radius;
    if (!next && d <= 2.0 * following_.waypoint_radius) {
      // Passed: beyond the line through the way-point square to the segment leading to it.
      const Vec2 from = wp_index_ > 0 ? waypoints_[wp_index_ - 1] : plan_origin_;
      const Vec2 dir = wp - from;
      next = dir.squaredNorm() > 0.0 && (p - wp).dot(dir) >= 0.0;
    }
    if (!next && following_.switch_on_line_of_sight && dstar_) {
      next = in_view(p, waypoints_[wp_index_ + 1]);
    }
    if (!next) break;
    ++wp_index_;
  }
}

}  // namespace chairnav
