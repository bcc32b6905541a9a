"""Figures of the IRL stage (thesis §5.2, fig. 5.4): the reward matrix and the training curves.

* :func:`reward_views` and :func:`plot_reward_views`: the thesis's three views of a reward over
  the 1715 states, each the mean over the other features, rudder against destination angle,
  against D_CPA and against the max-D_CPA angle (fig. 5.4);
* :func:`plot_training_curves`: per epoch, the visitation gap the fit closes and the demos' action
  log-likelihood (the curves of :class:`shipstudy.irl.problem.IRLResult`).

Each function returns its figure (:func:`shipstudy.plotting.save_figure` saves it).
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from shipstudy import states
from shipstudy.plotting import DPI

VIEWS = {"destination angle": states.DEST_ANGLE_VALUES, "D_CPA": states.DCPA_VALUES,
         "max-D_CPA angle": states.MAX_DCPA_ANGLE_VALUES}
"""The feature set against the rudder in each view, with its window values [deg or m]."""


def reward_views(reward: np.ndarray) -> dict[str, np.ndarray]:
    """The thesis's three views of a reward (fig. 5.4), each the mean over the other two features.

    Args:
        reward: ``(n_states,)``.

    Returns:
        Rudder (rows) against destination angle ``(7, 7)``, D_CPA ``(7, 7)`` and max-D_CPA angle
        ``(7, 5)``, keyed as :data:`VIEWS`.
    """
    grid = np.asarray(reward).reshape(states.SHAPE)
    return {"destination angle": grid.mean(axis=(2, 3)), "D_CPA": grid.mean(axis=(1, 3)),
            "max-D_CPA angle": grid.mean(axis=(1, 2))}


def plot_reward_views(reward: np.ndarray, title: str = "", axes=None):
    """Draw the three views of :func:`reward_views` as images (rudder on the vertical axis).

    Args:
        reward: ``(n_states,)``.
        title: written above the three views.
        axes: three axes to draw on (default: a new figure).
    """
    if axes is None:
        fig, axes = plt.subplots(1, 3, figsize=(15, 3.8), dpi=DPI)
        fig.subplots_adjust(wspace=0.45)
    for ax, (name, image) in zip(axes, reward_views(reward).items()):
        im = ax.imshow(image, origin="lower", cmap="viridis", aspect="auto")
        ax.set_xticks(range(len(VIEWS[name])), [f"{v:g}" for v in VIEWS[name]])
        ax.set_yticks(range(7), [f"{v:g}" for v in states.RUDDER_VALUES])
        ax.set_xlabel(name + (" [m]" if name == "D_CPA" else " [deg]"))
        ax.set_ylabel("rudder [deg]")
        ax.figure.colorbar(im, ax=ax, fraction=0.046)
    axes[0].figure.suptitle(title)
    return axes[0].figure


def plot_training_curves(histories: dict[str, dict], axes=None):
    """Visitation gap and demo log-likelihood per epoch, one line per fit.

    Args:
        histories: fit name -> :attr:`shipstudy.irl.problem.IRLResult.history` (``epoch``,
            ``svf_gap``, ``log_likelihood``).
        axes: two axes to draw on (default: a new figure).
    """
    if axes is None:
        fig, axes = plt.subplots(1, 2, figsize=(11, 3.5), dpi=DPI)
    for name, h in histories.items():
        axes[0].plot(h["epoch"], h["svf_gap"], label=name)
        axes[1].plot(h["epoch"], h["log_likelihood"], label=name)
    axes[0].set_ylabel("visitation gap  sum|mu_demo - E[mu]| / T")
    axes[1].set_ylabel("demo log-likelihood per step")
    for ax in axes:
        ax.set_xlabel("epoch")
        ax.legend()
    return axes[0].figure
