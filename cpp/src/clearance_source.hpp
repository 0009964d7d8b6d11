#pragma once
// The two clearance backends behind one interface (internal): LocalClearance holds one and adds
// what does not depend on how distances are computed (the arc check, the sweep rate).

#include <cstddef>
#include <memory>

#include "chairnav/footprint.hpp"
#include "chairnav/geometry.hpp"
#include "chairnav/world.hpp"

namespace chairnav {

/// Distances from one footprint to the obstacles gathered near the chair.
class ClearanceSource {
 public:
  virtual ~ClearanceSource() = default;
  /// Selects the obstacles whose bounding box overlaps `region` [m], ordered by `anchor` [m].
  virtual void gather(const World& world, const Aabb2& region, const Vec2& anchor) = 0;
  /// Selects, of the obstacles whose bounding box overlaps `region` [m], at least those that can
  /// be the nearest one to the footprint at a pose none of whose footprint points lies farther
  /// than `reach` [m] from where it is at `pose`: the obstacles within d0 + 2 reach of the
  /// footprint at `pose`, d0 the nearest one's distance (the distance to an obstacle changes by
  /// at most `reach` between the two poses, so a farther one stays farther than the nearest one
  /// at `pose` then is). `region` is centred on `pose`'s position, which orders them. For every
  /// such pose, clearance() then returns what it would after gather(world, region, position).
  virtual void gather_near(const World& world, const Aabb2& region, const Pose2& pose,
                           double reach) = 0;
  virtual std::size_t gathered() const = 0;
  /// World index of the k-th gathered obstacle (k < gathered()).
  virtual int index(std::size_t k) const = 0;
  /// Distance [m] to the nearest gathered obstacle (<= 0 on contact); +inf beyond `cap` [m].
  virtual double clearance(const Pose2& pose, double cap) const = 0;
  /// Exact distance and nearest points to the k-th gathered obstacle (k < gathered()).
  virtual DistanceResult distance_to(std::size_t k, const Pose2& pose) const = 0;
};

/// Closed-form planar distances (analytic_clearance.cpp).
std::unique_ptr<ClearanceSource> make_analytic_clearance(const Footprint& footprint);
/// FCL pair queries (fcl_clearance.cpp).
std::unique_ptr<ClearanceSource> make_fcl_clearance(const Footprint& footprint);

}  // namespace chairnav
