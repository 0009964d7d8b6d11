// track_path: the tight-passage tracker's closed forms (the pure-pursuit arc through the carrot,
// the regulated speed, the turn on the spot) and its limits; keep_clear, its look-ahead, against
// a brute-force roll-out over random cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "chairnav/errors.hpp"
#include "chairnav/path_tracker.hpp"

namespace chairnav {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

TEST(PathTracker, StraightAheadDrivesAtTheTightSpeed) {
  const TrackerParams p;
  const Command c = track_path({1.0, 2.0, 0.0}, {1.35, 2.0}, kInf, true, p, {});
  EXPECT_DOUBLE_EQ(c.v, p.speed);
  EXPECT_DOUBLE_EQ(c.w, 0.0);
}

TEST(PathTracker, TheArcPassesThroughTheCarrot) {
  const TrackerParams p;
  for (double bearing : {-0.5, -0.2, 0.1, 0.4}) {
    const double d = 0.35;
    const Pose2 pose(0.5, -1.0, 0.7);
    const Vec2 carrot =
        pose.position() + d * Vec2(std::cos(0.7 + bearing), std::sin(0.7 + bearing));
    const Command c = track_path(pose, carrot, kInf, true, p, {});
    EXPECT_NEAR(c.v, p.speed * std::cos(bearing), 1e-12);
    // Pure pursuit's curvature 2 sin(b) / d: the circle through the axle and the carrot tangent
    // to the heading.
    EXPECT_NEAR(c.w / c.v, 2.0 * std::sin(bearing) / d, 1e-9);
    const Pose2 end = Unicycle::step_exact(pose, c.v, c.w, (2.0 * bearing / (c.w / c.v)) / c.v);
    EXPECT_NEAR((end.position() - carrot).norm(), 0.0, 1e-9);
  }
}

TEST(PathTracker, FarOffTheHeadingItTurnsOnTheSpotWhenThereIsRoom) {
  const TrackerParams p;
  const Pose2 pose(0.0, 0.0, 0.0);
  const Command left = track_path(pose, {0.0, 0.4}, kInf, true, p, {});
  EXPECT_EQ(left.v, 0.0);
  EXPECT_GT(left.w, 0.0);
  const Command right = track_path(pose, {0.0, -0.4}, kInf, true, p, {});
  EXPECT_EQ(right.v, 0.0);
  EXPECT_LT(right.w, 0.0);
  // No room to turn: it arcs (slowly: the speed falls with the bearing's cosine).
  const Command arc = track_path(pose, {0.2, 0.35}, kInf, false, p, {});
  EXPECT_GT(arc.v, 0.0);
  EXPECT_GT(arc.w, 0.0);
}

TEST(PathTracker, SlowsForAStopAndKeepsTheTurnRateLimit) {
  const TrackerParams p;
  const Command near = track_path({0.0, 0.0, 0.0}, {0.1, 0.0}, 0.1, true, p, {});
  EXPECT_NEAR(near.v, p.approach * 0.1, 1e-12);
  const Command at = track_path({0.0, 0.0, 0.0}, {0.01, 0.0}, 0.01, true, p, {});
  EXPECT_NEAR(at.v, p.min_speed, 1e-12);
  UnicycleLimits limits;
  limits.max_angular_velocity = 0.2;
  const Command tight = track_path({0.0, 0.0, 0.0}, {0.3, 0.15}, kInf, true, p, limits);
  EXPECT_NEAR(tight.w, 0.2, 1e-12);
  const double bearing = std::atan2(0.15, 0.3);
  EXPECT_NEAR(tight.w / tight.v, 2.0 * std::sin(bearing) / std::hypot(0.3, 0.15), 1e-9);
  EXPECT_EQ(track_path({0.0, 0.0, 0.0}, {0.0, 0.0}, kInf, true, p, {}).v, 0.0);
}

TEST(PathTracker, BadParamsNameTheField) {
  TrackerParams p;
  p.speed = 0.0;
  try {
    p.validate();
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("tight_speed"), std::string::npos) << e.what();
  }
}

// The least clearance [m] of the footprint over the guard's horizon with `c` held (the roll-out
// written out again: ceil(horizon / dt) exact arcs).
double rolled_clearance(const World& w, const Footprint& fp, const Pose2& pose, const Command& c,
                        double dt, double horizon) {
  double least = kInf;
  Pose2 q = pose;
  for (int i = 0; i < static_cast<int>(std::ceil(horizon / dt - 1e-9)); ++i) {
    q = Unicycle::step_exact(q, c.v, c.w, dt);
    least = std::min(least, w.clearance(fp, q));
  }
  return least;
}

TEST(TrackGuard, AClearCommandPassesUnchanged) {
  World open;
  open.add_box({5.0, 0.0}, {0.2, 0.2});
  const Footprint fp = Footprint::rectangle(1.1, 0.7, 0.3);
  const Unicycle u;
  bool changed = true;
  const Command c{0.45, 0.3};
  const Command out =
      keep_clear(open, fp, u, {0.0, 0.0, 0.0}, c, c, 0.1, Integration::ExactArc, {}, &changed);
  EXPECT_EQ(out.v, c.v);
  EXPECT_EQ(out.w, c.w);
  EXPECT_FALSE(changed);
}

TEST(TrackGuard, CuttingTowardAWallGivesWayToTheNearestTurnThatKeepsClear) {
  // A wall along y = 0.40 + 0.05 (its lower face 4 cm above the chair's left side at y 0.35):
  // turning left at 0.4 rad/s brings the front corner into it within 0.6 s, straight on does not.
  World wall;
  wall.add_box({1.0, 0.45}, {4.0, 0.1});
  const Footprint fp = Footprint::rectangle(1.1, 0.7, 0.3);
  const Unicycle u;
  const TrackGuard g;
  const Pose2 pose(0.0, 0.0, 0.0);
  const Command left{0.45, 0.4};
  ASSERT_LT(rolled_clearance(wall, fp, pose, left, 0.1, g.horizon), g.margin);
  bool changed = false;
  const Command out =
      keep_clear(wall, fp, u, pose, left, left, 0.1, Integration::ExactArc, g, &changed);
  EXPECT_TRUE(changed);
  EXPECT_EQ(out.v, left.v);
  EXPECT_LT(out.w, left.w);
  EXPECT_GE(rolled_clearance(wall, fp, pose, out, 0.1, g.horizon), g.margin);
  // The nearest such turn rate: one step less is not clear.
  const Command one_less{left.v, out.w + g.turn_step};
  EXPECT_LT(rolled_clearance(wall, fp, pose, one_less, 0.1, g.horizon), g.margin);
}

TEST(TrackGuard, AgreesWithABruteForceSearchOverRandomCases) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> pos(-0.3, 0.3), ang(-kPi, kPi), w(-1.0, 1.0),
      v(0.05, 0.45);
  const Footprint fp = Footprint::rectangle(1.1, 0.7, 0.3);
  const Unicycle u;
  const TrackGuard g;
  int replaced = 0, kept = 0, none = 0;
  for (int trial = 0; trial < 300; ++trial) {
    World world;
    for (int k = 0; k < 3; ++k) {
      const double a = ang(rng);
      world.add_box({1.05 * std::cos(a), 1.05 * std::sin(a)}, {0.3, 0.3}, ang(rng));
    }
    const Pose2 pose(pos(rng), pos(rng), ang(rng));
    const double now = world.clearance(fp, pose);
    if (now <= 0.0) continue;
    // The margin, or no closer than now where the chair is closer already (effective_margin).
    const double need = now > g.margin ? g.margin : std::max(0.0, now - 1e-9);
    const Command c{v(rng), w(rng)};
    bool changed = false;
    const Command out =
        keep_clear(world, fp, u, pose, c, c, 0.1, Integration::ExactArc, g, &changed);
    if (rolled_clearance(world, fp, pose, c, 0.1, g.horizon) >= need) {
      EXPECT_FALSE(changed);
      EXPECT_EQ(out.w, c.w);
      ++kept;
      continue;
    }
    // Brute force: the first candidate in the guard's order (speed, then |dw|, left first) whose
    // roll-out keeps `need`.
    bool found = false;
    Command best{};
    const int n = static_cast<int>(std::floor(g.turn_range / g.turn_step + 1e-9));
    for (const double speed : {c.v, 0.5 * c.v}) {
      for (int k = (speed == c.v ? 1 : 0); k <= n && !found; ++k) {
        for (const double sign : {1.0, -1.0}) {
          if (found || (k == 0 && sign < 0.0)) continue;
          const Command cand{speed, std::clamp(c.w + sign * k * g.turn_step, -1.5, 1.5)};
          if (rolled_clearance(world, fp, pose, cand, 0.1, g.horizon) >= need) {
            found = true;
            best = cand;
          }
        }
      }
      if (found) break;
    }
    EXPECT_EQ(changed, found) << "trial " << trial;
    if (found) {
      EXPECT_DOUBLE_EQ(out.v, best.v) << "trial " << trial;
      EXPECT_DOUBLE_EQ(out.w, best.w) << "trial " << trial;
      ++replaced;
    } else {
      EXPECT_EQ(out.w, c.w);
      ++none;
    }
  }
  // The cases exercise all three outcomes.
  EXPECT_GT(kept, 20);
  EXPECT_GT(replaced, 20);
  EXPECT_GT(none, 0);
}

TEST(TrackGuard, TurnsOnTheSpotContactAndTheAccelerationWindow) {
  World wall;
  wall.add_box({1.0, 0.45}, {4.0, 0.1});
  const Footprint fp = Footprint::rectangle(1.1, 0.7, 0.3);
  // A turn on the spot passes unchanged (the navigator proves that sweep itself).
  const Command pivot{0.0, 0.6};
  const Command p =
      keep_clear(wall, fp, Unicycle{}, {0.0, 0.0, 0.0}, pivot, pivot, 0.1, Integration::ExactArc);
  EXPECT_EQ(p.w, pivot.w);
  // Already touching a (coarse) obstacle: only the bumper judges.
  const Command c{0.45, 0.4};
  const Command touching =
      keep_clear(wall, fp, Unicycle{}, {0.0, 0.06, 0.0}, c, c, 0.1, Integration::ExactArc);
  EXPECT_EQ(touching.w, c.w);
  // With alpha_max, every candidate lies in the window around the last command: a window that
  // reaches the turn the unbounded chair takes gives that turn, one short of it leaves nothing
  // clear there (not even at half speed, toward this wall), and the command stands.
  bool changed = false;
  const Command free = keep_clear(wall, fp, Unicycle{}, {0.0, 0.0, 0.0}, c, c, 0.1,
                                  Integration::ExactArc, {}, &changed);
  ASSERT_TRUE(changed);
  ASSERT_GT(std::abs(free.w - c.w), 0.1);
  UnicycleLimits reach, short_of;
  reach.max_angular_acceleration = (std::abs(free.w - c.w) + 1e-9) / 0.1;
  short_of.max_angular_acceleration = 0.8 * std::abs(free.w - c.w) / 0.1;
  const Command reached = keep_clear(wall, fp, Unicycle(reach), {0.0, 0.0, 0.0}, c, c, 0.1,
                                     Integration::ExactArc, {}, &changed);
  EXPECT_TRUE(changed);
  EXPECT_NEAR(reached.w, free.w, 1e-9);
  const Command held = keep_clear(wall, fp, Unicycle(short_of), {0.0, 0.0, 0.0}, c, c, 0.1,
                                  Integration::ExactArc, {}, &changed);
  EXPECT_FALSE(changed);
  EXPECT_EQ(held.w, c.w);
  UnicycleLimits lim;
  lim.max_angular_acceleration = 1.0;  // 0.1 rad/s per step
  const Command out =
      keep_clear(wall, fp, Unicycle(lim), {0.0, 0.0, 0.0}, c, c, 0.1, Integration::ExactArc);
  EXPECT_LE(std::abs(out.w - c.w), 0.1 + 1e-12);
}

TEST(TrackGuard, BadParamsNameTheField) {
  TrackGuard g;
  g.turn_step = 0.0;
  try {
    g.validate();
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("turn_step"), std::string::npos) << e.what();
  }
  // keep_clear checks its guard and period itself: a zero step would never end its search.
  World wall;
  wall.add_box({1.0, 0.45}, {4.0, 0.1});
  const Command c{0.45, 0.4};
  EXPECT_THROW(keep_clear(wall, Footprint::rectangle(), Unicycle{}, {0.0, 0.0, 0.0}, c, c, 0.1,
                          Integration::ExactArc, g),
               InvalidArgument);
  EXPECT_THROW(keep_clear(wall, Footprint::rectangle(), Unicycle{}, {0.0, 0.0, 0.0}, c, c, 0.0,
                          Integration::ExactArc),
               InvalidArgument);
}

}  // namespace
}  // namespace chairnav
