"""Throughput of rbsim.distributed against the local threaded sweep, and Dask's per-task overhead.

    PYTHONPATH=build/python /usr/bin/python3 bench/bench_dask.py [CASE]

Prints points/s for: the local sweep on 1 and 2 threads, a LocalCluster of 1 and 2 worker processes (chunks of
~1/16 of the grid), the same with one point per task, and the round trip of an empty task. Record the figures in
docs/performance.md ("Dask") with the machine and date.
"""

import os
import sys
import time

import rbsim
import rbsim.distributed as rd
from dask.distributed import Client, LocalCluster

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CASE = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "examples", "p2_spindle_pair.toml")
GRID = {"operating.inner_ring_speed": "1000:12000:40 rpm", "operating.axial_load": "50:500:25 N"}  # 1000 points


def timed(f):
    t = time.perf_counter()
    out = f()
    return time.perf_counter() - t, out


def noop(x):
    return x


def main():
    case = rbsim.load(CASE)
    n = 1000
    rbsim.sweep(case, {"operating.inner_ring_speed": "1000:2000:4 rpm"})  # warm up (databases parsed once)
    for threads in (1, 2):
        t, frame = timed(lambda: rbsim.sweep(case, GRID, threads=threads))
        print(f"local sweep, {threads} thread(s): {t:.2f} s, {n / t:.0f} points/s")
    reference = rbsim.sweep(case, GRID, threads=2)
    for workers in (1, 2):
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
        rd.sweep(case, {"operating.inner_ring_speed": "1000:2000:4 rpm"}, client=client)  # warm the workers
        t, frame = timed(lambda: rd.sweep(case, GRID, client=client))
        assert frame.equals(reference)
        print(f"dask, {workers} worker(s), chunked: {t:.2f} s, {n / t:.0f} points/s")
        t1, frame = timed(lambda: rd.sweep(case, GRID, client=client, chunk_points=1))
        print(f"dask, {workers} worker(s), 1 point per task: {t1:.2f} s, {n / t1:.0f} points/s")
        t0, _ = timed(lambda: client.gather([client.submit(noop, i, pure=False) for i in range(1000)]))
        print(f"dask, {workers} worker(s): empty task round trip {1e3 * t0 / 1000:.2f} ms per task (1000 tasks)")
        client.close()
        cluster.close()


if __name__ == "__main__":
    main()
