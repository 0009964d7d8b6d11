"""rosbag2 recording of simulated runs, and the reader side that replay will use.

:func:`record_run` writes a :class:`chairnav.Run` as a ROS 2 bag (rosbag2 directory: metadata.yaml
plus one MCAP or sqlite3 storage file) that Foxglove, RViz (through ``ros2 bag play``) and any
rosbag2 tool opens: ROS 2 Humble message types, CDR serialisation, MCAP storage by default.

Topics (one message per control step unless said otherwise; a run has ``len(run.t)`` steps, the
last being the final state, whose command repeats the last one as in the Run):

- ``/odom`` (nav_msgs/msg/Odometry): pose (x, y, yaw) and twist (v, w), ``odom`` -> ``base_link``;
- ``/cmd_vel`` (geometry_msgs/msg/Twist): the command applied from t on (linear.x, angular.z);
- ``/scan`` (sensor_msgs/msg/LaserScan): the range sensor re-run at the recorded pose, frame
  ``base_scan``, ``inf`` for a beam with no return;
- ``/tf`` (tf2_msgs/msg/TFMessage): map -> odom (identity), odom -> base_link, base_link ->
  base_scan (the sensor's mounting), all stamped at t;
- ``/plan`` (nav_msgs/msg/Path): at t = 0 and at every re-plan, frame ``map``;
- ``/map`` (nav_msgs/msg/OccupancyGrid): the prior map, once at t = 0, transient-local (latched).

Time: simulated time t [s] becomes the header stamp and the bag timestamp
``EPOCH_NS + round(t * 1e9)`` [ns], so t = 0 is 1 s after the Unix epoch (a stamp of 0 means
"the latest transform" to tf2, hence not 0 itself). The simulated clock reads whole
nanoseconds, so the stamp read back, ``(ns - EPOCH_NS) * 1e-9``, is the run's t bit for bit.
The epoch is also written to the bag's ``custom_data`` (``chairnav.epoch_ns``), and the readers
subtract it again.

Float64 fields (positions, velocities) round-trip exactly through CDR; the yaw goes through a
quaternion chosen so that ``2 * atan2(z, w)`` gives the yaw back bit for bit (:func:`_quaternion`).
LaserScan fields are float32 in ROS, and the simulated sensor measures in float32 as a lidar
driver does (``RangeSensor.laser_scan``): its angles and ranges reach the bag, and come back,
exactly. So a replay hands the stack the very poses, stamps and scans of the live run.

The readers (:func:`read_scans`, :func:`read_odometry`, :func:`read_cmd_vel`, :func:`read_plans`,
:func:`read_map`, :func:`bag_info`) check the bag before they return: a missing directory or
metadata.yaml is a :class:`FileNotFoundError`, a missing topic, a topic of the wrong type or a
truncated or corrupt storage file a :class:`ValueError` that names the topic or the file.

This module needs the pure-Python ``rosbags`` package (``pip install rosbags``; Python >= 3.10);
no ROS installation.
"""

from __future__ import annotations

import argparse
import contextlib
import math
import os
import shutil
import struct
import tempfile
from pathlib import Path
from typing import Any, Dict, Iterator, List, NamedTuple, Optional, Tuple, Union

import numpy as np

from . import _core as cn

__all__ = [
    "EPOCH_NS",
    "FRAMES",
    "TOPICS",
    "LaserScanData",
    "MapData",
    "add_rosbag_parsers",
    "bag_info",
    "read_cmd_vel",
    "read_map",
    "read_messages",
    "read_odometry",
    "read_plans",
    "read_scans",
    "record_run",
]

#: Bag time of simulated t = 0 [ns]: 1 s after the Unix epoch (not 0, which tf2 reads as "latest").
EPOCH_NS = 1_000_000_000

#: Topic name -> ROS 2 message type of every topic :func:`record_run` writes.
TOPICS = {
    "/odom": "nav_msgs/msg/Odometry",
    "/cmd_vel": "geometry_msgs/msg/Twist",
    "/scan": "sensor_msgs/msg/LaserScan",
    "/tf": "tf2_msgs/msg/TFMessage",
    "/plan": "nav_msgs/msg/Path",
    "/map": "nav_msgs/msg/OccupancyGrid",
}

#: The frame names (REP 105): fixed map, odometry, the chair's axle, the range sensor.
FRAMES = {"map": "map", "odom": "odom", "base": "base_link", "scan": "base_scan"}

_STORAGES = ("mcap", "sqlite3")
_PLAN_POSES = ("path", "waypoints")
_EXTENSIONS = {"mcap": ".mcap", "sqlite3": ".db3"}
# rosbags writes metadata version 8 or 9; 8 is the older, the one more tools read.
_BAG_VERSION = 8
_EPOCH_KEY = "chairnav.epoch_ns"


# --------------------------------------------------------------------------------------------
# rosbags, imported on first use: chairnav itself does not depend on it.

_TYPESTORE: Any = None


def _ros() -> Any:
    """The rosbags modules used here, or an ImportError saying how to install them."""
    try:
        import rosbags.rosbag2 as rosbag2
        import rosbags.serde as serde
        import rosbags.typesys as typesys
    except ImportError as e:
        raise ImportError(
            "chairnav.rosbag needs the rosbags package (Python >= 3.10): "
            "pip install rosbags, or pip install 'chairnav[ros]'"
        ) from e
    return rosbag2, serde, typesys


def _typestore() -> Any:
    """The ROS 2 Humble typestore (built once: it generates a class per message type)."""
    global _TYPESTORE
    if _TYPESTORE is None:
        _, _, typesys = _ros()
        _TYPESTORE = typesys.get_typestore(typesys.Stores.ROS2_HUMBLE)
    return _TYPESTORE


# --------------------------------------------------------------------------------------------
# Conversions


def _stamp_ns(t: float) -> int:
    """Bag time [ns] of simulated time `t` [s]."""
    return EPOCH_NS + int(round(float(t) * 1e9))


def _quaternion(theta: float) -> Tuple[float, float]:
    """(z, w) of the yaw rotation `theta` [rad], nudged by at most a few ulps from
    (sin(theta/2), cos(theta/2)) so that ``2 * math.atan2(z, w) == theta`` exactly.

    The plain half-angle values lose the last bit of about one yaw in ten (measured on 2e5
    random angles); the nudge keeps the quaternion unit to within 1e-15 and lets a recorded pose
    read back exactly. A yaw whose half underflows (|theta| < 1e-307) keeps the plain values.
    """
    z, w = math.sin(0.5 * theta), math.cos(0.5 * theta)
    if 2.0 * math.atan2(z, w) == theta:
        return z, w
    for k in (1, 2, 3):
        for dz in range(-k, k + 1):
            for dw in range(-k, k + 1):
                zz, ww = _ulps(z, dz), _ulps(w, dw)
                if 2.0 * math.atan2(zz, ww) == theta:
                    return zz, ww
    return z, w


def _ulps(x: float, n: int) -> float:
    """`x` moved by `n` units in the last place (signed)."""
    target = math.inf if n > 0 else -math.inf
    for _ in range(abs(n)):
        x = math.nextafter(x, target)
    return x


def _yaw(z: float, w: float) -> float:
    """Yaw [rad] of a rotation about z given as a quaternion's (z, w), wrapped to (-pi, pi]."""
    yaw = 2.0 * math.atan2(z, w)
    # Only a quaternion with w < 0 (the same rotation, other sign) lands outside (-pi, pi].
    if yaw > math.pi:
        yaw -= 2.0 * math.pi
    elif yaw <= -math.pi:
        yaw += 2.0 * math.pi
    return yaw


class _Msgs:
    """Builders of the recorded message objects (the typestore's generated classes)."""

    def __init__(self, ts: Any) -> None:
        T = ts.types
        self.Time = T["builtin_interfaces/msg/Time"]
        self.Header = T["std_msgs/msg/Header"]
        self.Point = T["geometry_msgs/msg/Point"]
        self.Quaternion = T["geometry_msgs/msg/Quaternion"]
        self.Pose = T["geometry_msgs/msg/Pose"]
        self.PoseStamped = T["geometry_msgs/msg/PoseStamped"]
        self.PoseWithCovariance = T["geometry_msgs/msg/PoseWithCovariance"]
        self.Vector3 = T["geometry_msgs/msg/Vector3"]
        self.Twist = T["geometry_msgs/msg/Twist"]
        self.TwistWithCovariance = T["geometry_msgs/msg/TwistWithCovariance"]
        self.Transform = T["geometry_msgs/msg/Transform"]
        self.TransformStamped = T["geometry_msgs/msg/TransformStamped"]
        self.Odometry = T["nav_msgs/msg/Odometry"]
        self.Path = T["nav_msgs/msg/Path"]
        self.MapMetaData = T["nav_msgs/msg/MapMetaData"]
        self.OccupancyGrid = T["nav_msgs/msg/OccupancyGrid"]
        self.LaserScan = T["sensor_msgs/msg/LaserScan"]
        self.TFMessage = T["tf2_msgs/msg/TFMessage"]
        self._zero_cov = np.zeros(36, dtype=np.float64)

    def header(self, ns: int, frame: str) -> Any:
        return self.Header(stamp=self.Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000),
                           frame_id=frame)

    def pose(self, x: float, y: float, theta: float) -> Any:
        z, w = _quaternion(theta)
        return self.Pose(position=self.Point(x=float(x), y=float(y), z=0.0),
                         orientation=self.Quaternion(x=0.0, y=0.0, z=z, w=w))

    def twist(self, v: float, w: float) -> Any:
        return self.Twist(linear=self.Vector3(x=float(v), y=0.0, z=0.0),
                          angular=self.Vector3(x=0.0, y=0.0, z=float(w)))

    def transform(self, ns: int, parent: str, child: str, x: float, y: float, theta: float) -> Any:
        z, w = _quaternion(theta)
        return self.TransformStamped(
            header=self.header(ns, parent),
            child_frame_id=child,
            transform=self.Transform(translation=self.Vector3(x=float(x), y=float(y), z=0.0),
                                     rotation=self.Quaternion(x=0.0, y=0.0, z=z, w=w)),
        )

    def odometry(self, ns: int, x: float, y: float, theta: float, v: float, w: float) -> Any:
        # Zero covariance: the simulator's pose is ground truth, not an estimate.
        return self.Odometry(
            header=self.header(ns, FRAMES["odom"]),
            child_frame_id=FRAMES["base"],
            pose=self.PoseWithCovariance(pose=self.pose(x, y, theta), covariance=self._zero_cov),
            twist=self.TwistWithCovariance(twist=self.twist(v, w), covariance=self._zero_cov),
        )

    def path(self, ns: int, points: np.ndarray) -> Any:
        """A Path through `points` (K, 2) [m], each pose facing the next (the last keeps the
        heading of the segment before it)."""
        header = self.header(ns, FRAMES["map"])
        poses = []
        k = len(points)
        for i in range(k):
            j = min(i + 1, k - 1)
            a = points[j] - points[j - 1] if k > 1 else np.zeros(2)
            heading = math.atan2(a[1], a[0]) if k > 1 else 0.0
            pose = self.pose(points[i, 0], points[i, 1], heading)
            poses.append(self.PoseStamped(header=header, pose=pose))
        return self.Path(header=header, poses=poses)


def _qos(*, latched: bool, depth: int) -> List[Any]:
    """The offered QoS profile of a recorded topic: reliable (compatible with reliable and
    best-effort subscribers), keep-last `depth`; transient-local when `latched` (a late RViz or
    Nav2 subscriber to /map still gets the map, as from map_server)."""
    from rosbags.interfaces import (
        Qos,
        QosDurability,
        QosHistory,
        QosLiveliness,
        QosReliability,
        QosTime,
    )

    return [
        Qos(
            history=QosHistory.KEEP_LAST,
            depth=depth,
            reliability=QosReliability.RELIABLE,
            durability=QosDurability.TRANSIENT_LOCAL if latched else QosDurability.VOLATILE,
            deadline=QosTime(0, 0),  # 0: unspecified, i.e. no deadline
            lifespan=QosTime(0, 0),
            liveliness=QosLiveliness.AUTOMATIC,
            liveliness_lease_duration=QosTime(0, 0),
            avoid_ros_namespace_conventions=False,
        )
    ]


# --------------------------------------------------------------------------------------------
# Recording


def _check_run(run: Any) -> int:
    """The number of steps of `run`, after checking it looks like a chairnav Run."""
    names = ("t", "x", "y", "theta", "v", "w", "replans", "initial_path", "initial_waypoints",
             "sensor_params", "seed", "scenario")
    missing = [n for n in names if not hasattr(run, n)]
    if missing:
        raise TypeError(f"record_run() takes a chairnav.Run (cn.simulate(...)), got "
                        f"{type(run).__name__} without {', '.join(missing)}")
    n = len(run.t)
    for name in ("x", "y", "theta", "v", "w"):
        if len(getattr(run, name)) != n:
            raise ValueError(f"run.{name} has {len(getattr(run, name))} entries, run.t has {n}")
    if n == 0:
        raise ValueError("the run has no samples")
    return n


def _sensor_for(run: Any) -> Tuple[Any, str]:
    """The range sensor the run's Navigator used, and a note on how /scan was made.

    The Navigator seeds its sensor with the run's seed and scans once at the start and once
    after every step, in step order; the noise generator draws one number per beam per scan. So
    scanning the recorded poses in order from a sensor seeded the same way reproduces the
    navigator's scans, noise included (test_rosbag checks it against a Navigator's last_scan).
    """
    fields = dict(run.sensor_params)
    fields["seed"] = int(run.seed)
    params = cn.SensorParams(**fields)
    if params.range_noise_std > 0.0:
        note = (f"re-simulated at the recorded poses; range noise std {params.range_noise_std} m "
                f"from the noise stream seeded with the run's seed {run.seed}, in the navigator's "
                "order (one scan at the start, one after each step)")
    else:
        note = "re-simulated at the recorded poses; noise-free, hence the navigator's scans"
    return cn.RangeSensor(params), note


def _plan_points(cells_or_points: np.ndarray, grid: Any, kind: str) -> np.ndarray:
    """The (K, 2) points [m] of a plan: way-points as they are, or D* cell centres."""
    a = np.asarray(cells_or_points, dtype=np.float64).reshape(-1, 2)
    if kind == "waypoints":
        return a
    from .plot import cell_centres  # numpy only: matplotlib is imported where it draws

    return cell_centres(a, grid.origin, grid.resolution)


def _map_data(grid: Any) -> np.ndarray:
    """ROS occupancy values of a grid, row-major with row 0 at the lowest y (as nav_msgs wants):
    100 blocked, -1 unknown, 0 free."""
    blocked = np.asarray(grid.blocked, dtype=bool)
    unknown = np.asarray(grid.unknown, dtype=bool)
    data = np.zeros(blocked.shape, dtype=np.int8)
    data[unknown] = -1
    data[blocked] = 100
    return data.reshape(-1)


def record_run(
    run: Any,
    scenario: Any,
    bag_dir: Union[str, "os.PathLike[str]"],
    storage: str = "mcap",
    *,
    plan_poses: str = "path",
) -> Path:
    """Write a simulated run as a rosbag2 directory.

    Parameters
    ----------
    run
        A :class:`chairnav.Run` (:func:`chairnav.simulate`).
    scenario
        The scenario the run was simulated in (:func:`chairnav.load_scenario`): its true world
        for the scans, its bounds and resolution [m/cell] for the prior map and the cell centres
        of the plans. Its ``name`` must be the run's ``scenario``.
    bag_dir
        The bag directory to create; it must not exist (parents are created). The bag is written
        into a temporary sibling directory and renamed at the end, so an error or an interrupt
        leaves no half-written bag.
    storage
        ``"mcap"`` (default; what Foxglove opens directly) or ``"sqlite3"`` (``.db3``).
    plan_poses
        ``"path"`` (default): /plan holds the centres [m] of the D* Lite path's cells, as Nav2's
        /plan holds its planner's dense path; ``"waypoints"``: the way-points [m] the local
        planner steers to.

    Returns
    -------
    pathlib.Path
        `bag_dir`.

    Raises
    ------
    FileExistsError
        `bag_dir` exists.
    TypeError
        `run` is not a Run, or `scenario` has no world, bounds and resolution.
    ValueError
        A bad `storage` or `plan_poses`, a run from another scenario, or a run whose poses the
        sensor refuses (NaN); nothing is left on disk.
    ImportError
        rosbags is not installed.
    """
    if storage not in _STORAGES:
        raise ValueError(
            f"storage must be one of {', '.join(map(repr, _STORAGES))}, got {storage!r}"
        )
    if plan_poses not in _PLAN_POSES:
        raise ValueError(
            f"plan_poses must be one of {', '.join(map(repr, _PLAN_POSES))}, got {plan_poses!r}"
        )
    n = _check_run(run)
    for attr in ("world", "bounds", "resolution"):
        if not hasattr(scenario, attr):
            raise TypeError(f"scenario must be a chairnav Scenario (load_scenario), got "
                            f"{type(scenario).__name__} without {attr}")
    name = str(getattr(scenario, "name", "scenario"))
    if name != run.scenario:
        raise ValueError(f"the run was simulated in scenario {run.scenario!r}, not {name!r}: "
                         "its scans would be cast against the wrong world")
    bag_dir = Path(bag_dir)
    if not bag_dir.name or bag_dir.name in (".", ".."):
        raise ValueError(f"bag_dir {str(bag_dir)!r} names no new directory")
    if bag_dir.exists() or bag_dir.is_symlink():
        raise FileExistsError(f"{bag_dir} exists; a bag is only written to a new directory")

    rosbag2, _, _ = _ros()
    ts = _typestore()
    msgs = _Msgs(ts)
    grid = cn.OccupancyGrid.from_world(scenario.world, bounds=scenario.bounds,
                                       resolution=scenario.resolution, known_only=True)
    sensor, scan_note = _sensor_for(run)

    bag_dir.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{bag_dir.name}.", suffix=".partial", dir=bag_dir.parent))
    try:
        # The writer names the storage file after its directory: write tmp/<name>/<name>.mcap,
        # then rename tmp/<name> to bag_dir.
        work = tmp / bag_dir.name
        plugin = rosbag2.StoragePlugin.MCAP if storage == "mcap" else rosbag2.StoragePlugin.SQLITE3
        with rosbag2.Writer(work, version=_BAG_VERSION, storage_plugin=plugin) as writer:
            _write_run(writer, ts, msgs, run, n, scenario.world, grid, sensor, plan_poses)
            writer.set_custom_data(_EPOCH_KEY, str(EPOCH_NS))
            writer.set_custom_data("chairnav.scenario", name)
            writer.set_custom_data("chairnav.planner", str(getattr(run, "planner", "")))
            writer.set_custom_data("chairnav.seed", str(run.seed))
            writer.set_custom_data("chairnav.status", str(getattr(run, "status", "")))
            writer.set_custom_data("chairnav.scan", scan_note)
            writer.set_custom_data("chairnav.plan_poses", plan_poses)
        if bag_dir.exists() or bag_dir.is_symlink():  # appeared while we wrote
            raise FileExistsError(f"{bag_dir} exists; a bag is only written to a new directory")
        os.rename(work, bag_dir)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return bag_dir


def _write_run(writer: Any, ts: Any, msgs: _Msgs, run: Any, n: int, world: Any, grid: Any,
               sensor: Any, plan_poses: str) -> None:
    """The messages of `run`, in time order; at one time stamp in causal order: the pose and
    scan of step k, the plan that scan caused, then the command chosen with it."""
    conn = {
        "/map": writer.add_connection("/map", TOPICS["/map"], typestore=ts,
                                      offered_qos_profiles=_qos(latched=True, depth=1)),
        "/plan": writer.add_connection("/plan", TOPICS["/plan"], typestore=ts,
                                       offered_qos_profiles=_qos(latched=False, depth=1)),
        "/tf": writer.add_connection("/tf", TOPICS["/tf"], typestore=ts,
                                     offered_qos_profiles=_qos(latched=False, depth=100)),
        "/odom": writer.add_connection("/odom", TOPICS["/odom"], typestore=ts,
                                       offered_qos_profiles=_qos(latched=False, depth=10)),
        "/scan": writer.add_connection("/scan", TOPICS["/scan"], typestore=ts,
                                       offered_qos_profiles=_qos(latched=False, depth=10)),
        "/cmd_vel": writer.add_connection("/cmd_vel", TOPICS["/cmd_vel"], typestore=ts,
                                          offered_qos_profiles=_qos(latched=False, depth=10)),
    }

    def put(topic: str, ns: int, msg: Any) -> None:
        writer.write(conn[topic], ns, ts.serialize_cdr(msg, TOPICS[topic]))

    t0 = _stamp_ns(0.0)
    ox, oy = (float(v) for v in grid.origin)
    put("/map", t0, msgs.OccupancyGrid(
        header=msgs.header(t0, FRAMES["map"]),
        info=msgs.MapMetaData(
            map_load_time=msgs.header(t0, "").stamp,
            resolution=float(grid.resolution),
            width=int(grid.cols),
            height=int(grid.rows),
            origin=msgs.pose(ox, oy, 0.0),
        ),
        data=_map_data(grid),
    ))

    key = "path" if plan_poses == "path" else "waypoints"
    initial = run.initial_path if key == "path" else run.initial_waypoints
    plans = []
    if getattr(run, "use_global_planner", True):
        plans.append((t0, _plan_points(initial, grid, key)))
    plans += [(_stamp_ns(r["t"]), _plan_points(r[key], grid, key)) for r in run.replans]
    plans.sort(key=lambda p: p[0])  # stable: the initial plan first at t = 0

    p = sensor.params
    dt = float(np.median(np.diff(run.t))) if n > 1 else 0.0
    mx, my, mtheta = (float(v) for v in p.mounting)
    no_intensities = np.zeros(0, dtype=np.float32)

    t_arr, x_arr, y_arr = np.asarray(run.t), np.asarray(run.x), np.asarray(run.y)
    th_arr, v_arr, w_arr = np.asarray(run.theta), np.asarray(run.v), np.asarray(run.w)
    next_plan = 0
    for k in range(n):
        ns = _stamp_ns(t_arr[k])
        x, y, th = float(x_arr[k]), float(y_arr[k]), float(th_arr[k])
        v, w = float(v_arr[k]), float(w_arr[k])
        put("/tf", ns, msgs.TFMessage(transforms=[
            msgs.transform(ns, FRAMES["map"], FRAMES["odom"], 0.0, 0.0, 0.0),
            msgs.transform(ns, FRAMES["odom"], FRAMES["base"], x, y, th),
            msgs.transform(ns, FRAMES["base"], FRAMES["scan"], mx, my, mtheta),
        ]))
        put("/odom", ns, msgs.odometry(ns, x, y, th, v, w))
        # The scan as the navigator got it: its fields are float32 values already, so the bag
        # holds them exactly.
        scan = sensor.laser_scan(world, cn.Pose2(x, y, th))
        ranges = np.asarray(scan.ranges, dtype=np.float32)
        put("/scan", ns, msgs.LaserScan(
            header=msgs.header(ns, FRAMES["scan"]),
            angle_min=scan.angle_min,
            angle_max=scan.angle_min + (len(ranges) - 1) * scan.angle_increment,
            angle_increment=scan.angle_increment,
            time_increment=0.0,  # the simulated scan is instantaneous
            scan_time=dt,  # one scan per control period
            range_min=scan.range_min,  # the sensor clamps noisy ranges at 0: 0 is a return
            range_max=scan.range_max,
            ranges=ranges,
            intensities=no_intensities,
        ))
        while next_plan < len(plans) and plans[next_plan][0] <= ns:
            put("/plan", plans[next_plan][0], msgs.path(plans[next_plan][0], plans[next_plan][1]))
            next_plan += 1
        put("/cmd_vel", ns, msgs.twist(v, w))
    for ns, points in plans[next_plan:]:  # a plan after the last sample: none in practice
        put("/plan", ns, msgs.path(ns, points))


# --------------------------------------------------------------------------------------------
# Reading


class LaserScanData(NamedTuple):
    """The fields of one sensor_msgs/LaserScan, as numbers and numpy arrays."""

    frame_id: str
    angle_min: float  #: first beam's direction in the scan frame [rad] (float32 in ROS)
    angle_max: float  #: last beam's direction [rad]
    angle_increment: float  #: between beams [rad]
    time_increment: float  #: between beams' measurements [s]
    scan_time: float  #: between scans [s]
    range_min: float  #: [m]
    range_max: float  #: [m]
    ranges: np.ndarray  #: (beams,) float32 [m]; inf (or NaN, or outside the limits): no return
    intensities: np.ndarray  #: (beams,) or (0,) float32

    @property
    def angles(self) -> np.ndarray:
        """Direction of each beam in the scan frame, ``angle_min + i * angle_increment``
        (beams,) float64 [rad]."""
        return self.angle_min + self.angle_increment * np.arange(len(self.ranges), dtype=np.float64)

    @property
    def hit(self) -> np.ndarray:
        """Whether each beam returned: a finite range within [range_min, range_max] (REP 117)
        (beams,) bool."""
        r = self.ranges
        with np.errstate(invalid="ignore"):
            return np.isfinite(r) & (r >= self.range_min) & (r <= self.range_max)


class MapData(NamedTuple):
    """One nav_msgs/OccupancyGrid: the grid in chairnav's layout."""

    frame_id: str
    data: np.ndarray  #: (rows, cols) int8, row 0 at the lowest y: 0 free, 100 blocked, -1 unknown
    resolution: float  #: [m/cell] (float32 in ROS)
    origin: Tuple[float, float, float]  #: world pose of the outer corner of cell (0, 0) [m, m, rad]


def _bag_path(bag_dir: Union[str, "os.PathLike[str]"]) -> Path:
    """`bag_dir` as a Path, after checking that it is a rosbag2 directory."""
    p = Path(bag_dir)
    if not p.exists():
        raise FileNotFoundError(f"rosbag directory {p} does not exist")
    if not p.is_dir():
        raise ValueError(f"{p} is a file, not a rosbag2 directory (a directory holding "
                         "metadata.yaml and the storage file)")
    meta = p / "metadata.yaml"
    if not meta.is_file():
        raise FileNotFoundError(f"{meta} does not exist: {p} is not a rosbag2 directory, or its "
                                "metadata was lost (ros2 bag reindex can rebuild it)")
    return p


def _metadata(p: Path) -> Dict[str, Any]:
    """The bag's metadata dict (``rosbag2_bagfile_information``); {} when it does not parse
    (rosbags then reports the problem on open)."""
    import yaml

    try:
        with open(p / "metadata.yaml", encoding="utf-8") as f:
            data = yaml.safe_load(f)
        info = data.get("rosbag2_bagfile_information", {}) if isinstance(data, dict) else {}
        return info if isinstance(info, dict) else {}
    except (OSError, UnicodeDecodeError, yaml.YAMLError):
        return {}


def _storage_files(p: Path) -> List[Path]:
    files = _metadata(p).get("relative_file_paths") or []
    return [p / Path(str(f)).name for f in files] if isinstance(files, list) else []


def _epoch_ns(p: Path) -> int:
    """The bag's t = 0 [ns]: chairnav's epoch for a bag it recorded, else 0 (t is then the
    header stamp itself, in seconds)."""
    custom = _metadata(p).get("custom_data") or {}
    try:
        return int(custom.get(_EPOCH_KEY, 0)) if isinstance(custom, dict) else 0
    except (TypeError, ValueError):
        return 0


def _storage_errors() -> Tuple[type, ...]:
    """What a damaged bag raises inside rosbags: its reader and deserialiser errors, sqlite's
    (through apsw), and the struct/EOF errors of a record cut short."""
    rosbag2, serde, _ = _ros()
    errors: List[type] = [rosbag2.ReaderError, serde.SerdeError, struct.error, EOFError]
    try:
        import apsw

        errors.append(apsw.Error)
    except ImportError:  # pragma: no cover - rosbags depends on apsw
        pass
    return tuple(errors)


def _damaged(p: Path, err: BaseException, topic: Optional[str] = None) -> ValueError:
    """A ValueError naming the damaged file (metadata.yaml or the storage file, with its size)
    and what the library said (which carries the byte offset where it knows it)."""
    text = " ".join(str(err).split()) or type(err).__name__
    where = f" while reading topic {topic!r}" if topic else ""
    if "metadata" in text.lower() or "yaml" in text.lower():
        return ValueError(f"{p / 'metadata.yaml'} is not valid rosbag2 metadata{where}: {text}")
    if "end magic" in text:  # rosbags' words for an MCAP file with no footer
        text += " (no MCAP footer: the file was cut short, e.g. its recorder was killed)"
    files = _storage_files(p)
    named = []
    for f in files or [p]:
        try:
            named.append(f"{f} ({f.stat().st_size} bytes)")
        except OSError:
            named.append(f"{f} (missing)")
    return ValueError(f"storage file {', '.join(named)} of bag {p} is truncated or corrupt{where}: "
                      f"{text}")


@contextlib.contextmanager
def _open(p: Path, topic: Optional[str] = None) -> Iterator[Any]:
    """An open rosbags Reader on `p`; any damage surfaces as :func:`_damaged`'s ValueError."""
    rosbag2, _, _ = _ros()
    errors = _storage_errors()
    reader = rosbag2.Reader(p)
    try:
        reader.open()
    except errors as e:
        raise _damaged(p, e, topic) from e
    try:
        yield reader
    finally:
        with contextlib.suppress(*errors):
            reader.close()


def _connections(reader: Any, p: Path, topic: str, msgtype: str) -> List[Any]:
    conns = [c for c in reader.connections if c.topic == topic]
    if not conns:
        have = sorted({c.topic for c in reader.connections})
        raise ValueError(
            f"bag {p} has no topic {topic!r} (its topics: {', '.join(have) or 'none'})"
        )
    wrong = sorted({c.msgtype for c in conns if c.msgtype != msgtype})
    if wrong:
        raise ValueError(f"bag {p}: topic {topic!r} is {', '.join(wrong)}, expected {msgtype}")
    return conns


def read_messages(
    bag_dir: Union[str, "os.PathLike[str]"], topic: str, msgtype: str
) -> Iterator[Tuple[int, Any]]:
    """Deserialised messages of one topic, in bag-time order.

    The bag and the topic are checked before this returns; damage found while reading (a cut or
    corrupt chunk) raises from the iteration.

    Parameters
    ----------
    bag_dir
        A rosbag2 directory.
    topic
        Topic name, e.g. ``"/scan"``.
    msgtype
        The ROS 2 type the topic must have, e.g. ``"sensor_msgs/msg/LaserScan"``.

    Returns
    -------
    iterator of (int, object)
        (bag timestamp [ns], message object of the Humble typestore).

    Raises
    ------
    FileNotFoundError
        No such directory, or no metadata.yaml in it.
    ValueError
        Not a directory; no such topic; a topic of another type; a truncated or corrupt
        storage file or metadata.yaml (named, with the offset where rosbags reports one).
    """
    p = _bag_path(bag_dir)
    with _open(p, topic) as reader:
        _connections(reader, p, topic, msgtype)
    return _messages(p, topic, msgtype)


def _messages(p: Path, topic: str, msgtype: str) -> Iterator[Tuple[int, Any]]:
    ts = _typestore()
    errors = _storage_errors()
    with _open(p, topic) as reader:
        conns = _connections(reader, p, topic, msgtype)
        expected = sum(int(c.msgcount) for c in conns)
        count = 0
        try:
            for _, stamp, raw in reader.messages(connections=conns):
                count += 1
                yield stamp, ts.deserialize_cdr(raw, msgtype)
        except errors as e:
            raise _damaged(p, e, topic) from e
        # A damaged record inside a chunk can end rosbags' scan of it without an error: the
        # message count of the bag's index is the check that nothing was lost.
        if count != expected:
            raise _damaged(p, RuntimeError(f"the bag lists {expected} messages on {topic}, the "
                                           f"storage gave {count}"), topic)


def _header_t(header: Any, epoch: int) -> float:
    """Header stamp [s] after the bag's epoch."""
    return (int(header.stamp.sec) * 1_000_000_000 + int(header.stamp.nanosec) - epoch) * 1e-9


def read_scans(
    bag_dir: Union[str, "os.PathLike[str]"], topic: str = "/scan"
) -> Iterator[Tuple[float, LaserScanData]]:
    """The laser scans of a bag: what replay feeds the navigator.

    Parameters
    ----------
    bag_dir
        A rosbag2 directory (:func:`record_run`'s, or any with sensor_msgs/msg/LaserScan).
    topic
        The scan topic.

    Returns
    -------
    iterator of (float, LaserScanData)
        (t [s]: header stamp after the bag's epoch, :data:`EPOCH_NS` for chairnav's bags, else
        0; the scan's fields).

    Raises
    ------
    FileNotFoundError, ValueError
        As :func:`read_messages`, naming `topic` or the file.
    """
    p = _bag_path(bag_dir)
    epoch = _epoch_ns(p)
    messages = read_messages(p, topic, TOPICS["/scan"])

    def scans() -> Iterator[Tuple[float, LaserScanData]]:
        for _, m in messages:
            yield _header_t(m.header, epoch), LaserScanData(
                frame_id=m.header.frame_id,
                angle_min=float(m.angle_min),
                angle_max=float(m.angle_max),
                angle_increment=float(m.angle_increment),
                time_increment=float(m.time_increment),
                scan_time=float(m.scan_time),
                range_min=float(m.range_min),
                range_max=float(m.range_max),
                ranges=np.asarray(m.ranges, dtype=np.float32),
                intensities=np.asarray(m.intensities, dtype=np.float32),
            )

    return scans()


def read_odometry(
    bag_dir: Union[str, "os.PathLike[str]"], topic: str = "/odom"
) -> Iterator[Tuple[float, np.ndarray, np.ndarray]]:
    """The odometry of a bag: the chair's pose and velocity over time.

    Parameters
    ----------
    bag_dir
        A rosbag2 directory with nav_msgs/msg/Odometry.
    topic
        The odometry topic.

    Returns
    -------
    iterator of (float, numpy.ndarray, numpy.ndarray)
        (t [s] as in :func:`read_scans`; pose (x [m], y [m], yaw [rad]) float64, yaw from the
        quaternion's z and w (planar motion); twist (v = linear.x [m/s], w = angular.z [rad/s])
        float64, in the child frame).

    Raises
    ------
    FileNotFoundError, ValueError
        As :func:`read_messages`.
    """
    p = _bag_path(bag_dir)
    epoch = _epoch_ns(p)
    messages = read_messages(p, topic, TOPICS["/odom"])

    def odometry() -> Iterator[Tuple[float, np.ndarray, np.ndarray]]:
        for _, m in messages:
            pos, q = m.pose.pose.position, m.pose.pose.orientation
            tw = m.twist.twist
            yield (
                _header_t(m.header, epoch),
                np.array([pos.x, pos.y, _yaw(q.z, q.w)], dtype=np.float64),
                np.array([tw.linear.x, tw.angular.z], dtype=np.float64),
            )

    return odometry()


def read_cmd_vel(
    bag_dir: Union[str, "os.PathLike[str]"], topic: str = "/cmd_vel"
) -> Iterator[Tuple[float, np.ndarray]]:
    """The velocity commands of a bag. A Twist has no header: t is the bag timestamp after the
    epoch [s].

    Returns
    -------
    iterator of (float, numpy.ndarray)
        (t [s]; (v = linear.x [m/s], w = angular.z [rad/s]) float64).
    """
    p = _bag_path(bag_dir)
    epoch = _epoch_ns(p)
    messages = read_messages(p, topic, TOPICS["/cmd_vel"])
    return ((float((ns - epoch) * 1e-9), np.array([m.linear.x, m.angular.z], dtype=np.float64))
            for ns, m in messages)


def read_plans(
    bag_dir: Union[str, "os.PathLike[str]"], topic: str = "/plan"
) -> Iterator[Tuple[float, np.ndarray]]:
    """The global plans of a bag.

    Returns
    -------
    iterator of (float, numpy.ndarray)
        (t [s]; (K, 2) float64 positions [m] of the path's poses, in its frame).
    """
    p = _bag_path(bag_dir)
    epoch = _epoch_ns(p)
    messages = read_messages(p, topic, TOPICS["/plan"])
    return ((_header_t(m.header, epoch),
             np.array([[s.pose.position.x, s.pose.position.y] for s in m.poses],
                      dtype=np.float64).reshape(-1, 2))
            for _, m in messages)


def read_map(bag_dir: Union[str, "os.PathLike[str]"], topic: str = "/map") -> MapData:
    """The last occupancy grid of a bag (a latched map is published once).

    Raises
    ------
    ValueError
        As :func:`read_messages`, and for a topic with no message or a grid whose data does not
        fill width x height.
    """
    last = None
    for _, m in read_messages(bag_dir, topic, TOPICS["/map"]):
        last = m
    if last is None:
        raise ValueError(f"bag {bag_dir}: topic {topic!r} has no message")
    info = last.info
    data = np.asarray(last.data, dtype=np.int8)
    if data.size != int(info.width) * int(info.height):
        raise ValueError(f"bag {bag_dir}: {topic!r} has {data.size} cells, width x height is "
                         f"{info.width} x {info.height}")
    o = info.origin
    return MapData(
        frame_id=last.header.frame_id,
        data=data.reshape(int(info.height), int(info.width)),
        resolution=float(info.resolution),
        origin=(float(o.position.x), float(o.position.y), _yaw(o.orientation.z, o.orientation.w)),
    )


def bag_info(bag_dir: Union[str, "os.PathLike[str]"]) -> Dict[str, Any]:
    """What a bag holds.

    Returns
    -------
    dict
        ``path``, ``storage`` (``"mcap"`` | ``"sqlite3"``), ``files`` (storage file paths),
        ``duration`` [s], ``start_ns`` (bag time of the first message [ns]), ``message_count``,
        ``topics`` (topic -> dict ``type``, ``count``, ``durability`` of its first offered QoS
        profile: ``"transient_local"``, ``"volatile"``, ...) and ``custom_data`` (dict).

    Raises
    ------
    FileNotFoundError, ValueError
        As :func:`read_messages`.
    """
    p = _bag_path(bag_dir)
    meta = _metadata(p)
    with _open(p) as reader:
        topics: Dict[str, Dict[str, Any]] = {}
        for c in reader.connections:
            qos = list(getattr(c.ext, "offered_qos_profiles", []) or [])
            entry = topics.setdefault(c.topic, {
                "type": c.msgtype,
                "count": 0,
                "durability": qos[0].durability.name.lower() if qos else "",
            })
            entry["count"] += int(c.msgcount)
        count = int(reader.message_count)
        return {
            "path": p,
            "storage": str(meta.get("storage_identifier", "")),
            "files": _storage_files(p),
            # reader.duration counts one nanosecond past the last message; the span itself:
            "duration": (reader.end_time - 1 - reader.start_time) * 1e-9 if count else 0.0,
            "start_ns": int(reader.start_time) if count else None,
            "message_count": count,
            "topics": dict(sorted(topics.items())),
            "custom_data": dict(meta.get("custom_data") or {}),
        }


# --------------------------------------------------------------------------------------------
# Command line (the lead wires add_rosbag_parsers into chairnav.cli)


def _goal_arg(text: Optional[str]) -> Any:
    """--goal: ``x,y`` in metres, else a place name (the command line's own rule)."""
    from .scenario import parse_goal

    return parse_goal(text)


def _bag_arg(text: str) -> Path:
    if not text.strip():
        raise argparse.ArgumentTypeError("an empty path names no directory")
    return Path(text)


def add_rosbag_parsers(subparsers: Any) -> None:
    """Add the ``record`` and ``bag-info`` subcommands to an argparse subparsers object.

    Their ``func`` default is :func:`main_record` / :func:`main_bag_info`, which return 0; bad
    input raises ValueError or OSError (FileNotFoundError, FileExistsError), which
    :func:`chairnav.cli.main` prints on one line and turns into exit code 2.
    """
    from .simulate import PLANNERS

    r = subparsers.add_parser(
        "record",
        help="simulate a scenario and write the run as a rosbag2 (MCAP) for Foxglove / RViz",
        description="Simulate a scenario and record /odom, /cmd_vel, /scan, /tf, /plan and /map "
        "as a ROS 2 Humble rosbag2 directory (no ROS needed).",
    )
    r.add_argument("scenario", help="a shipped scenario's name or a path to a YAML file")
    r.add_argument("--bag", type=_bag_arg, required=True, metavar="DIR",
                   help="the bag directory to create (must not exist)")
    r.add_argument("--planner", choices=tuple(PLANNERS), default="pso")
    r.add_argument("--goal", help="a place name from the scenario or x,y in metres")
    r.add_argument("--seed", type=int, default=0)
    r.add_argument("--storage", choices=_STORAGES, default="mcap")
    r.add_argument("--plan-poses", choices=_PLAN_POSES, default="path",
                   help="/plan through the D* path's cell centres (default) or the way-points")
    r.set_defaults(func=main_record)

    i = subparsers.add_parser("bag-info", help="a rosbag2 directory's topics, types and counts")
    i.add_argument("bag", type=_bag_arg, metavar="DIR")
    i.set_defaults(func=main_bag_info)


def main_record(args: argparse.Namespace) -> int:
    """``chairnav record``: simulate, record, print a summary; returns 0."""
    from .scenario import load_scenario
    from .simulate import simulate

    goal = _goal_arg(args.goal)
    scn = load_scenario(args.scenario, goal=goal)
    run = simulate(scn, planner=args.planner, seed=args.seed)
    bag = record_run(run, scn, args.bag, storage=args.storage, plan_poses=args.plan_poses)
    info = bag_info(bag)
    print(f"{run.scenario} / {run.planner}: {run.status}, {len(run.t)} steps, "
          f"{run.metrics['duration']:.1f} s -> {bag}")
    _print_topics(info)
    return 0


def main_bag_info(args: argparse.Namespace) -> int:
    """``chairnav bag-info``: print a bag's storage, duration and topics; returns 0."""
    info = bag_info(args.bag)
    files = ", ".join(str(f) for f in info["files"])
    print(f"{info['path']}: {info['storage']} ({files}), {info['duration']:.3f} s, "
          f"{info['message_count']} messages")
    _print_topics(info)
    for key, value in info["custom_data"].items():
        print(f"  {key}: {value}")
    return 0


def _print_topics(info: Dict[str, Any]) -> None:
    for name, t in info["topics"].items():
        latched = ", latched" if t["durability"] == "transient_local" else ""
        print(f"  {name:<10} {t['type']:<28} {t['count']:>6}{latched}")
