#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "chairnav/recovery.hpp"
#include "test_support.hpp"

using namespace chairnav;
using chairnav::testing::expect_throws_with;

namespace {
constexpr double kDt = 0.1;

RecoveryParams params() { return RecoveryParams{}; }
}  // namespace

TEST(Recovery, ProgressIsShorteningTheWayLeftNotMoving) {
  Recovery r(params(), Footprint::rectangle(), kDt);
  r.observe(10.0, 0.0);
  r.observe(9.9, 3.0);  // 0.1 m shorter: not yet progress
  EXPECT_DOUBLE_EQ(r.stalled(3.0), 3.0);
  r.observe(9.7, 4.0);  // 0.3 m shorter than the best: progress
  EXPECT_DOUBLE_EQ(r.stalled(4.0), 0.0);
  r.observe(11.0, 6.0);  // backing away ...
  r.observe(9.7, 8.0);   // ... and returning is not progress
  EXPECT_DOUBLE_EQ(r.stalled(8.0), 4.0);
  EXPECT_FALSE(r.due(8.0));
  EXPECT_TRUE(r.due(9.0));
  EXPECT_FALSE(r.stuck(33.9));
  EXPECT_TRUE(r.stuck(34.0));
}

TEST(Recovery, TriesReplanPivotReverseWaitInTurnAndSkipsReverseWhenNotAllowed) {
  Recovery r(params(), Footprint::rectangle(), kDt);
  r.observe(5.0, 0.0);
  std::vector<RecoveryKind> kinds;
  double t = 5.0;
  for (int k = 0; k < 5; ++k) {
    ASSERT_TRUE(r.due(t));
    kinds.push_back(r.start(t));
    r.end(t);
    t += 5.0;
  }
  EXPECT_EQ(kinds, (std::vector<RecoveryKind>{RecoveryKind::Replan, RecoveryKind::Pivot,
                                              RecoveryKind::Reverse, RecoveryKind::Wait,
                                              RecoveryKind::Replan}));
  RecoveryParams p = params();
  p.allow_reverse = false;
  Recovery forward(p, Footprint::rectangle(), kDt);
  forward.observe(5.0, 0.0);
  kinds.clear();
  for (int k = 0; k < 3; ++k) {
    kinds.push_back(forward.start(5.0 * (k + 1)));
    forward.end(5.0 * (k + 1));
  }
  EXPECT_EQ(kinds, (std::vector<RecoveryKind>{RecoveryKind::Replan, RecoveryKind::Pivot,
                                              RecoveryKind::Wait}));
  EXPECT_EQ(forward.summary(), "1 re-plan, 1 pivot, 1 wait");
}

TEST(Recovery, CyclesThatBeginWhereTheChairNeverLeftAreALoop) {
  Recovery r(params(), Footprint::rectangle(), kDt);
  r.observe(5.0, 0.0);
  const Vec2 spot(2.0, 1.0);
  double t = 5.0;
  // The first cycle, from the spot: replan, pivot, reverse (backing up 1 m), wait.
  for (int k = 0; k < 4; ++k, t += 5.0) {
    const Vec2 at = k == 3 ? Vec2(1.0, 1.0) : spot;
    r.moved_to(at);
    r.start(t, at);
    r.end(t);
    EXPECT_FALSE(r.looping()) << k;
  }
  // Near the spot again (a rebase while backing up made that look like progress), the next
  // cycles begin within kLoopLeave of it, not at it: the second return is a loop, whose spot is
  // the first cycle's.
  const Vec2 returns[] = {{0.6, 0.0}, {-0.4, 1.2}};
  static_assert(sizeof(returns) / sizeof(returns[0]) == Recovery::kLoopReturns);
  for (int cycle = 1; cycle <= Recovery::kLoopReturns; ++cycle) {
    const Vec2 at = spot + returns[cycle - 1];
    r.moved_to(at);
    ASSERT_EQ(r.start(t, at), RecoveryKind::Replan);
    r.end(t);
    t += 5.0;
    EXPECT_EQ(r.looping(), cycle == Recovery::kLoopReturns) << cycle;
    if (cycle == Recovery::kLoopReturns) break;
    for (int k = 0; k < 3; ++k, t += 5.0) {
      r.start(t, spot);
      r.end(t);
    }
  }
  EXPECT_EQ(r.loop_spot(), spot);
  // Leaving the spot by more than kLoopLeave forgets it.
  r.moved_to(spot + Vec2(Recovery::kLoopLeave + 0.01, 0.0));
  EXPECT_FALSE(r.looping());
  // A cycle elsewhere is no loop either.
  Recovery other(params(), Footprint::rectangle(), kDt);
  other.observe(5.0, 0.0);
  for (int k = 0; k < 5; ++k) {
    const Vec2 at(1.0 * k, 0.0);
    other.moved_to(at);
    other.start(5.0 * (k + 1), at);
    other.end(5.0 * (k + 1));
  }
  EXPECT_FALSE(other.looping());
}

TEST(Recovery, PivotTurnsTowardTheWaypointAndStopsAligned) {
  Recovery r(params(), Footprint::rectangle(), kDt);
  World free;
  r.start(0.0);  // replan
  r.end(0.0);
  ASSERT_EQ(r.start(0.0), RecoveryKind::Pivot);
  Pose2 pose(0, 0, 0);
  Command c;
  int steps = 0;
  while (r.command(pose, Vec2(0.0, 5.0), {}, free, 0.1 * steps, c)) {
    EXPECT_EQ(c.v, 0.0);
    EXPECT_GT(c.w, 0.0);  // the short way round, toward +y
    pose = Unicycle::step_exact(pose, c.v, c.w, kDt);
    ASSERT_LT(++steps, 100);
  }
  EXPECT_NEAR(pose.theta, M_PI / 2, 0.1 + 1e-9);
}

// Past the cycle's re-plan and pivot: the third recovery started (Reverse when allowed).
RecoveryKind start_reverse(Recovery& r) {
  r.start(0.0);
  r.end(0.0);
  r.start(0.0);
  r.end(0.0);
  return r.start(0.0);
}

TEST(Recovery, ReverseBacksAlongThePastAndStopsBeforeTheRearTouches) {
  const Footprint chair = Footprint::rectangle();  // rear 0.25 m behind the axle
  std::vector<Vec2> past;
  for (int k = 0; k <= 40; ++k) past.emplace_back(0.05 * k, 0.0);
  World wall;  // 0.5 m behind the rear at the start
  wall.add_box({2.0 - 0.25 - 0.5 - 0.05, 0.0}, {0.1, 3.0});
  Recovery r(params(), chair, kDt);
  ASSERT_EQ(start_reverse(r), RecoveryKind::Reverse);
  Pose2 pose(2.0, 0.0, 0.0);
  Command c;
  int steps = 0;
  while (r.command(pose, Vec2(5.0, 0.0), past, wall, 0.1 * steps, c)) {
    EXPECT_DOUBLE_EQ(c.v, -0.2);
    pose = Unicycle::step_exact(pose, c.v, c.w, kDt);
    EXPECT_FALSE(wall.collides(chair, pose));
    ASSERT_LT(++steps, 100);
  }
  EXPECT_GT(2.0 - pose.x, 0.3);  // it backed up most of the 0.5 m of room ...
  EXPECT_LT(2.0 - pose.x, 0.5);  // ... and stopped short of the wall
  EXPECT_EQ(r.reversals(), 1);
  EXPECT_NEAR(r.reversed_distance(), 2.0 - pose.x, 1e-9);
}

TEST(Recovery, WithoutATrajectoryToBackAlongItBacksStraightUp) {
  // A run that starts facing an obstacle: no past, so straight back, the rear checked.
  const Footprint chair = Footprint::rectangle();
  World wall;  // 0.4 m behind the rear (0.3 m behind the axle)
  wall.add_box({1.0 - 0.3 - 0.4 - 0.05, 0.0}, {0.1, 3.0});
  Recovery r(params(), chair, kDt);
  ASSERT_EQ(start_reverse(r), RecoveryKind::Reverse);
  Pose2 pose(1.0, 0.5, 0.3);
  const Pose2 start = pose;
  Command c;
  int steps = 0;
  while (r.command(pose, Vec2(5.0, 0.5), {}, wall, 0.1 * steps, c)) {
    EXPECT_DOUBLE_EQ(c.v, -0.2);
    pose = Unicycle::step_exact(pose, c.v, c.w, kDt);
    EXPECT_FALSE(wall.collides(chair, pose));
    ASSERT_LT(++steps, 100);
  }
  EXPECT_GT(r.reversed_distance(), 0.1);
  EXPECT_NEAR(pose.theta, start.theta, 0.05);  // straight back along its heading
  EXPECT_LT(pose.x, start.x);
}

TEST(Recovery, AReverseOutsideTheCycleIsCountedAndLeavesTheCycleAlone) {
  // A chair pinned where it stands backs up at once (start_reverse), outside the cycle: the
  // next stall still starts with a re-plan, and the reverse counts as one.
  const Footprint chair = Footprint::rectangle();
  std::vector<Vec2> past;
  for (int k = 0; k <= 40; ++k) past.emplace_back(0.05 * k, 0.0);
  Recovery r(params(), chair, kDt);
  ASSERT_TRUE(r.start_reverse(1.0));
  EXPECT_EQ(r.active(), RecoveryKind::Reverse);
  Pose2 pose(2.0, 0.0, 0.0);
  Command c;
  int steps = 0;
  while (r.command(pose, Vec2(5.0, 0.0), past, World{}, 1.0 + 0.1 * steps, c)) {
    EXPECT_DOUBLE_EQ(c.v, -0.2);
    pose = Unicycle::step_exact(pose, c.v, c.w, kDt);
    ASSERT_LT(++steps, 100);
  }
  // The whole reverse_distance back, to within the 5 cm at which it has reached its target.
  EXPECT_GT(2.0 - pose.x, params().reverse_distance - 0.05);
  EXPECT_LE(2.0 - pose.x, params().reverse_distance + 1e-9);
  EXPECT_EQ(r.count(), 1);
  EXPECT_EQ(r.reversals(), 1);
  EXPECT_EQ(r.summary(), "0 re-plans, 0 pivots, 1 reverse, 0 waits");
  EXPECT_EQ(r.start(20.0), RecoveryKind::Replan);
  // Off: nothing starts.
  RecoveryParams no_reverse = params();
  no_reverse.allow_reverse = false;
  Recovery off(no_reverse, chair, kDt);
  EXPECT_FALSE(off.start_reverse(1.0));
  EXPECT_EQ(off.active(), RecoveryKind::None);
  EXPECT_EQ(off.count(), 0);
}

TEST(Recovery, BadLimitsNameTheField) {
  RecoveryParams p = params();
  p.reverse_speed = 0.5;
  expect_throws_with([&] { Recovery(p, Footprint::rectangle(), kDt); },
                     "reverse_speed must be at most 0.2 m/s, got 0.5");
  p = params();
  p.progress_timeout = std::nan("");
  expect_throws_with([&] { Recovery(p, Footprint::rectangle(), kDt); },
                     "progress_timeout must be finite, got nan");
}
