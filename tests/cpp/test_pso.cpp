#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <random>
#include <vector>

#include "chairnav/errors.hpp"
#include "chairnav/kinematics.hpp"
#include "chairnav/local_planner.hpp"
#include "chairnav/pso.hpp"
#include "chairnav/pso_planner.hpp"
#include "chairnav/world.hpp"
#include "test_support.hpp"

// Counts heap allocations so a test can check that minimize() allocates nothing.
#include "allocation_counter.hpp"

using namespace chairnav;
using chairnav::testing::expect_throws_with;
using chairnav::testing::g_allocations;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double sphere(const double* x, int n, const double* centre) {
  double s = 0.0;
  for (int i = 0; i < n; ++i) s += (x[i] - centre[i]) * (x[i] - centre[i]);
  return s;
}

// Boxes (most), discs and triangles in a square of half-width `half` [m], none nearer than
// `free_radius` [m] to the origin, where the chair stands.
World random_field(std::mt19937& rng, int n, double half, double free_radius) {
  return chairnav::testing::random_obstacles(rng, n, half, Vec2::Zero(), free_radius, 0.5, 0.7);
}

// Eq. (8) by Unicycle, the reference the planner's own prediction must match bit for bit.
Pose2 reference_prediction(const PsoParams& p, const Pose2& start, double v, double w) {
  if (p.integration == Integration::ExactArc) {
    return Unicycle::step_exact(start, v, w, p.dt * p.horizon_steps);
  }
  Pose2 q = start;
  for (int k = 0; k < p.horizon_steps; ++k) q = Unicycle::step_euler(q, v, w, p.dt);
  return q;
}

// Rosenbrock's banana: minimum 0 at (1, 1).
double rosenbrock(const double* x) {
  return 100.0 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1.0 - x[0], 2);
}

}  // namespace

TEST(ParticleSwarm, ConstrictionFactorMatchesClercKennedy) {
  // chi = 2 / |2 - phi - sqrt(phi^2 - 4 phi)|; phi = 4.1 gives the classic 0.72984.
  EXPECT_NEAR(ParticleSwarm::constriction_factor(4.1), 0.7298437881, 1e-9);
  const double phi = 5.0;
  EXPECT_NEAR(ParticleSwarm::constriction_factor(phi),
              2.0 / std::abs(2.0 - phi - std::sqrt(phi * phi - 4 * phi)), 1e-15);
  expect_throws_with([] { ParticleSwarm::constriction_factor(4.0); }, "phi must exceed 4, got 4");
}

TEST(ParticleSwarm, EveryVariantFindsTheSphereMinimumInRandomBoxes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  const PsoOptions variants[] = {PsoOptions::constriction(), PsoOptions::inertia_weight(),
                                 PsoOptions::paper()};
  for (const PsoOptions& base : variants) {
    for (int trial = 0; trial < 20; ++trial) {
      PsoOptions o = base;
      o.particles = 40;
      o.iterations = 60;
      o.seed = static_cast<std::uint64_t>(trial);
      ParticleSwarm swarm(3, o);
      double centre[3], lower[3], upper[3];
      for (int d = 0; d < 3; ++d) {
        centre[d] = u(rng);
        lower[d] = centre[d] - 1.0 - std::abs(u(rng));
        upper[d] = centre[d] + 1.0 + std::abs(u(rng));
      }
      const PsoResult& r =
          swarm.minimize([&](const double* x) { return sphere(x, 3, centre); }, lower, upper);
      // The paper's undamped rule keeps oscillating (about as good as random search here, whose
      // best of 2400 points lies ~0.03 from the centre); the damped rules converge.
      const double tol = o.variant == PsoVariant::Paper ? 0.1 : 1e-5;
      EXPECT_LT(r.fitness, tol) << to_string(o.variant) << " trial " << trial;
      EXPECT_NEAR(r.fitness, sphere(swarm.best(), 3, centre), 1e-15);
    }
  }
}

TEST(ParticleSwarm, PaperRuleSpreadsWithoutClampsWhileConstrictionContracts) {
  // The paper's Eq. (4) has no damping: the velocities grow until the clamps (6)-(7) hold the
  // particles at the walls of the box, and the swarm never contracts; the constriction swarm
  // contracts onto the minimum (its spread shrinks ~10x per 25 iterations here).
  auto spread_ratio = [](const PsoOptions& base) {
    PsoOptions o = base;
    o.particles = 20;
    o.iterations = 80;
    ParticleSwarm swarm(1, o);
    const double lower[1] = {-1e9}, upper[1] = {1e9};
    std::vector<double> xs;
    swarm.minimize(
        [&](const double* x) {
          xs.push_back(x[0]);
          return (x[0] - 3.0) * (x[0] - 3.0);
        },
        lower, upper);
    auto spread = [&](int iteration) {
      double s = 0.0;
      for (int i = 0; i < 20; ++i) s += std::abs(xs[iteration * 20 + i] - 3.0);
      return s / 20;
    };
    return spread(79) / spread(5);
  };
  EXPECT_GT(spread_ratio(PsoOptions::paper()), 0.5);
  EXPECT_LT(spread_ratio(PsoOptions::constriction()), 0.05);
  EXPECT_LT(spread_ratio(PsoOptions::inertia_weight()), 0.05);
}

TEST(ParticleSwarm, ConstrictionSolvesRosenbrock) {
  PsoOptions o;
  o.particles = 50;
  o.iterations = 300;
  ParticleSwarm swarm(2, o);
  const double lower[2] = {-2.0, -1.0}, upper[2] = {2.0, 3.0};
  const PsoResult& r = swarm.minimize(rosenbrock, lower, upper);
  EXPECT_LT(r.fitness, 1e-6);
  EXPECT_NEAR(swarm.best()[0], 1.0, 1e-2);
  EXPECT_NEAR(swarm.best()[1], 1.0, 2e-2);
}

TEST(ParticleSwarm, PositionsStayInTheBoxAndReachACornerOptimum) {
  // The minimum of x + y over the box is its lower corner: the clamps (6)-(7) put particles
  // exactly on the bound. Every evaluated point must lie inside the box, for every variant.
  for (const PsoOptions& base :
       {PsoOptions::paper(), PsoOptions::inertia_weight(), PsoOptions::constriction()}) {
    ParticleSwarm swarm(2, base);
    const double lower[2] = {0.0, -1.5}, upper[2] = {0.8, 1.5};
    bool inside = true;
    auto f = [&](const double* x) {
      inside =
          inside && x[0] >= lower[0] && x[0] <= upper[0] && x[1] >= lower[1] && x[1] <= upper[1];
      return x[0] + x[1];
    };
    const PsoResult& r = swarm.minimize(f, lower, upper);
    EXPECT_TRUE(inside) << to_string(base.variant);
    EXPECT_EQ(swarm.best()[0], 0.0) << to_string(base.variant);
    EXPECT_EQ(swarm.best()[1], -1.5) << to_string(base.variant);
    EXPECT_EQ(r.fitness, -1.5);
  }
}

TEST(ParticleSwarm, RunsTheFixedBudgetAndStopsEarlyWhenConverged) {
  PsoOptions o;
  o.particles = 17;
  o.iterations = 23;
  ParticleSwarm swarm(2, o);
  const double lower[2] = {-1, -1}, upper[2] = {1, 1};
  int calls = 0;
  const PsoResult& r = swarm.minimize(
      [&](const double* x) {
        ++calls;
        return x[0] * x[0] + x[1] * x[1];
      },
      lower, upper);
  EXPECT_EQ(r.iterations, 23);
  EXPECT_EQ(r.evaluations, 17 * 23);
  EXPECT_EQ(calls, 17 * 23);
  EXPECT_FALSE(r.converged);

  // A flat objective never improves: the early stop ends the run after `patience` iterations
  // beyond the first.
  o.early_stop_patience = 4;
  ParticleSwarm flat(2, o);
  const PsoResult& rf = flat.minimize([](const double*) { return 1.0; }, lower, upper);
  EXPECT_TRUE(rf.converged);
  EXPECT_EQ(rf.iterations, 5);
  EXPECT_EQ(rf.evaluations, 5 * 17);
}

TEST(ParticleSwarm, SameSeedSameRunAndReseedRestartsTheStream) {
  PsoOptions o;
  o.particles = 10;
  o.iterations = 5;
  o.seed = 42;
  const double lower[2] = {-3, -3}, upper[2] = {3, 3};
  auto record = [&](ParticleSwarm& s, std::vector<double>& points) {
    s.minimize(
        [&](const double* x) {
          points.push_back(x[0]);
          points.push_back(x[1]);
          return std::sin(3 * x[0]) + std::cos(2 * x[1]) + 0.1 * x[0] * x[0];
        },
        lower, upper);
  };
  ParticleSwarm a(2, o), b(2, o);
  std::vector<double> pa, pb, pa2, pa3;
  record(a, pa);
  record(b, pb);
  EXPECT_EQ(pa, pb);
  record(a, pa2);  // the stream continues: a different run
  EXPECT_NE(pa, pa2);
  a.reseed(42);
  record(a, pa3);
  EXPECT_EQ(pa, pa3);
  o.seed = 43;
  ParticleSwarm c(2, o);
  std::vector<double> pc;
  record(c, pc);
  EXPECT_NE(pa, pc);
}

TEST(ParticleSwarm, BoundedObjectiveGivesTheSameRunAsTheExactOne) {
  // An objective told the particle's personal best may answer anything above it: the run is
  // identical (same best, same fitness) to the exact objective's.
  auto f = [](const double* x) { return std::sin(4 * x[0]) * std::cos(3 * x[1]) + 0.2 * x[0]; };
  int lazy_answers = 0;
  auto lazy = [&](const double* x, double bound) {
    const double exact = f(x);
    if (exact > bound) {
      ++lazy_answers;
      return bound + 1e-3 + std::abs(exact);  // some value above the bound
    }
    return exact;
  };
  for (const PsoOptions& base : {PsoOptions::paper(), PsoOptions::constriction()}) {
    ParticleSwarm a(2, base), b(2, base);
    const double lower[2] = {-2, -2}, upper[2] = {2, 2};
    const PsoResult ra = a.minimize(f, lower, upper);
    const PsoResult rb = b.minimize(lazy, lower, upper);
    EXPECT_EQ(ra.fitness, rb.fitness);
    EXPECT_EQ(a.best()[0], b.best()[0]);
    EXPECT_EQ(a.best()[1], b.best()[1]);
    EXPECT_EQ(ra.evaluations, rb.evaluations);
  }
  EXPECT_GT(lazy_answers, 1000);
}

TEST(ParticleSwarm, GuessesStartTheFirstParticlesClampedIntoTheBox) {
  PsoOptions o;
  o.particles = 5;
  o.iterations = 1;
  ParticleSwarm swarm(2, o);
  const double lower[2] = {0, 0}, upper[2] = {1, 1};
  const double guesses[4] = {0.25, 0.75, 5.0, -5.0};
  std::vector<std::pair<double, double>> seen;
  swarm.minimize(
      [&](const double* x) {
        seen.emplace_back(x[0], x[1]);
        return 0.0;
      },
      lower, upper, guesses, 2);
  ASSERT_EQ(seen.size(), 5u);
  EXPECT_EQ(seen[0], std::make_pair(0.25, 0.75));
  EXPECT_EQ(seen[1], std::make_pair(1.0, 0.0));
}

TEST(ParticleSwarm, InfiniteAndNanValuesNeverBeatFiniteOnes) {
  PsoOptions o;
  o.particles = 30;
  o.iterations = 20;
  ParticleSwarm swarm(2, o);
  const double lower[2] = {-1, -1}, upper[2] = {1, 1};
  // Feasible only for x0 > 0.5; NaN for x1 < -0.5; minimum at (0.5, -0.5) on the border.
  auto f = [](const double* x) {
    if (x[1] < -0.5) return std::numeric_limits<double>::quiet_NaN();
    if (x[0] <= 0.5) return kInf;
    return x[0] + x[1];
  };
  const PsoResult& r = swarm.minimize(f, lower, upper);
  ASSERT_TRUE(std::isfinite(r.fitness));
  EXPECT_GT(swarm.best()[0], 0.5);
  EXPECT_GE(swarm.best()[1], -0.5);
  EXPECT_LT(r.fitness, 0.05);

  // Nothing feasible: infinite fitness, and the best is the first particle's start (a guess).
  const double guess[2] = {0.1, 0.2};
  const PsoResult& none =
      swarm.minimize([](const double*) { return kInf; }, lower, upper, guess, 1);
  EXPECT_TRUE(std::isinf(none.fitness));
  EXPECT_EQ(swarm.best()[0], 0.1);
  EXPECT_EQ(swarm.best()[1], 0.2);
}

TEST(ParticleSwarm, ZeroWidthDimensionIsHeldFixed) {
  ParticleSwarm swarm(2, PsoOptions::paper());
  const double lower[2] = {0.3, -1}, upper[2] = {0.3, 1};
  bool fixed = true;
  swarm.minimize(
      [&](const double* x) {
        fixed = fixed && x[0] == 0.3;
        return (x[1] - 0.2) * (x[1] - 0.2);
      },
      lower, upper);
  EXPECT_TRUE(fixed);
  EXPECT_NEAR(swarm.best()[1], 0.2, 1e-2);
}

TEST(ParticleSwarm, EigenOverloadReturnsTheBestPosition) {
  ParticleSwarm swarm(2);
  const Eigen::VectorXd best = swarm.minimize(
      [](const double* x) { return std::pow(x[0] - 0.5, 2) + std::pow(x[1] + 0.25, 2); },
      Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1));
  EXPECT_NEAR(best[0], 0.5, 1e-3);
  EXPECT_NEAR(best[1], -0.25, 1e-3);
  expect_throws_with(
      [&] {
        swarm.minimize([](const double*) { return 0.0; }, Eigen::VectorXd::Zero(3),
                       Eigen::VectorXd::Ones(3));
      },
      "bounds must have 2 entries, got 3 and 3");
}

TEST(ParticleSwarm, MinimizeAllocatesNothing) {
  ParticleSwarm swarm(2);
  const double lower[2] = {-1, -1}, upper[2] = {1, 1};
  const double guess[2] = {0.0, 0.0};
  double shift = 0.1;
  auto f = [&](const double* x) { return std::pow(x[0] - shift, 2) + x[1] * x[1]; };
  swarm.minimize(f, lower, upper, guess, 1);
  const long before = g_allocations.load();
  for (int i = 0; i < 10; ++i) {
    shift = 0.05 * i;
    swarm.minimize(f, lower, upper, guess, 1);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}

TEST(ParticleSwarm, BadOptionsAndBoundsNameTheValue) {
  PsoOptions o;
  o.particles = 0;
  expect_throws_with([&] { ParticleSwarm(2, o); }, "particles must be positive, got 0");
  o = PsoOptions{};
  o.iterations = -3;
  expect_throws_with([&] { ParticleSwarm(2, o); }, "iterations must be positive, got -3");
  o = PsoOptions{};
  o.cognitive = 1.0;
  expect_throws_with([&] { ParticleSwarm(2, o); },
                     "constriction needs cognitive + social > 4, got 3.05");
  o = PsoOptions{};
  o.social = std::nan("");
  expect_throws_with([&] { ParticleSwarm(2, o); }, "social must be finite, got nan");
  o = PsoOptions{};
  o.max_velocity_fraction = 0.0;
  expect_throws_with([&] { ParticleSwarm(2, o); }, "max_velocity_fraction must be positive, got 0");
  expect_throws_with([&] { ParticleSwarm(0); }, "dimension must be positive, got 0");

  ParticleSwarm swarm(2);
  const double lower[2] = {0, 1}, upper[2] = {1, 0};
  expect_throws_with([&] { swarm.minimize([](const double*) { return 0.0; }, lower, upper); },
                     "lower bound 1 exceeds upper bound 0 in dimension 1");
  const double nan_lower[2] = {std::nan(""), 0};
  expect_throws_with([&] { swarm.minimize([](const double*) { return 0.0; }, nan_lower, upper); },
                     "bounds of dimension 0 must be finite, got [nan, 1]");
}

TEST(AllocationCounter, CountsHeapAllocations) {
  // The zero-allocation tests are only as good as the counter behind them.
  const long before = g_allocations.load();
  std::vector<double> v(1000, 1.0);
  volatile double sink = v[999];
  (void)sink;
  EXPECT_GE(g_allocations.load() - before, 1);
}

// ---------------------------------------------------------------------------------------------
// PsoPlanner's pruned obstacle set (the obstacles within d0 + 2 reach) against brute force.

TEST(PsoPlanner, PrunedFitnessEqualsTheBruteForceOneBitForBit) {
  // Many seeded random fields; every footprint, both backends, the paper's step and a long exact
  // arc with a large influence distance and the arc check (the pruned set beside the full one).
  // Every scored command's clearance must be the very number of a scan over every obstacle.
  PsoParams arc = PsoParams::paper();
  arc.horizon_steps = 8;
  arc.integration = Integration::ExactArc;
  arc.influence_distance = 1000.0;
  arc.check_arc = true;
  arc.bearing_weight = 1.0;
  arc.safety_margin = 0.05;
  arc.limits.max_linear_acceleration = 2.0;
  arc.limits.max_angular_acceleration = 4.0;
  const Footprint footprints[] = {Footprint::circle(1e-6), Footprint::circle(0.4),
                                  Footprint::rectangle()};
  const int counts[] = {0, 1, 4, 30, 120, 400};
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int cases = 0, pruned = 0;
  for (int field = 0; field < 24; ++field) {
    const int n = counts[field % 6];
    const World world = random_field(rng, n, 4.0 + 0.05 * n, 1.0);
    for (const ClearanceBackend backend : {ClearanceBackend::Analytic, ClearanceBackend::Fcl}) {
      for (PsoParams params : {PsoParams::paper(), arc}) {
        params.clearance_backend = backend;
        for (const Footprint& fp : footprints) {
          PsoPlanner planner(params, fp);
          LocalClearance all(fp, backend);
          const Pose2 pose(0.3 * (u(rng) - 0.5), 0.3 * (u(rng) - 0.5), 6.0 * (u(rng) - 0.5));
          all.gather(world, square_region(pose.position(), kInf), pose.position());
          const PlannerState state{pose, {0.8 * u(rng), 3.0 * (u(rng) - 0.5)}};
          const Vec2 waypoint(6.0 * (u(rng) - 0.5), 6.0 * (u(rng) - 0.5));
          planner.prepare(state, waypoint, world);
          const bool saturated = std::isfinite(params.influence_distance);
          // Commands across the acceleration window (it holds the comfort window).
          const CommandWindow hard =
              CommandWindow::around(params.limits, state.last_command, params.dt);
          for (int k = 0; k < 60; ++k) {
            const Command c{hard.v_min + (hard.v_max - hard.v_min) * u(rng),
                            hard.w_min + (hard.w_max - hard.w_min) * u(rng)};
            const PsoCandidate got = planner.evaluate(c);
            const Pose2 want = reference_prediction(params, pose, c.v, c.w);
            ASSERT_EQ(got.predicted.x, want.x);
            ASSERT_EQ(got.predicted.y, want.y);
            ASSERT_EQ(got.predicted.theta, want.theta);
            const double rho = all.clearance(want, saturated ? params.influence_distance : kInf);
            // The margin is crossed by the same number, or neither is.
            if (got.collision && !std::isinf(got.fitness)) continue;
            ASSERT_EQ(got.clearance, rho) << "field " << field << ", " << n
                                          << " obstacles, command (" << c.v << ", " << c.w << ")";
            ++cases;
          }
          pruned += planner.diagnostics().gathered < static_cast<int>(world.size());
          planner.compute(state, waypoint, world);
          pruned += planner.diagnostics().gathered < static_cast<int>(world.size());
        }
      }
    }
  }
  EXPECT_GT(cases, 10000);
  EXPECT_GT(pruned, 100);  // the pruned set is smaller than the world in most fields
}

TEST(PsoPlanner, PrunedStepChoosesTheBruteForceCommand) {
  // The paper's planner (Eq. (10), alpha3 / rho unsaturated) against a swarm with the same seed
  // whose objective scans every obstacle: the same command and fitness, bit for bit.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int differing_from_brake = 0;
  for (int field = 0; field < 60; ++field) {
    const int n = 1 + static_cast<int>(field * field * 0.3);
    const World world = random_field(rng, n, 5.0 + 0.03 * n, 1.2);
    const ClearanceBackend backend =
        field % 3 == 0 ? ClearanceBackend::Fcl : ClearanceBackend::Analytic;
    const Footprint fp = field % 2 ? Footprint::circle(field % 4 == 1 ? 1e-6 : 0.3)
                                   : Footprint::rectangle(0.8, 0.5, 0.2);
    PsoParams params = PsoParams::paper();
    params.clearance_backend = backend;
    params.swarm.seed = static_cast<std::uint64_t>(field);
    PsoPlanner planner(params, fp);
    const Pose2 pose(0.1 * (u(rng) - 0.5), 0.1 * (u(rng) - 0.5), 6.0 * (u(rng) - 0.5));
    const Vec2 waypoint(8.0 * (u(rng) - 0.5), 8.0 * (u(rng) - 0.5));
    const Command got = planner.compute({pose, {0.0, 0.0}}, waypoint, world);
    ASSERT_TRUE(planner.diagnostics().feasible);
    EXPECT_LE(planner.diagnostics().gathered, n);

    LocalClearance all(fp, backend);
    all.gather(world, square_region(pose.position(), kInf), pose.position());
    const double T = params.dt * params.horizon_steps;
    auto brute = [&](const double* x) {
      const Pose2 q = reference_prediction(params, pose, x[0], x[1]);
      const double dx = q.x - waypoint.x(), dy = q.y - waypoint.y();
      double f = params.alpha1 * (dx * dx + dy * dy) + params.alpha2 * std::abs(x[1]) * T + 0.0;
      const double rho = all.clearance(q);
      if (rho <= 0.0) return kInf;  // the paper's margin is 0 and the start is free
      return f + params.alpha3 / rho;
    };
    ParticleSwarm swarm(2, params.swarm);
    const CommandWindow& win = planner.window();
    const double lower[2] = {win.v_min, win.w_min}, upper[2] = {win.v_max, win.w_max};
    const PsoResult& r = swarm.minimize(brute, lower, upper);
    EXPECT_EQ(got.v, swarm.best()[0]) << "field " << field;
    EXPECT_EQ(got.w, swarm.best()[1]) << "field " << field;
    EXPECT_EQ(planner.diagnostics().fitness, r.fitness) << "field " << field;
    differing_from_brake += got.v > 0.0;
  }
  EXPECT_GT(differing_from_brake, 30);
}

TEST(PsoPlanner, PaperStepAllocatesNothingAfterWarmUp) {
  std::mt19937 rng(3);
  const World world = random_field(rng, 500, 12.0, 1.2);
  for (const ClearanceBackend backend : {ClearanceBackend::Analytic, ClearanceBackend::Fcl}) {
    for (const Footprint& fp : {Footprint::rectangle(), Footprint::circle(1e-6)}) {
      PsoParams params = PsoParams::paper();
      params.clearance_backend = backend;
      PsoPlanner pso(params, fp);
      pso.compute({Pose2(0, 0, 0), {0.5, 0.0}}, Vec2(4, 1), world);
      const long before = g_allocations.load();
      for (int k = 0; k < 5; ++k) {
        pso.compute({Pose2(0.05 * k, 0, 0.1 * k), {0.5, 0.1}}, Vec2(4, 1), world);
      }
      EXPECT_EQ(g_allocations.load() - before, 0);
      EXPECT_LT(pso.diagnostics().gathered, 100);  // the pruned set, not the 500
    }
  }
}
