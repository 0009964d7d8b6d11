"""Issue #12: the comfort-aware PSO (jerk limit, comfort turn rate, turning on the spot first)
and the slow-down before tight passages, through the bindings and on closed-loop runs."""

import math

import chairnav as cn
import numpy as np
import pytest
from chairnav import scenario as sc


def _open_floor(goal=(9.0, 1.5), theta=0.0, resolution=0.1):
    """An empty 10 m x 3 m room, the chair at its west end."""
    return sc.scenario_from_dict({
        "name": "open-floor", "description": "nothing in the way",
        "world": {"bounds": [[0, 10], [0, 3]], "resolution": resolution},
        "obstacles": [],
        "start": {"x": 1.0, "y": 1.5, "theta": theta}, "goal": list(goal),
    })


def _band(run):
    return float(np.max(run.w) - np.min(run.w))


# ----------------------------------------------------------------------------------------------
# Parameters


@pytest.mark.parametrize(
    "field, value, message",
    [
        ("comfort_max_jerk", -1.0, "comfort_max_jerk must be positive, got -1"),
        ("comfort_max_jerk", 0.0, "comfort_max_jerk must be positive, got 0"),
        ("comfort_max_jerk", math.nan, "comfort_max_jerk must be positive, got nan"),
        ("comfort_turn_rate", -0.4, "comfort_turn_rate must be positive, got -0.4"),
        ("comfort_turn_rate", math.nan, "comfort_turn_rate must be positive, got nan"),
        ("rotate_first", 0.0, "rotate_first must be positive, got 0"),
        ("rotate_done", -0.1, "rotate_done must be"),
        ("rotate_done", 2.0, r"rotate_done must be below rotate_first \(1.2 rad\), got 2"),
        ("jerk_clearance", -0.1, "jerk_clearance must be"),
    ],
)
def test_bad_comfort_parameters_raise_naming_the_field(field, value, message):
    with pytest.raises(ValueError, match=message):
        cn.PsoParams(**{field: value})


def test_bad_slow_down_distance_raises_naming_the_field():
    with pytest.raises(ValueError, match="tight_slow_ahead"):
        cn.NavigatorParams(tight_slow_ahead=-1.0)


def test_the_paper_preset_turns_every_comfort_option_off():
    p = cn.PsoParams.paper()
    assert math.isinf(p.comfort_max_jerk)
    assert math.isinf(p.comfort_turn_rate)
    assert math.isinf(p.rotate_first)
    d = cn.PsoParams()
    assert d.comfort_max_jerk == 2.0 and d.comfort_turn_rate == 0.4 and d.rotate_first == 1.2


# ----------------------------------------------------------------------------------------------
# One control step


def test_the_jerk_limit_narrows_the_window_to_the_last_acceleration():
    pso = cn.PsoPlanner(cn.PsoParams())
    world = cn.World()
    J, dt = pso.params.comfort_max_jerk, pso.params.dt
    pso.prepare(cn.Pose2(0, 0, 0), (5.0, 0.0), world, cn.Command(0.4, 0.0), 0.3)
    win, comfort = pso.window, pso.comfort_window
    assert win.v_min == pytest.approx(0.4 + (0.3 - J * dt) * dt, abs=1e-12)
    assert win.v_max == pytest.approx(0.4 + (0.3 + J * dt) * dt, abs=1e-12)
    assert comfort.v_min == pytest.approx(0.35) and comfort.v_max == pytest.approx(0.45)
    # Off, the two windows are one.
    off = cn.PsoPlanner(cn.PsoParams(comfort_max_jerk=math.inf))
    off.prepare(cn.Pose2(0, 0, 0), (5.0, 0.0), world, cn.Command(0.4, 0.0), 0.3)
    assert off.window.v_min == off.comfort_window.v_min
    assert off.window.v_max == off.comfort_window.v_max
    with pytest.raises(ValueError, match="last_acceleration must be finite, got nan"):
        pso.compute(cn.Pose2(0, 0, 0), (5.0, 0.0), world, cn.Command(), math.nan)


def test_at_rest_it_turns_on_the_spot_first():
    pso = cn.PsoPlanner(cn.PsoParams())
    c = pso.compute(cn.Pose2(0, 0, 0), (0.0, 3.0), cn.World(), cn.Command())
    assert pso.diagnostics.rotating
    assert c.v == 0.0 and 0.0 < c.w <= pso.params.comfort_turn_rate
    c = pso.compute(cn.Pose2(0, 0, 0), (3.0, 0.5), cn.World(), cn.Command())
    assert not pso.diagnostics.rotating


# ----------------------------------------------------------------------------------------------
# Closed loop


def test_on_open_floor_the_ride_keeps_the_jerk_and_turn_rate_limits():
    run = cn.simulate(_open_floor(), "pso", seed=0)
    assert run.status == "reached"
    p = cn.PsoParams()
    m = run.metrics
    # Tangential jerk: the acceleration changes by at most J dt per step, speeding up to v_max
    # too (the window tapers before it). The run ends at the goal's tolerance, still moving: the
    # last sample repeats the last command, so the last jerk value is the run's end, not a step.
    dt = run.t[1] - run.t[0]
    jerk = np.diff(np.asarray(run.v), 2) / dt**2
    assert np.max(np.abs(jerk[:-1])) <= p.comfort_max_jerk + 1e-6
    assert m["linear_jerk_max"] == pytest.approx(np.max(np.abs(jerk)), rel=1e-9)
    assert np.max(np.abs(run.w)) <= p.comfort_turn_rate + 1e-9
    assert m["lateral_acc_max"] <= p.max_lateral_acceleration + 1e-9
    # Off, the same run changes its speed in steps.
    off = cn.simulate(_open_floor(), "pso", seed=0, planner_params={"comfort_max_jerk": math.inf})
    assert off.status == "reached"
    assert off.metrics["linear_jerk_max"] > 2 * p.comfort_max_jerk


def test_facing_away_it_turns_on_the_spot_and_never_turns_faster_than_the_comfort_rate():
    # On a coarse grid (as the paper's), where no refined path pivots for it (on fine grids the
    # navigator's own pivot turns the chair at the tracker's rate first).
    run = cn.simulate(_open_floor(theta=math.pi / 2, resolution=0.5), "pso", seed=0)
    assert run.status == "reached"
    v, w = np.asarray(run.v), np.asarray(run.w)
    turning = (v == 0.0) & (np.abs(w) > 0)
    assert turning[:5].all()  # it starts by turning on the spot
    assert np.max(np.abs(w)) <= cn.PsoParams().comfort_turn_rate + 1e-9
    assert np.all(v >= 0.0)


@pytest.mark.parametrize("name", ["paper-case1", "paper-case2", "paper-fig1"])
def test_paper_scenarios_band_at_most_a_third_and_path_no_longer(name):
    """The paper's two claims (issue 12's targets), on the shipped files, seed 0."""
    scn = cn.load_scenario(name)
    pso = cn.simulate(scn, "pso", seed=0)
    pf = cn.simulate(scn, "potential-field", seed=0)
    assert pso.status == pf.status == "reached"
    assert _band(pso) <= _band(pf) / 3.0
    assert pso.metrics["path_length"] <= pf.metrics["path_length"]
    assert pso.metrics["discomfort"] < pf.metrics["discomfort"]


def test_slowing_before_a_tight_passage_removes_the_brake_at_the_handover():
    """Small house: the tracker took over at 0.8 m/s and braked to 0.5 m/s in one step. Since
    the tracker's turn rate ramps (tight_turn_acceleration) its lateral cap no longer cuts the
    speed at the hand-over either: each of the two alone removes the hard brake."""
    scn = cn.load_scenario("small-house")
    inf = float("inf")
    slow = cn.simulate(scn, "pso", seed=0)
    late = cn.simulate(scn, "pso", seed=0,
                       navigator={"tight_slow_ahead": 0.0, "tight_turn_acceleration": inf})
    slow_only = cn.simulate(scn, "pso", seed=0, navigator={"tight_turn_acceleration": inf})
    ramp_only = cn.simulate(scn, "pso", seed=0, navigator={"tight_slow_ahead": 0.0})
    runs = (slow, late, slow_only, ramp_only)
    assert all(r.status == "reached" for r in runs)
    dv = lambda r: float(np.max(-np.diff(r.v)))  # noqa: E731 - the hardest braking step [m/s]
    assert dv(late) > 0.2
    assert max(dv(slow), dv(slow_only), dv(ramp_only)) < 0.15
    assert max(r.metrics["discomfort"] for r in (slow, slow_only, ramp_only)) < (
        late.metrics["discomfort"])


def test_a_disc_chair_weaves_a_slalom_of_posts_with_every_planner():
    """The C++ closed-loop test's slalom (posts 2 m apart, alternating sides), driven by the
    navigator: the swarm alone stops against the third post at the comfort turn rate, the whole
    system gets through (D* Lite's path, the tracker, recoveries)."""
    scn = sc.scenario_from_dict({
        "name": "slalom", "description": "three posts",
        "world": {"bounds": [[-1, 9], [-2.5, 2.5]], "resolution": 0.1},
        "obstacles": [{"type": "circle", "center": [2, 0.6], "radius": 0.3},
                      {"type": "circle", "center": [4, -0.6], "radius": 0.3},
                      {"type": "circle", "center": [6, 0.6], "radius": 0.3}],
        "start": {"x": 0, "y": 0, "theta": 0}, "goal": [8, 0],
        "chair": {"footprint": {"type": "circle", "radius": 0.35}},
    })
    for planner in cn.planner_names():
        run = cn.simulate(scn, planner, seed=0)
        assert run.status == "reached", (planner, run.reason)  # a contact would end "collision"
        assert min(run.clearance) > 0.0
