"""chairnav: smooth, safe motion planning for semi-autonomous wheelchairs.

A global D* Lite path on a grid map, re-planned when the chair's sensor finds an obstacle the map
did not have, followed way-point to way-point by a Particle Swarm Optimization motion planner that
picks (v, w) every control step. Units everywhere: metres, radians, seconds.
"""

from __future__ import annotations

from . import _core
from ._core import *  # noqa: F401,F403  (the C++ core is the package's API)
from ._core import __version__
from .scenario import Scenario, ScenarioError, list_scenarios, load_scenario, scenario_path
from .simulate import Run, simulate

__all__ = [name for name in dir(_core) if not name.startswith("_")] + [
    "__version__",
    "Scenario",
    "ScenarioError",
    "list_scenarios",
    "load_scenario",
    "scenario_path",
    "Run",
    "simulate",
]
