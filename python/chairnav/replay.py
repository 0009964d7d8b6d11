"""``chairnav replay``: run the navigation stack open-loop on a recorded rosbag2 (/odom and
/scan), and write the commands it would have sent as a bag of its own, plus a figure.

The chair's poses come from /odom and its scans from /scan; the stack (:class:`NavigatorCore`)
plans on a prior map -- a ROS map_server YAML (``--map``), a scenario's known obstacles
(``--scenario``, for checking a replay against the simulated run it was recorded from), or the
bag's own /map. Nothing is simulated: the chair does not move in response, so a replay shows
what the stack would have decided at each recorded state.
"""

from __future__ import annotations

import argparse
import os
import shutil
import tempfile
from pathlib import Path
from typing import Any, List, Optional, Tuple, Union

import numpy as np

from . import _core as cn
from . import rosbag

__all__ = ["replay_bag", "ReplayResult", "add_replay_parser", "main_replay"]


class ReplayResult:
    """What a replay decided: per step t [s], the recorded pose (x, y, theta) and the command
    (v [m/s], w [rad/s]) the stack chose, its final status and reason, and the output bag."""

    def __init__(self, t, poses, commands, status, reason, bag, replans):
        self.t = np.asarray(t, dtype=np.float64)
        self.poses = np.asarray(poses, dtype=np.float64).reshape(-1, 3)
        self.commands = np.asarray(commands, dtype=np.float64).reshape(-1, 2)
        self.status = status
        self.reason = reason
        self.bag = bag
        self.replans = replans


def _prior(bag: Path, map_path: Optional[Union[str, Path]], scenario: Any):
    """(known World, bounds, resolution) of the prior map the stack plans on."""
    if scenario is not None:
        return scenario.world.filtered(known_only=True), scenario.bounds, scenario.resolution
    if map_path is not None:
        from .maps import load_map, world_from_grid

        grid = load_map(map_path)
    else:
        from .maps import world_from_grid

        m = rosbag.read_map(bag)
        data = np.asarray(m.data)
        grid = cn.OccupancyGrid(data != 0, resolution=float(m.resolution),
                                origin=tuple(m.origin[:2]), unknown=data < 0)
    return world_from_grid(grid), grid.bounds, grid.resolution


def replay_bag(
    bag_dir: Union[str, "os.PathLike[str]"],
    goal: Tuple[float, float],
    out: Union[str, "os.PathLike[str]"],
    *,
    map_path: Optional[Union[str, "os.PathLike[str]"]] = None,
    scenario: Any = None,
    planner: str = "pso",
    seed: int = 0,
    footprint: Any = None,
    mounting: Any = (0.0, 0.0, 0.0),
    params: Any = None,
    figure: Optional[Union[str, "os.PathLike[str]"]] = None,
) -> ReplayResult:
    """Replay a bag's /odom and /scan through the navigation stack toward `goal` (x, y) [m].

    Parameters
    ----------
    bag_dir
        A rosbag2 directory with /odom (nav_msgs/Odometry) and /scan (sensor_msgs/LaserScan).
    goal
        (x, y) [m] in the map frame.
    out
        The bag directory to write (must not exist): /cmd_vel with the stack's commands, /plan
        at the start and at each re-plan.
    map_path, scenario
        The prior map: a map_server YAML, or a Scenario (its known obstacles); default the bag's
        own /map.
    planner, seed, footprint, params
        As for :class:`chairnav.NavigatorCore` (footprint default: the scenario's, else the
        default chair; params: NavigatorParams, default the scenario's dt and limits).
    mounting
        The scan's sensor pose on the chair (x, y, theta) [m, rad].
    figure
        Optional PNG path: the recorded path and the replayed commands.
    """
    bag = Path(bag_dir)
    out = Path(out)
    if out.exists():
        raise FileExistsError(f"{out} exists; a replay is only written to a new directory")
    odom = list(rosbag.read_odometry(bag))
    scans = list(rosbag.read_scans(bag))
    if not odom:
        raise ValueError(f"{bag}: topic '/odom' has no messages")
    if not scans:
        raise ValueError(f"{bag}: topic '/scan' has no messages")
    known, bounds, resolution = _prior(bag, map_path, scenario)
    if footprint is None:
        footprint = scenario.footprint if scenario is not None else cn.Footprint.rectangle()
    if params is None:
        params = (cn.NavigatorParams(dt=scenario.dt, limits=scenario.limits,
                                     **(scenario.navigator or {}))
                  if scenario is not None else cn.NavigatorParams())
    planner_params = None
    if scenario is not None:
        from .simulate import planner_params as make_params

        planner_params = make_params(planner, scenario.planners.get(planner), dt=scenario.dt,
                                     limits=scenario.limits)
    t0, pose0, _ = odom[0]
    stack = cn.NavigatorCore(known, bounds, resolution, footprint, tuple(pose0), goal,
                             planner=planner, planner_params=planner_params, params=params,
                             seed=seed)
    # Pair each odometry sample with the scan of the same stamp (the latest not after it).
    scan_t = np.array([t for t, _ in scans])
    ts, poses, commands = [], [], []
    plans: List[Tuple[float, np.ndarray]] = [(0.0, np.asarray(stack.waypoints))]
    n_replans = 0
    for t, pose, _twist in odom:
        k = int(np.searchsorted(scan_t, t + 1e-12, side="right")) - 1
        if k < 0:
            continue
        s = scans[k][1]
        scan = cn.LaserScan(angle_min=float(s.angle_min), angle_increment=float(s.angle_increment),
                            range_min=float(s.range_min), range_max=float(s.range_max),
                            ranges=np.asarray(s.ranges, dtype=np.float64), mounting=mounting)
        step = stack.step(tuple(pose), float(t), scan)
        if stack.replan_count > n_replans:
            n_replans = stack.replan_count
            plans.append((float(t), np.asarray(stack.waypoints)))
        ts.append(float(t))
        poses.append(pose)
        commands.append((step.command.v, step.command.w))
        if step.status != "running":
            break
    _write_commands(out, np.array(ts), np.array(commands), plans)
    result = ReplayResult(ts, poses, commands, stack.status, stack.reason, out, n_replans)
    if figure is not None:
        _figure(result, bag, Path(figure))
    return result


def _write_commands(out: Path, t: np.ndarray, commands: np.ndarray, plans) -> None:
    rosbag2, _, _ = rosbag._ros()
    ts = rosbag._typestore()
    msgs = rosbag._Msgs(ts)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", suffix=".partial", dir=out.parent))
    try:
        work = tmp / out.name
        with rosbag2.Writer(work, version=rosbag._BAG_VERSION,
                            storage_plugin=rosbag2.StoragePlugin.MCAP) as writer:
            cmd = writer.add_connection("/cmd_vel", rosbag.TOPICS["/cmd_vel"], typestore=ts,
                                        offered_qos_profiles=rosbag._qos(latched=False, depth=10))
            plan = writer.add_connection("/plan", rosbag.TOPICS["/plan"], typestore=ts,
                                         offered_qos_profiles=rosbag._qos(latched=False, depth=1))
            events = [(tp, 0, pts) for tp, pts in plans] + [
                (float(tk), 1, c) for tk, c in zip(t, commands)]
            for tk, kind, payload in sorted(events, key=lambda e: (e[0], e[1])):
                ns = rosbag._stamp_ns(tk)
                if kind == 0:
                    writer.write(plan, ns, ts.serialize_cdr(msgs.path(ns, payload),
                                                            rosbag.TOPICS["/plan"]))
                else:
                    writer.write(cmd, ns, ts.serialize_cdr(msgs.twist(float(payload[0]),
                                                                      float(payload[1])),
                                                           rosbag.TOPICS["/cmd_vel"]))
            writer.set_custom_data(rosbag._EPOCH_KEY, str(rosbag.EPOCH_NS))
            writer.set_custom_data("chairnav.replay_of", "chairnav replay")
        os.rename(work, out)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def _figure(result: ReplayResult, bag: Path, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    recorded = list(rosbag.read_cmd_vel(bag)) if "/cmd_vel" in rosbag.bag_info(bag)["topics"] else []
    fig, (ax, av) = plt.subplots(1, 2, figsize=(11, 4.5))
    ax.plot(result.poses[:, 0], result.poses[:, 1], "-", color="tab:blue", label="recorded path")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.legend(loc="best")
    av.plot(result.t, result.commands[:, 0], label="v replayed [m/s]")
    av.plot(result.t, result.commands[:, 1], label="w replayed [rad/s]")
    if recorded:
        rt = np.array([r[0] for r in recorded])
        rc = np.array([r[1] for r in recorded])
        av.plot(rt, rc[:, 0], "--", label="v recorded")
        av.plot(rt, rc[:, 1], "--", label="w recorded")
    av.set_xlabel("t [s]")
    av.legend(loc="best", fontsize=8)
    fig.suptitle(f"replay: {result.status} {result.reason}")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90)
    plt.close(fig)


def add_replay_parser(subparsers: Any) -> None:
    """Add the ``replay`` subcommand (``func`` default :func:`main_replay`)."""
    p = subparsers.add_parser(
        "replay", help="run the navigation stack open-loop on a bag's /odom and /scan",
        description="Read /odom and /scan from a rosbag2, run the stack on them toward the goal, "
        "and write the commands it would have sent (and a figure).")
    p.add_argument("bag", type=rosbag._bag_arg, metavar="BAG")
    p.add_argument("--goal", help="x,y in metres (map frame); default the scenario's goal")
    src = p.add_mutually_exclusive_group()
    src.add_argument("--map", type=Path, help="a ROS map_server YAML (default: the bag's /map)")
    src.add_argument("--scenario", help="plan on a scenario's known obstacles instead")
    p.add_argument("--planner", default="pso", choices=tuple(cn.planner_names()))
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", type=Path, required=True, help="the bag directory to write")
    p.add_argument("--figure", type=Path, help="also write this PNG")
    p.set_defaults(func=main_replay)


def main_replay(args: argparse.Namespace) -> int:
    """``chairnav replay``: returns 0 when the stack reached the goal, 1 otherwise."""
    scn = None
    if args.scenario:
        from .scenario import load_scenario

        scn = load_scenario(args.scenario)
    if args.goal is None and scn is None:
        raise ValueError("--goal x,y is needed without --scenario")
    goal = tuple(scn.goal) if args.goal is None else rosbag._goal_arg(args.goal)
    if not (isinstance(goal, tuple) and len(goal) == 2):
        raise ValueError(f"--goal must be x,y in metres, got {args.goal!r}")
    r = replay_bag(args.bag, goal, args.out, map_path=args.map, scenario=scn,
                   planner=args.planner, seed=args.seed, figure=args.figure)
    print(f"replay of {args.bag}: {r.status} after {len(r.t)} steps {r.reason} -> {r.bag}")
    return 0 if r.status == "reached" else 1
