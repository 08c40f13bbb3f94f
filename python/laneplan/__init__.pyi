"""Type stubs of laneplan (the extension module laneplan._laneplan)."""

from typing import Any, Iterable, Mapping, Optional, Sequence, Tuple, TypedDict, Union

import numpy as np
import numpy.typing as npt

__version__: str

Point = Union[Tuple[float, float], Sequence[float]]
"""(x, y) in metres."""
Pose = Union[Tuple[float, float], Tuple[float, float, float], Sequence[float]]
"""(x, y) or (x, y, theta): metres, radians."""
Polygon = Union[Sequence[Point], npt.NDArray[np.float64]]
"""A simple polygon of 3 or more (x, y), not repeating the first, or an (N, 2) array."""

class Error(Exception):
    """Base of every exception laneplan raises (bad maps and misuse)."""

class MapError(Error):
    """Bad map input. str(e) is "file:feature: message"."""

    file: str
    """The file the problem is in."""
    feature: str
    """'feature 12 (id "L3")', 'feature 12', or '' when not tied to one feature."""
    feature_index: int
    """Index in the file's features; -1 when not tied to one."""
    feature_id: str
    message: str
    """What is wrong, without file and feature."""

class UsageError(Error):
    """Misuse of the API: bad options or arguments."""

class MapStats:
    """Counts and timings of a built map (laneplan info)."""

    passages: int
    intersections: int
    parkings: int
    obstacles: int
    lane_features: int
    lanes: int
    connections: int
    reverse_pairs: int
    closed_lanes: int
    blocked_lanes: int
    build_ms: float
    potential_maps: int
    potential_build_ms: float
    potential_cells: int
    boundary_crossings: int
    bounds: Tuple[float, float, float, float]
    """(min_x, min_y, max_x, max_y), metres."""
    grid_width: int
    grid_height: int
    grid_resolution: float

class Lane:
    """One two-node lane (a piece of a lane feature's polyline)."""

    index: int
    id: str
    """Feature id: properties.id, or "#<feature index>"."""
    piece: int
    start: Tuple[float, float]
    end: Tuple[float, float]
    length: float
    cost: float
    heading: float
    """Radians, direction start -> end."""
    closed: bool
    blocked: bool
    name: str
    """"<feature id>:<piece>"."""

class Area:
    """A semantic area."""

    index: int
    id: str
    kind: str
    """"passage", "intersection", "parking" or "obstacle"."""
    polygons: list[Tuple[npt.NDArray[np.float64], list[npt.NDArray[np.float64]]]]
    """[(outer, [hole, ...]), ...], each ring an (N, 2) array."""

class LaneDistance:
    """Result of a closest-lane query."""

    lane: int
    distance: float
    foot: Tuple[float, float]
    t: float

class Map:
    """The immutable, queryable map; safe to share between threads."""

    name: str
    stats: MapStats
    lanes: list[Lane]
    """Every two-node lane, by index."""
    areas: list[Area]
    """Every semantic area, obstacles included, in file order."""
    def locate(self, x: float, y: float) -> Optional[Area]:
        """The passable area containing (x, y), or None."""
    def closest_lanes(self, x: float, y: float, tie_tolerance: float = 1e-5) -> list[LaneDistance]:
        """Every lane within tie_tolerance of the minimal distance, by lane index."""
    def prepare_grids(self) -> None:
        """Builds the intersection cost fields and the fallback grid now."""

class PathMetrics:
    """Path metrics of Sec. IV of the paper."""

    length: float
    d_e: float
    """Mean distance to the closest lane, metres; NaN on a map without lanes."""
    theta_e: float
    """Mean heading error, radians; NaN on a map without lanes."""
    points: int

class RouteStep(TypedDict, total=False):
    lane: str  # a lane piece: its feature id ...
    piece: int  # ... and piece
    off_lane: str  # or a part off the lanes: "start_access", "gap", "goal_access", "off_network"
    length: float  # metres of the raw geometry

class PlanResult:
    """The answer to one query."""

    ok: bool
    status: str
    """"ok", "start_outside_map", "goal_outside_map", "start_in_obstacle",
    "goal_in_obstacle", "start_not_mappable", "goal_not_mappable", "no_path",
    "via_outside_map", "via_in_obstacle", "via_not_mappable"."""
    message: str
    case: str
    """"case1", "case2", "passage_to_intersection", "intersection_to_passage",
    "same_intersection" or "fallback"."""
    length: float
    cost: float
    metrics: PathMetrics
    """Computed by plan() with Planner(metrics=True), else on first access."""
    route: list[RouteStep]
    path: npt.NDArray[np.float64]
    """(N, 3): x, y, theta. A new array, owning its memory, on each access."""
    path_lanes: npt.NDArray[np.int32]
    """(N,): lane index of each point, -1 off lanes."""
    turn_in_place: dict[str, float]
    """{"start": rad, "goal": rad}: turns in place at a given (x, y, theta) start
    and goal, counter-clockwise positive; 0 where the heading is free."""
    warnings: list[dict[str, Any]]
    """[{"at": (x, y), "message": str}]: where min_turn_radius was not met."""
    def __bool__(self) -> bool: ...

class PlanRequest(TypedDict, total=False):
    start: Pose
    goal: Pose
    via: Sequence[Pose]
    closed: Sequence[str]
    blocked: Sequence[Polygon]

class Planner:
    """Global paths on a Map. plan() is thread-safe and releases the GIL."""

    map: Map
    # One read-only attribute and one keyword an option (planner_option_specs()).
    mode: str
    spacing: float
    tie_tolerance: float
    widen_lanes: int
    reverse_mapping: str
    cut_radius: float
    on_lane_tolerance: float
    intersection_mode: str
    line_of_sight: bool
    fallback: bool
    smooth: bool
    smooth_max_offset: float
    smooth_max_heading: float
    smooth_pull: float
    min_turn_radius: float
    turn_weight: float
    metrics: bool
    def __init__(
        self,
        map: Map,
        mode: str = "hierarchy",
        spacing: float = 0.1,
        fallback: bool = True,
        smooth: bool = False,
        *,
        tie_tolerance: float = 1e-5,
        widen_lanes: int = 4,
        reverse_mapping: str = "paper_rules",
        cut_radius: float = 0.0,
        on_lane_tolerance: float = 0.05,
        intersection_mode: str = "exact",
        line_of_sight: bool = True,
        smooth_max_offset: float = 0.3,
        smooth_max_heading: float = 0.5235987755982988,
        smooth_pull: float = 0.001,
        min_turn_radius: float = 0.0,
        turn_weight: float = 0.0,
        metrics: bool = False,
    ) -> None:
        """mode: "hierarchy", "multi_source", "branch_and_bound" or "brute_force";
        reverse_mapping: "paper_rules" or "projection_only"; intersection_mode:
        "exact" or "piecewise". Raises UsageError naming an option out of range,
        TypeError for an unknown keyword."""
    def plan(
        self,
        start: Pose,
        goal: Pose,
        via: Sequence[Pose] = (),
        closed: Sequence[str] = (),
        blocked: Sequence[Polygon] = (),
    ) -> PlanResult:
        """Plans start -> via... -> goal; closed lanes and blocked polygons for this
        query only. Releases the GIL while planning."""
    def plan_many(
        self, requests: Sequence[PlanRequest], threads: Optional[int] = None
    ) -> list[PlanResult]:
        """Plans every request on `threads` threads (None: one per core) without the
        GIL; results in input order, equal to plan() one by one."""
    def _time_plan(self, start: Pose, goal: Pose, runs: int) -> list[float]: ...

class Diagnostic:
    """One problem found in a map."""

    severity: str
    """"error" or "warning"."""
    file: str
    feature: str
    feature_index: int
    feature_id: str
    message: str

class PlannerOptionSpec(TypedDict):
    name: str  # the Planner keyword
    flag: str  # the CLI flag
    type: str  # "number", "integer", "bool" or "enum"
    default: Union[float, int, bool, str]
    unit: str
    range: str  # "[0.001, 100] m", "exact | piecewise"
    min: Optional[Union[float, int]]  # None for bool and enum
    max: Optional[Union[float, int]]
    min_inclusive: bool
    max_inclusive: bool
    words: list[str]  # an enum's words, in order
    doc: str

def planner_option_specs() -> list[PlannerOptionSpec]:
    """The planner options (laneplan::planner_option_specs()), one dict each."""

def load_map(path: str) -> Map:
    """Reads a map manifest (YAML) and builds the Map. Raises MapError."""

def validate(path: str) -> list[Diagnostic]:
    """Every error and warning of a map, as `laneplan validate` prints them."""

def import_nav2(
    graph_file: str,
    occupancy: Optional[str] = None,
    *,
    corridor_width: float = 2.0,
    junction_radius: float = 0.0,
    parameters: Union[Mapping[str, object], Iterable[Tuple[str, object]], None] = None,
    output: Optional[str] = None,
) -> Map:
    """Imports a Nav2 route graph (GeoJSON); output (OUT.yaml) also writes the map."""

def import_lanelet2(
    osm_file: str,
    origin: Tuple[float, float],
    *,
    projector: str = "local_cartesian",
    participant: str = "vehicle",
    parameters: Union[Mapping[str, object], Iterable[Tuple[str, object]], None] = None,
    output: Optional[str] = None,
) -> Map:
    """Imports a Lanelet2 map (OSM XML); origin (lat, lon) in degrees."""

def export_nav2(map: Map) -> str:
    """The map's lane network as a Nav2 route graph (GeoJSON text)."""
