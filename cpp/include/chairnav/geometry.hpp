#pragma once
/// Planar geometry shared by every part: poses, angle wrapping, small vector helpers.
/// World frame: x, y in metres; angles in radians, counter-clockwise positive, wrapped to (-pi,
/// pi].

#include <Eigen/Core>
#include <algorithm>

namespace chairnav {

/// A point or vector in the plane [m].
using Vec2 = Eigen::Vector2d;

/// Wraps an angle to (-pi, pi] [rad]. Throws InvalidArgument for a non-finite angle.
double wrap_angle(double angle);

/// Signed smallest rotation from `from` to `to`, in (-pi, pi] [rad].
double angle_difference(double to, double from);

/// A planar pose: position of the chair's reference point (centre of the wheel axle) and heading.
/// The largest coordinate or size chairnav accepts [m]: a building is far smaller, and beyond it
/// doubles lose the millimetres the distance queries resolve (and FCL's solvers break down).
inline constexpr double kMaxCoordinate = 1e6;

struct Pose2 {
  double x{0.0};      ///< [m]
  double y{0.0};      ///< [m]
  double theta{0.0};  ///< heading [rad], counter-clockwise from +x

  Pose2() = default;
  Pose2(double x_, double y_, double theta_) : x(x_), y(y_), theta(theta_) {}

  /// Position as a vector [m].
  Vec2 position() const { return {x, y}; }
  /// Maps a point from the body frame (x forward, y left) to the world frame [m].
  Vec2 transform(const Vec2& body_point) const;
  /// The same given cos(theta) `c` and sin(theta) `s` (a caller that has them already).
  Vec2 transform(const Vec2& body_point, double c, double s) const {
    return {x + c * body_point.x() - s * body_point.y(),
            y + s * body_point.x() + c * body_point.y()};
  }
  /// Throws InvalidArgument naming `what` if any component is not finite.
  void validate(const char* what = "pose") const;
};

/// Axis-aligned box in the plane [m].
struct Aabb2 {
  Vec2 min{0.0, 0.0};  ///< lower corner [m]
  Vec2 max{0.0, 0.0};  ///< upper corner [m]

  /// True when the two boxes overlap or touch.
  bool overlaps(const Aabb2& other) const {
    return min.x() <= other.max.x() && other.min.x() <= max.x() && min.y() <= other.max.y() &&
           other.min.y() <= max.y();
  }
  /// The box grown by `margin` on every side [m].
  Aabb2 inflated(double margin) const {
    return {min - Vec2(margin, margin), max + Vec2(margin, margin)};
  }
};

/// 2-D cross product a.x*b.y - a.y*b.x.
inline double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// The point of the segment a-b nearest to `p` [m] (a when the segment is a point).
inline Vec2 closest_point_on_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

}  // namespace chairnav
