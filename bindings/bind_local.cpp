// Bindings for the generic PSO optimiser and the local planners (PSO, potential field, DWA,
// Regulated Pure Pursuit). Their parameter structs are bound by bind_fields (params_fields.hpp).
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "chairnav/dwa_planner.hpp"
#include "chairnav/errors.hpp"
#include "chairnav/local_planner.hpp"
#include "chairnav/planner_registry.hpp"
#include "chairnav/potential_field_planner.hpp"
#include "chairnav/pso.hpp"
#include "chairnav/pso_planner.hpp"
#include "chairnav/pure_pursuit_planner.hpp"
#include "params_fields.hpp"

namespace py = pybind11;
using namespace chairnav;

namespace chairnav_py {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One step with the GIL held. A step takes a few milliseconds, and without the GIL another
// Python thread could change the World it reads (add_box) or call this planner at the same time:
// a crash, not a wrong answer. (The Navigator, which owns its world and planner, runs without it.)
Command compute_step(const py::object& self, const Pose2& pose, const py::object& waypoint,
                     const py::object& world_obj, const Command& last_command,
                     double last_acceleration) {
  LocalPlanner& planner = self.cast<LocalPlanner&>();
  const auto world = world_from(world_obj);
  const Vec2 wp = vec2_from(waypoint, "waypoint");
  // The planner reads the world until the next step (evaluate(), the FCL backend): it shares its
  // ownership, replacing (not accumulating, as keep_alive would) the previous one.
  planner.hold(world);
  return planner.compute({pose, last_command, last_acceleration}, wp, *world);
}

}  // namespace

void bind_local(py::module_& m) {
  // ------------------------------------------------------------------------------------------
  // Generic optimiser
  py::classh<PsoOptions> opts(m, "PsoOptions", guarded(),
                              "Settings of the generic box-bounded particle swarm optimiser.");
  bind_fields(opts);
  opts.def_static("paper", &PsoOptions::paper, "The paper's Eq. (4): no inertia, c1 = c2 = 1.")
      .def_static("inertia_weight", &PsoOptions::inertia_weight, "w = 0.7298, c1 = c2 = 1.49618.")
      .def_static("constriction", &PsoOptions::constriction, "Constriction, phi = 4.1 (default).")
      .def("validate", &PsoOptions::validate, "Raise ValueError naming the first bad field.");
  py::classh<PsoResult>(m, "PsoResult", guarded(), "Summary of one optimisation run.")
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

  py::classh<ParticleSwarm>(m, "ParticleSwarm", guarded(),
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
  py::classh<PlannerDiagnostics>(m, "PlannerDiagnostics", guarded(),
                                 "Diagnostics of the last compute().")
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
      .def_readonly("change_term", &PlannerDiagnostics::change_term,
                    "PSO option: the command-change penalty")
      .def_readonly("clearance", &PlannerDiagnostics::clearance,
                    "predicted clearance of the chosen command [m] (inf: nothing within range)")
      .def_readonly("iterations", &PlannerDiagnostics::iterations)
      .def_readonly("evaluations", &PlannerDiagnostics::evaluations)
      .def_readonly("gathered", &PlannerDiagnostics::gathered, "obstacles gathered near the chair")
      .def_readonly("feasible", &PlannerDiagnostics::feasible,
                    "False when every candidate collided (the command is then a braking one)")
      .def_readonly("jerk_relaxed", &PlannerDiagnostics::jerk_relaxed,
                    "PSO: the jerk limit gave way (nothing at it was safe or within the lateral "
                    "cap), the command came from the whole comfort window")
      .def_readonly("rotating", &PlannerDiagnostics::rotating,
                    "PSO: turning on the spot toward the way-point at rest (rotate_first)")
      .def("__repr__", [](const PlannerDiagnostics& d) {
        std::ostringstream s;
        s << "PlannerDiagnostics(fitness=" << d.fitness << ", distance_term=" << d.distance_term
          << ", heading_term=" << d.heading_term << ", clearance_term=" << d.clearance_term
          << ", bearing_term=" << d.bearing_term << ", clearance=" << d.clearance
          << ", iterations=" << d.iterations << ", evaluations=" << d.evaluations
          << ", feasible=" << (d.feasible ? "True" : "False") << ")";
        return s.str();
      });

  py::classh<CommandWindow>(m, "CommandWindow", guarded(),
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

  py::classh<ArcCheck>(m, "ArcCheck", guarded(),
                       "Result of a continuous collision check along an arc.")
      .def_readonly("collision", &ArcCheck::collision)
      .def_readonly("time", &ArcCheck::time, "first contact [s] (the duration when free)")
      .def_readonly("queries", &ArcCheck::queries)
      .def_readonly("min_clearance", &ArcCheck::min_clearance, "[m]");

  py::classh<LocalClearance>(m, "LocalClearance", guarded(), py::dynamic_attr(),
                             "Clearance of a footprint against the obstacles gathered near the "
                             "chair, as the planners compute it (closed form or FCL).")
      .def(py::init([](const Footprint& fp, const py::object& backend) {
             return LocalClearance(fp, Codec<ClearanceBackend>::from(backend, "clearance_backend"));
           }),
           py::arg("footprint"), py::arg("clearance_backend") = "fcl")
      .def(
          "gather",
          [](const py::object& self, const py::object& world, double radius,
             const py::object& center) {
            const Vec2 c = vec2_from(center, "center");
            auto& lc = self.cast<LocalClearance&>();
            const auto w = world_from(world);
            lc.hold(w);  // the queries read the world's obstacles
            lc.gather(*w, square_region(c, radius), c);
          },
          py::arg("world"), py::arg("radius"), py::arg("center"),
          "Gather the obstacles whose bounding box overlaps the square of half-width `radius` [m] "
          "(inf: all) around `center` (x, y) [m].")
      .def_property_readonly("gathered", &LocalClearance::gathered)
      .def(
          "clearance",
          [](const LocalClearance& lc, const Pose2& pose, double cap) {
            pose.validate("pose");
            if (std::isnan(cap)) throw InvalidArgument("cap must not be nan");
            return lc.clearance(pose, cap);
          },
          py::arg("pose"), py::arg("cap") = kInf,
          "Distance [m] from the footprint at `pose` to the nearest gathered obstacle (<= 0 on "
          "contact; inf when none is nearer than `cap`).")
      .def(
          "check_arc",
          [](const LocalClearance& lc, const Pose2& start, double v, double w, double duration,
             double margin, double start_clearance, double free_after, int max_queries,
             double track_cap, bool first_contact, double probe_first, double slack) {
            return lc.check_arc(start, v, w, duration,
                                {margin, start_clearance, free_after, max_queries, track_cap,
                                 first_contact, probe_first, slack});
          },
          py::arg("start"), py::arg("v"), py::arg("w"), py::arg("duration"),
          py::arg("margin") = 0.0,
          py::arg("start_clearance") = std::numeric_limits<double>::quiet_NaN(),
          py::arg("free_after") = kInf, py::arg("max_queries") = 64, py::arg("track_cap") = 0.0,
          py::arg("first_contact") = true,
          py::arg("probe_first") = std::numeric_limits<double>::quiet_NaN(), py::arg("slack") = 0.0,
          "Continuous collision check along the arc of constant (v [m/s], w [rad/s]) for "
          "`duration` [s], with clearance `margin` [m] (conservative advancement; `slack` [m]: "
          "allowed dip below the margin between checked poses). ValueError for NaN input.")
      .def("sweep_rate", &LocalClearance::sweep_rate, py::arg("v"), py::arg("w"),
           "Fastest speed of any footprint point for the command (v, w) [m/s].");

  py::classh<LocalPlanner>(m, "LocalPlanner", guarded(), py::dynamic_attr(),
                           "A local motion planner (PSO, potential field, DWA, pure pursuit).")
      .def(
          "compute",
          [](const py::object& self, const Pose2& pose, const py::object& waypoint,
             const py::object& world, const Command& last_command, double last_acceleration) {
            return compute_step(self, pose, waypoint, world, last_command, last_acceleration);
          },
          py::arg("pose"), py::arg("waypoint"), py::arg("world"),
          py::arg("last_command") = Command{}, py::arg("last_acceleration") = 0.0,
          "The command (v [m/s] >= 0, w [rad/s]) for the next control period, from `pose` toward "
          "`waypoint` (x, y) [m] among the (perceived) obstacles of `world`. `last_command`: the "
          "command applied during the previous period (acceleration limits, warm start); "
          "`last_acceleration`: its longitudinal acceleration [m/s^2] (the PSO's jerk limit).")
      .def_property_readonly("diagnostics", &LocalPlanner::diagnostics,
                             "Diagnostics of the last compute().")
      .def("reset", &LocalPlanner::reset, "Forget warm-start state; restart the random stream.")
      .def_property_readonly("dt", &LocalPlanner::dt, "control period the planner plans for [s]")
      .def_property_readonly("limits", &LocalPlanner::limits, "limits its commands keep")
      .def_property_readonly("name", &LocalPlanner::name,
                             "'pso', 'potential-field', 'dwa' or 'pure-pursuit'");

  // ------------------------------------------------------------------------------------------
  // Parameters: the shared base, then one class per planner, each from its FieldList.
  py::classh<PlannerParamsBase>(m, "PlannerParamsBase", guarded(),
                                "What every planner's params share: dt [s], limits, "
                                "safety_margin [m], clearance_backend.");
  py::classh<PsoParams, PlannerParamsBase> pso_params(
      m, "PsoParams", guarded(),
      "Parameters of PsoPlanner. The defaults are the improved planner; PsoParams.paper() is the "
      "paper's planner exactly (Eq. (4) without inertia, one Euler period, Eq. (10)). The swarm "
      "settings (particles, iterations, variant, ..., seed) are the nested PsoOptions `swarm`, "
      "shown flat.");
  bind_fields(pso_params);
  pso_params
      .def_property(
          "swarm", [](const PsoParams& p) { return p.swarm; },
          [](PsoParams& p, const PsoOptions& o) { p.swarm = o; }, "the swarm settings (a copy)")
      .def_static("paper", &PsoParams::paper,
                  "The paper's planner exactly (every option beyond the paper off).")
      .def("validate", &PsoParams::validate, "Raise ValueError naming the first bad field.");
  py::classh<PotentialFieldParams, PlannerParamsBase> pf_params(
      m, "PotentialFieldParams", guarded(), "Parameters of PotentialFieldPlanner.");
  bind_fields(pf_params);
  pf_params.def("validate", &PotentialFieldParams::validate,
                "Raise ValueError naming the first bad field.");
  py::classh<DwaParams, PlannerParamsBase> dwa_params(m, "DwaParams", guarded(),
                                                      "Parameters of DwaPlanner.");
  bind_fields(dwa_params);
  dwa_params.def("validate", &DwaParams::validate, "Raise ValueError naming the first bad field.");
  py::classh<PurePursuitParams, PlannerParamsBase> rpp_params(
      m, "PurePursuitParams", guarded(),
      "Parameters of PurePursuitPlanner: Nav2's Regulated Pure Pursuit parameters (same names), "
      "with the distances that go with a speed scaled to the 0.8 m/s chair.");
  bind_fields(rpp_params);
  rpp_params.def("validate", &PurePursuitParams::validate,
                 "Raise ValueError naming the first bad field.");

  // The registry: every Python list of planners derives from it.
  m.def("planner_names", &planner_names, "Names of the local planners, in the registry's order.");
  m.def(
      "planner_params_type",
      [](const std::string& name) {
        const PlannerEntry& e = find_planner(name);
        return py::reinterpret_borrow<py::object>(
            py::detail::get_type_handle(*e.params_type, /*throw_if_missing=*/true));
      },
      py::arg("name"), "The params class of the planner `name` (PsoParams, ...).");
  m.def(
      "make_planner",
      [](const std::string& name, const py::object& params, const Footprint& footprint) {
        const PlannerEntry& e = find_planner(name);
        if (params.is_none()) return e.make(*e.default_params(), footprint);
        if (!py::isinstance<PlannerParamsBase>(params)) {
          throw InvalidArgument("params for \"" + name + "\" must be a " + e.params_type_name +
                                ", got " + short_repr(params));
        }
        return e.make(params.cast<const PlannerParamsBase&>(), footprint);
      },
      py::arg("name"), py::arg("params") = py::none(),
      py::arg("footprint") = Footprint::rectangle(),
      "The local planner `name` with `params` (None: its defaults).");

  py::classh<PsoCandidate>(m, "PsoCandidate", guarded(), "One command scored by Eq. (10).")
      .def_readonly("fitness", &PsoCandidate::fitness)
      .def_readonly("distance_term", &PsoCandidate::distance_term)
      .def_readonly("heading_term", &PsoCandidate::heading_term)
      .def_readonly("clearance_term", &PsoCandidate::clearance_term)
      .def_readonly("bearing_term", &PsoCandidate::bearing_term)
      .def_readonly("change_term", &PsoCandidate::change_term)
      .def_readonly("clearance", &PsoCandidate::clearance, "rho at the predicted pose [m]")
      .def_readonly("collision", &PsoCandidate::collision)
      .def_readonly("predicted", &PsoCandidate::predicted, "predicted pose after the horizon");

  py::classh<PsoPlanner, LocalPlanner>(m, "PsoPlanner", guarded(), py::dynamic_attr(),
                                       "The paper's PSO motion planner (Eqs. (4)-(10)).")
      .def(py::init<const PsoParams&, const Footprint&>(), py::arg("params") = PsoParams{},
           py::arg("footprint") = Footprint::rectangle())
      .def_property_readonly(
          "params",
          [](const PsoPlanner& x) { return x.params(); })  // a copy: no unvalidated writes
      .def_property_readonly("footprint", &PsoPlanner::footprint)
      .def(
          "prepare",
          [](const py::object& self, const Pose2& pose, const py::object& waypoint,
             const py::object& world, const Command& last_command, double last_acceleration) {
            auto& p = self.cast<PsoPlanner&>();
            const auto w = world_from(world);
            p.hold(w);
            p.prepare({pose, last_command, last_acceleration}, vec2_from(waypoint, "waypoint"), *w);
          },
          py::arg("pose"), py::arg("waypoint"), py::arg("world"),
          py::arg("last_command") = Command{}, py::arg("last_acceleration") = 0.0,
          "Set up a step (window, gathered obstacles) without optimising; then evaluate().")
      .def_property_readonly("window", &PsoPlanner::window,
                             "command window of the last step (at the jerk limit)")
      .def_property_readonly("comfort_window", &PsoPlanner::comfort_window,
                             "the last step's comfort window without the jerk limit")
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

  py::classh<PotentialFieldPlanner, LocalPlanner>(
      m, "PotentialFieldPlanner", guarded(), py::dynamic_attr(),
      "The paper's baseline: attraction to the way-point, Khatib repulsion, constant v.")
      .def(py::init<const PotentialFieldParams&, const Footprint&>(),
           py::arg("params") = PotentialFieldParams{},
           py::arg("footprint") = Footprint::rectangle())
      .def_property_readonly("params",
                             [](const PotentialFieldPlanner& x) {
                               return x.params();
                             })  // a copy: no unvalidated writes
      .def_property_readonly("footprint", &PotentialFieldPlanner::footprint)
      .def_property_readonly("force", &PotentialFieldPlanner::force,
                             "total force of the last compute() [1]")
      .def_property_readonly("repulsion", &PotentialFieldPlanner::repulsion,
                             "repulsive part of the last force [1]");

  py::classh<DwaPlanner, LocalPlanner>(m, "DwaPlanner", guarded(), py::dynamic_attr(),
                                       "Dynamic Window Approach (Fox, Burgard & Thrun 1997).")
      .def(py::init<const DwaParams&, const Footprint&>(), py::arg("params") = DwaParams{},
           py::arg("footprint") = Footprint::rectangle())
      .def_property_readonly(
          "params",
          [](const DwaPlanner& x) { return x.params(); })  // a copy: no unvalidated writes
      .def_property_readonly("footprint", &DwaPlanner::footprint)
      .def_property_readonly("window", &DwaPlanner::window, "dynamic window of the last step");

  py::classh<PurePursuitStep>(m, "PurePursuitStep", guarded(),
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

  py::classh<PurePursuitPlanner, LocalPlanner>(
      m, "PurePursuitPlanner", guarded(), py::dynamic_attr(),
      "Regulated Pure Pursuit (Macenski et al. 2023; ROS 2 Nav2's RPP controller) toward the "
      "way-point: k = 2 sin(alpha) / L, speed regulated by curvature, proximity and approach, "
      "rotation on the spot, braking on a predicted collision.")
      .def(py::init<const PurePursuitParams&, const Footprint&>(),
           py::arg("params") = PurePursuitParams{}, py::arg("footprint") = Footprint::rectangle())
      .def_property_readonly(
          "params",
          [](const PurePursuitPlanner& x) { return x.params(); })  // a copy: no unvalidated writes
      .def_property_readonly("footprint", &PurePursuitPlanner::footprint)
      .def_property_readonly("window", &PurePursuitPlanner::window,
                             "acceleration window of the last step")
      .def_property_readonly("last_step", &PurePursuitPlanner::last_step,
                             "look-ahead, curvature and regulations of the last compute()");
}

}  // namespace chairnav_py
