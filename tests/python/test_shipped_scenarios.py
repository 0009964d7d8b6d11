"""The shipped scenarios end to end: what issue 5 promises of every one of them."""

import numpy as np
import pytest

import chairnav as cn

SCENARIOS = cn.list_scenarios()


def true_blocked(scn):
    """Cells any obstacle (known or not) overlaps, on the scenario's planning grid."""
    grid = cn.OccupancyGrid.from_world(
        scn.world, bounds=scn.bounds, resolution=scn.resolution, known_only=False
    )
    return grid.blocked


@pytest.fixture(scope="module")
def pso_runs():
    return {name: (cn.load_scenario(name), cn.simulate(cn.load_scenario(name), planner="pso", seed=0)) for name in SCENARIOS}


@pytest.mark.parametrize("name", SCENARIOS)
def test_pso_reaches_the_goal_safely_within_limits(pso_runs, name):
    scn, run = pso_runs[name]
    assert run.status == "reached", f"{name}: {run.status}"
    assert np.hypot(run.x[-1] - scn.goal[0], run.y[-1] - scn.goal[1]) < 0.6
    lim = scn.limits
    assert run.v.min() >= 0.0 and run.v.max() <= lim.max_linear_velocity + 1e-9
    assert np.abs(run.w).max() <= lim.max_angular_velocity + 1e-9
    assert run.clearance.min() > 0.0  # never touching a true obstacle


def unknown_on_initial_path(name):
    """Whether an unknown obstacle blocks the initial D* path (the prior map does not show it)."""
    scn = cn.load_scenario(name)
    run = cn.simulate(scn, planner="pso", seed=0, max_time=0.1)
    path = np.asarray(run.initial_path).reshape(-1, 2)
    return bool(true_blocked(scn)[path[:, 0], path[:, 1]].any())


# Only the scenarios where the case arises; that at least one does is checked below.
BLOCKED_ON_PATH = [name for name in SCENARIOS if unknown_on_initial_path(name)]


def test_some_shipped_scenario_hides_an_obstacle_on_the_initial_path():
    assert "paper-fig1" in BLOCKED_ON_PATH


@pytest.mark.parametrize("name", BLOCKED_ON_PATH)
def test_unknown_obstacles_on_the_initial_path_are_found_and_avoided(pso_runs, name):
    scn, run = pso_runs[name]
    blocked = true_blocked(scn)
    assert len(run.sensed_cells) > 0
    assert run.metrics["replans"] >= 1
    last = np.asarray(run.replans[-1]["path"]).reshape(-1, 2)
    assert not blocked[last[:, 0], last[:, 1]].any(), "the last re-plan crosses an obstacle"


def test_paper_fig1_discovers_its_unknown_obstacles(pso_runs):
    scn, run = pso_runs["paper-fig1"]
    assert run.metrics["replans"] >= 1 and len(run.sensed_cells) > 0


#: Where pure pursuit (Nav2's defaults scaled to the chair, one parameter set for all) was
#: measured to arrive: everywhere, since the navigator tracks the tight passages (without that,
#: it stalls at a doorway of the small house: next test).
PURE_PURSUIT_ARRIVES = list(SCENARIOS)


@pytest.mark.parametrize("name", PURE_PURSUIT_ARRIVES)
def test_pure_pursuit_reaches_the_goal_without_contact(name):
    scn = cn.load_scenario(name)
    run = cn.simulate(scn, planner="pure-pursuit", seed=0)
    assert run.status == "reached", f"{name}: {run.status}"
    assert run.clearance.min() > 0.0
    assert run.v.min() >= 0.0 and run.v.max() <= scn.limits.max_linear_velocity + 1e-9


def test_pure_pursuit_in_the_small_house_ends_stuck_saying_why_without_contact():
    # Without tracking the tight passages (as before it landed), it stalls at a doorway.
    scn = cn.load_scenario("small-house")
    run = cn.simulate(scn, planner="pure-pursuit", seed=0, navigator={"track_tight": False})
    assert run.status == "stuck" and run.reason.startswith("no progress for 30 s")
    assert run.clearance.min() > 0.0
    # Normal driving never reverses; only the (slow) reverse recovery does.
    forward = np.array(run.recovery) != "reverse"
    assert run.v[forward].min() >= 0.0 and run.v.min() >= -0.2 - 1e-12


def test_u_shape_traps_a_pure_potential_field_but_not_one_following_dstar():
    scn = cn.load_scenario("paper-case2")
    pure = cn.simulate(scn, planner="potential-field", seed=0, use_global_planner=False)
    assert pure.status == "stuck" and pure.reason.startswith("no progress for 30 s")
    guided = cn.simulate(scn, planner="potential-field", seed=0)
    assert guided.status == "reached"


def test_runs_are_deterministic_with_a_seed():
    scn = cn.load_scenario("paper-case1")
    a = cn.simulate(scn, planner="pso", seed=7)
    b = cn.simulate(scn, planner="pso", seed=7)
    for field in ("x", "y", "theta", "v", "w"):
        np.testing.assert_array_equal(getattr(a, field), getattr(b, field))
