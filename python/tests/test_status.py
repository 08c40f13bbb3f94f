"""Every PlanStatus comes back as PlanResult.status, with its message."""

import math

import numpy as np
import pytest

import laneplan


def test_ok(tiny):
    r = laneplan.Planner(tiny).plan((3, 1.5), (17, 1.5))
    assert r.ok and bool(r) and r.status == "ok" and r.message == ""
    assert r.case == "case1"
    assert r.length == pytest.approx(14.0)
    assert r.cost == pytest.approx(14.0)
    # Start and goal on lane A: no cut, the two pieces as driven.
    assert r.route == [{"lane": "A", "piece": 0, "length": 7.0},
                       {"lane": "A", "piece": 1, "length": 7.0}]
    assert r.path.shape == (141, 3) and r.path.dtype == np.float64
    assert np.allclose(r.path[0], (3, 1.5, 0)) and np.allclose(r.path[-1], (17, 1.5, 0))
    assert r.path_lanes.dtype == np.int32 and r.path_lanes.shape == (141,)
    assert set(r.path_lanes[:-1].tolist()) == {0, 1}  # the goal cut's end is off the lane
    assert r.metrics.length == pytest.approx(14.0)
    assert r.metrics.d_e == pytest.approx(0.0) and r.metrics.theta_e == pytest.approx(0.0)


@pytest.mark.parametrize(
    "start, goal, via, status",
    [
        ((-5, 3), (17, 1.5), (), "start_outside_map"),
        ((3, 1.5), (25, 3), (), "goal_outside_map"),
        ((10, 3), (17, 1.5), (), "start_in_obstacle"),
        ((3, 1.5), (10, 3), (), "goal_in_obstacle"),
        ((3, 1.5), (17, 1.5), [(-5, 3)], "via_outside_map"),
        ((3, 1.5), (17, 1.5), [(10, 3)], "via_in_obstacle"),
        ((math.nan, 1.5), (17, 1.5), (), "start_outside_map"),
    ],
)
def test_point_statuses(tiny, start, goal, via, status):
    r = laneplan.Planner(tiny).plan(start, goal, via=via)
    assert not r.ok and not r
    assert r.status == status, r.message
    assert r.message
    assert r.path.shape == (0, 3) and r.path_lanes.shape == (0,)
    assert r.route == []


def test_no_path(disconnected):
    for fallback in (False, True):
        r = laneplan.Planner(disconnected, fallback=fallback).plan((2, 2), (28, 2))
        assert r.status == "no_path", r.message
        assert r.message


def test_not_mappable(dead_end):
    planner = laneplan.Planner(dead_end, fallback=False)
    r = planner.plan((12, 0), (2, 1))
    assert r.status == "start_not_mappable", r.message
    r = planner.plan((2, 1), (-2, 0))
    assert r.status == "goal_not_mappable", r.message
    r = planner.plan((1, 1), (8, 1), via=[(12, 0)])
    assert r.status == "via_not_mappable", r.message
    # With the fallback the free space connects them: the whole-map grid plans.
    fb = laneplan.Planner(dead_end).plan((12, 0), (2, 1))
    assert fb.ok and fb.case == "fallback"
    assert "no obstacle-free cut" in fb.message


def test_via_closed_blocked(tiny):
    planner = laneplan.Planner(tiny)
    r = planner.plan((3, 1.5), (3, 4.5), via=[(17, 1.5, 0.0)])
    assert r.ok, r.message
    lanes = [step["lane"] for step in r.route if "lane" in step]
    assert lanes[0] == "A" and lanes[-1] == "B"
    assert sum(step["length"] for step in r.route) == pytest.approx(r.length)
    # A blocked polygon as a list of points or an (N, 2) array: the same answer.
    square = [(12, 1), (13, 1), (13, 2), (12, 2)]
    a = planner.plan((3, 1.5), (17, 1.5), blocked=[square])
    b = planner.plan((3, 1.5), (17, 1.5), blocked=[np.array(square, dtype=float)])
    assert a.status == b.status and a.length == b.length
    assert np.array_equal(a.path, b.path)
    assert a.length > 14.0 or not a.ok
    closed = planner.plan((3, 1.5), (17, 1.5), closed=["A"])
    assert closed.ok and closed.case == "fallback" or closed.status == "no_path"


def test_smooth_and_modes(garage):
    r0 = laneplan.Planner(garage).plan((8.3, 20), (66.7, 105))
    assert r0.ok
    for mode in ("hierarchy", "multi_source", "branch_and_bound", "brute_force"):
        r = laneplan.Planner(garage, mode=mode).plan((8.3, 20), (66.7, 105))
        assert r.ok and r.cost == pytest.approx(r0.cost, rel=1e-9), mode
    s = laneplan.Planner(garage, smooth=True).plan((8.3, 20), (66.7, 105))
    assert s.ok and s.cost == pytest.approx(r0.cost, rel=1e-9)
    p = laneplan.Planner(garage, spacing=0.5).plan((8.3, 20), (66.7, 105))
    assert p.ok and p.path.shape[0] < r0.path.shape[0]


def test_points_as_arrays(tiny):
    planner = laneplan.Planner(tiny)
    a = planner.plan((3, 1.5), (17, 1.5, 0.5))
    b = planner.plan(np.array([3.0, 1.5]), np.array([17.0, 1.5, 0.5]), via=np.empty((0, 2)))
    assert a.ok and np.array_equal(a.path, b.path) and a.cost == b.cost


def test_metrics_nan_without_lanes(maps_dir):
    from conftest import area, rect, write_map
    m = laneplan.load_map(write_map(maps_dir / "no_lanes", "no_lanes",
                                    [area("passage", "P", rect(0, 0, 10, 4))]))
    r = laneplan.Planner(m).plan((1, 2), (9, 2))
    assert r.case == "fallback" or not r.ok
    assert math.isnan(r.metrics.d_e) and math.isnan(r.metrics.theta_e)


def test_headings_and_min_turn_radius(garage):
    free = laneplan.Planner(garage).plan((8.3, 20), (40, 60))
    r = laneplan.Planner(garage).plan((8.3, 20, 3.0), (40, 60, 1.0))
    assert free.ok and r.ok
    assert free.turn_in_place == {"start": 0.0, "goal": 0.0}
    assert r.path.shape[0] == free.path.shape[0] + 2  # a point each turn in place
    assert r.path[0, 2] == 3.0 and r.path[-1, 2] == 1.0
    assert r.turn_in_place["start"] == pytest.approx(0.6907909282777 - 3.0, abs=1e-9)
    assert r.warnings == []
    d = laneplan.Planner(garage, min_turn_radius=0.5).plan((8.3, 20, 3.0), (40, 60, 1.0))
    assert d.ok and d.warnings == []
    assert d.path[0, 2] == pytest.approx(3.0) and d.path[-1, 2] == pytest.approx(1.0)
    assert d.cost >= r.cost - 1e-9
    with pytest.raises(laneplan.UsageError, match="min_turn_radius"):
        laneplan.Planner(garage, min_turn_radius=-1.0)
