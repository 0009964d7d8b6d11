"""Issue #13's target on the shipped real maps: on each map, N seeded pairs of places reachable
for the footprint, each with two unknown obstacles dropped on the way, driven by PSO.

For each map scenario (``tb3-sandbox``, ``depot``, ``small-house``): the map's known obstacles
only (the scenario's own unknown obstacles are left out), then per pair, from one seeded
``numpy.random.default_rng``:

1. a start pose and a goal point, drawn uniformly over the scenario's bounds, where the footprint
   keeps ``--clearance`` from the map (the goal: at some heading of 16), at least ``MIN_APART``
   apart in a straight line;
2. kept only when the solvability oracle (:func:`chairnav.worlds.check_solvable`) proves the pair
   solvable for the footprint (a rotate-and-drive certificate on the true world);
3. two unknown boxes (sides 0.3-0.5 m, any angle, ``known: false``) centred on that certificate's
   path, at least :func:`keep_off` [m] of path from the start and from the goal, clear of the
   footprint at both and :func:`box_spacing` apart, each kept only when the pair stays solvable
   with it (else another spot; a pair whose boxes find no spot is drawn again);
4. one run of ``cn.simulate(scn, planner="pso", seed=...)`` with the library's defaults (and the
   scenario's own robot, sensor and navigator settings).

Prints one line per pair (status, reason, path length, simulated and wall time) and per map the
counts of reached / collision / stuck / no_path / timeout, then the total. Nothing here is tuned
to a planner: the draws depend only on the map, the footprint and the seed.

Run: ``.venv/bin/python benchmarks/bench_map_pairs.py [--pairs 10] [--maps depot,small-house]
[--max-time 300] [--workers 2]``.
"""

from __future__ import annotations

import argparse
import copy
import dataclasses
import hashlib
import math
import os
import sys
import time
from collections import Counter
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

import chairnav as cn
from chairnav import worlds

MAPS = ("tb3-sandbox", "depot", "small-house")
STATUSES = ("reached", "collision", "stuck", "no_path", "timeout")
BOX_SIDES = (0.3, 0.5)  #: side lengths of the dropped boxes [m]
#: Shortest straight distance between start and goal [m], per map (the sandbox is 5 m across).
MIN_APART = {"tb3-sandbox": 2.5}
MIN_APART_DEFAULT = 4.0
DRAWS = 3000  #: (start, goal) draws per pair before giving up (a draw that fails is cheap)
BOX_TRIES = 30  #: spots tried per box


@dataclasses.dataclass
class Pair:
    """One drawn pair and the scenario built from it."""

    map: str
    index: int
    seed: int  #: the rng's seed; also the run's seed
    scenario: Any  #: cn Scenario: the map's known obstacles, the two boxes, start and goal
    boxes: List[Dict[str, Any]]  #: {"center": (x, y), "size": (lx, ly), "angle": a}
    oracle_length: float  #: length of the oracle's certificate without the boxes [m]
    draws: int  #: (start, goal) draws it took
    reason: str  #: the oracle's reason with the boxes


def keep_off(fp: Any) -> float:
    """Path length [m] kept free of boxes after the start and before the goal: room to see a box
    and turn away from it (0.5 m + 1.5 footprint reaches: 1.9 m for the chair, 0.9 m for the
    small robot)."""
    return 0.5 + 1.5 * fp.bounding_radius


def box_spacing(fp: Any) -> float:
    """Least distance [m] between the two boxes' centres (two obstacles, not one wall)."""
    return max(0.6, 2 * fp.bounding_radius)


def pair_seed(map_name: str, index: int) -> int:
    """A stable 63-bit seed per (map, pair index): the same pairs on every machine and run."""
    h = hashlib.sha256(f"bench_map_pairs/{map_name}/{index}".encode()).digest()
    return int.from_bytes(h[:8], "little") >> 1


def _base(map_name: str) -> Any:
    """The map scenario with its known obstacles only."""
    scn = cn.load_scenario(map_name)
    return dataclasses.replace(scn, world=scn.world.filtered(known_only=True))


def _fits(world, fp, x, y, theta, clearance) -> bool:
    return world.clearance(fp, cn.Pose2(float(x), float(y), float(theta))) >= clearance


def _inside(bounds, x, y, margin) -> bool:
    (x0, x1), (y0, y1) = bounds
    return x0 + margin <= x <= x1 - margin and y0 + margin <= y <= y1 - margin


def _polyline_length(path) -> float:
    p = np.asarray(path, dtype=float)
    return float(np.hypot(*np.diff(p, axis=0).T).sum()) if len(p) > 1 else 0.0


def _point_at(path, s) -> Tuple[float, float]:
    """The point at arc length s [m] along a polyline."""
    p = np.asarray(path, dtype=float)
    seg = np.hypot(*np.diff(p, axis=0).T)
    for a, b, d in zip(p[:-1], p[1:], seg):
        if s <= d and d > 0:
            return tuple(a + (b - a) * (s / d))
        s -= d
    return tuple(p[-1])


def _with(base, start, goal, name, world=None):
    return dataclasses.replace(base, world=world if world is not None else base.world,
                               start=start, goal=(float(goal[0]), float(goal[1])), goal_name=None,
                               name=name, places={})


def draw_pair(map_name: str, index: int, clearance: float = 0.15, base: Any = None) -> Pair:
    """Draw pair `index` of a map (deterministic in (map, index)).

    Parameters
    ----------
    map_name
        A shipped map scenario (``tb3-sandbox``, ``depot``, ``small-house``).
    index
        The pair's index: pairs 0..N-1 of a map are the first N of one fixed sequence.
    clearance
        Least distance [m] from the footprint to the map at the start and goal.
    base
        The map scenario with its known obstacles only (loaded when None).

    Raises
    ------
    RuntimeError
        When no solvable pair or no box spot is found in the allotted draws.
    """
    base = base if base is not None else _base(map_name)
    seed = pair_seed(map_name, index)
    rng = np.random.default_rng(seed)
    fp = base.footprint
    (x0, x1), (y0, y1) = base.bounds
    margin = fp.bounding_radius
    apart = MIN_APART.get(map_name, MIN_APART_DEFAULT)
    name = f"{map_name}/pair{index}"
    headings = np.linspace(-math.pi, math.pi, 16, endpoint=False)
    for draw in range(1, DRAWS + 1):
        sx, sy = rng.uniform(x0, x1), rng.uniform(y0, y1)
        st = rng.uniform(-math.pi, math.pi)
        gx, gy = rng.uniform(x0, x1), rng.uniform(y0, y1)
        if math.hypot(gx - sx, gy - sy) < apart:
            continue
        if not (_inside(base.bounds, sx, sy, margin) and _inside(base.bounds, gx, gy, margin)):
            continue
        if not _fits(base.world, fp, sx, sy, st, clearance):
            continue
        if not any(_fits(base.world, fp, gx, gy, th, clearance) for th in headings):
            continue
        start = cn.Pose2(float(sx), float(sy), float(st))
        free = worlds.check_solvable(_with(base, start, (gx, gy), name))
        if not free.sufficient:
            continue
        pair = _drop_boxes(base, map_name, index, seed, rng, start, (gx, gy), free, draw, name)
        if pair is not None:
            return pair
    raise RuntimeError(f"{name}: no solvable pair with its two boxes in {DRAWS} draws")


def _drop_boxes(base, map_name, index, seed, rng, start, goal, free, draws, name) -> Optional[Pair]:
    """The pair with its two boxes, or None when a box finds no spot that keeps it solvable (a
    path through gaps that one box closes and no detour the oracle proves)."""
    fp = base.footprint
    length = _polyline_length(free.path)
    world = copy.copy(base.world)  # the boxes go into copies
    boxes: List[Dict[str, Any]] = []
    reason = free.reason
    lo, hi = keep_off(fp), length - keep_off(fp)
    spacing = box_spacing(fp)
    goal_pose = [cn.Pose2(goal[0], goal[1], th) for th in np.linspace(-math.pi, math.pi, 16,
                                                                       endpoint=False)]
    for k in range(2):
        # The first box in the first half of the free stretch, the second in the second half.
        a, b = (lo, (lo + hi) / 2) if k == 0 else ((lo + hi) / 2, hi)
        for _ in range(BOX_TRIES):
            if b <= a:
                break
            cx, cy = (float(v) for v in _point_at(free.path, rng.uniform(a, b)))
            size = (float(rng.uniform(*BOX_SIDES)), float(rng.uniform(*BOX_SIDES)))
            angle = float(rng.uniform(0, math.pi))
            trial = copy.copy(world)
            trial.add_box(center=(cx, cy), size=size, angle=angle, known=False)
            # Clear of the footprint at the start, and at every heading it can stop at the goal.
            if trial.clearance(fp, start) < 0.05:
                continue
            if not any(trial.clearance(fp, p) >= 0.05 for p in goal_pose):
                continue
            if any(math.hypot(cx - q["center"][0], cy - q["center"][1]) < spacing for q in boxes):
                continue
            check = worlds.check_solvable(_with(base, start, goal, name, world=trial))
            if not check.sufficient:
                continue
            world, reason = trial, check.reason
            boxes.append({"center": (round(cx, 3), round(cy, 3)),
                          "size": (round(size[0], 3), round(size[1], 3)), "angle": round(angle, 3)})
            break
        if len(boxes) <= k:
            return None  # no spot in BOX_TRIES tries, or a path too short for two boxes
    scn = _with(base, start, goal, name, world=world)
    return Pair(map_name, index, seed, scn, boxes, length, draws, reason)


def run_pair(job: Tuple[str, int, Optional[float], float]) -> Dict[str, Any]:
    """Draw one pair and drive it with PSO: a plain-data row (what a worker process returns)."""
    map_name, index, max_time, clearance = job
    t0 = time.perf_counter()
    try:
        pair = draw_pair(map_name, index, clearance=clearance)
    except RuntimeError as e:
        return {"map": map_name, "index": index, "status": "no pair", "reason": str(e),
                "draw_time": time.perf_counter() - t0}
    t_draw = time.perf_counter() - t0
    kw = {} if max_time is None else {"max_time": max_time}
    run = cn.simulate(pair.scenario, planner="pso", seed=pair.seed, **kw)
    s, g = pair.scenario.start, pair.scenario.goal
    return {
        "map": map_name, "index": index, "seed": pair.seed,
        "start": (s.x, s.y, s.theta), "goal": g, "boxes": pair.boxes,
        "straight": math.hypot(g[0] - s.x, g[1] - s.y), "oracle_length": pair.oracle_length,
        "status": run.status, "reason": run.reason, "path_length": run.metrics["path_length"],
        "duration": run.metrics["duration"], "min_clearance": run.metrics["min_clearance"],
        "replans": int(run.metrics["replans"]), "wall_time": run.wall_time, "draw_time": t_draw,
        "draws": pair.draws,
    }


def _map_rows(jobs: Sequence[Tuple[str, int, Optional[float], float]], workers: int):
    if workers <= 1:
        for j in jobs:
            yield run_pair(j)
        return
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    ctx = multiprocessing.get_context("fork" if "fork" in multiprocessing.get_all_start_methods()
                                      else "spawn")
    with ProcessPoolExecutor(max_workers=workers, mp_context=ctx) as pool:
        yield from pool.map(run_pair, jobs)


def _fmt_row(r: Dict[str, Any]) -> str:
    if r["status"] == "no pair":
        return f"  {r['index']:>2}  no pair: {r['reason']}"
    s, g = r["start"], r["goal"]
    boxes = " ".join(f"({b['center'][0]:.1f},{b['center'][1]:.1f})" for b in r["boxes"])
    why = f"  {r['reason']}" if r["reason"] else ""
    return (f"  {r['index']:>2}  ({s[0]:6.2f},{s[1]:6.2f},{s[2]:+.2f}) -> ({g[0]:6.2f},{g[1]:6.2f})"
            f"  {r['straight']:5.1f} {r['oracle_length']:5.1f}  boxes {boxes:<24}"
            f" {r['status']:<9} {r['path_length']:6.1f} {r['duration']:6.1f} {r['wall_time']:6.1f}"
            f"{why}")


def _summary(rows: List[Dict[str, Any]]) -> str:
    c = Counter(r["status"] for r in rows)
    parts = [f"{c.get(s, 0)} {s}" for s in STATUSES]
    if c.get("no pair"):
        parts.append(f"{c['no pair']} without a pair")
    reached = [r["path_length"] for r in rows if r["status"] == "reached"]
    ratio = [r["path_length"] / r["oracle_length"] for r in rows if r["status"] == "reached"]
    extra = ""
    if reached:
        extra = (f"; reached path {np.mean(reached):.1f} m mean ({min(reached):.1f}-"
                 f"{max(reached):.1f}), {np.mean(ratio):.2f}x the oracle's")
    return f"{c.get('reached', 0)}/{len(rows)} reached: " + ", ".join(parts) + extra


def main(argv: Optional[List[str]] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--pairs", type=int, default=10, help="pairs per map (default 10)")
    ap.add_argument("--maps", default=",".join(MAPS),
                    help=f"comma-separated map scenarios (default {','.join(MAPS)})")
    ap.add_argument("--max-time", type=float, default=None,
                    help="simulated time limit per run [s] (default: the library's)")
    ap.add_argument("--clearance", type=float, default=0.15,
                    help="least footprint clearance at start and goal [m] (default 0.15)")
    ap.add_argument("--workers", type=int, default=min(2, os.cpu_count() or 1),
                    help="processes (default 2)")
    a = ap.parse_args(argv)
    maps = [m.strip() for m in a.maps.split(",") if m.strip()]
    for m in maps:
        if m not in cn.list_scenarios():
            ap.error(f"--maps: unknown scenario {m!r} (shipped: {', '.join(cn.list_scenarios())})")
    if a.pairs < 1:
        ap.error("--pairs must be at least 1")
    print(f"{a.pairs} pairs per map on {', '.join(maps)}; PSO with library defaults, "
          f"max_time {a.max_time if a.max_time is not None else 'default'}; "
          f"{a.workers} workers, {os.cpu_count()} cores, load {os.getloadavg()[0]:.1f}", flush=True)
    jobs = [(m, i, a.max_time, a.clearance) for m in maps for i in range(a.pairs)]
    rows: List[Dict[str, Any]] = []
    t0 = time.perf_counter()
    current = None
    for r in _map_rows(jobs, a.workers):
        if r["map"] != current:
            if current is not None:
                print(f"  {current}: {_summary([x for x in rows if x['map'] == current])}")
            current = r["map"]
            fp = cn.load_scenario(current).footprint
            print(f"\n{current} (footprint {fp}):\n"
                  "   #  start (x, y, theta)     -> goal           line  oracle  boxes"
                  "                    status     path  sim[s] wall[s]", flush=True)
        rows.append(r)
        print(_fmt_row(r), flush=True)
    if current is not None:
        print(f"  {current}: {_summary([x for x in rows if x['map'] == current])}")
    print(f"\ntotal: {_summary(rows)}; {time.perf_counter() - t0:.0f} s wall")
    return 0


if __name__ == "__main__":
    sys.exit(main())
