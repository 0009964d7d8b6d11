"""The distribution of whole control-step times in closed loop, against the 20 Hz budget (50 ms):
how often a navigator step (map update, D* Lite, the footprint search, the local planner) runs
long, and how much of those steps is the global part. Mean step times hide this: a search that
ends at its expansion cap takes half a second in one step of an otherwise sub-millisecond run.

One run per world of a generated suite (seed 0, library defaults, 120 s limit); prints the
median and tail percentiles over all steps, the steps above 20/50/100/500 ms with how many runs
have one, the global share of the steps above 50 ms, and the worst runs.

Run: ``.venv/bin/python benchmarks/bench_step_times.py [--suite mixed-400] [--limit 100]
[--planner pso] [--workers 2]``.
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import sys
import time
from typing import Tuple

import numpy as np

import chairnav as cn
from chairnav import worlds

BUDGET_MS = 50.0  # one period of the 20 Hz control loop


def _run(job: Tuple[str, cn.Scenario, str]) -> Tuple[str, str, np.ndarray, np.ndarray]:
    name, scenario, planner = job
    run = cn.simulate(scenario, planner=planner, seed=0, max_time=120.0)
    # The last entry is the final state, whose compute times are NaN.
    return name, run.status, run.compute_time[:-1] * 1e3, run.global_compute_time[:-1] * 1e3


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--suite", default="mixed-400", choices=worlds.suite_names())
    ap.add_argument("--limit", type=int, default=100, help="the suite's first N worlds")
    ap.add_argument("--planner", default="pso", choices=cn.planner_names())
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args(argv)
    if args.limit < 1 or args.workers < 1:
        ap.error("--limit and --workers must be at least 1")
    jobs = [(n, scn, args.planner) for n, _, scn in worlds.suite(args.suite, limit=args.limit)]
    t0 = time.perf_counter()
    with mp.Pool(args.workers) as pool:
        results = pool.map(_run, jobs, chunksize=1)
    wall = time.perf_counter() - t0
    step = np.concatenate([r[2] for r in results])
    glob = np.concatenate([r[3] for r in results])
    print(f"{args.suite}, first {len(results)} worlds, {args.planner}: {step.size} steps, "
          f"{wall:.0f} s wall on {args.workers} workers")
    print(f"step [ms]: median {np.median(step):.2f}, p99 {np.percentile(step, 99):.1f}, "
          f"p99.9 {np.percentile(step, 99.9):.1f}, max {step.max():.0f}")
    for limit in (20.0, BUDGET_MS, 100.0, 500.0):
        over = step > limit
        runs = sum(bool((r[2] > limit).any()) for r in results)
        print(f"  > {limit:4.0f} ms: {over.sum():5d} steps ({100 * over.mean():.2f} %), "
              f"in {runs} of {len(results)} runs")
    long = step > BUDGET_MS
    if long.any():
        print(f"global part (map, D* Lite, footprint search) of the steps above "
              f"{BUDGET_MS:.0f} ms: {100 * glob[long].sum() / step[long].sum():.1f} %")
    worst = sorted(results, key=lambda r: -float(r[2].max()))[:5]
    print("worst runs: " + ", ".join(f"{r[0]} {r[2].max():.0f} ms ({r[1]})" for r in worst))
    return 0


if __name__ == "__main__":
    sys.exit(main())
