"""Figures of the grade filter (thesis §3.1.2): which runs are kept, and what the grades measure.

* :func:`plot_grade_distribution`: the runs' mean grades, kept and rejected stacked, the threshold
  marked;
* :func:`plot_grade_vs_reward`: each run's grade against its mean ground-truth reward (the
  synthetic school's hidden intent, which the thesis could not see).

The demonstrations' states over the grid's windows (thesis figs. 5.1-5.3) are drawn by
:func:`shipstudy.state_plots.plot_state_histogram`; runs on the map by :mod:`shipstudy.sim.plots`.
Each function returns its figure (:func:`shipstudy.plotting.save_figure` saves it).
"""

from __future__ import annotations

import numpy as np
from matplotlib.ticker import MaxNLocator

from shipstudy.plotting import new_axes

KEPT_COLOUR, REJECTED_COLOUR = "tab:green", "tab:gray"
"""Colours of the kept and the rejected runs."""


def plot_grade_distribution(table, threshold: float, ax=None):
    """Histogram of the mean grades, kept and rejected runs stacked, the threshold marked.

    Args:
        table: :func:`shipstudy.demos.grading.grade_table` (columns ``grade`` and ``kept``).
        threshold: the grade threshold drawn as a line.
    """
    fig, ax = new_axes(ax)
    bins = np.arange(0.0, 10.5, 0.5)
    kept = table["kept"].to_numpy(bool)
    grade = table["grade"].to_numpy(float)
    ax.hist([grade[kept], grade[~kept]], bins=bins, stacked=True, ec="k", lw=0.5,
            color=[KEPT_COLOUR, REJECTED_COLOUR],
            label=[f"kept ({kept.sum()})", f"rejected ({(~kept).sum()})"])
    ax.axvline(threshold, color="k", ls="--", lw=1, label=f"threshold {threshold:g}")
    ax.yaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_xlabel("mean grade of the two teachers")
    ax.set_ylabel("runs")
    ax.set_title(f"{kept.sum()} of {len(kept)} runs kept (mean grade >= {threshold:g})")
    ax.legend(loc="upper left")
    return fig


def plot_grade_vs_reward(metrics, threshold: float, ax=None):
    """Each run's mean grade against its mean ground-truth reward per sample, collisions marked.

    Args:
        metrics: :func:`shipstudy.demos.analysis.run_metrics` (``grade, kept, mean_reward, collided``).
        threshold: the grade threshold drawn as a line.
    """
    fig, ax = new_axes(ax)
    kept = metrics["kept"].to_numpy(bool)
    for mask, colour, name in ((kept, KEPT_COLOUR, "kept"), (~kept, REJECTED_COLOUR, "rejected")):
        ax.scatter(metrics["grade"][mask], metrics["mean_reward"][mask], c=colour, ec="k", lw=0.4,
                   s=30, label=f"{name} ({mask.sum()})")
    hit = metrics["collided"].to_numpy(bool)
    if hit.any():
        ax.scatter(metrics["grade"][hit], metrics["mean_reward"][hit], marker="x", c="r", s=50,
                   label=f"collision ({hit.sum()})")
    ax.axvline(threshold, color="k", ls="--", lw=1)
    ax.set_xlabel("mean grade of the two teachers")
    ax.set_ylabel("mean ground-truth reward per sample")
    ax.legend(fontsize=8)
    return fig
