"""FootprintSearch through the bindings: params, numpy poses, reasons, errors."""

import copy
import math
import pickle

import chairnav as cn
import numpy as np
import pytest


def carve(width, height, res, free):
    """A grid blocked everywhere but the cells inside one of the `free` boxes (x0, x1, y0, y1)."""
    rows, cols = round(height / res), round(width / res)
    blocked = np.ones((rows, cols), dtype=bool)
    for x0, x1, y0, y1 in free:
        blocked[round(y0 / res) : round(y1 / res), round(x0 / res) : round(x1 / res)] = False
    return cn.OccupancyGrid(blocked, resolution=res)


@pytest.fixture(scope="module")
def door_grid():
    # A 1.6 m corridor along x, a 1.0 m door in its upper wall, a room behind it.
    return carve(8.0, 6.0, 0.05, [(0.5, 7.5, 0.5, 2.1), (4.0, 5.0, 2.1, 2.2), (2.5, 6.5, 2.2, 5.5)])


def test_params_keywords_validate_and_pickle():
    p = cn.FootprintSearchParams(headings=36, goal_tolerance=0.2)
    assert p.headings == 36 and p.goal_tolerance == 0.2 and p.window == 10.0
    assert p == pickle.loads(pickle.dumps(p)) == copy.deepcopy(p)
    assert "sweep_margin" in cn.FootprintSearchParams.fields()
    with pytest.raises(ValueError, match="pivot_cost must be non-negative, got -1"):
        cn.FootprintSearchParams(pivot_cost=-1)
    with pytest.raises(ValueError, match="clearance_cost must be non-negative, got -1"):
        cn.FootprintSearchParams(clearance_cost=-1)
    with pytest.raises(ValueError, match="clearance_ref must be positive, got 0"):
        cn.FootprintSearchParams(clearance_ref=0)
    with pytest.raises(ValueError, match="headings must be in \\[4, 3600\\], got 1"):
        cn.FootprintSearchParams(headings=1)
    with pytest.raises(ValueError, match="window must be finite, got nan"):
        cn.FootprintSearch(cn.Footprint.rectangle(), cn.FootprintSearchParams(window=math.nan))


def test_plan_through_the_door(door_grid):
    search = cn.FootprintSearch(cn.Footprint.rectangle())
    search.set_grid(door_grid)
    path = search.plan(cn.Pose2(1.5, 1.3, 0.0), (4.5, 4.0))
    assert path.found and path.reason == ""
    poses = path.poses
    assert isinstance(poses, np.ndarray) and poses.ndim == 2 and poses.shape[1] == 3
    assert tuple(poses[0]) == (1.5, 1.3, 0.0)
    assert math.hypot(poses[-1, 0] - 4.5, poses[-1, 1] - 4.0) <= search.params.goal_tolerance
    assert not any(search.collides(cn.Pose2(*p)) for p in poses.tolist())
    assert np.all(np.hypot(*np.diff(poses[:, :2], axis=0).T) < 0.1)
    assert path.expanded > 0 and path.compute_time > 0 and path.cost > 0
    again = search.plan(cn.Pose2(1.5, 1.3, 0.0), [4.5, 4.0])
    np.testing.assert_array_equal(again.poses, poses)
    assert "found=True" in repr(path)


def test_reasons_and_narrow_gap():
    gap = carve(8.0, 3.0, 0.05, [(0.5, 4.0, 0.5, 2.1), (4.0, 4.1, 1.0, 1.6), (4.1, 7.5, 0.5, 2.1)])
    search = cn.FootprintSearch(
        cn.Footprint.rectangle(), cn.FootprintSearchParams(max_expansions=2_000_000)
    )
    search.set_grid(gap)
    assert not search.fits_some_heading((26, 80))
    assert search.fits_some_heading((26, 40))
    path = search.plan(cn.Pose2(2.0, 1.3, 0.0), (6.5, 1.3))
    assert not path.found and path.reason == "exhausted: no way through"
    assert path.poses.shape == (0, 3)
    assert search.plan(cn.Pose2(2.0, 0.55, 0.0), (6.5, 1.3)).reason == "start pose collides"
    assert search.plan(cn.Pose2(2.0, 1.3, 0.0), (0.1, 0.1)).reason == "goal region has no free pose"


def test_update_cells_blocks_the_way(door_grid):
    search = cn.FootprintSearch(cn.Footprint.rectangle())
    search.set_grid(door_grid)
    door_cells = [(r, c) for r in range(42, 44) for c in range(80, 100)]
    search.update_cells(np.array(door_cells))
    assert search.grid.is_blocked((42, 90))
    path = search.plan(cn.Pose2(1.5, 1.3, 0.0), (4.5, 4.0))
    assert not path.found and path.reason == "exhausted: no way through"
    with pytest.raises(ValueError, match=r"\(500, 0\)"):
        search.update_cells([(500, 0)])


def test_caller_heuristic_and_errors(door_grid):
    search = cn.FootprintSearch(cn.Footprint.rectangle())
    with pytest.raises(ValueError, match="set_grid"):
        search.plan(cn.Pose2(1.5, 1.3, 0.0), (4.5, 4.0))
    search.set_grid(door_grid)
    h = np.zeros((door_grid.rows, door_grid.cols))
    assert search.plan(cn.Pose2(1.5, 1.3, 0.0), (4.5, 4.0), heuristic=h).found
    with pytest.raises(ValueError, match=r"heuristic must have shape \(120, 160\)"):
        search.plan(cn.Pose2(1.5, 1.3, 0.0), (4.5, 4.0), heuristic=np.zeros((3, 3)))
    with pytest.raises(ValueError, match="goal must be a pair of numbers"):
        search.plan(cn.Pose2(1.5, 1.3, 0.0), (4.5,))
    with pytest.raises(ValueError, match="start"):
        search.plan(cn.Pose2(math.nan, 1.3, 0.0), (4.5, 4.0))
    assert "FootprintSearch(headings=72, grid=120x160)" == repr(search)


def test_a_finer_collision_raster_passes_a_gap_the_coarse_one_closes():
    # A wall across a 6 x 3 m room leaving y in (1.11, 1.89) open: 0.78 m, its edges just past
    # the 0.05 m cell edges, so that the 0.05 m raster closes it to 0.70 m (the 0.7 m chair with
    # the 0.02 m sweep margin needs 0.74 m) and the 0.025 m raster only to 0.75 m.
    world = cn.World()
    for centre, size in [((3.0, 0.0), (6.0, 0.2)), ((3.0, 3.0), (6.0, 0.2)), ((0.0, 1.5), (0.2, 3.0)),
                         ((6.0, 1.5), (0.2, 3.0)), ((3.0, 0.555), (0.2, 1.11)),
                         ((3.0, 2.445), (0.2, 1.11))]:
        world.add_box(centre, size)
    bounds = ((0.0, 6.0), (0.0, 3.0))
    start, goal = cn.Pose2(0.8, 1.5, 0.0), (5.2, 1.5)
    coarse = cn.FootprintSearch(cn.Footprint.rectangle())
    coarse.set_grid(cn.OccupancyGrid.from_world(world, bounds, 0.05))
    assert coarse.plan(start, goal).reason == "exhausted: no way through"
    fine = cn.FootprintSearch(cn.Footprint.rectangle(),
                              cn.FootprintSearchParams(collision_subdivision=2))
    raster = cn.OccupancyGrid.from_world(world, bounds, 0.025)
    fine.set_grid(raster)
    assert fine.grid.shape == (60, 120) and fine.grid.resolution == 0.05
    assert fine.collision_grid == raster
    # The lattice cell is blocked where any of its 2 x 2 raster cells is.
    b = raster.blocked
    assert np.array_equal(fine.grid.blocked, b[0::2, 0::2] | b[1::2, 0::2] | b[0::2, 1::2] | b[1::2, 1::2])
    path = fine.plan(start, goal)
    assert path.found, path.reason
    assert not any(fine.collides(cn.Pose2(*p)) for p in path.poses)
    with pytest.raises(ValueError, match="collision_subdivision 2"):
        fine.set_grid(cn.OccupancyGrid(np.zeros((61, 120), dtype=bool), resolution=0.025))
    with pytest.raises(ValueError, match=r"collision_subdivision must be in \[1, 16\], got 0"):
        cn.FootprintSearchParams(collision_subdivision=0)


def test_a_search_in_slices_finds_what_plan_finds(door_grid):
    # Seeded starts and goals in the corridor and the room: the path, its cost and the expansions
    # are plan()'s for any budget, and it takes at least expanded / budget slices.
    rng = np.random.default_rng(3)
    fp = cn.Footprint.rectangle()
    whole, sliced = cn.FootprintSearch(fp), cn.FootprintSearch(fp)
    whole.set_grid(door_grid)
    sliced.set_grid(door_grid)
    several = 0
    for _ in range(12):
        start = cn.Pose2(rng.uniform(1.2, 6.8), rng.uniform(1.1, 1.5), rng.uniform(-math.pi, math.pi))
        goal = (rng.uniform(3.2, 5.8), rng.uniform(3.2, 4.8))
        want = whole.plan(start, goal)
        budget = int(rng.integers(1, 100))
        sliced.begin(start, goal)
        assert sliced.searching
        slices = 1
        while not sliced.resume(budget):
            slices += 1
        got = sliced.take()
        assert not sliced.searching
        assert (got.found, got.reason, got.expanded, got.cost) == (
            want.found, want.reason, want.expanded, want.cost)
        np.testing.assert_array_equal(got.poses, want.poses)
        assert slices * budget >= got.expanded
        several += slices > 2
    assert several >= 4  # 6 of the 12 run in three slices or more
    with pytest.raises(ValueError, match="budget must be at least 0, got -1"):
        sliced.resume(-1)
    with pytest.raises(ValueError, match="no search begun"):
        sliced.resume(10)
    sliced.begin(cn.Pose2(1.5, 1.3, 0.0), (4.5, 4.0))
    with pytest.raises(ValueError, match="has not ended"):
        sliced.take()
    sliced.plan(cn.Pose2(1.5, 1.3, 0.0), (4.5, 4.0))  # drops it
    assert not sliced.searching


def test_navigator_search_budget_is_checked():
    assert cn.NavigatorParams().search_budget == 3000
    with pytest.raises(ValueError, match="search_budget must be at least 0, got -5"):
        cn.NavigatorParams(search_budget=-5)
