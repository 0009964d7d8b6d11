"""
chairnav's C++ core: D* Lite, PSO motion planning and the closed-loop simulator.
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['Command', 'DistanceResult', 'Footprint', 'Integration', 'Obstacle', 'OccupancyGrid', 'Pose2', 'RayHit', 'Unicycle', 'UnicycleLimits', 'World', 'angle_difference', 'wrap_angle']
class Pose2:
    """
    Planar pose of the chair's reference point (axle centre).
    """
    def __getstate__(self) -> tuple[float, float, float]:
        ...
    def __init__(self, x: typing.SupportsFloat | typing.SupportsIndex = 0.0, y: typing.SupportsFloat | typing.SupportsIndex = 0.0, theta: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        x, y [m]; theta [rad], counter-clockwise from +x.
        """
    def __iter__(self) -> collections.abc.Iterator:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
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
    def __copy__(self) -> World:
        ...
    def __deepcopy__(self, memo: dict) -> World:
        ...
    def __init__(self) -> None:
        ...
    def __len__(self) -> int:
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
    def from_world(world: World, bounds: typing.Any, resolution: typing.SupportsFloat | typing.SupportsIndex, known_only: bool = True) -> OccupancyGrid:
        """
        Rasterise: a cell is blocked when an obstacle overlaps it. bounds ((xmin, xmax), (ymin, ymax)) [m].
        """
    def __init__(self, blocked: typing.Any, resolution: typing.SupportsFloat | typing.SupportsIndex = 1.0, origin: typing.Any = (0.0, 0.0)) -> None:
        """
        From a (rows, cols) array (nonzero = blocked); resolution [m/cell]; origin (x, y) [m] of the outer corner of cell (0, 0).
        """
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
class Command:
    """
    Velocity command: v [m/s] (>= 0), w [rad/s].
    """
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, v: typing.SupportsFloat | typing.SupportsIndex, w: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def __iter__(self) -> collections.abc.Iterator:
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
    def __init__(self, max_linear_velocity: typing.SupportsFloat | typing.SupportsIndex = 0.8, max_angular_velocity: typing.SupportsFloat | typing.SupportsIndex = 1.5, max_linear_acceleration: typing.SupportsFloat | typing.SupportsIndex = ..., max_angular_acceleration: typing.SupportsFloat | typing.SupportsIndex = ...) -> None:
        """
        v_max [m/s], w_max [rad/s], a_max [m/s^2], alpha_max [rad/s^2] (inf = off).
        """
    @property
    def max_angular_acceleration(self) -> float:
        """
        [rad/s^2]
        """
    @max_angular_acceleration.setter
    def max_angular_acceleration(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_angular_velocity(self) -> float:
        """
        [rad/s]
        """
    @max_angular_velocity.setter
    def max_angular_velocity(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_linear_acceleration(self) -> float:
        """
        [m/s^2]
        """
    @max_linear_acceleration.setter
    def max_linear_acceleration(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_linear_velocity(self) -> float:
        """
        [m/s]
        """
    @max_linear_velocity.setter
    def max_linear_velocity(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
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
def angle_difference(to: typing.SupportsFloat | typing.SupportsIndex, from_: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    Signed smallest rotation from `from_` to `to`, in (-pi, pi] [rad].
    """
def wrap_angle(angle: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    Wrap an angle [rad] to (-pi, pi].
    """
__version__: str = '0.1.0'
