"""Every verb through Python gives the command line's JSON on the shipped assets and the
reference cases, and bad input raises InputError with the command line's message."""
import json
import os
import re
import tempfile

import pytest

import numpy as np
import polygrasp
from conftest import GRASPS, OBJECTS, grasp_files, load, object_files, reference_scenes


def write(scene):
    f = tempfile.NamedTemporaryFile("w", suffix=".json", delete=False)
    json.dump(scene, f)
    f.close()
    return f.name


def close(a, b, path="", tol=1e-12):
    """Equal JSON values, numbers within tol (they are computed by the same code, so they are
    usually equal bit for bit)."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and a.keys() == b.keys(), f"{path}: {a.keys()} vs {b.keys()}"
        for k in a:
            close(a[k], b[k], f"{path}.{k}", tol)
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), f"{path}: lengths"
        for i, (x, y) in enumerate(zip(a, b)):
            close(x, y, f"{path}[{i}]", tol)
    elif isinstance(a, float) or isinstance(b, float):
        assert abs(a - b) <= tol * max(1.0, abs(a)), f"{path}: {a} vs {b}"
    else:
        assert a == b, f"{path}: {a!r} vs {b!r}"


def as_cli(got, want):
    """A feasibility map's (or atlas's) result without what Python adds for its figures beyond
    ``map --json`` (``fingers``, ``s``, ``own``, ``cells``, each row's ``epsilon`` and ``blocked``),
    where the command line's JSON does not have them; checks that they are there."""
    extras = {"cells"} if "panels" in got else {"fingers", "s", "own"}
    assert extras <= got.keys()
    out = {k: v for k, v in got.items() if k in want or k not in extras}
    if "rows" in got:
        assert all({"epsilon", "blocked"} <= row.keys() for row in got["rows"])
        out["rows"] = [{k: v for k, v in row.items() if k in w} for row, w in zip(got["rows"], want["rows"])]
    return out


@pytest.mark.parametrize("path", grasp_files(), ids=os.path.basename)
def test_check_equals_the_cli_on_the_shipped_grasps(cli, path):
    scene = load(path)
    code, want, _ = cli("check", path, "--json", "--critical-mu", "--metrics")
    got = polygrasp.check(scene, critical_mu=True, metrics=True)
    close(got, want)
    assert code == (0 if got["closure"] else 1)
    # The same from the scene's JSON text.
    close(polygrasp.check(json.dumps(scene), critical_mu=True, metrics=True), want)


def test_check_equals_the_cli_on_the_reference_cases(cli):
    scenes = reference_scenes()
    assert len(scenes) > 100
    statuses = set()
    for scene in scenes:
        path = write(scene)
        try:
            _, want, _ = cli("check", path, "--json")
        finally:
            os.unlink(path)
        got = polygrasp.check(scene)
        close(got, want)
        statuses.add(got["status"])
    assert {"closure", "no-closure"} <= statuses


def test_check_options_equal_the_cli(cli):
    path = os.path.join(GRASPS, "hexagon-three.json")
    scene = load(path)
    _, want, _ = cli("check", path, "--json", "--tolerance", "--epsilon", "linf", "--task-wrench", "0,-1,0",
                     "--task-wrench", "0.2,0,0.1", "--finger-radius", "0.05", "--min-spacing", "0.1")
    got = polygrasp.check(scene, tolerance=True, epsilon="linf", task=[[0, -1, 0], [0.2, 0, 0.1]],
                          finger_radius=0.05, min_spacing=0.1)
    close(got, want)
    _, want, _ = cli("check", path, "--json", "--method", "paper", "--explain")
    close(polygrasp.check(scene, method="paper", explain=True), want)


@pytest.mark.parametrize("finger", [1, 2, 3])
def test_slide_equals_the_cli(cli, finger):
    path = os.path.join(GRASPS, "wedge-20-fnn.json")
    for model in ["frictionless", "frictional"]:
        _, want, _ = cli("slide", path, "--json", "--finger", str(finger), "--model", model)
        close(polygrasp.slide(load(path), finger, model=model), want)


def test_forces_equals_the_cli(cli):
    path = os.path.join(GRASPS, "hexagon-three.json")
    _, want, _ = cli("forces", path, "--json", "--wrench", "0,-1,0.1")
    close(polygrasp.forces(load(path), (0, -1, 0.1)), want)
    # No forces: the CLI exits 1 with its document, and Python returns the same one.
    frictionless = os.path.join(GRASPS, "triangle-midpoints-frictionless.json")
    code, none, _ = cli("forces", frictionless, "--json", "--wrench", "0,0,1")
    assert code == 1 and none["found"] is False and none["status"] == "no-closure"
    close(polygrasp.forces(load(frictionless), [0, 0, 1]), none)


def test_four_finger_slide_and_map_equal_the_cli(cli):
    square = os.path.join(GRASPS, "square-four-frictionless.json")
    scene = load(square)
    _, want, _ = cli("slide", square, "--json", "--finger", "4")
    close(polygrasp.slide(scene, 4), want)
    _, want, _ = cli("map", square, "--json", "--fingers", "1,3", "--resolution", "12")
    got = polygrasp.feasibility_map(scene, fingers=(1, 3), resolution=12)
    close(as_cli(got, want), want)
    assert got["fingers"] == [1, 3]
    with pytest.raises(polygrasp.InputError, match="finger 5 does not exist"):
        polygrasp.feasibility_map(scene, fingers=(1, 5))
    _, want, _ = cli("regions", square, "--json", "--models", "FFFF", "--mu", "0.5", "--top", "2")
    got = polygrasp.regions(scene, models="FFFF", mu=0.5, top=2)
    close(got, want)
    assert len(got["regions"][0]) == 4


def test_a_four_finger_plan_equals_the_cli(cli):
    star = os.path.join(GRASPS, "star-four-fingers.json")
    goal = "2:0.27,3:0.48,5:0.35,9:0.53"
    code, want, _ = cli("plan", star, "--json", "--to", goal, "--max-moves", "12")
    got = polygrasp.plan(load(star), [(2, 0.27), (3, 0.48), (5, 0.35), (9, 0.53)], max_moves=12)
    close(got, want)
    assert code == 0 and got["found"] and len(got["start"]) == 4
    assert any(m["kind"] == "lift" for m in got["moves"])
    with pytest.raises(polygrasp.InputError, match="the goal has 3 places, the scene has 4 fingers"):
        polygrasp.plan(load(star), [(2, 0.27), (3, 0.48), (5, 0.35)])


def test_map_regions_plan_equal_the_cli(cli):
    wedge = os.path.join(GRASPS, "wedge-20-fnn.json")
    _, want, _ = cli("map", wedge, "--json", "--resolution", "40")
    close(as_cli(polygrasp.feasibility_map(load(wedge), resolution=40), want), want)
    hexagon = os.path.join(GRASPS, "hexagon-three.json")
    _, want, _ = cli("map", hexagon, "--json", "--atlas", "--resolution", "8")
    close(as_cli(polygrasp.feasibility_map(load(hexagon), atlas=True, resolution=8), want), want)
    # The atlas figure's panels, as the CLI's --top and --min-fraction choose them; the result
    # still lists every triple.
    got, figure = polygrasp.feasibility_map(load(hexagon), atlas=True, resolution=8, top=3, svg=True)
    close(as_cli(got, want), want)
    assert "3 of 50 edge triples shown: those with closure, the 3 of largest fraction" in figure
    _, figure = polygrasp.feasibility_map(load(hexagon), atlas=True, resolution=8, min_fraction=0.95, svg=True)
    assert "fraction at least 95.00%" in figure
    with pytest.raises(polygrasp.InputError, match="^min_fraction: must be a fraction from 0 to 1, got 1.5$"):
        polygrasp.feasibility_map(load(hexagon), atlas=True, min_fraction=1.5)
    with pytest.raises(polygrasp.InputError, match="^min_fraction and top choose an atlas's panels: give atlas=True$"):
        polygrasp.feasibility_map(load(hexagon), top=3)
    _, want, _ = cli("regions", hexagon, "--json", "--min-epsilon", "0.05", "--top", "3")
    close(polygrasp.regions(load(hexagon), min_epsilon=0.05, top=3), want)
    scene = load(hexagon)
    goal = [(c["edge"], c["s"]) for c in scene["contacts"]]
    goal[0] = (1, 0.3)
    text = ",".join(f"{e}:{s!r}" for e, s in goal)
    code, want, _ = cli("plan", hexagon, "--json", "--to", text)
    got = polygrasp.plan(scene, goal)
    close(got, want)
    assert got["found"] == (code == 0)
    close(polygrasp.plan(scene, text), want)


def test_large_part_regions_and_feature_atlas_equal_the_cli(cli):
    """On a traced part, regions searched best-first over chains and the atlas over features
    give the command line's JSON, with their new keywords checked."""
    from conftest import ROOT

    spanner = os.path.join(ROOT, "assets", "parts", "spanner.json")
    _, want, _ = cli("regions", spanner, "--json", "--mu", "0.5", "--top", "2", "--gap", "0.01")
    got = polygrasp.regions(load(spanner), mu=0.5, top=2, gap=0.01)
    close(got, want)
    assert got["complete"] and got["gap"] == 0.01 and got["searched"] >= 2
    _, want, _ = cli("map", spanner, "--json", "--atlas", "--mu", "0.5", "--resolution", "4", "--feature-angle", "30")
    got = polygrasp.feasibility_map(load(spanner), atlas=True, mu=0.5, resolution=4, feature_angle=30)
    close(as_cli(got, want), want)
    assert got["feature_angle"] == 30 and all("features" in p for p in got["panels"])
    with pytest.raises(polygrasp.InputError, match="time_limit: must be a number of seconds"):
        polygrasp.regions(load(spanner), mu=0.5, time_limit=-1)
    with pytest.raises(polygrasp.InputError, match="feature_angle: cuts an atlas's features"):
        polygrasp.feasibility_map(load(spanner), mu=0.5, feature_angle=30)


def test_sample_and_best_equal_the_cli(cli):
    path = os.path.join(OBJECTS, "l-shape.json")
    obj = load(path)
    _, want, _ = cli("sample", path, "--json", "-n", "50", "--seed", "3", "--models", "FFN", "--mu", "0.4")
    got = polygrasp.sample(obj, 50, models="FFN", seed=3, mu=0.4)
    # The CLI names the output after the file when the object has no name; here it has one.
    assert got["name"] == want["name"] == obj["name"]
    close(got, want)
    _, want, _ = cli("best", os.path.join(OBJECTS, "hexagon.json"), "--json", "--mu", "0.5")
    got = polygrasp.best(load(os.path.join(OBJECTS, "hexagon.json")), mu=0.5)
    want.pop("name")
    got.pop("name")
    close(got, want)


def test_edge_margin_and_budgets_equal_the_cli(cli):
    """The keywords of the flags of issue 30: edge_margin in every verb that places fingers
    (the same JSON as the command line), and a plan that stops at its budget."""
    path = os.path.join(OBJECTS, "l-shape.json")
    obj = load(path)
    _, want, _ = cli("sample", path, "--json", "-n", "40", "--seed", "1", "--mu", "0.4", "--edge-margin", "0.2")
    got = polygrasp.sample(obj, 40, seed=1, mu=0.4, edge_margin=0.2)
    close(got, want)
    for c in (c for s in got["samples"] for c in s["contacts"]):
        assert 0.1 <= c["s"] <= 0.9  # edges of length 1 and 2: 0.2 is at least a tenth
    _, want, _ = cli("best", path, "--json", "--mu", "0.4", "--edge-margin", "0.2")
    got = polygrasp.best(obj, mu=0.4, edge_margin=0.2)
    got.pop("name"), want.pop("name")
    close(got, want)
    assert got["at_vertex"] == []
    _, want, _ = cli("regions", path, "--json", "--mu", "0.4", "--top", "2", "--edge-margin", "0.2")
    close(polygrasp.regions(obj, mu=0.4, top=2, edge_margin=0.2), want)
    with pytest.raises(polygrasp.InputError, match="^edge_margin=-1: must be a finite number >= 0, got -1$"):
        polygrasp.sample(obj, 5, mu=0.4, edge_margin=-1)
    antipodal = os.path.join(GRASPS, "hexagon-antipodal.json")
    code, want, _ = cli("plan", antipodal, "--json", "--to", "0:0.5,4:0.5,3:0.3", "--max-nodes", "1")
    got = polygrasp.plan(load(antipodal), "0:0.5,4:0.5,3:0.3", max_nodes=1)
    close(got, want)
    assert code == 3 and not got["complete"] and got["stopped_by"] == "budget"
    with pytest.raises(polygrasp.InputError, match="max_sweeps: must be from 1 to 4000000, got 0"):
        polygrasp.plan(load(antipodal), "0:0.5,4:0.5,3:0.3", max_sweeps=0)


def test_sample_arrays_are_the_samples():
    # The same placements as the list of dicts, as arrays, in order; and every one has closure
    # with the epsilon check_batch computes, to the bit.
    obj = load(os.path.join(OBJECTS, "l-shape.json"))
    listed = polygrasp.sample(obj, 300, models="FFN", seed=5, mu=0.4)
    arrays = polygrasp.sample(obj, 300, models="FFN", seed=5, mu=0.4, arrays=True)
    assert "samples" not in arrays
    assert arrays["edges"].shape == (300, 3) and arrays["edges"].dtype == np.int64
    assert arrays["s"].shape == (300, 3) and arrays["epsilon"].shape == (300,)
    for key in ("tried", "accepted", "acceptance", "regime"):
        assert arrays[key] == listed[key]
    for i, sample in enumerate(listed["samples"]):
        assert [c["edge"] for c in sample["contacts"]] == list(arrays["edges"][i])
        assert [c["s"] for c in sample["contacts"]] == list(arrays["s"][i])
        assert sample["epsilon"] == arrays["epsilon"][i]
    out = polygrasp.check_batch(obj["vertices"], arrays["edges"], arrays["s"], [True, True, False], 0.4)
    assert (out["status"] == 1).all()
    assert (out["epsilon"] == arrays["epsilon"]).all()


def test_figures_are_svg():
    hexagon = load(os.path.join(GRASPS, "hexagon-three.json"))
    assert polygrasp.draw(hexagon).startswith("<svg")
    for f in [
        lambda: polygrasp.feasibility_map(hexagon, resolution=20, svg=True),
        lambda: polygrasp.regions(hexagon, edges=[0, 2, 4], svg=True),
        lambda: polygrasp.sample(hexagon, 20, svg=True),
        lambda: polygrasp.best(hexagon, svg=True),
    ]:
        record, svg = f()
        assert isinstance(record, dict) and svg.startswith("<svg") and svg.rstrip().endswith("</svg>")


def test_check_many_equals_batch(cli):
    scenes = reference_scenes(10) + [{"vertices": [[0, 0], [1, 0]], "contacts": []}]
    ndjson = "".join(json.dumps(s) + "\n" for s in scenes)
    code, out, _ = cli("batch", json_out=False, stdin=ndjson)
    want = [json.loads(line) for line in out.splitlines()]
    got = polygrasp.check_many(scenes)
    assert got == want
    assert "error" in got[-1] and "status" in got[0]
    assert polygrasp.check_many(scenes, threads=1) == want


# Bad input: the message is the CLI's, without its "polygrasp: FILE: " prefix.
BAD = [
    ("typo'd key", lambda s: s.update(vertexes=s.pop("vertices"))),
    ("edge out of range", lambda s: s["contacts"][1].update(edge=17)),
    ("s at a vertex", lambda s: s["contacts"][0].update(s=1.0)),
    ("s outside", lambda s: s["contacts"][2].update(s=-0.5)),
    ("negative mu", lambda s: s.update(mu=-0.3)),
    ("contact mu nan", lambda s: s["contacts"][0].update(mu=float("nan"))),
    ("vertex nan", lambda s: s["vertices"][2].__setitem__(0, float("inf"))),
    ("unknown model", lambda s: s["contacts"][0].update(model="sticky")),
    ("self-intersecting", lambda s: s["vertices"].__setitem__(slice(0, 2), [s["vertices"][1], s["vertices"][0]])),
]


@pytest.mark.parametrize("what,spoil", BAD, ids=[b[0] for b in BAD])
def test_bad_scenes_raise_the_cli_message(cli, what, spoil):
    scene = load(os.path.join(GRASPS, "hexagon-three.json"))
    spoil(scene)
    path = write(scene)
    try:
        code, _, err = cli("check", path, json_out=False)
    finally:
        os.unlink(path)
    assert code == 2
    with pytest.raises(polygrasp.InputError) as e:
        polygrasp.check(scene)
    assert isinstance(e.value, ValueError)
    message = str(e.value)
    if what in ("contact mu nan", "vertex nan"):
        # A file cannot hold a NaN: Python's value reads as a number beyond f64's range would.
        assert "not finite" in message and message.split(":")[0] in err
    else:
        # The place in the text differs (a file is written with other spacing than Python's).
        strip = lambda m: re.sub(r" at line \d+ column \d+$", "", m)
        assert strip(err) == strip(f"polygrasp: {path}: {message}")


def test_bad_options_raise_the_cli_message(cli):
    """The command line's message, in Python's words: the flag it names as the keyword that
    stands for it (written out here, case by case), the rest the same."""
    path = os.path.join(GRASPS, "hexagon-three.json")
    scene = load(path)
    cases = [
        (["slide", path, "--finger", "4"], lambda: polygrasp.slide(scene, 4),
         "--finger: must be from 1 to 3 (the scene's fingers), got 4",
         "finger: must be from 1 to 3 (the scene's fingers), got 4"),
        (["regions", path, "--min-epsilon", "-1"], lambda: polygrasp.regions(scene, min_epsilon=-1),
         "--min-epsilon -1: must be a finite number >= 0",
         "min_epsilon=-1: must be a finite number >= 0"),
        (["map", path, "--edges", "1,9"], None, None, None),
        (["check", path, "--finger-radius", "-1"], lambda: polygrasp.check(scene, finger_radius=-1),
         "--finger-radius -1: must be a finite number >= 0, got -1",
         "finger_radius=-1: must be a finite number >= 0, got -1"),
        (["plan", path, "--to", "0:0.5,1:1.5,2:0.5"], lambda: polygrasp.plan(scene, [(0, 0.5), (1, 1.5), (2, 0.5)]),
         "--to 0:0.5,1:1.5,2:0.5: goal of finger 2: s = 1.5 is outside (0, 1)",
         "goal=0:0.5,1:1.5,2:0.5: goal of finger 2: s = 1.5 is outside (0, 1)"),
        (["sample", path, "-n", "5", "--models", "FQ"], lambda: polygrasp.sample(scene, 5, models="FQ"),
         "--models FQ: unknown letter 'Q' for finger 2: use F (frictional) or N (frictionless), one letter per finger, e.g. FFN",
         "models=FQ: unknown letter 'Q' for finger 2: use F (frictional) or N (frictionless), one letter per finger, e.g. FFN"),
    ]
    for args, call, cli_message, python_message in cases:
        code, _, err = cli(*args, json_out=False)
        assert code == 2, args
        if call is None:
            continue
        assert err.endswith(cli_message), (err, cli_message)
        with pytest.raises(polygrasp.InputError) as e:
            call()
        assert str(e.value) == python_message
    with pytest.raises(polygrasp.InputError, match="edges: expected edge numbers"):
        polygrasp.feasibility_map(scene, edges=[1, -9])
    with pytest.raises(polygrasp.InputError, match="out of range"):
        polygrasp.feasibility_map(scene, edges=[1, 9])
    with pytest.raises(polygrasp.InputError, match="scene holds dicts"):
        polygrasp.check({"vertices": [[0, 0], [1, 0], [0, 1]], "contacts": [{"edge": 0, "s": object()}]})
    with pytest.raises(polygrasp.InputError, match="epsilon: expected"):
        polygrasp.check(scene, epsilon="l2")


def test_best_is_anytime_on_a_real_part():
    """The shipped spanner (36 edges): past the chain threshold; a complete search is certified,
    a search cut by its box budget keeps a bound at or above the complete one's epsilon, and a bad
    time limit names its keyword."""
    spanner = load(os.path.join(OBJECTS, "..", "parts", "spanner.json"))
    full = polygrasp.best(spanner, models="FFF")
    assert full["complete"] and full["upper_bound"] - full["epsilon"] <= 1e-3 + 1e-12
    cut = polygrasp.best(spanner, models="FFF", max_boxes=5)
    assert not cut["complete"] and cut["upper_bound"] >= full["epsilon"]
    timed = polygrasp.best(spanner, models="FFF", time_limit=30.0)
    assert timed["complete"]
    with pytest.raises(polygrasp.InputError, match=r"^time_limit: must be a number of seconds from 0 to 1e9, got -1$"):
        polygrasp.best(spanner, time_limit=-1.0)
