"""Named maps: channel polygons kept in the package as small YAML files with their source named.

The thesis's map is the simulator's Rotterdam map (thesis §3.2.2); the study's is cut from a chart
(:mod:`shipstudy.sim.charts`).

A map file ``shipstudy/maps/NAME.yaml`` holds::

    name: eurogeul
    source: where the outline comes from (chart, feature name, simplification)
    polygon: [[lat, lon], ...]        # WGS84 degrees, in order

:func:`channel_polygon` returns it in the local frame (see :mod:`shipstudy.geo`).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import yaml

from shipstudy import config, geo

MAPS = config.MAPS
"""Folder of the map files shipped with the package."""


@lru_cache(maxsize=None)
def load_map(name: str) -> dict:
    """The map file ``NAME.yaml`` as a dict (``name``, ``source``, ``polygon`` in [lat, lon])."""
    path = MAPS / f"{name}.yaml"
    if not path.exists():
        known = sorted(p.stem for p in MAPS.glob("*.yaml"))
        raise FileNotFoundError(f"no map named {name!r} (known maps: {', '.join(known) or 'none'})")
    return yaml.safe_load(path.read_text())


def channel_polygon(name: str) -> np.ndarray:
    """The map's polygon ``(n, 2)`` in the local frame [m]."""
    latlon = np.asarray(load_map(name)["polygon"], float)
    x, y = geo.to_local(latlon[:, 0], latlon[:, 1])
    return np.stack([x, y], axis=-1)
