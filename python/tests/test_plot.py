"""polygrasp.plot draws the command line's figures onto the Axes given: every label inside its
Axes, each finger in its colour, colour bars and axis labels as the command line has them, and
the marks where the results put them (checked against independent verdicts)."""
import os

import numpy as np
import pytest

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import to_hex  # noqa: E402
from matplotlib.path import Path  # noqa: E402

import polygrasp  # noqa: E402
import polygrasp.plot as pgp  # noqa: E402
from conftest import GRASPS, OBJECTS, ROOT, load  # noqa: E402

# Shapes of the kinds a user brings, made here: a thin 20:1 bar, a clockwise kite, a C-shape.
BAR = {"name": "thin bar", "vertices": [[0, 0], [20, 0], [20, 1], [0, 1]], "mu": 0.5,
       "contacts": [{"edge": 0, "s": 0.3}, {"edge": 0, "s": 0.7}, {"edge": 2, "s": 0.5}]}
KITE = {"name": "clockwise kite", "vertices": [[0, 0], [-1, 2], [0, 5], [1, 2]], "mu": 0.4,
        "contacts": [{"edge": 0, "s": 0.5}, {"edge": 1, "s": 0.5}, {"edge": 2, "s": 0.5}]}
C_PART = {"name": "C-part", "vertices": [[0, 0], [3, 0], [3, 1], [1, 1], [1, 2], [3, 2], [3, 3], [0, 3]],
          "mu": 0.4, "contacts": [{"edge": 1, "s": 0.5}, {"edge": 5, "s": 0.5}, {"edge": 7, "s": 0.5}]}


def finger_labels(ax):
    """The texts that are finger numbers, with their colours and positions."""
    return [(t.get_text(), to_hex(t.get_color()), np.array(t.get_position())) for t in ax.texts
            if t.get_text().isdigit()]


def inside_axes(ax, point):
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    return x0 <= point[0] <= x1 and y0 <= point[1] <= y1


@pytest.mark.parametrize("scene", [BAR, KITE, C_PART], ids=["bar", "kite", "c-part"])
def test_a_grasp_has_every_finger_numbered_inside_the_axes_in_its_colour(scene):
    fig, ax = plt.subplots()
    result = polygrasp.check(scene)
    pgp.grasp(ax, scene, result)
    fig.canvas.draw()
    labels = finger_labels(ax)
    assert [t for t, _, _ in labels] == ["1", "2", "3"]
    outline = Path(np.asarray(scene["vertices"], dtype=float))
    for text, colour, at in labels:
        assert colour == pgp.FINGER_COLOURS[int(text) - 1]
        assert inside_axes(ax, at), (text, at, ax.get_xlim(), ax.get_ylim())
        # Outside the object, beside its contact, whichever way the vertices turn.
        assert not outline.contains_point(at)
    # The legend names each finger's model, in its colour.
    legend = ax.get_legend()
    words = [t.get_text() for t in legend.get_texts()]
    assert words[0] == f"finger 1: frictional, mu = {scene['mu']:g}, cone half-angle " \
        f"{np.degrees(np.arctan(scene['mu'])):.1f}°"
    assert to_hex(legend.legend_handles[1].get_color()) == pgp.FINGER_COLOURS[1]
    assert result["status"].replace("-", " ") in ax.get_title()
    # The cones: one translucent wedge per frictional finger, with its apex at the contact.
    wedges = [p for p in ax.patches if len(p.get_xy()) in (3, 4) and p.get_alpha() is not None]
    assert len(wedges) == 3
    for w, c in zip(wedges, result["contacts"]):
        assert np.allclose(w.get_xy()[0], c["point"])
    plt.close(fig)


def test_a_slide_is_drawn_on_its_edge_in_equal_aspect():
    fig, ax = plt.subplots()
    sl = polygrasp.slide(KITE, 2)
    pgp.slide(ax, KITE, sl)
    assert ax.get_aspect() == 1.0
    # The object drawn first, then one band per interval at the slide record's points.
    assert len(ax.patches) == 1
    bands = [line for line in ax.lines if line.get_linewidth() == 6]
    assert len(bands) == len(sl["intervals"]) > 0
    for line, d in zip(bands, sl["details"]):
        xy = np.column_stack(line.get_data())
        assert np.allclose(xy[0], d["from"]) and np.allclose(xy[1], d["to"])
        assert line.get_solid_capstyle() == "butt"
        assert to_hex(line.get_color()) == pgp.finger_colour(2)
    plt.close(fig)


def test_a_map_shades_exactly_the_closure_set_with_a_colour_bar():
    wedge = load(os.path.join(GRASPS, "wedge-20-fnn.json"))
    m = polygrasp.feasibility_map(wedge, resolution=25)
    fig, ax = plt.subplots()
    mappable = pgp.feasibility_map(ax, m)
    assert ax.get_xlabel() == "s3: finger 3 on edge 2 (exact)"
    assert ax.get_ylabel() == "s2: finger 2 on edge 0 (25 exact rows)"
    assert len(fig.axes) == 2 and fig.axes[1].get_ylabel() == "epsilon (L1)"
    assert mappable.norm.vmax == pytest.approx(m["max_epsilon"])
    # The scene's grasp is ringed where it is: s3 across, s2 up.
    rings = [line for line in ax.lines if line.get_markerfacecolor() == "none"]
    assert len(rings) == 1 and np.allclose(np.column_stack(rings[0].get_data())[0], [0.6, 0.7])
    # Each row's bands are its closure set: at the row's centre, an independent verdict
    # (check_batch on the grasp with fingers 2 and 3 there) is closure exactly inside a band.
    bands = ax.collections[-1].get_paths()
    rng = np.random.default_rng(3)
    s3 = rng.uniform(0, 1, 400)
    rows = rng.integers(0, 25, 400)
    s2 = (rows + 0.5) / 25
    s = np.column_stack([np.full(400, 0.3), s2, s3])
    verdict = polygrasp.check_batch(np.array(wedge["vertices"], float), np.tile([0, 0, 2], (400, 1)), s,
                                    frictional=[True, False, False], mu=0.5, epsilon=False)["status"]
    drawn = np.array([any(b.contains_point((x, y)) for b in bands) for x, y in zip(s3, s2)])
    assert (verdict == 1).sum() > 20
    assert np.array_equal(drawn, verdict == 1)
    plt.close(fig)


def test_an_atlas_shows_the_triples_with_closure_and_their_cells():
    hexagon = load(os.path.join(OBJECTS, "hexagon.json"))
    a = polygrasp.feasibility_map(hexagon, atlas=True, mu=0.4, resolution=8)
    assert a["cells"].shape == (len(a["panels"]), 8, 8)
    # The cells agree with the fractions: a panel's mean is its fraction of the cube.
    assert np.allclose(a["cells"].mean(axis=(1, 2)), [p["fraction"] for p in a["panels"]], atol=1e-12)
    fig = plt.figure(figsize=(12, 8))
    axes = pgp.atlas(fig, a)
    with_closure = [p for p in a["panels"] if p["fraction"] > 0]
    drawn = [ax for ax in axes.flat if ax.images]
    assert len(drawn) == len(with_closure) == 20
    for ax, p in zip(drawn, with_closure):
        assert ax.get_title() == f"{','.join(map(str, p['edges']))}  {100 * p['fraction']:.1f}%"
    assert drawn[0].get_xlabel() == "s1" and drawn[0].get_ylabel() == "s2"
    assert fig.axes[-1].get_ylabel() == "fraction of finger 3's edge with closure"
    assert "20 of 50 edge triples shown (30 left out)" in fig._suptitle.get_text()
    top = pgp.atlas(plt.figure(), a, top=3)
    assert sum(bool(ax.images) for ax in top.flat) == 3
    plt.close("all")


def test_regions_and_samples_and_best():
    scene = load(os.path.join(GRASPS, "hexagon-three.json"))
    r = polygrasp.regions(scene, edges=[0, 2, 4])
    fig, (a, b, c) = plt.subplots(1, 3, figsize=(12, 4))
    pgp.regions(a, scene, r)
    shape = np.asarray(scene["vertices"], float)
    bands = [line for line in a.lines if line.get_linewidth() == 7]
    for line, seg, f in zip(bands, r["regions"][0], (1, 2, 3)):
        p, q = shape[seg["edge"]], shape[(seg["edge"] + 1) % 6]
        ends = np.column_stack(line.get_data())
        assert np.allclose(ends, [p + seg["s"][0] * (q - p), p + seg["s"][1] * (q - p)])
        assert to_hex(line.get_color()) == pgp.finger_colour(f)
    assert all(inside_axes(a, at) for _, _, at in finger_labels(a))
    with pytest.raises(ValueError, match="region: 2 is not one of the 1 regions found"):
        pgp.regions(a, scene, r, region=2)

    obj = load(os.path.join(OBJECTS, "l-shape.json"))
    res = polygrasp.sample(obj, 100, mu=0.5)
    points = pgp.samples(b, obj, res)
    assert len(points.get_offsets()) == 300
    assert fig.axes[-1].get_ylabel() == "epsilon of the placement"
    arrays = polygrasp.sample(obj, 100, mu=0.5, arrays=True)
    again = pgp.samples(plt.subplots()[1], obj, arrays, colorbar=False)
    assert np.allclose(again.get_offsets(), points.get_offsets())

    found = polygrasp.best(obj, mu=0.3)
    pgp.best(c, obj, found)
    assert f"epsilon {found['epsilon']:.4f}" in c.get_title()
    assert [t for t, _, _ in finger_labels(c)] == ["1", "2", "3"]
    plt.close("all")


def test_a_plan_is_a_storyboard_captioned_as_the_command_line():
    scene = load(os.path.join(GRASPS, "hexagon-antipodal.json"))
    p = polygrasp.plan(scene, "0:0.5,4:0.5,3:0.3")
    fig = plt.figure(figsize=(12, 4))
    axes = pgp.plan(fig, scene, p)
    shown = [ax for ax in axes.flat if ax.axison]
    assert len(shown) == len(p["moves"]) + 1
    assert shown[0].get_title() == "start"
    assert shown[1].get_title() == "1. lift finger 3\noff e1 at s 0.500"
    assert shown[2].get_title() == "2. place finger 3\non e3 at s 0.300"
    # The start has every finger; a lift's panel the two left holding, numbered inside.
    assert [t for t, _, _ in finger_labels(shown[0])] == ["1", "2", "3"]
    assert [t for t, _, _ in finger_labels(shown[1])] == ["1", "2"]
    for ax in shown:
        assert all(inside_axes(ax, at) for _, _, at in finger_labels(ax))
    assert fig._suptitle.get_text().startswith("regrasp plan: 4 moves")
    plt.close(fig)


def test_the_gallery_script_makes_its_figures(tmp_path):
    """The README's gallery comes from these calls (scripts/gallery.py)."""
    import runpy

    runpy.run_path(os.path.join(ROOT, "scripts", "gallery.py"), run_name="gallery",
                   init_globals={"OUT": str(tmp_path)})
    made = sorted(os.listdir(tmp_path))
    assert made == ["atlas.png", "grasp.png", "map.png", "plan.png", "regions.png", "samples.png"]
    assert all((tmp_path / name).stat().st_size > 10_000 for name in made)
