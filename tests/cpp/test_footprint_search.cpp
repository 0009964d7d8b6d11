// FootprintSearch: exact-conservative collision checks against a brute-force polygon/square test,
// doors and gaps whose answer is known by construction, and the contract.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <random>
#include <string>
#include <vector>

#include "chairnav/errors.hpp"
#include "chairnav/footprint_search.hpp"
#include "chairnav/world.hpp"
#include "test_support.hpp"

namespace chairnav {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Box {
  double x0, x1, y0, y1;
};

// A grid that is blocked everywhere except the cells whose square lies inside one of `free`.
OccupancyGrid carve(double width, double height, double res, const std::vector<Box>& free) {
  const int cols = static_cast<int>(std::lround(width / res));
  const int rows = static_cast<int>(std::lround(height / res));
  OccupancyGrid g(rows, cols, res);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double x0 = c * res, x1 = x0 + res, y0 = r * res, y1 = y0 + res;
      bool inside = false;
      for (const Box& b : free) {
        inside = inside ||
                 (x0 >= b.x0 - 1e-9 && x1 <= b.x1 + 1e-9 && y0 >= b.y0 - 1e-9 && y1 <= b.y1 + 1e-9);
      }
      g.set_blocked({r, c}, !inside);
    }
  }
  return g;
}

// --- brute force ---------------------------------------------------------------------------

// Closed convex polygon vs closed axis-aligned square: separating axis theorem over the square's
// axes and the polygon's edge normals.
bool polygon_meets_square(const std::vector<Vec2>& poly, double x0, double y0, double side) {
  const Vec2 sq[4] = {{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}};
  std::vector<Vec2> axes = {{1, 0}, {0, 1}};
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 e = poly[(i + 1) % poly.size()] - poly[i];
    axes.emplace_back(-e.y(), e.x());
  }
  for (const Vec2& a : axes) {
    double pmin = 1e300, pmax = -1e300, smin = 1e300, smax = -1e300;
    for (const Vec2& p : poly) {
      pmin = std::min(pmin, a.dot(p));
      pmax = std::max(pmax, a.dot(p));
    }
    for (const Vec2& p : sq) {
      smin = std::min(smin, a.dot(p));
      smax = std::max(smax, a.dot(p));
    }
    if (pmax < smin || smax < pmin) return false;
  }
  return true;
}

bool disc_meets_square(const Vec2& c, double radius, double x0, double y0, double side) {
  const double dx = std::max({x0 - c.x(), 0.0, c.x() - (x0 + side)});
  const double dy = std::max({y0 - c.y(), 0.0, c.y() - (y0 + side)});
  return dx * dx + dy * dy <= radius * radius;
}

// Footprint at `pose` overlaps a blocked square (closed) or leaves the grid: checked against
// every cell of the grid, no shortcuts.
bool brute_collides(const Footprint& fp, const OccupancyGrid& g, const Pose2& pose,
                    double grow = 0.0) {
  const double res = g.resolution();
  const Vec2 o = g.origin();
  const double gx1 = o.x() + g.cols() * res, gy1 = o.y() + g.rows() * res;
  std::vector<Vec2> poly;
  double xmin, xmax, ymin, ymax;
  if (fp.shape() == Footprint::Shape::Circle) {
    const double r = fp.radius() + grow;
    xmin = pose.x - r, xmax = pose.x + r, ymin = pose.y - r, ymax = pose.y + r;
  } else {
    const double hl = 0.5 * fp.length() + grow, hw = 0.5 * fp.width() + grow;
    for (const Vec2& b : {Vec2(fp.offset() - hl, -hw), Vec2(fp.offset() + hl, -hw),
                          Vec2(fp.offset() + hl, hw), Vec2(fp.offset() - hl, hw)}) {
      poly.push_back(pose.transform(b));
    }
    xmin = ymin = 1e300;
    xmax = ymax = -1e300;
    for (const Vec2& p : poly) {
      xmin = std::min(xmin, p.x()), xmax = std::max(xmax, p.x());
      ymin = std::min(ymin, p.y()), ymax = std::max(ymax, p.y());
    }
  }
  if (xmin < o.x() || ymin < o.y() || xmax > gx1 || ymax > gy1) return true;
  const int r0 = std::max(0, static_cast<int>((ymin - o.y()) / res) - 1);
  const int r1 = std::min(g.rows() - 1, static_cast<int>((ymax - o.y()) / res) + 1);
  const int c0 = std::max(0, static_cast<int>((xmin - o.x()) / res) - 1);
  const int c1 = std::min(g.cols() - 1, static_cast<int>((xmax - o.x()) / res) + 1);
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      if (!g.blocked_unchecked(r, c)) continue;
      const double x0 = o.x() + c * res, y0 = o.y() + r * res;
      if (x0 > xmax || x0 + res < xmin || y0 > ymax || y0 + res < ymin) continue;
      const bool meets = fp.shape() == Footprint::Shape::Circle
                             ? disc_meets_square(pose.position(), fp.radius() + grow, x0, y0, res)
                             : polygon_meets_square(poly, x0, y0, res);
      if (meets) return true;
    }
  }
  return false;
}

// Every pose along the path, primitives interpolated finely (pivots on the spot, arcs of
// constant curvature through consecutive poses), is free by brute force.
void expect_path_free(const Footprint& fp, const OccupancyGrid& g, const FootprintPath& path) {
  ASSERT_FALSE(path.poses.empty());
  for (std::size_t i = 0; i + 1 < path.poses.size(); ++i) {
    const Pose2 a = path.poses[i], b = path.poses[i + 1];
    const double dth = angle_difference(b.theta, a.theta);
    const double chord = std::hypot(b.x - a.x, b.y - a.y);
    ASSERT_LT(chord, 0.2) << "pose " << i << " jumps " << chord << " m";
    const int parts = 1 + static_cast<int>(std::max(chord / 0.005, std::abs(dth) / 0.005));
    for (int s = 0; s <= parts; ++s) {
      const double t = double(s) / parts;
      Pose2 p;
      if (chord < 1e-12) {
        p = Pose2(a.x, a.y, a.theta + t * dth);
      } else if (std::abs(dth) < 1e-12) {
        p = Pose2(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.theta);
      } else {
        // A forward arc from a turning by dth: chord = 2 R sin(dth / 2).
        const double radius = chord / (2.0 * std::sin(dth / 2.0));
        const double u = t * dth;
        p = Pose2(a.x + radius * (std::sin(a.theta + u) - std::sin(a.theta)),
                  a.y - radius * (std::cos(a.theta + u) - std::cos(a.theta)), a.theta + u);
        if (s == parts) {
          ASSERT_NEAR(p.x, b.x, 1e-6) << "pose " << i << " is not a forward arc";
          ASSERT_NEAR(p.y, b.y, 1e-6) << "pose " << i << " is not a forward arc";
        }
      }
      ASSERT_FALSE(brute_collides(fp, g, p))
          << "pose " << i << " + " << t << ": (" << p.x << ", " << p.y << ", " << p.theta << ")";
    }
  }
}

// --- a reference search --------------------------------------------------------------------
// Breadth-first search over the lattice the search uses (straight and one-bin arcs of
// sqrt(2) * res, one-bin pivots, 72 bins, a (cell, bin) keeps the first pose that reaches it),
// with every motion checked by brute force: the footprint grown by the sweep margin at poses
// close enough that no point moves more than twice the margin between two of them.
bool lattice_bfs_reaches(const Footprint& fp, const OccupancyGrid& g, const Pose2& start,
                         const Vec2& goal, const FootprintSearchParams& params) {
  const int n = params.headings;
  const double bin = 2 * kPi / n, res = g.resolution(), step = std::sqrt(2.0) * res;
  const double m = params.sweep_margin;
  const double rho =
      std::hypot(std::abs(fp.offset()) + 0.5 * fp.length() + m, 0.5 * fp.width() + m);
  struct Move {
    double length;
    int dk;
  };
  const Move moves[] = {{step, 0}, {step, 1}, {step, -1}, {0.0, 1}, {0.0, -1}};
  auto along = [&](const Pose2& p, const Move& mv, double t) {
    const double a = t * mv.dk * bin;
    if (mv.length == 0.0) return Pose2(p.x, p.y, p.theta + a);
    if (mv.dk == 0) {
      return Pose2(p.x + t * step * std::cos(p.theta), p.y + t * step * std::sin(p.theta), p.theta);
    }
    const double radius = step / (mv.dk * bin);
    return Pose2(p.x + radius * (std::sin(p.theta + a) - std::sin(p.theta)),
                 p.y - radius * (std::cos(p.theta + a) - std::cos(p.theta)), p.theta + a);
  };
  std::vector<std::uint8_t> seen(g.size() * n, 0);
  auto key = [&](const Pose2& p, int k) -> long {
    const Cell c = g.world_to_cell(p.position());
    if (!g.in_bounds(c)) return -1;
    return static_cast<long>(g.index(c)) * n + k;
  };
  const int k0 = static_cast<int>(std::lround(start.theta / bin) + n) % n;
  std::deque<std::pair<Pose2, int>> open;
  open.push_back({Pose2(start.x, start.y, k0 * bin), k0});
  seen[key(open.front().first, k0)] = 1;
  while (!open.empty()) {
    const auto [p, k] = open.front();
    open.pop_front();
    if ((p.position() - goal).norm() <= params.goal_tolerance) return true;
    for (const Move& mv : moves) {
      const int nk = (k + mv.dk + n) % n;
      const Pose2 end = along(p, mv, 1.0);
      const long id = key(end, nk);
      if (id < 0 || seen[id]) continue;
      const double travel = mv.length + rho * std::abs(mv.dk) * bin;
      const int parts = std::max(1, static_cast<int>(std::ceil(travel / (2 * m))));
      bool free = true;
      for (int i = 1; i <= parts && free; ++i) {
        free = !brute_collides(fp, g, along(p, mv, double(i) / parts), m);
      }
      if (!free) continue;
      seen[id] = 1;
      open.push_back({Pose2(end.x, end.y, nk * bin), nk});
    }
  }
  return false;
}

// --- collision checks ------------------------------------------------------------------------

TEST(FootprintSearch, CollidesNeverMissesAnOverlap) {
  std::mt19937 rng(11);
  const std::vector<Footprint> shapes = {
      Footprint::rectangle(), Footprint::rectangle(0.5, 0.3, -0.1), Footprint::circle(0.23)};
  long checks = 0, agree = 0, false_free = 0;
  for (int world = 0; world < 60; ++world) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double res = world % 3 == 0 ? 0.1 : 0.05;
    const int rows = 30 + world % 7, cols = 34 - world % 5;
    OccupancyGrid g(rows, cols, res, Vec2(-1.3 + 0.1 * u(rng), 0.7 - 0.1 * u(rng)));
    const double density = 0.002 + 0.03 * u(rng);
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) g.set_blocked({r, c}, u(rng) < density);
    }
    const Footprint& fp = shapes[world % shapes.size()];
    FootprintSearch search(fp);
    search.set_grid(g);
    for (int i = 0; i < 250; ++i) {
      const Pose2 pose(g.origin().x() + (u(rng) * 1.1 - 0.05) * cols * res,
                       g.origin().y() + (u(rng) * 1.1 - 0.05) * rows * res, (2 * u(rng) - 1) * kPi);
      const bool fast = search.collides(pose);
      const bool truth = brute_collides(fp, g, pose);
      ++checks;
      agree += fast == truth;
      if (truth && !fast) {
        ++false_free;
        ADD_FAILURE() << "false free: world " << world << " pose (" << pose.x << ", " << pose.y
                      << ", " << pose.theta << ")";
      }
    }
  }
  EXPECT_EQ(false_free, 0);
  EXPECT_EQ(agree, checks) << "false collisions (allowed only where closed sets touch)";
}

TEST(FootprintSearch, FitsSomeHeadingMatchesBruteForce) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  FootprintSearchParams params;
  params.headings = 24;
  const Footprint fp = Footprint::rectangle();
  for (int world = 0; world < 4; ++world) {
    OccupancyGrid g(36, 40, 0.05);
    for (int r = 0; r < g.rows(); ++r) {
      for (int c = 0; c < g.cols(); ++c) g.set_blocked({r, c}, u(rng) < 0.004);
    }
    FootprintSearch search(fp, params);
    search.set_grid(g);
    int fits = 0;
    for (int r = 0; r < g.rows(); ++r) {
      for (int c = 0; c < g.cols(); ++c) {
        const Vec2 p = g.cell_center({r, c});
        bool truth = false;
        for (int k = 0; k < params.headings && !truth; ++k) {
          truth = !brute_collides(fp, g, Pose2(p.x(), p.y(), k * 2 * kPi / params.headings));
        }
        EXPECT_EQ(search.fits_some_heading({r, c}), truth) << "cell (" << r << ", " << c << ")";
        fits += truth;
      }
    }
    EXPECT_GT(fits, 0);
  }
}

TEST(FootprintSearch, FitsSomeHeadingOnAFinerCollisionRasterMatchesBruteForce) {
  // The lattice cell's centre lies on a raster cell corner (n = 2) or centre (n = 3): the masks
  // are relative to the lattice cell, checked against the brute-force polygon/square test on the
  // raster, for a rectangle and a disc (sizes off the raster's cell edges: exactly touching is
  // where the two tests' closed-set tolerances differ).
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n : {2, 3}) {
    FootprintSearchParams params;
    params.headings = 24;
    params.collision_subdivision = n;
    for (const Footprint& fp : {Footprint::rectangle(1.1, 0.69, 0.3), Footprint::circle(0.29)}) {
      OccupancyGrid g(44 * n, 48 * n, 0.05 / n);
      for (int r = 0; r < g.rows(); ++r) {
        for (int c = 0; c < g.cols(); ++c) g.set_blocked({r, c}, u(rng) < 0.004 / (n * n));
      }
      FootprintSearch search(fp, params);
      search.set_grid(g);
      int fits = 0;
      for (int r = 0; r < search.grid().rows(); ++r) {
        for (int c = 0; c < search.grid().cols(); ++c) {
          const Vec2 p = search.grid().cell_center({r, c});
          bool truth = false;
          for (int k = 0; k < params.headings && !truth; ++k) {
            truth = !brute_collides(fp, g, Pose2(p.x(), p.y(), k * 2 * kPi / params.headings));
          }
          ASSERT_EQ(search.fits_some_heading({r, c}), truth)
              << "n " << n << ", cell (" << r << ", " << c << ")";
          fits += truth;
        }
      }
      EXPECT_GT(fits, 0);
    }
  }
}

TEST(FootprintSearch, UpdateCellsMatchesRebuild) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  OccupancyGrid g(60, 60, 0.05);
  for (int r = 0; r < 60; ++r) {
    for (int c = 0; c < 60; ++c) g.set_blocked({r, c}, u(rng) < 0.002);
  }
  const Footprint fp = Footprint::rectangle();
  FootprintSearch incremental(fp);
  incremental.set_grid(g);
  for (int r = 0; r < 60; r += 3) {  // fill the fits cache before the update
    for (int c = 0; c < 60; c += 3) incremental.fits_some_heading({r, c});
  }
  std::vector<Cell> added;
  for (int i = 0; i < 25; ++i) {
    added.push_back({static_cast<int>(u(rng) * 60), static_cast<int>(u(rng) * 60)});
    g.set_blocked(added.back());
  }
  incremental.update_cells(added);
  FootprintSearch fresh(fp);
  fresh.set_grid(g);
  EXPECT_EQ(incremental.grid().cells(), g.cells());
  for (int i = 0; i < 3000; ++i) {
    const Pose2 pose(u(rng) * 3.0, u(rng) * 3.0, (2 * u(rng) - 1) * kPi);
    ASSERT_EQ(incremental.collides(pose), fresh.collides(pose)) << i;
  }
  for (int r = 0; r < 60; ++r) {
    for (int c = 0; c < 60; ++c) {
      ASSERT_EQ(incremental.fits_some_heading({r, c}), fresh.fits_some_heading({r, c}))
          << "cell (" << r << ", " << c << ")";
    }
  }
  testing::expect_throw_message([&] { incremental.update_cells({{60, 0}}); }, "(60, 0)");
}

// --- planning --------------------------------------------------------------------------------

// A 1.6 m corridor along x; a 1.0 m door in its upper wall leads into a room.
OccupancyGrid door_world(double door = 1.0) {
  return carve(8.0, 6.0, 0.05,
               {{0.5, 7.5, 0.5, 2.1}, {4.0, 4.0 + door, 2.1, 2.2}, {2.5, 6.5, 2.2, 5.5}});
}

TEST(FootprintSearch, PassesOneMetreDoorIntoSideRoom) {
  const OccupancyGrid g = door_world();
  const Footprint fp = Footprint::rectangle();
  FootprintSearch search(fp);
  search.set_grid(g);
  const Pose2 start(1.5, 1.3, 0.1);
  const Vec2 goal(4.5, 4.0);
  const FootprintPath path = search.plan(start, goal);
  ASSERT_TRUE(path.found) << path.reason;
  EXPECT_EQ(path.reason, "");
  EXPECT_EQ(path.poses.front().x, start.x);
  EXPECT_EQ(path.poses.front().theta, start.theta);
  EXPECT_LE((path.poses.back().position() - goal).norm(), search.params().goal_tolerance);
  EXPECT_GT(path.expanded, 0u);
  EXPECT_GT(path.compute_time, 0.0);
  std::printf("%zu poses, %zu expanded, %.1f ms\n", path.poses.size(), path.expanded,
              path.compute_time * 1e3);
  expect_path_free(fp, g, path);
  for (const Pose2& p : path.poses) EXPECT_FALSE(search.collides(p));
}

TEST(FootprintSearch, TheClearanceCostKeepsThePathOffTheWall) {
  // A 2.4 m wide hall; start and goal both 0.25 m from its lower wall (beside the chair).
  const OccupancyGrid g = carve(9.0, 3.4, 0.05, {{0.5, 8.5, 0.5, 2.9}});
  const Footprint fp = Footprint::rectangle();
  auto lowest_side = [&](const FootprintSearchParams& p) {
    FootprintSearch search(fp, p);
    search.set_grid(g);
    const FootprintPath path = search.plan({1.2, 1.1, 0.0}, {7.5, 1.1});
    EXPECT_TRUE(path.found) << path.reason;
    expect_path_free(fp, g, path);
    // Where the path is in the middle third of the hall, how high does it run?
    double y = 0.0;
    for (const Pose2& q : path.poses) {
      if (q.x > 3.5 && q.x < 5.5) y = std::max(y, q.y);
    }
    return y;
  };
  FootprintSearchParams shortest;
  shortest.clearance_cost = 0.0;
  const double hugging = lowest_side(shortest);
  const double kept_off = lowest_side({});
  EXPECT_NEAR(hugging, 1.1, 0.1);  // straight along the wall
  // Off the wall by the clearance it wants: the chair's side 0.3 m beyond its half width.
  EXPECT_GT(kept_off, 0.5 + 0.35 + 0.3 - 0.1);
}

TEST(FootprintSearch, AStartWithinTheSweepMarginEscapesAtTheEscapeMargin) {
  // A 0.1 m post 1 cm beside the chair's front left corner, as the safety stop leaves a chair by
  // a jamb: at the sweep margin no motion from there is provably free, but turning right on the
  // spot takes the corner away from the post.
  OccupancyGrid g = carve(8.0, 4.0, 0.05, {{0.5, 7.5, 0.5, 3.5}});
  for (int r : {34, 35}) {
    for (int c : {38, 39}) g.set_blocked({r, c}, true);  // x 1.9..2.0, y 1.7..1.8
  }
  const Footprint fp = Footprint::rectangle();
  const Pose2 start(1.5, 1.7 - 0.35 - 0.01, 0.0);
  const Vec2 goal(6.5, 1.0);
  FootprintSearchParams off;
  off.escape_margin = off.sweep_margin;
  FootprintSearch stuck(fp, off);
  stuck.set_grid(g);
  ASSERT_FALSE(stuck.collides(start));
  ASSERT_TRUE(stuck.collides(start, off.sweep_margin));
  const FootprintPath none = stuck.plan(start, goal);
  EXPECT_FALSE(none.found);
  EXPECT_EQ(none.reason.rfind("start pose has no free motion", 0) == 0 ||
                none.reason == "exhausted: no way through",
            true)
      << none.reason;

  FootprintSearch search(fp);
  search.set_grid(g);
  const FootprintPath path = search.plan(start, goal);
  ASSERT_TRUE(path.found) << path.reason;
  expect_path_free(fp, g, path);
  // Beyond the escape distance the sweep margin holds again.
  const double reach = search.params().escape_distance + search.params().step + 0.1;
  for (const Pose2& q : path.poses) {
    if ((q.position() - start.position()).norm() > reach) {
      EXPECT_FALSE(search.collides(q, search.params().sweep_margin))
          << "(" << q.x << ", " << q.y << ", " << q.theta << ")";
    }
  }
  // A start with room plans as before: the escape changes nothing there.
  const Pose2 roomy(1.5, 1.3, 0.0);
  const FootprintPath a = stuck.plan(roomy, goal), b = search.plan(roomy, goal);
  ASSERT_TRUE(a.found && b.found);
  ASSERT_EQ(a.poses.size(), b.poses.size());
  for (std::size_t i = 0; i < a.poses.size(); ++i) EXPECT_EQ(a.poses[i].x, b.poses[i].x);
}

TEST(FootprintSearch, AStartWhoseTurnToTheNearestBinsMeetsTheSweepMarginEscapesToo) {
  // 0.03 rad off heading bin 0, 2.2 cm above a post by its right side and 6.5 cm below another
  // by its front left corner: the start keeps the 2 cm sweep margin, but turning to bin 0 brings
  // the side within 1 cm of the lower post and turning to bin 1 the corner within 1.6 cm of the
  // upper one. At the sweep margin no root exists; at the escape margin both do.
  OccupancyGrid g = carve(8.0, 4.0, 0.05, {{0.5, 7.5, 0.5, 3.5}});
  g.set_blocked(g.world_to_cell({1.925, 0.625}), true);  // x 1.90..1.95, top edge y 0.65
  g.set_blocked(g.world_to_cell({2.325, 1.475}), true);  // x 2.30..2.35, bottom edge y 1.45
  g.set_blocked(g.world_to_cell({2.325, 1.525}), true);
  const Footprint fp = Footprint::rectangle();
  const Pose2 start(1.5, 0.672 - 0.4 * std::sin(0.03) + 0.35 * std::cos(0.03), 0.03);
  const Vec2 goal(6.5, 1.5);
  FootprintSearchParams off;
  off.escape_margin = off.sweep_margin;
  FootprintSearch stuck(fp, off);
  stuck.set_grid(g);
  ASSERT_FALSE(stuck.collides(start, off.sweep_margin));
  const FootprintPath none = stuck.plan(start, goal);
  EXPECT_EQ(none.reason,
            "start pose has no free motion: obstacles within sweep_margin of the footprint");
  EXPECT_TRUE(none.pinned);
  FootprintSearch search(fp);
  search.set_grid(g);
  const FootprintPath path = search.plan(start, goal);
  ASSERT_TRUE(path.found) << path.reason;
  expect_path_free(fp, g, path);
}

TEST(FootprintSearch, SamePlanTwiceGivesTheSamePath) {
  const OccupancyGrid g = door_world();
  FootprintSearch search(Footprint::rectangle());
  search.set_grid(g);
  const FootprintPath a = search.plan({1.5, 1.3, 0.0}, {4.5, 4.0});
  const FootprintPath b = search.plan({1.5, 1.3, 0.0}, {4.5, 4.0});
  FootprintSearch other(Footprint::rectangle());
  other.set_grid(g);
  const FootprintPath c = other.plan({1.5, 1.3, 0.0}, {4.5, 4.0});
  ASSERT_TRUE(a.found);
  ASSERT_EQ(a.poses.size(), b.poses.size());
  ASSERT_EQ(a.poses.size(), c.poses.size());
  for (std::size_t i = 0; i < a.poses.size(); ++i) {
    EXPECT_EQ(a.poses[i].x, b.poses[i].x);
    EXPECT_EQ(a.poses[i].y, c.poses[i].y);
    EXPECT_EQ(a.poses[i].theta, c.poses[i].theta);
  }
  EXPECT_EQ(a.expanded, c.expanded);
}

TEST(FootprintSearch, ASearchInSlicesFindsWhatPlanFinds) {
  // Random clutter, random start and goal, random slice budgets: every result (found or not, the
  // reason, the poses, the expansions) is plan()'s, and no slice expands more than its budget.
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int found = 0, sliced_many = 0;
  for (int trial = 0; trial < 40; ++trial) {
    OccupancyGrid g(80, 100, 0.05);  // 5 m x 4 m
    for (int r = 0; r < g.rows(); ++r) {
      for (int c = 0; c < g.cols(); ++c) {
        if (r < 2 || c < 2 || r >= g.rows() - 2 || c >= g.cols() - 2) g.set_blocked({r, c}, true);
      }
    }
    const int boxes = 3 + static_cast<int>(u(rng) * 6);
    for (int b = 0; b < boxes; ++b) {
      const int r0 = static_cast<int>(u(rng) * 70), c0 = static_cast<int>(u(rng) * 90);
      const int h = 2 + static_cast<int>(u(rng) * 14), w = 2 + static_cast<int>(u(rng) * 14);
      for (int r = r0; r < std::min(g.rows(), r0 + h); ++r) {
        for (int c = c0; c < std::min(g.cols(), c0 + w); ++c) g.set_blocked({r, c}, true);
      }
    }
    FootprintSearchParams params;
    params.max_expansions = 20000;
    FootprintSearch whole(Footprint::rectangle(), params);
    whole.set_grid(g);
    FootprintSearch sliced(Footprint::rectangle(), params);
    sliced.set_grid(g);
    const Pose2 start(0.6 + 3.8 * u(rng), 0.6 + 2.8 * u(rng), (2.0 * u(rng) - 1.0) * kPi);
    const Vec2 goal(0.6 + 3.8 * u(rng), 0.6 + 2.8 * u(rng));
    const FootprintPath want = whole.plan(start, goal);
    const std::size_t budget = 1 + static_cast<std::size_t>(u(rng) * 100);
    sliced.begin(start, goal);
    ASSERT_TRUE(sliced.searching());
    std::size_t slices = 1;
    while (!sliced.resume(budget)) ++slices;
    const FootprintPath got = sliced.take();
    EXPECT_FALSE(sliced.searching());
    EXPECT_EQ(got.found, want.found) << "trial " << trial;
    EXPECT_EQ(got.reason, want.reason) << "trial " << trial;
    EXPECT_EQ(got.pinned, want.pinned);
    EXPECT_EQ(got.expanded, want.expanded) << "trial " << trial;
    EXPECT_EQ(got.cost, want.cost);
    EXPECT_GE(slices * budget, got.expanded);  // each slice expands at most its budget
    ASSERT_EQ(got.poses.size(), want.poses.size()) << "trial " << trial;
    for (std::size_t i = 0; i < got.poses.size(); ++i) {
      EXPECT_EQ(got.poses[i].x, want.poses[i].x);
      EXPECT_EQ(got.poses[i].y, want.poses[i].y);
      EXPECT_EQ(got.poses[i].theta, want.poses[i].theta);
    }
    if (want.found) ++found;
    if (slices > 2) ++sliced_many;
  }
  EXPECT_GE(found, 10);  // paths found and not, and searches of many slices, among the cases
  EXPECT_LE(found, 35);
  EXPECT_GE(sliced_many, 8);
}

TEST(FootprintSearch, ASearchInSlicesKeepsToItsContract) {
  FootprintSearch search(Footprint::rectangle());
  search.set_grid(door_world());
  testing::expect_throw_message([&] { search.resume(10); }, "no search begun");
  search.begin({1.5, 1.3, 0.0}, {4.5, 4.0});
  testing::expect_throw_message([&] { search.take(); }, "has not ended");
  EXPECT_FALSE(search.resume(3));
  // plan() in between drops the search begun (they share the search state).
  EXPECT_TRUE(search.plan({1.5, 1.3, 0.0}, {4.5, 4.0}).found);
  EXPECT_FALSE(search.searching());
  testing::expect_throw_message([&] { search.resume(10); }, "no search begun");
  // A start the search refuses ends the search at begin().
  search.begin({1.5, 0.6, 0.0}, {4.5, 4.0});
  EXPECT_TRUE(search.resume(0));
  EXPECT_EQ(search.take().reason, "start pose collides");
  // Bad input as plan().
  testing::expect_throw_message(
      [&] {
        search.begin({std::nan(""), 1.3, 0.0}, {4.5, 4.0});
      },
      "start");
  search.begin({1.5, 1.3, 0.0}, {4.5, 4.0});
  search.cancel();
  EXPECT_FALSE(search.searching());
}

TEST(FootprintSearch, NarrowGapHasNoWayThrough) {
  // A wall across the corridor at x = 4.0..4.1 with a 0.6 m gap: the chair is 0.7 m wide.
  const OccupancyGrid g =
      carve(8.0, 3.0, 0.05, {{0.5, 4.0, 0.5, 2.1}, {4.0, 4.1, 1.0, 1.6}, {4.1, 7.5, 0.5, 2.1}});
  FootprintSearchParams params;
  params.max_expansions = 2000000;
  FootprintSearch search(Footprint::rectangle(), params);
  search.set_grid(g);
  for (int r = 0; r < g.rows(); ++r) {
    for (int c = 80; c < 82; ++c) {  // the gap's columns
      EXPECT_FALSE(search.fits_some_heading({r, c})) << "cell (" << r << ", " << c << ")";
    }
  }
  const FootprintPath path = search.plan({2.0, 1.3, 0.0}, {6.5, 1.3});
  EXPECT_FALSE(path.found);
  EXPECT_EQ(path.reason, "exhausted: no way through");
  EXPECT_TRUE(path.poses.empty());
  // The same wall with a 0.9 m gap lets the chair through.
  const OccupancyGrid wide =
      carve(8.0, 3.0, 0.05, {{0.5, 4.0, 0.5, 2.1}, {4.0, 4.1, 0.85, 1.75}, {4.1, 7.5, 0.5, 2.1}});
  search.set_grid(wide);
  const FootprintPath through = search.plan({2.0, 1.3, 0.0}, {6.5, 1.3});
  ASSERT_TRUE(through.found) << through.reason;
  expect_path_free(search.footprint(), wide, through);
}

TEST(FootprintSearch, APlanAtTheEscapeMarginPassesAGapTheSweepMarginCloses) {
  // A 0.73 m gap for the 0.7 m chair: 1.5 cm a side, inside the 2 cm sweep margin, outside the
  // 5 mm escape margin. Collisions on a 1 cm raster, the lattice on 5 cm cells.
  auto gap = [](double width) {
    const double lo = 1.0 - 0.5 * width, hi = 1.0 + 0.5 * width;
    return carve(5.0, 2.0, 0.01, {{0.3, 2.0, 0.3, 1.7}, {2.0, 2.1, lo, hi}, {2.1, 4.7, 0.3, 1.7}});
  };
  FootprintSearchParams params;
  params.collision_subdivision = 5;
  params.max_expansions = 2000000;
  FootprintSearch search(Footprint::rectangle(), params);
  search.set_grid(gap(0.73));
  const Pose2 start(1.0, 1.0, 0.0);
  const FootprintPath at_sweep = search.plan(start, {3.4, 1.0});
  EXPECT_FALSE(at_sweep.found);
  EXPECT_EQ(at_sweep.reason, "exhausted: no way through");
  const FootprintPath tight = search.plan_tight(start, {3.4, 1.0});
  ASSERT_TRUE(tight.found) << tight.reason;
  expect_path_free(search.footprint(), search.collision_grid(), tight);
  for (const Pose2& q : tight.poses) {
    EXPECT_FALSE(search.collides(q, params.escape_margin)) << q.x << " " << q.y;
  }
  // plan() afterwards is the sweep-margin search again.
  EXPECT_FALSE(search.plan(start, {3.4, 1.0}).found);
  // A gap no wider than the chair stays closed at any margin.
  search.set_grid(gap(0.70));
  EXPECT_FALSE(search.plan_tight(start, {3.4, 1.0}).found);
}

TEST(FootprintSearch, AFinerCollisionRasterPassesAGapTheMapsRasterCloses) {
  const World w = testing::gap_world();
  const Aabb2 bounds{{0.0, 0.0}, {6.0, 3.0}};
  const Pose2 start(0.8, 1.5, 0.0);
  const Vec2 goal(5.2, 1.5);
  // The 0.7 m chair with the 0.02 m sweep margin needs 0.74 m.
  FootprintSearch coarse(Footprint::rectangle());
  coarse.set_grid(OccupancyGrid::from_world(w, bounds, 0.05));
  const FootprintPath closed = coarse.plan(start, goal);
  EXPECT_FALSE(closed.found);
  EXPECT_EQ(closed.reason, "exhausted: no way through");

  FootprintSearchParams p;
  p.collision_subdivision = 2;
  FootprintSearch fine(Footprint::rectangle(), p);
  const OccupancyGrid raster = OccupancyGrid::from_world(w, bounds, 0.025);
  fine.set_grid(raster);
  // States and fits_some_heading on the 0.05 m lattice, collisions on the 0.025 m raster.
  EXPECT_EQ(fine.grid().rows(), 60);
  EXPECT_EQ(fine.grid().cols(), 120);
  EXPECT_DOUBLE_EQ(fine.grid().resolution(), 0.05);
  EXPECT_EQ(fine.collision_grid().rows(), 120);
  EXPECT_DOUBLE_EQ(fine.collision_grid().resolution(), 0.025);
  // A lattice cell is blocked when any of its 2 x 2 raster cells is.
  for (int r = 0; r < 60; ++r) {
    for (int c = 0; c < 120; ++c) {
      const bool any = raster.is_blocked({2 * r, 2 * c}) || raster.is_blocked({2 * r + 1, 2 * c}) ||
                       raster.is_blocked({2 * r, 2 * c + 1}) ||
                       raster.is_blocked({2 * r + 1, 2 * c + 1});
      ASSERT_EQ(fine.grid().is_blocked({r, c}), any) << r << ", " << c;
    }
  }
  const FootprintPath through = fine.plan(start, goal);
  ASSERT_TRUE(through.found) << through.reason;
  expect_path_free(fine.footprint(), raster, through);
  // Blocking the gap's middle raster cells closes it again, and marks the lattice cell.
  fine.update_cells({raster.world_to_cell({3.0, 1.49}), raster.world_to_cell({3.0, 1.51})});
  EXPECT_TRUE(fine.grid().is_blocked(fine.grid().world_to_cell({3.0, 1.5})));
  EXPECT_FALSE(fine.plan(start, goal).found);
  // The raster must split into whole lattice cells.
  testing::expect_throw_message([&] { fine.set_grid(OccupancyGrid(61, 120, 0.025)); },
                                "collision_subdivision 2");
}

TEST(FootprintSearch, ExpansionCapIsReported) {
  FootprintSearchParams params;
  params.max_expansions = 50;
  params.shot_interval = 0;
  FootprintSearch search(Footprint::rectangle(), params);
  search.set_grid(door_world());
  const FootprintPath path = search.plan({1.5, 1.3, 0.0}, {4.5, 4.0});
  EXPECT_FALSE(path.found);
  EXPECT_EQ(path.reason, "expansion cap 50 reached");
  EXPECT_EQ(path.expanded, 50u);
}

TEST(FootprintSearch, CollidingStartAndBlockedGoalAreReasons) {
  FootprintSearch search(Footprint::rectangle());
  search.set_grid(door_world());
  EXPECT_EQ(search.plan({1.5, 0.6, 0.0}, {4.5, 4.0}).reason, "start pose collides");
  EXPECT_EQ(search.plan({-3.0, 1.3, 0.0}, {4.5, 4.0}).reason, "start pose collides");
  EXPECT_EQ(search.plan({1.5, 1.3, 0.0}, {0.2, 5.8}).reason, "goal region has no free pose");
  EXPECT_EQ(search.plan({1.5, 1.3, 0.0}, {40.0, 2.0}).reason, "goal region has no free pose");
  // Only the start's verdicts are about where the search starts (what a navigator may back out
  // of).
  EXPECT_TRUE(search.plan({1.5, 0.6, 0.0}, {4.5, 4.0}).pinned);
  EXPECT_FALSE(search.plan({1.5, 1.3, 0.0}, {0.2, 5.8}).pinned);
  EXPECT_FALSE(search.plan({1.5, 1.3, 0.0}, {4.5, 4.0}).pinned);
}

TEST(FootprintSearch, CallerHeuristicIsUsed) {
  const OccupancyGrid g = door_world();
  FootprintSearch search(Footprint::rectangle());
  search.set_grid(g);
  std::vector<float> zero(g.size(), 0.0f);  // only the straight-line bound remains
  const FootprintPath path = search.plan({1.5, 1.3, 0.0}, {4.5, 4.0}, &zero);
  ASSERT_TRUE(path.found) << path.reason;
  expect_path_free(search.footprint(), g, path);
  std::vector<float> wrong(10, 0.0f);
  testing::expect_throws_with(
      [&] {
        search.plan({1.5, 1.3, 0.0}, {4.5, 4.0}, &wrong);
      },
      "heuristic has 10 values, the grid 19200 cells");
}

// A 1.0 m corridor with a door at 90 degrees in its upper wall, behind it a room. The 1.1 m
// chair cannot stand across the corridor, so it must swing its nose into the door while it
// turns. Each answer is checked independently of the search: a found path pose by pose (pivots
// and arcs interpolated) by brute force, and "no way through" against the brute-force
// breadth-first search over the same lattice.
OccupancyGrid side_door_world(double door) {
  return carve(7.0, 4.5, 0.05,
               {{0.5, 6.5, 0.5, 1.5}, {3.0, 3.0 + door, 1.5, 1.6}, {2.0, 5.5, 1.6, 4.0}});
}

TEST(FootprintSearch, TurnIntoSideDoorIsDecidedByGeometry) {
  const Footprint fp = Footprint::rectangle();
  FootprintSearchParams params;
  params.max_expansions = 3000000;
  FootprintSearch search(fp, params);
  const Pose2 start(1.2, 1.0, 0.0);
  for (double door : {0.8, 0.9, 1.0, 1.2}) {
    const OccupancyGrid g = side_door_world(door);
    search.set_grid(g);
    const Vec2 goal(3.0 + door / 2, 3.0);
    const FootprintPath path = search.plan(start, goal);
    SCOPED_TRACE("door " + std::to_string(door));
    if (door < 0.95) {
      EXPECT_FALSE(path.found);
      EXPECT_EQ(path.reason, "exhausted: no way through");
      EXPECT_FALSE(lattice_bfs_reaches(fp, g, start, goal, params));
    } else {
      ASSERT_TRUE(path.found) << path.reason;
      expect_path_free(fp, g, path);
    }
  }
}

TEST(FootprintSearch, BadParamsNameTheField) {
  using testing::expect_throws_with;
  auto with = [](auto set) {
    FootprintSearchParams p;
    set(p);
    return p;
  };
  expect_throws_with([&] { with([](auto& p) { p.headings = 2; }).validate(); },
                     "headings must be in [4, 3600], got 2");
  expect_throws_with([&] { with([](auto& p) { p.goal_tolerance = NAN; }).validate(); },
                     "goal_tolerance must be finite, got nan");
  expect_throws_with([&] { with([](auto& p) { p.pivot_cost = -1; }).validate(); },
                     "pivot_cost must be non-negative, got -1");
  expect_throws_with([&] { with([](auto& p) { p.window = 0; }).validate(); },
                     "window must be positive, got 0");
  expect_throws_with([&] { with([](auto& p) { p.sweep_margin = 0; }).validate(); },
                     "sweep_margin must be positive, got 0");
  expect_throws_with([&] { with([](auto& p) { p.escape_margin = 0.03; }).validate(); },
                     "escape_margin must be at most sweep_margin (0.02), got 0.03");
  expect_throws_with([&] { with([](auto& p) { p.escape_distance = NAN; }).validate(); },
                     "escape_distance must be finite, got nan");
  expect_throws_with([&] { with([](auto& p) { p.max_expansions = 0; }).validate(); },
                     "max_expansions must be in [1, 2147483647], got 0");
  expect_throws_with([&] { with([](auto& p) { p.collision_subdivision = 0; }).validate(); },
                     "collision_subdivision must be in [1, 16], got 0");
  expect_throws_with([&] { with([](auto& p) { p.heuristic_weight = 0.5; }).validate(); },
                     "heuristic_weight must be at least 1, got 0.5");
  expect_throws_with([&] { with([](auto& p) { p.turn_cost = INFINITY; }).validate(); },
                     "turn_cost must be finite, got inf");
  expect_throws_with(
      [&] { FootprintSearch(Footprint::rectangle(), with([](auto& p) { p.max_arc_bins = 40; })); },
      "max_arc_bins must be in [0, 18], got 40");
  FootprintSearch search(Footprint::rectangle());
  expect_throws_with(
      [&] {
        search.plan({0, 0, 0}, {1, 1});
      },
      "FootprintSearch has no grid: call set_grid() first");
  search.set_grid(door_world());
  testing::expect_throw_message([&] { search.plan({NAN, 0, 0}, {1, 1}); }, "start");
  testing::expect_throw_message([&] { search.fits_some_heading({-1, 3}); }, "(-1, 3)");
}

}  // namespace
}  // namespace chairnav
