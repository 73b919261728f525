"""Robots, answers and errors leave the process: pickle, deepcopy, process pools."""

import concurrent.futures
import copy
import multiprocessing
import pathlib
import pickle

import numpy as np
import pytest

import robot_statics as rs

ROOT = pathlib.Path(__file__).resolve().parents[2]


def robots():
    yield rs.Robot.builtin("puma560")
    yield rs.Robot.builtin("planar-3r")
    with pytest.warns(rs.StaticsWarning):
        yield rs.Robot.load(str(ROOT / "robots/ur5.urdf"))
    yield rs.Robot.load(str(ROOT / "robots/puma560.xml"))
    yield rs.Robot.load(str(ROOT / "robots/vertical-2r-urdf.yaml"))
    yield rs.Robot.from_yaml((ROOT / "robots/stanford.yaml").read_text())
    yield rs.Robot.builtin("ur5").with_(payload=1.5, payload_com=[0, 0, 0.05], tau_max=[150] * 6, gravity=[0, 0, -9.7])


def configurations(arm, n=7):
    rng = np.random.default_rng(arm.dof)
    lo = np.array([l if l is not None else -3.0 for l, _ in arm.limits])
    hi = np.array([h if h is not None else 3.0 for _, h in arm.limits])
    return rng.uniform(lo, hi, (n, arm.dof))


@pytest.mark.parametrize("arm", list(robots()), ids=lambda a: a.name)
def test_a_pickled_robot_answers_as_the_original(arm, tmp_path):
    q = configurations(arm)
    back = pickle.loads(pickle.dumps(arm))
    assert back.name == arm.name and back.joint_names == arm.joint_names
    assert np.array_equal(back.torques(q), arm.torques(q))
    assert np.array_equal(back.fk(q), arm.fk(q))
    assert np.array_equal(back.tau_max, arm.tau_max, equal_nan=True)
    assert copy.deepcopy(arm).name == arm.name


def test_a_pickled_file_robot_needs_no_file(tmp_path):
    path = tmp_path / "arm.yaml"
    path.write_text((ROOT / "robots/planar-3r.yaml").read_text().replace("name: planar-3r", "name: copied"))
    arm = rs.Robot.load(str(path))
    data = pickle.dumps(arm)
    path.unlink()
    back = pickle.loads(data)
    assert back.name == "copied"
    assert np.array_equal(back.gravity_torques([0.1, 0.2, 0.3]), arm.gravity_torques([0.1, 0.2, 0.3]))


def test_another_version_is_refused_in_words():
    arm = rs.Robot.builtin("planar-3r")
    restore, (version, origin, change) = arm.__reduce__()
    with pytest.raises(rs.StaticsError, match=r"pickled by robot_statics 0\.0\.1.*same version"):
        restore("0.0.1", origin, change)
    assert restore(version, origin, change).name == "planar-3r"


def test_answers_pickle_with_every_field():
    arm = rs.Robot.builtin("puma560").with_(tau_max=[97.6, 186.4, 89.4, 24.2, 20.1, 21.3])
    q = np.radians([10, -30, 40, 5, 30, 0])
    p = arm.force_polytope(q)
    b = pickle.loads(pickle.dumps(p))
    assert np.array_equal(b.vertices, p.vertices) and b.components == p.components
    assert (b.inscribed_radius, b.area, b.volume) == (p.inscribed_radius, p.area, p.volume)
    assert [(f.joint, f.bound, f.offset, f.vertices) for f in b.faces] == [
        (f.joint, f.bound, f.offset, f.vertices) for f in p.faces
    ]
    assert all(np.array_equal(f.normal, g.normal) for f, g in zip(b.faces, p.faces))
    v = rs.Robot.builtin("vertical-2r")
    qs = np.radians([[60, -90], [30, -40]])
    m = v.estimate_mass(qs, v.gravity_torques(qs, payload=5.0))
    mb = copy.deepcopy(m)
    assert (mb.mass, mb.mass_std_error, mb.residual_std_error) == (m.mass, m.mass_std_error, m.residual_std_error)
    assert np.array_equal(mb.wrenches, m.wrenches)
    c = rs.Robot.load(str(ROOT / "robots/ur5-springs.yaml")).compliance(q)
    cb = pickle.loads(pickle.dumps(c))
    assert np.array_equal(cb.matrix, c.matrix) and cb.device == c.device and cb.no_centre == c.no_centre


def test_errors_and_warnings_live_in_the_package():
    assert rs.StaticsError.__module__ == "robot_statics"
    assert rs.StaticsWarning.__module__ == "robot_statics"
    e = pickle.loads(pickle.dumps(rs.StaticsError("q: not finite")))
    assert type(e) is rs.StaticsError and str(e) == "q: not finite"
    w = pickle.loads(pickle.dumps(rs.StaticsWarning("near-singular")))
    assert type(w) is rs.StaticsWarning and str(w) == "near-singular"


def reach(arm, q):
    return arm.wrench(q, [1.0, 1.0])


def gravity(arm, q):
    return arm.gravity_torques(q)


def test_an_error_in_a_process_pool_reaches_the_caller_as_itself():
    arm = rs.Robot.builtin("vertical-2r")
    ctx = multiprocessing.get_context("spawn")
    with concurrent.futures.ProcessPoolExecutor(2, mp_context=ctx) as pool:
        good = pool.submit(gravity, arm, np.array([[0.1, 0.2], [0.3, 0.4]])).result()
        assert np.array_equal(good, arm.gravity_torques(np.array([[0.1, 0.2], [0.3, 0.4]])))
        with pytest.raises(rs.StaticsError, match="pass pinv=True") as caught:
            pool.submit(reach, arm, [0.0, 0.0]).result()
    assert type(caught.value) is rs.StaticsError
    with ctx.Pool(2) as pool:
        with pytest.raises(rs.StaticsError, match="pass pinv=True"):
            pool.starmap(reach, [(arm, [0.3, 0.4]), (arm, [0.0, 0.0])])


def test_an_error_in_a_joblib_worker_reaches_the_caller_as_itself():
    joblib = pytest.importorskip("joblib")
    arm = rs.Robot.builtin("vertical-2r")
    out = joblib.Parallel(n_jobs=2, backend="loky")(joblib.delayed(gravity)(arm, [0.1 * k, 0.2]) for k in range(4))
    assert all(np.array_equal(o, arm.gravity_torques([0.1 * k, 0.2])) for k, o in enumerate(out))
    with pytest.raises(rs.StaticsError, match="pass pinv=True"):
        joblib.Parallel(n_jobs=2, backend="loky")(joblib.delayed(reach)(arm, q) for q in ([0.3, 0.4], [0.0, 0.0]))
