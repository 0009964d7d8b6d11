"""The bench harness's costs against issue #14's targets, measured side by side in one run.

- overhead of ``chairnav bench`` (1 worker: keys, pickling, Parquet parts) over a bare loop of
  cn.simulate on the same runs (target <= 5 %);
- throughput from 1 to 2 pool workers (target >= 1.8x);
- dask LocalCluster (2 workers) against the pool (2 workers) (target: within 10 %), with and
  without the cluster's start-up;
- with ``--big``: 1000 runs interrupted half-way (SIGINT), resumed, then reported, against the
  same 1000 runs in one go (target: pool time + 5 %).

Run: ``.venv/bin/python benchmarks/bench_harness.py [--seeds 20] [--repeat 3] [--big]``.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import chairnav as cn
from chairnav import bench

WORLDS = ["paper-fig1", "paper-case1", "paper-case2"]
PLANNERS = ["potential-field", "pure-pursuit"]
ENTRY = "import sys; from chairnav.bench import main; sys.exit(main(sys.argv[1:]))"


def bare(seeds) -> float:
    """The same runs in a plain loop, scenarios loaded once (what a user's script would do)."""
    t0 = time.perf_counter()
    scns = {w: cn.load_scenario(w) for w in WORLDS}
    for w in WORLDS:
        for p in PLANNERS:
            for s in seeds:
                cn.simulate(scns[w], planner=p, seed=s)
    return time.perf_counter() - t0


_RUNS = iter(range(10**6))


def harness(seeds, tmp: Path, name: str, **kw) -> float:
    sweep = bench.define_sweep(WORLDS, PLANNERS, list(seeds))
    t0 = time.perf_counter()
    stats = bench.run_sweep(sweep, tmp / f"{name}-{next(_RUNS)}", progress=False, **kw)
    elapsed = time.perf_counter() - t0
    assert stats["ran"] == stats["total"], stats
    return elapsed


def rows_of(tmp: Path, name: str):
    """The rows of the first sweep called `name`, keyed by run, without the timing columns."""
    out = next(p for p in sorted(tmp.iterdir()) if p.name.startswith(f"{name}-"))
    return {r["key"]: {k: v for k, v in r.items() if k not in bench.TIMING_COLUMNS}
            for r in bench.load_results(out)}


def big(tmp: Path, env) -> None:
    args = ["bench", *WORLDS, "--planners", ",".join(PLANNERS), "--seeds", "0-166",
            "--workers", "2", "--no-progress"]
    n = len(WORLDS) * len(PLANNERS) * 167
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-c", ENTRY, *args, "--out", str(tmp / "big-ref")],
                   env=env, check=True, capture_output=True)
    full = time.perf_counter() - t0
    t0 = time.perf_counter()
    p = subprocess.Popen([sys.executable, "-c", ENTRY, *args, "--out", str(tmp / "big")], env=env,
                         stderr=subprocess.DEVNULL)
    time.sleep(full / 2)
    p.send_signal(signal.SIGINT)
    p.wait()
    subprocess.run([sys.executable, "-c", ENTRY, *args, "--out", str(tmp / "big"), "--report"],
                   env=env, check=True, capture_output=True)
    resumed = time.perf_counter() - t0
    rows = bench.load_results(tmp / "big")
    assert len(rows) == n and len({r["key"] for r in rows}) == n
    print(f"{n} runs, 2 workers: in one go {full:.2f} s; SIGINT half-way + resume + report "
          f"{resumed:.2f} s = {100 * (resumed / full - 1):+.1f} % (target <= +5 %)")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=20, help="seeds per world and planner")
    ap.add_argument("--repeat", type=int, default=1,
                    help="measure each engine this many times, interleaved, and keep the best "
                    "(a machine shared with other jobs)")
    ap.add_argument("--big", action="store_true", help="also the 1000-run resume + report check")
    a = ap.parse_args()
    seeds = range(a.seeds)
    n = len(WORLDS) * len(PLANNERS) * a.seeds
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(Path(bench.__file__).resolve().parents[1]),
                                         env.get("PYTHONPATH", "")])
    try:
        import distributed
    except ModuleNotFoundError:
        distributed = None
    print(f"{n} runs: {', '.join(WORLDS)} x {', '.join(PLANNERS)} x {a.seeds} seeds, "
          f"{os.cpu_count()} cores, load {os.getloadavg()[0]:.1f}"
          + (f", best of {a.repeat}" if a.repeat > 1 else ""))
    with tempfile.TemporaryDirectory() as d, contextlib.ExitStack() as stack:
        tmp = Path(d)
        bare(range(2))  # warm caches and imports
        if distributed is not None:
            # The cluster of a sweep on a running cluster, up before the timings start.
            cluster = stack.enter_context(bench.local_cluster(2))
            with distributed.Client(cluster) as c:
                c.run(lambda: __import__("chairnav.bench"))  # warm the workers' imports
        t: dict = {}
        for _ in range(a.repeat):
            for name, f in [
                ("bare", lambda: bare(seeds)),
                ("pool1", lambda: harness(seeds, tmp, "pool1", workers=1)),
                ("pool2", lambda: harness(seeds, tmp, "pool2", workers=2)),
                ("dask", lambda: harness(seeds, tmp, "dask", dask="local", workers=2)),
                ("steady", lambda: harness(seeds, tmp, "steady", dask=cluster.scheduler_address)),
            ]:
                if name in ("dask", "steady") and distributed is None:
                    continue
                t[name] = min(t.get(name, float("inf")), f())
        t_bare, t_1, t_2 = t["bare"], t["pool1"], t["pool2"]
        print(f"bare cn.simulate loop:   {t_bare:.2f} s ({1000 * t_bare / n:.1f} ms/run)")
        print(f"bench, 1 pool worker:    {t_1:.2f} s: overhead {100 * (t_1 / t_bare - 1):+.1f} % "
              "(target <= 5 %)")
        print(f"bench, 2 pool workers:   {t_2:.2f} s: {t_1 / t_2:.2f}x from 1 worker "
              "(target >= 1.8x)")
        if distributed is None:
            print("dask: not installed (pip install 'dask[distributed]'), skipped")
        else:
            t_d, t_ds = t["dask"], t["steady"]
            same = rows_of(tmp, "pool2") == rows_of(tmp, "dask") == rows_of(tmp, "steady")
            print(f"dask LocalCluster, 2:    {t_d:.2f} s with start-up "
                  f"({100 * (t_d / t_2 - 1):+.1f} % vs pool), {t_ds:.2f} s on a running cluster "
                  f"({100 * (t_ds / t_2 - 1):+.1f} %; "
                  f"target within 10 %); rows {'identical' if same else 'DIFFER'} to the pool's")
        if a.big:
            big(tmp, env)


if __name__ == "__main__":
    main()
