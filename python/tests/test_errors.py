"""Map errors raise MapError with its parts; misuse raises UsageError; both are Errors."""

import json

import pytest

import laneplan
from conftest import TINY, area, write_map


def bowtie_map(tmp_path):
    bowtie = [[[0, 0], [10, 10], [10, 0], [0, 10], [0, 0]]]
    return write_map(tmp_path, "bad", TINY + [area("parking", "bow", bowtie)])


def test_map_error_attributes(tmp_path):
    path = bowtie_map(tmp_path)
    with pytest.raises(laneplan.MapError) as info:
        laneplan.load_map(path)
    e = info.value
    assert isinstance(e, laneplan.Error) and isinstance(e, Exception)
    assert e.file.endswith("bad.geojson")
    assert e.feature_index == 4 and e.feature_id == "bow"
    assert e.feature == 'feature 4 (id "bow")'
    assert e.message and e.message in str(e)
    assert str(e).startswith(e.file)


def test_map_error_without_feature(tmp_path):
    with pytest.raises(laneplan.MapError) as info:
        laneplan.load_map(str(tmp_path / "missing.yaml"))
    e = info.value
    assert e.feature_index == -1 and e.feature == ""
    assert "missing.yaml" in e.file
    (tmp_path / "broken.yaml").write_text("laneplan_map: 1\nname: x\nsemantic: x.geojson\n")
    (tmp_path / "x.geojson").write_text("{not json")
    with pytest.raises(laneplan.MapError) as info:
        laneplan.load_map(str(tmp_path / "broken.yaml"))
    assert info.value.file.endswith("x.geojson")


@pytest.mark.parametrize("kwargs", [
    {"mode": "dijkstra"}, {"spacing": 0.0}, {"spacing": 1000.0}, {"widen_lanes": 0},
    {"reverse_mapping": "paper"}, {"intersection_mode": "best"}, {"cut_radius": -1.0},
])
def test_usage_error_for_options(tiny, kwargs):
    with pytest.raises(laneplan.UsageError) as info:
        laneplan.Planner(tiny, **kwargs)
    assert isinstance(info.value, laneplan.Error)
    assert not isinstance(info.value, laneplan.MapError)
    assert str(info.value)


def test_usage_error_for_queries(tiny):
    planner = laneplan.Planner(tiny)
    with pytest.raises(laneplan.UsageError, match="no-such-lane"):
        planner.plan((3, 1.5), (17, 1.5), closed=["no-such-lane"])
    with pytest.raises(laneplan.UsageError):
        planner.plan((3, 1.5), (17, 1.5), blocked=[[(0, 0), (1, 1)]])  # two vertices
    with pytest.raises(laneplan.UsageError, match="start"):
        planner.plan((3,), (17, 1.5))
    with pytest.raises(laneplan.UsageError, match="goal"):
        planner.plan((3, 1.5), "17,1.5")
    with pytest.raises(laneplan.UsageError, match="closed"):
        planner.plan((3, 1.5), (17, 1.5), closed="A")
    with pytest.raises(laneplan.UsageError, match="request 1"):
        planner.plan_many([{"start": (3, 1.5), "goal": (17, 1.5)}, {"start": (3, 1.5)}])
    with pytest.raises(laneplan.UsageError, match="request 1"):
        planner.plan_many([{"start": (3, 1.5), "goal": (17, 1.5)},
                           {"start": (3, 1.5), "goal": (17, 1.5), "closed": ["nope"]}])
    with pytest.raises(laneplan.UsageError, match="unknown key"):
        planner.plan_many([{"start": (3, 1.5), "goal": (17, 1.5), "close": ["A"]}])
    with pytest.raises(laneplan.UsageError):
        planner.plan_many([{"start": (3, 1.5), "goal": (17, 1.5)}], threads=1000)


def test_validate_diagnostics(tmp_path, tiny_path):
    assert all(d.severity == "warning" for d in laneplan.validate(tiny_path))
    ds = laneplan.validate(bowtie_map(tmp_path))
    errors = [d for d in ds if d.severity == "error"]
    assert errors, ds
    d = errors[0]
    assert isinstance(d, laneplan.Diagnostic)
    assert d.file.endswith("bad.geojson")
    assert d.feature_index == 4 and d.feature_id == "bow" and d.feature == 'feature 4 (id "bow")'
    assert d.message
    assert str(d).startswith(d.file + ":4(bow):error: ")
    assert str(d).endswith(d.message)


def test_validate_never_raises(tmp_path):
    ds = laneplan.validate(str(tmp_path / "missing.yaml"))
    assert ds and ds[0].severity == "error"
