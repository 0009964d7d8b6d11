"""Bad input found by review: each gives a ValueError naming the problem, or a defined result."""

import numpy as np
import pytest

import chairnav as cn


def test_params_properties_are_copies_not_unvalidated_handles():
    sensor = cn.RangeSensor(cn.SensorParams(beams=5))
    sensor.params.beams = 7  # writes a copy: the sensor keeps its validated 5 beams
    assert sensor.params.beams == 5
    world = cn.World()
    world.add_box(center=(3.0, 0.0), size=(1.0, 4.0))
    assert len(sensor.scan(world, cn.Pose2(0, 0, 0)).ranges) == 5
    pso = cn.PsoPlanner(cn.PsoParams(particles=10), footprint=cn.Footprint.circle(radius=0.3))
    pso.params.particles = 1000
    assert pso.params.particles == 10


def test_huge_inflation_radius_blocks_the_whole_grid():
    grid = cn.OccupancyGrid(np.eye(3).astype(bool))
    assert grid.inflated(1e12).blocked.all()


def test_far_points_map_far_outside_the_grid():
    grid = cn.OccupancyGrid(np.zeros((3, 3), bool))
    row, col = grid.world_to_cell((1e30, -1e30))
    assert not grid.in_bounds((row, col))
    assert col > 3 and row < 0


def test_simulate_rejects_absurd_max_time_and_bad_seeds():
    scn = cn.load_scenario("paper-fig1")
    with pytest.raises(ValueError, match="max_time / dt must be at most 1e9 steps"):
        cn.simulate(scn, max_time=1e300)
    for seed in (-1, 2**70, 1.5, True):
        with pytest.raises(ValueError, match="seed must be an integer"):
            cn.simulate(scn, seed=seed)


def test_static_steps_reject_nan():
    with pytest.raises(ValueError, match="v must be finite, got nan"):
        cn.Unicycle.step_exact(cn.Pose2(0, 0, 0), float("nan"), 0.0, 0.1)
    with pytest.raises(ValueError, match="pose must be finite"):
        cn.Unicycle.step_euler(cn.Pose2(float("inf"), 0, 0), 0.5, 0.0, 0.1)
