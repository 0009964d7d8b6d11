"""The foundation through the bindings: geometry, world (FCL), grid, kinematics, errors."""

import copy
import math

import numpy as np
import pytest

import chairnav as cn


def test_version_comes_from_cmake():
    import pathlib
    import re

    text = (pathlib.Path(__file__).parents[2] / "CMakeLists.txt").read_text()
    assert cn.__version__ == re.search(r"project\(chairnav VERSION ([0-9.]+)", text).group(1)


def test_wrap_angle_half_open_range():
    assert cn.wrap_angle(math.pi) == pytest.approx(math.pi)
    assert cn.wrap_angle(-math.pi) == pytest.approx(math.pi)
    rng = np.random.default_rng(0)
    for a in rng.uniform(-50, 50, 500):
        w = cn.wrap_angle(a)
        assert -math.pi < w <= math.pi
        assert math.cos(w) == pytest.approx(math.cos(a), abs=1e-9)
        assert math.sin(w) == pytest.approx(math.sin(a), abs=1e-9)
    with pytest.raises(ValueError, match="angle must be finite, got nan"):
        cn.wrap_angle(float("nan"))


def test_clearance_closed_forms():
    world = cn.World()
    world.add_box(center=(3.0, 0.0), size=(2.0, 2.0))
    disc = cn.Footprint.circle(radius=0.5)
    assert world.clearance(disc, cn.Pose2(0, 0, 0)) == pytest.approx(1.5, abs=1e-6)
    rect = cn.Footprint.rectangle(length=1.0, width=0.5, offset=0.0)
    assert world.clearance(rect, cn.Pose2(0, 0, math.pi / 2)) == pytest.approx(1.75, abs=1e-6)
    circ = cn.World()
    circ.add_circle(center=(0.0, 3.0), radius=1.0, known=False)
    r = circ.nearest(disc, cn.Pose2(0, 0, 0))
    assert r.distance == pytest.approx(1.5, abs=1e-6)
    np.testing.assert_allclose(r.point_on_obstacle, [0.0, 2.0], atol=1e-4)
    tri = cn.World()
    tri.add_polygon(vertices=[(2.0, -1.0), (4.0, 0.0), (2.0, 1.0)])
    assert tri.clearance(disc, cn.Pose2(0, 0, 0)) == pytest.approx(1.5, abs=1e-6)


def test_clearance_decreases_on_approach_and_overlap_collides():
    world = cn.World()
    world.add_box(center=(4.0, 0.0), size=(1.0, 2.0), angle=0.3)
    chair = cn.Footprint.rectangle()
    ds = [world.clearance(chair, cn.Pose2(x, 0.0, 0.0)) for x in np.linspace(-1, 2.0, 200)]
    assert all(b < a for a, b in zip(ds, ds[1:]))
    assert not world.collides(chair, cn.Pose2(0, 0, 0))
    assert world.collides(chair, cn.Pose2(3.0, 0, 0))
    assert world.clearance(chair, cn.Pose2(3.0, 0, 0)) <= 0.0


def test_known_filter_and_ray_cast():
    world = cn.World()
    world.add_box(center=(2.0, 0.0), size=(1.0, 1.0), known=False)
    world.add_box(center=(6.0, 0.0), size=(1.0, 1.0))
    assert len(world) == 2
    assert world.ray_cast(origin=(0, 0), angle=0.0, max_range=10.0).range == pytest.approx(1.5)
    hit = world.ray_cast(origin=(0, 0), angle=0.0, max_range=10.0, known_only=True)
    assert hit.hit and hit.obstacle == 1 and hit.range == pytest.approx(5.5)
    miss = world.ray_cast(origin=(0, 0), angle=math.pi, max_range=3.0)
    assert not miss.hit and miss.range == 3.0
    assert len(world.filtered(known_only=True)) == 1
    assert world.query_region(((1.0, 3.0), (-1.0, 1.0))) == [0]
    dup = copy.deepcopy(world)
    dup.add_circle(center=(1.0, 0.0), radius=0.2)
    assert len(world) == 2 and len(dup) == 3


def test_obstacle_attributes():
    world = cn.World()
    world.add_box(center=(1.0, 2.0), size=(2.0, 1.0), angle=math.pi / 2, known=False)
    o = world.obstacles[0]
    assert o.shape == cn.Obstacle.Shape.BOX and not o.known
    np.testing.assert_allclose(o.center, [1.0, 2.0])
    (xmin, xmax), (ymin, ymax) = o.aabb
    assert (xmin, xmax, ymin, ymax) == pytest.approx((0.5, 1.5, 1.0, 3.0))
    assert o.vertices.shape == (4, 2)


def test_bad_geometry_raises_named_errors():
    world = cn.World()
    with pytest.raises(ValueError, match="polygon needs at least 3 vertices, got 2"):
        world.add_polygon(vertices=[(0, 0), (1, 0)])
    with pytest.raises(ValueError, match="polygon is not strictly convex"):
        world.add_polygon(vertices=[(0, 0), (2, 0), (1, 0.2), (2, 2), (0, 2)])
    with pytest.raises(ValueError, match="circle radius must be positive, got -1"):
        world.add_circle(center=(0, 0), radius=-1.0)
    with pytest.raises(ValueError, match=r"box center must be finite, got \(nan, 0\)"):
        world.add_box(center=(float("nan"), 0.0), size=(1, 1))
    with pytest.raises(ValueError, match="box center must be a pair of numbers"):
        world.add_box(center=(1.0, 2.0, 3.0), size=(1, 1))
    with pytest.raises(ValueError, match="footprint radius must be positive, got 0"):
        cn.Footprint.circle(radius=0.0)
    with pytest.raises(ValueError, match=r"pose must be finite"):
        world.clearance(cn.Footprint.circle(radius=0.3), cn.Pose2(float("inf"), 0, 0))


def test_grid_numpy_round_trip_and_cells():
    rng = np.random.default_rng(3)
    blocked = rng.random((7, 11)) < 0.3
    for arr in (blocked, blocked.astype(np.uint8), blocked.astype(np.int64), blocked.T.copy().T):
        g = cn.OccupancyGrid(arr, resolution=0.5, origin=(-1.0, 2.0))
        np.testing.assert_array_equal(g.blocked, blocked)
        assert g.shape == (7, 11) and g.rows == 7 and g.cols == 11
    g = cn.OccupancyGrid(blocked, resolution=0.5, origin=(-1.0, 2.0))
    np.testing.assert_allclose(g.cell_center((0, 0)), [-0.75, 2.25])
    for r in range(7):
        for c in range(11):
            assert g.world_to_cell(g.cell_center((r, c))) == (r, c)
    assert g.is_blocked((0, 0)) == bool(blocked[0, 0])
    g.set_blocked((6, 10), True)
    assert g.blocked[6, 10]


def test_grid_bad_input():
    with pytest.raises(ValueError, match="blocked must be a 2-D"):
        cn.OccupancyGrid(np.zeros(5, bool))
    with pytest.raises(ValueError, match="blocked contains NaN"):
        cn.OccupancyGrid(np.array([[0.0, np.nan]]))
    with pytest.raises(ValueError, match="resolution must be positive, got 0"):
        cn.OccupancyGrid(np.zeros((2, 2), bool), resolution=0.0)
    g = cn.OccupancyGrid(np.zeros((10, 10), bool))
    with pytest.raises(ValueError, match=r"cell \(12, 40\) is outside the 10x10 grid"):
        g.set_blocked((12, 40))
    with pytest.raises(ValueError, match="bounds must be"):
        cn.OccupancyGrid.from_world(cn.World(), bounds=(0, 1), resolution=1.0)


def test_rasterise_and_inflate_by_hand():
    world = cn.World()
    world.add_box(center=(0.0, 0.0), size=(1.0, 1.0))
    world.add_circle(center=(5.0, 5.0), radius=0.4, known=False)
    grid = cn.OccupancyGrid.from_world(
        world, bounds=((-8.5, 8.5), (-8.5, 8.5)), resolution=1.0, known_only=True
    )
    assert grid.shape == (17, 17)
    assert grid.blocked.sum() == 1 and grid.blocked[8, 8]
    full = cn.OccupancyGrid.from_world(
        world, bounds=((-8.5, 8.5), (-8.5, 8.5)), resolution=1.0, known_only=False
    )
    assert full.blocked.sum() == 2 and full.blocked[13, 13]
    assert grid.inflated(0.5).blocked.sum() == 5
    assert grid.inflated(1.0).blocked.sum() == 9
    assert grid.inflated(1.6).blocked.sum() == 21


def test_kinematics_closed_forms():
    p = cn.Unicycle.step_euler(cn.Pose2(1.0, -2.0, 0.3), v=0.5, w=0.2, dt=0.1)
    assert (p.x, p.y, p.theta) == pytest.approx(
        (1.0 + 0.05 * math.cos(0.3), -2.0 + 0.05 * math.sin(0.3), 0.32)
    )
    v, w, dt = 0.6, 0.9, 1.7
    q = cn.Unicycle.step_exact(cn.Pose2(0, 0, 0), v=v, w=w, dt=dt)
    r = v / w
    assert (q.x, q.y) == pytest.approx((r * math.sin(w * dt), r * (1 - math.cos(w * dt))))
    chair = cn.Unicycle(cn.UnicycleLimits(max_linear_velocity=0.8, max_angular_velocity=1.5))
    c = chair.clamp(cn.Command(v=-1.0, w=3.0))
    assert (c.v, c.w) == (0.0, 1.5)
    lim = cn.Unicycle(cn.UnicycleLimits(max_linear_acceleration=0.5, max_angular_acceleration=1.0))
    c = lim.limit(cn.Command(0.8, 1.5), cn.Command(0.0, 0.0), dt=0.1)
    assert (c.v, c.w) == pytest.approx((0.05, 0.1))
    e = chair.step(cn.Pose2(), cn.Command(5.0, 0.0), 1.0, cn.Integration.EULER)
    assert e.x == pytest.approx(0.8)


def test_kinematics_bad_input():
    with pytest.raises(ValueError, match="max_linear_velocity must be positive, got -1"):
        cn.UnicycleLimits(max_linear_velocity=-1.0)
    with pytest.raises(ValueError, match="max_angular_acceleration must be positive, got nan"):
        cn.UnicycleLimits(max_angular_acceleration=float("nan"))
    with pytest.raises(ValueError, match="dt must be positive, got 0"):
        cn.Unicycle().step(cn.Pose2(), cn.Command(0.5, 0.0), 0.0)
