"""Side-by-side timings of robot_statics and its peers on one arm (a benchmark, not a test).

    python python/bench.py MODEL.urdf --tip LINK [--n 1000000]

Needs robot_statics, numpy and pinocchio (`pin` on PyPI); pycapacity for the polytope
rows, which are skipped without it. scripts/bench_python.sh builds a venv with all of them.
Every peer answers the same configurations, and the answers are compared before any time
is reported, so a row is never a timing of a wrong answer. Times are the best of --repeat
runs, in seconds for a batch and microseconds for one call.
"""

import argparse
import os
import platform
import time

import sys

# This file sits beside the package's sources, which have no compiled module: import the
# installed package instead.
sys.path = [p for p in sys.path if os.path.abspath(p or ".") != os.path.dirname(os.path.abspath(__file__))]

import numpy as np  # noqa: E402
import robot_statics as rs  # noqa: E402


def best(f, repeat):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times)


def random_configurations(arm, n, seed=0):
    """n configurations uniform within the joint limits (within +-pi where a joint has none)."""
    rng = np.random.default_rng(seed)
    lo, hi = arm_limits(arm)
    return lo + (hi - lo) * rng.random((n, arm.dof))


def arm_limits(arm):
    lo = np.full(arm.dof, -np.pi)
    hi = np.full(arm.dof, np.pi)
    for i, (a, b) in enumerate(arm.limits):
        if a is not None:
            lo[i], hi[i] = a, b
    return lo, hi


def pinocchio_model(path, arm):
    """The URDF in Pinocchio, every joint outside the arm's chain locked at zero, and the
    indices that put the arm's q into Pinocchio's."""
    import pinocchio as pin

    full = pin.buildModelFromUrdf(path)
    keep = set(arm.joint_names)
    lock = [j for j in range(1, full.njoints) if full.names[j] not in keep]
    model = pin.buildReducedModel(full, lock, pin.neutral(full)) if lock else full
    index = [model.idx_qs[model.getJointId(name)] for name in arm.joint_names]
    if model.nq != arm.dof:
        raise SystemExit(f"pinocchio's reduced model has nq = {model.nq}, the arm {arm.dof}")
    return model, index


def to_pinocchio(Q, index):
    P = np.empty_like(Q)
    P[:, index] = Q
    return P


def gravity_rows(args, arm, out):
    import pinocchio as pin

    model, index = pinocchio_model(args.model, arm)
    data = model.createData()
    Q = random_configurations(arm, args.n)
    P = to_pinocchio(Q, index)

    G = arm.gravity_torques(Q)
    loop_n = min(args.n, 100_000)
    ref = np.array([pin.computeGeneralizedGravity(model, data, P[k]) for k in range(1000)])
    err = np.abs(ref[:, index] - G[:1000]).max()
    if err > 1e-9 * max(1.0, np.abs(ref).max()):
        raise SystemExit(f"gravity disagrees with pinocchio by {err}")

    t_statics = best(lambda: arm.gravity_torques(Q), args.repeat)

    def loop():
        for k in range(loop_n):
            pin.computeGeneralizedGravity(model, data, P[k])

    t_loop = best(loop, max(1, args.repeat // 2)) * args.n / loop_n

    pool = pin.ModelPool(model, 2)
    PT = np.asfortranarray(P.T)
    zeros = np.zeros((model.nv, args.n), order="F")
    tau = np.zeros((model.nv, args.n), order="F")
    pin.rneaInParallel(2, pool, PT, zeros, zeros, tau)
    err = np.abs(tau.T[:, index] - G).max()
    if err > 1e-9 * max(1.0, np.abs(tau).max()):
        raise SystemExit(f"rneaInParallel disagrees by {err}")
    t_par = best(lambda: pin.rneaInParallel(2, pool, PT, zeros, zeros, tau), args.repeat)

    W = np.random.default_rng(1).normal(size=(args.n, len(arm.components)))
    t_torques = best(lambda: arm.torques(Q, W), args.repeat)

    q1 = Q[0].copy()
    p1 = P[0].copy()
    calls = 100_000
    t_one = best(lambda: [arm.gravity_torques(q1) for _ in range(calls)], 3) / calls
    t_pin_one = best(lambda: [pin.computeGeneralizedGravity(model, data, p1) for _ in range(calls)], 3) / calls

    n = f"{args.n:,}"
    out.append(("gravity, batch", f"{n} rows", t_statics, "python loop over computeGeneralizedGravity", t_loop, "s"))
    out.append(("gravity, batch", f"{n} rows", t_statics, "rneaInParallel(2), v = a = 0", t_par, "s"))
    out.append(("gravity, one call", "1 row", t_one * 1e6, "computeGeneralizedGravity", t_pin_one * 1e6, "us"))
    out.append(("torques with a wrench per row", f"{n} rows", t_torques, "gravity-only batch (statics)", t_statics, "s"))


def polytope_rows(args, arm, out):
    try:
        import pycapacity.robot as pyc
    except ImportError:
        print("pycapacity is not installed: no polytope rows")
        return
    if not hasattr(arm, "force_polytope"):
        return
    tau_max = arm.tau_max
    Q = random_configurations(arm, args.polytopes, seed=2)
    comps = ["fx", "fy", "fz"]
    rows = [arm.components.index(c) for c in comps]
    J = arm.jacobian(Q)[:, rows, :]
    G = arm.gravity_torques(Q)

    def ours():
        for q in Q:
            arm.force_polytope(q, components=comps)

    # pycapacity takes the bounds on J^T F: tau_max - G and -tau_max - G; faces asked for,
    # as robot_statics always gives them (and computes J and G itself).
    faces = {"calculate_faces": True}

    def theirs():
        for k in range(len(Q)):
            pyc.force_polytope(J[k], tau_max - G[k], -tau_max - G[k], options=faces)

    t_ours = best(ours, 3) / len(Q)
    t_theirs = best(theirs, 2) / len(Q)
    ours_vol = arm.force_polytope(Q[0], components=comps).volume
    poly = pyc.force_polytope(J[0], tau_max - G[0], -tau_max - G[0])
    from scipy.spatial import ConvexHull

    their_vol = ConvexHull(poly.vertices.T).volume
    if abs(ours_vol - their_vol) > 1e-6 * their_vol:
        raise SystemExit(f"polytope volumes disagree: {ours_vol} vs pycapacity {their_vol}")
    out.append(("force polytope (fx, fy, fz)", "1 pose", t_ours * 1e6, "pycapacity force_polytope", t_theirs * 1e6, "us"))


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("model")
    p.add_argument("--tip")
    p.add_argument("--n", type=int, default=1_000_000)
    p.add_argument("--polytopes", type=int, default=200)
    p.add_argument("--repeat", type=int, default=5)
    args = p.parse_args()
    arm = rs.Robot.load(args.model, tip=args.tip)
    out = []
    gravity_rows(args, arm, out)
    polytope_rows(args, arm, out)
    print(f"robot_statics {rs.__version__}, {arm.name} ({arm.dof} joints), {os.cpu_count()} cores, "
          f"{platform.processor() or platform.machine()}, Python {platform.python_version()}")
    print()
    print("| what | size | robot_statics | peer | peer time | peer / statics |")
    print("|---|---|---|---|---|---|")
    for what, size, ours, peer, theirs, unit in out:
        print(f"| {what} | {size} | {ours:.4g} {unit} | {peer} | {theirs:.4g} {unit} | {theirs / ours:.2f}x |")


if __name__ == "__main__":
    main()
