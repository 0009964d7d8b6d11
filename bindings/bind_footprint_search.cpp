// Bindings for the footprint-aware Hybrid-A* search. Its parameter struct is bound by bind_fields
// (params_binding.hpp); its field list lives here, beside the only binding that uses it.
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "chairnav/errors.hpp"
#include "chairnav/footprint_search.hpp"
#include "params_binding.hpp"

namespace py = pybind11;
using namespace chairnav;

namespace chairnav_py {

template <>
struct FieldList<FootprintSearchParams> {
  static constexpr const char* name = "FootprintSearchParams";
  static auto fields() {
    using P = FootprintSearchParams;
    return std::make_tuple(
        desc("headings", &P::headings, "heading bins over a full turn"),
        desc("max_expansions", &P::max_expansions, "work cap of one plan()"),
        desc("step", &P::step, "primitive length [m] (0: sqrt(2) * resolution)"),
        desc("min_turning_radius", &P::min_turning_radius,
             "arcs tighter than this are left out [m]"),
        desc("max_arc_bins", &P::max_arc_bins, "arcs turn by 1..max_arc_bins bins per step"),
        desc("turn_cost", &P::turn_cost, "an arc costs step * (1 + turn_cost)"),
        desc("pivot_cost", &P::pivot_cost, "cost of a one-bin pivot [m-equivalent]"),
        desc("clearance_cost", &P::clearance_cost,
             "extra cost per metre, at most, of driving close to obstacles [-]"),
        desc("clearance_ref", &P::clearance_ref,
             "driving closer than this beyond the half width costs extra [m]"),
        desc("soft_margin", &P::soft_margin,
             "motions ending with the footprint grown by this touching cost extra [m]"),
        desc("soft_cost", &P::soft_cost, "that extra cost per metre of the motion [-]"),
        desc("collision_subdivision", &P::collision_subdivision,
             "the grid is this many times finer per axis than the search lattice"),
        desc("goal_tolerance", &P::goal_tolerance, "axle distance to the goal that counts [m]"),
        desc("window", &P::window, "side of the square search box about start and goal [m]"),
        desc("sweep_margin", &P::sweep_margin,
             "clearance kept around the footprint so swept motions are proved free [m]"),
        desc("escape_margin", &P::escape_margin,
             "the sweep margin near a start already closer than sweep_margin to an obstacle [m]"),
        desc("escape_distance", &P::escape_distance,
             "motions starting this close to such a start use escape_margin [m]"),
        desc("heuristic_weight", &P::heuristic_weight, "f = g + weight * h (>= 1)"),
        desc("shot_interval", &P::shot_interval,
             "try pivot-and-drive-to-the-goal every this many expansions (0: off)"));
  }
};

py::array_t<double> poses_array(const std::vector<Pose2>& poses) {
  py::array_t<double> out({static_cast<py::ssize_t>(poses.size()), py::ssize_t{3}});
  auto v = out.mutable_unchecked<2>();
  for (std::size_t k = 0; k < poses.size(); ++k) {
    v(k, 0) = poses[k].x;
    v(k, 1) = poses[k].y;
    v(k, 2) = poses[k].theta;
  }
  return out;
}

namespace {

// The Python FootprintSearch: the search and the lock that serialises calls on it (plan() reuses
// mutable scratch buffers and runs without the GIL).
struct LockedSearch {
  LockedSearch(const Footprint& fp, const FootprintSearchParams& params) : search(fp, params) {}
  template <class F>
  auto run(F&& f) {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(mutex);
    return f(search);
  }
  FootprintSearch search;
  std::mutex mutex;
};

std::vector<float> heuristic_from(const py::handle& obj, const OccupancyGrid& grid) {
  using Array = py::array_t<float, py::array::c_style | py::array::forcecast>;
  Array a = Array::ensure(obj);
  if (!a) {
    PyErr_Clear();
    throw InvalidArgument("heuristic must be an array of numbers, got " + short_repr(obj));
  }
  const bool shaped = a.ndim() == 2 && a.shape(0) == grid.rows() && a.shape(1) == grid.cols();
  const bool flat = a.ndim() == 1 && static_cast<std::size_t>(a.size()) == grid.size();
  if (!shaped && !flat) {
    throw InvalidArgument(
        "heuristic must have shape (" + std::to_string(grid.rows()) + ", " +
        std::to_string(grid.cols()) + ") like the grid, got " +
        py::str(py::tuple(py::cast(std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()))))
            .cast<std::string>());
  }
  return std::vector<float>(a.data(), a.data() + a.size());
}

// plan()'s and begin()'s arguments: the goal, and the caller's heuristic (None: the search's own).
struct PlanArgs {
  PlanArgs(const LockedSearch& s, const py::object& goal_obj, const py::object& heuristic)
      : goal(vec2_from(goal_obj, "goal")), given(!heuristic.is_none()) {
    if (given) h = heuristic_from(heuristic, s.search.grid());
  }
  const std::vector<float>* heuristic() const { return given ? &h : nullptr; }
  Vec2 goal;
  bool given;
  std::vector<float> h;
};

}  // namespace

void bind_footprint_search(py::module_& m) {
  py::classh<FootprintSearchParams> params(m, "FootprintSearchParams", guarded(), R"doc(
Settings of FootprintSearch (units: metres, radians). Defaults: 72 heading bins, at most 200000
expansions, step sqrt(2) * resolution, no minimum turning radius, one-bin arcs costing 1.2 x their
length, 0.03 m per one-bin pivot, goal tolerance 0.3 m, a 10 m search window, 0.02 m sweep margin,
heuristic weight 1.3, the analytic shot every 10 expansions.)doc");
  bind_fields(params);
  params.def("validate", &FootprintSearchParams::validate,
             "Raise ValueError naming the first bad field.");

  py::classh<FootprintPath>(m, "FootprintPath", guarded(), "What FootprintSearch.plan() found.")
      .def_readonly("found", &FootprintPath::found,
                    "A collision-free path reaches the goal region.")
      .def_readonly("reason", &FootprintPath::reason,
                    "'' when found; else 'start pose collides', 'start pose has no free motion: "
                    "...', 'goal region has no free pose', 'exhausted: no way through' or "
                    "'expansion cap N reached'.")
      .def_readonly("pinned", &FootprintPath::pinned,
                    "Not found because of the start pose (it collides, or has no free motion).")
      .def_property_readonly(
          "poses", [](const FootprintPath& p) { return poses_array(p.poses); },
          "(N, 3) array of axle poses (x [m], y [m], theta [rad]), start..goal, one per motion "
          "primitive; (0, 3) when not found.")
      .def_readonly("cost", &FootprintPath::cost, "Path cost [m-equivalent].")
      .def_readonly("expanded", &FootprintPath::expanded, "Search nodes expanded.")
      .def_readonly("compute_time", &FootprintPath::compute_time, "Wall time of plan() [s].")
      .def("__repr__", [](const FootprintPath& p) {
        return "FootprintPath(found=" + std::string(p.found ? "True" : "False") +
               ", poses=" + std::to_string(p.poses.size()) +
               ", expanded=" + std::to_string(p.expanded) +
               (p.found ? "" : ", reason='" + p.reason + "'") + ")";
      });

  py::classh<LockedSearch>(m, "FootprintSearch", guarded(), R"doc(
Footprint-aware Hybrid-A* (Dolgov et al. 2010) for the differential-drive chair on the raw
occupancy grid: forward straights and arcs of about one cell diagonal, pivots on the spot by one
heading bin, no reverse. Collision checks are exact-conservative (the footprint polygon against the
closed cell squares; outside the grid counts as blocked); swept motions are proved free by checking
the footprint grown by ``sweep_margin``. Deterministic. Calls on one search from several threads
are serialised.

Parameters
----------
footprint : Footprint
    The chair's shape.
params : FootprintSearchParams
    Search settings.
)doc")
      .def(py::init([](const Footprint& fp, const FootprintSearchParams& p) {
             return std::make_unique<LockedSearch>(fp, p);
           }),
           py::arg("footprint"),
           py::arg_v("params", FootprintSearchParams{}, "FootprintSearchParams()"))
      .def(
          "set_grid",
          [](LockedSearch& s, const OccupancyGrid& grid) {
            s.run([&](FootprintSearch& f) { f.set_grid(grid); });
          },
          py::arg("obstacles"),
          "The raw occupancy grid (not inflated): builds the distance transform and row counts. "
          "With params.collision_subdivision n > 1 it is the collision raster, n times finer per "
          "axis than the search lattice (``grid``); its shape must be a multiple of n.")
      .def(
          "update_cells",
          [](LockedSearch& s, const py::object& cells) {
            const std::vector<Cell> cs = cells_from(cells, "cells");
            s.run([&](FootprintSearch& f) { f.update_cells(cs); });
          },
          py::arg("cells"),
          "Newly blocked cells of the collision raster, (N, 2) array or sequence of (row, col): "
          "updates every cache. "
          "Out of the grid raises ValueError (and nothing changes).")
      .def(
          "collides",
          [](LockedSearch& s, const Pose2& pose) {
            return s.run([&](FootprintSearch& f) { return f.collides(pose); });
          },
          py::arg("pose"),
          "True iff the footprint at ``pose`` overlaps a blocked cell square or leaves the grid.")
      .def(
          "fits_some_heading",
          [](LockedSearch& s, const Cell& c) {
            return s.run([&](FootprintSearch& f) { return f.fits_some_heading(c); });
          },
          py::arg("cell"),
          "Whether some heading bin places the footprint with its axle at the cell's centre "
          "collision-free.")
      .def(
          "plan",
          [](LockedSearch& s, const Pose2& start, const py::object& goal,
             const py::object& heuristic) {
            const PlanArgs a(s, goal, heuristic);
            return s.run([&](FootprintSearch& f) { return f.plan(start, a.goal, a.heuristic()); });
          },
          py::arg("start"), py::arg("goal"), py::arg("heuristic") = py::none(),
          R"doc(
Hybrid-A* from ``start`` to any pose whose axle is within ``goal_tolerance`` of ``goal``.

Parameters
----------
start : Pose2
    Axle pose [m, rad].
goal : tuple[float, float]
    (x, y) [m]; the heading is free.
heuristic : numpy.ndarray, shape (rows, cols), optional
    Cost-to-go [m] per grid cell (``inf``: unreachable), e.g. a Dijkstra from the goal on the
    inflated grid; the search takes its maximum with the straight-line bound. Default: a 2-D
    Dijkstra over the cells that fit the footprint at some heading.

Returns
-------
FootprintPath
    Releases the GIL while searching. ValueError before ``set_grid`` or for bad arguments.
)doc")
      .def(
          "begin",
          [](LockedSearch& s, const Pose2& start, const py::object& goal,
             const py::object& heuristic) {
            const PlanArgs a(s, goal, heuristic);
            s.run([&](FootprintSearch& f) { f.begin(start, a.goal, a.heuristic()); });
          },
          py::arg("start"), py::arg("goal"), py::arg("heuristic") = py::none(),
          "``plan()`` in slices, for a control loop that gives a long search a bounded share of "
          "each period: sets the search up (arguments as ``plan()``); ``resume(budget)`` runs it "
          "on, ``take()`` hands over the FootprintPath. The same expansions in the same order as "
          "``plan()`` on an unchanged grid; cells blocked by ``update_cells`` between slices count "
          "from the next expansion on (check the path taken). ``plan()`` drops a search begun.")
      .def(
          "resume",
          [](LockedSearch& s, long long budget) {
            if (budget < 0) {
              throw InvalidArgument("budget must be at least 0, got " + std::to_string(budget));
            }
            return s.run(
                [&](FootprintSearch& f) { return f.resume(static_cast<std::size_t>(budget)); });
          },
          py::arg("budget"),
          "Expands at most ``budget`` more nodes of the search begun; True once it has ended. "
          "ValueError when none was begun (or it was taken or dropped).")
      .def(
          "take",
          [](LockedSearch& s) { return s.run([](FootprintSearch& f) { return f.take(); }); },
          "The FootprintPath of the search begun, once ``resume`` returned True (ValueError "
          "before).")
      .def(
          "cancel", [](LockedSearch& s) { s.run([](FootprintSearch& f) { f.cancel(); }); },
          "Drops the search begun.")
      .def_property_readonly(
          "searching",
          [](LockedSearch& s) { return s.run([](FootprintSearch& f) { return f.searching(); }); },
          "A search was begun and not yet taken or dropped (it may have ended).")
      .def_property_readonly(
          "params",
          [](LockedSearch& s) { return s.run([](FootprintSearch& f) { return f.params(); }); },
          "A copy of the params.")
      .def_property_readonly(
          "footprint",
          [](LockedSearch& s) { return s.run([](FootprintSearch& f) { return f.footprint(); }); },
          "The footprint searched for.")
      .def_property_readonly(
          "grid",
          [](LockedSearch& s) {
            return s.run([](FootprintSearch& f) { return OccupancyGrid(f.grid()); });
          },
          "A copy of the search lattice (the grid given, coarsened collision_subdivision times) "
          "with every update applied (ValueError before set_grid).")
      .def_property_readonly(
          "collision_grid",
          [](LockedSearch& s) {
            return s.run([](FootprintSearch& f) { return OccupancyGrid(f.collision_grid()); });
          },
          "A copy of the raster collisions are checked on, with every update applied: the grid "
          "given to set_grid (ValueError before it).")
      .def("__repr__", [](LockedSearch& s) {
        return s.run([](FootprintSearch& f) {
          std::string r = "FootprintSearch(headings=" + std::to_string(f.params().headings);
          if (f.has_grid()) {
            r +=
                ", grid=" + std::to_string(f.grid().rows()) + "x" + std::to_string(f.grid().cols());
          }
          return r + ")";
        });
      });
}

}  // namespace chairnav_py
