// RefinedPath: the navigator's footprint-aware layer. Gaps the outline cannot pass are reported
// (and only those), refined paths are collision-free for the exact outline, the carrot runs
// along the path at the look-ahead distance, and new obstacles on the path invalidate it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "chairnav/errors.hpp"
#include "chairnav/footprint_search.hpp"
#include "chairnav/refined_path.hpp"
#include "chairnav/sensor.hpp"
#include "chairnav/world.hpp"
#include "test_support.hpp"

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
  // The goal is 4.7 m away, within the 7 m horizon: the path ends at it (within 0.8 of the
  // navigator's 0.5 m tolerance).
  EXPECT_LT((refined.poses().back().position() - Vec2(5.5, 1.5)).norm(), 0.4 + 1e-9);
}

TEST(RefinedPath, ASearchInSlicesFollowsWhatRefineFindsAndChecksTheCellsSensedMeanwhile) {
  const OccupancyGrid g = wall_with_gap(0.9);
  const std::vector<Vec2> path = centres(g, straight_path(g));
  const Pose2 start(0.8, 1.5, 0.3);
  RefinedPath whole(Footprint::rectangle(), g, {});
  ASSERT_TRUE(whole.refine(start, path, {5.5, 1.5})) << whole.last().reason;
  RefinedPath sliced(Footprint::rectangle(), g, {});
  testing::expect_throw_message([&] { sliced.resume_refine(10); }, "no search begun");
  int slices = 1;
  if (!sliced.begin_refine(start, path, {5.5, 1.5}, 20)) {
    EXPECT_TRUE(sliced.refining());
    EXPECT_FALSE(sliced.valid());  // nothing to follow yet
    EXPECT_EQ(sliced.searches(), 0u);
    while (!sliced.resume_refine(20)) ++slices;
  }
  EXPECT_GT(slices, 3);
  EXPECT_FALSE(sliced.refining());
  EXPECT_TRUE(sliced.valid());
  EXPECT_EQ(sliced.searches(), 1u);
  ASSERT_EQ(sliced.poses().size(), whole.poses().size());
  for (std::size_t i = 0; i < whole.poses().size(); ++i) {
    EXPECT_EQ(sliced.poses()[i].x, whole.poses()[i].x);
    EXPECT_EQ(sliced.poses()[i].theta, whole.poses()[i].theta);
  }
  EXPECT_EQ(sliced.remaining(), whole.remaining());
  // A cell blocked between two slices where nodes expanded before it lie (here under the start
  // itself, the first pose of every path): the path found through it is none ("blocked while
  // searching"), and the search is tried again as a failed one is.
  RefinedPath late(Footprint::rectangle(), g, {});
  ASSERT_FALSE(late.begin_refine(start, path, {5.5, 1.5}, 20));
  EXPECT_FALSE(late.resume_refine(20));
  late.add_obstacles({g.world_to_cell({start.x + 0.2, start.y})});
  while (!late.resume_refine(20)) {
  }
  EXPECT_FALSE(late.valid());
  EXPECT_EQ(late.last().reason, "blocked while searching");
  EXPECT_TRUE(late.needs_refresh({start.x + 0.3, start.y, start.theta}));
  // A search under way runs from where it began: the chair that has since moved or turned by
  // the retry distance or turn has left it behind (and one that ended is behind no one).
  ASSERT_FALSE(sliced.begin_refine(start, path, {5.5, 1.5}, 20));
  EXPECT_FALSE(sliced.search_left_behind({start.x + 0.2, start.y, start.theta + 0.2}));
  EXPECT_TRUE(sliced.search_left_behind({start.x - 0.26, start.y, start.theta}));
  EXPECT_TRUE(sliced.search_left_behind({start.x, start.y, start.theta - 0.26}));
  while (!sliced.resume_refine(200)) {
  }
  EXPECT_FALSE(sliced.search_left_behind({start.x - 1.0, start.y, start.theta}));
  // refine() drops a search in slices.
  ASSERT_FALSE(sliced.begin_refine(start, path, {5.5, 1.5}, 20));
  EXPECT_TRUE(sliced.refine(start, path, {5.5, 1.5}));
  EXPECT_FALSE(sliced.refining());
}

TEST(RefinedPath, AFailedSearchIsTriedAgainOnceTheChairHasMovedOn) {
  // Nose 3 cm from the room's east wall: the chair can neither drive on nor pivot, so a search
  // back west fails. It is not repeated where it failed, only once the chair has moved
  // kRetryDistance or turned kRetryTurn from there.
  const OccupancyGrid g = wall_with_gap(0.9);
  RefinedPath refined(Footprint::rectangle(), g, {});
  const Pose2 cornered(5.95 - 0.85 - 0.03, 1.5, 0.0);
  const std::vector<Vec2> back = {cornered.position(), {3.5, 1.5}};
  ASSERT_FALSE(refined.refine(cornered, back, {3.5, 1.5})) << "the search found a way out";
  EXPECT_FALSE(refined.needs_refresh(cornered));
  const double d = RefinedPath::kRetryDistance, a = RefinedPath::kRetryTurn;
  EXPECT_FALSE(refined.needs_refresh({cornered.x - 0.9 * d, cornered.y, cornered.theta}));
  EXPECT_TRUE(refined.needs_refresh({cornered.x - 1.1 * d, cornered.y, cornered.theta}));
  EXPECT_FALSE(refined.needs_refresh({cornered.x, cornered.y, 0.9 * a}));
  EXPECT_TRUE(refined.needs_refresh({cornered.x, cornered.y, -1.1 * a}));
  // Backed off 0.5 m it can turn round: the retry succeeds, and a valid path is not retried.
  const Pose2 backed(cornered.x - 0.5, 1.5, 0.0);
  ASSERT_TRUE(refined.refine(backed, {backed.position(), {3.5, 1.5}}, {3.5, 1.5}))
      << refined.last().reason;
  EXPECT_FALSE(refined.needs_refresh(backed));
  // A path merely invalidated (not a failed search) waits for its owner to search again.
  refined.invalidate();
  EXPECT_FALSE(refined.needs_refresh({backed.x - 1.0, 1.5, 0.0}));
}

// gap_world (test_support.hpp) is wall_with_gap as obstacles.
TEST(RefinedPath, TheKnownObstaclesRasterisedFinerPassAGapThePriorCloses) {
  const World w = testing::gap_world(0.1);
  const OccupancyGrid prior = OccupancyGrid::from_world(w, {{0.0, 0.0}, {6.0, 3.0}}, 0.05);
  const Pose2 start(0.8, 1.5, 0.0);
  RefinementParams p;
  p.collision_subdivision = 1;
  RefinedPath coarse(Footprint::rectangle(), prior, w, p);
  EXPECT_FALSE(coarse.refine(start, centres(prior, straight_path(prior)), {5.2, 1.5}));
  p.collision_subdivision = 2;
  RefinedPath fine(Footprint::rectangle(), prior, w, p);
  ASSERT_TRUE(fine.refine(start, centres(prior, straight_path(prior)), {5.2, 1.5}))
      << fine.last().reason;
  // The prior split into subcells is no finer than the prior: closed again.
  RefinedPath split(Footprint::rectangle(), prior, p);
  EXPECT_FALSE(split.refine(start, centres(prior, straight_path(prior)), {5.2, 1.5}));

  // Hits on something new in the gap block the path ahead; hits on the known wall do not.
  auto scan_of = [](const std::vector<Vec2>& points) {
    Scan scan;
    scan.origin = Pose2(0.8, 1.5, 0.0);
    for (const Vec2& p : points) {
      const Vec2 d = p - scan.origin.position();
      scan.hit_beams.push_back(static_cast<int>(scan.angles.size()));
      scan.angles.push_back(std::atan2(d.y(), d.x()));
      scan.ranges.push_back(d.norm());
      scan.hit.push_back(true);
      scan.points.push_back(p);
      scan.hit_ranges.push_back(d.norm());
    }
    return scan;
  };
  std::vector<Vec2> on_wall, in_gap;
  for (double y = 0.2; y < 1.1; y += 0.05) on_wall.emplace_back(2.9, y);
  for (double y = 1.45; y < 1.56; y += 0.02) in_gap.emplace_back(2.95, y);
  EXPECT_FALSE(fine.add_hits(scan_of(on_wall)));
  EXPECT_TRUE(fine.valid());
  EXPECT_TRUE(fine.add_hits(scan_of(in_gap)));
  EXPECT_FALSE(fine.valid());
  EXPECT_FALSE(fine.refine(start, centres(prior, straight_path(prior)), {5.2, 1.5}));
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
    if ((pose.position() - refined.poses().back().position()).norm() > 0.9) {
      EXPECT_NEAR(ahead, 0.8, 0.12);
    }
  }
  // Past the end, the end itself (within the goal tolerance of the goal).
  EXPECT_EQ(refined.carrot(refined.poses().back()), refined.poses().back().position());
  EXPECT_LE((refined.poses().back().position() - Vec2(5.5, 1.5)).norm(),
            0.8 * p.goal_tolerance + 1e-9);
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

// Facing away from the gap of wall_with_gap(0.9): the refined path starts by turning on the
// spot, and `ref` is what following it from the start says.
class PivotAtTheStart : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(refined.refine(start, centres(g, straight_path(g)), {5.5, 1.5}));
    ref = refined.follow(start);
    ASSERT_TRUE(ref.pivot);
  }
  const OccupancyGrid g = wall_with_gap(0.9);
  RefinedPath refined{Footprint::rectangle(), g, RefinementParams{}};
  const Pose2 start{1.0, 1.5, 3.0};
  PathReference ref;
};

TEST_F(PivotAtTheStart, APivotOnThePathIsMadeWhereThePathMakesIt) {
  EXPECT_EQ(ref.carrot, start.position());
  EXPECT_EQ(ref.stop, 0.0);
  EXPECT_EQ(ref.pivot_distance, 0.0);
  // The signed turn ends at the pivot's last heading, and the outline has room for it.
  EXPECT_NEAR(angle_difference(wrap_angle(start.theta + ref.turn), ref.heading), 0.0, 1e-9);
  EXPECT_GE(std::abs(ref.turn), RefinementParams{}.pivot_threshold);
  EXPECT_TRUE(refined.pivot_free(start, ref.turn));
  // Turned most of the way: still pivoting, by what is left.
  const Pose2 half(start.x, start.y, wrap_angle(start.theta + 0.5 * ref.turn));
  const PathReference mid = refined.follow(half);
  ASSERT_TRUE(mid.pivot);
  EXPECT_NEAR(mid.turn, 0.5 * ref.turn, 1e-6);
  // Turned: the carrot runs ahead along the path, and the way left is shorter.
  const double before = refined.remaining();
  const Pose2 turned(start.x, start.y, ref.heading);
  const PathReference after = refined.follow(turned);
  EXPECT_FALSE(after.pivot);
  EXPECT_TRUE(std::isinf(after.pivot_distance));  // no pivot left within the look-ahead
  EXPECT_GT((after.carrot - start.position()).norm(), 0.5);
  EXPECT_LT(refined.remaining(), before - 0.3 * 0.5 * std::abs(ref.turn) + 1e-9);
}

TEST_F(PivotAtTheStart, APivotMadeIsNotMadeAgainWhenTheHeadingDriftsAfterIt) {
  ASSERT_LT(ref.pivot_end, refined.poses().size());
  EXPECT_NEAR(refined.poses()[ref.pivot_end].theta, ref.heading, 1e-12);
  // Turned, then a step on with the heading 0.1 rad off the path's (more than pivot_done):
  // without pivot_made the path would stop the chair to turn by that again.
  const double drift = 0.1;
  ASSERT_GT(drift, RefinementParams{}.pivot_done);
  const Pose2 drifted(start.x + 0.02 * std::cos(ref.heading),
                      start.y + 0.02 * std::sin(ref.heading), wrap_angle(ref.heading + drift));
  const PathReference stops = refined.follow(drifted);
  EXPECT_TRUE(stops.pivot);
  EXPECT_NEAR(stops.turn, -drift, 1e-6);
  // Made: the carrot runs ahead along the path instead, as after a pivot that ended on heading.
  refined.pivot_made(ref.pivot_end);
  const PathReference on = refined.follow(drifted);
  EXPECT_FALSE(on.pivot);
  EXPECT_TRUE(std::isinf(on.pivot_distance));
  EXPECT_GT((on.carrot - drifted.position()).norm(), 0.5);
  // A new search forgets it: its pivot at the start is made again.
  ASSERT_TRUE(refined.refine(start, centres(g, straight_path(g)), {5.5, 1.5}));
  EXPECT_TRUE(refined.follow(start).pivot);
  // An index past the path's end is ignored.
  refined.pivot_made(refined.poses().size());
  EXPECT_TRUE(refined.follow(start).pivot);
}

TEST(RefinedPath, TheWayLeftShrinksAlongThePath) {
  const OccupancyGrid g = wall_with_gap(0.9);
  RefinedPath refined(Footprint::rectangle(), g, {});
  ASSERT_TRUE(refined.refine({0.8, 1.5, 0.4}, centres(g, straight_path(g)), {5.5, 1.5}));
  double last = std::numeric_limits<double>::infinity();
  for (const Pose2& pose : refined.poses()) {
    refined.follow(pose);
    EXPECT_LE(refined.remaining(), last + 1e-9);
    last = refined.remaining();
  }
  EXPECT_NEAR(last, 0.0, 1e-9);  // the path ends at the goal: nothing beyond it
}

TEST(RefinedPath, TightOnlyNearTheGap) {
  const OccupancyGrid g = wall_with_gap(0.9);
  RefinedPath refined(Footprint::rectangle(), g, {});
  ASSERT_TRUE(refined.refine({0.8, 1.5, 0.0}, centres(g, straight_path(g)), {5.5, 1.5}));
  FootprintSearch check(Footprint::rectangle());
  check.set_grid(g);
  bool seen_tight = false;
  for (const Pose2& pose : refined.poses()) {
    refined.follow(pose);
    const bool tight = refined.tight(0.15, 0.3, 1.0);
    // Tight exactly when some pose of the path within the window comes that close.
    bool expect = false;
    for (const Pose2& q : refined.poses()) {
      const double ds = q.x - pose.x;  // the path runs along +x here
      if (ds >= -0.3 - 0.2 && ds <= 1.0 + 0.2 && check.collides(q, 0.15)) expect = true;
    }
    if (!expect) {
      EXPECT_FALSE(tight) << pose.x;
    }
    if (std::abs(pose.x - 2.7) < 0.3) {
      EXPECT_TRUE(tight) << pose.x;  // the nose in the gap
    }
    seen_tight = seen_tight || tight;
  }
  EXPECT_TRUE(seen_tight);
  // At the start, 2 m from the wall: open.
  refined.refine({0.8, 1.5, 0.0}, centres(g, straight_path(g)), {5.5, 1.5});
  refined.follow({0.8, 1.5, 0.0});
  EXPECT_FALSE(refined.tight(0.15, 0.3, 1.0));
}

TEST(RefinedPath, APathMovedSidewaysIsClearOnlyWhereItsMovedPosesAre) {
  // Through a 0.9 m gap the 0.7 m chair has 0.1 m a side: moved 5 cm sideways it keeps 5 cm
  // from the jambs, moved 9 cm it comes within the 1 cm margin of one.
  const OccupancyGrid g = wall_with_gap(0.9);
  RefinedPath refined(Footprint::rectangle(), g, {});
  ASSERT_TRUE(refined.refine({0.8, 1.5, 0.0}, centres(g, straight_path(g)), {5.5, 1.5}));
  FootprintSearch check(Footprint::rectangle());
  check.set_grid(g);
  const Pose2 at(1.5, 1.5, 0.0);
  refined.follow(at);
  EXPECT_TRUE(refined.shifted_clear({0.0, 0.0}, 3.0, 0.01));
  for (const double dy : {-0.09, -0.05, 0.0, 0.05, 0.09}) {
    // As the poses moved one by one say (the path runs along y = 1.5 here).
    bool expect = true;
    for (const Pose2& q : refined.poses()) {
      if (q.x >= at.x - 0.1 && q.x <= at.x + 3.0 && check.collides({q.x, q.y + dy, q.theta}, 0.01))
        expect = false;
    }
    EXPECT_EQ(refined.shifted_clear({0.0, dy}, 3.0, 0.01), expect) << dy;
    EXPECT_EQ(expect, std::abs(dy) < 0.085) << dy;
    // Only the stretch asked about counts: 0.3 m ahead the nose is still short of the wall.
    EXPECT_TRUE(refined.shifted_clear({0.0, dy}, 0.3, 0.01)) << dy;
  }
}

TEST(RefinedPath, NoRoomToPivotBesideAWall) {
  const OccupancyGrid g = wall_with_gap(0.9);
  RefinedPath refined(Footprint::rectangle(), g, {});
  // Nose 0.1 m short of the wall, beside the gap: turning sweeps the front corners into it.
  const Pose2 pose(2.0, 0.6, 0.0);
  EXPECT_FALSE(refined.pivot_free(pose, 1.5));
  EXPECT_FALSE(refined.pivot_free(pose, -1.5));
  // In the open middle of the room it has room either way, and for no turn at all.
  EXPECT_TRUE(refined.pivot_free({1.2, 1.5, 0.0}, 3.0));
  EXPECT_TRUE(refined.pivot_free({1.2, 1.5, 0.0}, -3.0));
  EXPECT_TRUE(refined.pivot_free({1.2, 1.5, 0.0}, 0.0));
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
