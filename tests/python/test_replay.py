"""rosbag2 replay (issue 13, part 3): a simulated run recorded as a bag and replayed open-loop
through the navigation stack gives back the commands of the live run."""

import numpy as np
import pytest

import chairnav as cn
from chairnav import replay, rosbag


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    scn = cn.load_scenario("paper-fig1")
    run = cn.simulate(scn, planner="pso", seed=0)
    bag = tmp_path_factory.mktemp("bags") / "fig1"
    rosbag.record_run(run, scn, bag)
    return scn, run, bag


def test_replay_on_the_scenario_gives_the_live_commands(recorded, tmp_path):
    scn, run, bag = recorded
    r = replay.replay_bag(bag, scn.goal, tmp_path / "out", scenario=scn, seed=0,
                          figure=tmp_path / "replay.png")
    assert r.status == run.status == "reached"
    n = len(r.t)
    assert n >= len(run.t) - 1
    # The simulated lidar measures in float32 as a ROS driver does and the clock reads whole
    # nanoseconds, so the bag holds exactly what the stack saw: the commands come back bit for bit.
    np.testing.assert_array_equal(r.commands[: n - 1, 0], run.v[: n - 1])
    np.testing.assert_array_equal(r.commands[: n - 1, 1], run.w[: n - 1])
    np.testing.assert_array_equal(r.t, run.t[:n])
    assert r.replans == len(run.replans)
    cmd = list(rosbag.read_cmd_vel(r.bag))
    assert len(cmd) == n
    assert (tmp_path / "replay.png").stat().st_size > 0


def test_replay_of_a_fine_grid_run_with_unknown_obstacles_is_bit_exact(tmp_path):
    # 5 cm cells: costs, the footprint-aware refinement and tight-passage tracking all act on
    # the scanned hit points, so a last-bit difference in a range would show up here.
    scn = cn.load_scenario("apartment")
    run = cn.simulate(scn, planner="pso", seed=2, goal="bed")
    assert run.status == "reached"
    assert len(run.replans) >= 1 and run.metrics["refinements"] >= 1
    assert run.metrics["tracked_fraction"] > 0.0
    bag = tmp_path / "apt"
    rosbag.record_run(run, scn, bag)
    goal = scn.places["bed"]
    r = replay.replay_bag(bag, goal, tmp_path / "out", scenario=scn, seed=2)
    assert r.status == "reached" and len(r.t) == len(run.t)
    np.testing.assert_array_equal(r.commands[:-1, 0], run.v[:-1])
    np.testing.assert_array_equal(r.commands[:-1, 1], run.w[:-1])
    assert r.replans == len(run.replans)


def test_replay_on_the_bags_own_map_plans_and_commands(recorded, tmp_path):
    scn, run, bag = recorded
    r = replay.replay_bag(bag, scn.goal, tmp_path / "own", footprint=scn.footprint)
    assert len(r.t) > 10 and np.all(r.commands[:, 0] >= 0.0)
    assert r.status in ("running", "reached", "stuck", "no_path")


def test_replay_refuses_an_existing_output_and_a_bag_without_odometry(recorded, tmp_path):
    scn, run, bag = recorded
    (tmp_path / "taken").mkdir()
    with pytest.raises(FileExistsError, match="taken exists"):
        replay.replay_bag(bag, scn.goal, tmp_path / "taken", scenario=scn)
    with pytest.raises(FileNotFoundError):
        replay.replay_bag(tmp_path / "nothing", scn.goal, tmp_path / "x", scenario=scn)
