#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "chairnav/errors.hpp"
#include "chairnav/navigator.hpp"
#include "chairnav/waypoints.hpp"
#include "test_support.hpp"

using namespace chairnav;
using chairnav::testing::expect_throw_message;
constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

namespace {

// A minimal local planner for these tests (the real ones have their own): turn toward the
// way-point, drive when roughly facing it. It ignores obstacles, so a collision-free run shows
// that the global plan kept it clear.
class PursuitPlanner : public LocalPlanner {
 public:
  explicit PursuitPlanner(double v = 0.8, double w = 1.5) : v_(v), w_(w) {}
  Command compute(const PlannerState& s, const Vec2& wp, const World&) override {
    ++calls_;
    const Vec2 d = wp - s.pose.position();
    const double err = angle_difference(std::atan2(d.y(), d.x()), s.pose.theta);
    const double c = std::max(0.0, std::cos(err));
    return {v_ * c * c * std::min(1.0, d.norm() + 0.3), std::clamp(3.0 * err, -w_, w_)};
  }
  void reset() override { ++resets_; }
  std::string name() const override { return "pursuit"; }
  double preferred_lookahead() const override { return 0.0; }  // it heads for the way-point
  const PlannerParamsBase& base_params() const override { return base_; }
  PlannerParamsBase base_;
  int calls_{0};
  int resets_{0};

 private:
  double v_, w_;
};

// Asks for far more than the chair may do.
class GreedyPlanner : public LocalPlanner {
 public:
  Command compute(const PlannerState& s, const Vec2&, const World&) override {
    return {5.0, s.pose.theta > 0 ? -10.0 : 10.0};
  }
  std::string name() const override { return "greedy"; }
  const PlannerParamsBase& base_params() const override { return base_; }
  PlannerParamsBase base_;
};

class StillPlanner : public LocalPlanner {
 public:
  Command compute(const PlannerState&, const Vec2&, const World&) override { return {0.0, 0.0}; }
  std::string name() const override { return "still"; }
  const PlannerParamsBase& base_params() const override { return base_; }
  PlannerParamsBase base_;
};

const Aabb2 kBounds{{-6.0, -6.0}, {6.0, 6.0}};

SensorParams sensor(double range = 3.0, double noise = 0.0, std::uint64_t seed = 0) {
  SensorParams p;
  p.beams = 91;
  p.field_of_view = kPi;
  p.max_range = range;
  p.range_noise_std = noise;
  p.seed = seed;
  return p;
}

NavigatorParams nav_params(double max_time = 60.0) {
  NavigatorParams p;
  p.max_time = max_time;
  p.waypoint_radius = 0.5;
  p.goal_tolerance = 0.3;
  return p;
}

Navigator make(const World& w, const Pose2& start, const Vec2& goal,
               std::unique_ptr<LocalPlanner> planner = std::make_unique<PursuitPlanner>(),
               const SensorParams& s = sensor(), const NavigatorParams& p = nav_params(),
               const Footprint& fp = Footprint::circle(0.3), double resolution = 0.5) {
  return Navigator(w, kBounds, resolution, fp, start, goal, std::move(planner), s, p);
}

// An unknown wall across the straight line from (0, -4) to (0, 4).
World wall_world() {
  World w;
  w.add_box({0.0, 0.5}, {5.0, 0.4}, 0.0, /*known=*/false);
  return w;
}

void expect_within_limits(const Navigator& nav) {
  const UnicycleLimits& l = nav.params().limits;
  for (const NavSample& s : nav.samples()) {
    EXPECT_GE(s.command.v, 0.0);
    EXPECT_LE(s.command.v, l.max_linear_velocity);
    EXPECT_LE(std::abs(s.command.w), l.max_angular_velocity);
  }
}

}  // namespace

TEST(Navigator, ReachesGoalInAFreeWorld) {
  World w;
  Navigator nav = make(w, Pose2(-4, -4, 0), {4, 4});
  ASSERT_EQ(nav.status(), NavStatus::Running);
  EXPECT_EQ(nav.initial_plan().path.size(), 17u);  // the diagonal of a 0.5 m grid
  ASSERT_EQ(nav.run(), NavStatus::Reached);
  EXPECT_LE((nav.pose().position() - Vec2(4, 4)).norm(), nav.params().goal_tolerance);
  const auto& s = nav.samples();
  ASSERT_GE(s.size(), 2u);
  for (std::size_t k = 1; k < s.size(); ++k) EXPECT_NEAR(s[k].t - s[k - 1].t, 0.1, 1e-12);
  EXPECT_TRUE(std::isnan(s.back().local_time));
  EXPECT_EQ(s.back().command.v, s[s.size() - 2].command.v);
  const Metrics m = nav.metrics();
  // Turn on the spot, then close to the straight diagonal of 8 sqrt 2 m less the tolerance.
  EXPECT_GT(m.path_length, 8 * std::sqrt(2.0) - 0.31);
  EXPECT_LT(m.path_length, 8 * std::sqrt(2.0) + 0.3);
  EXPECT_NEAR(m.duration, s.back().t, 1e-12);
  EXPECT_EQ(m.replans, 0);
  expect_within_limits(nav);
}

TEST(Navigator, UnknownWallIsSensedCausesReplanAndIsAvoided) {
  const World w = wall_world();
  auto planner = std::make_unique<PursuitPlanner>();
  PursuitPlanner* pp = planner.get();
  Navigator nav = make(w, Pose2(0, -4, kPi / 2), {0, 4}, std::move(planner));
  const OccupancyGrid truth = OccupancyGrid::from_world(w, kBounds, 0.5, /*known_only=*/false);
  auto crosses_wall = [&](const std::vector<Cell>& path) {
    return std::any_of(path.begin(), path.end(),
                       [&](const Cell& c) { return truth.is_blocked(c); });
  };
  // The prior map has no wall: the initial plan runs straight through it, and nothing is sensed
  // from 4 m away with a 3 m sensor.
  EXPECT_TRUE(crosses_wall(nav.initial_plan().path));
  EXPECT_TRUE(nav.sensed_cells().empty());
  EXPECT_EQ(nav.perceived_world().size(), 0u);
  EXPECT_EQ(pp->resets_, 1);

  ASSERT_EQ(nav.run(), NavStatus::Reached);
  ASSERT_GE(nav.replans().size(), 1u);
  // Every re-plan happened once the chair was within sensor range of the wall.
  for (const PlanRecord& r : nav.replans()) {
    const auto& s = nav.samples();
    const auto it =
        std::find_if(s.begin(), s.end(), [&](const NavSample& x) { return x.t >= r.t - 1e-9; });
    ASSERT_NE(it, s.end());
    EXPECT_LE(0.3 - it->pose.y, 3.0 + 1e-9) << "re-plan at t = " << r.t;
    EXPECT_GT(r.new_cells, 0u);
  }
  EXPECT_FALSE(crosses_wall(nav.replans().back().path));
  // The local planner was reset at each re-plan.
  EXPECT_EQ(pp->resets_, 1 + static_cast<int>(nav.replans().size()));
  // Sensed cells are wall cells, and became perceived boxes.
  ASSERT_FALSE(nav.sensed_cells().empty());
  for (const Cell& c : nav.sensed_cells()) EXPECT_TRUE(truth.is_blocked(c)) << to_string(c);
  EXPECT_EQ(nav.perceived_world().size(), nav.sensed_cells().size());
  for (const NavSample& s : nav.samples()) EXPECT_GT(s.clearance, 0.0) << "t = " << s.t;
  EXPECT_GT(nav.metrics().min_clearance, 0.0);
  EXPECT_EQ(nav.metrics().replans, static_cast<int>(nav.replans().size()));
  expect_within_limits(nav);
}

TEST(Navigator, StepByStepEqualsRun) {
  const World w = wall_world();
  Navigator a = make(w, Pose2(0, -4, kPi / 2), {0, 4});
  Navigator b = make(w, Pose2(0, -4, kPi / 2), {0, 4});
  a.run();
  int steps = 0;
  while (b.step() == NavStatus::Running) ++steps;
  EXPECT_EQ(b.step(), b.status());  // a finished run stays finished
  ASSERT_EQ(a.samples().size(), b.samples().size());
  EXPECT_EQ(static_cast<std::size_t>(steps + 2), b.samples().size());
  for (std::size_t k = 0; k < a.samples().size(); ++k) {
    EXPECT_EQ(a.samples()[k].pose.x, b.samples()[k].pose.x);
    EXPECT_EQ(a.samples()[k].command.w, b.samples()[k].command.w);
  }
}

TEST(Navigator, DeterministicWithASeedForNoisySensing) {
  const World w = wall_world();
  auto run = [&](std::uint64_t seed) {
    Navigator nav = make(w, Pose2(0, -4, kPi / 2), {0, 4}, std::make_unique<PursuitPlanner>(),
                         sensor(3.0, 0.05, seed));
    nav.run();
    std::vector<double> xs;
    for (const NavSample& s : nav.samples()) xs.push_back(s.pose.x);
    return std::make_pair(xs, nav.sensed_cells().size());
  };
  const auto a = run(3), b = run(3), c = run(4);
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);
  EXPECT_TRUE(a.first != c.first || a.second != c.second);
}

TEST(Navigator, RejectsStartOrGoalInsideObstaclesOrOutsideTheBounds) {
  World w;
  w.add_box({1.0, 2.0}, {1.0, 1.0});
  w.add_circle({-3.0, 3.0}, 0.5, /*known=*/false);
  expect_throw_message(
      [&] {
        make(w, Pose2(1, 2, 0), {4, 4});
      },
      "start (1, 2) is inside an obstacle");
  expect_throw_message(
      [&] {
        make(w, Pose2(-4, -4, 0), {1.2, 2.1});
      },
      "goal (1.2, 2.1) is inside an obstacle");
  expect_throw_message(
      [&] {
        make(w, Pose2(-4, -4, 0), {-3, 3});
      },
      "goal (-3, 3) is inside an obstacle (an unknown one)");
  expect_throw_message(
      [&] {
        make(w, Pose2(20, 0, 0), {4, 4});
      },
      "start (20, 0) is outside the bounds ((-6, 6), (-6, 6))");
  expect_throw_message(
      [&] {
        make(w, Pose2(-4, -4, 0), {4, -7});
      },
      "goal (4, -7) is outside the bounds");
  expect_throw_message(
      [&] {
        make(w, Pose2(1, 1.3, 0), {4, 4});
      },
      "the chair's footprint at start (1, 1.3) overlaps an obstacle");
  expect_throw_message(
      [&] {
        Navigator n(w, kBounds, 0.5, Footprint::circle(0.3), Pose2(-4, -4, 0), {4, 4}, nullptr);
      },
      "planner must not be null");
  NavigatorParams bad = nav_params();
  bad.dt = 0.0;
  expect_throw_message(
      [&] {
        make(w, Pose2(-4, -4, 0), {4, 4}, std::make_unique<StillPlanner>(), sensor(), bad);
      },
      "dt must be positive, got 0");
  for (double d : {0.0, -1.0, std::nan("")}) {
    NavigatorParams p = nav_params();
    p.refine_divergence = d;
    expect_throw_message([&] { p.validate(); }, "refine_divergence must be positive, got ");
  }
  NavigatorParams never = nav_params();
  never.refine_divergence = std::numeric_limits<double>::infinity();
  never.validate();
}

TEST(Navigator, GoalWalledInOnTheMapGivesNoPathAtOnce) {
  World w;
  w.add_box({3.0, 4.5}, {3.0, 0.5});
  w.add_box({3.0, 1.5}, {3.0, 0.5});
  w.add_box({1.75, 3.0}, {0.5, 3.5});
  w.add_box({4.25, 3.0}, {0.5, 3.5});
  Navigator nav = make(w, Pose2(-4, -4, 0), {3, 3});
  EXPECT_EQ(nav.status(), NavStatus::NoPath);
  EXPECT_TRUE(nav.initial_plan().path.empty());
  EXPECT_TRUE(std::isinf(nav.initial_plan().cost));
  ASSERT_EQ(nav.samples().size(), 1u);
  EXPECT_EQ(nav.run(), NavStatus::NoPath);
  EXPECT_EQ(nav.samples().size(), 1u);
  EXPECT_EQ(nav.metrics().duration, 0.0);
}

TEST(Navigator, GoalWalledInByUnknownObstaclesGivesNoPathOnceSensed) {
  World w;
  w.add_box({0.0, 4.5}, {4.0, 0.5}, 0.0, false);
  w.add_box({0.0, 1.5}, {4.0, 0.5}, 0.0, false);
  w.add_box({-1.75, 3.0}, {0.5, 3.5}, 0.0, false);
  w.add_box({1.75, 3.0}, {0.5, 3.5}, 0.0, false);
  SensorParams s = sensor(6.0);
  s.field_of_view = 2 * kPi;
  Navigator nav = make(w, Pose2(0, -4, kPi / 2), {0, 3}, std::make_unique<PursuitPlanner>(), s);
  EXPECT_EQ(nav.run(), NavStatus::NoPath);
  EXPECT_FALSE(nav.replans().empty());
  EXPECT_TRUE(nav.replans().back().path.empty());
  EXPECT_LT(nav.time(), 30.0);
  EXPECT_TRUE(std::isnan(nav.samples().back().local_time));
}

TEST(Navigator, CollisionWithAnUnsensedObstacleEndsTheRun) {
  // Without a global planner and with a sensor too short to matter, pursuit drives into the wall.
  const World w = wall_world();
  NavigatorParams p = nav_params();
  p.use_global_planner = false;
  Navigator nav =
      make(w, Pose2(0, -4, kPi / 2), {0, 4}, std::make_unique<PursuitPlanner>(), sensor(0.1), p);
  EXPECT_TRUE(nav.initial_plan().path.empty());
  ASSERT_EQ(nav.waypoints().size(), 1u);
  EXPECT_EQ(nav.waypoints()[0], Vec2(0, 4));
  EXPECT_EQ(nav.run(), NavStatus::Collision);
  // Contact: FCL reports touching as a distance of about zero.
  EXPECT_LE(nav.samples().back().clearance, 1e-9);
  EXPECT_GT(nav.samples()[nav.samples().size() - 2].clearance, 1e-9);
  EXPECT_LE(nav.metrics().min_clearance, 1e-9);
  EXPECT_TRUE(nav.replans().empty());
}

TEST(Navigator, TimeoutAfterMaxTime) {
  World w;
  Navigator nav = make(w, Pose2(-4, -4, 0), {4, 4}, std::make_unique<StillPlanner>(), sensor(),
                       nav_params(2.0));
  EXPECT_EQ(nav.run(), NavStatus::Timeout);
  EXPECT_NEAR(nav.time(), 2.0, 1e-9);
  EXPECT_EQ(nav.samples().size(), 21u);  // 20 steps and the final state
  EXPECT_EQ(to_string(nav.status()), "timeout");
}

TEST(Navigator, CommandsAreHeldWithinTheLimits) {
  World w;
  NavigatorParams p = nav_params(3.0);
  p.limits.max_linear_velocity = 0.5;
  p.limits.max_angular_velocity = 0.7;
  p.limits.max_angular_acceleration = 2.0;
  // The planner declares the chair's limits but ignores them: the navigator still holds them.
  auto greedy = std::make_unique<GreedyPlanner>();
  greedy->base_.limits = p.limits;
  Navigator nav = make(w, Pose2(-4, -4, 0), {4, 4}, std::move(greedy), sensor(), p);
  nav.run();
  expect_within_limits(nav);
  const auto& s = nav.samples();
  for (std::size_t k = 1; k + 1 < s.size(); ++k) {
    EXPECT_LE(std::abs(s[k].command.w - s[k - 1].command.w), 2.0 * 0.1 + 1e-12);
  }
  EXPECT_NEAR(s[5].command.v, 0.5, 1e-12);
}

TEST(Navigator, WaypointsSwitchInTurnAndEndAtTheGoal) {
  // An L-shaped detour around a known block: the way-points are its corners, then the goal.
  World w;
  w.add_box({0.0, 0.0}, {6.0, 2.0});
  Navigator nav = make(w, Pose2(0, -3, kPi / 2), {0.3, 3.2});
  const auto& wps = nav.initial_plan().waypoints;
  ASSERT_GE(wps.size(), 2u);
  EXPECT_EQ(wps.back(), Vec2(0.3, 3.2));
  ASSERT_EQ(nav.run(), NavStatus::Reached);
  int last = 0;
  for (const NavSample& s : nav.samples()) {
    EXPECT_GE(s.waypoint_index, last);
    last = s.waypoint_index;
  }
  EXPECT_EQ(last, static_cast<int>(wps.size()) - 1);
}

TEST(Navigator, InflationAddsNothingOnACoarseGridForCellAlignedObstacles) {
  // The paper's world: 17 x 17 cells of 1 m, centres on integers; a U of whole cells.
  World w;
  w.add_box({0.0, 3.0}, {7.0, 1.0});
  w.add_box({-3.0, 1.0}, {1.0, 3.0});
  w.add_box({3.0, 1.0}, {1.0, 3.0});
  const Aabb2 b{{-8.5, -8.5}, {8.5, 8.5}};
  Navigator nav(w, b, 1.0, Footprint::rectangle(), Pose2(0, -6, kPi / 2), {0, 7},
                std::make_unique<StillPlanner>(), sensor(), nav_params(1.0));
  EXPECT_NEAR(nav.inflation_radius(), 0.37, 1e-12);
  EXPECT_EQ(nav.cspace_grid().cells(), nav.prior_grid().cells());
  EXPECT_EQ(nav.prior_grid().blocked_count(), 7u + 2u * 3u);
  // The path leaves the U's cup on either side: 17 cells is the straight-line bound plus the
  // detour.
  EXPECT_FALSE(nav.initial_plan().path.empty());
}

TEST(Navigator, DoorOfNinetyCentimetresStaysOpenWhereverItsEdgesFall) {
  // A wall with a 0.9 m door at random sub-cell offsets on a 0.1 m grid: the c-space keeps a
  // lane through it and D* Lite plans through the door for the 0.7 m wide chair.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> off(0.0, 0.1);
  const Aabb2 b{{0.0, 0.0}, {4.0, 4.0}};
  for (int trial = 0; trial < 6; ++trial) {
    const double y0 = 1.5 + off(rng), x = 2.0 + off(rng);
    World w;
    w.add_box({x, 0.5 * y0}, {0.1, y0});                            // wall below the door
    w.add_box({x, 0.5 * (y0 + 0.9 + 4.0)}, {0.1, 4.0 - y0 - 0.9});  // wall above it
    Navigator nav(w, b, 0.1, Footprint::rectangle(), Pose2(0.8, 2.0, 0), {3.5, 2.0},
                  std::make_unique<StillPlanner>(), sensor(), nav_params(1.0));
    const auto& path = nav.initial_plan().path;
    ASSERT_FALSE(path.empty()) << "trial " << trial;
    // The path crosses the wall's column inside the door, at least 0.37 m from both edges.
    bool through = false;
    for (const Cell& c : path) {
      const Vec2 p = nav.prior_grid().cell_center(c);
      if (std::abs(p.x() - x) <= 0.05) {
        through = true;
        EXPECT_GE(p.y() - y0, 0.37 - 1e-9);
        EXPECT_GE(y0 + 0.9 - p.y(), 0.37 - 1e-9);
      }
    }
    EXPECT_TRUE(through);
  }
}

TEST(Navigator, CspaceBlocksCentresWithinTheRadiusOfObstacles) {
  // Exact c-space: a cell is blocked iff an obstacle overlaps it or its centre is within the
  // inflation radius of one (randomised shapes against brute-force distances).
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-4.0, 4.0), ang(-kPi, kPi);
  World w;
  for (int k = 0; k < 4; ++k) {
    w.add_box({u(rng), u(rng)}, {0.6, 1.2}, ang(rng));
    w.add_circle({u(rng), u(rng)}, 0.4);
  }
  NavigatorParams p = nav_params(1.0);
  p.inflation_radius = 0.45;
  const Footprint dot = Footprint::circle(0.05);
  Pose2 start(0, 0, 0);
  while (w.collides(dot, start)) start.x += 0.37;
  Vec2 goal(5.5, 5.5);
  Navigator nav(w, kBounds, 0.25, dot, start, goal, std::make_unique<StillPlanner>(), sensor(), p);
  const OccupancyGrid& cs = nav.cspace_grid();
  const OccupancyGrid& raw = nav.prior_grid();
  for (int r = 0; r < cs.rows(); ++r) {
    for (int c = 0; c < cs.cols(); ++c) {
      const Vec2 m = cs.cell_center({r, c});
      // (A 1 mm probe: FCL's GJK is not accurate for far smaller spheres.)
      const double d = w.clearance(Footprint::circle(1e-3), Pose2(m.x(), m.y(), 0)) + 1e-3;
      if (std::abs(d - 0.45) < 1e-5) continue;
      const bool expected = raw.is_blocked({r, c}) || d <= 0.45;
      EXPECT_EQ(cs.is_blocked({r, c}), expected) << "cell " << to_string({r, c}) << " d " << d;
    }
  }
}

namespace {
// Drives straight ahead at full speed, whatever is there.
class StraightPlanner : public LocalPlanner {
 public:
  Command compute(const PlannerState&, const Vec2&, const World&) override { return {0.8, 0.0}; }
  std::string name() const override { return "straight"; }
  const PlannerParamsBase& base_params() const override { return base_; }
  PlannerParamsBase base_;
};
}  // namespace

TEST(Navigator, SafetyStopHoldsAPlannerThatWouldHitAKnownWall) {
  World w;
  w.add_box({0.0, 1.0}, {4.0, 0.4});  // known, across the way to the goal
  for (bool stop : {true, false}) {
    NavigatorParams p = nav_params(8.0);
    p.use_global_planner = false;
    p.safety_stop = stop;
    Navigator nav =
        make(w, Pose2(0, -3, kPi / 2), {0, 4}, std::make_unique<StraightPlanner>(), sensor(), p);
    const NavStatus status = nav.run();
    if (stop) {
      EXPECT_EQ(status, NavStatus::Timeout);
      int stops = 0;
      for (const NavSample& s : nav.samples()) {
        EXPECT_GT(s.clearance, 0.0);
        stops += s.safety_stop;
        if (s.safety_stop) {
          EXPECT_EQ(s.command.v, 0.0);
        }
      }
      EXPECT_GT(stops, 30);
      // Held within one step of the wall: 0.8 m/s * 0.1 s.
      EXPECT_LT(nav.samples().back().clearance, 0.08 + 1e-9);
    } else {
      EXPECT_EQ(status, NavStatus::Collision);
    }
  }
}

TEST(Navigator, SwitchesToTheNextWaypointOnceItIsInView) {
  // The way-points lead past a block's corner to a goal behind it. The chair (driving straight
  // north, ignoring them) sees the goal before it comes near the corner: with line-of-sight
  // switching it takes the goal as its way-point at once; without, only once it has passed the
  // corner.
  World w;
  w.add_box({2.5, 0.0}, {3.0, 2.0});
  for (bool los : {true, false}) {
    NavigatorParams p = nav_params(8.0);
    p.waypoint_radius = 0.25;
    p.cost_weight = 0.0;  // the way-points at the corner itself, as the test describes
    p.switch_on_line_of_sight = los;
    Navigator nav = make(w, Pose2(0, -3, kPi / 2), {2.5, 3.0}, std::make_unique<StraightPlanner>(),
                         sensor(), p);
    const std::vector<Vec2> wps = nav.initial_plan().waypoints;
    ASSERT_EQ(wps.size(), 2u);
    nav.run();
    const auto& s = nav.samples();
    const auto it =
        std::find_if(s.begin(), s.end(), [](const NavSample& x) { return x.waypoint_index == 1; });
    if (los) {
      ASSERT_NE(it, s.end());
      EXPECT_GT((it->pose.position() - wps[0]).norm(), 2 * p.waypoint_radius);
      // At the switch the straight lane to the goal is in sight and leaves room for the chair
      // (distances sampled every centimetre); one step earlier it was not.
      auto lane = [&](const Vec2& a) {
        double d = kInf;
        for (int k = 0; k <= 1000; ++k) {
          const Vec2 q = a + (wps[1] - a) * (k / 1000.0);
          d = std::min(d, w.clearance(Footprint::circle(1e-3), Pose2(q.x(), q.y(), 0)) + 1e-3);
        }
        return d;
      };
      const double r = nav.inflation_radius();
      EXPECT_TRUE(line_of_sight(nav.cspace_grid(), it->pose.position(), wps[1]));
      EXPECT_GE(lane(it->pose.position()), r - 1e-3);
      const Vec2 before = (it - 1)->pose.position();
      EXPECT_TRUE(!line_of_sight(nav.cspace_grid(), before, wps[1]) || lane(before) < r + 1e-3);
    } else {
      // Only once it has passed the corner way-point, within twice the radius.
      ASSERT_NE(it, s.end());
      EXPECT_LE((it->pose.position() - wps[0]).norm(), 2 * p.waypoint_radius);
      EXPECT_GE((it->pose.position() - wps[0]).dot(wps[0] - Vec2(0, -3)), 0.0);
    }
  }
}

TEST(Navigator, WaypointLookaheadSteersToThePointThatFarAlongTheWaypoints) {
  // Around a block's corner: at every step the target handed to the local planner lies
  // waypoint_lookahead along the polyline chair -> current way-point -> the rest (the last
  // way-point when less is left), or, where that point is hidden behind the corner, nearer
  // along the polyline but past the current way-point only while in view; and it moves without
  // the jump a way-point switch makes.
  World w;
  w.add_box({2.5, 0.0}, {3.0, 2.0});
  for (const double L : {0.0, 1.5}) {
    NavigatorParams p = nav_params(20.0);
    p.waypoint_lookahead = L;
    p.cost_weight = 0.0;
    Navigator nav =
        make(w, Pose2(0, -3, kPi / 2), {2.5, 3.0}, std::make_unique<PursuitPlanner>(), sensor(), p);
    EXPECT_EQ(nav.run(), NavStatus::Reached) << nav.reason();
    const std::vector<Vec2> wps = nav.initial_plan().waypoints;
    ASSERT_GE(wps.size(), 2u);
    double largest_jump = 0.0;
    int hidden = 0;
    const auto& s = nav.samples();
    for (std::size_t k = 0; k + 1 < s.size(); ++k) {
      const NavSample& x = s[k];
      const Vec2 chair = x.pose.position();
      if (L == 0.0) {
        EXPECT_EQ(x.waypoint, wps[x.waypoint_index]) << k;
      } else {
        // The carrot's arc length along the polyline from the chair, and that it lies on it.
        Vec2 from = chair;
        double arc = 0.0, found = -1.0;
        for (std::size_t i = x.waypoint_index; i < wps.size() && found < 0.0; ++i) {
          const Vec2 seg = wps[i] - from;
          const double len = seg.norm();
          const double t =
              len > 0.0 ? std::clamp((x.waypoint - from).dot(seg) / (len * len), 0.0, 1.0) : 0.0;
          if ((from + t * seg - x.waypoint).norm() < 1e-9) found = arc + t * len;
          arc += len;
          from = wps[i];
        }
        ASSERT_GE(found, 0.0) << "step " << k << ": the carrot is off the polyline";
        const double to_current = (wps[x.waypoint_index] - chair).norm();
        const bool goal_near = arc < L;
        if (found < L - 1e-9 && !(goal_near && x.waypoint == wps.back())) {
          // Nearer than L: only where the point L along is hidden, never nearer than the
          // current way-point, and what it steers to is in view.
          ++hidden;
          EXPECT_GE(found, to_current - 1e-9) << k;
          EXPECT_TRUE(line_of_sight(nav.cspace_grid(), chair, x.waypoint)) << k;
        } else {
          EXPECT_NEAR(found, std::min(L, arc), 1e-9) << k;
        }
      }
      if (k > 0) largest_jump = std::max(largest_jump, (x.waypoint - s[k - 1].waypoint).norm());
    }
    // A switch moves a bare way-point target by metres; the carrot moves by decimetres a
    // step, a switch included.
    if (L > 0.0) {
      EXPECT_LT(largest_jump, 0.8);
      EXPECT_GT(hidden, 0) << "the corner never hid the point L along";
    } else {
      EXPECT_GT(largest_jump, 1.0);
    }
  }
}

TEST(Navigator, SensedBoxesNeverOverlapTheChairWhereItStands) {
  // On a 1 m grid a sensed cell is wider than the gap between the chair and an unknown post
  // beside its way: the box covering that cell would overlap the chair, so a small box at the
  // hit point stands in for it.
  World w;
  w.add_circle({0.45, 0.0}, 0.1, /*known=*/false);  // 5 cm beside the chair's side
  NavigatorParams p = nav_params(10.0);
  p.use_global_planner = false;
  p.safety_stop = false;
  SensorParams s = sensor(0.6);  // first sees the post from inside the post's cell
  s.field_of_view = 2 * kPi;
  Navigator nav(w, Aabb2{{-6.5, -6.5}, {6.5, 6.5}}, 1.0, Footprint::circle(0.3),
                Pose2(0, -4, kPi / 2), {0, 4}, std::make_unique<StraightPlanner>(), s, p);
  std::size_t seen = 0;
  bool small = false;
  while (nav.status() == NavStatus::Running) {
    const World& pw = nav.perceived_world();
    for (std::size_t i = seen; i < pw.size(); ++i) {
      EXPECT_GT(pw.distance_to(static_cast<int>(i), nav.footprint(), nav.pose()).distance, 0.0);
      small = small || pw.obstacle(static_cast<int>(i)).size.x() < 0.1;
    }
    seen = pw.size();
    nav.step();
  }
  EXPECT_EQ(nav.status(), NavStatus::Reached);
  EXPECT_GT(seen, 0u);
  EXPECT_TRUE(small);
}

namespace chairnav {
namespace {

// A known wall across y = 0.5 with a door of `door` [m] centred on x = 0.
World door_world(double door) {
  World w;
  const double half = 0.5 * door;
  w.add_box({-3.5 - half, 0.5}, {7.0, 0.2});
  w.add_box({3.5 + half, 0.5}, {7.0, 0.2});
  return w;
}

NavigatorParams fine_params() {
  NavigatorParams p = nav_params(120.0);
  p.goal_tolerance = 0.3;
  return p;
}

TEST(Navigator, TracksTheFootprintPathThroughATightDoor) {
  // The 1.1 x 0.7 m chair starts facing away from a 0.9 m door: the footprint path pivots,
  // swings wide and passes the door straight; the pursuit planner (which ignores obstacles)
  // drives only in the open, the tracker through the door.
  const World w = door_world(0.9);
  Navigator nav(w, kBounds, 0.05, Footprint::rectangle(), Pose2(-2.0, -2.5, kPi), {0.5, 3.0},
                std::make_unique<PursuitPlanner>(), sensor(), fine_params());
  EXPECT_EQ(nav.run(), NavStatus::Reached) << nav.core().reason();
  std::size_t tracked = 0;
  double min_y_tracked = 1e9;
  for (const NavSample& s : nav.samples()) {
    if (!s.tracked) continue;
    ++tracked;
    min_y_tracked = std::min(min_y_tracked, std::abs(s.pose.y - 0.5));
  }
  EXPECT_GT(tracked, 0u);
  EXPECT_LT(min_y_tracked, 0.1);  // it was tracking in the door itself
  expect_within_limits(nav);
  for (const NavSample& s : nav.samples()) EXPECT_GT(s.clearance, 0.0);
  // A passenger's ride (the chair's own limits are unbounded here): while tracking, the speed
  // changes by at most tight_acceleration per second, or drops to 0 from a crawl to turn on the
  // spot (the approach to a pivot: 0.8/s times the 0.1 m pivot reach, a step before; a pivot
  // made is not made again when the heading drifts after it, RefinedPath::pivot_made), or
  // faster only to keep the lateral acceleration v w within tight_acceleration on a sharp arc.
  const NavigatorParams p = fine_params();
  const double a = p.tight_acceleration, dv = a * p.dt;
  const auto& s = nav.samples();
  int stops = 0, sharp = 0;
  for (std::size_t k = 1; k < s.size(); ++k) {
    if (!s[k].tracked || s[k].safety_stop) continue;
    const Command& c = s[k].command;
    const double change = c.v - s[k - 1].command.v;
    if (c.v == 0.0) {
      stops += s[k - 1].command.v > 0.0;
      EXPECT_LE(s[k - 1].command.v, 0.1 + 1e-12) << k;
    } else if (std::abs(change) > dv + 1e-12) {
      ++sharp;
      EXPECT_LT(change, 0.0) << k;
      EXPECT_LE(std::abs(c.v * c.w), a + 1e-9) << k;
    }
  }
  EXPECT_GT(stops, 0);  // it did turn on the spot on the way
  EXPECT_LE(sharp, 3);
}

TEST(Navigator, ALongSearchRunsInSlicesWhileTheChairBrakesToWhereItStarts) {
  // The wall with the 0.9 m door is not on the prior map: the chair drives north toward it, the
  // sensor finds it, and the search through the door (thousands of expansions) goes on over
  // several steps at a share of 200 expansions per step (9 700 in all). Meanwhile the chair brakes
  // at tight_acceleration (never faster, never backwards) and stands still once stopped; the run
  // arrives as with whole searches.
  World w;
  w.add_box({-3.95, 0.5}, {7.0, 0.2}, 0.0, /*known=*/false);
  w.add_box({3.95, 0.5}, {7.0, 0.2}, 0.0, /*known=*/false);
  NavigatorParams p = fine_params();
  p.search_budget = 200;
  Navigator nav(w, kBounds, 0.05, Footprint::rectangle(), Pose2(0.8, -3.5, kPi / 2), {0.8, 3.0},
                std::make_unique<PursuitPlanner>(), sensor(), p);
  EXPECT_EQ(nav.run(), NavStatus::Reached) << nav.core().reason();
  const auto& s = nav.samples();
  const double dv = p.tight_acceleration * p.dt;
  int searching = 0, braking = 0;
  for (std::size_t k = 1; k < s.size(); ++k) {
    if (!s[k].searching) continue;
    ++searching;
    const Command& c = s[k].command;
    const Command& last = s[k - 1].command;
    EXPECT_GE(c.v, 0.0) << k;
    EXPECT_LE(c.v, last.v + 1e-12) << k;  // never speeds up
    if (!s[k].safety_stop) {
      EXPECT_GE(c.v, last.v - dv - 1e-12) << k;  // gently, bumper aside
    }
    braking += c.v < last.v;
    if (last.v == 0.0) {
      EXPECT_EQ(c.v, 0.0) << k;
    }
  }
  EXPECT_GT(searching, 0);
  EXPECT_GT(braking, 0);  // it was driving when a search ran long
  expect_within_limits(nav);
  for (const NavSample& q : s) EXPECT_GT(q.clearance, 0.0);
  // The same run with every search whole arrives too, without a step of searching.
  p.search_budget = 0;
  Navigator whole(w, kBounds, 0.05, Footprint::rectangle(), Pose2(0.8, -3.5, kPi / 2), {0.8, 3.0},
                  std::make_unique<PursuitPlanner>(), sensor(), p);
  EXPECT_EQ(whole.run(), NavStatus::Reached) << whole.core().reason();
  for (const NavSample& q : whole.samples()) EXPECT_FALSE(q.searching);
}

TEST(Navigator, NoPathOnTheInflatedGridIsCheckedWithTheTrueOutline) {
  // An inflation radius wider than half the door closes it for D* Lite, but the chair's outline
  // passes: the chair follows the footprint search's path.
  NavigatorParams p = fine_params();
  p.inflation_radius = 0.5;
  Navigator wide(door_world(0.9), kBounds, 0.05, Footprint::rectangle(), Pose2(0.0, -2.0, kPi / 2),
                 {0.0, 2.5}, std::make_unique<PursuitPlanner>(), sensor(), p);
  EXPECT_EQ(wide.run(), NavStatus::Reached) << wide.core().reason();
  // A door narrower than the chair: no_path, and the reason says the outline search agrees.
  Navigator narrow(door_world(0.6), kBounds, 0.05, Footprint::rectangle(),
                   Pose2(0.0, -2.0, kPi / 2), {0.0, 2.5}, std::make_unique<PursuitPlanner>(),
                   sensor(), p);
  EXPECT_EQ(narrow.core().status(), NavStatus::NoPath);
  EXPECT_NE(narrow.core().reason().find("the footprint search finds none either"),
            std::string::npos)
      << narrow.core().reason();
}

}  // namespace
}  // namespace chairnav
