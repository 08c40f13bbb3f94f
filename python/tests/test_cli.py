"""The CLI's JSON (`laneplan plan`) and the Python result agree on the same queries."""

import json
import os
import pathlib
import subprocess

import pytest

import laneplan
from conftest import GARAGE, SOURCE

CLI = pathlib.Path(os.environ.get("LANEPLAN_CLI", SOURCE / "build" / "release" / "laneplan"))

pytestmark = pytest.mark.skipif(
    not (CLI.is_file() and os.access(CLI, os.X_OK)),
    reason=f"no laneplan CLI at {CLI} (set LANEPLAN_CLI to the built executable)")


def cli_plan(start, goal, *extra):
    p = subprocess.run(
        [str(CLI), "plan", str(GARAGE), "--start", "%r,%r" % start, "--goal", "%r,%r" % goal,
         *extra], capture_output=True, text=True, check=False)
    assert p.returncode in (0, 1), p.stderr
    return json.loads(p.stdout)


def agree(r, j):
    assert r.status == j["status"]
    assert r.message == j["message"]
    assert r.case == j["case"]
    assert r.length == j["length"]
    assert r.cost == j["cost"]
    assert r.route == j["route"]
    assert r.path.tolist() == j["path"]
    m = r.metrics
    assert m.length == j["metrics"]["length"]
    assert m.d_e == j["metrics"]["d_e"]
    assert m.theta_e == j["metrics"]["theta_e"]


def test_cli_agrees_on_demo_queries(garage, garage_queries):
    planner = laneplan.Planner(garage)
    queries = garage_queries[:18] + [((8.3, 20.0), (66.7, 105.0)), ((7.0, 8.0), (66.0, 110.0))]
    cases = set()
    for start, goal in queries:
        r = planner.plan(start, goal)
        agree(r, cli_plan(start, goal))
        cases.add(r.case)
    assert "case1" in cases


def test_cli_agrees_with_options(garage):
    r = laneplan.Planner(garage, fallback=False, smooth=True).plan(
        (8.3, 20.0), (66.7, 105.0), via=[(30.0, 60.0)], closed=["L1-S2-N"],
        blocked=[[(10, 40), (12, 40), (12, 42)]])
    j = cli_plan((8.3, 20.0), (66.7, 105.0), "--no-fallback", "--smooth", "--via", "30,60",
                 "--close", "L1-S2-N", "--block", "10,40 12,40 12,42")
    agree(r, j)


def test_cli_agrees_without_line_of_sight(garage):
    # Start and goal inside two intersections of the demo garage (Case 2).
    start, goal = (25.259933, 7.812709), (8.931925, 5.402219)
    grid = laneplan.Planner(garage, line_of_sight=False).plan(start, goal)
    agree(grid, cli_plan(start, goal, "--no-line-of-sight"))
    sight = laneplan.Planner(garage).plan(start, goal)
    assert grid.case == sight.case == "case2"
    assert sight.cost <= grid.cost
