// RefinedPath: the navigator's footprint-aware layer. Gaps the outline cannot pass are reported
// (and only those), refined paths are collision-free for the exact outline, the carrot runs
// along the path at the look-ahead distance, and new obstacles on the path invalidate it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "chairnav/errors.hpp"
#include "chairnav/footprint_search.hpp"
#include "chairnav/refined_path.hpp"

namespace chairnav {
namespace {

// A 6 x 3 m room at 0.05 m, with a wall across x in [2.9, 3.1] that has a gap of `gap` [m]
// centred on y = 1.5.
OccupancyGrid wall_with_gap(double gap) {
  const double res = 0.05;
  OccupancyGrid g(60, 120, res);
  for (int r = 0; r < g.rows(); ++r) {
    for (int c = 0; c < g.cols(); ++c) {
      const Vec2 p = g.cell_center({r, c});
      const bool border = r == 0 || c == 0 || r == g.rows() - 1 || c == g.cols() - 1;
      const bool wall = p.x() > 2.9 && p.x() < 3.1 && std::abs(p.y() - 1.5) > 0.5 * gap;
      g.set_blocked({r, c}, border || wall);
    }
  }
  return g;
}

// The straight cell path along y = 1.5 from x = 0.5 to x = 5.5.
std::vector<Cell> straight_path(const OccupancyGrid& g) {
  std::vector<Cell> path;
  for (double x = 0.5; x <= 5.5; x += g.resolution()) path.push_back(g.world_to_cell({x, 1.5}));
  return path;
}

std::vector<Vec2> centres(const OccupancyGrid& g, const std::vector<Cell>& path) {
  std::vector<Vec2> out;
  for (const Cell& c : path) out.push_back(g.cell_center(c));
  return out;
}

TEST(RefinedPath, AGapNarrowerThanTheChairIsImpassableAndOnlyThere) {
  const OccupancyGrid g = wall_with_gap(0.6);  // the chair is 0.7 m wide
  RefinedPath refined(Footprint::rectangle(), g, {});
  ASSERT_TRUE(refined.active());
  const std::vector<Cell> blocked = refined.impassable(straight_path(g));
  ASSERT_FALSE(blocked.empty());
  FootprintSearch check(Footprint::rectangle());
  check.set_grid(g);
  for (const Cell& c : blocked) {
    EXPECT_FALSE(g.is_blocked(c));
    EXPECT_FALSE(check.fits_some_heading(c)) << to_string(c);
    // Only the gap and its mouth: nothing in the open room a chair's length away.
    EXPECT_LT(std::abs(g.cell_center(c).x() - 3.0), 1.2) << to_string(c);
  }
  // The gap's own cells are all among them.
  EXPECT_NE(std::find(blocked.begin(), blocked.end(), g.world_to_cell({3.0, 1.5})), blocked.end());
  // And the refinement finds no way through.
  const Pose2 start(0.8, 1.5, 0.0);
  EXPECT_FALSE(refined.refine(start, centres(g, straight_path(g)), {5.5, 1.5}));
  EXPECT_FALSE(refined.valid());
}

TEST(RefinedPath, AWideGapIsNotImpassableAndTheRefinedPathIsCollisionFree) {
  const OccupancyGrid g = wall_with_gap(0.9);
  RefinedPath refined(Footprint::rectangle(), g, {});
  EXPECT_TRUE(refined.impassable(straight_path(g)).empty());
  const Pose2 start(0.8, 1.5, 0.3);
  ASSERT_TRUE(refined.refine(start, centres(g, straight_path(g)), {5.5, 1.5}))
      << refined.last().reason;
  EXPECT_TRUE(refined.valid());
  FootprintSearch check(Footprint::rectangle());
  check.set_grid(g);
  for (const Pose2& p : refined.poses()) EXPECT_FALSE(check.collides(p));
  // The goal is 4.7 m away, within the 7 m horizon: the path ends at it.
  EXPECT_LT((refined.poses().back().position() - Vec2(5.5, 1.5)).norm(), 0.3 + 1e-9);
}

TEST(RefinedPath, TheCarrotRunsAlongThePathAtTheLookahead) {
  const OccupancyGrid g = wall_with_gap(1.2);
  RefinementParams p;
  p.lookahead = 0.8;
  RefinedPath refined(Footprint::rectangle(), g, p);
  const Pose2 start(0.8, 1.5, 0.0);
  ASSERT_TRUE(refined.refine(start, centres(g, straight_path(g)), {5.5, 1.5}));
  double last_x = -1.0;
  for (const Pose2& pose : refined.poses()) {
    const Vec2 c = refined.carrot(pose);
    EXPECT_GE(c.x(), last_x - 1e-9);  // never moves back
    last_x = c.x();
    const double ahead = (c - pose.position()).norm();
    // Along a nearly straight path the carrot is the look-ahead away (less once it is the goal).
    if ((pose.position() - Vec2(5.5, 1.5)).norm() > 1.0) {
      EXPECT_NEAR(ahead, 0.8, 0.12);
    }
  }
  EXPECT_EQ(refined.carrot(refined.poses().back()), Vec2(5.5, 1.5));
}

TEST(RefinedPath, ObstaclesOnThePathAheadInvalidateItAndOthersDoNot) {
  const OccupancyGrid g = wall_with_gap(1.2);
  RefinedPath refined(Footprint::rectangle(), g, {});
  ASSERT_TRUE(refined.refine({0.8, 1.5, 0.0}, centres(g, straight_path(g)), {5.5, 1.5}));
  EXPECT_FALSE(refined.add_obstacles({g.world_to_cell({1.0, 0.2})}));  // beside, far off
  EXPECT_TRUE(refined.valid());
  EXPECT_TRUE(refined.add_obstacles({g.world_to_cell({4.5, 1.5})}));  // on the path ahead
  EXPECT_FALSE(refined.valid());
}

TEST(RefinedPath, CoarseGridsAreLeftAlone) {
  OccupancyGrid g(10, 10, 1.0);
  RefinedPath refined(Footprint::rectangle(), g, {});
  EXPECT_FALSE(refined.active());
  EXPECT_FALSE(refined.refine({1.5, 1.5, 0.0}, {{1.5, 1.5}, {8.5, 8.5}}, {8.5, 8.5}));
  EXPECT_TRUE(refined.impassable({{1, 1}, {2, 2}}).empty());
}

TEST(RefinedPath, BadParamsNameTheField) {
  OccupancyGrid g(10, 10, 0.05);
  RefinementParams p;
  p.lookahead = std::nan("");
  try {
    RefinedPath r(Footprint::rectangle(), g, p);
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(std::string(e.what()), "lookahead must be finite, got nan");
  }
  p = {};
  p.horizon = -1.0;
  EXPECT_THROW(RefinedPath(Footprint::rectangle(), g, p), InvalidArgument);
}

}  // namespace
}  // namespace chairnav
