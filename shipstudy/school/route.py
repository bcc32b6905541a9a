"""The exercise's channel as a route: coordinates along and across it (thesis §3.2.2).

The map file ``shipstudy/maps/eurogeul.yaml`` (made by :mod:`shipstudy.sim.charts`) holds the
channel polygon and the centre of its west and east cuts. A :class:`Route` turns positions of
the local frame into route coordinates:

* ``along`` [m]: distance along the straight line from the west centre towards the east centre;
* ``offset`` [m]: distance across it, **positive to starboard of an eastbound ship** (south side).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from shipstudy import filecache, geo
from shipstudy.sim import charts, maps


@dataclass(frozen=True)
class Route:
    """A straight channel between two centre points, with its polygon (local frame, metres)."""

    polygon: np.ndarray
    """Channel outline ``(n, 2)`` [m]."""
    west: np.ndarray
    """Centre of the west end ``(2,)`` [m]."""
    east: np.ndarray
    """Centre of the east end ``(2,)`` [m]."""
    half_width: float = 600.0
    """Half the width of the straight fairway [m] (the chart's narrowest width across the route / 2)."""

    @property
    def length(self) -> float:
        """Distance between the two end centres [m]."""
        return float(np.hypot(*(self.east - self.west)))

    @property
    def axis(self) -> np.ndarray:
        """Unit vector ``(2,)`` from west to east."""
        return (self.east - self.west) / self.length

    @property
    def starboard(self) -> np.ndarray:
        """Unit vector ``(2,)`` to starboard of an eastbound ship."""
        return np.array([self.axis[1], -self.axis[0]])

    @property
    def bearing(self) -> float:
        """Bearing of the route, west to east [deg clockwise from north]."""
        return float(geo.bearing(*self.axis))

    def point(self, along, offset=0.0) -> np.ndarray:
        """Local positions ``(..., 2)`` [m] of route coordinates ``along``, ``offset`` [m]."""
        along = np.asarray(along, float)[..., None]
        offset = np.asarray(offset, float)[..., None]
        return self.west + along * self.axis + offset * self.starboard

    def coordinates(self, points) -> tuple[np.ndarray, np.ndarray]:
        """``(along, offset)`` [m] of local positions ``(..., 2)``."""
        rel = np.asarray(points, float) - self.west
        return rel @ self.axis, rel @ self.starboard

    def edges(self, along: float) -> tuple[float, float]:
        """Offsets [m] of the channel's port (north, negative) and starboard edges at ``along``."""
        back, ahead = charts.cross_section(self.polygon, self.point(along), self.starboard)
        return back, ahead

    def lane(self, beyond: float = 5000.0) -> np.ndarray:
        """The straight fairway ``(4, 2)`` [m]: ``|offset| <= half_width``, from ``beyond`` metres
        west of the west end to ``beyond`` east of the east end (the chart's bulge left out)."""
        along = np.array([-beyond, self.length + beyond, self.length + beyond, -beyond])
        offset = np.array([-1.0, -1.0, 1.0, 1.0]) * self.half_width
        return self.point(along, offset)

    def edge_distance(self, points) -> np.ndarray:
        """Signed distance [m] from positions ``(..., 2)`` to the channel edge, positive inside."""
        return edge_distance(points, self.polygon)


def edge_distance(points, polygon) -> np.ndarray:
    """Signed distance [m] from positions ``(..., 2)`` to a polygon ``(m, 2)``, positive inside."""
    pts = np.asarray(points, float)
    a = np.asarray(polygon, float)
    e = np.roll(a, -1, axis=0) - a  # (m, 2)
    rel = pts[..., None, :] - a  # (..., m, 2)
    t = np.clip(np.sum(rel * e, axis=-1) / np.sum(e * e, axis=-1), 0.0, 1.0)
    gap = rel - t[..., None] * e
    dist = np.sqrt(np.min(np.sum(gap * gap, axis=-1), axis=-1))
    return np.where(geo.points_in_polygon(pts, a), dist, -dist)


@filecache.cached_on_files(lambda: [maps.map_file("eurogeul")])
def eurogeul() -> Route:
    """The school's route: the Eurogeul section of ``shipstudy/maps/eurogeul.yaml`` (read again when the
    file changes)."""
    record = maps.load_map("eurogeul")
    ends = np.asarray([record["route"]["west"], record["route"]["east"]], float)
    x, y = geo.to_local(ends[:, 0], ends[:, 1])
    return Route(maps.channel_polygon("eurogeul"), np.array([x[0], y[0]]), np.array([x[1], y[1]]),
                 float(record["width_m"]["min"]) / 2.0)
