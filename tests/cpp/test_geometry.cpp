#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "chairnav/errors.hpp"
#include "chairnav/geometry.hpp"

using namespace chairnav;
constexpr double kPi = 3.14159265358979323846;

TEST(Geometry, WrapAngleStaysInHalfOpenRange) {
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(-kPi), kPi);
  EXPECT_NEAR(wrap_angle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(2 * kPi + 0.25), 0.25, 1e-12);
  EXPECT_NEAR(wrap_angle(-2 * kPi - 0.25), -0.25, 1e-12);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-100.0, 100.0);
  for (int i = 0; i < 10000; ++i) {
    const double a = u(rng);
    const double w = wrap_angle(a);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
    // Same direction: the difference is a whole number of turns.
    const double turns = (a - w) / (2 * kPi);
    EXPECT_NEAR(turns, std::round(turns), 1e-9);
  }
}

TEST(Geometry, WrapAngleRejectsNaN) {
  try {
    wrap_angle(std::nan(""));
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "angle must be finite, got nan");
  }
}

TEST(Geometry, AngleDifferenceTakesShortWay) {
  EXPECT_NEAR(angle_difference(-3.0, 3.0), 2 * kPi - 6.0, 1e-12);
  EXPECT_NEAR(angle_difference(0.5, -0.5), 1.0, 1e-12);
}

TEST(Geometry, PoseTransformRotatesThenTranslates) {
  const Pose2 p(1.0, 2.0, kPi / 2);
  const Vec2 q = p.transform({1.0, 0.0});
  EXPECT_NEAR(q.x(), 1.0, 1e-12);
  EXPECT_NEAR(q.y(), 3.0, 1e-12);
}

TEST(Geometry, PoseValidateNamesTheBadPose) {
  try {
    Pose2(0.0, std::nan(""), 0.0).validate("start");
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "start must be finite, got (0, nan, 0)");
  }
}
