"""check_batch: the verdicts, epsilons and critical frictions of `check`, bit for bit, from arrays;
NumPy broadcasting; clear errors on bad arrays; the GIL released."""
import json
import threading
import time

import numpy as np
import pytest

import polygrasp
from conftest import DATA, load

L_SHAPE = [[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]]


def random_grasps(n, k, edges, seed):
    rng = np.random.default_rng(seed)
    return (
        rng.integers(0, edges, size=(n, k)),
        rng.uniform(0.001, 0.999, size=(n, k)),
        rng.random((n, k)) < 0.7,
        rng.uniform(0.05, 1.5, size=(n, k)),
    )


def scene_of(vertices, e, s, f, m, center=None):
    contacts = []
    for j in range(len(e)):
        c = {"edge": int(e[j]), "s": float(s[j])}
        if f[j]:
            c["mu"] = float(m[j])
        else:
            c["model"] = "frictionless"
        contacts.append(c)
    scene = {"vertices": vertices, "contacts": contacts}
    if center is not None:
        scene["center"] = center
    return scene


@pytest.mark.parametrize("k", [2, 3, 4])
def test_check_batch_equals_check_grasp_by_grasp(k):
    e, s, f, m = random_grasps(300, k, 6, k)
    got = polygrasp.check_batch(L_SHAPE, e, s, f, m, critical_mu=(k == 3))
    assert got["status"].dtype == np.int8 and got["epsilon"].dtype == np.float64
    codes = {"closure": 1, "no-closure": 0, "boundary": -1}
    for i in range(len(e)):
        want = polygrasp.check(scene_of(L_SHAPE, e[i], s[i], f[i], m[i]), critical_mu=(k == 3))
        assert got["status"][i] == codes[want["status"]], i
        assert got["epsilon"][i] == want["epsilon"], i
        if k == 3:
            crit = want["critical_mu"]
            assert got["critical_mu"][i] == (np.inf if crit is None else crit), i
    # Teeth: both verdicts occur.
    assert (got["status"] == 1).sum() >= 10 and (got["status"] == 0).sum() >= 10


def test_check_batch_equals_the_reference_cases():
    d = load(f"{DATA}/pentagon.json")
    three = [g for g in d["grasps"] if len(g["contacts"]) == 3]
    e = np.array([[c["edge"] for c in g["contacts"]] for g in three])
    s = np.array([[c["s"] for c in g["contacts"]] for g in three])
    f = np.array([[c["model"] == "frictional" for c in g["contacts"]] for g in three])
    m = np.array([[c.get("mu") or 0.0 for c in g["contacts"]] for g in three])
    got = polygrasp.check_batch(d["polygon"], e, s, f, m, center=d["center"])
    for i, g in enumerate(three):
        if g["boundary"]:
            continue
        assert (got["status"][i] == 1) == g["closure"], i
        assert abs(got["epsilon"][i] - g["epsilon"]) < 1e-9, i


def test_center_and_many_rows_and_threads():
    e, s, f, m = random_grasps(20_000, 3, 6, 11)
    center = [0.7, 0.8]
    got = polygrasp.check_batch(L_SHAPE, e, s, f, m, center=center)
    for i in range(0, 20_000, 997):
        want = polygrasp.check(scene_of(L_SHAPE, e[i], s[i], f[i], m[i], center))
        assert got["epsilon"][i] == want["epsilon"]
    one = polygrasp.check_batch(L_SHAPE, e, s, f, m, center=center, threads=1)
    assert all(np.array_equal(got[k], one[k]) for k in got)
    # The batch of scenes agrees.
    scenes = [scene_of(L_SHAPE, e[i], s[i], f[i], m[i], center) for i in range(200)]
    many = polygrasp.check_many(scenes)
    assert [r["epsilon"] for r in many] == list(got["epsilon"][:200])


def test_broadcasting_reads_as_the_expanded_arrays():
    e, s, _, _ = random_grasps(500, 3, 6, 5)
    n = len(e)
    expanded = lambda a: np.broadcast_to(np.asarray(a), (n, 3))
    for f, m in [
        (True, 0.4),
        ([True, False, True], [0.3, 9.0, 0.8]),
        (np.array([[True]]), np.linspace(0.1, 1.0, n)[:, None]),
        (np.random.default_rng(1).random((n, 1)) < 0.5, 0.6),
    ]:
        got = polygrasp.check_batch(L_SHAPE, e, s, f, m)
        want = polygrasp.check_batch(L_SHAPE, e, s, expanded(f).copy(), expanded(m).astype(float).copy())
        assert all(np.array_equal(got[k], want[k]) for k in want)


def test_non_contiguous_and_other_dtypes_give_the_same_answers():
    e, s, f, m = random_grasps(400, 6, 6, 8)
    got = polygrasp.check_batch(L_SHAPE, e[:, ::2], s[:, ::2], f[:, ::2], m[:, ::2])
    want = polygrasp.check_batch(
        L_SHAPE, e[:, ::2].copy(), s[:, ::2].copy(), f[:, ::2].copy(), m[:, ::2].copy()
    )
    assert all(np.array_equal(got[k], want[k]) for k in want)
    same = polygrasp.check_batch(
        np.array(L_SHAPE, dtype=np.int32), e[:, ::2].astype(np.uint8), s[:, ::2].astype(np.float64),
        f[:, ::2], m[:, ::2].astype(np.float32).astype(np.float64),
    )
    assert np.array_equal(same["status"], want["status"])
    fortran = polygrasp.check_batch(L_SHAPE, np.asfortranarray(e[:, :3]), np.asfortranarray(s[:, :3]), True, 0.5)
    plain = polygrasp.check_batch(L_SHAPE, e[:, :3].copy(), s[:, :3].copy(), True, 0.5)
    assert np.array_equal(fortran["epsilon"], plain["epsilon"])


def err(**kwargs):
    args = dict(vertices=L_SHAPE, edges=[[0, 2, 4]], s=[[0.5, 0.5, 0.5]], frictional=True, mu=0.5)
    args.update(kwargs)
    with pytest.raises(polygrasp.InputError) as e:
        polygrasp.check_batch(**args)
    assert isinstance(e.value, ValueError)
    return str(e.value)


def test_bad_arrays_raise_clear_errors():
    assert err(s=[[0.5, 1.0, 0.5]]).startswith("s[0, 1]: ")
    assert err(s=[[0.5, 0.5, np.nan]]).startswith("s[0, 2]: ")
    assert err(edges=[[0, 2, 9]]) == "edges[0, 2]: edge 9 is out of range: the polygon has 6 edges (0 to 5)"
    assert err(edges=[[0, -1, 2]]).startswith("edges[0, 1]: edge -1 is out of range")
    assert err(mu=-0.5).startswith("mu[0, 0]: must be a finite number")
    assert err(mu=[[0.5, np.nan, 0.5]]).startswith("mu[0, 1]: ")
    assert err(edges=[[0.0, 2.0, 4.0]]) == "edges: expected an array of integers, got dtype float64"
    assert err(edges=[0, 2, 4]) == "edges: expected an array of shape (N, k), got shape (3,)"
    assert err(edges=np.zeros((0, 3), dtype=int), s=np.zeros((0, 3))).startswith("edges: expected at least one grasp")
    assert err(s=[[0.5, 0.5]]) == "s: expected the shape of edges (1, 3), got shape (1, 2)"
    assert err(s=[["a", "b", "c"]]) == "s: expected numbers, got dtype <U1"
    assert err(frictional=[1, 0, 1]) == "frictional: expected booleans, got dtype int64"
    assert err(mu=[0.5, 0.5]) == "mu: shape (2,) does not broadcast to (1, 3)"
    assert err(vertices=[[0, 0], [1, 0]]).startswith("vertices: expected an array of shape (V, 2)")
    assert err(vertices=[[0, 0], [1, 0], [np.nan, 1]]).startswith("vertices[2][0]: number is not finite")
    assert err(vertices=[[0, 0], [1, 1], [1, 0], [0, 1]]).startswith("vertices: ")
    assert err(center=[0.5]) == "center: expected [x, y], got shape (1,)"
    assert err(threads=0) == "threads: must be from 1 to 256, got 0"
    with pytest.raises(ValueError):
        # Ragged lists are refused by NumPy itself, as a ValueError.
        polygrasp.check_batch(L_SHAPE, [[0, 2, 4], [0, 1]], [[0.5] * 3, [0.5] * 2])
    # The first bad row is named, whatever the chunking.
    e, s, f, m = random_grasps(30_000, 3, 6, 2)
    s[25_001, 1] = 0.0
    s[29_000, 0] = 2.0
    assert err(edges=e, s=s, frictional=f, mu=m).startswith("s[25001, 1]: ")


def test_the_gil_is_released():
    """Another Python thread runs while check_batch works: it keeps counting through the call.
    With the GIL held for the call it would not count at all between the call's start and end."""
    e, s, f, m = random_grasps(2_000_000, 3, 6, 3)
    count = [0]
    done = threading.Event()

    def counter():
        while not done.is_set():
            count[0] += 1

    thread = threading.Thread(target=counter)
    thread.start()
    time.sleep(0.05)
    t0, n0 = time.perf_counter(), count[0]
    time.sleep(0.05)
    rate = (count[0] - n0) / (time.perf_counter() - t0)  # counts per second, sharing the GIL
    t1, n1 = time.perf_counter(), count[0]
    # One worker thread: the counting thread has the other core to itself when the GIL is free.
    polygrasp.check_batch(L_SHAPE, e, s, f, m, epsilon=True, threads=1)
    during, counted = time.perf_counter() - t1, count[0] - n1
    done.set()
    thread.join()
    assert during > 0.05, during
    # Counted at least a quarter of the pace it keeps beside a sleeping thread.
    assert counted > 0.25 * rate * during, (counted, rate, during)


def test_a_reversed_vertex_list_keeps_its_own_numbering():
    """The L-shape listed clockwise: edge j of the original is edge n-2-j (mod n) of the reversed
    list, at 1 - s. The same physical grasps give the same verdicts, epsilons and points, through
    check and check_batch alike."""
    n = len(L_SHAPE)
    reversed_shape = L_SHAPE[::-1]
    e, s, f, m = random_grasps(200, 3, 6, 3)
    e2, s2 = (2 * n - 2 - e) % n, 1.0 - s
    a = polygrasp.check_batch(L_SHAPE, e, s, f, m, critical_mu=True)
    b = polygrasp.check_batch(reversed_shape, e2, s2, f, m, critical_mu=True)
    assert (a["status"] == b["status"]).all()
    assert np.allclose(a["epsilon"], b["epsilon"], rtol=1e-9, atol=1e-12)
    assert np.allclose(a["critical_mu"], b["critical_mu"], rtol=1e-9, atol=1e-12, equal_nan=True)
    assert (a["status"] == 1).sum() > 20
    for i in range(20):
        one = polygrasp.check(scene_of(L_SHAPE, e[i], s[i], f[i], m[i]))
        two = polygrasp.check(scene_of(reversed_shape, e2[i], s2[i], f[i], m[i]))
        for c1, c2 in zip(one["contacts"], two["contacts"]):
            assert c2["edge"] == (2 * n - 2 - c1["edge"]) % n
            assert np.allclose(c1["point"], c2["point"], atol=1e-12)
            assert np.allclose(c1["normal"], c2["normal"], atol=1e-12)
