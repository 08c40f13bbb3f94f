"""plan() and plan_many() release the GIL: one Map on several threads gives the
single-thread answers."""

import threading

import laneplan


def key(r):
    return (r.status, r.case, r.length, r.cost, r.message, r.path.tobytes(), r.path_lanes.tobytes())


def test_python_threads_share_one_map(garage, garage_queries):
    planner = laneplan.Planner(garage)
    expected = [key(planner.plan(s, g)) for s, g in garage_queries]
    results = [None] * 4
    errors = []

    def work(t):
        try:
            # Half the threads share the planner, half have their own on the same Map.
            p = planner if t % 2 == 0 else laneplan.Planner(garage)
            results[t] = [key(p.plan(s, g)) for s, g in garage_queries]
        except Exception as e:  # pragma: no cover - reported below
            errors.append(e)

    threads = [threading.Thread(target=work, args=(t,)) for t in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    for t in range(4):
        assert results[t] == expected, f"thread {t}"


def test_plan_many_equals_plan(garage, garage_queries):
    planner = laneplan.Planner(garage)
    requests = [{"start": s, "goal": g} for s, g in garage_queries]
    requests[3]["via"] = [(30.0, 60.0)]
    requests[5]["closed"] = ["L1-S2-N"]
    requests[7]["blocked"] = [[(10, 40), (12, 40), (12, 42)]]
    expected = [key(planner.plan(**r)) for r in requests]
    for threads in (None, 1, 2, 3):
        got = [key(r) for r in planner.plan_many(requests, threads=threads)]
        assert got == expected, threads
    assert planner.plan_many([]) == []


def test_plan_many_from_threads(garage, garage_queries):
    planner = laneplan.Planner(garage)
    requests = [{"start": s, "goal": g} for s, g in garage_queries[:50]]
    expected = [key(r) for r in planner.plan_many(requests, threads=1)]
    out = {}

    def work(t):
        out[t] = [key(r) for r in planner.plan_many(requests, threads=2)]

    threads = [threading.Thread(target=work, args=(t,)) for t in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(out[t] == expected for t in range(3))


def test_plan_many_releases_the_gil(garage, garage_queries):
    planner = laneplan.Planner(garage)
    requests = [{"start": s, "goal": g} for s, g in garage_queries] * 10
    done = threading.Event()
    worker = threading.Thread(target=lambda: (planner.plan_many(requests, threads=1), done.set()))
    count = 0
    worker.start()
    while not done.is_set():
        count += 1  # runs only while the worker does not hold the GIL
    worker.join()
    assert count > 1000
