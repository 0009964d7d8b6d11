"""Evaluation at scale: ``chairnav bench`` sweeps and ``chairnav report`` (issue #14).

A sweep is every combination world x seed x planner x parameter setting; each combination is one
run of :func:`chairnav.simulate` and one result row, keyed by run. Runs execute in a local process
pool (default) or on a Dask cluster (``--dask local`` or ``--dask tcp://host:port``); workers get
plain data (scenario file paths or generated-suite names, planner name, seed, params dict) because
scenarios and runs do not pickle, and send back plain dict rows.

Results go to ``DIR/results/`` as small Parquet part files, one per finished batch, each written
under a temporary name and renamed into place, so a sweep killed at any moment leaves only whole
files; re-running the same command skips the keys already stored. ``DIR/manifest.json`` holds the
sweep's definition: a directory that holds another sweep is refused.

Examples::

    chairnav bench paper-case1 paper-case2 --planners pso,dwa --seeds 0-9 --out out/sweep
    chairnav bench doors-200 --planners pso --seeds 0-4 --param pso.alpha3=0.05,0.1,0.3 \\
        --dask local --out out/alpha3 --report
    chairnav report out/alpha3
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import hashlib
import importlib
import itertools
import json
import math
import os
import signal
import sys
import time
from pathlib import Path
from typing import Any, Dict, Iterator, List, Mapping, Optional, Sequence, Tuple

from .bench_store import (  # the store, shared with bench_report (re-exported here)
    FORMAT,
    TIMING_COLUMNS,
    BenchError,
    _clean_temporaries,
    _results_dir,
    _write_atomic,
    load_results,
    read_manifest,
    stored_keys,
    write_part,
)

__all__ = [
    "TIMING_COLUMNS",
    "BenchError",
    "WorldSpec",
    "Sweep",
    "add_bench_parsers",
    "define_sweep",
    "expand_runs",
    "load_results",
    "local_cluster",
    "main",
    "main_bench",
    "main_report",
    "parse_param",
    "parse_seeds",
    "resolve_suite",
    "run_sweep",
]

#: Parameter groups a --param may name besides a planner.
_GROUPS = ("navigator", "sensor")


# --------------------------------------------------------------------------------------------
# Names the core knows


def _planner_names() -> List[str]:
    """The local planners' names: the core's registry when it has one, else simulate's table."""
    from . import _core

    registry = getattr(_core, "planner_names", None)
    if registry is not None:
        return list(registry())
    return list(_simulate_module().PLANNERS)


def _simulate_module() -> Any:
    # The package's ``simulate`` attribute is the function (``from .simulate import simulate``
    # in __init__ shadows the submodule), so take the module from the import system.
    return importlib.import_module("chairnav.simulate")


def _fields(obj: Any) -> Dict[str, Any]:
    """Data fields of a bound params object (methods such as validate are attributes too)."""
    return {
        n: getattr(obj, n)
        for n in dir(obj)
        if not n.startswith("_") and not callable(getattr(obj, n))
    }


def _default_params(group: str) -> Optional[Any]:
    """A default params object for a planner name, ``navigator`` or ``sensor`` (None: no class)."""
    from . import _core

    simulate = _simulate_module()
    if group == "navigator":
        return _core.NavigatorParams()
    if group == "sensor":
        return _core.SensorParams()
    return simulate.planner_params(group)


# --------------------------------------------------------------------------------------------
# Suites: which worlds a sweep runs on


@dataclasses.dataclass(frozen=True)
class WorldSpec:
    """One world of a sweep, as plain data a worker can rebuild the scenario from.

    Attributes
    ----------
    world_id
        Unique name of the world in the sweep (a row key).
    family
        The group it is reported in (a generated suite's family, a directory's name, or the
        scenario's own name).
    kind
        ``"file"`` (a scenario YAML file) or ``"suite"`` (a ``chairnav.worlds`` generated suite).
    source
        The file path, or the suite's name.
    digest
        sha256 of the file's bytes (``""`` for generated worlds): a changed file is another sweep.
    """

    world_id: str
    family: str
    kind: str
    source: str
    digest: str = ""

    def as_dict(self) -> Dict[str, str]:
        return dataclasses.asdict(self)


def _file_world(path: Path, world_id: str, family: str) -> WorldSpec:
    return WorldSpec(
        world_id=world_id,
        family=family,
        kind="file",
        source=str(path.resolve()),
        digest=hashlib.sha256(path.read_bytes()).hexdigest(),
    )


def _worlds_module() -> Optional[Any]:
    try:
        return importlib.import_module("chairnav.worlds")
    except ModuleNotFoundError as e:
        if e.name not in ("chairnav.worlds",):
            raise  # chairnav.worlds exists but needs something missing: let that show
        return None


def resolve_suite(spec: str) -> List[WorldSpec]:
    """The worlds of one SUITE argument.

    Parameters
    ----------
    spec
        A shipped scenario's name (``paper-fig1``), a directory of ``*.yaml`` scenario files, one
        YAML file, or the name of a generated suite of ``chairnav.worlds`` (``doors-200``).

    Returns
    -------
    list of WorldSpec
        In a stable order (sorted file names; the suite's own order).

    Raises
    ------
    BenchError
        When the suite is none of these.
    """
    from .scenario import list_scenarios, scenario_path

    p = Path(spec)
    if p.is_dir():
        files = sorted(list(p.glob("*.yaml")) + list(p.glob("*.yml")))
        if not files:
            raise BenchError(f"suite {spec!r}: the directory holds no *.yaml scenario files")
        family = p.resolve().name
        return [_file_world(f, f"{family}/{f.stem}", family) for f in files]
    if p.is_file():
        return [_file_world(p, p.stem, p.stem)]
    if spec in list_scenarios():
        return [_file_world(scenario_path(spec), spec, spec)]
    worlds = _worlds_module()
    names: List[str] = []
    if worlds is not None:
        names = list(getattr(worlds, "suite_names", lambda: [])())
        if spec in names:
            return [
                WorldSpec(world_id=f"{spec}/{wid}", family=str(family), kind="suite", source=spec)
                for wid, family, _ in worlds.suite(spec)
            ]
    known = ", ".join(list_scenarios() + names)
    generated = "" if worlds is not None else "; chairnav.worlds (generated suites) is not installed"
    raise BenchError(
        f"unknown suite {spec!r}: not a directory, a YAML file, a shipped scenario or a generated "
        f"suite (known: {known}){generated}"
    )


# Per worker process: scenarios already built, by (kind, source, world_id).
_SCENARIO_CACHE: Dict[Tuple[str, str, str], Any] = {}


def _scenario(kind: str, source: str, world_id: str) -> Any:
    """The scenario of a world, built once per worker process (loading costs more than a
    potential-field run)."""
    key = (kind, source, world_id)
    scn = _SCENARIO_CACHE.get(key)
    if scn is None:
        if kind == "file":
            from .scenario import load_scenario

            _SCENARIO_CACHE[key] = scn = load_scenario(source)
        else:
            worlds = _worlds_module()
            if worlds is None:
                raise RuntimeError(f"generated suite {source!r} needs chairnav.worlds")
            prefix = f"{source}/"
            for wid, _family, s in worlds.suite(source):
                _SCENARIO_CACHE[(kind, source, prefix + str(wid))] = s
            if key not in _SCENARIO_CACHE:
                raise RuntimeError(f"suite {source!r} has no world {world_id!r}")
            scn = _SCENARIO_CACHE[key]
    return scn


# --------------------------------------------------------------------------------------------
# Seeds, parameters, the grid


def parse_seeds(text: str) -> List[int]:
    """``"0-9"``, ``"0,3,7"`` or ``"0-4,10-12"`` -> sorted distinct seeds.

    Raises
    ------
    BenchError
        On anything else, or a negative seed.
    """
    seeds: List[int] = []
    for part in text.split(","):
        part = part.strip()
        try:
            if "-" in part[1:]:
                lo_s, hi_s = part.split("-", 1) if not part.startswith("-") else ("", part)
                lo, hi = int(lo_s), int(hi_s)
                if hi < lo:
                    raise ValueError
                seeds.extend(range(lo, hi + 1))
            else:
                seeds.append(int(part))
        except ValueError:
            raise BenchError(
                f"--seeds {text!r}: expected integers and ranges such as 0-9 or 0,3,7"
            ) from None
    if any(s < 0 or s >= 2**64 for s in seeds):
        raise BenchError(f"--seeds {text!r}: seeds are integers in [0, 2**64)")
    return sorted(set(seeds))


def _parse_value(text: str, current: Any, what: str) -> Any:
    """A --param value in the type of the field's default (JSON-plain: bool, int, float, str)."""
    text = text.strip()
    if isinstance(current, bool):
        low = text.lower()
        if low in ("true", "yes", "on", "1"):
            return True
        if low in ("false", "no", "off", "0"):
            return False
        raise BenchError(f"{what}: expected true or false, got {text!r}")
    if isinstance(current, int):
        try:
            return int(text)
        except ValueError:
            pass
        try:
            f = float(text)
        except ValueError:
            f = math.nan
        if f.is_integer():
            return int(f)
        raise BenchError(f"{what}: expected an integer, got {text!r}")
    if isinstance(current, float):
        try:
            value = float(text)
        except ValueError:
            raise BenchError(f"{what}: expected a number, got {text!r}") from None
        if not math.isfinite(value) and text.lower() not in ("inf", "+inf", "infinity"):
            raise BenchError(f"{what}: expected a finite number, got {text!r}")
        return value
    if isinstance(current, str) or hasattr(type(current), "__members__"):
        return text  # strings and enums (simulate turns enum names into members)
    raise BenchError(
        f"{what}: a field of type {type(current).__name__} cannot be swept from the command line"
    )


def _check_value(group: str, field: str, value: Any) -> None:
    """Build the params object with this one value so that a bad one fails now, not in every run."""
    simulate = _simulate_module()
    what = f"{group}.{field}"
    try:
        if group in _GROUPS:
            obj = _default_params(group)
            fill = getattr(simulate, "_fill", None)  # the checks simulate runs, when it has them
            if fill is not None:
                fill(obj, {field: value}, group)
            else:  # pragma: no cover - after the lead's restructuring
                setattr(obj, field, value)
                obj.validate()
        else:
            simulate.planner_params(group, {field: value})
    except (ValueError, TypeError) as e:
        msg = str(e).splitlines()[0] if str(e) else type(e).__name__
        raise BenchError(f"--param {what}={value!r}: {msg}") from None


def parse_param(text: str, planners: Sequence[str]) -> Tuple[str, str, List[Any]]:
    """One ``--param GROUP.FIELD=V1,V2,...`` -> (group, field, values).

    Parameters
    ----------
    text
        GROUP is a planner of the sweep (its planner_params), ``navigator`` or ``sensor``.
    planners
        The sweep's planners: a planner's parameter for a planner not swept is an error.

    Raises
    ------
    BenchError
        Unknown group or field, a value of the wrong type or out of range, duplicate values.
    """
    name, sep, values_text = text.partition("=")
    group, dot, field = name.strip().rpartition(".")
    if not sep or not dot or not group or not field or not values_text.strip():
        raise BenchError(f"--param {text!r}: expected GROUP.FIELD=V1,V2,... (e.g. pso.alpha3=0.05,0.1)")
    known = _planner_names()
    if group not in _GROUPS and group not in known:
        raise BenchError(
            f"--param {name}: unknown planner or group {group!r} "
            f"(planners: {', '.join(known)}; groups: {', '.join(_GROUPS)})"
        )
    if group not in _GROUPS and group not in planners:
        raise BenchError(
            f"--param {name}: planner {group!r} is not in --planners ({', '.join(planners)})"
        )
    default = _default_params(group)
    if default is None:
        raise BenchError(f"--param {name}: planner {group!r} has no parameters")
    fields = _fields(default)
    if field not in fields:
        raise BenchError(
            f"--param {name}: unknown parameter {field!r} of {group} (fields: {', '.join(sorted(fields))})"
        )
    if field in ("dt", "limits", "seed"):
        # dt and limits are the scenario's, the seed is the sweep's --seeds.
        raise BenchError(f"--param {name}: {field} is set by the scenario or --seeds, not swept")
    values = [_parse_value(v, fields[field], f"--param {name}") for v in values_text.split(",")]
    if len({json.dumps(v) for v in values}) != len(values):
        raise BenchError(f"--param {name}: a value is listed twice")
    for v in values:
        _check_value(group, field, v)
    return group, field, values


@dataclasses.dataclass
class Sweep:
    """The definition of a sweep: what the manifest stores and what keys derive from.

    Attributes
    ----------
    suites
        The SUITE arguments as given.
    worlds
        Every world, resolved.
    planners
        Local planner names.
    seeds
        Seeds, sorted.
    params
        ``"group.field" -> values`` grids; a planner group multiplies only that planner's runs,
        ``navigator``/``sensor`` multiply every planner's.
    max_time
        Simulated time limit per run [s] (None: the scenario's).
    """

    suites: List[str]
    worlds: List[WorldSpec]
    planners: List[str]
    seeds: List[int]
    params: Dict[str, List[Any]]
    max_time: Optional[float] = None

    def definition(self) -> Dict[str, Any]:
        """The JSON-plain definition (the manifest's ``sweep`` entry)."""
        return {
            "suites": list(self.suites),
            "worlds": [w.as_dict() for w in self.worlds],
            "planners": list(self.planners),
            "seeds": list(self.seeds),
            "params": {k: list(v) for k, v in self.params.items()},
            "max_time": self.max_time,
        }

    @property
    def sweep_id(self) -> str:
        """sha256 of the canonical definition: two commands with the same id are one sweep."""
        text = json.dumps(self.definition(), sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode()).hexdigest()[:16]

    def settings(self, planner: str) -> List[Dict[str, Any]]:
        """Every parameter setting of one planner: the cross product of its grids and the
        navigator/sensor grids (``{"group.field": value}``, sorted by name)."""
        names = sorted(n for n in self.params if n.rsplit(".", 1)[0] in (planner, *_GROUPS))
        return [dict(zip(names, combo)) for combo in itertools.product(*(self.params[n] for n in names))]


def define_sweep(
    suites: Sequence[str],
    planners: Sequence[str],
    seeds: Sequence[int],
    params: Sequence[str] = (),
    max_time: Optional[float] = None,
) -> Sweep:
    """Check and resolve a sweep's arguments.

    Parameters
    ----------
    suites
        SUITE arguments (see :func:`resolve_suite`).
    planners
        Local planner names.
    seeds
        Seeds (integers).
    params
        ``--param`` texts (see :func:`parse_param`); the same name twice is an error.
    max_time
        Simulated time limit per run [s], or None for the scenario's.

    Raises
    ------
    BenchError
        On any bad input, with a one-line message.
    """
    known = _planner_names()
    planners = [p.strip() for p in planners if p.strip()]
    if not planners:
        raise BenchError("--planners: name at least one planner")
    for p in planners:
        if p not in known:
            raise BenchError(f"--planners: unknown planner {p!r} (planners: {', '.join(known)})")
    if len(set(planners)) != len(planners):
        raise BenchError("--planners: a planner is listed twice")
    if not seeds:
        raise BenchError("--seeds: name at least one seed")
    if max_time is not None and not (max_time > 0 and math.isfinite(max_time)):
        raise BenchError(f"--max-time must be a positive number of seconds, got {max_time!r}")
    worlds: List[WorldSpec] = []
    seen: Dict[str, str] = {}
    for s in suites:
        for w in resolve_suite(s):
            if w.world_id in seen:
                raise BenchError(f"world {w.world_id!r} is in two suites ({seen[w.world_id]!r} and {s!r})")
            seen[w.world_id] = s
            worlds.append(w)
    if not worlds:
        raise BenchError("name at least one SUITE")
    grids: Dict[str, List[Any]] = {}
    for text in params:
        group, field, values = parse_param(text, planners)
        name = f"{group}.{field}"
        if name in grids:
            raise BenchError(f"--param {name} is given twice (list every value in one --param)")
        grids[name] = values
    return Sweep(
        suites=list(suites),
        worlds=worlds,
        planners=planners,
        seeds=sorted(set(int(s) for s in seeds)),
        params=grids,
        max_time=max_time,
    )


def _setting_text(setting: Mapping[str, Any]) -> str:
    """Canonical JSON of a setting: part of the run key, and the rows' ``params`` column."""
    return json.dumps(dict(sorted(setting.items())), sort_keys=True, separators=(",", ":"))


def run_key(world_id: str, planner: str, seed: int, setting: Mapping[str, Any]) -> str:
    """The key of one run: world, planner, seed and parameter setting, readable and unique."""
    return f"{world_id}|{planner}|{seed}|{_setting_text(setting)}"


def expand_runs(sweep: Sweep) -> List[Dict[str, Any]]:
    """Every run of a sweep as a plain-data task (what a worker receives), in a stable order:
    world, then planner, then setting, then seed."""
    tasks = []
    for w in sweep.worlds:
        for planner in sweep.planners:
            for setting in sweep.settings(planner):
                for seed in sweep.seeds:
                    tasks.append(
                        {
                            "key": run_key(w.world_id, planner, seed, setting),
                            "world": w.world_id,
                            "family": w.family,
                            "kind": w.kind,
                            "source": w.source,
                            "planner": planner,
                            "seed": seed,
                            "setting": dict(setting),
                            "max_time": sweep.max_time,
                        }
                    )
    return tasks


# --------------------------------------------------------------------------------------------
# Running: what a worker does


def _overrides(task: Mapping[str, Any]) -> Dict[str, Any]:
    """simulate() keyword overrides of a task's setting."""
    out: Dict[str, Any] = {}
    for name, value in task["setting"].items():
        group, field = name.rsplit(".", 1)
        if group in _GROUPS:
            out.setdefault(group, {})[field] = value
        else:
            out.setdefault("planner_params", {})[field] = value
    if task.get("max_time") is not None:
        out["max_time"] = float(task["max_time"])
    return out


def run_task(task: Mapping[str, Any], scenario: Any = None) -> Dict[str, Any]:
    """Run one task and return its result row; an exception becomes the row's ``error``.

    Parameters
    ----------
    task
        One entry of :func:`expand_runs`.
    scenario
        The task's world already loaded (what the Dask engine broadcasts), or None to load it
        here, once per process.

    Returns
    -------
    dict
        The keys, ``status`` (the run's, or ``"error"``), ``reason``, ``error`` (``""`` when the
        run did not raise), ``wall_time`` [s] and every metric as a float.
    """
    from .simulate import simulate

    row: Dict[str, Any] = {
        "key": task["key"],
        "world": task["world"],
        "family": task["family"],
        "planner": task["planner"],
        "seed": int(task["seed"]),
        "params": _setting_text(task["setting"]),
    }
    t0 = time.perf_counter()
    try:
        scn = scenario
        if scn is None:
            scn = _scenario(task["kind"], task["source"], task["world"])
        run = simulate(scn, planner=task["planner"], seed=int(task["seed"]), **_overrides(task))
    except Exception as e:  # noqa: BLE001  (a failing run is a result, it must not stop the sweep)
        msg = " ".join(str(e).split())  # one line: the store and the report are line oriented
        row.update(status="error", reason="", error=f"{type(e).__name__}: {msg}",
                   wall_time=time.perf_counter() - t0)
        return row
    row.update(
        status=str(run.status),
        reason=str(getattr(run, "reason", "") or ""),
        error="",
        wall_time=float(run.wall_time),
    )
    for name, value in run.metrics.items():
        if name in row:  # a metric named like a key column would overwrite it
            name = f"metric_{name}"
        row[name] = float(value)
    return row


def run_batch(
    tasks: Sequence[Mapping[str, Any]], scenarios: Optional[Mapping[str, Any]] = None
) -> List[Dict[str, Any]]:
    """Run several tasks in one worker call (fewer round trips for fast planners).

    Parameters
    ----------
    tasks
        Entries of :func:`expand_runs`.
    scenarios
        world id -> loaded scenario for some or all of the tasks' worlds (the others are loaded
        by the worker process, once).
    """
    scenarios = scenarios or {}
    return [run_task(t, scenarios.get(t["world"])) for t in tasks]


def _preload(tasks: Sequence[Mapping[str, Any]]) -> Dict[str, Any]:
    """Load every world of `tasks` once, in the parent: world id -> scenario.

    Forked pool workers inherit the cache (no worker parses a YAML file or generates a suite);
    the Dask engine broadcasts these scenarios to its workers once, so that they need neither
    the files nor chairnav.worlds' generator. A world that does not load is left out: its worker
    raises the same error and stores it in each of its rows.
    """
    out: Dict[str, Any] = {}
    tried = set()
    for t in tasks:
        if t["world"] in tried:
            continue
        tried.add(t["world"])
        try:
            out[t["world"]] = _scenario(t["kind"], t["source"], t["world"])
        except Exception:  # noqa: BLE001  (reported per run, by the worker)
            pass
    return out


def _ignore_sigint() -> None:
    # Pool workers leave Ctrl-C to the parent, which stores what is done and stops them cleanly.
    signal.signal(signal.SIGINT, signal.SIG_IGN)


# --------------------------------------------------------------------------------------------
# The store: DIR/manifest.json and DIR/results/part-*.parquet


def open_store(out: Path, sweep: Sweep) -> None:
    """Create ``out`` for `sweep`, or check that it already holds this same sweep.

    Raises
    ------
    BenchError
        When ``out`` holds another sweep, or results without a manifest.
    """
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise BenchError(f"--out {out}: exists and is not a directory")
    manifest = read_manifest(out)
    if manifest is not None:
        if manifest.get("format") != FORMAT or manifest.get("sweep_id") != sweep.sweep_id:
            raise BenchError(
                f"--out {out} holds another sweep (id {manifest.get('sweep_id')}, this one is "
                f"{sweep.sweep_id}): choose another directory"
            )
        return
    if _results_dir(out).exists():
        raise BenchError(f"--out {out} holds results without a manifest: choose another directory")
    out.mkdir(parents=True, exist_ok=True)
    doc = {"format": FORMAT, "sweep_id": sweep.sweep_id, "sweep": sweep.definition(),
           "created": time.strftime("%Y-%m-%dT%H:%M:%S%z")}
    _write_atomic(out / "manifest.json", (json.dumps(doc, indent=1) + "\n").encode())


@contextlib.contextmanager
def _lock(out: Path) -> Iterator[None]:
    """One sweep process per directory: two at once would run (and store) the same keys twice.
    flock is released by the kernel when the holder dies, even by SIGKILL."""
    import fcntl

    f = open(Path(out) / ".lock", "a+")
    try:
        try:
            fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise BenchError(f"--out {out} is in use by another chairnav bench") from None
        yield
    finally:
        f.close()


# --------------------------------------------------------------------------------------------
# Engines


class _Batcher:
    """Cuts the tasks into batches as workers ask for them. A batch aims at ~`target` seconds of
    work, from the runs measured so far: fast planners (potential field: 20 ms a run) then pay one
    round trip per many runs, slow ones (PSO: 1 s) stay one run a batch, so that Ctrl-C, which
    waits for the batches in flight, and a kill, which loses them, cost little. No batch takes
    more than a fair share of what is left, so that every worker keeps busy to the end."""

    def __init__(self, tasks: Sequence[Dict[str, Any]], workers: int, fixed: Optional[int],
                 target: float = 0.5):
        self.tasks = list(tasks)
        self.pos = 0
        self.workers = workers
        self.fixed = fixed
        self.target = target
        self.timed = 0
        self.seconds = 0.0

    def record(self, rows: Sequence[Mapping[str, Any]]) -> None:
        for r in rows:
            self.timed += 1
            self.seconds += float(r.get("wall_time") or 0.0)

    def next(self) -> Optional[List[Dict[str, Any]]]:
        left = len(self.tasks) - self.pos
        if left <= 0:
            return None
        if self.fixed is not None:
            size = self.fixed
        elif self.timed == 0:
            size = 1
        else:
            mean = max(self.seconds / self.timed, 1e-4)
            size = int(min(64, max(1, self.target / mean, 1)))
            size = max(1, min(size, left // (2 * self.workers)))
        batch = self.tasks[self.pos : self.pos + size]
        self.pos += len(batch)
        return batch


class _Progress:
    """tqdm on a terminal, nothing when stderr is not a TTY or CI is set."""

    def __init__(self, total: int, done: int, enabled: Optional[bool]):
        if enabled is None:
            enabled = sys.stderr.isatty() and not os.environ.get("CI")
        self.bar = None
        if enabled and total:
            try:
                from tqdm import tqdm
            except ModuleNotFoundError:
                return
            tqdm.monitor_interval = 0  # no monitor thread in a process that forks workers
            self.bar = tqdm(total=total, initial=done, unit="run", file=sys.stderr, smoothing=0.1)

    def update(self, n: int) -> None:
        if self.bar is not None:
            self.bar.update(n)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


#: Dask settings of the clusters and clients a sweep starts. What a local sweep does not use costs
#: CPU that its runs need on a small machine (an idle 2-worker LocalCluster took 11-12 % of a
#: core, 1.5 % with these): every server (the scheduler, each nanny and worker, the client)
#: checks its event loop's health every 20 ms and samples the system every 0.5 s for the
#: dashboard; the profiler samples each worker thread every 10 ms; work stealing rebalances
#: tasks that the sweep already feeds two per worker.
DASK_CONFIG = {
    "distributed.admin.tick.interval": "1s",
    "distributed.admin.system-monitor.interval": "5s",
    "distributed.worker.profile.enabled": False,
    "distributed.scheduler.work-stealing": False,
}


def _distributed() -> Any:
    try:
        import distributed
    except ModuleNotFoundError:
        raise BenchError(
            "--dask needs dask.distributed, an optional extra: pip install 'chairnav[dask]' "
            "(or pip install 'dask[distributed]')"
        ) from None
    return distributed


def local_cluster(workers: int) -> Any:
    """The dask LocalCluster of ``--dask local``, to run several sweeps on one cluster.

    Parameters
    ----------
    workers
        Worker processes, one thread each (a run holds the GIL between its C++ calls).

    Returns
    -------
    distributed.LocalCluster
        On 127.0.0.1, with :data:`DASK_CONFIG` and no memory limit (as the process pool: the
        nanny and worker memory monitors would poll every 0.1 s). Use it as a context manager
        and pass its ``scheduler_address`` as ``dask=``.
    """
    import dask

    distributed = _distributed()
    with dask.config.set(DASK_CONFIG):  # the nannies hand this config to their workers
        return distributed.LocalCluster(
            n_workers=workers,
            threads_per_worker=1,
            processes=True,
            memory_limit=0,
            host="127.0.0.1",
            dashboard_address=":0",  # a free port: never "8787 is in use" warnings
            silence_logs=40,
        )


def _dask_client(address: str, workers: int, stack: contextlib.ExitStack) -> Any:
    import dask

    distributed = _distributed()
    if address == "local":
        cluster = stack.enter_context(local_cluster(workers))
        with dask.config.set(DASK_CONFIG):
            return stack.enter_context(distributed.Client(cluster))
    if not address.startswith(("tcp://", "tls://", "ws://", "wss://", "inproc://")):
        raise BenchError(f"--dask {address!r}: expected 'local' or a scheduler address such as tcp://host:8786")
    try:
        # 5 s to connect, so that an unreachable scheduler is reported well within 10 s.
        with dask.config.set(DASK_CONFIG):  # the client's own loop; a running cluster keeps its own
            return stack.enter_context(distributed.Client(address, timeout="5s"))
    except Exception as e:  # noqa: BLE001  (OSError, TimeoutError, or garbage from a non-dask port)
        detail = " ".join(str(e).split())[:120] or type(e).__name__
        raise BenchError(f"--dask {address}: cannot reach the scheduler ({detail})") from None


def _pool_context() -> Any:
    import multiprocessing

    # fork: a worker starts in milliseconds with chairnav imported, and the caller's __main__ is
    # not run again in it (spawn and forkserver re-run an unguarded script in every worker). The
    # parent has no native threads to lose at the fork: the store reads Parquet with
    # use_threads=False, the progress bar's monitor thread is off, workers fork before any write.
    if "fork" in multiprocessing.get_all_start_methods():
        return multiprocessing.get_context("fork")
    return multiprocessing.get_context("spawn")  # pragma: no cover - not Linux


def _iter_pool(batcher: _Batcher, workers: int) -> Iterator[List[Dict[str, Any]]]:
    from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait

    pool = ProcessPoolExecutor(max_workers=workers, mp_context=_pool_context(),
                               initializer=_ignore_sigint)
    pending: set = set()
    try:
        # Two batches per worker in flight: no worker waits for the parent, and Ctrl-C has few
        # submitted batches to cancel.
        for _ in range(2 * workers):
            b = batcher.next()
            if b is None:
                break
            pending.add(pool.submit(run_batch, b))
        while pending:
            done, pending = wait(pending, return_when=FIRST_COMPLETED)
            for fut in done:
                rows = fut.result()
                batcher.record(rows)
                nxt = batcher.next()
                if nxt is not None:
                    pending.add(pool.submit(run_batch, nxt))
                yield rows
    finally:
        for fut in pending:
            fut.cancel()
        pool.shutdown(wait=True, cancel_futures=True)


def _iter_dask(client: Any, batcher: _Batcher, workers: int,
               scenarios: Mapping[str, Any]) -> Iterator[List[Dict[str, Any]]]:
    from distributed import as_completed

    n = max(workers, len(client.scheduler_info().get("workers", {})) or workers)
    # Every loaded world once to every worker (a worker that joins later fetches it from a
    # peer): a batch names its worlds' futures and ships no scenario, and the workers need
    # neither the scenario files at the same paths nor chairnav.worlds' generator.
    shared = client.scatter(dict(scenarios), broadcast=True, hash=False) if scenarios else {}

    def submit(batch: List[Dict[str, Any]]) -> Any:
        worlds = {t["world"] for t in batch}
        return client.submit(run_batch, batch, {w: shared[w] for w in worlds if w in shared},
                             pure=False)

    futures = []
    for _ in range(2 * n):
        b = batcher.next()
        if b is None:
            break
        futures.append(submit(b))
    queue = as_completed(futures)
    try:
        for fut in queue:
            rows = fut.result()
            batcher.record(rows)
            nxt = batcher.next()
            if nxt is not None:
                f = submit(nxt)
                futures.append(f)
                queue.add(f)
            yield rows
    finally:
        client.cancel([f for f in futures if not f.done()])


def run_sweep(
    sweep: Sweep,
    out: Path,
    workers: Optional[int] = None,
    dask: Optional[str] = None,
    progress: Optional[bool] = None,
    batch_size: Optional[int] = None,
    log: Any = None,
) -> Dict[str, int]:
    """Run every run of `sweep` not yet stored in `out`, appending rows as batches finish.

    Parameters
    ----------
    sweep
        From :func:`define_sweep`.
    out
        The sweep directory (created; refused when it holds another sweep).
    workers
        Worker processes (default: the core count). With ``dask="local"``, the LocalCluster's.
    dask
        None (a local process pool), ``"local"`` (a dask LocalCluster on 127.0.0.1) or a
        scheduler address ``tcp://host:port``.
    progress
        Progress bar: None chooses (a TTY and no CI), True/False forces it.
    batch_size
        Runs per worker call (default: chosen from the sweep's size).
    log
        A stream for one-line messages (default stderr).

    Returns
    -------
    dict
        ``total``, ``skipped`` (already stored), ``ran`` and ``errors`` (runs that raised).
    """
    log = log or sys.stderr
    out = Path(out)
    workers = int(workers or os.cpu_count() or 1)
    if workers < 1:
        raise BenchError(f"--workers must be at least 1, got {workers}")
    open_store(out, sweep)
    with _lock(out):
        _clean_temporaries(out)
        tasks = expand_runs(sweep)
        done = stored_keys(out)
        todo = [t for t in tasks if t["key"] not in done]
        stats = {"total": len(tasks), "skipped": len(tasks) - len(todo), "ran": 0, "errors": 0}
        if not todo:
            return stats
        batcher = _Batcher(todo, workers, batch_size)
        bar = _Progress(len(tasks), stats["skipped"], progress)
        with contextlib.ExitStack() as stack:
            stack.callback(bar.close)
            if dask is None:
                _preload(todo)  # before the fork: the pool's workers inherit the cache
                it = _iter_pool(batcher, workers)
            else:
                client = _dask_client(dask, workers, stack)
                it = _iter_dask(client, batcher, workers, _preload(todo))
            stack.callback(it.close)
            for rows in it:
                write_part(out, rows)
                stats["ran"] += len(rows)
                stats["errors"] += sum(r["status"] == "error" for r in rows)
                bar.update(len(rows))
        return stats


# --------------------------------------------------------------------------------------------
# Command line


def add_bench_parsers(subparsers: Any) -> None:
    """Add the ``bench`` and ``report`` subcommands to an argparse subparsers object.

    Their ``func`` default is :func:`main_bench` / :func:`main_report`, so a caller may dispatch
    with ``args.func(args)``.
    """
    b = subparsers.add_parser(
        "bench",
        help="a sweep: worlds x seeds x planners x parameters, results in Parquet, resumable",
        description="Run every combination world x seed x planner x parameter setting; re-running "
        "the same command resumes where it stopped.",
    )
    b.add_argument("suites", nargs="+", metavar="SUITE",
                   help="a shipped scenario, a directory of *.yaml, a YAML file or a generated suite")
    b.add_argument("--planners", default="pso", help="comma-separated local planners (default pso)")
    b.add_argument("--seeds", default="0", help="seeds: 0-9, 0,3,7 or 0-4,10 (default 0)")
    b.add_argument("--param", action="append", default=[], metavar="GROUP.FIELD=V1,V2",
                   help="a parameter grid: pso.alpha3=0.05,0.1,0.3; navigator.X and sensor.X too; "
                   "several --param give their cross product")
    b.add_argument("--max-time", type=float, default=None, help="simulated time limit per run [s]")
    b.add_argument("--out", type=Path, required=True, help="the sweep directory")
    b.add_argument("--workers", type=int, default=None, help="worker processes (default: cores)")
    b.add_argument("--dask", default=None, metavar="local|tcp://HOST:PORT",
                   help="run on dask.distributed: a LocalCluster, or an existing scheduler")
    b.add_argument("--batch-size", type=int, default=None, help=argparse.SUPPRESS)
    b.add_argument("--report", action="store_true", help="write the report when the sweep is done")
    b.add_argument("--no-progress", action="store_true", help="no progress bar")
    b.set_defaults(func=main_bench)

    r = subparsers.add_parser("report", help="Markdown + figures of a bench sweep directory")
    r.add_argument("dir", type=Path, help="a directory written by chairnav bench")
    r.add_argument("--out", type=Path, default=None, help="report folder (default DIR/report)")
    r.add_argument("--bootstrap", type=int, default=1000, help="bootstrap resamples for the CIs")
    r.set_defaults(func=main_report)


def _fail(msg: str) -> int:
    print(f"chairnav: {msg}", file=sys.stderr)
    return 2


def main_bench(args: argparse.Namespace) -> int:
    """``chairnav bench``: returns the exit code (0 done, 2 bad input, 130 interrupted)."""
    try:
        if args.batch_size is not None and args.batch_size < 1:
            raise BenchError(f"--batch-size must be at least 1, got {args.batch_size}")
        sweep = define_sweep(
            args.suites,
            args.planners.split(","),
            parse_seeds(args.seeds),
            args.param,
            max_time=args.max_time,
        )
        stats = run_sweep(
            sweep,
            args.out,
            workers=args.workers,
            dask=args.dask,
            progress=False if args.no_progress else None,
            batch_size=args.batch_size,
        )
    except BenchError as e:
        return _fail(str(e))
    except KeyboardInterrupt:
        print(
            f"chairnav: interrupted; the finished runs are stored in {args.out}: "
            "re-run the same command to resume",
            file=sys.stderr,
        )
        return 130
    print(
        f"{stats['total']} runs: {stats['ran']} ran, {stats['skipped']} already stored"
        + (f", {stats['errors']} raised (see the error column)" if stats["errors"] else "")
        + f" -> {args.out}",
        file=sys.stderr,
    )
    if args.report:
        return main_report(argparse.Namespace(dir=args.out, out=None, bootstrap=1000))
    return 0


def main_report(args: argparse.Namespace) -> int:
    """``chairnav report DIR``: returns the exit code (0, or 2 for a directory without a sweep)."""
    from . import bench_report

    try:
        path = bench_report.write_report(args.dir, out=args.out, bootstrap=args.bootstrap)
    except BenchError as e:
        return _fail(str(e))
    print(f"report -> {path}", file=sys.stderr)
    return 0


def main(argv: Optional[List[str]] = None) -> int:
    """``python -m chairnav.bench bench ...`` / ``... report DIR`` (until cli.py wires them)."""
    p = argparse.ArgumentParser(prog="chairnav")
    sub = p.add_subparsers(dest="command", required=True)
    add_bench_parsers(sub)
    args = p.parse_args(argv)
    return args.func(args)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
