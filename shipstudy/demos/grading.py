"""Grade filtering: which runs are the experts (thesis §3.1.2).

Two teachers graded every run from 0 to 10. A run's grade is the mean of the two; runs whose
mean is at least the threshold (7 in the thesis, which kept 68 of its 135 runs) are the experts
whose steering the later stages imitate. The rest are rejected, and kept in the table so the
choice can be inspected.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from shipstudy import config
from shipstudy.demos.logs import Dataset

DEFAULT_THRESHOLD = config.Profile.grade_threshold
"""The thesis's threshold on the mean grade (7): runs at or above it are kept."""
GRADE_TOLERANCE = 1e-9
"""A mean within this of the threshold counts as reaching it, so that 6.9 and 7.1 (whose float
mean may fall a hair short of 7) are kept like 7 and 7."""


def mean_grade(grade_1, grade_2):
    """Mean of the two teachers' grades (arrays or floats)."""
    return (np.asarray(grade_1, float) + np.asarray(grade_2, float)) / 2.0


def is_kept(grade, threshold: float = DEFAULT_THRESHOLD):
    """Whether a mean grade reaches the threshold (``grade >= threshold``, see GRADE_TOLERANCE)."""
    return np.asarray(grade, float) >= threshold - GRADE_TOLERANCE


def grade_table(dataset: Dataset, threshold: float = DEFAULT_THRESHOLD) -> pd.DataFrame:
    """One row per run: its grades, their mean, and whether it is kept.

    Args:
        dataset: the validated runs.
        threshold: the mean grade a run needs to be kept.

    Returns:
        DataFrame with columns ``run_id, student_id, grade_teacher_1, grade_teacher_2, grade,
        kept, n_samples``, sorted by run id.
    """
    rows = [{**{k: r.log[k] for k in ("run_id", "student_id", "grade_teacher_1",
                                      "grade_teacher_2")}, "n_samples": r.n_samples}
            for r in dataset.runs]
    table = pd.DataFrame(rows, columns=["run_id", "student_id", "grade_teacher_1",
                                        "grade_teacher_2", "n_samples"])
    table.insert(4, "grade", mean_grade(table["grade_teacher_1"], table["grade_teacher_2"]))
    table.insert(5, "kept", is_kept(table["grade"], threshold))
    return table.sort_values("run_id", kind="stable").reset_index(drop=True)


def kept_run_ids(dataset: Dataset, threshold: float = DEFAULT_THRESHOLD) -> list[str]:
    """Ids of the runs kept at ``threshold``, sorted."""
    table = grade_table(dataset, threshold)
    return table.loc[table["kept"], "run_id"].tolist()


def kept_summary(table: pd.DataFrame) -> pd.DataFrame:
    """Kept and rejected runs side by side: count, mean and range of the grade."""
    out = table.groupby(table["kept"].map({True: "kept", False: "rejected"}))["grade"].agg(
        runs="count", mean_grade="mean", min_grade="min", max_grade="max")
    out = out.reindex(["kept", "rejected"]).fillna({"runs": 0}).astype({"runs": int})
    out.index.name = None
    return out
