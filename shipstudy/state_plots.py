"""Figures of the state grid (thesis §3.3, §5.1: figs. 3.5, 3.7 and 5.1-5.3): the windows, and states counted in them.

The 1715 states (:mod:`shipstudy.states`) are the windows of four features: rudder angle,
destination angle, D_CPA and max-D_CPA angle. :func:`window_edges` gives where each window ends
(:data:`FEATURE_RANGES` closes the outer ones), :func:`plot_windows` draws an angle feature's
windows as a fan seen from above, and :func:`plot_state_histogram` counts states (e.g. the
experts') over two features' windows. Each function returns its figure
(:func:`shipstudy.plotting.save_figure` saves it).
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import PowerNorm

from shipstudy import features, states
from shipstudy.plotting import new_axes

FEATURE_LABELS = {"rudder": "rudder angle [deg]", "dest_angle": "destination angle [deg]",
                  "dcpa": "D_CPA [m]", "max_dcpa_angle": "max-D_CPA angle [deg]"}
"""Axis label of each feature, with its unit."""
FEATURE_RANGES = {"rudder": (-35.0, 35.0), "dest_angle": (-180.0, 180.0),
                  "dcpa": (0.0, features.DCPA_CAP), "max_dcpa_angle": (-20.0, 20.0)}
"""Range of each feature [deg or m]: the outer windows run to these ends."""


def window_edges(feature: str) -> np.ndarray:
    """Edges of a feature's windows, outer ends included: ``(n_windows + 1,)`` [deg or m]."""
    values = states.FEATURE_VALUES[states.FEATURE_NAMES.index(feature)]
    lo, hi = FEATURE_RANGES[feature]
    return np.concatenate([[lo], states.window_edges(values), [hi]])


def plot_windows(feature: str, ax=None):
    """The windows of an angle feature as a fan seen from above, bow up, starboard to the right.

    Args:
        feature: ``rudder``, ``dest_angle`` or ``max_dcpa_angle``.
    """
    fig, ax = new_axes(ax, figsize=(5, 5), projection="polar")
    ax.set_theta_zero_location("N")
    ax.set_theta_direction(-1)  # clockwise: positive (starboard) angles to the right
    edges = window_edges(feature)
    values = states.FEATURE_VALUES[states.FEATURE_NAMES.index(feature)]
    colours = plt.cm.coolwarm(np.linspace(0.0, 1.0, len(values)))
    for k, v in enumerate(values):
        a0, a1 = np.radians(edges[k]), np.radians(edges[k + 1])
        ax.bar((a0 + a1) / 2, 1.0, width=a1 - a0, color=colours[k], ec="k", lw=0.6, alpha=0.8)
        ax.plot([np.radians(v)] * 2, [0, 1.0], color="k", lw=1.2)
        ax.text(np.radians(v), 0.8, f"{v:g}", ha="center", va="center", fontsize=9,
                fontweight="bold", bbox=dict(fc="w", ec="none", alpha=0.7, pad=1))
    ax.set_thetalim(np.radians(edges[0]), np.radians(edges[-1]))
    ticks = edges[1:] if edges[-1] - edges[0] >= 360.0 else edges  # full circle: -180 is +180
    ax.set_xticks(np.radians(ticks), [f"{e:g}" for e in ticks], fontsize=8)
    ax.set_yticks([])
    ax.grid(False)
    ax.set_title(f"{FEATURE_LABELS[feature]}: {len(values)} windows, + to starboard\n(bold: window "
                 f"values; outer labels: window edges)", fontsize=10)
    return fig


def plot_state_histogram(state_seq, x: str = "dest_angle", y: str = "rudder", ax=None,
                         normalise: bool = True):
    """2-D histogram of states over two features' windows (the experts': thesis figs. 5.1-5.3).

    Args:
        state_seq: ``(N,)`` state indices.
        x, y: feature names (see :data:`shipstudy.states.FEATURE_NAMES`).
        normalise: colour each column by its share (the distribution of ``y`` given the ``x``
            window); the numbers printed are counts either way.
    """
    fig, ax = new_axes(ax, figsize=(6, 4.5))
    w = states.window_indices(np.asarray(state_seq))
    ix, iy = states.FEATURE_NAMES.index(x), states.FEATURE_NAMES.index(y)
    vx, vy = states.FEATURE_VALUES[ix], states.FEATURE_VALUES[iy]
    counts = np.zeros((len(vy), len(vx)), int)
    np.add.at(counts, (w[..., iy].ravel(), w[..., ix].ravel()), 1)
    shown = counts / np.maximum(counts.sum(axis=0, keepdims=True), 1) if normalise else counts
    im = ax.imshow(shown, origin="lower", cmap="viridis", aspect="auto",
                   norm=PowerNorm(0.5, vmin=0.0, vmax=max(shown.max(), 1e-12)))
    for (r, c), n in np.ndenumerate(counts):
        ax.text(c, r, str(n), ha="center", va="center", fontsize=7,
                color="w" if shown[r, c] < 0.4 * shown.max() else "k")
    ax.set_xticks(range(len(vx)), [f"{v:g}" for v in vx])
    ax.set_yticks(range(len(vy)), [f"{v:g}" for v in vy])
    ax.set_xlabel(f"{FEATURE_LABELS[x]} (window)")
    ax.set_ylabel(f"{FEATURE_LABELS[y]} (window)")
    fig.colorbar(im, ax=ax, label=(f"share of the {x} window" if normalise else "samples")
                 + " (square-root scale)")
    ax.set_title(f"{y} against {x} ({int(counts.sum())} samples)")
    return fig
