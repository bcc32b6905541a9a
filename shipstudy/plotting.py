"""The study's figures: one style, one helper that saves every figure, one naming scheme.

Each stage draws its own figures (``sim/plots.py``, ``demos/plots.py``, ``mdp/plots.py``,
``irl/plots.py``, :mod:`shipstudy.grid_plots` for the state grid); each drawing function returns a
matplotlib figure, and the notebooks save it with :func:`save_figure`, the one place that writes a
figure file: at :data:`DPI` with a tight bounding box, to :func:`shipstudy.config.figure_path`
(``figures/`` for the full profile, ``figures/PROFILE/`` for the others).

Figure files are named ``figNN-what-it-shows[-thesis-fig-X.Y].png`` (:data:`FIGURE_NAME`): ``NN``
is the number of the notebook that draws it, ``what-it-shows`` lower-case words joined by
hyphens, and the suffix names the thesis figure it regenerates, e.g.
``fig04-reward-matrix-ground-truth-thesis-fig-5.4.png``.

Importing this module selects matplotlib's headless ``Agg`` backend unless ``MPLBACKEND`` is set
(Jupyter sets its inline backend that way), so the package draws on a machine without a display.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

import matplotlib

if "MPLBACKEND" not in os.environ:  # headless by default; keep an explicit choice (Jupyter's inline)
    matplotlib.use("Agg", force=False)
import matplotlib.pyplot as plt  # noqa: E402

from shipstudy import config  # noqa: E402

__all__ = ["DPI", "KM", "FIGURE_NAME", "new_axes", "check_figure_name", "save_figure"]

DPI = 100
"""Resolution of every figure, drawn and saved [dots per inch], modest so notebooks stay small."""
KM = 1000.0
"""Metres per kilometre: maps are drawn in km."""
FIGURE_NAME = re.compile(r"fig(?P<notebook>\d{2})-(?P<what>[a-z0-9]+(?:-[a-z0-9]+)*?)"
                         r"(?:-thesis-fig-(?P<thesis>\d+\.\d+))?\.png")
"""The scheme every figure file's name follows: ``figNN-what-it-shows[-thesis-fig-X.Y].png``."""


def new_axes(ax=None, figsize: tuple[float, float] = (6, 4), **subplot_kw):
    """``(figure, axes)``: those of ``ax`` when given, else a new figure of ``figsize`` [inch] at :data:`DPI`.

    Args:
        ax: axes to draw on, or None.
        figsize: size of a new figure (width, height) [inch].
        **subplot_kw: passed on to the new axes (e.g. ``projection="polar"``).
    """
    if ax is None:
        fig, ax = plt.subplots(figsize=figsize, dpi=DPI, subplot_kw=subplot_kw or None)
    return ax.figure, ax


def check_figure_name(name: str) -> str:
    """``name`` itself if it follows :data:`FIGURE_NAME`; ValueError saying what is wrong otherwise."""
    match = FIGURE_NAME.fullmatch(name)
    if not match or "thesis-fig" in match["what"]:  # a thesis figure is named by its number, X.Y
        raise ValueError(f"figure name {name!r} does not follow figNN-what-it-shows[-thesis-fig-X.Y].png "
                         f"(NN: the notebook's two-digit number; lower-case words joined by '-'; "
                         f"e.g. fig04-reward-matrix-ground-truth-thesis-fig-5.4.png)")
    return name


def save_figure(fig, name: str, prof: config.Profile | None = None) -> Path:
    """Save ``fig`` as ``name`` where the profile's figures go, at :data:`DPI`, tight bounding box.

    The figure stays open, so that a notebook still shows it.

    Args:
        fig: a matplotlib figure.
        name: the file name, following :data:`FIGURE_NAME` (checked before anything is written).
        prof: the profile (None: the current one, :func:`shipstudy.config.profile`).

    Returns:
        The path written, :func:`shipstudy.config.figure_path` of ``name``.
    """
    path = config.figure_path(check_figure_name(name), prof)
    fig.savefig(path, dpi=DPI, bbox_inches="tight")
    return path
