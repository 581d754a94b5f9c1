"""Figures with matplotlib (``pip install polygrasp[plot]``), drawn onto an ``Axes`` you give, the
way figures in this field are made: the object, the contacts with their normals and friction
cones, where a finger may slide, a feasibility map, placements.

    import matplotlib.pyplot as plt
    import polygrasp, polygrasp.plot

    fig, ax = plt.subplots()
    polygrasp.plot.grasp(ax, scene, polygrasp.check(scene))
    polygrasp.plot.slide(ax, scene, polygrasp.slide(scene, 2))
    fig.savefig("grasp.pdf")

The colours are the Okabe-Ito palette, distinct under the common colour-vision deficiencies.
"""

from __future__ import annotations

import json
from typing import Any, Dict, Mapping, Optional, Sequence, Union

import numpy as np

try:
    import matplotlib  # noqa: F401  (its modules are imported where they are used)
except ModuleNotFoundError as e:  # pragma: no cover - exercised without the extra installed
    raise ModuleNotFoundError(
        f"polygrasp.plot needs the plot extra ({e.name} is missing): "
        'pip install "polygrasp[plot]", or from a checkout pip install "./python[plot]"',
        name=e.name,
    ) from None

__all__ = ["COLOURS", "feasibility_map", "grasp", "polygon", "samples", "slide"]

#: Okabe-Ito: closure, no closure, boundary, slide intervals, the object, its outline.
COLOURS = {
    "closure": "#009E73",
    "no-closure": "#D55E00",
    "boundary": "#E69F00",
    "slide": "#0072B2",
    "object": "#F0F0F0",
    "outline": "#000000",
}


def _scene(scene: Union[Mapping[str, Any], str]) -> Dict[str, Any]:
    return json.loads(scene) if isinstance(scene, str) else dict(scene)


def _given(vertices: Sequence[Sequence[float]]) -> np.ndarray:
    """The vertices as given: edge ``i`` runs from vertex ``i`` to ``i + 1`` whichever way they
    turn, as polygrasp numbers them."""
    return np.asarray(vertices, dtype=float)


def _point(v: np.ndarray, edge: int, s: float) -> np.ndarray:
    a, b = v[edge], v[(edge + 1) % len(v)]
    return a + s * (b - a)


def polygon(ax, vertices: Sequence[Sequence[float]], **style):
    """The object: filled, outlined, equal axes."""
    from matplotlib.patches import Polygon as Patch

    v = _given(vertices)
    ax.add_patch(Patch(v, closed=True, facecolor=style.pop("facecolor", COLOURS["object"]),
                       edgecolor=style.pop("edgecolor", COLOURS["outline"]), linewidth=style.pop("linewidth", 1.2), **style))
    ax.set_aspect("equal")
    ax.autoscale_view()
    return ax


def grasp(ax, scene: Union[Mapping[str, Any], str], result: Optional[Mapping[str, Any]] = None, *, scale: Optional[float] = None):
    """The object and the grasp's contacts: each finger's point, inward normal and friction cone
    (frictionless fingers a normal only), coloured by ``result["status"]`` (``polygrasp.check``'s
    result; computed when not given)."""
    import polygrasp

    sc = _scene(scene)
    result = polygrasp.check(sc) if result is None else result
    v = _given(sc["vertices"])
    polygon(ax, v)
    size = scale or 0.15 * float(np.ptp(v, axis=0).max())
    colour = COLOURS.get(result["status"], "#000000")
    for c in result["contacts"]:
        p, n = np.array(c["point"]), np.array(c["normal"])
        t = np.array([n[1], -n[0]])
        if c["model"] == "frictional":
            mu = c["mu"]
            for sign in (1, -1):
                d = (n + sign * mu * t) / np.hypot(1, mu)
                ax.plot(*np.array([p, p + size * d]).T, color=colour, linewidth=0.8)
        ax.annotate("", xy=p + size * n, xytext=p, arrowprops=dict(arrowstyle="->", color=colour, linewidth=1.2))
        ax.plot(*p, "o", color=colour, markersize=5)
        ax.annotate(str(c["finger"]), p - 0.35 * size * n, ha="center", va="center", fontsize=9)
    ax.set_title(f"{sc.get('name', 'grasp')}\n{result['status']}, epsilon {result['epsilon']:.4f}", fontsize=10)
    return ax


def slide(ax, scene: Union[Mapping[str, Any], str], result: Mapping[str, Any], **style):
    """Where the finger of ``result`` (``polygrasp.slide``'s) may slide: its intervals drawn
    along its edge."""
    v = _given(_scene(scene)["vertices"])
    colour = style.pop("color", COLOURS["slide"])
    for lo, hi in result["intervals"]:
        seg = np.array([_point(v, result["edge"], lo), _point(v, result["edge"], hi)])
        ax.plot(*seg.T, color=colour, linewidth=style.get("linewidth", 4), solid_capstyle="butt", alpha=0.8)
    return ax


def feasibility_map(ax, result: Mapping[str, Any], *, resolution: int = 400):
    """A feasibility map (``polygrasp.feasibility_map``'s result): finger 2's ``s`` across, finger
    3's down, the closure set filled. Each row is exact in ``s3``; ``resolution`` columns render
    it."""
    rows = result["rows"]
    image = np.zeros((resolution, len(rows)))
    s3 = (np.arange(resolution) + 0.5) / resolution
    for i, row in enumerate(rows):
        for lo, hi in row["intervals"]:
            image[(s3 > lo) & (s3 < hi), i] = 1.0
    from matplotlib.colors import ListedColormap

    ax.imshow(image, origin="lower", extent=(0, 1, 0, 1), aspect="auto", interpolation="nearest",
              cmap=ListedColormap([COLOURS["object"], COLOURS["closure"]]), vmin=0, vmax=1)
    e = result["edges"]
    a, b = result.get("fingers", [2, 3])
    ax.set_xlabel(f"finger {a}: s on edge {e[a - 1]}")
    ax.set_ylabel(f"finger {b}: s on edge {e[b - 1]} (exact)")
    ax.set_title(f"closure on {100 * result['fraction']:.1f}% of the square", fontsize=10)
    return ax


def samples(ax, scene: Union[Mapping[str, Any], str], result: Mapping[str, Any], *, cmap: str = "viridis", size: float = 4):
    """Placements (``polygrasp.sample``'s result): every contact point, coloured by its
    placement's epsilon; returns the scatter for a colour bar."""
    v = _given(_scene(scene)["vertices"])
    polygon(ax, v)
    pts, eps = [], []
    for sm in result["samples"]:
        for c in sm["contacts"]:
            pts.append(_point(v, c["edge"], c["s"]))
            eps.append(sm["epsilon"])
    pts = np.array(pts).reshape(-1, 2)
    return ax.scatter(pts[:, 0], pts[:, 1], c=eps, cmap=cmap, s=size, linewidths=0)
