// Bindings for geometry, footprint, world, occupancy grid and kinematics.
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "bindings.hpp"
#include "chairnav/errors.hpp"
#include "chairnav/footprint.hpp"
#include "chairnav/geometry.hpp"
#include "chairnav/grid.hpp"
#include "chairnav/kinematics.hpp"
#include "chairnav/world.hpp"
#include "params_fields.hpp"

namespace py = pybind11;
using namespace chairnav;

namespace chairnav_py {

std::string short_repr(const py::handle& obj) {
  std::string r = py::repr(obj).cast<std::string>();
  if (r.size() > 60) r = r.substr(0, 57) + "...";
  return r;
}

std::shared_ptr<const World> world_from(const py::handle& obj, const char* what) {
  if (!py::isinstance<World>(obj)) {
    throw InvalidArgument(std::string(what) + " must be a World, got " + short_repr(obj));
  }
  return obj.cast<std::shared_ptr<World>>();
}

std::vector<std::uint8_t> occupancy_bytes(const py::handle& obj, int& rows, int& cols,
                                          const char* what) {
  py::array arr = py::array::ensure(obj);
  if (!arr) throw InvalidArgument(std::string(what) + " must be a 2-D array");
  if (arr.ndim() == 0) {
    throw InvalidArgument(std::string(what) + " must be a 2-D (rows, cols) array, got " +
                          short_repr(obj));
  }
  if (arr.ndim() != 2) {
    throw InvalidArgument(std::string(what) + " must be a 2-D (rows, cols) array, got " +
                          std::to_string(arr.ndim()) + "-D");
  }
  if (arr.shape(0) == 0 || arr.shape(1) == 0) {
    throw InvalidArgument(std::string(what) + " must not be empty, got shape (" +
                          std::to_string(arr.shape(0)) + ", " + std::to_string(arr.shape(1)) + ")");
  }
  // Checked in full width before anything is narrowed to int or copied.
  check_grid_shape(arr.shape(0), arr.shape(1));
  rows = static_cast<int>(arr.shape(0));
  cols = static_cast<int>(arr.shape(1));
  const char kind = arr.dtype().kind();
  if (kind == 'f') {
    py::module_ np = py::module_::import("numpy");
    if (!np.attr("isfinite")(arr).attr("all")().cast<bool>()) {
      throw InvalidArgument(std::string(what) + " contains NaN or infinite values");
    }
  } else if (kind != 'b' && kind != 'i' && kind != 'u') {
    throw InvalidArgument(std::string(what) + " must be a bool or integer array, got dtype " +
                          py::str(arr.dtype()).cast<std::string>());
  }
  std::vector<std::uint8_t> out(static_cast<std::size_t>(rows) * cols);
  if ((kind == 'b' || (kind == 'u' && arr.itemsize() == 1)) && (arr.flags() & py::array::c_style)) {
    // The common case, bool or uint8 in C order: one memcpy, then normalise to 0/1.
    std::memcpy(out.data(), arr.data(), out.size());
    for (auto& b : out) b = b != 0;
    return out;
  }
  py::array_t<bool, py::array::c_style | py::array::forcecast> nz =
      py::array::ensure(arr.attr("__ne__")(0));
  const bool* p = nz.data();
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = p[i] ? 1 : 0;
  return out;
}

namespace {

// A sequence of (row, col) pairs, each through the cell caster (which names a bad one).
std::vector<Cell> cells_from_sequence(const py::handle& obj, const char* what) {
  if (!py::isinstance<py::sequence>(obj) || py::isinstance<py::str>(obj) ||
      py::isinstance<py::bytes>(obj)) {
    throw InvalidArgument(std::string(what) + " must be an (N, 2) array of (row, col)");
  }
  std::vector<Cell> cells;
  const auto seq = py::reinterpret_borrow<py::sequence>(obj);
  cells.reserve(seq.size());
  for (auto item : seq) {
    try {
      cells.push_back(item.cast<Cell>());
    } catch (const py::value_error& e) {  // the cell caster's, naming the item
      std::string message = std::string(what) + ": " + e.what();
      if (seq.size() == 2 && PyIndex_Check(item.ptr())) {
        message += " (a single cell goes in a list: [" + short_repr(obj) + "])";
      }
      throw InvalidArgument(message);
    }
  }
  return cells;
}

}  // namespace

std::vector<Cell> cells_from(const py::handle& obj, const char* what) {
  // Only a real ndarray takes the array path: numpy would turn a list mixing uint64 and other
  // integers into floats, and a list holding a bool or a string into one dtype for all.
  if (!py::isinstance<py::array>(obj)) return cells_from_sequence(obj, what);
  const auto arr = py::reinterpret_borrow<py::array>(obj);
  if (arr.size() == 0) return {};
  const char kind = arr.dtype().kind();
  if (arr.ndim() != 2 || arr.shape(1) != 2) {
    // A single (2,) array is one cell, not a list of them.
    throw InvalidArgument(std::string(what) + " must be an (N, 2) array of (row, col), got shape " +
                          py::str(arr.attr("shape")).cast<std::string>());
  }
  if (kind == 'f') {
    throw InvalidArgument(std::string(what) + " must hold integer (row, col) pairs, got floats");
  }
  if (kind == 'b') {
    throw InvalidArgument(std::string(what) + " must hold integer (row, col) pairs, got bools");
  }
  if (kind == 'O') return cells_from_sequence(obj, what);
  if (kind != 'i' && kind != 'u') {
    throw InvalidArgument(std::string(what) + " must hold integer (row, col) pairs, got dtype " +
                          py::str(arr.dtype()).cast<std::string>());
  }
  // Unsigned 64-bit values above 2^63 would wrap in a signed copy: bound them first.
  if (kind == 'u' && arr.itemsize() == 8) {
    const py::object largest = arr.attr("max")();
    if (largest.cast<unsigned long long>() >
        static_cast<unsigned long long>(std::numeric_limits<int>::max())) {
      throw InvalidArgument(std::string(what) + ": " + kCellOutOfRange + ", got " +
                            py::str(largest).cast<std::string>());
    }
  }
  py::array_t<long long, py::array::c_style | py::array::forcecast> a = py::array::ensure(arr);
  const auto* p = a.data();
  std::vector<Cell> cells;
  cells.reserve(static_cast<std::size_t>(a.shape(0)));
  constexpr long long lo = std::numeric_limits<int>::min(), hi = std::numeric_limits<int>::max();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    const long long r = p[2 * i], c = p[2 * i + 1];
    if (r < lo || r > hi || c < lo || c > hi) {
      throw InvalidArgument(std::string(what) + ": " + kCellOutOfRange + ", got (" +
                            std::to_string(r) + ", " + std::to_string(c) + ")");
    }
    cells.push_back({static_cast<int>(r), static_cast<int>(c)});
  }
  return cells;
}

Vec2 vec2_from(const py::handle& obj, const char* what) {
  if (!py::isinstance<py::str>(obj)) {
    auto a = py::array_t<double, py::array::forcecast>::ensure(obj);
    if (a && a.size() == 2) return {a.data()[0], a.data()[1]};
  }
  throw InvalidArgument(std::string(what) + " must be a pair of numbers (x, y), got " +
                        py::repr(obj).cast<std::string>());
}

Aabb2 bounds_from(const py::handle& obj) {
  if (py::isinstance<py::sequence>(obj) && !py::isinstance<py::str>(obj) && py::len(obj) == 2) {
    auto seq = py::reinterpret_borrow<py::sequence>(obj);
    try {
      const Vec2 xs = vec2_from(seq[0], "bounds x range");
      const Vec2 ys = vec2_from(seq[1], "bounds y range");
      return {{xs.x(), ys.x()}, {xs.y(), ys.y()}};
    } catch (const InvalidArgument&) {
      // Fall through to the message that shows the expected shape.
    }
  }
  throw InvalidArgument("bounds must be ((xmin, xmax), (ymin, ymax)), got " +
                        py::repr(obj).cast<std::string>());
}

namespace {

ObstacleFilter filter_of(bool known_only) {
  return known_only ? ObstacleFilter::KnownOnly : ObstacleFilter::All;
}

// A World as plain data (one tuple per obstacle), for pickling and comparing.
py::list world_specs(const World& w) {
  py::list out;
  for (const Obstacle& o : w.obstacles()) {
    if (o.shape == Obstacle::Shape::Box) {
      out.append(py::make_tuple("box", o.center.x(), o.center.y(), o.size.x(), o.size.y(), o.angle,
                                o.known));
    } else if (o.shape == Obstacle::Shape::Circle) {
      out.append(py::make_tuple("circle", o.center.x(), o.center.y(), o.radius, o.known));
    } else {
      py::list verts;
      for (const Vec2& v : o.vertices) verts.append(py::make_tuple(v.x(), v.y()));
      out.append(py::make_tuple("polygon", verts, o.known));
    }
  }
  return out;
}

World world_from_specs(const py::list& specs) {
  World w;
  for (auto item : specs) {
    const auto t = item.cast<py::tuple>();
    const std::string kind = t[0].cast<std::string>();
    if (kind == "box") {
      w.add_box({t[1].cast<double>(), t[2].cast<double>()},
                {t[3].cast<double>(), t[4].cast<double>()}, t[5].cast<double>(), t[6].cast<bool>());
    } else if (kind == "circle") {
      w.add_circle({t[1].cast<double>(), t[2].cast<double>()}, t[3].cast<double>(),
                   t[4].cast<bool>());
    } else if (kind == "polygon") {
      std::vector<Vec2> verts;
      for (auto v : t[1].cast<py::list>()) {
        const auto p = v.cast<py::tuple>();
        verts.emplace_back(p[0].cast<double>(), p[1].cast<double>());
      }
      w.add_polygon(verts, t[2].cast<bool>());
    } else {
      throw InvalidArgument("unknown obstacle kind '" + kind + "'");
    }
  }
  return w;
}

py::array_t<bool> blocked_array(const OccupancyGrid& g) {
  py::array_t<bool> out({g.rows(), g.cols()});
  auto* p = out.mutable_data();
  const auto& cells = g.cells();
  for (std::size_t i = 0; i < cells.size(); ++i) p[i] = cells[i] != 0;
  return out;
}

std::string pose_repr(const Pose2& p) {
  std::ostringstream s;
  s << "Pose2(x=" << p.x << ", y=" << p.y << ", theta=" << p.theta << ")";
  return s.str();
}

}  // namespace

void bind_core(py::module_& m) {
  m.def("wrap_angle", &wrap_angle, py::arg("angle"), "Wrap an angle [rad] to (-pi, pi].");
  m.def("angle_difference", &angle_difference, py::arg("to"), py::arg("from_"),
        "Signed smallest rotation from `from_` to `to`, in (-pi, pi] [rad].");

  py::classh<Pose2>(m, "Pose2", guarded(),
                    "Planar pose of the chair's reference point (axle centre).")
      .def(py::init<double, double, double>(), py::arg("x") = 0.0, py::arg("y") = 0.0,
           py::arg("theta") = 0.0, "x, y [m]; theta [rad], counter-clockwise from +x.")
      .def_readwrite("x", &Pose2::x, "[m]")
      .def_readwrite("y", &Pose2::y, "[m]")
      .def_readwrite("theta", &Pose2::theta, "[rad]")
      .def("transform", py::overload_cast<const Vec2&>(&Pose2::transform, py::const_),
           py::arg("body_point"),
           "Map a body-frame point (x forward, y left) [m] to the world frame [m].")
      .def(
          "to_array", [](const Pose2& p) { return Eigen::Vector3d(p.x, p.y, p.theta); },
          "The pose as a numpy array [x, y, theta].")
      .def("__iter__", [](const Pose2& p) { return py::iter(py::make_tuple(p.x, p.y, p.theta)); })
      .def("__repr__", &pose_repr)
      .def("__reduce__",
           [](const py::object& self) {
             const auto& p = self.cast<const Pose2&>();
             return py::make_tuple(py::type::of(self), py::make_tuple(p.x, p.y, p.theta));
           })
      .def(
          "__eq__",
          [](const Pose2& a, const Pose2& b) {
            return a.x == b.x && a.y == b.y && a.theta == b.theta;
          },
          py::is_operator())
      .def("__hash__", [](const Pose2& p) { return py::hash(py::make_tuple(p.x, p.y, p.theta)); });

  py::classh<Footprint> fp(m, "Footprint", guarded(), "The chair's shape in its body frame.");
  // Pickled through its named constructors.
  m.def("_footprint", [](const std::string& shape, double a, double b, double c) {
    return shape == "circle" ? Footprint::circle(a) : Footprint::rectangle(a, b, c);
  });
  fp.def("__reduce__", [m](const Footprint& f) -> py::tuple {
    const py::object make = m.attr("_footprint");
    if (f.shape() == Footprint::Shape::Circle) {
      return py::make_tuple(make, py::make_tuple("circle", f.radius(), 0.0, 0.0));
    }
    return py::make_tuple(make, py::make_tuple("rectangle", f.length(), f.width(), f.offset()));
  });
  fp.def(
      "__eq__",
      [](const Footprint& a, const Footprint& b) {
        return a.shape() == b.shape() && a.radius() == b.radius() && a.length() == b.length() &&
               a.width() == b.width() && a.offset() == b.offset();
      },
      py::is_operator());
  fp.attr("__hash__") = py::none();
  py::enum_<Footprint::Shape>(fp, "Shape")
      .value("CIRCLE", Footprint::Shape::Circle)
      .value("RECTANGLE", Footprint::Shape::Rectangle);
  fp.def_static("circle", &Footprint::circle, py::arg("radius"),
                "A disc of `radius` [m] about the reference point.")
      .def_static("rectangle", &Footprint::rectangle, py::arg("length") = 1.1,
                  py::arg("width") = 0.7, py::arg("offset") = 0.3,
                  "A length x width [m] rectangle whose centre is `offset` [m] ahead of the axle.")
      .def_property_readonly("shape", &Footprint::shape)
      .def_property_readonly("radius", &Footprint::radius, "[m] (0 for a rectangle)")
      .def_property_readonly("length", &Footprint::length, "[m]")
      .def_property_readonly("width", &Footprint::width, "[m]")
      .def_property_readonly("offset", &Footprint::offset, "[m]")
      .def_property_readonly("bounding_radius", &Footprint::bounding_radius,
                             "Radius of the smallest disc about the axle holding the chair [m].")
      .def(
          "corners",
          [](const Footprint& f, const Pose2& p) {
            const auto c = f.corners(p);
            Eigen::Matrix<double, 4, 2, Eigen::RowMajor> out;
            for (int i = 0; i < 4; ++i) out.row(i) = c[i].transpose();
            return out;
          },
          py::arg("pose"), "World corners (4, 2) [m], counter-clockwise.")
      .def("__repr__", [](const Footprint& f) {
        std::ostringstream s;
        if (f.shape() == Footprint::Shape::Circle) {
          s << "Footprint.circle(radius=" << f.radius() << ")";
        } else {
          s << "Footprint.rectangle(length=" << f.length() << ", width=" << f.width()
            << ", offset=" << f.offset() << ")";
        }
        return s.str();
      });

  py::classh<Obstacle> ob(m, "Obstacle", guarded(), "One obstacle in world coordinates.");
  py::enum_<Obstacle::Shape>(ob, "Shape")
      .value("BOX", Obstacle::Shape::Box)
      .value("CIRCLE", Obstacle::Shape::Circle)
      .value("POLYGON", Obstacle::Shape::Polygon);
  ob.def_readonly("shape", &Obstacle::shape)
      .def_readonly("center", &Obstacle::center, "[m]")
      .def_readonly("size", &Obstacle::size, "box side lengths [m]")
      .def_readonly("angle", &Obstacle::angle, "box rotation [rad]")
      .def_readonly("radius", &Obstacle::radius, "circle radius [m]")
      .def_property_readonly(
          "vertices",
          [](const Obstacle& o) {
            Eigen::MatrixX2d v(o.vertices.size(), 2);
            for (std::size_t i = 0; i < o.vertices.size(); ++i) v.row(i) = o.vertices[i];
            return v;
          },
          "box corners or polygon vertices (N, 2) [m], counter-clockwise")
      .def_readonly("known", &Obstacle::known, "on the prior map")
      .def_property_readonly(
          "aabb",
          [](const Obstacle& o) {
            return py::make_tuple(py::make_tuple(o.aabb.min.x(), o.aabb.max.x()),
                                  py::make_tuple(o.aabb.min.y(), o.aabb.max.y()));
          },
          "((xmin, xmax), (ymin, ymax)) [m]")
      .def("contains", &Obstacle::contains, py::arg("point"));

  py::classh<DistanceResult>(m, "DistanceResult", guarded(), "Nearest obstacle to a footprint.")
      .def_readonly("distance", &DistanceResult::distance, "[m]; <= 0 on contact")
      .def_readonly("point_on_footprint", &DistanceResult::point_on_footprint, "[m]")
      .def_readonly("point_on_obstacle", &DistanceResult::point_on_obstacle, "[m]")
      .def_readonly("obstacle", &DistanceResult::obstacle, "index, -1 when none");

  py::classh<RayHit>(m, "RayHit", guarded(), "Result of a ray cast.")
      .def_readonly("hit", &RayHit::hit)
      .def_readonly("range", &RayHit::range, "[m]")
      .def_readonly("point", &RayHit::point, "[m]")
      .def_readonly("obstacle", &RayHit::obstacle);

  m.def("_world", &world_from_specs, "A World from World.__reduce__'s obstacle tuples.");
  py::classh<World>(m, "World", guarded(),
                    "Planar obstacles with FCL geometry; known or unknown to the map.")
      .def(py::init<>())
      .def("__reduce__",
           [m](const World& w) {
             return py::make_tuple(m.attr("_world"), py::make_tuple(world_specs(w)));
           })
      .def(
          "__eq__",
          [](const World& a, const py::object& b) {
            return py::isinstance<World>(b) &&
                   world_specs(a).equal(world_specs(b.cast<const World&>()));
          },
          py::is_operator())
      .def("__len__", &World::size, "Number of obstacles.")
      .def(
          "add_box",
          [](World& w, const py::object& center, const py::object& size, double angle, bool known) {
            return w.add_box(vec2_from(center, "box center"), vec2_from(size, "box size"), angle,
                             known);
          },
          py::arg("center"), py::arg("size"), py::arg("angle") = 0.0, py::arg("known") = true,
          "Add a box: centre (x, y) [m], side lengths (lx, ly) [m], rotation [rad]. Returns its "
          "index.")
      .def(
          "add_circle",
          [](World& w, const py::object& center, double radius, bool known) {
            return w.add_circle(vec2_from(center, "circle center"), radius, known);
          },
          py::arg("center"), py::arg("radius"), py::arg("known") = true,
          "Add a disc: centre (x, y) [m], radius [m]. Returns its index.")
      .def(
          "add_polygon",
          [](World& w, const py::object& vertices, bool known) {
            std::vector<Vec2> v;
            for (auto item : vertices) v.push_back(vec2_from(item, "polygon vertex"));
            return w.add_polygon(v, known);
          },
          py::arg("vertices"), py::arg("known") = true,
          "Add a convex polygon from its (x, y) vertices [m]. Returns its index.")
      .def("__len__", &World::size)
      .def_property_readonly("obstacles", &World::obstacles)
      .def("obstacle", &World::obstacle, py::arg("index"), py::return_value_policy::copy)
      .def(
          "filtered",
          [](const World& w, bool known_only) { return w.filtered(filter_of(known_only)); },
          py::arg("known_only") = true, "A copy holding only the known obstacles.")
      .def(
          "clearance",
          [](const World& w, const Footprint& f, const Pose2& p, bool known_only) {
            return w.clearance(f, p, filter_of(known_only));
          },
          py::arg("footprint"), py::arg("pose"), py::arg("known_only") = false,
          "Distance from the footprint at `pose` to the nearest obstacle [m]; <= 0 on contact.")
      .def(
          "nearest",
          [](const World& w, const Footprint& f, const Pose2& p, bool known_only) {
            return w.nearest(f, p, filter_of(known_only));
          },
          py::arg("footprint"), py::arg("pose"), py::arg("known_only") = false,
          "Nearest obstacle: distance [m] and the nearest points [m].")
      .def(
          "collides",
          [](const World& w, const Footprint& f, const Pose2& p, bool known_only) {
            return w.collides(f, p, filter_of(known_only));
          },
          py::arg("footprint"), py::arg("pose"), py::arg("known_only") = false)
      .def(
          "ray_cast",
          [](const World& w, const py::object& origin, double angle, double max_range,
             bool known_only) {
            return w.ray_cast(vec2_from(origin, "ray origin"), angle, max_range,
                              filter_of(known_only));
          },
          py::arg("origin"), py::arg("angle"), py::arg("max_range"), py::arg("known_only") = false,
          "First obstacle along a ray from origin [m] at angle [rad], up to max_range [m].")
      .def(
          "query_region",
          [](const World& w, const py::object& bounds, bool known_only) {
            std::vector<int> out;
            w.query_region(bounds_from(bounds), filter_of(known_only), out);
            return out;
          },
          py::arg("bounds"), py::arg("known_only") = false,
          "Indices of obstacles whose bounding box overlaps ((xmin, xmax), (ymin, ymax)) [m].")
      .def("__copy__", [](const World& w) { return World(w); })
      .def(
          "__deepcopy__", [](const World& w, py::dict) { return World(w); }, py::arg("memo"))
      .def("__repr__",
           [](const World& w) { return "World(" + std::to_string(w.size()) + " obstacles)"; });

  py::classh<OccupancyGrid>(m, "OccupancyGrid", guarded(),
                            "A blocked/free grid; cells are (row, col).")
      .def("__reduce__",
           [](const py::object& self) {
             const auto& g = self.cast<const OccupancyGrid&>();
             const py::object unknown =
                 g.unknown().empty() ? py::object(py::none()) : self.attr("unknown");
             return py::make_tuple(
                 py::type::of(self),
                 py::make_tuple(blocked_array(g), g.resolution(),
                                py::make_tuple(g.origin().x(), g.origin().y()), unknown));
           })
      .def(
          "__eq__",
          [](const OccupancyGrid& a, const py::object& bo) {
            if (!py::isinstance<OccupancyGrid>(bo)) return false;
            const auto& b = bo.cast<const OccupancyGrid&>();
            return a.rows() == b.rows() && a.cols() == b.cols() &&
                   a.resolution() == b.resolution() && a.origin() == b.origin() &&
                   a.cells() == b.cells() && a.unknown() == b.unknown();
          },
          py::is_operator())
      .def("__hash__",
           [](const OccupancyGrid&) -> py::int_ {
             throw py::type_error("unhashable type: 'OccupancyGrid'");
           })
      .def(
          py::init([](const py::object& blocked, double resolution, const py::object& origin,
                      const py::object& unknown) {
            int rows = 0, cols = 0;
            auto bytes = occupancy_bytes(blocked, rows, cols, "blocked");
            OccupancyGrid g(rows, cols, std::move(bytes), resolution, vec2_from(origin, "origin"));
            if (!unknown.is_none()) {
              int urows = 0, ucols = 0;
              auto u = occupancy_bytes(unknown, urows, ucols, "unknown");
              if (urows != rows || ucols != cols) {
                throw InvalidArgument("unknown has shape (" + std::to_string(urows) + ", " +
                                      std::to_string(ucols) + "), blocked (" +
                                      std::to_string(rows) + ", " + std::to_string(cols) + ")");
              }
              g.set_unknown(std::move(u));
            }
            return g;
          }),
          py::arg("blocked"), py::arg("resolution") = 1.0,
          py::arg("origin") = py::make_tuple(0.0, 0.0), py::arg("unknown") = py::none(),
          "From a (rows, cols) array (nonzero = blocked); resolution [m/cell]; origin (x, y) [m] "
          "of "
          "the outer corner of cell (0, 0); unknown: optional (rows, cols) mask of the cells a map "
          "marks unknown (nonzero = unknown; planning reads only `blocked`).")
      .def_static(
          "from_world",
          [](const World& w, const py::object& bounds, double resolution, bool known_only) {
            return OccupancyGrid::from_world(w, bounds_from(bounds), resolution, known_only);
          },
          py::arg("world"), py::arg("bounds"), py::arg("resolution"), py::arg("known_only") = true,
          "Rasterise: a cell is blocked when an obstacle overlaps it. bounds ((xmin, xmax), "
          "(ymin, ymax)) [m].")
      .def_property_readonly("rows", &OccupancyGrid::rows)
      .def_property_readonly("cols", &OccupancyGrid::cols)
      .def_property_readonly(
          "shape", [](const OccupancyGrid& g) { return py::make_tuple(g.rows(), g.cols()); })
      .def_property_readonly("resolution", &OccupancyGrid::resolution, "[m/cell]")
      .def_property_readonly("origin", &OccupancyGrid::origin, "[m]")
      .def_property_readonly("blocked", &blocked_array, "(rows, cols) bool array (a copy).")
      .def_property_readonly(
          "unknown",
          [](const OccupancyGrid& g) {
            py::array_t<bool> out({g.rows(), g.cols()});
            auto* p = out.mutable_data();
            const auto& u = g.unknown();
            for (std::size_t i = 0; i < g.size(); ++i) p[i] = !u.empty() && u[i] != 0;
            return out;
          },
          "(rows, cols) bool array of the cells a map marks unknown (a copy; all False when none).")
      .def("is_unknown", &OccupancyGrid::is_unknown, py::arg("cell"))
      .def_property_readonly(
          "bounds",
          [](const OccupancyGrid& g) {
            const Aabb2 b = g.bounds();
            return py::make_tuple(py::make_tuple(b.min.x(), b.max.x()),
                                  py::make_tuple(b.min.y(), b.max.y()));
          },
          "((xmin, xmax), (ymin, ymax)) [m]")
      .def("in_bounds", &OccupancyGrid::in_bounds, py::arg("cell"))
      .def("is_blocked", &OccupancyGrid::is_blocked, py::arg("cell"))
      .def("set_blocked", &OccupancyGrid::set_blocked, py::arg("cell"), py::arg("blocked") = true)
      .def("blocked_count", &OccupancyGrid::blocked_count)
      .def("cell_center", &OccupancyGrid::cell_center, py::arg("cell"),
           "World centre of a cell [m].")
      .def(
          "world_to_cell",
          [](const OccupancyGrid& g, const py::object& p) {
            return g.world_to_cell(vec2_from(p, "point"));
          },
          py::arg("point"), "The (row, col) containing a world point (may be out of bounds).")
      .def("inflated", &OccupancyGrid::inflated, py::arg("radius"),
           "Configuration-space grid: cells within `radius` [m] of a blocked cell become blocked.")
      .def("__repr__", [](const OccupancyGrid& g) {
        std::ostringstream s;
        s << "OccupancyGrid(" << g.rows() << "x" << g.cols() << ", resolution=" << g.resolution()
          << ", origin=(" << g.origin().x() << ", " << g.origin().y() << "))";
        return s.str();
      });

  py::classh<Command>(m, "Command", guarded(), "Velocity command: v [m/s] (>= 0), w [rad/s].")
      .def(py::init<>())
      .def(py::init([](double v, double w) {
             return Command{v, w};
           }),
           py::arg("v"), py::arg("w"))
      .def("__reduce__",
           [](const py::object& self) {
             const auto& c = self.cast<const Command&>();
             return py::make_tuple(py::type::of(self), py::make_tuple(c.v, c.w));
           })
      .def(
          "__eq__", [](const Command& a, const Command& b) { return a.v == b.v && a.w == b.w; },
          py::is_operator())
      .def("__hash__", [](const Command& c) { return py::hash(py::make_tuple(c.v, c.w)); })
      .def_readwrite("v", &Command::v, "[m/s]")
      .def_readwrite("w", &Command::w, "[rad/s]")
      .def("__iter__", [](const Command& c) { return py::iter(py::make_tuple(c.v, c.w)); })
      .def("__repr__", [](const Command& c) {
        std::ostringstream s;
        s << "Command(v=" << c.v << ", w=" << c.w << ")";
        return s.str();
      });

  py::classh<UnicycleLimits> limits(m, "UnicycleLimits", guarded(),
                                    "Velocity and comfort limits, Eq. (3).");
  bind_fields(limits);
  limits.def("validate", &UnicycleLimits::validate, "Raise ValueError naming the first bad field.");

  py::enum_<Integration>(m, "Integration")
      .value("EULER", Integration::Euler)
      .value("EXACT_ARC", Integration::ExactArc);

  py::classh<Unicycle>(m, "Unicycle", guarded(),
                       "Unicycle kinematics with limits, Eqs. (1)-(3), (6)-(8).")
      .def(py::init<const UnicycleLimits&>(),
           py::arg_v("limits", UnicycleLimits{}, "UnicycleLimits()"))
      .def_property_readonly("limits", &Unicycle::limits)
      .def("clamp", &Unicycle::clamp, py::arg("command"), "Clamp into the limits, Eqs. (6)-(7).")
      .def("limit", &Unicycle::limit, py::arg("desired"), py::arg("previous"), py::arg("dt"),
           "Clamp into the velocity limits and the acceleration window around `previous` for dt "
           "[s].")
      .def("step", &Unicycle::step, py::arg("pose"), py::arg("command"), py::arg("dt"),
           py::arg_v("integration", Integration::ExactArc, "Integration.EXACT_ARC"),
           "Advance `pose` by the clamped command for dt [s].")
      .def_static("step_euler", &Unicycle::step_euler, py::arg("pose"), py::arg("v"), py::arg("w"),
                  py::arg("dt"), "Eq. (8) as written, unclamped.")
      .def_static("step_exact", &Unicycle::step_exact, py::arg("pose"), py::arg("v"), py::arg("w"),
                  py::arg("dt"), "Exact arc of constant (v, w) over dt [s], unclamped.");
}

}  // namespace chairnav_py
