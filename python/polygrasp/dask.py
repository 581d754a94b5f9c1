"""check_batch over Dask collections, partition by partition: the same code on a laptop and on a
cluster (``pip install polygrasp[dask]``).

A grasp is a row with columns ``edge_0 .. edge_{k-1}`` and ``s_0 .. s_{k-1}``, and optionally
``frictional_j`` and ``mu_j`` (else the ``frictional`` and ``mu`` arguments, for every contact).
The polygon is one for all rows (``vertices``) or a column (``polygon_column``) holding each
row's vertices (a list of ``[x, y]``, or its JSON text). The results are new columns:
``status`` (int8: 1 closure, 0 no closure, -1 boundary), ``epsilon`` and, when asked,
``critical_mu``.

    import dask.dataframe as dd
    from distributed import Client
    import polygrasp.dask

    client = Client("tcp://scheduler:8786")        # or Client() for the cores of this machine
    grasps = dd.read_parquet("grasps/*.parquet")
    checked = polygrasp.dask.check_dataframe(grasps, vertices=part_vertices)
    checked.to_parquet("checked/")
"""

from __future__ import annotations

import json
from typing import Any, Dict, Optional, Sequence

import numpy as np

try:
    import pandas as pd
    import dask  # noqa: F401  (the extra's own: dask.dataframe is imported where it is used)
except ModuleNotFoundError as e:  # pragma: no cover - exercised without the extra installed
    raise ModuleNotFoundError(
        f"polygrasp.dask needs the dask extra ({e.name} is missing): "
        'pip install "polygrasp[dask]", or from a checkout pip install "./python[dask]"',
        name=e.name,
    ) from None

import polygrasp

__all__ = ["check_bag", "check_dataframe", "check_parquet", "check_partition"]


def _columns(prefix: str, contacts: int) -> list:
    return [f"{prefix}_{j}" for j in range(contacts)]


def _contacts(df: pd.DataFrame) -> int:
    k = 0
    while f"edge_{k}" in df.columns:
        k += 1
    if k == 0:
        raise polygrasp.InputError("edge_0: the grasps have no column edge_0 (edge_0 .. edge_{k-1}, s_0 .. s_{k-1})")
    return k


def _arrays(df: pd.DataFrame, k: int, frictional: Any, mu: Any):
    for name in _columns("s", k):
        if name not in df.columns:
            raise polygrasp.InputError(f"{name}: the grasps have edge columns but no column {name}")
    edges = df[_columns("edge", k)].to_numpy()
    s = df[_columns("s", k)].to_numpy(dtype=np.float64)
    f_cols = _columns("frictional", k)
    f = df[f_cols].to_numpy(dtype=bool) if all(c in df.columns for c in f_cols) else frictional
    m_cols = _columns("mu", k)
    m = df[m_cols].to_numpy(dtype=np.float64) if all(c in df.columns for c in m_cols) else mu
    return edges, s, f, m


def check_partition(
    df: pd.DataFrame,
    vertices: Optional[Sequence[Sequence[float]]] = None,
    *,
    polygon_column: Optional[str] = None,
    frictional: Any = True,
    mu: Any = None,
    center: Optional[Sequence[float]] = None,
    epsilon: bool = True,
    critical_mu: bool = False,
    threads: Optional[int] = None,
) -> pd.DataFrame:
    """One pandas DataFrame of grasps, checked: the same frame with the result columns added."""
    out = df.copy()
    n = len(df)
    status = np.zeros(n, dtype=np.int8)
    eps = np.zeros(n, dtype=np.float64)
    crit = np.zeros(n, dtype=np.float64)
    if n > 0:
        k = _contacts(df)
        # The rows of each polygon: all of them for one polygon, else grouped by the column's.
        if polygon_column is None:
            if vertices is None:
                raise polygrasp.InputError("vertices: give the polygon, or polygon_column naming a column of them")
            groups = [(vertices, np.arange(n))]
        else:
            keys = df[polygon_column].map(lambda v: v if isinstance(v, str) else json.dumps(np.asarray(v).tolist()))
            groups = [(json.loads(key), rows) for key, rows in df.groupby(keys, sort=False).indices.items()]
        for polygon, rows in groups:
            edges, s, f, m = _arrays(df.iloc[rows], k, frictional, mu)
            r = polygrasp.check_batch(polygon, edges, s, f, m, center, epsilon=epsilon, critical_mu=critical_mu, threads=threads)
            status[rows] = r["status"]
            if epsilon:
                eps[rows] = r["epsilon"]
            if critical_mu:
                crit[rows] = r["critical_mu"]
    out["status"] = status
    if epsilon:
        out["epsilon"] = eps
    if critical_mu:
        out["critical_mu"] = crit
    return out


def _meta(ddf, epsilon: bool, critical_mu: bool):
    meta = ddf._meta.copy()
    meta["status"] = np.array([], dtype=np.int8)
    if epsilon:
        meta["epsilon"] = np.array([], dtype=np.float64)
    if critical_mu:
        meta["critical_mu"] = np.array([], dtype=np.float64)
    return meta


def check_dataframe(ddf, vertices=None, *, epsilon: bool = True, critical_mu: bool = False, threads: Optional[int] = 1, **options):
    """A Dask DataFrame of grasps, checked partition by partition (lazily: compute it, or write it
    with ``to_parquet``). ``threads`` per task defaults to 1: Dask's workers are the parallelism."""
    return ddf.map_partitions(
        check_partition,
        vertices,
        epsilon=epsilon,
        critical_mu=critical_mu,
        threads=threads,
        meta=_meta(ddf, epsilon, critical_mu),
        **options,
    )


def check_bag(bag, vertices=None, *, epsilon: bool = True, critical_mu: bool = False, threads: Optional[int] = 1, **options):
    """A Dask Bag of grasps, each a dict with ``edges`` and ``s`` (lists of ``k``), optionally
    ``frictional`` and ``mu`` lists and ``vertices``: the same dicts with the results added."""

    def partition(records):
        records = list(records)
        if not records:
            return []
        k = len(records[0]["edges"])
        frame: Dict[str, Any] = {}
        for j in range(k):
            frame[f"edge_{j}"] = [r["edges"][j] for r in records]
            frame[f"s_{j}"] = [r["s"][j] for r in records]
            if all("frictional" in r for r in records):
                frame[f"frictional_{j}"] = [r["frictional"][j] for r in records]
            if all("mu" in r for r in records):
                frame[f"mu_{j}"] = [r["mu"][j] for r in records]
        polygon_column = None
        if vertices is None:
            frame["vertices"] = [json.dumps(r["vertices"]) for r in records]
            polygon_column = "vertices"
        checked = check_partition(
            pd.DataFrame(frame), vertices, polygon_column=polygon_column, epsilon=epsilon,
            critical_mu=critical_mu, threads=threads, **options,
        )
        out = []
        for i, r in enumerate(records):
            r = dict(r)
            r["status"] = int(checked["status"].iat[i])
            if epsilon:
                r["epsilon"] = float(checked["epsilon"].iat[i])
            if critical_mu:
                r["critical_mu"] = float(checked["critical_mu"].iat[i])
            out.append(r)
        return out

    return bag.map_partitions(partition)


def check_parquet(source: str, destination: str, vertices=None, **options) -> None:
    """Reads grasps from Parquet, checks them and writes them with the results to Parquet, on the
    current Dask client (or Dask's default scheduler)."""
    import dask.dataframe as dd

    check_dataframe(dd.read_parquet(source), vertices, **options).to_parquet(destination)
