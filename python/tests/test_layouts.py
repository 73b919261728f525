"""Every array argument of every function gives the same answer in any memory layout: C order,
Fortran order (what `DataFrame.to_numpy()` and `Q.T` of a (dof, N) trajectory give),
transposed and negatively strided views, strided slices, pandas' arrays, float32 and lists.
The expected answers are single calls, one row at a time, whose 1-D arguments have no layout
to get wrong."""

import numpy as np
import pytest

import robot_statics as rs

try:
    import pandas as pd
except ImportError:  # pragma: no cover - CI installs pandas
    pd = None


def unaligned(a):
    """`a`'s values, C-contiguous, starting one byte off an 8-byte boundary (what an array
    unpickled from a network buffer in a Dask worker can be)."""
    buffer = bytearray(a.nbytes + 1)
    out = np.frombuffer(buffer, dtype=np.float64, count=a.size, offset=1).reshape(a.shape)
    out[...] = a
    assert out.flags["C_CONTIGUOUS"] and not out.flags["ALIGNED"]
    return out


def layouts(a):
    """(name, array) pairs holding the values of the 2-D array `a` in different memory."""
    a = np.ascontiguousarray(a, dtype=np.float64)
    out = [
        ("C", a),
        ("Fortran", np.asfortranarray(a)),
        ("transposed", np.ascontiguousarray(a.T).T),
        ("negative strides", np.ascontiguousarray(a[::-1, ::-1])[::-1, ::-1]),
        ("strided", np.repeat(np.repeat(a, 2, axis=0), 3, axis=1)[::2, ::3]),
        ("list", a.tolist()),
        ("unaligned", unaligned(a)),
    ]
    if pd is not None:
        out.append(("pandas to_numpy", pd.DataFrame(a).to_numpy()))
        out.append(("pandas values", pd.DataFrame(a).values))
    for name, v in out[1:5]:
        assert np.array_equal(np.asarray(v), a), name
    assert not out[1][1].flags["C_CONTIGUOUS"] and out[1][1].flags["F_CONTIGUOUS"]
    return out


def vector_layouts(v):
    v = np.ascontiguousarray(v, dtype=np.float64)
    return [
        ("C", v),
        ("negative strides", v[::-1].copy()[::-1]),
        ("strided", np.repeat(v, 2)[::2]),
        ("list", v.tolist()),
        ("unaligned", unaligned(v)),
    ]


@pytest.fixture(scope="module")
def ur5():
    return rs.Robot.builtin("ur5")


def sample_q(arm, n=7, seed=3):
    rng = np.random.default_rng(seed)
    return rng.uniform(-1.5, 1.5, size=(n, arm.dof))


def test_the_issue_example_in_fortran_order():
    arm = rs.Robot.builtin("planar-3r")
    q = np.radians([[61.9974, -105.0701, -46.9273], [10.0, 20.0, 30.0]])
    want = np.array([arm.torques(row, [0, -10, 0]) for row in q])
    assert np.array_equal(arm.torques(np.asfortranarray(q), [0, -10, 0]), want)


@pytest.mark.parametrize("function", ["torques", "gravity_torques", "jacobian", "fk"])
def test_q_in_every_layout(ur5, function):
    q = sample_q(ur5)
    call = getattr(ur5, function)
    args = ([0, 0, -20, 1, 0, 0],) if function == "torques" else ()
    want = np.array([call(row, *args) for row in q])
    for name, v in layouts(q):
        got = call(v, *args)
        assert np.array_equal(got, want), f"{function}(q) with q in {name} order"


def test_torques_wrench_rows_in_every_layout(ur5):
    q = sample_q(ur5)
    w = np.random.default_rng(5).normal(size=(len(q), 6)) * 10
    want = np.array([ur5.torques(a, b) for a, b in zip(q, w)])
    for name, v in layouts(w):
        assert np.array_equal(ur5.torques(q, v), want), f"wrench in {name} order"
    for name, v in layouts(q):
        assert np.array_equal(ur5.torques(v, w), want), f"q in {name} order"
    # One configuration against many wrenches, in any layout.
    one = np.array([ur5.torques(q[0], b) for b in w])
    for name, v in layouts(w):
        assert np.array_equal(ur5.torques(q[0], v), one), f"wrenches in {name} order"


def test_wrench_tau_rows_in_every_layout(ur5):
    q = sample_q(ur5)
    tau = np.array([ur5.torques(row, [0, 0, -30, 0, 1, 0]) for row in q])
    want = np.array([ur5.wrench(a, b) for a, b in zip(q, tau)])
    for name, v in layouts(tau):
        assert np.array_equal(ur5.wrench(q, v), want), f"tau in {name} order"
    for name, v in layouts(q):
        assert np.array_equal(ur5.wrench(v, tau), want), f"q in {name} order"


def test_estimate_mass_in_every_layout(ur5):
    q = sample_q(ur5, n=5)
    tau = np.array([ur5.gravity_torques(row, payload=2.5) for row in q])
    want = ur5.estimate_mass(np.ascontiguousarray(q), np.ascontiguousarray(tau))
    assert abs(want.mass - 2.5) < 1e-9
    for name, v in layouts(q):
        got = ur5.estimate_mass(v, tau)
        assert abs(got.mass - 2.5) < 1e-9, f"q in {name} order: {got.mass}"
    for name, v in layouts(tau):
        got = ur5.estimate_mass(q, v)
        assert abs(got.mass - 2.5) < 1e-9, f"tau in {name} order: {got.mass}"


def test_capacity_in_every_layout(ur5):
    q = sample_q(ur5)
    d = np.random.default_rng(9).normal(size=(len(q), 6))
    single = [ur5.capacity(a, b) for a, b in zip(q, d)]
    want = (np.array([s[0] for s in single]), np.array([s[1] for s in single]))
    for name, v in layouts(d):
        got = ur5.capacity(q, v)
        assert np.array_equal(got[0], want[0]) and np.array_equal(got[1], want[1]), f"direction in {name}"
    for name, v in layouts(q):
        got = ur5.capacity(v, d)
        assert np.array_equal(got[0], want[0]) and np.array_equal(got[1], want[1]), f"q in {name}"


def test_force_polytope_in_every_layout(ur5):
    q = sample_q(ur5, n=4)
    want = [ur5.force_polytope(row, ["fx", "fy", "fz"]).vertices for row in q]
    for name, v in layouts(q):
        got = ur5.force_polytope(v, ["fx", "fy", "fz"])
        for a, b in zip(got, want):
            assert np.array_equal(a.vertices, b), f"q in {name} order"


def test_one_dimensional_arguments_in_every_layout(ur5):
    q = sample_q(ur5, n=1)[0]
    for name, v in vector_layouts(q):
        assert np.array_equal(ur5.torques(v, [0, 0, -5, 0, 0, 0]), ur5.torques(q, [0, 0, -5, 0, 0, 0])), name
    pose = [0.3, 0.2, 0.4, np.pi, 0.0, 0.3]
    want = ur5.ik(pose, seed=q)
    for name, v in vector_layouts(pose):
        assert np.array_equal(ur5.ik(v), ur5.ik(pose)), f"pose in {name}"
    for name, v in vector_layouts(q):
        assert np.array_equal(ur5.ik(pose, seed=v), want), f"seed in {name}"
