"""Shared fixtures of the laneplan Python tests: the source tree's data and small maps."""

import json
import os
import pathlib

import pytest

import laneplan

SOURCE = pathlib.Path(os.environ.get("LANEPLAN_SOURCE", pathlib.Path(__file__).resolve().parents[2]))
GARAGE = SOURCE / "data" / "garage" / "garage.yaml"


def rect(x0, y0, x1, y1):
    return [[[x0, y0], [x1, y0], [x1, y1], [x0, y1], [x0, y0]]]


def area(kind, id_, ring):
    return {"type": "Feature", "properties": {"kind": kind, "id": id_},
            "geometry": {"type": "Polygon", "coordinates": ring}}


def lane(id_, points):
    return {"type": "Feature", "properties": {"kind": "lane", "id": id_},
            "geometry": {"type": "LineString", "coordinates": points}}


def write_map(directory, name, features):
    """Writes DIR/NAME.yaml and NAME.geojson (map format 1, no occupancy grid)."""
    directory = pathlib.Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    (directory / f"{name}.yaml").write_text(
        f"laneplan_map: 1\nname: {name}\nsemantic: {name}.geojson\n")
    (directory / f"{name}.geojson").write_text(
        json.dumps({"type": "FeatureCollection", "features": features}))
    return str(directory / f"{name}.yaml")


# The tiny map of test/cli/cli_test.cpp: a two-lane passage with a pillar between the lanes.
#   B: (18,4.5) -> (10,4.5) -> (2,4.5);  A: (2,1.5) -> (10,1.5) -> (18,1.5); pillar 9..11 x 2.5..3.5
TINY = [
    area("passage", "P", rect(0, 0, 20, 6)),
    lane("A", [[2, 1.5], [10, 1.5], [18, 1.5]]),
    lane("B", [[18, 4.5], [10, 4.5], [2, 4.5]]),
    area("obstacle", "pillar", rect(9, 2.5, 11, 3.5)),
]

# Two passages that do not touch, a lane in each: no path, not even on the grid.
DISCONNECTED = [
    area("passage", "P1", rect(0, 0, 10, 4)),
    area("passage", "P2", rect(20, 0, 30, 4)),
    lane("A", [[1, 2], [9, 2]]),
    lane("B", [[21, 2], [29, 2]]),
]

# A dead-end lane (test/plan/planner_test.cpp, DeadEndLane): a point past its end or
# before its start cannot be joined to the network.
DEAD_END = [
    area("passage", "P", rect(-5, -3, 15, 3)),
    lane("A", [[0, 0], [10, 0]]),
]


@pytest.fixture(scope="session")
def maps_dir(tmp_path_factory):
    return tmp_path_factory.mktemp("maps")


@pytest.fixture(scope="session")
def tiny_path(maps_dir):
    return write_map(maps_dir / "tiny", "tiny", TINY)


@pytest.fixture(scope="session")
def tiny(tiny_path):
    return laneplan.load_map(tiny_path)


@pytest.fixture(scope="session")
def disconnected(maps_dir):
    return laneplan.load_map(write_map(maps_dir / "disconnected", "disconnected", DISCONNECTED))


@pytest.fixture(scope="session")
def dead_end(maps_dir):
    return laneplan.load_map(write_map(maps_dir / "dead_end", "dead_end", DEAD_END))


@pytest.fixture(scope="session")
def garage():
    m = laneplan.load_map(str(GARAGE))
    return m


@pytest.fixture(scope="session")
def garage_queries(garage):
    """Random start/goal pairs in the demo garage's passable areas (seeded)."""
    import random
    rng = random.Random(7)
    x0, y0, x1, y1 = garage.stats.bounds
    points = []
    while len(points) < 400:
        x, y = rng.uniform(x0, x1), rng.uniform(y0, y1)
        if garage.locate(x, y) is not None:
            points.append((round(x, 3), round(y, 3)))
    return [(points[2 * i], points[2 * i + 1]) for i in range(200)]
