"""The tight-passage tracker's comfort and safety: its turn rate ramps while it drives on, and it
looks ahead so that cutting a corner of the refined path does not end against the bumper."""

import numpy as np
import pytest

import chairnav as cn
from chairnav import worlds


def _drive(scn, **fields):
    """The apartment run through cn.Navigator itself: its samples() say which steps the tracker
    drove."""
    params = cn.NavigatorParams(dt=scn.dt, limits=scn.limits, **fields)
    nav = cn.Navigator(scn.world, scn.bounds, scn.resolution, scn.footprint, scn.start, scn.goal,
                       planner="pso", params=params, seed=0)
    return nav.run(), nav.samples()


def test_the_trackers_turn_rate_ramps_while_it_drives_on():
    # The README's example (apartment -> bed) crosses the bedroom door on the tracker. Without
    # the guard (which may turn harder, to keep clear), every step the tracker drives on from a
    # moving chair changes w by at most tight_turn_acceleration * dt; off, it did not.
    scn = cn.load_scenario("apartment", goal="bed")
    ramp = cn.NavigatorParams().tight_turn_acceleration
    assert ramp == 3.0

    def turn_steps(**fields):
        status, s = _drive(scn, tight_guard=False, **fields)
        assert status == "reached"
        v, w = s["v"], s["w"]
        i = np.arange(1, len(v) - 1)
        driving = np.asarray(s["tracked"], bool)[i] & (v[i - 1] > 0) & (v[i] > 0)
        driving &= ~np.asarray(s["safety_stop"], bool)[i]
        assert driving.sum() > 50
        return np.abs(w[i] - w[i - 1])[driving]

    assert turn_steps().max() <= ramp * scn.dt + 1e-9
    assert turn_steps(tight_turn_acceleration=float("inf")).max() > 1.5 * ramp * scn.dt


@pytest.mark.parametrize("value", [0.0, -1.0, float("nan")])
def test_a_bad_turn_ramp_names_the_field(value):
    with pytest.raises(ValueError, match="tight_turn_acceleration must be positive"):
        cn.NavigatorParams(tight_turn_acceleration=value)


def test_the_tracker_gives_way_where_cutting_a_corner_would_meet_the_bumper():
    # doors-200/042: the tracker's pure pursuit cut the inside of a dip the refined path makes
    # under a sensed obstacle, 2 cm off the path, until the bumper held the chair 0.1 mm from a
    # sensed cell; every later command asked for the same contact and the run ended stuck. The
    # guard (tight_guard: 0.6 s ahead, 5 mm) turns it the least that keeps clear. (The turn ramp
    # alone also gets this chair through now: it is off here, to see the guard's part.)
    scn = worlds.world("doors-200/042")
    no_ramp = {"tight_turn_acceleration": float("inf")}
    run = cn.simulate(scn, planner="pso", seed=0, max_time=120, **no_ramp)
    assert run.status == "reached", run.reason
    assert run.metrics["safety_stops"] == 0 and run.metrics["recoveries"] == 0
    assert run.clearance.min() > 0.0
    unguarded = cn.simulate(scn, planner="pso", seed=0, max_time=120, **no_ramp,
                            tight_guard=False)
    assert unguarded.status == "stuck"
    assert unguarded.metrics["safety_stops"] > 0


def test_the_chair_drives_on_to_a_pivots_spot_rather_than_turn_short_of_it():
    # tb3 sandbox, west -> north-west: the path pivots right by 0.86 rad beside a pillar. The
    # chair used to turn once its axle was within pivot_reach (0.1 m), here 9 cm short; the path
    # after the turn, moved by that, passed the pillar too close, and the search from there
    # turned back left by 0.25 rad and pivoted right again: two turns on the spot, 8.5 s and
    # Sigma|dw| 5.5 rad/s. Now it drives straight on to the spot first: one turn, 7.8 s, 2.5.
    scn = cn.load_scenario("tb3-sandbox", goal="north-west")
    (x0, y0), (x1, y1) = scn.places["west"], scn.places["north-west"]
    start = cn.Pose2(x0, y0, np.arctan2(y1 - y0, x1 - x0))
    run = cn.simulate(scn, planner="pso", seed=0, start=start)
    assert run.status == "reached", run.reason
    on_spot = (run.v == 0) & (np.abs(run.w) > 0) & (np.asarray(run.recovery) == "none")
    turns = np.flatnonzero(on_spot & ~np.r_[False, on_spot[:-1]])
    assert len(turns) == 1
    assert run.metrics["sum_abs_dw"] < 3.0
    assert run.clearance.min() > 0.0


def test_the_trackers_lateral_acceleration_stays_within_its_cap():
    # doors-200/172: the tracker asked for a tight arc at its speed (1.27 rad/s at 0.40 m/s,
    # 0.51 m/s^2), and only the local planners' lateral cap held; now the tracker slows on the
    # same arc, so every tracked step keeps v w within tight_acceleration (issue 12: peak
    # |a_n| <= 0.5 m/s^2 at the defaults).
    scn = worlds.world("doors-200/172")
    cap = cn.NavigatorParams().tight_acceleration
    assert cap == 0.5
    status, s = _drive(scn)
    assert status == "reached"
    lateral = np.abs(s["v"] * s["w"])
    tracked = np.asarray(s["tracked"], bool)
    assert tracked.sum() > 100
    assert (tracked & (lateral > 0.9 * cap)).any()  # the cap is met, not far off
    assert lateral[tracked].max() <= cap + 1e-9
    assert lateral.max() <= cap + 1e-9
