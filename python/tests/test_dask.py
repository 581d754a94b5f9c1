"""polygrasp.dask on a real distributed.LocalCluster of two worker processes: a million grasps
read from a Parquet file this test writes, every verdict compared with check_batch in-process."""
import json
import os

import numpy as np
import pandas as pd
import pytest

import polygrasp

dd = pytest.importorskip("dask.dataframe")
distributed = pytest.importorskip("distributed")
import dask.bag as db  # noqa: E402

import polygrasp.dask as pgd  # noqa: E402

HEXAGON = [[np.cos(a), np.sin(a)] for a in np.linspace(0, 2 * np.pi, 7)[:-1]]
L_SHAPE = [[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]]
ROWS = 1_000_000


def grasps(n, seed=4):
    rng = np.random.default_rng(seed)
    frame = {}
    for j in range(3):
        frame[f"edge_{j}"] = rng.integers(0, 6, n)
        frame[f"s_{j}"] = rng.uniform(0.01, 0.99, n)
        frame[f"frictional_{j}"] = rng.random(n) < 0.7
        frame[f"mu_{j}"] = rng.uniform(0.1, 1.0, n)
    return pd.DataFrame(frame)


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


def in_process(df, vertices, **kw):
    e = df[[f"edge_{j}" for j in range(3)]].to_numpy()
    s = df[[f"s_{j}" for j in range(3)]].to_numpy()
    f = df[[f"frictional_{j}" for j in range(3)]].to_numpy()
    m = df[[f"mu_{j}" for j in range(3)]].to_numpy()
    return polygrasp.check_batch(vertices, e, s, f, m, **kw)


def test_a_million_grasps_from_parquet_on_two_worker_processes(client, tmp_path):
    df = grasps(ROWS)
    src = tmp_path / "grasps"
    src.mkdir()
    # Written here, by pandas, in eight files: the cluster reads them (no data in the graph).
    for i, part in enumerate(np.array_split(np.arange(ROWS), 8)):
        df.iloc[part].to_parquet(src / f"part.{i}.parquet")
    assert len(client.scheduler_info()["workers"]) == 2
    checked = pgd.check_dataframe(dd.read_parquet(str(src)), HEXAGON, critical_mu=False)
    out = checked.compute()
    assert len(out) == ROWS
    want = in_process(df, HEXAGON)
    assert np.array_equal(out["status"].to_numpy(), want["status"])
    assert np.array_equal(out["epsilon"].to_numpy(), want["epsilon"])
    # Both verdicts occur: the comparison is not between two constant columns.
    assert (want["status"] == 1).sum() > ROWS // 10 and (want["status"] == 0).sum() > ROWS // 10
    # The whole round trip, Parquet to Parquet.
    dst = tmp_path / "checked"
    pgd.check_parquet(str(src), str(dst), HEXAGON)
    back = pd.read_parquet(str(dst))
    assert np.array_equal(back["status"].to_numpy(), want["status"])


def test_a_polygon_column_and_a_bag(client):
    df = grasps(20_000, seed=9)
    polygons = [json.dumps(HEXAGON), json.dumps(L_SHAPE)]
    df["polygon"] = [polygons[i % 2] for i in range(len(df))]
    out = pgd.check_dataframe(dd.from_pandas(df, npartitions=4), polygon_column="polygon", critical_mu=True).compute()
    for i, vertices in enumerate([HEXAGON, L_SHAPE]):
        rows = df.index % 2 == i
        want = in_process(df[rows], vertices, critical_mu=True)
        assert np.array_equal(out["status"].to_numpy()[rows], want["status"])
        assert np.array_equal(out["critical_mu"].to_numpy()[rows], want["critical_mu"])
    records = [
        {"edges": [int(df[f"edge_{j}"][i]) for j in range(3)], "s": [float(df[f"s_{j}"][i]) for j in range(3)]}
        for i in range(500)
    ]
    bag = pgd.check_bag(db.from_sequence(records, npartitions=3), HEXAGON, mu=0.5).compute()
    e = np.array([r["edges"] for r in records])
    s = np.array([r["s"] for r in records])
    want = polygrasp.check_batch(HEXAGON, e, s, True, 0.5)
    assert [r["status"] for r in bag] == list(want["status"])
    assert [r["epsilon"] for r in bag] == list(want["epsilon"])


def test_bad_columns_are_named():
    with pytest.raises(polygrasp.InputError, match="edge_0"):
        pgd.check_partition(pd.DataFrame({"x": [1]}), HEXAGON)
    with pytest.raises(polygrasp.InputError, match="s_1"):
        pgd.check_partition(pd.DataFrame({"edge_0": [0], "edge_1": [2], "s_0": [0.5]}), HEXAGON)
