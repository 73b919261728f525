"""robot_statics.distributed on a LocalCluster of two worker processes: the answers are
the in-process answers bit for bit, a worker killed mid-study loses nothing, and an error
names its design and row."""

import functools
import os
import pathlib

import numpy as np
import pytest

dask = pytest.importorskip("dask")
distributed = pytest.importorskip("dask.distributed")
pd = pytest.importorskip("pandas")

import cloudpickle  # noqa: E402  (comes with dask)
import dask.array as da  # noqa: E402

import robot_statics as rs  # noqa: E402
from robot_statics import distributed as rsd  # noqa: E402

# This module's functions run in the workers; they are sent by value, as a notebook's are.
cloudpickle.register_pickle_by_value(__import__(__name__))

PUMA_TAU_MAX = [97.6, 186.4, 89.4, 24.2, 20.1, 21.3]


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(
        n_workers=2, processes=True, threads_per_worker=1, dashboard_address=None, silence_logs=40
    )
    with distributed.Client(cluster) as c:
        yield c
    cluster.close()


def arm():
    return rs.Robot.builtin("puma560").with_(tau_max=PUMA_TAU_MAX)


def configurations(n, seed=0):
    return np.random.default_rng(seed).uniform(-0.7, 0.7, (n, 6))


def test_wrappers_are_lazy_with_the_right_chunks_and_equal_the_batched_calls(client):
    a = arm()
    q = configurations(1000)
    dq = da.from_array(q, chunks=(300, 6))
    w = np.random.default_rng(1).normal(size=(1000, 6))
    dw = da.from_array(w, chunks=(250, 6))
    cases = [
        (rsd.torques(a, dq, dw), a.torques(q, w)),
        (rsd.torques(a, dq, w[0], frame="tool"), a.torques(q, w[0], frame="tool")),
        (rsd.gravity_torques(a, dq, payload=1.0), a.gravity_torques(q, payload=1.0)),
        (rsd.jacobian(a, dq), a.jacobian(q)),
        (rsd.fk(a, dq), a.fk(q)),
        (rsd.wrench(a, dq, a.torques(q, w)), a.wrench(q, a.torques(q, w))),
        (rsd.inscribed_radius(a, dq[:40]), np.array([p.inscribed_radius for p in a.force_polytope(q[:40])])),
        (rsd.volume(a, dq[:40]), np.array([p.volume for p in a.force_polytope(q[:40])])),
    ]
    for lazy, expected in cases:
        assert isinstance(lazy, da.Array)
        assert lazy.shape == expected.shape and lazy.dtype == np.float64
        assert lazy.chunks[0] == dq.chunks[0][: len(lazy.chunks[0])] or lazy.shape[0] == 40
        assert np.array_equal(lazy.compute(), expected)
    c, j = rsd.capacity(a, dq, [0, 0, 1, 0, 0, 0])
    c0, j0 = a.capacity(q, [0, 0, 1, 0, 0, 0])
    assert c.dtype == np.float64 and j.dtype == np.int64 and c.shape == (1000,)
    got_c, got_j = dask.compute(c, j)
    assert np.array_equal(got_c, c0) and np.array_equal(got_j, j0)
    with pytest.raises(rs.StaticsError, match=r"shape \(N, 6\)"):
        rsd.fk(a, da.zeros((10, 5)))


def test_a_study_equals_the_in_process_answers(client):
    a = arm()
    designs = {
        "stock": a,
        "long-forearm": a.with_(d={4: 0.5}),
        "strong-wrist": a.with_(tau_max={4: 40.0, 5: 40.0, 6: 40.0}),
    }
    q = configurations(900)
    table = rsd.design_study(designs, q, ["inscribed_radius", "payload_capacity"], client, chunk_size=200)
    assert list(table.columns) == ["design", "row", "inscribed_radius", "payload_capacity"]
    assert len(table) == 3 * 900
    for name, robot in designs.items():
        rows = table[table.design == name]
        assert np.array_equal(rows.row.to_numpy(), np.arange(900))
        radius = np.array([p.inscribed_radius if p.inscribed_radius is not None else np.nan for p in robot.force_polytope(q)])
        assert np.array_equal(rows.inscribed_radius.to_numpy(), radius, equal_nan=True)
        up, _ = robot.capacity(q, [0, 0, 1, 0, 0, 0])
        assert np.array_equal(rows.payload_capacity.to_numpy(), up / 9.81, equal_nan=True)
    here = rsd.design_study(designs, q, ["inscribed_radius", "payload_capacity"], client=None, chunk_size=200)
    pd.testing.assert_frame_equal(table, here)
    summary = rsd.design_study(designs, q, ["payload_capacity"], client, summary=True)
    assert list(summary.index) == list(designs)
    stock = table[table.design == "stock"].payload_capacity
    assert summary.loc["stock", ("payload_capacity", "min")] == stock.min()
    assert summary.loc["stock", ("payload_capacity", "q50")] == stock.quantile(0.5)


def suicidal(robot, q, marker):
    """A measure that ends its worker process the first time it runs (a killed worker)."""
    marker = pathlib.Path(marker)
    if not marker.exists():
        marker.write_text("killed")
        os._exit(1)
    return rsd.payload_values(robot, q)


def test_a_worker_killed_mid_study_loses_no_rows(client, tmp_path):
    marker = tmp_path / "killed"
    a = arm()
    q = configurations(600, seed=5)
    table = rsd.design_study({"stock": a}, q, {"payload_capacity": functools.partial(suicidal, marker=str(marker))}, client, chunk_size=50)
    assert marker.read_text() == "killed"
    expected = rsd.design_study({"stock": a}, q, ["payload_capacity"], client=None, chunk_size=50)
    pd.testing.assert_frame_equal(table, expected)
    client.wait_for_workers(2, timeout=60)


def test_an_error_names_its_design_and_row(client):
    v = rs.Robot.builtin("vertical-2r")
    q = np.array([[0.3, 0.4]] * 10 + [[0.0, 0.0]] + [[0.5, -0.2]] * 5)

    def wrench_x(robot, q):
        return robot.wrench(q, [10.0, 5.0])[:, 0]

    with pytest.raises(rs.StaticsError, match=r"design 'bent', row 10, measure 'fx': .*singular") as caught:
        rsd.design_study({"bent": v}, q, {"fx": wrench_x}, client, chunk_size=4)
    assert type(caught.value) is rs.StaticsError
    table = rsd.design_study({"bent": v}, q, {"fx": wrench_x}, client, chunk_size=4, errors="nan")
    fx = table.fx.to_numpy()
    assert np.isnan(fx[10]) and np.isfinite(np.delete(fx, 10)).all()
    assert fx[0] == v.wrench(q[0], [10.0, 5.0])[0]
    with pytest.raises(rs.StaticsError, match="not a measure this module knows"):
        rsd.design_study({"bent": v}, q, ["lift"], client)


def test_a_study_writes_parquet(client, tmp_path):
    pytest.importorskip("pyarrow")
    a = arm()
    q = configurations(100)
    path = rsd.design_study({"stock": a}, q, ["payload_capacity"], client, output=str(tmp_path / "s.parquet"))
    back = pd.read_parquet(path)
    assert len(back) == 100 and list(back.columns) == ["design", "row", "payload_capacity"]


def test_the_design_study_example_runs(tmp_path):
    import subprocess
    import sys

    script = pathlib.Path(__file__).resolve().parents[2] / "examples/design_study.py"
    out = subprocess.run(
        [sys.executable, str(script), "--points", "3", "--workers", "2", "--top", "2"],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert out.returncode == 0, out.stderr
    assert "27 designs x 27 configurations" in out.stdout
    assert out.stdout.count("payload min") == 2


def test_configurations_made_in_the_workers(client):
    a = arm()
    q = da.random.default_rng(7).uniform(-0.7, 0.7, size=(5000, 6), chunks=(1000, 6))
    table = rsd.design_study({"stock": a}, q, ["payload_capacity"], client, chunk_size=700)
    here = q.compute()
    up, _ = a.capacity(here, [0, 0, 1, 0, 0, 0])
    assert np.array_equal(table.row.to_numpy(), np.arange(5000))
    assert np.array_equal(table.payload_capacity.to_numpy(), up / 9.81, equal_nan=True)
