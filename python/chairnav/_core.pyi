"""
chairnav's C++ core: D* Lite, PSO motion planning and the closed-loop simulator.
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['ArcCheck', 'Command', 'CommandWindow', 'DStarLite', 'DistanceResult', 'DwaParams', 'DwaPlanner', 'Footprint', 'FootprintPath', 'FootprintSearch', 'FootprintSearchParams', 'Integration', 'LaserScan', 'LocalClearance', 'LocalPlanner', 'Metrics', 'NavStep', 'Navigator', 'NavigatorCore', 'NavigatorParams', 'Obstacle', 'OccupancyGrid', 'ParticleSwarm', 'PlannerDiagnostics', 'PlannerParamsBase', 'Pose2', 'PotentialFieldParams', 'PotentialFieldPlanner', 'PsoCandidate', 'PsoOptions', 'PsoParams', 'PsoPlanner', 'PsoResult', 'PurePursuitParams', 'PurePursuitPlanner', 'PurePursuitStep', 'RangeSensor', 'RayHit', 'Scan', 'SensorParams', 'Unicycle', 'UnicycleLimits', 'VelocitySmoother', 'VelocitySmootherParams', 'World', 'angle_difference', 'astar', 'compute_metrics', 'line_of_sight', 'make_planner', 'planner_names', 'planner_params_type', 'waypoints', 'wrap_angle']
class Pose2:
    """
    Planar pose of the chair's reference point (axle centre).
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    def __eq__(self, arg0: Pose2) -> bool:
        ...
    def __hash__(self) -> int:
        ...
    def __init__(self, x: typing.SupportsFloat | typing.SupportsIndex = 0.0, y: typing.SupportsFloat | typing.SupportsIndex = 0.0, theta: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        x, y [m]; theta [rad], counter-clockwise from +x.
        """
    def __iter__(self) -> collections.abc.Iterator:
        ...
    def __reduce__(self) -> tuple[type, tuple[float, float, float]]:
        ...
    def __repr__(self) -> str:
        ...
    def to_array(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        The pose as a numpy array [x, y, theta].
        """
    def transform(self, body_point: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        Map a body-frame point (x forward, y left) [m] to the world frame [m].
        """
    @property
    def theta(self) -> float:
        """
        [rad]
        """
    @theta.setter
    def theta(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def x(self) -> float:
        """
        [m]
        """
    @x.setter
    def x(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def y(self) -> float:
        """
        [m]
        """
    @y.setter
    def y(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Footprint:
    """
    The chair's shape in its body frame.
    """
    class Shape:
        """
        Members:
        
          CIRCLE
        
          RECTANGLE
        """
        CIRCLE: typing.ClassVar[Footprint.Shape]
        RECTANGLE: typing.ClassVar[Footprint.Shape]
        __members__: typing.ClassVar[dict[str, Footprint.Shape]]
        @typing.overload
        def __eq__(self, other: Footprint.Shape) -> bool:
            ...
        @typing.overload
        def __eq__(self, other: typing.Any) -> bool:
            ...
        def __getstate__(self) -> int:
            ...
        def __hash__(self) -> int:
            ...
        def __index__(self) -> int:
            ...
        def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
            ...
        def __int__(self) -> int:
            ...
        @typing.overload
        def __ne__(self, other: Footprint.Shape) -> bool:
            ...
        @typing.overload
        def __ne__(self, other: typing.Any) -> bool:
            ...
        def __repr__(self) -> str:
            ...
        def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
            ...
        def __str__(self) -> str:
            ...
        @property
        def name(self) -> str:
            ...
        @property
        def value(self) -> int:
            ...
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    @staticmethod
    def circle(radius: typing.SupportsFloat | typing.SupportsIndex) -> Footprint:
        """
        A disc of `radius` [m] about the reference point.
        """
    @staticmethod
    def rectangle(length: typing.SupportsFloat | typing.SupportsIndex = 1.1, width: typing.SupportsFloat | typing.SupportsIndex = 0.7, offset: typing.SupportsFloat | typing.SupportsIndex = 0.3) -> Footprint:
        """
        A length x width [m] rectangle whose centre is `offset` [m] ahead of the axle.
        """
    def __eq__(self, arg0: Footprint) -> bool:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def corners(self, pose: Pose2) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 2]"]:
        """
        World corners (4, 2) [m], counter-clockwise.
        """
    @property
    def bounding_radius(self) -> float:
        """
        Radius of the smallest disc about the axle holding the chair [m].
        """
    @property
    def length(self) -> float:
        """
        [m]
        """
    @property
    def offset(self) -> float:
        """
        [m]
        """
    @property
    def radius(self) -> float:
        """
        [m] (0 for a rectangle)
        """
    @property
    def shape(self) -> Footprint.Shape:
        ...
    @property
    def width(self) -> float:
        """
        [m]
        """
class Obstacle:
    """
    One obstacle in world coordinates.
    """
    class Shape:
        """
        Members:
        
          BOX
        
          CIRCLE
        
          POLYGON
        """
        BOX: typing.ClassVar[Obstacle.Shape]
        CIRCLE: typing.ClassVar[Obstacle.Shape]
        POLYGON: typing.ClassVar[Obstacle.Shape]
        __members__: typing.ClassVar[dict[str, Obstacle.Shape]]
        @typing.overload
        def __eq__(self, other: Obstacle.Shape) -> bool:
            ...
        @typing.overload
        def __eq__(self, other: typing.Any) -> bool:
            ...
        def __getstate__(self) -> int:
            ...
        def __hash__(self) -> int:
            ...
        def __index__(self) -> int:
            ...
        def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
            ...
        def __int__(self) -> int:
            ...
        @typing.overload
        def __ne__(self, other: Obstacle.Shape) -> bool:
            ...
        @typing.overload
        def __ne__(self, other: typing.Any) -> bool:
            ...
        def __repr__(self) -> str:
            ...
        def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
            ...
        def __str__(self) -> str:
            ...
        @property
        def name(self) -> str:
            ...
        @property
        def value(self) -> int:
            ...
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    def contains(self, point: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> bool:
        ...
    @property
    def aabb(self) -> tuple[tuple[float, float], tuple[float, float]]:
        """
        ((xmin, xmax), (ymin, ymax)) [m]
        """
    @property
    def angle(self) -> float:
        """
        box rotation [rad]
        """
    @property
    def center(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        [m]
        """
    @property
    def known(self) -> bool:
        """
        on the prior map
        """
    @property
    def radius(self) -> float:
        """
        circle radius [m]
        """
    @property
    def shape(self) -> Obstacle.Shape:
        ...
    @property
    def size(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        box side lengths [m]
        """
    @property
    def vertices(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        box corners or polygon vertices (N, 2) [m], counter-clockwise
        """
class DistanceResult:
    """
    Nearest obstacle to a footprint.
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    @property
    def distance(self) -> float:
        """
        [m]; <= 0 on contact
        """
    @property
    def obstacle(self) -> int:
        """
        index, -1 when none
        """
    @property
    def point_on_footprint(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        [m]
        """
    @property
    def point_on_obstacle(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        [m]
        """
class RayHit:
    """
    Result of a ray cast.
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    @property
    def hit(self) -> bool:
        ...
    @property
    def obstacle(self) -> int:
        ...
    @property
    def point(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        [m]
        """
    @property
    def range(self) -> float:
        """
        [m]
        """
class World:
    """
    Planar obstacles with FCL geometry; known or unknown to the map.
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    def __copy__(self) -> World:
        ...
    def __deepcopy__(self, memo: dict) -> World:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self) -> None:
        ...
    @typing.overload
    def __len__(self) -> int:
        """
        Number of obstacles.
        """
    @typing.overload
    def __len__(self) -> int:
        ...
    def __reduce__(self) -> tuple[..., tuple[list]]:
        ...
    def __repr__(self) -> str:
        ...
    def add_box(self, center: typing.Any, size: typing.Any, angle: typing.SupportsFloat | typing.SupportsIndex = 0.0, known: bool = True) -> int:
        """
        Add a box: centre (x, y) [m], side lengths (lx, ly) [m], rotation [rad]. Returns its index.
        """
    def add_circle(self, center: typing.Any, radius: typing.SupportsFloat | typing.SupportsIndex, known: bool = True) -> int:
        """
        Add a disc: centre (x, y) [m], radius [m]. Returns its index.
        """
    def add_polygon(self, vertices: typing.Any, known: bool = True) -> int:
        """
        Add a convex polygon from its (x, y) vertices [m]. Returns its index.
        """
    def clearance(self, footprint: Footprint, pose: Pose2, known_only: bool = False) -> float:
        """
        Distance from the footprint at `pose` to the nearest obstacle [m]; <= 0 on contact.
        """
    def collides(self, footprint: Footprint, pose: Pose2, known_only: bool = False) -> bool:
        ...
    def filtered(self, known_only: bool = True) -> World:
        """
        A copy holding only the known obstacles.
        """
    def nearest(self, footprint: Footprint, pose: Pose2, known_only: bool = False) -> DistanceResult:
        """
        Nearest obstacle: distance [m] and the nearest points [m].
        """
    def obstacle(self, index: typing.SupportsInt | typing.SupportsIndex) -> Obstacle:
        ...
    def query_region(self, bounds: typing.Any, known_only: bool = False) -> list[int]:
        """
        Indices of obstacles whose bounding box overlaps ((xmin, xmax), (ymin, ymax)) [m].
        """
    def ray_cast(self, origin: typing.Any, angle: typing.SupportsFloat | typing.SupportsIndex, max_range: typing.SupportsFloat | typing.SupportsIndex, known_only: bool = False) -> RayHit:
        """
        First obstacle along a ray from origin [m] at angle [rad], up to max_range [m].
        """
    @property
    def obstacles(self) -> list[Obstacle]:
        ...
class OccupancyGrid:
    """
    A blocked/free grid; cells are (row, col).
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    @staticmethod
    def from_world(world: World, bounds: typing.Any, resolution: typing.SupportsFloat | typing.SupportsIndex, known_only: bool = True) -> OccupancyGrid:
        """
        Rasterise: a cell is blocked when an obstacle overlaps it. bounds ((xmin, xmax), (ymin, ymax)) [m].
        """
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __hash__(self) -> int:
        ...
    def __init__(self, blocked: typing.Any, resolution: typing.SupportsFloat | typing.SupportsIndex = 1.0, origin: typing.Any = (0.0, 0.0), unknown: typing.Any = None) -> None:
        """
        From a (rows, cols) array (nonzero = blocked); resolution [m/cell]; origin (x, y) [m] of the outer corner of cell (0, 0); unknown: optional (rows, cols) mask of the cells a map marks unknown (nonzero = unknown; planning reads only `blocked`).
        """
    def __reduce__(self) -> tuple[type, tuple[numpy.typing.NDArray[numpy.bool], float, tuple[float, float], typing.Any]]:
        ...
    def __repr__(self) -> str:
        ...
    def blocked_count(self) -> int:
        ...
    def cell_center(self, cell: tuple[int, int]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        World centre of a cell [m].
        """
    def in_bounds(self, cell: tuple[int, int]) -> bool:
        ...
    def inflated(self, radius: typing.SupportsFloat | typing.SupportsIndex) -> OccupancyGrid:
        """
        Configuration-space grid: cells within `radius` [m] of a blocked cell become blocked.
        """
    def is_blocked(self, cell: tuple[int, int]) -> bool:
        ...
    def is_unknown(self, cell: tuple[int, int]) -> bool:
        ...
    def set_blocked(self, cell: tuple[int, int], blocked: bool = True) -> None:
        ...
    def world_to_cell(self, point: typing.Any) -> tuple[int, int]:
        """
        The (row, col) containing a world point (may be out of bounds).
        """
    @property
    def blocked(self) -> numpy.typing.NDArray[numpy.bool]:
        """
        (rows, cols) bool array (a copy).
        """
    @property
    def bounds(self) -> tuple[tuple[float, float], tuple[float, float]]:
        """
        ((xmin, xmax), (ymin, ymax)) [m]
        """
    @property
    def cols(self) -> int:
        ...
    @property
    def origin(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        [m]
        """
    @property
    def resolution(self) -> float:
        """
        [m/cell]
        """
    @property
    def rows(self) -> int:
        ...
    @property
    def shape(self) -> tuple[int, int]:
        ...
    @property
    def unknown(self) -> numpy.typing.NDArray[numpy.bool]:
        """
        (rows, cols) bool array of the cells a map marks unknown (a copy; all False when none).
        """
class Command:
    """
    Velocity command: v [m/s] (>= 0), w [rad/s].
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    def __eq__(self, arg0: Command) -> bool:
        ...
    def __hash__(self) -> int:
        ...
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, v: typing.SupportsFloat | typing.SupportsIndex, w: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def __iter__(self) -> collections.abc.Iterator:
        ...
    def __reduce__(self) -> tuple[type, tuple[float, float]]:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def v(self) -> float:
        """
        [m/s]
        """
    @v.setter
    def v(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def w(self) -> float:
        """
        [rad/s]
        """
    @w.setter
    def w(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class UnicycleLimits:
    """
    Velocity and comfort limits, Eq. (3).
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    @staticmethod
    def fields() -> list[str]:
        """
        The field names, in order.
        """
    def __copy__(self) -> UnicycleLimits:
        ...
    def __deepcopy__(self, memo: dict) -> UnicycleLimits:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments (or positional, in this order): max_linear_velocity, max_angular_velocity, max_linear_acceleration, max_angular_acceleration. Each value is checked; the whole is validated (ValueError naming the field).
        """
    def __reduce__(self) -> tuple[typing.Any, tuple[type, dict]]:
        ...
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict of plain values (the constructor's keyword arguments; nested structs as dicts).
        """
    def validate(self) -> None:
        """
        Raise ValueError naming the first bad field.
        """
    @property
    def max_angular_acceleration(self) -> float:
        """
        [rad/s^2] (inf: off)
        """
    @max_angular_acceleration.setter
    def max_angular_acceleration(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_angular_velocity(self) -> float:
        """
        w_max [rad/s]
        """
    @max_angular_velocity.setter
    def max_angular_velocity(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_linear_acceleration(self) -> float:
        """
        [m/s^2] (inf: off)
        """
    @max_linear_acceleration.setter
    def max_linear_acceleration(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_linear_velocity(self) -> float:
        """
        v_max [m/s]
        """
    @max_linear_velocity.setter
    def max_linear_velocity(self, arg1: typing.Any) -> None:
        ...
class Integration:
    """
    Members:
    
      EULER
    
      EXACT_ARC
    """
    EULER: typing.ClassVar[Integration]
    EXACT_ARC: typing.ClassVar[Integration]
    __members__: typing.ClassVar[dict[str, Integration]]
    @typing.overload
    def __eq__(self, other: Integration) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: Integration) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class Unicycle:
    """
    Unicycle kinematics with limits, Eqs. (1)-(3), (6)-(8).
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    @staticmethod
    def step_euler(pose: Pose2, v: typing.SupportsFloat | typing.SupportsIndex, w: typing.SupportsFloat | typing.SupportsIndex, dt: typing.SupportsFloat | typing.SupportsIndex) -> Pose2:
        """
        Eq. (8) as written, unclamped.
        """
    @staticmethod
    def step_exact(pose: Pose2, v: typing.SupportsFloat | typing.SupportsIndex, w: typing.SupportsFloat | typing.SupportsIndex, dt: typing.SupportsFloat | typing.SupportsIndex) -> Pose2:
        """
        Exact arc of constant (v, w) over dt [s], unclamped.
        """
    def __init__(self, limits: UnicycleLimits = ...) -> None:
        ...
    def clamp(self, command: Command) -> Command:
        """
        Clamp into the limits, Eqs. (6)-(7).
        """
    def limit(self, desired: Command, previous: Command, dt: typing.SupportsFloat | typing.SupportsIndex) -> Command:
        """
        Clamp into the velocity limits and the acceleration window around `previous` for dt [s].
        """
    def step(self, pose: Pose2, command: Command, dt: typing.SupportsFloat | typing.SupportsIndex, integration: Integration = ...) -> Pose2:
        """
        Advance `pose` by the clamped command for dt [s].
        """
    @property
    def limits(self) -> UnicycleLimits:
        ...
class DStarLite:
    """
    Incremental grid planner: D* Lite (Koenig & Likhachev 2002, optimised version of Fig. 4).
    
    8-connected moves costing 1 and sqrt(2) cells, no corner cutting (a diagonal needs both cells beside
    it free), octile heuristic. After ``update_cells`` / ``move_start`` the next ``plan()`` repairs the
    previous search instead of starting over.
    
    Parameters
    ----------
    blocked : OccupancyGrid or array_like, shape (rows, cols)
        The configuration-space grid; for an array, nonzero means blocked.
    start, goal : tuple[int, int]
        (row, col) cells; outside the grid or blocked raises ValueError naming the cell.
    
    Calls on one planner from several threads are serialised (each waits for the one running, without
    holding the GIL); different planners run in parallel.
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    def __copy__(self) -> DStarLite:
        ...
    def __deepcopy__(self, memo: dict) -> DStarLite:
        ...
    @typing.overload
    def __init__(self, blocked: OccupancyGrid, start: tuple[int, int], goal: tuple[int, int]) -> None:
        ...
    @typing.overload
    def __init__(self, blocked: typing.Any, start: tuple[int, int], goal: tuple[int, int]) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def move_start(self, start: tuple[int, int]) -> None:
        """
        The chair moved to ``start`` (row, col); the next ``plan()`` reuses the search. Out of bounds raises ValueError; a blocked cell is accepted (no path).
        """
    def plan(self) -> list[tuple[int, int]]:
        """
        The optimal path, start..goal inclusive, as (row, col) tuples; ``[]`` when the goal is unreachable
        (or the start or goal cell is blocked). Releases the GIL while searching.
        """
    def update_cells(self, cells: typing.Any, blocked: typing.Any = True) -> None:
        """
        Block or free cells.
        
        Parameters
        ----------
        cells : array_like, shape (N, 2), or sequence of (row, col)
            Cells to change; any out of bounds raises ValueError (and nothing changes).
        blocked : bool or array_like of bool, shape (N,)
            One flag for all cells, or one per cell. Blocking the start or the goal is allowed: ``plan()``
            then returns ``[]`` until it is freed.
        """
    @property
    def expanded(self) -> int:
        """
        Nodes expanded by the last ``plan()``.
        """
    @property
    def goal(self) -> tuple[int, int]:
        """
        Goal cell (row, col).
        """
    @property
    def grid(self) -> OccupancyGrid:
        """
        A copy of the grid with every update applied.
        """
    @property
    def memory_bytes(self) -> int:
        """
        Bytes of search state: g and rhs (16 per cell), the queue (16 per entry, with its index) and an update buffer; the grid and its padded copy (about 2 bytes per cell) are not counted.
        """
    @property
    def path_cost(self) -> float:
        """
        Cost of the last plan [cells] (1 per straight, sqrt(2) per diagonal step); ``math.inf`` when there is no path or before the first plan.
        """
    @property
    def plans(self) -> int:
        """
        Number of ``plan()`` calls so far.
        """
    @property
    def queue_size(self) -> int:
        """
        Entries in the priority queue now (outdated ones, which the queue skips lazily, included).
        """
    @property
    def start(self) -> tuple[int, int]:
        """
        Current start cell (row, col).
        """
    @property
    def total_expanded(self) -> int:
        """
        Nodes expanded since construction.
        """
class PsoOptions:
    """
    Settings of the generic box-bounded particle swarm optimiser.
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    @staticmethod
    def constriction() -> PsoOptions:
        """
        Constriction, phi = 4.1 (default).
        """
    @staticmethod
    def fields() -> list[str]:
        """
        The field names, in order.
        """
    @staticmethod
    def inertia_weight() -> PsoOptions:
        """
        w = 0.7298, c1 = c2 = 1.49618.
        """
    @staticmethod
    def paper() -> PsoOptions:
        """
        The paper's Eq. (4): no inertia, c1 = c2 = 1.
        """
    def __copy__(self) -> PsoOptions:
        ...
    def __deepcopy__(self, memo: dict) -> PsoOptions:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments (or positional, in this order): particles, iterations, variant, inertia, cognitive, social, max_velocity_fraction, early_stop_patience, early_stop_tolerance, seed. Each value is checked; the whole is validated (ValueError naming the field).
        """
    def __reduce__(self) -> tuple[typing.Any, tuple[type, dict]]:
        ...
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict of plain values (the constructor's keyword arguments; nested structs as dicts).
        """
    def validate(self) -> None:
        """
        Raise ValueError naming the first bad field.
        """
    @property
    def cognitive(self) -> float:
        """
        c1 of Eq. (4)
        """
    @cognitive.setter
    def cognitive(self, arg1: typing.Any) -> None:
        ...
    @property
    def early_stop_patience(self) -> int:
        """
        stop after this many non-improving iterations (0: off)
        """
    @early_stop_patience.setter
    def early_stop_patience(self, arg1: typing.Any) -> None:
        ...
    @property
    def early_stop_tolerance(self) -> float:
        """
        improvement that still counts
        """
    @early_stop_tolerance.setter
    def early_stop_tolerance(self, arg1: typing.Any) -> None:
        ...
    @property
    def inertia(self) -> float:
        """
        w of the inertia variant
        """
    @inertia.setter
    def inertia(self, arg1: typing.Any) -> None:
        ...
    @property
    def iterations(self) -> int:
        """
        swarm evaluations per run
        """
    @iterations.setter
    def iterations(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_velocity_fraction(self) -> float:
        """
        velocity clamp, fraction of the box (inf: off)
        """
    @max_velocity_fraction.setter
    def max_velocity_fraction(self, arg1: typing.Any) -> None:
        ...
    @property
    def particles(self) -> int:
        """
        N (the paper's 100)
        """
    @particles.setter
    def particles(self, arg1: typing.Any) -> None:
        ...
    @property
    def seed(self) -> int:
        """
        seed of the random stream
        """
    @seed.setter
    def seed(self, arg1: typing.Any) -> None:
        ...
    @property
    def social(self) -> float:
        """
        c2 of Eq. (4)
        """
    @social.setter
    def social(self, arg1: typing.Any) -> None:
        ...
    @property
    def variant(self) -> str:
        """
        'paper' (Eq. (4)) | 'inertia' | 'constriction'
        """
    @variant.setter
    def variant(self, arg1: typing.Any) -> None:
        ...
class PsoResult:
    """
    Summary of one optimisation run.
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    def __repr__(self) -> str:
        ...
    @property
    def converged(self) -> bool:
        """
        the early stop ended the run
        """
    @property
    def evaluations(self) -> int:
        """
        objective calls
        """
    @property
    def fitness(self) -> float:
        """
        best objective value
        """
    @property
    def iterations(self) -> int:
        """
        swarm evaluations run
        """
class ParticleSwarm:
    """
    Box-bounded particle swarm minimiser (the paper's Section 3, Steps 1-4). Each minimize() continues the seeded random stream.
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    @staticmethod
    def constriction_factor(phi: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        Clerc & Kennedy's chi for phi = c1 + c2 > 4.
        """
    def __init__(self, dimension: typing.SupportsInt | typing.SupportsIndex, options: PsoOptions = ...) -> None:
        ...
    def minimize(self, objective: collections.abc.Callable, lower: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], upper: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], guesses: typing.Any = None) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], PsoResult]:
        """
        Minimise objective(x: ndarray) -> float over the box [lower, upper]. `guesses`: (k, dimension) start positions for the first k particles. Returns (best x, PsoResult).
        """
    def reseed(self, seed: typing.SupportsInt | typing.SupportsIndex) -> None:
        """
        Restart the random stream.
        """
    @property
    def dimension(self) -> int:
        ...
    @property
    def options(self) -> PsoOptions:
        ...
    @property
    def result(self) -> PsoResult:
        """
        Summary of the last run.
        """
class PlannerDiagnostics:
    """
    Diagnostics of the last compute().
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    def __repr__(self) -> str:
        ...
    @property
    def bearing_term(self) -> float:
        """
        PSO option: bearing_weight |bearing error|
        """
    @property
    def change_term(self) -> float:
        """
        PSO option: the command-change penalty
        """
    @property
    def clearance(self) -> float:
        """
        predicted clearance of the chosen command [m] (inf: nothing within range)
        """
    @property
    def clearance_term(self) -> float:
        """
        PSO: alpha3 / rho (saturated form with a finite influence distance); DWA: weighted dist score
        """
    @property
    def distance_term(self) -> float:
        """
        PSO: alpha1 d_f
        """
    @property
    def evaluations(self) -> int:
        ...
    @property
    def feasible(self) -> bool:
        """
        False when every candidate collided (the command is then a braking one)
        """
    @property
    def fitness(self) -> float:
        """
        PSO: Eq. (10) of the chosen command (lower is better); DWA: its score (higher is better); potential field: |F|
        """
    @property
    def gathered(self) -> int:
        """
        obstacles gathered near the chair
        """
    @property
    def heading_term(self) -> float:
        """
        PSO: alpha2 |dtheta_f|; DWA: weighted heading score
        """
    @property
    def iterations(self) -> int:
        ...
    @property
    def jerk_relaxed(self) -> bool:
        """
        PSO: the jerk limit gave way (nothing at it was safe or within the lateral cap), the command came from the whole comfort window
        """
    @property
    def rotating(self) -> bool:
        """
        PSO: turning on the spot toward the way-point at rest (rotate_first)
        """
    @property
    def velocity_term(self) -> float:
        """
        DWA: weighted velocity
        """
class CommandWindow:
    """
    Commands allowed at one step: velocity limits within the acceleration (and comfort) window around the last command.
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    @staticmethod
    def around(limits: UnicycleLimits, last: Command, dt: typing.SupportsFloat | typing.SupportsIndex, max_dv: typing.SupportsFloat | typing.SupportsIndex = ..., max_dw: typing.SupportsFloat | typing.SupportsIndex = ...) -> CommandWindow:
        """
        The window for `limits` around the last command over dt [s], narrowed by comfort limits max_dv [m/s], max_dw [rad/s] per step.
        """
    def __repr__(self) -> str:
        ...
    def clamp(self, command: Command) -> Command:
        ...
    def contains(self, command: Command, tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-12) -> bool:
        ...
    @property
    def v_max(self) -> float:
        """
        [m/s]
        """
    @property
    def v_min(self) -> float:
        """
        [m/s]
        """
    @property
    def w_max(self) -> float:
        """
        [rad/s]
        """
    @property
    def w_min(self) -> float:
        """
        [rad/s]
        """
class ArcCheck:
    """
    Result of a continuous collision check along an arc.
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    @property
    def collision(self) -> bool:
        ...
    @property
    def min_clearance(self) -> float:
        """
        [m]
        """
    @property
    def queries(self) -> int:
        ...
    @property
    def time(self) -> float:
        """
        first contact [s] (the duration when free)
        """
class LocalClearance:
    """
    Clearance of a footprint against the obstacles gathered near the chair, as the planners compute it (closed form or FCL).
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    def __init__(self, footprint: Footprint, clearance_backend: typing.Any = 'fcl') -> None:
        ...
    def check_arc(self, start: Pose2, v: typing.SupportsFloat | typing.SupportsIndex, w: typing.SupportsFloat | typing.SupportsIndex, duration: typing.SupportsFloat | typing.SupportsIndex, margin: typing.SupportsFloat | typing.SupportsIndex = 0.0, start_clearance: typing.SupportsFloat | typing.SupportsIndex = ..., free_after: typing.SupportsFloat | typing.SupportsIndex = ..., max_queries: typing.SupportsInt | typing.SupportsIndex = 64, track_cap: typing.SupportsFloat | typing.SupportsIndex = 0.0, first_contact: bool = True, probe_first: typing.SupportsFloat | typing.SupportsIndex = ..., slack: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> ArcCheck:
        """
        Continuous collision check along the arc of constant (v [m/s], w [rad/s]) for `duration` [s], with clearance `margin` [m] (conservative advancement; `slack` [m]: allowed dip below the margin between checked poses). ValueError for NaN input.
        """
    def clearance(self, pose: Pose2, cap: typing.SupportsFloat | typing.SupportsIndex = ...) -> float:
        """
        Distance [m] from the footprint at `pose` to the nearest gathered obstacle (<= 0 on contact; inf when none is nearer than `cap`).
        """
    def gather(self, world: typing.Any, radius: typing.SupportsFloat | typing.SupportsIndex, center: typing.Any) -> None:
        """
        Gather the obstacles whose bounding box overlaps the square of half-width `radius` [m] (inf: all) around `center` (x, y) [m].
        """
    def sweep_rate(self, v: typing.SupportsFloat | typing.SupportsIndex, w: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        Fastest speed of any footprint point for the command (v, w) [m/s].
        """
    @property
    def gathered(self) -> int:
        ...
class LocalPlanner:
    """
    A local motion planner (PSO, potential field, DWA, pure pursuit).
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    def compute(self, pose: Pose2, waypoint: typing.Any, world: typing.Any, last_command: Command = ..., last_acceleration: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> Command:
        """
        The command (v [m/s] >= 0, w [rad/s]) for the next control period, from `pose` toward `waypoint` (x, y) [m] among the (perceived) obstacles of `world`. `last_command`: the command applied during the previous period (acceleration limits, warm start); `last_acceleration`: its longitudinal acceleration [m/s^2] (the PSO's jerk limit).
        """
    def reset(self) -> None:
        """
        Forget warm-start state; restart the random stream.
        """
    @property
    def diagnostics(self) -> PlannerDiagnostics:
        """
        Diagnostics of the last compute().
        """
    @property
    def dt(self) -> float:
        """
        control period the planner plans for [s]
        """
    @property
    def limits(self) -> UnicycleLimits:
        """
        limits its commands keep
        """
    @property
    def name(self) -> str:
        """
        'pso', 'potential-field', 'dwa' or 'pure-pursuit'
        """
class PlannerParamsBase:
    """
    What every planner's params share: dt [s], limits, safety_margin [m], clearance_backend.
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
class PsoParams(PlannerParamsBase):
    """
    Parameters of PsoPlanner. The defaults are the improved planner; PsoParams.paper() is the paper's planner exactly (Eq. (4) without inertia, one Euler period, Eq. (10)). The swarm settings (particles, iterations, variant, ..., seed) are the nested PsoOptions `swarm`, shown flat.
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    @staticmethod
    def fields() -> list[str]:
        """
        The field names, in order.
        """
    @staticmethod
    def paper() -> PsoParams:
        """
        The paper's planner exactly (every option beyond the paper off).
        """
    def __copy__(self) -> PsoParams:
        ...
    def __deepcopy__(self, memo: dict) -> PsoParams:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments (or positional, in this order): dt, limits, particles, iterations, variant, inertia, cognitive, social, max_velocity_fraction, early_stop_patience, early_stop_tolerance, seed, alpha1, alpha2, alpha3, horizon_steps, integration, check_arc, influence_distance, bearing_weight, warm_start, brake_candidate, comfort_max_dv, comfort_max_dw, comfort_max_jerk, jerk_clearance, max_lateral_acceleration, comfort_turn_rate, turn_rate_weight, rotate_first, rotate_done, speed_margin, change_weight_v, change_weight_w, safety_margin, clearance_backend. Each value is checked; the whole is validated (ValueError naming the field).
        """
    def __reduce__(self) -> tuple[typing.Any, tuple[type, dict]]:
        ...
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict of plain values (the constructor's keyword arguments; nested structs as dicts).
        """
    def validate(self) -> None:
        """
        Raise ValueError naming the first bad field.
        """
    @property
    def alpha1(self) -> float:
        """
        weight of d_f, Eq. (10) [1/m^2]
        """
    @alpha1.setter
    def alpha1(self, arg1: typing.Any) -> None:
        ...
    @property
    def alpha2(self) -> float:
        """
        weight of |dtheta_f|, Eq. (10) [1/rad]
        """
    @alpha2.setter
    def alpha2(self, arg1: typing.Any) -> None:
        ...
    @property
    def alpha3(self) -> float:
        """
        weight of 1/rho, Eq. (10) [m]
        """
    @alpha3.setter
    def alpha3(self, arg1: typing.Any) -> None:
        ...
    @property
    def bearing_weight(self) -> float:
        """
        weight of the bearing error [1/rad]
        """
    @bearing_weight.setter
    def bearing_weight(self, arg1: typing.Any) -> None:
        ...
    @property
    def brake_candidate(self) -> bool:
        """
        one particle starts at the strongest braking command
        """
    @brake_candidate.setter
    def brake_candidate(self, arg1: typing.Any) -> None:
        ...
    @property
    def change_weight_v(self) -> float:
        """
        command-change penalty on (v - v_last)^2 [1/(m/s)^2] (0: off)
        """
    @change_weight_v.setter
    def change_weight_v(self, arg1: typing.Any) -> None:
        ...
    @property
    def change_weight_w(self) -> float:
        """
        command-change penalty on (w - w_last)^2 [1/(rad/s)^2] (0: off)
        """
    @change_weight_w.setter
    def change_weight_w(self, arg1: typing.Any) -> None:
        ...
    @property
    def check_arc(self) -> bool:
        """
        continuous collision check along the arc
        """
    @check_arc.setter
    def check_arc(self, arg1: typing.Any) -> None:
        ...
    @property
    def clearance_backend(self) -> str:
        """
        'analytic' | 'fcl'
        """
    @clearance_backend.setter
    def clearance_backend(self, arg1: typing.Any) -> None:
        ...
    @property
    def cognitive(self) -> float:
        """
        c1 of Eq. (4)
        """
    @cognitive.setter
    def cognitive(self, arg1: typing.Any) -> None:
        ...
    @property
    def comfort_max_dv(self) -> float:
        """
        [m/s per step] (inf: off)
        """
    @comfort_max_dv.setter
    def comfort_max_dv(self, arg1: typing.Any) -> None:
        ...
    @property
    def comfort_max_dw(self) -> float:
        """
        [rad/s per step] (inf: off)
        """
    @comfort_max_dw.setter
    def comfort_max_dw(self, arg1: typing.Any) -> None:
        ...
    @property
    def comfort_max_jerk(self) -> float:
        """
        longitudinal jerk limit [m/s^3] (inf: off)
        """
    @comfort_max_jerk.setter
    def comfort_max_jerk(self, arg1: typing.Any) -> None:
        ...
    @property
    def comfort_turn_rate(self) -> float:
        """
        comfort turn rate |w| [rad/s], a penalty beyond it (inf: off)
        """
    @comfort_turn_rate.setter
    def comfort_turn_rate(self, arg1: typing.Any) -> None:
        ...
    @property
    def dt(self) -> float:
        """
        control period dT [s]
        """
    @dt.setter
    def dt(self, arg1: typing.Any) -> None:
        ...
    @property
    def early_stop_patience(self) -> int:
        """
        stop after this many non-improving iterations (0: off)
        """
    @early_stop_patience.setter
    def early_stop_patience(self, arg1: typing.Any) -> None:
        ...
    @property
    def early_stop_tolerance(self) -> float:
        """
        improvement that still counts
        """
    @early_stop_tolerance.setter
    def early_stop_tolerance(self, arg1: typing.Any) -> None:
        ...
    @property
    def horizon_steps(self) -> int:
        """
        prediction horizon [periods]
        """
    @horizon_steps.setter
    def horizon_steps(self, arg1: typing.Any) -> None:
        ...
    @property
    def inertia(self) -> float:
        """
        w of the inertia variant
        """
    @inertia.setter
    def inertia(self, arg1: typing.Any) -> None:
        ...
    @property
    def influence_distance(self) -> float:
        """
        saturation of the clearance term [m] (inf: the paper's alpha3/rho)
        """
    @influence_distance.setter
    def influence_distance(self, arg1: typing.Any) -> None:
        ...
    @property
    def integration(self) -> str:
        """
        'euler' (Eq. (8)) | 'exact-arc'
        """
    @integration.setter
    def integration(self, arg1: typing.Any) -> None:
        ...
    @property
    def iterations(self) -> int:
        """
        swarm evaluations per run
        """
    @iterations.setter
    def iterations(self, arg1: typing.Any) -> None:
        ...
    @property
    def jerk_clearance(self) -> float:
        """
        the jerk limit holds only where the clearance exceeds this [m]
        """
    @jerk_clearance.setter
    def jerk_clearance(self, arg1: typing.Any) -> None:
        ...
    @property
    def limits(self) -> UnicycleLimits:
        """
        velocity and acceleration limits
        """
    @limits.setter
    def limits(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_lateral_acceleration(self) -> float:
        """
        lateral comfort cap |v w| [m/s^2], a penalty beyond it (inf: off)
        """
    @max_lateral_acceleration.setter
    def max_lateral_acceleration(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_velocity_fraction(self) -> float:
        """
        velocity clamp, fraction of the box (inf: off)
        """
    @max_velocity_fraction.setter
    def max_velocity_fraction(self, arg1: typing.Any) -> None:
        ...
    @property
    def particles(self) -> int:
        """
        N (the paper's 100)
        """
    @particles.setter
    def particles(self, arg1: typing.Any) -> None:
        ...
    @property
    def rotate_done(self) -> float:
        """
        ... until within this of it [rad]
        """
    @rotate_done.setter
    def rotate_done(self, arg1: typing.Any) -> None:
        ...
    @property
    def rotate_first(self) -> float:
        """
        at rest, turn on the spot first toward a way-point this far off the heading [rad] (inf: off)
        """
    @rotate_first.setter
    def rotate_first(self, arg1: typing.Any) -> None:
        ...
    @property
    def safety_margin(self) -> float:
        """
        clearance that counts as contact [m]
        """
    @safety_margin.setter
    def safety_margin(self, arg1: typing.Any) -> None:
        ...
    @property
    def seed(self) -> int:
        """
        seed of the random stream
        """
    @seed.setter
    def seed(self, arg1: typing.Any) -> None:
        ...
    @property
    def social(self) -> float:
        """
        c2 of Eq. (4)
        """
    @social.setter
    def social(self, arg1: typing.Any) -> None:
        ...
    @property
    def speed_margin(self) -> float:
        """
        the hard margin grows by this times the speed [s] (0: fixed safety_margin)
        """
    @speed_margin.setter
    def speed_margin(self, arg1: typing.Any) -> None:
        ...
    @property
    def swarm(self) -> PsoOptions:
        """
        the swarm settings (a copy)
        """
    @swarm.setter
    def swarm(self, arg1: PsoOptions) -> None:
        ...
    @property
    def turn_rate_weight(self) -> float:
        """
        the penalty per rad/s above comfort_turn_rate [1/(rad/s)]
        """
    @turn_rate_weight.setter
    def turn_rate_weight(self, arg1: typing.Any) -> None:
        ...
    @property
    def variant(self) -> str:
        """
        'paper' (Eq. (4)) | 'inertia' | 'constriction'
        """
    @variant.setter
    def variant(self, arg1: typing.Any) -> None:
        ...
    @property
    def warm_start(self) -> bool:
        """
        one particle starts at the last command
        """
    @warm_start.setter
    def warm_start(self, arg1: typing.Any) -> None:
        ...
class PotentialFieldParams(PlannerParamsBase):
    """
    Parameters of PotentialFieldPlanner.
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    @staticmethod
    def fields() -> list[str]:
        """
        The field names, in order.
        """
    def __copy__(self) -> PotentialFieldParams:
        ...
    def __deepcopy__(self, memo: dict) -> PotentialFieldParams:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments (or positional, in this order): dt, limits, speed, attraction_gain, repulsion_gain, influence_distance, heading_gain, slow_down_radius, safety_margin, clearance_backend. Each value is checked; the whole is validated (ValueError naming the field).
        """
    def __reduce__(self) -> tuple[typing.Any, tuple[type, dict]]:
        ...
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict of plain values (the constructor's keyword arguments; nested structs as dicts).
        """
    def validate(self) -> None:
        """
        Raise ValueError naming the first bad field.
        """
    @property
    def attraction_gain(self) -> float:
        """
        [1]
        """
    @attraction_gain.setter
    def attraction_gain(self, arg1: typing.Any) -> None:
        ...
    @property
    def clearance_backend(self) -> str:
        """
        'analytic' | 'fcl'
        """
    @clearance_backend.setter
    def clearance_backend(self, arg1: typing.Any) -> None:
        ...
    @property
    def dt(self) -> float:
        """
        control period dT [s]
        """
    @dt.setter
    def dt(self, arg1: typing.Any) -> None:
        ...
    @property
    def heading_gain(self) -> float:
        """
        [1/s]
        """
    @heading_gain.setter
    def heading_gain(self, arg1: typing.Any) -> None:
        ...
    @property
    def influence_distance(self) -> float:
        """
        d0 [m]
        """
    @influence_distance.setter
    def influence_distance(self, arg1: typing.Any) -> None:
        ...
    @property
    def limits(self) -> UnicycleLimits:
        """
        velocity and acceleration limits
        """
    @limits.setter
    def limits(self, arg1: typing.Any) -> None:
        ...
    @property
    def repulsion_gain(self) -> float:
        """
        eta [m^3]
        """
    @repulsion_gain.setter
    def repulsion_gain(self, arg1: typing.Any) -> None:
        ...
    @property
    def safety_margin(self) -> float:
        """
        clearance that counts as contact [m]
        """
    @safety_margin.setter
    def safety_margin(self, arg1: typing.Any) -> None:
        ...
    @property
    def slow_down_radius(self) -> float:
        """
        [m] (0: off)
        """
    @slow_down_radius.setter
    def slow_down_radius(self, arg1: typing.Any) -> None:
        ...
    @property
    def speed(self) -> float:
        """
        constant v [m/s]
        """
    @speed.setter
    def speed(self, arg1: typing.Any) -> None:
        ...
class DwaParams(PlannerParamsBase):
    """
    Parameters of DwaPlanner.
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    @staticmethod
    def fields() -> list[str]:
        """
        The field names, in order.
        """
    def __copy__(self) -> DwaParams:
        ...
    def __deepcopy__(self, memo: dict) -> DwaParams:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments (or positional, in this order): dt, limits, horizon, v_samples, w_samples, heading_weight, clearance_weight, velocity_weight, clearance_cap, braking_deceleration, safety_margin, clearance_backend. Each value is checked; the whole is validated (ValueError naming the field).
        """
    def __reduce__(self) -> tuple[typing.Any, tuple[type, dict]]:
        ...
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict of plain values (the constructor's keyword arguments; nested structs as dicts).
        """
    def validate(self) -> None:
        """
        Raise ValueError naming the first bad field.
        """
    @property
    def braking_deceleration(self) -> float:
        """
        [m/s^2]
        """
    @braking_deceleration.setter
    def braking_deceleration(self, arg1: typing.Any) -> None:
        ...
    @property
    def clearance_backend(self) -> str:
        """
        'analytic' | 'fcl'
        """
    @clearance_backend.setter
    def clearance_backend(self, arg1: typing.Any) -> None:
        ...
    @property
    def clearance_cap(self) -> float:
        """
        [m]
        """
    @clearance_cap.setter
    def clearance_cap(self, arg1: typing.Any) -> None:
        ...
    @property
    def clearance_weight(self) -> float:
        """
        beta
        """
    @clearance_weight.setter
    def clearance_weight(self, arg1: typing.Any) -> None:
        ...
    @property
    def dt(self) -> float:
        """
        control period dT [s]
        """
    @dt.setter
    def dt(self, arg1: typing.Any) -> None:
        ...
    @property
    def heading_weight(self) -> float:
        """
        alpha
        """
    @heading_weight.setter
    def heading_weight(self, arg1: typing.Any) -> None:
        ...
    @property
    def horizon(self) -> float:
        """
        rollout time [s]
        """
    @horizon.setter
    def horizon(self, arg1: typing.Any) -> None:
        ...
    @property
    def limits(self) -> UnicycleLimits:
        """
        velocity and acceleration limits
        """
    @limits.setter
    def limits(self, arg1: typing.Any) -> None:
        ...
    @property
    def safety_margin(self) -> float:
        """
        clearance that counts as contact [m]
        """
    @safety_margin.setter
    def safety_margin(self, arg1: typing.Any) -> None:
        ...
    @property
    def v_samples(self) -> int:
        """
        samples of v across the window
        """
    @v_samples.setter
    def v_samples(self, arg1: typing.Any) -> None:
        ...
    @property
    def velocity_weight(self) -> float:
        """
        gamma
        """
    @velocity_weight.setter
    def velocity_weight(self, arg1: typing.Any) -> None:
        ...
    @property
    def w_samples(self) -> int:
        """
        samples of w across the window
        """
    @w_samples.setter
    def w_samples(self, arg1: typing.Any) -> None:
        ...
class PurePursuitParams(PlannerParamsBase):
    """
    Parameters of PurePursuitPlanner: Nav2's Regulated Pure Pursuit parameters (same names), with the distances that go with a speed scaled to the 0.8 m/s chair.
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    @staticmethod
    def fields() -> list[str]:
        """
        The field names, in order.
        """
    def __copy__(self) -> PurePursuitParams:
        ...
    def __deepcopy__(self, memo: dict) -> PurePursuitParams:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments (or positional, in this order): dt, limits, desired_linear_vel, lookahead_dist, use_velocity_scaled_lookahead_dist, min_lookahead_dist, max_lookahead_dist, lookahead_time, use_regulated_linear_velocity_scaling, regulated_linear_scaling_min_radius, regulated_linear_scaling_min_speed, use_cost_regulated_linear_velocity_scaling, cost_scaling_dist, cost_scaling_gain, min_approach_linear_velocity, approach_velocity_scaling_dist, use_rotate_to_heading, rotate_to_heading_min_angle, rotate_to_heading_angular_vel, use_collision_detection, max_allowed_time_to_collision, safety_margin, clearance_backend. Each value is checked; the whole is validated (ValueError naming the field).
        """
    def __reduce__(self) -> tuple[typing.Any, tuple[type, dict]]:
        ...
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict of plain values (the constructor's keyword arguments; nested structs as dicts).
        """
    def validate(self) -> None:
        """
        Raise ValueError naming the first bad field.
        """
    @property
    def approach_velocity_scaling_dist(self) -> float:
        """
        [m]
        """
    @approach_velocity_scaling_dist.setter
    def approach_velocity_scaling_dist(self, arg1: typing.Any) -> None:
        ...
    @property
    def clearance_backend(self) -> str:
        """
        'analytic' | 'fcl'
        """
    @clearance_backend.setter
    def clearance_backend(self, arg1: typing.Any) -> None:
        ...
    @property
    def cost_scaling_dist(self) -> float:
        """
        [m]
        """
    @cost_scaling_dist.setter
    def cost_scaling_dist(self, arg1: typing.Any) -> None:
        ...
    @property
    def cost_scaling_gain(self) -> float:
        """
        [1]
        """
    @cost_scaling_gain.setter
    def cost_scaling_gain(self, arg1: typing.Any) -> None:
        ...
    @property
    def desired_linear_vel(self) -> float:
        """
        [m/s]
        """
    @desired_linear_vel.setter
    def desired_linear_vel(self, arg1: typing.Any) -> None:
        ...
    @property
    def dt(self) -> float:
        """
        control period dT [s]
        """
    @dt.setter
    def dt(self, arg1: typing.Any) -> None:
        ...
    @property
    def limits(self) -> UnicycleLimits:
        """
        velocity and acceleration limits
        """
    @limits.setter
    def limits(self, arg1: typing.Any) -> None:
        ...
    @property
    def lookahead_dist(self) -> float:
        """
        [m]
        """
    @lookahead_dist.setter
    def lookahead_dist(self, arg1: typing.Any) -> None:
        ...
    @property
    def lookahead_time(self) -> float:
        """
        [s]
        """
    @lookahead_time.setter
    def lookahead_time(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_allowed_time_to_collision(self) -> float:
        """
        [s]
        """
    @max_allowed_time_to_collision.setter
    def max_allowed_time_to_collision(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_lookahead_dist(self) -> float:
        """
        [m]
        """
    @max_lookahead_dist.setter
    def max_lookahead_dist(self, arg1: typing.Any) -> None:
        ...
    @property
    def min_approach_linear_velocity(self) -> float:
        """
        [m/s]
        """
    @min_approach_linear_velocity.setter
    def min_approach_linear_velocity(self, arg1: typing.Any) -> None:
        ...
    @property
    def min_lookahead_dist(self) -> float:
        """
        [m]
        """
    @min_lookahead_dist.setter
    def min_lookahead_dist(self, arg1: typing.Any) -> None:
        ...
    @property
    def regulated_linear_scaling_min_radius(self) -> float:
        """
        [m]
        """
    @regulated_linear_scaling_min_radius.setter
    def regulated_linear_scaling_min_radius(self, arg1: typing.Any) -> None:
        ...
    @property
    def regulated_linear_scaling_min_speed(self) -> float:
        """
        [m/s]
        """
    @regulated_linear_scaling_min_speed.setter
    def regulated_linear_scaling_min_speed(self, arg1: typing.Any) -> None:
        ...
    @property
    def rotate_to_heading_angular_vel(self) -> float:
        """
        [rad/s]
        """
    @rotate_to_heading_angular_vel.setter
    def rotate_to_heading_angular_vel(self, arg1: typing.Any) -> None:
        ...
    @property
    def rotate_to_heading_min_angle(self) -> float:
        """
        [rad]
        """
    @rotate_to_heading_min_angle.setter
    def rotate_to_heading_min_angle(self, arg1: typing.Any) -> None:
        ...
    @property
    def safety_margin(self) -> float:
        """
        clearance that counts as contact [m]
        """
    @safety_margin.setter
    def safety_margin(self, arg1: typing.Any) -> None:
        ...
    @property
    def use_collision_detection(self) -> bool:
        ...
    @use_collision_detection.setter
    def use_collision_detection(self, arg1: typing.Any) -> None:
        ...
    @property
    def use_cost_regulated_linear_velocity_scaling(self) -> bool:
        ...
    @use_cost_regulated_linear_velocity_scaling.setter
    def use_cost_regulated_linear_velocity_scaling(self, arg1: typing.Any) -> None:
        ...
    @property
    def use_regulated_linear_velocity_scaling(self) -> bool:
        ...
    @use_regulated_linear_velocity_scaling.setter
    def use_regulated_linear_velocity_scaling(self, arg1: typing.Any) -> None:
        ...
    @property
    def use_rotate_to_heading(self) -> bool:
        ...
    @use_rotate_to_heading.setter
    def use_rotate_to_heading(self, arg1: typing.Any) -> None:
        ...
    @property
    def use_velocity_scaled_lookahead_dist(self) -> bool:
        ...
    @use_velocity_scaled_lookahead_dist.setter
    def use_velocity_scaled_lookahead_dist(self, arg1: typing.Any) -> None:
        ...
class PsoCandidate:
    """
    One command scored by Eq. (10).
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    @property
    def bearing_term(self) -> float:
        ...
    @property
    def change_term(self) -> float:
        ...
    @property
    def clearance(self) -> float:
        """
        rho at the predicted pose [m]
        """
    @property
    def clearance_term(self) -> float:
        ...
    @property
    def collision(self) -> bool:
        ...
    @property
    def distance_term(self) -> float:
        ...
    @property
    def fitness(self) -> float:
        ...
    @property
    def heading_term(self) -> float:
        ...
    @property
    def predicted(self) -> Pose2:
        """
        predicted pose after the horizon
        """
class PsoPlanner(LocalPlanner):
    """
    The paper's PSO motion planner (Eqs. (4)-(10)).
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    def __init__(self, params: PsoParams = ..., footprint: Footprint = ...) -> None:
        ...
    def evaluate(self, command: Command) -> PsoCandidate:
        """
        Eq. (10) for `command` at the state of the last prepare()/compute().
        """
    def evaluate_grid(self, v: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], w: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Fitness on the grid v x w (arrays [m/s], [rad/s]) -> (len(v), len(w)) array.
        """
    def prepare(self, pose: Pose2, waypoint: typing.Any, world: typing.Any, last_command: Command = ..., last_acceleration: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        Set up a step (window, gathered obstacles) without optimising; then evaluate().
        """
    @property
    def comfort_window(self) -> CommandWindow:
        """
        the last step's comfort window without the jerk limit
        """
    @property
    def footprint(self) -> Footprint:
        ...
    @property
    def params(self) -> PsoParams:
        ...
    @property
    def window(self) -> CommandWindow:
        """
        command window of the last step (at the jerk limit)
        """
class PotentialFieldPlanner(LocalPlanner):
    """
    The paper's baseline: attraction to the way-point, Khatib repulsion, constant v.
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    def __init__(self, params: PotentialFieldParams = ..., footprint: Footprint = ...) -> None:
        ...
    @property
    def footprint(self) -> Footprint:
        ...
    @property
    def force(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        total force of the last compute() [1]
        """
    @property
    def params(self) -> PotentialFieldParams:
        ...
    @property
    def repulsion(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        repulsive part of the last force [1]
        """
class DwaPlanner(LocalPlanner):
    """
    Dynamic Window Approach (Fox, Burgard & Thrun 1997).
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    def __init__(self, params: DwaParams = ..., footprint: Footprint = ...) -> None:
        ...
    @property
    def footprint(self) -> Footprint:
        ...
    @property
    def params(self) -> DwaParams:
        ...
    @property
    def window(self) -> CommandWindow:
        """
        dynamic window of the last step
        """
class PurePursuitStep:
    """
    What the last compute() of a PurePursuitPlanner did.
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    def __repr__(self) -> str:
        ...
    @property
    def approach_velocity(self) -> float:
        """
        [m/s]
        """
    @property
    def bearing(self) -> float:
        """
        carrot direction minus heading [rad]
        """
    @property
    def braking_scale(self) -> float:
        """
        factor the collision check scaled the command by (1: no braking)
        """
    @property
    def carrot(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        look-ahead point (x, y) [m]
        """
    @property
    def carrot_distance(self) -> float:
        """
        distance to the carrot, the L of the curvature [m]
        """
    @property
    def collision_time(self) -> float:
        """
        first predicted contact on the commanded arc [s] (inf: none)
        """
    @property
    def curvature(self) -> float:
        """
        2 sin(bearing) / L [1/m]
        """
    @property
    def curvature_velocity(self) -> float:
        """
        [m/s]
        """
    @property
    def lookahead(self) -> float:
        """
        L in use [m]
        """
    @property
    def proximity_velocity(self) -> float:
        """
        [m/s]
        """
    @property
    def regulated_velocity(self) -> float:
        """
        regulated speed before the window and the collision check [m/s]
        """
    @property
    def rotating(self) -> bool:
        """
        turning on the spot
        """
    @property
    def start_clearance(self) -> float:
        """
        footprint clearance at the pose [m] (inf: none near)
        """
    @property
    def unblocking(self) -> bool:
        """
        the arc was blocked: turning on the spot instead
        """
class PurePursuitPlanner(LocalPlanner):
    """
    Regulated Pure Pursuit (Macenski et al. 2023; ROS 2 Nav2's RPP controller) toward the way-point: k = 2 sin(alpha) / L, speed regulated by curvature, proximity and approach, rotation on the spot, braking on a predicted collision.
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    def __init__(self, params: PurePursuitParams = ..., footprint: Footprint = ...) -> None:
        ...
    @property
    def footprint(self) -> Footprint:
        ...
    @property
    def last_step(self) -> PurePursuitStep:
        """
        look-ahead, curvature and regulations of the last compute()
        """
    @property
    def params(self) -> PurePursuitParams:
        ...
    @property
    def window(self) -> CommandWindow:
        """
        acceleration window of the last step
        """
class VelocitySmootherParams:
    """
    Limits of the velocity smoother, per axis (linear v, angular w). Acceleration, deceleration and
    jerk limits are positive magnitudes (Nav2 writes max_decel negative); a jerk limit of inf is off.
    Defaults: UnicycleLimits' velocities (0.8 m/s, 1.5 rad/s), no reversing, 0.5 m/s^2 up and
    1.0 m/s^2 down, 1.0 and 1.5 rad/s^2, no jerk limit, no deadband, scale_velocities=True.
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    @staticmethod
    def fields() -> list[str]:
        """
        The field names, in order.
        """
    def __copy__(self) -> VelocitySmootherParams:
        ...
    def __deepcopy__(self, memo: dict) -> VelocitySmootherParams:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments (or positional, in this order): max_linear_velocity, min_linear_velocity, max_angular_velocity, min_angular_velocity, max_linear_accel, max_linear_decel, max_angular_accel, max_angular_decel, max_linear_jerk, max_angular_jerk, linear_deadband, angular_deadband, scale_velocities. Each value is checked; the whole is validated (ValueError naming the field).
        """
    def __reduce__(self) -> tuple[typing.Any, tuple[type, dict]]:
        ...
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict of plain values (the constructor's keyword arguments; nested structs as dicts).
        """
    def validate(self) -> None:
        """
        Raise ValueError naming the first bad field.
        """
    @property
    def angular_deadband(self) -> float:
        """
        |w| below it is sent as 0 [rad/s]
        """
    @angular_deadband.setter
    def angular_deadband(self, arg1: typing.Any) -> None:
        ...
    @property
    def linear_deadband(self) -> float:
        """
        |v| below it is sent as 0 [m/s]
        """
    @linear_deadband.setter
    def linear_deadband(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_angular_accel(self) -> float:
        """
        [rad/s^2]
        """
    @max_angular_accel.setter
    def max_angular_accel(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_angular_decel(self) -> float:
        """
        a magnitude [rad/s^2]
        """
    @max_angular_decel.setter
    def max_angular_decel(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_angular_jerk(self) -> float:
        """
        [rad/s^3] (inf: off)
        """
    @max_angular_jerk.setter
    def max_angular_jerk(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_angular_velocity(self) -> float:
        """
        [rad/s], > 0
        """
    @max_angular_velocity.setter
    def max_angular_velocity(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_linear_accel(self) -> float:
        """
        speeding up [m/s^2]
        """
    @max_linear_accel.setter
    def max_linear_accel(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_linear_decel(self) -> float:
        """
        slowing down, a magnitude [m/s^2]
        """
    @max_linear_decel.setter
    def max_linear_decel(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_linear_jerk(self) -> float:
        """
        [m/s^3] (inf: off)
        """
    @max_linear_jerk.setter
    def max_linear_jerk(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_linear_velocity(self) -> float:
        """
        [m/s], > 0
        """
    @max_linear_velocity.setter
    def max_linear_velocity(self, arg1: typing.Any) -> None:
        ...
    @property
    def min_angular_velocity(self) -> float:
        """
        [rad/s], <= 0
        """
    @min_angular_velocity.setter
    def min_angular_velocity(self, arg1: typing.Any) -> None:
        ...
    @property
    def min_linear_velocity(self) -> float:
        """
        [m/s], <= 0 (0: never reverse)
        """
    @min_linear_velocity.setter
    def min_linear_velocity(self, arg1: typing.Any) -> None:
        ...
    @property
    def scale_velocities(self) -> bool:
        """
        one factor for both axes' change: keeps the curvature (Nav2's scale_velocities)
        """
    @scale_velocities.setter
    def scale_velocities(self, arg1: typing.Any) -> None:
        ...
class VelocitySmoother:
    """
    A velocity smoother between the local planner and the chair, after Nav2's velocity_smoother with
    OPEN_LOOP feedback: the last command sent stands for the chair's velocity. Each step clamps the
    request into the velocity limits, limits each axis' change to its acceleration (or deceleration)
    limit times dt and, optionally, the change of acceleration to the jerk limit times dt (easing off
    to land on the request without overshooting); with scale_velocities both changes shrink by one
    factor, so from rest the command keeps the requested curvature w / v. v never goes below 0 when
    the request and the last command are both >= 0. Keeps the last acceleration (reset() forgets
    it).
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    def __init__(self, params: VelocitySmootherParams = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def reset(self) -> None:
        """
        Forget the last acceleration.
        """
    def smooth(self, desired: Command, last: Command, dt: typing.SupportsFloat | typing.SupportsIndex) -> Command:
        """
        The command to send for one period dt [s] after `last` (the command sent before), given the planner's `desired` one.
        """
    def smooth_sequence(self, v: typing.Any, w: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, last: Command = ...) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        Smooth a sequence of requests v [m/s], w [rad/s] (1-D, same length) at period dt [s], each output the next step's `last`, starting after `last`: (v_out, w_out) arrays. Keeps the smoother's acceleration state, as that many smooth() calls would.
        """
    @property
    def last_angular_accel(self) -> float:
        """
        (w_out - w_last) / dt of the last step [rad/s^2]
        """
    @property
    def last_linear_accel(self) -> float:
        """
        (v_out - v_last) / dt of the last step [m/s^2]
        """
    @property
    def params(self) -> VelocitySmootherParams:
        """
        A copy of the params.
        """
class SensorParams:
    """
    Range-finder parameters.
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    @staticmethod
    def fields() -> list[str]:
        """
        The field names, in order.
        """
    def __copy__(self) -> SensorParams:
        ...
    def __deepcopy__(self, memo: dict) -> SensorParams:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments (or positional, in this order): beams, field_of_view, max_range, range_noise_std, mounting, seed. Each value is checked; the whole is validated (ValueError naming the field).
        """
    def __reduce__(self) -> tuple[typing.Any, tuple[type, dict]]:
        ...
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict of plain values (the constructor's keyword arguments; nested structs as dicts).
        """
    def validate(self) -> None:
        """
        Raise ValueError naming the first bad field.
        """
    @property
    def beams(self) -> int:
        """
        number of beams
        """
    @beams.setter
    def beams(self, arg1: typing.Any) -> None:
        ...
    @property
    def field_of_view(self) -> float:
        """
        angular span centred on the heading [rad]
        """
    @field_of_view.setter
    def field_of_view(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_range(self) -> float:
        """
        [m]
        """
    @max_range.setter
    def max_range(self, arg1: typing.Any) -> None:
        ...
    @property
    def mounting(self) -> Pose2:
        """
        sensor pose in the body frame [m, rad]
        """
    @mounting.setter
    def mounting(self, arg1: typing.Any) -> None:
        ...
    @property
    def range_noise_std(self) -> float:
        """
        Gaussian noise on each hit range [m]
        """
    @range_noise_std.setter
    def range_noise_std(self, arg1: typing.Any) -> None:
        ...
    @property
    def seed(self) -> int:
        """
        seed of the noise
        """
    @seed.setter
    def seed(self, arg1: typing.Any) -> None:
        ...
class Scan:
    """
    One range scan: per-beam arrays and the hits.
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    @property
    def angles(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        world direction of each beam (beams,) [rad]
        """
    @property
    def cells(self) -> numpy.typing.NDArray[numpy.int64]:
        """
        grid cells the hits fall in, each once (K, 2) (row, col)
        """
    @property
    def hit(self) -> numpy.typing.NDArray[numpy.bool]:
        """
        whether each beam returned (beams,) bool
        """
    @property
    def hit_beams(self) -> numpy.typing.NDArray[numpy.int64]:
        """
        beam index of each hit (N,)
        """
    @property
    def hit_ranges(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        ranges of the hits (N,) [m]
        """
    @property
    def origin(self) -> Pose2:
        """
        world pose of the sensor [m, rad]
        """
    @property
    def points(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        hit points (N, 2) [m]
        """
    @property
    def ranges(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        measured range of each beam, max_range when nothing returned (beams,) [m]
        """
class LaserScan:
    """
    A scan in the layout of ROS sensor_msgs/LaserScan, mounted on the chair.
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    def __init__(self, *, angle_min: typing.SupportsFloat | typing.SupportsIndex, angle_increment: typing.SupportsFloat | typing.SupportsIndex, range_min: typing.SupportsFloat | typing.SupportsIndex, range_max: typing.SupportsFloat | typing.SupportsIndex, ranges: typing.Any, mounting: typing.Any = (0.0, 0.0, 0.0)) -> None:
        """
        Beam i at angle_min + i * angle_increment [rad] in the sensor frame; ranges [m] (inf, NaN or outside [range_min, range_max]: no return); mounting: the sensor's pose on the chair, Pose2 or (x, y, theta) [m, rad].
        """
    def to_scan(self, pose: Pose2) -> Scan:
        """
        The returns as world hit points for a chair at `pose`.
        """
    @property
    def angle_increment(self) -> float:
        """
        [rad]
        """
    @property
    def angle_min(self) -> float:
        """
        [rad]
        """
    @property
    def mounting(self) -> Pose2:
        ...
    @property
    def range_max(self) -> float:
        """
        [m]
        """
    @property
    def range_min(self) -> float:
        """
        [m]
        """
    @property
    def ranges(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [m]
        """
class RangeSensor:
    """
    A planar range finder ray-cast against a world (all its obstacles, known or not).
    
    Each beam is cast with World.ray_cast (FCL broadphase candidates, exact ray-shape intersection).
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    def __init__(self, params: SensorParams = ...) -> None:
        ...
    def beam_angles(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Beam directions in the sensor frame (beams,) [rad].
        """
    def laser_scan(self, world: World, pose: typing.Any) -> LaserScan:
        """
        Scan `world` from a chair at `pose` as a ROS lidar driver sends it: a LaserScan whose angles and ranges are float32 values (inf: no return). Advances the noise generator.
        """
    def reseed(self, seed: typing.SupportsInt | typing.SupportsIndex) -> None:
        """
        Restart the noise generator.
        """
    def scan(self, world: World, pose: typing.Any, grid: typing.Any = None) -> Scan:
        """
        Scan `world` from a chair at `pose`; with `grid`, also the cells the hits mark. Advances the noise generator.
        """
    def sensor_pose(self, pose: Pose2) -> Pose2:
        """
        World pose of the sensor on a chair at `pose` [m, rad].
        """
    @property
    def params(self) -> SensorParams:
        ...
class Metrics:
    """
    Figures of merit of a trajectory.
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    def __repr__(self) -> str:
        ...
    def as_dict(self) -> dict:
        """
        The figures as a dict.
        """
    @property
    def angular_acc_max(self) -> float:
        """
        [rad/s^2]
        """
    @property
    def angular_acc_rms(self) -> float:
        """
        [rad/s^2]
        """
    @property
    def angular_jerk_max(self) -> float:
        """
        [rad/s^3]
        """
    @property
    def angular_jerk_rms(self) -> float:
        """
        [rad/s^3]
        """
    @property
    def compute_time_max(self) -> float:
        """
        [s]
        """
    @property
    def compute_time_mean(self) -> float:
        """
        per control step [s]
        """
    @property
    def discomfort(self) -> float:
        """
        Gulati & Kuipers' discomfort: duration + w_t int j_t^2 dt + w_n int j_n^2 dt [s]
        """
    @property
    def duration(self) -> float:
        """
        [s]
        """
    @property
    def lateral_acc_max(self) -> float:
        """
        peak |v w| [m/s^2]
        """
    @property
    def lateral_acc_rms(self) -> float:
        """
        RMS of the lateral (normal) acceleration a_n = v w [m/s^2]
        """
    @property
    def lateral_jerk_max(self) -> float:
        """
        peak |j_n| [m/s^3]
        """
    @property
    def lateral_jerk_rms(self) -> float:
        """
        RMS of the normal jerk j_n = d a_n/dt [m/s^3]
        """
    @property
    def lateral_jerk_sq_integral(self) -> float:
        """
        integral of j_n^2 dt [m^2/s^5]
        """
    @property
    def linear_acc_max(self) -> float:
        """
        peak |dv/dt| [m/s^2]
        """
    @property
    def linear_acc_rms(self) -> float:
        """
        RMS of the longitudinal acceleration a_t = dv/dt [m/s^2]
        """
    @property
    def linear_jerk_max(self) -> float:
        """
        peak |j_t| [m/s^3]
        """
    @property
    def linear_jerk_rms(self) -> float:
        """
        RMS of the tangential jerk j_t = d a_t/dt [m/s^3]
        """
    @property
    def linear_jerk_sq_integral(self) -> float:
        """
        integral of j_t^2 dt [m^2/s^5]
        """
    @property
    def min_clearance(self) -> float:
        """
        [m]; inf when not recorded
        """
    @property
    def path_length(self) -> float:
        """
        [m]
        """
    @property
    def replans(self) -> int:
        ...
    @property
    def sum_abs_dw(self) -> float:
        """
        sum of |w_{k+1} - w_k| [rad/s]
        """
    @property
    def w_max(self) -> float:
        """
        [rad/s]
        """
    @property
    def w_min(self) -> float:
        """
        [rad/s]
        """
    @property
    def w_std(self) -> float:
        """
        population standard deviation [rad/s]
        """
class NavigatorParams:
    """
    Parameters of the closed loop. Configuration space: a cell is blocked when an obstacle overlaps it
    or its centre lies within inflation_radius of one (exact distances); the automatic radius
    (inflation_radius < 0) is half the chair's width, or its radius, plus inflation_margin.
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    @staticmethod
    def fields() -> list[str]:
        """
        The field names, in order.
        """
    def __copy__(self) -> NavigatorParams:
        ...
    def __deepcopy__(self, memo: dict) -> NavigatorParams:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments (or positional, in this order): dt, limits, integration, goal_tolerance, waypoint_radius, max_time, use_global_planner, inflation_radius, inflation_margin, line_of_sight, cost_weight, cost_scaling_factor, cost_radius, refine_path, follow_refined_path, refine_divergence, refine_horizon, refine_subdivision, search_budget, lookahead, waypoint_lookahead, fine_grid_resolution, track_tight, tight_clearance, tight_speed, tight_acceleration, tight_turn_acceleration, tight_heading_lead, tight_guard, tight_slow_ahead, switch_on_line_of_sight, safety_stop, recovery, progress_distance, progress_timeout, recovery_after, allow_reverse_recovery, reverse_speed, reverse_distance, recovery_wait, smooth_velocity, smoother. Each value is checked; the whole is validated (ValueError naming the field).
        """
    def __reduce__(self) -> tuple[typing.Any, tuple[type, dict]]:
        ...
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict of plain values (the constructor's keyword arguments; nested structs as dicts).
        """
    def validate(self) -> None:
        """
        Raise ValueError naming the first bad field.
        """
    @property
    def allow_reverse_recovery(self) -> bool:
        """
        reversing (slowly, outline checked) is one of the recoveries
        """
    @allow_reverse_recovery.setter
    def allow_reverse_recovery(self, arg1: typing.Any) -> None:
        ...
    @property
    def cost_radius(self) -> float:
        """
        costs end this far beyond inflation_radius [m]
        """
    @cost_radius.setter
    def cost_radius(self, arg1: typing.Any) -> None:
        ...
    @property
    def cost_scaling_factor(self) -> float:
        """
        decay of the costs with distance [1/m]
        """
    @cost_scaling_factor.setter
    def cost_scaling_factor(self, arg1: typing.Any) -> None:
        ...
    @property
    def cost_weight(self) -> float:
        """
        D* Lite's penalty near obstacles (Nav2 inflation costs); 0: off
        """
    @cost_weight.setter
    def cost_weight(self, arg1: typing.Any) -> None:
        ...
    @property
    def dt(self) -> float:
        """
        control period [s]
        """
    @dt.setter
    def dt(self, arg1: typing.Any) -> None:
        ...
    @property
    def fine_grid_resolution(self) -> float:
        """
        costs and refinement only on grids at least this fine [m/cell]
        """
    @fine_grid_resolution.setter
    def fine_grid_resolution(self, arg1: typing.Any) -> None:
        ...
    @property
    def follow_refined_path(self) -> bool:
        """
        steer to a carrot on the refined path instead of the way-points
        """
    @follow_refined_path.setter
    def follow_refined_path(self, arg1: typing.Any) -> None:
        ...
    @property
    def goal_tolerance(self) -> float:
        """
        [m]
        """
    @goal_tolerance.setter
    def goal_tolerance(self, arg1: typing.Any) -> None:
        ...
    @property
    def inflation_margin(self) -> float:
        """
        [m]
        """
    @inflation_margin.setter
    def inflation_margin(self, arg1: typing.Any) -> None:
        ...
    @property
    def inflation_radius(self) -> float:
        """
        [m]; < 0: automatic
        """
    @inflation_radius.setter
    def inflation_radius(self, arg1: typing.Any) -> None:
        ...
    @property
    def integration(self) -> str:
        """
        'euler' | 'exact-arc'
        """
    @integration.setter
    def integration(self, arg1: typing.Any) -> None:
        ...
    @property
    def limits(self) -> UnicycleLimits:
        """
        the chair's limits
        """
    @limits.setter
    def limits(self, arg1: typing.Any) -> None:
        ...
    @property
    def line_of_sight(self) -> bool:
        """
        way-points skip turning points in view
        """
    @line_of_sight.setter
    def line_of_sight(self, arg1: typing.Any) -> None:
        ...
    @property
    def lookahead(self) -> float:
        """
        the carrot's distance along the path [m]
        """
    @lookahead.setter
    def lookahead(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_time(self) -> float:
        """
        [s]
        """
    @max_time.setter
    def max_time(self, arg1: typing.Any) -> None:
        ...
    @property
    def progress_distance(self) -> float:
        """
        moving this far is progress [m]
        """
    @progress_distance.setter
    def progress_distance(self, arg1: typing.Any) -> None:
        ...
    @property
    def progress_timeout(self) -> float:
        """
        no progress this long: stuck [s]
        """
    @progress_timeout.setter
    def progress_timeout(self, arg1: typing.Any) -> None:
        ...
    @property
    def recovery(self) -> bool:
        """
        try recoveries (re-plan, pivot, reverse, wait) when stalled
        """
    @recovery.setter
    def recovery(self, arg1: typing.Any) -> None:
        ...
    @property
    def recovery_after(self) -> float:
        """
        no progress this long: next recovery [s]
        """
    @recovery_after.setter
    def recovery_after(self, arg1: typing.Any) -> None:
        ...
    @property
    def recovery_wait(self) -> float:
        """
        how long a wait recovery stands still [s]
        """
    @recovery_wait.setter
    def recovery_wait(self, arg1: typing.Any) -> None:
        ...
    @property
    def refine_divergence(self) -> float:
        """
        follow the refined path where it strays this far from D* Lite's [m] (inf: never)
        """
    @refine_divergence.setter
    def refine_divergence(self, arg1: typing.Any) -> None:
        ...
    @property
    def refine_horizon(self) -> float:
        """
        refine this much of the path ahead [m]
        """
    @refine_horizon.setter
    def refine_horizon(self, arg1: typing.Any) -> None:
        ...
    @property
    def refine_path(self) -> bool:
        """
        footprint-aware Hybrid-A* through the D* Lite path ahead; blocks gaps too narrow
        """
    @refine_path.setter
    def refine_path(self, arg1: typing.Any) -> None:
        ...
    @property
    def refine_subdivision(self) -> int:
        """
        the footprint search's collision raster is this many times finer per axis (0: cells at most 4 % of the footprint's width)
        """
    @refine_subdivision.setter
    def refine_subdivision(self, arg1: typing.Any) -> None:
        ...
    @property
    def reverse_distance(self) -> float:
        """
        [m] per reverse recovery
        """
    @reverse_distance.setter
    def reverse_distance(self, arg1: typing.Any) -> None:
        ...
    @property
    def reverse_speed(self) -> float:
        """
        [m/s], at most 0.2
        """
    @reverse_speed.setter
    def reverse_speed(self, arg1: typing.Any) -> None:
        ...
    @property
    def safety_stop(self) -> bool:
        """
        the chair's bumper
        """
    @safety_stop.setter
    def safety_stop(self, arg1: typing.Any) -> None:
        ...
    @property
    def search_budget(self) -> int:
        """
        a step's share of a footprint search [expansions]; longer ones go on in the next steps, the chair braking when it has no path to follow (0: all within one step)
        """
    @search_budget.setter
    def search_budget(self, arg1: typing.Any) -> None:
        ...
    @property
    def smooth_velocity(self) -> bool:
        """
        pass commands through the velocity smoother (acceleration and jerk limits)
        """
    @smooth_velocity.setter
    def smooth_velocity(self, arg1: typing.Any) -> None:
        ...
    @property
    def smoother(self) -> VelocitySmootherParams:
        """
        the velocity smoother's limits (VelocitySmootherParams)
        """
    @smoother.setter
    def smoother(self, arg1: typing.Any) -> None:
        ...
    @property
    def switch_on_line_of_sight(self) -> bool:
        """
        switch once the next way-point is in straight view
        """
    @switch_on_line_of_sight.setter
    def switch_on_line_of_sight(self, arg1: typing.Any) -> None:
        ...
    @property
    def tight_acceleration(self) -> float:
        """
        the tracker's speed changes by at most this, except to stop, and its v w stays within it [m/s^2]
        """
    @tight_acceleration.setter
    def tight_acceleration(self, arg1: typing.Any) -> None:
        ...
    @property
    def tight_clearance(self) -> float:
        """
        a passage is tight where the path's outline comes this close to an obstacle [m]
        """
    @tight_clearance.setter
    def tight_clearance(self, arg1: typing.Any) -> None:
        ...
    @property
    def tight_guard(self) -> bool:
        """
        the tracker's commands keep the outline 5 mm clear 0.6 s ahead where a turn can
        """
    @tight_guard.setter
    def tight_guard(self, arg1: typing.Any) -> None:
        ...
    @property
    def tight_heading_lead(self) -> float:
        """
        the tracker pursues a point ahead of the axle, this times the footprint's length
        """
    @tight_heading_lead.setter
    def tight_heading_lead(self, arg1: typing.Any) -> None:
        ...
    @property
    def tight_slow_ahead(self) -> float:
        """
        slow the local planner within this of a tight passage [m] (<= 1: off)
        """
    @tight_slow_ahead.setter
    def tight_slow_ahead(self, arg1: typing.Any) -> None:
        ...
    @property
    def tight_speed(self) -> float:
        """
        top speed in a tight passage [m/s]
        """
    @tight_speed.setter
    def tight_speed(self, arg1: typing.Any) -> None:
        ...
    @property
    def tight_turn_acceleration(self) -> float:
        """
        the tracker's turn rate changes by at most this while driving on [rad/s^2]
        """
    @tight_turn_acceleration.setter
    def tight_turn_acceleration(self, arg1: typing.Any) -> None:
        ...
    @property
    def track_tight(self) -> bool:
        """
        track the refined path through tight passages instead of the local planner
        """
    @track_tight.setter
    def track_tight(self, arg1: typing.Any) -> None:
        ...
    @property
    def use_global_planner(self) -> bool:
        """
        False: the goal is the only way-point
        """
    @use_global_planner.setter
    def use_global_planner(self, arg1: typing.Any) -> None:
        ...
    @property
    def waypoint_lookahead(self) -> float:
        """
        steer to the point this far along the way-points (0: the way-point; negative: the planner's choice) [m]
        """
    @waypoint_lookahead.setter
    def waypoint_lookahead(self, arg1: typing.Any) -> None:
        ...
    @property
    def waypoint_radius(self) -> float:
        """
        [m]
        """
    @waypoint_radius.setter
    def waypoint_radius(self, arg1: typing.Any) -> None:
        ...
class NavStep:
    """
    What one control cycle decided.
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    def __repr__(self) -> str:
        ...
    @property
    def command(self) -> Command:
        """
        send this until the next cycle
        """
    @property
    def global_time(self) -> float:
        """
        [s]
        """
    @property
    def local_time(self) -> float:
        """
        [s]
        """
    @property
    def recovery(self) -> str:
        """
        'none', 'replan', 'pivot', 'reverse' or 'wait'
        """
    @property
    def safety_stop(self) -> bool:
        ...
    @property
    def searching(self) -> bool:
        """
        a footprint search runs in slices (search_budget); without a path to follow the chair brakes to a stop
        """
    @property
    def status(self) -> str:
        ...
    @property
    def tracked(self) -> bool:
        """
        the navigator tracked the refined path itself (a tight passage, a pivot)
        """
    @property
    def waypoint(self) -> tuple[float, float]:
        """
        way-point steered to (x, y) [m]
        """
    @property
    def waypoint_index(self) -> int:
        ...
class NavigatorCore:
    """
    The navigation stack a chair runs, fed by its own data: each control cycle, step(pose, stamp,
    scan) takes the pose (odometry or localisation), its time stamp and a LaserScan, and returns the
    command, the status and the way-point. It holds the perceived map, D* Lite and the way-points,
    the local planner, the safety stop, the progress checker and the recoveries; cn.Navigator (the
    simulation) drives the same stack.
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    def __init__(self, map: World, bounds: typing.Any, resolution: typing.SupportsFloat | typing.SupportsIndex, footprint: Footprint, start: typing.Any, goal: typing.Any, planner: str = 'pso', planner_params: typing.Any = None, params: typing.Any = None, seed: typing.SupportsInt | typing.SupportsIndex | None = None) -> None:
        """
        map: a World of the prior map's obstacles (e.g. cn.world_from_grid(cn.load_map(...))); bounds ((xmin, xmax), (ymin, ymax)) [m] and resolution [m/cell] of the planning grid; start Pose2 or (x, y, theta); goal (x, y) [m]; planner, planner_params, params (NavigatorParams) and seed as for Navigator.
        """
    def step(self, pose: typing.Any, stamp: typing.SupportsFloat | typing.SupportsIndex, scan: LaserScan) -> NavStep:
        """
        One control cycle: the chair at `pose` at time `stamp` [s] (not going back), `scan` taken there. Returns the NavStep (its command is a stop once the run has ended).
        """
    def stop(self, status: str, reason: str) -> None:
        """
        End the run from outside (the driver saw a collision, a timeout, ...).
        """
    @property
    def cspace_grid(self) -> OccupancyGrid:
        ...
    @property
    def goal(self) -> tuple[float, float]:
        ...
    @property
    def impassable_cells(self) -> int:
        """
        cells the footprint search blocked for D* Lite
        """
    @property
    def inflation_radius(self) -> float:
        """
        [m]
        """
    @property
    def initial_plan(self) -> dict:
        ...
    @property
    def params(self) -> NavigatorParams:
        ...
    @property
    def path(self) -> numpy.typing.NDArray[numpy.int64]:
        ...
    @property
    def perceived_world(self) -> World:
        ...
    @property
    def prior_grid(self) -> OccupancyGrid:
        ...
    @property
    def reason(self) -> str:
        ...
    @property
    def recoveries(self) -> int:
        ...
    @property
    def refined_path(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        the footprint-aware path being followed, (N, 3) axle poses [m, rad]; empty: none
        """
    @property
    def refinement_reason(self) -> str:
        """
        why the last footprint search found nothing ('' when it did)
        """
    @property
    def refinements(self) -> int:
        """
        footprint searches run so far
        """
    @property
    def replan_count(self) -> int:
        """
        len(replans), without building the plans' dicts (a driver can ask every step)
        """
    @property
    def replans(self) -> list:
        ...
    @property
    def reversals(self) -> int:
        ...
    @property
    def reversed_distance(self) -> float:
        """
        [m]
        """
    @property
    def sensed_cells(self) -> numpy.typing.NDArray[numpy.int64]:
        ...
    @property
    def status(self) -> str:
        ...
    @property
    def waypoint_index(self) -> int:
        ...
    @property
    def waypoints(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [m]
        """
class Navigator:
    """
    The closed loop of the paper's Fig. 1: prior map (known obstacles) -> c-space grid -> D* Lite ->
    way-points -> local planner -> unicycle step -> sensor scan of the true world -> D* Lite update
    and re-plan when the path is blocked. The local planner and D* Lite see only the perceived world
    (known obstacles + boxes on the cells the sensor hit); the collision check uses the true world.
    
    run() and step() work without the GIL; meanwhile any other call on the same navigator raises
    RuntimeError (other navigators run in parallel).
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    def __init__(self, world: World, bounds: typing.Any, resolution: typing.SupportsFloat | typing.SupportsIndex, footprint: Footprint, start: typing.Any, goal: typing.Any, planner: str = 'pso', planner_params: typing.Any = None, sensor: typing.Any = None, params: typing.Any = None, seed: typing.SupportsInt | typing.SupportsIndex | None = None) -> None:
        """
        world: the true World (known + unknown obstacles; copied); bounds ((xmin, xmax), (ymin, ymax)) [m]
        and resolution [m/cell] of the planning grid; footprint: the chair; start: Pose2 or (x, y, theta);
        goal (x, y) [m]; planner "pso" | "potential-field" | "dwa" | "pure-pursuit" with its params
        object (PsoParams, PotentialFieldParams, DwaParams, PurePursuitParams; None: its defaults with the navigator's dt and velocity limits,
        acceleration limits no looser than the navigator's; otherwise its dt must equal the navigator's
        and its limits must not exceed them); sensor: SensorParams; params: NavigatorParams; seed
        (optional) replaces the planner's and the sensor's seeds. Raises ValueError for a start or goal
        outside the bounds or inside an obstacle.
        """
    def metrics(self) -> Metrics:
        """
        The run's figures (compute_metrics), re-plans included.
        """
    def run(self) -> str:
        """
        Step until the run ends (at the latest after max_time); returns the status. Releases the GIL; KeyboardInterrupt (Ctrl-C) stops it between steps, the navigator usable.
        """
    def samples(self) -> dict:
        """
        The records as numpy arrays, one entry per control step plus the final state: t [s], x, y [m],
        theta [rad], v [m/s], w [rad/s] (the command applied from t on), waypoint_x, waypoint_y [m],
        waypoint_index, clearance to the true world [m], local_compute_time, global_compute_time and their
        sum compute_time [s] (NaN for the final state), safety_stop (bool: the command was replaced by the
        safety stop), tracked (bool: the navigator tracked the refined path itself, through a tight passage
        or a pivot, instead of asking the local planner).
        """
    def step(self) -> str:
        """
        One control period; returns the status: "running", "reached", "collision", "no_path" or "timeout".
        """
    @property
    def cspace_grid(self) -> OccupancyGrid:
        """
        the perceived c-space grid (a copy)
        """
    @property
    def footprint(self) -> Footprint:
        ...
    @property
    def goal(self) -> tuple[float, float]:
        """
        [m]
        """
    @property
    def impassable_cells(self) -> int:
        """
        cells the footprint search blocked for D* Lite
        """
    @property
    def inflation_radius(self) -> float:
        """
        c-space inflation in use [m]
        """
    @property
    def initial_plan(self) -> dict:
        """
        The plan on the prior map: dict t, path (K, 2) cells, waypoints (M, 2) [m], cost [cells], expanded, compute_time [s], new_cells.
        """
    @property
    def last_scan(self) -> Scan:
        ...
    @property
    def params(self) -> NavigatorParams:
        ...
    @property
    def path(self) -> numpy.typing.NDArray[numpy.int64]:
        """
        current cell path (K, 2)
        """
    @property
    def perceived_world(self) -> World:
        """
        known obstacles + sensed boxes (a copy)
        """
    @property
    def planner(self) -> str:
        """
        the local planner's name
        """
    @property
    def pose(self) -> Pose2:
        """
        current pose [m, rad]
        """
    @property
    def prior_grid(self) -> OccupancyGrid:
        """
        the rasterised prior map (a copy)
        """
    @property
    def reason(self) -> str:
        """
        why the run ended, a short sentence ('' when reached or running)
        """
    @property
    def recoveries(self) -> int:
        """
        recovery behaviours started
        """
    @property
    def refined_path(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        the footprint-aware path being followed, (N, 3) axle poses [m, rad]; empty: none
        """
    @property
    def refinement_reason(self) -> str:
        """
        why the last footprint search found nothing ('' when it did)
        """
    @property
    def refinements(self) -> int:
        """
        footprint searches run so far
        """
    @property
    def replans(self) -> list:
        """
        Every re-plan, as dicts like initial_plan.
        """
    @property
    def reversals(self) -> int:
        """
        reverse recoveries that moved
        """
    @property
    def reversed_distance(self) -> float:
        """
        how far the reverse recoveries backed up [m]
        """
    @property
    def sensed_cells(self) -> numpy.typing.NDArray[numpy.int64]:
        """
        cells the sensor found blocked that the map did not have (N, 2)
        """
    @property
    def status(self) -> str:
        ...
    @property
    def time(self) -> float:
        """
        [s]
        """
    @property
    def waypoint_index(self) -> int:
        ...
    @property
    def waypoints(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        current way-points (M, 2) [m]
        """
class FootprintSearchParams:
    """
    Settings of FootprintSearch (units: metres, radians). Defaults: 72 heading bins, at most 200000
    expansions, step sqrt(2) * resolution, no minimum turning radius, one-bin arcs costing 1.2 x their
    length, 0.03 m per one-bin pivot, goal tolerance 0.3 m, a 10 m search window, 0.02 m sweep margin,
    heuristic weight 1.3, the analytic shot every 10 expansions.
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    @staticmethod
    def fields() -> list[str]:
        """
        The field names, in order.
        """
    def __copy__(self) -> FootprintSearchParams:
        ...
    def __deepcopy__(self, memo: dict) -> FootprintSearchParams:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *args, **kwargs) -> None:
        """
        Keyword arguments (or positional, in this order): headings, max_expansions, step, min_turning_radius, max_arc_bins, turn_cost, pivot_cost, clearance_cost, clearance_ref, soft_margin, soft_cost, collision_subdivision, goal_tolerance, window, sweep_margin, escape_margin, escape_distance, heuristic_weight, shot_interval. Each value is checked; the whole is validated (ValueError naming the field).
        """
    def __reduce__(self) -> tuple[typing.Any, tuple[type, dict]]:
        ...
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict of plain values (the constructor's keyword arguments; nested structs as dicts).
        """
    def validate(self) -> None:
        """
        Raise ValueError naming the first bad field.
        """
    @property
    def clearance_cost(self) -> float:
        """
        extra cost per metre, at most, of driving close to obstacles [-]
        """
    @clearance_cost.setter
    def clearance_cost(self, arg1: typing.Any) -> None:
        ...
    @property
    def clearance_ref(self) -> float:
        """
        driving closer than this beyond the half width costs extra [m]
        """
    @clearance_ref.setter
    def clearance_ref(self, arg1: typing.Any) -> None:
        ...
    @property
    def collision_subdivision(self) -> int:
        """
        the grid is this many times finer per axis than the search lattice
        """
    @collision_subdivision.setter
    def collision_subdivision(self, arg1: typing.Any) -> None:
        ...
    @property
    def escape_distance(self) -> float:
        """
        motions starting this close to such a start use escape_margin [m]
        """
    @escape_distance.setter
    def escape_distance(self, arg1: typing.Any) -> None:
        ...
    @property
    def escape_margin(self) -> float:
        """
        the sweep margin near a start already closer than sweep_margin to an obstacle [m]
        """
    @escape_margin.setter
    def escape_margin(self, arg1: typing.Any) -> None:
        ...
    @property
    def goal_tolerance(self) -> float:
        """
        axle distance to the goal that counts [m]
        """
    @goal_tolerance.setter
    def goal_tolerance(self, arg1: typing.Any) -> None:
        ...
    @property
    def headings(self) -> int:
        """
        heading bins over a full turn
        """
    @headings.setter
    def headings(self, arg1: typing.Any) -> None:
        ...
    @property
    def heuristic_weight(self) -> float:
        """
        f = g + weight * h (>= 1)
        """
    @heuristic_weight.setter
    def heuristic_weight(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_arc_bins(self) -> int:
        """
        arcs turn by 1..max_arc_bins bins per step
        """
    @max_arc_bins.setter
    def max_arc_bins(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_expansions(self) -> int:
        """
        work cap of one plan()
        """
    @max_expansions.setter
    def max_expansions(self, arg1: typing.Any) -> None:
        ...
    @property
    def min_turning_radius(self) -> float:
        """
        arcs tighter than this are left out [m]
        """
    @min_turning_radius.setter
    def min_turning_radius(self, arg1: typing.Any) -> None:
        ...
    @property
    def pivot_cost(self) -> float:
        """
        cost of a one-bin pivot [m-equivalent]
        """
    @pivot_cost.setter
    def pivot_cost(self, arg1: typing.Any) -> None:
        ...
    @property
    def shot_interval(self) -> int:
        """
        try pivot-and-drive-to-the-goal every this many expansions (0: off)
        """
    @shot_interval.setter
    def shot_interval(self, arg1: typing.Any) -> None:
        ...
    @property
    def soft_cost(self) -> float:
        """
        that extra cost per metre of the motion [-]
        """
    @soft_cost.setter
    def soft_cost(self, arg1: typing.Any) -> None:
        ...
    @property
    def soft_margin(self) -> float:
        """
        motions ending with the footprint grown by this touching cost extra [m]
        """
    @soft_margin.setter
    def soft_margin(self, arg1: typing.Any) -> None:
        ...
    @property
    def step(self) -> float:
        """
        primitive length [m] (0: sqrt(2) * resolution)
        """
    @step.setter
    def step(self, arg1: typing.Any) -> None:
        ...
    @property
    def sweep_margin(self) -> float:
        """
        clearance kept around the footprint so swept motions are proved free [m]
        """
    @sweep_margin.setter
    def sweep_margin(self, arg1: typing.Any) -> None:
        ...
    @property
    def turn_cost(self) -> float:
        """
        an arc costs step * (1 + turn_cost)
        """
    @turn_cost.setter
    def turn_cost(self, arg1: typing.Any) -> None:
        ...
    @property
    def window(self) -> float:
        """
        side of the square search box about start and goal [m]
        """
    @window.setter
    def window(self, arg1: typing.Any) -> None:
        ...
class FootprintPath:
    """
    What FootprintSearch.plan() found.
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    def __repr__(self) -> str:
        ...
    @property
    def compute_time(self) -> float:
        """
        Wall time of plan() [s].
        """
    @property
    def cost(self) -> float:
        """
        Path cost [m-equivalent].
        """
    @property
    def expanded(self) -> int:
        """
        Search nodes expanded.
        """
    @property
    def found(self) -> bool:
        """
        A collision-free path reaches the goal region.
        """
    @property
    def pinned(self) -> bool:
        """
        Not found because of the start pose (it collides, or has no free motion).
        """
    @property
    def poses(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (N, 3) array of axle poses (x [m], y [m], theta [rad]), start..goal, one per motion primitive; (0, 3) when not found.
        """
    @property
    def reason(self) -> str:
        """
        '' when found; else 'start pose collides', 'start pose has no free motion: ...', 'goal region has no free pose', 'exhausted: no way through' or 'expansion cap N reached'.
        """
class FootprintSearch:
    """
    Footprint-aware Hybrid-A* (Dolgov et al. 2010) for the differential-drive chair on the raw
    occupancy grid: forward straights and arcs of about one cell diagonal, pivots on the spot by one
    heading bin, no reverse. Collision checks are exact-conservative (the footprint polygon against the
    closed cell squares; outside the grid counts as blocked); swept motions are proved free by checking
    the footprint grown by ``sweep_margin``. Deterministic. Calls on one search from several threads
    are serialised.
    
    Parameters
    ----------
    footprint : Footprint
        The chair's shape.
    params : FootprintSearchParams
        Search settings.
    """
    @staticmethod
    def __new__(c, *args, **kwargs):
        ...
    def __init__(self, footprint: Footprint, params: FootprintSearchParams = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def begin(self, start: Pose2, goal: typing.Any, heuristic: typing.Any = None) -> None:
        """
        ``plan()`` in slices, for a control loop that gives a long search a bounded share of each period: sets the search up (arguments as ``plan()``); ``resume(budget)`` runs it on, ``take()`` hands over the FootprintPath. The same expansions in the same order as ``plan()`` on an unchanged grid; cells blocked by ``update_cells`` between slices count from the next expansion on (check the path taken). ``plan()`` drops a search begun.
        """
    def cancel(self) -> None:
        """
        Drops the search begun.
        """
    def collides(self, pose: Pose2) -> bool:
        """
        True iff the footprint at ``pose`` overlaps a blocked cell square or leaves the grid.
        """
    def fits_some_heading(self, cell: tuple[int, int]) -> bool:
        """
        Whether some heading bin places the footprint with its axle at the cell's centre collision-free.
        """
    def plan(self, start: Pose2, goal: typing.Any, heuristic: typing.Any = None) -> FootprintPath:
        """
        Hybrid-A* from ``start`` to any pose whose axle is within ``goal_tolerance`` of ``goal``.
        
        Parameters
        ----------
        start : Pose2
            Axle pose [m, rad].
        goal : tuple[float, float]
            (x, y) [m]; the heading is free.
        heuristic : numpy.ndarray, shape (rows, cols), optional
            Cost-to-go [m] per grid cell (``inf``: unreachable), e.g. a Dijkstra from the goal on the
            inflated grid; the search takes its maximum with the straight-line bound. Default: a 2-D
            Dijkstra over the cells that fit the footprint at some heading.
        
        Returns
        -------
        FootprintPath
            Releases the GIL while searching. ValueError before ``set_grid`` or for bad arguments.
        """
    def resume(self, budget: typing.SupportsInt | typing.SupportsIndex) -> bool:
        """
        Expands at most ``budget`` more nodes of the search begun; True once it has ended. ValueError when none was begun (or it was taken or dropped).
        """
    def set_grid(self, obstacles: OccupancyGrid) -> None:
        """
        The raw occupancy grid (not inflated): builds the distance transform and row counts. With params.collision_subdivision n > 1 it is the collision raster, n times finer per axis than the search lattice (``grid``); its shape must be a multiple of n.
        """
    def take(self) -> FootprintPath:
        """
        The FootprintPath of the search begun, once ``resume`` returned True (ValueError before).
        """
    def update_cells(self, cells: typing.Any) -> None:
        """
        Newly blocked cells of the collision raster, (N, 2) array or sequence of (row, col): updates every cache. Out of the grid raises ValueError (and nothing changes).
        """
    @property
    def collision_grid(self) -> OccupancyGrid:
        """
        A copy of the raster collisions are checked on, with every update applied: the grid given to set_grid (ValueError before it).
        """
    @property
    def footprint(self) -> Footprint:
        """
        The footprint searched for.
        """
    @property
    def grid(self) -> OccupancyGrid:
        """
        A copy of the search lattice (the grid given, coarsened collision_subdivision times) with every update applied (ValueError before set_grid).
        """
    @property
    def params(self) -> FootprintSearchParams:
        """
        A copy of the params.
        """
    @property
    def searching(self) -> bool:
        """
        A search was begun and not yet taken or dropped (it may have ended).
        """
def _footprint(arg0: str, arg1: typing.SupportsFloat | typing.SupportsIndex, arg2: typing.SupportsFloat | typing.SupportsIndex, arg3: typing.SupportsFloat | typing.SupportsIndex) -> Footprint:
    ...
def _from_fields(arg0: typing.Any, arg1: dict) -> typing.Any:
    """
    Class(**fields): how params objects are unpickled.
    """
def _world(arg0: list) -> ...:
    """
    A World from World.__reduce__'s obstacle tuples.
    """
def angle_difference(to: typing.SupportsFloat | typing.SupportsIndex, from_: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    Signed smallest rotation from `from_` to `to`, in (-pi, pi] [rad].
    """
@typing.overload
def astar(blocked: OccupancyGrid, start: tuple[int, int], goal: tuple[int, int], return_expanded: bool = False) -> tuple:
    """
    Plain A* from scratch with D* Lite's rules: the reference planner.
    
    Parameters
    ----------
    blocked : OccupancyGrid or array_like, shape (rows, cols)
        Nonzero means blocked.
    start, goal : tuple[int, int]
        (row, col); outside the grid or blocked raises ValueError naming the cell.
    return_expanded : bool
        Also return the number of nodes expanded.
    
    Returns
    -------
    path : list[tuple[int, int]]
        start..goal inclusive; ``[]`` when the goal is unreachable.
    cost : float
        [cells]; ``math.inf`` when unreachable.
    expanded : int
        Only with ``return_expanded=True``.
    """
@typing.overload
def astar(blocked: typing.Any, start: tuple[int, int], goal: tuple[int, int], return_expanded: bool = False) -> tuple:
    """
    Plain A* from scratch with D* Lite's rules: the reference planner.
    
    Parameters
    ----------
    blocked : OccupancyGrid or array_like, shape (rows, cols)
        Nonzero means blocked.
    start, goal : tuple[int, int]
        (row, col); outside the grid or blocked raises ValueError naming the cell.
    return_expanded : bool
        Also return the number of nodes expanded.
    
    Returns
    -------
    path : list[tuple[int, int]]
        start..goal inclusive; ``[]`` when the goal is unreachable.
    cost : float
        [cells]; ``math.inf`` when unreachable.
    expanded : int
        Only with ``return_expanded=True``.
    """
def compute_metrics(t: typing.Any, x: typing.Any, y: typing.Any, theta: typing.Any, v: typing.Any, w: typing.Any, clearance: typing.Any = None, compute_time: typing.Any = None, replans: typing.SupportsInt | typing.SupportsIndex = 0, *, linear_jerk_weight: typing.SupportsFloat | typing.SupportsIndex = 1.0, lateral_jerk_weight: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> Metrics:
    """
    Figures of a sampled trajectory: t [s], x, y [m], theta [rad], v [m/s], w [rad/s] (1-D, same
    length), optional clearance [m] and compute_time [s] per sample (NaN entries skipped). Derivatives
    are finite differences of the samples (acceleration between samples, jerk between those).
    Comfort: lateral acceleration a_n = v w at every sample, normal jerk its first difference; the
    discomfort score is duration + linear_jerk_weight * int j_t^2 dt + lateral_jerk_weight *
    int j_n^2 dt [s] (Gulati & Kuipers), the weights in s^6/m^2 (keyword only; default 1 each:
    one second of a 1 m/s^3 jerk costs one second of travel). A negative, NaN or infinite weight
    raises ValueError naming it.
    """
def line_of_sight(grid: OccupancyGrid, a: typing.Any, b: typing.Any) -> bool:
    """
    True when the segment a-b [m] touches only free, in-bounds cells of ``grid`` (corners included).
    """
def make_planner(name: str, params: typing.Any = None, footprint: Footprint = ...) -> LocalPlanner:
    """
    The local planner `name` with `params` (None: its defaults).
    """
def planner_names() -> list[str]:
    """
    Names of the local planners, in the registry's order.
    """
def planner_params_type(name: str) -> typing.Any:
    """
    The params class of the planner `name` (PsoParams, ...).
    """
def waypoints(path: typing.Any, grid: OccupancyGrid, line_of_sight: bool = True) -> numpy.typing.NDArray[numpy.float64]:
    """
    Way-points [m] for a cell path, for the local planner.
    
    Keeps the turning points (where the step direction changes) and the goal, dropping the start cell;
    with ``line_of_sight``, greedily skips way-points while the straight segment between kept ones
    touches only free cells of ``grid`` (corners included).
    
    Parameters
    ----------
    path : array_like, shape (N, 2), or sequence of (row, col)
        8-connected cell path start..goal (e.g. ``DStarLite.plan()``).
    grid : OccupancyGrid
        The configuration-space grid; gives the resolution and origin.
    line_of_sight : bool
        Take the shortcuts.
    
    Returns
    -------
    numpy.ndarray, shape (K, 2)
        (x, y) of cell centres [m]; K = 0 for an empty path.
    
    Raises
    ------
    ValueError
        ``path`` is not an (N, 2) integer array, or names a cell outside ``grid``, steps to a cell
        that is not one of its 8 neighbours, enters a blocked cell after the first, or steps
        diagonally past a blocked corner; the message names the cell.
    """
def wrap_angle(angle: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    Wrap an angle [rad] to (-pi, pi].
    """
__version__: str = '0.1.0'
