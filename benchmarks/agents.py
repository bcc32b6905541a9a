"""Benchmark: training the agents one by one against two at a time in worker processes, in one run.

Prints the wall time of :func:`shipstudy.agents.registry.build_all` for two DQNs (``gt-dqn`` and the
earlier agent ``penttinen``: ground-truth reward and open water only, so nothing upstream is needed) with
``workers=1`` and ``workers=2``, each into an empty data folder, medians of a few repeats, and the
ratio. The artifacts of the two ways are checked equal. On two cores the ideal ratio is 2 (each
DQN trains on one thread); process start-up and the import of torch in each worker cost the rest.
Run: ``.venv/bin/python benchmarks/agents.py``.
"""

from __future__ import annotations

import os
import shutil
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np
from record import Record  # benchmarks/record.py, beside this file

from shipstudy import artifacts, config
from shipstudy.agents import registry

REPEATS = 3
STEPS = 40_000
"""Simulator steps of each training."""
NAMES = ["gt-dqn", "penttinen"]
PROFILE = config.Profile(name="bench", dqn_steps=STEPS, dqn_eval_episodes=20,
                         dqn_validation_episodes=8, dqn_validations=2, channel_share=0.0)


def build_seconds(workers: int, root: Path) -> tuple[float, dict]:
    """Wall time of building :data:`NAMES` into ``root``'s emptied ``processed/`` folder; the artifacts' arrays.

    Every build uses the same ``root``: the kept worker processes (:mod:`shipstudy.parallel`) keep the
    ``$SHIPSTUDY_DATA`` they were started with, so a new folder per build would send their artifacts
    to the first one.
    """
    shutil.rmtree(root / "processed", ignore_errors=True)
    start = time.perf_counter()
    registry.build_all(NAMES, PROFILE, workers=workers, progress=False)
    seconds = time.perf_counter() - start
    arrays = {n: artifacts.load(registry.artifact_path(n, PROFILE))[0] for n in NAMES}
    return seconds, arrays


def main() -> None:
    record = Record("agents", "trainings in worker processes")
    print(f"cpus: {os.cpu_count()}, load average {os.getloadavg()[0]:.2f}; {', '.join(NAMES)}, "
          f"{STEPS:,} simulator steps each, {REPEATS} repeats")
    times = {1: [], 2: []}
    reference = None
    root = Path(tempfile.mkdtemp(prefix="shipstudy-bench-agents-"))
    os.environ["SHIPSTUDY_DATA"] = str(root)  # the worker processes find the folder by this
    config.PROCESSED = root / "processed"
    for _ in range(REPEATS):
        for workers in (1, 2):
            seconds, arrays = build_seconds(workers, root)
            times[workers].append(seconds)
            reference = reference or arrays
            for n in NAMES:
                for key in reference[n]:
                    np.testing.assert_array_equal(arrays[n][key], reference[n][key])
    one, two = statistics.median(times[1]), statistics.median(times[2])
    print(f"one by one:              {one:6.1f} s  (median; all {', '.join(f'{t:.1f}' for t in times[1])})")
    print(f"two worker processes:    {two:6.1f} s  (median; all {', '.join(f'{t:.1f}' for t in times[2])})")
    print(f"ratio: {one / two:.2f}x faster with two processes; artifacts identical")
    record.row(f"two DQNs ({', '.join(NAMES)}, {STEPS:,} steps each) in two worker processes",
               f"{two:.1f} s", f"one by one: {one:.1f} s", f"{one / two:.2f}× (the artifacts identical)")
    record.write()
    shutil.rmtree(root, ignore_errors=True)


if __name__ == "__main__":
    main()
