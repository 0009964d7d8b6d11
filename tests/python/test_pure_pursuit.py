"""Regulated Pure Pursuit (Nav2's RPP) through the bindings and in the closed loop."""

import copy
import math
import pickle
import re

import pytest

import chairnav as cn
from test_navigation import scenario

CHAIR = cn.Footprint.rectangle()


def unlimited(**kwargs):
    """Default params without acceleration limits: the closed forms without the window."""
    inf = math.inf
    limits = cn.UnicycleLimits(max_linear_acceleration=inf, max_angular_acceleration=inf)
    return cn.PurePursuitParams(limits=limits, **kwargs)


def test_defaults_are_nav2s_scaled_to_the_chair_and_round_trip():
    p = cn.PurePursuitParams()
    assert p.desired_linear_vel == 0.8 and p.lookahead_dist == pytest.approx(0.6 * 1.6)
    assert (p.min_lookahead_dist, p.max_lookahead_dist) == pytest.approx((0.3 * 1.6, 0.9 * 1.6))
    assert p.regulated_linear_scaling_min_radius == pytest.approx(0.9 * 1.6)
    assert p.rotate_to_heading_min_angle == 0.785 and p.lookahead_time == 1.5
    assert p.limits.max_angular_acceleration == 3.2 and p.clearance_backend == "fcl"
    assert not p.use_velocity_scaled_lookahead_dist
    assert "lookahead_dist=0.96" in repr(p)
    q = cn.PurePursuitParams(cost_scaling_dist=0.3, use_rotate_to_heading=False)
    for clone in (pickle.loads(pickle.dumps(q)), copy.deepcopy(q)):
        assert clone.to_dict() == q.to_dict()
    planner = cn.PurePursuitPlanner(q, footprint=CHAIR)
    assert planner.name == "pure-pursuit"
    copy_ = planner.params  # a copy: writing to it does not reach the planner
    copy_.cost_scaling_dist = 5.0
    assert planner.params.cost_scaling_dist == 0.3


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"lookahead_dist": 0.0}, "lookahead_dist must be positive, got 0"),
        (
            {"max_lookahead_dist": 0.2},
            "max_lookahead_dist must be at least min_lookahead_dist (0.48), got 0.2",
        ),
        ({"cost_scaling_gain": 2.0}, "cost_scaling_gain must be at most 1, got 2"),
        ({"desired_linear_vel": float("nan")}, "desired_linear_vel must be finite, got nan"),
        ({"rotate_to_heading_min_angle": 4.0}, "rotate_to_heading_min_angle must be at most pi, got 4"),
        ({"clearance_backend": "gpu"}, "clearance_backend must be 'analytic' or 'fcl', got 'gpu'"),
        ({"dt": -0.1}, "dt must be positive, got -0.1"),
    ],
)
def test_bad_parameters_raise_value_error_naming_the_field(kwargs, message):
    with pytest.raises(ValueError, match="^" + re.escape(message) + "$"):
        cn.PurePursuitParams(**kwargs)


def test_fields_set_later_are_checked_by_the_planner():
    p = cn.PurePursuitParams()
    p.safety_margin = -1.0
    with pytest.raises(ValueError, match="safety_margin must be non-negative, got -1"):
        cn.PurePursuitPlanner(p)


def test_closed_forms_of_the_steering_and_the_regulations():
    rpp = cn.PurePursuitPlanner(unlimited(), footprint=CHAIR)
    fast = cn.Command(0.8, 0.0)
    # straight ahead: no turn, the desired speed
    c = rpp.compute(cn.Pose2(0, 0, 0), (5, 0), cn.World(), last_command=fast)
    assert (c.v, c.w) == (0.8, 0.0)
    # a way-point at bearing a: k = 2 sin(a) / L, and the curvature regulation v r / r_min
    a = 0.5
    c = rpp.compute(cn.Pose2(1, 2, 0.3), (1 + 4 * math.cos(0.3 + a), 2 + 4 * math.sin(0.3 + a)),
                    cn.World(), last_command=fast)
    k = 2 * math.sin(a) / 0.96
    assert rpp.last_step.curvature == pytest.approx(k, abs=1e-12)
    assert c.v == pytest.approx(0.8 * (1 / k) / 1.44, abs=1e-12)
    assert c.w == pytest.approx(c.v * k, abs=1e-12)
    # behind on the right: turn on the spot, clockwise
    c = rpp.compute(cn.Pose2(0, 0, 0), (-1, -2), cn.World())
    assert c.v == 0.0 and c.w == -1.5 and rpp.last_step.rotating
    # beside a wall 0.2 m away: desired * d / cost_scaling_dist, floored at 0.4 m/s
    wall = cn.World()
    wall.add_box(center=(2.0, -0.35 - 0.2 - 0.05), size=(8.0, 0.1))
    slow = cn.PurePursuitPlanner(unlimited(regulated_linear_scaling_min_speed=0.0), footprint=CHAIR)
    c = slow.compute(cn.Pose2(0, 0, 0), (5, 0), wall, last_command=fast)
    assert c.v == pytest.approx(0.8 * 0.2 / 0.48, abs=1e-9)
    assert rpp.compute(cn.Pose2(0, 0, 0), (5, 0), wall, last_command=fast).v == 0.4


def test_a_wall_ahead_brakes_and_the_command_stays_in_the_window():
    wall = cn.World()
    wall.add_box(center=(0.85 + 0.2 + 0.1, 0.0), size=(0.2, 4.0))  # 0.2 m ahead of the front
    rpp = cn.PurePursuitPlanner(cn.PurePursuitParams(), footprint=CHAIR)
    c = rpp.compute(cn.Pose2(0, 0, 0), (5, 0), wall, last_command=cn.Command(0.8, 0.0))
    assert not rpp.diagnostics.feasible
    assert c.v == pytest.approx(0.7) and c.w == 0.0  # the hardest braking of the window
    assert rpp.window.v_min == pytest.approx(0.7)
    assert rpp.last_step.braking_scale < 1.0 and rpp.last_step.collision_time < 1.0


def table_world():
    """An unknown round table on the straight line from (0, -4) to (0, 4), a known box aside."""
    w = cn.World()
    w.add_circle(center=(0.2, 0.0), radius=0.6, known=False)
    w.add_box(center=(-2.5, 2.0), size=(1.0, 1.0), known=True)
    return w


def test_closed_loop_finds_an_unknown_table_and_reaches_the_goal_without_contact():
    # (test_navigation's wall_world and u_world, whose D* paths hug a wall's end within a few
    # centimetres of the chair's sweep, end in timeout for pure pursuit: it aims the axle, not
    # the footprint, and stalls with a front corner at the margin; the README says so.)
    run = cn.simulate(scenario(table_world()), planner="pure-pursuit", seed=0)
    assert run.status == "reached"
    assert run.metrics["replans"] >= 1 and len(run.sensed_cells) > 0
    assert run.clearance.min() > 0.1
    assert run.v.min() >= 0.0 and run.v.max() <= 0.8 + 1e-12
    assert abs(run.w).max() <= 1.5 + 1e-12
    assert run.planner == "pure-pursuit"


def test_navigator_factory_and_scenario_params():
    nav = cn.Navigator(cn.World(), ((-6, 6), (-6, 6)), 0.25, CHAIR, (0, -4, math.pi / 2), (0, 4),
                       planner="pure-pursuit", planner_params=cn.PurePursuitParams())
    assert nav.planner == "pure-pursuit" and nav.run() == "reached"
    with pytest.raises(ValueError, match='"dwa" or "pure-pursuit"'):
        cn.Navigator(cn.World(), ((-6, 6), (-6, 6)), 0.25, CHAIR, (0, 0, 0), (1, 1), planner="rpp")
    run = cn.simulate(scenario(cn.World(), planners={"pure-pursuit": {"lookahead_dist": 1.2}}),
                      planner="pure-pursuit")
    assert run.status == "reached"
    with pytest.raises(ValueError, match="unknown field 'lookahead'"):
        cn.simulate(scenario(cn.World(), planners={"pure-pursuit": {"lookahead": 1.2}}),
                    planner="pure-pursuit")
