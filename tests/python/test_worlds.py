"""Generated worlds (chairnav.worlds): determinism, validity, measured geometry, oracle, suites."""

import math

import numpy as np
import pytest
import yaml

import chairnav as cn
from chairnav import worlds as W
from chairnav.scenario import scenario_from_dict

SEEDS = (0, 1, 7, 12345)
CASES = [(f, s, False) for f in W.FAMILIES for s in SEEDS] + [("posts", s, True) for s in SEEDS]


def _ids(case):
    return f"{case[0]}{'-robot' if case[2] else ''}-{case[1]}"


@pytest.fixture(scope="module")
def generated():
    return {c: W.generate_world(c[0], c[1], robot=c[2]) for c in CASES}


@pytest.mark.parametrize("family", W.FAMILIES)
def test_same_seed_same_dict_bit_for_bit(family):
    a, b = W.to_yaml_dict(family, 3), W.to_yaml_dict(family, 3)
    assert a == b
    assert yaml.safe_dump(a) == yaml.safe_dump(b)


@pytest.mark.parametrize("family", W.FAMILIES)
def test_different_seeds_differ(family):
    dumps = {yaml.safe_dump(W.to_yaml_dict(family, s)["obstacles"]) for s in SEEDS}
    assert len(dumps) == len(SEEDS)


def test_bad_family_and_seed_are_named():
    with pytest.raises(ValueError, match="unknown world family 'maze'"):
        W.to_yaml_dict("maze", 0)
    with pytest.raises(ValueError, match="seed must be a non-negative integer, got -1"):
        W.to_yaml_dict("rooms", -1)


@pytest.mark.parametrize("case", CASES, ids=_ids)
def test_world_round_trips_through_yaml(case, generated, tmp_path):
    g = generated[case]
    path = W.write_yaml(tmp_path / "w.yaml", case[0], case[1], robot=case[2])
    assert yaml.safe_load(path.read_text()) == g.data
    scn = cn.load_scenario(path)
    assert scn.bounds == g.scenario.bounds
    assert scn.goal == g.scenario.goal
    assert (scn.start.x, scn.start.y, scn.start.theta) == (
        g.scenario.start.x, g.scenario.start.y, g.scenario.start.theta)
    assert len(scn.world) == len(g.data["obstacles"]) == len(g.scenario.world)
    assert scn.resolution == W.RESOLUTION
    # The same scenario from the dict directly.
    again = scenario_from_dict(g.data, source="again")
    assert [o.aabb for o in again.world.obstacles] == [o.aabb for o in scn.world.obstacles]


@pytest.mark.parametrize("case", CASES, ids=_ids)
def test_start_and_goal_are_free(case, generated):
    scn = generated[case].scenario
    assert scn.world.clearance(scn.footprint, scn.start) > 0
    gx, gy = scn.goal
    assert any(scn.world.clearance(scn.footprint, cn.Pose2(gx, gy, k * math.pi / 8)) > 0
               for k in range(16))


def _door_cases():
    return [c for c in CASES if c[0] in ("corridor", "turns", "rooms", "mix")]


@pytest.mark.parametrize("case", _door_cases(), ids=_ids)
def test_door_widths_measured_from_the_geometry(case, generated):
    g = generated[case]
    assert g.doors, "every door family has doors"
    world = g.scenario.world
    for door in g.doors:
        x, y = door.center
        along = (0.0, math.pi) if door.axis == "x" else (math.pi / 2, -math.pi / 2)
        hits = [world.ray_cast((x, y), a, 5.0) for a in along]
        assert all(h.hit for h in hits)
        width = sum(h.range for h in hits)
        assert width == pytest.approx(door.width, abs=1e-6)
        assert W.DOOR_WIDTH[0] - 1e-9 <= width <= W.DOOR_WIDTH[1] + 1e-9
        # Open across: nothing in the doorway itself (a probe slab as thick as the wall).
        lx, ly = (width - 0.01, W.WALL) if door.axis == "x" else (W.WALL, width - 0.01)
        probe = cn.Footprint.rectangle(length=lx, width=ly, offset=0.0)
        assert world.clearance(probe, cn.Pose2(x, y, 0.0)) > 0


@pytest.mark.parametrize("seed", SEEDS)
def test_corridor_width_measured_from_the_geometry(seed):
    g = W.generate_world("corridor", seed)
    world = g.scenario.world
    # Walls between the corridor and the rooms run along x; probe the corridor's clear height
    # beside its doors: the corridor is between the two walls holding the doors.
    ys = sorted({d.center[1] for d in g.doors})
    assert len(ys) == 2
    y_mid = (ys[0] + ys[1]) / 2
    (x0, x1), _ = g.scenario.bounds
    widths = []
    for x in np.linspace(x0 + 0.3, x1 - 0.3, 25):
        up = world.ray_cast((x, y_mid), math.pi / 2, 5.0)
        down = world.ray_cast((x, y_mid), -math.pi / 2, 5.0)
        # Probes that end on the two walls' faces (not on an unknown obstacle, not in a door).
        if (up.hit and down.hit and abs(up.point[1] - (ys[1] - W.WALL / 2)) < 1e-9
                and abs(down.point[1] - (ys[0] + W.WALL / 2)) < 1e-9):
            widths.append(up.range + down.range)
    assert len(widths) >= 5
    assert np.ptp(widths) < 1e-9  # straight, parallel walls
    assert W.CORRIDOR_WIDTH[0] <= widths[0] <= W.CORRIDOR_WIDTH[1]


@pytest.mark.parametrize("case", [c for c in CASES if c[0] in ("posts", "mix")], ids=_ids)
def test_post_gaps_measured_from_the_geometry(case, generated):
    scn = generated[case].scenario
    posts = [o for o in scn.world.obstacles
             if o.shape == cn.Obstacle.Shape.CIRCLE and o.radius == W.POST_DIAMETER / 2]
    assert len(posts) >= 9
    c = np.array([np.asarray(o.center).ravel() for o in posts])
    d = np.hypot(c[:, None, 0] - c[None, :, 0], c[:, None, 1] - c[None, :, 1])
    np.fill_diagonal(d, np.inf)
    gaps = d.min(axis=1) - W.POST_DIAMETER
    lo, hi = (f * scn.footprint.width for f in W.POST_GAP_FACTOR)
    assert gaps.min() >= lo - 1e-3 and gaps.max() <= hi + 1e-3  # 4-decimal centres


def test_posts_field_spans_the_room():
    scn = W.generate("posts", 5)
    (x0, x1), (y0, y1) = scn.bounds
    assert y1 - y0 == pytest.approx(4.5 + 2 * W.WALL)
    assert x1 - x0 == pytest.approx(4.5 + 4.0 + 2 * W.WALL)
    assert scn.start.x < 2.1 < 6.6 < scn.goal[0]


def test_robot_variant_is_the_field_test_robot():
    g = W.generate_world("posts", 2, robot=True)
    scn = g.scenario
    assert (scn.footprint.length, scn.footprint.width) == (0.42, 0.33)
    assert scn.limits.max_linear_velocity == 0.5
    assert scn.sensor == {"field_of_view": pytest.approx(1.5 * math.pi), "max_range": 2.5}
    assert not any(o.known for o in scn.world.obstacles)  # no prior map


def test_door_worlds_have_unknown_obstacles_and_known_furniture():
    unknown = known_furniture = 0
    for family in ("corridor", "turns", "rooms"):
        for s in SEEDS:
            obs = W.to_yaml_dict(family, s)["obstacles"]
            unknown += sum(not o["known"] for o in obs)
            known_furniture += sum(o["label"] == "furniture" and o["known"] for o in obs)
    assert unknown >= 6 and known_furniture >= 12


def test_library_defaults_for_the_chair():
    for family in W.FAMILIES:
        data = W.to_yaml_dict(family, 1)
        assert not {"chair", "sensor", "navigator", "planners", "dt"} & set(data)


# ---------------------------------------------------------------------------------------------
# Oracle: closed-form cases.


def _wall_with_gap(gap, thickness=0.1, start=(1.5, 3.0, 0.0), goal=(6.5, 3.0)):
    """A 8 x 6 m room split at x = 4 by a wall with a centred gap [m]."""
    obstacles = [
        {"type": "box", "center": [4.0, 0.05], "size": [8.0, 0.1]},
        {"type": "box", "center": [4.0, 5.95], "size": [8.0, 0.1]},
        {"type": "box", "center": [0.05, 3.0], "size": [0.1, 6.0]},
        {"type": "box", "center": [7.95, 3.0], "size": [0.1, 6.0]},
    ]
    lo, hi = 3.0 - gap / 2, 3.0 + gap / 2
    for y0, y1 in ((0.1, lo), (hi, 5.9)):
        piece = {"type": "box", "center": [4.0, (y0 + y1) / 2], "size": [thickness, y1 - y0]}
        obstacles.append(piece)
    data = {"world": {"bounds": [[0, 8], [0, 6]], "resolution": 0.05}, "obstacles": obstacles,
            "start": list(start), "goal": list(goal)}
    return scenario_from_dict(data, source=f"gap-{gap}")


def test_oracle_gap_narrower_than_the_chair_is_unsolvable():
    for gap in (0.3, 0.5, 0.6):
        r = W.check_solvable(_wall_with_gap(gap))
        assert not r.necessary and not r.sufficient, (gap, r.reason)
        assert r.reason.startswith("necessary fails")
        assert W.solvable(_wall_with_gap(gap))[0] is False


def test_oracle_gap_wider_than_the_chair_is_solvable():
    for gap in (0.8, 1.2, 2.2):
        ok, reason = W.solvable(_wall_with_gap(gap))
        assert ok, (gap, reason)
        assert reason.startswith("sufficient")


def test_oracle_keeps_its_margin_from_every_obstacle():
    # The 0.7 m chair through gaps of 0.72 and 0.745 m: 1 cm a side is contact-free but closer
    # than the 2 cm margin, 2.25 cm a side keeps it.
    assert W.ORACLE_MARGIN == cn.FootprintSearchParams().sweep_margin == 0.02
    tight, roomy = _wall_with_gap(0.72), _wall_with_gap(0.745)
    assert W.check_solvable(tight, margin=0.0).sufficient
    r = W.check_solvable(tight)
    assert r.necessary and not r.sufficient
    assert "keeping 0.02 m clear" in r.reason
    r = W.check_solvable(roomy)
    assert r.sufficient, r.reason
    _check_certificate(roomy, r.path, margin=0.02)
    for bad in (-0.01, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="margin"):
            W.check_solvable(roomy, margin=bad)


def test_oracle_no_gap_is_unsolvable():
    r = W.check_solvable(_wall_with_gap(0.0))
    assert not r.necessary


def test_oracle_certificate_is_collision_free_by_independent_sampling():
    worlds = [W.generate("rooms", 2), W.generate("mix", 0), W.generate("posts", 0)]
    for scn in [_wall_with_gap(0.8)] + worlds:
        r = W.check_solvable(scn)
        assert r.sufficient, r.reason
        _check_certificate(scn, r.path, margin=W.ORACLE_MARGIN)


def _check_certificate(scn, path, margin=0.0):
    """Drive the certificate at 1 cm and turn at 0.25 degree steps: no contact anywhere, and at
    least `margin` [m] of clearance."""
    world, fp = scn.world, scn.footprint
    low = margin - 1e-6 if margin > 0 else 0.0
    heading = scn.start.theta
    pts = [np.array(p) for p in path]
    for a, b in zip(pts[:-1], pts[1:]):
        d = b - a
        phi = math.atan2(d[1], d[0])
        delta = math.remainder(phi - heading, 2 * math.pi)
        turns = []
        for sweep in (delta, delta - math.copysign(2 * math.pi, delta) if delta else 0.0):
            angles = heading + np.linspace(0.0, sweep, int(abs(sweep) / math.radians(0.25)) + 2)
            turns.append(all(world.clearance(fp, cn.Pose2(a[0], a[1], t)) > low for t in angles))
        assert any(turns), f"the turn at {a} from {heading:.3f} to {phi:.3f} collides"
        for s in np.linspace(0.0, 1.0, int(np.linalg.norm(d) / 0.01) + 2):
            q = a + s * d
            assert world.clearance(fp, cn.Pose2(q[0], q[1], phi)) > low
        heading = phi
    assert np.hypot(*(pts[-1] - np.array(scn.goal))) <= cn.NavigatorParams().goal_tolerance


def test_oracle_leaving_the_map_is_not_a_way():
    # No outer walls: the only way round the wall leaves the bounds, which counts as a wall.
    data = {"world": {"bounds": [[0, 8], [0, 6]], "resolution": 0.05},
            "obstacles": [{"type": "box", "center": [4.0, 3.0], "size": [0.1, 6.0]}],
            "start": [1.5, 3.0, 0.0], "goal": [6.5, 3.0]}
    assert not W.check_solvable(scenario_from_dict(data)).necessary


# ---------------------------------------------------------------------------------------------
# Suites.


def test_suite_names_and_seeds_are_stable():
    assert W.suite_names() == ["smoke-20", "doors-200", "clutter-200", "mix-100", "mixed-400"]
    assert W.suite_seed("doors-200", 0) == W.suite_seed("doors-200", 0, 0)
    assert W.suite_seed("doors-200", 0) != W.suite_seed("doors-200", 1)
    assert W.suite_seed("doors-200", 0) == 7467344776125652326  # fixed forever: SHA-256 based
    with pytest.raises(ValueError, match="unknown suite 'nope'"):
        W.suite("nope")


@pytest.fixture(scope="module")
def smoke():
    return W.suite("smoke-20")


def test_smoke_suite(smoke):
    assert len(smoke) == 20
    ids = [w for w, _, _ in smoke]
    assert len(set(ids)) == 20
    families = [f for _, f, _ in smoke]
    for fam in ("corridor", "turns", "rooms", "mix"):
        assert families.count(fam) == 4
    assert families.count("posts") == 3 and families.count("posts-robot") == 1
    rejected = W.suite_rejections("smoke-20")
    assert set(rejected) == set(families) and all(v >= 0 for v in rejected.values())
    detail = W.suite_rejections("smoke-20", detail=True)
    assert {f: sum(d.values()) for f, d in detail.items()} == rejected
    assert all(set(d) == set(W.REJECTION_KINDS) for d in detail.values())
    # A subset of the base suites: the same scenario objects.
    assert W.suite("doors-200", limit=3) == smoke[:3]
    assert all(W.solvable(scn)[0] for _, _, scn in smoke[:3])


def test_smoke_run_pso(smoke, record_property):
    """PSO on one world of each family: today's planner fails some, so only safety is asserted."""
    picks = [smoke[i] for i in (0, 1, 2, 12, 16)]
    reached = 0
    for wid, family, scn in picks:
        run = cn.simulate(scn, planner="pso", seed=0, max_time=30.0)
        assert run.status in {"reached", "collision", "no_path", "stuck", "timeout"}, wid
        assert run.status != "collision", wid
        # Only a recovery reverses (slowly); nothing ever touches.
        forward = np.array(run.recovery) != "reverse"
        assert np.all(run.v[forward] >= -1e-12) and run.v.min() >= -0.2 - 1e-12, wid
        assert np.all(run.clearance[:-1] > 0), wid
        reached += run.status == "reached"
    record_property("pso_reached", f"{reached}/{len(picks)}")


def test_rates_table_counts_statuses():
    rows = [{"family": "rooms", "planner": "pso", "status": s}
            for s in ("reached", "reached", "timeout", "no_path")]
    table = W.rates_table(rows)
    line = [ln for ln in table.splitlines() if ln.startswith("rooms")][0].split()
    assert line[:3] == ["rooms", "pso", "4"]
    assert line[3:] == ["50%", "0%", "25%", "0%", "25%"]  # reached collision no_path stuck timeout


def test_world_ids_without_generating(smoke):
    assert W.suite_ids("smoke-20") == [(w, f) for w, f, _ in smoke]
    ids = W.suite_ids("mixed-400")
    assert len(ids) == 400 and len({w for w, _ in ids}) == 400
    assert ids[:3] == [("doors-200/000", "corridor"), ("clutter-200/000", "posts"),
                       ("doors-200/001", "turns")]
    assert W.world("doors-200/002") is smoke[2][2]
    for bad in ("smoke-20/001", "doors-200/200", "doors-200/x", "nope"):
        with pytest.raises(ValueError, match="no world"):
            W.world(bad)
