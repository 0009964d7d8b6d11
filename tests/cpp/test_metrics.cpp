#include <gtest/gtest.h>

#include <cmath>

#include "chairnav/errors.hpp"
#include "chairnav/metrics.hpp"

#include "test_support.hpp"

using namespace chairnav;
using chairnav::testing::expect_throw_message;
constexpr double kPi = 3.14159265358979323846;

namespace {
// Samples of a unicycle at constant (v, w) for `n` steps of `dt`, exact arcs.
Trajectory constant_command(double v, double w, double dt, int n) {
  Trajectory tr;
  for (int k = 0; k <= n; ++k) {
    const double t = k * dt;
    tr.t.push_back(t);
    if (std::abs(w) < 1e-12) {
      tr.x.push_back(v * t);
      tr.y.push_back(0.0);
    } else {
      tr.x.push_back(v / w * std::sin(w * t));
      tr.y.push_back(v / w * (1.0 - std::cos(w * t)));
    }
    tr.theta.push_back(w * t);
    tr.v.push_back(v);
    tr.w.push_back(w);
  }
  return tr;
}

}  // namespace

TEST(Metrics, StraightLineAtConstantSpeed) {
  const Trajectory tr = constant_command(0.5, 0.0, 0.1, 100);
  const Metrics m = compute_metrics(tr, 3);
  EXPECT_NEAR(m.path_length, 5.0, 1e-12);
  EXPECT_NEAR(m.duration, 10.0, 1e-12);
  EXPECT_EQ(m.w_min, 0.0);
  EXPECT_EQ(m.w_max, 0.0);
  EXPECT_EQ(m.w_std, 0.0);
  EXPECT_EQ(m.sum_abs_dw, 0.0);
  EXPECT_EQ(m.linear_acc_max, 0.0);
  EXPECT_EQ(m.linear_jerk_max, 0.0);
  EXPECT_EQ(m.angular_jerk_rms, 0.0);
  EXPECT_EQ(m.replans, 3);
  EXPECT_TRUE(std::isinf(m.min_clearance));
  EXPECT_EQ(m.compute_time_mean, 0.0);
}

TEST(Metrics, CircleAtConstantCommandHasChordLengthAndZeroJerk) {
  // A full circle of radius v / w = 2 m in 100 steps: the path length is the polygon's perimeter.
  const double v = 0.8, w = 0.4, dt = 2 * kPi / w / 100;
  const Trajectory tr = constant_command(v, w, dt, 100);
  const Metrics m = compute_metrics(tr);
  EXPECT_NEAR(m.path_length, 100 * 2 * 2.0 * std::sin(kPi / 100), 1e-9);
  EXPECT_NEAR(m.duration, 2 * kPi / w, 1e-9);
  EXPECT_DOUBLE_EQ(m.w_min, 0.4);
  EXPECT_DOUBLE_EQ(m.w_max, 0.4);
  EXPECT_NEAR(m.w_std, 0.0, 1e-15);
  EXPECT_EQ(m.sum_abs_dw, 0.0);
  EXPECT_EQ(m.linear_acc_rms, 0.0);
  EXPECT_EQ(m.angular_acc_max, 0.0);
  EXPECT_EQ(m.linear_jerk_max, 0.0);
  EXPECT_EQ(m.angular_jerk_max, 0.0);
}

TEST(Metrics, SinusoidalCommandsMatchTheirDerivatives) {
  // v = 0.5 + 0.2 sin(W t), w = 0.3 cos(W t) over 10 whole periods: RMS of A W^k sin is A W^k / sqrt 2,
  // the max is A W^k; finite differences at dt = 1 ms are accurate to ~1e-5 relative.
  const double W = 2.0, dt = 1e-3;
  const int n = static_cast<int>(std::round(10 * 2 * kPi / W / dt));
  Trajectory tr;
  for (int k = 0; k <= n; ++k) {
    const double t = k * dt;
    tr.t.push_back(t);
    tr.x.push_back(0.0);
    tr.y.push_back(0.0);
    tr.theta.push_back(0.0);
    tr.v.push_back(0.5 + 0.2 * std::sin(W * t));
    tr.w.push_back(0.3 * std::cos(W * t));
  }
  const Metrics m = compute_metrics(tr);
  EXPECT_NEAR(m.w_min, -0.3, 1e-6);
  EXPECT_NEAR(m.w_max, 0.3, 1e-6);
  EXPECT_NEAR(m.w_std, 0.3 / std::sqrt(2.0), 1e-4);
  // Total variation of 0.3 cos over 10 periods: 10 * 4 * 0.3 (less what sampling misses of the
  // 20 extrema, ~0.3 (W dt)^2 / 2 each).
  EXPECT_NEAR(m.sum_abs_dw, 12.0, 20 * 0.3 * (W * dt) * (W * dt));
  EXPECT_NEAR(m.linear_acc_rms, 0.2 * W / std::sqrt(2.0), 1e-4);
  EXPECT_NEAR(m.linear_acc_max, 0.2 * W, 1e-4);
  EXPECT_NEAR(m.linear_jerk_rms, 0.2 * W * W / std::sqrt(2.0), 1e-3);
  EXPECT_NEAR(m.linear_jerk_max, 0.2 * W * W, 1e-3);
  EXPECT_NEAR(m.angular_acc_rms, 0.3 * W / std::sqrt(2.0), 1e-4);
  EXPECT_NEAR(m.angular_acc_max, 0.3 * W, 1e-4);
  EXPECT_NEAR(m.angular_jerk_rms, 0.3 * W * W / std::sqrt(2.0), 1e-3);
  EXPECT_NEAR(m.angular_jerk_max, 0.3 * W * W, 1e-3);
}

TEST(Metrics, StepInAngularVelocityGivesKnownAccelerationAndJerk) {
  // w jumps from 0 to 1 rad/s between samples 2 and 3 (dt = 0.1): one acceleration of 10 rad/s^2,
  // and jerks +100 and -100 rad/s^3 around it.
  Trajectory tr;
  for (int k = 0; k < 6; ++k) {
    tr.t.push_back(0.1 * k);
    tr.x.push_back(0);
    tr.y.push_back(0);
    tr.theta.push_back(0);
    tr.v.push_back(0.0);
    tr.w.push_back(k >= 3 ? 1.0 : 0.0);
  }
  const Metrics m = compute_metrics(tr);
  EXPECT_NEAR(m.angular_acc_max, 10.0, 1e-9);
  EXPECT_NEAR(m.angular_acc_rms, std::sqrt(100.0 / 5), 1e-9);
  EXPECT_NEAR(m.angular_jerk_max, 100.0, 1e-9);
  EXPECT_NEAR(m.angular_jerk_rms, std::sqrt(2 * 1e4 / 4), 1e-6);
  EXPECT_NEAR(m.sum_abs_dw, 1.0, 1e-12);
  EXPECT_NEAR(m.w_std, 0.5, 1e-12);
}

TEST(Metrics, ClearanceAndComputeTimeSkipNaN) {
  Trajectory tr = constant_command(0.5, 0.0, 0.1, 4);
  tr.clearance = {1.0, 0.4, 0.7, 0.9, std::numeric_limits<double>::infinity()};
  tr.compute_time = {0.01, 0.03, 0.02, 0.02, std::nan("")};
  const Metrics m = compute_metrics(tr);
  EXPECT_DOUBLE_EQ(m.min_clearance, 0.4);
  EXPECT_DOUBLE_EQ(m.compute_time_mean, 0.02);
  EXPECT_DOUBLE_EQ(m.compute_time_max, 0.03);
}

TEST(Metrics, SingleSampleHasZeroFigures) {
  const Metrics m = compute_metrics(constant_command(0.5, 0.2, 0.1, 0));
  EXPECT_EQ(m.path_length, 0.0);
  EXPECT_EQ(m.duration, 0.0);
  EXPECT_DOUBLE_EQ(m.w_min, 0.2);
  EXPECT_EQ(m.linear_acc_max, 0.0);
  EXPECT_EQ(m.angular_jerk_max, 0.0);
}

TEST(Metrics, RejectsBadInputNamingTheArray) {
  expect_throw_message([] { compute_metrics(Trajectory{}); }, "at least one sample, t is empty");
  Trajectory tr = constant_command(0.5, 0.0, 0.1, 3);
  tr.x.pop_back();
  expect_throw_message([&] { compute_metrics(tr); }, "x has 3 samples, t has 4");
  tr = constant_command(0.5, 0.0, 0.1, 3);
  tr.t[2] = tr.t[1];
  expect_throw_message([&] { compute_metrics(tr); }, "t must be strictly increasing, got t[2]");
  tr = constant_command(0.5, 0.0, 0.1, 3);
  tr.w[1] = std::nan("");
  expect_throw_message([&] { compute_metrics(tr); }, "w[1] must be finite, got nan");
  tr = constant_command(0.5, 0.0, 0.1, 3);
  tr.clearance = {1.0, 1.0};
  expect_throw_message([&] { compute_metrics(tr); }, "clearance has 2 samples, t has 4");
  tr.clearance = {1.0, std::nan(""), 1.0, 1.0};
  expect_throw_message([&] { compute_metrics(tr); }, "clearance[1] must be a number");
  tr.clearance.clear();
  expect_throw_message([&] { compute_metrics(tr, -1); }, "replans must be non-negative, got -1");
}
