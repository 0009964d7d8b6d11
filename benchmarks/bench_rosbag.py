"""How fast a 5-minute 20 Hz bag records and reads back, against real time.

The bag is synthesised from a real run: paper-fig1 with PSO at a 20 Hz control period
(dt = 0.05 s), its samples repeated end to end until there are 6000 steps (300 s of simulated
time; each repetition's re-plans repeat with it). Recording re-casts every scan at its pose, so
it does the same work as recording a 6000-step run would. Reading decodes every /scan and /odom
message into numpy (what replay will consume). All figures come from one invocation; the best of
``--repeat`` runs is printed.

    PYTHONPATH=python .venv/bin/python benchmarks/bench_rosbag.py
    ... bench_rosbag.py --steps 6000 --repeat 3 --storage sqlite3

Target (issue 13): a replay runs at more than 50x real time. The last row replays the whole bag
through the stack (PSO), open loop, and writes the commands.
"""

from __future__ import annotations

import argparse
import dataclasses
import platform
import shutil
import tempfile
import time
from pathlib import Path

import numpy as np

import chairnav as cn
from chairnav import rosbag as rb
from chairnav.replay import replay_bag


def long_run(scn, steps: int, dt: float):
    """A run of `steps` samples, from paper-fig1's run at period `dt` [s] repeated end to end."""
    base = cn.simulate(scn, planner="pso", seed=0, dt=dt)
    n = len(base.t)
    reps = -(-steps // n)
    idx = np.tile(np.arange(n), reps)[:steps]
    t = np.arange(steps, dtype=np.float64) * dt
    replans = []
    for r in range(reps):
        for p in base.replans:
            shifted = dict(p, t=p["t"] + r * n * dt)
            if shifted["t"] <= t[-1]:
                replans.append(shifted)
    fields = {f: getattr(base, f)[idx] for f in ("x", "y", "theta", "v", "w")}
    return dataclasses.replace(base, t=t, replans=replans, **fields), n


def best(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--steps", type=int, default=6000, help="control steps (default 6000)")
    ap.add_argument("--rate", type=float, default=20.0, help="control rate [Hz] (default 20)")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--storage", choices=("mcap", "sqlite3"), default="mcap")
    args = ap.parse_args()

    dt = 1.0 / args.rate
    scn = cn.load_scenario("paper-fig1")
    run, base_steps = long_run(scn, args.steps, dt)
    sim_time = args.steps * dt
    work = Path(tempfile.mkdtemp(prefix="bench_rosbag."))
    try:
        count = [0]

        def record():
            count[0] += 1
            rb.record_run(run, scn, work / f"bag{count[0]}", storage=args.storage)

        t_record = best(record, args.repeat)
        bag = work / "bag1"

        sensor = cn.RangeSensor(cn.SensorParams(**{**run.sensor_params, "seed": run.seed}))

        def scans_only():
            for k in range(args.steps):
                sensor.scan(scn.world, cn.Pose2(run.x[k], run.y[k], run.theta[k]))

        t_scans = best(scans_only, args.repeat)

        def read_scans():
            n = sum(1 for _ in rb.read_scans(bag))
            assert n == args.steps, n

        def read_odom():
            n = sum(1 for _ in rb.read_odometry(bag))
            assert n == args.steps, n

        t_read_scan = best(read_scans, args.repeat)
        t_read_odom = best(read_odom, args.repeat)
        t_read = t_read_scan + t_read_odom

        # The whole replay: read, run the stack on every (pose, scan) open loop, write /cmd_vel.
        # The goal is the run's own; the bag's chair arrives at it at the end of each repetition
        # of the base run, so the progress checker and the goal test are kept from ending the
        # replay early (no recoveries, a progress timeout longer than the bag, a goal tolerance
        # that no pose meets) and every step is replayed.
        replay_params = cn.NavigatorParams(dt=dt, limits=scn.limits, recovery=False,
                                           progress_timeout=10.0 * sim_time,
                                           max_time=10.0 * sim_time, goal_tolerance=1e-6)
        replayed = [0]

        def replay():
            count[0] += 1
            res = replay_bag(bag, tuple(scn.goal), work / f"replay{count[0]}",
                             scenario=dataclasses.replace(scn, dt=dt), params=replay_params)
            replayed[0] = len(res.t)

        t_replay = best(replay, args.repeat)
        info = rb.bag_info(bag)
        size = sum(f.stat().st_size for f in info["files"])
    finally:
        shutil.rmtree(work, ignore_errors=True)

    beams = run.sensor_params["beams"]
    print(f"chairnav {cn.__version__}, Python {platform.python_version()}, {platform.machine()}, "
          f"best of {args.repeat}")
    print(f"bag: {args.steps} steps at {args.rate:g} Hz = {sim_time:.0f} s simulated "
          f"(paper-fig1 PSO run of {base_steps} steps, repeated), {beams} beams per scan, "
          f"{info['message_count']} messages, {args.storage}, {size / 1e6:.1f} MB")
    print(f"{'':<34}{'wall [s]':>10}{'steps/s':>10}{'x real time':>13}")
    rows = [
        ("record (all six topics)", t_record),
        ("  of which: re-casting the scans", t_scans),
        ("read /scan (LaserScan -> numpy)", t_read_scan),
        ("read /odom", t_read_odom),
        ("read /scan + /odom (replay input)", t_read),
        ("replay (read, PSO stack, write)", t_replay),
    ]
    for name, t in rows:
        print(f"{name:<34}{t:>10.3f}{args.steps / t:>10.0f}{sim_time / t:>13.1f}")
    print(f"replayed {replayed[0]} of {args.steps} steps")
    print(f"replay target: > 50x real time = {50 * args.rate:.0f} steps/s, a budget of "
          f"{1e3 / (50 * args.rate):.3f} ms per step; reading its inputs takes "
          f"{t_read / args.steps * 1e3:.3f} ms of it")


if __name__ == "__main__":
    main()
