#pragma once
// Helpers shared by the C++ tests.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "chairnav/errors.hpp"
#include "chairnav/geometry.hpp"
#include "chairnav/world.hpp"

namespace chairnav::testing {

/// Expects `f()` to throw InvalidArgument whose message is exactly `message`.
template <class F>
void expect_throws_with(F&& f, const std::string& message) {
  try {
    f();
    FAIL() << "no exception, expected: " << message;
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

/// Expects `f()` to throw InvalidArgument whose message contains `needle`.
template <class F>
void expect_throw_message(F&& f, const std::string& needle) {
  try {
    f();
    FAIL() << "expected InvalidArgument containing '" << needle << "'";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

/// `n` random obstacles in the square of half-width `half` [m] about the origin: boxes (a share
/// `box_share`), discs (up to 0.85) and triangles, sizes 0.1 .. `max_size` [m], none with its
/// centre nearer than `free_radius` [m] to `keep_free`.
inline World random_obstacles(std::mt19937& rng, int n, double half, const Vec2& keep_free,
                              double free_radius, double max_size, double box_share) {
  constexpr double kPi = 3.14159265358979323846;
  std::uniform_real_distribution<double> pos(-half, half), size(0.1, max_size), angle(-kPi, kPi),
      kind(0.0, 1.0);
  World w;
  while (static_cast<int>(w.size()) < n) {
    const Vec2 c(pos(rng), pos(rng));
    if ((c - keep_free).norm() < free_radius) continue;
    const double k = kind(rng);
    if (k < box_share) {
      w.add_box(c, {size(rng), size(rng)}, angle(rng));
    } else if (k < 0.85) {
      w.add_circle(c, 0.5 * size(rng));
    } else {
      const double r = size(rng), a = angle(rng);
      w.add_polygon({c + r * Vec2(std::cos(a), std::sin(a)),
                     c + r * Vec2(std::cos(a + 2.2), std::sin(a + 2.2)),
                     c + r * Vec2(std::cos(a + 4.1), std::sin(a + 4.1))});
    }
  }
  return w;
}

/// A 6 x 3 m room (outer walls `wall` [m] thick) with a wall across x in [2.9, 3.1] leaving y
/// in (1.11, 1.89) open: a 0.78 m gap whose edges lie just past the 0.05 m cell edges at 1.10
/// and 1.90, so that the 0.05 m raster closes it to 0.70 m, the 0.025 m raster only to 0.75 m.
inline World gap_world(double wall = 0.2) {
  World w;
  w.add_box({3.0, 0.0}, {6.0, wall});
  w.add_box({3.0, 3.0}, {6.0, wall});
  w.add_box({0.0, 1.5}, {wall, 3.0});
  w.add_box({6.0, 1.5}, {wall, 3.0});
  w.add_box({3.0, 0.555}, {0.2, 1.11});
  w.add_box({3.0, 2.445}, {0.2, 1.11});
  return w;
}

}  // namespace chairnav::testing
