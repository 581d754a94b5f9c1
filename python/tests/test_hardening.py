"""Hostile use from Python (#31): every bad argument an InputError naming its keyword, results
too large for dicts refused with the way to ask for arrays, and Ctrl-C honoured while the work
runs (raised promptly, no thread left running)."""
import json
import math
import os
import signal
import threading
import time

import numpy as np
import pytest

import polygrasp
from conftest import GRASPS, OBJECTS

HEXAGON = os.path.join(OBJECTS, "hexagon.json")
GEAR = os.path.join(OBJECTS, "gear-32.json")
GRASP = os.path.join(GRASPS, "hexagon-three.json")

BAD = [
    ("threads=-1", lambda: polygrasp.check_many([GRASP], threads=-1), "threads: must be from 1 to 256, got -1"),
    ("threads=1.5", lambda: polygrasp.check_many([GRASP], threads=1.5), "threads: expected a whole number"),
    ("check_batch threads", lambda: polygrasp.check_batch([[0, 0], [1, 0], [0, 1]], [[0, 1, 2]], [[0.5] * 3], mu=0.5, threads=0), "threads: must be from 1 to 256, got 0"),
    ("check_batch without mu", lambda: polygrasp.check_batch([[0, 0], [1, 0], [0, 1]], [[0, 1, 2]], [[0.5] * 3]), "mu: frictional contacts need a coefficient of friction"),
    ("n=-1", lambda: polygrasp.sample(HEXAGON, -1, mu=0.5), "n: must be from 1 to 10000000, got -1"),
    ("n=2.9", lambda: polygrasp.sample(HEXAGON, 2.9, mu=0.5), "n: expected a whole number"),
    ("n=True", lambda: polygrasp.sample(HEXAGON, True, mu=0.5), "n: expected a whole number"),
    ("seed=None", lambda: polygrasp.sample(HEXAGON, 3, mu=0.5, seed=None), "seed: expected a whole number"),
    ("seed=-1", lambda: polygrasp.sample(HEXAGON, 3, mu=0.5, seed=-1), "seed: must be from 0 to 18446744073709551615, got -1"),
    ("max_tries=0.5", lambda: polygrasp.sample(HEXAGON, 3, mu=0.5, max_tries=0.5), "max_tries: expected a whole number"),
    ("top=-1", lambda: polygrasp.regions(GRASP, top=-1), "top: must be from 1 to 9223372036854775807, got -1"),
    ("fingers=(1,)", lambda: polygrasp.feasibility_map(GRASP, fingers=(1,)), "fingers: expected two finger numbers"),
    ("fingers=(1, 2.5)", lambda: polygrasp.feasibility_map(GRASP, fingers=(1, 2.5)), "fingers: expected a whole number"),
    ("resolution='10'", lambda: polygrasp.feasibility_map(GRASP, resolution="10"), "resolution: expected a whole number"),
    ("check_many(None)", lambda: polygrasp.check_many(None), "scenes: expected an iterable of scenes, got NoneType"),
    ("check_many(dict)", lambda: polygrasp.check_many({"vertices": []}), "scenes: expected an iterable of scenes, got dict"),
    ("slide(scene, 1.7)", lambda: polygrasp.slide(GRASP, 1.7), "finger: expected a whole number"),
    ("mu='0.5'", lambda: polygrasp.check(GRASP, mu="0.5"), "mu: expected a number, got '0.5'"),
    ("explain=1", lambda: polygrasp.check(GRASP, explain=1), "explain: expected True or False, got 1"),
    ("svg='yes'", lambda: polygrasp.best(HEXAGON, mu=0.5, svg="yes"), "svg: expected True or False"),
    ("max_boxes=1e3", lambda: polygrasp.best(HEXAGON, mu=0.5, max_boxes=1e3), "max_boxes: expected a whole number"),
    ("max_moves=None", lambda: polygrasp.plan(GRASP, [(0, 0.4), (2, 0.5), (4, 0.5)], max_moves=None), "max_moves: expected a whole number"),
    ("goal edge 0.5", lambda: polygrasp.plan(GRASP, [(0.5, 0.4), (2, 0.5), (4, 0.5)]), "goal: edge: expected a whole number"),
    ("contacts pair", lambda: polygrasp.check(HEXAGON, contacts=[(0, 0.5), (2, "x"), (4, 0.5)], mu=0.5), "contacts: s: expected a number, got 'x'"),
    ("models=3", lambda: polygrasp.sample(HEXAGON, 3, mu=0.5, models=3), "models: expected a string, got 3"),
    ("epsilon=None", lambda: polygrasp.check(GRASP, epsilon=None), "epsilon: expected a string, got None"),
    ("id NaN", lambda: polygrasp.check({"id": math.nan, "vertices": [[0, 0], [1, 0], [0, 1]], "mu": 0.5, "contacts": [{"edge": 0, "s": 0.5}]}), "id: NaN is not a JSON number (JSON has no NaN or infinity)"),
    ("NaN vertex array", lambda: polygrasp.best(np.array([[0, 0], [1, 0], [np.nan, 1]]), mu=0.5), "vertices[2][0]: number is not finite (nan) in the array of vertices"),
]


@pytest.mark.parametrize("case", BAD, ids=[c[0] for c in BAD])
def test_every_bad_argument_is_an_input_error_naming_it(case):
    _, call, message = case
    with pytest.raises(polygrasp.InputError) as e:
        call()
    assert str(e.value).startswith(message), str(e.value)


def test_a_large_sample_as_dicts_is_refused_and_comes_as_arrays():
    with pytest.raises(polygrasp.InputError) as e:
        polygrasp.sample(HEXAGON, 1_000_000, mu=0.5)
    assert str(e.value) == (
        "n: 1000000 placements as dicts take about 1600 MB; above 100000 ask for arrays=True "
        "(NumPy columns, about 56 MB)"
    )
    r = polygrasp.sample(HEXAGON, 200_000, mu=0.5, arrays=True)
    assert r["edges"].shape == (200_000, 3) and r["s"].shape == (200_000, 3)
    assert r["epsilon"].shape == (200_000,) and r["complete"]
    # The same placements as the dict form's, where both are allowed.
    small = polygrasp.sample(HEXAGON, 50, mu=0.5, seed=3)
    cols = polygrasp.sample(HEXAGON, 50, mu=0.5, seed=3, arrays=True)
    assert [[c["edge"] for c in p["contacts"]] for p in small["samples"]] == cols["edges"].tolist()


def _threads():
    return len(os.listdir("/proc/self/task"))


# A wavy 240-gon: five fingers on it make searches that run for minutes.
WAVY = {
    "vertices": [
        [
            math.cos(2 * math.pi * k / 240) * (1 + 0.05 * math.sin(7 * k)),
            math.sin(2 * math.pi * k / 240) * (1 + 0.05 * math.sin(7 * k)),
        ]
        for k in range(240)
    ]
}

# (Each call left alone runs for ten seconds or more here, measured on 2026-12-24: best and
# regions of five fingers on the wavy 240-gon without a time limit (over 60 s and 100 s), 5 million
# placements at a low acceptance (15 s), an atlas of the gear's 32 edges at 56 x 56 cells (12 s),
# the critical friction of 4 million rows (11 s). Four fingers on the gear end within 2 s, which a
# faster machine brings under the half second before the interrupt.)
LONG = [
    ("best", lambda: polygrasp.best(WAVY, mu=0.5, models="FFFFF", gap=1e-12, time_limit=None)),
    ("sample", lambda: polygrasp.sample(GEAR, 5_000_000, mu=0.05, arrays=True)),
    ("regions", lambda: polygrasp.regions(WAVY, mu=0.5, models="FFFFF", time_limit=None)),
    ("atlas", lambda: polygrasp.feasibility_map(GEAR, mu=0.5, atlas=True, resolution=56, feature_angle=1)),
    (
        "check_batch",
        lambda: polygrasp.check_batch(
            np.array(json.load(open(GEAR))["vertices"]),
            np.tile([[0, 8, 16]], (4_000_000, 1)),
            np.full((4_000_000, 3), 0.5),
            mu=0.5,
            critical_mu=True,
        ),
    ),
]


@pytest.mark.skipif(not os.path.isdir("/proc/self/task"), reason="counts threads through /proc")
@pytest.mark.parametrize("case", LONG, ids=[c[0] for c in LONG])
def test_ctrl_c_stops_the_work_and_raises_keyboard_interrupt(case):
    _, call = case
    # The thread pool exists before the count (it is made once, on first use, and kept).
    polygrasp.check_batch([[0, 0], [1, 0], [0, 1]], [[0, 1, 2]], [[0.5] * 3], mu=0.5)
    polygrasp.best(HEXAGON, mu=0.5)
    before = _threads()
    sent = []
    finished = threading.Event()

    def interrupt():
        # No signal once the call has returned: a stray SIGINT would stop pytest itself.
        if not finished.wait(0.5):
            sent.append(time.perf_counter())
            os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Thread(target=interrupt)
    timer.start()
    started = time.perf_counter()
    interrupted = False
    try:
        call()
    except KeyboardInterrupt:
        interrupted = True
    finally:
        finished.set()
        timer.join()
    raised = time.perf_counter()
    assert sent, f"the work ended in {raised - started:.2f} s, before the interrupt: make it longer"
    assert interrupted, "interrupted, the work ran to its end"
    # Not a speed claim: uninterrupted, the call would run ten seconds or more; honoured, it ends
    # at the work's next check (tens of milliseconds here). 10 s tells the two apart on any machine.
    assert raised - sent[0] < 10.0, raised - sent[0]
    assert _threads() == before, "a thread is left running"
    # The request to stop is withdrawn: the next call runs to its end.
    assert polygrasp.best(HEXAGON, mu=0.5)["complete"]


def test_check_batch_needs_mu_only_for_frictional_contacts():
    square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    four = polygrasp.check_batch(square, [[0, 1, 2, 3]], [[0.25, 0.75, 0.25, 0.75]], frictional=False)
    assert four["status"].tolist() == [1]
    with_mu = polygrasp.check_batch(square, [[0, 2]], [[0.5, 0.5]], mu=0.5)
    assert with_mu["status"].tolist() == [1]


@pytest.mark.parametrize("module,missing,extra", [("polygrasp.dask", "pandas", "dask"), ("polygrasp.plot", "matplotlib", "plot")])
def test_an_extra_not_installed_says_how_to_install_it(module, missing, extra):
    import subprocess
    import sys

    code = f"import sys; sys.modules[{missing!r}] = None; import {module}"
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert p.returncode == 1
    last = p.stderr.strip().splitlines()[-1]
    assert last == (
        f"ModuleNotFoundError: {module} needs the {extra} extra ({missing} is missing): "
        f'pip install "polygrasp[{extra}]", or from a checkout pip install "./python[{extra}]"'
    ), p.stderr
