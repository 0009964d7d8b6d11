// Bindings for the range sensor, the trajectory metrics and the closed-loop navigator.
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <typeindex>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "chairnav/dwa_planner.hpp"
#include "chairnav/errors.hpp"
#include "chairnav/metrics.hpp"
#include "chairnav/navigator.hpp"
#include "chairnav/navigator_core.hpp"
#include "chairnav/planner_registry.hpp"
#include "chairnav/potential_field_planner.hpp"
#include "chairnav/pso_planner.hpp"
#include "chairnav/pure_pursuit_planner.hpp"
#include "chairnav/sensor.hpp"
#include "params_fields.hpp"

namespace py = pybind11;
using namespace chairnav;

namespace chairnav_py {

namespace {

// A Pose2, or any (x, y, theta) sequence.
Pose2 pose_from(const py::handle& obj, const char* what) {
  if (py::isinstance<Pose2>(obj)) return obj.cast<Pose2>();
  if (!py::isinstance<py::str>(obj)) {
    auto a = py::array_t<double, py::array::forcecast>::ensure(obj);
    if (a && a.size() == 3) return {a.data()[0], a.data()[1], a.data()[2]};
  }
  throw InvalidArgument(std::string(what) + " must be a Pose2 or (x, y, theta), got " +
                        py::repr(obj).cast<std::string>());
}

std::vector<double> doubles_from(const py::handle& obj, const char* what) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  if (!a || a.ndim() != 1) {
    throw InvalidArgument(std::string(what) + " must be a 1-D array of numbers");
  }
  return {a.data(), a.data() + a.size()};
}

py::array_t<double> to_array(const std::vector<double>& v) {
  py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

py::array_t<double> points_array(const std::vector<Vec2>& pts) {
  py::array_t<double> out({static_cast<py::ssize_t>(pts.size()), py::ssize_t{2}});
  auto* p = out.mutable_data();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    p[2 * i] = pts[i].x();
    p[2 * i + 1] = pts[i].y();
  }
  return out;
}

py::array_t<std::int64_t> cells_array(const std::vector<Cell>& cells) {
  py::array_t<std::int64_t> out({static_cast<py::ssize_t>(cells.size()), py::ssize_t{2}});
  auto* p = out.mutable_data();
  for (std::size_t i = 0; i < cells.size(); ++i) {
    p[2 * i] = cells[i].row;
    p[2 * i + 1] = cells[i].col;
  }
  return out;
}

py::dict plan_dict(const PlanRecord& r) {
  py::dict d;
  d["t"] = r.t;
  d["path"] = cells_array(r.path);
  d["waypoints"] = points_array(r.waypoints);
  d["cost"] = r.cost;
  d["expanded"] = r.expanded;
  d["compute_time"] = r.compute_time;
  d["new_cells"] = r.new_cells;
  return d;
}

py::dict metrics_dict(const Metrics& m) {
  py::dict d;
  d["path_length"] = m.path_length;
  d["duration"] = m.duration;
  d["w_min"] = m.w_min;
  d["w_max"] = m.w_max;
  d["w_std"] = m.w_std;
  d["sum_abs_dw"] = m.sum_abs_dw;
  d["linear_acc_rms"] = m.linear_acc_rms;
  d["linear_acc_max"] = m.linear_acc_max;
  d["linear_jerk_rms"] = m.linear_jerk_rms;
  d["linear_jerk_max"] = m.linear_jerk_max;
  d["lateral_acc_rms"] = m.lateral_acc_rms;
  d["lateral_acc_max"] = m.lateral_acc_max;
  d["lateral_jerk_rms"] = m.lateral_jerk_rms;
  d["lateral_jerk_max"] = m.lateral_jerk_max;
  d["linear_jerk_sq_integral"] = m.linear_jerk_sq_integral;
  d["lateral_jerk_sq_integral"] = m.lateral_jerk_sq_integral;
  d["discomfort"] = m.discomfort;
  d["angular_acc_rms"] = m.angular_acc_rms;
  d["angular_acc_max"] = m.angular_acc_max;
  d["angular_jerk_rms"] = m.angular_jerk_rms;
  d["angular_jerk_max"] = m.angular_jerk_max;
  d["min_clearance"] = m.min_clearance;
  d["replans"] = m.replans;
  d["compute_time_mean"] = m.compute_time_mean;
  d["compute_time_max"] = m.compute_time_max;
  return d;
}

py::dict samples_dict(const std::vector<NavSample>& s) {
  const std::size_t n = s.size();
  std::vector<double> t(n), x(n), y(n), th(n), v(n), w(n), wx(n), wy(n), cl(n), lt(n), gt(n), ct(n);
  py::array_t<std::int64_t> wi(static_cast<py::ssize_t>(n));
  auto* wip = wi.mutable_data();
  py::array_t<bool> stop(static_cast<py::ssize_t>(n));
  auto* stopp = stop.mutable_data();
  py::array_t<bool> tracked(static_cast<py::ssize_t>(n));
  auto* trackedp = tracked.mutable_data();
  for (std::size_t k = 0; k < n; ++k) {
    t[k] = s[k].t;
    x[k] = s[k].pose.x;
    y[k] = s[k].pose.y;
    th[k] = s[k].pose.theta;
    v[k] = s[k].command.v;
    w[k] = s[k].command.w;
    wx[k] = s[k].waypoint.x();
    wy[k] = s[k].waypoint.y();
    wip[k] = s[k].waypoint_index;
    stopp[k] = s[k].safety_stop;
    trackedp[k] = s[k].tracked;
    cl[k] = s[k].clearance;
    lt[k] = s[k].local_time;
    gt[k] = s[k].global_time;
    ct[k] = s[k].local_time + s[k].global_time;
  }
  py::dict d;
  d["t"] = to_array(t);
  d["x"] = to_array(x);
  d["y"] = to_array(y);
  d["theta"] = to_array(th);
  d["v"] = to_array(v);
  d["w"] = to_array(w);
  d["waypoint_x"] = to_array(wx);
  d["waypoint_y"] = to_array(wy);
  d["waypoint_index"] = wi;
  d["clearance"] = to_array(cl);
  d["local_compute_time"] = to_array(lt);
  d["global_compute_time"] = to_array(gt);
  d["compute_time"] = to_array(ct);
  d["safety_stop"] = stop;
  d["tracked"] = tracked;
  py::list rec;  // the recovery behaviour of each step: "none", "replan", "pivot", ...
  for (const NavSample& sample : s) rec.append(to_string(sample.recovery));
  d["recovery"] = rec;
  return d;
}

// The planner for the Python Navigator: the registry's, from a params object of the planner's
// type (None: its defaults with the navigator's dt and limits). The navigator checks the fit.
std::unique_ptr<LocalPlanner> planner_from(const std::string& name, const py::object& params,
                                           const Footprint& fp, const NavigatorParams& nav,
                                           const std::optional<std::uint64_t>& seed) {
  const PlannerEntry& e = find_planner(name);
  if (params.is_none()) return make_planner(name, nullptr, fp, nav.dt, nav.limits, seed);
  if (!py::isinstance<PlannerParamsBase>(params)) {
    throw InvalidArgument("planner_params for \"" + name + "\" must be a " + e.params_type_name +
                          ", got " + py::repr(py::type::of(params)).cast<std::string>());
  }
  const auto& p = params.cast<const PlannerParamsBase&>();
  if (typeid(p) != *e.params_type) {
    throw InvalidArgument("planner_params for \"" + name + "\" must be a " + e.params_type_name +
                          ", got " + py::repr(py::type::of(params)).cast<std::string>());
  }
  return make_planner(name, &p, fp, nav.dt, nav.limits, seed);
}

// The Python Navigator. run() and step() drive it without the GIL, so another Python thread could
// call into it meanwhile and read (or change) what the running thread is writing: a crash, not
// a wrong answer. They mark it running instead, and every other call on it raises while they do.
// The flag is read and written only with the GIL held, so it needs no atomics.
struct PyNavigator : Navigator {
  using Navigator::Navigator;
  bool running{false};
};

void idle(const PyNavigator& n) {
  if (n.running) {
    throw std::runtime_error(
        "this Navigator is running in another thread (run() or step()); use it when that "
        "returns, or give each thread its own Navigator");
  }
}

// Marks a navigator running for its lifetime; made before the GIL is released and gone after it
// is taken back.
class Running {
 public:
  explicit Running(PyNavigator& n) : n_(n) {
    idle(n);
    n.running = true;
  }
  ~Running() { n_.running = false; }
  Running(const Running&) = delete;
  Running& operator=(const Running&) = delete;

 private:
  PyNavigator& n_;
};

// `f(navigator)`, refused while it runs.
template <class F>
auto when_idle(F f) {
  return [f](const PyNavigator& n) {
    idle(n);
    return f(static_cast<const Navigator&>(n));
  };
}

// A getter of the navigator's state as a copy, refused while it runs.
template <class R>
auto idle_getter(R (Navigator::*getter)() const) {
  return when_idle([getter](const Navigator& n) { return std::decay_t<R>((n.*getter)()); });
}

}  // namespace

void bind_navigation(py::module_& m) {
  // ------------------------------------------------------------------------------------------
  // Sensor
  py::classh<SensorParams> sensor_params(m, "SensorParams", guarded(), "Range-finder parameters.");
  bind_fields(sensor_params);
  sensor_params.def("validate", &SensorParams::validate,
                    "Raise ValueError naming the first bad field.");

  py::classh<Scan>(m, "Scan", guarded(), "One range scan: per-beam arrays and the hits.")
      .def_readonly("origin", &Scan::origin, "world pose of the sensor [m, rad]")
      .def_property_readonly(
          "angles", [](const Scan& s) { return to_array(s.angles); },
          "world direction of each beam (beams,) [rad]")
      .def_property_readonly(
          "ranges", [](const Scan& s) { return to_array(s.ranges); },
          "measured range of each beam, max_range when nothing returned (beams,) [m]")
      .def_property_readonly(
          "hit",
          [](const Scan& s) {
            py::array_t<bool> a(static_cast<py::ssize_t>(s.hit.size()));
            for (std::size_t i = 0; i < s.hit.size(); ++i) a.mutable_data()[i] = s.hit[i];
            return a;
          },
          "whether each beam returned (beams,) bool")
      .def_property_readonly(
          "points", [](const Scan& s) { return points_array(s.points); }, "hit points (N, 2) [m]")
      .def_property_readonly(
          "hit_ranges", [](const Scan& s) { return to_array(s.hit_ranges); },
          "ranges of the hits (N,) [m]")
      .def_property_readonly(
          "hit_beams",
          [](const Scan& s) {
            py::array_t<std::int64_t> a(static_cast<py::ssize_t>(s.hit_beams.size()));
            std::copy(s.hit_beams.begin(), s.hit_beams.end(), a.mutable_data());
            return a;
          },
          "beam index of each hit (N,)")
      .def_property_readonly(
          "cells", [](const Scan& s) { return cells_array(s.cells); },
          "grid cells the hits fall in, each once (K, 2) (row, col)");

  py::classh<LaserScan>(m, "LaserScan", guarded(),
                        "A scan in the layout of ROS sensor_msgs/LaserScan, mounted on the chair.")
      .def(py::init([](double angle_min, double angle_increment, double range_min, double range_max,
                       const py::object& ranges, const py::object& mounting) {
             LaserScan s;
             s.angle_min = angle_min;
             s.angle_increment = angle_increment;
             s.range_min = range_min;
             s.range_max = range_max;
             s.ranges = doubles_from(ranges, "ranges");
             s.mounting = pose_from(mounting, "mounting");
             s.validate();
             return s;
           }),
           py::kw_only(), py::arg("angle_min"), py::arg("angle_increment"), py::arg("range_min"),
           py::arg("range_max"), py::arg("ranges"),
           py::arg("mounting") = py::make_tuple(0.0, 0.0, 0.0),
           "Beam i at angle_min + i * angle_increment [rad] in the sensor frame; ranges [m] (inf, "
           "NaN or outside [range_min, range_max]: no return); mounting: the sensor's pose on "
           "the chair, Pose2 or (x, y, theta) [m, rad].")
      .def_readonly("angle_min", &LaserScan::angle_min, "[rad]")
      .def_readonly("angle_increment", &LaserScan::angle_increment, "[rad]")
      .def_readonly("range_min", &LaserScan::range_min, "[m]")
      .def_readonly("range_max", &LaserScan::range_max, "[m]")
      .def_property_readonly(
          "ranges", [](const LaserScan& s) { return to_array(s.ranges); }, "[m]")
      .def_readonly("mounting", &LaserScan::mounting)
      .def("to_scan", &LaserScan::to_scan, py::arg("pose"),
           "The returns as world hit points for a chair at `pose`.");

  py::classh<RangeSensor>(m, "RangeSensor", guarded(), R"doc(
A planar range finder ray-cast against a world (all its obstacles, known or not).

Each beam is cast with World.ray_cast (FCL broadphase candidates, exact ray-shape intersection).)doc")
      .def(py::init<const SensorParams&>(), py::arg("params") = SensorParams{})
      .def_property_readonly(
          "params",
          [](const RangeSensor& x) { return x.params(); })  // a copy: no unvalidated writes
      .def(
          "beam_angles", [](const RangeSensor& s) { return to_array(s.beam_angles()); },
          "Beam directions in the sensor frame (beams,) [rad].")
      .def("sensor_pose", &RangeSensor::sensor_pose, py::arg("pose"),
           "World pose of the sensor on a chair at `pose` [m, rad].")
      .def(
          "scan",
          [](RangeSensor& s, const World& w, const py::object& pose, const py::object& grid) {
            const Pose2 p = pose_from(pose, "pose");
            if (grid.is_none()) return s.scan(w, p);
            return s.scan(w, p, grid.cast<const OccupancyGrid&>());
          },
          py::arg("world"), py::arg("pose"), py::arg("grid") = py::none(),
          "Scan `world` from a chair at `pose`; with `grid`, also the cells the hits mark. "
          "Advances the noise generator.")
      .def(
          "laser_scan",
          [](RangeSensor& s, const World& w, const py::object& pose) {
            return s.laser_scan(w, pose_from(pose, "pose"));
          },
          py::arg("world"), py::arg("pose"),
          "Scan `world` from a chair at `pose` as a ROS lidar driver sends it: a LaserScan whose "
          "angles and ranges are float32 values (inf: no return). Advances the noise generator.")
      .def("reseed", &RangeSensor::reseed, py::arg("seed"), "Restart the noise generator.");

  // ------------------------------------------------------------------------------------------
  // Metrics
  py::classh<Metrics>(m, "Metrics", guarded(), "Figures of merit of a trajectory.")
      .def_readonly("path_length", &Metrics::path_length, "[m]")
      .def_readonly("duration", &Metrics::duration, "[s]")
      .def_readonly("w_min", &Metrics::w_min, "[rad/s]")
      .def_readonly("w_max", &Metrics::w_max, "[rad/s]")
      .def_readonly("w_std", &Metrics::w_std, "population standard deviation [rad/s]")
      .def_readonly("sum_abs_dw", &Metrics::sum_abs_dw, "sum of |w_{k+1} - w_k| [rad/s]")
      .def_readonly("linear_acc_rms", &Metrics::linear_acc_rms,
                    "RMS of the longitudinal acceleration a_t = dv/dt [m/s^2]")
      .def_readonly("linear_acc_max", &Metrics::linear_acc_max, "peak |dv/dt| [m/s^2]")
      .def_readonly("linear_jerk_rms", &Metrics::linear_jerk_rms,
                    "RMS of the tangential jerk j_t = d a_t/dt [m/s^3]")
      .def_readonly("linear_jerk_max", &Metrics::linear_jerk_max, "peak |j_t| [m/s^3]")
      .def_readonly("lateral_acc_rms", &Metrics::lateral_acc_rms,
                    "RMS of the lateral (normal) acceleration a_n = v w [m/s^2]")
      .def_readonly("lateral_acc_max", &Metrics::lateral_acc_max, "peak |v w| [m/s^2]")
      .def_readonly("lateral_jerk_rms", &Metrics::lateral_jerk_rms,
                    "RMS of the normal jerk j_n = d a_n/dt [m/s^3]")
      .def_readonly("lateral_jerk_max", &Metrics::lateral_jerk_max, "peak |j_n| [m/s^3]")
      .def_readonly("linear_jerk_sq_integral", &Metrics::linear_jerk_sq_integral,
                    "integral of j_t^2 dt [m^2/s^5]")
      .def_readonly("lateral_jerk_sq_integral", &Metrics::lateral_jerk_sq_integral,
                    "integral of j_n^2 dt [m^2/s^5]")
      .def_readonly("discomfort", &Metrics::discomfort,
                    "Gulati & Kuipers' discomfort: duration + w_t int j_t^2 dt + w_n int j_n^2 dt "
                    "[s]")
      .def_readonly("angular_acc_rms", &Metrics::angular_acc_rms, "[rad/s^2]")
      .def_readonly("angular_acc_max", &Metrics::angular_acc_max, "[rad/s^2]")
      .def_readonly("angular_jerk_rms", &Metrics::angular_jerk_rms, "[rad/s^3]")
      .def_readonly("angular_jerk_max", &Metrics::angular_jerk_max, "[rad/s^3]")
      .def_readonly("min_clearance", &Metrics::min_clearance, "[m]; inf when not recorded")
      .def_readonly("replans", &Metrics::replans)
      .def_readonly("compute_time_mean", &Metrics::compute_time_mean, "per control step [s]")
      .def_readonly("compute_time_max", &Metrics::compute_time_max, "[s]")
      .def("as_dict", &metrics_dict, "The figures as a dict.")
      .def("__repr__", [](const Metrics& mt) {
        return "Metrics(" + py::repr(metrics_dict(mt)).cast<std::string>() + ")";
      });

  m.def(
      "compute_metrics",
      [](const py::object& t, const py::object& x, const py::object& y, const py::object& theta,
         const py::object& v, const py::object& w, const py::object& clearance,
         const py::object& compute_time, int replans, double linear_jerk_weight,
         double lateral_jerk_weight) {
        Trajectory tr;
        tr.t = doubles_from(t, "t");
        tr.x = doubles_from(x, "x");
        tr.y = doubles_from(y, "y");
        tr.theta = doubles_from(theta, "theta");
        tr.v = doubles_from(v, "v");
        tr.w = doubles_from(w, "w");
        if (!clearance.is_none()) tr.clearance = doubles_from(clearance, "clearance");
        if (!compute_time.is_none()) tr.compute_time = doubles_from(compute_time, "compute_time");
        return compute_metrics(tr, replans, {linear_jerk_weight, lateral_jerk_weight});
      },
      py::arg("t"), py::arg("x"), py::arg("y"), py::arg("theta"), py::arg("v"), py::arg("w"),
      py::arg("clearance") = py::none(), py::arg("compute_time") = py::none(),
      py::arg("replans") = 0, py::kw_only(),
      py::arg("linear_jerk_weight") = DiscomfortWeights{}.linear_jerk_weight,
      py::arg("lateral_jerk_weight") = DiscomfortWeights{}.lateral_jerk_weight, R"doc(
Figures of a sampled trajectory: t [s], x, y [m], theta [rad], v [m/s], w [rad/s] (1-D, same
length), optional clearance [m] and compute_time [s] per sample (NaN entries skipped). Derivatives
are finite differences of the samples (acceleration between samples, jerk between those).
Comfort: lateral acceleration a_n = v w at every sample, normal jerk its first difference; the
discomfort score is duration + linear_jerk_weight * int j_t^2 dt + lateral_jerk_weight *
int j_n^2 dt [s] (Gulati & Kuipers), the weights in s^6/m^2 (keyword only; default 1 each:
one second of a 1 m/s^3 jerk costs one second of travel). A negative, NaN or infinite weight
raises ValueError naming it.)doc");

  // ------------------------------------------------------------------------------------------
  // Navigator
  py::classh<NavigatorParams> nav_params(m, "NavigatorParams", guarded(), R"doc(
Parameters of the closed loop. Configuration space: a cell is blocked when an obstacle overlaps it
or its centre lies within inflation_radius of one (exact distances); the automatic radius
(inflation_radius < 0) is half the chair's width, or its radius, plus inflation_margin.)doc");
  bind_fields(nav_params);
  nav_params.def("validate", &NavigatorParams::validate,
                 "Raise ValueError naming the first bad field.");

  // ------------------------------------------------------------------------------------------
  // The navigation stack fed by a chair's own data
  py::classh<NavStep>(m, "NavStep", guarded(), "What one control cycle decided.")
      .def_readonly("command", &NavStep::command, "send this until the next cycle")
      .def_property_readonly("status", [](const NavStep& s) { return to_string(s.status); })
      .def_property_readonly(
          "waypoint",
          [](const NavStep& s) { return py::make_tuple(s.waypoint.x(), s.waypoint.y()); },
          "way-point steered to (x, y) [m]")
      .def_readonly("waypoint_index", &NavStep::waypoint_index)
      .def_readonly("safety_stop", &NavStep::safety_stop)
      .def_readonly("tracked", &NavStep::tracked,
                    "the navigator tracked the refined path itself (a tight passage, a pivot)")
      .def_readonly("searching", &NavStep::searching,
                    "a footprint search runs in slices (search_budget); without a path to follow "
                    "the chair brakes to a stop")
      .def_property_readonly(
          "recovery", [](const NavStep& s) { return std::string(to_string(s.recovery)); },
          "'none', 'replan', 'pivot', 'reverse' or 'wait'")
      .def_readonly("local_time", &NavStep::local_time, "[s]")
      .def_readonly("global_time", &NavStep::global_time, "[s]")
      .def("__repr__", [](const NavStep& s) {
        std::ostringstream o;
        o << "NavStep(v=" << s.command.v << ", w=" << s.command.w << ", status='"
          << to_string(s.status) << "', recovery='" << to_string(s.recovery) << "')";
        return o.str();
      });

  py::classh<NavigatorCore>(m, "NavigatorCore", guarded(), R"doc(
The navigation stack a chair runs, fed by its own data: each control cycle, step(pose, stamp,
scan) takes the pose (odometry or localisation), its time stamp and a LaserScan, and returns the
command, the status and the way-point. It holds the perceived map, D* Lite and the way-points,
the local planner, the safety stop, the progress checker and the recoveries; cn.Navigator (the
simulation) drives the same stack.)doc")
      .def(py::init([](const World& known, const py::object& bounds, double resolution,
                       const Footprint& footprint, const py::object& start, const py::object& goal,
                       const std::string& planner, const py::object& planner_params,
                       const py::object& params, const std::optional<std::uint64_t>& seed) {
             if (!params.is_none() && !py::isinstance<NavigatorParams>(params)) {
               throw InvalidArgument("params must be a NavigatorParams, got " + short_repr(params));
             }
             const NavigatorParams np =
                 params.is_none() ? NavigatorParams{} : params.cast<NavigatorParams>();
             np.validate();
             auto lp = planner_from(planner, planner_params, footprint, np, seed);
             return std::make_unique<NavigatorCore>(known, bounds_from(bounds), resolution,
                                                    footprint, pose_from(start, "start"),
                                                    vec2_from(goal, "goal"), std::move(lp), np);
           }),
           py::arg("map"), py::arg("bounds"), py::arg("resolution"), py::arg("footprint"),
           py::arg("start"), py::arg("goal"), py::arg("planner") = "pso",
           py::arg("planner_params") = py::none(), py::arg("params") = py::none(),
           py::arg("seed") = py::none(),
           "map: a World of the prior map's obstacles (e.g. cn.world_from_grid(cn.load_map(...))); "
           "bounds ((xmin, xmax), (ymin, ymax)) [m] and resolution [m/cell] of the planning grid; "
           "start Pose2 or (x, y, theta); goal (x, y) [m]; planner, planner_params, params "
           "(NavigatorParams) and seed as for Navigator.")
      .def(
          "step",
          [](NavigatorCore& c, const py::object& pose, double stamp, const LaserScan& scan) {
            return c.step(pose_from(pose, "pose"), stamp, scan);
          },
          py::arg("pose"), py::arg("stamp"), py::arg("scan"),
          "One control cycle: the chair at `pose` at time `stamp` [s] (not going back), `scan` "
          "taken there. Returns the NavStep (its command is a stop once the run has ended).")
      .def(
          "stop",
          [](NavigatorCore& c, const std::string& status, const std::string& reason) {
            NavStatus s = NavStatus::Stuck;
            if (status == "collision")
              s = NavStatus::Collision;
            else if (status == "timeout")
              s = NavStatus::Timeout;
            else if (status != "stuck") {
              throw InvalidArgument("status must be 'collision', 'timeout' or 'stuck', got '" +
                                    status + "'");
            }
            c.stop(s, reason);
          },
          py::arg("status"), py::arg("reason"),
          "End the run from outside (the driver saw a collision, a timeout, ...).")
      .def_property_readonly("status", [](const NavigatorCore& c) { return to_string(c.status()); })
      .def_property_readonly("reason", &NavigatorCore::reason)
      .def_property_readonly(
          "goal", [](const NavigatorCore& c) { return py::make_tuple(c.goal().x(), c.goal().y()); })
      .def_property_readonly("params", [](const NavigatorCore& c) { return c.params(); })
      .def_property_readonly("inflation_radius", &NavigatorCore::inflation_radius, "[m]")
      .def_property_readonly("initial_plan",
                             [](const NavigatorCore& c) { return plan_dict(c.initial_plan()); })
      .def_property_readonly("replans",
                             [](const NavigatorCore& c) {
                               py::list out;
                               for (const auto& r : c.replans()) out.append(plan_dict(r));
                               return out;
                             })
      .def_property_readonly(
          "replan_count", [](const NavigatorCore& c) { return c.replans().size(); },
          "len(replans), without building the plans' dicts (a driver can ask every step)")
      .def_property_readonly("path", [](const NavigatorCore& c) { return cells_array(c.path()); })
      .def_property_readonly(
          "waypoints", [](const NavigatorCore& c) { return points_array(c.waypoints()); }, "[m]")
      .def_property_readonly("waypoint_index", &NavigatorCore::waypoint_index)
      .def_property_readonly("sensed_cells",
                             [](const NavigatorCore& c) { return cells_array(c.sensed_cells()); })
      .def_property_readonly("perceived_world",
                             [](const NavigatorCore& c) { return World(c.perceived_world()); })
      .def_property_readonly("prior_grid", &NavigatorCore::prior_grid,
                             py::return_value_policy::copy)
      .def_property_readonly("cspace_grid", &NavigatorCore::cspace_grid,
                             py::return_value_policy::copy)
      .def_property_readonly("recoveries", &NavigatorCore::recoveries)
      .def_property_readonly("reversals", &NavigatorCore::reversals)
      .def_property_readonly("reversed_distance", &NavigatorCore::reversed_distance, "[m]")
      .def_property_readonly(
          "refined_path", [](const NavigatorCore& c) { return poses_array(c.refined_path()); },
          "the footprint-aware path being followed, (N, 3) axle poses [m, rad]; empty: none")
      .def_property_readonly("refinements", &NavigatorCore::refinements,
                             "footprint searches run so far")
      .def_property_readonly("impassable_cells", &NavigatorCore::impassable_cells,
                             "cells the footprint search blocked for D* Lite")
      .def_property_readonly("refinement_reason", &NavigatorCore::refinement_reason,
                             "why the last footprint search found nothing ('' when it did)");

  py::classh<PyNavigator>(m, "Navigator", guarded(), R"doc(
The closed loop of the paper's Fig. 1: prior map (known obstacles) -> c-space grid -> D* Lite ->
way-points -> local planner -> unicycle step -> sensor scan of the true world -> D* Lite update
and re-plan when the path is blocked. The local planner and D* Lite see only the perceived world
(known obstacles + boxes on the cells the sensor hit); the collision check uses the true world.

run() and step() work without the GIL; meanwhile any other call on the same navigator raises
RuntimeError (other navigators run in parallel).)doc")
      .def(py::init([](const World& world, const py::object& bounds, double resolution,
                       const Footprint& footprint, const py::object& start, const py::object& goal,
                       const std::string& planner, const py::object& planner_params,
                       const py::object& sensor, const py::object& params,
                       const std::optional<std::uint64_t>& seed) {
             if (!params.is_none() && !py::isinstance<NavigatorParams>(params)) {
               throw InvalidArgument("params must be a NavigatorParams, got " + short_repr(params));
             }
             if (!sensor.is_none() && !py::isinstance<SensorParams>(sensor)) {
               throw InvalidArgument("sensor must be a SensorParams, got " + short_repr(sensor));
             }
             const NavigatorParams np =
                 params.is_none() ? NavigatorParams{} : params.cast<NavigatorParams>();
             np.validate();
             SensorParams sp = sensor.is_none() ? SensorParams{} : sensor.cast<SensorParams>();
             if (seed) sp.seed = *seed;
             auto lp = planner_from(planner, planner_params, footprint, np, seed);
             return std::make_unique<PyNavigator>(world, bounds_from(bounds), resolution, footprint,
                                                  pose_from(start, "start"),
                                                  vec2_from(goal, "goal"), std::move(lp), sp, np);
           }),
           py::arg("world"), py::arg("bounds"), py::arg("resolution"), py::arg("footprint"),
           py::arg("start"), py::arg("goal"), py::arg("planner") = "pso",
           py::arg("planner_params") = py::none(), py::arg("sensor") = py::none(),
           py::arg("params") = py::none(), py::arg("seed") = py::none(), R"doc(
world: the true World (known + unknown obstacles; copied); bounds ((xmin, xmax), (ymin, ymax)) [m]
and resolution [m/cell] of the planning grid; footprint: the chair; start: Pose2 or (x, y, theta);
goal (x, y) [m]; planner "pso" | "potential-field" | "dwa" | "pure-pursuit" with its params
object (PsoParams, PotentialFieldParams, DwaParams, PurePursuitParams; None: its defaults with the navigator's dt and velocity limits,
acceleration limits no looser than the navigator's; otherwise its dt must equal the navigator's
and its limits must not exceed them); sensor: SensorParams; params: NavigatorParams; seed
(optional) replaces the planner's and the sensor's seeds. Raises ValueError for a start or goal
outside the bounds or inside an obstacle.)doc")
      .def(
          "step",
          [](PyNavigator& n) {
            const Running running(n);
            py::gil_scoped_release release;
            return to_string(n.step());
          },
          "One control period; returns the status: \"running\", \"reached\", \"collision\", "
          "\"no_path\" or \"timeout\".")
      .def(
          "run",
          [](PyNavigator& n) {
            const Running running(n);
            // In slices of steps, so that Ctrl-C (a pending signal) ends the call within a
            // fraction of a second; the navigator stays usable and can run on.
            constexpr int kSlice = 200;
            while (n.status() == NavStatus::Running) {
              {
                py::gil_scoped_release release;
                for (int k = 0; k < kSlice && n.status() == NavStatus::Running; ++k) n.step();
              }
              if (PyErr_CheckSignals() != 0) throw py::error_already_set();
            }
            return to_string(n.status());
          },
          "Step until the run ends (at the latest after max_time); returns the status. Releases "
          "the GIL; KeyboardInterrupt (Ctrl-C) stops it between steps, the navigator usable.")
      .def_property_readonly("status",
                             when_idle([](const Navigator& n) { return to_string(n.status()); }))
      .def_property_readonly("reason", when_idle([](const Navigator& n) { return n.reason(); }),
                             "why the run ended, a short sentence ('' when reached or running)")
      .def_property_readonly("recoveries", idle_getter(&Navigator::recoveries),
                             "recovery behaviours started")
      .def_property_readonly("reversals", idle_getter(&Navigator::reversals),
                             "reverse recoveries that moved")
      .def_property_readonly("reversed_distance", idle_getter(&Navigator::reversed_distance),
                             "how far the reverse recoveries backed up [m]")
      .def_property_readonly(
          "refined_path",
          when_idle([](const Navigator& n) { return poses_array(n.core().refined_path()); }),
          "the footprint-aware path being followed, (N, 3) axle poses [m, rad]; empty: none")
      .def_property_readonly("refinements",
                             when_idle([](const Navigator& n) { return n.core().refinements(); }),
                             "footprint searches run so far")
      .def_property_readonly("impassable_cells", when_idle([](const Navigator& n) {
                               return n.core().impassable_cells();
                             }),
                             "cells the footprint search blocked for D* Lite")
      .def_property_readonly("refinement_reason", when_idle([](const Navigator& n) {
                               return n.core().refinement_reason();
                             }),
                             "why the last footprint search found nothing ('' when it did)")
      .def_property_readonly("time", idle_getter(&Navigator::time), "[s]")
      .def_property_readonly("pose", idle_getter(&Navigator::pose), "current pose [m, rad]")
      .def_property_readonly("goal", when_idle([](const Navigator& n) {
                               return py::make_tuple(n.goal().x(), n.goal().y());
                             }),
                             "[m]")
      .def_property_readonly("footprint", idle_getter(&Navigator::footprint))
      .def_property_readonly("params", when_idle([](const Navigator& x) {
                               return x.params();
                             }))  // a copy: no unvalidated writes
      .def_property_readonly("inflation_radius", idle_getter(&Navigator::inflation_radius),
                             "c-space inflation in use [m]")
      .def_property_readonly("planner",
                             when_idle([](const Navigator& n) { return n.planner().name(); }),
                             "the local planner's name")
      .def("samples", when_idle([](const Navigator& n) { return samples_dict(n.samples()); }),
           R"doc(
The records as numpy arrays, one entry per control step plus the final state: t [s], x, y [m],
theta [rad], v [m/s], w [rad/s] (the command applied from t on), waypoint_x, waypoint_y [m],
waypoint_index, clearance to the true world [m], local_compute_time, global_compute_time and their
sum compute_time [s] (NaN for the final state), safety_stop (bool: the command was replaced by the
safety stop), tracked (bool: the navigator tracked the refined path itself, through a tight passage
or a pivot, instead of asking the local planner).)doc")
      .def_property_readonly(
          "initial_plan", when_idle([](const Navigator& n) { return plan_dict(n.initial_plan()); }),
          "The plan on the prior map: dict t, path (K, 2) cells, waypoints (M, 2) [m], "
          "cost [cells], expanded, compute_time [s], new_cells.")
      .def_property_readonly("replans", when_idle([](const Navigator& n) {
                               py::list out;
                               for (const auto& r : n.replans()) out.append(plan_dict(r));
                               return out;
                             }),
                             "Every re-plan, as dicts like initial_plan.")
      .def_property_readonly("path",
                             when_idle([](const Navigator& n) { return cells_array(n.path()); }),
                             "current cell path (K, 2)")
      .def_property_readonly(
          "waypoints", when_idle([](const Navigator& n) { return points_array(n.waypoints()); }),
          "current way-points (M, 2) [m]")
      .def_property_readonly("waypoint_index", idle_getter(&Navigator::waypoint_index))
      .def_property_readonly("sensed_cells", when_idle([](const Navigator& n) {
                               return cells_array(n.sensed_cells());
                             }),
                             "cells the sensor found blocked that the map did not have (N, 2)")
      .def_property_readonly("perceived_world", when_idle([](const Navigator& n) {
                               return World(n.perceived_world());
                             }),
                             "known obstacles + sensed boxes (a copy)")
      .def_property_readonly("prior_grid", idle_getter(&Navigator::prior_grid),
                             py::return_value_policy::copy, "the rasterised prior map (a copy)")
      .def_property_readonly("cspace_grid", idle_getter(&Navigator::cspace_grid),
                             py::return_value_policy::copy, "the perceived c-space grid (a copy)")
      .def_property_readonly("last_scan", idle_getter(&Navigator::last_scan),
                             py::return_value_policy::copy)
      .def("metrics", idle_getter(&Navigator::metrics),
           "The run's figures (compute_metrics), re-plans included.");
}

}  // namespace chairnav_py
