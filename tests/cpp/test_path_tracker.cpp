// track_path: the tight-passage tracker's closed forms (the pure-pursuit arc through the carrot,
// the regulated speed, the turn on the spot) and its limits.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "chairnav/errors.hpp"
#include "chairnav/path_tracker.hpp"

namespace chairnav {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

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

}  // namespace
}  // namespace chairnav
