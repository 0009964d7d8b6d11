"""Issue #11's shipped-scenario target: in every shipped scenario, every named place is reached
from the start and from every other place, by PSO and by every baseline that uses the global
layer.

For each scenario with named places, every ordered pair (start or place -> place): the chair
starts at the first place facing the second (at the scenario's start pose for "start"), with the
scenario's obstacles (unknown ones included), sensor, robot and the library's defaults; one run
per planner, seed 0. Prints one line per run that does not arrive (status and reason), then per
scenario and planner the arrivals. Nothing is tuned: the pairs are the scenario files' places.

Run: ``.venv/bin/python benchmarks/bench_places.py [--planners pso,dwa,...] [--scenarios ...]
[--max-time 300] [--workers 2]``.
"""

from __future__ import annotations

import argparse
import math
import multiprocessing as mp
import sys
import time
from collections import defaultdict
from typing import List, Tuple

import chairnav as cn

PLANNERS = ("pso", "dwa", "pure-pursuit", "potential-field")


def jobs(scenarios: List[str], planners: List[str]) -> List[Tuple[str, str, str, str]]:
    out = []
    for name in scenarios:
        places = sorted(cn.load_scenario(name).places)
        for a in ["start"] + places:
            for b in places:
                if a != b:
                    out += [(name, a, b, p) for p in planners]
    return out


def run(job: Tuple[str, str, str, str], max_time: float) -> Tuple[str, str, str, str, str, str]:
    name, a, b, planner = job
    scn = cn.load_scenario(name, goal=b)
    start = scn.start
    if a != "start":
        (x0, y0), (x1, y1) = scn.places[a], scn.places[b]
        start = cn.Pose2(x0, y0, math.atan2(y1 - y0, x1 - x0))
    try:
        r = cn.simulate(scn, planner=planner, seed=0, start=start, max_time=max_time)
        return (name, a, b, planner, r.status, r.reason)
    except ValueError as e:  # a place where the chair does not fit facing the other
        return (name, a, b, planner, "invalid", str(e))


def _run(args):
    return run(*args)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--planners", default=",".join(PLANNERS))
    ap.add_argument("--scenarios", default=None, help="comma-separated (default: every one with places)")
    ap.add_argument("--max-time", type=float, default=300.0)
    ap.add_argument("--workers", type=int, default=2)
    a = ap.parse_args(argv)
    names = a.scenarios.split(",") if a.scenarios else [
        n for n in cn.list_scenarios() if cn.load_scenario(n).places]
    todo = jobs(names, a.planners.split(","))
    t0 = time.perf_counter()
    with mp.Pool(a.workers) as pool:
        results = pool.map(_run, [(j, a.max_time) for j in todo], chunksize=1)
    tally = defaultdict(lambda: [0, 0])
    for name, s, g, planner, status, reason in results:
        tally[(name, planner)][1] += 1
        tally[(name, planner)][0] += status == "reached"
        if status != "reached":
            print(f"{name}: {s} -> {g} [{planner}] {status}: {reason}")
    print(f"\n{'scenario':<14} {'planner':<16} reached")
    for (name, planner), (ok, n) in sorted(tally.items()):
        print(f"{name:<14} {planner:<16} {ok}/{n}")
    ok = sum(v[0] for v in tally.values())
    n = sum(v[1] for v in tally.values())
    print(f"\nall: {ok}/{n} reached, {time.perf_counter() - t0:.0f} s wall")
    return 0


if __name__ == "__main__":
    sys.exit(main())
