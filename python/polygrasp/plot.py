"""The command line's figures with matplotlib (``pip install "polygrasp[plot]"``), drawn onto the
``Axes`` (or ``Figure``) you give, so that they sit in your own figures and export to any format
matplotlib writes:

    import matplotlib.pyplot as plt
    import polygrasp, polygrasp.plot

    fig, ax = plt.subplots()
    polygrasp.plot.grasp(ax, scene)                             # polygrasp draw
    polygrasp.plot.slide(ax, scene, polygrasp.slide(scene, 3))  # draw's slide bands
    fig.savefig("grasp.pdf", bbox_inches="tight")

One function per figure of the command line, with its colours, marks, legend entries, colour
bars and axis labels: :func:`grasp` (``draw``), :func:`slide`, :func:`feasibility_map` (``map``),
:func:`atlas` (``map --atlas``, a grid of Axes), :func:`regions`, :func:`samples` (``sample``),
:func:`best` and :func:`plan` (a storyboard, a grid of Axes). Each finger has its colour, the
Okabe-Ito palette (distinct under the common colour-vision deficiencies): finger 1 vermilion,
2 blue, 3 green, 4 orange, 5 purple. Every label is kept inside its Axes.
"""

from __future__ import annotations

import json
import math
import os
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

try:
    import matplotlib  # noqa: F401  (its modules are imported where they are used)
except ModuleNotFoundError as e:  # pragma: no cover - exercised without the extra installed
    raise ModuleNotFoundError(
        f"polygrasp.plot needs the plot extra ({e.name} is missing): "
        'pip install "polygrasp[plot]", or from a checkout pip install "./python[plot]"',
        name=e.name,
    ) from None

__all__ = [
    "COLOURS",
    "FINGER_COLOURS",
    "SHADE",
    "atlas",
    "best",
    "feasibility_map",
    "finger_colour",
    "grasp",
    "plan",
    "polygon",
    "regions",
    "samples",
    "slide",
]

#: Finger 1 to 5, as the command line's figures colour them (Okabe-Ito).
FINGER_COLOURS = ("#d55e00", "#0072b2", "#009e73", "#e69f00", "#cc79a7")

#: The other colours of the figures: the object and its outline, the goal rings of a plan, what is
#: out of a finger's reach in a map, the scene's own grasp on a map, the focus.
COLOURS = {
    "object": "#f3f3f1",
    "outline": "#333333",
    "goal": "#999999",
    "blocked": "#e8c3d8",
    "reach": "#cc79a7",
    "own": "#d55e00",
    "focus": "#ffcc00",
}

#: The map's and atlas's shade of epsilon (or closure fraction) from 0 (light) to 1 (dark).
SHADE = ("#c6dbef", "#08306b")

Scene = Union[Mapping[str, Any], str, "os.PathLike[str]"]


def finger_colour(finger: int) -> str:
    """The colour of finger ``finger`` (from 1)."""
    return FINGER_COLOURS[(finger - 1) % len(FINGER_COLOURS)]


def _shade_map():
    from matplotlib.colors import LinearSegmentedColormap

    return LinearSegmentedColormap.from_list("polygrasp", list(SHADE))


def _scene(scene: Scene) -> Dict[str, Any]:
    """The scene as a dict, from anything the verbs take (a dict, JSON text, a path, a
    geometry, an array of vertices), read as they read it."""
    import polygrasp

    read = polygrasp._scene(scene)
    return json.loads(read) if isinstance(read, str) else dict(read)


class _Shape:
    """The polygon as polygrasp numbers it: edge ``i`` from vertex ``i`` to ``i + 1`` whichever way
    the vertices turn, its normal pointing into the object."""

    def __init__(self, vertices: Sequence[Sequence[float]]):
        self.v = np.asarray(vertices, dtype=float)
        x, y = self.v[:, 0], self.v[:, 1]
        area = 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))
        self.turn = 1.0 if area > 0 else -1.0
        lo, hi = self.v.min(axis=0), self.v.max(axis=0)
        self.diag = float(np.hypot(*(hi - lo)))
        self.short = float((hi - lo).min())

    def ends(self, edge: int) -> Tuple[np.ndarray, np.ndarray]:
        return self.v[edge], self.v[(edge + 1) % len(self.v)]

    def point(self, edge: int, s: float) -> np.ndarray:
        a, b = self.ends(edge)
        return a + s * (b - a)

    def normal(self, edge: int) -> np.ndarray:
        a, b = self.ends(edge)
        t = (b - a) / np.hypot(*(b - a))
        return self.turn * np.array([-t[1], t[0]])

    def tangent(self, edge: int) -> np.ndarray:
        a, b = self.ends(edge)
        return (b - a) / np.hypot(*(b - a))

    def cone_length(self) -> float:
        """Normals and cones as long as the drawing allows, never across a thin object: at most
        0.6 of its short side (as the command line draws them)."""
        return min(0.1 * self.diag, 0.6 * self.short / 1.25)


def _keep_inside(ax, points: Sequence[np.ndarray]) -> None:
    """Widens the data limits to ``points`` (labels' anchors), so that autoscaling keeps them
    inside the Axes."""
    if len(points):
        ax.update_datalim(np.asarray(points, dtype=float).reshape(-1, 2))
        ax.autoscale_view()


def _inward(ax, normal: np.ndarray, points: float):
    """The Axes' data transform shifted ``points`` (1/72 inch) along the inward ``normal``: a band
    drawn with it lies just inside its edge at any zoom (the Axes' aspect is equal)."""
    from matplotlib.transforms import ScaledTranslation

    d = normal * points / 72.0
    return ax.transData + ScaledTranslation(d[0], d[1], ax.figure.dpi_scale_trans)


def polygon(ax, vertices: Sequence[Sequence[float]], *, edge_numbers: bool = True,
            taken: Sequence[Tuple[int, float]] = (), **style):
    """The object: filled, outlined, its edges numbered outside (as ``draw`` numbers them, each
    number away from the places ``taken``, ``(edge, s)`` pairs), equal axes."""
    from matplotlib.patches import Polygon as Patch

    shape = vertices if isinstance(vertices, _Shape) else _Shape(vertices)
    ax.add_patch(
        Patch(
            shape.v,
            closed=True,
            facecolor=style.pop("facecolor", COLOURS["object"]),
            edgecolor=style.pop("edgecolor", COLOURS["outline"]),
            linewidth=style.pop("linewidth", 1.4),
            joinstyle="miter",
            zorder=1,
            **style,
        )
    )
    anchors = [shape.v]
    if edge_numbers and len(shape.v) <= 64:
        for e in range(len(shape.v)):
            near = [s for edge, s in taken if edge == e]
            t = max((0.5, 0.3, 0.7, 0.15, 0.85), key=lambda t: min([abs(t - s) for s in near] + [1.0]))
            at = shape.point(e, t) - 0.045 * shape.diag * shape.normal(e)
            ax.text(*at, f"e{e}", ha="center", va="center", fontsize=7, color="#777777", zorder=2)
            anchors.append([at])
    ax.set_aspect("equal")
    _keep_inside(ax, np.vstack(anchors))
    return ax


def _contact(ax, shape: _Shape, finger: int, edge: int, s: float, mu: Optional[float], length: float, *, hollow=False):
    """Finger ``finger`` (from 1) at ``(edge, s)``: its friction cone (half-angle ``atan(mu)``),
    inward normal, dot and number outside the object; hollow: where a finger was."""
    from matplotlib.patches import Polygon as Patch

    colour = finger_colour(finger)
    p, n, t = shape.point(edge, s), shape.normal(edge), shape.tangent(edge)
    if hollow:
        ax.plot(*p, "o", markersize=6, markerfacecolor="white", markeredgecolor=colour, zorder=5)
        return None
    if mu is not None:
        a = math.atan(mu)
        d1 = n * math.cos(a) + t * math.sin(a)
        d2 = n * math.cos(a) - t * math.sin(a)
        ax.add_patch(Patch([p, p + 1.25 * length * d1, p + 1.25 * length * d2], closed=True,
                           facecolor=colour, alpha=0.18, edgecolor=colour, linewidth=0.8, zorder=3))
    ax.annotate("", xy=p + length * n, xytext=p,
                arrowprops=dict(arrowstyle="-|>", color=colour, linewidth=1.6, shrinkA=0, shrinkB=0), zorder=4)
    ax.plot(*p, "o", markersize=7, markerfacecolor=colour, markeredgecolor="white", zorder=5)
    label = p - 0.07 * shape.diag * n
    ax.text(*label, str(finger), ha="center", va="center", fontsize=10, fontweight="bold", color=colour, zorder=6)
    return label


def _model_words(finger: int, c: Mapping[str, Any]) -> str:
    if c.get("model") == "frictional":
        mu = c["mu"]
        return f"finger {finger}: frictional, mu = {mu:g}, cone half-angle {math.degrees(math.atan(mu)):.1f}°"
    return f"finger {finger}: frictionless (normal force only)"


def _legend(ax, handles) -> None:
    """The legend under the Axes, as the command line's figures have theirs."""
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(0.0, -0.04), fontsize=8, frameon=False, ncol=1)


def grasp(ax, scene: Scene, result: Optional[Mapping[str, Any]] = None, *, legend: bool = True):
    """``polygrasp draw``: the object with its edges numbered, the center, each finger's contact
    in its colour with its inward normal, friction cone (frictional fingers) and number outside,
    the normal force focus where the grasp has one; titled with the verdict, L1 epsilon and the
    configuration; a legend of the fingers' models. ``result`` is ``polygrasp.check``'s
    (computed when not given)."""
    from matplotlib.lines import Line2D

    import polygrasp

    sc = _scene(scene)
    result = polygrasp.check(sc) if result is None else result
    shape = _Shape(sc["vertices"])
    polygon(ax, shape, taken=[(c["edge"], c["s"]) for c in result["contacts"]])
    length = shape.cone_length()
    anchors = []
    handles = []
    for i, c in enumerate(result["contacts"]):
        f = c.get("finger", i + 1)
        anchors.append(_contact(ax, shape, f, c["edge"], c["s"], c.get("mu") if c.get("model") == "frictional" else None, length))
        handles.append(Line2D([], [], color=finger_colour(f), marker="o", linewidth=0, label=_model_words(f, c)))
    center = result.get("center")
    if center is not None:
        ax.plot(*center, "o", markersize=4, markerfacecolor="white", markeredgecolor="#111111", zorder=5)
        handles.append(Line2D([], [], color="#111111", marker="o", markerfacecolor="white", linewidth=0, label="center"))
    focus = result.get("focus")
    if focus is not None and np.hypot(*(np.asarray(focus) - shape.v.mean(axis=0))) < 2.5 * shape.diag:
        ax.plot(*focus, "o", markersize=7, markerfacecolor=COLOURS["focus"], markeredgecolor="#7a5c00", zorder=5)
        normal = str(result.get("configuration")).replace("_", "-") == "normal-force-focus"
        what = "normal force focus (eq. 14)" if normal else "modified focus (§4)"
        handles.append(Line2D([], [], color=COLOURS["focus"], marker="o", markeredgecolor="#7a5c00", linewidth=0, label=what))
        anchors.append(np.asarray(focus))
    _keep_inside(ax, anchors)
    ax.margins(0.06)
    status = result["status"].replace("-", " ")
    configuration = result.get("configuration")
    tail = f", {configuration}" if configuration else ""
    ax.set_title(f"{sc.get('name', 'grasp')}\n{status}, epsilon {result['epsilon']:.4f} (L1){tail}", fontsize=10)
    if legend:
        _legend(ax, handles)
    return ax


def slide(ax, scene: Scene, result: Mapping[str, Any], **style):
    """Where the finger of ``result`` (``polygrasp.slide``'s) may slide: its exact intervals as
    bands along its edge, in the finger's colour (the object drawn first when the Axes is
    empty; equal aspect)."""
    sc = _scene(scene)
    shape = _Shape(sc["vertices"])
    if not ax.patches:
        polygon(ax, shape)
    ax.set_aspect("equal")
    colour = style.pop("color", finger_colour(result["finger"]))
    width = style.get("linewidth", 6)
    # Just inside the edge: the band's outer side on it.
    inside = _inward(ax, shape.normal(result["edge"]), 0.5 * width + 0.8)
    for lo, hi in result["intervals"]:
        seg = np.array([shape.point(result["edge"], lo), shape.point(result["edge"], hi)])
        ax.plot(*seg.T, color=colour, linewidth=width, solid_capstyle="butt", alpha=0.75, zorder=2,
                transform=inside)
    return ax


def feasibility_map(ax, result: Mapping[str, Any], *, colorbar: bool = True):
    """``polygrasp map``: the second mapped finger's ``s`` across (exact), the first's up (a strip
    per row); each exact interval a band shaded by L1 epsilon (the command line's blues, a colour
    bar "epsilon (L1)"), white where there is no closure, pieces out of reach pink, the scene's
    own grasp a ring. ``result`` is ``polygrasp.feasibility_map``'s. Returns the mappable of the
    shade."""
    from matplotlib.collections import PolyCollection
    from matplotlib.colors import Normalize
    from matplotlib.lines import Line2D
    from matplotlib.cm import ScalarMappable
    from matplotlib.patches import Patch

    rows = result["rows"]
    n = max(len(rows), 1)
    top = result["max_epsilon"] if result["max_epsilon"] > 0 else 1.0
    norm = Normalize(0.0, top)
    cmap = _shade_map()
    boxes, values, blocked = [], [], []
    for r, row in enumerate(rows):
        y0, y1 = r / n, (r + 1) / n
        for lo, hi in row.get("blocked", []):
            blocked.append([(lo, y0), (hi, y0), (hi, y1), (lo, y1)])
        for k, (lo, hi) in enumerate(row["intervals"]):
            eps = row.get("epsilon", [[]] * len(row["intervals"]))[k] or [0.0]
            step = (hi - lo) / len(eps)
            for c, e in enumerate(eps):
                a, b = lo + c * step, lo + (c + 1) * step
                boxes.append([(a, y0), (b, y0), (b, y1), (a, y1)])
                values.append(e)
    if blocked:
        ax.add_collection(PolyCollection(blocked, facecolors=COLOURS["blocked"], edgecolors="none"))
    bands = PolyCollection(boxes, array=np.asarray(values, dtype=float), cmap=cmap, norm=norm,
                           edgecolors="face", linewidths=0.2)
    ax.add_collection(bands)
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.set_aspect("equal")
    edges = result["edges"]
    a, b = result.get("fingers", [2, 3])
    ax.set_xlabel(f"s{b}: finger {b} on edge {edges[b - 1]} (exact)")
    ax.set_ylabel(f"s{a}: finger {a} on edge {edges[a - 1]} ({len(rows)} exact rows)")
    ax.set_title(f"closure on {100 * result['fraction']:.2f}% of the square", fontsize=10)
    handles = [Patch(facecolor="white", edgecolor="#333333", label="white: no closure")]
    if blocked:
        handles.append(Patch(facecolor=COLOURS["blocked"], label="out of reach"))
    own = result.get("own")
    if own is not None:
        ax.plot(own[1], own[0], "o", markersize=10, markerfacecolor="none", markeredgecolor=COLOURS["own"],
                markeredgewidth=2.5, zorder=5)
        handles.append(Line2D([], [], marker="o", markersize=10, markerfacecolor="none", markeredgecolor=COLOURS["own"],
                              markeredgewidth=2.5, linewidth=0, label="the scene's grasp"))
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(0.0, -0.12), fontsize=8, frameon=False)
    mappable = ScalarMappable(norm=norm, cmap=cmap)
    if colorbar:
        ax.figure.colorbar(mappable, ax=ax, label="epsilon (L1)", shrink=0.6)
    return mappable


def atlas(fig, result: Mapping[str, Any], *, min_fraction: Optional[float] = None, top: Optional[int] = None,
          columns: int = 8, colorbar: bool = True):
    """``polygrasp map --atlas``: a panel per edge (or feature) triple on a grid of Axes in
    ``fig``: finger 1's ``s`` across, finger 2's up, the shade the fraction of finger 3's edge
    with closure (white: none), titled with the triple and its fraction of the cube. Shown, as on
    the command line: the triples with some closure (``min_fraction``: those with at least that
    fraction, 0 for every one), of them the ``top`` of largest fraction, best first. ``result``
    is ``polygrasp.feasibility_map(..., atlas=True)``'s. Returns the panels' Axes."""
    from matplotlib.colors import Normalize

    cells = np.asarray(result["cells"])
    panels = result["panels"]
    key = "edges" if "edges" in panels[0] else "features"
    shown = [i for i, p in enumerate(panels)
             if (p["fraction"] >= min_fraction if min_fraction is not None else p["fraction"] > 0)]
    if top is not None:
        shown = sorted(shown, key=lambda i: -panels[i]["fraction"])[:top]
    count = max(len(shown), 1)
    cols = min(columns, count)
    rows = math.ceil(count / cols)
    axes = fig.subplots(rows, cols, squeeze=False)
    cmap = _shade_map().with_extremes(bad="white")
    norm = Normalize(0.0, 1.0)
    image = None
    for slot, ax in enumerate(axes.flat):
        if slot >= len(shown):
            ax.set_axis_off()
            continue
        p = panels[shown[slot]]
        grid = np.ma.masked_equal(cells[shown[slot]], 0.0)
        image = ax.imshow(grid, origin="lower", extent=(0, 1, 0, 1), cmap=cmap, norm=norm, interpolation="nearest")
        ax.set_xticks([0, 0.5, 1])
        ax.set_yticks([0, 0.5, 1])
        if slot == 0:
            ax.set_xlabel("s1" if key == "edges" else "t1", fontsize=8)
            ax.set_ylabel("s2" if key == "edges" else "t2", fontsize=8)
        else:
            ax.set_xticklabels([])
            ax.set_yticklabels([])
        ax.tick_params(labelsize=7, length=2)
        triple = ",".join(str(x) for x in p[key])
        ax.set_title(f"{triple}  {100 * p['fraction']:.1f}%", fontsize=8)
    what = "edge" if key == "edges" else "feature"
    left = len(panels) - len(shown)
    fig.suptitle(
        f"{len(shown)} of {len(panels)} {what} triples shown"
        + (f" ({left} left out)" if left else "")
        + f"; {result['grid']} x {result['grid']} grid per panel",
        fontsize=10,
    )
    if colorbar and image is not None:
        fig.colorbar(image, ax=axes.ravel().tolist(), label=f"fraction of finger 3's {what} with closure",
                     shrink=0.6)
    return axes


def regions(ax, scene: Scene, result: Mapping[str, Any], *, region: int = 1, legend: bool = True):
    """``polygrasp regions``: region ``region`` (from 1, best first) on the object: each
    finger's certified segment a band along its edge in the finger's colour, the seed grasp it
    was grown from as dots, a legend of the segments; titled with its worst-corner epsilon.
    ``result`` is ``polygrasp.regions``'s."""
    from matplotlib.lines import Line2D

    found = result["regions"]
    if not 1 <= region <= len(found):
        raise ValueError(f"region: {region} is not one of the {len(found)} regions found (from 1)")
    sc = _scene(scene)
    shape = _Shape(sc["vertices"])
    segments = found[region - 1]
    detail = result["details"][region - 1]
    polygon(ax, shape, taken=[(seg["edge"], s) for seg, s in zip(segments, detail["seed"])])
    handles, anchors = [], []
    for i, seg in enumerate(segments):
        f = i + 1
        lo, hi = seg["s"]
        ends = np.array([shape.point(seg["edge"], lo), shape.point(seg["edge"], hi)])
        # Just inside the edge; fingers sharing an edge at their own depths.
        depth = sum(o["edge"] == seg["edge"] for o in segments[:i])
        inside = _inward(ax, shape.normal(seg["edge"]), 4.3 + 7.5 * depth)
        ax.plot(*ends.T, color=finger_colour(f), linewidth=7, solid_capstyle="butt", alpha=0.8, zorder=2,
                transform=inside)
        p = shape.point(seg["edge"], detail["seed"][i])
        ax.plot(*p, "o", markersize=7, markerfacecolor=finger_colour(f), markeredgecolor="white", zorder=5)
        label = p - 0.07 * shape.diag * shape.normal(seg["edge"])
        ax.text(*label, str(f), ha="center", va="center", fontsize=10, fontweight="bold", color=finger_colour(f))
        anchors.append(label)
        handles.append(Line2D([], [], color=finger_colour(f), linewidth=5, label=(
            f"finger {f}: edge {seg['edge']}, s {lo:.4f} .. {hi:.4f}, length {detail['lengths'][i]:.4f}")))
    _keep_inside(ax, anchors)
    ax.margins(0.06)
    ax.set_title(f"{sc.get('name', 'regions')}: region {region} of {len(found)}\n"
                 f"every choice of the contacts holds; L1 epsilon {detail['epsilon_worst_corner']:.4g} at its worst corner",
                 fontsize=10)
    if legend:
        _legend(ax, handles)
    return ax


def samples(ax, scene: Scene, result: Mapping[str, Any], *, cmap: str = "viridis", size: float = 5,
            colorbar: bool = True):
    """``polygrasp sample``: every contact of every placement on the object, coloured by its
    placement's L1 epsilon (a colour bar "epsilon of the placement"). ``result`` is
    ``polygrasp.sample``'s, with dicts or ``arrays=True``. Returns the scatter."""
    sc = _scene(scene)
    shape = _Shape(sc["vertices"])
    polygon(ax, shape)
    if "samples" in result:
        pairs = [(c["edge"], c["s"], sm["epsilon"]) for sm in result["samples"] for c in sm["contacts"]]
    else:
        edges, s, eps = np.asarray(result["edges"]), np.asarray(result["s"]), np.asarray(result["epsilon"])
        pairs = [(int(e), float(t), float(eps[r])) for r in range(len(eps)) for e, t in zip(edges[r], s[r])]
    pts = np.array([shape.point(e, t) for e, t, _ in pairs]).reshape(-1, 2)
    eps = np.array([x for _, _, x in pairs])
    points = ax.scatter(pts[:, 0], pts[:, 1], c=eps, cmap=cmap, s=size, linewidths=0, zorder=3,
                        vmin=0.0, vmax=float(eps.max()) if len(eps) else 1.0)
    count = len(result["samples"]) if "samples" in result else len(result["epsilon"])
    ax.set_title(f"{sc.get('name', 'samples')}: {count} placements, coloured by epsilon", fontsize=10)
    if colorbar:
        ax.figure.colorbar(points, ax=ax, label="epsilon of the placement", shrink=0.7)
    return points


def best(ax, scene: Scene, result: Mapping[str, Any], *, legend: bool = True):
    """``polygrasp best``: the best grasp found drawn as :func:`grasp` draws one, titled with its
    epsilon and certified upper bound. ``result`` is ``polygrasp.best``'s."""
    import polygrasp

    sc = _scene(scene)
    contacts = [{k: c[k] for k in ("edge", "s", "model", "mu") if k in c} for c in result["contacts"]]
    checked = polygrasp.check({**sc, "contacts": contacts})
    grasp(ax, {**sc, "contacts": contacts}, checked, legend=legend)
    ax.set_title(f"{sc.get('name', 'best')}: best grasp, models {result['models']}\n"
                 f"epsilon {result['epsilon']:.4f}, certified upper bound {result['upper_bound']:.4f}", fontsize=10)
    return ax


def _plan_states(result: Mapping[str, Any]) -> List[List[Tuple[int, float]]]:
    """Every finger's place before the first move and after each."""
    state = [(p["edge"], p["s"]) for p in result["start"]]
    states = [list(state)]
    for m in result["moves"]:
        if m["kind"] != "lift":
            state[m["finger"] - 1] = (m["to"]["edge"], m["to"]["s"])
        states.append(list(state))
    return states


def plan(fig, scene: Scene, result: Mapping[str, Any], *, columns: int = 4):
    """``polygrasp plan``: the storyboard on a grid of Axes in ``fig``, the start then a panel per
    move: every finger holding with its cone and number, the goal's places as grey rings, the
    moving finger hollow where it was (a slide a band with an arrow along its edge, a lift an
    arrow off it, a place a dashed jump), captioned as the command line captions them.
    ``result`` is ``polygrasp.plan``'s; the scene gives the fingers' models. Returns the Axes."""
    import polygrasp

    sc = _scene(scene)
    shape = _Shape(sc["vertices"])
    # Each finger's friction (None: frictionless), as the scene's check resolves its models.
    models = [c["mu"] if c["model"] == "frictional" else None for c in polygrasp.check(sc)["contacts"]]
    moves = result["moves"]
    panels = len(moves) + 1
    cols = min(columns, panels)
    rows = math.ceil(panels / cols)
    axes = fig.subplots(rows, cols, squeeze=False)
    states = _plan_states(result)
    length = shape.cone_length()
    # Every panel the same frame: the object with room for the numbers and lift arrows.
    lo, hi = shape.v.min(axis=0) - 0.2 * shape.diag, shape.v.max(axis=0) + 0.2 * shape.diag
    for k, ax in enumerate(axes.flat):
        if k >= panels:
            ax.set_axis_off()
            continue
        polygon(ax, shape, edge_numbers=False)
        for g in result["goal"]:
            ax.plot(*shape.point(g["edge"], g["s"]), "o", markersize=8, markerfacecolor="none",
                    markeredgecolor=COLOURS["goal"], zorder=2)
        before = states[max(k - 1, 0)]
        m = moves[k - 1] if k else None
        for f, (e, s) in enumerate(before, start=1):
            if m is not None and m["finger"] == f:
                continue
            mu = models[f - 1] if f - 1 < len(models) else None
            _contact(ax, shape, f, e, s, mu, length)
        if m is None:
            caption = "start"
        else:
            f = m["finger"]
            colour = finger_colour(f)
            a, b = m["from"], m["to"]
            pa, pb = shape.point(a["edge"], a["s"]), shape.point(b["edge"], b["s"])
            mu = models[f - 1] if f - 1 < len(models) else None
            _contact(ax, shape, f, a["edge"], a["s"], None, length, hollow=True)
            if m["kind"] == "slide":
                ax.plot(*np.array([pa, pb]).T, color=colour, linewidth=6, solid_capstyle="butt", alpha=0.6, zorder=2)
                ax.annotate("", xy=pb, xytext=pa, arrowprops=dict(arrowstyle="-|>", color=colour, linewidth=1.4,
                                                                  shrinkA=0, shrinkB=0), zorder=4)
                _contact(ax, shape, f, b["edge"], b["s"], mu, length)
                words = f"e{b['edge']}: s {a['s']:.3f} to {b['s']:.3f}, length {m['swept']:.3f}"
            elif m["kind"] == "lift":
                out = pa - 0.12 * shape.diag * shape.normal(a["edge"])
                ax.annotate("", xy=out, xytext=pa, arrowprops=dict(arrowstyle="-|>", color=colour, linewidth=1.6,
                                                                   shrinkA=0, shrinkB=0), zorder=4)
                words = f"off e{a['edge']} at s {a['s']:.3f}"
            else:
                ax.plot(*np.array([pa, pb]).T, color=colour, linewidth=1.4, linestyle=(0, (4, 3)), zorder=2)
                _contact(ax, shape, f, b["edge"], b["s"], mu, length)
                words = f"on e{b['edge']} at s {b['s']:.3f}"
            caption = f"{k}. {m['kind']} finger {f}\n{words}"
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_title(caption, fontsize=8)
    if result.get("found"):
        n = len(moves)
        kept = "closure" if result.get("wrench") is None else "the wrench ({}, {}, {}) applied".format(*result["wrench"])
        fig.suptitle(f"regrasp plan: {n} move{'' if n == 1 else 's'}, swept length {result['swept']:.4f}; "
                     f"{kept} at every instant", fontsize=10, y=1.0, va="bottom")
    else:
        fig.suptitle("no plan", fontsize=10, y=1.0, va="bottom")
    return axes
