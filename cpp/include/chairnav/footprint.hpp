#pragma once
/// The chair's shape in its body frame (x forward, y left, origin at the reference point: the
/// centre of the driven wheel axle, the point whose motion the unicycle model describes).

#include <array>

#include "chairnav/geometry.hpp"

namespace chairnav {

/// Footprint of the chair: a circle about the reference point, or a rectangle whose centre sits
/// `offset` metres ahead of the reference point.
class Footprint {
 public:
  enum class Shape { Circle, Rectangle };

  /// A disc of `radius` [m] centred on the reference point.
  static Footprint circle(double radius);
  /// A `length` x `width` [m] rectangle; its centre lies `offset` [m] ahead of the axle. The
  /// default is a typical rear-wheel-drive power chair: 1.1 m x 0.7 m, axle 0.25 m from the back.
  static Footprint rectangle(double length = 1.1, double width = 0.7, double offset = 0.3);

  Shape shape() const { return shape_; }
  double radius() const { return radius_; }  ///< circle radius [m] (0 for a rectangle)
  double length() const { return length_; }  ///< rectangle length along x [m]
  double width() const { return width_; }    ///< rectangle width along y [m]
  double offset() const { return offset_; }  ///< rectangle centre ahead of the axle [m]

  /// Radius of the smallest disc about the reference point that contains the footprint [m]:
  /// what sweeps when the chair turns on the spot.
  double bounding_radius() const;
  /// Radius of the smallest disc about the footprint's own centre that contains it [m].
  double circumradius() const;
  /// Centre of the footprint in the world for a chair at `pose` [m].
  Vec2 center(const Pose2& pose) const { return pose.transform({offset_, 0.0}); }
  /// The same given cos(pose.theta) `c` and sin(pose.theta) `s`.
  Vec2 center(const Pose2& pose, double c, double s) const {
    return pose.transform({offset_, 0.0}, c, s);
  }
  /// World bounding box of the footprint at `pose` [m].
  Aabb2 aabb(const Pose2& pose) const;
  /// Rectangle corners in the world, counter-clockwise (a circle returns its bounding square).
  std::array<Vec2, 4> corners(const Pose2& pose) const;

 private:
  Footprint() = default;
  Shape shape_{Shape::Circle};
  double radius_{0.0};
  double length_{0.0};
  double width_{0.0};
  double offset_{0.0};
};

}  // namespace chairnav
