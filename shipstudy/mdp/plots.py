"""Figures of the transition-matrix audit (thesis §4.2.4): coverage, state distribution, rows of P.

Every function takes arrays from :mod:`shipstudy.mdp.transitions` (``counts`` and ``P`` of shape
``(n_states, n_actions, n_states)``) and returns a matplotlib figure;
:func:`shipstudy.plotting.save_figure` saves it.

The 1715 states are drawn as a 49 x 35 image: rows are (rudder, destination angle) windows,
columns (D_CPA, max-D_CPA angle) windows, in state-index order (:mod:`shipstudy.states`).
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from shipstudy import states
from shipstudy.mdp import coverage
from shipstudy.plotting import DPI

ANNOTATE_FROM = 0.02
"""Smallest probability written beside its cell in :func:`plot_rows`."""
GRID = (states.SHAPE[0] * states.SHAPE[1], states.SHAPE[2] * states.SHAPE[3])
"""The state image's shape: (rudder x destination angle, D_CPA x max-D_CPA angle) = (49, 35)."""


def describe_state(state: int) -> str:
    """A state's window values in words, e.g. ``rudder 15°, dest 0°, D_CPA 3750 m, max-D_CPA 15°``."""
    r, d, c, m = states.decode(int(state))
    return f"rudder {r:+g}°, dest {d:+g}°, D_CPA {c:g} m, max-D_CPA {m:+g}°"


def _grid_axes(ax) -> None:
    """Ticks and separators of the 49 x 35 state image."""
    n_dest, n_max = states.SHAPE[1], states.SHAPE[3]
    ax.set_yticks(np.arange(states.SHAPE[0]) * n_dest + n_dest / 2 - 0.5,
                  [f"{v:g}" for v in states.RUDDER_VALUES])
    ax.set_xticks(np.arange(states.SHAPE[2]) * n_max + n_max / 2 - 0.5,
                  [f"{v:g}" for v in states.DCPA_VALUES], rotation=90)
    for k in range(1, states.SHAPE[0]):
        ax.axhline(k * n_dest - 0.5, color="w", lw=0.6)
    for k in range(1, states.SHAPE[2]):
        ax.axvline(k * n_max - 0.5, color="w", lw=0.6)
    ax.set_ylabel("rudder [deg] (destination angle inside each band)")
    ax.set_xlabel("D_CPA [m] (max-D_CPA angle inside each band)")


def plot_coverage(counts_by_design: dict, threshold: int = coverage.RELIABLE_SAMPLES):
    """Histogram of samples per (state, action) pair for each design, the threshold marked.

    Args:
        counts_by_design: design name -> counts ``(n_states, n_actions, n_states)``.
        threshold: reliability threshold [samples].
    """
    fig, ax = plt.subplots(figsize=(7, 4), dpi=DPI)
    top = max(int(c.sum(axis=2).max()) for c in counts_by_design.values())
    bins = np.concatenate([[0, 1], np.geomspace(1, top + 1, 40)[1:]])
    for name, counts in counts_by_design.items():
        pair = counts.sum(axis=2).ravel()
        below = int((pair < threshold).sum())
        ax.hist(np.maximum(pair, 0.5), bins=np.maximum(bins, 0.5), histtype="step", lw=1.5,
                label=f"{name}: {below} of {pair.size} pairs below {threshold}")
    ax.axvline(threshold, color="k", ls="--", lw=1)
    ax.set_xscale("log")
    ax.set_xlabel("samples of a (state, action) pair (0 drawn at 0.5)")
    ax.set_ylabel("pairs")
    ax.set_title("Coverage of P[s, a, :]")
    ax.legend(loc="upper left", fontsize=8)
    return fig


def plot_state_map(counts: np.ndarray, title: str = "samples per state"):
    """The samples of every state as a 49 x 35 image (log colour scale; white: none)."""
    per_state = counts.sum(axis=(1, 2)).astype(float).reshape(GRID)
    fig, ax = plt.subplots(figsize=(7, 8), dpi=DPI)
    image = ax.imshow(np.log10(np.where(per_state > 0, per_state, np.nan)), cmap="viridis",
                      aspect="auto", interpolation="nearest")
    _grid_axes(ax)
    fig.colorbar(image, ax=ax, label="log10 samples", shrink=0.6)
    ax.set_title(title)
    return fig


def plot_state_distribution(counts_by_design: dict):
    """Share of samples per state, states sorted from the most to the least sampled, vs uniform."""
    fig, ax = plt.subplots(figsize=(7, 4), dpi=DPI)
    for name, counts in counts_by_design.items():
        per_state = counts.sum(axis=(1, 2)).astype(float)
        share = np.sort(per_state / per_state.sum())[::-1]
        cov = coverage.coverage(counts)
        ax.plot(np.arange(1, share.size + 1), share, lw=1.5,
                label=f"{name}: KL to uniform {cov['kl_to_uniform']:.2f} nats, "
                      f"{cov['effective_states']:.0f} effective states")
    ax.axhline(1 / states.N_STATES, color="k", ls="--", lw=1, label="uniform")
    ax.set_yscale("log")
    ax.set_xlabel("states, most sampled first")
    ax.set_ylabel("share of samples")
    ax.set_title("State distribution of the samples")
    ax.legend(fontsize=8)
    return fig


def plot_marginals(counts_by_design: dict):
    """Share of samples in each window of each feature, one bar group per design."""
    fig, axes = plt.subplots(1, 4, figsize=(13, 3.2), dpi=DPI)
    names = list(counts_by_design)
    tables = {n: coverage.feature_marginals(c) for n, c in counts_by_design.items()}
    for ax, feature, values in zip(axes, states.FEATURE_NAMES, states.FEATURE_VALUES):
        x = np.arange(len(values))
        width = 0.8 / len(names)
        for k, name in enumerate(names):
            share = tables[name].query("feature == @feature")["share"].to_numpy()
            ax.bar(x + (k - (len(names) - 1) / 2) * width, share, width, label=name)
        ax.axhline(1 / len(values), color="k", ls="--", lw=1)
        ax.set_xticks(x, [f"{v:g}" for v in values], rotation=45)
        ax.set_title(feature)
    axes[0].set_ylabel("share of samples")
    axes[-1].legend(fontsize=8)
    fig.tight_layout()
    return fig


def plot_rows(P: np.ndarray, pairs, counts: np.ndarray | None = None):
    """Rows ``P[s, a, :]`` drawn as 49 x 35 images, the start state ``s`` outlined, the
    probabilities of at least :data:`ANNOTATE_FROM` written beside their cells.

    Args:
        P: ``(n_states, n_actions, n_states)``.
        pairs: sequence of ``(state, action)``.
        counts: optional counts, for the number of samples in each title.
    """
    fig, axes = plt.subplots(1, len(pairs), figsize=(4.2 * len(pairs), 5), dpi=DPI, squeeze=False)
    for ax, (s, a) in zip(axes[0], pairs):
        row = P[s, a].reshape(GRID)
        ax.imshow(np.where(row > 0, row, np.nan), cmap="magma_r", vmin=0, vmax=1, aspect="auto",
                  interpolation="nearest")
        i, j = np.unravel_index(s, GRID)
        ax.add_patch(plt.Rectangle((j - 0.5, i - 0.5), 1, 1, fill=False, ec="tab:blue", lw=1.5))
        for k in np.flatnonzero(P[s, a] >= ANNOTATE_FROM):
            y, x = np.unravel_index(k, GRID)
            ax.annotate(f"{P[s, a, k]:.2f}", (x, y), xytext=(4, 2), textcoords="offset points",
                        fontsize=7, color="tab:red")
        _grid_axes(ax)
        n = "" if counts is None else f", n = {int(counts[s, a].sum())}"
        ax.set_title(f"{describe_state(s)}\naction {states.ACTION_NAMES[a]}{n}", fontsize=8)
    for ax in axes[0][1:]:
        ax.set_ylabel("")
    fig.tight_layout()
    return fig
