#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <new>
#include <random>
#include <string>
#include <vector>

#include "chairnav/dwa_planner.hpp"
#include "chairnav/errors.hpp"
#include "chairnav/local_planner.hpp"
#include "chairnav/potential_field_planner.hpp"
#include "chairnav/pso_planner.hpp"
#include "chairnav/pure_pursuit_planner.hpp"
#include "test_support.hpp"

// Counts heap allocations so a test can check that the PSO control step allocates nothing.
#include "allocation_counter.hpp"

using namespace chairnav;
using chairnav::testing::expect_throws_with;
using chairnav::testing::g_allocations;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

// A world of random boxes, discs and triangles around the origin, none covering `keep_free`.
World random_world(std::mt19937& rng, int n, double half_extent, const Vec2& keep_free,
                   double free_radius) {
  return chairnav::testing::random_obstacles(rng, n, half_extent, keep_free, free_radius, 0.6, 0.6);
}

// The lowest Eq. (10) value on a dense grid over the planner's window (after prepare()).
double grid_minimum(const PsoPlanner& planner, int n, Command* arg = nullptr,
                    const CommandWindow* window = nullptr) {
  const CommandWindow& win = window ? *window : planner.window();
  double best = kInf;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const Command c{win.v_min + (win.v_max - win.v_min) * i / (n - 1),
                      win.w_min + (win.w_max - win.w_min) * j / (n - 1)};
      const double f = planner.evaluate(c).fitness;
      if (f < best) {
        best = f;
        if (arg) *arg = c;
      }
    }
  }
  return best;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// CommandWindow and LocalClearance

TEST(CommandWindow, IntersectsVelocityAndAccelerationLimits) {
  UnicycleLimits lim;  // 0.8 m/s, 1.5 rad/s, no acceleration limits
  CommandWindow full = CommandWindow::around(lim, {0.3, 0.2}, 0.1);
  EXPECT_EQ(full.v_min, 0.0);
  EXPECT_EQ(full.v_max, 0.8);
  EXPECT_EQ(full.w_min, -1.5);
  EXPECT_EQ(full.w_max, 1.5);
  lim.max_linear_acceleration = 1.0;
  lim.max_angular_acceleration = 2.0;
  CommandWindow w = CommandWindow::around(lim, {0.75, -1.4}, 0.1);
  EXPECT_NEAR(w.v_min, 0.65, 1e-12);
  EXPECT_EQ(w.v_max, 0.8);
  EXPECT_EQ(w.w_min, -1.5);
  EXPECT_NEAR(w.w_max, -1.2, 1e-12);
  // A last command outside the limits is clamped first (as Unicycle::limit does).
  CommandWindow out = CommandWindow::around(lim, {-1.0, 9.0}, 0.1);
  EXPECT_EQ(out.v_min, 0.0);
  EXPECT_NEAR(out.v_max, 0.1, 1e-12);
  EXPECT_NEAR(out.w_min, 1.3, 1e-12);
  EXPECT_EQ(out.w_max, 1.5);
  // Comfort limits narrow it further.
  CommandWindow comfy = CommandWindow::around(lim, {0.4, 0.0}, 0.1, 0.05, 0.1);
  EXPECT_NEAR(comfy.v_min, 0.35, 1e-12);
  EXPECT_NEAR(comfy.v_max, 0.45, 1e-12);
  EXPECT_NEAR(comfy.w_max, 0.1, 1e-12);
  EXPECT_TRUE(comfy.contains({0.4, 0.05}));
  EXPECT_FALSE(comfy.contains({0.5, 0.0}));
  expect_throws_with(
      [&] {
        CommandWindow::around(lim, {std::nan(""), 0.0}, 0.1);
      },
      "last_command.v must be finite, got nan");
}

TEST(LocalClearance, AnalyticDistancesMatchFclForRandomScenes) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const Footprint& fp :
       {Footprint::circle(0.45), Footprint::rectangle(), Footprint::rectangle(0.9, 0.6, -0.1)}) {
    int separated = 0, overlapping = 0;
    for (int scene = 0; scene < 40; ++scene) {
      World w = random_world(rng, 8, 3.0, Vec2(10, 10), 0.0);
      LocalClearance analytic(fp, ClearanceBackend::Analytic);
      LocalClearance fcl(fp, ClearanceBackend::Fcl);
      const Aabb2 everything = square_region(Vec2::Zero(), kInf);
      analytic.gather(w, everything, Vec2::Zero());
      fcl.gather(w, everything, Vec2::Zero());
      ASSERT_EQ(analytic.gathered(), w.size());
      for (int q = 0; q < 25; ++q) {
        const Pose2 p(2.5 * u(rng), 2.5 * u(rng), kPi * u(rng));
        const double ref = w.clearance(fp, p);
        const double a = analytic.clearance(p);
        const double b = fcl.clearance(p);
        if (ref > 1e-6) {
          ++separated;
          EXPECT_NEAR(a, ref, 1e-6);
          EXPECT_NEAR(b, ref, 1e-6);
        } else if (ref < -1e-6) {
          ++overlapping;
          EXPECT_LE(a, 0.0);
          EXPECT_LE(b, 0.0);
        }
        // Per obstacle, with nearest points, against World::distance_to.
        const std::size_t k = static_cast<std::size_t>(q) % analytic.gathered();
        const DistanceResult da = analytic.distance_to(k, p);
        const DistanceResult dr = w.distance_to(analytic.obstacle_index(k), fp, p);
        EXPECT_EQ(da.obstacle, dr.obstacle);
        if (dr.distance > 1e-6) {
          EXPECT_NEAR(da.distance, dr.distance, 1e-6);
          EXPECT_NEAR((da.point_on_footprint - da.point_on_obstacle).norm(), da.distance, 1e-9);
          // FCL's GJK nearest points are accurate to ~1e-4 m; ours are exact.
          EXPECT_NEAR((da.point_on_obstacle - dr.point_on_obstacle).norm(), 0.0, 1e-3);
        } else if (dr.distance < -1e-6) {
          EXPECT_LE(da.distance, 0.0);
        }
      }
    }
    EXPECT_GT(separated, 400);
    EXPECT_GT(overlapping, 20);
  }
}

TEST(LocalClearance, GatherRegionAndCapLimitWhatIsSeen) {
  World w;
  w.add_box({3.0, 0.0}, {1.0, 1.0});    // 2.5 m ahead of the origin
  w.add_circle({0.0, -1.5}, 0.5);       // 1.0 m to the right
  w.add_box({20.0, 20.0}, {1.0, 1.0});  // far away
  const Footprint disc = Footprint::circle(0.4);
  LocalClearance lc(disc);
  lc.gather(w, square_region(Vec2::Zero(), 5.0), Vec2::Zero());
  EXPECT_EQ(lc.gathered(), 2u);
  EXPECT_EQ(lc.obstacle_index(0), 1);  // nearest first
  const Pose2 origin(0, 0, 0);
  EXPECT_NEAR(lc.clearance(origin), 0.6, 1e-12);
  EXPECT_NEAR(lc.clearance(origin, 0.61), 0.6, 1e-12);
  EXPECT_EQ(lc.clearance(origin, 0.6), kInf);  // nothing strictly nearer than the cap
  EXPECT_NEAR(lc.clearance(Pose2(2.0, 0.0, 1.0)), 0.1, 1e-12);
  expect_throws_with([&] { lc.obstacle_index(2); },
                     "gathered obstacle 2 is out of range for 2 gathered");
}

TEST(LocalClearance, ArcCheckFindsTheFirstContactOnStraightLinesAndTurns) {
  World w;
  w.add_box({3.0, 0.0}, {0.2, 4.0});  // a wall, its face at x = 2.9
  const Footprint disc = Footprint::circle(0.4);
  LocalClearance lc(disc);
  lc.gather(w, square_region(Vec2::Zero(), 10.0), Vec2::Zero());
  // Straight at the wall at 0.5 m/s: contact with a 0.1 m margin when x + 0.4 = 2.8.
  ArcCheck hit = lc.check_arc(Pose2(0, 0, 0), 0.5, 0.0, 10.0, {0.1});
  EXPECT_TRUE(hit.collision);
  EXPECT_NEAR(hit.time, 2.4 / 0.5, 1e-3 / 0.5 + 1e-9);  // contact declared within 1 mm
  EXPECT_LE(hit.queries, 64);
  // Parallel to the wall: free, and the check stops once nothing is within reach.
  ArcCheck free = lc.check_arc(Pose2(0, 0, kPi / 2), 0.5, 0.0, 4.0, {0.1});
  EXPECT_FALSE(free.collision);
  EXPECT_EQ(free.time, 4.0);
  EXPECT_NEAR(free.min_clearance, 2.5, 1e-12);
  // A rectangle turning on the spot next to the wall sweeps its front corners into it.
  const Footprint chair = Footprint::rectangle(1.1, 0.7, 0.3);
  LocalClearance rect(chair);
  rect.gather(w, square_region(Vec2::Zero(), 10.0), Vec2::Zero());
  const Pose2 beside(2.0, 0.0, kPi / 2);  // clear by 0.55 m, but its corners reach 0.89 m
  EXPECT_GT(rect.clearance(beside), 0.5);
  ArcCheck spin = rect.check_arc(beside, 0.0, -1.0, kPi, {0.0});
  EXPECT_TRUE(spin.collision);
  // The first contact: the front-right corner (0.85, -0.35) reaches x = 2.9 at that angle.
  const double r = std::hypot(0.85, 0.35), phi0 = std::atan2(-0.35, 0.85);
  // corner x(t) = 2 + r cos(pi/2 + phi0 - t) = 2.9
  const double t_contact = kPi / 2 + phi0 - std::acos(0.9 / r);
  // Declared within 1 mm of contact, which the corner approaches at a shallow angle.
  EXPECT_LE(spin.time, t_contact + 1e-9);
  EXPECT_GT(spin.time, t_contact - 0.02);
  EXPECT_LE(w.clearance(chair, Unicycle::step_exact(beside, 0.0, -1.0, spin.time)), 1e-3 + 1e-9);
}

TEST(LocalClearance, ArcCheckAgreesWithDenseSamplingOnRandomArcs) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Footprint chair = Footprint::rectangle();
  int collisions = 0, free = 0;
  for (int trial = 0; trial < 300; ++trial) {
    World w = random_world(rng, 12, 3.0, Vec2::Zero(), 1.0);
    LocalClearance lc(chair);
    lc.gather(w, square_region(Vec2::Zero(), kInf), Vec2::Zero());
    const Pose2 start(0.0, 0.0, kPi * u(rng));
    if (w.clearance(chair, start) <= 0.05) continue;
    const double v = 0.4 * (1 + u(rng)), om = 1.5 * u(rng), T = 2.0;
    const ArcCheck arc = lc.check_arc(start, v, om, T, {0.05});
    // Reference: the clearance sampled every millisecond along the arc.
    double first = kInf;
    for (int k = 0; k <= 2000; ++k) {
      const double t = T * k / 2000;
      if (w.clearance(chair, Unicycle::step_exact(start, v, om, t)) <= 0.05) {
        first = t;
        break;
      }
    }
    if (arc.collision) {
      ++collisions;
      // Never later than the sampled contact; earlier only by the contact tolerance.
      EXPECT_LE(arc.time, first + 1e-3) << trial;
      if (arc.queries < 64) {  // else: the query budget ran out on a skimming arc (conservative)
        const Pose2 at = Unicycle::step_exact(start, v, om, arc.time);
        EXPECT_LE(w.clearance(chair, at), 0.05 + 2e-3) << trial;
      }
    } else {
      ++free;
      EXPECT_EQ(first, kInf) << trial;
    }
  }
  EXPECT_GT(collisions, 40);
  EXPECT_GT(free, 40);
}

TEST(LocalClearance, ArcCheckWithSlackAndAnyContactStaysSafe) {
  // The PSO's settings: stop at any contact, let the clearance dip up to `slack` below the margin
  // between checked poses. A free verdict must keep margin - slack everywhere; a collision must
  // be a real pose within the margin.
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Footprint chair = Footprint::rectangle();
  const double margin = 0.05, slack = 0.025;
  int collisions = 0, free = 0;
  for (int trial = 0; trial < 200; ++trial) {
    World w = random_world(rng, 12, 3.0, Vec2::Zero(), 1.0);
    LocalClearance lc(chair);
    lc.gather(w, square_region(Vec2::Zero(), kInf), Vec2::Zero());
    const Pose2 start(0.0, 0.0, kPi * u(rng));
    if (w.clearance(chair, start) <= margin) continue;
    const double v = 0.4 * (1 + u(rng)), om = 1.5 * u(rng), T = 1.5;
    const double hint = trial % 2 ? T * (0.5 + 0.5 * u(rng)) : std::nan("");
    const ArcCheck arc =
        lc.check_arc(start, v, om, T, {margin, std::nan(""), kInf, 64, 0.0, false, hint, slack});
    double lowest = kInf;
    for (int k = 0; k <= 1500; ++k) {
      const Pose2 p = Unicycle::step_exact(start, v, om, T * k / 1500);
      lowest = std::min(lowest, w.clearance(chair, p));
    }
    if (arc.collision) {
      ++collisions;
      if (arc.queries < 64) {
        const Pose2 at = Unicycle::step_exact(start, v, om, arc.time);
        EXPECT_LE(w.clearance(chair, at), margin + 2e-3) << trial;
      }
    } else {
      ++free;
      EXPECT_GE(lowest, margin - slack - 1e-3) << trial;
    }
  }
  EXPECT_GT(collisions, 40);
  EXPECT_GT(free, 40);
}

TEST(LocalClearance, SweepRateBoundsEveryFootprintPointsSpeed) {
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const Footprint& fp :
       {Footprint::rectangle(), Footprint::circle(0.4), Footprint::rectangle(0.8, 0.6, -0.2)}) {
    LocalClearance lc(fp);
    for (int trial = 0; trial < 200; ++trial) {
      const double v = 0.8 * u(rng), w = 1.5 * u(rng);
      const double rate = lc.sweep_rate(v, w);
      EXPECT_LE(rate, std::abs(v) + fp.bounding_radius() * std::abs(w) + 1e-12);
      // Numerical speed of the corners (or rim points) over a short interval never exceeds it,
      // and the fastest one reaches it.
      double fastest = 0.0;
      const double dt = 1e-6;
      for (int k = 0; k < 64; ++k) {
        const double a = 2 * kPi * k / 64;
        Vec2 b;
        if (fp.shape() == Footprint::Shape::Circle) {
          b = fp.radius() * Vec2(std::cos(a), std::sin(a));
        } else {
          b = Vec2(fp.offset() + 0.5 * fp.length() * (k % 2 ? 1 : -1),
                   0.5 * fp.width() * (k % 4 < 2 ? 1 : -1));
        }
        const Pose2 p0(0, 0, 0), p1 = Unicycle::step_exact(p0, v, w, dt);
        fastest = std::max(fastest, (p1.transform(b) - p0.transform(b)).norm() / dt);
      }
      EXPECT_LE(fastest, rate + 1e-6);
      EXPECT_GE(fastest, rate - 1e-2 * (std::abs(v) + std::abs(w)));
    }
  }
}

// ---------------------------------------------------------------------------------------------
// PSO planner

TEST(PsoPlanner, FreeSpaceWaypointAheadGivesZeroTurnAndTheEq10Speed) {
  // Paper preset: one Euler period, d_f = (D - v dt)^2, heading alpha2 |w| dt, no obstacles;
  // the minimiser is w = 0 and v = min(v_max, D / dt), with fitness alpha1 (D - v dt)^2. The
  // paper's undamped swarm gets there less precisely than the default constriction swarm.
  const PsoParams paper = PsoParams::paper();
  for (const double D : {5.0, 0.05}) {
    PsoPlanner pso(paper, Footprint::circle(0.4));
    World empty;
    const Command c = pso.compute({Pose2(1.0, 2.0, 0.5), {}},
                                  Vec2(1.0 + D * std::cos(0.5), 2.0 + D * std::sin(0.5)), empty);
    const double v_star = std::min(0.8, D / 0.1);
    const double f_star = paper.alpha1 * std::pow(D - v_star * 0.1, 2);
    EXPECT_NEAR(c.w, 0.0, 1e-2) << D;
    EXPECT_NEAR(c.v, v_star, D > 1 ? 1e-12 : 0.05) << D;  // at the bound the clamp (6) is exact
    EXPECT_TRUE(pso.diagnostics().feasible);
    EXPECT_NEAR(pso.diagnostics().fitness, f_star, 1e-4) << D;
    EXPECT_NEAR(pso.diagnostics().fitness,
                paper.alpha1 * std::pow(D - c.v * 0.1, 2) + paper.alpha2 * std::abs(c.w) * 0.1,
                1e-9);
  }
  // Default: the 1.5 s exact-arc prediction; v = min(v_max, D / T), w = 0 (the comfort caps off:
  // they only narrow the window, checked below).
  PsoParams improved;
  improved.comfort_max_dv = kInf;
  improved.max_lateral_acceleration = kInf;
  improved.comfort_max_jerk = kInf;
  for (const double D : {5.0, 0.6}) {
    PsoPlanner pso(improved, Footprint::rectangle());
    World empty;
    const Command c = pso.compute({Pose2(0, 0, 0), {0.8, 0.0}}, Vec2(D, 0.0), empty);
    const double v_star = std::min(0.8, D / 1.5);
    EXPECT_NEAR(c.w, 0.0, 1e-3) << D;
    EXPECT_NEAR(c.v, v_star, 5e-3) << D;
    // The swarm stops once 5 iterations bring nothing: within 2 cm of the end point (f <= 1e-3).
    EXPECT_NEAR(pso.diagnostics().fitness, improved.alpha1 * std::pow(D - 1.5 * v_star, 2), 1e-3);
    EXPECT_LE(pso.diagnostics().iterations, 30);
  }
  // With the default comfort caps, from 0.8 m/s it slows toward v*: from steady driving by
  // J dt^2 (the jerk limit), already braking at 0.5 m/s^2 by 0.05 m/s per step (the cap).
  const PsoParams d;
  PsoPlanner comfy(d, Footprint::rectangle());
  World empty;
  Command c = comfy.compute({Pose2(0, 0, 0), {0.8, 0.0}, 0.0}, Vec2(0.6, 0.0), empty);
  EXPECT_NEAR(c.v, 0.8 - d.comfort_max_jerk * d.dt * d.dt, 1e-9);
  c = comfy.compute({Pose2(0, 0, 0), {0.8, 0.0}, -0.5}, Vec2(0.6, 0.0), empty);
  EXPECT_NEAR(c.v, 0.75, 1e-9);
}

TEST(PsoPlanner, BestFitnessMatchesADenseGridSearchOverManyRandomStates) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const PsoParams presets[] = {PsoParams{}, PsoParams::paper()};
  for (int preset = 0; preset < 2; ++preset) {
    PsoParams params = presets[preset];
    params.swarm.seed = 5;
    if (preset == 0) {
      params.limits.max_linear_acceleration = 2.0;
      params.limits.max_angular_acceleration = 4.0;
    }
    double worst = 0.0;
    int compared = 0;
    for (int trial = 0; trial < 60; ++trial) {
      const Footprint fp = trial % 2 ? Footprint::rectangle() : Footprint::circle(0.45);
      PsoPlanner pso(params, fp);
      World w = random_world(rng, 15, 4.0, Vec2::Zero(), 1.2);
      const PlannerState state{Pose2(0.2 * u(rng), 0.2 * u(rng), kPi * u(rng)),
                               {0.4 * (1 + u(rng)), 1.5 * u(rng)}};
      const Vec2 wp(4.0 * u(rng), 4.0 * u(rng));
      pso.compute(state, wp, w);
      const double found = pso.diagnostics().fitness;
      pso.prepare(state, wp, w);
      const double grid = grid_minimum(pso, 121);
      if (!std::isfinite(grid)) continue;
      ++compared;
      ASSERT_TRUE(std::isfinite(found)) << trial;
      const double gap = (found - grid) / std::max(1.0, std::abs(grid));
      worst = std::max(worst, gap);
      EXPECT_LT(gap, preset == 0 ? 2e-3 : 2e-2) << "preset " << preset << " trial " << trial;
    }
    EXPECT_GT(compared, 50);
    RecordProperty(preset == 0 ? "default_worst_gap" : "paper_worst_gap", std::to_string(worst));
  }
}

TEST(PsoPlanner, EveryCommandRespectsTheLimitsAndTheAccelerationWindow) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  PsoParams params;
  params.swarm.particles = 30;
  params.swarm.iterations = 10;
  params.limits = {0.6, 1.2, 0.8, 2.5};
  params.comfort_max_dv = 0.05;
  PsoParams paper = PsoParams::paper();
  paper.swarm.particles = 30;
  paper.swarm.iterations = 10;
  paper.limits = params.limits;
  for (const PsoParams& p : {params, paper}) {
    PsoPlanner pso(p, Footprint::rectangle());
    for (int trial = 0; trial < 300; ++trial) {
      World w = random_world(rng, 10, 3.0, Vec2::Zero(), trial % 3 == 0 ? 0.0 : 1.0);
      const Command last{1.0 * u(rng) + 0.3, 2.0 * u(rng)};  // sometimes outside the limits
      const PlannerState state{Pose2(0, 0, kPi * u(rng)), last};
      const Command c = pso.compute(state, Vec2(3 * u(rng), 3 * u(rng)), w);
      const Command prev = Unicycle(p.limits).clamp(last);
      EXPECT_GE(c.v, 0.0);
      EXPECT_LE(c.v, 0.6);
      EXPECT_LE(std::abs(c.w), 1.2);
      EXPECT_LE(std::abs(c.v - prev.v), 0.8 * 0.1 + 1e-12);
      EXPECT_LE(std::abs(c.w - prev.w), 2.5 * 0.1 + 1e-12);
      if (pso.diagnostics().feasible) {
        EXPECT_LE(std::abs(c.v - prev.v), p.comfort_max_dv + 1e-12);
        EXPECT_LE(std::abs(c.w - prev.w), p.comfort_max_dw + 1e-12);
      }
    }
  }
}

TEST(PsoPlanner, TheJerkLimitKeepsTheAccelerationNearTheLastOne) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  PsoParams p;
  p.swarm.particles = 30;
  p.swarm.iterations = 10;
  const double J = p.comfort_max_jerk, dt = p.dt, vm = p.limits.max_linear_velocity;
  const double amax = p.comfort_max_dv / dt;
  PsoPlanner pso(p, Footprint::rectangle());
  int limited = 0, relaxed = 0;
  for (int trial = 0; trial < 400; ++trial) {
    World w = random_world(rng, 10, 3.0, Vec2::Zero(), trial % 3 == 0 ? 0.0 : 1.0);
    const double v0 = 0.5 * vm * (u(rng) + 1.0);
    const double a0 = amax * u(rng);
    const PlannerState state{Pose2(0, 0, kPi * u(rng)), {v0, 0.5 * u(rng)}, a0};
    const Command c = pso.compute(state, Vec2(3 * u(rng), 3 * u(rng)), w);
    if (!pso.diagnostics().feasible || pso.diagnostics().rotating) continue;
    EXPECT_LE(std::abs(c.v - v0), p.comfort_max_dv + 1e-12);  // the comfort window holds anyway
    if (pso.diagnostics().jerk_relaxed) {
      ++relaxed;
      continue;
    }
    ++limited;
    // Within J dt of the last acceleration and no faster than the jerk can take back before
    // v_max or 0 (where those two disagree, the bound nearer the last acceleration), inside
    // the comfort window (a bound outside it gives the window's edge nearest it).
    const double a_lo = std::max(a0 - J * dt, -std::sqrt(2.0 * J * v0));
    const double a_hi = std::max(a_lo, std::min(a0 + J * dt, std::sqrt(2.0 * J * (vm - v0))));
    const double v_lo = std::max(0.0, v0 - amax * dt), v_hi = std::min(vm, v0 + amax * dt);
    EXPECT_GE(c.v, std::clamp(v0 + a_lo * dt, v_lo, v_hi) - 1e-9) << trial;
    EXPECT_LE(c.v, std::clamp(v0 + a_hi * dt, v_lo, v_hi) + 1e-9) << trial;
  }
  EXPECT_GT(limited, 200);
  RecordProperty("relaxed", std::to_string(relaxed));
}

// The planner driving a chair on `world` toward `wp` period by period, as the navigator does:
// each step is given the last command and its acceleration.
struct ClosedLoop {
  PsoPlanner& pso;
  const World& world;
  Pose2 pose{0, 0, 0};
  Command last{};
  double a_last{0.0};
  // One period; returns the command.
  Command step(const Vec2& wp) {
    const Command c = pso.compute({pose, last, a_last}, wp, world);
    pose = Unicycle(pso.params().limits).step(pose, c, pso.params().dt);
    a_last = (c.v - last.v) / pso.params().dt;
    last = c;
    return c;
  }
};

TEST(PsoPlanner, JerkLimitedDrivingAcceleratesAndStopsWithinTheJerk) {
  // Open floor, a way-point 6 m ahead: the speed rises to the top and falls to the stop with the
  // acceleration changing by at most J dt per step (the window at v_max and 0 tapers).
  const PsoParams p;
  PsoPlanner pso(p, Footprint::rectangle());
  const World empty;
  ClosedLoop loop{pso, empty};
  double worst = 0.0, top = 0.0;
  for (int k = 0; k < 200 && (loop.pose.position() - Vec2(6, 0)).norm() > 0.3; ++k) {
    const double a_before = loop.a_last;
    const Command c = loop.step(Vec2(6, 0));
    ASSERT_TRUE(pso.diagnostics().feasible);
    if (!pso.diagnostics().jerk_relaxed) {
      worst = std::max(worst, std::abs(loop.a_last - a_before) / p.dt);
    }
    top = std::max(top, c.v);
  }
  EXPECT_LE(worst, p.comfort_max_jerk + 1e-9);
  EXPECT_GT(top, 0.95 * p.limits.max_linear_velocity);
  EXPECT_LE((loop.pose.position() - Vec2(6, 0)).norm(), 0.3);
}

TEST(PsoPlanner, AtRestTurnsOnTheSpotTowardAWayPointFarOffTheHeadingThenDrives) {
  const PsoParams p;
  PsoPlanner pso(p, Footprint::rectangle());
  const World empty;
  ClosedLoop loop{pso, empty};
  const Vec2 wp(0.0, 3.0);  // pi/2 off the heading
  int turned = 0;
  Pose2 pose = loop.pose;  // where the swarm took over
  for (; turned < 100; ++turned) {
    const Command before = loop.last;
    pose = loop.pose;
    const Command c = loop.step(wp);
    if (!pso.diagnostics().rotating) break;
    EXPECT_EQ(c.v, 0.0);
    EXPECT_GT(c.w, 0.0);
    EXPECT_LE(c.w, p.comfort_turn_rate + 1e-12);
    EXPECT_LE(std::abs(c.w - before.w), p.comfort_max_dw + 1e-12);
  }
  // It turned until the way-point lay within rotate_done of the heading, and no further.
  EXPECT_GT(turned, 5);
  const double left = angle_difference(kPi / 2, pose.theta);
  EXPECT_LE(left, p.rotate_done + 1e-9);
  EXPECT_GT(left, 0.0);
  // Moving, the swarm drives even with the way-point far off the heading.
  pso.compute({Pose2(0, 0, 0), {0.3, 0.0}, 0.0}, wp, empty);
  EXPECT_FALSE(pso.diagnostics().rotating);
  // Where the turn would sweep into an obstacle it does not turn on the spot: a post at the
  // chair's front left corner.
  World post;
  const Footprint fp = Footprint::rectangle();
  // A post where the front left corner's circle about the axle passes 0.15 rad on: beside the
  // chair's left side, clear of it, but in the way of the turn.
  const Vec2 corner(fp.length() / 2 + fp.offset(), fp.width() / 2);
  const double at = std::atan2(corner.y(), corner.x()) + 0.15;
  post.add_circle(corner.norm() * Vec2(std::cos(at), std::sin(at)), 0.03);
  ASSERT_GT(post.clearance(fp, Pose2(0, 0, 0)), 0.05);
  PsoPlanner fresh(p, fp);
  fresh.compute({Pose2(0, 0, 0), {}, 0.0}, wp, post);
  EXPECT_FALSE(fresh.diagnostics().rotating);
  // The paper's planner never does.
  PsoPlanner paper(PsoParams::paper(), fp);
  paper.compute({Pose2(0, 0, 0), {}, 0.0}, wp, empty);
  EXPECT_FALSE(paper.diagnostics().rotating);
}

TEST(PsoPlanner, TurnsNoFasterThanTheComfortTurnRateWhereItNeedNot) {
  // Open floor, way-points up to 90 degrees off the heading while driving: the turn-rate
  // penalty keeps |w| at the comfort rate (the swarm lands within a few hundredths of it).
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  PsoParams p;
  PsoPlanner pso(p, Footprint::rectangle());
  World empty;
  double worst = 0.0;
  for (int trial = 0; trial < 100; ++trial) {
    const double v0 = 0.3 + 0.2 * (u(rng) + 1.0), w0 = 0.4 * u(rng);
    const double bearing = 0.5 * kPi * u(rng);
    const Vec2 wp = 2.0 * Vec2(std::cos(bearing), std::sin(bearing));
    const Command c = pso.compute({Pose2(0, 0, 0), {v0, w0}, 0.0}, wp, empty);
    worst = std::max(worst, std::abs(c.w));
  }
  EXPECT_LE(worst, p.comfort_turn_rate + 0.03);
  // Off, the same swarm turns harder toward the way-points beside the chair.
  PsoParams off = p;
  off.comfort_turn_rate = kInf;
  PsoPlanner free_turning(off, Footprint::rectangle());
  const Command c = free_turning.compute({Pose2(0, 0, 0), {0.3, 0.4}, 0.0}, Vec2(0.0, 2.0), empty);
  EXPECT_GT(c.w, p.comfort_turn_rate + 0.1);
}

TEST(PsoPlanner, NeverReturnsAPredictedCollisionWhenAFreeCommandExists) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int feasible = 0, infeasible = 0;
  for (const PsoParams& base : {PsoParams{}, PsoParams::paper()}) {
    for (int trial = 0; trial < 150; ++trial) {
      PsoParams p = base;
      p.swarm.seed = static_cast<std::uint64_t>(trial);
      PsoPlanner pso(p, Footprint::rectangle());
      // Dense clutter close to the chair: many commands collide.
      World w = random_world(rng, 40, 2.5, Vec2::Zero(), 0.9);
      const PlannerState state{Pose2(0, 0, kPi * u(rng)), {0.4 + 0.4 * u(rng), u(rng)}};
      if (w.clearance(pso.footprint(), state.pose) <= 0.0) continue;
      const Vec2 wp(3 * u(rng), 3 * u(rng));
      const Command c = pso.compute(state, wp, w);
      const bool said_feasible = pso.diagnostics().feasible;
      pso.prepare(state, wp, w);
      // Where nothing at the jerk limit is free, the swarm searches the comfort window.
      const bool exists = std::isfinite(grid_minimum(pso, 61, nullptr, &pso.comfort_window()));
      if (exists) {
        ++feasible;
        // The default's comfort window can hold no free command when the wider braking window
        // does: it then brakes within the hard limits and reports it (feasible false).
        if (base.comfort_max_dv == kInf) {
          EXPECT_TRUE(said_feasible) << trial;
        }
        EXPECT_FALSE(pso.evaluate(c).collision) << trial;
      } else {
        ++infeasible;
        EXPECT_FALSE(said_feasible) << trial;
      }
    }
  }
  EXPECT_GT(feasible, 130);
  RecordProperty("infeasible_states", std::to_string(infeasible));
}

TEST(PsoPlanner, BoxedInChairBrakesAndReportsInfeasible) {
  World w;  // walls 2 cm from the chair on every side
  const Footprint chair = Footprint::rectangle(1.1, 0.7, 0.3);
  w.add_box({0.3, 0.47}, {2.0, 0.2});
  w.add_box({0.3, -0.47}, {2.0, 0.2});
  w.add_box({0.97, 0.0}, {0.2, 2.0});
  w.add_box({-0.37, 0.0}, {0.2, 2.0});
  ASSERT_GT(w.clearance(chair, Pose2(0, 0, 0)), 0.0);
  PsoParams p;
  p.limits.max_linear_acceleration = 1.0;  // cannot stop at once from 0.5 m/s
  PsoPlanner pso(p, chair);
  const Command c = pso.compute({Pose2(0, 0, 0), {0.5, 0.3}}, Vec2(5, 0), w);
  EXPECT_FALSE(pso.diagnostics().feasible);
  EXPECT_NEAR(c.v, 0.4, 1e-12);  // the strongest braking the acceleration limit allows
  EXPECT_EQ(c.w, 0.0);
}

TEST(PsoPlanner, SameSeedSameCommandsAndResetRestartsTheStream) {
  std::mt19937 rng(4);
  World w = random_world(rng, 20, 4.0, Vec2::Zero(), 1.2);
  PsoParams p;
  p.swarm.seed = 99;
  PsoPlanner a(p, Footprint::rectangle()), b(p, Footprint::rectangle());
  p.swarm.seed = 100;
  PsoPlanner other(p, Footprint::rectangle());
  std::vector<PlannerState> states;
  for (int k = 0; k < 5; ++k) states.push_back({Pose2(0.1 * k, 0.0, 0.2 * k), {0.3, 0.1}});
  std::vector<Command> first;
  bool differs = false;
  for (const auto& s : states) {
    const Command ca = a.compute(s, Vec2(3, 2), w);
    const Command cb = b.compute(s, Vec2(3, 2), w);
    const Command co = other.compute(s, Vec2(3, 2), w);
    EXPECT_EQ(ca.v, cb.v);
    EXPECT_EQ(ca.w, cb.w);
    differs = differs || ca.v != co.v || ca.w != co.w;
    first.push_back(ca);
  }
  EXPECT_TRUE(differs);
  a.reset();
  for (std::size_t k = 0; k < states.size(); ++k) {
    const Command c = a.compute(states[k], Vec2(3, 2), w);
    EXPECT_EQ(c.v, first[k].v);
    EXPECT_EQ(c.w, first[k].w);
  }
}

TEST(PsoPlanner, ControlStepAllocatesNothingAfterWarmUp) {
  std::mt19937 rng(2);
  World w = random_world(rng, 300, 8.0, Vec2::Zero(), 1.2);
  for (const Footprint& fp : {Footprint::rectangle(), Footprint::circle(0.45)}) {
    PsoPlanner pso(PsoParams{}, fp);
    pso.compute({Pose2(0, 0, 0), {0.5, 0.0}}, Vec2(4, 1), w);
    const long before = g_allocations.load();
    for (int k = 0; k < 5; ++k) {
      pso.compute({Pose2(0.05 * k, 0, 0.1 * k), {0.5, 0.1}}, Vec2(4, 1), w);
    }
    EXPECT_EQ(g_allocations.load() - before, 0);
    EXPECT_GT(pso.diagnostics().gathered, 5);
  }
}

TEST(PsoPlanner, TheBerthGrowsWithSpeed) {
  // A wall beside the way ahead, 8 cm from the chair's side once it is alongside (the chair is
  // 0.7 m wide, its front 0.85 m ahead of the axle): the hard margin at speed v is
  // 0.05 + speed_margin * v, so at 0.8 m/s (0.10 m) driving on alongside collides, at 0.3 m/s
  // (0.069 m) it does not, and with speed_margin 0 (the fixed 5 cm) neither does.
  World w;
  w.add_box({3.6, 0.35 + 0.08 + 0.5}, {4.8, 1.0});  // x in [1.2, 6], y from 0.43
  const PlannerState state{Pose2(0, 0, 0), {0.5, 0.0}};
  PsoParams p;
  p.comfort_max_dv = kInf;
  ASSERT_EQ(p.speed_margin, 0.0625);
  PsoPlanner pso(p, Footprint::rectangle());
  pso.prepare(state, Vec2(6, 0), w);
  const PsoCandidate fast = pso.evaluate({0.8, 0.0});
  EXPECT_TRUE(fast.collision);
  const PsoCandidate slow = pso.evaluate({0.3, 0.0});
  EXPECT_FALSE(slow.collision);
  EXPECT_NEAR(slow.clearance, 0.08, 1e-6);  // alongside the wall at the end of the horizon
  PsoParams fixed = p;
  fixed.speed_margin = 0.0;
  PsoPlanner plain(fixed, Footprint::rectangle());
  plain.prepare(state, Vec2(6, 0), w);
  EXPECT_FALSE(plain.evaluate({0.8, 0.0}).collision);
  EXPECT_EQ(PsoParams::paper().speed_margin, 0.0);
  fixed.speed_margin = -0.1;
  expect_throws_with([&] { fixed.validate(); }, "speed_margin must be non-negative, got -0.1");
}

TEST(PsoPlanner, CommandChangePenaltyIsItsClosedFormAndHoldsTheLastCommand) {
  World w;
  w.add_box({2.0, 0.8}, {0.5, 0.5});
  PsoParams p;
  p.change_weight_v = 3.0;
  p.change_weight_w = 50.0;
  p.comfort_max_dw = kInf;  // so that the turn is the swarm's choice, not the window's edge
  PsoPlanner pso(p, Footprint::rectangle());
  const PlannerState state{Pose2(0, 0, 0), {0.4, 0.0}};
  const Command c = pso.compute(state, Vec2(4, -0.6), w);
  const PsoCandidate e = pso.evaluate(c);
  EXPECT_NEAR(e.change_term, 3.0 * std::pow(c.v - 0.4, 2) + 50.0 * std::pow(c.w, 2), 1e-15);
  EXPECT_NEAR(e.fitness,
              e.distance_term + e.heading_term + e.clearance_term + e.bearing_term + e.change_term,
              1e-12);
  EXPECT_EQ(pso.diagnostics().change_term, e.change_term);
  // The same step without the penalty turns harder toward the way-point: the penalty keeps the
  // command nearer the last one.
  PsoParams q;
  q.comfort_max_dw = kInf;
  PsoPlanner free_pso(q, Footprint::rectangle());
  const Command f = free_pso.compute(state, Vec2(4, -0.6), w);
  EXPECT_EQ(free_pso.diagnostics().change_term, 0.0);
  EXPECT_LT(std::abs(c.w), std::abs(f.w) - 0.01) << c.w << " " << f.w;
  for (const char* field : {"change_weight_v", "change_weight_w"}) {
    PsoParams bad;
    (std::string(field) == "change_weight_v" ? bad.change_weight_v : bad.change_weight_w) = -1.0;
    chairnav::testing::expect_throw_message([&] { bad.validate(); }, field);
  }
  EXPECT_EQ(PsoParams::paper().change_weight_v, 0.0);
  EXPECT_EQ(PsoParams::paper().change_weight_w, 0.0);
}

TEST(PsoPlanner, DiagnosticsAddUpToTheFitness) {
  World w;
  w.add_box({2.0, 0.8}, {0.5, 0.5});
  PsoPlanner pso(PsoParams{}, Footprint::rectangle());
  const Command c = pso.compute({Pose2(0, 0, 0), {0.5, 0.0}}, Vec2(4, 0), w);
  const PlannerDiagnostics& d = pso.diagnostics();
  EXPECT_NEAR(d.fitness, d.distance_term + d.heading_term + d.clearance_term + d.bearing_term,
              1e-12);
  // The early stop (5 iterations without improvement) ended the run before the 30th iteration.
  EXPECT_GT(d.iterations, 5);
  EXPECT_LT(d.iterations, 30);
  EXPECT_EQ(d.evaluations, 100 * d.iterations);
  EXPECT_EQ(d.gathered, 1);
  const PsoCandidate e = pso.evaluate(c);
  EXPECT_EQ(e.fitness, d.fitness);
  EXPECT_NEAR(e.heading_term, 0.25 * std::abs(c.w) * 1.5, 1e-12);
  EXPECT_NEAR(e.clearance, w.clearance(pso.footprint(), e.predicted), 1e-9);
  EXPECT_NEAR(e.clearance_term, 0.1 * (1.0 / e.clearance - 1.0), 1e-9);
  // Without the early stop all 30 iterations run.
  PsoParams full;
  full.swarm.early_stop_patience = 0;
  PsoPlanner all(full, Footprint::rectangle());
  all.compute({Pose2(0, 0, 0), {0.5, 0.0}}, Vec2(4, 0), w);
  EXPECT_EQ(all.diagnostics().iterations, 30);
  EXPECT_EQ(all.diagnostics().evaluations, 100 * 30);
  EXPECT_LE(all.diagnostics().fitness, d.fitness);
}

TEST(PsoPlanner, PaperFitnessIsEq10OnTheEulerPredictedPose) {
  World w;
  w.add_circle({1.0, 2.0}, 0.3);
  PsoParams p = PsoParams::paper();
  const Footprint fp = Footprint::rectangle();
  PsoPlanner pso(p, fp);
  const Pose2 pose(0.2, 0.1, 0.7);
  const Vec2 wp(3.0, -1.0);
  pso.prepare({pose, {}}, wp, w);
  for (const Command c : {Command{0.5, 0.3}, Command{0.8, -1.5}, Command{0.0, 1.0}}) {
    const Pose2 next = Unicycle::step_euler(pose, c.v, c.w, 0.1);  // Eq. (8)
    const double df = (next.position() - wp).squaredNorm();        // Eq. (9)
    const double rho = w.clearance(fp, next);
    const PsoCandidate e = pso.evaluate(c);
    EXPECT_NEAR(e.fitness, p.alpha1 * df + p.alpha2 * std::abs(c.w * 0.1) + p.alpha3 / rho, 1e-9);
    EXPECT_NEAR(e.predicted.x, next.x, 1e-15);
    EXPECT_NEAR(e.predicted.theta, next.theta, 1e-15);
  }
  // A predicted collision is infinite.
  World wall;
  wall.add_box({1.0, 0.0}, {0.2, 2.0});
  PsoPlanner blocked(p, fp);
  blocked.prepare({Pose2(0.0, 0.0, 0.0), {}}, Vec2(3, 0), wall);
  EXPECT_TRUE(std::isinf(blocked.evaluate({0.8, 0.0}).fitness));  // front reaches x = 0.93
  EXPECT_TRUE(blocked.evaluate({0.8, 0.0}).collision);
  EXPECT_TRUE(std::isfinite(blocked.evaluate({0.2, 0.0}).fitness));
}

TEST(PsoPlanner, PaperPresetNeverTurnsACircularChairWhileTheDefaultDoes) {
  // With Eq. (8) over one period the predicted position does not depend on w: the paper's
  // fitness cannot steer toward a way-point beside the chair (see pso_planner.hpp).
  World empty;
  PsoPlanner paper(PsoParams::paper(), Footprint::circle(0.4));
  PsoPlanner improved(PsoParams{}, Footprint::circle(0.4));
  const Command cp = paper.compute({Pose2(0, 0, 0), {}}, Vec2(0, 3), empty);
  const Command ci = improved.compute({Pose2(0, 0, 0), {}}, Vec2(0, 3), empty);
  EXPECT_NEAR(cp.w, 0.0, 1e-3);
  EXPECT_GT(ci.w, 0.25);  // turns left, as fast as the comfort limit allows from rest
}

TEST(PsoPlanner, TurnsAwayFromAnObstacleAhead) {
  World w;
  w.add_circle({2.2, 0.45}, 0.3);  // ahead, blocking the left half of the chair's way
  PsoPlanner pso(PsoParams{}, Footprint::rectangle());
  Pose2 pose(0, 0, 0);
  Command last{0.5, 0.0};
  double min_clearance = kInf, heading_min = 0.0;
  for (int k = 0; k < 60; ++k) {
    last = pso.compute({pose, last}, Vec2(5.0, 0.0), w);
    pose = Unicycle().step(pose, last, 0.1);
    min_clearance = std::min(min_clearance, w.clearance(pso.footprint(), pose));
    heading_min = std::min(heading_min, pose.theta);
  }
  EXPECT_LT(heading_min, -0.1);  // swerved right, away from the obstacle
  EXPECT_GT(min_clearance, 0.0);
  EXPECT_GT(pose.x, 3.0);  // and got past it
}

TEST(PsoPlanner, ClosedLoopReachesWaypointsSmoothlyWithoutCollision) {
  // A gap in a wall and a slalom: the default planner reaches every way-point (acceptance 0.3 m)
  // without touching anything, w changes by at most the comfort limit per step.
  struct Course {
    World world;
    std::vector<Vec2> waypoints;
  };
  std::vector<Course> courses(3);
  courses[0].world.add_box({3, 1.5}, {0.4, 3.0});
  courses[0].world.add_box({3, -2.5}, {0.4, 3.0});
  courses[0].waypoints = {{1.5, -0.5}, {4.5, -0.5}, {7.0, 1.0}};
  courses[1].world.add_circle({2, 0.6}, 0.3);
  courses[1].world.add_circle({4, -0.6}, 0.3);
  courses[1].world.add_circle({6, 0.6}, 0.3);
  courses[1].waypoints = {{2, -0.7}, {4, 0.7}, {6, -0.7}, {8, 0}};
  courses[2].waypoints = {{3, 3}, {0, 5}, {-3, 0}, {0, -3}};  // free space, turns up to 135 deg
  for (const Footprint& fp : {Footprint::rectangle(), Footprint::circle(0.35)}) {
    for (std::size_t ci = 0; ci < courses.size(); ++ci) {
      const Course& course = courses[ci];
      PsoParams p;
      // The slalom's way-points lie beside its posts, 2 m apart: weaving them with the disc
      // takes turns sharper than the comfort turn rate, which the swarm trades for speed and
      // width, and the disc, arcing wide around the second post at 0.4 rad/s, stops against
      // the third, facing its way-point (a local minimum; the navigator's recoveries and
      // tracker get the chair through: tests/python/test_comfort_pso.py drives this course).
      if (ci == 1 && fp.shape() == Footprint::Shape::Circle) p.comfort_turn_rate = kInf;
      PsoPlanner pso(p, fp);
      Pose2 pose(0, 0, 0);
      Command last{};
      double a_last = 0.0;
      std::size_t k = 0;
      double t = 0.0, min_clearance = kInf;
      while (t < 60.0 && k < course.waypoints.size()) {
        if ((pose.position() - course.waypoints[k]).norm() < 0.3) {
          ++k;
          continue;
        }
        const Command c = pso.compute({pose, last, a_last}, course.waypoints[k], course.world);
        a_last = (c.v - last.v) / 0.1;
        // The comfort limit holds unless no comfortable command was safe (then it brakes).
        if (pso.diagnostics().feasible) {
          EXPECT_LE(std::abs(c.w - last.w), 0.3 + 1e-12);
          EXPECT_LE(std::abs(c.v - last.v), 0.05 + 1e-12);
        }
        last = c;
        pose = Unicycle().step(pose, c, 0.1);
        t += 0.1;
        if (course.world.size()) {
          min_clearance = std::min(min_clearance, course.world.clearance(fp, pose));
        }
      }
      const bool disc = fp.shape() == Footprint::Shape::Circle;
      EXPECT_EQ(k, course.waypoints.size()) << "course " << ci << " disc " << disc;
      EXPECT_LT(t, 40.0) << "course " << ci << " disc " << disc;
      // The pose after each period is always checked: it keeps the 0.05 m safety margin (up to
      // the 1 mm contact tolerance).
      EXPECT_GT(min_clearance, 0.0489) << "course " << ci << " disc " << disc;
    }
  }
}

TEST(PsoPlanner, FclBackendScoresLikeTheAnalyticOne) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  PsoParams analytic_params, fcl_params;
  fcl_params.clearance_backend = ClearanceBackend::Fcl;
  for (const Footprint& fp : {Footprint::rectangle(), Footprint::circle(0.45)}) {
    PsoPlanner a(analytic_params, fp), f(fcl_params, fp);
    for (int trial = 0; trial < 10; ++trial) {
      World w = random_world(rng, 20, 3.0, Vec2::Zero(), 1.0);
      const PlannerState s{Pose2(0, 0, kPi * u(rng)), {0.4, 0.0}};
      a.prepare(s, Vec2(3, 1), w);
      f.prepare(s, Vec2(3, 1), w);
      for (int q = 0; q < 30; ++q) {
        const Command c{0.4 * (1 + u(rng)), 1.5 * u(rng)};
        const PsoCandidate ea = a.evaluate(c), ef = f.evaluate(c);
        EXPECT_EQ(ea.collision, ef.collision);
        if (!ea.collision) {
          EXPECT_NEAR(ea.fitness, ef.fitness, 1e-6);
        }
      }
    }
  }
}

TEST(PsoPlanner, BadParametersNameTheField) {
  PsoParams p;
  p.swarm.particles = 0;
  expect_throws_with([&] { PsoPlanner{p}; }, "particles must be positive, got 0");
  p = PsoParams{};
  p.alpha1 = std::nan("");
  expect_throws_with([&] { PsoPlanner{p}; }, "alpha1 must be finite, got nan");
  p = PsoParams{};
  p.alpha3 = -1.0;
  expect_throws_with([&] { PsoPlanner{p}; }, "alpha3 must be non-negative, got -1");
  p = PsoParams{};
  p.dt = 0.0;
  expect_throws_with([&] { PsoPlanner{p}; }, "dt must be positive, got 0");
  p = PsoParams{};
  p.limits.max_linear_velocity = -0.5;
  expect_throws_with([&] { PsoPlanner{p}; }, "max_linear_velocity must be positive, got -0.5");
  p = PsoParams{};
  p.horizon_steps = 0;
  expect_throws_with([&] { PsoPlanner{p}; }, "horizon_steps must be positive, got 0");
  p = PsoParams{};
  p.influence_distance = 0.0;
  expect_throws_with([&] { PsoPlanner{p}; }, "influence_distance must be positive, got 0");
  p = PsoParams{};
  p.comfort_max_dw = std::nan("");
  expect_throws_with([&] { PsoPlanner{p}; }, "comfort_max_dw must be positive, got nan");
  p = PsoParams{};
  p.comfort_max_jerk = -1.0;
  expect_throws_with([&] { PsoPlanner{p}; }, "comfort_max_jerk must be positive, got -1");
  p = PsoParams{};
  p.rotate_done = 1.5;
  expect_throws_with([&] { PsoPlanner{p}; },
                     "rotate_done must be below rotate_first (1.2 rad), got 1.5");
  p = PsoParams{};
  p.comfort_turn_rate = 0.0;
  expect_throws_with([&] { PsoPlanner{p}; }, "comfort_turn_rate must be positive, got 0");
  expect_throws_with(
      [&] {
        PsoPlanner{}.compute({Pose2(0, 0, 0), {}, std::nan("")}, Vec2(1, 0), World{});
      },
      "last_acceleration must be finite, got nan");
  PsoPlanner ok;
  World w;
  expect_throws_with(
      [&] {
        ok.compute({Pose2(std::nan(""), 0, 0), {}}, Vec2(1, 0), w);
      },
      "pose must be finite, got (nan, 0, 0)");
  expect_throws_with(
      [&] {
        ok.compute({Pose2(0, 0, 0), {}}, Vec2(kInf, 0), w);
      },
      "waypoint must be finite, got (inf, 0)");
}

// ---------------------------------------------------------------------------------------------
// Potential field

TEST(PotentialFieldPlanner, FreeSpaceHeadsToTheWaypointAtConstantSpeed) {
  World empty;
  PotentialFieldPlanner pf(PotentialFieldParams{}, Footprint::rectangle());
  // Way-point 0.3 rad to the left: w = 2 * 0.3; v = 0.5 (the constant speed).
  const Command c =
      pf.compute({Pose2(1, 1, 0.2), {}}, Vec2(1 + 3 * std::cos(0.5), 1 + 3 * std::sin(0.5)), empty);
  EXPECT_NEAR(c.w, 2.0 * 0.3, 1e-9);
  EXPECT_EQ(c.v, 0.5);
  EXPECT_NEAR(pf.force().norm(), 1.0, 1e-12);
  // Behind: w saturates at w_max.
  const Command back = pf.compute({Pose2(0, 0, 0), {}}, Vec2(-3, 0.1), empty);
  EXPECT_EQ(back.w, 1.5);
  // The slow-down option scales v near the way-point.
  PotentialFieldParams slow;
  slow.slow_down_radius = 1.0;
  PotentialFieldPlanner pfs(slow, Footprint::rectangle());
  EXPECT_NEAR(pfs.compute({Pose2(0, 0, 0), {}}, Vec2(0.4, 0), empty).v, 0.5 * 0.4, 1e-12);
}

TEST(PotentialFieldPlanner, RepulsionIsKhatibsAlongTheNearestPoints) {
  World w;
  w.add_circle({0.0, 1.0}, 0.2);  // 0.4 m from a 0.4 m disc at the origin
  PotentialFieldParams p;
  PotentialFieldPlanner pf(p, Footprint::circle(0.4));
  pf.compute({Pose2(0, 0, 0), {}}, Vec2(5, 0), w);
  const double d = 0.4, eta = p.repulsion_gain, d0 = p.influence_distance;
  EXPECT_NEAR(pf.repulsion().x(), 0.0, 1e-12);
  EXPECT_NEAR(pf.repulsion().y(), -eta * (1 / d - 1 / d0) / (d * d), 1e-9);
  EXPECT_NEAR(pf.diagnostics().clearance, 0.4, 1e-12);
  // Beyond the influence distance nothing pushes.
  World far;
  far.add_circle({0.0, 2.0}, 0.2);
  pf.compute({Pose2(0, 0, 0), {}}, Vec2(5, 0), far);
  EXPECT_EQ(pf.repulsion().norm(), 0.0);
}

TEST(PotentialFieldPlanner, TurnsAwayFromAnObstacleAhead) {
  World w;
  // Ahead, a little to the left: its nearest point is off the chair's front-left corner, so the
  // push has a rightward part (a face-on obstacle pushes straight back and turns nothing).
  w.add_circle({1.6, 0.5}, 0.3);
  PotentialFieldPlanner pf(PotentialFieldParams{}, Footprint::rectangle());
  const Command c = pf.compute({Pose2(0, 0, 0), {}}, Vec2(5, 0), w);
  EXPECT_LT(c.w, -0.1);
  EXPECT_LT(pf.repulsion().y(), 0.0);
  EXPECT_LT(pf.repulsion().x(), 0.0);
}

TEST(PotentialFieldPlanner, RespectsLimitsAndTheAccelerationWindow) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  PotentialFieldParams p;
  p.limits = {0.6, 1.0, 0.5, 2.0};
  p.speed = 0.9;  // above v_max: clamped
  PotentialFieldPlanner pf(p, Footprint::rectangle());
  for (int trial = 0; trial < 300; ++trial) {
    World w = random_world(rng, 10, 3.0, Vec2::Zero(), 0.5);
    const Command last{0.3 + 0.4 * u(rng), u(rng)};
    const Vec2 wp(3 * u(rng), 3 * u(rng));
    const Command c = pf.compute({Pose2(0, 0, kPi * u(rng)), last}, wp, w);
    EXPECT_GE(c.v, 0.0);
    EXPECT_LE(c.v, 0.6);
    EXPECT_LE(std::abs(c.w), 1.0);
    EXPECT_LE(std::abs(c.v - std::clamp(last.v, 0.0, 0.6)), 0.05 + 1e-12);
    EXPECT_LE(std::abs(c.w - last.w), 0.2 + 1e-12);
  }
}

TEST(PotentialFieldPlanner, BadParametersNameTheField) {
  PotentialFieldParams p;
  p.influence_distance = 0.0;
  expect_throws_with([&] { PotentialFieldPlanner{p}; },
                     "influence_distance must be positive, got 0");
  p = PotentialFieldParams{};
  p.speed = -1.0;
  expect_throws_with([&] { PotentialFieldPlanner{p}; }, "speed must be non-negative, got -1");
  p = PotentialFieldParams{};
  p.repulsion_gain = std::nan("");
  expect_throws_with([&] { PotentialFieldPlanner{p}; }, "repulsion_gain must be finite, got nan");
}

// ---------------------------------------------------------------------------------------------
// DWA

TEST(DwaPlanner, FreeSpaceAcceleratesStraightAtAWaypointAhead) {
  World empty;
  DwaPlanner dwa(DwaParams{}, Footprint::rectangle());
  const Command c = dwa.compute({Pose2(0, 0, 0), {0.3, 0.0}}, Vec2(5, 0), empty);
  EXPECT_NEAR(c.v, 0.4, 1e-12);  // the top of the window: 0.3 + 1.0 m/s^2 * 0.1 s
  EXPECT_NEAR(c.w, 0.0, 1e-12);
  EXPECT_NEAR(dwa.window().v_min, 0.2, 1e-12);
  EXPECT_NEAR(dwa.window().w_max, 0.3, 1e-12);
  // A way-point to the left: turn left.
  const Command l = dwa.compute({Pose2(0, 0, 0), {0.3, 0.0}}, Vec2(1, 3), empty);
  EXPECT_GT(l.w, 0.1);
}

TEST(DwaPlanner, TurnsAwayFromAnObstacleAhead) {
  World w;
  w.add_circle({2.2, 0.45}, 0.3);  // ahead, blocking the left half of the chair's way
  DwaPlanner dwa(DwaParams{}, Footprint::rectangle());
  Pose2 pose(0, 0, 0);
  Command last{0.4, 0.0};
  double heading_min = 0.0, min_clearance = kInf;
  for (int k = 0; k < 60; ++k) {
    last = dwa.compute({pose, last}, Vec2(5, 0), w);
    pose = Unicycle(dwa.params().limits).step(pose, last, 0.1);
    heading_min = std::min(heading_min, pose.theta);
    min_clearance = std::min(min_clearance, w.clearance(dwa.footprint(), pose));
  }
  EXPECT_LT(heading_min, -0.1);  // swerved right, away from the obstacle
  EXPECT_GT(min_clearance, 0.0);
  EXPECT_GT(pose.x, 2.5);
}

TEST(DwaPlanner, CommandsStayInTheDynamicWindow) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  DwaParams p;
  p.v_samples = 5;
  p.w_samples = 7;
  DwaPlanner dwa(p, Footprint::rectangle());
  for (int trial = 0; trial < 300; ++trial) {
    World w = random_world(rng, 10, 3.0, Vec2::Zero(), 0.8);
    const Command last{0.4 + 0.5 * u(rng), 1.6 * u(rng)};
    const Vec2 wp(3 * u(rng), 3 * u(rng));
    const Command c = dwa.compute({Pose2(0, 0, kPi * u(rng)), last}, wp, w);
    const Command prev = Unicycle(p.limits).clamp(last);
    EXPECT_GE(c.v, 0.0);
    EXPECT_LE(c.v, 0.8);
    EXPECT_LE(std::abs(c.w), 1.5);
    EXPECT_LE(std::abs(c.v - prev.v), 0.1 + 1e-12);
    EXPECT_LE(std::abs(c.w - prev.w), 0.3 + 1e-12);
    EXPECT_EQ(dwa.diagnostics().evaluations, 35);
  }
}

TEST(DwaPlanner, InadmissibleEverywhereBrakes) {
  World w;  // a wall 5 cm ahead of a chair driving at full speed: it cannot stop in time
  const Footprint chair = Footprint::rectangle();
  w.add_box({0.95 + 0.1, 0.0}, {0.2, 4.0});
  DwaPlanner dwa(DwaParams{}, chair);
  const Command c = dwa.compute({Pose2(0, 0, 0), {0.8, 0.0}}, Vec2(5, 0), w);
  EXPECT_FALSE(dwa.diagnostics().feasible);
  EXPECT_NEAR(c.v, 0.7, 1e-12);
  EXPECT_EQ(c.w, 0.0);
}

TEST(DwaPlanner, BadParametersNameTheField) {
  DwaParams p;
  p.v_samples = 0;
  expect_throws_with([&] { DwaPlanner{p}; }, "v_samples must be positive, got 0");
  p = DwaParams{};
  p.horizon = -1.0;
  expect_throws_with([&] { DwaPlanner{p}; }, "horizon must be positive, got -1");
  p = DwaParams{};
  p.heading_weight = std::nan("");
  expect_throws_with([&] { DwaPlanner{p}; }, "heading_weight must be finite, got nan");
}

TEST(LocalPlanner, AllThreeWorkThroughTheInterface) {
  std::vector<std::unique_ptr<LocalPlanner>> planners;
  planners.push_back(std::make_unique<PsoPlanner>(PsoParams{}, Footprint::rectangle()));
  planners.push_back(
      std::make_unique<PotentialFieldPlanner>(PotentialFieldParams{}, Footprint::rectangle()));
  planners.push_back(std::make_unique<DwaPlanner>(DwaParams{}, Footprint::rectangle()));
  const char* names[] = {"pso", "potential-field", "dwa"};
  World w;
  w.add_box({2, 1}, {1, 1});
  for (std::size_t i = 0; i < planners.size(); ++i) {
    EXPECT_EQ(planners[i]->name(), names[i]);
    const Command c = planners[i]->compute({Pose2(0, 0, 0), {0.2, 0.0}}, Vec2(4, 0), w);
    EXPECT_GT(c.v, 0.0) << names[i];
    EXPECT_TRUE(planners[i]->diagnostics().feasible);
    EXPECT_EQ(planners[i]->diagnostics().gathered, 1) << names[i];
    planners[i]->reset();
  }
}

TEST(DwaPlanner, TurnsAwayInsteadOfStallingWhenAlignedBehindAnObstacleEnd) {
  // paper-case2's stall: the chair faces its way-point, but the end of the U's arm blocks the
  // front-right corner of every forward arc. Standing still must not score as "free".
  World w;
  w.add_box({-5.0, 3.5}, {0.6, 3.6});
  DwaPlanner dwa(DwaParams{}, Footprint::rectangle());
  const Pose2 stuck(-5.47, 0.7, 1.69);
  const Command c = dwa.compute({stuck, {0.0, 0.0}}, Vec2(-6.0, 6.0), w);
  EXPECT_TRUE(dwa.diagnostics().feasible);
  EXPECT_GT(c.w, 0.0);  // turns left, away from the arm, toward free way
}

TEST(LocalPlanners, EveryPlannerRejectsAClearanceBackendOutsideTheEnum) {
  // An integer cast to the enum (as a binding or a file could make) is named, not dispatched on.
  const auto bad = static_cast<ClearanceBackend>(7);
  const std::string message = "clearance_backend must be analytic or fcl, got 7";
  PsoParams pso;
  pso.clearance_backend = bad;
  expect_throws_with([&] { PsoPlanner{pso}; }, message);
  DwaParams dwa;
  dwa.clearance_backend = bad;
  expect_throws_with([&] { DwaPlanner{dwa}; }, message);
  PotentialFieldParams field;
  field.clearance_backend = bad;
  expect_throws_with([&] { PotentialFieldPlanner{field}; }, message);
  PurePursuitParams rpp;
  rpp.clearance_backend = bad;
  expect_throws_with([&] { PurePursuitPlanner{rpp}; }, message);
}
