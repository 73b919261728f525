"""How robot_statics.distributed scales on this machine: docs/scaling.md's numbers.

    python scripts/scaling.py                 # the defaults of docs/scaling.md
    python scripts/scaling.py --rows 1000000  # a quicker run

1. Speed-up: one design's force-polytope study (CPU-bound, about 15 us a row) on one worker
   process, then on two (one thread each, RAYON_NUM_THREADS=1 so the engine's own threads do
   not double up).
2. Overhead: a payload-capacity study of --rows configurations made in the workers (a dask
   random array), on two worker processes, against the same work in this process (the same
   random numbers made by numpy, then one batched call on two threads), for several chunk sizes.

Needs the Dask extra: pip install "./python[dask]".
"""

import argparse
import os
import time

import numpy as np

import robot_statics as rs
from robot_statics import distributed as rsd

TAU_MAX = [97.6, 186.4, 89.4, 24.2, 20.1, 21.3]


def cluster(workers):
    from dask.distributed import Client, LocalCluster

    c = LocalCluster(
        n_workers=workers,
        threads_per_worker=1,
        processes=True,
        dashboard_address=None,
        env={"RAYON_NUM_THREADS": "1"},
        silence_logs=40,
    )
    return c, Client(c)


def timed(f, repeat=3):
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        f()
        best = min(best, time.perf_counter() - start)
    return best


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--rows", type=int, default=10_000_000, help="configurations of the overhead study")
    parser.add_argument("--polytope-rows", type=int, default=100_000, help="configurations of the speed-up study")
    parser.add_argument("--chunks", default="100000,500000,2000000", help="chunk sizes (rows a task) to try")
    args = parser.parse_args()
    import dask.array as da

    arm = rs.Robot.builtin("puma560").with_(tau_max=TAU_MAX)
    print(f"machine: {os.cpu_count()} cores; robot_statics {rs.__version__}")

    q = np.random.default_rng(1).uniform(-0.7, 0.7, (args.polytope_rows, 6))
    times = {}
    for workers in (1, 2):
        c, client = cluster(workers)
        # A first small study starts the workers' imports.
        rsd.design_study({"stock": arm}, q[:100], ["inscribed_radius"], client)
        times[workers] = timed(
            lambda: rsd.design_study({"stock": arm}, q, ["inscribed_radius"], client, chunk_size=5_000), repeat=2
        )
        client.close()
        c.close()
        print(f"polytope study, {args.polytope_rows} rows, {workers} worker(s): {times[workers]:.2f} s")
    print(f"speed-up with 2 workers: {times[1] / times[2]:.2f}x")

    n = args.rows
    step = 1_000_000

    def in_process():
        # The same work in one process: make the configurations, then the batched call on
        # two threads, a million rows at a time (as the study's chunks do, memory bounded).
        rng = np.random.default_rng(2)
        out = np.empty(n)
        for start in range(0, n, step):
            rows = min(step, n - start)
            block = rng.uniform(-0.7, 0.7, (rows, 6))
            out[start : start + rows] = rsd.payload_values(arm, block)
        return out

    here = timed(in_process, repeat=2)
    print(f"payload study in this process, {n} rows: {here:.2f} s ({1e9 * here / n:.0f} ns a row)")
    c, client = cluster(2)
    rsd.design_study({"stock": arm}, q[:100], ["payload_capacity"], client)
    for chunk in [int(x) for x in args.chunks.split(",")]:
        configurations = da.random.default_rng(2).uniform(-0.7, 0.7, size=(n, 6), chunks=(chunk, 6))
        took = timed(
            lambda: rsd.design_study({"stock": arm}, configurations, ["payload_capacity"], client, chunk_size=chunk),
            repeat=2,
        )
        tasks = -(-n // chunk)
        print(
            f"payload study on 2 workers, chunks of {chunk} ({tasks} tasks): {took:.2f} s, "
            f"{took / here:.2f}x in-process, {1e3 * max(0.0, took - here) / tasks:.1f} ms overhead a task"
        )
    client.close()
    c.close()


if __name__ == "__main__":
    main()
