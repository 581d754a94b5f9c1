"""polygrasp.plot draws what the results say, onto the Axes given."""
import json
import os

import numpy as np
import pytest

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import polygrasp  # noqa: E402
import polygrasp.plot as pgp  # noqa: E402
from conftest import GRASPS, OBJECTS, load  # noqa: E402


def test_grasp_and_slide(tmp_path):
    scene = load(os.path.join(GRASPS, "hexagon-three.json"))
    result = polygrasp.check(scene)
    fig, ax = plt.subplots()
    pgp.grasp(ax, scene, result)
    frictional = sum(c["model"] == "frictional" for c in result["contacts"])
    # Two cone edges per frictional finger and a marker per finger.
    assert len(ax.lines) == 2 * frictional + len(result["contacts"])
    before = len(ax.lines)
    sl = polygrasp.slide(scene, 3)
    pgp.slide(ax, scene, sl)
    assert len(ax.lines) - before == len(sl["intervals"]) > 0
    # The interval is drawn on finger 3's edge, at the points the slide record gives.
    line = ax.lines[before]
    xy = np.column_stack(line.get_data())
    assert np.allclose(xy[0], sl["details"][0]["from"]) and np.allclose(xy[1], sl["details"][0]["to"])
    fig.savefig(tmp_path / "grasp.png")
    assert (tmp_path / "grasp.png").stat().st_size > 1000


def test_map_and_samples(tmp_path):
    wedge = load(os.path.join(GRASPS, "wedge-20-fnn.json"))
    m = polygrasp.feasibility_map(wedge, resolution=50)
    fig, (a, b) = plt.subplots(1, 2)
    pgp.feasibility_map(a, m, resolution=200)
    image = a.images[0].get_array()
    # The filled fraction of the image is the map's fraction, up to the rendering's cells.
    assert abs(image.mean() - m["fraction"]) < 0.02
    obj = load(os.path.join(OBJECTS, "l-shape.json"))
    res = polygrasp.sample(obj, 100, mu=0.5)
    points = pgp.samples(b, obj, res)
    assert len(points.get_offsets()) == 300
    fig.savefig(tmp_path / "map.png")
