// The FCL clearance backend: exact FCL pair queries (ClearanceQuery) against the gathered
// obstacles, nearest first, and World::distance_to for one obstacle.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "clearance_source.hpp"

namespace chairnav {

namespace {

class FclClearance final : public ClearanceSource {
 public:
  explicit FclClearance(const Footprint& footprint)
      : footprint_(footprint), query_(footprint, ObstacleFilter::All) {}

  void gather(const World& world, const Aabb2& region, const Vec2& anchor) override {
    world_ = &world;
    Aabb2 r = region;
    if (!std::isfinite(r.min.x()) || !std::isfinite(r.min.y()) || !std::isfinite(r.max.x()) ||
        !std::isfinite(r.max.y())) {
      // World::query_region wants a finite box: every obstacle's bounding box, then.
      r = {anchor, anchor};
      for (const auto& o : world.obstacles()) {
        r.min = r.min.cwiseMin(o.aabb.min);
        r.max = r.max.cwiseMax(o.aabb.max);
      }
    }
    query_.gather(world, r);
  }
  void gather_near(const World& world, const Aabb2& region, const Pose2& pose,
                   double reach) override {
    world_ = &world;
    // ClearanceQuery gathers by region only: the square about the position that holds every
    // obstacle within d0 + 2 reach of the footprint (which lies within bounding_radius of the
    // position), d0 bounded from above without trigonometry: the footprint holds the disc of
    // radius `inner` about its centre fc, each obstacle its own centre. Distances here are
    // clamped at 0 on contact, so d0 <= max(upper, 0).
    const bool disc = footprint_.shape() == Footprint::Shape::Circle;
    const Vec2 p = pose.position();
    const Vec2 fc = footprint_.center(pose);
    const double inner =
        disc ? footprint_.radius() : 0.5 * std::min(footprint_.length(), footprint_.width());
    double upper = std::numeric_limits<double>::infinity();
    for (const auto& o : world.obstacles()) {
      if (region.overlaps(o.aabb)) upper = std::min(upper, (o.center - fc).norm() - inner);
    }
    if (!std::isfinite(upper)) {  // nothing in the region
      gather(world, region, p);
      return;
    }
    // Room for rounding (far above it; a larger square only keeps more).
    const double slack = 1e-6 + 1e-12 * (std::abs(p.x()) + std::abs(p.y()) + reach);
    const double half = std::max(upper, 0.0) + 2.0 * reach + footprint_.bounding_radius() + slack;
    Aabb2 r{p - Vec2(half, half), p + Vec2(half, half)};
    r.min = r.min.cwiseMax(region.min);
    r.max = r.max.cwiseMin(region.max);
    if (r.min.x() > r.max.x() || r.min.y() > r.max.y()) {  // a region off the pose
      gather(world, region, p);
      return;
    }
    query_.gather(world, r);
  }
  std::size_t gathered() const override { return query_.indices().size(); }
  int index(std::size_t k) const override { return query_.indices()[k]; }
  double clearance(const Pose2& pose, double cap) const override {
    return query_.clearance(pose, cap);
  }
  DistanceResult distance_to(std::size_t k, const Pose2& pose) const override {
    return world_->distance_to(index(k), footprint_, pose);
  }

 private:
  Footprint footprint_;
  ClearanceQuery query_;
  const World* world_{nullptr};
};

}  // namespace

std::unique_ptr<ClearanceSource> make_fcl_clearance(const Footprint& footprint) {
  return std::make_unique<FclClearance>(footprint);
}

}  // namespace chairnav
