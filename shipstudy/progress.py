"""Progress bars: shown at a terminal, off when a notebook is executed to be committed (HOUSE_STYLE).

Every long stage shows a :mod:`tqdm` bar when its caller asks (``progress=True``), through
:func:`progress_bar`, the one place the study makes a bar. The notebook runner
(:mod:`shipstudy.notebooks`) sets :data:`QUIET_VARIABLE` for the kernels it starts, and every bar is
then off, in the kernel and in the Dask workers it starts (they inherit the study's ``SHIPSTUDY_*``
variables, :mod:`shipstudy.parallel`): a committed notebook's outputs are for its readers, not a
log of the run. (No thesis section: the study's presentation.)
"""

from __future__ import annotations

import os

QUIET_VARIABLE = "SHIPSTUDY_QUIET"
"""The environment variable that turns every progress bar off when set to anything but ``""`` or ``"0"``."""


def quiet() -> bool:
    """Whether progress bars are off in this process (:data:`QUIET_VARIABLE`)."""
    return os.environ.get(QUIET_VARIABLE, "").strip() not in ("", "0")


def progress_bar(iterable=None, *, progress: bool = True, **kwargs):
    """A :func:`tqdm.auto.tqdm` bar over ``iterable`` (or of ``total=``), shown when ``progress`` and not
    :func:`quiet`; a disabled bar still iterates, counts and closes as a shown one.

    Args:
        iterable: what the bar runs over, or None with ``total=`` (updated by hand).
        progress: the caller's wish to see it.
        kwargs: tqdm's arguments (``desc``, ``total``, ``unit``, ``leave``, ...).
    """
    from tqdm.auto import tqdm

    return tqdm(iterable, disable=not progress or quiet(), **kwargs)
