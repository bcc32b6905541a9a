"""Grade filtering: the mean of the two teachers' grades against the threshold (>= keeps)."""

from __future__ import annotations

import numpy as np
import pandas as pd
from conftest import write_dataset

from shipstudy.demos import grading, logs, plots


def test_mean_and_threshold_edge():
    assert grading.mean_grade(6.5, 7.5) == 7.0
    assert grading.is_kept(7.0, 7.0)  # exactly the threshold is kept
    assert grading.is_kept(grading.mean_grade(6.9, 7.1), 7.0)  # 7 on paper, a float hair off
    assert not grading.is_kept(grading.mean_grade(6.9, 7.0), 7.0)  # 6.95
    assert not grading.is_kept(6.999, 7.0)
    np.testing.assert_array_equal(grading.is_kept([6.0, 7.0, 8.0], 7.5), [False, False, True])


def test_grade_table(tmp_path):
    grades = {"run_003": (10.0, 9.5), "run_001": (7.0, 7.0), "run_002": (6.9, 7.0),
              "run_004": (0.0, 3.0)}
    ds = logs.load_dataset(write_dataset(tmp_path, grades), progress=False)
    table = grading.grade_table(ds)
    assert list(table["run_id"]) == ["run_001", "run_002", "run_003", "run_004"]
    np.testing.assert_allclose(table["grade"], [7.0, 6.95, 9.75, 1.5])
    assert list(table["kept"]) == [True, False, True, False]
    assert grading.kept_run_ids(ds) == ["run_001", "run_003"]
    assert grading.kept_run_ids(ds, threshold=9.75) == ["run_003"]
    assert grading.kept_run_ids(ds, threshold=0.0) == ["run_001", "run_002", "run_003", "run_004"]
    summary = grading.kept_summary(table)
    assert summary.loc["kept", "runs"] == 2 and summary.loc["rejected", "runs"] == 2
    assert summary.loc["kept", "min_grade"] == 7.0 and summary.loc["rejected", "max_grade"] == 6.95


def test_grade_distribution_plot(tmp_path):
    table = pd.DataFrame({"run_id": ["a", "b", "c"], "grade": [5.5, 7.0, 8.25],
                          "kept": [False, True, True]})
    fig = plots.plot_grade_distribution(table, threshold=7.0)
    ax = fig.axes[0]
    heights = sum(p.get_height() for p in ax.patches)
    assert heights == 3  # every run in one bar
    fig.savefig(tmp_path / "grades.png")
