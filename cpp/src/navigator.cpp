#include "chairnav/navigator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "chairnav/errors.hpp"

namespace chairnav {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string point_str(const Vec2& p) {
  return "(" + format_number(p.x()) + ", " + format_number(p.y()) + ")";
}

// The simulated clock after `steps` periods of `dt` [s], read in whole nanoseconds as a ROS clock
// is: the stamp a bag stores (integer nanoseconds) reads back as this very double, so a replay
// hands the stack the times the live run did.
double clock_reading(long steps, double dt) {
  return static_cast<double>(std::llround(static_cast<double>(steps) * dt * 1e9)) * 1e-9;
}

}  // namespace

// The simulated chair around the navigation stack: the true world, the range sensor, the
// unicycle and the collision check; one control step reads top-down in step().
struct Navigator::Impl {
  World world;  // the true world
  Unicycle unicycle;
  RangeSensor sensor;
  NavigatorCore core;
  Pose2 pose;
  double t{0.0};
  long steps{0};
  long max_steps{0};
  Command last_command;
  NavStep next;  // the command the stack chose for the current pose
  std::vector<NavSample> samples;
  Scan last_scan;

  Impl(World w, const Aabb2& bounds, double resolution, const Footprint& fp, const Pose2& start,
       const Vec2& g, std::unique_ptr<LocalPlanner> lp, const SensorParams& sp,
       const NavigatorParams& np)
      : world(std::move(w)),
        unicycle(np.limits),
        sensor(sp),
        core(world, bounds, resolution, fp, start, g, std::move(lp), np),
        pose(start) {}

  const Footprint& footprint() const { return core.footprint(); }

  NavSample sample_now(const Command& cmd) const {
    NavSample s;
    s.t = t;
    s.pose = pose;
    s.command = cmd;
    if (!core.waypoints().empty()) {
      s.waypoint = core.waypoints()[core.waypoint_index()];
      s.waypoint_index = core.waypoint_index();
    } else {
      s.waypoint = core.goal();
      s.waypoint_index = -1;
    }
    s.clearance = world.clearance(footprint(), pose);
    return s;
  }

  void finish() {
    NavSample s = sample_now(last_command);
    // The final state repeats the last command, and with it what gave that command.
    if (!samples.empty()) s.recovery = samples.back().recovery;
    s.local_time = kNaN;
    s.global_time = kNaN;
    samples.push_back(s);
  }

  // The scan at the current pose, handed to the stack with the pose and the time.
  void observe() {
    last_scan = sensor.scan(world, pose);
    next = core.step(pose, t, last_scan);
  }

  // One control period.
  void step() {
    if (core.status() != NavStatus::Running) return;
    // 1. Record the command the stack chose for this pose, then move; only a recovery reverses
    // (Unicycle::step keeps normal driving at v >= 0).
    const Command cmd = next.command;
    NavSample s = sample_now(cmd);
    s.waypoint = next.waypoint;  // what the command steered to (a carrot when following a path)
    s.safety_stop = next.safety_stop;
    s.tracked = next.tracked;
    s.searching = next.searching;
    s.recovery = next.recovery;
    s.local_time = next.local_time;
    s.global_time = next.global_time;
    samples.push_back(s);
    pose = cmd.v < 0.0 ? Unicycle::step_exact(pose, cmd.v, cmd.w, core.params().dt)
                       : unicycle.step(pose, cmd, core.params().dt, core.params().integration);
    last_command = cmd;
    ++steps;
    t = clock_reading(steps, core.params().dt);
    // 2. The true world decides about contact.
    if (world.collides(footprint(), pose)) {
      const DistanceResult hit = world.nearest(footprint(), pose);
      const bool unknown = hit.obstacle >= 0 && !world.obstacle(hit.obstacle).known;
      core.stop(NavStatus::Collision, std::string("the footprint touched ") +
                                          (unknown ? "an unknown" : "a known") + " obstacle at " +
                                          point_str(pose.position()));
      finish();
      return;
    }
    // 3. Scan; the stack folds it in, re-plans if need be and chooses the next command.
    observe();
    samples.back().global_time += next.global_time;
    if (core.status() == NavStatus::Running && steps >= max_steps) {
      core.stop(NavStatus::Timeout,
                "max_time " + format_number(core.params().max_time) + " s elapsed, " +
                    format_number((core.goal() - pose.position()).norm()) + " m from the goal");
    }
    if (core.status() != NavStatus::Running) finish();
  }
};

// -------------------------------------------------------------------------------------------------

Navigator::Navigator(World world, const Aabb2& bounds, double resolution,
                     const Footprint& footprint, const Pose2& start, const Vec2& goal,
                     std::unique_ptr<LocalPlanner> planner, const SensorParams& sensor,
                     const NavigatorParams& params) {
  // The stack checks the parameters, the planner, the start and the goal; the true world's
  // checks (inside an obstacle, the footprint at the start) are this driver's.
  start.validate("start");
  const Pose2 wrapped(start.x, start.y, wrap_angle(start.theta));
  impl_ = std::make_unique<Impl>(std::move(world), bounds, resolution, footprint, wrapped, goal,
                                 std::move(planner), sensor, params);
  Impl& m = *impl_;
  auto check_point = [&](const Vec2& p, const char* what) {
    for (const Obstacle& o : m.world.obstacles()) {
      if (o.contains(p)) {
        throw InvalidArgument(std::string(what) + " " + point_str(p) + " is inside an obstacle" +
                              (o.known ? "" : " (an unknown one)"));
      }
    }
  };
  check_point(start.position(), "start");
  check_point(goal, "goal");
  if (m.world.collides(footprint, start)) {
    throw InvalidArgument("the chair's footprint at start " + point_str(start.position()) +
                          " overlaps an obstacle");
  }
  // Guard against hangs: a run takes at most this many steps, whatever happens.
  m.max_steps = static_cast<long>(std::ceil(params.max_time / params.dt - 1e-9));
  if (m.core.status() == NavStatus::Running) {
    m.observe();  // look around before moving: may re-plan at t = 0
  }
  if (m.core.status() != NavStatus::Running) m.finish();
}

Navigator::~Navigator() = default;
Navigator::Navigator(Navigator&&) noexcept = default;
Navigator& Navigator::operator=(Navigator&&) noexcept = default;

NavStatus Navigator::step() {
  impl_->step();
  return impl_->core.status();
}

NavStatus Navigator::run() {
  while (impl_->core.status() == NavStatus::Running) impl_->step();
  return impl_->core.status();
}

NavStatus Navigator::status() const { return impl_->core.status(); }
const std::string& Navigator::reason() const { return impl_->core.reason(); }
int Navigator::recoveries() const { return impl_->core.recoveries(); }
int Navigator::reversals() const { return impl_->core.reversals(); }
double Navigator::reversed_distance() const { return impl_->core.reversed_distance(); }
double Navigator::time() const { return impl_->t; }
const Pose2& Navigator::pose() const { return impl_->pose; }
const Vec2& Navigator::goal() const { return impl_->core.goal(); }
const Footprint& Navigator::footprint() const { return impl_->core.footprint(); }
const NavigatorParams& Navigator::params() const { return impl_->core.params(); }
double Navigator::inflation_radius() const { return impl_->core.inflation_radius(); }
const LocalPlanner& Navigator::planner() const { return impl_->core.planner(); }
const std::vector<NavSample>& Navigator::samples() const { return impl_->samples; }
const PlanRecord& Navigator::initial_plan() const { return impl_->core.initial_plan(); }
const std::vector<PlanRecord>& Navigator::replans() const { return impl_->core.replans(); }
const std::vector<Cell>& Navigator::path() const { return impl_->core.path(); }
const std::vector<Vec2>& Navigator::waypoints() const { return impl_->core.waypoints(); }
int Navigator::waypoint_index() const { return impl_->core.waypoint_index(); }
const World& Navigator::true_world() const { return impl_->world; }
const World& Navigator::perceived_world() const { return impl_->core.perceived_world(); }
const OccupancyGrid& Navigator::prior_grid() const { return impl_->core.prior_grid(); }
const OccupancyGrid& Navigator::cspace_grid() const { return impl_->core.cspace_grid(); }
const std::vector<Cell>& Navigator::sensed_cells() const { return impl_->core.sensed_cells(); }
const Scan& Navigator::last_scan() const { return impl_->last_scan; }
const NavigatorCore& Navigator::core() const { return impl_->core; }

Trajectory Navigator::trajectory() const {
  Trajectory tr;
  for (const NavSample& s : impl_->samples) {
    tr.t.push_back(s.t);
    tr.x.push_back(s.pose.x);
    tr.y.push_back(s.pose.y);
    tr.theta.push_back(s.pose.theta);
    tr.v.push_back(s.command.v);
    tr.w.push_back(s.command.w);
    tr.clearance.push_back(s.clearance);
    tr.compute_time.push_back(s.local_time + s.global_time);
  }
  return tr;
}

Metrics Navigator::metrics() const {
  const Trajectory tr = trajectory();
  if (tr.t.empty()) {
    Metrics m;
    m.replans = static_cast<int>(impl_->core.replans().size());
    return m;
  }
  return compute_metrics(tr, static_cast<int>(impl_->core.replans().size()));
}

}  // namespace chairnav
