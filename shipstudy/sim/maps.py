"""Named maps: channel polygons kept in the package as small YAML files with their source named.

The thesis's map is the simulator's Rotterdam map (thesis §3.2.2); the study's is cut from a chart
(:mod:`shipstudy.sim.charts`).

A map file ``shipstudy/maps/NAME.yaml`` holds::

    name: eurogeul
    source: where the outline comes from (chart, feature name, simplification)
    polygon: [[lat, lon], ...]        # WGS84 degrees, in order
    route: {west: [lat, lon], east: [lat, lon]}   # optional: centres of the channel's end cuts

:func:`channel_polygon` returns the polygon in the local frame (see :mod:`shipstudy.geo`),
:func:`centreline` the two centres, the line a channel's centreline route runs on
(:func:`shipstudy.sim.routes.centreline_route`).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml

from shipstudy import config, filecache, geo

MAPS = config.MAPS
"""Folder of the map files shipped with the package."""


def map_file(name: str) -> Path:
    """The file of the map ``name``: ``shipstudy/maps/NAME.yaml`` (under :data:`MAPS`)."""
    return MAPS / f"{name}.yaml"


@filecache.cached_on_files(lambda name: [map_file(name)])
def load_map(name: str) -> dict:
    """The map file ``NAME.yaml`` as a dict (``name``, ``source``, ``polygon`` in [lat, lon]), read again
    when the file changes (:func:`shipstudy.filecache.cached_on_files`)."""
    path = map_file(name)
    if not path.exists():
        known = sorted(p.stem for p in MAPS.glob("*.yaml"))
        raise FileNotFoundError(f"no map named {name!r} (known maps: {', '.join(known) or 'none'})")
    return yaml.load(path.read_text(), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))  # libyaml when built


def channel_polygon(name: str, frame: geo.Frame = geo.ROTTERDAM) -> np.ndarray:
    """The map's polygon ``(n, 2)`` in a local frame [m] (default the study's)."""
    latlon = np.asarray(load_map(name)["polygon"], float)
    x, y = frame.to_local(latlon[:, 0], latlon[:, 1])
    return np.stack([x, y], axis=-1)


def centreline(name: str, frame: geo.Frame = geo.ROTTERDAM) -> tuple[np.ndarray, np.ndarray]:
    """The centres ``(2,)`` [m, a local frame, default the study's] of the map's west and east cuts (its ``route``).

    Raises:
        FileNotFoundError: no such map; KeyError: the map has no ``route``.
    """
    record = load_map(name)
    if "route" not in record:
        raise KeyError(f"map {name!r} has no 'route' (centres of its end cuts)")
    ends = np.asarray([record["route"]["west"], record["route"]["east"]], float)
    x, y = frame.to_local(ends[:, 0], ends[:, 1])
    return np.array([x[0], y[0]]), np.array([x[1], y[1]])
