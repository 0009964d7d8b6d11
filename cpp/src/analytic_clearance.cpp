// The closed-form clearance backend: exact planar distances from a disc or rectangle footprint
// to boxes, discs and convex polygons, with nothing allocated once the gathered set has reached
// its largest size.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "clearance_source.hpp"

namespace chairnav {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Signed distance from a point (qx, qy), in a box's own frame, to the box of half sizes (hx, hy):
// positive outside, minus the depth to the nearest side inside.
inline double point_box(double qx, double qy, double hx, double hy) {
  const double ex = std::abs(qx) - hx;
  const double ey = std::abs(qy) - hy;
  const double ox = std::max(ex, 0.0), oy = std::max(ey, 0.0);
  return std::sqrt(ox * ox + oy * oy) + std::min(std::max(ex, ey), 0.0);
}

// Nearest point of the box (half sizes hx, hy, own frame) to q, on its boundary.
inline Vec2 box_boundary_point(double qx, double qy, double hx, double hy) {
  double bx = std::clamp(qx, -hx, hx), by = std::clamp(qy, -hy, hy);
  if (std::abs(qx) <= hx && std::abs(qy) <= hy) {  // inside: out through the nearest side
    if (hx - std::abs(qx) < hy - std::abs(qy)) {
      bx = qx >= 0.0 ? hx : -hx;
    } else {
      by = qy >= 0.0 ? hy : -hy;
    }
  }
  return {bx, by};
}

inline double point_segment_sq(const Vec2& p, const Vec2& a, const Vec2& b, Vec2* closest) {
  const Vec2 c = closest_point_on_segment(p, a, b);
  if (closest) *closest = c;
  return (p - c).squaredNorm();
}

inline Vec2 unit_or(const Vec2& d, const Vec2& fallback) {
  const double n = d.norm();
  return n > 1e-12 ? Vec2(d / n) : fallback;
}

class AnalyticClearance final : public ClearanceSource {
 public:
  explicit AnalyticClearance(const Footprint& footprint) : footprint_(footprint) {
    shapes.reserve(256);
    vertices.reserve(1024);
    normals.reserve(1024);
    near.reserve(256);
    distances.reserve(256);
  }
  void gather(const World& world, const Aabb2& region, const Vec2& anchor) override;
  void gather_near(const World& world, const Aabb2& region, const Pose2& pose,
                   double reach) override;
  std::size_t gathered() const override { return shapes.size(); }
  int index(std::size_t k) const override { return shapes[k].index; }
  double clearance(const Pose2& pose, double cap) const override;
  DistanceResult distance_to(std::size_t k, const Pose2& pose) const override;

 private:
  Footprint footprint_;

  // One gathered obstacle in the form the closed-form distances want.
  struct Shape {
    Obstacle::Shape type{Obstacle::Shape::Box};
    Vec2 c{0.0, 0.0};          // box / circle centre, polygon vertex mean [m]
    double ca{1.0}, sa{0.0};   // box rotation
    double hx{0.0}, hy{0.0};   // box half sizes [m]
    double radius{0.0};        // circle radius [m]
    double bound{0.0};         // bounding-disc radius about c [m]
    double key{0.0};           // |c - anchor| - bound: lower bound of its distance to the anchor
    int vbegin{0}, vcount{0};  // vertices / outward unit edge normals in the pools
    int index{-1};             // world index
  };

  Vec2 anchor{0.0, 0.0};
  std::vector<Shape> shapes;
  std::vector<Vec2> vertices;  // CCW
  std::vector<Vec2> normals;   // normals[i]: outward unit normal of edge vertices[i] -> [i + 1]
  // Scratch of gather_near(), kept for its capacity: the obstacles pass 1 keeps (a lower bound of
  // the distance, the world index) and the exact distances of the shapes pass 2 builds.
  struct Near {
    double lower;
    int index;
  };
  std::vector<Near> near;
  std::vector<double> distances;

  // Appends the obstacle as a Shape (and its vertices / normals to the pools).
  void append_shape(const Obstacle& o, int index);
  // Nearest to the anchor first (by key; ties by world index).
  void sort_shapes();

  // Footprint geometry at one pose.
  struct Frame {
    Vec2 c;           // footprint centre [m]
    Vec2 u;           // heading unit vector
    double hl, hw;    // rectangle half length / width
    Vec2 corners[4];  // CCW
  };

  static Frame frame(const Footprint& fp, const Pose2& pose) {
    Frame f;
    f.u = Vec2(std::cos(pose.theta), std::sin(pose.theta));
    const Vec2 n(-f.u.y(), f.u.x());
    f.c = pose.position() + fp.offset() * f.u;
    f.hl = 0.5 * fp.length();
    f.hw = 0.5 * fp.width();
    f.corners[0] = f.c - f.hl * f.u - f.hw * n;
    f.corners[1] = f.c + f.hl * f.u - f.hw * n;
    f.corners[2] = f.c + f.hl * f.u + f.hw * n;
    f.corners[3] = f.c - f.hl * f.u + f.hw * n;
    return f;
  }

  // Signed distance from a point to a gathered obstacle (0 on the boundary).
  double point_distance(const Shape& s, const Vec2& p) const {
    const Vec2 d = p - s.c;
    switch (s.type) {
      case Obstacle::Shape::Circle:
        return d.norm() - s.radius;
      case Obstacle::Shape::Box:
        return point_box(s.ca * d.x() + s.sa * d.y(), -s.sa * d.x() + s.ca * d.y(), s.hx, s.hy);
      default: {
        const Vec2* v = &vertices[s.vbegin];
        const Vec2* n = &normals[s.vbegin];
        double sep = -kInf;
        for (int i = 0; i < s.vcount; ++i) sep = std::max(sep, n[i].dot(p - v[i]));
        if (sep <= 0.0) return sep;  // inside: the nearest side is the least violated one
        double best = kInf;
        for (int i = 0; i < s.vcount; ++i) {
          if (n[i].dot(p - v[i]) <= 0.0) continue;  // a side facing away cannot be nearest
          best = std::min(best, point_segment_sq(p, v[i], v[(i + 1) % s.vcount], nullptr));
        }
        return std::sqrt(best);
      }
    }
  }

  // Signed distance from the rectangle footprint `f` to a gathered obstacle. When the separating
  // axis bound already reaches `threshold`, returns that bound (a lower bound) instead.
  double rect_distance(const Frame& f, const Shape& s, double threshold) const {
    if (s.type == Obstacle::Shape::Circle) {
      const Vec2 d = s.c - f.c;
      return point_box(f.u.dot(d), f.u.x() * d.y() - f.u.y() * d.x(), f.hl, f.hw) - s.radius;
    }
    const Vec2* v = &vertices[s.vbegin];
    const Vec2* n = &normals[s.vbegin];
    const int m = s.vcount;
    // Separating-axis test over both polygons' edge normals: the largest separation is <= 0
    // exactly when they overlap (then minus the penetration depth) and a lower bound otherwise.
    double qx[16], qy[16];
    double minx = kInf, maxx = -kInf, miny = kInf, maxy = -kInf;
    const int mm = std::min(m, 16);
    for (int j = 0; j < m; ++j) {
      const Vec2 d = v[j] - f.c;
      const double x = f.u.dot(d), y = f.u.x() * d.y() - f.u.y() * d.x();
      if (j < mm) {
        qx[j] = x;
        qy[j] = y;
      }
      minx = std::min(minx, x);
      maxx = std::max(maxx, x);
      miny = std::min(miny, y);
      maxy = std::max(maxy, y);
    }
    double sep = std::max({minx - f.hl, -maxx - f.hl, miny - f.hw, -maxy - f.hw});
    for (int i = 0; i < m; ++i) {
      double lo = kInf;
      for (const Vec2& a : f.corners) lo = std::min(lo, n[i].dot(a - v[i]));
      sep = std::max(sep, lo);
    }
    if (sep <= 0.0 || sep >= threshold) return sep;
    // Separated convex polygons: the closest pair is a vertex of one against an edge of the other.
    double best = kInf;
    for (int j = 0; j < m; ++j) {
      double x, y;
      if (j < mm) {
        x = qx[j];
        y = qy[j];
      } else {
        const Vec2 d = v[j] - f.c;
        x = f.u.dot(d);
        y = f.u.x() * d.y() - f.u.y() * d.x();
      }
      const double ox = std::max(std::abs(x) - f.hl, 0.0), oy = std::max(std::abs(y) - f.hw, 0.0);
      best = std::min(best, ox * ox + oy * oy);
    }
    for (int i = 0; i < m; ++i) {
      const Vec2& a = v[i];
      const Vec2& b = v[(i + 1) % m];
      for (const Vec2& c : f.corners) {
        if (n[i].dot(c - a) <= 0.0) continue;
        best = std::min(best, point_segment_sq(c, a, b, nullptr));
      }
    }
    return std::sqrt(best);
  }
};

void AnalyticClearance::append_shape(const Obstacle& o, int index) {
  Shape s;
  s.type = o.shape;
  s.c = o.center;
  s.index = index;
  if (o.shape == Obstacle::Shape::Circle) {
    s.radius = o.radius;
    s.bound = o.radius;
  } else {
    if (o.shape == Obstacle::Shape::Box) {
      s.ca = std::cos(o.angle);
      s.sa = std::sin(o.angle);
      s.hx = 0.5 * o.size.x();
      s.hy = 0.5 * o.size.y();
    }
    s.vbegin = static_cast<int>(vertices.size());
    s.vcount = static_cast<int>(o.vertices.size());
    const std::size_t nv = o.vertices.size();
    for (std::size_t k = 0; k < nv; ++k) {
      const Vec2& a = o.vertices[k];
      const Vec2 e = o.vertices[(k + 1) % nv] - a;
      vertices.push_back(a);
      normals.push_back(Vec2(e.y(), -e.x()).normalized());  // CCW: right-hand normal is outward
      s.bound = std::max(s.bound, (a - o.center).norm());
    }
  }
  s.key = (s.c - anchor).norm() - s.bound;
  shapes.push_back(s);
}

void AnalyticClearance::sort_shapes() {
  std::sort(shapes.begin(), shapes.end(), [](const Shape& a, const Shape& b) {
    return a.key < b.key || (a.key == b.key && a.index < b.index);
  });
}

void AnalyticClearance::gather(const World& world, const Aabb2& region, const Vec2& origin) {
  anchor = origin;
  shapes.clear();
  vertices.clear();
  normals.clear();
  const auto& obstacles = world.obstacles();
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    if (region.overlaps(obstacles[i].aabb)) append_shape(obstacles[i], static_cast<int>(i));
  }
  sort_shapes();
}

void AnalyticClearance::gather_near(const World& world, const Aabb2& region, const Pose2& pose,
                                    double reach) {
  anchor = pose.position();
  shapes.clear();
  vertices.clear();
  normals.clear();
  near.clear();
  const bool disc = footprint_.shape() == Footprint::Shape::Circle;
  const Vec2 fc = disc && footprint_.offset() == 0.0 ? pose.position() : footprint_.center(pose);
  // The footprint lies inside the disc of radius `outer` about fc and holds the one of radius
  // `inner`; every obstacle holds its centre and lies inside its bounding disc. So the distance
  // to obstacle j lies in [|c_j - fc| - bound_j - outer, |c_j - fc| - inner] (signed too).
  const double outer = disc ? footprint_.radius() : footprint_.circumradius();
  const double inner =
      disc ? footprint_.radius() : 0.5 * std::min(footprint_.length(), footprint_.width());
  // Room for rounding in the distances and the reach (far above it; more only keeps more).
  const double slack = 1e-6 + 1e-12 * (std::abs(fc.x()) + std::abs(fc.y()) + reach);
  // Pass 1, no trigonometry: an upper bound of d0, and the obstacles whose lower bound is within
  // it + 2 reach (the bound only falls, so this keeps a superset of what passes at the end).
  const auto& obstacles = world.obstacles();
  double upper = kInf;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const Obstacle& o = obstacles[i];
    if (!region.overlaps(o.aabb)) continue;
    double bound = o.radius;
    if (o.shape == Obstacle::Shape::Box) {
      bound = 0.5 * o.size.norm();
    } else if (o.shape == Obstacle::Shape::Polygon) {
      for (const Vec2& v : o.vertices) bound = std::max(bound, (v - o.center).norm());
    }
    const double d = (o.center - fc).norm();
    upper = std::min(upper, d - inner);
    const double lower = d - bound - outer;
    if (lower <= upper + 2.0 * reach + slack) near.push_back({lower, static_cast<int>(i)});
  }
  // Pass 2: the exact distances of those, and d0.
  const double limit = upper + 2.0 * reach + slack;
  distances.clear();
  const Frame f = disc ? Frame{} : frame(footprint_, pose);
  double d0 = kInf;
  for (const Near& n : near) {
    if (n.lower > limit) continue;
    append_shape(obstacles[n.index], n.index);
    const Shape& s = shapes.back();
    const double d = disc ? point_distance(s, fc) - footprint_.radius() : rect_distance(f, s, kInf);
    distances.push_back(d);
    d0 = std::min(d0, d);
  }
  // Pass 3: keep those within d0 + 2 reach (the vertex pools keep the others' unused entries).
  const double keep = d0 + 2.0 * reach + slack;
  std::size_t kept = 0;
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    if (distances[k] <= keep) shapes[kept++] = shapes[k];
  }
  shapes.resize(kept);
  sort_shapes();
}

double AnalyticClearance::clearance(const Pose2& pose, double cap) const {
  const AnalyticClearance& m = *this;
  double best = cap;
  if (footprint_.shape() == Footprint::Shape::Circle) {
    // A disc is centred on the reference point (no trigonometry needed).
    const Vec2 c = footprint_.offset() == 0.0 ? pose.position() : footprint_.center(pose);
    const double r = footprint_.radius();
    // Sorted by key: once key - |c - anchor| - r reaches the best, no later obstacle can be nearer.
    const double shift = (c - m.anchor).norm() + r;
    for (const auto& s : m.shapes) {
      if (s.key - shift >= best) break;
      if ((c - s.c).norm() - s.bound - r >= best) continue;
      best = std::min(best, m.point_distance(s, c) - r);
    }
  } else {
    const Frame f = frame(footprint_, pose);
    const double rf = footprint_.circumradius();
    const double shift = (f.c - m.anchor).norm() + rf;
    for (const auto& s : m.shapes) {
      if (s.key - shift >= best) break;
      // Cheap lower bound: the obstacle's bounding disc against the rectangle itself (much
      // tighter than against the rectangle's circumscribed disc for a long chair).
      const Vec2 d = s.c - f.c;
      if (point_box(f.u.dot(d), f.u.x() * d.y() - f.u.y() * d.x(), f.hl, f.hw) - s.bound >= best) {
        continue;
      }
      best = std::min(best, m.rect_distance(f, s, best));
    }
  }
  return best < cap ? best : kInf;
}

DistanceResult AnalyticClearance::distance_to(std::size_t k, const Pose2& pose) const {
  const AnalyticClearance& m = *this;
  const Shape& s = m.shapes[k];
  DistanceResult out;
  out.obstacle = s.index;
  if (footprint_.shape() == Footprint::Shape::Circle) {
    const Vec2 c = footprint_.center(pose);
    const double r = footprint_.radius();
    Vec2 b = s.c;  // nearest boundary point of the obstacle
    if (s.type == Obstacle::Shape::Circle) {
      b = s.c + s.radius * unit_or(c - s.c, Vec2(1.0, 0.0));
    } else if (s.type == Obstacle::Shape::Box) {
      const Vec2 d = c - s.c;
      const Vec2 q =
          box_boundary_point(s.ca * d.x() + s.sa * d.y(), -s.sa * d.x() + s.ca * d.y(), s.hx, s.hy);
      b = s.c + Vec2(s.ca * q.x() - s.sa * q.y(), s.sa * q.x() + s.ca * q.y());
    } else {
      double best = kInf;
      for (int i = 0; i < s.vcount; ++i) {
        Vec2 p;
        const double d2 = point_segment_sq(c, m.vertices[s.vbegin + i],
                                           m.vertices[s.vbegin + (i + 1) % s.vcount], &p);
        if (d2 < best) {
          best = d2;
          b = p;
        }
      }
    }
    const double centre_distance = m.point_distance(s, c);
    out.distance = centre_distance - r;
    out.point_on_obstacle = b;
    // The disc's point nearest the obstacle; its centre when the centre is inside.
    out.point_on_footprint =
        centre_distance > 0.0 ? Vec2(c + r * unit_or(b - c, Vec2(1.0, 0.0))) : c;
    return out;
  }
  const Frame f = frame(footprint_, pose);
  out.distance = m.rect_distance(f, s, kInf);
  const Vec2 n(-f.u.y(), f.u.x());
  auto to_frame = [&](const Vec2& p) {
    const Vec2 d = p - f.c;
    return Vec2(f.u.dot(d), n.dot(d));
  };
  auto from_frame = [&](const Vec2& q) { return Vec2(f.c + q.x() * f.u + q.y() * n); };
  if (s.type == Obstacle::Shape::Circle) {
    const Vec2 q = to_frame(s.c);
    const Vec2 p = from_frame(Vec2(std::clamp(q.x(), -f.hl, f.hl), std::clamp(q.y(), -f.hw, f.hw)));
    out.point_on_footprint = p;
    out.point_on_obstacle = s.c + s.radius * unit_or(p - s.c, Vec2(1.0, 0.0));
    return out;
  }
  if (out.distance <= 0.0) {  // overlap: report the centres (the push-out direction)
    out.point_on_footprint = f.c;
    out.point_on_obstacle = s.c;
    return out;
  }
  double best = kInf;
  for (int j = 0; j < s.vcount; ++j) {
    const Vec2& v = m.vertices[s.vbegin + j];
    const Vec2 q = to_frame(v);
    const Vec2 p = from_frame(Vec2(std::clamp(q.x(), -f.hl, f.hl), std::clamp(q.y(), -f.hw, f.hw)));
    const double d2 = (p - v).squaredNorm();
    if (d2 < best) {
      best = d2;
      out.point_on_footprint = p;
      out.point_on_obstacle = v;
    }
  }
  for (int i = 0; i < s.vcount; ++i) {
    for (const Vec2& c : f.corners) {
      Vec2 p;
      const double d2 = point_segment_sq(c, m.vertices[s.vbegin + i],
                                         m.vertices[s.vbegin + (i + 1) % s.vcount], &p);
      if (d2 < best) {
        best = d2;
        out.point_on_footprint = c;
        out.point_on_obstacle = p;
      }
    }
  }
  return out;
}

}  // namespace

std::unique_ptr<ClearanceSource> make_analytic_clearance(const Footprint& footprint) {
  return std::make_unique<AnalyticClearance>(footprint);
}

}  // namespace chairnav
