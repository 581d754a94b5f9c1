"""Draws the silhouettes in assets/parts/ (our own drawings, under the project's licence): each
part's outline computed from lines and circular arcs, rasterised anti-aliased (4 x 4 samples a
pixel) as a black part on white, the way a photographed silhouette looks once thresholded.

    .venv/bin/python scripts/draw_parts.py      (numpy and matplotlib, which the test venv has)
"""
import math
import os

import numpy as np
from matplotlib.path import Path
import matplotlib.pyplot as plt

HERE = os.path.join(os.path.dirname(__file__), "..", "assets", "parts")


def arc(cx, cy, r, a0, a1, step=1.0):
    """Points along a circle from angle a0 to a1 (degrees, counter-clockwise)."""
    n = max(2, int(abs(a1 - a0) / step))
    return [(cx + r * math.cos(math.radians(a0 + (a1 - a0) * k / n)),
             cy + r * math.sin(math.radians(a0 + (a1 - a0) * k / n))) for k in range(n + 1)]


def spanner():
    """An open-ended spanner: a round-ended handle 24 wide into a head of radius 40 with a jaw
    30 wide and 32 deep; a hanging hole of radius 6 in the handle. Units: pixels."""
    hx, r, half, jaw = 230.0, 40.0, 12.0, 15.0
    meet = math.degrees(math.asin(half / r))
    jaw_at = math.degrees(math.asin(jaw / r))
    ring = arc(0, 0, half, 90, 270)
    ring += arc(hx, 0, r, 180 + meet, 360 - jaw_at)
    ring += [(235.0, -jaw), (235.0, jaw)]
    ring += arc(hx, 0, r, jaw_at, 180 - meet)
    hole = arc(10, 0, 6, 0, 360)
    return ring, [hole]


def bracket():
    """An L bracket: legs 160 and 120 long, 30 thick, its outer corner rounded (radius 20), its
    inner corner filleted (radius 10). Units: pixels."""
    ring = [(20.0, 0.0), (160.0, 0.0), (160.0, 30.0)]
    ring += arc(40, 40, 10, 270, 180)
    ring += [(30.0, 120.0), (0.0, 120.0)]
    ring += arc(20, 20, 20, 180, 270)
    return ring[:-1], []


def rasterise(ring, holes, width, height, offset):
    """The part black on white, y up, anti-aliased by 4 x 4 samples a pixel."""
    outer = Path([(x + offset[0], y + offset[1]) for x, y in ring])
    inner = [Path([(x + offset[0], y + offset[1]) for x, y in h]) for h in holes]
    sub = (np.arange(4) + 0.5) / 4
    xs = (np.arange(width)[:, None] + sub[None, :]).ravel()
    ys = (np.arange(height)[:, None] + sub[None, :]).ravel()
    gx, gy = np.meshgrid(xs, ys)
    pts = np.column_stack([gx.ravel(), gy.ravel()])
    inside = outer.contains_points(pts)
    for h in inner:
        inside &= ~h.contains_points(pts)
    cover = inside.reshape(height, 4, width, 4).mean(axis=(1, 3))
    grey = 1.0 - cover
    return grey[::-1]  # rows from the top


def write(name, ring, holes, width, height, offset):
    """The part's image and its drawn outline in the image's pixel frame (y up), for the tests
    to compare the trace with."""
    import json
    image = rasterise(ring, holes, width, height, offset)
    plt.imsave(os.path.join(HERE, name + ".png"), image, cmap="gray", vmin=0, vmax=1)
    moved = lambda pts: [[x + offset[0], y + offset[1]] for x, y in pts]
    with open(os.path.join(HERE, name + "-drawn.json"), "w") as f:
        json.dump({"outline": moved(ring), "holes": [moved(h) for h in holes]}, f)
        f.write("\n")


if __name__ == "__main__":
    write("spanner", *spanner(), 300, 100, (16.0, 50.0))
    write("bracket", *bracket(), 200, 160, (20.0, 20.0))
