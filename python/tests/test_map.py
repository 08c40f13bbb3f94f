"""Map: stats, lanes, areas, locate, closest_lanes; the importers."""

import math

import pytest

import laneplan
from conftest import SOURCE


def test_stats(garage):
    s = garage.stats
    assert (s.passages, s.intersections, s.parkings, s.obstacles) == (17, 12, 40, 37)
    assert s.lane_features == 102 and s.lanes >= 102
    x0, y0, x1, y1 = s.bounds
    assert x0 < x1 and y0 < y1
    assert s.grid_width > 0 and s.grid_resolution == pytest.approx(0.05)
    assert garage.name == "garage"


def test_lanes(tiny):
    lanes = tiny.lanes
    assert [l.name for l in lanes] == ["A:0", "A:1", "B:0", "B:1"]
    a0 = lanes[0]
    assert (a0.index, a0.id, a0.piece) == (0, "A", 0)
    assert a0.start == (2.0, 1.5) and a0.end == (10.0, 1.5)
    assert a0.length == pytest.approx(8.0) and a0.cost == pytest.approx(8.0)
    assert a0.heading == pytest.approx(0.0) and lanes[2].heading == pytest.approx(math.pi)
    assert not a0.closed and not a0.blocked
    assert tiny.lanes[0] is a0  # built once per Map
    assert tiny.lanes is not lanes


def test_locate(tiny, garage):
    a = tiny.locate(5, 3)
    assert (a.id, a.kind, a.index) == ("P", "passage", 0)
    assert tiny.locate(-1, -1) is None
    x = garage.locate(8.3, 8.3)
    assert x.kind == "intersection" and x.id == "X-1-1"
    kinds = {a.kind for a in garage.areas}
    assert kinds == {"passage", "intersection", "parking", "obstacle"}


def test_closest_lanes(tiny):
    c = tiny.closest_lanes(5, 1)
    assert len(c) == 1
    d = c[0]
    assert d.lane == 0 and d.distance == pytest.approx(0.5)
    assert d.foot == pytest.approx((5.0, 1.5)) and d.t == pytest.approx(3 / 8)
    # On the pillar's centre line both A:0 / A:1 meet at x = 10: a tie.
    assert [d.lane for d in tiny.closest_lanes(10, 1)] == [0, 1]


def test_import_nav2(tmp_path):
    graph = SOURCE / "data" / "nav2" / "sample_graph.geojson"
    out = tmp_path / "nav2" / "sample.yaml"
    m = laneplan.import_nav2(str(graph), corridor_width=2.0, parameters={"robot_radius": 0.3},
                             output=str(out))
    assert out.is_file() and m.stats.lanes > 0
    r = laneplan.Planner(m).plan((0, 0), (2, 2))
    assert r.ok, r.message
    again = laneplan.Planner(laneplan.load_map(str(out))).plan((0, 0), (2, 2))
    assert again.cost == r.cost
    assert '"FeatureCollection"' in laneplan.export_nav2(m)
    with pytest.raises(laneplan.MapError):
        laneplan.import_nav2(str(tmp_path / "missing.geojson"))
    with pytest.raises(laneplan.UsageError):
        laneplan.import_nav2(str(graph), output=str(tmp_path / "x.json"))


def test_import_lanelet2():
    osm = SOURCE / "data" / "lanelet2" / "mapping_example.osm"
    with pytest.warns(UserWarning, match="grid_resolution"):
        m = laneplan.import_lanelet2(str(osm), origin=(49, 8.4))
    assert m.stats.lanes > 0
    # Plan between two lane points far apart.
    lanes = m.lanes
    planner = laneplan.Planner(m)
    a = lanes[0]
    r = None
    for b in reversed(lanes):
        r = planner.plan(a.start, b.end)
        if r.ok and r.length > 20:
            break
    assert r.ok, r.message
    with pytest.raises(laneplan.UsageError):
        laneplan.import_lanelet2(str(osm), origin=(49, 8.4), projector="mercator")
    with pytest.raises(laneplan.MapError):
        laneplan.import_lanelet2(str(osm), origin=(123, 8.4))
