#!/usr/bin/env python3
"""Every verb on real outlines that nobody here drew.

Obtains public data sets of outlines through npm at run time (cached in .cache/real/):
  - world-atlas 2.0.2 (ISC; Natural Earth's countries, public domain), countries-50m and the
    largest outlines of countries-10m;
  - us-atlas 3.0.1 (ISC; the US Census Bureau's cartographic boundaries, public domain),
    counties-10m;
plus the parts shipped in assets/parts/. Each country or county is the exterior ring of its
largest polygon, in degrees of longitude and latitude taken as plane coordinates (every answer is
scale-free). A stated subset is run: shapes spread evenly over each data set's sizes.

For each shape, with three frictional fingers at mu 0.5 and the release binary: sample (1,000
placements), check (the first one), best (gap 1e-3, --time-limit), regions --top 3
(--time-limit), map --atlas, and plan between the first two placements. For each data set it
prints the number of shapes, their edges (median, max), and per verb the share answered
completely, the median and 95th-percentile wall time, and best's median certified gap.

    python3 benches/real/run.py [--per-set N] [--time-limit S] [--binary PATH] [--json OUT]
"""

import argparse
import json
import os
import pathlib
import statistics
import subprocess
import sys
import tarfile
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]
CACHE = ROOT / ".cache" / "real"
PACKAGES = {"world-atlas": "2.0.2", "us-atlas": "3.0.1"}


def fetch(package):
    """The package's tarball, from npm's registry, cached."""
    CACHE.mkdir(parents=True, exist_ok=True)
    version = PACKAGES[package]
    tgz = CACHE / f"{package}-{version}.tgz"
    if not tgz.exists():
        subprocess.run(
            ["npm", "pack", f"{package}@{version}", "--pack-destination", str(CACHE)],
            check=True,
            stdout=subprocess.DEVNULL,
        )
    return tgz


def topology(package, name):
    with tarfile.open(fetch(package)) as t:
        return json.load(t.extractfile(f"package/{name}"))


def rings(topo, obj):
    """(name, exterior ring of the largest polygon) for each geometry of a TopoJSON object."""
    scale, translate = topo["transform"]["scale"], topo["transform"]["translate"]
    arcs = []
    for arc in topo["arcs"]:
        x = y = 0
        points = []
        for dx, dy in arc:
            x += dx
            y += dy
            points.append((x * scale[0] + translate[0], y * scale[1] + translate[1]))
        arcs.append(points)

    def ring(indices):
        out = []
        for i in indices:
            points = arcs[i] if i >= 0 else arcs[~i][::-1]
            out.extend(points if not out else points[1:])
        return out

    def area(r):
        return 0.5 * sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(r, r[1:] + r[:1]))

    for g in topo["objects"][obj]["geometries"]:
        if g.get("type") == "Polygon":
            polygons = [g["arcs"]]
        elif g.get("type") == "MultiPolygon":
            polygons = g["arcs"]
        else:
            continue
        exteriors = [ring(p[0]) for p in polygons]
        best = max(exteriors, key=lambda r: abs(area(r)))
        if best and best[0] == best[-1]:
            best = best[:-1]
        # Consecutive repeats dropped (a quantized outline has some).
        clean = [p for i, p in enumerate(best) if p != best[i - 1]] if best else []
        name = g.get("properties", {}).get("name", str(g.get("id", "?")))
        if len(clean) >= 3:
            yield name, clean


def spread(shapes, n, lo=0, hi=None, valid=lambda s: True):
    """n shapes spread over the sizes (edges) of those from lo to hi edges: for each of n sizes
    spaced evenly in log from the smallest to the largest, the nearest valid shape not yet
    taken (and the count of invalid ones met on the way)."""
    import math

    pool = sorted(
        (s for s in shapes if len(s[1]) >= lo and (hi is None or len(s[1]) <= hi)),
        key=lambda s: (len(s[1]), s[0]),
    )
    if not pool:
        return [], 0
    small, large = math.log(len(pool[0][1])), math.log(len(pool[-1][1]))
    taken, refused, invalid = [], set(), 0
    for i in range(n):
        target = small + (large - small) * i / max(1, n - 1)
        for s in sorted(
            (s for s in pool if s[0] not in refused and s not in taken),
            key=lambda s: (abs(math.log(len(s[1])) - target), s[0]),
        ):
            if valid(s):
                taken.append(s)
                break
            refused.add(s[0])
            invalid += 1
    return sorted(taken, key=lambda s: len(s[1])), invalid


def run(binary, args, timeout):
    """(exit code, wall seconds, CPU seconds, JSON or None)."""
    before = os.times()
    start = time.perf_counter()
    try:
        p = subprocess.run([binary] + args, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return -1, timeout, None, None
    wall = time.perf_counter() - start
    after = os.times()
    cpu = (after.children_user - before.children_user) + (after.children_system - before.children_system)
    try:
        doc = json.loads(p.stdout) if p.stdout.strip().startswith("{") else None
    except json.JSONDecodeError:
        doc = None
    return p.returncode, wall, cpu, doc


def shape_runs(binary, name, vertices, limit, workdir):
    """Every verb on one shape: {verb: (complete, wall, extra)}."""
    scene = workdir / "scene.json"
    scene.write_text(json.dumps({"name": name, "vertices": vertices, "mu": 0.5}))
    s = str(scene)
    out = {}
    code, wall, _, doc = run(binary, ["sample", s, "-n", "1000", "--seed", "1", "--json"], 120)
    if code == 2:
        return None  # not a simple polygon as given: counted apart
    out["sample"] = (code == 0 and doc is not None and doc.get("complete", False), wall, None)
    placements = (doc or {}).get("samples", [])
    if placements:
        c = placements[0]["contacts"]
        flags = []
        for x in c:
            flags += ["--contact", f"{x['edge']}:{x['s']!r}"]
        code, wall, _, _ = run(binary, ["check", s, "--json"] + flags, 60)
        out["check"] = (code in (0, 1), wall, None)
    code, wall, _, doc = run(binary, ["best", s, "--json", "--time-limit", str(limit)], limit + 60)
    out["best"] = (bool(doc and doc.get("complete")), wall, doc.get("gap") if doc else None)
    code, wall, _, doc = run(
        binary, ["regions", s, "--top", "3", "--json", "--time-limit", str(limit)], limit + 60
    )
    out["regions"] = (bool(doc and doc.get("complete")), wall, None)
    code, wall, _, doc = run(binary, ["map", s, "--atlas", "--json"], 10 * limit)
    out["map --atlas"] = (code in (0, 1), wall, None)
    if len(placements) >= 2:
        start, goal = placements[0]["contacts"], placements[1]["contacts"]
        flags = ["--contacts-only"]
        for x in start:
            flags += ["--contact", f"{x['edge']}:{x['s']!r}"]
        to = ",".join(f"{x['edge']}:{x['s']!r}" for x in goal)
        code, wall, _, doc = run(binary, ["plan", s, "--json", "--to", to] + flags, 10 * limit)
        out["plan"] = (code in (0, 1), wall, None)
    return out


def percentile(values, q):
    v = sorted(values)
    if not v:
        return float("nan")
    k = (len(v) - 1) * q
    lo, hi = int(k), min(int(k) + 1, len(v) - 1)
    return v[lo] + (v[hi] - v[lo]) * (k - lo)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--per-set", type=int, default=6, help="shapes from each data set (default 6)")
    ap.add_argument("--only", help="run only the data sets whose name holds this")
    ap.add_argument("--time-limit", type=float, default=20.0, help="best's and regions' --time-limit")
    ap.add_argument("--binary", default=str(ROOT / "target" / "release" / "polygrasp"))
    ap.add_argument("--json", help="write every run's figures to this file")
    a = ap.parse_args()
    countries = list(rings(topology("world-atlas", "countries-50m.json"), "countries"))
    large = list(rings(topology("world-atlas", "countries-10m.json"), "countries"))
    counties = list(rings(topology("us-atlas", "counties-10m.json"), "counties"))
    parts = []
    for f in sorted((ROOT / "assets" / "parts").glob("*.json")):
        doc = json.loads(f.read_text())
        if "-drawn" not in f.name:
            parts.append((f.stem, doc["vertices"]))
    tmpdir = tempfile.mkdtemp()

    def valid(shape):
        """Whether the outline is a simple polygon as given (the exact check of every verb)."""
        f = pathlib.Path(tmpdir) / "valid.json"
        f.write_text(json.dumps({"vertices": shape[1]}))
        check = [a.binary, "check", str(f), "--mu", "0.5", "--contact", "0:0.5"]
        return subprocess.run(check, capture_output=True).returncode != 2

    sets = {
        "world-atlas countries-50m": spread(countries, a.per_set, lo=50, valid=valid),
        "world-atlas countries-10m (1,000 to 12,000 edges)": spread(large, a.per_set, lo=1000, hi=12000, valid=valid),
        "us-atlas counties-10m": spread(counties, a.per_set, lo=50, valid=valid),
        "assets/parts": (parts, 0),
    }
    verbs = ["check", "sample", "best", "regions", "map --atlas", "plan"]
    record = {}
    print(f"| data set | shapes | edges (median, max) | " + " | ".join(verbs) + " |")
    print("| --- | --- | --- | " + " | ".join("---" for _ in verbs) + " |")
    with tempfile.TemporaryDirectory() as tmp:
        for name, (shapes, invalid) in sets.items():
            if a.only and a.only not in name:
                continue
            results = []
            for shape_name, vertices in shapes:
                r = shape_runs(a.binary, shape_name, vertices, a.time_limit, pathlib.Path(tmp))
                if r is None:
                    invalid += 1
                    continue
                results.append((shape_name, len(vertices), r))
                print(f"  {name}: {shape_name} ({len(vertices)} edges): "
                      + ", ".join(f"{v} {'ok' if r[v][0] else 'partial'} {r[v][1]:.2f} s" for v in verbs if v in r),
                      file=sys.stderr)
            edges = [n for _, n, _ in results]
            cells = []
            for v in verbs:
                runs = [r[v] for _, _, r in results if v in r]
                if not runs:
                    cells.append("")
                    continue
                done = sum(1 for x in runs if x[0]) / len(runs)
                times = [x[1] for x in runs]
                cell = f"{100 * done:.0f}% complete; {statistics.median(times):.2f} s, p95 {percentile(times, 0.95):.2f} s"
                gaps = [x[2] for x in runs if x[2] is not None]
                if v == "best" and gaps:
                    cell += f"; gap {statistics.median(gaps):.1e}"
                cells.append(cell)
            shapes_cell = f"{len(results)}" + (f" ({invalid} passed over: not simple)" if invalid else "")
            edges_cell = f"{statistics.median(edges):.0f}, {max(edges)}" if edges else ""
            print(f"| {name} | {shapes_cell} | {edges_cell} | " + " | ".join(cells) + " |")
            record[name] = {"invalid": invalid, "shapes": [
                {"name": s, "edges": n, "runs": {v: list(x) for v, x in r.items()}} for s, n, r in results
            ]}
    if a.json:
        pathlib.Path(a.json).write_text(json.dumps(record, indent=1))


if __name__ == "__main__":
    main()
