"""Benchmark of the transition estimation (thesis §4.2.4): samples per second, fast against reference.

Measured in one run, on this machine as it is (other processes may share the cores: the load
average is printed before and after):

1. a full-budget estimate (20 million samples by default, the full profile's), its wall time,
   CPU time and the process's peak resident memory (``ru_maxrss``, imports included);
2. the fast estimator's rate on a smaller budget (median of repeats), one thread and all threads;
3. the per-sample reference (:func:`shipstudy.mdp.transitions.reference_estimate`: the foundation's
   random encounter, a one-situation ``World``, ``world.step`` and ``world.observe`` per sample),
   median of repeats, and the ratio of the rates;
4. with ``--audit``, the coverage of the plain and the stratified designs at the full budget
   (:func:`shipstudy.mdp.coverage.compare_designs`).

    .venv/bin/python benchmarks/transitions.py [--samples N] [--rate-samples N] [--audit]
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import time

import numba
import pandas as pd
from record import Record, num  # benchmarks/record.py, beside this file

from shipstudy import config
from shipstudy.mdp import coverage, sampling, transitions


def timed(fn, *args, **kwargs) -> tuple[float, float, object]:
    """``(wall seconds, CPU seconds of the process, result)`` of one call."""
    t0, c0 = time.perf_counter(), time.process_time()
    out = fn(*args, **kwargs)
    return time.perf_counter() - t0, time.process_time() - c0, out


def load() -> str:
    one, five, _ = os.getloadavg()
    return f"load average {one:.2f} (1 min) {five:.2f} (5 min) on {os.cpu_count()} cores"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=config.profile("full").n_transition_samples)
    parser.add_argument("--rate-samples", type=int, default=2_000_000)
    parser.add_argument("--reference", type=int, default=2_000, help="samples for the slow path")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--audit", action="store_true", help="also compare designs at --samples")
    a = parser.parse_args()
    record = Record("transitions", "the transition estimate")
    threads = numba.config.NUMBA_NUM_THREADS
    transitions.count_transitions(sampling.BLOCK_SIZE, a.seed, progress=False)  # compile / load the kernel cache
    print(f"before: {load()}; numba: {threads} threads, {numba.threading_layer()} layer")

    wall, cpu, counts = timed(transitions.count_transitions, a.samples, a.seed, progress=False)
    rss_gb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024**2
    print(f"full estimate   : {a.samples:,} samples in {wall:.1f} s wall, {cpu:.1f} s CPU "
          f"({a.samples / wall:,.0f} samples/s); peak RSS of the process {rss_gb:.2f} GB; "
          f"{len(transitions.unsampled_pairs(counts))} pairs never sampled")

    rates = {}
    for n_workers in sorted({1, threads}):
        runs = [timed(transitions.count_transitions, a.rate_samples, a.seed + 1 + r, n_workers=n_workers,
                      progress=False) for r in range(a.repeats)]
        rates[n_workers] = statistics.median(a.rate_samples / w for w, _, _ in runs)
        cpu_rate = statistics.median(a.rate_samples / c for _, c, _ in runs)
        print(f"fast, {n_workers} thread(s): {rates[n_workers]:12,.0f} samples/s wall, "
              f"{cpu_rate:12,.0f} samples per CPU-second (median of {a.repeats} x {a.rate_samples:,})")
    slow = statistics.median(a.reference / timed(transitions.reference_estimate, a.reference, a.seed + r)[0]
                             for r in range(a.repeats))
    fast = rates[threads]
    print(f"reference       : {slow:12,.0f} samples/s (median of {a.repeats} x {a.reference:,})")
    print(f"ratio           : {fast / slow:12.0f} x (fast, {threads} threads, over reference)")
    print(f"20 M at the fast rate: {20e6 / fast:.1f} s; at the reference rate: {20e6 / slow / 60:.0f} min")
    record.row(f"estimating `P`, {num(a.samples)} random one-second steps", f"{wall:.1f} s wall, {cpu:.1f} s CPU; "
               f"peak {rss_gb:.2f} GB", "", "", "")
    record.row(f"the sampler's rate, {threads} thread(s)", f"{num(fast)} samples/s",
               f"the per-sample reference (`World.step`, `observe`): {num(slow)}", f"{fast / slow:.0f}×")

    if a.audit:
        table, _ = coverage.compare_designs(a.samples, a.seed, progress=False)
        with pd.option_context("display.width", 160, "display.max_columns", 20):
            print(table.round(3).T)
    print(f"after: {load()}")
    record.write()


if __name__ == "__main__":
    main()
