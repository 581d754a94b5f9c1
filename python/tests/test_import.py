"""`import_part`: a part from an image file, as the command line's `import` writes it, usable as
the object of every verb; bad options raise InputError naming the keyword."""
import json
import math

import pytest

import polygrasp


def disc_pgm(path, r=40.0, size=120):
    """A black disc on white, anti-aliased from 4 x 4 samples per pixel, as binary PGM."""
    rows = bytearray()
    c = size / 2
    for j in range(size):
        for i in range(size):
            inside = sum(
                (i + (a + 0.5) / 4 - c) ** 2 + (size - j - 1 + (b + 0.5) / 4 - c) ** 2 <= r * r
                for a in range(4) for b in range(4)
            )
            rows.append(round(255 * (1 - inside / 16)))
    path.write_bytes(b"P5\n%d %d\n255\n" % (size, size) + bytes(rows))


def test_an_image_becomes_an_object_the_verbs_take(tmp_path, cli):
    f = tmp_path / "disc.pgm"
    disc_pgm(f)
    part = polygrasp.import_part(f, mu=0.5, scale=0.1)
    code, doc, _ = cli("import", str(f), "--mu", "0.5", "--scale", "0.1")
    assert code == 0 and part == doc
    assert part["name"] == "disc" and part["mu"] == 0.5
    for x, y in part["vertices"]:
        assert abs(math.hypot(x - 6.0, y - 6.0) - 4.0) <= 0.06  # half a pixel and the tracing
    scene = dict(part, contacts=[{"edge": 0, "s": 0.5}, {"edge": len(part["vertices"]) // 2, "s": 0.5}])
    assert polygrasp.check(scene)["status"] == "closure"


def test_bad_options_name_the_keyword(tmp_path):
    f = tmp_path / "disc.pgm"
    disc_pgm(f, size=40, r=10)
    with pytest.raises(polygrasp.InputError, match=r"^tolerance=-1: must be a finite number >= 0$"):
        polygrasp.import_part(f, tolerance=-1.0)
    with pytest.raises(polygrasp.InputError, match=r"^select=3: the file has 1 components \(indices from 0\)$"):
        polygrasp.import_part(f, select=3)
    with pytest.raises(polygrasp.InputError, match="unknown format '.txt'"):
        polygrasp.import_part(tmp_path / "x.txt")


class Geometry:
    """Anything with ``__geo_interface__``, as shapely's geometries have it."""

    def __init__(self, ring):
        self.__geo_interface__ = {"type": "Polygon", "coordinates": [ring + [ring[0]]]}


SQUARE = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]
GRASP = [(0, 0.5), (1, 0.5), (2, 0.5)]


def test_geometries_arrays_and_paths_are_objects_with_contacts_as_keywords(tmp_path):
    import numpy as np

    want = polygrasp.check({"vertices": SQUARE, "mu": 0.5, "contacts": [{"edge": e, "s": s} for e, s in GRASP]})
    for obj in [Geometry(SQUARE), np.array(SQUARE), SQUARE]:
        assert polygrasp.check(obj, mu=0.5, contacts=GRASP) == want
    f = tmp_path / "square.json"
    f.write_text(json.dumps({"vertices": SQUARE, "mu": 0.5}))
    assert polygrasp.check(f, contacts=GRASP) == want
    assert polygrasp.check(str(f), contacts=GRASP) == want
    as_dict = {"vertices": SQUARE, "mu": 0.5, "contacts": [{"edge": e, "s": s} for e, s in GRASP]}
    assert polygrasp.slide(Geometry(SQUARE), 3, mu=0.5, contacts=GRASP) == polygrasp.slide(as_dict, 3)
    out = polygrasp.check_batch(Geometry(SQUARE), np.array([[0, 1, 2]]), np.array([[0.5, 0.5, 0.5]]), mu=0.5)
    assert out["status"][0] == 1 and abs(out["epsilon"][0] - want["epsilon"]) < 1e-12
    with pytest.raises(polygrasp.InputError, match=r"^scene: an array of vertices must be \(N, 2\), got shape \(4, 3\)$"):
        polygrasp.check(np.zeros((4, 3)), contacts=GRASP)
    with pytest.raises(polygrasp.InputError, match="nowhere.json: cannot read"):
        polygrasp.check(tmp_path / "nowhere.json")


def test_shapely_polygons_are_objects():
    shapely = pytest.importorskip("shapely.geometry")
    square = shapely.Polygon(SQUARE)
    assert polygrasp.check(square, mu=0.5, contacts=GRASP)["status"] == "closure"
    assert polygrasp.best(square, models="FFF", mu=0.5)["upper_bound"] > 0
