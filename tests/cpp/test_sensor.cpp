#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "chairnav/errors.hpp"
#include "chairnav/grid.hpp"
#include "chairnav/sensor.hpp"
#include "chairnav/world.hpp"
#include "test_support.hpp"

using namespace chairnav;
using chairnav::testing::expect_throw_message;
constexpr double kPi = 3.14159265358979323846;

namespace {
SensorParams params(int beams, double fov, double range, double noise = 0.0,
                    std::uint64_t seed = 0) {
  SensorParams p;
  p.beams = beams;
  p.field_of_view = fov;
  p.max_range = range;
  p.range_noise_std = noise;
  p.seed = seed;
  return p;
}

// The nearest float32 value, what a LaserScan field holds.
double as_float32(double x) { return static_cast<double>(static_cast<float>(x)); }

// How far a float32 range (rounded to nearest) may lie from the exact one, up to range r [m].
double float32_tolerance(double r) { return std::ldexp(r, -24) + 1e-12; }

}  // namespace

TEST(RangeSensor, BeamAnglesSpreadOverFieldOfViewInclusive) {
  RangeSensor s(params(5, kPi, 3.0));
  const auto a = s.beam_angles();
  ASSERT_EQ(a.size(), 5u);
  // LaserScan's layout: the first angle and the increment are float32 values.
  EXPECT_EQ(a[0], as_float32(-kPi / 2));
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(a[i], -kPi / 2 + i * kPi / 4, 1e-7);
    EXPECT_EQ(a[i], a[0] + i * as_float32(kPi / 4));
  }
}

TEST(RangeSensor, FullCircleDoesNotRepeatTheFirstBeam) {
  RangeSensor s(params(8, 2 * kPi, 3.0));
  const auto a = s.beam_angles();
  ASSERT_EQ(a.size(), 8u);
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(a[i], -kPi + i * kPi / 4, 1e-7);
  RangeSensor one(params(1, 1.0, 3.0));
  EXPECT_EQ(one.beam_angles(), std::vector<double>{0.0});
}

TEST(RangeSensor, RangesToAWallMatchClosedForm) {
  // A wall whose face is the line x = 2: a beam at angle a from the origin meets it at 2 / cos a.
  World w;
  w.add_box({2.5, 0.0}, {1.0, 20.0});
  RangeSensor s(params(61, kPi / 2, 10.0));
  const Scan scan = s.scan(w, Pose2(0, 0, 0));
  ASSERT_EQ(scan.ranges.size(), 61u);
  ASSERT_EQ(scan.points.size(), 61u);
  for (int i = 0; i < 61; ++i) {
    EXPECT_TRUE(scan.hit[i]);
    EXPECT_NEAR(scan.ranges[i], 2.0 / std::cos(scan.angles[i]), float32_tolerance(3.0));
    EXPECT_NEAR(scan.points[i].x(), 2.0, float32_tolerance(3.0));
  }
}

TEST(RangeSensor, RangesToACircleMatchClosedForm) {
  World w;
  w.add_circle({3.0, 0.0}, 1.0);
  RangeSensor s(params(181, kPi, 10.0));
  const Scan scan = s.scan(w, Pose2(0, 0, 0));
  int hits = 0;
  for (int i = 0; i < 181; ++i) {
    const double a = scan.angles[i];
    // Ray-circle intersection: t = 3 cos a - sqrt(1 - 9 sin^2 a), when the discriminant is >= 0.
    const double disc = 1.0 - 9.0 * std::sin(a) * std::sin(a);
    const bool expected = std::cos(a) > 0 && disc >= 0;
    if (std::abs(disc) < 1e-9) continue;  // grazing beams: either answer is right
    EXPECT_EQ(scan.hit[i], expected) << "beam " << i;
    if (expected) {
      ++hits;
      EXPECT_NEAR(scan.ranges[i], 3.0 * std::cos(a) - std::sqrt(disc), float32_tolerance(3.0));
    } else {
      EXPECT_EQ(scan.ranges[i], 10.0);
    }
  }
  // Half-angle of the circle seen from the origin: asin(1/3) = 19.47 deg -> 39 one-degree beams.
  EXPECT_EQ(hits, 39);
  EXPECT_EQ(scan.points.size(), static_cast<std::size_t>(hits));
}

TEST(RangeSensor, SeesOnlyWhatIsWithinMaxRangeAndTheFieldOfView) {
  auto polar = [](double r, double deg) {
    return Vec2(r * std::cos(deg * kPi / 180), r * std::sin(deg * kPi / 180));
  };
  World w;
  w.add_circle({6.0, 0.0}, 0.5);          // ahead, but 5.5 m away: beyond the range
  w.add_circle({-3.0, 0.0}, 0.5);         // straight behind
  w.add_circle(polar(3.0, -100.0), 0.4);  // spans -107.7..-92.3 deg: just outside the 180 deg view
  w.add_circle(polar(3.0, 60.0), 0.3);    // spans 54.3..65.7 deg: beams 55..65 see it
  RangeSensor s(params(181, kPi, 5.0));
  const Scan scan = s.scan(w, Pose2(0, 0, 0));
  ASSERT_EQ(scan.points.size(), 11u);
  for (std::size_t k = 0; k < scan.points.size(); ++k) {
    EXPECT_EQ(scan.hit_beams[k], 90 + 55 + static_cast<int>(k));
    EXPECT_NEAR((scan.points[k] - polar(3.0, 60.0)).norm(), 0.3, float32_tolerance(3.0));
  }
}

TEST(RangeSensor, UsesUnknownObstaclesToo) {
  World w;
  w.add_box({3.0, 0.0}, {1.0, 1.0}, 0.0, /*known=*/false);
  RangeSensor s(params(1, 0.1, 10.0));
  const Scan scan = s.scan(w, Pose2(0, 0, 0));
  ASSERT_TRUE(scan.hit[0]);
  EXPECT_NEAR(scan.ranges[0], 2.5, 1e-12);
}

TEST(RangeSensor, MountingOffsetMovesAndTurnsTheBeams) {
  World w;
  w.add_box({0.0, 5.5}, {20.0, 1.0});  // wall face at y = 5
  SensorParams p = params(1, 0.1, 10.0);
  p.mounting = Pose2(0.5, 0.0, kPi / 2);  // 0.5 m ahead of the axle, looking left
  RangeSensor s(p);
  // Chair at (1, 1) heading +x: the sensor sits at (1.5, 1) and looks along +y.
  const Scan scan = s.scan(w, Pose2(1, 1, 0));
  EXPECT_NEAR(scan.origin.x, 1.5, 1e-12);
  EXPECT_NEAR(scan.origin.y, 1.0, 1e-12);
  ASSERT_TRUE(scan.hit[0]);
  EXPECT_NEAR(scan.ranges[0], 4.0, float32_tolerance(4.0));
  EXPECT_NEAR(scan.points[0].x(), 1.5, float32_tolerance(4.0));
}

TEST(RangeSensor, MarksTheCellTheObstacleOccupiesEvenOnACellEdge) {
  // Wall face exactly on the grid line x = 2 (resolution 0.5): the hit cell is the one beyond
  // the edge, column 4, which the wall occupies.
  World w;
  w.add_box({2.5, 0.0}, {1.0, 20.0});
  OccupancyGrid g(20, 20, 0.5, Vec2(-5.0, -5.0));
  RangeSensor s(params(31, kPi / 3, 10.0));
  const Scan scan = s.scan(w, Pose2(0, 0.1, 0), g);
  ASSERT_FALSE(scan.cells.empty());
  const OccupancyGrid truth = OccupancyGrid::from_world(w, g.bounds(), 0.5, false);
  std::set<std::pair<int, int>> unique;
  for (const Cell& c : scan.cells) {
    EXPECT_EQ(c.col, 14) << to_string(c);
    EXPECT_TRUE(truth.is_blocked(c)) << to_string(c);
    EXPECT_TRUE(unique.insert({c.row, c.col}).second) << "duplicate " << to_string(c);
  }
  // Every hit lands in one of the marked cells (a float32 range stops short of the face by up to
  // 2^-24 of itself).
  for (const Vec2& p : scan.points) {
    const Cell c = g.world_to_cell(p + Vec2(1e-6, 0));
    bool found = false;
    for (const Cell& m : scan.cells) found = found || m == c;
    EXPECT_TRUE(found);
  }
}

TEST(RangeSensor, NoiselessHitCellsAreAlwaysBlockedInTheTrueGrid) {
  // Randomised: obstacles of every shape, poses all over the map.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-4.0, 4.0), ang(-kPi, kPi);
  for (int trial = 0; trial < 20; ++trial) {
    World w;
    for (int k = 0; k < 4; ++k) {
      w.add_box({u(rng), u(rng)}, {0.3 + 0.1 * k, 0.8}, ang(rng), k % 2 == 0);
      w.add_circle({u(rng), u(rng)}, 0.2 + 0.1 * k, k % 2 == 1);
    }
    const Aabb2 b{{-5, -5}, {5, 5}};
    const OccupancyGrid truth = OccupancyGrid::from_world(w, b, 0.25, false);
    RangeSensor s(params(90, 2 * kPi, 6.0));
    Pose2 pose(u(rng), u(rng), ang(rng));
    if (w.collides(Footprint::circle(0.05), pose)) continue;
    const Scan scan = s.scan(w, pose, truth);
    for (const Cell& c : scan.cells) {
      ASSERT_TRUE(truth.in_bounds(c));
      EXPECT_TRUE(truth.is_blocked(c)) << "trial " << trial << " cell " << to_string(c);
    }
  }
}

TEST(RangeSensor, NoiseIsSeededGaussianAndCellsStayInsideTheGrid) {
  World w;
  w.add_box({2.5, 0.0}, {1.0, 40.0});            // face at x = 2, reaching beyond the grid in y
  OccupancyGrid g(8, 8, 0.5, Vec2(-2.0, -2.0));  // x, y in [-2, 2]: the wall is at its edge
  RangeSensor a(params(181, kPi, 10.0, 0.05, 42));
  RangeSensor b(params(181, kPi, 10.0, 0.05, 42));
  RangeSensor c(params(181, kPi, 10.0, 0.05, 43));
  double sum = 0.0, sq = 0.0;
  int count = 0;
  bool differs = false;
  for (int rep = 0; rep < 20; ++rep) {
    const Scan sa = a.scan(w, Pose2(0, 0, 0), g);
    const Scan sb = b.scan(w, Pose2(0, 0, 0), g);
    const Scan sc = c.scan(w, Pose2(0, 0, 0), g);
    ASSERT_EQ(sa.ranges, sb.ranges);
    differs = differs || sa.ranges != sc.ranges;
    for (const Cell& cell : sa.cells) EXPECT_TRUE(g.in_bounds(cell)) << to_string(cell);
    for (int i = 0; i < 181; ++i) {
      if (!sa.hit[i]) continue;
      EXPECT_GE(sa.ranges[i], 0.0);
      EXPECT_LE(sa.ranges[i], 10.0);
      const double err = sa.ranges[i] - 2.0 / std::cos(sa.angles[i]);
      if (sa.ranges[i] < 10.0) {
        sum += err;
        sq += err * err;
        ++count;
      }
    }
  }
  EXPECT_TRUE(differs);
  ASSERT_GT(count, 2000);
  const double mean = sum / count, sd = std::sqrt(sq / count - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.005);  // 4 standard errors of the mean
  EXPECT_NEAR(sd, 0.05, 0.004);
  a.reseed(42);
  b.reseed(42);
  EXPECT_EQ(a.scan(w, Pose2(0, 0, 0)).ranges, b.scan(w, Pose2(0, 0, 0)).ranges);
}

TEST(RangeSensor, LaserScanIsWhatARosDriverSendsAndScanIsItsHitPoints) {
  World w;
  w.add_box({2.5, 0.0}, {1.0, 2.0});
  w.add_circle({-1.0, 2.0}, 0.4, /*known=*/false);
  SensorParams p = params(91, 1.5 * kPi, 4.0, 0.01, 3);
  p.mounting = Pose2(0.3, -0.1, 0.2);
  RangeSensor a(p), b(p);
  const Pose2 pose(0.2, -0.3, 0.7);
  for (int k = 0; k < 3; ++k) {  // the noise advances alike in both
    const LaserScan ls = a.laser_scan(w, pose);
    const Scan scan = b.scan(w, pose);
    EXPECT_EQ(ls.angle_min, b.beam_angles()[0]);
    EXPECT_EQ(ls.angle_increment, as_float32(1.5 * kPi / 90));
    EXPECT_EQ(ls.range_min, 0.0);
    EXPECT_EQ(ls.range_max, 4.0);
    EXPECT_EQ(ls.mounting.theta, 0.2);
    ASSERT_EQ(ls.ranges.size(), 91u);
    int returns = 0;
    for (int i = 0; i < 91; ++i) {
      const double r = ls.ranges[i];
      EXPECT_EQ(std::isinf(r), !scan.hit[i]) << i;
      if (std::isinf(r)) continue;
      ++returns;
      EXPECT_EQ(r, as_float32(r)) << "beam " << i << " is not a float32 value";
      EXPECT_EQ(r, scan.ranges[i]);
    }
    EXPECT_GT(returns, 10);
    // scan() is the LaserScan's hit points, bit for bit: a bag replay sees what the run saw.
    const Scan back = ls.to_scan(pose);
    ASSERT_EQ(back.points.size(), scan.points.size());
    for (std::size_t i = 0; i < back.points.size(); ++i) EXPECT_EQ(back.points[i], scan.points[i]);
    EXPECT_EQ(back.angles, scan.angles);
  }
}

TEST(RangeSensor, EmptyWorldReturnsNothing) {
  World w;
  RangeSensor s(params(10, kPi, 3.0));
  OccupancyGrid g(4, 4);
  const Scan scan = s.scan(w, Pose2(0, 0, 0), g);
  EXPECT_TRUE(scan.points.empty());
  EXPECT_TRUE(scan.cells.empty());
  for (double r : scan.ranges) EXPECT_EQ(r, 3.0);
}

TEST(RangeSensor, RejectsBadParametersNamingThem) {
  expect_throw_message([] { RangeSensor s(params(0, 1.0, 1.0)); },
                       "beams must be at least 1, got 0");
  expect_throw_message([] { RangeSensor s(params(100001, 1.0, 1.0)); },
                       "beams must be at most 100000, got 100001");
  expect_throw_message([] { RangeSensor s(params(3, 7.0, 1.0)); },
                       "field_of_view must be at most 2 pi");
  expect_throw_message([] { RangeSensor s(params(3, 1.0, -1.0)); }, "max_range must be positive");
  expect_throw_message([] { RangeSensor s(params(3, 1.0, 1.0, -0.1)); },
                       "range_noise_std must be non-negative");
  RangeSensor s(params(3, 1.0, 1.0));
  World w;
  expect_throw_message([&] { s.scan(w, Pose2(std::nan(""), 0, 0)); }, "sensor scan pose");
}
