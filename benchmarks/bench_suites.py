"""Success, collision, no-path, stuck and timeout rates of the local planners over a world suite.

Every world of a suite (``chairnav.worlds.suite``) is proved solvable by the oracle, so a run
that does not reach the goal is the navigation stack's failure, not the world's. One process,
one run per (world, planner), seed 0; the table gives the rates per family and planner, and all
figures of a table come from the same invocation.

    PYTHONPATH=build/<name>/stage .venv/bin/python benchmarks/bench_suites.py
    ... bench_suites.py mixed-400 --limit 60 --baseline-limit 24 --max-time 120 --csv out/runs.csv
    ... bench_suites.py mixed-400 --limit 40 --navigator cost_weight=0   (round 1's global layer)

``--limit N`` runs the first N worlds; ``--baseline-limit M`` runs the planners other than PSO on
only the first M of those (they are the comparison, PSO is the subject).
"""

from __future__ import annotations

import argparse
import csv
import platform
import time

import chairnav as cn
from chairnav import worlds

PLANNERS = ("pso", "dwa", "potential-field", "pure-pursuit")


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("suite", nargs="?", default="smoke-20", choices=worlds.suite_names())
    ap.add_argument("--limit", type=int, default=None, help="first N worlds of the suite")
    ap.add_argument("--baseline-limit", type=int, default=None,
                    help="planners other than pso: only the first M of those worlds")
    ap.add_argument("--planners", default=",".join(PLANNERS),
                    help=f"comma-separated, of {', '.join(PLANNERS)}")
    ap.add_argument("--max-time", type=float, default=120.0, help="simulated time per run [s]")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--csv", default=None, help="also write one row per run to this file")
    ap.add_argument("--navigator", action="append", default=[], metavar="FIELD=VALUE",
                    help="a NavigatorParams field for every run (repeatable), e.g. cost_weight=0")
    args = ap.parse_args(argv)
    planners = [p.strip() for p in args.planners.split(",") if p.strip()]
    navigator = {}
    for item in args.navigator:
        key, sep, value = item.partition("=")
        if not sep:
            ap.error(f"--navigator wants FIELD=VALUE, got {item!r}")
        low = value.strip().lower()
        navigator[key.strip()] = (low == "true") if low in ("true", "false") else float(value)
    for p in planners:
        if p not in PLANNERS:
            ap.error(f"unknown planner {p!r} (expected {', '.join(PLANNERS)})")

    t0 = time.perf_counter()
    members = worlds.suite(args.suite, limit=args.limit)
    rejected = worlds.suite_rejections(args.suite, limit=args.limit)
    detail = worlds.suite_rejections(args.suite, limit=args.limit, detail=True)
    t_gen = time.perf_counter() - t0
    print(f"chairnav {cn.__version__}, Python {platform.python_version()}, "
          f"{platform.machine()}; suite {args.suite}: {len(members)} worlds "
          f"({t_gen:.1f} s to generate and prove them; draws rejected by the oracle: "
          f"{sum(rejected.values())}, {dict(sorted(rejected.items()))})")
    for family, kinds in sorted(detail.items()):
        if any(kinds.values()):
            print(f"  rejected {family}: " + ", ".join(f"{k} {n}" for k, n in kinds.items()))
    print(f"max_time {args.max_time:g} s, seed {args.seed}; library defaults for every planner"
          + (f", navigator {navigator}" if navigator else "") + "\n")

    def show(r):
        print(f"  {r['planner']:15s} {r['world']:16s} {r['family']:12s} {r['status']:9s} "
              f"{r['duration']:6.1f} s  goal at {r['goal_distance']:5.2f} m  "
              f"({r['wall']:.1f} s wall)", flush=True)

    rows = worlds.run_suite(args.suite, planners=tuple(planners), limit=args.limit,
                            max_time=args.max_time, seed=args.seed,
                            baseline_limit=args.baseline_limit, progress=show,
                            navigator=navigator)
    print()
    print(worlds.rates_table(rows, tuple(planners)))
    print(f"\ntotal {time.perf_counter() - t0:.0f} s wall")
    if args.csv and rows:
        with open(args.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)


if __name__ == "__main__":
    main()
