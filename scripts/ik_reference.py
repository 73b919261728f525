"""Writes tests/data/ik_reference.json: random poses of four 6R arms with their complete
inverse kinematics solution sets from EAIK, an independent subproblem-decomposition solver,
for tests/ik_analytic.rs. Run in a scratch venv (the project's build and tests never need it):

    python3 -m venv /tmp/peers && /tmp/peers/bin/pip install eaik numpy
    cargo build --release
    /tmp/peers/bin/python scripts/ik_reference.py target/release/statics tests/data/ik_reference.json

Each arm's axes are read from statics at q = 0 (the Jacobian's angular rows are the axis
directions h_i; its linear rows h_i x (t - p_i) give a point p_i = t + h_i x v_i of each axis),
handed to EAIK as its H and P; the poses are EAIK's own forward kinematics of random joint
values, stored in statics' convention (tool rotation at q = 0 applied), with every solution
EAIK finds exactly (least-squares answers dropped).
"""

import json
import math
import subprocess
import sys

import numpy as np
from eaik.IK_HP import HPRobot

ROBOTS = ["ur5", "puma560", "robots/kr6-like.yaml", "robots/irb120-like.yaml"]
POSES = 25


def rpy_matrix(roll, pitch, yaw):
    cr, sr, cp, sp, cy, sy = (math.cos(roll), math.sin(roll), math.cos(pitch),
                              math.sin(pitch), math.cos(yaw), math.sin(yaw))
    return np.array([
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ])


def statics_json(binary, *args):
    out = subprocess.run([binary, *args, "--format", "json"], capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def main(binary, path):
    rng = np.random.default_rng(20251222)
    cases = []
    for robot in ROBOTS:
        zeros = ",".join(["0"] * 6)
        jac = np.array(statics_json(binary, "jacobian", "--robot", robot, "--q", zeros, "--rad")["jacobian"])
        fk = statics_json(binary, "fk", "--robot", robot, "--q", zeros, "--rad")
        t0 = np.array([fk["x"], fk["y"], fk["z"]])
        r0 = rpy_matrix(*(fk[k] for k in ("roll", "pitch", "yaw")))  # --rad: radians
        h = jac[3:].T
        points = [t0 + np.cross(h[i], jac[:3, i]) for i in range(6)]
        p = np.array([points[0]] + [points[i + 1] - points[i] for i in range(5)] + [t0 - points[5]])
        arm = HPRobot(h, p)
        poses = []
        for _ in range(POSES):
            q0 = rng.uniform(-math.pi, math.pi, 6)
            pose = arm.fwdKin(q0)
            sol = arm.IK(pose)
            exact = [list(map(float, q)) for q, ls in zip(sol.Q, sol.is_LS) if not ls]
            ours = np.eye(4)
            ours[:3, :3] = pose[:3, :3] @ r0
            ours[:3, 3] = pose[:3, 3]
            poses.append({"pose": ours.flatten().tolist(), "q0": q0.tolist(), "solutions": exact})
        cases.append({"robot": robot, "poses": poses})
    with open(path, "w") as f:
        json.dump({"solver": "EAIK (eaik on PyPI)", "robots": cases}, f)
        f.write("\n")


if __name__ == "__main__":
    main(*sys.argv[1:3])
