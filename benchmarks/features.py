"""Benchmark: full feature evaluations per second, compiled kernel against the NumPy path and the reference.

A full evaluation is the destination angle, the D_CPA feature and the 41-heading D_CPA trace (with
its max-D_CPA angle) of one situation against 3 ships. The three paths run in this process on the
same random situations: the compiled kernel (:func:`shipstudy.features_compiled.observe_fast`, what the
transition sampler and the students' perception run), the batched NumPy path
(:func:`shipstudy.features.observe`) and the plain-Python per-ship reference
(:func:`shipstudy.features.observe_reference`); the figures that matter are their ratios (this
machine is noisy). The compiled kernel's features are checked against the NumPy path's first.

    .venv/bin/python benchmarks/features.py [--situations N] [--reference N] [--repeats R]
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import numpy as np
from record import Record, num  # benchmarks/record.py, beside this file

from shipstudy import features, features_compiled


def situations(n: int, seed: int = 0):
    rng = np.random.default_rng(seed)
    return (rng.choice([-27, -15, -6, 0, 6, 15, 27], n).astype(float), rng.uniform(-5000, 5000, (n, 2)),
            rng.uniform(0, 360, n), rng.uniform(-5000, 5000, (n, 2)), rng.uniform(-5000, 5000, (n, 3, 2)),
            rng.uniform(0, 360, (n, 3)), np.full((n, 3), 6.0))


def time_chunked(observe, args, chunk: int) -> float:
    """Seconds for ``observe`` (features.observe or features_compiled.observe_fast) over all situations."""
    rudder, own, heading, dest, others, oh, ov = args
    t0 = time.perf_counter()
    for i in range(0, len(rudder), chunk):
        s = slice(i, i + chunk)
        observe(rudder[s], own[s], heading[s], 9.26, dest[s], others[s], oh[s], ov[s])
    return time.perf_counter() - t0


def time_reference(args, n: int) -> float:
    rudder, own, heading, dest, others, oh, ov = args
    t0 = time.perf_counter()
    for i in range(n):
        features.observe_reference(rudder[i], own[i], heading[i], 9.26, dest[i],
                            [(tuple(others[i, j]), oh[i, j], ov[i, j]) for j in range(3)])
    return time.perf_counter() - t0


def check(args, n: int = 2000) -> None:
    """The compiled kernel gives the NumPy path's features (max-D_CPA angle exactly)."""
    head = tuple(a[:n] for a in args)
    fast = features_compiled.observe_fast(*head[:3], 9.26, *head[3:])  # also compiles outside the timing
    ref = features.observe(*head[:3], 9.26, *head[3:])
    assert (fast[:, 3] == ref[:, 3]).all() and np.allclose(fast, ref, rtol=0, atol=1e-9)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--situations", type=int, default=200_000)
    parser.add_argument("--reference", type=int, default=2_000, help="situations for the slow path")
    parser.add_argument("--chunk", type=int, default=20_000)
    parser.add_argument("--repeats", type=int, default=5)
    a = parser.parse_args()
    record = Record("features", "the features")
    data = situations(a.situations)
    check(data)
    print(f"load average: {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    compiled = [a.situations / time_chunked(features_compiled.observe_fast, data, a.chunk) for _ in range(a.repeats)]
    batched = [a.situations / time_chunked(features.observe, data, a.chunk) for _ in range(a.repeats)]
    reference = [a.reference / time_reference(data, a.reference) for _ in range(a.repeats)]
    jit, fast, slow = (statistics.median(x) for x in (compiled, batched, reference))
    print(f"compiled kernel (features_compiled.observe_fast) : {jit:12,.0f} evaluations/s "
          f"(median of {a.repeats}, chunk {a.chunk})")
    print(f"batched NumPy (features.observe)       : {fast:12,.0f} evaluations/s "
          f"(median of {a.repeats}, chunk {a.chunk})")
    print(f"per-ship Python (reference)            : {slow:12,.0f} evaluations/s (median of {a.repeats})")
    print(f"ratio compiled / NumPy                 : {jit / fast:12.1f} x")
    print(f"ratio compiled / reference             : {jit / slow:12.1f} x")
    print(f"ratio NumPy / reference                : {fast / slow:12.1f} x")
    record.row("full feature evaluations (3 ships, the 41-heading D_CPA trace), compiled kernel",
               f"{num(jit)} evaluations/s", f"batched NumPy: {num(fast)}; per-ship Python: {num(slow)}",
               f"{jit / fast:.1f}×; {jit / slow:.0f}×")
    record.write()


if __name__ == "__main__":
    main()
