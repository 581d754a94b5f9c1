#!/usr/bin/env python3
"""check_batch from NumPy arrays beside the scipy ConvexHull loop of benches/peers, in one run.

    python python/benches/check_batch.py [--rows N] [--peer-rows M] [--object FILE]

Random three-contact grasps of one shipped object, drawn as benches/peers/compare.py draws them
(edge uniform, s uniform in [0.01, 0.99], 60% frictional with mu uniform in [0.1, 1]). Prints
verdicts per second of check_batch (epsilon=False, then with epsilon and with critical_mu), the
grasps per second of the ConvexHull loop (closure and epsilon per grasp, as compare.py's `qhull`
peer), the ratio, and whether the verdicts agree on the peer's grasps (boundary ones left out).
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


def grasps(vertices, rows, seed=7):
    rng = np.random.default_rng(seed)
    edges = rng.integers(0, len(vertices), size=(rows, 3))
    s = rng.uniform(0.01, 0.99, size=(rows, 3))
    frictional = rng.random((rows, 3)) < 0.6
    mu = rng.uniform(0.1, 1.0, size=(rows, 3))
    return edges, s, frictional, mu


def best_of(runs, f):
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rows", type=int, default=2_000_000)
    ap.add_argument("--peer-rows", type=int, default=2_000)
    ap.add_argument("--object", default=os.path.join(ROOT, "assets", "objects", "hexagon.json"))
    ap.add_argument("--runs", type=int, default=5)
    a = ap.parse_args()
    with open(a.object) as f:
        vertices = compare.ccw(json.load(f)["vertices"])
    edges, s, frictional, mu = grasps(vertices, a.rows)
    v = np.array(vertices, dtype=float)
    polygrasp.check_batch(v, edges[:1000], s[:1000], frictional[:1000], mu[:1000])  # warm up
    t = best_of(a.runs, lambda: polygrasp.check_batch(v, edges, s, frictional, mu, epsilon=False))
    rate = a.rows / t
    print(f"check_batch, verdicts only: {a.rows:,} grasps in {t * 1e3:.1f} ms: {rate / 1e6:.1f} million/s")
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
