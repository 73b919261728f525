"""Robots built in code: from_dh and from_yaml make what a file makes; with_ changes one
thing, checked as the loader checks it. Expected values come from the unchanged robot's
own other paths (a per-call payload, a product of transforms) or from numpy."""

import pathlib

import numpy as np
import pytest

import robot_statics as rs

ROOT = pathlib.Path(__file__).resolve().parents[2]

# The PUMA 560's DH table as robots/puma560.yaml writes it, here in radians.
PUMA = [
    dict(type="revolute", a=0.0, alpha=np.pi / 2, d=0.0, mass=0.0),
    dict(type="revolute", a=0.4318, alpha=0.0, d=0.0, mass=17.4, com=[-0.3638, 0.006, 0.2275]),
    dict(type="revolute", a=0.0203, alpha=-np.pi / 2, d=0.15005, mass=4.8, com=[-0.0203, -0.0141, 0.070]),
    dict(type="revolute", a=0.0, alpha=np.pi / 2, d=0.4318, mass=0.82, com=[0, 0.019, 0]),
    dict(type="revolute", a=0.0, alpha=-np.pi / 2, d=0.0, mass=0.34),
    dict(type="revolute", a=0.0, alpha=0.0, d=0.0, mass=0.09, com=[0, 0, 0.032]),
]


def q_grid(arm, n=9, seed=3):
    return np.random.default_rng(seed).uniform(-0.7, 0.7, (n, arm.dof))


def test_from_dh_makes_the_planar_arm_its_file_makes():
    file = rs.Robot.builtin("planar-3r")
    rows = [dict(type="revolute", a=a, mass=0.0) for a in (0.5, 0.5, 0.1)]
    code = rs.Robot.from_dh(rows, "planar", name="planar-3r-code")
    q = q_grid(file)
    assert np.allclose(code.fk(q), file.fk(q), atol=1e-15)
    assert np.allclose(code.jacobian(q), file.jacobian(q), atol=1e-15)
    assert code.components == file.components


def test_from_dh_radians_equal_a_degree_file():
    text = (ROOT / "robots/puma560.yaml").read_text()
    file = rs.Robot.from_yaml(text)
    limits = [(np.radians(lo), np.radians(hi)) for lo, hi in [(-160, 160), (-45, 225), (-225, 45), (-110, 170), (-100, 100), (-266, 266)]]
    rows = [dict(r, limits=list(l)) for r, l in zip(PUMA, limits)]
    code = rs.Robot.from_dh(rows, "dh", name="puma-code")
    q = q_grid(file)
    assert np.allclose(code.fk(q), file.fk(q), atol=1e-12)
    assert np.allclose(code.gravity_torques(q), file.gravity_torques(q), atol=1e-12)
    assert np.allclose(np.array(code.limits), np.array(file.limits), rtol=0, atol=1e-15)


def test_from_dh_refuses_what_a_file_refuses_in_the_same_words():
    with pytest.raises(rs.StaticsError, match=r"Robot\.from_dh: joints\[0\] \(j1\): `theta` is not allowed here"):
        rs.Robot.from_dh([dict(type="revolute", a=1.0, theta=0.2)])
    with pytest.raises(rs.StaticsError, match="unknown field `lenght`"):
        rs.Robot.from_dh([dict(type="revolute", lenght=1.0)])
    with pytest.raises(TypeError, match="colour"):
        rs.Robot.from_dh([dict(type="revolute", a=1.0)], colour="red")
    with pytest.raises(rs.StaticsError, match="not finite|finite"):
        rs.Robot.from_dh([dict(type="revolute", a=float("nan"))])
    with pytest.raises(rs.StaticsError, match="a set is not a value"):
        rs.Robot.from_dh([dict(type="revolute", a=1.0, com={1, 2})])


def test_from_yaml_is_the_file():
    text = (ROOT / "robots/vertical-2r.yaml").read_text()
    a, b = rs.Robot.from_yaml(text), rs.Robot.builtin("vertical-2r")
    q = q_grid(a)
    assert np.array_equal(a.torques(q, [1, 2]), b.torques(q, [1, 2]))
    wrapped = rs.Robot.from_yaml((ROOT / "robots/vertical-2r-urdf.yaml").read_text(), str(ROOT / "robots"))
    assert np.allclose(wrapped.gravity_torques(q), rs.Robot.load(str(ROOT / "robots/vertical-2r-urdf.yaml")).gravity_torques(q))
    with pytest.raises(rs.StaticsError, match="Robot.from_yaml"):
        rs.Robot.from_yaml("name: x\nconvention: dh\n")


def test_a_payload_added_by_with_is_the_per_call_payload():
    arm = rs.Robot.builtin("puma560")
    q = q_grid(arm)
    heavy = arm.with_(payload=2.5, payload_com=[0.01, -0.02, 0.05])
    assert np.allclose(heavy.gravity_torques(q), arm.gravity_torques(q, payload=2.5, payload_com=[0.01, -0.02, 0.05]), atol=1e-12)
    assert np.array_equal(arm.gravity_torques(q), rs.Robot.builtin("puma560").gravity_torques(q))  # unchanged
    # A later call replaces the payload; the others add up.
    lighter = heavy.with_(payload=1.0).with_(gravity=[0, 0, -1.62])
    assert np.allclose(lighter.gravity_torques(q) * 9.81 / 1.62, arm.gravity_torques(q, payload=1.0), atol=1e-12)


def test_base_and_tool_compose_as_transforms():
    arm = rs.Robot.builtin("ur5")
    q = q_grid(arm)
    c, s = np.cos(0.3), np.sin(0.3)
    base = np.array([[c, -s, 0, 0.2], [s, c, 0, -0.1], [0, 0, 1, 0.5], [0, 0, 0, 1]])
    tool = {"xyz": [0, 0, 0.12], "rpy": [0, np.pi / 2, 0]}
    moved = arm.with_(base=base, tool=tool)
    t = np.eye(4)
    t[:3, :3] = [[0, 0, 1], [0, 1, 0], [-1, 0, 0]]
    t[:3, 3] = [0, 0, 0.12]
    assert np.allclose(moved.fk(q), base @ arm.fk(q) @ t, atol=1e-12)
    assert np.allclose(moved.base, base)
    with pytest.raises(rs.StaticsError, match="not a rigid transform"):
        arm.with_(base=np.diag([2.0, 1, 1, 1]))


def test_per_joint_limits_and_stiffness():
    arm = rs.Robot.builtin("planar-3r")
    limited = arm.with_(tau_max=[10, 8, None], tau_min={"j1": -12}, limits={2: (-1.0, 1.0)})
    assert np.array_equal(limited.tau_max[:2], [10, 8]) and np.isnan(limited.tau_max[2])
    assert limited.tau_min[0] == -12 and limited.limits[1] == (-1.0, 1.0)
    springs = arm.with_(stiffness=[100.0, 50.0, 20.0])
    q = np.array([0.3, -0.6, 0.4])
    j = arm.jacobian(q)
    expected = j @ np.diag([1 / 100.0, 1 / 50.0, 1 / 20.0]) @ j.T
    assert np.allclose(springs.compliance(q).matrix, expected, rtol=1e-12, atol=1e-15)
    for bad, words in [
        (dict(tau_max=[1, 2]), "3 joints, 2 values given"),
        (dict(stiffness={"j9": 3.0}), "no joint 'j9'"),
        (dict(stiffness={1: -3.0}), "stiffness -3 must be positive"),
        (dict(limits={4: (0, 1)}), "joint 4 is not one of"),
        (dict(payload=-1), "not a mass"),
        (dict(payload_com=[0, 0, 1]), "without a payload"),
    ]:
        with pytest.raises(rs.StaticsError, match=words):
            arm.with_(**bad)
    with pytest.raises(TypeError, match="wheels"):
        arm.with_(wheels=4)


def test_link_lengths_of_a_table_arm():
    arm = rs.Robot.builtin("planar-3r")
    longer = arm.with_(a={1: 0.7})
    q = q_grid(arm)
    fk = longer.fk(q)
    rows = [dict(type="revolute", a=a, mass=0.0) for a in (0.7, 0.5, 0.1)]
    assert np.allclose(fk, rs.Robot.from_dh(rows, "planar").fk(q), atol=1e-15)
    # The planar tip by hand.
    c = np.cumsum(q, axis=1)
    x = 0.7 * np.cos(c[:, 0]) + 0.5 * np.cos(c[:, 1]) + 0.1 * np.cos(c[:, 2])
    assert np.allclose(fk[:, 0, 3], x, atol=1e-15)
    with pytest.warns(rs.StaticsWarning):
        urdf = rs.Robot.load(str(ROOT / "robots/ur5.urdf"))
    with pytest.raises(rs.StaticsError, match="link lengths change robots described by a DH"):
        urdf.with_(a={2: 0.5})
