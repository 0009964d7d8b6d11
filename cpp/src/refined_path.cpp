#include "chairnav/refined_path.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <unordered_set>

#include "chairnav/errors.hpp"

namespace chairnav {

void RefinementParams::validate() const {
  require_positive(horizon, "refine_horizon");
  require_positive(lookahead, "lookahead");
  require_positive(max_resolution, "fine_grid_resolution");
}

RefinedPath::RefinedPath(const Footprint& footprint, const OccupancyGrid& prior,
                         const RefinementParams& p)
    : params_(p), search_(footprint) {
  params_.validate();
  active_ = params_.enabled && prior.resolution() <= params_.max_resolution;
  if (active_) search_.set_grid(prior);
}

bool RefinedPath::add_obstacles(const std::vector<Cell>& cells) {
  if (!active_ || cells.empty()) return false;
  search_.update_cells(cells);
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

bool RefinedPath::refine(const Pose2& pose, const std::vector<Vec2>& path, const Vec2& goal) {
  if (!active_) return false;
  goal_ = goal;
  // The target: the first path point at least `horizon` of arc length ahead, else the goal.
  Vec2 target = goal;
  ends_at_goal_ = true;
  double s = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    s += (path[k] - path[k - 1]).norm();
    if (s >= params_.horizon && k + 1 < path.size()) {
      target = path[k];
      ends_at_goal_ = false;
      break;
    }
  }
  ++searches_;
  last_ = search_.plan(pose, target);
  valid_ = last_.found;
  near_ = 0;
  along_.assign(last_.poses.size(), 0.0);
  for (std::size_t k = 1; k < last_.poses.size(); ++k) {
    along_[k] = along_[k - 1] + (last_.poses[k].position() - last_.poses[k - 1].position()).norm();
  }
  return valid_;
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

Vec2 RefinedPath::carrot(const Pose2& pose) {
  const auto& poses = last_.poses;
  if (!valid_ || poses.empty()) return goal_;
  // The nearest pose, searched forward from the last one over a bounded stretch (a path that
  // doubles back must not pull the carrot back).
  const Vec2 p = pose.position();
  std::size_t best = near_;
  double best_d = (poses[near_].position() - p).squaredNorm();
  for (std::size_t k = near_ + 1; k < poses.size() && along_[k] <= along_[near_] + 2.0; ++k) {
    const double d = (poses[k].position() - p).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = k;
    }
  }
  near_ = best;
  const double want = along_[near_] + params_.lookahead;
  if (want >= along_.back()) return ends_at_goal_ ? goal_ : poses.back().position();
  const auto it = std::lower_bound(along_.begin() + static_cast<long>(near_), along_.end(), want);
  return poses[static_cast<std::size_t>(it - along_.begin())].position();
}

bool RefinedPath::needs_refresh(const Pose2& pose, double off_path) const {
  // A valid path is active and has at least its start pose.
  if (!valid_) return false;
  const auto& poses = last_.poses;
  if ((poses[near_].position() - pose.position()).norm() > off_path) return true;
  return !ends_at_goal_ && along_.back() - along_[near_] < 0.4 * params_.horizon;
}

}  // namespace chairnav
