"""polygrasp: exact closure tests, grasp synthesis, slide intervals and regrasp plans for planar
polygonal objects held by frictional and frictionless fingers.

Every function mirrors a verb of the ``polygrasp`` command line, with the same names and meanings:
a *scene* is a dict shaped like the scene JSON (``{"vertices": [[x, y], ...], "mu": 0.5,
"contacts": [{"edge": 0, "s": 0.5}, ...]}``) or its JSON text, and a result is the dict the
command line prints with ``--json``. Bad input raises :class:`InputError` (a ``ValueError``) with
the command line's one-line message.

For many grasps of one polygon, :func:`check_batch` takes NumPy arrays and returns NumPy arrays,
on every core with the GIL released; :func:`check_many` takes a list of scenes (mixed polygons).
``polygrasp.plot`` draws with matplotlib and ``polygrasp.dask`` runs ``check_batch`` over Dask
collections.
"""

from __future__ import annotations

import json
import os
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _native
from ._native import InputError, __version__

__all__ = [
    "InputError",
    "__version__",
    "import_part",
    "best",
    "check",
    "check_batch",
    "check_many",
    "draw",
    "feasibility_map",
    "forces",
    "plan",
    "regions",
    "sample",
    "slide",
]

Scene = Any
"""A scene or object: a dict shaped like the scene JSON, its JSON text, a path to a scene or object
file (``str`` not starting with ``{``, or ``os.PathLike``), a shapely ``Polygon`` or anything with
``__geo_interface__`` (its exterior ring), or an ``(N, 2)`` array of vertices."""

Contacts = Optional[Sequence[Any]]



def _int(name: str, value: Any, lo: int, hi: int) -> int:
    """A whole number from ``lo`` to ``hi`` (Python or NumPy integers, not ``bool``, not a float),
    or :class:`InputError` naming the keyword."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise InputError(f"{name}: expected a whole number from {lo} to {hi}, got {value!r}")
    if not lo <= int(value) <= hi:
        raise InputError(f"{name}: must be from {lo} to {hi}, got {int(value)}")
    return int(value)


def _opt_int(name: str, value: Any, lo: int, hi: int) -> Optional[int]:
    return None if value is None else _int(name, value, lo, hi)


def _num(name: str, value: Any) -> Optional[float]:
    """A number (``None`` passes: the default), or :class:`InputError` naming the keyword; its
    range is checked where it is used, with the command line's words."""
    if value is None:
        return None
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise InputError(f"{name}: expected a number, got {value!r}")
    return float(value)


def _flag(name: str, value: Any) -> bool:
    if not isinstance(value, (bool, np.bool_)):
        raise InputError(f"{name}: expected True or False, got {value!r}")
    return bool(value)


def _text(name: str, value: Any) -> Optional[str]:
    """A string, or ``None`` (the default)."""
    if value is not None and not isinstance(value, str):
        raise InputError(f"{name}: expected a string, got {value!r}")
    return value


def _str(name: str, value: Any) -> str:
    """A string, required."""
    if not isinstance(value, str):
        raise InputError(f"{name}: expected a string, got {value!r}")
    return value


_U64 = 2**64 - 1
_THREADS = 256
MAX_SAMPLES = 10_000_000
"""The most placements :func:`sample` draws (the command line's ``-n`` limit)."""
MAX_DICT_SAMPLES = 100_000
"""The most placements :func:`sample` returns as dicts (about 1.6 kB each in Python); beyond,
``arrays=True``."""

def _scene(scene: Any, contacts: Contacts = None) -> Any:
    """The scene as the native module reads it (a dict or JSON text): paths read, geometries and
    arrays turned into vertex lists, ``contacts`` (dicts ``{"edge", "s", "model", "mu"}`` or
    ``(edge, s)`` pairs) laid over the scene's own."""
    if isinstance(scene, os.PathLike) or (isinstance(scene, str) and not scene.lstrip().startswith("{")):
        path = os.fspath(scene)
        try:
            with open(path, encoding="utf-8") as f:
                scene = f.read()
        except OSError as e:
            raise InputError(f"{path}: cannot read: {e.strerror}") from None
    geo = getattr(scene, "__geo_interface__", None)
    if geo is not None:
        if geo.get("type") == "Feature":
            geo = geo.get("geometry") or {}
        if geo.get("type") != "Polygon":
            raise InputError(f"scene: a geometry must be a Polygon, got {geo.get('type')}")
        ring = [list(map(float, p[:2])) for p in geo["coordinates"][0]]
        if len(ring) > 1 and ring[0] == ring[-1]:
            ring.pop()
        scene = {"vertices": ring}
    elif isinstance(scene, np.ndarray) or (isinstance(scene, (list, tuple)) and scene and not isinstance(scene[0], Mapping)):
        try:
            v = np.asarray(scene, dtype=float)
        except (TypeError, ValueError):
            raise InputError("scene: an array of vertices must hold numbers") from None
        if v.ndim != 2 or v.shape[1] != 2:
            raise InputError(f"scene: an array of vertices must be (N, 2), got shape {v.shape}")
        bad = np.argwhere(~np.isfinite(v))
        if len(bad):
            i, j = (int(x) for x in bad[0])
            raise InputError(f"vertices[{i}][{j}]: number is not finite ({v[i, j]}) in the array of vertices")
        scene = {"vertices": v.tolist()}
    if contacts is None:
        return scene
    if isinstance(scene, str):
        scene = json.loads(scene)
    given = []
    for c in contacts:
        if isinstance(c, Mapping):
            given.append(dict(c))
        else:
            try:
                edge, s = c
            except (TypeError, ValueError):
                raise InputError(f"contacts: expected (edge, s) pairs or dicts, got {c!r}") from None
            given.append({"edge": _int("contacts: edge", edge, 0, 2**63 - 1), "s": _num("contacts: s", s)})
    return dict(scene, contacts=given)


def check(
    scene: Scene,
    *,
    contacts: Contacts = None,
    mu: Optional[float] = None,
    method: str = "hull",
    epsilon: str = "l1",
    explain: bool = False,
    critical_mu: bool = False,
    tolerance: bool = False,
    tolerance_epsilon: Optional[float] = None,
    task: Optional[Sequence[Sequence[float]]] = None,
    metrics: bool = False,
    finger_radius: Optional[float] = None,
    min_spacing: Optional[float] = None,
    edge_margin: Optional[float] = None,
) -> Dict[str, Any]:
    """Closure of the scene's grasp: ``polygrasp check --json``.

    ``status`` is ``"closure"``, ``"no-closure"`` or ``"boundary"``; ``epsilon`` the Ferrari-Canny
    quality (``"l1"`` or ``"linf"``). ``critical_mu``, ``tolerance``/``tolerance_epsilon``,
    ``task`` (wrenches ``[fx, fy, mz]``), ``metrics``, ``finger_radius``/``min_spacing``/``edge_margin`` add
    the fields of the flags of the same names (``edge_margin`` also keeps ``tolerance``'s cube
    that far from the vertices).
    """
    task_list = None if task is None else [_wrench("task", w) for w in task]
    return json.loads(
        _native.check(
            _scene(scene, contacts),
            mu=_num("mu", mu),
            method=_str("method", method),
            epsilon=_str("epsilon", epsilon),
            explain=_flag("explain", explain),
            critical_mu=_flag("critical_mu", critical_mu),
            tolerance=_flag("tolerance", tolerance),
            tolerance_epsilon=_num("tolerance_epsilon", tolerance_epsilon),
            task=task_list,
            metrics=_flag("metrics", metrics),
            finger_radius=_num("finger_radius", finger_radius),
            min_spacing=_num("min_spacing", min_spacing),
            edge_margin=_num("edge_margin", edge_margin),
        )
    )


def slide(
    scene: Scene,
    finger: int,
    *,
    model: str = "frictionless",
    mu: Optional[float] = None,
    contacts: Contacts = None,
) -> Dict[str, Any]:
    """Where finger ``finger`` (from 1; grasps of two to five fingers) may slide along its edge
    with closure kept, the others fixed: ``polygrasp slide --json``."""
    return json.loads(
        _native.slide(
            _scene(scene, contacts),
            _int("finger", finger, 1, 2**31),
            model=_str("model", model),
            mu=_num("mu", mu),
        )
    )


def forces(
    scene: Scene, wrench: Sequence[float], *, mu: Optional[float] = None, contacts: Contacts = None
) -> Dict[str, Any]:
    """Contact forces that apply ``wrench`` ``(fx, fy, mz)`` (moment about the center), by the
    paper's Lemma and with the least squeeze: ``polygrasp forces --json``. When the models allow
    none, ``found`` is false and ``reason`` says why (no closure, with a wrench no forces can
    apply in ``unreachable``, or the boundary)."""
    return json.loads(
        _native.forces(_scene(scene, contacts), _wrench("wrench", wrench), mu=_num("mu", mu))
    )


def import_part(
    path: "os.PathLike[str] | str",
    *,
    tolerance: Optional[float] = None,
    scale: Optional[float] = None,
    mu: Optional[float] = None,
    name: Optional[str] = None,
    select: "Optional[int | str]" = None,
    threshold: Optional[float] = None,
) -> Dict[str, Any]:
    """The object file of a real part, as a dict: an image (.png, .pgm, .ppm, .pbm, .jpg, .bmp)
    traced at sub-pixel precision, an SVG drawing, GeoJSON or WKT; the outline simplified within
    ``tolerance`` (default half a pixel for images, 0 for vector files; the bound and the Hausdorff
    distance reached are in ``result["simplified"]``), scaled by ``scale``. What ``polygrasp
    import`` writes; every function taking a scene takes it as the object."""
    return json.loads(
        _native.import_part(
            os.fspath(path),
            tolerance=_num("tolerance", tolerance),
            scale=_num("scale", scale),
            mu=_num("mu", mu),
            name=_text("name", name),
            select=select if isinstance(select, str) else _opt_int("select", select, 0, 2**31),
            threshold=_num("threshold", threshold),
        )
    )


def draw(scene: Scene, *, mu: Optional[float] = None, contacts: Contacts = None) -> str:
    """The SVG figure of the scene's grasp (``polygrasp draw``)."""
    return _native.draw(_scene(scene, contacts), mu=_num("mu", mu))


def feasibility_map(
    scene: Scene,
    *,
    contacts: Contacts = None,
    fingers: Optional[Tuple[int, int]] = None,
    edges: Optional[Sequence[int]] = None,
    resolution: Optional[int] = None,
    atlas: bool = False,
    finger_radius: Optional[float] = None,
    min_spacing: Optional[float] = None,
    edge_margin: Optional[float] = None,
    mu: Optional[float] = None,
    svg: bool = False,
    min_fraction: Optional[float] = None,
    top: Optional[int] = None,
    feature_angle: Optional[float] = None,
) -> Union[Dict[str, Any], Tuple[Dict[str, Any], Optional[str]]]:
    """The feasibility map of two of the scene's fingers (``fingers``, from 1; default the last
    two: the first along its edge, the second's exact feasible set at each place, the others
    fixed): ``polygrasp map --json``; with ``atlas``, every triple of features (runs of edges
    whose normal turns less than ``feature_angle`` degrees, default 25; one edge each on a
    polygon of sharp corners). With ``svg=True``, returns ``(result, svg_text)``; with
    ``atlas``, ``min_fraction`` and ``top`` choose the figure's panels (``--min-fraction``,
    ``--top``; the result lists every triple).

    Beyond ``map --json``'s fields, the result carries what a figure of it needs
    (``polygrasp.plot.feasibility_map`` and ``atlas`` draw them): a map's ``fingers`` (from 1),
    ``s`` (every finger's place), ``own`` (the scene's grasp on the map, ``[s_a, s_b]``, or
    ``None``) and each row's ``epsilon`` (per interval, L1 epsilon at the centres of equal cells
    across it) and ``blocked`` (pieces out of reach); an atlas's ``cells``, a NumPy array
    ``(panels, grid, grid)``: per panel, rows over finger 2, columns over finger 1, the
    fraction of finger 3's edge (or feature) with closure."""
    record, figure, drawing = _native.feasibility_map(
        _scene(scene, contacts),
        fingers=_fingers(fingers),
        edges=_ints("edges", edges),
        resolution=_opt_int("resolution", resolution, 1, 100_000),
        atlas=_flag("atlas", atlas),
        finger_radius=_num("finger_radius", finger_radius),
        min_spacing=_num("min_spacing", min_spacing),
        edge_margin=_num("edge_margin", edge_margin),
        mu=_num("mu", mu),
        svg=_flag("svg", svg),
        min_fraction=_num("min_fraction", min_fraction),
        top=_opt_int("top", top, 1, 2**63 - 1),
        feature_angle=_num("feature_angle", feature_angle),
    )
    result = json.loads(record)
    if atlas:
        result["cells"] = drawing["cells"]
    else:
        result["fingers"] = list(drawing["fingers"])
        result["s"] = drawing["s"]
        result["own"] = None if drawing["own"] is None else list(drawing["own"])
        for row, eps, blocked in zip(result["rows"], drawing["epsilon"], drawing["blocked"]):
            row["epsilon"] = eps
            row["blocked"] = [list(b) for b in blocked]
    return (result, figure) if svg else result


def regions(
    scene: Scene,
    *,
    contacts: Contacts = None,
    models: Optional[str] = None,
    edges: Optional[Sequence[int]] = None,
    min_epsilon: Optional[float] = None,
    top: Optional[int] = None,
    finger_radius: Optional[float] = None,
    min_spacing: Optional[float] = None,
    edge_margin: Optional[float] = None,
    mu: Optional[float] = None,
    svg: bool = False,
    time_limit: Optional[float] = 60.0,
    gap: Optional[float] = None,
) -> Union[Dict[str, Any], Tuple[Dict[str, Any], Optional[str]]]:
    """Independent regions of contact, best first: ``polygrasp regions --json`` (all regions
    unless ``top``; the 10 best on a part of more than 200,000 choices of edges, weighted by
    a choice's work: 4 for four fingers, 9 for five), for a hand of
    ``models`` (2 to 5 letters; default the scene's contacts'), found best-first over chains of
    edges and certified the best to within ``gap`` (default 1e-3); ``time_limit`` (seconds,
    default 60 as on the command line; ``None`` for none) stops the search with the regions so
    far (``complete`` false). With ``svg=True``, returns
    ``(result, svg_text)`` (the best region's)."""
    record, figure = _native.regions(
        _scene(scene, contacts),
        models=_text("models", models),
        edges=_ints("edges", edges),
        min_epsilon=_num("min_epsilon", min_epsilon),
        top=_opt_int("top", top, 1, 2**63 - 1),
        finger_radius=_num("finger_radius", finger_radius),
        min_spacing=_num("min_spacing", min_spacing),
        edge_margin=_num("edge_margin", edge_margin),
        mu=_num("mu", mu),
        svg=_flag("svg", svg),
        time_limit=_num("time_limit", time_limit),
        gap=_num("gap", gap),
    )
    return _with_figure(record, figure, svg)


def plan(
    scene: Scene,
    goal: Union[str, Sequence[Tuple[int, float]]],
    *,
    contacts: Contacts = None,
    wrench: Optional[Sequence[float]] = None,
    max_moves: int = 10,
    finger_radius: Optional[float] = None,
    min_spacing: Optional[float] = None,
    edge_margin: Optional[float] = None,
    mu: Optional[float] = None,
    svg: bool = False,
    max_nodes: int = 20_000,
    max_sweeps: int = 500_000,
) -> Union[Dict[str, Any], Tuple[Dict[str, Any], Optional[str]]]:
    """A regrasp plan from the scene's grasp (two to five fingers: finger gaiting) to ``goal``
    (``[(edge, s), ...]``, one place per finger, or the command line's ``"E:S,E:S,E:S"``),
    closure (or ``wrench``) kept at every instant: ``polygrasp plan --json``. A search that stops
    at ``max_nodes`` grasps expanded or ``max_sweeps`` exact sweeps has ``complete: False`` and
    ``stopped_by: "budget"`` (no proof that no plan exists). With ``svg=True``, returns
    ``(result, svg_text)``."""
    if not isinstance(goal, str):
        try:
            goal = ",".join(
                f"{_int('goal: edge', e, 0, 2**63 - 1)}:{_num('goal: s', s)!r}" for e, s in goal
            )
        except InputError:
            raise
        except (TypeError, ValueError) as e:
            raise InputError(f"goal: expected [(edge, s), ...], one pair per finger ({e})") from None
    record, figure = _native.plan(
        _scene(scene, contacts),
        goal,
        wrench=None if wrench is None else _wrench("wrench", wrench),
        max_moves=_int("max_moves", max_moves, 1, 64),
        finger_radius=_num("finger_radius", finger_radius),
        min_spacing=_num("min_spacing", min_spacing),
        edge_margin=_num("edge_margin", edge_margin),
        mu=_num("mu", mu),
        svg=_flag("svg", svg),
        max_nodes=_int("max_nodes", max_nodes, 1, 10_000_000),
        max_sweeps=_int("max_sweeps", max_sweeps, 1, 4_000_000),
    )
    return _with_figure(record, figure, svg)


def sample(
    scene: Scene,
    n: int,
    *,
    contacts: Contacts = None,
    models: str = "FFF",
    edges: Optional[Sequence[int]] = None,
    seed: int = 0,
    min_epsilon: Optional[float] = None,
    finger_radius: Optional[float] = None,
    min_spacing: Optional[float] = None,
    edge_margin: Optional[float] = None,
    max_tries: Optional[int] = None,
    mu: Optional[float] = None,
    svg: bool = False,
    arrays: bool = False,
) -> Union[Dict[str, Any], Tuple[Dict[str, Any], Optional[str]]]:
    """``n`` feasible placements of a hand (``models``: one letter per finger, F frictional,
    N frictionless), exactly uniform by arc length given closure: ``polygrasp sample --json``
    (``samples``, ``tried``, ``accepted``, ``acceptance``, ``complete``, ``shortfall``). The same
    ``seed`` gives the same placements on every machine. With ``svg=True``, returns
    ``(result, svg_text)``. With ``arrays=True``, the placements come as NumPy arrays in place of
    ``samples``: ``edges`` (``int64``, ``(n, k)``), ``s`` (``(n, k)``) and ``epsilon`` (``(n,)``),
    the same placements in the same order, without a Python object per placement (ready for
    ``check_batch``; at a million placements, several times faster)."""
    kwargs: Dict[str, Any] = {}
    if max_tries is not None:
        kwargs["max_tries"] = _int("max_tries", max_tries, 1, _U64)
    n = _int("n", n, 1, MAX_SAMPLES)
    if n > MAX_DICT_SAMPLES and not arrays:
        raise InputError(
            f"n: {n} placements as dicts take about {n * 1600 // 10**6} MB; "
            f"above {MAX_DICT_SAMPLES} ask for arrays=True (NumPy columns, about {n * 56 // 10**6} MB)"
        )
    record, figure, columns = _native.sample(
        _scene(scene, contacts),
        n,
        models=_str("models", models),
        edges=_ints("edges", edges),
        seed=_int("seed", seed, 0, _U64),
        min_epsilon=_num("min_epsilon", min_epsilon),
        finger_radius=_num("finger_radius", finger_radius),
        min_spacing=_num("min_spacing", min_spacing),
        edge_margin=_num("edge_margin", edge_margin),
        mu=_num("mu", mu),
        svg=_flag("svg", svg),
        arrays=_flag("arrays", arrays),
        **kwargs,
    )
    if columns is not None:
        result = json.loads(record)
        del result["samples"]
        result.update(columns)
        return (result, figure) if svg else result
    return _with_figure(record, figure, svg)


def best(
    scene: Scene,
    *,
    contacts: Contacts = None,
    models: str = "FFF",
    edges: Optional[Sequence[int]] = None,
    gap: Optional[float] = None,
    max_boxes: Optional[int] = None,
    finger_radius: Optional[float] = None,
    min_spacing: Optional[float] = None,
    edge_margin: Optional[float] = None,
    mu: Optional[float] = None,
    time_limit: Optional[float] = 60.0,
    svg: bool = False,
) -> Union[Dict[str, Any], Tuple[Dict[str, Any], Optional[str]]]:
    """The grasp of largest L1 epsilon for a hand, with a certified upper bound: ``polygrasp best
    --json`` (``contacts``, ``epsilon``, ``upper_bound``, ``gap``, ``complete``). ``max_boxes``
    and ``time_limit`` (seconds, default 60 as on the command line; ``None`` for none) bound the
    work: the search then stops with the best grasp so far and the bound certified so far,
    ``complete`` false. With ``svg=True``, returns ``(result,
    svg_text)``."""
    kwargs: Dict[str, Any] = {}
    if gap is not None:
        kwargs["gap"] = _num("gap", gap)
    if max_boxes is not None:
        kwargs["max_boxes"] = _int("max_boxes", max_boxes, 1, 2**63 - 1)
    record, figure = _native.best(
        _scene(scene, contacts),
        models=_str("models", models),
        edges=_ints("edges", edges),
        finger_radius=_num("finger_radius", finger_radius),
        min_spacing=_num("min_spacing", min_spacing),
        edge_margin=_num("edge_margin", edge_margin),
        mu=_num("mu", mu),
        svg=_flag("svg", svg),
        time_limit=_num("time_limit", time_limit),
        **kwargs,
    )
    return _with_figure(record, figure, svg)


def check_many(
    scenes: Iterable[Scene],
    *,
    mu: Optional[float] = None,
    epsilon: str = "l1",
    critical_mu: bool = False,
    metrics: bool = False,
    threads: Optional[int] = None,
) -> List[Dict[str, Any]]:
    """Checks scenes of any polygons, in parallel: the records ``polygrasp batch`` writes, one per
    scene, in order. A scene that cannot be checked gives ``{"id": ..., "line": ..., "error": ...}``
    as a batch line does, and the others are still checked."""
    if scenes is None or isinstance(scenes, (str, bytes, Mapping)) or not hasattr(scenes, "__iter__"):
        raise InputError(f"scenes: expected an iterable of scenes, got {type(scenes).__name__}")
    text = _native.check_many(
        list(scenes),
        mu=_num("mu", mu),
        epsilon=_str("epsilon", epsilon),
        critical_mu=_flag("critical_mu", critical_mu),
        metrics=_flag("metrics", metrics),
        threads=_opt_int("threads", threads, 1, _THREADS),
    )
    return [json.loads(line) for line in text.splitlines()]


def check_batch(
    vertices: Any,
    edges: Any,
    s: Any,
    frictional: Any = True,
    mu: Any = None,
    center: Optional[Sequence[float]] = None,
    *,
    epsilon: bool = True,
    critical_mu: bool = False,
    threads: Optional[int] = None,
) -> Dict[str, np.ndarray]:
    """Checks ``N`` grasps of ``k`` contacts of one polygon, from arrays, on every core.

    ``vertices`` is ``(V, 2)`` (or a shapely ``Polygon``, anything with ``__geo_interface__``); ``edges`` (integers, the scene's edge numbering) and ``s``
    (floats in ``(0, 1)``) are ``(N, k)``; ``frictional`` (bools) and ``mu`` broadcast to
    ``(N, k)`` as NumPy broadcasts (a scalar, one per contact ``(k,)``, one per grasp ``(N, 1)``,
    or ``(N, k)``); ``mu`` is read only where ``frictional``, and required when any contact is
    (as the command line requires it). ``center`` defaults to the area centroid.

    Returns ``status`` (``int8``: 1 closure, 0 no closure, -1 boundary), with ``epsilon=True``
    the L1 epsilon (``float64``, 0 without closure), and with ``critical_mu=True`` the critical
    coefficient of friction (``inf`` where no friction gives closure; ``null`` in the command
    line's JSON). The verdicts, epsilons and critical frictions are those of ``check``, bit for
    bit. No Python object is made per grasp, and the GIL is released while the grasps are checked.
    """
    if getattr(vertices, "__geo_interface__", None) is not None:
        vertices = _scene(vertices)["vertices"]
    verts = _float_array("vertices", vertices)
    if verts.ndim != 2 or verts.shape[1] != 2 or verts.shape[0] < 3:
        raise InputError(
            f"vertices: expected an array of shape (V, 2) with V >= 3, got shape {verts.shape}"
        )
    e = np.asarray(edges)
    if e.dtype.kind not in "iu":
        raise InputError(f"edges: expected an array of integers, got dtype {e.dtype}")
    if e.ndim != 2:
        raise InputError(f"edges: expected an array of shape (N, k), got shape {e.shape}")
    n, k = e.shape
    if n == 0 or k == 0:
        raise InputError(f"edges: expected at least one grasp of at least one contact, got shape {e.shape}")
    if k > 32:
        raise InputError(f"edges: at most 32 contacts are supported, found {k}")
    if e.dtype.kind == "u" and e.size and e.max() > np.iinfo(np.int64).max:
        raise InputError("edges: an edge number is beyond the range of int64")
    e = np.ascontiguousarray(e, dtype=np.int64)
    ss = _float_array("s", s)
    if ss.shape != (n, k):
        raise InputError(f"s: expected the shape of edges {(n, k)}, got shape {ss.shape}")
    f = np.asarray(frictional)
    if f.dtype.kind != "b":
        raise InputError(f"frictional: expected booleans, got dtype {f.dtype}")
    f_flat, f_per = _broadcast("frictional", f, n, k)
    if mu is None:
        # As the command line: a frictional contact without a coefficient is refused.
        if f_flat.any():
            raise InputError(
                "mu: frictional contacts need a coefficient of friction: give mu= (a scalar, "
                "one per contact (k,), one per grasp (N, 1), or (N, k))"
            )
        mu = 0.5  # read nowhere: every contact is frictionless
    m = _float_array("mu", mu)
    m_flat, m_per = _broadcast("mu", m, n, k)
    c = None
    if center is not None:
        ca = _float_array("center", center)
        if ca.shape != (2,):
            raise InputError(f"center: expected [x, y], got shape {ca.shape}")
        c = [float(ca[0]), float(ca[1])]
    return _native.check_batch(
        np.ascontiguousarray(verts),
        c,
        e,
        np.ascontiguousarray(ss),
        f_flat,
        f_per,
        m_flat,
        m_per,
        _flag("epsilon", epsilon),
        _flag("critical_mu", critical_mu),
        _opt_int("threads", threads, 1, _THREADS),
    )


def _float_array(name: str, value: Any) -> np.ndarray:
    """``value`` as float64, refusing what is not numbers (strings, objects, complex)."""
    a = np.asarray(value)
    if a.dtype.kind not in "iuf":
        raise InputError(f"{name}: expected numbers, got dtype {a.dtype}")
    return a.astype(np.float64, copy=False)


def _broadcast(name: str, a: np.ndarray, n: int, k: int) -> Tuple[np.ndarray, Tuple[bool, bool]]:
    """An array that broadcasts to ``(n, k)``, flattened, and whether it has a value per row and
    per contact."""
    if a.ndim > 2:
        raise InputError(f"{name}: expected a scalar or an array broadcasting to {(n, k)}, got shape {a.shape}")
    shape = (1,) * (2 - a.ndim) + a.shape
    if shape[0] not in (1, n) or shape[1] not in (1, k):
        raise InputError(f"{name}: shape {a.shape} does not broadcast to {(n, k)}")
    per_row, per_contact = shape[0] == n and n > 1, shape[1] == k and k > 1
    full = a.reshape(shape)
    rows = n if per_row else 1
    cols = k if per_contact else 1
    flat = np.ascontiguousarray(full[:rows, :cols]).reshape(-1)
    return flat, (per_row, per_contact)


def _wrench(name: str, w: Sequence[float]) -> List[float]:
    try:
        values = [float(x) for x in w]
    except (TypeError, ValueError):
        raise InputError(f"{name}: expected [fx, fy, mz], three numbers") from None
    if len(values) != 3:
        raise InputError(f"{name}: expected [fx, fy, mz], three numbers, got {len(values)}")
    return values


def _ints(name: str, values: Optional[Sequence[int]]) -> Optional[List[int]]:
    if values is None:
        return None
    out = []
    for v in values:
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < 0:
            raise InputError(f"{name}: expected edge numbers (whole numbers >= 0), got {v!r}")
        out.append(int(v))
    return out


def _fingers(fingers: Any) -> Optional[Tuple[int, int]]:
    if fingers is None:
        return None
    if isinstance(fingers, (str, bytes)) or not hasattr(fingers, "__len__") or len(fingers) != 2:
        raise InputError(f"fingers: expected two finger numbers (a, b) from 1, got {fingers!r}")
    return (_int("fingers", fingers[0], 1, 2**31), _int("fingers", fingers[1], 1, 2**31))


def _with_figure(record: str, figure: Optional[str], svg: bool):
    result = json.loads(record)
    return (result, figure) if svg else result
