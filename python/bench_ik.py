"""Inverse kinematics side by side: robot_statics against EAIK (a benchmark, not a test).

    pip install eaik numpy     # beside robot_statics, in a scratch venv
    python python/bench_ik.py [--robots ur5,puma560] [--n 100000]

(It hides its own folder, which holds the package's sources without the compiled module:
with an editable install, `maturin develop`, run a copy from elsewhere.)

EAIK gets each arm's joint axes as robot_statics sees them at q = 0 (the Jacobian's angular
rows are the axes h_i, its linear rows give a point on each). Random poses are made by EAIK's
own forward kinematics; before any time is reported, both solution sets of the first 200
poses are compared (every EAIK solution found by robot_statics and the other way round,
least-squares answers dropped), so a row never times a wrong answer. Times are the best of
--repeat runs.
"""

import argparse
import os
import platform
import sys
import time

sys.path = [p for p in sys.path if os.path.abspath(p or ".") != os.path.dirname(os.path.abspath(__file__))]

import numpy as np  # noqa: E402
import robot_statics as rs  # noqa: E402
from eaik.IK_HP import HPRobot  # noqa: E402


def best(f, repeat):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times)


def pose_vector(t):
    r = t[..., :3, :3]
    yaw = np.arctan2(r[..., 1, 0], r[..., 0, 0])
    pitch = np.arctan2(-r[..., 2, 0], np.hypot(r[..., 0, 0], r[..., 1, 0]))
    roll = np.arctan2(r[..., 2, 1], r[..., 2, 2])
    return np.concatenate([t[..., :3, 3], np.stack([roll, pitch, yaw], -1)], -1)


def peer(arm):
    """EAIK's robot from the arm's axes at q = 0, and the tool rotation at q = 0 (EAIK's end
    frame is the base's orientation there)."""
    jac = arm.jacobian(np.zeros(6))
    t0 = arm.fk(np.zeros(6))
    h = jac[3:].T
    points = [t0[:3, 3] + np.cross(h[i], jac[:3, i]) for i in range(6)]
    p = np.array([points[0]] + [points[i + 1] - points[i] for i in range(5)] + [t0[:3, 3] - points[5]])
    return HPRobot(h, p), t0[:3, :3]


def wrapped(a, b):
    d = np.mod(a - b + np.pi, 2 * np.pi) - np.pi
    return np.abs(d).max()


def agree(arm, theirs, ours_poses, their_poses, k):
    for p, t in zip(ours_poses[:k], their_poses[:k]):
        mine = arm.ik(p)
        sol = theirs.IK(t)
        exact = [q for q, ls in zip(sol.Q, sol.is_LS) if not ls]
        for q in exact:
            if not any(wrapped(q, m) < 1e-6 for m in mine):
                raise SystemExit(f"{arm.name}: EAIK's solution {q} is missing")
        for m in mine:
            if not any(wrapped(q, m) < 1e-6 for q in exact):
                raise SystemExit(f"{arm.name}: solution {m} is not EAIK's")


def rows(name, n, repeat):
    arm = rs.Robot.builtin(name)
    theirs, r0 = peer(arm)
    rng = np.random.default_rng(20261222)
    q = rng.uniform(-np.pi, np.pi, (n, 6))
    if any(lo is not None for lo, _ in arm.limits):
        # Limits opened: EAIK knows none.
        arm = arm.with_(limits=[None] * arm.dof)
    their_poses = np.array([theirs.fwdKin(x) for x in q])
    ours_t = their_poses.copy()
    ours_t[:, :3, :3] = their_poses[:, :3, :3] @ r0
    poses = pose_vector(ours_t)
    agree(arm, theirs, poses, their_poses, 200)
    single = poses[:2000]
    out = []

    def ours_one():
        for p in single:
            arm.ik(p)

    def theirs_one():
        for t in their_poses[:2000]:
            theirs.IK(t)

    out.append(("every solution of one pose, a call each", "2,000 poses",
                best(ours_one, repeat) / len(single) * 1e6, best(theirs_one, repeat) / len(single) * 1e6, "us"))
    out.append(("every solution of each pose, one batch call", f"{n:,} poses",
                best(lambda: arm.ik(poses, all=True), repeat), best(lambda: theirs.IK_batched(list(their_poses)), repeat), "s"))
    out.append(("a path: the chosen solution per pose (no peer call)", f"{n:,} poses",
                best(lambda: arm.ik(poses, errors="nan"), repeat), float("nan"), "s"))
    return arm, out


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--robots", default="ur5,puma560")
    p.add_argument("--n", type=int, default=100_000)
    p.add_argument("--repeat", type=int, default=3)
    args = p.parse_args()
    print(f"robot_statics {rs.__version__}, {os.cpu_count()} cores, {platform.processor() or platform.machine()}, "
          f"Python {platform.python_version()}")
    print()
    print("| arm | what | size | robot_statics | EAIK | EAIK / statics |")
    print("|---|---|---|---|---|---|")
    for name in args.robots.split(","):
        arm, out = rows(name, args.n, args.repeat)
        for what, size, ours, theirs, unit in out:
            ratio = f"{theirs / ours:.2f}x" if theirs == theirs else ""
            peer_time = f"{theirs:.4g} {unit}" if theirs == theirs else ""
            print(f"| {name} | {what} | {size} | {ours:.4g} {unit} | {peer_time} | {ratio} |")


if __name__ == "__main__":
    main()
