"""Never stuck without a word: the progress checker, the recoveries (re-plan, pivot, slow checked
reverse, wait) and honest outcomes (issue 11, items 4 and 5)."""

import dataclasses
import re

import numpy as np
import pytest

import chairnav as cn
from chairnav import experiments, worlds


#: Without tracking the footprint path through tight passages (the navigator before it).
UNTRACKED = {"track_tight": False}


@pytest.fixture(scope="module")
def cornered():
    """The README's own example as it was: without tracking the tight passages the chair reaches
    the bedroom door of the apartment heading north and cannot turn into it."""
    return cn.simulate(cn.load_scenario("apartment", goal="bed"), planner="pso", seed=0,
                       navigator=UNTRACKED)


def test_the_readme_example_arrives_through_the_tight_door():
    run = cn.simulate(cn.load_scenario("apartment", goal="bed"), planner="pso", seed=0)
    assert run.status == "reached", run.reason
    assert 0.0 < run.metrics["tracked_fraction"] < 1.0  # the tracker in the door, PSO elsewhere
    assert run.clearance.min() > 0.0
    forward = np.array(run.recovery) != "reverse"
    assert run.v[forward].min() >= 0.0


def test_the_tracker_turns_the_chair_to_the_paths_heading_in_a_door():
    # Dinner table -> sink: the path crosses the bedroom's 0.9 m door at an angle. A pure pursuit
    # of the axle alone (tight_heading_lead 0) enters 0.2 rad steeper than the path, the front
    # corner meets the jamb and the bumper holds the chair there; pursuing a point ahead of the
    # axle toward the path's own gets it through, never touching, without a recovery.
    scn = cn.load_scenario("apartment", goal="sink")
    (x0, y0), (x1, y1) = scn.places["dinner table"], scn.places["sink"]
    start = cn.Pose2(x0, y0, float(np.arctan2(y1 - y0, x1 - x0)))
    run = cn.simulate(scn, planner="pso", seed=0, start=start)
    assert run.status == "reached", run.reason
    assert run.clearance.min() > 0.0
    assert run.metrics["recoveries"] == 0 and run.metrics["safety_stops"] == 0
    # Without the lead the bumper holds the chair against the jamb. (It gets through in the end:
    # failed searches are retried as the chair moves, and since the chair slows before the door
    # (tight_slow_ahead) that costs it no time any more.) The tracker's turn ramp and its guard,
    # which came later, each keep the lead-less chair off the jamb too (4.3 and 0.7 cm), so they
    # are off here.
    axle_only = cn.simulate(scn, planner="pso", seed=0, start=start, tight_heading_lead=0.0,
                            tight_guard=False, tight_turn_acceleration=float("inf"))
    assert axle_only.metrics["safety_stops"] > 0
    assert axle_only.clearance.min() < 0.01  # held against the jamb


def test_where_the_refined_path_leaves_dstars_the_chair_follows_it():
    # The small house's west room: D* Lite's way south is a 0.9 m opening the chair cannot turn
    # into from where it stands; the footprint search goes east round it instead. Driving D*
    # Lite's way-points, the chair turns at the opening until the recoveries get it out;
    # following the refined path where it strays more than refine_divergence from D* Lite's, it
    # drives the way the search found.
    base = cn.load_scenario("small-house")
    scn = dataclasses.replace(base, world=base.world.filtered(known_only=True),
                              start=cn.Pose2(-8.32, -0.12, -1.27), goal=(-3.54, -4.50))
    run = cn.simulate(scn, planner="pso", seed=0, max_time=120)
    assert run.status == "reached", run.reason
    assert run.metrics["recoveries"] == 0
    assert run.clearance.min() > 0.0
    waypoints = cn.simulate(scn, planner="pso", seed=0, max_time=120,
                            refine_divergence=float("inf"))
    assert waypoints.metrics["recoveries"] > 0
    assert waypoints.status != "reached" or waypoints.metrics["duration"] > 2 * run.metrics[
        "duration"]


def test_a_cornered_chair_ends_stuck_with_a_reason_not_a_silent_timeout(cornered):
    run = cornered
    assert run.status == "stuck"
    # Either no progress for 30 s, or the recovery cycles brought the chair back to where they
    # began twice (a re-plan while backing up makes the return look like progress).
    assert run.reason.startswith(("no progress for 30 s at (", "no way past ("))
    # The reason counts the recoveries tried, every kind at least once, as the run records them.
    m = re.search(r"m from the goal, after (\d+) re-plans?, (\d+) pivots?, (\d+) reverses?, "
                  r"(\d+) waits?$", run.reason)
    assert m, run.reason
    counts = [int(g) for g in m.groups()]
    assert min(counts) >= 1
    assert run.t[-1] < 90.0  # not the 300 s timeout
    assert run.metrics["recoveries"] == sum(counts)
    # Every recovery left its mark on the steps it drove.
    assert {"replan", "pivot", "reverse", "wait"} <= set(run.recovery)


def test_only_a_recovery_reverses_and_slowly_with_the_outline_clear(cornered):
    run = cornered
    kind = np.array(run.recovery)
    backwards = run.v < 0.0
    assert backwards.any()
    assert np.all(kind[backwards] == "reverse")  # normal driving keeps v >= 0
    assert run.v.min() >= -0.2 - 1e-12
    assert run.clearance.min() > 0.0  # never touching: the rear is checked like the front
    assert 0.0 < run.metrics["reversed_distance"] <= run.metrics["reversals"] * 1.0 + 1e-9


def test_without_reverse_recovery_the_chair_never_reverses():
    run = cn.simulate(cn.load_scenario("apartment", goal="bed"), planner="pso", seed=0,
                      navigator={"allow_reverse_recovery": False, **UNTRACKED})
    assert run.status == "stuck" and run.v.min() >= 0.0
    assert "reverse" not in run.reason and "reverse" not in set(run.recovery)
    assert run.metrics["reversals"] == 0 and run.metrics["reversed_distance"] == 0.0


def test_without_recoveries_it_still_says_why_it_stopped():
    run = cn.simulate(cn.load_scenario("apartment", goal="bed"), planner="pso", seed=0,
                      navigator={"recovery": False, **UNTRACKED})
    assert run.status == "stuck" and run.metrics["recoveries"] == 0
    assert run.reason.startswith("no progress for 30 s") and "after" not in run.reason
    assert set(run.recovery) == {"none"}
    # With a path in hand the reason says nothing of the footprint search (see below).
    assert "footprint search" not in run.reason


def test_a_stall_where_the_footprint_search_failed_says_so():
    # doors-200/061, the potential field: in a door off the corridor every search from where the
    # chair stands ends exhausted, and the recoveries (a reverse among them) do not get it out.
    # The reason names the search's verdict, not only the recoveries tried. (clutter-200/025 with
    # pure pursuit showed this until the searches ran in slices; it arrives now.)
    run = cn.simulate(worlds.world("doors-200/061"), planner="potential-field", seed=0,
                      max_time=120)
    assert run.status == "stuck"
    assert run.reason.startswith("no progress for ")
    assert run.reason.endswith("; the last footprint search found no path: exhausted: no way "
                               "through")


def test_the_paper_preset_never_reverses():
    variant = experiments._paper_pso_variant()
    run = experiments._simulate(cn.load_scenario("paper-case1"), variant, 0)
    assert run.v.min() >= 0.0
    assert run.navigator_params["allow_reverse_recovery"] is False


@pytest.mark.parametrize("planner", cn.planner_names())
def test_every_run_that_does_not_arrive_says_why(planner):
    run = cn.simulate(cn.load_scenario("apartment"), planner=planner, seed=0)
    if run.status == "reached":
        assert run.reason == ""
    else:
        assert run.status in ("stuck", "no_path", "collision", "timeout") and run.reason


def test_a_timeout_and_a_missing_path_carry_reasons():
    scn = cn.load_scenario("paper-fig1")
    short = cn.simulate(scn, planner="pso", seed=0, max_time=2.0)
    assert short.status == "timeout"
    assert short.reason.startswith("max_time 2 s elapsed, ") and short.reason.endswith(
        "m from the goal")
    # A wall across the whole map, known: the goal cannot be reached on the prior map.
    w = cn.World()
    w.add_box(center=(5.0, 0.0), size=(0.4, 20.0))
    nav = cn.Navigator(w, ((0, 10), (-5, 5)), 0.25, cn.Footprint.circle(0.3), (1, 0, 0), (9, 0))
    assert nav.status == "no_path"
    assert nav.reason == "no path on the prior map from the start (1, 0) to the goal"


@pytest.mark.parametrize(
    "field, value, message",
    [("reverse_speed", 0.3, "reverse_speed must be at most 0.2 m/s, got 0.3"),
     ("reverse_speed", -0.1, "reverse_speed must be positive, got -0.1"),
     ("progress_timeout", float("nan"), "progress_timeout must be finite, got nan"),
     ("recovery_after", 0.0, "recovery_after must be positive, got 0"),
     ("reverse_distance", float("inf"), "reverse_distance must be finite, got inf"),
     ("recovery_wait", -1.0, "recovery_wait must be positive, got -1"),
     ("progress_distance", 0.0, "progress_distance must be positive, got 0")],
)
def test_bad_recovery_limits_are_named(field, value, message):
    with pytest.raises(ValueError, match="^" + message.replace("(", r"\(").replace(")", r"\)") + "$"):
        cn.NavigatorParams(**{field: value})


def test_no_path_is_not_claimed_where_only_the_sweep_margin_closes_the_way():
    # clutter-200/187, the robot's post field: the oracle proved a way at 2 cm from every post,
    # but the scan's hits block whole raster cells, so on the perceived map the search at its
    # 2 cm sweep margin found none and the run ended no_path. Before that verdict the search is
    # tried at the 5 mm escape margin, finds the way, and the robot drives it without contact.
    run = cn.simulate(worlds.world("clutter-200/187"), planner="pso", seed=0, max_time=120)
    assert run.status == "reached", run.reason
    assert run.clearance.min() > 0.0


def test_a_search_pinned_where_the_chair_stands_backs_out_before_no_path():
    # clutter-200/079: the chair ends close to a post, and on the search's raster no heading it
    # could turn to keeps 5 mm. That says nothing about a way to the goal: the chair backs up
    # along its trajectory, searches again and arrives. Without reversing the run ends no_path,
    # naming the pinned start. (clutter-200/143 and then clutter-200/003 showed this until the
    # chair drove on to its pivots' spots and the searches ran in slices.)
    scn = worlds.world("clutter-200/079")
    run = cn.simulate(scn, planner="pso", seed=0, max_time=120)
    assert run.status == "reached", run.reason
    assert run.metrics["reversals"] >= 1
    assert run.clearance.min() > 0.0
    forward_only = cn.simulate(scn, planner="pso", seed=0, max_time=120,
                               allow_reverse_recovery=False)
    assert forward_only.status == "no_path"
    assert "start pose has no free motion" in forward_only.reason


def test_a_goal_found_closed_off_mid_run_ends_no_path_after_one_reverse():
    # The goal's room has one door, closed by a box the prior map lacks. When the scan finds it,
    # D* Lite has no way and the footprint search none either; that search may be judging where
    # the chair stands, so the chair backs up once and plans again, then says no_path, and why.
    from chairnav import scenario as sc

    walls = [((0, 4.5), (3, 0.4)), ((-1.3, 3.5), (0.4, 2.4)), ((1.3, 3.5), (0.4, 2.4)),
             ((-0.85, 2.5), (0.5, 0.4)), ((0.85, 2.5), (0.5, 0.4))]
    obstacles = [{"type": "box", "center": list(c), "size": list(z)} for c, z in walls]
    obstacles.append({"type": "box", "center": [0.0, 2.5], "size": [1.2, 0.4], "known": False})
    scn = sc.scenario_from_dict({
        "name": "closed room", "description": "its door closed by a box the map lacks",
        "world": {"bounds": [[-6, 6], [-6, 6]], "resolution": 0.1},
        "obstacles": obstacles,
        "start": {"x": 0, "y": -4, "theta": 1.5707963267948966}, "goal": [0.0, 3.5],
        "sensor": {"max_range": 3.0},
    })
    run = cn.simulate(scn, planner="pso", seed=0)
    assert run.status == "no_path"
    assert run.reason.startswith("no path on the perceived map from")
    assert run.reason.endswith("also after backing out 1 time)")
    assert run.metrics["reversals"] == 1
    assert run.metrics["reversed_distance"] <= cn.NavigatorParams().reverse_distance + 1e-9
    assert run.clearance.min() > 0.0
