"""Benchmark: full feature evaluations per second, batched NumPy path against the per-ship reference.

A full evaluation is the destination angle, the D_CPA feature and the 41-heading D_CPA trace (with
its max-D_CPA angle) of one situation against 3 ships. Both paths run in this process on the same
random situations; the figure that matters is their ratio (this machine is noisy).

    .venv/bin/python benchmarks/features.py [--situations N] [--repeats R]
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import numpy as np

from shipstudy import features as F


def situations(n: int, seed: int = 0):
    rng = np.random.default_rng(seed)
    return (rng.choice([-27, -15, -6, 0, 6, 15, 27], n).astype(float), rng.uniform(-5000, 5000, (n, 2)),
            rng.uniform(0, 360, n), rng.uniform(-5000, 5000, (n, 2)), rng.uniform(-5000, 5000, (n, 3, 2)),
            rng.uniform(0, 360, (n, 3)), np.full((n, 3), 6.0))


def time_batched(args, chunk: int) -> float:
    rudder, own, heading, dest, others, oh, ov = args
    t0 = time.perf_counter()
    for i in range(0, len(rudder), chunk):
        s = slice(i, i + chunk)
        F.observe(rudder[s], own[s], heading[s], 9.26, dest[s], others[s], oh[s], ov[s])
    return time.perf_counter() - t0


def time_compiled(args, chunk: int) -> float:
    """The school's compiled perception kernel (numba) on the same situations, one group each."""
    from shipstudy.school.perception import predicted_features

    rudder, own, heading, dest, others, oh, ov = args
    valid = np.ones(oh.shape, bool)
    predicted_features(own[:10], heading[:10], 9.26, dest[:10], np.arange(10), others[:10], oh[:10],
                       ov[:10], valid[:10])  # compile outside the timing
    t0 = time.perf_counter()
    for i in range(0, len(rudder), chunk):
        s = slice(i, i + chunk)
        n = len(rudder[s])
        predicted_features(own[s], heading[s], 9.26, dest[s], np.arange(n), others[s], oh[s], ov[s], valid[s])
    return time.perf_counter() - t0


def time_reference(args, n: int) -> float:
    rudder, own, heading, dest, others, oh, ov = args
    t0 = time.perf_counter()
    for i in range(n):
        F.observe_reference(rudder[i], own[i], heading[i], 9.26, dest[i],
                            [(tuple(others[i, j]), oh[i, j], ov[i, j]) for j in range(3)])
    return time.perf_counter() - t0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--situations", type=int, default=200_000)
    parser.add_argument("--reference", type=int, default=2_000, help="situations for the slow path")
    parser.add_argument("--chunk", type=int, default=20_000)
    parser.add_argument("--repeats", type=int, default=5)
    a = parser.parse_args()
    data = situations(a.situations)
    print(f"load average: {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    batched = [a.situations / time_batched(data, a.chunk) for _ in range(a.repeats)]
    compiled = [a.situations / time_compiled(data, a.chunk) for _ in range(a.repeats)]
    reference = [a.reference / time_reference(data, a.reference) for _ in range(a.repeats)]
    fast, jit, slow = (statistics.median(x) for x in (batched, compiled, reference))
    print(f"batched NumPy (features.observe) : {fast:12,.0f} evaluations/s (median of {a.repeats}, chunk {a.chunk})")
    print(f"compiled numba (school kernel)   : {jit:12,.0f} evaluations/s (median of {a.repeats})")
    print(f"per-ship Python (reference)      : {slow:12,.0f} evaluations/s (median of {a.repeats})")
    print(f"ratio batched / reference        : {fast / slow:12.1f} x")
    print(f"ratio compiled / reference       : {jit / slow:12.1f} x")


if __name__ == "__main__":
    main()
