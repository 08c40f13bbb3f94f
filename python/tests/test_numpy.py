"""The NumPy arrays of a PlanResult own their memory and outlive the result."""

import gc
import sys

import numpy as np

import laneplan


def test_path_outlives_result(garage):
    r = laneplan.Planner(garage).plan((8.3, 20), (66.7, 105))
    assert r.ok
    path, lanes = r.path, r.path_lanes
    expected, expected_lanes = path.tolist(), lanes.tolist()
    assert path.base is None and lanes.base is None
    assert path.flags.owndata and path.flags.writeable and path.flags.c_contiguous
    del r
    gc.collect()
    # Reuse the freed memory: a dangling view would now read garbage.
    junk = [laneplan.Planner(garage).plan((8.3, 20), (30, 60)).path for _ in range(20)]
    assert path.tolist() == expected and lanes.tolist() == expected_lanes
    assert path.shape[1] == 3 and len(junk) == 20


def test_each_access_is_a_new_array(tiny):
    r = laneplan.Planner(tiny).plan((3, 1.5), (17, 1.5))
    a, b = r.path, r.path
    assert a is not b and not np.shares_memory(a, b)
    a[:] = 0.0
    assert np.array_equal(b, r.path) and b[0, 0] == 3.0
    assert sys.getrefcount(b) >= 2


def test_result_outlives_map_and_planner(maps_dir):
    from conftest import TINY, write_map
    m = laneplan.load_map(write_map(maps_dir / "tiny2", "tiny2", TINY))
    r = laneplan.Planner(m).plan((3, 1.5), (17, 1.5))
    del m
    gc.collect()
    assert r.route[0]["lane"] == "A" and r.metrics.length > 0
    lanes = laneplan.Planner(laneplan.load_map(write_map(maps_dir / "tiny3", "tiny3", TINY))).map.lanes
    gc.collect()
    assert lanes[0].id == "A" and lanes[0].start == (2.0, 1.5)


def test_area_polygons_own_memory(tiny):
    outer, holes = tiny.areas[0].polygons[0]
    assert outer.shape == (4, 2) and outer.base is None and holes == []
