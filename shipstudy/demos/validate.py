"""Checking a folder of the school's logs from the command line: ``python -m shipstudy validate DIR``.

Thesis §3.1.1-§3.1.2. The command reads and validates every run (:func:`shipstudy.demos.logs.load_dataset`;
the first problem is one line naming the file, row and column) and prints what the dataset holds:
runs, rows, vessels per run, durations, and how many runs the grade filter
(:mod:`shipstudy.demos.grading`) keeps. :func:`summary` gives the same counts as a dict.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from shipstudy import config
from shipstudy.demos import grading
from shipstudy.demos.logs import Dataset, load_dataset


def summary(dataset: Dataset, threshold: float = grading.DEFAULT_THRESHOLD) -> dict:
    """Counts of a dataset: runs, rows, vessels, durations, runs kept by grade at ``threshold``."""
    table = grading.grade_table(dataset, threshold)
    durations = np.array([r.duration_s for r in dataset.runs])
    vessels = np.array([len(r.vessel_ids) for r in dataset.runs])
    return {
        "runs": len(dataset.runs),
        "skipped": len(dataset.skipped),
        "own_rows": int(sum(r.n_samples for r in dataset.runs)),
        "traffic_rows": int(sum(len(r.traffic) for r in dataset.runs)),
        "vessels_min": int(vessels.min()),
        "vessels_max": int(vessels.max()),
        "vessels_total": int(vessels.sum()),
        "duration_min_s": float(durations.min()),
        "duration_max_s": float(durations.max()),
        "threshold": float(threshold),
        "kept": int(table["kept"].sum()),
    }


def summary_text(dataset: Dataset, threshold: float = grading.DEFAULT_THRESHOLD) -> str:
    """The summary as the few lines the ``validate`` command prints."""
    s = summary(dataset, threshold)
    lines = [f"skipped {k.run_id}: {k.reason}" for k in dataset.skipped]
    if dataset.skipped:
        lines.append(f"skipped {s['skipped']} of {s['runs'] + s['skipped']} runs")
    lines += [
        f"dataset {config.shown_path(dataset.path)}: {s['runs']} valid runs",
        f"rows: {s['own_rows']} own-ship, {s['traffic_rows']} traffic",
        f"vessels per run: {s['vessels_min']}-{s['vessels_max']} ({s['vessels_total']} in all)",
        f"duration: {s['duration_min_s']:.0f}-{s['duration_max_s']:.0f} s",
        f"kept at mean grade >= {s['threshold']:g}: {s['kept']} of {s['runs']} runs",
    ]
    return "\n".join(lines)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Arguments of ``python -m shipstudy validate``."""
    parser.add_argument("dir", nargs="?", type=Path, default=None,
                        help="dataset folder (default: the profile's data/raw/school-PROFILE)")
    parser.add_argument("--skip-bad", action="store_true",
                        help="leave bad runs out, reporting each, instead of stopping at the first")
    parser.add_argument("--threshold", type=float, default=None,
                        help="mean grade a run needs to be kept (default: the profile's, 7)")
    parser.add_argument("--trajectory-length", type=int, default=None,
                        help="samples per trajectory; shorter runs are bad (default: the profile's)")


def run(args: argparse.Namespace) -> int:
    """Validate a dataset folder and print its summary; bad input raises :class:`shipstudy.errors.InputError`."""
    prof = config.profile()
    path = args.dir if args.dir is not None else config.raw_dir(prof)
    length = args.trajectory_length or prof.trajectory_length
    threshold = prof.grade_threshold if args.threshold is None else args.threshold
    dataset = load_dataset(path, skip_bad=args.skip_bad, trajectory_length=length, progress=False)
    print(summary_text(dataset, threshold))
    return 0
