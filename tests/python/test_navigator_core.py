"""The navigation stack fed by a chair's own data (issue 13, part 2): the simulated Navigator is
one driver of NavigatorCore; a loop that feeds it poses, stamps and ROS-shaped LaserScans is
another, and drives the same run."""

import math

import numpy as np
import pytest

import chairnav as cn


def scenario_args(scn):
    known = scn.world.filtered(known_only=True)
    return known, dict(bounds=scn.bounds, resolution=scn.resolution, footprint=scn.footprint)


def drive(scn, planner="pso", seed=0):
    """A loop as a chair's integrator writes it, with the scenario's world as the stub chair."""
    from chairnav.simulate import planner_params

    known, grid = scenario_args(scn)
    nav_params = cn.NavigatorParams(dt=scn.dt, limits=scn.limits, **(scn.navigator or {}))
    params = planner_params(planner, scn.planners.get(planner), dt=scn.dt, limits=scn.limits)
    stack = cn.NavigatorCore(known, **grid, start=scn.start, goal=scn.goal, planner=planner,
                             planner_params=params, params=nav_params, seed=seed)
    sensor_params = cn.SensorParams(**{**scn.sensor, "seed": seed}) if scn.sensor else cn.SensorParams(seed=seed)
    lidar = cn.RangeSensor(sensor_params)
    angles = lidar.beam_angles()
    chair = cn.Unicycle(scn.limits)
    pose, t, xs = scn.start if isinstance(scn.start, cn.Pose2) else cn.Pose2(*scn.start), 0.0, []
    for k in range(int(round(nav_params.max_time / nav_params.dt)) + 1):
        hits = lidar.scan(scn.world, pose)
        ranges = np.where(hits.hit, hits.ranges, np.inf)
        scan = cn.LaserScan(angle_min=angles[0], angle_increment=angles[1] - angles[0],
                            range_min=0.0, range_max=sensor_params.max_range, ranges=ranges,
                            mounting=sensor_params.mounting)
        step = stack.step(pose, t, scan)
        xs.append((pose.x, pose.y))
        if step.status != "running":
            break
        pose = chair.step(pose, step.command, nav_params.dt, cn.Integration.EXACT_ARC)
        t = (k + 1) * nav_params.dt
    return stack, np.array(xs)


@pytest.mark.parametrize("name", ["paper-fig1", "paper-case2"])
def test_a_loop_fed_laser_scans_drives_the_simulated_run(name):
    scn = cn.load_scenario(name)
    stack, xy = drive(scn)
    run = cn.simulate(scn, planner="pso", seed=0)
    assert stack.status == run.status == "reached"
    # The same stack, fed the same scans in ROS layout: the same way, to the millimetre (the beam
    # angles are rebuilt from angle_min and angle_increment, which can differ in the last bit).
    n = min(len(xy), len(run.x))
    assert abs(len(xy) - len(run.x)) <= 2
    assert np.abs(xy[:n, 0] - run.x[:n]).max() < 1e-3
    assert np.abs(xy[:n, 1] - run.y[:n]).max() < 1e-3
    assert len(stack.replans) == len(run.replans) == stack.replan_count


def test_laser_scan_layout_follows_ros():
    scan = cn.LaserScan(angle_min=-0.5, angle_increment=0.5, range_min=0.2, range_max=5.0,
                        ranges=[1.0, math.inf, float("nan"), 0.1, 6.0, 5.0], mounting=(0.5, 0.0, 0.0))
    s = scan.to_scan(cn.Pose2(1.0, 2.0, math.pi / 2))
    # Beams 1-4 are no return (inf, NaN, below range_min, above range_max); 0 and 5 are.
    assert list(s.hit) == [True, False, False, False, False, True]
    np.testing.assert_allclose(s.points[0], [1.0 + math.sin(0.5), 2.5 + math.cos(0.5)], atol=1e-12)
    assert s.origin.x == pytest.approx(1.0) and s.origin.y == pytest.approx(2.5)


@pytest.mark.parametrize(
    "kwargs, message",
    [({"range_max": 0.0}, "range_max must be positive, got 0"),
     ({"range_min": 6.0}, r"range_min must be at most range_max \(5\), got 6"),
     ({"angle_increment": float("nan")}, "angle_increment must be finite, got nan"),
     ({"ranges": [[1.0, 2.0]]}, "ranges must be a 1-D array of numbers")],
)
def test_bad_scans_name_the_field(kwargs, message):
    base = dict(angle_min=0.0, angle_increment=0.1, range_min=0.0, range_max=5.0, ranges=[1.0])
    with pytest.raises(ValueError, match=message):
        cn.LaserScan(**{**base, **kwargs})


def test_stamps_may_not_go_back_and_a_driver_can_end_the_run():
    w = cn.World()
    stack = cn.NavigatorCore(w, ((0, 10), (0, 10)), 0.25, cn.Footprint.circle(0.3), (1, 1, 0), (9, 9))
    scan = cn.LaserScan(angle_min=0.0, angle_increment=0.1, range_min=0.0, range_max=4.0,
                        ranges=[math.inf] * 10)
    assert stack.step((1, 1, 0), 1.0, scan).status == "running"
    with pytest.raises(ValueError, match="stamp must be finite and not go back"):
        stack.step((1, 1, 0), 0.5, scan)
    stack.stop("collision", "the bumper switch closed")
    assert stack.status == "collision" and stack.reason == "the bumper switch closed"
    assert stack.step((1, 1, 0), 2.0, scan).command.v == 0.0
