"""Matplotlib figures: the map with its obstacles, D* paths and trajectories, and w(t).

The equivalents of the paper's Figs. 1 and 3-9. Every function takes or returns matplotlib objects
and never shows a window, so it works on a headless machine (Agg backend).
"""

from __future__ import annotations

from typing import List, Optional, Sequence

import numpy as np

from . import _core as cn

__all__ = [
    "PLANNER_COLORS",
    "cell_centres",
    "cells_to_xy",
    "draw_map",
    "draw_run",
    "draw_outlines",
    "outline_indices",
    "figure_paths",
    "figure_omega",
    "figure_speeds",
    "save",
]

#: One colour per planner, the same in every figure.
PLANNER_COLORS = {
    "pso": "tab:blue",
    "potential-field": "tab:orange",
    "dwa": "tab:green",
    "pure-pursuit": "tab:purple",
    "potential-field (no D*)": "tab:red",
}


def _color(label: str, fallback_index: int = 0) -> str:
    if label in PLANNER_COLORS:
        return PLANNER_COLORS[label]
    cycle = ["tab:brown", "tab:pink", "tab:gray", "tab:olive", "tab:cyan"]
    return cycle[fallback_index % len(cycle)]


def cells_to_xy(cells, bounds, resolution) -> np.ndarray:
    """(K, 2) (row, col) cells -> (K, 2) cell-centre (x, y) [m] for a grid over ``bounds``."""
    (xmin, _), (ymin, _) = bounds
    return cell_centres(cells, (xmin, ymin), resolution)


def cell_centres(cells, origin, resolution) -> np.ndarray:
    """(K, 2) (row, col) cells -> (K, 2) cell-centre (x, y) [m] for a grid whose cell (0, 0) has
    its lower-left corner at ``origin`` [m]: origin + (col + 0.5, row + 0.5) * resolution."""
    cells = np.asarray(cells, dtype=float).reshape(-1, 2)
    ox, oy = (float(v) for v in origin)
    res = float(resolution)
    return np.column_stack([ox + (cells[:, 1] + 0.5) * res, oy + (cells[:, 0] + 0.5) * res])


def draw_map(ax, scn, show_places: bool = True, show_grid: bool = False):
    """Obstacles (known: grey, unknown: red hatched), start, goal and places on ``ax``."""
    from matplotlib.collections import PatchCollection, PolyCollection
    from matplotlib.patches import Circle

    import chairnav as cn

    if show_grid:
        grid = cn.OccupancyGrid.from_world(
            scn.world, bounds=scn.bounds, resolution=scn.resolution, known_only=True
        )
        (xmin, xmax), (ymin, ymax) = grid.bounds
        ax.imshow(
            grid.blocked,
            origin="lower",
            extent=(xmin, xmax, ymin, ymax),
            cmap="Greys",
            alpha=0.25,
            interpolation="nearest",
        )
    # One collection per kind rather than one patch per obstacle: a map-based world (a ROS map
    # is a thousand boxes or more) then draws in milliseconds instead of seconds.
    polygons = {True: [], False: []}
    circles = {True: [], False: []}
    for o in scn.world.obstacles:
        if o.shape == cn.Obstacle.Shape.CIRCLE:
            circles[o.known].append(Circle(tuple(o.center), o.radius))
        else:
            polygons[o.known].append(np.asarray(o.vertices))
    for known in (True, False):
        style = (
            dict(facecolors="0.55", edgecolors="0.25")
            if known
            else dict(facecolors="mistyrose", edgecolors="tab:red", hatch="///")
        )
        if polygons[known]:
            ax.add_collection(PolyCollection(polygons[known], closed=True, **style))
        if circles[known]:
            ax.add_collection(PatchCollection(circles[known], match_original=False, **style))
    ax.plot(scn.start.x, scn.start.y, marker="o", color="k", ms=7, zorder=5)
    ax.annotate("start", (scn.start.x, scn.start.y), textcoords="offset points", xytext=(6, -10))
    ax.plot(*scn.goal, marker="*", color="gold", mec="k", ms=14, zorder=5)
    ax.annotate(scn.goal_name or "goal", scn.goal, textcoords="offset points", xytext=(6, 6))
    if show_places:
        for name, p in scn.places.items():
            if name != scn.goal_name:
                ax.plot(*p, marker="x", color="0.4", ms=5)
                ax.annotate(name, p, textcoords="offset points", xytext=(4, 4), fontsize=7, color="0.3")
    (xmin, xmax), (ymin, ymax) = scn.bounds
    ax.set_xlim(xmin, xmax)
    ax.set_ylim(ymin, ymax)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    return ax


def draw_run(ax, scn, run, label: Optional[str] = None, color: Optional[str] = None, plans: bool = True):
    """A run's trajectory, and (with ``plans``) its initial D* path, way-points and re-plans."""
    label = label or run.planner
    color = color or _color(label)
    if plans and len(run.initial_path):
        xy = cells_to_xy(run.initial_path, scn.bounds, scn.resolution)
        ax.plot(xy[:, 0], xy[:, 1], color="0.35", lw=1, ls=":", label="D* path (initial)")
        wp = np.asarray(run.initial_waypoints).reshape(-1, 2)
        ax.plot(wp[:, 0], wp[:, 1], "s", color="0.35", ms=4, mfc="none", label="way-points")
    if plans:
        for k, rp in enumerate(run.replans):
            xy = cells_to_xy(rp["path"], scn.bounds, scn.resolution)
            if len(xy):
                ax.plot(
                    xy[:, 0], xy[:, 1], color="tab:purple", lw=1, ls="--", alpha=0.7,
                    label="D* re-plan" if k == 0 else None,
                )
    ax.plot(run.x, run.y, color=color, lw=2, label=f"{label} ({run.status})")
    draw_outlines(ax, scn.footprint, run, color)
    return ax


def outline_indices(run, spacing: float = 1.0) -> List[int]:
    """Samples of a run about `spacing` [m] of path apart (the first and the last included): where
    its figure draws the chair's outline. A run that turns on the spot gets one per quarter turn
    there too, so a pivot shows."""
    x, y, th = np.asarray(run.x), np.asarray(run.y), np.asarray(run.theta)
    if len(x) == 0:
        return []
    keep = [0]
    moved = turned = 0.0
    for k in range(1, len(x)):
        moved += float(np.hypot(x[k] - x[k - 1], y[k] - y[k - 1]))
        turned += abs(cn.angle_difference(float(th[k]), float(th[k - 1])))
        if moved >= spacing or turned >= 0.5 * np.pi:
            keep.append(k)
            moved = turned = 0.0
    if keep[-1] != len(x) - 1:
        keep.append(len(x) - 1)
    return keep


def draw_outlines(ax, footprint, run, color, spacing: float = 1.0):
    """The chair's outline (a rectangle's corners, or a circle) along a run, `spacing` [m] apart."""
    from matplotlib.patches import Circle, Polygon

    rect = footprint.shape == cn.Footprint.Shape.RECTANGLE
    for k in outline_indices(run, spacing):
        pose = cn.Pose2(float(run.x[k]), float(run.y[k]), float(run.theta[k]))
        if rect:
            patch = Polygon(np.asarray(footprint.corners(pose)), closed=True)
        else:
            patch = Circle((pose.x, pose.y), footprint.radius)
        patch.set(fill=False, edgecolor=color, lw=0.6, alpha=0.6)
        ax.add_patch(patch)


def figure_paths(scn, runs: Sequence, labels: Optional[Sequence[str]] = None, title: Optional[str] = None):
    """Overlay of several runs' paths on the map (the paper's Figs. 3, 4, 7, 8)."""
    import matplotlib.pyplot as plt

    labels = list(labels) if labels is not None else [r.planner for r in runs]
    fig, ax = plt.subplots(figsize=(7, 7 * _aspect(scn)))
    draw_map(ax, scn)
    for i, (run, label) in enumerate(zip(runs, labels)):
        draw_run(ax, scn, run, label=label, color=_color(label, i), plans=(i == 0))
    if len(scn.world) <= 200:
        ax.legend(loc="best", fontsize=8)
    else:
        # "best" tests every obstacle vertex against each candidate spot (seconds for a map's
        # thousand boxes); a map is also full from edge to edge, so the legend goes beside it.
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    ax.set_title(title or f"{scn.name}: paths")
    fig.tight_layout()
    return fig


def figure_omega(runs: Sequence, labels: Optional[Sequence[str]] = None, title: Optional[str] = None):
    """Angular velocity w(t) per run (the paper's Figs. 5, 6 and 9)."""
    import matplotlib.pyplot as plt

    labels = list(labels) if labels is not None else [r.planner for r in runs]
    # Each run on its own time axis: one shared with a 300 s timeout would squeeze every arriving
    # run into a sliver.
    fig, axes = plt.subplots(len(runs), 1, figsize=(8, 2.2 * len(runs) + 0.6), squeeze=False)
    for i, (ax, run, label) in enumerate(zip(axes[:, 0], runs, labels)):
        ax.plot(run.t, run.w, color=_color(label, i), lw=1.2)
        ax.axhline(0.0, color="0.7", lw=0.8)
        ax.set_ylabel("w [rad/s]")
        ax.set_xlabel("t [s]")
        if len(run.t) > 1:
            ax.set_xlim(0.0, float(run.t[-1]))
        if len(run.w):
            ax.set_title(
                f"{label} ({run.status}, {float(run.t[-1]):.0f} s): w in ({np.min(run.w):.2f}, "
                f"{np.max(run.w):.2f}) rad/s, std {np.std(run.w):.3f}",
                fontsize=9,
            )
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    return fig


def figure_speeds(runs: Sequence, labels: Optional[Sequence[str]] = None):
    """Translational velocity v(t) per run, all on one axis."""
    import matplotlib.pyplot as plt

    labels = list(labels) if labels is not None else [r.planner for r in runs]
    fig, ax = plt.subplots(figsize=(8, 3))
    for i, (run, label) in enumerate(zip(runs, labels)):
        ax.plot(run.t, run.v, color=_color(label, i), label=label)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("v [m/s]")
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


def _aspect(scn) -> float:
    (xmin, xmax), (ymin, ymax) = scn.bounds
    return max(0.5, min(1.5, (ymax - ymin) / (xmax - xmin)))


def save(fig, path) -> None:
    """Write ``fig`` to ``path`` (PNG, 120 dpi) and close it."""
    import matplotlib.pyplot as plt

    fig.savefig(path, dpi=120)
    plt.close(fig)
