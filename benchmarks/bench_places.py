"""Issue #11's shipped-scenario target: in every shipped scenario, every named place is reached
from the start and from every other place, by PSO and by every baseline that uses the global
layer.

For each scenario with named places, every ordered pair (start or place -> place): the chair
starts at the first place facing the second (at the scenario's start pose for "start"), with the
scenario's obstacles (unknown ones included), sensor, robot and the library's defaults; one run
per planner, seed 0. Prints one line per run that does not arrive (status and reason), then per
scenario and planner the arrivals and, over the pairs every planner arrives in, the median
comfort (issue #12's three: Sigma|dw| [rad/s], RMS normal jerk [m/s^3], discomfort [s]; and the
arrival time [s]) with the share of those pairs where each planner has the lowest. Nothing is
tuned: the pairs are the scenario files' places.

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
from statistics import median
from typing import Dict, List, Tuple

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


COMFORT = (("sum_abs_dw", "S|dw|"), ("lateral_jerk_rms", "j_n rms"), ("discomfort", "discomf."))


def run(job: Tuple[str, str, str, str], max_time: float) -> Tuple[str, str, str, str, str, str, Dict]:
    name, a, b, planner = job
    scn = cn.load_scenario(name, goal=b)
    start = scn.start
    if a != "start":
        (x0, y0), (x1, y1) = scn.places[a], scn.places[b]
        start = cn.Pose2(x0, y0, math.atan2(y1 - y0, x1 - x0))
    try:
        r = cn.simulate(scn, planner=planner, seed=0, start=start, max_time=max_time)
        keep = [k for k, _ in COMFORT] + ["duration"]
        return (name, a, b, planner, r.status, r.reason, {k: r.metrics[k] for k in keep})
    except ValueError as e:  # a place where the chair does not fit facing the other
        return (name, a, b, planner, "invalid", str(e), {})


def comfort_table(results, planners: List[str]) -> str:
    """Per scenario and planner: the median of each comfort metric over the pairs that every
    planner arrives in, and in how many of those pairs the planner has the lowest value."""
    runs = defaultdict(dict)  # (scenario, from, to) -> planner -> metrics
    for name, s, g, planner, status, _, metrics in results:
        if status == "reached":
            runs[(name, s, g)][planner] = metrics
    common = defaultdict(list)
    for (name, _, _), by in runs.items():
        if all(p in by for p in planners):
            common[name].append(by)
    head = " ".join(f"{h:>17s}" for _, h in COMFORT)
    lines = [f"{'scenario':<14} {'planner':<16} {'pairs':>5} {head} {'time s':>7}",
             f"{'':<14} {'':<16} {'':>5} " + " ".join(f"{'median (lowest)':>17s}" for _ in COMFORT)]
    for name in sorted(common):
        pairs = common[name]
        for p in planners:
            cells = []
            for key, _ in COMFORT:
                med = median(by[p][key] for by in pairs)
                lowest = sum(by[p][key] <= min(by[q][key] for q in planners) for by in pairs)
                cells.append(f"{med:9.3f} ({lowest:2d}/{len(pairs):2d})")
            t = median(by[p]["duration"] for by in pairs)
            lines.append(f"{name:<14} {p:<16} {len(pairs):>5} {' '.join(cells)} {t:7.1f}")
    return "\n".join(lines)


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
    for name, s, g, planner, status, reason, _ in results:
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
    print("\ncomfort over the pairs every planner arrives in (smoother off):")
    print(comfort_table(results, a.planners.split(",")))
    return 0


if __name__ == "__main__":
    sys.exit(main())
