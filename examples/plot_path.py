#!/usr/bin/env python3
"""Plans a path across the demo garage and draws areas, lanes and the path (PNG).

    python examples/plot_path.py [OUT.png]     # default build/python/plot_path.png

Needs the laneplan Python module (docs/python.md) and matplotlib.
"""

import argparse
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import PathPatch  # noqa: E402
from matplotlib.path import Path  # noqa: E402

import laneplan  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
COLOURS = {"passage": "#dfe8f1", "intersection": "#f6dfb8", "parking": "#d9eed4",
           "obstacle": "#6f6f6f"}


def oriented(ring, ccw):
    """The ring counter-clockwise (ccw) or clockwise, by its signed area."""
    x, y = ring[:, 0], ring[:, 1]
    area = 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))
    return ring if (area > 0) == ccw else ring[::-1]


def polygon_path(outer, holes):
    """A matplotlib Path of a polygon with holes (outer ccw, holes cw: nonzero fill)."""
    vertices, codes = [], []
    for ring, ccw in [(outer, True)] + [(h, False) for h in holes]:
        ring = oriented(ring, ccw)
        vertices += ring.tolist() + [ring[0].tolist()]
        codes += [Path.MOVETO] + [Path.LINETO] * (len(ring) - 1) + [Path.CLOSEPOLY]
    return Path(vertices, codes)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("output", nargs="?", default=str(ROOT / "build" / "python" / "plot_path.png"))
    parser.add_argument("--map", default=str(ROOT / "data" / "garage" / "garage.yaml"))
    parser.add_argument("--start", type=float, nargs=2, default=(8.3, 20.0), metavar=("X", "Y"))
    parser.add_argument("--goal", type=float, nargs=2, default=(66.7, 105.0), metavar=("X", "Y"))
    args = parser.parse_args()

    m = laneplan.load_map(args.map)
    r = laneplan.Planner(m).plan(tuple(args.start), tuple(args.goal))
    if not r.ok:
        print(f"plot_path: {r.status}: {r.message}", file=sys.stderr)
        return 1

    fig, ax = plt.subplots(figsize=(7, 10))
    # Passable areas first, obstacles on top.
    for area in sorted(m.areas, key=lambda a: a.kind == "obstacle"):
        for outer, holes in area.polygons:
            ax.add_patch(PathPatch(polygon_path(outer, holes), facecolor=COLOURS[area.kind],
                                   edgecolor="#999999", linewidth=0.3))
    for lane in m.lanes:
        (x0, y0), (x1, y1) = lane.start, lane.end
        ax.annotate("", xy=(x1, y1), xytext=(x0, y0),
                    arrowprops=dict(arrowstyle="->", color="#7a7a7a", lw=0.5, shrinkA=0, shrinkB=0))
    path = r.path
    ax.plot(path[:, 0], path[:, 1], color="#d62728", linewidth=1.6, label="path")
    ax.plot(*path[0, :2], "o", color="#2ca02c", label="start")
    ax.plot(*path[-1, :2], "o", color="#9467bd", label="goal")
    x0, y0, x1, y1 = m.stats.bounds
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    pieces = sum(1 for step in r.route if "lane" in step)
    ax.set_title(f"{m.name}: {r.case}, {r.length:.1f} m, {pieces} lane pieces")
    ax.legend(loc="upper left", fontsize=8)
    out = pathlib.Path(args.output)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120, bbox_inches="tight")
    print(f"plot_path: wrote {out} ({r.length:.2f} m, {path.shape[0]} points)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
