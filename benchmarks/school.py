"""Benchmark of the synthetic navigation school (thesis §3.1): the full school's generation time.

Prints, for ``--runs`` runs (default 135, the thesis's number) generated into a temporary folder:
wall and CPU time, rows written per second, run-length statistics, the graded share and the
collisions; then two ratios measured in this process against the readable references, medians of
repeats: the compiled perception (:mod:`shipstudy.school.perception`) against
:func:`shipstudy.features.observe` on one decision's batch, and the CSV writer against
``pandas.DataFrame.to_csv`` on one run's traffic. The machine's load average is printed too:
timings on a shared machine are slower than on an idle one.

Usage: ``.venv/bin/python benchmarks/school.py [--runs 135] [--seed 0]``.
"""

from __future__ import annotations

import argparse
import os
import shutil
import tempfile
import time
from pathlib import Path

import numpy as np
import pandas as pd
from record import Record, num  # benchmarks/record.py, beside this file

from shipstudy import features, school
from shipstudy.school import students, writer
from shipstudy.school.perception import predicted_features

REPEATS = 5
"""Repeats of each ratio measurement (the median is printed)."""


def median_time(fn, repeats: int = REPEATS) -> float:
    """Median wall time [s] of ``fn()`` over ``repeats`` calls (after one warm-up call)."""
    fn()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return float(np.median(times))


def bench_generation(n_runs: int, seed: int, record: Record) -> Path:
    """Generate the school into a temporary folder and print its figures; returns its first run."""
    out = Path(tempfile.mkdtemp(prefix="shipstudy-school-")) / "school"
    wall, cpu = time.perf_counter(), time.process_time()
    summary = school.generate(out, n_runs=n_runs, seed=seed, progress=False)
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    rows = summary["rows_dynamics"] + summary["rows_traffic"]
    size = sum(f.stat().st_size for f in out.rglob("*.csv")) / 1e6
    length = summary["length_s"]
    print(f"generate {n_runs} runs (seed {seed}): {wall:.1f} s wall, {cpu:.1f} s CPU, "
          f"load average before/after {LOAD_BEFORE:.1f}/{os.getloadavg()[0]:.1f}")
    print(f"  rows: {summary['rows_dynamics']} ShipDynamics + {summary['rows_traffic']} Traffic = "
          f"{rows}, {rows / wall:,.0f} rows/s wall; {size:.0f} MB of CSV")
    print(f"  run length: mean {length['mean']:.0f} s, min {length['min']} s, max {length['max']} s; "
          f"{summary['runs_not_finished']} runs cut before the destination")
    print(f"  {100 * summary['share_mean_grade_ge_7']:.1f} % of runs at mean grade >= 7 (thesis: 68 of "
          f"135 = 50.4 %); {summary['runs_with_collision']} runs with a collision")
    record.row(f"generating the school, {n_runs} runs (seed {seed})", f"{wall:.1f} s wall, {cpu:.1f} s CPU; "
               f"{num(rows / wall)} CSV rows/s", "", "", "")
    return out / "run_001"


def bench_perception(seed: int, record: Record) -> None:
    """Compiled features of one decision's predictions against the foundation's reference."""
    rng = np.random.default_rng(seed)
    B, C, E, n = 135, len(students.CANDIDATES_DEG), students.N_LOOKS, 10
    N = B * C * E
    others = rng.uniform(-15000, 15000, (B * E, n, 2))
    o_heading, o_speed = rng.uniform(0, 360, (B * E, n)), rng.uniform(0, 12, (B * E, n))
    valid = np.ones((B * E, n), bool)
    group = np.repeat(np.arange(B * E), C)
    own, heading = rng.uniform(-2000, 2000, (N, 2)), rng.uniform(0, 360, N)
    dest = np.full((N, 2), 40000.0)
    fast = median_time(lambda: predicted_features(own, heading, 9.26, dest, group, others, o_heading,
                                                  o_speed, valid))
    ref = median_time(lambda: features.observe(np.zeros(N), own, heading, np.full(N, 9.26), dest,
                                               others[group], o_heading[group], o_speed[group],
                                               valid[group]), repeats=3)
    print(f"perception of one decision ({N} situations x {n} ships): compiled {1e3 * fast:.1f} ms, "
          f"features.observe {1e3 * ref:.1f} ms, ratio {ref / fast:.0f}x")
    record.row(f"the students' perception of one decision ({num(N)} predicted situations × {n} ships)",
               f"{1e3 * fast:.1f} ms", f"`features.observe`: {1e3 * ref:.1f} ms", f"{ref / fast:.0f}×")


def bench_writer(run_dir: Path, record: Record) -> None:
    """The CSV writer against pandas' to_csv on the same formatted columns of one run's traffic."""
    frame = pd.read_csv(run_dir / "Traffic.csv", dtype=str, keep_default_na=False)
    columns = {c: frame[c].tolist() for c in frame.columns}
    ours = median_time(lambda: writer.csv_text(columns))
    theirs = median_time(lambda: frame.to_csv(index=False, lineterminator="\n"), repeats=3)
    assert writer.csv_text(columns) == frame.to_csv(index=False, lineterminator="\n")
    print(f"writing one run's Traffic.csv ({len(frame)} rows): csv_text {1e3 * ours:.0f} ms, "
          f"pandas to_csv {1e3 * theirs:.0f} ms, ratio {theirs / ours:.1f}x (identical text)")
    record.row(f"writing one run's Traffic.csv ({num(len(frame))} rows)", f"{1e3 * ours:.0f} ms",
               f"pandas `to_csv`: {1e3 * theirs:.0f} ms (the same text)", f"{theirs / ours:.1f}×")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=135)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    LOAD_BEFORE = os.getloadavg()[0]
    record = Record("school", "the synthetic school")
    run_dir = bench_generation(args.runs, args.seed, record)
    try:
        bench_perception(args.seed, record)
        bench_writer(run_dir, record)
    finally:
        shutil.rmtree(run_dir.parent.parent)
    record.write()
