#!/usr/bin/env python3
"""Cross-check of coupled (<mimic>) URDF chains against Pinocchio's mimic joints.

Not part of `cargo test`: needs Pinocchio (`pip install pin numpy` in a scratch venv) and a
release build. For random coordinates within the limits and random wrenches it compares
`statics torques --no-gravity` with J^T F from Pinocchio (buildModelFromUrdf(mimic=True),
frame Jacobian in world-aligned axes at the tip), and `statics torques` with gravity against
J^T F + G on the file itself (links off the chain that coupled joints move, such as a
gripper's second finger, move in both; other joints off the chain stay at zero in both).
When the chain's links are named, also on a copy whose links off the chain are massless.

    python3 scripts/pinocchio_mimic.py robots/gripper-arm.urdf pad_b \
        base,upper,arm,forearm,finger_b,pad_b
"""
import json
import random
import re
import subprocess
import sys
import tempfile

import numpy as np
import pinocchio as pin

STATICS = "target/release/statics"
NAMES = ["fx", "fy", "fz", "mx", "my", "mz"]


def without_masses_off(src, dst, chain_links):
    text = open(src).read()

    def strip(m):
        return m.group(0) if m.group(1) in chain_links else re.sub(r"<inertial>.*?</inertial>", "", m.group(0), flags=re.S)

    open(dst, "w").write(re.sub(r'<link name="([^"]+)"[^>]*?(?:/>|>.*?</link>)', strip, text, flags=re.S))


def worst_difference(path, tip, seed, gravity):
    model = pin.buildModelFromUrdf(path, mimic=True)
    data = model.createData()
    info = json.loads(subprocess.run([STATICS, "check", "--robot", path, "--tip", tip, "--format", "json"],
                                     capture_output=True, text=True, check=True).stdout)
    rng = random.Random(seed)
    worst = 0.0
    for _ in range(20):
        shown = [rng.uniform(*(j["limits"] or (-170, 170))) for j in info["joints"]]
        q = pin.neutral(model)
        for j, v in zip(info["joints"], shown):
            q[model.joints[model.getJointId(j["name"])].idx_q] = np.radians(v) if j["type"] == "revolute" else v
        wrench = [rng.uniform(-10, 10) for _ in range(6)]
        pin.computeJointJacobians(model, data, q)
        pin.framesForwardKinematics(model, data, q)
        jac = pin.getFrameJacobian(model, data, model.getFrameId(tip), pin.LOCAL_WORLD_ALIGNED)
        tau = jac.T @ np.array(wrench)
        if gravity:
            tau = tau + pin.computeGeneralizedGravity(model, data, q)
        args = [STATICS, "torques", "--robot", path, "--tip", tip, "--q", ",".join(map(str, shown)),
                "--force", ",".join(f"{k}={v}" for k, v in zip(NAMES, wrench)), "--format", "json"]
        if not gravity:
            args.append("--no-gravity")
        got = json.loads(subprocess.run(args, capture_output=True, text=True, check=True).stdout)
        for k, j in enumerate(info["joints"]):
            want = tau[model.joints[model.getJointId(j["name"])].idx_v]
            worst = max(worst, abs(got[f"tau{k + 1}"] - want))
    return worst


def main():
    path, tip = sys.argv[1], sys.argv[2]
    print(f"J^T F: largest difference {worst_difference(path, tip, 1, False):.3g}")
    print(f"J^T F + G: largest difference {worst_difference(path, tip, 3, True):.3g}")
    if len(sys.argv) > 3:
        with tempfile.TemporaryDirectory() as d:
            copy = f"{d}/chain-masses-only.urdf"
            without_masses_off(path, copy, set(sys.argv[3].split(",")))
            print(f"J^T F + G, chain masses only: largest difference {worst_difference(copy, tip, 2, True):.3g}")


if __name__ == "__main__":
    main()
