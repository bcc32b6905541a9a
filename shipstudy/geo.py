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

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from pyproj import Geod, Transformer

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


# --- local frames centred where the ships are ------------------------------------------------

@dataclass(frozen=True)
class Frame:
    """A local transverse Mercator frame (metres, ``x`` east, ``y`` north of the *grid*) centred on
    ``(lat0, lon0)`` [deg].

    The study's own frame (:data:`ROTTERDAM`, the module functions :func:`to_local` and
    :func:`to_latlon`) is centred off Rotterdam; data elsewhere (the Solent, the Baltic) is put in a
    frame centred on itself (:meth:`centred_on`), where the grid is close to the earth. Grid north
    turns away from true north off the central meridian (the meridian convergence, 3.6 deg in the
    Solent in the Rotterdam frame); headings and courses read from the world (AIS COG, a ``latlon``
    scenario's headings) are true, and :meth:`grid_heading` turns them into the frame's grid
    headings, :meth:`true_heading` back. The projection is conformal, so the turn is the same for
    every direction at a point: ``grid = true + convergence``.
    """

    lat0: float
    lon0: float

    @property
    def crs(self) -> str:
        """The PROJ string of the frame."""
        return (f"+proj=tmerc +lat_0={self.lat0} +lon_0={self.lon0} +k=1 +x_0=0 +y_0=0 +ellps=WGS84 "
                "+units=m +no_defs")

    @classmethod
    def centred_on(cls, lat, lon, digits: int = 2) -> "Frame":
        """The frame centred on the middle of the positions' bounding box, rounded to ``digits``."""
        lat, lon = np.asarray(lat, float), np.asarray(lon, float)
        return cls(round(float((lat.min() + lat.max()) / 2), digits), round(float((lon.min() + lon.max()) / 2), digits))

    def to_local(self, lat, lon) -> tuple[np.ndarray, np.ndarray]:
        """WGS84 latitude/longitude [deg] to this frame's ``(x, y)`` [m]."""
        x, y = _frame_transformers(self.crs)[0].transform(np.asarray(lon, float), np.asarray(lat, float))
        return np.asarray(x), np.asarray(y)

    def to_latlon(self, x, y) -> tuple[np.ndarray, np.ndarray]:
        """This frame's ``(x, y)`` [m] to WGS84 ``(lat, lon)`` [deg]."""
        lon, lat = _frame_transformers(self.crs)[1].transform(np.asarray(x, float), np.asarray(y, float))
        return np.asarray(lat), np.asarray(lon)

    def convergence(self, lat, lon) -> np.ndarray:
        """The grid bearing of true north at each position [deg, positive clockwise]: a step of
        1 m due north on the ellipsoid (pyproj's ``Geod``), projected."""
        lat, lon = np.broadcast_arrays(np.asarray(lat, float), np.asarray(lon, float))
        lon1, lat1, _ = _GEOD.fwd(lon, lat, np.zeros(lat.shape), np.ones(lat.shape))
        x0, y0 = self.to_local(lat, lon)
        x1, y1 = self.to_local(lat1, lon1)
        return wrap_relative(bearing(x1 - x0, y1 - y0))

    def grid_heading(self, lat, lon, true_deg) -> np.ndarray:
        """True headings or courses [deg] at positions [deg] as grid headings of this frame [deg]."""
        return wrap_heading(np.asarray(true_deg, float) + self.convergence(lat, lon))

    def true_heading(self, lat, lon, grid_deg) -> np.ndarray:
        """Grid headings of this frame [deg] at positions [deg] as true headings [deg]."""
        return wrap_heading(np.asarray(grid_deg, float) - self.convergence(lat, lon))


ROTTERDAM = Frame(LAT0, LON0)
"""The study's frame, centred off Rotterdam (the module functions :func:`to_local`, :func:`to_latlon`)."""
_GEOD = Geod(ellps="WGS84")


@lru_cache(maxsize=None)
def _frame_transformers(crs: str) -> tuple[Transformer, Transformer]:
    return (Transformer.from_crs("EPSG:4326", crs, always_xy=True),
            Transformer.from_crs(crs, "EPSG:4326", always_xy=True))
