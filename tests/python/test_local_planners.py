"""The local planners and the generic PSO optimiser through the bindings."""

import copy
import math
import pickle
import re

import numpy as np
import pytest

import chairnav as cn

CHAIR = cn.Footprint.rectangle()
DISC = cn.Footprint.circle(radius=0.4)


def random_world(rng, n, half_extent=3.0, keep_free=(0.0, 0.0), free_radius=1.0):
    """Random rotated boxes and discs, none centred within `free_radius` of `keep_free`."""
    world = cn.World()
    while len(world) < n:
        c = rng.uniform(-half_extent, half_extent, 2)
        if np.hypot(*(c - keep_free)) < free_radius:
            continue
        if rng.uniform() < 0.7:
            size, angle = rng.uniform(0.1, 0.6, 2), rng.uniform(-math.pi, math.pi)
            world.add_box(center=c, size=size, angle=angle)
        else:
            world.add_circle(center=c, radius=rng.uniform(0.05, 0.3))
    return world


def grid_minimum(planner, n=101):
    """Lowest Eq. (10) value on an n x n grid over the window of the last prepare()."""
    win = planner.window
    v = np.linspace(win.v_min, win.v_max, n)
    w = np.linspace(win.w_min, win.w_max, n)
    f = planner.evaluate_grid(v, w)
    return f.min()


# ---------------------------------------------------------------------------------------------
# The contract of the Python surface


def test_contract_example_returns_a_command_within_the_limits():
    world = cn.World()
    world.add_box(center=(3.0, 0.4), size=(0.5, 0.5))
    pso = cn.PsoPlanner(cn.PsoParams(particles=100, iterations=30, seed=0), footprint=CHAIR)
    cmd = pso.compute(cn.Pose2(0.0, 0.0, 0.0), waypoint=(5.0, 0.0), world=world)
    assert isinstance(cmd, cn.Command)
    assert 0.0 <= cmd.v <= 0.8 and abs(cmd.w) <= 1.5
    d = pso.diagnostics
    # At most 30 iterations: the swarm stops once 5 bring no improvement.
    assert d.feasible and 5 < d.iterations <= 30 and d.evaluations == 100 * d.iterations
    terms = d.distance_term + d.heading_term + d.clearance_term + d.bearing_term
    assert d.fitness == pytest.approx(terms)
    predicted = pso.evaluate(cmd).predicted
    true = world.clearance(CHAIR, predicted)
    # The planner measures obstacles within its influence distance only (+inf beyond).
    if math.isinf(d.clearance):
        assert true >= pso.params.influence_distance
    else:
        assert d.clearance == pytest.approx(true, abs=1e-9)
    assert pso.name == "pso"
    # last_command is a keyword (acceleration limits, warm start)
    cmd2 = pso.compute(cn.Pose2(0, 0, 0), waypoint=(5, 0), world=world, last_command=cmd)
    assert 0.0 <= cmd2.v <= 0.8


@pytest.mark.parametrize("distance", [5.0, 0.05])
def test_paper_preset_free_space_way_point_ahead_closed_form(distance):
    # One Euler period: d_f = (D - v dt)^2, so v* = min(v_max, D / dt) and w* = 0.
    p = cn.PsoParams.paper()
    pso = cn.PsoPlanner(p, footprint=DISC)
    waypoint = (distance * math.cos(0.3), distance * math.sin(0.3))
    cmd = pso.compute(cn.Pose2(0, 0, 0.3), waypoint=waypoint, world=cn.World())
    v_star = min(0.8, distance / p.dt)
    assert cmd.w == pytest.approx(0.0, abs=1e-2)
    assert cmd.v == pytest.approx(v_star, abs=0.05)
    f_star = p.alpha1 * (distance - v_star * p.dt) ** 2
    assert pso.diagnostics.fitness == pytest.approx(f_star, abs=1e-4)


def test_default_free_space_way_point_ahead_closed_form():
    p = cn.PsoParams()
    T = p.dt * p.horizon_steps
    for distance in (5.0, 0.6):
        pso = cn.PsoPlanner(p, footprint=CHAIR)
        last = cn.Command(0.8, 0.0)
        pose, world = cn.Pose2(0, 0, 0), cn.World()
        v_star = min(0.8, distance / T)
        # Already braking at the comfort cap when v* is below the speed (the jerk limit keeps
        # the next acceleration near the last one), steady at v_max otherwise.
        a_last = -p.comfort_max_dv / p.dt if v_star < last.v else 0.0
        cmd = pso.compute(pose, waypoint=(distance, 0.0), world=world, last_command=last,
                          last_acceleration=a_last)
        assert cmd.w == pytest.approx(0.0, abs=1e-3)
        # v* = min(v_max, D / T), reached at the comfort cap of comfort_max_dv per step.
        assert cmd.v == pytest.approx(max(v_star, last.v - p.comfort_max_dv), abs=5e-3)


def test_paper_fitness_matches_a_numpy_reference_of_eq10():
    # An independent implementation: Eq. (8) Euler step, Eq. (9), Eq. (10) with rho the distance
    # from the disc footprint to the nearest axis-aligned box.
    rng = np.random.default_rng(1)
    boxes = [(rng.uniform(-3, 3, 2), rng.uniform(0.2, 0.8, 2)) for _ in range(8)]
    boxes = [(c, s) for c, s in boxes if np.hypot(*c) > 1.2]
    world = cn.World()
    for c, s in boxes:
        world.add_box(center=c, size=s)
    p = cn.PsoParams.paper()
    pso = cn.PsoPlanner(p, footprint=DISC)
    pose, wp = cn.Pose2(0.1, -0.2, 0.4), (2.5, 1.0)
    pso.prepare(pose, wp, world)
    for v, w in rng.uniform([0, -1.5], [0.8, 1.5], (50, 2)):
        x = pose.x + v * math.cos(pose.theta) * p.dt
        y = pose.y + v * math.sin(pose.theta) * p.dt
        gaps = [np.maximum(np.abs(np.array([x, y]) - c) - s / 2, 0.0) for c, s in boxes]
        rho = min(np.hypot(*g) for g in gaps) - DISC.radius
        d_f = (x - wp[0]) ** 2 + (y - wp[1]) ** 2
        expected = p.alpha1 * d_f + p.alpha2 * abs(w * p.dt) + p.alpha3 / rho
        got = pso.evaluate(cn.Command(v, w))
        assert got.fitness == pytest.approx(expected, rel=1e-9)
        assert got.predicted.x == pytest.approx(x) and got.predicted.y == pytest.approx(y)


def test_best_fitness_matches_a_dense_grid_search_over_random_states():
    rng = np.random.default_rng(2)
    for params, tol in ((cn.PsoParams(seed=3), 2e-3), (cn.PsoParams.paper(), 2e-2)):
        compared = 0
        for trial in range(20):
            fp = CHAIR if trial % 2 else DISC
            pso = cn.PsoPlanner(params, footprint=fp)
            world = random_world(rng, 15, 4.0, free_radius=1.2)
            pose = cn.Pose2(*rng.uniform(-0.2, 0.2, 2), rng.uniform(-math.pi, math.pi))
            last = cn.Command(rng.uniform(0, 0.8), rng.uniform(-1.5, 1.5))
            wp = tuple(rng.uniform(-4, 4, 2))
            pso.compute(pose, wp, world, last_command=last)
            found = pso.diagnostics.fitness
            pso.prepare(pose, wp, world, last_command=last)
            best = grid_minimum(pso)
            if not math.isfinite(best):
                continue
            compared += 1
            assert (found - best) / max(1.0, abs(best)) < tol, trial
        assert compared >= 15


def test_no_collision_when_a_free_command_exists_and_same_seed_same_command():
    rng = np.random.default_rng(4)
    for trial in range(30):
        world = random_world(rng, 40, 2.5, free_radius=0.9)
        pose = cn.Pose2(0, 0, rng.uniform(-math.pi, math.pi))
        if world.clearance(CHAIR, pose) <= 0:
            continue
        a = cn.PsoPlanner(cn.PsoParams(seed=trial), footprint=CHAIR)
        b = cn.PsoPlanner(cn.PsoParams(seed=trial), footprint=CHAIR)
        ca = a.compute(pose, (2.0, 1.0), world)
        cb = b.compute(pose, (2.0, 1.0), world)
        assert (ca.v, ca.w) == (cb.v, cb.w)
        a.prepare(pose, (2.0, 1.0), world)
        if math.isfinite(grid_minimum(a, 41)):
            assert a.diagnostics.feasible
            assert not a.evaluate(ca).collision
    # reset() restarts the stream
    world = random_world(rng, 10)
    p = cn.PsoPlanner(cn.PsoParams(seed=7), footprint=CHAIR)
    first = [p.compute(cn.Pose2(0, 0, 0.1 * k), (3, 1), world) for k in range(3)]
    p.reset()
    again = [p.compute(cn.Pose2(0, 0, 0.1 * k), (3, 1), world) for k in range(3)]
    assert [tuple(c) for c in first] == [tuple(c) for c in again]


def test_every_planner_respects_limits_and_the_acceleration_window():
    rng = np.random.default_rng(5)
    limits = cn.UnicycleLimits(max_linear_velocity=0.6, max_angular_velocity=1.2,
                               max_linear_acceleration=0.8, max_angular_acceleration=2.5)
    planners = [
        cn.PsoPlanner(cn.PsoParams(limits=limits, particles=30, iterations=10), footprint=CHAIR),
        cn.PsoPlanner(
            cn.PsoParams(**{**cn.PsoParams.paper().to_dict(), "limits": limits, "particles": 30}),
            footprint=CHAIR,
        ),
        cn.PotentialFieldPlanner(
            cn.PotentialFieldParams(limits=limits, speed=0.9), footprint=CHAIR
        ),
        cn.DwaPlanner(cn.DwaParams(limits=limits, v_samples=5, w_samples=7), footprint=CHAIR),
        cn.PurePursuitPlanner(cn.PurePursuitParams(limits=limits), footprint=CHAIR),
    ]
    for trial in range(60):
        world = random_world(rng, 10, free_radius=0.8)
        pose = cn.Pose2(0, 0, rng.uniform(-math.pi, math.pi))
        last = cn.Command(rng.uniform(-0.2, 1.0), rng.uniform(-2, 2))
        prev = cn.Unicycle(limits).clamp(last)
        wp = tuple(rng.uniform(-3, 3, 2))
        for planner in planners:
            c = planner.compute(pose, wp, world, last_command=last)
            assert 0.0 <= c.v <= 0.6 and abs(c.w) <= 1.2, planner.name
            assert abs(c.v - prev.v) <= 0.08 + 1e-12, planner.name
            assert abs(c.w - prev.w) <= 0.25 + 1e-12, planner.name


def test_paper_preset_cannot_turn_a_disc_chair_toward_a_side_way_point():
    paper = cn.PsoPlanner(cn.PsoParams.paper(), footprint=DISC)
    default = cn.PsoPlanner(cn.PsoParams(), footprint=DISC)
    assert paper.compute(cn.Pose2(0, 0, 0), (0, 3), cn.World()).w == pytest.approx(0, abs=1e-3)
    assert default.compute(cn.Pose2(0, 0, 0), (0, 3), cn.World()).w > 0.25


def test_closed_loop_gap_in_a_wall_without_collision():
    world = cn.World()
    world.add_box(center=(3, 1.5), size=(0.4, 3.0))
    world.add_box(center=(3, -2.5), size=(0.4, 3.0))
    waypoints = [(1.5, -0.5), (4.5, -0.5), (7.0, 1.0)]
    for planner in (cn.PsoPlanner(cn.PsoParams(), footprint=CHAIR),):
        pose, last, k, steps = cn.Pose2(0, 0, 0), cn.Command(), 0, 0
        unicycle = cn.Unicycle()
        while k < len(waypoints) and steps < 400:
            if math.hypot(pose.x - waypoints[k][0], pose.y - waypoints[k][1]) < 0.3:
                k += 1
                continue
            last = planner.compute(pose, waypoints[k], world, last_command=last)
            pose = unicycle.step(pose, last, 0.1)
            steps += 1
            assert world.clearance(CHAIR, pose) > 0.0
        assert k == len(waypoints)


# ---------------------------------------------------------------------------------------------
# Potential field and DWA


def test_potential_field_heads_to_the_way_point_and_repels_with_khatibs_law():
    pf = cn.PotentialFieldPlanner(cn.PotentialFieldParams(), footprint=CHAIR)
    cmd = pf.compute(cn.Pose2(0, 0, 0.2), (3 * math.cos(0.5), 3 * math.sin(0.5)), cn.World())
    assert cmd.v == 0.5
    assert cmd.w == pytest.approx(2.0 * 0.3)
    world = cn.World()
    world.add_circle(center=(0.0, 1.0), radius=0.2)
    p = cn.PotentialFieldParams()
    disc_pf = cn.PotentialFieldPlanner(p, footprint=DISC)
    disc_pf.compute(cn.Pose2(0, 0, 0), (5, 0), world)
    d = 0.4
    push = p.repulsion_gain * (1 / d - 1 / p.influence_distance) / d**2
    assert disc_pf.repulsion == pytest.approx([0.0, -push])
    # an obstacle ahead-left pushes the chair to the right
    ahead = cn.World()
    ahead.add_circle(center=(1.6, 0.5), radius=0.3)
    assert pf.compute(cn.Pose2(0, 0, 0), (5, 0), ahead).w < -0.1


def test_dwa_accelerates_within_its_window_and_turns_away_from_an_obstacle():
    dwa = cn.DwaPlanner(cn.DwaParams(), footprint=CHAIR)
    cmd = dwa.compute(cn.Pose2(0, 0, 0), (5, 0), cn.World(), last_command=cn.Command(0.3, 0.0))
    assert cmd.v == pytest.approx(0.4) and cmd.w == pytest.approx(0.0)
    assert dwa.window.v_min == pytest.approx(0.2) and dwa.window.w_max == pytest.approx(0.3)
    world = cn.World()
    world.add_circle(center=(2.2, 0.45), radius=0.3)
    pose, last, heading_min = cn.Pose2(0, 0, 0), cn.Command(0.4, 0), 0.0
    unicycle = cn.Unicycle(dwa.params.limits)
    for _ in range(60):
        last = dwa.compute(pose, (5, 0), world, last_command=last)
        pose = unicycle.step(pose, last, 0.1)
        heading_min = min(heading_min, pose.theta)
        assert world.clearance(CHAIR, pose) > 0
    assert heading_min < -0.1 and pose.x > 2.5


# ---------------------------------------------------------------------------------------------
# Parameters


@pytest.mark.parametrize(
    "cls, kwargs, message",
    [
        (cn.PsoParams, {"particles": 0}, "particles must be positive, got 0"),
        (cn.PsoParams, {"iterations": -1}, "iterations must be positive, got -1"),
        (cn.PsoParams, {"alpha1": float("nan")}, "alpha1 must be finite, got nan"),
        (cn.PsoParams, {"alpha2": -1.0}, "alpha2 must be non-negative, got -1"),
        (cn.PsoParams, {"dt": 0.0}, "dt must be positive, got 0"),
        (cn.PsoParams, {"horizon_steps": 0}, "horizon_steps must be positive, got 0"),
        (
            cn.PsoParams,
            {"variant": "swarmy"},
            "variant must be 'paper', 'inertia' or 'constriction', got 'swarmy'",
        ),
        (
            cn.PsoParams,
            {"integration": "rk4"},
            "integration must be 'euler' or 'exact-arc', got 'rk4'",
        ),
        (
            cn.PsoParams,
            {"clearance_backend": "gpu"},
            "clearance_backend must be 'analytic' or 'fcl', got 'gpu'",
        ),
        (cn.PsoParams, {"cognitive": 1.0}, "constriction needs cognitive + social > 4, got 3.05"),
        (
            cn.PotentialFieldParams,
            {"influence_distance": -1.0},
            "influence_distance must be positive, got -1",
        ),
        (cn.PotentialFieldParams, {"speed": float("nan")}, "speed must be finite, got nan"),
        (cn.DwaParams, {"v_samples": 0}, "v_samples must be positive, got 0"),
        (cn.DwaParams, {"heading_weight": float("nan")}, "heading_weight must be finite, got nan"),
        (cn.PsoOptions, {"particles": 0}, "particles must be positive, got 0"),
    ],
)
def test_bad_parameters_raise_value_error_naming_the_parameter(cls, kwargs, message):
    with pytest.raises(ValueError, match="^" + re.escape(message) + "$"):
        cls(**kwargs)


def test_negative_limits_and_fields_set_later_are_rejected_by_the_planner():
    with pytest.raises(ValueError, match="max_linear_velocity must be positive, got -1"):
        cn.PsoParams(limits=cn.UnicycleLimits(max_linear_velocity=-1.0))
    p = cn.PsoParams()
    p.limits.max_angular_velocity = -2.0
    with pytest.raises(ValueError, match="max_angular_velocity must be positive, got -2"):
        cn.PsoPlanner(p, footprint=CHAIR)
    d = cn.DwaParams()
    d.horizon = 0.0
    with pytest.raises(ValueError, match="horizon must be positive, got 0"):
        cn.DwaPlanner(d, footprint=CHAIR)
    with pytest.raises(ValueError, match=r"waypoint must be a pair of numbers"):
        cn.PsoPlanner().compute(cn.Pose2(), waypoint=(1, 2, 3), world=cn.World())
    with pytest.raises(ValueError, match=r"waypoint must be finite, got \(nan, 0\)"):
        cn.PsoPlanner().compute(cn.Pose2(), waypoint=(float("nan"), 0), world=cn.World())


def test_params_round_trip_through_dicts_pickle_and_copy():
    paper = cn.PsoParams.paper()
    objects = (
        paper,
        cn.PsoParams(seed=5, alpha3=0.2),
        cn.PotentialFieldParams(speed=0.3),
        cn.DwaParams(w_samples=9),
        cn.PurePursuitParams(lookahead_dist=1.2, use_velocity_scaled_lookahead_dist=True),
    )
    for obj in objects:
        kwargs = {
            k: (cn.UnicycleLimits(**v) if k == "limits" else v) for k, v in obj.to_dict().items()
        }
        for clone in (pickle.loads(pickle.dumps(obj)), copy.deepcopy(obj), type(obj)(**kwargs)):
            assert clone.to_dict() == obj.to_dict()
    assert paper.variant == "paper" and paper.integration == "euler" and paper.horizon_steps == 1
    assert math.isinf(paper.influence_distance) and not paper.check_arc
    assert paper.bearing_weight == 0 and not paper.warm_start
    default = cn.PsoParams()
    assert default.variant == "constriction" and default.integration == "exact-arc"
    assert default.particles == 100
    default.integration = cn.Integration.EULER  # the core enum works too
    assert default.integration == "euler"
    assert "alpha1=2.0" in repr(default)


# ---------------------------------------------------------------------------------------------
# The generic optimiser and the clearance helper


def test_particle_swarm_minimises_a_python_function_in_a_box():
    f = lambda x: float((x[0] - 0.3) ** 2 + (x[1] + 0.7) ** 2 + (x[2] - 1.0) ** 2)  # noqa: E731
    swarm = cn.ParticleSwarm(3, cn.PsoOptions(seed=1, iterations=80))
    best, result = swarm.minimize(f, [-1, -1, -1], [1, 1, 1])
    assert best == pytest.approx([0.3, -0.7, 1.0], abs=1e-3)  # the last coordinate on its bound
    assert result.evaluations == 100 * 80 and result.fitness == pytest.approx(f(best))
    paper_swarm = cn.ParticleSwarm(2, cn.PsoOptions.paper())
    best_p, _ = paper_swarm.minimize(lambda x: float(x[0] + x[1]), [0, 0], [1, 1])
    assert list(best_p) == [0.0, 0.0]
    assert cn.ParticleSwarm.constriction_factor(4.1) == pytest.approx(0.7298437881)
    guess_seen = []
    cn.ParticleSwarm(2, cn.PsoOptions(particles=3, iterations=1)).minimize(
        lambda x: guess_seen.append(tuple(x)) or 0.0, [0, 0], [1, 1], guesses=[[0.25, 0.5]])
    assert guess_seen[0] == (0.25, 0.5)

    def boom(x):
        raise RuntimeError("objective failed")

    with pytest.raises(RuntimeError, match="objective failed"):
        cn.ParticleSwarm(2).minimize(boom, [0, 0], [1, 1])
    with pytest.raises(ValueError, match="lower bound 1 exceeds upper bound 0 in dimension 0"):
        cn.ParticleSwarm(1).minimize(lambda x: 0.0, [1], [0])


def test_local_clearance_matches_the_world_and_checks_arcs():
    rng = np.random.default_rng(9)
    world = random_world(rng, 12, free_radius=0.0)
    for fp in (CHAIR, DISC):
        for backend in ("analytic", "fcl"):
            lc = cn._core.LocalClearance(fp, clearance_backend=backend)
            lc.gather(world, radius=math.inf, center=(0, 0))
            assert lc.gathered == len(world)
            for _ in range(40):
                pose = cn.Pose2(*rng.uniform(-2.5, 2.5, 2), rng.uniform(-math.pi, math.pi))
                ref = world.clearance(fp, pose)
                if ref > 1e-6:
                    assert lc.clearance(pose) == pytest.approx(ref, abs=1e-6)
                elif ref < -1e-6:
                    assert lc.clearance(pose) <= 0
    wall = cn.World()
    wall.add_box(center=(3.0, 0.0), size=(0.2, 4.0))
    lc = cn._core.LocalClearance(DISC)
    lc.gather(wall, radius=10.0, center=(0, 0))
    arc = lc.check_arc(cn.Pose2(0, 0, 0), v=0.5, w=0.0, duration=10.0, margin=0.1)
    assert arc.collision and arc.time == pytest.approx((2.9 - 0.4 - 0.1) / 0.5, abs=3e-3)
    assert not lc.check_arc(cn.Pose2(0, 0, math.pi / 2), v=0.5, w=0.0, duration=4.0).collision
