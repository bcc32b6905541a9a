"""Geography and angle conventions of the whole study.

Conventions, stated once here and used everywhere:

* **Local frame**: metres, ``x`` east and ``y`` north, a transverse Mercator projection centred
  on the sea off Rotterdam (52.0 N, 3.5 E), made with pyproj from WGS84 latitude/longitude.
* **Headings, courses and bearings**: degrees clockwise from north, in ``[0, 360)``.
* **Relative angles** (destination angle, heading offsets, max-D_CPA angle): degrees in
  ``(-180, 180]``, positive to starboard (clockwise).
* **Rudder angle**: degrees, positive to starboard; a positive rudder turns the ship clockwise.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from pyproj import Transformer

LAT0 = 52.0
"""Latitude of the local frame's origin [deg north]."""
LON0 = 3.5
"""Longitude of the local frame's origin [deg east]."""
LOCAL_CRS = f"+proj=tmerc +lat_0={LAT0} +lon_0={LON0} +k=1 +x_0=0 +y_0=0 +ellps=WGS84 +units=m +no_defs"
"""PROJ string of the local metric frame."""


@lru_cache(maxsize=None)
def _transformers() -> tuple[Transformer, Transformer]:
    fwd = Transformer.from_crs("EPSG:4326", LOCAL_CRS, always_xy=True)
    inv = Transformer.from_crs(LOCAL_CRS, "EPSG:4326", always_xy=True)
    return fwd, inv


def to_local(lat, lon) -> tuple[np.ndarray, np.ndarray]:
    """WGS84 latitude/longitude [deg] to local ``(x east, y north)`` [m]."""
    x, y = _transformers()[0].transform(np.asarray(lon, float), np.asarray(lat, float))
    return np.asarray(x), np.asarray(y)


def to_latlon(x, y) -> tuple[np.ndarray, np.ndarray]:
    """Local ``(x east, y north)`` [m] to WGS84 ``(lat, lon)`` [deg]."""
    lon, lat = _transformers()[1].transform(np.asarray(x, float), np.asarray(y, float))
    return np.asarray(lat), np.asarray(lon)


def wrap_relative(angle_deg):
    """Wrap angles [deg] into ``(-180, 180]``."""
    a = np.mod(np.asarray(angle_deg, dtype=float), 360.0)
    return np.where(a > 180.0, a - 360.0, a)


def wrap_heading(angle_deg):
    """Wrap angles [deg] into ``[0, 360)``."""
    return np.mod(np.asarray(angle_deg, dtype=float), 360.0)


def bearing(dx, dy):
    """Bearing [deg clockwise from north, in [0, 360)] of the displacement ``(dx east, dy north)``."""
    return wrap_heading(np.degrees(np.arctan2(dx, dy)))


def heading_vector(heading_deg, speed=1.0) -> np.ndarray:
    """Velocity ``(..., 2)`` [m/s] of a ship on ``heading_deg`` at ``speed``: ``speed * (sin, cos)``."""
    h = np.radians(np.asarray(heading_deg, dtype=float))
    speed = np.asarray(speed, dtype=float)
    return np.stack([speed * np.sin(h), speed * np.cos(h)], axis=-1)


def points_in_polygon(points, polygon) -> np.ndarray:
    """Whether each point lies inside a simple polygon (even-odd ray casting).

    Args:
        points: ``(..., 2)`` local coordinates [m].
        polygon: ``(n_vertices, 2)`` vertices in order (closing vertex optional).

    Returns:
        Boolean array of shape ``points.shape[:-1]``.
    """
    pts = np.asarray(points, dtype=float)
    poly = np.asarray(polygon, dtype=float)
    x, y = pts[..., 0, None], pts[..., 1, None]
    x1, y1 = poly[:, 0], poly[:, 1]
    x2, y2 = np.roll(x1, -1), np.roll(y1, -1)
    straddles = (y1 > y) != (y2 > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        x_cross = x1 + (y - y1) * (x2 - x1) / (y2 - y1)
    return (straddles & (x < x_cross)).sum(axis=-1) % 2 == 1
