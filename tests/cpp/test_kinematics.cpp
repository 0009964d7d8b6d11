#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "chairnav/errors.hpp"
#include "chairnav/kinematics.hpp"

using namespace chairnav;

TEST(Kinematics, EulerStepIsEquation8) {
  const Pose2 p(1.0, -2.0, 0.3);
  const Pose2 q = Unicycle::step_euler(p, 0.5, 0.2, 0.1);
  EXPECT_DOUBLE_EQ(q.x, 1.0 + 0.5 * std::cos(0.3) * 0.1);
  EXPECT_DOUBLE_EQ(q.y, -2.0 + 0.5 * std::sin(0.3) * 0.1);
  EXPECT_DOUBLE_EQ(q.theta, 0.3 + 0.2 * 0.1);
}

TEST(Kinematics, ExactArcStaysOnTheClosedFormCircle) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const Pose2 p(5 * u(rng), 5 * u(rng), 3 * u(rng));
    const double v = 0.8 * std::abs(u(rng)), w = 1.5 * u(rng), dt = 0.05 + std::abs(u(rng));
    if (std::abs(w) < 1e-3) continue;
    const Pose2 q = Unicycle::step_exact(p, v, w, dt);
    // Centre of the turning circle, radius v / |w|.
    const double r = v / w;
    const Vec2 centre(p.x - r * std::sin(p.theta), p.y + r * std::cos(p.theta));
    EXPECT_NEAR((Vec2(q.x, q.y) - centre).norm(), std::abs(r), 1e-9);
    EXPECT_NEAR(angle_difference(q.theta, p.theta + w * dt), 0.0, 1e-9);
    // Arc length equals v * dt: chord = 2 r sin(w dt / 2).
    EXPECT_NEAR((Vec2(q.x, q.y) - p.position()).norm(), std::abs(2 * r * std::sin(w * dt / 2)),
                1e-9);
  }
}

TEST(Kinematics, ExactArcWithZeroTurnIsStraight) {
  const Pose2 q = Unicycle::step_exact(Pose2(0, 0, 0.5), 1.0, 0.0, 2.0);
  EXPECT_NEAR(q.x, 2 * std::cos(0.5), 1e-12);
  EXPECT_NEAR(q.y, 2 * std::sin(0.5), 1e-12);
}

TEST(Kinematics, NonHolonomicConstraintHoldsAlongArcs) {
  // Eq. (2): -xdot sin(theta) + ydot cos(theta) = 0, checked by finite differences on fine steps.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    Pose2 p(u(rng), u(rng), 3 * u(rng));
    const double v = 0.8 * std::abs(u(rng)), w = 1.5 * u(rng);
    const double h = 1e-6;
    for (int k = 0; k < 20; ++k) {
      const Pose2 a = Unicycle::step_exact(p, v, w, 0.05 * k);
      const Pose2 b = Unicycle::step_exact(p, v, w, 0.05 * k + h);
      const double xd = (b.x - a.x) / h, yd = (b.y - a.y) / h;
      const double mid = a.theta + 0.5 * w * h;
      EXPECT_NEAR(-xd * std::sin(mid) + yd * std::cos(mid), 0.0, 1e-6);
      EXPECT_NEAR(std::hypot(xd, yd), v, 1e-6);
    }
  }
}

TEST(Kinematics, ClampIsEquations6And7) {
  const Unicycle u({0.8, 1.5});
  const Command a = u.clamp({-0.3, 2.0});
  EXPECT_DOUBLE_EQ(a.v, 0.0);
  EXPECT_DOUBLE_EQ(a.w, 1.5);
  const Command b = u.clamp({1.3, -9.0});
  EXPECT_DOUBLE_EQ(b.v, 0.8);
  EXPECT_DOUBLE_EQ(b.w, -1.5);
  const Command c = u.clamp({0.4, 0.1});
  EXPECT_DOUBLE_EQ(c.v, 0.4);
  EXPECT_DOUBLE_EQ(c.w, 0.1);
}

TEST(Kinematics, LimitsAlwaysHold) {
  UnicycleLimits lim;
  lim.max_linear_acceleration = 0.5;
  lim.max_angular_acceleration = 2.0;
  const Unicycle u(lim);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> d(-3.0, 3.0);
  Command prev{0.0, 0.0};
  Pose2 pose;
  for (int i = 0; i < 5000; ++i) {
    const Command c = u.limit({d(rng), d(rng)}, prev, 0.05);
    EXPECT_GE(c.v, 0.0);
    EXPECT_LE(c.v, lim.max_linear_velocity);
    EXPECT_LE(std::abs(c.w), lim.max_angular_velocity);
    EXPECT_LE(std::abs(c.v - prev.v), 0.5 * 0.05 + 1e-12);
    EXPECT_LE(std::abs(c.w - prev.w), 2.0 * 0.05 + 1e-12);
    const Pose2 next = u.step(pose, c, 0.05);
    // The chair never moves backwards along its heading.
    EXPECT_GE(
        (next.position() - pose.position()).dot(Vec2(std::cos(pose.theta), std::sin(pose.theta))),
        -1e-12);
    pose = next;
    prev = c;
  }
}

TEST(Kinematics, StepClampsTheCommand) {
  const Unicycle u({0.8, 1.5});
  const Pose2 q = u.step(Pose2(), {5.0, 0.0}, 1.0, Integration::Euler);
  EXPECT_DOUBLE_EQ(q.x, 0.8);
}

TEST(Kinematics, BadInputsNameTheValue) {
  try {
    Unicycle({-1.0, 1.0});
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "max_linear_velocity must be positive, got -1");
  }
  const Unicycle u;
  try {
    u.step(Pose2(), {0.5, 0.0}, 0.0);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "dt must be positive, got 0");
  }
  try {
    u.clamp({std::nan(""), 0.0});
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "v must be finite, got nan");
  }
}

TEST(Kinematics, StoppingTurnRateIsTheSlowestOfTopWmaxAndTheBrakingBound) {
  UnicycleLimits l;
  l.max_angular_velocity = 1.5;
  l.max_angular_acceleration = 2.0;
  // Far from the heading: the top rate; near it: sqrt(2 alpha |remaining|), either sign.
  EXPECT_DOUBLE_EQ(stopping_turn_rate(l, 3.0, 0.6), 0.6);
  EXPECT_DOUBLE_EQ(stopping_turn_rate(l, -0.01, 0.6), std::sqrt(2.0 * 2.0 * 0.01));
  EXPECT_DOUBLE_EQ(stopping_turn_rate(l, 0.0, 0.6), 0.0);
  // A top above w_max gives w_max; with alpha_max off only the two caps remain.
  EXPECT_DOUBLE_EQ(stopping_turn_rate(l, 3.0, 5.0), 1.5);
  l.max_angular_acceleration = std::numeric_limits<double>::infinity();
  EXPECT_DOUBLE_EQ(stopping_turn_rate(l, 0.01, 0.6), 0.6);
  // Turning at that rate and braking at alpha_max stops within the remaining angle.
  l.max_angular_acceleration = 2.0;
  for (const double remaining : {0.02, 0.1, 0.5}) {
    const double w = stopping_turn_rate(l, remaining, 10.0);
    EXPECT_LE(w * w / (2.0 * l.max_angular_acceleration), remaining + 1e-12);
  }
}
