"""laneplan: global paths for cleaning robots on a unidirectional road network.

The Python binding of the laneplan C++ library (docs/python.md)::

    import laneplan
    m = laneplan.load_map("data/garage/garage.yaml")
    r = laneplan.Planner(m).plan((8.3, 20.0), (66.7, 105.0))
    if r.ok:
        print(r.length, r.path.shape)   # (N, 3): x, y, theta
    else:
        print(r.status, r.message)
"""

from ._laneplan import (
    Area,
    Diagnostic,
    Error,
    Lane,
    LaneDistance,
    Map,
    MapError,
    MapStats,
    PathMetrics,
    Planner,
    PlanResult,
    UsageError,
    __version__,
    export_nav2,
    import_lanelet2,
    import_nav2,
    load_map,
    planner_option_specs,
    validate,
)

__all__ = [
    "Area",
    "Diagnostic",
    "Error",
    "Lane",
    "LaneDistance",
    "Map",
    "MapError",
    "MapStats",
    "PathMetrics",
    "Planner",
    "PlanResult",
    "UsageError",
    "__version__",
    "export_nav2",
    "import_lanelet2",
    "import_nav2",
    "load_map",
    "planner_option_specs",
    "validate",
]

# Show the classes as laneplan.X (help(), repr of the types), not laneplan._laneplan.X.
for _name in __all__:
    _obj = globals()[_name]
    if isinstance(_obj, type) and _obj.__module__ == "laneplan._laneplan":
        try:
            _obj.__module__ = "laneplan"
        except (AttributeError, TypeError):  # pragma: no cover - a type that refuses
            pass
del _name, _obj
