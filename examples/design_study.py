"""A design study of a 6R arm on Dask: which upper-arm and forearm lengths and which shoulder
and elbow motors give the most payload everywhere in a working region?

Each design is a variant of the PUMA 560 made in code (`Robot.with_`): its upper arm (DH a2)
and forearm (DH d4) lengths and its shoulder and elbow effort limits scaled. For each one,
over a grid of joints 2, 3 and 5 (the joints gravity loads), the study computes the heaviest
object the tool can hold (`payload_capacity`, kg) and the force polytope's inscribed radius
(N: the force the tool can push with in every direction at once), then ranks the designs by
their worst-case payload. The link masses stay the PUMA's: a simplification a real study
would replace with masses that grow with length.

    python examples/design_study.py                      # 27 designs x 12^3 configurations
    python examples/design_study.py --points 4 --plot study.png
    python examples/design_study.py --scheduler tcp://host:8786   # an existing cluster

Needs the Dask extra: pip install "./python[dask]" (matplotlib for --plot).
"""

import argparse
import itertools
import time

import numpy as np

import robot_statics as rs
from robot_statics import distributed as rsd

# The PUMA 560's effort limits (N m), joints 1-6.
TAU_MAX = np.array([97.6, 186.4, 89.4, 24.2, 20.1, 21.3])


def designs():
    stock = rs.Robot.builtin("puma560").with_(tau_max=TAU_MAX)
    out = {}
    for a2, d4, motors in itertools.product((0.38, 0.4318, 0.48), (0.38, 0.4318, 0.48), (0.8, 1.0, 1.25)):
        tau = TAU_MAX.copy()
        tau[1:3] *= motors
        out[f"a2={a2:.3f} d4={d4:.3f} motors x{motors:.2f}"] = stock.with_(a={2: a2}, d={4: d4}, tau_max=tau)
    return out


def grid(points):
    """Joints 2, 3 and 5 over their working ranges; joints 1, 4 and 6 at zero (they do not
    change what gravity asks of the others, nor the capacity against it)."""
    q2 = np.radians(np.linspace(0, 60, points))
    q3 = np.radians(np.linspace(-150, -30, points))
    q5 = np.radians(np.linspace(-60, 60, points))
    mesh = np.stack(np.meshgrid(q2, q3, q5, indexing="ij"), axis=-1).reshape(-1, 3)
    q = np.zeros((mesh.shape[0], 6))
    q[:, [1, 2, 4]] = mesh
    return q


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--points", type=int, default=12, help="grid points a joint (default 12)")
    parser.add_argument("--workers", type=int, default=2, help="local worker processes (default 2)")
    parser.add_argument("--scheduler", help="address of an existing Dask scheduler instead")
    parser.add_argument("--plot", help="write a scatter of the designs to this PNG")
    parser.add_argument("--top", type=int, default=5, help="designs to print (default 5)")
    args = parser.parse_args()

    from dask.distributed import Client, LocalCluster

    if args.scheduler:
        client = Client(args.scheduler)
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    variants = designs()
    q = grid(args.points)
    start = time.perf_counter()
    summary = rsd.design_study(
        variants,
        q,
        ["payload_capacity", "inscribed_radius"],
        client,
        chunk_size=max(1, q.shape[0] // 4),
        summary=True,
        quantiles=(0.5,),
    )
    took = time.perf_counter() - start
    ranked = summary.sort_values(("payload_capacity", "min"), ascending=False)
    print(f"{len(variants)} designs x {q.shape[0]} configurations in {took:.2f} s on {len(client.nthreads())} workers")
    print(f"best {args.top} by worst-case payload (kg) over the grid:")
    for name, row in ranked.head(args.top).iterrows():
        print(
            f"  {name}: payload min {row[('payload_capacity', 'min')]:.2f} kg, median {row[('payload_capacity', 'q50')]:.2f} kg;"
            f" inscribed radius min {row[('inscribed_radius', 'min')]:.1f} N"
        )
    if args.plot:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(7, 5))
        motors = np.array([float(n.split("x")[-1]) for n in summary.index])
        points = ax.scatter(
            summary[("payload_capacity", "min")],
            summary[("inscribed_radius", "min")],
            c=motors,
            cmap="viridis",
        )
        best = list(ranked.head(3).index)
        for k, name in enumerate(best, 1):
            at = (summary.loc[name, ("payload_capacity", "min")], summary.loc[name, ("inscribed_radius", "min")])
            ax.annotate(f"#{k}", at, fontsize=9, xytext=(-14, 6), textcoords="offset points")
        key = "\n".join(f"#{k}: {name}" for k, name in enumerate(best, 1))
        ax.text(0.02, 0.98, key, transform=ax.transAxes, va="top", fontsize=8,
                bbox=dict(boxstyle="round", facecolor="white", alpha=0.85))
        ax.set_xlabel("worst-case payload over the grid (kg)")
        ax.set_ylabel("worst-case inscribed radius of the force polytope (N)")
        ax.set_title(f"PUMA 560 variants: {len(variants)} designs x {q.shape[0]} configurations")
        fig.colorbar(points, label="shoulder and elbow motor scale")
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=120)
        print(f"wrote {args.plot}")
    client.close()


if __name__ == "__main__":
    main()
