"""robot_statics against the command line: every function gives the numbers that `statics`
prints as JSON for the same question (the CLI is a separate program reading the same
files), batches give the single answers bit for bit, and bad input raises StaticsError."""

import csv
import io
import json
import os
import pathlib
import re
import subprocess
import warnings

import numpy as np
import pytest

import robot_statics as rs

ROOT = pathlib.Path(__file__).resolve().parents[2]


def statics_binary():
    given = os.environ.get("STATICS_BIN")
    if given:
        return given
    for build in ("debug", "release"):
        path = ROOT / "target" / build / "statics"
        if path.exists():
            return str(path)
    pytest.skip("no statics binary: run `cargo build` first or set STATICS_BIN")


def cli(*args, stdin=None):
    out = subprocess.run(
        [statics_binary(), *args], capture_output=True, text=True, cwd=ROOT, input=stdin
    )
    assert out.returncode == 0, out.stderr
    return out.stdout


def cli_json(*args):
    return json.loads(cli(*args, "--format", "json"))


def joined(values):
    return ",".join(repr(float(v)) for v in values)


ROBOTS = [
    ("planar-3r", {}),
    ("vertical-2r", {}),
    ("puma560", {}),
    ("robots/planar-pr.yaml", {}),
    ("robots/ur5.urdf", {}),
    ("robots/ur5.xml", {"tip": "tool0"}),
]


def load(spec, choice):
    if not choice and "/" not in spec:
        return rs.Robot.builtin(spec)
    return rs.Robot.load(str(ROOT / spec) if "/" in spec else spec, **choice)


def random_q(arm, rng, n=None):
    shape = (arm.dof,) if n is None else (n, arm.dof)
    return rng.uniform(-1.2, 1.2, size=shape) * 0.5 + 0.1


def chain_args(choice):
    return [a for k, v in choice.items() for a in (f"--{k}", v)]


@pytest.mark.parametrize("spec,choice", ROBOTS)
@pytest.mark.parametrize("frame", ["world", "tool"])
def test_torques_match_the_command_line(spec, choice, frame):
    arm = load(spec, choice)
    rng = np.random.default_rng(7)
    for payload, gravity in [(0.0, True), (1.5, True), (0.0, False)]:
        q = random_q(arm, rng)
        f = rng.uniform(-10, 10, size=len(arm.components))
        got = arm.torques(q, f, frame=frame, gravity=gravity, payload=payload)
        args = ["torques", "--robot", spec, *chain_args(choice), "--rad", "--q", joined(q), "--frame", frame]
        args += ["--force", ",".join(f"{c}={float(v)!r}" for c, v in zip(arm.components, f))]
        if payload:
            args += ["--payload", repr(payload)]
        if not gravity:
            args.append("--no-gravity")
        want = cli_json(*args)
        assert got.dtype == np.float64 and got.shape == (arm.dof,)
        for i in range(arm.dof):
            assert got[i] == pytest.approx(want[f"tau{i + 1}"], abs=1e-12)


def test_gravity_jacobian_fk_and_wrench_match_the_command_line():
    arm = rs.Robot.builtin("puma560")
    q = np.array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6])
    g = arm.gravity_torques(q, payload=2.0)
    want = cli_json("torques", "--robot", "puma560", "--rad", "--q", joined(q), "--payload", "2")
    assert np.allclose(g, [want[f"g{i + 1}"] for i in range(6)], atol=1e-12)
    for frame in ["world", "tool"]:
        j = arm.jacobian(q, frame=frame)
        want = cli_json("jacobian", "--robot", "puma560", "--rad", "--q", joined(q), "--frame", frame)
        assert np.allclose(j, np.array(want["jacobian"]), atol=1e-14)
    t = arm.fk(q)
    want = cli_json("fk", "--robot", "puma560", "--rad", "--q", joined(q))
    assert np.allclose(t[:3, 3], [want["x"], want["y"], want["z"]], atol=1e-14)
    assert np.allclose(t[3], [0, 0, 0, 1])
    assert np.allclose(t[:3, :3] @ t[:3, :3].T, np.eye(3), atol=1e-14)
    tau = np.array([5.0, -20.0, 3.0, 0.5, -0.2, 0.1])
    f = arm.wrench(q, tau)
    want = cli_json("wrench", "--robot", "puma560", "--rad", "--q", joined(q), "--tau", joined(tau))
    assert np.allclose(f, [want[c] for c in arm.components], atol=1e-9)


def test_the_textbook_weighing():
    arm = rs.Robot.builtin("vertical-2r")
    m = arm.estimate_mass(np.radians([60, -90]), [616, 204])
    assert m.mass == pytest.approx(5.0101, abs=1e-4)
    assert m.wrenches.shape == (1, 2)
    assert m.wrenches[0] == pytest.approx([0.0860, 49.1490], abs=1e-4)
    assert m.com is None
    # Several measurements: the CLI's fit, standard errors included.
    qs = np.radians([[60, -90], [30, 20], [-10, 45]])
    taus = np.array([[616, 204], [900, 250], [1050, 330]], dtype=float)
    m = arm.estimate_mass(qs, taus)
    args = ["estimate-mass", "--robot", "vertical-2r", "--rad"]
    for q, t in zip(qs, taus):
        args += ["--q", joined(q), "--tau", joined(t)]
    want = cli_json(*args)
    assert m.mass == pytest.approx(want["mass"], abs=1e-12)
    assert m.mass_std_error == pytest.approx(want["mass_std_error"], abs=1e-12)
    assert m.residual_std_error == pytest.approx(want["residual_std_error"], abs=1e-12)


def test_batches_equal_single_calls_and_batch_mode():
    arm = rs.Robot.builtin("ur5")
    rng = np.random.default_rng(3)
    q = random_q(arm, rng, 200)
    w = rng.uniform(-5, 5, size=(200, 6))
    batch = arm.torques(q, w)
    assert batch.shape == (200, 6)
    for k in (0, 57, 199):
        assert np.array_equal(batch[k], arm.torques(q[k], w[k]))
    # One wrench for every row broadcasts.
    assert np.array_equal(arm.torques(q, w[0])[5], arm.torques(q[5], w[0]))
    # The CLI's batch mode on the same rows: the same numbers to the last bit.
    rows = io.StringIO()
    writer = csv.writer(rows)
    writer.writerow([f"q{i + 1}" for i in range(6)] + ["fx", "fy", "fz", "mx", "my", "mz"])
    for qk, wk in zip(q[:20], w[:20]):
        writer.writerow([repr(float(v)) for v in (*qk, *wk)])
    out = cli("torques", "--robot", "ur5", "--rad", "--input", "-", "--format", "csv", stdin=rows.getvalue())
    table = list(csv.DictReader(io.StringIO(out)))
    for k, row in enumerate(table):
        assert [float(row[f"tau{i + 1}"]) for i in range(6)] == list(batch[k])
    assert arm.jacobian(q).shape == (200, 6, 6)
    assert arm.fk(q).shape == (200, 4, 4)
    assert arm.wrench(q[:3], batch[:3], gravity=True).shape == (3, 6)


def test_inputs_may_be_any_array_like():
    arm = rs.Robot.builtin("planar-3r")
    q = [1.082, -1.834, -0.819]
    want = arm.torques(np.array(q), [0, -10, 0])
    assert np.array_equal(arm.torques(tuple(q), (0, -10, 0)), want)
    assert np.allclose(arm.torques(np.array(q, dtype=np.float32), [0, -10, 0]), want, atol=1e-5)
    wide = np.zeros((4, 6))
    wide[:, ::2] = q
    view = wide[:, ::2]
    assert not view.flags["C_CONTIGUOUS"]
    assert np.array_equal(arm.torques(view, [0, -10, 0])[2], want)


def test_example_a_of_the_textbook():
    arm = rs.Robot.builtin("planar-3r")
    tau = arm.torques(np.radians([61.9974, -105.0701, -46.9273]), [0, -10, 0])
    assert tau == pytest.approx([-6.0, -3.6524, 0.0], abs=1e-4)
    same = arm.torques(np.radians([61.9974, -105.0701, -46.9273]), [10, 0, 0], frame="tool")
    assert same == pytest.approx(tau, abs=1e-12)


def error_of(f, *args, **kwargs):
    with pytest.raises(rs.StaticsError) as e:
        f(*args, **kwargs)
    assert isinstance(e.value, ValueError)
    return str(e.value)


def test_bad_input_raises_statics_error_with_the_library_words():
    arm = rs.Robot.builtin("planar-3r")
    assert "did you mean 'planar-3r'?" in error_of(rs.Robot.builtin, "Planar3R")
    assert "no such file" in error_of(rs.Robot.load, "/nonexistent/arm.urdf")
    assert "(3,) or (N, 3)" in error_of(arm.torques, [1, 2])
    assert "3 per row (one per wrench component: fx, fy, mz)" in error_of(arm.torques, [0, 0, 0], [1, 2])
    limited = rs.Robot.load(str(ROOT / "robots/planar-3r-limits.yaml"))
    wrong = error_of(limited.capacity, [0, 0, 0], [1, 0])
    assert "one per wrench component: fx, fy, mz" in wrong and "one per joint" not in wrong
    assert "neither 'world' nor 'tool'" in error_of(arm.torques, [0, 0, 0], frame="base")
    assert "neither 'raise' nor 'nan'" in error_of(arm.torques, [0, 0, 0], errors="skip")
    assert "not a mass" in error_of(arm.torques, [0, 0, 0], payload=-1)
    assert "not an array of numbers" in error_of(arm.torques, ["a", "b", "c"])
    assert "not finite" in error_of(arm.torques, [0, float("nan"), 0])
    v = rs.Robot.builtin("vertical-2r")
    assert "pass pinv=True" in error_of(v.wrench, [0, 0], [1, 1])
    assert "not identified" in error_of(v.estimate_mass, [np.pi / 2, 0], [1, 1])


def test_a_bad_row_raises_or_becomes_nan():
    v = rs.Robot.builtin("vertical-2r")
    q = np.array([[0.3, 0.4], [0.0, 0.0], [0.5, -0.2]])
    message = error_of(v.wrench, q, [10, 5])
    assert message.startswith("row 1: the Jacobian is singular")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        f = v.wrench(q, [10, 5], errors="nan")
    assert np.isnan(f[1]).all() and np.isfinite(f[[0, 2]]).all()
    assert np.array_equal(f[0], v.wrench(q[0], [10, 5]))
    assert len(caught) == 1 and issubclass(caught[0].category, rs.StaticsWarning)
    assert "1 of 3 rows" in str(caught[0].message)
    assert "rows of the second input" in error_of(v.wrench, q, [[1, 2], [3, 4]], errors="nan")


def test_warnings_go_through_the_warnings_module():
    with pytest.warns(rs.StaticsWarning, match="no <inertial> on link pad_b"):
        rs.Robot.load(str(ROOT / "robots/gripper-arm.urdf"), tip="pad_b")
    v = rs.Robot.builtin("vertical-2r")
    with pytest.warns(rs.StaticsWarning, match="negative"):
        v.estimate_mass(np.radians([60, -90]), [400, 100])


def test_properties():
    arm = rs.Robot.load(str(ROOT / "robots/ur5.urdf"))
    assert arm.dof == 6 and len(arm.joint_names) == 6
    assert arm.components == ["fx", "fy", "fz", "mx", "my", "mz"]
    assert arm.tau_max.shape == (6,) and arm.tau_max.dtype == np.float64
    pr = rs.Robot.builtin("planar-pr")
    assert pr.components == ["fx", "fy"]
    assert rs.__version__ == re.search(r'^version = "(.*)"', (ROOT / "python/Cargo.toml").read_text(), re.M).group(1)
    assert "planar-3r" in rs.builtin_names()


def test_the_stubs_name_what_the_module_has():
    stub = (pathlib.Path(rs.__file__).parent / "_robot_statics.pyi").read_text()
    for name in rs.__all__:
        assert re.search(rf"\b{name}\b", stub), name
    for method in ["builtin", "load", "torques", "gravity_torques", "jacobian", "fk", "wrench", "estimate_mass",
                   "capacity", "ik", "force_polytope", "compliance"]:
        assert f"def {method}(" in stub and callable(getattr(rs.Robot, method))
    assert (pathlib.Path(rs.__file__).parent / "py.typed").exists()


def test_the_readme_python_examples_run():
    readme = (ROOT / "README.md").read_text()
    section = readme[readme.index("## Python") :]
    section = section[: section.index("\n## ", 4)]
    blocks = re.findall(r"```python\n(.*?)```", section, re.S)
    assert blocks
    for block in blocks:
        exec(compile(block, "README.md", "exec"), {"__name__": "readme"})


def test_joints_outside_their_limits_warn_once_per_call():
    arm = rs.Robot.builtin("puma560")
    inside = np.zeros((3, 6))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        arm.torques(inside)
    outside = inside.copy()
    outside[1, 1] = 4.0
    outside[2, 1] = 4.0
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        arm.torques(outside)
    assert len(caught) == 1 and issubclass(caught[0].category, rs.StaticsWarning)
    text = str(caught[0].message)
    assert text.startswith("2 of 3 configurations put a joint outside its limits; the first, row 1: joint 2")
    # The command line says the same of that configuration.
    out = subprocess.run(
        [statics_binary(), "torques", "--robot", "puma560", "--rad", "--q", joined(outside[1])],
        capture_output=True, text=True, cwd=ROOT,
    )
    assert text.split("row 1: ")[1] in out.stderr


def test_large_batches_count_limits_and_bad_rows_across_blocks():
    # Rows spread over several of the parallel blocks: the count and the first row are
    # those of a row-by-row check, and bad rows are named wherever they fall.
    arm = rs.Robot.builtin("puma560")
    q = np.zeros((1000, 6))
    for k in (700, 300, 999):
        q[k, 1] = 4.0
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        g = arm.gravity_torques(q)
    assert len(caught) == 1
    assert str(caught[0].message).startswith("3 of 1000 configurations put a joint outside its limits; the first, row 300:")
    assert np.array_equal(g[300], arm.gravity_torques(q[300]))
    q[[5, 600], 2] = np.nan
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        g = arm.gravity_torques(q, errors="nan")
    assert np.isnan(g[[5, 600]]).all() and np.isfinite(np.delete(g, [5, 600], axis=0)).all()
    assert "2 of 1000 rows could not be computed and are NaN (rows 5, 600)" in str(caught[0].message)
    assert "row 5: " in error_of(arm.gravity_torques, q)


def test_capacity_matches_the_command_line_and_batches():
    arm = rs.Robot.load(str(ROOT / "robots/ur5.yaml"))
    rng = np.random.default_rng(11)
    q = random_q(arm, rng, 4)
    d = np.array([1.0, 0.0, -1.0, 0.0, 0.0, 0.0])
    mags, joints = arm.capacity(q, d, payload=0.5)
    assert mags.shape == (4,) and joints.dtype == np.int64
    for k in range(4):
        want = cli_json("capacity", "--robot", "robots/ur5.yaml", "--rad", "--q", joined(q[k]),
                        "--direction", "fx=1,fz=-1", "--payload", "0.5")
        one, joint = arm.capacity(q[k], d, payload=0.5)
        assert isinstance(one, float) and isinstance(joint, int)
        assert one == mags[k] and joint == joints[k]
        assert one == pytest.approx(want["capacity"], rel=1e-12)
        assert joint == want["limiting_joint"]
    # Independently: at the capacity the limiting joint is at its limit and none is past it.
    J = arm.jacobian(q[0])
    tau = arm.gravity_torques(q[0], payload=0.5) + J.T @ (mags[0] * d / np.linalg.norm(d))
    assert np.all(np.abs(tau) <= arm.tau_max * (1 + 1e-12))
    assert abs(tau[joints[0] - 1]) == pytest.approx(arm.tau_max[joints[0] - 1], rel=1e-12)
    with pytest.raises(rs.StaticsError, match="has no tau_max"):
        rs.Robot.builtin("puma560").capacity(np.zeros(6), d)


def test_ik_returns_the_command_line_solutions_chosen_first():
    arm = rs.Robot.builtin("puma560")
    pose = [0.4, 0.1, 0.3, 0.0, 1.5, 0.0]
    got = arm.ik(pose)
    assert arm.pose_components == ["x", "y", "z", "roll", "pitch", "yaw"]
    want = cli_json("ik", "--robot", "puma560", "--rad", "--pose",
                    ",".join(f"{c}={v!r}" for c, v in zip(arm.pose_components, pose)))
    assert got.shape == (len(want), 6)
    for row, sol in zip(got, want):
        assert np.allclose(row, [sol[f"q{i + 1}"] for i in range(6)], atol=1e-12)
    # Every solution reaches the pose (by forward kinematics, not the solver's own residual).
    for row in got:
        t = arm.fk(row)
        assert np.allclose(t[:3, 3], pose[:3], atol=1e-9)
    # The first is the configuration torques --pose uses.
    tau = cli_json("torques", "--robot", "puma560", "--rad", "--pose",
                   ",".join(f"{c}={v!r}" for c, v in zip(arm.pose_components, pose)))
    assert np.allclose(got[0], [tau[f"q{i + 1}"] for i in range(6)], atol=1e-9)
    planar = rs.Robot.builtin("planar-3r")
    assert planar.pose_components == ["x", "y", "phi"]
    with pytest.raises(rs.StaticsError, match="out of reach"):
        planar.ik([1.2, 0.5, 0.3])
    with pytest.raises(rs.StaticsError, match="takes 3 numbers"):
        planar.ik([1.2, 0.5])
    with pytest.raises(rs.StaticsError):
        planar.ik([np.nan, 0.5, 0.3])


def pose_vector(t):
    """x, y, z, roll, pitch, yaw of 4x4 transforms (R = Rz(yaw) Ry(pitch) Rx(roll)), by hand."""
    r = t[..., :3, :3]
    yaw = np.arctan2(r[..., 1, 0], r[..., 0, 0])
    pitch = np.arctan2(-r[..., 2, 0], np.hypot(r[..., 0, 0], r[..., 1, 0]))
    roll = np.arctan2(r[..., 2, 1], r[..., 2, 2])
    return np.concatenate([t[..., :3, 3], np.stack([roll, pitch, yaw], -1)], -1)


def joint_distance(a, b):
    d = np.mod(np.asarray(a) - np.asarray(b) + np.pi, 2 * np.pi) - np.pi
    return np.sqrt((d * d).sum(-1))


@pytest.mark.parametrize("name", ["ur5", "puma560", "stanford"])
def test_a_batch_of_poses_is_a_path_and_all_gives_every_solution(name):
    arm = rs.Robot.builtin(name)
    rng = np.random.default_rng(7)
    lo, hi = np.array(arm.limits).T
    lo, hi = np.maximum(lo, -np.pi), np.minimum(hi, np.pi)
    # A smooth path of poses, made from a smooth path of joint values.
    s = np.linspace(0, 1, 40 if name != "stanford" else 8)[:, None]
    q0, q1 = rng.uniform(lo, hi, 6), rng.uniform(lo, hi, 6)
    q = (1 - s) * q0 + s * (0.8 * q1 + 0.2 * q0)
    poses = pose_vector(arm.fk(q))
    path = arm.ik(poses, seed=q[0])
    assert path.shape == (len(poses), 6)
    # Each row reaches its pose (by forward kinematics) ...
    assert np.allclose(pose_vector(arm.fk(path))[:, :3], poses[:, :3], atol=1e-9)
    # ... and is the solution a pose-by-pose loop picks when each call is seeded with the
    # answer before: the nearest of that pose's solutions.
    # Starting at q[0], the path stays on q's own branch (the Stanford arm's, found by a
    # search that starts from the answer before, to its tolerance).
    assert np.allclose(path, q, atol=1e-7 if name != "stanford" else 1e-5)
    if name == "stanford":
        return
    previous = q[0]
    for row, p in zip(path, poses):
        every = arm.ik(p)
        want = every[np.argmin(joint_distance(every, previous))]
        assert np.allclose(row, want, atol=1e-9)
        previous = row
    every = arm.ik(poses[:10], all=True)
    assert isinstance(every, list) and len(every) == 10
    for got, p in zip(every, poses[:10]):
        assert np.array_equal(got, arm.ik(p))


def test_a_batch_of_poses_names_the_pose_it_cannot_reach():
    arm = rs.Robot.builtin("ur5")
    poses = pose_vector(arm.fk(np.array([[0.1, -1.0, 1.2, 0.3, 0.5, -0.4]] * 3)))
    poses[1, :3] = [5.0, 0.0, 0.0]
    with pytest.raises(rs.StaticsError, match="row 1: .*reach"):
        arm.ik(poses)
    with pytest.warns(rs.StaticsWarning, match="1 of 3 poses have no solution and are NaN"):
        path = arm.ik(poses, errors="nan")
    assert np.isnan(path[1]).all() and not np.isnan(path[[0, 2]]).any()
    assert np.array_equal(path[0], path[2])
    with pytest.warns(rs.StaticsWarning):
        pass_nan = arm.ik(poses, all=True, errors="nan")
    assert pass_nan[1].shape == (0, 6)
    with pytest.raises(rs.StaticsError, match="row 1"):
        arm.ik(poses, all=True)
    with pytest.raises(rs.StaticsError, match="one pose"):
        arm.ik(np.zeros((2, 3, 6)))
    with pytest.raises(rs.StaticsError, match="takes 6 numbers"):
        arm.ik(np.zeros((2, 5)))


def test_a_scara_takes_a_heading():
    scara = rs.Robot.load(str(ROOT / "robots/scara.yaml"))
    assert scara.pose_components == ["x", "y", "z", "yaw"]
    q = np.array([0.5, 0.8, 0.1, 0.3])
    t = scara.fk(q)
    # The quill points down, so the heading is q1 + q2 - q4, read from the tool's x axis.
    heading = q[0] + q[1] - q[3]
    assert np.isclose(np.arctan2(t[1, 0], t[0, 0]), heading, atol=1e-12)
    got = scara.ik([*t[:3, 3], heading])
    assert len(got) >= 1
    for row in got:
        reached = scara.fk(row)
        assert np.allclose(reached[:3, 3], t[:3, 3], atol=1e-9)
        assert np.isclose(np.arctan2(reached[1, 0], reached[0, 0]), heading, atol=1e-7)


def test_limits_are_in_radians_and_metres():
    pr = rs.Robot.load(str(ROOT / "robots/planar-pr.yaml"))
    # The file gives the lift [0, 1.2] m and the arm [-170, 170] degrees.
    assert pr.limits[0] == (0.0, 1.2)
    assert pr.limits[1] == pytest.approx((-np.radians(170), np.radians(170)), rel=1e-15)
    assert list(pr.tau_max) == [800.0, 40.0]
    assert rs.Robot.builtin("vertical-2r").limits == [(None, None), (None, None)]


def test_force_polytope_matches_the_command_line():
    arm = rs.Robot.load(str(ROOT / "robots/ur5.yaml"))
    q = np.radians([10, -60, 80, -100, -90, 0])
    p = arm.force_polytope(q)
    want = cli_json("polytope", "--robot", "robots/ur5.yaml", "--rad", "--q", joined(q))
    assert p.components == ["fx", "fy", "fz"] and p.area is None
    assert p.vertices.shape == (len(want["vertices"]), 3) and p.vertices.dtype == np.float64
    assert np.allclose(p.vertices, want["vertices"], atol=1e-9)
    assert p.volume == pytest.approx(want["volume"], rel=1e-12)
    assert p.inscribed_radius == pytest.approx(want["inscribed_radius"], rel=1e-12)
    for f, w in zip(p.faces, want["faces"]):
        assert (f.joint, f.bound, f.vertices) == (w["joint"], w["bound"], w["vertices"])
        assert np.allclose(f.normal, w["normal"]) and f.offset == pytest.approx(w["offset"])
    # Independently of the library: every vertex puts each joint within its limit, and the
    # joints of its faces at their limits.
    J = arm.jacobian(q)[:3]
    G = arm.gravity_torques(q)
    for k, v in enumerate(p.vertices):
        tau = G + J.T @ v
        assert np.all(np.abs(tau) <= arm.tau_max * (1 + 1e-9))
        for f in p.faces:
            if k in f.vertices:
                sign = 1 if f.bound == "upper" else -1
                assert tau[f.joint - 1] == pytest.approx(sign * arm.tau_max[f.joint - 1], rel=1e-9)
    # A batch is a list of the same polytopes.
    qs = np.stack([q, q + 0.1])
    ps = arm.force_polytope(qs, ["fx", "fz"], frame="tool")
    assert len(ps) == 2 and ps[0].area > 0 and ps[0].volume is None
    assert np.array_equal(ps[1].vertices, arm.force_polytope(q + 0.1, ["fx", "fz"], frame="tool").vertices)


def test_force_polytope_errors_and_warnings(tmp_path):
    two_r = tmp_path / "two-r.yaml"
    two_r.write_text(
        "name: two-r\nconvention: planar\ngravity: [0, -9.81, 0]\njoints:\n"
        "  - {name: a, type: revolute, a: 1, mass: 3, com: [-0.5, 0, 0], tau_max: 10}\n"
        "  - {name: b, type: revolute, a: 1, tau_max: 10}\n"
    )
    arm = rs.Robot.load(str(two_r))
    with pytest.raises(rs.StaticsError, match="unbounded"):
        arm.force_polytope([0.0, 0.0], gravity=False)
    with pytest.raises(rs.StaticsError, match="row 1: the polytope is unbounded"):
        arm.force_polytope([[0.0, 1.0], [0.0, 0.0]], gravity=False)
    with pytest.raises(rs.StaticsError, match="not a wrench component"):
        arm.force_polytope([0.0, 1.0], ["fx", "mz"])
    with pytest.raises(rs.StaticsError, match="has no tau_max"):
        rs.Robot.builtin("planar-3r").force_polytope([0.1, 0.2, 0.3])
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        p = arm.force_polytope([0.0, np.pi / 2])
    assert p.inscribed_radius is None and p.area > 0
    assert len(caught) == 1 and "gravity alone takes joint 1 (a)" in str(caught[0].message)


def test_the_stub_signatures_are_the_module_signatures():
    """Every function and method in the stubs has the compiled one's parameters: names, kinds
    and defaults (what mypy.stubtest checks, without mypy)."""
    import ast
    import inspect

    stub = ast.parse((pathlib.Path(rs.__file__).parent / "_robot_statics.pyi").read_text())

    def stub_params(fn):
        a = fn.args
        out = []
        pos = a.posonlyargs + a.args
        defaults = [None] * (len(pos) - len(a.defaults)) + list(a.defaults)
        for arg, d in zip(pos, defaults):
            out.append((arg.arg, "positional", None if d is None else ast.literal_eval(d)))
        for arg, d in zip(a.kwonlyargs, a.kw_defaults):
            out.append((arg.arg, "keyword", None if d is None else ast.literal_eval(d)))
        return [p for p in out if p[0] != "self"]

    def real_params(obj):
        out = []
        for p in inspect.signature(obj).parameters.values():
            if p.name == "self":
                continue
            kind = "keyword" if p.kind == p.KEYWORD_ONLY else "positional"
            out.append((p.name, kind, None if p.default is p.empty else p.default))
        return out

    checked = 0
    for node in stub.body:
        if isinstance(node, ast.FunctionDef):
            assert stub_params(node) == real_params(getattr(rs, node.name)), node.name
            checked += 1
        if isinstance(node, ast.ClassDef) and node.name == "Robot":
            for fn in node.body:
                names = [d.id for d in getattr(fn, "decorator_list", []) if isinstance(d, ast.Name)]
                if isinstance(fn, ast.FunctionDef) and "property" not in names:
                    got, want = stub_params(fn), real_params(getattr(rs.Robot, fn.name))
                    if "overload" in names:
                        # An overload narrows a parameter's type (all: Literal[True]), and may
                        # make it required to do so: names and kinds must still agree.
                        got, want = [p[:2] for p in got], [p[:2] for p in want]
                    assert got == want, fn.name
                    checked += 1
    assert checked >= 12


def test_near_singular_wrenches_warn_once_per_call():
    arm = rs.Robot.builtin("vertical-2r")
    # q2 = 0.5 deg: nearly stretched; J's condition number is far above 1000.
    near = np.radians([30.0, 0.05])
    ok = np.radians([30.0, 60.0])
    tau = [100.0, 20.0]
    J = arm.jacobian(near)
    assert np.linalg.cond(J) > 1000 > np.linalg.cond(arm.jacobian(ok))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        arm.wrench(ok, tau)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        arm.wrench(np.stack([ok, near, near]), tau)
    near_singular = [w for w in caught if "near-singular" in str(w.message)]
    assert len(near_singular) == 1
    assert str(near_singular[0].message).startswith("2 of 3 rows are near-singular, the first row 1")
    out = subprocess.run(
        [statics_binary(), "wrench", "--robot", "vertical-2r", "--rad", "--q", joined(near), "--tau", "100,20"],
        capture_output=True, text=True, cwd=ROOT,
    )
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        arm.wrench(near, tau)
    # The single call's words are the command line's warning.
    assert str(caught[0].message) in out.stderr


def test_compliance_matches_the_command_line():
    arm = rs.Robot.load(str(ROOT / "robots/ur5-rcc.yaml"))
    q = np.radians([0, -90, 90, -90, -90, 0])
    for frame, at in [("world", None), ("tool", [0.0, 0.0, -0.05])]:
        c = arm.compliance(q, frame=frame, at=at)
        args = ["stiffness", "--robot", "robots/ur5-rcc.yaml", "--rad", "--q", joined(q), "--frame", frame]
        if at is not None:
            args += ["--at", joined(at)]
        want = cli_json(*args)
        assert c.device and c.matrix.shape == (6, 6)
        assert np.allclose(c.matrix, want["compliance"], rtol=1e-12, atol=1e-18)
        assert np.allclose(c.stiffness, want["stiffness"], rtol=1e-9)
        assert np.allclose(c.centre_of_compliance, want["centre_of_compliance"], atol=1e-12)
        assert np.allclose(c.coupling_at_centre, want["coupling_at_centre"], atol=1e-15)
        # Independently: the coupling at the centre is symmetric (the definition of the centre).
        b = c.coupling_at_centre
        assert np.allclose(b, b.T, atol=1e-15)
    # Batches are lists; a planar arm without rotation has no centre and says why.
    cs = arm.compliance(np.stack([q, q + 0.1]))
    assert len(cs) == 2 and np.array_equal(cs[1].matrix, arm.compliance(q + 0.1).matrix)
    planar = rs.Robot.load(str(ROOT / "robots/planar-3r-springs.yaml"))
    c = planar.compliance([0.1, 0.2, 0.3])
    assert c.centre_of_compliance.shape == (2,) and c.coupling_at_centre is None and not c.device
    with pytest.raises(rs.StaticsError, match="no joint has a stiffness"):
        rs.Robot.builtin("puma560").compliance(np.zeros(6))
    with pytest.raises(rs.StaticsError, match="at: planar-3r-springs takes 2"):
        planar.compliance([0.1, 0.2, 0.3], at=[1, 2, 3])


def test_payload_com_matches_the_command_line():
    arm = rs.Robot.builtin("ur5")
    q = np.radians([10, -70, 60, -80, -90, 20])
    com = [0.04, -0.02, 0.1]
    want = cli_json("torques", "--robot", "ur5", "--rad", "--q", joined(q), "--payload", "3",
                    "--payload-com", joined(com))
    g = arm.gravity_torques(q, payload=3.0, payload_com=com)
    assert np.allclose(g, [want[f"g{i + 1}"] for i in range(6)], atol=1e-12)
    assert np.array_equal(arm.torques(q, payload=3.0, payload_com=com), g)
    assert not np.allclose(g, arm.gravity_torques(q, payload=3.0))
    c, j = arm.capacity(q, [0, 0, -1, 0, 0, 0], payload=3.0, payload_com=com)
    want = cli_json("capacity", "--robot", "ur5", "--rad", "--q", joined(q), "--direction", "fz=-1",
                    "--payload", "3", "--payload-com", joined(com))
    assert c == pytest.approx(want["capacity"], rel=1e-12) and j == want["limiting_joint"]
    with pytest.raises(rs.StaticsError, match="without a payload"):
        arm.gravity_torques(q, payload_com=com)


def test_asymmetric_limits(tmp_path):
    f = tmp_path / "asym.yaml"
    f.write_text("name: asym\nconvention: planar\njoints:\n"
                 "  - {name: a, type: revolute, a: 1, tau_max: 1, tau_min: -0.5}\n"
                 "  - {name: b, type: revolute, a: 1, tau_max: 1}\n")
    arm = rs.Robot.load(str(f))
    assert list(arm.tau_min) == [-0.5, -1.0] and list(arm.tau_max) == [1.0, 1.0]
    # Along -fy only joint 1 works (tau1 = -s), and its tau_min stops it at 0.5.
    c, j = arm.capacity([0.0, np.pi / 2], [0.0, -1.0])
    assert c == pytest.approx(0.5, rel=1e-12) and j == 1
    p = arm.force_polytope([0.0, np.pi / 2], gravity=False)
    assert p.area == pytest.approx(3.0, rel=1e-12)


def test_warnings_carry_the_callers_file_and_line():
    import inspect

    arm = rs.Robot.builtin("vertical-2r")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        line = inspect.currentframe().f_lineno + 1
        arm.wrench([[0.0, 0.0]], [10, 5], errors="nan")
    assert len(caught) == 1, caught
    assert (caught[0].filename, caught[0].lineno) == (__file__, line)
    # So a filter on this module's name silences it, and one on another module does not.
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        warnings.filterwarnings("ignore", category=rs.StaticsWarning, module=__name__)
        arm.wrench([[0.0, 0.0]], [10, 5], errors="nan")
    assert caught == []


def test_load_takes_a_path_object():
    by_path = rs.Robot.load(ROOT / "robots" / "vertical-2r.yaml")
    by_text = rs.Robot.load(str(ROOT / "robots" / "vertical-2r.yaml"))
    q = [0.3, 0.4]
    assert np.array_equal(by_path.gravity_torques(q), by_text.gravity_torques(q))
    assert "neither a str nor an os.PathLike" in error_of(rs.Robot.load, 42)


def test_a_tool_load_is_the_payload_it_adds_up_to(tmp_path):
    # A 1.2 kg gripper at (0, 0, 0.06) and a 0.8 kg part at (0.02, 0, 0.15): 2.0 kg at
    # (0.008, 0, 0.096), by hand.
    bodies = [
        {"name": "gripper", "mass": 1.2, "com": [0, 0, 0.06]},
        {"name": "part", "mass": 0.8, "com": [0.02, 0, 0.15]},
    ]
    path = tmp_path / "tool.yaml"
    path.write_text("bodies:\n  - {name: gripper, mass: 1.2, com: [0, 0, 0.06]}\n"
                    "  - {name: part, mass: 0.8, com: [0.02, 0, 0.15]}\n")
    arm = rs.Robot.builtin("ur5")
    q = np.radians([[10, -60, 80, -100, -90, 20], [0, -90, 90, 0, 90, 0]])
    single = dict(payload=2.0, payload_com=[0.008, 0.0, 0.096])
    for load in (bodies, path, str(path)):
        assert np.array_equal(arm.torques(q, load=load), arm.torques(q, **single))
        assert np.array_equal(arm.gravity_torques(q, load=load), arm.gravity_torques(q, **single))
        got, want = arm.capacity(q, [0, 0, -1, 0, 0, 0], load=load), arm.capacity(q, [0, 0, -1, 0, 0, 0], **single)
        assert np.array_equal(got[0], want[0])
    with pytest.raises(rs.StaticsError, match="replaces payload"):
        arm.torques(q, payload=1.0, load=bodies)
    with pytest.raises(rs.StaticsError, match="mass"):
        arm.torques(q, load=[{"name": "x", "mass": -1, "com": [0, 0, 0]}])
    with pytest.raises(rs.StaticsError, match="cannot read"):
        arm.torques(q, load=tmp_path / "missing.yaml")


@pytest.mark.parametrize("name", ["ur5", "puma560", "planar-3r", "vertical-2r", "scara"])
def test_pose_gives_what_ik_takes(name):
    arm = rs.Robot.load(str(ROOT / "robots/scara.yaml")) if name == "scara" else rs.Robot.builtin(name)
    lo, hi = np.array([(-np.pi, np.pi) if l[0] is None else l for l in arm.limits]).T
    rng = np.random.default_rng(3)
    q = lo + (hi - lo) * (0.1 + 0.8 * rng.random((6, arm.dof)))
    p = arm.pose(q)
    assert p.shape == (6, len(arm.pose_components))
    assert np.array_equal(arm.pose(q[0]), p[0])
    # The position part is the forward kinematics' translation, by definition.
    t = arm.fk(q)
    for k, c in enumerate(arm.pose_components):
        if c in "xyz":
            assert np.array_equal(p[:, k], t[:, "xyz".index(c), 3])
    for qk, pk in zip(q, p):
        every = arm.ik(pk)
        assert min(joint_distance(every, qk)) < 1e-6, (qk, every)


@pytest.mark.parametrize("path", ["ur5", "tests/data/urdf/arm.urdf"])
def test_the_model_is_what_statics_check_prints(path):
    arm = rs.Robot.builtin(path) if path == "ur5" else rs.Robot.load(str(ROOT / path))
    want = cli_json("check", "--robot", path if path == "ur5" else str(ROOT / path))
    assert arm.tip == want["tip"] and arm.root == want["root"]
    assert [l["name"] for l in arm.links] == [j["name"] for j in want["joints"]]
    for link, joint in zip(arm.links, want["joints"]):
        assert link["mass"] == joint["mass"]
        assert np.allclose(link["com"], joint["com"], atol=1e-15)


def test_tool_and_stiffness_are_what_the_file_says():
    arm = rs.Robot.from_yaml(
        "name: t\nconvention: dh\njoints:\n  - {type: revolute, a: 0.4, stiffness: 100}\n"
        "  - {type: revolute, a: 0.3}\ntask_space: [x, y]\ntool: {xyz: [0.1, 0, 0.2]}\n"
    )
    # From the last joint's own frame (on its axis): the last link's a = 0.3 m along x, then
    # the file's tool offset.
    want = np.eye(4)
    want[:3, 3] = [0.3 + 0.1, 0, 0.2]
    assert np.allclose(arm.tool, want, atol=1e-15)
    assert arm.stiffness[0] == 100 and np.isnan(arm.stiffness[1])
    assert arm.tip is None
