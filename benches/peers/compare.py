#!/usr/bin/env python3
"""polygrasp beside what people use today, on the same NDJSON input as `polygrasp batch`.

Peers, each run in its own process (Klampt is known to abort on some inputs):
  qhull    scipy.spatial.ConvexHull of the primitive wrenches: closure iff the origin is strictly
           inside, epsilon = the distance to the nearest facet (the L1 epsilon polygrasp reports);
  linprog  the closure test as a linear programme with scipy.optimize.linprog (HiGHS): rank 3 and
           some lambda >= 1 with W lambda = 0;
  klampt   Klampt's force_closure_2d, each contact's cone given as half-planes (its one-argument
           form aborts in GLPK with Klampt 0.10.1).

Setup (the script's own instructions):
  pip install numpy scipy klampt
  cargo build --release --example throughput
  python3 benches/peers/compare.py --generate 5000 input.ndjson    # make an input
  python3 benches/peers/compare.py input.ndjson                    # run and compare

It prints grasps per second for compute alone (scenes parsed beforehand; the closure test and,
for qhull and polygrasp's check, epsilon) and for the whole pipeline (for polygrasp the wall time
of `polygrasp batch`, process start included: parse, compute, write; for a peer its own parse
and compute, without Python's start-up), the ratios to polygrasp's hull verdict, and whether the
verdicts agree (grasps polygrasp calls `boundary` are left out). A peer that crashes is restarted
after the grasp that killed it, and the crashes are counted.
"""
import json
import math
import os
import random
import subprocess
import sys
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def generate(n, path, seed=7):
    """n random grasps on the shipped objects, three contacts, random models and mu."""
    rng = random.Random(seed)
    objects = []
    folder = os.path.join(ROOT, "assets", "objects")
    for name in sorted(os.listdir(folder)):
        with open(os.path.join(folder, name)) as f:
            objects.append(json.load(f)["vertices"])
    with open(path, "w") as out:
        for i in range(n):
            v = objects[i % len(objects)]
            contacts = []
            for _ in range(3):
                c = {"edge": rng.randrange(len(v)), "s": round(rng.uniform(0.01, 0.99), 6)}
                if rng.random() < 0.6:
                    c["mu"] = round(rng.uniform(0.1, 1.0), 3)
                else:
                    c["model"] = "frictionless"
                contacts.append(c)
            out.write(json.dumps({"id": i, "vertices": v, "contacts": contacts}) + "\n")


def ccw(v):
    a = sum(v[i][0] * v[(i + 1) % len(v)][1] - v[(i + 1) % len(v)][0] * v[i][1] for i in range(len(v)))
    return v if a > 0 else v[::-1]


def centroid(v):
    a = cx = cy = 0.0
    for i in range(len(v)):
        x0, y0 = v[i]
        x1, y1 = v[(i + 1) % len(v)]
        w = x0 * y1 - x1 * y0
        a += w
        cx += (x0 + x1) * w
        cy += (y0 + y1) * w
    return cx / (3 * a), cy / (3 * a)


def contacts_of(scene):
    """(point, inward normal, tangent, mu or None) per contact, DESIGN §1 conventions."""
    v = ccw(scene["vertices"])
    out = []
    for c in scene["contacts"]:
        a, b = v[c["edge"]], v[(c["edge"] + 1) % len(v)]
        dx, dy = b[0] - a[0], b[1] - a[1]
        L = math.hypot(dx, dy)
        n = (-dy / L, dx / L)
        t = (n[1], -n[0])
        p = (a[0] + c["s"] * dx, a[1] + c["s"] * dy)
        mu = None if c.get("model") == "frictionless" else c.get("mu", scene.get("mu"))
        out.append((p, n, t, mu))
    return v, out


def wrenches(scene, np):
    v, cs = contacts_of(scene)
    cx, cy = centroid(v)
    rho = max(math.hypot(x - cx, y - cy) for x, y in v)
    rows = []
    for p, n, t, mu in cs:
        forces = [n] if mu is None else [(n[0] + mu * t[0], n[1] + mu * t[1]), (n[0] - mu * t[0], n[1] - mu * t[1])]
        for f in forces:
            rows.append((f[0], f[1], ((p[0] - cx) * f[1] - (p[1] - cy) * f[0]) / rho))
    return np.array(rows)


def peer(name, path, start):
    """Runs one peer on the input from grasp `start` on: one flushed JSON line per grasp with its
    verdict and compute time, so that a parent can restart after a crash; the parse time last."""
    import numpy as np

    t0 = time.perf_counter()
    with open(path) as f:
        scenes = [json.loads(line) for line in f if line.strip()]
    parse = time.perf_counter() - t0
    if name == "qhull":
        from scipy.spatial import ConvexHull
        from scipy.spatial import QhullError

        def test(s):
            w = wrenches(s, np)
            try:
                h = ConvexHull(w)
            except (QhullError, ValueError):
                return False, 0.0
            off = h.equations[:, 3]
            return bool(np.all(off < -1e-12)), float(max(0.0, -off.max()))
    elif name == "linprog":
        from scipy.optimize import linprog

        def test(s):
            w = wrenches(s, np)
            if len(w) < 4 or np.linalg.matrix_rank(w) < 3:
                return False, None
            r = linprog(np.zeros(len(w)), A_eq=w.T, b_eq=np.zeros(3), bounds=[(1, None)] * len(w), method="highs")
            return r.status == 0, None
    elif name == "klampt":
        from klampt import robotsim

        # The one-argument form, [x, y, normal angle, mu], aborts inside GLPK on every input with
        # Klampt 0.10.1 ("glp_add_rows: nrs = 0"); the two-argument form with each contact's cone
        # as half-planes a . f <= b works, but still aborts on some inputs.
        def test(s):
            _, cs = contacts_of(s)
            cones = []
            for p, n, t, mu in cs:
                if mu is None:
                    cones.append([t[0], t[1], 0.0, -t[0], -t[1], 0.0, -n[0], -n[1], 0.0])
                else:
                    cones.append([t[0] - mu * n[0], t[1] - mu * n[1], 0.0, -t[0] - mu * n[0], -t[1] - mu * n[1], 0.0])
            return bool(robotsim.force_closure_2d([list(p) for p, _, _, _ in cs], cones)), None
    else:
        raise SystemExit(f"unknown peer {name}")
    out = sys.stdout
    for i in range(start, len(scenes)):
        t1 = time.perf_counter()
        c, e = test(scenes[i])
        dt = time.perf_counter() - t1
        out.write(json.dumps({"i": i, "id": scenes[i].get("id"), "closure": c, "epsilon": e, "t": dt}) + "\n")
        out.flush()
    out.write(json.dumps({"parse_s": parse}) + "\n")


# A peer that crashes this often is stopped (each restart pays Python's start-up and a parse).
MAX_ABORTS = 50


def run_peer(name, path, n):
    """Runs a peer to the end, restarting after each crash past the grasp that caused it. Returns
    (verdicts or None per grasp, compute seconds, wall seconds, aborted grasps, parse seconds)."""
    verdicts = [None] * n
    compute = 0.0
    aborted = []
    parse = 0.0
    start = 0
    t0 = time.perf_counter()
    with open(path + f".{name}.out", "w") as out:
        while start < n:
            r = subprocess.run([sys.executable, __file__, "--peer", name, path, str(start)], capture_output=True, text=True)
            last = start - 1
            for line in r.stdout.splitlines():
                d = json.loads(line)
                if "i" in d:
                    verdicts[d["i"]] = d["closure"]
                    compute += d["t"]
                    last = d["i"]
                    out.write(line + "\n")
                else:
                    parse = d["parse_s"]
            if r.returncode == 0:
                break
            aborted.append(last + 1)
            start = last + 2
            if len(aborted) >= MAX_ABORTS:
                break
    return verdicts, compute, time.perf_counter() - t0, aborted, parse


def main(argv):
    if len(argv) == 5 and argv[1] == "--peer":
        return peer(argv[2], argv[3], int(argv[4]))
    if len(argv) == 4 and argv[1] == "--generate":
        return generate(int(argv[2]), argv[3])
    if len(argv) != 2:
        raise SystemExit(__doc__)
    path = os.path.abspath(argv[1])
    exe = os.path.join(ROOT, "target", "release", "polygrasp")
    throughput = os.path.join(ROOT, "target", "release", "examples", "throughput")
    # polygrasp: the whole pipeline through `batch`, then compute alone.
    t0 = time.perf_counter()
    with open(path) as f, open(path + ".polygrasp.out", "w") as out:
        subprocess.run([exe, "batch"], stdin=f, stdout=out, check=True)
    pipeline = time.perf_counter() - t0
    ours = json.loads(subprocess.run([throughput, path], capture_output=True, text=True, check=True).stdout)
    n = ours["grasps"]
    with open(path + ".polygrasp.out") as f:
        status = [json.loads(l).get("status") for l in f]
    rows = [("polygrasp (hull verdict)", ours["verdict_s"], pipeline, None),
            ("polygrasp (check: verdict, epsilon, class)", ours["check_s"], pipeline, None)]
    for name in ["qhull", "linprog", "klampt"]:
        verdicts, compute, wall, aborted, parse = run_peer(name, path, n)
        decided = [(s, v) for s, v in zip(status, verdicts) if s in ("closure", "no-closure") and v is not None]
        agree = sum((s == "closure") == v for s, v in decided)
        answered = sum(v is not None for v in verdicts)
        note = f"{agree} of {len(decided)} verdicts agree"
        if aborted:
            note += f"; crashed {len(aborted)} times (restarted after each)"
        if len(aborted) >= MAX_ABORTS:
            note += f", stopped: {answered} of {n} grasps answered"
        # The pipeline: the peer's own parse and compute (writing its lines is negligible beside
        # them); Python's start-up and the restarts after crashes are left out.
        # Rates over the grasps the peer answered.
        scale = n / max(answered, 1)
        rows.append((name, compute * scale, (parse + compute) * scale, note))
    print(f"{n} grasps, {ours['closures']} with closure (polygrasp); {os.cpu_count()} cores")
    print(f"{'':44} {'compute grasps/s':>18} {'pipeline grasps/s':>18} {'compute ratio':>14}")
    base = ours["verdict_s"]
    for name, compute, pipe, note in rows:
        if compute is None:
            print(f"{name:44} {note}")
            continue
        ratio = compute / base
        print(f"{name:44} {n / compute:18.0f} {n / pipe:18.0f} {ratio:13.0f}x  {note or ''}")


if __name__ == "__main__":
    main(sys.argv)
