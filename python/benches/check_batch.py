#!/usr/bin/env python3
"""check_batch from NumPy arrays beside the scipy ConvexHull loop of benches/peers, in one run.

    python python/benches/check_batch.py [--rows N] [--peer-rows M] [--object FILE]
        [--all-frictional] [--c-kernel] [--threads T]

Random three-contact grasps of one shipped object, drawn as benches/peers/compare.py draws them
(edge uniform, s uniform in [0.01, 0.99], 60% frictional with mu uniform in [0.1, 1]; with
--all-frictional every contact frictional and one mu per grasp, uniform in [0.1, 1], as a
gripper has). Prints verdicts per second of check_batch (epsilon=False, then with epsilon and
with critical_mu) and its CPU time per row, the grasps per second of the ConvexHull loop
(closure and epsilon per grasp, as compare.py's `qhull` peer), the ratio, and whether the
verdicts agree on the peer's grasps (boundary ones left out).

With --c-kernel (and --all-frictional), the plain C kernel of benches/kernel/verdict.c is built
with `cc -O3 -march=native` (and once more with -fno-tree-vectorize, scalar) into .cache/kernel/
and run on the same arrays in the same process: its CPU time per row beside check_batch's, and
whether the rows it decides agree.
"""
import argparse
import json
import os
import sys
import time

import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "benches", "peers"))

import compare  # noqa: E402  (the peers' own wrench construction)
import polygrasp  # noqa: E402


def grasps(vertices, rows, seed=7, all_frictional=False):
    rng = np.random.default_rng(seed)
    edges = rng.integers(0, len(vertices), size=(rows, 3))
    s = rng.uniform(0.01, 0.99, size=(rows, 3))
    if all_frictional:
        frictional = np.ones((rows, 3), dtype=bool)
        mu = np.repeat(rng.uniform(0.1, 1.0, size=(rows, 1)), 3, axis=1)
    else:
        frictional = rng.random((rows, 3)) < 0.6
        mu = rng.uniform(0.1, 1.0, size=(rows, 3))
    return edges, s, frictional, mu


def best_of(runs, f, clock=time.perf_counter):
    """The least time of `runs` calls of `f` on `clock` (wall time; `time.process_time` for the
    CPU time of every thread of the process)."""
    times = []
    for _ in range(runs):
        t = clock()
        f()
        times.append(clock() - t)
    return min(times)


def cpu_of(runs, f):
    """The least CPU time (every thread of the process) of `runs` calls."""
    return best_of(runs, f, time.process_time)


def c_kernel(v, edges, s, mu, runs):
    """Builds benches/kernel/verdict.c (vectorized, then scalar) and runs it on the arrays."""
    import ctypes
    import subprocess

    src = os.path.join(ROOT, "benches", "kernel", "verdict.c")
    out_dir = os.path.join(ROOT, ".cache", "kernel")
    os.makedirs(out_dir, exist_ok=True)
    area = 0.5 * np.sum(v[:, 0] * np.roll(v[:, 1], -1) - np.roll(v[:, 0], -1) * v[:, 1])
    cross = v[:, 0] * np.roll(v[:, 1], -1) - np.roll(v[:, 0], -1) * v[:, 1]
    cx = np.sum((v[:, 0] + np.roll(v[:, 0], -1)) * cross) / (6 * area)
    cy = np.sum((v[:, 1] + np.roll(v[:, 1], -1)) * cross) / (6 * area)
    rho = float(np.max(np.hypot(v[:, 0] - cx, v[:, 1] - cy)))
    verts = np.ascontiguousarray(v, dtype=np.float64)
    e = np.ascontiguousarray(edges, dtype=np.int64)
    ss = np.ascontiguousarray(s, dtype=np.float64)
    mm = np.ascontiguousarray(mu, dtype=np.float64)
    results = {}
    for name, flags in [("vectorized", []), ("scalar", ["-fno-tree-vectorize", "-fno-tree-slp-vectorize"])]:
        lib = os.path.join(out_dir, f"verdict-{name}.so")
        subprocess.run(["cc", "-O3", "-march=native", *flags, "-shared", "-fPIC", src, "-o", lib, "-lm"], check=True)
        k = ctypes.CDLL(lib)
        ptr = lambda a, t: a.ctypes.data_as(ctypes.POINTER(t))  # noqa: E731
        out = np.zeros(len(e), dtype=np.int8)
        call = lambda: k.verdicts(  # noqa: E731
            ptr(verts, ctypes.c_double), ctypes.c_int64(len(verts)), ptr(e, ctypes.c_int64),
            ptr(ss, ctypes.c_double), ptr(mm, ctypes.c_double), ctypes.c_int64(len(e)),
            ctypes.c_double(cx), ctypes.c_double(cy), ctypes.c_double(rho), ptr(out, ctypes.c_int8))
        call()  # the table, once
        results[name] = (cpu_of(runs, call) / len(e), out.copy())
    return results


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rows", type=int, default=2_000_000)
    ap.add_argument("--peer-rows", type=int, default=2_000)
    ap.add_argument("--object", default=os.path.join(ROOT, "assets", "objects", "hexagon.json"))
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--all-frictional", action="store_true")
    ap.add_argument("--c-kernel", action="store_true")
    ap.add_argument("--threads", type=int, default=None)
    a = ap.parse_args()
    with open(a.object) as f:
        vertices = compare.ccw(json.load(f)["vertices"])
    edges, s, frictional, mu = grasps(vertices, a.rows, all_frictional=a.all_frictional)
    v = np.array(vertices, dtype=float)
    polygrasp.check_batch(v, edges[:1000], s[:1000], frictional[:1000], mu[:1000])  # warm up
    verdicts_only = lambda: polygrasp.check_batch(  # noqa: E731
        v, edges, s, frictional, mu, epsilon=False, threads=a.threads)
    t = best_of(a.runs, verdicts_only)
    rate = a.rows / t
    cpu = cpu_of(a.runs, verdicts_only) / a.rows
    print(f"check_batch, verdicts only: {a.rows:,} grasps in {t * 1e3:.1f} ms: {rate / 1e6:.1f} million/s, "
          f"{cpu * 1e9:.1f} ns CPU a row")
    if a.c_kernel:
        if not a.all_frictional:
            sys.exit("--c-kernel needs --all-frictional (the kernel takes three frictional contacts)")
        ours = polygrasp.check_batch(v, edges, s, frictional, mu, epsilon=False)["status"]
        for name, (per_row, out) in c_kernel(v, edges, s, mu, a.runs).items():
            decided = out != -2
            agree = int(np.sum(out[decided] == ours[decided]))
            print(f"C kernel ({name}): {per_row * 1e9:.1f} ns CPU a row; check_batch / C = {cpu / per_row:.2f}; "
                  f"decides {int(decided.sum()):,} rows, agrees on {agree:,}")
    te = best_of(max(1, a.runs // 2), lambda: polygrasp.check_batch(v, edges, s, frictional, mu))
    print(f"check_batch, with epsilon:  {a.rows / te / 1e6:.1f} million/s")
    m = min(a.rows, 200_000)
    tc = best_of(1, lambda: polygrasp.check_batch(v, edges[:m], s[:m], frictional[:m], mu[:m], epsilon=False, critical_mu=True))
    print(f"check_batch, critical_mu:   {m / tc / 1e6:.2f} million/s")

    from scipy.spatial import ConvexHull, QhullError

    p = a.peer_rows
    scenes = []
    for i in range(p):
        contacts = []
        for j in range(3):
            c = {"edge": int(edges[i, j]), "s": float(s[i, j])}
            if frictional[i, j]:
                c["mu"] = float(mu[i, j])
            else:
                c["model"] = "frictionless"
            contacts.append(c)
        scenes.append({"vertices": vertices, "contacts": contacts})
    verdicts = []
    t0 = time.perf_counter()
    for sc in scenes:
        w = compare.wrenches(sc, np)
        try:
            h = ConvexHull(w)
            verdicts.append(bool(np.all(h.equations[:, 3] < -1e-12)))
        except (QhullError, ValueError):
            verdicts.append(False)
    tp = time.perf_counter() - t0
    peer_rate = p / tp
    print(f"scipy ConvexHull loop:      {p:,} grasps in {tp:.2f} s: {peer_rate:,.0f}/s")
    print(f"ratio: check_batch is {rate / peer_rate:,.0f} times the ConvexHull loop")
    ours = polygrasp.check_batch(v, edges[:p], s[:p], frictional[:p], mu[:p], epsilon=False)["status"]
    firm = ours != -1
    agree = int(np.sum((ours[firm] == 1) == np.array(verdicts)[firm]))
    print(f"verdicts agree on {agree} of {int(firm.sum())} grasps ({int((~firm).sum())} boundary left out)")


if __name__ == "__main__":
    main()
