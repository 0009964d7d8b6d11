#include "chairnav/footprint_search.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "chairnav/errors.hpp"

namespace chairnav {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSqrt2 = 1.41421356237309504880;
// Closed-set slack [m]: every geometric bound is widened by this much, so rounding can only make
// a check report a collision, never hide one.
constexpr double kEps = 1e-9;
constexpr float kInf = std::numeric_limits<float>::infinity();
// Added to the straight-line bound of a state the heuristic cannot reach: such states are kept
// (the heuristic is only a guide) but come after every state it can reach.
constexpr double kUnreachablePenalty = 1e6;

void require_int_range(int v, int lo, int hi, const char* name) {
  if (v < lo || v > hi) {
    throw InvalidArgument(std::string(name) + " must be in [" + std::to_string(lo) + ", " +
                          std::to_string(hi) + "], got " + std::to_string(v));
  }
}

// The x-extent of the convex polygon (n corners) within the closed strip y0 <= y <= y1; false when
// they do not meet. Extreme points of a convex set cut by a strip lie on its edges cut by the
// strip, so clipping each edge is enough.
bool strip_extent(const double* px, const double* py, int n, double y0, double y1, double& xlo,
                  double& xhi) {
  xlo = std::numeric_limits<double>::infinity();
  xhi = -xlo;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    const double ax = px[i], ay = py[i], bx = px[j], by = py[j];
    if (ay == by) {
      if (ay >= y0 && ay <= y1) {
        xlo = std::min({xlo, ax, bx});
        xhi = std::max({xhi, ax, bx});
      }
      continue;
    }
    const double ta = (y0 - ay) / (by - ay);
    const double tb = (y1 - ay) / (by - ay);
    const double tlo = std::max(0.0, std::min(ta, tb));
    const double thi = std::min(1.0, std::max(ta, tb));
    if (tlo > thi) continue;
    const double x0 = ax + tlo * (bx - ax);
    const double x1 = ax + thi * (bx - ax);
    xlo = std::min({xlo, x0, x1});
    xhi = std::max({xhi, x0, x1});
  }
  return xlo <= xhi;
}

// Squared 1-D distance transform (Felzenszwalb & Huttenlocher 2012) of f[0..n) into d.
void edt_1d(const double* f, int n, double* d, int* v, double* z) {
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  auto meet = [&](int q, int p) {
    return ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * q - 2.0 * p);
  };
  for (int q = 1; q < n; ++q) {
    double s = meet(q, v[k]);
    while (s <= z[k]) {  // z[0] = -inf ends the loop at k = 0
      --k;
      s = meet(q, v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = q - v[k];
    d[q] = dq * dq + f[v[k]];
  }
}

}  // namespace

void FootprintSearchParams::validate() const {
  require_int_range(headings, 4, 3600, "headings");
  require_int_range(max_expansions, 1, std::numeric_limits<int>::max(), "max_expansions");
  require_non_negative(step, "step");
  require_non_negative(min_turning_radius, "min_turning_radius");
  require_int_range(max_arc_bins, 0, headings / 4, "max_arc_bins");
  require_non_negative(turn_cost, "turn_cost");
  require_non_negative(pivot_cost, "pivot_cost");
  require_non_negative(clearance_cost, "clearance_cost");
  require_positive(clearance_ref, "clearance_ref");
  require_non_negative(soft_margin, "soft_margin");
  require_non_negative(soft_cost, "soft_cost");
  require_non_negative(goal_tolerance, "goal_tolerance");
  require_positive(window, "window");
  require_positive(sweep_margin, "sweep_margin");
  require_positive(escape_margin, "escape_margin");
  if (escape_margin > sweep_margin) {
    throw InvalidArgument("escape_margin must be at most sweep_margin (" +
                          format_number(sweep_margin) + "), got " + format_number(escape_margin));
  }
  require_non_negative(escape_distance, "escape_distance");
  require_finite(heuristic_weight, "heuristic_weight");
  if (heuristic_weight < 1.0) {
    throw InvalidArgument("heuristic_weight must be at least 1, got " +
                          format_number(heuristic_weight));
  }
  require_int_range(shot_interval, 0, std::numeric_limits<int>::max(), "shot_interval");
  require_int_range(collision_subdivision, 1, 16, "collision_subdivision");
}

FootprintSearch::FootprintSearch(const Footprint& footprint, const FootprintSearchParams& params)
    : footprint_(footprint), params_(params) {
  params_.validate();
  const bool circle = footprint_.shape() == Footprint::Shape::Circle;
  centre_offset_ = circle ? 0.0 : footprint_.offset();
  half_width_ = circle ? footprint_.radius() : 0.5 * footprint_.width();
  bin_ = 2.0 * kPi / params_.headings;
  cos_.resize(params_.headings);
  sin_.resize(params_.headings);
  for (int k = 0; k < params_.headings; ++k) {
    cos_[k] = std::cos(k * bin_);
    sin_[k] = std::sin(k * bin_);
  }
}

const OccupancyGrid& FootprintSearch::grid() const {
  if (!has_grid_) throw InvalidArgument("FootprintSearch has no grid: call set_grid() first");
  return lattice_;
}

const OccupancyGrid& FootprintSearch::collision_grid() const {
  grid();
  return grid_;
}

// ---------------------------------------------------------------------------------------------
// Collision geometry

bool FootprintSearch::blocked_in_row(int row, int c0, int c1) const {
  const std::int32_t* r = &row_counts_[static_cast<std::size_t>(row) * (grid_.cols() + 1)];
  return r[c1 + 1] - r[c0] > 0;
}

double FootprintSearch::edt_at(double x, double y) const {
  const int pc = static_cast<int>(std::floor((x - grid_.origin().x()) / res_)) + 1;
  const int pr = static_cast<int>(std::floor((y - grid_.origin().y()) / res_)) + 1;
  const int pcols = grid_.cols() + 2;
  if (pc < 0 || pr < 0 || pc >= pcols || pr >= grid_.rows() + 2) return -1.0;
  return edt_[static_cast<std::size_t>(pr) * pcols + pc];
}

double FootprintSearch::clearance_penalty(double x, double y, int k, double length) const {
  if (params_.clearance_cost <= 0.0 || length <= 0.0) return 0.0;
  const double d = edt_at(x + centre_offset_ * cos_[k], y + centre_offset_ * sin_[k]);
  if (d < 0.0) return 0.0;
  const double short_by = 1.0 - (d - half_width_) / params_.clearance_ref;
  return short_by <= 0.0 ? 0.0 : params_.clearance_cost * length * std::min(1.0, short_by);
}

bool FootprintSearch::hits_rows(double x, double y, double c, double s, double margin) const {
  const bool circle = footprint_.shape() == Footprint::Shape::Circle;
  double px[4], py[4];
  double ymin, ymax, cx = x, cy = y, rad = 0.0;
  if (circle) {
    rad = footprint_.radius() + margin;
    ymin = cy - rad;
    ymax = cy + rad;
  } else {
    const double hl = 0.5 * footprint_.length() + margin;
    const double hw = 0.5 * footprint_.width() + margin;
    const double off = footprint_.offset();
    const double bx[4] = {off - hl, off + hl, off + hl, off - hl};
    const double by[4] = {-hw, -hw, hw, hw};
    for (int i = 0; i < 4; ++i) {
      px[i] = x + c * bx[i] - s * by[i];
      py[i] = y + s * bx[i] + c * by[i];
    }
    ymin = std::min({py[0], py[1], py[2], py[3]});
    ymax = std::max({py[0], py[1], py[2], py[3]});
  }
  const double ox = grid_.origin().x(), oy = grid_.origin().y();
  const int r0 = static_cast<int>(std::floor((ymin - kEps - oy) / res_));
  const int r1 = static_cast<int>(std::floor((ymax + kEps - oy) / res_));
  if (r0 < 0 || r1 >= grid_.rows()) return true;  // leaves the grid
  for (int row = r0; row <= r1; ++row) {
    const double y0 = oy + row * res_ - kEps;
    const double y1 = oy + (row + 1) * res_ + kEps;
    double xlo, xhi;
    if (circle) {
      const double dy =
          (cy >= y0 && cy <= y1) ? 0.0 : std::min(std::abs(cy - y0), std::abs(cy - y1));
      if (dy > rad) continue;
      const double half = std::sqrt(rad * rad - dy * dy);
      xlo = cx - half;
      xhi = cx + half;
    } else if (!strip_extent(px, py, 4, y0, y1, xlo, xhi)) {
      continue;
    }
    const int c0 = static_cast<int>(std::floor((xlo - kEps - ox) / res_));
    const int c1 = static_cast<int>(std::floor((xhi + kEps - ox) / res_));
    if (c0 < 0 || c1 >= grid_.cols()) return true;
    if (blocked_in_row(row, c0, c1)) return true;
  }
  return false;
}

int FootprintSearch::quick_check(double x, double y, double c, double s, double margin) const {
  // Distance-field shortcuts about the footprint's centre P. The nearest blocked cell centre to
  // P's cell centre is e away; P lies within res/sqrt(2) of its cell centre and a blocked square
  // within res/sqrt(2) of its own centre.
  const double off = footprint_.offset();
  const double cx = x + c * off, cy = y + s * off;
  const double e = edt_at(cx, cy);
  if (e < 0.0) return 1;  // the centre is outside the grid
  double outer, inner;
  if (footprint_.shape() == Footprint::Shape::Circle) {
    outer = inner = footprint_.radius() + margin;
  } else {
    const double hl = 0.5 * footprint_.length() + margin;
    const double hw = 0.5 * footprint_.width() + margin;
    outer = std::sqrt(hl * hl + hw * hw);
    inner = std::min(hl, hw);
  }
  if (e - kSqrt2 * res_ > outer + kEps) return 0;
  // A blocked centre within `inner` of P lies inside the footprint.
  if (e + res_ / kSqrt2 < inner - kEps) return 1;
  if (footprint_.shape() == Footprint::Shape::Rectangle) {
    const double hl = 0.5 * footprint_.length() + margin;
    const double hw = 0.5 * footprint_.width() + margin;
    // A long rectangle also holds the discs of radius hw about the two points hl - hw before
    // and behind P on its axis: most poses beside a wall are rejected here, without the rows
    // (the fits-some-heading test of a cell no heading fits asks every heading).
    if (hl > hw) {
      for (const double along : {off - (hl - hw), off + (hl - hw)}) {
        if (edt_at(x + c * along, y + s * along) + res_ / kSqrt2 < hw - kEps) return 1;
      }
    }
    // Cut the rectangle into pieces about half as long as it is wide: each piece's disc is
    // little wider than the rectangle, so a chair beside a wall is still accepted at once
    // (pieces as long as wide accepted a pose only 1.3 half-widths from the wall).
    const int pieces = 2 * std::max(1, static_cast<int>(std::ceil(hl / hw - 1e-9)));
    const double piece = 2.0 * hl / pieces;
    const double radius = std::sqrt(0.25 * piece * piece + hw * hw);
    bool all_clear = true;
    for (int i = 0; i < pieces && all_clear; ++i) {
      const double along = off - hl + (i + 0.5) * piece;
      const double ei = edt_at(x + c * along, y + s * along);
      all_clear = ei - kSqrt2 * res_ > radius + kEps;
    }
    if (all_clear) return 0;
  }
  return -1;
}

bool FootprintSearch::hits(double x, double y, double c, double s, double margin) const {
  const int q = quick_check(x, y, c, s, margin);
  return q < 0 ? hits_rows(x, y, c, s, margin) : q == 1;
}

bool FootprintSearch::collides(const Pose2& pose, double margin) const {
  pose.validate("pose");
  require_non_negative(margin, "margin");
  grid();  // throws without a grid
  return hits(pose.x, pose.y, std::cos(pose.theta), std::sin(pose.theta), margin);
}

bool FootprintSearch::fits_uncached(int row, int col) const {
  // The distance field about the lattice cell's centre p: e from the centre of the collision
  // cell holding p (d0 from p) to the nearest blocked centre, and a blocked square reaches
  // res/sqrt(2) beyond its centre.
  const Vec2 p = lattice_.cell_center({row, col});
  const double e = edt_at(p.x(), p.y());
  if (e < 0.0) return false;
  const Vec2 pc = grid_.cell_center(grid_.world_to_cell(p));
  const double d0 = (p - pc).norm();
  if (e - d0 - res_ / kSqrt2 > footprint_.bounding_radius() + kEps) return true;
  double inner;  // the disc about the axle inside the footprint at every heading
  if (footprint_.shape() == Footprint::Shape::Circle) {
    inner = footprint_.radius();
  } else {
    inner = std::min(0.5 * footprint_.length() - std::abs(footprint_.offset()),
                     0.5 * footprint_.width());
  }
  if (inner > 0.0 && e + d0 < inner - kEps) return false;
  const int n = params_.headings;
  for (int i = 0; i < n; ++i) {
    const int k = (fit_hint_ + i) % n;
    // The distance-field shortcuts first; the exact per-heading cell mask when they cannot tell.
    const int q = quick_check(p.x(), p.y(), cos_[k], sin_[k], 0.0);
    if (q == 1) continue;
    if (q == 0 || fits_heading_at(row, col, k)) {
      fit_hint_ = k;
      return true;
    }
  }
  return false;
}

bool FootprintSearch::fits_heading_at(int row, int col, int k) const {
  const int r0 = row * sub_, c0 = col * sub_;
  for (const Span& sp : masks_[k]) {
    const int rr = r0 + sp.drow;
    const int a = c0 + sp.dcol0;
    const int b = c0 + sp.dcol1;
    if (rr < 0 || rr >= grid_.rows() || a < 0 || b >= grid_.cols()) return false;
    if (blocked_in_row(rr, a, b)) return false;
  }
  return true;
}

void FootprintSearch::build_masks() {
  // The lattice centre lies (sub_ / 2, sub_ / 2) raster cells from its first raster cell's corner.
  const double cx = 0.5 * sub_ * res_, cy = cx;
  masks_.assign(params_.headings, {});
  for (int k = 0; k < params_.headings; ++k) {
    if (footprint_.shape() == Footprint::Shape::Circle) {
      const double rad = footprint_.radius();
      const int r0 = static_cast<int>(std::floor((cy - rad - kEps) / res_));
      const int r1 = static_cast<int>(std::floor((cy + rad + kEps) / res_));
      for (int dr = r0; dr <= r1; ++dr) {
        const double y0 = dr * res_ - cy - kEps, y1 = (dr + 1) * res_ - cy + kEps;
        const double dy = (y0 <= 0.0 && y1 >= 0.0) ? 0.0 : std::min(std::abs(y0), std::abs(y1));
        if (dy > rad) continue;
        const double half = std::sqrt(rad * rad - dy * dy);
        masks_[k].push_back({dr, static_cast<int>(std::floor((cx - half - kEps) / res_)),
                             static_cast<int>(std::floor((cx + half + kEps) / res_))});
      }
      continue;
    }
    const double hl = 0.5 * footprint_.length(), hw = 0.5 * footprint_.width();
    const double off = footprint_.offset();
    const double bx[4] = {off - hl, off + hl, off + hl, off - hl};
    const double by[4] = {-hw, -hw, hw, hw};
    double px[4], py[4];
    for (int i = 0; i < 4; ++i) {
      px[i] = cos_[k] * bx[i] - sin_[k] * by[i];
      py[i] = sin_[k] * bx[i] + cos_[k] * by[i];
    }
    const double ymin = std::min({py[0], py[1], py[2], py[3]});
    const double ymax = std::max({py[0], py[1], py[2], py[3]});
    const int r0 = static_cast<int>(std::floor((cy + ymin - kEps) / res_));
    const int r1 = static_cast<int>(std::floor((cy + ymax + kEps) / res_));
    for (int dr = r0; dr <= r1; ++dr) {
      double xlo, xhi;
      if (!strip_extent(px, py, 4, dr * res_ - cy - kEps, (dr + 1) * res_ - cy + kEps, xlo, xhi)) {
        continue;
      }
      masks_[k].push_back({dr, static_cast<int>(std::floor((cx + xlo - kEps) / res_)),
                           static_cast<int>(std::floor((cx + xhi + kEps) / res_))});
    }
  }
}

bool FootprintSearch::fits_some_heading(const Cell& c) const {
  grid().check_in_bounds(c, "cell");
  return fits_cell(c.row, c.col);
}

bool FootprintSearch::fits_cell(int row, int col) const {
  std::uint8_t& f = fits_[static_cast<std::size_t>(row) * lattice_.cols() + col];
  if (f == 0) f = fits_uncached(row, col) ? 1 : 2;
  return f == 1;
}

// ---------------------------------------------------------------------------------------------
// Grid set-up

void FootprintSearch::compute_row_counts(int row) {
  const int cols = grid_.cols();
  std::int32_t* r = &row_counts_[static_cast<std::size_t>(row) * (cols + 1)];
  r[0] = 0;
  for (int col = 0; col < cols; ++col) r[col + 1] = r[col] + (grid_.blocked_unchecked(row, col));
}

void FootprintSearch::compute_distance_field() {
  const int pr = grid_.rows() + 2, pc = grid_.cols() + 2;
  const double big = 1e20;
  std::vector<double> f(static_cast<std::size_t>(pr) * pc);
  for (int r = 0; r < pr; ++r) {
    for (int c = 0; c < pc; ++c) {
      const bool ring = r == 0 || c == 0 || r == pr - 1 || c == pc - 1;
      f[static_cast<std::size_t>(r) * pc + c] =
          (ring || grid_.blocked_unchecked(r - 1, c - 1)) ? 0.0 : big;
    }
  }
  const int n = std::max(pr, pc);
  std::vector<double> line(n), out(n), z(n + 1);
  std::vector<int> v(n);
  for (int c = 0; c < pc; ++c) {  // columns
    for (int r = 0; r < pr; ++r) line[r] = f[static_cast<std::size_t>(r) * pc + c];
    edt_1d(line.data(), pr, out.data(), v.data(), z.data());
    for (int r = 0; r < pr; ++r) f[static_cast<std::size_t>(r) * pc + c] = out[r];
  }
  edt_.assign(static_cast<std::size_t>(pr) * pc, 0.0f);
  for (int r = 0; r < pr; ++r) {  // rows
    double* row = &f[static_cast<std::size_t>(r) * pc];
    edt_1d(row, pc, out.data(), v.data(), z.data());
    for (int c = 0; c < pc; ++c) {
      edt_[static_cast<std::size_t>(r) * pc + c] =
          static_cast<float>(std::min(std::sqrt(out[c]) * res_, cap_));
    }
  }
}

FootprintSearch::Primitive FootprintSearch::make_primitive(int dk, double length, double cost,
                                                           double m) const {
  double rho;  // bounding radius of the grown footprint about the axle
  if (footprint_.shape() == Footprint::Shape::Circle) {
    rho = footprint_.radius() + m;
  } else {
    rho = std::hypot(std::abs(footprint_.offset()) + 0.5 * footprint_.length() + m,
                     0.5 * footprint_.width() + m);
  }
  const double dth = dk * bin_;
  // No point of the chair moves more than length + rho * |dth| over the primitive (constant
  // speed and turn rate), so n equal parts of at most 2 m each leave every pose in between within
  // m of a checked one.
  const double travel = length + rho * std::abs(dth);
  const int n = std::max(1, static_cast<int>(std::ceil(travel / (2.0 * m) - 1e-12)));
  Primitive p;
  p.dk = dk;
  p.cost = cost;
  p.length = length;
  p.samples = n;
  p.margin = m;
  p.world.resize(static_cast<std::size_t>(params_.headings) * n);
  for (int i = 1; i <= n; ++i) {
    const double t = double(i) / n;
    const double a = t * dth;
    double bx, by;
    if (length == 0.0) {
      bx = by = 0.0;
    } else if (dk == 0) {
      bx = t * length;
      by = 0.0;
    } else {
      const double radius = length / dth;  // signed
      bx = radius * std::sin(a);
      by = radius * (1.0 - std::cos(a));
    }
    for (int k = 0; k < params_.headings; ++k) {
      const double th = k * bin_;
      p.world[static_cast<std::size_t>(k) * n + (i - 1)] = {cos_[k] * bx - sin_[k] * by,
                                                            sin_[k] * bx + cos_[k] * by,
                                                            std::cos(th + a), std::sin(th + a)};
    }
  }
  if (length != 0.0 || dk != 0) {
    // The end heading exactly on its bin (the samples above drift by rounding).
    const int n1 = n - 1;
    for (int k = 0; k < params_.headings; ++k) {
      const int k2 = ((k + dk) % params_.headings + params_.headings) % params_.headings;
      Sample& e = p.world[static_cast<std::size_t>(k) * n + n1];
      e.c = cos_[k2];
      e.s = sin_[k2];
    }
  }
  return p;
}

void FootprintSearch::build_primitives() {
  step_ = params_.step > 0.0 ? params_.step : kSqrt2 * lres_;
  auto build = [&](double m, std::vector<Primitive>& out) {
    out.clear();
    out.push_back(make_primitive(0, step_, step_, m));
    for (int n = 1; n <= params_.max_arc_bins; ++n) {
      const double radius = step_ / (n * bin_);
      if (radius < params_.min_turning_radius) break;
      const double cost = step_ * (1.0 + params_.turn_cost);
      out.push_back(make_primitive(n, step_, cost, m));
      out.push_back(make_primitive(-n, step_, cost, m));
    }
    out.push_back(make_primitive(1, 0.0, params_.pivot_cost, m));
    out.push_back(make_primitive(-1, 0.0, params_.pivot_cost, m));
  };
  build(params_.sweep_margin, primitives_);
  build(params_.escape_margin, escape_primitives_);
}

void FootprintSearch::set_grid(const OccupancyGrid& obstacles) {
  const int n = params_.collision_subdivision;
  if (obstacles.rows() % n != 0 || obstacles.cols() % n != 0) {
    throw InvalidArgument(
        "obstacles: a " + std::to_string(obstacles.rows()) + " x " +
        std::to_string(obstacles.cols()) +
        " grid does not split into whole lattice cells of collision_subdivision " +
        std::to_string(n) + " x " + std::to_string(n) + " cells");
  }
  grid_ = obstacles;
  res_ = grid_.resolution();
  sub_ = n;
  lres_ = res_ * n;
  lattice_ = OccupancyGrid(grid_.rows() / n, grid_.cols() / n, lres_, grid_.origin());
  for (int r = 0; r < grid_.rows(); ++r) {
    for (int c = 0; c < grid_.cols(); ++c) {
      if (grid_.blocked_unchecked(r, c)) lattice_.set_blocked({r / n, c / n}, true);
    }
  }
  // Distances beyond every shortcut threshold are never needed exactly.
  const double m = params_.sweep_margin;
  double outer = footprint_.shape() == Footprint::Shape::Circle
                     ? footprint_.radius() + m
                     : std::hypot(0.5 * footprint_.length() + m, 0.5 * footprint_.width() + m);
  cap_ = std::max(outer, footprint_.bounding_radius()) + 3.0 * res_;
  // The clearance penalty reads distances up to the half width plus clearance_ref.
  cap_ = std::max(cap_, half_width_ + params_.clearance_ref + res_);
  row_counts_.assign(static_cast<std::size_t>(grid_.rows()) * (grid_.cols() + 1), 0);
  for (int r = 0; r < grid_.rows(); ++r) compute_row_counts(r);
  compute_distance_field();
  fits_.assign(lattice_.size(), 0);
  build_masks();
  build_primitives();
  has_grid_ = true;
}

void FootprintSearch::update_cells(const std::vector<Cell>& cells) {
  grid();
  for (const Cell& c : cells) grid_.check_in_bounds(c, "cell");
  const int pc = grid_.cols() + 2;
  const int reach = static_cast<int>(std::ceil(cap_ / res_));
  const int fit_reach = static_cast<int>(std::ceil(footprint_.bounding_radius() / lres_)) + 2;
  std::vector<int> dirty_rows;
  for (const Cell& c : cells) {
    if (grid_.blocked_unchecked(c.row, c.col)) continue;
    grid_.set_blocked(c, true);
    lattice_.set_blocked({c.row / sub_, c.col / sub_}, true);
    dirty_rows.push_back(c.row);
    // Distances only shrink; within the cap the new cell is the only candidate to check.
    for (int dr = -reach; dr <= reach; ++dr) {
      const int r = c.row + 1 + dr;
      if (r < 0 || r >= grid_.rows() + 2) continue;
      for (int dc = -reach; dc <= reach; ++dc) {
        const int cc = c.col + 1 + dc;
        if (cc < 0 || cc >= pc) continue;
        float& e = edt_[static_cast<std::size_t>(r) * pc + cc];
        const float d = static_cast<float>(std::min(std::hypot(dr, dc) * res_, cap_));
        if (d < e) e = d;
      }
    }
    for (int dr = -fit_reach; dr <= fit_reach; ++dr) {
      const int r = c.row / sub_ + dr;
      if (r < 0 || r >= lattice_.rows()) continue;
      for (int dc = -fit_reach; dc <= fit_reach; ++dc) {
        const int cc = c.col / sub_ + dc;
        if (cc < 0 || cc >= lattice_.cols()) continue;
        fits_[static_cast<std::size_t>(r) * lattice_.cols() + cc] = 0;
      }
    }
  }
  std::sort(dirty_rows.begin(), dirty_rows.end());
  dirty_rows.erase(std::unique(dirty_rows.begin(), dirty_rows.end()), dirty_rows.end());
  for (int r : dirty_rows) compute_row_counts(r);
}

// ---------------------------------------------------------------------------------------------
// Search

bool FootprintSearch::sweep_free(double x, double y, int k, const Primitive& p) const {
  const Sample* s = &p.world[static_cast<std::size_t>(k) * p.samples];
  for (int i = 0; i < p.samples; ++i) {
    if (hits(x + s[i].dx, y + s[i].dy, s[i].c, s[i].s, p.margin)) return false;
  }
  return true;
}

bool FootprintSearch::try_shot(const Node& from, const Vec2& goal, double& cost) const {
  const int n = params_.headings;
  const double gx = goal.x() - from.x, gy = goal.y() - from.y;
  const double dist = std::hypot(gx, gy);
  const int b = ((static_cast<int>(std::lround(std::atan2(gy, gx) / bin_)) % n) + n) % n;
  // The straight at heading b must pass within tolerance of the goal.
  const double along = gx * cos_[b] + gy * sin_[b];
  const double lateral = std::abs(-gx * sin_[b] + gy * cos_[b]);
  const double tol = params_.goal_tolerance;
  if (lateral > tol || along < -tol) return false;
  shot_.clear();
  cost = 0.0;
  int k = from.bin;
  const int diff = ((b - k) % n + n) % n;
  const int dir = diff <= n / 2 ? 1 : -1;
  const int turns = dir > 0 ? diff : n - diff;
  const Primitive& pivot = pivot_of(primitives_, dir);
  for (int i = 0; i < turns; ++i) {
    if (!sweep_free(from.x, from.y, k, pivot)) return false;
    k = ((k + dir) % n + n) % n;
    shot_.emplace_back(from.x, from.y, k * bin_);
    cost += params_.pivot_cost;
  }
  const Primitive& straight = primitives_[0];
  double x = from.x, y = from.y;
  const int steps_max = static_cast<int>(std::ceil(dist / step_)) + 1;
  for (int i = 0; i < steps_max; ++i) {
    if (std::hypot(goal.x() - x, goal.y() - y) <= tol) return true;
    if (!sweep_free(x, y, k, straight)) return false;
    x += step_ * cos_[k];
    y += step_ * sin_[k];
    shot_.emplace_back(x, y, k * bin_);
    cost += step_;
  }
  return std::hypot(goal.x() - x, goal.y() - y) <= tol;
}

FootprintPath FootprintSearch::plan(const Pose2& start, const Vec2& goal,
                                    const std::vector<float>* heuristic) const {
  return search(start, goal, heuristic, false);
}

FootprintPath FootprintSearch::plan_tight(const Pose2& start, const Vec2& goal) const {
  return search(start, goal, nullptr, true);
}

FootprintPath FootprintSearch::search(const Pose2& start, const Vec2& goal,
                                      const std::vector<float>* heuristic,
                                      bool tight_everywhere) const {
  start_job(start, goal, heuristic, tight_everywhere);
  run_job(std::numeric_limits<std::size_t>::max());
  job_.active = false;
  return std::move(job_.out);
}

void FootprintSearch::begin(const Pose2& start, const Vec2& goal,
                            const std::vector<float>* heuristic) {
  start_job(start, goal, heuristic, false);
}

void FootprintSearch::begin_tight(const Pose2& start, const Vec2& goal) {
  start_job(start, goal, nullptr, true);
}

bool FootprintSearch::resume(std::size_t budget) {
  if (!job_.active) throw InvalidArgument("resume: no search begun");
  return run_job(budget);
}

FootprintPath FootprintSearch::take() {
  if (!job_.active || !job_.done) throw InvalidArgument("take: the search has not ended");
  job_.active = false;
  return std::move(job_.out);
}

long long FootprintSearch::job_cell(double x, double y) const {
  const Job& j = job_;
  const int c = static_cast<int>(std::floor((x - lattice_.origin().x()) / lres_));
  const int r = static_cast<int>(std::floor((y - lattice_.origin().y()) / lres_));
  if (c < j.wc0 || c > j.wc1 || r < j.wr0 || r > j.wr1) return -1;
  return static_cast<long long>(r - j.wr0) * j.wcols + (c - j.wc0);
}

// The 2-D Dijkstra from the goal region over fitting cells, 8-connected [m], run lazily: it
// settles only as far as the cell asked about needs (a cell's distance is final once the queue
// holds none shorter), so the first plan on a grid tests only the cells near enough to the goal
// for whether the chair fits there, not the whole window. The values read are those of the whole
// run, in the same order: the search is the same.
void FootprintSearch::settle(long long cell) const {
  const Job& j = job_;
  const float straight = static_cast<float>(lres_), diag = static_cast<float>(kSqrt2 * lres_);
  while (!dijkstra_heap_.empty() && -dijkstra_heap_.front().first < h2d_[cell]) {
    std::pop_heap(dijkstra_heap_.begin(), dijkstra_heap_.end());
    const auto [negd, i] = dijkstra_heap_.back();
    dijkstra_heap_.pop_back();
    const float d = -negd;
    if (d > h2d_[i]) continue;
    const int r = i / j.wcols, c = i % j.wcols;
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        if (dr == 0 && dc == 0) continue;
        const int nr = r + dr, nc = c + dc;
        if (nr < 0 || nr >= j.wrows || nc < 0 || nc >= j.wcols) continue;
        const std::int32_t k = nr * j.wcols + nc;
        const float nd = d + ((dr != 0 && dc != 0) ? diag : straight);
        if (nd >= h2d_[k]) continue;
        if (!fits_cell(nr + j.wr0, nc + j.wc0)) continue;
        h2d_[k] = nd;
        dijkstra_heap_.emplace_back(-nd, k);
        std::push_heap(dijkstra_heap_.begin(), dijkstra_heap_.end());
      }
    }
  }
}

double FootprintSearch::h_of(double x, double y, long long cell) const {
  const Vec2& goal = job_.goal;
  const double lb = std::max(0.0, std::hypot(goal.x() - x, goal.y() - y) - params_.goal_tolerance);
  settle(cell);
  const float hc = h2d_[cell];
  if (!(hc < kInf)) return lb + kUnreachablePenalty;
  return std::max(lb, static_cast<double>(hc));
}

namespace {
// std heaps are max-heaps: "a after b". Lower f first, then larger g, then older node.
template <class E>
bool heap_less(const E& a, const E& b) {
  if (a.f != b.f) return a.f > b.f;
  if (a.g != b.g) return a.g < b.g;
  return a.node > b.node;
}
}  // namespace

void FootprintSearch::push(double x, double y, int k, double g, std::int32_t parent) const {
  const long long cell = job_cell(x, y);
  if (cell < 0) return;
  const std::size_t st = static_cast<std::size_t>(cell) * params_.headings + k;
  std::int32_t id;
  if (state_stamp_[st] == stamp_) {
    id = state_node_[st];
    Node& nd = nodes_[id];
    if (nd.closed || g >= nd.g) return;
    nd = {x, y, g, parent, k, false};
  } else {
    id = static_cast<std::int32_t>(nodes_.size());
    nodes_.push_back({x, y, g, parent, k, false});
    state_stamp_[st] = stamp_;
    state_node_[st] = id;
  }
  heap_.push_back({g + params_.heuristic_weight * h_of(x, y, cell), g, id});
  std::push_heap(heap_.begin(), heap_.end(), heap_less<QueueEntry>);
}

void FootprintSearch::start_job(const Pose2& start, const Vec2& goal,
                                const std::vector<float>* heuristic, bool tight_everywhere) const {
  const auto t0 = std::chrono::steady_clock::now();
  job_.active = false;  // a search begun and not taken is dropped
  grid();
  start.validate("start");
  require_finite(goal.x(), "goal x");
  require_finite(goal.y(), "goal y");
  if (heuristic != nullptr && heuristic->size() != lattice_.size()) {
    throw InvalidArgument("heuristic has " + std::to_string(heuristic->size()) +
                          " values, the grid " + std::to_string(lattice_.size()) + " cells");
  }
  Job& j = job_;
  j.active = true;
  j.done = false;
  j.start = start;
  j.goal = goal;
  j.out = FootprintPath{};
  j.out.poses.clear();
  auto finish = [&](const char* reason) {
    j.out.found = false;
    j.out.reason = reason;
    j.out.pinned = j.out.reason.rfind("start pose", 0) == 0;
    j.out.compute_time =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    j.done = true;
  };
  if (collides(start)) return finish("start pose collides");

  const int n = params_.headings;
  const int rows = lattice_.rows(), cols = lattice_.cols();
  const double tol = params_.goal_tolerance;
  const double ox = lattice_.origin().x(), oy = lattice_.origin().y();
  const double res = lres_;  // the lattice's cells from here on

  // The search window [m] -> cells.
  const double rho = footprint_.bounding_radius();
  const double midx = 0.5 * (start.x + goal.x()), midy = 0.5 * (start.y + goal.y());
  const double half_x = 0.5 * std::max(params_.window, std::abs(goal.x() - start.x) + 2 * rho);
  const double half_y = 0.5 * std::max(params_.window, std::abs(goal.y() - start.y) + 2 * rho);
  j.wc0 = std::max(0, static_cast<int>(std::floor((midx - half_x - ox) / res)));
  j.wc1 = std::min(cols - 1, static_cast<int>(std::floor((midx + half_x - ox) / res)));
  j.wr0 = std::max(0, static_cast<int>(std::floor((midy - half_y - oy) / res)));
  j.wr1 = std::min(rows - 1, static_cast<int>(std::floor((midy + half_y - oy) / res)));
  j.wcols = j.wc1 - j.wc0 + 1;
  j.wrows = j.wr1 - j.wr0 + 1;
  const std::size_t wcells = static_cast<std::size_t>(j.wrows) * j.wcols;

  // The goal region: window cells within tolerance whose centre fits the chair.
  if (h2d_.size() < wcells) {
    h2d_.resize(wcells);
  }
  std::fill(h2d_.begin(), h2d_.begin() + wcells, kInf);
  dijkstra_heap_.clear();
  {
    const int gc0 = std::max(j.wc0, static_cast<int>(std::floor((goal.x() - tol - ox) / res)));
    const int gc1 = std::min(j.wc1, static_cast<int>(std::floor((goal.x() + tol - ox) / res)));
    const int gr0 = std::max(j.wr0, static_cast<int>(std::floor((goal.y() - tol - oy) / res)));
    const int gr1 = std::min(j.wr1, static_cast<int>(std::floor((goal.y() + tol - oy) / res)));
    for (int r = gr0; r <= gr1; ++r) {
      for (int c = gc0; c <= gc1; ++c) {
        const Vec2 cc = lattice_.cell_center({r, c});
        if (std::hypot(cc.x() - goal.x(), cc.y() - goal.y()) > tol) continue;
        if (!fits_cell(r, c)) continue;
        const std::int32_t i = (r - j.wr0) * j.wcols + (c - j.wc0);
        h2d_[i] = 0.0f;
        dijkstra_heap_.emplace_back(-0.0f, i);
      }
    }
  }
  if (dijkstra_heap_.empty()) return finish("goal region has no free pose");
  if (heuristic == nullptr) {
    std::make_heap(dijkstra_heap_.begin(), dijkstra_heap_.end());  // max-heap of -cost
  } else {
    dijkstra_heap_.clear();
    for (int r = 0; r < j.wrows; ++r) {
      for (int c = 0; c < j.wcols; ++c) {
        h2d_[static_cast<std::size_t>(r) * j.wcols + c] =
            (*heuristic)[static_cast<std::size_t>(r + j.wr0) * cols + (c + j.wc0)];
      }
    }
  }

  // Lattice state tables (grown, never cleared: a stamp marks this plan's entries).
  const std::size_t states = wcells * n;
  if (state_node_.size() < states) {
    state_node_.resize(states);
    state_stamp_.resize(states, 0);
  }
  if (++stamp_ == 0) {  // wrapped: forget every old stamp
    std::fill(state_stamp_.begin(), state_stamp_.end(), 0);
    stamp_ = 1;
  }
  nodes_.clear();
  heap_.clear();

  // A start already within the sweep margin of an obstacle escapes at escape_margin: one where
  // the footprint comes that close, or whose turn to its nearest heading bins does.
  j.tight = tight_everywhere || hits(start.x, start.y, std::cos(start.theta), std::sin(start.theta),
                                     params_.sweep_margin);
  j.escape2 = tight_everywhere ? std::numeric_limits<double>::infinity()
                               : params_.escape_distance * params_.escape_distance;
  // Roots: the start pivoted to the nearest heading bins (both neighbours of an off-bin start).
  auto push_roots = [&](bool escaping) {
    const double margin = escaping ? params_.escape_margin : params_.sweep_margin;
    const Primitive& pivot = pivot_of(escaping ? escape_primitives_ : primitives_, 1);
    const double th = wrap_angle(start.theta);
    const double kb = th / bin_;
    const int lo = static_cast<int>(std::floor(kb));
    for (int kk : {static_cast<int>(std::lround(kb)), lo, lo + 1}) {
      const int k = ((kk % n) + n) % n;
      const double turn = std::remainder(k * bin_ - th, 2.0 * kPi);
      // Check the pivot from the start heading to bin k with the same spacing as a pivot step.
      const int parts =
          std::max(1, static_cast<int>(std::ceil(std::abs(turn) / bin_ * pivot.samples)));
      bool ok = true;
      for (int i = 0; i <= parts && ok; ++i) {
        const double a = th + turn * i / parts;
        ok = !hits(start.x, start.y, std::cos(a), std::sin(a), margin);
      }
      if (!ok) continue;
      push(start.x, start.y, k, params_.pivot_cost * std::abs(turn) / bin_, -1);
    }
  };
  push_roots(j.tight);
  if (heap_.empty() && !j.tight && params_.escape_margin < params_.sweep_margin) {
    j.tight = true;
    push_roots(true);
  }
  if (heap_.empty()) {
    return finish(j.tight ? "start pose has no free motion: obstacles within escape_margin of "
                            "the footprint"
                          : "start pose has no free motion: obstacles within sweep_margin of "
                            "the footprint");
  }
  j.out.compute_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool FootprintSearch::run_job(std::size_t budget) const {
  Job& j = job_;
  if (j.done) return true;
  const auto t0 = std::chrono::steady_clock::now();
  FootprintPath& out = j.out;
  auto finish = [&](const char* reason) {
    if (reason != nullptr) {
      out.found = false;
      out.reason = reason;
      out.poses.clear();
    }
    out.compute_time +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    j.done = true;
    return true;
  };
  const int n = params_.headings;
  const double tol = params_.goal_tolerance;
  const Pose2& start = j.start;
  const Vec2& goal = j.goal;
  std::int32_t goal_node = -1;
  bool via_shot = false;
  double shot_cost = 0.0;
  std::size_t spent = 0;
  while (!heap_.empty()) {
    if (spent >= budget) {  // this slice's share is used up: the queue waits for the next
      out.compute_time +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      return false;
    }
    std::pop_heap(heap_.begin(), heap_.end(), heap_less<QueueEntry>);
    const QueueEntry top = heap_.back();
    heap_.pop_back();
    if (nodes_[top.node].closed || top.g != nodes_[top.node].g) continue;  // stale entry
    nodes_[top.node].closed = true;
    const Node cur = nodes_[top.node];
    ++out.expanded;
    ++spent;
    if (std::hypot(goal.x() - cur.x, goal.y() - cur.y) <= tol) {
      goal_node = top.node;
      break;
    }
    if (params_.shot_interval > 0 &&
        (out.expanded == 1 || out.expanded % params_.shot_interval == 0) &&
        try_shot(cur, goal, shot_cost)) {
      goal_node = top.node;
      via_shot = true;
      break;
    }
    if (out.expanded >= static_cast<std::size_t>(params_.max_expansions)) {
      out.reason = "expansion cap " + std::to_string(params_.max_expansions) + " reached";
      return finish(nullptr);
    }
    const bool escaping =
        j.tight &&
        (cur.x - start.x) * (cur.x - start.x) + (cur.y - start.y) * (cur.y - start.y) <= j.escape2;
    for (const Primitive& p : escaping ? escape_primitives_ : primitives_) {
      const Sample& e = p.world[static_cast<std::size_t>(cur.bin) * p.samples + p.samples - 1];
      const double nx = cur.x + e.dx, ny = cur.y + e.dy;
      const int nk = ((cur.bin + p.dk) % n + n) % n;
      const double g = cur.g + p.cost + clearance_penalty(nx, ny, nk, p.length);
      // Cheap rejections before the collision check.
      const long long cell = job_cell(nx, ny);
      if (cell < 0) continue;
      const std::size_t st = static_cast<std::size_t>(cell) * n + nk;
      if (state_stamp_[st] == stamp_) {
        const Node& old = nodes_[state_node_[st]];
        if (old.closed || g >= old.g) continue;
      }
      if (!sweep_free(cur.x, cur.y, cur.bin, p)) continue;
      const double soft =
          (params_.soft_cost > 0.0 && p.length > 0.0 && hits(nx, ny, e.c, e.s, params_.soft_margin))
              ? params_.soft_cost * p.length
              : 0.0;
      push(nx, ny, nk, g + soft, top.node);
    }
  }
  if (goal_node < 0) return finish("exhausted: no way through");

  out.found = true;
  out.cost = nodes_[goal_node].g + (via_shot ? shot_cost : 0.0);
  for (std::int32_t i = goal_node; i >= 0; i = nodes_[i].parent) {
    out.poses.emplace_back(nodes_[i].x, nodes_[i].y, nodes_[i].bin * bin_);
  }
  std::reverse(out.poses.begin(), out.poses.end());
  if (std::abs(std::remainder(out.poses.front().theta - start.theta, 2.0 * kPi)) > 0.0) {
    out.poses.insert(out.poses.begin(), start);
  } else {
    out.poses.front() = start;
  }
  if (via_shot) out.poses.insert(out.poses.end(), shot_.begin(), shot_.end());
  for (std::size_t i = 1; i < out.poses.size(); ++i) {
    out.poses[i].theta = wrap_angle(out.poses[i].theta);
  }
  return finish(nullptr);
}

}  // namespace chairnav
