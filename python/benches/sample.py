#!/usr/bin/env python3
"""polygrasp.sample beside the rejection loop a user would write over check_batch, in one run.

    python python/benches/sample.py [--n N] [--object FILE] [--mu MU] [--runs R]

Both draw three frictional fingers uniformly by arc length, conditioned on closure, with the L1
epsilon of each placement: `sample(..., arrays=True)` (exact, in the regime its pilot chooses;
also timed once returning its list of dicts) and a NumPy loop
(every finger uniform by arc length, batches through check_batch with epsilon, the closures
kept). Prints each one's placements per second and their ratio.
"""
import argparse
import json
import os
import sys

import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.dirname(__file__))

import polygrasp  # noqa: E402
from check_batch import best_of  # noqa: E402  (the least of several runs)


def rejection(vertices, mu, n, seed=1, batch=65536):
    v = np.asarray(vertices, dtype=float)
    lengths = np.hypot(*(np.roll(v, -1, axis=0) - v).T)
    running = np.cumsum(lengths)
    rng = np.random.default_rng(seed)
    edges_out, s_out, eps_out = [], [], []
    found = 0
    while found < n:
        at = rng.uniform(0.0, running[-1], size=(batch, 3))
        e = np.minimum(np.searchsorted(running, at, side="right"), len(v) - 1)
        start = np.where(e > 0, running[e - 1], 0.0)
        s = np.clip((at - start) / lengths[e], 1e-12, 1 - 1e-12)
        out = polygrasp.check_batch(v, e, s, True, mu)
        keep = out["status"] == 1
        edges_out.append(e[keep])
        s_out.append(s[keep])
        eps_out.append(out["epsilon"][keep])
        found += int(keep.sum())
    return np.concatenate(edges_out)[:n], np.concatenate(s_out)[:n], np.concatenate(eps_out)[:n]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=100_000)
    ap.add_argument("--object", default=os.path.join(ROOT, "assets", "objects", "hexagon.json"))
    ap.add_argument("--mu", type=float, default=0.5)
    ap.add_argument("--runs", type=int, default=3)
    a = ap.parse_args()
    with open(a.object) as f:
        scene = json.load(f)
    vertices = scene["vertices"]
    ts = best_of(a.runs, lambda: polygrasp.sample(scene, a.n, mu=a.mu, seed=1, arrays=True))
    tl = best_of(1, lambda: polygrasp.sample(scene, a.n, mu=a.mu, seed=1))
    tr = best_of(a.runs, lambda: rejection(vertices, a.mu, a.n))
    result = polygrasp.sample(scene, a.n, mu=a.mu, seed=1)
    print(f"{os.path.basename(a.object)}, FFF, mu {a.mu}, {a.n:,} placements "
          f"(acceptance {result['acceptance']:.3f}, regime {result.get('regime')})")
    print(f"polygrasp.sample, arrays:   {ts * 1e3:8.1f} ms, {a.n / ts:,.0f} placements/s")
    print(f"polygrasp.sample, dicts:    {tl * 1e3:8.1f} ms, {a.n / tl:,.0f} placements/s")
    print(f"rejection over check_batch: {tr * 1e3:8.1f} ms, {a.n / tr:,.0f} placements/s")
    print(f"sample / rejection speed: {tr / ts:.2f}")


if __name__ == "__main__":
    sys.exit(main())
