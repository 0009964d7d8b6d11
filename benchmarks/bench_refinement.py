#!/usr/bin/env python3
"""Footprint-aware refinement benchmark: FootprintSearch (Hybrid-A* for the chair's rectangle).

For each of ``--worlds`` seeded generated worlds (``chairnav.worlds.generate``, families taken in
turn from ``--families``) the known map is rasterised at 0.05 m (``OccupancyGrid.from_world``, the
raw grid: no inflation), D* Lite plans the disc-shaped global path on the grid inflated by half
the chair's width, and the refinement problem is the one the navigator will pose: from the
scenario's start to the point ``--ahead`` metres along that global path, inside a ``--window``
metre search box. FootprintSearch (default params: 72 headings, the 1.1 m x 0.7 m chair) plans it
``--repeats`` times after one ``set_grid``. One FootprintSearch is reused across worlds, as the
navigator keeps one: the first plan after ``set_grid`` also pays the lazily cached
fits-some-heading test behind its heuristic (and, in the first world only, growing the search
tables to the window). It prints, per world and overall:

* median and p90 of the first plan's time and of the repeated plans' time, and expansions;
* how many problems were found, and the reasons of the others;
* whether the median repeated plan time meets the 20 ms target.

Usage::

    python benchmarks/bench_refinement.py              # 30 worlds
    python benchmarks/bench_refinement.py --worlds 8   # a quick one
    python benchmarks/bench_refinement.py --subdivision 1   # collisions on the 0.05 m raster

Collisions are checked on the known obstacles rasterised ``--subdivision`` times finer per axis
(default 2, the navigator's ``refine_subdivision``), the search lattice staying on the map's cells.
"""

from __future__ import annotations

import argparse
import collections
import math
import statistics
import sys

import chairnav as cn
import numpy as np
from chairnav import worlds


def percentile(values, q):
    return float(np.percentile(np.asarray(values, dtype=float), q)) if values else math.nan


def local_goal(grid: cn.OccupancyGrid, inflated: cn.OccupancyGrid, start, goal, ahead):
    """The point `ahead` metres along the D* Lite path from start to goal (or the goal)."""
    s = grid.world_to_cell((start.x, start.y))
    g = grid.world_to_cell(goal)
    if inflated.is_blocked(s) or inflated.is_blocked(g):
        return None
    path = cn.DStarLite(inflated, s, g).plan()
    if not path:
        return None
    pts = [np.asarray(grid.cell_center(c)) for c in path]
    run = 0.0
    for a, b in zip(pts, pts[1:]):
        run += float(np.linalg.norm(b - a))
        if run >= ahead:
            return tuple(b)
    return tuple(pts[-1])


def collision_raster(world, grid: cn.OccupancyGrid, n: int) -> cn.OccupancyGrid:
    """`world` rasterised over exactly `grid`'s cells split n x n, as the navigator's refinement
    does (bounds half a subcell short of the far edges, so the shape is n times the grid's)."""
    if n == 1:
        return grid
    res = grid.resolution / n
    (x0, _), (y0, _) = grid.bounds
    bounds = ((x0, x0 + (grid.cols * n - 0.5) * res), (y0, y0 + (grid.rows * n - 0.5) * res))
    return cn.OccupancyGrid.from_world(world, bounds, res)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--worlds", type=int, default=30)
    ap.add_argument("--families", default="corridor,turns,rooms,posts")
    ap.add_argument("--ahead", type=float, default=7.0, help="[m] along the global path")
    ap.add_argument("--window", type=float, default=10.0, help="[m] search box side")
    ap.add_argument("--resolution", type=float, default=0.05, help="[m/cell]")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--subdivision", type=int, default=2,
                    help="collision raster this many times finer per axis (the navigator's "
                         "refine_subdivision; 1: the map's raster)")
    args = ap.parse_args(argv)

    families = args.families.split(",")
    params = cn.FootprintSearchParams(window=args.window, collision_subdivision=args.subdivision)
    first, repeat, expanded = [], [], []
    reasons = collections.Counter()
    print(
        f"FootprintSearch on {args.worlds} generated worlds, {args.resolution} m cells, "
        f"{params.headings} headings, {args.window} m window, goal {args.ahead} m ahead on the "
        f"D* Lite path, collisions on a raster {args.subdivision} x finer"
    )
    print(
        f"{'world':<14} {'cells':>9} {'found':>6} {'first ms':>9} {'repeat ms':>10} "
        f"{'expanded':>9}  reason"
    )
    seed = 0
    done = 0
    search = None  # one search reused across worlds, as the navigator keeps one
    while done < args.worlds:
        family = families[done % len(families)]
        scn = worlds.generate(family, seed)
        seed += 1
        grid = cn.OccupancyGrid.from_world(scn.world, scn.bounds, args.resolution)
        chair = scn.footprint
        inflated = grid.inflated(0.5 * chair.width if chair.width > 0 else chair.radius)
        goal = local_goal(grid, inflated, scn.start, scn.goal, args.ahead)
        if goal is None:
            continue
        if search is None or search.footprint.length != chair.length:
            search = cn.FootprintSearch(chair, params)
        search.set_grid(collision_raster(scn.world, grid, args.subdivision))
        runs = [search.plan(scn.start, goal) for _ in range(args.repeats)]
        r0 = runs[0]
        times = [r.compute_time for r in runs[1:]] or [r0.compute_time]
        first.append(r0.compute_time)
        repeat.append(statistics.median(times))
        expanded.append(r0.expanded)
        reasons[r0.reason or "found"] += 1
        done += 1
        print(
            f"{family + ' ' + str(seed - 1):<14} {grid.rows * grid.cols:>9} "
            f"{r0.found!s:>6} {1e3 * r0.compute_time:>9.2f} "
            f"{1e3 * statistics.median(times):>10.2f} {r0.expanded:>9}  {r0.reason}"
        )

    print()
    print(
        f"first plan  [ms]: median {1e3 * statistics.median(first):.2f}, "
        f"p90 {1e3 * percentile(first, 90):.2f}"
    )
    print(
        f"repeat plan [ms]: median {1e3 * statistics.median(repeat):.2f}, "
        f"p90 {1e3 * percentile(repeat, 90):.2f}"
    )
    print(
        f"expansions: median {statistics.median(expanded):.0f}, p90 {percentile(expanded, 90):.0f}"
    )
    print("outcomes: " + ", ".join(f"{k}: {v}" for k, v in sorted(reasons.items())))
    target = 1e3 * statistics.median(repeat) <= 20.0
    print(
        f"target median plan time <= 20 ms (repeat plans): {'met' if target else 'NOT met'}; "
        f"first plans: {'met' if 1e3 * statistics.median(first) <= 20.0 else 'NOT met'}"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
