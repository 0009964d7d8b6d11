"""One closed-loop navigation of a scenario: :func:`simulate` and the :class:`Run` it returns.

The loop itself is the C++ :class:`chairnav.Navigator` (D* Lite on the perceived c-space grid,
a local planner between way-points, the range sensor against the true world); this module turns a
scenario into its arguments and its records into numpy arrays.
"""

from __future__ import annotations

import copy
import dataclasses
import math
import os
import time
from typing import Any, Dict, List, Mapping, Optional, Tuple

import numpy as np

from . import _core as cn
from .scenario import _dataclass_eq, _dataclass_reduce, _short

__all__ = ["Run", "simulate", "PLANNERS", "planner_params"]

#: Local planner name -> name of its params class, from the C++ registry (the one list).
PLANNERS = {name: cn.planner_params_type(name).__name__ for name in cn.planner_names()}

#: Keyword overrides of :func:`simulate` besides the NavigatorParams fields.
_SPECIAL = {"goal", "start", "dt", "limits", "sensor", "navigator", "planner_params"}


@dataclasses.dataclass(eq=False)
class Run:
    """The record of one navigation. Arrays have one entry per control step plus the final
    state (whose compute times are NaN and whose command repeats the last one).

    Runs compare equal field by field (arrays element-wise, NaN equal to NaN), and pickle and
    copy (``copy.deepcopy``) by their fields.
    """

    status: str  #: "reached" | "collision" | "no_path" | "stuck" | "timeout"
    t: np.ndarray  #: [s]
    x: np.ndarray  #: [m]
    y: np.ndarray  #: [m]
    theta: np.ndarray  #: [rad]
    v: np.ndarray  #: command applied from t on [m/s]
    w: np.ndarray  #: [rad/s]
    clearance: np.ndarray  #: footprint distance to the true world [m]
    waypoint_x: np.ndarray  #: way-point steered to [m]
    waypoint_y: np.ndarray  #: [m]
    waypoint_index: np.ndarray  #: its index in the way-point list then current
    compute_time: np.ndarray  #: local + global planner time per step [s]
    local_compute_time: np.ndarray  #: [s]
    global_compute_time: np.ndarray  #: map update, D* Lite and re-plans [s]
    safety_stop: np.ndarray  #: bool: the planner's command was replaced by the safety stop
    #: every re-plan: t [s], path (K, 2) cells, waypoints (M, 2) [m], cost [cells], expanded, ...
    replans: List[Dict[str, Any]]
    initial_path: np.ndarray  #: D* Lite path on the prior map (K, 2) cells; empty without D*
    initial_waypoints: np.ndarray  #: (M, 2) [m]
    #: path_length, duration, w_min, w_max, w_std, sum_abs_dw, acceleration and jerk, min_clearance,
    #: replans, compute_time_mean / _max (see cn.compute_metrics), and safety_stops (count)
    metrics: Dict[str, float]
    planner: str  #: local planner name
    scenario: str  #: scenario name
    seed: int
    use_global_planner: bool
    goal: Tuple[float, float]  #: [m]
    sensed_cells: np.ndarray  #: cells the sensor found blocked that the map lacked (N, 2)
    perceived_world: Any  #: cn.World: known obstacles + sensed boxes at the end
    inflation_radius: float  #: c-space inflation used [m]
    wall_time: float  #: wall-clock time of the run [s]
    #: why the run ended, a short sentence ("" when reached)
    reason: str = ""
    #: the recovery behaviour of each step: "none", "replan", "pivot", "reverse" or "wait"
    recovery: List[str] = dataclasses.field(default_factory=list)
    #: the NavigatorParams the loop ran with, read back from the Navigator (``to_dict()``)
    navigator_params: Dict[str, Any] = dataclasses.field(default_factory=dict)
    #: the local planner's params (``to_dict()``)
    planner_params: Dict[str, Any] = dataclasses.field(default_factory=dict)
    #: the sensor's params (``to_dict()``); the run's seed replaces their seed
    sensor_params: Dict[str, Any] = dataclasses.field(default_factory=dict)

    __eq__ = _dataclass_eq
    __hash__ = None  # mutable, and holds arrays
    __reduce__ = _dataclass_reduce

    @property
    def reached(self) -> bool:
        return self.status == "reached"

    @property
    def realtime_factor(self) -> float:
        """Simulated seconds per wall-clock second."""
        return self.metrics["duration"] / self.wall_time if self.wall_time > 0 else math.inf

    def __repr__(self) -> str:
        return (
            f"Run(scenario={self.scenario!r}, planner={self.planner!r}, status={self.status!r}, "
            f"duration={self.metrics['duration']:.1f} s, "
            f"path_length={self.metrics['path_length']:.2f} m, "
            f"replans={len(self.replans)})"
        )


def _fill(obj: Any, fields: Mapping[str, Any], what: str) -> Any:
    """Sets the fields of a bound params object from a dict; the bindings check each value
    (a flag must be a bool, a count an integer, ...) and this names where it came from."""
    names = type(obj).fields()
    for key, value in fields.items():
        if key not in names:
            raise ValueError(f"{what}: unknown field {_short(key)} (fields: {', '.join(names)})")
        try:
            setattr(obj, key, value)
        except (TypeError, ValueError) as e:
            msg = str(e)
            raise ValueError(f"{what}.{msg}" if msg.startswith(key) else f"{what}.{key}: {msg}") from None
    obj.validate()
    return obj


def _planner_limits(chair: Any, planner_limits: Any) -> Any:
    """The chair's velocity limits with acceleration limits no looser than the chair's: a planner
    may assume tighter accelerations (DWA needs finite ones for its window)."""
    return cn.UnicycleLimits(
        max_linear_velocity=chair.max_linear_velocity,
        max_angular_velocity=chair.max_angular_velocity,
        max_linear_acceleration=min(
            planner_limits.max_linear_acceleration, chair.max_linear_acceleration
        ),
        max_angular_acceleration=min(
            planner_limits.max_angular_acceleration, chair.max_angular_acceleration
        ),
    )


def planner_params(
    planner: str, fields: Any = None, dt: float = 0.1, limits: Any = None
) -> Optional[Any]:
    """The params object of a local planner: its defaults, then `fields` (a dict of field values;
    or a params object, used as it is), then the chair's control period `dt` [s] and velocity
    `limits` (the planner's own acceleration limits are kept where they are tighter).

    A dt in `fields` that disagrees with `dt` is an error: the loop and its planner share one
    control period. Returns None when the extension has no params class for the planner (the
    Navigator then uses the planner's defaults the same way).
    """
    if not isinstance(planner, str) or planner not in PLANNERS:
        raise ValueError(
            f"unknown planner {_short(planner)} (expected {', '.join(map(repr, PLANNERS))})"
        )
    cls = cn.planner_params_type(planner)
    limits = limits if limits is not None else cn.UnicycleLimits()
    if fields is not None and not isinstance(fields, Mapping):
        if not isinstance(fields, cls):
            raise ValueError(
                f"params for {planner!r} must be a dict or a {cls.__name__}, "
                f"got {type(fields).__name__}"
            )
        p = copy.copy(fields)
        if not math.isclose(p.dt, dt, rel_tol=0, abs_tol=1e-12):
            raise ValueError(f"planner {planner!r} dt {p.dt} differs from the scenario's dt {dt}")
        p.dt = float(dt)  # exactly, so that the Navigator's equality check holds
        p.limits = _planner_limits(limits, p.limits)
        return p
    fields = dict(fields or {})
    p = cls()
    if "dt" in fields:
        # The class checks the value (a number), then the loop's period must be the same.
        own_dt = _fill(cls(), {"dt": fields.pop("dt")}, f"planners.{planner}").dt
        if not math.isclose(own_dt, dt, rel_tol=0, abs_tol=1e-12):
            raise ValueError(f"planners.{planner}.dt {own_dt} differs from the scenario's dt {dt}")
    own = fields.pop("limits", None)
    _fill(p, fields, f"planners.{planner}")
    if own is not None:
        p.limits = own if isinstance(own, cn.UnicycleLimits) else cn.UnicycleLimits(**own)
    p.dt = float(dt)
    p.limits = _planner_limits(limits, p.limits)
    p.validate()
    return p


def _goal_point(scn: Any, goal: Any) -> Tuple[float, float]:
    if isinstance(goal, str):
        places = getattr(scn, "places", {}) or {}
        if goal not in places:
            known = ", ".join(sorted(places)) or "none defined"
            raise ValueError(f"unknown place {_short(goal)} (places: {known})")
        goal = places[goal]
    return _numbers(goal, 2, "goal", "a place name or (x, y) [m]")


def _numbers(value: Any, n: int, what: str, expected: str) -> Tuple[float, ...]:
    """`value` as `n` floats, or a ValueError saying what `what` should have been."""
    try:
        out = tuple(float(v) for v in value)
    except (TypeError, ValueError):
        out = ()
    if len(out) != n or isinstance(value, (str, bytes)):
        raise ValueError(f"{what} must be {expected}, got {_short(value)}")
    return out


#: What simulate() reads of a scenario besides the optional parts (dt, limits, sensor, ...).
_REQUIRED = ("world", "bounds", "resolution", "footprint", "start", "goal")


def _as_scenario(scn: Any) -> Any:
    """A scenario for simulate(): a Scenario (or an object with its attributes) as it is, a name
    or a path loaded with :func:`chairnav.load_scenario`; anything else is a TypeError."""
    if isinstance(scn, (str, os.PathLike)):
        from .scenario import load_scenario

        return load_scenario(scn)
    missing = [a for a in _REQUIRED if not hasattr(scn, a)]
    if missing:
        raise TypeError(
            "simulate() takes a Scenario (chairnav.load_scenario(...)), a shipped scenario's name "
            f"or a YAML file's path, got {type(scn).__name__}"
            + (f" (it has no {', '.join(missing)})" if len(missing) < len(_REQUIRED) else "")
        )
    for attr, cls in (("world", cn.World), ("footprint", cn.Footprint)):
        value = getattr(scn, attr)
        if not isinstance(value, cls):
            raise TypeError(f"scenario.{attr} must be a chairnav.{cls.__name__}, got {type(value).__name__}")
    return scn


def _flag(value: Any, what: str) -> bool:
    """A real bool: ``"false"`` is truthy, so a string (or 0/1) here is a mistake, not a flag."""
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    raise ValueError(f"{what} must be True or False, got {_short(value)}")


def _field_dict(value: Any, what: str, cls: Any) -> Dict[str, Any]:
    """A dict of params fields: a mapping as it is, or a params object's fields."""
    if value is None:
        return {}
    if isinstance(value, Mapping):
        return dict(value)
    if cls is not None and isinstance(value, cls):
        return value.to_dict()
    kinds = "a dict of its fields" + (f" or a {cls.__name__}" if cls is not None else "")
    raise TypeError(f"{what} must be {kinds}, got {type(value).__name__}")


def simulate(scn: Any, planner: str = "pso", seed: int = 0, **overrides: Any) -> Run:
    """Run one closed-loop navigation of a scenario.

    Parameters
    ----------
    scn
        A scenario (:func:`chairnav.load_scenario`); a shipped scenario's name or a YAML file's
        path, loaded with :func:`chairnav.load_scenario` (``simulate("paper-fig1")``); or any
        object with a Scenario's attributes: ``world``, ``bounds``, ``resolution``,
        ``footprint``, ``start``, ``goal`` (required), ``name``, ``places``, ``limits``, ``dt``,
        ``sensor`` (SensorParams fields), ``navigator`` (NavigatorParams fields), ``planners``
        (per planner name, its params' fields) and ``use_global_planner``.
    planner
        ``"pso"``, ``"potential-field"``, ``"dwa"`` or ``"pure-pursuit"`` (Regulated Pure
        Pursuit, Nav2's controller).
    seed
        Seeds the planner's random stream (PSO) and the sensor noise; same seed, same run.
    **overrides
        Any NavigatorParams field (``use_global_planner=False`` drives straight at the goal with
        no D* Lite: the paper's pure potential field; ``max_time``, ``goal_tolerance``, ...), and
        ``goal`` (a place name or (x, y) [m]), ``start`` (Pose2 or (x, y, theta)), ``dt`` [s],
        ``limits`` (UnicycleLimits or a dict), ``sensor`` (a dict, or a SensorParams, merged
        into the scenario's), ``navigator`` (a dict merged into the scenario's),
        ``planner_params`` (a dict merged into the scenario's fields for this planner, or a
        params object such as ``cn.PsoParams.paper()``). Every key is honoured: NavigatorParams
        fields apply from the scenario's ``navigator`` over its ``use_global_planner``, then
        ``navigator=``, then the keywords (a field given both as a keyword and in ``navigator=``
        with different values is a ValueError).

    Returns
    -------
    Run
        Status, per-step arrays, plans and metrics.

    Raises
    ------
    TypeError
        `scn` is not a scenario, name or path (``simulate(None)``), an override that no field
        has, or a ``sensor=`` / ``navigator=`` that is not a dict.
    ValueError
        A bad value, named: ``use_global_planner must be True or False, got 'false'``, a seed,
        a planner, a field of a params object, a start or goal outside the bounds or inside an
        obstacle. :class:`chairnav.ScenarioError` (a ValueError) for a name or file that does not
        load.
    """
    scn = _as_scenario(scn)
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or not 0 <= seed < 2**64:
        raise ValueError(f"seed must be an integer in [0, 2**64), got {_short(seed)}")
    seed = int(seed)
    if not isinstance(planner, str) or planner not in PLANNERS:
        raise ValueError(
            f"unknown planner {_short(planner)} (expected {', '.join(map(repr, PLANNERS))})"
        )
    nav_fields = set(cn.NavigatorParams.fields())
    unknown = sorted(set(overrides) - nav_fields - _SPECIAL)
    if unknown:
        raise TypeError(
            f"simulate() got an unexpected override {_short(unknown[0])} (NavigatorParams fields, or "
            f"{', '.join(sorted(_SPECIAL))})"
        )
    dt_raw = overrides.get("dt", getattr(scn, "dt", 0.1))
    # A string or a bool would convert (float("0.1"), float(True)) but is a mistake, not a period.
    if isinstance(dt_raw, (bool, np.bool_, str, bytes)):
        raise ValueError(f"dt must be a number [s], got {_short(dt_raw)}")
    try:
        dt = float(dt_raw)  # any real number: int, numpy scalar, Decimal, Fraction
    except (TypeError, ValueError, OverflowError):
        raise ValueError(f"dt must be a number [s], got {_short(dt_raw)}") from None
    limits = overrides.get("limits", getattr(scn, "limits", None))
    if limits is None:
        limits = cn.UnicycleLimits()
    if isinstance(limits, Mapping):
        limits = _fill(cn.UnicycleLimits(), limits, "limits")
    elif not isinstance(limits, cn.UnicycleLimits):
        raise ValueError(
            f"limits must be a UnicycleLimits or a dict of its fields, got {_short(limits)}"
        )
    goal = _goal_point(scn, overrides.get("goal", scn.goal))
    start = overrides.get("start", scn.start)
    if not isinstance(start, cn.Pose2):
        start = cn.Pose2(*_numbers(start, 3, "start", "a Pose2 or (x [m], y [m], theta [rad])"))

    # NavigatorParams fields, from the least to the most specific: the scenario's navigator dict,
    # the navigator= override, the keyword overrides. use_global_planner is one of them, and the
    # scenario's attribute of that name is its base (scenario files fold navigator's into it).
    nav_spec = _field_dict(getattr(scn, "navigator", None), "scenario.navigator", None)
    use_global = _flag(getattr(scn, "use_global_planner", True), "scenario.use_global_planner")
    if "use_global_planner" in nav_spec:
        use_global = _flag(nav_spec.pop("use_global_planner"), "scenario.navigator.use_global_planner")
    nav_override = _field_dict(overrides.get("navigator"), "navigator", None)
    keywords = {k: v for k, v in overrides.items() if k in nav_fields and k not in ("dt", "limits")}
    for k in sorted(set(nav_override) & set(keywords)):
        a, b = nav_override[k], keywords[k]
        if type(a) is not type(b) or a != b:
            raise ValueError(
                f"{k} given twice: {_short(b)} as a keyword and {_short(a)} in navigator="
            )
    nav_spec.update(nav_override)
    nav_spec.update(keywords)
    if "use_global_planner" in nav_spec:
        use_global = _flag(nav_spec.pop("use_global_planner"), "use_global_planner")
    # The control period and the limits belong to the scenario (dt, chair.limits), not here.
    if "dt" in nav_spec:
        nav_dt = nav_spec.pop("dt")
        if isinstance(nav_dt, (bool, np.bool_, str, bytes)) or not math.isclose(
            float(nav_dt), dt, rel_tol=0, abs_tol=1e-12
        ):
            raise ValueError(f"navigator.dt {_short(nav_dt)} differs from the scenario's dt {dt}")
    if "limits" in nav_spec:
        raise ValueError("navigator.limits: the chair's limits are the scenario's limits")
    nav_params = _fill(cn.NavigatorParams(), nav_spec, "navigator")
    nav_params.dt = dt
    nav_params.limits = limits
    nav_params.use_global_planner = use_global
    nav_params.validate()

    sensor_spec = _field_dict(getattr(scn, "sensor", None), "scenario.sensor", cn.SensorParams)
    sensor_spec.update(_field_dict(overrides.get("sensor"), "sensor", cn.SensorParams))
    sensor = _fill(cn.SensorParams(), sensor_spec, "sensor")

    planners = getattr(scn, "planners", {}) or {}
    fields = planners.get(planner)
    extra = overrides.get("planner_params")
    if extra is not None and not isinstance(extra, Mapping):
        fields = extra
    elif extra is not None:
        if fields is not None and not isinstance(fields, Mapping):
            raise ValueError("planner_params must be a params object when the scenario's is one")
        fields = {**(fields or {}), **extra}
    params = planner_params(planner, fields, dt=dt, limits=limits)

    nav = cn.Navigator(
        scn.world,
        scn.bounds,
        scn.resolution,
        scn.footprint,
        start,
        goal,
        planner=planner,
        planner_params=params,
        sensor=sensor,
        params=nav_params,
        seed=int(seed),
    )
    t0 = time.perf_counter()
    status = nav.run()
    wall = time.perf_counter() - t0

    s = nav.samples()
    init = nav.initial_plan
    return Run(
        status=status,
        t=s["t"],
        x=s["x"],
        y=s["y"],
        theta=s["theta"],
        v=s["v"],
        w=s["w"],
        clearance=s["clearance"],
        waypoint_x=s["waypoint_x"],
        waypoint_y=s["waypoint_y"],
        waypoint_index=s["waypoint_index"],
        compute_time=s["compute_time"],
        local_compute_time=s["local_compute_time"],
        global_compute_time=s["global_compute_time"],
        safety_stop=s["safety_stop"],
        replans=list(nav.replans),
        initial_path=init["path"],
        initial_waypoints=init["waypoints"],
        metrics={
            **nav.metrics().as_dict(),
            "safety_stops": int(np.count_nonzero(s["safety_stop"])),
            # The share of control steps the navigator tracked the refined path itself (tight
            # passages, pivots) instead of the local planner.
            "tracked_fraction": float(np.mean(s["tracked"][:-1])) if len(s["t"]) > 1 else 0.0,
            "recoveries": int(nav.recoveries),
            "reversals": int(nav.reversals),
            "reversed_distance": float(nav.reversed_distance),
            "refinements": int(nav.refinements),
            "impassable_cells": int(nav.impassable_cells),
        },
        reason=nav.reason,
        recovery=list(s["recovery"]),
        planner=planner,
        scenario=str(getattr(scn, "name", "scenario")),
        seed=int(seed),
        use_global_planner=use_global,
        goal=goal,
        sensed_cells=nav.sensed_cells,
        perceived_world=nav.perceived_world,
        inflation_radius=nav.inflation_radius,
        wall_time=wall,
        navigator_params=nav.params.to_dict(),
        planner_params=params.to_dict() if params is not None else {},
        sensor_params=sensor.to_dict(),
    )
