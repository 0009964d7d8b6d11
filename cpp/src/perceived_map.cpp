#include "chairnav/perceived_map.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "chairnav/dstar_lite.hpp"
#include "chairnav/errors.hpp"
#include "obstacle_distance.hpp"

namespace chairnav {

namespace {
constexpr double kSmallBox = 0.05;  // [m] side of a sensed box placed at the hit point

// Calls f(dr, dc, d2) for the cell offsets within `radius` [m] and a cell, d2 [m^2] the squared
// distance from the square of cell (0, 0) to the centre of cell (dr, dc): the c-space kernel and
// the cost kernel walk the same offsets.
template <class F>
void for_kernel_offsets(double radius, double res, F&& f) {
  const int reach = static_cast<int>(std::ceil(radius / res + 0.5));
  for (int dr = -reach; dr <= reach; ++dr) {
    for (int dc = -reach; dc <= reach; ++dc) {
      const double dx = std::max(0.0, std::abs(dc) - 0.5) * res;
      const double dy = std::max(0.0, std::abs(dr) - 0.5) * res;
      f(dr, dc, dx * dx + dy * dy);
    }
  }
}
}  // namespace

void CostLayer::validate(const char* prefix) const {
  const std::string p(prefix);
  require_non_negative(weight, (p + "weight").c_str());
  if (weight > CellCosts::kMaxWeight) {
    throw InvalidArgument(p + "weight must be at most " + format_number(CellCosts::kMaxWeight) +
                          ", got " + format_number(weight));
  }
  require_positive(scaling, (p + "scaling_factor").c_str());
  require_non_negative(radius, (p + "radius").c_str());
  if (radius > 100.0) {
    throw InvalidArgument(p + "radius must be at most 100 m, got " + format_number(radius));
  }
}

PerceivedMap::PerceivedMap(const World& world, const Aabb2& bounds, double resolution,
                           double radius, bool plan, const CostLayer& costs, int subdivision)
    : raw_(OccupancyGrid::from_world(world, bounds, resolution, /*known_only=*/true)),
      cspace_(raw_),
      perceived_(world.filtered(ObstacleFilter::KnownOnly)),
      radius_(radius),
      layer_(costs),
      subdivision_(subdivision) {
  layer_.validate();
  if (subdivision_ < 1 || subdivision_ > 16) {
    throw InvalidArgument("subdivision must be in [1, 16], got " + std::to_string(subdivision_));
  }
  if (subdivision_ > 1) {
    fine_ = OccupancyGrid(raw_.rows() * subdivision_, raw_.cols() * subdivision_,
                          resolution / subdivision_, raw_.origin());
  }
  sensed_.assign(raw_.size(), 0);
  if (plan) build_cspace(world);
  if (plan && layer_.weight > 0.0 && layer_.radius > 0.0) build_costs();
}

// Penalties around every blocked cell that borders a free one (the nearest blocked square to a
// free cell is always such a cell), kept as the maximum over the stamps.
void PerceivedMap::build_costs() {
  const double outer = radius_ + layer_.radius;
  for_kernel_offsets(outer, raw_.resolution(), [&](int dr, int dc, double d2) {
    const double d = std::sqrt(d2);
    if (d <= radius_ || d > outer) return;
    const double q = std::round(252.0 * std::exp(-layer_.scaling * (d - radius_)));
    if (q >= 1.0) cost_kernel_.push_back({dr, dc, static_cast<std::uint8_t>(q)});
  });
  costs_.assign(raw_.size(), 0);
  raised_mark_.assign(raw_.size(), 0);
  const int rows = raw_.rows();
  const int cols = raw_.cols();
  const auto& b = raw_.cells();
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      if (!b[r * cols + c]) continue;
      const bool border = (r > 0 && !b[(r - 1) * cols + c]) ||
                          (r + 1 < rows && !b[(r + 1) * cols + c]) ||
                          (c > 0 && !b[r * cols + c - 1]) || (c + 1 < cols && !b[r * cols + c + 1]);
      if (border) stamp_costs({r, c}, nullptr);
    }
  }
}

void PerceivedMap::stamp_costs(const Cell& blocked, std::vector<Cell>* raised) {
  const int rows = raw_.rows();
  const int cols = raw_.cols();
  for (const CostOffset& o : cost_kernel_) {
    const int r = blocked.row + o.dr;
    const int c = blocked.col + o.dc;
    if (r < 0 || r >= rows || c < 0 || c >= cols) continue;
    const int i = r * cols + c;
    if (costs_[i] >= o.q) continue;
    costs_[i] = o.q;
    if (raised && !raised_mark_[i]) {
      raised_mark_[i] = 1;
      raised->push_back({r, c});
    }
  }
}

Cell PerceivedMap::cell_of(const Vec2& p) const {
  const Cell c = raw_.world_to_cell(p);
  return {std::clamp(c.row, 0, raw_.rows() - 1), std::clamp(c.col, 0, raw_.cols() - 1)};
}

void PerceivedMap::build_cspace(const World& world) {
  for (const Obstacle& o : world.obstacles()) {
    if (!o.known) continue;
    const Cell lo = raw_.world_to_cell(o.aabb.min - Vec2(radius_, radius_));
    const Cell hi = raw_.world_to_cell(o.aabb.max + Vec2(radius_, radius_));
    for (int r = std::max(0, lo.row); r <= std::min(raw_.rows() - 1, hi.row); ++r) {
      for (int c = std::max(0, lo.col); c <= std::min(raw_.cols() - 1, hi.col); ++c) {
        auto& cell = cspace_.cells()[r * raw_.cols() + c];
        if (cell) continue;
        if (detail::point_obstacle_distance(raw_.cell_center({r, c}), o) <= radius_) cell = 1;
      }
    }
  }
  // Offsets whose centre is within `radius` of the square of cell (0, 0): the exact c-space of a
  // sensed box covering one cell (the same rule as OccupancyGrid::inflated).
  const double r2 = radius_ * radius_ * (1.0 + 1e-12);
  for_kernel_offsets(radius_, raw_.resolution(), [&](int dr, int dc, double d2) {
    if (d2 <= r2) kernel_.emplace_back(dr, dc);
  });
}

void PerceivedMap::add_sensed_box(const Vec2& centre, double res, const Vec2& hit,
                                  const Footprint& footprint, const Pose2& pose) {
  // Sensed boxes are on the perceived map, hence `known`: a planner filtering for known
  // obstacles must still see them. Each box is tried alone first (a World cannot drop one).
  World probe;
  probe.add_box(centre, {res, res});
  if (!probe.collides(footprint, pose)) {
    perceived_.add_box(centre, {res, res}, 0.0, true);
    return;
  }
  const double side = std::min(res, kSmallBox);
  World small;
  small.add_box(hit, {side, side});
  // A return inside the chair's own footprint is noise: the chair is not colliding.
  if (!small.collides(footprint, pose)) perceived_.add_box(hit, {side, side}, 0.0, true);
}

std::vector<Cell> PerceivedMap::add_scan(const Scan& scan, const Footprint& footprint,
                                         const Pose2& pose) {
  std::vector<Cell> fresh;
  for (std::size_t k = 0; k < scan.points.size(); ++k) {
    const Cell c = hit_cell(scan, k, raw_);
    if (!raw_.in_bounds(c)) continue;
    const int idx = raw_.index(c);
    if (raw_.cells()[idx]) continue;
    if (!sensed_[idx]) {
      sensed_[idx] = 1;
      sensed_list_.push_back(c);
      fresh.push_back(c);
      if (subdivision_ == 1)
        add_sensed_box(raw_.cell_center(c), raw_.resolution(), scan.points[k], footprint, pose);
    }
    if (subdivision_ > 1) {
      // A hit in a map cell sensed before may still fall in a new finer cell.
      const Cell f = hit_cell(scan, k, fine_);
      if (!fine_.in_bounds(f) || fine_.blocked_unchecked(f.row, f.col)) continue;
      fine_.set_blocked(f, true);
      add_sensed_box(fine_.cell_center(f), fine_.resolution(), scan.points[k], footprint, pose);
    }
  }
  return fresh;
}

std::vector<Cell> PerceivedMap::inflate_sensed(const std::vector<Cell>& sensed, const Cell& goal,
                                               std::vector<Cell>* raised) {
  std::vector<Cell> fresh;
  if (!costs_.empty()) {
    const std::size_t first = raised ? raised->size() : 0;
    for (const Cell& s : sensed) stamp_costs(s, raised);
    if (raised) {
      for (std::size_t k = first; k < raised->size(); ++k)
        raised_mark_[raw_.index((*raised)[k])] = 0;
    }
  }
  for (const Cell& s : sensed) {
    for (const auto& [dr, dc] : kernel_) {
      const Cell c{s.row + dr, s.col + dc};
      if (!raw_.in_bounds(c)) continue;
      auto& v = cspace_.cells()[raw_.index(c)];
      if (v) continue;
      v = 1;
      fresh.push_back(c);
    }
    // A sensed cell that inflation had already blocked is news for the goal's lane, if any.
    if (s == goal) fresh.push_back(s);
  }
  return fresh;
}

}  // namespace chairnav
