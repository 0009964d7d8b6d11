#include "chairnav/world.hpp"

#include <fcl/fcl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "chairnav/errors.hpp"

namespace chairnav {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Planar shapes become z-prisms of one common height centred on z = 0, so every closest pair of
// points can be taken at z = 0 and FCL's 3-D distance is the planar distance. The heights must be
// equal: with unequal prisms libccd's GJK (FCL 0.7) stops early and over-reports the distance by
// up to a metre (seen in World.RandomPointAndRectangleDistancesMatchReference). A penetration
// deeper than the height could be resolved along z instead; any overlap still reports <= 0.
constexpr double kObstacleHeight = 1.0;  // [m]
constexpr double kFootprintHeight = kObstacleHeight;

// The rotation about z by the angle whose cosine is `c` and sine `s`, entry for entry as
// Eigen's AngleAxisd computes it (its z diagonal is (1 - c) + c), and the translation to `p`.
fcl::Transform3d planar_transform(const Vec2& p, double c, double s) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, (1.0 - c) + c;
  tf.translation() << p.x(), p.y(), 0.0;
  return tf;
}

fcl::Transform3d planar_transform(const Vec2& p, double angle) {
  return planar_transform(p, std::cos(angle), std::sin(angle));
}

void check_point(const Vec2& p, const char* what) {
  if (!std::isfinite(p.x()) || !std::isfinite(p.y())) {
    throw InvalidArgument(std::string(what) + " must be finite, got (" + format_number(p.x()) +
                          ", " + format_number(p.y()) + ")");
  }
  if (std::abs(p.x()) > kMaxCoordinate || std::abs(p.y()) > kMaxCoordinate) {
    throw InvalidArgument(std::string(what) + " must lie within +-1e6 m, got (" +
                          format_number(p.x()) + ", " + format_number(p.y()) + ")");
  }
}

void check_size(double v, const char* what) {
  require_positive(v, what);
  if (v > kMaxCoordinate) {
    throw InvalidArgument(std::string(what) + " must be at most 1e6 m, got " + format_number(v));
  }
}

Aabb2 aabb_of(const std::vector<Vec2>& pts) {
  Aabb2 box{pts.front(), pts.front()};
  for (const auto& p : pts) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
  return box;
}

std::shared_ptr<fcl::CollisionGeometryd> footprint_geometry(const Footprint& fp) {
  if (fp.shape() == Footprint::Shape::Circle) return std::make_shared<fcl::Sphered>(fp.radius());
  return std::make_shared<fcl::Boxd>(fp.length(), fp.width(), kFootprintHeight);
}

fcl::Transform3d footprint_transform(const Footprint& fp, const Pose2& pose) {
  return planar_transform(fp.center(pose), pose.theta);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Obstacle: closed-form point and ray tests (FCL 0.7 has no ray query).

bool Obstacle::contains(const Vec2& p) const {
  if (shape == Shape::Circle) return (p - center).squaredNorm() <= radius * radius;
  const std::size_t n = vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = vertices[i];
    const Vec2& b = vertices[(i + 1) % n];
    if (cross2(b - a, p - a) < -1e-12) return false;
  }
  return true;
}

double Obstacle::ray_intersect(const Vec2& origin, const Vec2& dir, double max_range) const {
  if (shape == Shape::Circle) {
    const Vec2 m = origin - center;
    const double c = m.squaredNorm() - radius * radius;
    if (c <= 0.0) return 0.0;
    const double b = m.dot(dir);
    const double disc = b * b - c;
    if (b > 0.0 || disc < 0.0) return -1.0;
    const double t = -b - std::sqrt(disc);
    return t <= max_range ? t : -1.0;
  }
  // Cyrus-Beck clipping of the segment against the convex polygon's half-planes.
  double t_enter = 0.0, t_exit = max_range;
  const std::size_t n = vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = vertices[i];
    const Vec2 edge = vertices[(i + 1) % n] - a;
    const Vec2 outward(edge.y(), -edge.x());     // CCW polygon: right-hand normal points out
    const double num = outward.dot(origin - a);  // > 0 outside this half-plane
    const double den = outward.dot(dir);
    if (std::abs(den) < 1e-15) {
      if (num > 0.0) return -1.0;
      continue;
    }
    const double t = -num / den;
    if (den < 0.0) {
      t_enter = std::max(t_enter, t);
    } else {
      t_exit = std::min(t_exit, t);
    }
    if (t_enter > t_exit) return -1.0;
  }
  return t_enter;
}

// ---------------------------------------------------------------------------------------------
// World

struct World::Impl {
  std::vector<Obstacle> obstacles;
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> geometries;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  // The broadphase trees are brought up to date lazily, before the first query after adds:
  // rebuilding them on every add made building a world of n obstacles O(n^2).
  mutable fcl::DynamicAABBTreeCollisionManagerd all;
  mutable fcl::DynamicAABBTreeCollisionManagerd known;
  mutable std::size_t registered{0};  // objects[0, registered) are in the trees

  void sync() const {
    if (registered == objects.size()) return;
    std::vector<fcl::CollisionObjectd*> add_all, add_known;
    for (std::size_t i = registered; i < objects.size(); ++i) {
      add_all.push_back(objects[i].get());
      if (obstacles[i].known) add_known.push_back(objects[i].get());
    }
    all.registerObjects(add_all);
    all.setup();
    if (!add_known.empty()) {
      known.registerObjects(add_known);
      known.setup();
    }
    registered = objects.size();
  }
  const fcl::DynamicAABBTreeCollisionManagerd& manager(ObstacleFilter f) const {
    sync();
    return f == ObstacleFilter::All ? all : known;
  }

  int add(Obstacle o) {
    std::shared_ptr<fcl::CollisionGeometryd> geom;
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    if (o.shape == Obstacle::Shape::Box) {
      geom = std::make_shared<fcl::Boxd>(o.size.x(), o.size.y(), kObstacleHeight);
      tf = planar_transform(o.center, o.angle);
    } else if (o.shape == Obstacle::Shape::Circle) {
      // A sphere centred on z = 0 is exact for planar distances to a z-prism or sphere centred on
      // z = 0 (the nearest points stay at z = 0) and gets FCL's closed-form solvers, where a
      // cylinder would go through GJK (~10x slower).
      geom = std::make_shared<fcl::Sphered>(o.radius);
      tf = planar_transform(o.center, 0.0);
    } else {
      // Convex prism around the vertex mean: n top + n bottom vertices, 2 caps + n side quads.
      const int n = static_cast<int>(o.vertices.size());
      auto verts = std::make_shared<std::vector<fcl::Vector3d>>();
      for (int k = 0; k < 2; ++k) {
        const double z = (k == 0 ? 0.5 : -0.5) * kObstacleHeight;
        for (const auto& v : o.vertices)
          verts->emplace_back(v.x() - o.center.x(), v.y() - o.center.y(), z);
      }
      auto faces = std::make_shared<std::vector<int>>();
      faces->push_back(n);
      for (int i = 0; i < n; ++i) faces->push_back(i);  // top, CCW seen from +z
      faces->push_back(n);
      for (int i = n - 1; i >= 0; --i) faces->push_back(n + i);  // bottom, CCW seen from -z
      for (int i = 0; i < n; ++i) {
        const int j = (i + 1) % n;
        faces->insert(faces->end(), {4, i, n + i, n + j, j});
      }
      geom = std::make_shared<fcl::Convexd>(verts, n + 2, faces);
      tf = planar_transform(o.center, 0.0);
    }
    const int index = static_cast<int>(obstacles.size());
    auto obj = std::make_unique<fcl::CollisionObjectd>(geom, tf);
    obj->computeAABB();
    obj->setUserData(reinterpret_cast<void*>(static_cast<std::intptr_t>(index)));
    obstacles.push_back(std::move(o));
    geometries.push_back(std::move(geom));
    objects.push_back(std::move(obj));
    return index;
  }
};

namespace {

int index_of(const fcl::CollisionObjectd* o) {
  return static_cast<int>(reinterpret_cast<std::intptr_t>(o->getUserData()));
}

fcl::DistanceRequestd distance_request(bool nearest_points) {
  fcl::DistanceRequestd req;
  req.enable_nearest_points = nearest_points;
  req.distance_tolerance = 1e-9;
  return req;
}

// One exact FCL pair query. The unsigned request keeps FCL's specialised solvers (sphere-box,
// sphere-sphere: ~0.15 us against ~1.7 us for the signed-distance path, FCL 0.7 here); only a pair
// that touches or overlaps pays for a contact query, whose penetration depth gives the negative
// distance. (FCL 0.7's signed distance runs libccd's EPA, which asserts on some sphere pairs.)
double pair_distance(const fcl::CollisionGeometryd* a, const fcl::Transform3d& ta,
                     const fcl::CollisionGeometryd* b, const fcl::Transform3d& tb,
                     const fcl::DistanceRequestd& req, fcl::DistanceResultd& res) {
  res.clear();
  if (a->getNodeType() == fcl::GEOM_BOX && b->getNodeType() == fcl::GEOM_BOX) {
    // Box-box has no closed form in FCL 0.7; its signed-distance GJK is ~35% cheaper than the
    // unsigned one here and measures the penetration itself (no EPA trouble for boxes).
    fcl::DistanceRequestd signed_req = req;
    signed_req.enable_signed_distance = true;
    fcl::distance(a, ta, b, tb, signed_req, res);
    return res.min_distance;
  }
  fcl::distance(a, ta, b, tb, req, res);
  if (res.min_distance > 0.0) return res.min_distance;
  fcl::CollisionRequestd creq(1, /*enable_contact=*/true);
  fcl::CollisionResultd cres;
  if (fcl::collide(a, ta, b, tb, creq, cres) == 0) return 0.0;  // touching
  const fcl::Contactd& c = cres.getContact(0);
  res.nearest_points[0] = c.pos;
  res.nearest_points[1] = c.pos;
  return -std::max(c.penetration_depth, 0.0);
}

// Depth [m] to which `p` lies inside the obstacle (how far it must move to leave); 0 outside.
double depth_inside(const Obstacle& o, const Vec2& p) {
  if (!o.contains(p)) return 0.0;
  if (o.shape == Obstacle::Shape::Circle) return o.radius - (p - o.center).norm();
  double best = kInf;
  const std::size_t n = o.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = o.vertices[i];
    best = std::min(best, (p - closest_point_on_segment(p, a, o.vertices[(i + 1) % n])).norm());
  }
  return best;
}

// FCL 0.7's penetration solver (libccd's EPA) asserts when one shape lies deep inside the other
// (hundreds of metres: a map's large polygon, a huge footprint). A pair where one shape holds the
// other's centre at least kDeepContact deep is in contact for sure: it is answered from that
// containment, with minus a lower bound of the depth, without asking FCL. Shallower contacts (all
// the chair meets in a run) keep FCL's exact depth.
constexpr double kDeepContact = 0.5;  // [m]

bool deep_contact(const fcl::CollisionGeometryd& fp_geom, const fcl::Transform3d& fp_tf,
                  const Obstacle& o, DistanceResult& out) {
  const Vec2 c = fp_tf.translation().head<2>();
  double depth = depth_inside(o, c);
  Vec2 point = c;
  if (depth < kDeepContact) {
    // The obstacle's centre inside the footprint, in the footprint's frame.
    const Eigen::Matrix2d rot = fp_tf.linear().topLeftCorner<2, 2>();
    const Vec2 q = rot.transpose() * (o.center - c);
    if (fp_geom.getNodeType() == fcl::GEOM_SPHERE) {
      depth = static_cast<const fcl::Sphered&>(fp_geom).radius - q.norm();
    } else {
      const auto& side = static_cast<const fcl::Boxd&>(fp_geom).side;
      depth = std::min(0.5 * side[0] - std::abs(q.x()), 0.5 * side[1] - std::abs(q.y()));
    }
    point = o.center;
  }
  if (!(depth >= kDeepContact)) return false;
  out.distance = -depth;
  out.point_on_footprint = point;
  out.point_on_obstacle = point;
  return true;
}

// One exact FCL pair query between the footprint and an obstacle, with nearest points.
DistanceResult exact_distance(const fcl::CollisionGeometryd& fp_geom, const fcl::Transform3d& fp_tf,
                              const fcl::CollisionObjectd& obj, const Obstacle& obstacle) {
  static const fcl::DistanceRequestd req = distance_request(true);
  {
    DistanceResult deep;
    if (deep_contact(fp_geom, fp_tf, obstacle, deep)) {
      deep.obstacle = index_of(&obj);
      return deep;
    }
  }
  fcl::DistanceResultd res;
  DistanceResult out;
  out.distance =
      pair_distance(&fp_geom, fp_tf, obj.collisionGeometry().get(), obj.getTransform(), req, res);
  out.point_on_footprint = res.nearest_points[0].head<2>();
  out.point_on_obstacle = res.nearest_points[1].head<2>();
  out.obstacle = index_of(&obj);
  return out;
}

struct DistanceData {
  const fcl::CollisionObjectd* query;
  DistanceResult best;
  const std::vector<Obstacle>* obstacles;
};

bool distance_callback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* cdata,
                       double& dist) {
  auto* data = static_cast<DistanceData*>(cdata);
  const fcl::CollisionObjectd* other = o1 == data->query ? o2 : o1;
  DistanceResult r = exact_distance(*data->query->collisionGeometry(), data->query->getTransform(),
                                    *other, (*data->obstacles)[index_of(other)]);
  if (r.obstacle >= 0 && (data->best.obstacle < 0 || r.distance < data->best.distance)) {
    data->best = r;
  }
  dist = data->best.distance;
  return false;  // keep going: the tree prunes by `dist`
}

struct CollideData {
  const fcl::CollisionObjectd* query;
  bool hit{false};
};

bool collide_callback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* cdata) {
  auto* data = static_cast<CollideData*>(cdata);
  fcl::CollisionRequestd req;
  fcl::CollisionResultd res;
  if (fcl::collide(o1, o2, req, res) > 0) data->hit = true;
  return data->hit;  // true stops the traversal
}

struct RegionData {
  const fcl::CollisionObjectd* query;
  std::vector<int>* out;
};

bool region_callback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* cdata) {
  auto* data = static_cast<RegionData*>(cdata);
  data->out->push_back(index_of(o1 == data->query ? o2 : o1));
  return false;
}

struct RayData {
  const fcl::CollisionObjectd* query;
  const std::vector<Obstacle>* obstacles;
  Vec2 origin, dir;
  double best;
  int index{-1};
};

bool ray_callback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* cdata) {
  auto* data = static_cast<RayData*>(cdata);
  const int i = index_of(o1 == data->query ? o2 : o1);
  const double t = (*data->obstacles)[i].ray_intersect(data->origin, data->dir, data->best);
  if (t >= 0.0 && (data->index < 0 || t < data->best)) {
    data->best = t;
    data->index = i;
  }
  return false;
}

// A query object whose AABB is `region` (the broadphase compares bounding boxes only).
std::unique_ptr<fcl::CollisionObjectd> region_object(const Aabb2& region) {
  const Vec2 size = (region.max - region.min).cwiseMax(Vec2(1e-9, 1e-9));
  auto box = std::make_shared<fcl::Boxd>(size.x(), size.y(), kObstacleHeight);
  auto obj = std::make_unique<fcl::CollisionObjectd>(
      box, planar_transform(0.5 * (region.min + region.max), 0.0));
  obj->computeAABB();
  return obj;
}

}  // namespace

World::World() : impl_(std::make_unique<Impl>()) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

World::World(const World& other) : impl_(std::make_unique<Impl>()) {
  for (const auto& o : other.impl_->obstacles) impl_->add(o);
}

World& World::operator=(const World& other) {
  if (this != &other) {
    World copy(other);
    *this = std::move(copy);
  }
  return *this;
}

int World::add_box(const Vec2& center, const Vec2& size, double angle, bool known) {
  check_point(center, "box center");
  check_size(size.x(), "box size x");
  check_size(size.y(), "box size y");
  require_finite(angle, "box angle");
  Obstacle o;
  o.shape = Obstacle::Shape::Box;
  o.center = center;
  o.size = size;
  o.angle = wrap_angle(angle);
  o.known = known;
  const Pose2 pose(center.x(), center.y(), o.angle);
  const double hx = 0.5 * size.x(), hy = 0.5 * size.y();
  o.vertices = {pose.transform({-hx, -hy}), pose.transform({hx, -hy}), pose.transform({hx, hy}),
                pose.transform({-hx, hy})};
  o.aabb = aabb_of(o.vertices);
  return impl_->add(std::move(o));
}

int World::add_circle(const Vec2& center, double radius, bool known) {
  check_point(center, "circle center");
  check_size(radius, "circle radius");
  Obstacle o;
  o.shape = Obstacle::Shape::Circle;
  o.center = center;
  o.radius = radius;
  o.known = known;
  o.aabb = {center - Vec2(radius, radius), center + Vec2(radius, radius)};
  return impl_->add(std::move(o));
}

int World::add_polygon(const std::vector<Vec2>& vertices, bool known) {
  if (vertices.size() < 3) {
    throw InvalidArgument("polygon needs at least 3 vertices, got " +
                          std::to_string(vertices.size()));
  }
  for (const auto& v : vertices) check_point(v, "polygon vertex");
  std::vector<Vec2> verts = vertices;
  double area2 = 0.0;
  for (std::size_t i = 0; i < verts.size(); ++i) {
    area2 += cross2(verts[i], verts[(i + 1) % verts.size()]);
  }
  if (area2 < 0.0) std::reverse(verts.begin(), verts.end());
  const std::size_t n = verts.size();
  const double scale = std::max(1e-12, std::abs(area2));
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = verts[i];
    const Vec2& b = verts[(i + 1) % n];
    const Vec2& c = verts[(i + 2) % n];
    if (cross2(b - a, c - b) <= 1e-12 * scale) {
      throw InvalidArgument("polygon is not strictly convex at vertex " +
                            std::to_string((i + 1) % n) + " (" + format_number(b.x()) + ", " +
                            format_number(b.y()) + ")");
    }
  }
  // A strictly convex polygon turns through exactly 2*pi; more means it winds around twice.
  double turn = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e1 = verts[(i + 1) % n] - verts[i];
    const Vec2 e2 = verts[(i + 2) % n] - verts[(i + 1) % n];
    turn += std::atan2(cross2(e1, e2), e1.dot(e2));
  }
  if (turn > 2.0 * 3.14159265358979323846 + 1e-6) {
    throw InvalidArgument("polygon is not convex: its boundary crosses itself");
  }
  Obstacle o;
  o.shape = Obstacle::Shape::Polygon;
  o.center = Vec2::Zero();
  for (const auto& v : verts) o.center += v;
  o.center /= static_cast<double>(n);
  o.vertices = std::move(verts);
  o.known = known;
  o.aabb = aabb_of(o.vertices);
  return impl_->add(std::move(o));
}

std::size_t World::size() const { return impl_->obstacles.size(); }

const Obstacle& World::obstacle(int index) const {
  if (index < 0 || index >= static_cast<int>(impl_->obstacles.size())) {
    throw InvalidArgument("obstacle index " + std::to_string(index) + " is out of range for " +
                          std::to_string(impl_->obstacles.size()) + " obstacles");
  }
  return impl_->obstacles[index];
}

const std::vector<Obstacle>& World::obstacles() const { return impl_->obstacles; }

World World::filtered(ObstacleFilter filter) const {
  World out;
  for (const auto& o : impl_->obstacles) {
    if (filter == ObstacleFilter::All || o.known) out.impl_->add(o);
  }
  return out;
}

DistanceResult World::nearest(const Footprint& footprint, const Pose2& pose,
                              ObstacleFilter filter) const {
  pose.validate();
  DistanceResult none;
  none.distance = kInf;
  const auto& mgr = impl_->manager(filter);
  if (mgr.empty()) return none;
  fcl::CollisionObjectd query(footprint_geometry(footprint), footprint_transform(footprint, pose));
  query.computeAABB();
  DistanceData data{&query, none, &impl_->obstacles};
  const_cast<fcl::DynamicAABBTreeCollisionManagerd&>(mgr).distance(&query, &data,
                                                                   distance_callback);
  return data.best;
}

bool World::collides(const Footprint& footprint, const Pose2& pose, ObstacleFilter filter) const {
  pose.validate();
  const auto& mgr = impl_->manager(filter);
  if (mgr.empty()) return false;
  fcl::CollisionObjectd query(footprint_geometry(footprint), footprint_transform(footprint, pose));
  query.computeAABB();
  CollideData data{&query};
  const_cast<fcl::DynamicAABBTreeCollisionManagerd&>(mgr).collide(&query, &data, collide_callback);
  return data.hit;
}

DistanceResult World::distance_to(int index, const Footprint& footprint, const Pose2& pose) const {
  pose.validate();
  obstacle(index);  // range check
  auto geom = footprint_geometry(footprint);
  return exact_distance(*geom, footprint_transform(footprint, pose), *impl_->objects[index],
                        impl_->obstacles[index]);
}

RayHit World::ray_cast(const Vec2& origin, double angle, double max_range,
                       ObstacleFilter filter) const {
  check_point(origin, "ray origin");
  require_finite(angle, "ray angle");
  require_positive(max_range, "max_range");
  const Vec2 dir(std::cos(angle), std::sin(angle));
  RayHit hit;
  hit.range = max_range;
  hit.point = origin + max_range * dir;
  const auto& mgr = impl_->manager(filter);
  if (mgr.empty()) return hit;
  const Vec2 end = origin + max_range * dir;
  auto query = region_object({origin.cwiseMin(end), origin.cwiseMax(end)});
  RayData data{query.get(), &impl_->obstacles, origin, dir, max_range};
  const_cast<fcl::DynamicAABBTreeCollisionManagerd&>(mgr).collide(query.get(), &data, ray_callback);
  if (data.index >= 0) {
    hit.hit = true;
    hit.range = data.best;
    hit.point = origin + data.best * dir;
    hit.obstacle = data.index;
  }
  return hit;
}

void World::query_region(const Aabb2& region, ObstacleFilter filter, std::vector<int>& out) const {
  out.clear();
  check_point(region.min, "region min");
  check_point(region.max, "region max");
  const auto& mgr = impl_->manager(filter);
  if (mgr.empty()) return;
  auto query = region_object(region);
  RegionData data{query.get(), &out};
  const_cast<fcl::DynamicAABBTreeCollisionManagerd&>(mgr).collide(query.get(), &data,
                                                                  region_callback);
  std::sort(out.begin(), out.end());  // deterministic order whatever the tree's shape
}

// ---------------------------------------------------------------------------------------------
// ClearanceQuery

namespace {
// One FCL pair distance with the obstacle's concrete shape type; 0 when they touch or overlap.
template <class Footprint3>
double shape_distance(const fcl::detail::GJKSolver_indep<double>& solver, const Footprint3& fp,
                      const fcl::Transform3d& tf, const fcl::CollisionObjectd& obj) {
  const fcl::CollisionGeometryd& g = *obj.collisionGeometry();
  const fcl::Transform3d& tg = obj.getTransform();
  double d = 0.0;
  bool separated;
  switch (g.getNodeType()) {
    case fcl::GEOM_BOX:
      separated = solver.shapeDistance(fp, tf, static_cast<const fcl::Boxd&>(g), tg, &d);
      break;
    case fcl::GEOM_SPHERE:
      separated = solver.shapeDistance(fp, tf, static_cast<const fcl::Sphered&>(g), tg, &d);
      break;
    default:
      separated = solver.shapeDistance(fp, tf, static_cast<const fcl::Convexd&>(g), tg, &d);
      break;
  }
  return separated ? std::max(d, 0.0) : 0.0;
}
}  // namespace

struct ClearanceQuery::Impl {
  struct Candidate {
    int index;     // obstacle index in the world
    Vec2 center;   // centre of the obstacle's bounding disc [m]
    double bound;  // radius of the obstacle's bounding disc [m]
    double key;    // |center - anchor| - bound: sorted ascending
    bool box;      // a box: the separating-axis bound below applies
    Vec2 axis;     // the box's x axis (cos, sin)
    Vec2 half;     // the box's half sizes [m]
  };
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  // FCL's own GJK solver (GST_INDEP) keeps its simplex on the stack, where libccd's allocates
  // its shape wrappers on every call, which the allocation-free planner step cannot afford.
  // Called with the concrete shape types, it also skips fcl::distance's run-time dispatch and
  // takes FCL's closed-form sphere-box and sphere-sphere solvers directly.
  fcl::detail::GJKSolver_indep<double> solver = [] {
    fcl::detail::GJKSolver_indep<double> s;
    s.gjk_tolerance = 1e-9;
    return s;
  }();
  const World* world{nullptr};
  Vec2 anchor{0.0, 0.0};
  std::vector<int> indices;  // broadphase output, then nearest first
  std::vector<Candidate> candidates;
  mutable std::vector<double> bounds;  // scratch: lower bound per candidate
  // The broadphase query object, re-posed for each gather() instead of allocated.
  std::shared_ptr<fcl::Boxd> region_box = std::make_shared<fcl::Boxd>(1.0, 1.0, kObstacleHeight);
  std::unique_ptr<fcl::CollisionObjectd> region_object =
      std::make_unique<fcl::CollisionObjectd>(region_box);
};

ClearanceQuery::ClearanceQuery(const Footprint& footprint, ObstacleFilter filter)
    : footprint_(footprint), filter_(filter), impl_(std::make_unique<Impl>()) {
  impl_->geometry = footprint_geometry(footprint);
  impl_->indices.reserve(64);
  impl_->candidates.reserve(64);
}

ClearanceQuery::~ClearanceQuery() = default;
ClearanceQuery::ClearanceQuery(ClearanceQuery&&) noexcept = default;
ClearanceQuery& ClearanceQuery::operator=(ClearanceQuery&&) noexcept = default;

void ClearanceQuery::gather(const World& world, const Aabb2& region) {
  check_point(region.min, "region min");
  check_point(region.max, "region max");
  Impl& m = *impl_;
  m.world = &world;
  m.anchor = 0.5 * (region.min + region.max);
  m.indices.clear();
  m.candidates.clear();
  const auto& mgr = world.impl_->manager(filter_);
  if (mgr.empty()) return;
  const Vec2 size = (region.max - region.min).cwiseMax(Vec2(1e-9, 1e-9));
  m.region_box->side << size.x(), size.y(), kObstacleHeight;
  m.region_box->computeLocalAABB();
  m.region_object->setTransform(planar_transform(m.anchor, 0.0));
  m.region_object->computeAABB();
  RegionData data{m.region_object.get(), &m.indices};
  const_cast<fcl::DynamicAABBTreeCollisionManagerd&>(mgr).collide(m.region_object.get(), &data,
                                                                  region_callback);
  std::sort(m.indices.begin(), m.indices.end());  // deterministic whatever the tree's shape
  for (int i : m.indices) {
    const Obstacle& o = world.obstacles()[i];
    double bound = o.radius;
    for (const auto& v : o.vertices) bound = std::max(bound, (v - o.center).norm());
    const bool box = o.shape == Obstacle::Shape::Box;
    m.candidates.push_back({i, o.center, bound, (o.center - m.anchor).norm() - bound, box,
                            Vec2(std::cos(o.angle), std::sin(o.angle)), 0.5 * o.size});
  }
  // Nearest first: a query can stop at the first candidate that provably cannot be nearer.
  std::sort(m.candidates.begin(), m.candidates.end(), [](const auto& a, const auto& b) {
    return a.key < b.key || (a.key == b.key && a.index < b.index);
  });
  for (std::size_t k = 0; k < m.candidates.size(); ++k) m.indices[k] = m.candidates[k].index;
  // Grown with the candidates' capacity, so it reallocates only when they do.
  if (m.bounds.size() < m.candidates.size()) m.bounds.resize(m.candidates.capacity());
}

std::size_t ClearanceQuery::gathered() const { return impl_->candidates.size(); }

const std::vector<int>& ClearanceQuery::indices() const { return impl_->indices; }

double ClearanceQuery::clearance(const Pose2& pose, double cap) const {
  const Impl& m = *impl_;
  if (m.candidates.empty()) return kInf;
  // One cosine and sine per query (this runs for every particle), for the centre, the bounds
  // and FCL's transform.
  const double ct = std::cos(pose.theta), st = std::sin(pose.theta);
  const Vec2 c = footprint_.center(pose, ct, st);
  const bool disc = footprint_.shape() == Footprint::Shape::Circle;
  const double rf = footprint_.circumradius();
  const double hl = 0.5 * footprint_.length(), hw = 0.5 * footprint_.width();
  const Vec2 u(ct, st), v(-st, ct);
  // |center - anchor| >= key + bound - |c - anchor|, so once key - shift reaches the best
  // distance no later candidate can be nearer (triangle inequality through the anchor).
  const double shift = (c - m.anchor).norm() + rf;
  // Pass 1: a cheap lower bound per candidate, and the one most likely nearest.
  // Both centres lie inside their shapes, so |d| bounds a candidate's distance from above: the
  // scan stops once no later candidate can beat the smallest such bound.
  std::size_t n = 0, first = 0;
  double upper = cap;
  for (const auto& cand : m.candidates) {
    if (cand.key - shift >= upper) break;
    const Vec2 d = cand.center - c;
    upper = std::min(upper, d.norm());
    double lb;
    if (disc) {
      lb = d.norm() - footprint_.radius() - cand.bound;
    } else {
      // The obstacle's bounding disc against the rectangle itself ...
      const double lx = std::max(std::abs(u.dot(d)) - hl, 0.0);
      const double ly = std::max(std::abs(v.dot(d)) - hw, 0.0);
      lb = std::sqrt(lx * lx + ly * ly) - cand.bound;  // a bound: hypot's last bit is no matter
      if (cand.box) {
        // ... and, for a box, the separating-axis gap of the two rectangles: exact when the
        // nearest features face each other, much tighter than bounding discs.
        const Vec2& p = cand.axis;
        const Vec2 q(-p.y(), p.x());
        for (const Vec2& axis : {u, v, p, q}) {
          const double ra = hl * std::abs(axis.dot(u)) + hw * std::abs(axis.dot(v));
          const double rb =
              cand.half.x() * std::abs(axis.dot(p)) + cand.half.y() * std::abs(axis.dot(q));
          lb = std::max(lb, std::abs(axis.dot(d)) - ra - rb);
        }
      }
    }
    m.bounds[n] = lb;
    if (lb < m.bounds[first]) first = n;
    ++n;
  }
  if (n == 0 || m.bounds[first] >= cap) return kInf;
  // Pass 2: exact FCL distances, the most promising first so that the rest prune well.
  const fcl::Transform3d tf = planar_transform(c, ct, st);
  const auto& objects = m.world->impl_->objects;
  auto exact = [&](std::size_t k) {
    const auto& obj = *objects[m.candidates[k].index];
    return disc ? shape_distance(m.solver, static_cast<const fcl::Sphered&>(*m.geometry), tf, obj)
                : shape_distance(m.solver, static_cast<const fcl::Boxd&>(*m.geometry), tf, obj);
  };
  double best = std::min(cap, exact(first));
  if (best <= 0.0) return 0.0;  // contact: the depth is not measured here
  for (std::size_t k = 0; k < n; ++k) {
    if (m.candidates[k].key - shift >= best) break;
    if (k == first || m.bounds[k] >= best) continue;
    const double dist = exact(k);
    if (dist <= 0.0) return 0.0;
    best = std::min(best, dist);
  }
  return best < cap ? best : kInf;
}

}  // namespace chairnav
