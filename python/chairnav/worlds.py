"""Seeded scenario worlds, a solvability oracle and named suites of worlds.

Every generated world is a plain scenario dictionary (the YAML schema of
:mod:`chairnav.scenario`) built by :func:`to_yaml_dict` and turned into a :class:`Scenario` by
:func:`chairnav.scenario.scenario_from_dict`, so each world is also a valid scenario file
(:func:`write_yaml`). The same ``(family, seed)`` gives the same dictionary, bit for bit: all
randomness comes from one ``numpy.random.default_rng(seed)`` per world.

Families (units: metres, radians, seconds; walls are 0.1 m thick boxes):

``corridor``
    A straight corridor 1.9-2.5 m wide with rooms on both sides, each behind one side door
    0.85-1.4 m wide; start in the corridor or a room, goal in another room; known furniture and
    unknown obstacles (``known: false``) that only the sensor can find.
``turns``
    An L- or U-shaped corridor (1.9-2.5 m wide) from a start room to a goal room, with doors
    0.85-1.4 m wide at its ends, known furniture and unknown obstacles.
``rooms``
    A 2 x 2 to 3 x 3 grid of rooms joined by doors 0.85-1.4 m wide (a random spanning tree of
    the rooms plus extra doors), known and unknown furniture.
``posts``
    A 4.5 m x 4.5 m field of 0.15 m posts whose gaps (edge to edge, to the nearest post) lie in
    1.1-1.6 x the footprint's width, inside a walled room; start on one side, goal on the other.
    With ``robot=True`` (every fourth ``clutter`` world) the robot of the issue's field test drives
    instead of the chair: 0.42 m x 0.33 m, 0.5 m/s, a 270 degree 2.5 m scanner and no prior map
    (every obstacle ``known: false``).
``mix``
    A corridor with side rooms whose goal room is a hall with a post patch (gaps 1.1-1.6 x the
    chair's width) between its door and the goal.

The chair, its limits, the sensor, the navigator and the planners keep the library defaults in
every family (only the robot variant of ``posts`` sets the field test's robot); the map
resolution is 0.05 m, the usual resolution of ROS maps. Nothing in a world is tuned to a planner.

:func:`check_solvable` (and its short form :func:`solvable`) is the solvability oracle: a
necessary check that can prove a world unsolvable and a sufficient one that can prove it
solvable, for a chair that keeps :data:`ORACLE_MARGIN` (2 cm) from every obstacle (its docstring
says what each proves). The named suites (:func:`suite_names`,
:func:`suite`) keep only worlds the sufficient check proves, so every failure a suite shows is the
navigation stack's; :func:`suite_rejections` counts the draws it left out. :func:`run_suite`
and :func:`rates_table` run a suite and print its status rates.
"""

from __future__ import annotations

import copy
import dataclasses
import functools
import hashlib
import heapq
import math
from pathlib import Path
from typing import Any, Dict, List, Optional, Tuple, Union

import numpy as np
import yaml

from . import _core as cn
from .scenario import Scenario, scenario_from_dict

__all__ = [
    "FAMILIES",
    "DOOR_WIDTH",
    "CORRIDOR_WIDTH",
    "POST_DIAMETER",
    "POST_GAP_FACTOR",
    "GeneratedWorld",
    "OracleResult",
    "Door",
    "generate",
    "generate_world",
    "to_yaml_dict",
    "write_yaml",
    "check_solvable",
    "ORACLE_MARGIN",
    "solvable",
    "suite_names",
    "suite",
    "suite_rejections",
    "REJECTION_KINDS",
    "suite_seed",
    "suite_ids",
    "world",
    "run_suite",
    "rates_table",
    "STATUSES",
]

FAMILIES = ("corridor", "turns", "rooms", "posts", "mix")
DOOR_WIDTH = (0.85, 1.4)  #: clear width of a door [m]
CORRIDOR_WIDTH = (1.9, 2.5)  #: clear width of a corridor [m]
POST_DIAMETER = 0.15  #: [m]
POST_GAP_FACTOR = (1.1, 1.6)  #: post gap / footprint width [-]
RESOLUTION = 0.05  #: map resolution of every generated world [m]
WALL = 0.1  #: wall thickness [m]
#: The field test's small robot: footprint [m], top speed [m/s], scanner (270 degrees, 2.5 m).
ROBOT = {"length": 0.42, "width": 0.33, "offset": 0.0, "max_linear_velocity": 0.5,
         "field_of_view": 1.5 * math.pi, "max_range": 2.5}
_CHAIR = cn.Footprint.rectangle()  # the library default, 1.1 m x 0.7 m
_ROUND = 4  # decimals kept in the files (0.1 mm): short YAML, and the dict is what is built


# --------------------------------------------------------------------------------------------
# Building a world: the scenario dict and a cn.World side by side, so that placements can be
# checked against the obstacles already there.


@dataclasses.dataclass
class Door:
    """A door in an axis-aligned wall: its centre [m], the wall's axis ("x": the wall runs along
    x) and the clear width [m] the generator made."""

    center: Tuple[float, float]
    axis: str
    width: float


class _Builder:
    def __init__(self, bounds, footprint: cn.Footprint):
        # Whole centimetres, rounded up: the outer walls' centres and halves are then exact in
        # the file's 4 decimals, so they stay inside the bounds.
        (x0, x1), (y0, y1) = bounds
        up = lambda v: math.ceil(round(v * 100, 6)) / 100  # noqa: E731
        self.bounds = ((float(x0), up(x1)), (float(y0), up(y1)))
        self.footprint = footprint
        self.obstacles: List[Dict[str, Any]] = []
        self.world = cn.World()
        self.doors: List[Door] = []

    def box(self, center, size, known=True, label="wall", angle=0.0):
        c = [round(float(center[0]), _ROUND), round(float(center[1]), _ROUND)]
        s = [round(float(size[0]), _ROUND), round(float(size[1]), _ROUND)]
        a = round(float(angle), _ROUND)
        spec = {"type": "box", "center": c, "size": s, "known": bool(known), "label": label}
        if a != 0.0:
            spec["angle"] = a
        self.obstacles.append(spec)
        self.world.add_box(center=tuple(c), size=tuple(s), angle=a, known=bool(known))

    def circle(self, center, radius, known=True, label="post"):
        c = [round(float(center[0]), _ROUND), round(float(center[1]), _ROUND)]
        r = round(float(radius), _ROUND)
        spec = {"type": "circle", "center": c, "radius": r, "known": bool(known), "label": label}
        self.obstacles.append(spec)
        self.world.add_circle(center=tuple(c), radius=r, known=bool(known))

    def wall(self, a, b, doors=(), known=True):
        """An axis-aligned wall centred on the segment a-b [m], with door gaps: each door is
        (position along the wall from a [m], clear width [m])."""
        (x0, y0), (x1, y1) = a, b
        horizontal = abs(y1 - y0) < 1e-12
        lo, hi = (min(x0, x1), max(x0, x1)) if horizontal else (min(y0, y1), max(y0, y1))
        # Ends on whole millimetres, so that the file's 4 decimals hold every centre and half
        # length exactly, and a door's width is exactly the width drawn (to the millimetre).
        lo, hi = round(lo, 3), round(hi, 3)
        cuts = sorted((round(lo + p - w / 2, 3), round(lo + p - w / 2, 3) + round(w, 3))
                      for p, w in doors)
        start = lo
        for c0, c1 in cuts + [(hi, hi)]:
            if c0 - start > 1e-9:
                mid, length = (start + c0) / 2, c0 - start
                if horizontal:
                    self.box((mid, y0), (length, WALL), known)
                else:
                    self.box((x0, mid), (WALL, length), known)
            start = c1
        for c0, c1 in cuts:
            m = (c0 + c1) / 2
            centre = (m, y0) if horizontal else (x0, m)
            self.doors.append(Door((round(centre[0], _ROUND), round(centre[1], _ROUND)),
                                   "x" if horizontal else "y", round(c1 - c0, _ROUND)))

    def outer_walls(self, known=True):
        (xmin, xmax), (ymin, ymax) = self.bounds
        h = WALL / 2
        self.wall((xmin, ymin + h), (xmax, ymin + h), known=known)
        self.wall((xmin, ymax - h), (xmax, ymax - h), known=known)
        self.wall((xmin + h, ymin + WALL), (xmin + h, ymax - WALL), known=known)
        self.wall((xmax - h, ymin + WALL), (xmax - h, ymax - WALL), known=known)

    def free(self, x, y, theta) -> bool:
        """The footprint at (x, y, theta) touches no obstacle, known or not."""
        return self.world.clearance(self.footprint, cn.Pose2(float(x), float(y), float(theta))) > 0

    def box_clear(self, center, size, margin=0.0) -> bool:
        """No obstacle within `margin` [m] of an axis-aligned box (a probe rectangle)."""
        probe = cn.Footprint.rectangle(length=size[0] + 2 * margin, width=size[1] + 2 * margin,
                                       offset=0.0)
        return self.world.clearance(probe, cn.Pose2(float(center[0]), float(center[1]), 0.0)) > 0


def _u(rng, lo, hi) -> float:
    return float(rng.uniform(lo, hi))


def _free_pose(b: _Builder, rng, region, theta=None, tries=300, margin=0.0, clearance=0.2):
    """A random pose whose footprint is at least `clearance` [m] from every obstacle (a chair is
    not parked touching a wall), with the axle inside `region` ((xmin, xmax), (ymin, ymax)) [m];
    `theta` None draws any heading, a pair (lo, hi) draws in that range. None when `tries` draws
    all fail."""
    (x0, x1), (y0, y1) = region
    for _ in range(tries):
        x, y = _u(rng, x0 + margin, x1 - margin), _u(rng, y0 + margin, y1 - margin)
        th = _u(rng, -math.pi, math.pi) if theta is None else _u(rng, *theta)
        x, y, th = round(x, _ROUND), round(y, _ROUND), round(th, _ROUND)
        if b.world.clearance(b.footprint, cn.Pose2(x, y, th)) >= clearance:
            return (x, y, th)
    return None


def _free_goal(b: _Builder, rng, region, tries=200):
    """A goal point in `region` where the footprint fits at some heading (of 16)."""
    (x0, x1), (y0, y1) = region
    for _ in range(tries):
        x, y = round(_u(rng, x0, x1), _ROUND), round(_u(rng, y0, y1), _ROUND)
        if any(b.free(x, y, k * math.pi / 8) for k in range(16)):
            return (x, y)
    return None


def _furnish(b: _Builder, rng, room, count, known, keep_out=(), label="furniture"):
    """Up to `count` boxes in `room` ((xmin, xmax), (ymin, ymax), the clear interior [m]):
    beds, tables, cupboards, chairs. Half stand against a wall; none enters a `keep_out` box
    (the approach in front of each door: furniture does not block doors in a home)."""
    (x0, x1), (y0, y1) = room
    placed = 0
    for _ in range(count * 20):
        if placed == count:
            break
        lx, ly = _u(rng, 0.4, 1.8), _u(rng, 0.4, 1.0)
        if rng.random() < 0.5:
            lx, ly = ly, lx
        if lx > (x1 - x0) - 0.2 or ly > (y1 - y0) - 0.2:
            continue
        cx, cy = _u(rng, x0 + lx / 2, x1 - lx / 2), _u(rng, y0 + ly / 2, y1 - ly / 2)
        if rng.random() < 0.5:  # push it against the nearest wall
            d = [cx - lx / 2 - x0, x1 - cx - lx / 2, cy - ly / 2 - y0, y1 - cy - ly / 2]
            k = int(np.argmin(d))
            cx, cy = [(x0 + lx / 2 + 0.01, cy), (x1 - lx / 2 - 0.01, cy),
                      (cx, y0 + ly / 2 + 0.01), (cx, y1 - ly / 2 - 0.01)][k]
        boxes = [((cx, cy), (lx, ly))]
        if any(_overlap(boxes[0], k) for k in keep_out):
            continue
        if not b.box_clear((cx, cy), (lx, ly), margin=0.005):
            continue
        b.box((cx, cy), (lx, ly), known=known, label=label if known else "unknown")
        placed += 1


def _overlap(a, c) -> bool:
    (ax, ay), (alx, aly) = a
    (cx, cy), (clx, cly) = c
    return abs(ax - cx) * 2 < alx + clx and abs(ay - cy) * 2 < aly + cly


def _unknown_things(b: _Builder, rng, region, count, keep_out=()):
    """Things the map does not have: a box (a trolley, a basket) or a disc (a chair, a bin)."""
    (x0, x1), (y0, y1) = region
    placed = 0
    for _ in range(count * 30):
        if placed == count:
            break
        if rng.random() < 0.5:
            r = _u(rng, 0.15, 0.35)
            cx, cy = _u(rng, x0 + r, x1 - r), _u(rng, y0 + r, y1 - r)
            if any(_overlap(((cx, cy), (2 * r, 2 * r)), k) for k in keep_out):
                continue
            if not b.box_clear((cx, cy), (2 * r, 2 * r), margin=0.005):
                continue
            b.circle((cx, cy), r, known=False, label="unknown")
        else:
            lx, ly = _u(rng, 0.3, 0.8), _u(rng, 0.3, 0.6)
            cx, cy = _u(rng, x0 + lx, x1 - lx), _u(rng, y0 + lx, y1 - lx)
            ang = _u(rng, -math.pi / 2, math.pi / 2)
            r = math.hypot(lx, ly) / 2
            if any(_overlap(((cx, cy), (2 * r, 2 * r)), k) for k in keep_out):
                continue
            if not b.box_clear((cx, cy), (2 * r, 2 * r), margin=0.005):
                continue
            b.box((cx, cy), (lx, ly), known=False, label="unknown", angle=ang)
        placed += 1


def _door_keep_out(door: Door, depth=1.3):
    """The approach boxes on both sides of a door [m]: `depth` deep, the door's width plus 0.4."""
    (x, y), w = door.center, door.width + 0.4
    return ((x, y), (w, 2 * depth)) if door.axis == "x" else ((x, y), (2 * depth, w))


def _door_pos(rng, length, margin=0.35):
    """A door (position along a wall of `length` [m], width [m]) at least `margin` from its ends."""
    w = _u(rng, *DOOR_WIDTH)
    return (_u(rng, margin + w / 2, length - margin - w / 2), w)


# --------------------------------------------------------------------------------------------
# Families. Each returns (builder, start pose, goal point, places, extra dict entries).


def _corridor(rng, hall=False):
    """A straight corridor along x, rooms below and above it, one door per room."""
    t = WALL
    wc = _u(rng, *CORRIDOR_WIDTH)
    n = int(rng.integers(2, 4))  # rooms per side
    widths = [[_u(rng, 3.0, 4.5) for _ in range(n)] for _ in range(2)]  # interior widths [m]
    d0, d1 = _u(rng, 3.0, 4.2), _u(rng, 3.0, 4.2)  # room depths below and above [m]
    if hall:  # the last room above is a 6 m x 6 m hall that holds a post patch
        widths[1][-1], d1 = 6.0, 6.0
    inner = max(sum(w) + (len(w) - 1) * t for w in widths)  # the corridor's interior length
    y_c0 = t + d0 + t  # corridor interior from y_c0 to y_c1
    y_c1 = y_c0 + wc
    xmax, ymax = t + inner + t, y_c1 + t + d1 + t
    b = _Builder(((0.0, round(xmax, _ROUND)), (0.0, round(ymax, _ROUND))), _CHAIR)
    b.outer_walls()
    xmax, ymax = b.bounds[0][1], b.bounds[1][1]
    rooms = []
    for side in (0, 1):
        y0, y1 = (t, t + d0) if side == 0 else (y_c1 + t, ymax - t)
        x, doors = t, []
        for i, w in enumerate(widths[side]):
            last = i == len(widths[side]) - 1
            x_end = xmax - t if last else x + w
            dw = _u(rng, *DOOR_WIDTH)
            doors.append((_u(rng, x + dw / 2 + 0.3, x_end - dw / 2 - 0.3), dw))
            rooms.append(((x, x_end), (y0, y1)))
            if not last:  # the partition wall to the next room
                b.wall((x_end + t / 2, y0), (x_end + t / 2, y1))
            x = x_end + t
        y_wall = y_c0 - t / 2 if side == 0 else y_c1 + t / 2
        b.wall((0.0, y_wall), (xmax, y_wall), doors=doors)
    keep = [_door_keep_out(d) for d in b.doors]
    corridor = ((t, xmax - t), (y_c0, y_c1))
    goal_room = len(rooms) - 1 if hall else int(rng.integers(len(rooms)))
    for k, room in enumerate(rooms):
        if not (hall and k == goal_room):
            _furnish(b, rng, room, int(rng.integers(1, 4)), True, keep)
    if hall:
        (hx0, hx1), (hy0, hy1) = rooms[goal_room]
        _post_patch(b, rng, ((hx0 + 1.2, hx1 - 1.2), (hy0 + 1.6, hy1 - 1.6)), b.footprint.width,
                    known_fraction=0.5, keep_out=keep)
    _unknown_things(b, rng, corridor, int(rng.integers(0, 3)), keep_out=keep)
    for k, room in enumerate(rooms):
        if rng.random() < 0.4 and not (hall and k == goal_room):
            _unknown_things(b, rng, room, 1, keep_out=keep)
    if hall:  # beyond the post patch, seen from the door
        (hx0, hx1), (hy0, hy1) = rooms[goal_room]
        goal = _free_goal(b, rng, ((hx0 + 0.8, hx1 - 0.8), (hy1 - 1.3, hy1 - 0.7)))
    else:
        goal = _free_goal(b, rng, _shrink(rooms[goal_room], 0.5))
    if rng.random() < 0.5:
        th = (-0.3, 0.3) if rng.random() < 0.5 else (math.pi - 0.3, math.pi + 0.3)
        start = _free_pose(b, rng, corridor, theta=th, margin=0.4)
    else:
        others = [r for k, r in enumerate(rooms) if k != goal_room]
        start = _free_pose(b, rng, _shrink(others[int(rng.integers(len(others)))], 0.5))
    if start is not None:  # headings in (-pi, pi], the convention
        start = (start[0], start[1], round(math.remainder(start[2], 2 * math.pi), _ROUND))
    places = {f"room {k + 1}": _room_centre(r) for k, r in enumerate(rooms)}
    return b, start, goal, places, {}


def _shrink(region, m):
    (x0, x1), (y0, y1) = region
    return ((x0 + m, x1 - m), (y0 + m, y1 - m))


def _room_centre(region):
    (x0, x1), (y0, y1) = region
    return [round((x0 + x1) / 2, _ROUND), round((y0 + y1) / 2, _ROUND)]


def _turns(rng):
    """An L (two legs) or a U (three legs) corridor from a start room (lower left) to a goal room
    (across the top for an L, upper left for a U); doors at both ends of the corridor."""
    t = WALL
    wc = _u(rng, *CORRIDOR_WIDTH)
    u_shape = bool(rng.random() < 0.5)
    rs, rg = _u(rng, 3.0, 4.0), _u(rng, 3.0, 4.0)  # start room side, goal room depth
    x_sr = t + rs  # start room's interior right edge; its wall's centre line is x_sr + t/2
    x_c0 = x_sr + t  # the corridor's interior starts here
    xa = x_c0 + _u(rng, 6.0, 10.0)  # the corridor's outer (right) interior edge
    yc = t + wc  # the bottom leg's interior top
    if u_shape:
        yt0 = max(t + rs + t + rg + t - wc, yc + t + 1.5) + _u(rng, 0.0, 3.0)  # top leg's bottom
        ymax = yt0 + wc
    else:
        yg = t + max(rs, wc) + _u(rng, 1.5, 5.0)  # the vertical leg's interior top
        ymax = yg + t + rg
    b = _Builder(((0.0, xa + t), (0.0, ymax + t)), _CHAIR)
    b.outer_walls()
    xa, ymax = b.bounds[0][1] - t, b.bounds[1][1] - t

    def door_in(lo, hi):  # a door between lo and hi (an interval along a wall) [m]
        w = _u(rng, *DOOR_WIDTH)
        return w, _u(rng, lo + w / 2 + 0.2, hi - w / 2 - 0.2)

    w, c = door_in(t, t + min(rs, wc))
    b.wall((x_sr + t / 2, t), (x_sr + t / 2, t + rs), doors=[(c - t, w)])
    b.wall((t, t + rs + t / 2), (x_sr + t, t + rs + t / 2))
    b.wall((x_sr, yc + t / 2), (xa - wc, yc + t / 2))  # the bottom leg's inner wall
    rooms = [((t, x_sr), (t, t + rs))]
    if u_shape:
        b.wall((xa - wc - t / 2, yc + t), (xa - wc - t / 2, yt0 - t))  # the right leg's inner wall
        b.wall((x_sr, yt0 - t / 2), (xa - wc, yt0 - t / 2))  # the top leg's inner wall
        gy0 = ymax - rg
        w, c = door_in(yt0, ymax)
        b.wall((x_sr + t / 2, gy0), (x_sr + t / 2, ymax), doors=[(c - gy0, w)])
        b.wall((t, gy0 - t / 2), (x_sr + t, gy0 - t / 2))
        rooms.append(((t, x_sr), (gy0, ymax)))
        legs = [((x_c0, xa), (t, yc)), ((xa - wc, xa), (t, ymax)), ((x_c0, xa), (yt0, ymax))]
    else:
        b.wall((xa - wc - t / 2, yc + t), (xa - wc - t / 2, yg))  # the vertical leg's inner wall
        w, c = door_in(xa - wc, xa)
        b.wall((t, yg + t / 2), (xa, yg + t / 2), doors=[(c - t, w)])
        rooms.append(((t, xa), (yg + t, ymax)))
        legs = [((x_c0, xa), (t, yc)), ((xa - wc, xa), (t, yg))]
    keep = [_door_keep_out(d) for d in b.doors]
    _furnish(b, rng, rooms[0], int(rng.integers(0, 3)), True, keep)
    _furnish(b, rng, rooms[1], int(rng.integers(1, 4)), True, keep)
    for leg in legs:
        _unknown_things(b, rng, leg, int(rng.integers(0, 2)), keep_out=keep)
    goal = _free_goal(b, rng, _shrink(rooms[1], 0.5))
    if rng.random() < 0.5:
        start = _free_pose(b, rng, _shrink(rooms[0], 0.5))
    else:
        start = _free_pose(b, rng, legs[0], theta=(-0.3, 0.3), margin=0.5)
    places = {"start room": _room_centre(rooms[0]), "goal room": _room_centre(rooms[1])}
    return b, start, goal, places, {}


def _rooms(rng):
    """A grid of rooms joined by doors: a random spanning tree plus about a third extra doors."""
    t = WALL
    nx, ny = int(rng.integers(2, 4)), int(rng.integers(2, 4))
    xs = np.concatenate([[t], t + np.cumsum([_u(rng, 3.0, 4.5) + t for _ in range(nx)])])
    ys = np.concatenate([[t], t + np.cumsum([_u(rng, 3.0, 4.5) + t for _ in range(ny)])])
    bounds = ((0.0, round(float(xs[-1]), _ROUND)), (0.0, round(float(ys[-1]), _ROUND)))
    b = _Builder(bounds, _CHAIR)
    b.outer_walls()
    # Rooms (i, j); edges between horizontal and vertical neighbours.
    edges = [((i, j), (i + 1, j)) for i in range(nx - 1) for j in range(ny)]
    edges += [((i, j), (i, j + 1)) for i in range(nx) for j in range(ny - 1)]
    order = rng.permutation(len(edges))
    parent = {(i, j): (i, j) for i in range(nx) for j in range(ny)}

    def find(a):
        while parent[a] != a:
            a = parent[a]
        return a

    doors = set()
    for k in order:
        a, c = edges[k]
        if find(a) != find(c):
            parent[find(a)] = find(c)
            doors.add(k)
        elif rng.random() < 0.33:
            doors.add(k)
    for k, (a, c) in enumerate(edges):
        (i, j), (i2, _) = a, c
        if i2 != i:  # vertical wall at x = xs[i+1] - t/2, spanning room row j
            x = float(xs[i + 1]) - t / 2
            y0, y1 = float(ys[j]), float(ys[j + 1]) - t
            d = [_door_pos(rng, y1 - y0)] if k in doors else []
            b.wall((x, y0), (x, y1), doors=d)
        else:  # horizontal wall at y = ys[j+1] - t/2, spanning room column i
            y = float(ys[j + 1]) - t / 2
            x0, x1 = float(xs[i]), float(xs[i + 1]) - t
            d = [_door_pos(rng, x1 - x0)] if k in doors else []
            b.wall((x0, y), (x1, y), doors=d)
    # Wall crossings: the wall pieces above stop at the crossing points; fill them.
    for i in range(1, nx):
        for j in range(1, ny):
            b.box((float(xs[i]) - t / 2, float(ys[j]) - t / 2), (t, t))
    keep = [_door_keep_out(d) for d in b.doors]
    rooms = {(i, j): ((float(xs[i]), float(xs[i + 1]) - t), (float(ys[j]), float(ys[j + 1]) - t))
             for i in range(nx) for j in range(ny)}
    for r in rooms.values():
        _furnish(b, rng, r, int(rng.integers(1, 4)), True, keep)
        if rng.random() < 0.5:
            _furnish(b, rng, r, 1, False, keep)
        if rng.random() < 0.3:
            _unknown_things(b, rng, r, 1, keep_out=keep)
    names = sorted(rooms)
    s_room = names[int(rng.integers(len(names)))]
    others = [r for r in names if r != s_room]
    g_room = others[int(rng.integers(len(others)))]
    start = _free_pose(b, rng, _shrink(rooms[s_room], 0.4))
    goal = _free_goal(b, rng, _shrink(rooms[g_room], 0.5))
    places = {f"room {i}{j}": _room_centre(r) for (i, j), r in rooms.items()}
    return b, start, goal, places, {}


def _post_patch(b: _Builder, rng, region, width, known_fraction, keep_out=(), tries=40):
    """Posts (0.15 m discs) on a jittered square lattice filling `region` [m], every post's gap to
    its nearest neighbour (edge to edge) within POST_GAP_FACTOR x `width` [m]."""
    (x0, x1), (y0, y1) = region
    lo, hi = POST_GAP_FACTOR[0] * width, POST_GAP_FACTOR[1] * width
    r = POST_DIAMETER / 2
    for _ in range(tries):
        gap = _u(rng, lo, hi)
        pitch = gap + POST_DIAMETER
        jitter = 0.25 * min(gap - lo, hi - gap) + 0.02 * (hi - lo)
        nx = max(1, int((x1 - x0 - POST_DIAMETER) // pitch) + 1)
        ny = max(1, int((y1 - y0 - POST_DIAMETER) // pitch) + 1)
        ox = x0 + r + (x1 - x0 - POST_DIAMETER - (nx - 1) * pitch) / 2
        oy = y0 + r + (y1 - y0 - POST_DIAMETER - (ny - 1) * pitch) / 2
        pts = np.array([(ox + i * pitch, oy + j * pitch) for j in range(ny) for i in range(nx)])
        pts += rng.uniform(-jitter, jitter, pts.shape)
        pts[:, 0] = np.clip(pts[:, 0], x0 + r, x1 - r)
        pts[:, 1] = np.clip(pts[:, 1], y0 + r, y1 - r)
        pts = np.round(pts, _ROUND)
        if len(pts) > 1:
            d = np.hypot(*(pts[:, None, :] - pts[None, :, :]).transpose(2, 0, 1))
            np.fill_diagonal(d, np.inf)
            nearest = d.min(axis=1) - POST_DIAMETER
            if nearest.min() < lo or nearest.max() > hi:
                continue
        known = rng.random(len(pts)) < known_fraction
        for p, k in zip(pts, known):
            if any(_overlap(((p[0], p[1]), (2 * r, 2 * r)), q) for q in keep_out):
                continue
            b.circle((p[0], p[1]), r, known=bool(k), label="post" if k else "unknown")
        return gap
    raise RuntimeError("no post lattice met the gap range")  # pragma: no cover (40 tries)


def _posts(rng, robot=False):
    """The field spans the room's whole width (walls along its two long sides), so that the way
    from the start zone to the goal zone leads through the posts, not round them."""
    t = WALL
    field = 4.5
    margin = 1.0 if robot else 2.0  # room to start and stop before and after the field [m]
    fp = (cn.Footprint.rectangle(length=ROBOT["length"], width=ROBOT["width"],
                                 offset=ROBOT["offset"]) if robot else _CHAIR)
    b = _Builder(((0.0, field + 2 * margin + 2 * t), (0.0, field + 2 * t)), fp)
    b.outer_walls(known=not robot)
    f0 = t + margin
    _post_patch(b, rng, ((f0, f0 + field), (t, t + field)), fp.width,
                known_fraction=0.0 if robot else 0.7)
    yr = (t + 0.3, t + field - 0.3)
    start = _free_pose(b, rng, ((t + 0.3 * margin, f0 - 0.4 * margin), yr), theta=(-0.4, 0.4))
    goal = _free_goal(b, rng, ((f0 + field + 0.4 * margin, f0 + field + 0.7 * margin), yr))
    extra = {}
    if robot:
        extra = {
            "chair": {
                "footprint": {"type": "rectangle", "length": ROBOT["length"],
                              "width": ROBOT["width"], "offset": ROBOT["offset"]},
                "limits": {"max_linear_velocity": ROBOT["max_linear_velocity"]},
            },
            "sensor": {"field_of_view": ROBOT["field_of_view"], "max_range": ROBOT["max_range"]},
        }
    return b, start, goal, {}, extra


_GENERATORS = {
    "corridor": lambda rng, **kw: _corridor(rng),
    "turns": lambda rng, **kw: _turns(rng),
    "rooms": lambda rng, **kw: _rooms(rng),
    "posts": lambda rng, robot=False, **kw: _posts(rng, robot=robot),
    "mix": lambda rng, **kw: _corridor(rng, hall=True),
}


@dataclasses.dataclass
class GeneratedWorld:
    """A generated world: its scenario dict, the scenario, and what the generator laid out."""

    family: str
    seed: int
    data: Dict[str, Any]  #: the scenario file's content (the YAML schema)
    scenario: Scenario
    doors: List[Door]  #: doors as built (centre, wall axis, clear width [m])


def _check_family(family: str) -> None:
    if family not in _GENERATORS:
        raise ValueError(f"unknown world family {family!r} (expected {', '.join(FAMILIES)})")


def _check_seed(seed: Any) -> int:
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    return int(seed)


def _build(family: str, seed: int, robot: bool, name: Optional[str]):
    _check_family(family)
    seed = _check_seed(seed)
    rng = np.random.default_rng(seed)
    b, start, goal, places, extra = _GENERATORS[family](rng, robot=robot)
    if start is None or goal is None:  # furniture left no free pose: the world is not usable
        raise _Unusable(f"{family} seed {seed}: no free {'start' if start is None else 'goal'}")
    variant = "-robot" if robot else ""
    data: Dict[str, Any] = {
        "name": name or f"{family}{variant}-{seed}",
        "description": f"generated: chairnav.worlds {family}{variant}, seed {seed}",
        "world": {"bounds": [list(b.bounds[0]), list(b.bounds[1])], "resolution": RESOLUTION},
        "obstacles": b.obstacles,
        "start": {"x": start[0], "y": start[1], "theta": start[2]},
        "goal": [goal[0], goal[1]],
    }
    if places:
        data["places"] = places
    data.update(extra)
    return data, b.doors


class _Unusable(Exception):
    """A draw of the generator left no free start or goal (the suites draw again)."""


def to_yaml_dict(family: str, seed: int, robot: bool = False, name: Optional[str] = None) -> dict:
    """The scenario file content of a generated world: plain lists, dicts, floats and strings.

    Parameters
    ----------
    family
        One of :data:`FAMILIES`.
    seed
        Non-negative integer; the same (family, seed, robot) gives the same dict, bit for bit.
    robot
        ``posts`` only: the field test's small robot instead of the chair.
    name
        The scenario's name (default ``"{family}-{seed}"``).

    Raises
    ------
    ValueError
        An unknown family, a bad seed, or a draw that left no free start or goal.
    """
    try:
        return _build(family, seed, robot, name)[0]
    except _Unusable as e:
        raise ValueError(str(e)) from None


def generate_world(family: str, seed: int, robot: bool = False,
                   name: Optional[str] = None) -> GeneratedWorld:
    """A generated world with its scenario and door layout; see :func:`to_yaml_dict`."""
    try:
        data, doors = _build(family, seed, robot, name)
    except _Unusable as e:
        raise ValueError(str(e)) from None
    scn = scenario_from_dict(data, source=f"<chairnav.worlds {data['name']}>")
    return GeneratedWorld(family, int(seed), data, scn, doors)


def generate(family: str, seed: int, robot: bool = False, name: Optional[str] = None) -> Scenario:
    """The :class:`Scenario` of a generated world; see :func:`to_yaml_dict`."""
    return generate_world(family, seed, robot, name).scenario


def _flow(value) -> str:
    """`value` as one line of YAML (flow style, keys in their order)."""
    return yaml.safe_dump(value, default_flow_style=True, sort_keys=False, width=10**6,
                          explicit_end=False).strip().removesuffix("\n...").strip()


def write_yaml(path: Union[str, Path], family: str, seed: int, robot: bool = False,
               name: Optional[str] = None) -> Path:
    """Write a generated world as a scenario file that :func:`chairnav.load_scenario` reads.

    Returns the path written.
    """
    path = Path(path)
    data = to_yaml_dict(family, seed, robot=robot, name=name)
    parts = [f"# {data['description']}\n"]
    for key, value in data.items():
        if key == "obstacles":  # one obstacle a line, as in the shipped scenario files
            parts.append("obstacles:\n")
            parts += [f"  - {_flow(o)}\n" for o in value]
        elif isinstance(value, (dict, list)):
            parts.append(yaml.safe_dump({key: value}, sort_keys=False, default_flow_style=None,
                                        width=100))
        else:
            parts.append(f"{key}: {_flow(value)}\n")
    path.write_text("".join(parts))
    return path


# --------------------------------------------------------------------------------------------
# The solvability oracle.


@dataclasses.dataclass
class OracleResult:
    """What :func:`check_solvable` established about one scenario."""

    necessary: bool  #: the necessary conditions hold (False proves the scenario unsolvable)
    sufficient: bool  #: a rotate-and-drive certificate was found (True proves it solvable)
    reason: str
    #: the certificate: axle positions [m] from the start to the goal; the chair turns on the spot
    #: at each and drives straight between them. None without one.
    path: Optional[List[Tuple[float, float]]] = None
    expansions: int = 0  #: search nodes expanded by the sufficient check

    @property
    def solvable(self) -> bool:
        return self.sufficient


def _with_bounds_walls(world: cn.World, bounds) -> cn.World:
    """A copy of `world` with 1 m walls just outside `bounds`: leaving the map is a collision."""
    w = copy.copy(world)
    (x0, x1), (y0, y1) = bounds
    cx, cy, lx, ly = (x0 + x1) / 2, (y0 + y1) / 2, x1 - x0 + 2, y1 - y0 + 2
    w.add_box(center=(cx, y0 - 0.5), size=(lx, 1.0))
    w.add_box(center=(cx, y1 + 0.5), size=(lx, 1.0))
    w.add_box(center=(x0 - 0.5, cy), size=(1.0, ly))
    w.add_box(center=(x1 + 0.5, cy), size=(1.0, ly))
    return w


def _necessary_grid(world, bounds, radius, resolution):
    """Cells that only hold points closer than `radius` [m] to an obstacle (an under-estimate of
    the c-space obstacle, so that its free cells over-estimate where a disc of `radius` fits).

    from_world blocks every cell an obstacle overlaps (at most a cell's diagonal beyond it), and
    inflated(r) blocks cells whose centre is within r of a blocked cell's square; a point of such a
    cell lies within r + 1.5 * diagonal of an obstacle. Inflating by radius - 1.5 * diagonal (less
    a hair) therefore blocks only cells where the disc cannot be.
    """
    grid = cn.OccupancyGrid.from_world(world, bounds=bounds, resolution=resolution,
                                       known_only=False)
    r = radius - 1.5 * math.sqrt(2.0) * resolution - 1e-9
    return grid.inflated(r) if r > 0 else grid


def _grid_reaches(grid, a, b, b_radius=0.0) -> bool:
    """An 8-connected path of free cells from the cell of point a to that of point b [m]; with
    `b_radius` > 0 every cell within b_radius (+ half a diagonal) of b counts as b's (unblocked)."""
    blocked = grid.blocked
    res = grid.resolution
    ca, cb = grid.world_to_cell(tuple(a)), grid.world_to_cell(tuple(b))
    for c in (ca, cb):
        if not grid.in_bounds(c):
            return False
    if b_radius > 0:
        rows, cols = np.indices(blocked.shape)
        ox, oy = grid.origin[0], grid.origin[1]
        d = np.hypot(ox + (cols + 0.5) * res - b[0], oy + (rows + 0.5) * res - b[1])
        blocked[d <= b_radius + res * math.sqrt(0.5)] = False
    if blocked[ca] or blocked[cb]:
        return False
    path, _ = cn.astar(blocked, ca, cb)
    return bool(path)


def _bfs_distance(free: np.ndarray, goal: Tuple[int, int]) -> np.ndarray:
    """Steps (8-connected, Chebyshev) from `goal` over `free` cells; inf where unreachable. A
    numpy wavefront: one dilation per step."""
    dist = np.full(free.shape, np.inf)
    if not free[goal]:
        return dist
    frontier = np.zeros(free.shape, dtype=bool)
    frontier[goal] = True
    seen = frontier.copy()
    d = 0
    while frontier.any():
        dist[frontier] = d
        g = frontier.copy()
        g[1:] |= frontier[:-1]
        g[:-1] |= frontier[1:]
        h = g.copy()
        h[:, 1:] |= g[:, :-1]
        h[:, :-1] |= g[:, 1:]
        frontier = h & free & ~seen
        seen |= frontier
        d += 1
    return dist


#: Lattice directions of the rotate-and-drive search, integer steps (dx, dy) so that rays stay on
#: the lattice: the 16 with max(|dx|, |dy|) <= 2, and shallow ones, (k, +-1) and (+-1, k) for
#: k = 3, 4, 6, 8 (18, 14, 9.5 and 7 degrees off an axis), without which a chair could not
#: certify a gentle lane change past an obstacle in a corridor (a turn on the spot there would
#: swing its front into the wall). 48 in all.
_DIRECTIONS = sorted(
    {(dx // math.gcd(dx, dy), dy // math.gcd(dx, dy))
     for dx in range(-2, 3) for dy in range(-2, 3) if (dx, dy) != (0, 0)}
    | {(sx * a, sy * b) for k in (3, 4, 6, 8) for a, b in ((k, 1), (1, k))
       for sx in (1, -1) for sy in (1, -1)},
    key=lambda d: math.atan2(d[1], d[0]),
)


class _Certifier:
    """Rotate-and-drive search on the true world with exact FCL checks (see check_solvable)."""

    def __init__(self, scn, step, max_expansions, margin):
        self.world = _with_bounds_walls(scn.world, scn.bounds)
        self.fp = _grown(scn.footprint, margin)
        self.rect = self.fp.shape == cn.Footprint.Shape.RECTANGLE
        self.reach = self.fp.bounding_radius  # [m] the farthest footprint point from the axle
        self.step = step
        self.max_expansions = max_expansions
        self.goal = (float(scn.goal[0]), float(scn.goal[1]))
        self.tolerance = _goal_tolerance(scn)
        self.start = scn.start
        self.calls = 0
        # Guidance only (never part of the proof): steps to the goal on a 0.1 m grid inflated by
        # half the width, so the search tries the way that the chair's body fits first.
        res = 0.1
        g = cn.OccupancyGrid.from_world(scn.world, bounds=scn.bounds, resolution=res,
                                        known_only=False)
        half = self.fp.width / 2 if self.rect else self.fp.radius
        self.guide_grid = g
        free = ~g.inflated(max(half - res, 0.0)).blocked
        cg = g.world_to_cell(self.goal)
        self.guide = _bfs_distance(free, cg) if g.in_bounds(cg) else np.full(free.shape, np.inf)

    def heuristic(self, p) -> float:
        c = self.guide_grid.world_to_cell(p)
        d = self.guide[c] if self.guide_grid.in_bounds(c) else np.inf
        e = math.hypot(p[0] - self.goal[0], p[1] - self.goal[1])
        return (d * 0.1 if np.isfinite(d) else 1e3 + e)

    def clearance(self, p, theta) -> float:
        self.calls += 1
        return self.world.clearance(self.fp, cn.Pose2(p[0], p[1], theta))

    def drive_free(self, p, theta, d) -> bool:
        """The footprint sweeps no obstacle driving straight ahead d [m] from (p, theta): the
        swept area of a rectangle along its own axis is one longer rectangle; of a disc, a
        stadium (a rectangle and two discs)."""
        self.calls += 1
        pose = cn.Pose2(p[0], p[1], theta)
        if self.rect:
            swept = cn.Footprint.rectangle(length=self.fp.length + d, width=self.fp.width,
                                           offset=self.fp.offset + d / 2)
            return not self.world.collides(swept, pose)
        r = self.fp.radius
        end = cn.Pose2(p[0] + d * math.cos(theta), p[1] + d * math.sin(theta), theta)
        band = cn.Footprint.rectangle(length=d, width=2 * r, offset=d / 2)
        return not (self.world.collides(self.fp, pose) or self.world.collides(self.fp, end)
                    or (d > 0 and self.world.collides(band, pose)))

    def turn(self, p, theta, sign, limit=2 * math.pi, max_calls=40) -> float:
        """How far [rad] the chair can turn on the spot at p from theta (sign +1: counter-
        clockwise), up to `limit`. Conservative advancement: turning by delta moves no footprint
        point more than reach * delta, so a clearance c certifies the next c / reach radians."""
        done = 0.0
        for _ in range(max_calls):
            c = self.clearance(p, theta + sign * done)
            if c <= 1e-3:
                break
            done += c / self.reach
            if done >= limit:
                return limit
        return done

    def longest_drive(self, p, theta, unit, max_steps) -> int:
        """The most whole `unit` [m] steps the chair can drive straight ahead from (p, theta)."""
        lo, hi = 0, 1
        while hi <= max_steps and self.drive_free(p, theta, hi * unit):
            lo, hi = hi, hi * 2
        hi = min(hi, max_steps + 1)
        while hi - lo > 1:  # lo is free, hi is not (or beyond max_steps)
            mid = (lo + hi) // 2
            if self.drive_free(p, theta, mid * unit):
                lo = mid
            else:
                hi = mid
        return lo

    def search(self):
        h = self.step
        (x0, x1), (y0, y1) = self.guide_grid.bounds
        max_steps = int(math.hypot(x1 - x0, y1 - y0) / h) + 1
        p0 = (self.start.x, self.start.y)
        th0 = self.start.theta
        # A node: an axle position reached with a heading; positions are keyed on the lattice
        # p0 + h * Z^2 (or, for stops on the first straight drive, its own lattice).
        parent: Dict[Any, Any] = {}
        turned: Dict[Any, List[Tuple[float, float]]] = {}  # position key -> certified arcs
        heap: List[Tuple[float, int, Any, Tuple[float, float], float]] = []
        counter = 0
        start_key = (0, 0, 0)
        parent[(start_key, th0)] = None
        heapq.heappush(heap, (self.heuristic(p0), counter, start_key, p0, th0))
        # The first straight drive, along the start heading (a turn on the spot may be blocked).
        n0 = self.longest_drive(p0, th0, h, max_steps)
        for m in range(1, n0 + 1):
            q = (p0[0] + m * h * math.cos(th0), p0[1] + m * h * math.sin(th0))
            key = (m, 0, 0)
            parent[(key, th0)] = ((start_key, th0), p0)
            counter += 1
            heapq.heappush(heap, (self.heuristic(q), counter, key, q, th0))
        expansions = 0
        while heap and expansions < self.max_expansions:
            _, _, key, p, th = heapq.heappop(heap)
            arcs = turned.setdefault(key, [])
            if any(_in_arc(th, a) for a in arcs):
                continue  # turning here from th reaches nothing new
            expansions += 1
            ccw = self.turn(p, th, +1)
            cw = self.turn(p, th, -1, limit=2 * math.pi - ccw) if ccw < 2 * math.pi else 0.0
            arc = (th - cw, th + ccw)
            arcs.append(arc)
            here = (key, th)
            # Straight to the goal when its bearing is in reach.
            gx, gy = self.goal[0] - p[0], self.goal[1] - p[1]
            dg = math.hypot(gx, gy)
            bearing = math.atan2(gy, gx)
            if dg < self.tolerance:
                return self._path(parent, here, p, None), expansions
            # Within the goal tolerance is arrival (the Navigator's rule), so drive just so far.
            need = dg - 0.999 * self.tolerance
            if _in_arc(bearing, arc) and self.drive_free(p, bearing, need):
                end = (p[0] + need * math.cos(bearing), p[1] + need * math.sin(bearing))
                return self._path(parent, here, p, end), expansions
            for dx, dy in _DIRECTIONS:
                phi = math.atan2(dy, dx)
                if not _in_arc(phi, arc):
                    continue
                unit = h * math.hypot(dx, dy)
                n = self.longest_drive(p, phi, unit, max_steps)
                for m in range(1, n + 1):
                    nk = (key[0], key[1] + m * dx, key[2] + m * dy)
                    if (nk, phi) in parent:
                        continue
                    q = (p[0] + m * dx * h, p[1] + m * dy * h)
                    parent[(nk, phi)] = (here, p)
                    counter += 1
                    heapq.heappush(heap, (self.heuristic(q), counter, nk, q, phi))
        return None, expansions

    def _path(self, parent, node, p, end):
        pts = [p] if end is None else [end, p]
        while parent.get(node) is not None:
            node, q = parent[node]
            pts.append(q)
        pts.reverse()
        # Merge collinear stops (stops along one straight drive).
        out = [pts[0]]
        for a, b in zip(pts[1:], pts[2:] + [None]):
            if b is not None:
                u = (a[0] - out[-1][0], a[1] - out[-1][1])
                v = (b[0] - a[0], b[1] - a[1])
                if abs(u[0] * v[1] - u[1] * v[0]) < 1e-9 and u[0] * v[0] + u[1] * v[1] > 0:
                    continue
            out.append(a)
        return [(round(x, 6), round(y, 6)) for x, y in out]


def _grown(fp, margin: float):
    """`fp` grown by `margin` [m] on every side (a rectangle keeps its square corners, a superset
    of the points within `margin` of it)."""
    if margin <= 0:
        return fp
    if fp.shape == cn.Footprint.Shape.RECTANGLE:
        return cn.Footprint.rectangle(length=fp.length + 2 * margin, width=fp.width + 2 * margin,
                                      offset=fp.offset)
    return cn.Footprint.circle(fp.radius + margin)


def _goal_tolerance(scn) -> float:
    """The Navigator's arrival radius for this scenario [m]."""
    tol = (getattr(scn, "navigator", None) or {}).get("goal_tolerance")
    return float(tol) if tol is not None else cn.NavigatorParams().goal_tolerance


def _in_arc(angle, arc) -> bool:
    """`angle` [rad] lies in the closed arc (lo, hi) [rad], hi - lo <= 2 pi, modulo 2 pi."""
    lo, hi = arc
    if hi - lo >= 2 * math.pi - 1e-12:
        return True
    return (angle - lo) % (2 * math.pi) <= hi - lo + 1e-12


#: The clearance [m] a certified motion keeps from every obstacle: the footprint search's sweep
#: margin, the least the Navigator's planners keep (a motion that needs less, such as a jamb
#: passed at 0.6 mm, exists on paper but not for a chair whose map and pose are off by
#: centimetres).
ORACLE_MARGIN = cn.FootprintSearchParams().sweep_margin


def check_solvable(scn: Scenario, step: float = 0.1, max_expansions: int = 2500,
                   resolution: Optional[float] = None,
                   margin: float = ORACLE_MARGIN) -> OracleResult:
    """Whether the chair can get from the start pose to the goal in the TRUE world (known and
    unknown obstacles), never reversing: a necessary check, then a sufficient one.

    **Necessary** (a failure proves that no motion exists). The footprint holds two discs at all
    times: the disc of half its width about its own centre (``offset`` ahead of the axle) and the
    largest disc about the axle (radius: the axle's distance to the nearest edge; for the default
    chair 0.25 m). On a grid of the true world (``resolution``, default the finer of 0.025 m and
    the scenario's), each disc's centre must find an 8-connected path of cells in which it can
    lie: the axle disc from the start to the goal, the body disc from the start to some point
    ``offset`` from the goal. The grid under-estimates the obstacles (see ``_necessary_grid``),
    so a missing path is a proof, not a discretisation artefact. It says nothing about turning:
    a chair that fits a corridor lengthwise may still be unable to turn into a door.

    **Sufficient** (success proves that a motion exists). A search for a *rotate-and-drive*
    path: the axle stops at points of a ``step`` lattice (through the start), turns on the spot
    there and drives straight, forward, to the next stop or to the goal, in one of 48 lattice
    directions (every 45 degrees and between, down to 7 degrees off an axis) or straight at the
    goal (arrival: within the Navigator's goal tolerance). Every turn is certified by
    conservative advancement with exact FCL clearances (turning by delta moves no point of the
    footprint further than ``bounding_radius * delta``), every straight drive by one exact FCL
    collision test of the rectangle the footprint sweeps; the world's bounds count as walls.
    The search moves the footprint grown by ``margin`` on every side, so each step of the
    certificate keeps at least ``margin`` from every obstacle for the exact footprint, and a
    differential drive can execute it within any velocity and acceleration limits (it stops
    before each turn, and never reverses). Failing to find one (the search space is finite and
    capped at ``max_expansions``) proves nothing: a chair that turns while it drives, or stops
    off the lattice, may still get through.

    What "solvable" does not say: it is solvability with the whole true map known from the
    start. The Navigator learns the unknown obstacles only when its sensor sees them, and a chair
    that never reverses can drive into a pocket it cannot turn out of before it sees the
    obstacle that closes it; and solvable means *some* motion exists, not that D* Lite and a
    local planner will find it (the global planner inflates the perceived grid by half the width
    plus a margin, at the scenario's resolution, which may close a gap that the chair fits).

    Parameters
    ----------
    scn
        The scenario (its world, bounds, footprint, start pose and goal point).
    step
        Lattice spacing of the sufficient search [m].
    max_expansions
        Cap on the sufficient search's expanded stops.
    resolution
        Cell size of the necessary check [m].
    margin
        Clearance [m] the sufficient check's motion keeps from every obstacle (default
        :data:`ORACLE_MARGIN`, 0.02 m, the Navigator's sweep margin; 0: contact allowed). The
        necessary check is of the exact footprint, so its proofs hold for every margin.

    Returns
    -------
    OracleResult
        ``necessary``, ``sufficient``, a ``reason`` naming which held, and the certificate.
    """
    fp = scn.footprint
    res = resolution or min(0.025, scn.resolution)
    world = _with_bounds_walls(scn.world, scn.bounds)
    start = (scn.start.x, scn.start.y)
    goal = (float(scn.goal[0]), float(scn.goal[1]))
    if world.collides(fp, scn.start):
        return OracleResult(False, False, "necessary: the start pose collides")
    if fp.shape == cn.Footprint.Shape.RECTANGLE:
        axle_r = min(fp.width / 2, fp.offset + fp.length / 2, fp.length / 2 - fp.offset)
        body_r, offset = min(fp.width, fp.length) / 2, fp.offset
    else:
        axle_r, body_r, offset = fp.radius, fp.radius, 0.0
    if axle_r > 0:
        if not _grid_reaches(_necessary_grid(world, scn.bounds, axle_r, res), start, goal):
            return OracleResult(
                False, False,
                f"necessary fails: the disc of {axle_r:.3g} m about the axle (inside the footprint)"
                f" finds no way from the start to the goal on the true map")
    body_start = (start[0] + offset * math.cos(scn.start.theta),
                  start[1] + offset * math.sin(scn.start.theta))
    body_grid = _necessary_grid(world, scn.bounds, body_r, res)
    if not _grid_reaches(body_grid, body_start, goal, b_radius=offset):
        return OracleResult(
            False, False,
            f"necessary fails: the footprint's inscribed disc ({body_r:.3g} m) finds no way from"
            f" the start to within {offset:.3g} m of the goal on the true map")
    if not math.isfinite(margin) or margin < 0:
        raise ValueError(f"margin: must be finite and >= 0 [m], got {margin!r}")
    cert = _Certifier(scn, step, max_expansions, margin)
    path, expansions = cert.search()
    if path is None:
        return OracleResult(
            True, False,
            f"undecided: necessary holds (inscribed discs connect); no rotate-and-drive path "
            f"keeping {margin:g} m clear in {expansions} expansions (step {step:g} m)", None,
            expansions)
    return OracleResult(
        True, True,
        f"sufficient: a rotate-and-drive path of {len(path) - 1} straight drives keeping "
        f"{margin:g} m clear ({expansions} expansions, {cert.calls} FCL queries); necessary holds", path, expansions)


def solvable(scn: Scenario, **kwargs: Any) -> Tuple[bool, str]:
    """``(True, reason)`` when :func:`check_solvable` proves the scenario solvable, else
    ``(False, reason)`` — the reason says whether that is a proof of the contrary (the
    necessary check failed) or undecided. See :func:`check_solvable` for what each part proves."""
    r = check_solvable(scn, **kwargs)
    return r.sufficient, r.reason


# --------------------------------------------------------------------------------------------
# Named suites.

#: Base suites: name -> (size, family of world i). Seeds derive from (suite name, index, draw).
_BASE_SUITES = {
    "doors-200": (200, lambda i: (("corridor", "turns", "rooms")[i % 3], False)),
    # Every fourth clutter world is the field test's small robot (no prior map).
    "clutter-200": (200, lambda i: ("posts", i % 4 == 3)),
    "mix-100": (100, lambda i: ("mix", False)),
}
_MAX_DRAWS = 25  # draws per suite slot before giving up (never reached in practice)


def suite_seed(name: str, index: int, draw: int = 0) -> int:
    """The seed of world `index` of suite `name` at its `draw`-th attempt: the first 8 bytes of
    SHA-256 of ``"name/index/draw"``, so suites are the same on every machine and Python."""
    digest = hashlib.sha256(f"{name}/{index}/{draw}".encode()).digest()
    return int.from_bytes(digest[:8], "little") >> 1  # < 2**63


#: Why a draw was left out of a suite, as :func:`suite_rejections` names it.
REJECTION_KINDS = ("no free start or goal", "proved unsolvable", "undecided")


@functools.lru_cache(maxsize=None)
def _slot(name: str, index: int):
    """World `index` of base suite `name`: the first draw that generates and that the oracle
    proves solvable; returns (world id, family, scenario, rejected draws per REJECTION_KINDS)."""
    size, family_of = _BASE_SUITES[name]
    family, robot = family_of(index)
    variant = "-robot" if robot else ""
    wid = f"{name}/{index:03d}"
    rejected = [0, 0, 0]
    for draw in range(_MAX_DRAWS):
        seed = suite_seed(name, index, draw)
        try:
            scn = generate(family, seed, robot=robot, name=f"{wid} {family}{variant}")
        except ValueError:
            rejected[0] += 1
            continue
        r = check_solvable(scn)
        if r.sufficient:
            return wid, family + variant, scn, tuple(rejected)
        rejected[1 if not r.necessary else 2] += 1
    raise RuntimeError(f"suite {name}: no solvable world for slot {index} in {_MAX_DRAWS} draws")


def _members(name: str) -> List[Tuple[str, int]]:
    """(base suite, index) of every world of a suite."""
    if name in _BASE_SUITES:
        return [(name, i) for i in range(_BASE_SUITES[name][0])]
    if name == "mixed-400":  # doors and clutter, interleaved
        return [m for i in range(200) for m in (("doors-200", i), ("clutter-200", i))]
    if name == "smoke-20":
        # Four of each family from the start of the base suites (clutter-200/003 is the robot).
        return ([("doors-200", i) for i in range(12)] + [("clutter-200", i) for i in range(4)]
                + [("mix-100", i) for i in range(4)])
    raise ValueError(f"unknown suite {name!r} (suites: {', '.join(suite_names())})")


def suite_names() -> List[str]:
    """Names of the world suites."""
    return ["smoke-20", "doors-200", "clutter-200", "mix-100", "mixed-400"]


def suite(name: str, limit: Optional[int] = None) -> List[Tuple[str, str, Scenario]]:
    """The worlds of a named suite: (world id, family, scenario), every one proved solvable by
    :func:`solvable` (draws it could not prove are replaced by the slot's next draw; see
    :func:`suite_rejections`). Family names: ``corridor``, ``turns``, ``rooms``, ``posts``,
    ``posts-robot`` and ``mix``.

    Suites: ``doors-200`` (corridor, turns, rooms in turn), ``clutter-200`` (posts; every fourth
    the field test's robot), ``mix-100``, ``mixed-400`` (doors-200 and clutter-200 interleaved)
    and ``smoke-20`` (the first 12 of doors-200, 4 of clutter-200, 4 of mix-100). World i of a
    suite is the same on every machine (seeds: :func:`suite_seed`). Worlds are generated and
    proved on first use and cached for the process: the scenarios are shared, do not change them.

    Parameters
    ----------
    name
        One of :func:`suite_names`.
    limit
        Only the first `limit` worlds (the oracle then runs only for those).
    """
    members = _members(name)
    if limit is not None:
        if isinstance(limit, bool) or not isinstance(limit, int) or limit < 0:
            raise ValueError(f"limit must be a non-negative integer, got {limit!r}")
        members = members[:limit]
    return [_slot(base, i)[:3] for base, i in members]


def _family_name(base: str, index: int) -> str:
    family, robot = _BASE_SUITES[base][1](index)
    return family + ("-robot" if robot else "")


def suite_ids(name: str, limit: Optional[int] = None) -> List[Tuple[str, str]]:
    """(world id, family) of every world of a suite, in :func:`suite`'s order, without
    generating or proving any world (a slot's family depends on its index only)."""
    members = _members(name)[: limit if limit is not None else None]
    return [(f"{base}/{i:03d}", _family_name(base, i)) for base, i in members]


def world(world_id: str) -> Scenario:
    """One world of a suite by its id (``"doors-200/007"``): it generates and proves only that
    slot's draws, so a worker process can rebuild one world without the whole suite.

    Raises
    ------
    ValueError
        An id that names no world of the base suites (``doors-200``, ``clutter-200``,
        ``mix-100``); the worlds of ``smoke-20`` and ``mixed-400`` carry their base suite's ids.
    """
    base, _, index = str(world_id).rpartition("/")
    if base not in _BASE_SUITES or not index.isdigit() or int(index) >= _BASE_SUITES[base][0]:
        raise ValueError(
            f"no world {world_id!r} (ids are BASE/INDEX with BASE one of "
            f"{', '.join(_BASE_SUITES)} and INDEX below its size, e.g. 'doors-200/007')")
    return _slot(base, int(index))[2]


def suite_rejections(name: str, limit: Optional[int] = None,
                     detail: bool = False) -> Dict[str, Any]:
    """Draws left out of the worlds :func:`suite` returns for the same arguments, per family.

    Parameters
    ----------
    name, limit
        As for :func:`suite`.
    detail
        False: one count per family. True: per family, a dict of counts by
        :data:`REJECTION_KINDS` (a draw with no free start or goal; one the necessary check
        proved unsolvable; one neither check decided).
    """
    out: Dict[str, List[int]] = {}
    members = _members(name)[: limit if limit is not None else None]
    for base, i in members:
        _, family, _, rejected = _slot(base, i)
        acc = out.setdefault(family, [0, 0, 0])
        for k, n in enumerate(rejected):
            acc[k] += n
    if detail:
        return {f: dict(zip(REJECTION_KINDS, v)) for f, v in out.items()}
    return {f: sum(v) for f, v in out.items()}


# --------------------------------------------------------------------------------------------
# Running a suite: what `chairnav run SUITE` and benchmarks/bench_suites.py print.

#: Every status a run can end with (the Navigator's), in table order.
STATUSES = ("reached", "collision", "no_path", "stuck", "timeout")


def run_suite(name: str, planners: Tuple[str, ...] = ("pso",), limit: Optional[int] = None,
              max_time: float = 120.0, seed: int = 0, baseline_limit: Optional[int] = None,
              progress=None, navigator: Optional[Dict[str, Any]] = None) -> List[Dict[str, Any]]:
    """Simulate every world of a suite with each planner; one record per run.

    Parameters
    ----------
    name
        A suite (:func:`suite_names`).
    planners
        Local planner names (``chairnav.simulate.PLANNERS``).
    limit
        Only the first `limit` worlds.
    max_time
        Simulated time per run [s].
    seed
        Seed of every run.
    baseline_limit
        Planners other than ``"pso"`` run only the first `baseline_limit` of those worlds.
    progress
        Called with each record as it is made (for printing), or None.
    navigator
        NavigatorParams fields for every run (e.g. ``{"cost_weight": 0.0}``), or None.

    Returns
    -------
    list of dict
        world, family, planner, status, reason, duration [s], goal_distance [m] (axle to goal
        at the end), path_length [m], replans, safety_stops, min_clearance [m], initial_path
        [cells], moved_last_20s [m] (about 0 when the chair froze), wall [s].
    """
    from .simulate import simulate  # here: simulate imports nothing of this module's

    members = suite(name, limit=limit)
    rows: List[Dict[str, Any]] = []
    for p in planners:
        subset = members if p == "pso" or baseline_limit is None else members[:baseline_limit]
        for wid, family, scn in subset:
            run = simulate(scn, planner=p, seed=seed, max_time=max_time,
                           navigator=dict(navigator or {}))
            gx, gy = run.goal
            row = {
                "world": wid, "family": family, "planner": p, "status": run.status,
                "reason": getattr(run, "reason", ""),
                "duration": round(float(run.metrics["duration"]), 2),
                "goal_distance": round(math.hypot(run.x[-1] - gx, run.y[-1] - gy), 3),
                "path_length": round(float(run.metrics["path_length"]), 2),
                "replans": len(run.replans),
                "safety_stops": int(run.metrics["safety_stops"]),
                "min_clearance": round(float(np.min(run.clearance)), 3),
                "initial_path": len(run.initial_path),
                # How far the axle moved in the run's last 20 s: ~0 for a chair that froze.
                "moved_last_20s": round(_moved_since(run, run.t[-1] - 20.0), 3),
                "wall": round(run.wall_time, 2),
            }
            rows.append(row)
            if progress is not None:
                progress(row)
    return rows


def _moved_since(run, t0: float) -> float:
    """Path length of the axle from time t0 [s] to the end of a run [m]."""
    k = run.t >= t0
    return float(np.hypot(np.diff(run.x[k]), np.diff(run.y[k])).sum())


def rates_table(rows: List[Dict[str, Any]], planners: Optional[Tuple[str, ...]] = None) -> str:
    """Status rates [%] per (family, planner) and per planner over all families, as text."""
    if planners is None:
        planners = tuple(dict.fromkeys(r["planner"] for r in rows))
    groups: Dict[Tuple[str, str], List[str]] = {}
    for r in rows:
        groups.setdefault((r["family"], r["planner"]), []).append(r["status"])
        groups.setdefault(("all", r["planner"]), []).append(r["status"])
    families = sorted({r["family"] for r in rows}) + ["all"]
    head = f"{'family':12s} {'planner':15s} {'n':>4s} " + " ".join(f"{s:>9s}" for s in STATUSES)
    lines = [head, "-" * len(head)]
    for fam in families:
        for p in planners:
            st = groups.get((fam, p))
            if st:
                cells = " ".join(f"{100.0 * st.count(s) / len(st):8.0f}%" for s in STATUSES)
                lines.append(f"{fam:12s} {p:15s} {len(st):4d} {cells}")
    return "\n".join(lines)
