#!/usr/bin/env python3
"""Writes MuJoCo (MJCF) models of two built-in arms from their standard DH tables (the same
numbers as robots/ur5.yaml and robots/puma560.yaml), in two styles that real models use:

    python3 scripts/dh_to_mjcf.py ur5 > robots/ur5.xml
    python3 scripts/dh_to_mjcf.py puma560 > robots/puma560.xml

ur5.xml is laid out as MuJoCo Menagerie's arms are: radians, a default class with the joint
axis and range, bodies with childclass, orientations as quaternions, a tool0 site at the
flange. puma560.xml uses MJCF's default angle unit (degrees), orientations as axis-angle,
joint ranges in degrees and the defaults in an included file.

Frames: body i is DH frame i-1 turned by q_i (hinge about its z axis at its origin), so body
i+1 sits at Tz(d_i) Tx(a_i) Rx(alpha_i) in body i, and link i's centre of mass (given in DH
frame i) is moved into body i by that same transform."""
import math
import sys

ARMS = {
    "ur5": dict(
        names=["shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"],
        bodies=["shoulder_link", "upper_arm_link", "forearm_link", "wrist_1_link", "wrist_2_link", "wrist_3_link"],
        a=[0, -0.425, -0.39225, 0, 0, 0],
        d=[0.089159, 0, 0, 0.10915, 0.09465, 0.0823],
        alpha=[90, 0, 0, 90, -90, 0],
        mass=[3.7, 8.393, 2.275, 1.219, 1.219, 0.1879],
        com=[[0, -0.02561, 0.00193], [0.2125, 0, 0.11336], [0.15, 0, 0.0265],
             [0, -0.0018, 0.01634], [0, 0.0018, 0.01634], [0, 0, -0.001159]],
        limits=[[-360, 360]] * 6,
    ),
    "puma560": dict(
        names=["j1", "j2", "j3", "j4", "j5", "j6"],
        bodies=["link1", "link2", "link3", "link4", "link5", "link6"],
        a=[0, 0.4318, 0.0203, 0, 0, 0],
        d=[0, 0, 0.15005, 0.4318, 0, 0],
        alpha=[90, 0, -90, 90, -90, 0],
        mass=[0, 17.4, 4.8, 0.82, 0.34, 0.09],
        com=[[0, 0, 0], [-0.3638, 0.006, 0.2275], [-0.0203, -0.0141, 0.070],
             [0, 0.019, 0], [0, 0, 0], [0, 0, 0.032]],
        limits=[[-160, 160], [-45, 225], [-225, 45], [-110, 170], [-100, 100], [-266, 266]],
    ),
}


def trail(arm, i, p):
    """Tz(d_i) Tx(a_i) Rx(alpha_i) applied to point p."""
    x, y, z = p
    al = math.radians(arm["alpha"][i])
    c, s = math.cos(al), math.sin(al)
    y, z = c * y - s * z, s * y + c * z
    return [x + arm["a"][i], y, z + arm["d"][i]]


def num(v):
    v = round(v, 12)
    return "0" if abs(v) < 1e-15 else repr(v)


def vec(p):
    return " ".join(num(v) for v in p)


def offset(arm, i):
    """Where body i+1 sits in body i (or body 0 in the world): position and Rx(alpha_i)."""
    if i < 0:
        return [0, 0, 0], 0.0
    return [arm["a"][i], 0, arm["d"][i]], arm["alpha"][i]


def ur5(arm):
    out = ['<mujoco model="ur5">',
           "  <!-- Universal Robots UR5 (CB-series) from the manufacturer's published DH and mass",
           "       tables, written for statics by scripts/dh_to_mjcf.py; compare robots/ur5.yaml. -->",
           '  <compiler angle="radian"/>',
           "  <default>",
           '    <default class="ur5">',
           f'      <joint axis="0 0 1" range="{num(-2 * math.pi)} {num(2 * math.pi)}"/>',
           '      <site size="0.01"/>',
           "    </default>",
           "  </default>",
           "  <worldbody>",
           '    <body name="base" childclass="ur5">',
           '      <inertial pos="0 0 0" mass="4" diaginertia="0.0044 0.0044 0.0072"/>']
    indent = "      "
    for i in range(6):
        pos, al = offset(arm, i - 1)
        h = math.radians(al) / 2
        quat = f' quat="{num(math.cos(h))} {num(math.sin(h))} 0 0"' if al else ""
        out.append(f'{indent}<body name="{arm["bodies"][i]}" pos="{vec(pos)}"{quat}>')
        out.append(f'{indent}  <joint name="{arm["names"][i]}_joint"/>')
        out.append(f'{indent}  <inertial pos="{vec(trail(arm, i, arm["com"][i]))}" mass="{arm["mass"][i]}" diaginertia="0.001 0.001 0.001"/>')
        indent += "  "
    pos, al = offset(arm, 5)
    h = math.radians(al) / 2
    out.append(f'{indent}<site name="tool0" pos="{vec(pos)}" quat="{num(math.cos(h))} {num(math.sin(h))} 0 0"/>')
    for _ in range(7):
        indent = indent[:-2]
        out.append(f"{indent}</body>")
    out += ["  </worldbody>", "</mujoco>"]
    return out


def puma560(arm):
    out = ['<mujoco model="puma560">',
           "  <!-- Unimation PUMA 560 from the standard DH table and link masses of robots/puma560.yaml",
           "       (Corke's toolbox model after Armstrong, Khatib and Burdick 1986), written for statics",
           "       by scripts/dh_to_mjcf.py. Angles in degrees, MJCF's default. -->",
           '  <include file="puma560-defaults.xml"/>',
           "  <worldbody>"]
    indent = "    "
    for i in range(6):
        pos, al = offset(arm, i - 1)
        rot = f' axisangle="1 0 0 {num(al)}"' if al else ""
        out.append(f'{indent}<body name="{arm["bodies"][i]}" pos="{vec(pos)}"{rot}>')
        lo, hi = arm["limits"][i]
        out.append(f'{indent}  <joint name="{arm["names"][i]}" range="{lo} {hi}"/>')
        if arm["mass"][i] > 0:
            out.append(f'{indent}  <inertial pos="{vec(trail(arm, i, arm["com"][i]))}" mass="{arm["mass"][i]}" diaginertia="0.01 0.01 0.01"/>')
        indent += "  "
    for _ in range(6):
        indent = indent[:-2]
        out.append(f"{indent}</body>")
    out += ["  </worldbody>", "</mujoco>"]
    return out


if __name__ == "__main__":
    which = sys.argv[1]
    lines = {"ur5": ur5, "puma560": puma560}[which](ARMS[which])
    print("\n".join(lines))
