"""The README's gallery: the command line's figures drawn with polygrasp.plot, one PNG each, into
assets/gallery/ (or OUT). Usage: python scripts/gallery.py [OUT]"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import polygrasp  # noqa: E402
import polygrasp.plot as pgp  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
OUT = globals().get("OUT") or (sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "assets", "gallery"))
os.makedirs(OUT, exist_ok=True)


def asset(path):
    return os.path.join(ROOT, "assets", path)


def save(fig, name):
    fig.savefig(os.path.join(OUT, name), dpi=110, bbox_inches="tight")
    plt.close(fig)


# draw, with finger 3's slide intervals.
hexagon = polygrasp.check(asset("grasps/hexagon-three.json"))
fig, ax = plt.subplots(figsize=(5, 5))
pgp.grasp(ax, asset("grasps/hexagon-three.json"), hexagon)
pgp.slide(ax, asset("grasps/hexagon-three.json"), polygrasp.slide(asset("grasps/hexagon-three.json"), 3))
save(fig, "grasp.png")

# map: fingers 2 and 3 of the paper's wedge.
fig, ax = plt.subplots(figsize=(6, 5))
pgp.feasibility_map(ax, polygrasp.feasibility_map(asset("grasps/wedge-20-fnn.json"), resolution=200))
save(fig, "map.png")

# map --atlas: the hexagon's triples with closure.
atlas = polygrasp.feasibility_map(asset("objects/hexagon.json"), atlas=True, mu=0.4, resolution=32)
save_fig = plt.figure(figsize=(12, 5))
pgp.atlas(save_fig, atlas)
save(save_fig, "atlas.png")

# regions on the hexagon, edges 0, 2, 4.
regions = polygrasp.regions(asset("grasps/hexagon-three.json"), edges=[0, 2, 4])
fig, ax = plt.subplots(figsize=(5, 5))
pgp.regions(ax, asset("grasps/hexagon-three.json"), regions)
save(fig, "regions.png")

# sample and best on the L-shape.
fig, (a, b) = plt.subplots(1, 2, figsize=(11, 5))
pgp.samples(a, asset("objects/l-shape.json"), polygrasp.sample(asset("objects/l-shape.json"), 800, mu=0.3, seed=1))
pgp.best(b, asset("objects/l-shape.json"), polygrasp.best(asset("objects/l-shape.json"), mu=0.3))
save(fig, "samples.png")

# plan: the hexagon's regrasp storyboard.
plan = polygrasp.plan(asset("grasps/hexagon-antipodal.json"), "0:0.5,4:0.5,3:0.3")
fig = plt.figure(figsize=(12, 4))
pgp.plan(fig, asset("grasps/hexagon-antipodal.json"), plan)
save(fig, "plan.png")
