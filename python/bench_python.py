#!/usr/bin/env python3
"""Timing of the Python binding against the C++ library (docs/python.md, "Performance").

    python python/bench_python.py [--runs N] [--queries N] [--check]

1. plan() on a demo Case 1 query (8.3, 20) -> (66.7, 105): the median C++ time of
   Planner::plan (timed in C++, GIL released, by Planner._time_plan) against the median
   of one Python call `planner.plan(start, goal)` (time.perf_counter_ns around it), and
   the same with the path read as a NumPy array. Target: Python <= C++ + 5 us.
2. plan_many() of 10^4 random demo queries (seeded) on 1 and 2 threads, best of 3:
   the ratio. Target: >= 1.8 (on a machine with 2 free cores).
--check exits 1 when a target is missed.
"""

import argparse
import os
import pathlib
import random
import statistics
import sys
import time

# This script sits beside the source package python/laneplan, which has no
# extension module: import the installed laneplan instead.
_HERE = pathlib.Path(__file__).resolve().parent
sys.path = [p for p in sys.path if pathlib.Path(p or ".").resolve() != _HERE]

import laneplan  # noqa: E402

ROOT = pathlib.Path(os.environ.get("LANEPLAN_SOURCE", pathlib.Path(__file__).resolve().parents[1]))


def python_times(fn, runs):
    clock = time.perf_counter_ns
    out = []
    for _ in range(runs):
        t0 = clock()
        fn()
        out.append(clock() - t0)
    return out


def _timed(fn):
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--map", default=str(ROOT / "data" / "garage" / "garage.yaml"))
    parser.add_argument("--runs", type=int, default=20000, help="plan() calls a round (default 20000)")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--queries", type=int, default=10000, help="plan_many size (default 10^4)")
    parser.add_argument("--check", action="store_true")
    args = parser.parse_args()

    m = laneplan.load_map(args.map)
    m.prepare_grids()
    planner = laneplan.Planner(m)
    start, goal = (8.3, 20.0), (66.7, 105.0)
    r = planner.plan(start, goal)
    assert r.ok and r.case == "case1", (r.status, r.case)
    print(f"laneplan {laneplan.__version__}; query {start} -> {goal}: {r.case}, "
          f"{r.length:.2f} m, {r.path.shape[0]} points")

    # Rounds interleave C++ and Python so that both see the same machine load.
    cpp, py, py_path, empty = [], [], [], []
    planner._time_plan(start, goal, 1000)
    python_times(lambda: planner.plan(start, goal), 1000)
    for _ in range(args.rounds):
        cpp.append(statistics.median(planner._time_plan(start, goal, args.runs)))
        py.append(statistics.median(python_times(lambda: planner.plan(start, goal), args.runs)))
        py_path.append(statistics.median(
            python_times(lambda: planner.plan(start, goal).path, args.runs)))
        empty.append(statistics.median(python_times(lambda: None, args.runs)))
    c, p, pp, e = (statistics.median(v) / 1000 for v in (cpp, py, py_path, empty))
    print(f"plan() median: C++ {c:.2f} us, Python {p:.2f} us (+{p - c:.2f} us), "
          f"Python with .path {pp:.2f} us (+{pp - c:.2f} us); "
          f"timer + lambda call alone {e:.2f} us")

    rng = random.Random(1)
    x0, y0, x1, y1 = m.stats.bounds
    points = []
    while len(points) < 2 * args.queries:
        x, y = rng.uniform(x0, x1), rng.uniform(y0, y1)
        if m.locate(x, y) is not None:
            points.append((x, y))
    requests = [{"start": points[2 * i], "goal": points[2 * i + 1]} for i in range(args.queries)]
    planner.plan_many(requests[:500], threads=2)
    best = {}
    for threads in (1, 2) * 3:
        t0 = time.perf_counter()
        results = planner.plan_many(requests, threads=threads)
        dt = time.perf_counter() - t0
        best[threads] = min(best.get(threads, dt), dt)
    ok = sum(r.ok for r in results)
    ratio = best[1] / best[2]
    print(f"plan_many({args.queries}): 1 thread {best[1] * 1000:.0f} ms, 2 threads "
          f"{best[2] * 1000:.0f} ms: {ratio:.2f}x ({ok} ok; {os.cpu_count()} cores)")

    # The serial part: converting requests and results with the GIL, measured on
    # requests that fail at once (start off the map), so that planning costs ~0.
    off = [{"start": (x0 - 100.0, y0 - 100.0), "goal": q["goal"]} for q in requests]
    serial = min(_timed(lambda: planner.plan_many(off, threads=1)) for _ in range(3))
    plan_1 = best[1] - serial
    bound = (serial + plan_1) / (serial + plan_1 / 2)
    print(f"plan_many serial part (conversion): {serial * 1000:.1f} ms; on 2 free cores the "
          f"ratio is at most {bound:.2f}x")

    passed = p <= c + 5.0 and ratio >= 1.8
    print(f"targets (Python <= C++ + 5 us, ratio >= 1.8): {'met' if passed else 'MISSED'}")
    return 1 if args.check and not passed else 0


if __name__ == "__main__":
    sys.exit(main())
