// Bindings for the generic PSO optimiser and the local planners (PSO, potential field, DWA,
// Regulated Pure Pursuit).
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "chairnav/dwa_planner.hpp"
#include "chairnav/errors.hpp"
#include "chairnav/local_planner.hpp"
#include "chairnav/potential_field_planner.hpp"
#include "chairnav/pso.hpp"
#include "chairnav/pso_planner.hpp"
#include "chairnav/pure_pursuit_planner.hpp"

namespace py = pybind11;
using namespace chairnav;

namespace chairnav_py {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Enum-valued parameters are strings in Python: they survive YAML files and dict round trips.
PsoVariant variant_from(const std::string& s) {
  if (s == "paper") return PsoVariant::Paper;
  if (s == "inertia") return PsoVariant::Inertia;
  if (s == "constriction") return PsoVariant::Constriction;
  throw InvalidArgument("variant must be 'paper', 'inertia' or 'constriction', got '" + s + "'");
}

Integration integration_from(const py::object& obj) {
  if (py::isinstance<Integration>(obj)) return obj.cast<Integration>();
  const std::string s = py::str(obj).cast<std::string>();
  if (s == "euler") return Integration::Euler;
  if (s == "exact-arc") return Integration::ExactArc;
  throw InvalidArgument("integration must be 'euler' or 'exact-arc', got '" + s + "'");
}
const char* integration_name(Integration i) {
  return i == Integration::Euler ? "euler" : "exact-arc";
}

ClearanceBackend backend_from(const std::string& s) {
  if (s == "analytic") return ClearanceBackend::Analytic;
  if (s == "fcl") return ClearanceBackend::Fcl;
  throw InvalidArgument("clearance_backend must be 'analytic' or 'fcl', got '" + s + "'");
}

// UnicycleLimits as keyword arguments, so params' to_dict() holds plain Python values.
py::dict limits_dict(const UnicycleLimits& l) {
  py::dict d;
  d["max_linear_velocity"] = l.max_linear_velocity;
  d["max_angular_velocity"] = l.max_angular_velocity;
  d["max_linear_acceleration"] = l.max_linear_acceleration;
  d["max_angular_acceleration"] = l.max_angular_acceleration;
  return d;
}

// "Name(a=1, b=2)" from the object's own attributes.
std::string fields_repr(const py::object& self, const char* name,
                        const std::vector<const char*>& fields) {
  std::ostringstream s;
  s << name << "(";
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) s << ", ";
    const py::object value = self.attr(fields[i]);
    s << fields[i] << "=" << py::repr(value).cast<std::string>();
  }
  s << ")";
  return s.str();
}

// The fields as plain Python values (limits as a dict of its four fields).
py::dict fields_dict(const py::object& self, const std::vector<const char*>& fields) {
  py::dict d;
  for (const char* f : fields) {
    const py::object value = self.attr(f);
    d[f] = py::isinstance<UnicycleLimits>(value)
               ? py::object(limits_dict(value.cast<UnicycleLimits>()))
               : value;
  }
  return d;
}

const std::vector<const char*> kPsoOptionFields = {
    "particles",       "iterations",          "variant",
    "inertia",         "cognitive",           "social",
    "max_velocity_fraction", "early_stop_patience", "early_stop_tolerance",
    "seed"};

const std::vector<const char*> kPsoParamFields = {
    "dt",           "limits",          "particles",     "iterations",
    "variant",      "inertia",         "cognitive",     "social",
    "max_velocity_fraction", "early_stop_patience", "early_stop_tolerance", "seed",
    "alpha1",       "alpha2",          "alpha3",        "horizon_steps",
    "integration",  "check_arc",       "influence_distance", "safety_margin",
    "bearing_weight", "warm_start",    "brake_candidate", "comfort_max_dv",
    "comfort_max_dw", "clearance_backend"};

const std::vector<const char*> kPfParamFields = {
    "dt",           "limits",           "speed",          "attraction_gain",
    "repulsion_gain", "influence_distance", "heading_gain", "slow_down_radius",
    "clearance_backend"};

const std::vector<const char*> kDwaParamFields = {
    "dt",            "limits",          "horizon",          "v_samples",
    "w_samples",     "heading_weight",  "clearance_weight", "velocity_weight",
    "clearance_cap", "braking_deceleration", "safety_margin", "clearance_backend"};

const std::vector<const char*> kRppParamFields = {
    "dt",
    "limits",
    "desired_linear_vel",
    "lookahead_dist",
    "use_velocity_scaled_lookahead_dist",
    "min_lookahead_dist",
    "max_lookahead_dist",
    "lookahead_time",
    "use_regulated_linear_velocity_scaling",
    "regulated_linear_scaling_min_radius",
    "regulated_linear_scaling_min_speed",
    "use_cost_regulated_linear_velocity_scaling",
    "cost_scaling_dist",
    "cost_scaling_gain",
    "min_approach_linear_velocity",
    "approach_velocity_scaling_dist",
    "use_rotate_to_heading",
    "rotate_to_heading_min_angle",
    "rotate_to_heading_angular_vel",
    "use_collision_detection",
    "max_allowed_time_to_collision",
    "safety_margin",
    "clearance_backend"};

// Pickling and copying through the keyword constructor.
template <class T>
void add_state(py::class_<T>& cls, const std::vector<const char*>& fields) {
  cls.def(py::pickle(
      [fields](const py::object& self) { return fields_dict(self, fields); },
      [](const py::dict& state) {
        py::dict kwargs;
        for (auto item : state) {
          const std::string key = py::str(item.first);
          if (key == "limits" && py::isinstance<py::dict>(item.second)) {
            UnicycleLimits l;
            const auto d = py::reinterpret_borrow<py::dict>(item.second);
            l.max_linear_velocity = d["max_linear_velocity"].cast<double>();
            l.max_angular_velocity = d["max_angular_velocity"].cast<double>();
            l.max_linear_acceleration = d["max_linear_acceleration"].cast<double>();
            l.max_angular_acceleration = d["max_angular_acceleration"].cast<double>();
            kwargs[item.first] = py::cast(l);
          } else {
            kwargs[item.first] = item.second;
          }
        }
        return py::type::of<T>()(**kwargs).template cast<T>();
      }));
  cls.def("__copy__", [](const T& self) { return T(self); });
  cls.def("__deepcopy__", [](const T& self, const py::dict&) { return T(self); }, py::arg("memo"));
  cls.def("to_dict", [fields](const py::object& self) { return fields_dict(self, fields); },
          "The fields as a dict (keyword arguments of the constructor; limits as a dict).");
}

// One step with the GIL held. A step takes a few milliseconds, and without the GIL another
// Python thread could change the World it reads (add_box) or call this planner at the same time:
// a crash, not a wrong answer. (The Navigator, which owns its world and planner, runs without it.)
Command compute_step(const py::object& self, const Pose2& pose, const py::object& waypoint,
                     const py::object& world_obj, const Command& last_command) {
  LocalPlanner& planner = self.cast<LocalPlanner&>();
  const World& world = world_obj.cast<const World&>();
  const Vec2 wp = vec2_from(waypoint, "waypoint");
  // The planner keeps a pointer to the world until the next step (evaluate(), the FCL backend):
  // hold the last world alive, replacing (not accumulating, as keep_alive would) the previous one.
  self.attr("_world") = world_obj;
  return planner.compute({pose, last_command}, wp, world);
}

}  // namespace

void bind_local(py::module_& m) {
  // ------------------------------------------------------------------------------------------
  // Generic optimiser
  const PsoOptions od{};
  py::class_<PsoOptions> opts(m, "PsoOptions",
                              "Settings of the generic box-bounded particle swarm optimiser.");
  opts.def(py::init([](int particles, int iterations, const std::string& variant, double inertia,
                       double cognitive, double social, double max_velocity_fraction,
                       int early_stop_patience, double early_stop_tolerance, std::uint64_t seed) {
             PsoOptions o;
             o.particles = particles;
             o.iterations = iterations;
             o.variant = variant_from(variant);
             o.inertia = inertia;
             o.cognitive = cognitive;
             o.social = social;
             o.max_velocity_fraction = max_velocity_fraction;
             o.early_stop_patience = early_stop_patience;
             o.early_stop_tolerance = early_stop_tolerance;
             o.seed = seed;
             o.validate();
             return o;
           }),
           py::arg("particles") = od.particles, py::arg("iterations") = od.iterations,
           py::arg("variant") = to_string(od.variant), py::arg("inertia") = od.inertia,
           py::arg("cognitive") = od.cognitive, py::arg("social") = od.social,
           py::arg("max_velocity_fraction") = od.max_velocity_fraction,
           py::arg("early_stop_patience") = od.early_stop_patience,
           py::arg("early_stop_tolerance") = od.early_stop_tolerance, py::arg("seed") = od.seed,
           "particles N; iterations (swarm evaluations); variant 'paper' (Eq. (4), no inertia), "
           "'inertia' or 'constriction' (Clerc & Kennedy 2002); coefficients c1 (cognitive), c2 "
           "(social), w (inertia); velocity clamp as a fraction of the box (inf = off); early stop "
           "after `early_stop_patience` non-improving iterations (0 = off); seed.")
      .def_readwrite("particles", &PsoOptions::particles)
      .def_readwrite("iterations", &PsoOptions::iterations)
      .def_property(
          "variant", [](const PsoOptions& o) { return std::string(to_string(o.variant)); },
          [](PsoOptions& o, const std::string& s) { o.variant = variant_from(s); },
          "'paper' | 'inertia' | 'constriction'")
      .def_readwrite("inertia", &PsoOptions::inertia)
      .def_readwrite("cognitive", &PsoOptions::cognitive)
      .def_readwrite("social", &PsoOptions::social)
      .def_readwrite("max_velocity_fraction", &PsoOptions::max_velocity_fraction)
      .def_readwrite("early_stop_patience", &PsoOptions::early_stop_patience)
      .def_readwrite("early_stop_tolerance", &PsoOptions::early_stop_tolerance)
      .def_readwrite("seed", &PsoOptions::seed)
      .def_static("paper", &PsoOptions::paper, "The paper's Eq. (4): no inertia, c1 = c2 = 1.")
      .def_static("inertia_weight", &PsoOptions::inertia_weight, "w = 0.7298, c1 = c2 = 1.49618.")
      .def_static("constriction", &PsoOptions::constriction, "Constriction, phi = 4.1 (default).")
      .def("validate", &PsoOptions::validate, "Raise ValueError naming the first bad field.")
      .def("__repr__", [](const py::object& self) {
        return fields_repr(self, "PsoOptions", kPsoOptionFields);
      });
  add_state(opts, kPsoOptionFields);

  py::class_<PsoResult>(m, "PsoResult", "Summary of one optimisation run.")
      .def_readonly("fitness", &PsoResult::fitness, "best objective value")
      .def_readonly("iterations", &PsoResult::iterations, "swarm evaluations run")
      .def_readonly("evaluations", &PsoResult::evaluations, "objective calls")
      .def_readonly("converged", &PsoResult::converged, "the early stop ended the run")
      .def("__repr__", [](const PsoResult& r) {
        std::ostringstream s;
        s << "PsoResult(fitness=" << r.fitness << ", iterations=" << r.iterations
          << ", evaluations=" << r.evaluations << ", converged=" << (r.converged ? "True" : "False")
          << ")";
        return s.str();
      });

  py::class_<ParticleSwarm>(m, "ParticleSwarm",
                            "Box-bounded particle swarm minimiser (the paper's Section 3, Steps "
                            "1-4). Each minimize() continues the seeded random stream.")
      .def(py::init<int, const PsoOptions&>(), py::arg("dimension"),
           py::arg("options") = PsoOptions{})
      .def_property_readonly("dimension", &ParticleSwarm::dimension)
      .def_property_readonly("options", &ParticleSwarm::options)
      .def(
          "minimize",
          [](ParticleSwarm& s, const py::function& f, const Eigen::VectorXd& lower,
             const Eigen::VectorXd& upper, const py::object& guesses) {
            Eigen::MatrixXd g;
            if (!guesses.is_none()) {
              g = guesses.cast<Eigen::MatrixXd>();
              if (g.cols() != s.dimension() && g.rows() == s.dimension() && g.cols() == 1) {
                g.transposeInPlace();  // a single guess given as a flat vector
              }
            }
            const int dim = s.dimension();
            auto objective = [&](const double* x) {
              py::array_t<double> arr(dim);
              std::copy(x, x + dim, arr.mutable_data());
              return f(arr).cast<double>();
            };
            Eigen::VectorXd best = s.minimize(objective, lower, upper, g);
            return py::make_tuple(best, s.result());
          },
          py::arg("objective"), py::arg("lower"), py::arg("upper"), py::arg("guesses") = py::none(),
          "Minimise objective(x: ndarray) -> float over the box [lower, upper]. `guesses`: "
          "(k, dimension) start positions for the first k particles. Returns (best x, PsoResult).")
      .def_property_readonly("result", &ParticleSwarm::result, "Summary of the last run.")
      .def("reseed", &ParticleSwarm::reseed, py::arg("seed"), "Restart the random stream.")
      .def_static("constriction_factor", &ParticleSwarm::constriction_factor, py::arg("phi"),
                  "Clerc & Kennedy's chi for phi = c1 + c2 > 4.");

  // ------------------------------------------------------------------------------------------
  // Shared pieces
  py::class_<PlannerDiagnostics>(m, "PlannerDiagnostics", "Diagnostics of the last compute().")
      .def_readonly("fitness", &PlannerDiagnostics::fitness,
                    "PSO: Eq. (10) of the chosen command (lower is better); DWA: its score "
                    "(higher is better); potential field: |F|")
      .def_readonly("distance_term", &PlannerDiagnostics::distance_term, "PSO: alpha1 d_f")
      .def_readonly("heading_term", &PlannerDiagnostics::heading_term,
                    "PSO: alpha2 |dtheta_f|; DWA: weighted heading score")
      .def_readonly("clearance_term", &PlannerDiagnostics::clearance_term,
                    "PSO: alpha3 / rho (saturated form with a finite influence distance); DWA: "
                    "weighted dist score")
      .def_readonly("bearing_term", &PlannerDiagnostics::bearing_term,
                    "PSO option: bearing_weight |bearing error|")
      .def_readonly("velocity_term", &PlannerDiagnostics::velocity_term, "DWA: weighted velocity")
      .def_readonly("clearance", &PlannerDiagnostics::clearance,
                    "predicted clearance of the chosen command [m] (inf: nothing within range)")
      .def_readonly("iterations", &PlannerDiagnostics::iterations)
      .def_readonly("evaluations", &PlannerDiagnostics::evaluations)
      .def_readonly("gathered", &PlannerDiagnostics::gathered, "obstacles gathered near the chair")
      .def_readonly("feasible", &PlannerDiagnostics::feasible,
                    "False when every candidate collided (the command is then a braking one)")
      .def("__repr__", [](const PlannerDiagnostics& d) {
        std::ostringstream s;
        s << "PlannerDiagnostics(fitness=" << d.fitness << ", distance_term=" << d.distance_term
          << ", heading_term=" << d.heading_term << ", clearance_term=" << d.clearance_term
          << ", bearing_term=" << d.bearing_term << ", clearance=" << d.clearance
          << ", iterations=" << d.iterations << ", evaluations=" << d.evaluations
          << ", feasible=" << (d.feasible ? "True" : "False") << ")";
        return s.str();
      });

  py::class_<CommandWindow>(m, "CommandWindow",
                            "Commands allowed at one step: velocity limits within the acceleration "
                            "(and comfort) window around the last command.")
      .def_readonly("v_min", &CommandWindow::v_min, "[m/s]")
      .def_readonly("v_max", &CommandWindow::v_max, "[m/s]")
      .def_readonly("w_min", &CommandWindow::w_min, "[rad/s]")
      .def_readonly("w_max", &CommandWindow::w_max, "[rad/s]")
      .def_static("around", &CommandWindow::around, py::arg("limits"), py::arg("last"),
                  py::arg("dt"), py::arg("max_dv") = kInf, py::arg("max_dw") = kInf,
                  "The window for `limits` around the last command over dt [s], narrowed by "
                  "comfort limits max_dv [m/s], max_dw [rad/s] per step.")
      .def("contains", &CommandWindow::contains, py::arg("command"), py::arg("tolerance") = 1e-12)
      .def("clamp", &CommandWindow::clamp, py::arg("command"))
      .def("__repr__", [](const CommandWindow& w) {
        std::ostringstream s;
        s << "CommandWindow(v=[" << w.v_min << ", " << w.v_max << "], w=[" << w.w_min << ", "
          << w.w_max << "])";
        return s.str();
      });

  py::class_<ArcCheck>(m, "ArcCheck", "Result of a continuous collision check along an arc.")
      .def_readonly("collision", &ArcCheck::collision)
      .def_readonly("time", &ArcCheck::time, "first contact [s] (the duration when free)")
      .def_readonly("queries", &ArcCheck::queries)
      .def_readonly("min_clearance", &ArcCheck::min_clearance, "[m]");

  py::class_<LocalClearance>(m, "LocalClearance", py::dynamic_attr(),
                             "Clearance of a footprint against the obstacles gathered near the "
                             "chair, as the planners compute it (closed form or FCL).")
      .def(py::init([](const Footprint& fp, const std::string& backend) {
             return LocalClearance(fp, backend_from(backend));
           }),
           py::arg("footprint"), py::arg("clearance_backend") = "fcl")
      .def(
          "gather",
          [](const py::object& self, const py::object& world, double radius,
             const py::object& center) {
            const Vec2 c = vec2_from(center, "center");
            self.cast<LocalClearance&>().gather(world.cast<const World&>(),
                                                detail::square_region(c, radius), c);
            self.attr("_world") = world;  // the queries read the world's obstacles
          },
          py::arg("world"), py::arg("radius"), py::arg("center"),
          "Gather the obstacles whose bounding box overlaps the square of half-width `radius` [m] "
          "(inf: all) around `center` (x, y) [m].")
      .def_property_readonly("gathered", &LocalClearance::gathered)
      .def("clearance", &LocalClearance::clearance, py::arg("pose"), py::arg("cap") = kInf,
           "Distance [m] from the footprint at `pose` to the nearest gathered obstacle (<= 0 on "
           "contact; inf when none is nearer than `cap`).")
      .def("check_arc", &LocalClearance::check_arc, py::arg("start"), py::arg("v"), py::arg("w"),
           py::arg("duration"), py::arg("margin") = 0.0,
           py::arg("start_clearance") = std::numeric_limits<double>::quiet_NaN(),
           py::arg("free_after") = kInf, py::arg("max_queries") = 64, py::arg("track_cap") = 0.0,
           py::arg("first_contact") = true,
           py::arg("probe_first") = std::numeric_limits<double>::quiet_NaN(),
           py::arg("slack") = 0.0,
           "Continuous collision check along the arc of constant (v [m/s], w [rad/s]) for "
           "`duration` [s], with clearance `margin` [m] (conservative advancement; `slack` [m]: "
           "allowed dip below the margin between checked poses).")
      .def("sweep_rate", &LocalClearance::sweep_rate, py::arg("v"), py::arg("w"),
           "Fastest speed of any footprint point for the command (v, w) [m/s].");

  py::class_<LocalPlanner>(m, "LocalPlanner", py::dynamic_attr(),
                           "A local motion planner (PSO, potential field, DWA, pure pursuit).")
      .def(
          "compute",
          [](const py::object& self, const Pose2& pose, const py::object& waypoint,
             const py::object& world, const Command& last_command) {
            return compute_step(self, pose, waypoint, world, last_command);
          },
          py::arg("pose"), py::arg("waypoint"), py::arg("world"),
          py::arg("last_command") = Command{},
          "The command (v [m/s] >= 0, w [rad/s]) for the next control period, from `pose` toward "
          "`waypoint` (x, y) [m] among the (perceived) obstacles of `world`. `last_command`: the "
          "command applied during the previous period (acceleration limits, warm start).")
      .def_property_readonly("diagnostics", &LocalPlanner::diagnostics,
                             "Diagnostics of the last compute().")
      .def("reset", &LocalPlanner::reset, "Forget warm-start state; restart the random stream.")
      .def_property_readonly("name", &LocalPlanner::name,
                             "'pso', 'potential-field', 'dwa' or 'pure-pursuit'");

  // ------------------------------------------------------------------------------------------
  // PSO planner
  const PsoParams pd{};
  py::class_<PsoParams> pso_params(
      m, "PsoParams",
      "Parameters of PsoPlanner. The defaults are the improved planner; PsoParams.paper() is the "
      "paper's planner exactly (Eq. (4) without inertia, one Euler period, Eq. (10)).");
  pso_params
      .def(py::init([](double dt, const UnicycleLimits& limits, int particles, int iterations,
                       const std::string& variant, double inertia, double cognitive, double social,
                       double max_velocity_fraction, int early_stop_patience,
                       double early_stop_tolerance, std::uint64_t seed, double alpha1,
                       double alpha2, double alpha3, int horizon_steps,
                       const py::object& integration, bool check_arc, double influence_distance,
                       double safety_margin, double bearing_weight, bool warm_start,
                       bool brake_candidate, double comfort_max_dv, double comfort_max_dw,
                       const std::string& clearance_backend) {
             PsoParams p;
             p.dt = dt;
             p.limits = limits;
             p.particles = particles;
             p.iterations = iterations;
             p.variant = variant_from(variant);
             p.inertia = inertia;
             p.cognitive = cognitive;
             p.social = social;
             p.max_velocity_fraction = max_velocity_fraction;
             p.early_stop_patience = early_stop_patience;
             p.early_stop_tolerance = early_stop_tolerance;
             p.seed = seed;
             p.alpha1 = alpha1;
             p.alpha2 = alpha2;
             p.alpha3 = alpha3;
             p.horizon_steps = horizon_steps;
             p.integration = integration_from(integration);
             p.check_arc = check_arc;
             p.influence_distance = influence_distance;
             p.safety_margin = safety_margin;
             p.bearing_weight = bearing_weight;
             p.warm_start = warm_start;
             p.brake_candidate = brake_candidate;
             p.comfort_max_dv = comfort_max_dv;
             p.comfort_max_dw = comfort_max_dw;
             p.clearance_backend = backend_from(clearance_backend);
             p.validate();
             return p;
           }),
           py::arg("dt") = pd.dt, py::arg("limits") = pd.limits,
           py::arg("particles") = pd.particles, py::arg("iterations") = pd.iterations,
           py::arg("variant") = to_string(pd.variant), py::arg("inertia") = pd.inertia,
           py::arg("cognitive") = pd.cognitive, py::arg("social") = pd.social,
           py::arg("max_velocity_fraction") = pd.max_velocity_fraction,
           py::arg("early_stop_patience") = pd.early_stop_patience,
           py::arg("early_stop_tolerance") = pd.early_stop_tolerance, py::arg("seed") = pd.seed,
           py::arg("alpha1") = pd.alpha1, py::arg("alpha2") = pd.alpha2,
           py::arg("alpha3") = pd.alpha3, py::arg("horizon_steps") = pd.horizon_steps,
           py::arg("integration") = integration_name(pd.integration),
           py::arg("check_arc") = pd.check_arc,
           py::arg("influence_distance") = pd.influence_distance,
           py::arg("safety_margin") = pd.safety_margin,
           py::arg("bearing_weight") = pd.bearing_weight, py::arg("warm_start") = pd.warm_start,
           py::arg("brake_candidate") = pd.brake_candidate,
           py::arg("comfort_max_dv") = pd.comfort_max_dv,
           py::arg("comfort_max_dw") = pd.comfort_max_dw,
           py::arg("clearance_backend") = to_string(pd.clearance_backend),
           "Keyword arguments, units: dt [s]; limits (UnicycleLimits); swarm: particles, "
           "iterations, variant ('paper' | 'inertia' | 'constriction'), inertia, cognitive (c1), "
           "social (c2), max_velocity_fraction, early_stop_patience, early_stop_tolerance, seed; "
           "Eq. (10) weights alpha1 [1/m^2], alpha2 [1/rad], alpha3 [m]; options beyond the paper: "
           "horizon_steps [periods], integration ('euler' | 'exact-arc'), check_arc, "
           "influence_distance [m] (inf: unsaturated alpha3/rho), safety_margin [m], "
           "bearing_weight [1/rad], warm_start, brake_candidate, comfort_max_dv [m/s per step], "
           "comfort_max_dw [rad/s per step], clearance_backend ('analytic' | 'fcl').")
      .def_readwrite("dt", &PsoParams::dt, "control period dT of Eq. (8) [s]")
      .def_readwrite("limits", &PsoParams::limits, "velocity and acceleration limits")
      .def_readwrite("particles", &PsoParams::particles, "N (the paper's 100)")
      .def_readwrite("iterations", &PsoParams::iterations, "swarm evaluations per control step")
      .def_property(
          "variant", [](const PsoParams& p) { return std::string(to_string(p.variant)); },
          [](PsoParams& p, const std::string& s) { p.variant = variant_from(s); },
          "'paper' | 'inertia' | 'constriction'")
      .def_readwrite("inertia", &PsoParams::inertia)
      .def_readwrite("cognitive", &PsoParams::cognitive, "c1 of Eq. (4)")
      .def_readwrite("social", &PsoParams::social, "c2 of Eq. (4)")
      .def_readwrite("max_velocity_fraction", &PsoParams::max_velocity_fraction)
      .def_readwrite("early_stop_patience", &PsoParams::early_stop_patience)
      .def_readwrite("early_stop_tolerance", &PsoParams::early_stop_tolerance)
      .def_readwrite("seed", &PsoParams::seed)
      .def_readwrite("alpha1", &PsoParams::alpha1, "weight of d_f [1/m^2]")
      .def_readwrite("alpha2", &PsoParams::alpha2, "weight of |dtheta_f| [1/rad]")
      .def_readwrite("alpha3", &PsoParams::alpha3, "weight of 1/rho [m]")
      .def_readwrite("horizon_steps", &PsoParams::horizon_steps, "prediction horizon [periods]")
      .def_property(
          "integration",
          [](const PsoParams& p) { return std::string(integration_name(p.integration)); },
          [](PsoParams& p, const py::object& v) { p.integration = integration_from(v); },
          "'euler' (Eq. (8)) | 'exact-arc'")
      .def_readwrite("check_arc", &PsoParams::check_arc)
      .def_readwrite("influence_distance", &PsoParams::influence_distance, "[m]")
      .def_readwrite("safety_margin", &PsoParams::safety_margin, "[m]")
      .def_readwrite("bearing_weight", &PsoParams::bearing_weight, "[1/rad]")
      .def_readwrite("warm_start", &PsoParams::warm_start)
      .def_readwrite("brake_candidate", &PsoParams::brake_candidate)
      .def_readwrite("comfort_max_dv", &PsoParams::comfort_max_dv, "[m/s per step]")
      .def_readwrite("comfort_max_dw", &PsoParams::comfort_max_dw, "[rad/s per step]")
      .def_property(
          "clearance_backend",
          [](const PsoParams& p) { return std::string(to_string(p.clearance_backend)); },
          [](PsoParams& p, const std::string& s) { p.clearance_backend = backend_from(s); },
          "'analytic' | 'fcl'")
      .def_static("paper", &PsoParams::paper,
                  "The paper's planner exactly (every option beyond the paper off).")
      .def("swarm_options", &PsoParams::swarm_options)
      .def("validate", &PsoParams::validate, "Raise ValueError naming the first bad field.")
      .def("__repr__", [](const py::object& self) {
        return fields_repr(self, "PsoParams", kPsoParamFields);
      });
  add_state(pso_params, kPsoParamFields);

  py::class_<PsoCandidate>(m, "PsoCandidate", "One command scored by Eq. (10).")
      .def_readonly("fitness", &PsoCandidate::fitness)
      .def_readonly("distance_term", &PsoCandidate::distance_term)
      .def_readonly("heading_term", &PsoCandidate::heading_term)
      .def_readonly("clearance_term", &PsoCandidate::clearance_term)
      .def_readonly("bearing_term", &PsoCandidate::bearing_term)
      .def_readonly("clearance", &PsoCandidate::clearance, "rho at the predicted pose [m]")
      .def_readonly("collision", &PsoCandidate::collision)
      .def_readonly("predicted", &PsoCandidate::predicted, "predicted pose after the horizon");

  py::class_<PsoPlanner, LocalPlanner>(m, "PsoPlanner", py::dynamic_attr(),
                                       "The paper's PSO motion planner (Eqs. (4)-(10)).")
      .def(py::init<const PsoParams&, const Footprint&>(), py::arg("params") = PsoParams{},
           py::arg("footprint") = Footprint::rectangle())
      .def_property_readonly("params", [](const PsoPlanner& x) { return x.params(); })  // a copy: no unvalidated writes
      .def_property_readonly("footprint", &PsoPlanner::footprint)
      .def(
          "prepare",
          [](const py::object& self, const Pose2& pose, const py::object& waypoint,
             const py::object& world, const Command& last_command) {
            self.cast<PsoPlanner&>().prepare({pose, last_command}, vec2_from(waypoint, "waypoint"),
                                             world.cast<const World&>());
            self.attr("_world") = world;
          },
          py::arg("pose"), py::arg("waypoint"), py::arg("world"),
          py::arg("last_command") = Command{},
          "Set up a step (window, gathered obstacles) without optimising; then evaluate().")
      .def_property_readonly("window", &PsoPlanner::window, "command window of the last step")
      .def("evaluate", &PsoPlanner::evaluate, py::arg("command"),
           "Eq. (10) for `command` at the state of the last prepare()/compute().")
      .def(
          "evaluate_grid",
          [](const PsoPlanner& p, const Eigen::VectorXd& v, const Eigen::VectorXd& w) {
            // With the GIL held, as compute(): evaluate() reads the last step's world.
            Eigen::MatrixXd f(v.size(), w.size());
            for (Eigen::Index i = 0; i < v.size(); ++i) {
              for (Eigen::Index j = 0; j < w.size(); ++j) {
                f(i, j) = p.evaluate({v[i], w[j]}).fitness;
              }
            }
            return f;
          },
          py::arg("v"), py::arg("w"),
          "Fitness on the grid v x w (arrays [m/s], [rad/s]) -> (len(v), len(w)) array.");

  // ------------------------------------------------------------------------------------------
  // Potential field
  const PotentialFieldParams fd{};
  py::class_<PotentialFieldParams> pf_params(m, "PotentialFieldParams",
                                             "Parameters of PotentialFieldPlanner.");
  pf_params
      .def(py::init([](double dt, const UnicycleLimits& limits, double speed,
                       double attraction_gain, double repulsion_gain, double influence_distance,
                       double heading_gain, double slow_down_radius,
                       const std::string& clearance_backend) {
             PotentialFieldParams p;
             p.dt = dt;
             p.limits = limits;
             p.speed = speed;
             p.attraction_gain = attraction_gain;
             p.repulsion_gain = repulsion_gain;
             p.influence_distance = influence_distance;
             p.heading_gain = heading_gain;
             p.slow_down_radius = slow_down_radius;
             p.clearance_backend = backend_from(clearance_backend);
             p.validate();
             return p;
           }),
           py::arg("dt") = fd.dt, py::arg("limits") = fd.limits, py::arg("speed") = fd.speed,
           py::arg("attraction_gain") = fd.attraction_gain,
           py::arg("repulsion_gain") = fd.repulsion_gain,
           py::arg("influence_distance") = fd.influence_distance,
           py::arg("heading_gain") = fd.heading_gain,
           py::arg("slow_down_radius") = fd.slow_down_radius,
           py::arg("clearance_backend") = to_string(fd.clearance_backend),
           "dt [s]; limits; speed (constant v) [m/s]; attraction_gain [1]; repulsion_gain eta "
           "[m^3]; influence_distance d0 [m]; heading_gain [1/s]; slow_down_radius [m] (0 = off); "
           "clearance_backend ('analytic' | 'fcl').")
      .def_readwrite("dt", &PotentialFieldParams::dt, "[s]")
      .def_readwrite("limits", &PotentialFieldParams::limits)
      .def_readwrite("speed", &PotentialFieldParams::speed, "constant v [m/s]")
      .def_readwrite("attraction_gain", &PotentialFieldParams::attraction_gain)
      .def_readwrite("repulsion_gain", &PotentialFieldParams::repulsion_gain, "[m^3]")
      .def_readwrite("influence_distance", &PotentialFieldParams::influence_distance, "[m]")
      .def_readwrite("heading_gain", &PotentialFieldParams::heading_gain, "[1/s]")
      .def_readwrite("slow_down_radius", &PotentialFieldParams::slow_down_radius, "[m]")
      .def_property(
          "clearance_backend",
          [](const PotentialFieldParams& p) { return std::string(to_string(p.clearance_backend)); },
          [](PotentialFieldParams& p, const std::string& s) {
            p.clearance_backend = backend_from(s);
          },
          "'analytic' | 'fcl'")
      .def("validate", &PotentialFieldParams::validate)
      .def("__repr__", [](const py::object& self) {
        return fields_repr(self, "PotentialFieldParams", kPfParamFields);
      });
  add_state(pf_params, kPfParamFields);

  py::class_<PotentialFieldPlanner, LocalPlanner>(
      m, "PotentialFieldPlanner", py::dynamic_attr(),
      "The paper's baseline: attraction to the way-point, Khatib repulsion, constant v.")
      .def(py::init<const PotentialFieldParams&, const Footprint&>(),
           py::arg("params") = PotentialFieldParams{},
           py::arg("footprint") = Footprint::rectangle())
      .def_property_readonly("params", [](const PotentialFieldPlanner& x) { return x.params(); })  // a copy: no unvalidated writes
      .def_property_readonly("footprint", &PotentialFieldPlanner::footprint)
      .def_property_readonly("force", &PotentialFieldPlanner::force,
                             "total force of the last compute() [1]")
      .def_property_readonly("repulsion", &PotentialFieldPlanner::repulsion,
                             "repulsive part of the last force [1]");

  // ------------------------------------------------------------------------------------------
  // DWA
  const DwaParams dd{};
  py::class_<DwaParams> dwa_params(m, "DwaParams", "Parameters of DwaPlanner.");
  dwa_params
      .def(py::init([](double dt, const UnicycleLimits& limits, double horizon, int v_samples,
                       int w_samples, double heading_weight, double clearance_weight,
                       double velocity_weight, double clearance_cap, double braking_deceleration,
                       double safety_margin, const std::string& clearance_backend) {
             DwaParams p;
             p.dt = dt;
             p.limits = limits;
             p.horizon = horizon;
             p.v_samples = v_samples;
             p.w_samples = w_samples;
             p.heading_weight = heading_weight;
             p.clearance_weight = clearance_weight;
             p.velocity_weight = velocity_weight;
             p.clearance_cap = clearance_cap;
             p.braking_deceleration = braking_deceleration;
             p.safety_margin = safety_margin;
             p.clearance_backend = backend_from(clearance_backend);
             p.validate();
             return p;
           }),
           py::arg("dt") = dd.dt, py::arg("limits") = dd.limits, py::arg("horizon") = dd.horizon,
           py::arg("v_samples") = dd.v_samples, py::arg("w_samples") = dd.w_samples,
           py::arg("heading_weight") = dd.heading_weight,
           py::arg("clearance_weight") = dd.clearance_weight,
           py::arg("velocity_weight") = dd.velocity_weight,
           py::arg("clearance_cap") = dd.clearance_cap,
           py::arg("braking_deceleration") = dd.braking_deceleration,
           py::arg("safety_margin") = dd.safety_margin,
           py::arg("clearance_backend") = to_string(dd.clearance_backend),
           "dt [s]; limits (finite accelerations by default: the window); horizon [s]; v_samples, "
           "w_samples; weights of heading, dist, velocity; clearance_cap [m]; "
           "braking_deceleration [m/s^2]; safety_margin [m]; clearance_backend.")
      .def_readwrite("dt", &DwaParams::dt, "[s]")
      .def_readwrite("limits", &DwaParams::limits)
      .def_readwrite("horizon", &DwaParams::horizon, "[s]")
      .def_readwrite("v_samples", &DwaParams::v_samples)
      .def_readwrite("w_samples", &DwaParams::w_samples)
      .def_readwrite("heading_weight", &DwaParams::heading_weight)
      .def_readwrite("clearance_weight", &DwaParams::clearance_weight)
      .def_readwrite("velocity_weight", &DwaParams::velocity_weight)
      .def_readwrite("clearance_cap", &DwaParams::clearance_cap, "[m]")
      .def_readwrite("braking_deceleration", &DwaParams::braking_deceleration, "[m/s^2]")
      .def_readwrite("safety_margin", &DwaParams::safety_margin, "[m]")
      .def_property(
          "clearance_backend",
          [](const DwaParams& p) { return std::string(to_string(p.clearance_backend)); },
          [](DwaParams& p, const std::string& s) { p.clearance_backend = backend_from(s); },
          "'analytic' | 'fcl'")
      .def("validate", &DwaParams::validate)
      .def("__repr__", [](const py::object& self) {
        return fields_repr(self, "DwaParams", kDwaParamFields);
      });
  add_state(dwa_params, kDwaParamFields);

  py::class_<DwaPlanner, LocalPlanner>(m, "DwaPlanner", py::dynamic_attr(),
                                       "Dynamic Window Approach (Fox, Burgard & Thrun 1997).")
      .def(py::init<const DwaParams&, const Footprint&>(), py::arg("params") = DwaParams{},
           py::arg("footprint") = Footprint::rectangle())
      .def_property_readonly("params", [](const DwaPlanner& x) { return x.params(); })  // a copy: no unvalidated writes
      .def_property_readonly("footprint", &DwaPlanner::footprint)
      .def_property_readonly("window", &DwaPlanner::window, "dynamic window of the last step");

  // ------------------------------------------------------------------------------------------
  // Regulated Pure Pursuit
  const PurePursuitParams rd{};
  py::class_<PurePursuitParams> rpp_params(
      m, "PurePursuitParams",
      "Parameters of PurePursuitPlanner (Nav2's Regulated Pure Pursuit; field names follow "
      "Nav2's, defaults are Nav2's scaled to a 0.8 m/s chair).");
  rpp_params
      .def(py::init([](double dt, const UnicycleLimits& limits, double desired_linear_vel,
                       double lookahead_dist, bool use_velocity_scaled_lookahead_dist,
                       double min_lookahead_dist, double max_lookahead_dist, double lookahead_time,
                       bool use_regulated_linear_velocity_scaling,
                       double regulated_linear_scaling_min_radius,
                       double regulated_linear_scaling_min_speed,
                       bool use_cost_regulated_linear_velocity_scaling, double cost_scaling_dist,
                       double cost_scaling_gain, double min_approach_linear_velocity,
                       double approach_velocity_scaling_dist, bool use_rotate_to_heading,
                       double rotate_to_heading_min_angle, double rotate_to_heading_angular_vel,
                       bool use_collision_detection, double max_allowed_time_to_collision,
                       double safety_margin, const std::string& clearance_backend) {
             PurePursuitParams p;
             p.dt = dt;
             p.limits = limits;
             p.desired_linear_vel = desired_linear_vel;
             p.lookahead_dist = lookahead_dist;
             p.use_velocity_scaled_lookahead_dist = use_velocity_scaled_lookahead_dist;
             p.min_lookahead_dist = min_lookahead_dist;
             p.max_lookahead_dist = max_lookahead_dist;
             p.lookahead_time = lookahead_time;
             p.use_regulated_linear_velocity_scaling = use_regulated_linear_velocity_scaling;
             p.regulated_linear_scaling_min_radius = regulated_linear_scaling_min_radius;
             p.regulated_linear_scaling_min_speed = regulated_linear_scaling_min_speed;
             p.use_cost_regulated_linear_velocity_scaling =
                 use_cost_regulated_linear_velocity_scaling;
             p.cost_scaling_dist = cost_scaling_dist;
             p.cost_scaling_gain = cost_scaling_gain;
             p.min_approach_linear_velocity = min_approach_linear_velocity;
             p.approach_velocity_scaling_dist = approach_velocity_scaling_dist;
             p.use_rotate_to_heading = use_rotate_to_heading;
             p.rotate_to_heading_min_angle = rotate_to_heading_min_angle;
             p.rotate_to_heading_angular_vel = rotate_to_heading_angular_vel;
             p.use_collision_detection = use_collision_detection;
             p.max_allowed_time_to_collision = max_allowed_time_to_collision;
             p.safety_margin = safety_margin;
             p.clearance_backend = backend_from(clearance_backend);
             p.validate();
             return p;
           }),
           py::arg("dt") = rd.dt, py::arg("limits") = rd.limits,
           py::arg("desired_linear_vel") = rd.desired_linear_vel,
           py::arg("lookahead_dist") = rd.lookahead_dist,
           py::arg("use_velocity_scaled_lookahead_dist") = rd.use_velocity_scaled_lookahead_dist,
           py::arg("min_lookahead_dist") = rd.min_lookahead_dist,
           py::arg("max_lookahead_dist") = rd.max_lookahead_dist,
           py::arg("lookahead_time") = rd.lookahead_time,
           py::arg("use_regulated_linear_velocity_scaling") =
               rd.use_regulated_linear_velocity_scaling,
           py::arg("regulated_linear_scaling_min_radius") = rd.regulated_linear_scaling_min_radius,
           py::arg("regulated_linear_scaling_min_speed") = rd.regulated_linear_scaling_min_speed,
           py::arg("use_cost_regulated_linear_velocity_scaling") =
               rd.use_cost_regulated_linear_velocity_scaling,
           py::arg("cost_scaling_dist") = rd.cost_scaling_dist,
           py::arg("cost_scaling_gain") = rd.cost_scaling_gain,
           py::arg("min_approach_linear_velocity") = rd.min_approach_linear_velocity,
           py::arg("approach_velocity_scaling_dist") = rd.approach_velocity_scaling_dist,
           py::arg("use_rotate_to_heading") = rd.use_rotate_to_heading,
           py::arg("rotate_to_heading_min_angle") = rd.rotate_to_heading_min_angle,
           py::arg("rotate_to_heading_angular_vel") = rd.rotate_to_heading_angular_vel,
           py::arg("use_collision_detection") = rd.use_collision_detection,
           py::arg("max_allowed_time_to_collision") = rd.max_allowed_time_to_collision,
           py::arg("safety_margin") = rd.safety_margin,
           py::arg("clearance_backend") = to_string(rd.clearance_backend),
           "dt [s]; limits (finite accelerations by default: 1 m/s^2, 3.2 rad/s^2); "
           "desired_linear_vel [m/s]; lookahead_dist [m], or with "
           "use_velocity_scaled_lookahead_dist clamp(v * lookahead_time [s], min_lookahead_dist, "
           "max_lookahead_dist) [m]; curvature regulation below "
           "regulated_linear_scaling_min_radius [m], floored at regulated_linear_scaling_min_speed "
           "[m/s]; proximity regulation within cost_scaling_dist [m] of an obstacle, times "
           "cost_scaling_gain [1] (at most 1); approach regulation within "
           "approach_velocity_scaling_dist [m] of the way-point, at least "
           "min_approach_linear_velocity [m/s]; rotate on the spot beyond "
           "rotate_to_heading_min_angle [rad] at rotate_to_heading_angular_vel [rad/s]; collision "
           "check of the commanded arc over max_allowed_time_to_collision [s] with safety_margin "
           "[m]; clearance_backend ('analytic' | 'fcl').")
      .def_readwrite("dt", &PurePursuitParams::dt, "[s]")
      .def_readwrite("limits", &PurePursuitParams::limits)
      .def_readwrite("desired_linear_vel", &PurePursuitParams::desired_linear_vel, "[m/s]")
      .def_readwrite("lookahead_dist", &PurePursuitParams::lookahead_dist, "[m]")
      .def_readwrite("use_velocity_scaled_lookahead_dist",
                     &PurePursuitParams::use_velocity_scaled_lookahead_dist)
      .def_readwrite("min_lookahead_dist", &PurePursuitParams::min_lookahead_dist, "[m]")
      .def_readwrite("max_lookahead_dist", &PurePursuitParams::max_lookahead_dist, "[m]")
      .def_readwrite("lookahead_time", &PurePursuitParams::lookahead_time, "[s]")
      .def_readwrite("use_regulated_linear_velocity_scaling",
                     &PurePursuitParams::use_regulated_linear_velocity_scaling)
      .def_readwrite("regulated_linear_scaling_min_radius",
                     &PurePursuitParams::regulated_linear_scaling_min_radius, "[m]")
      .def_readwrite("regulated_linear_scaling_min_speed",
                     &PurePursuitParams::regulated_linear_scaling_min_speed, "[m/s]")
      .def_readwrite("use_cost_regulated_linear_velocity_scaling",
                     &PurePursuitParams::use_cost_regulated_linear_velocity_scaling)
      .def_readwrite("cost_scaling_dist", &PurePursuitParams::cost_scaling_dist, "[m]")
      .def_readwrite("cost_scaling_gain", &PurePursuitParams::cost_scaling_gain, "[1]")
      .def_readwrite("min_approach_linear_velocity",
                     &PurePursuitParams::min_approach_linear_velocity, "[m/s]")
      .def_readwrite("approach_velocity_scaling_dist",
                     &PurePursuitParams::approach_velocity_scaling_dist, "[m]")
      .def_readwrite("use_rotate_to_heading", &PurePursuitParams::use_rotate_to_heading)
      .def_readwrite("rotate_to_heading_min_angle",
                     &PurePursuitParams::rotate_to_heading_min_angle, "[rad]")
      .def_readwrite("rotate_to_heading_angular_vel",
                     &PurePursuitParams::rotate_to_heading_angular_vel, "[rad/s]")
      .def_readwrite("use_collision_detection", &PurePursuitParams::use_collision_detection)
      .def_readwrite("max_allowed_time_to_collision",
                     &PurePursuitParams::max_allowed_time_to_collision, "[s]")
      .def_readwrite("safety_margin", &PurePursuitParams::safety_margin, "[m]")
      .def_property(
          "clearance_backend",
          [](const PurePursuitParams& p) { return std::string(to_string(p.clearance_backend)); },
          [](PurePursuitParams& p, const std::string& s) { p.clearance_backend = backend_from(s); },
          "'analytic' | 'fcl'")
      .def("validate", &PurePursuitParams::validate, "Raise ValueError naming the first bad field.")
      .def("__repr__", [](const py::object& self) {
        return fields_repr(self, "PurePursuitParams", kRppParamFields);
      });
  add_state(rpp_params, kRppParamFields);

  py::class_<PurePursuitStep>(m, "PurePursuitStep",
                              "What the last compute() of a PurePursuitPlanner did.")
      .def_readonly("lookahead", &PurePursuitStep::lookahead, "L in use [m]")
      .def_readonly("carrot", &PurePursuitStep::carrot, "look-ahead point (x, y) [m]")
      .def_readonly("carrot_distance", &PurePursuitStep::carrot_distance,
                    "distance to the carrot, the L of the curvature [m]")
      .def_readonly("bearing", &PurePursuitStep::bearing, "carrot direction minus heading [rad]")
      .def_readonly("curvature", &PurePursuitStep::curvature, "2 sin(bearing) / L [1/m]")
      .def_readonly("rotating", &PurePursuitStep::rotating, "turning on the spot")
      .def_readonly("curvature_velocity", &PurePursuitStep::curvature_velocity, "[m/s]")
      .def_readonly("proximity_velocity", &PurePursuitStep::proximity_velocity, "[m/s]")
      .def_readonly("approach_velocity", &PurePursuitStep::approach_velocity, "[m/s]")
      .def_readonly("regulated_velocity", &PurePursuitStep::regulated_velocity,
                    "regulated speed before the window and the collision check [m/s]")
      .def_readonly("start_clearance", &PurePursuitStep::start_clearance,
                    "footprint clearance at the pose [m] (inf: none near)")
      .def_readonly("collision_time", &PurePursuitStep::collision_time,
                    "first predicted contact on the commanded arc [s] (inf: none)")
      .def_readonly("braking_scale", &PurePursuitStep::braking_scale,
                    "factor the collision check scaled the command by (1: no braking)")
      .def_readonly("unblocking", &PurePursuitStep::unblocking,
                    "the arc was blocked: turning on the spot instead")
      .def("__repr__", [](const PurePursuitStep& s) {
        std::ostringstream o;
        o << "PurePursuitStep(lookahead=" << s.lookahead << ", curvature=" << s.curvature
          << ", rotating=" << (s.rotating ? "True" : "False")
          << ", regulated_velocity=" << s.regulated_velocity
          << ", braking_scale=" << s.braking_scale << ")";
        return o.str();
      });

  py::class_<PurePursuitPlanner, LocalPlanner>(
      m, "PurePursuitPlanner", py::dynamic_attr(),
      "Regulated Pure Pursuit (Macenski et al. 2023; ROS 2 Nav2's RPP controller) toward the "
      "way-point: k = 2 sin(alpha) / L, speed regulated by curvature, proximity and approach, "
      "rotation on the spot, braking on a predicted collision.")
      .def(py::init<const PurePursuitParams&, const Footprint&>(),
           py::arg("params") = PurePursuitParams{}, py::arg("footprint") = Footprint::rectangle())
      .def_property_readonly("params", [](const PurePursuitPlanner& x) { return x.params(); })  // a copy: no unvalidated writes
      .def_property_readonly("footprint", &PurePursuitPlanner::footprint)
      .def_property_readonly("window", &PurePursuitPlanner::window,
                             "acceleration window of the last step")
      .def_property_readonly("last_step", &PurePursuitPlanner::last_step,
                             "look-ahead, curvature and regulations of the last compute()");
}

}  // namespace chairnav_py
