"""The channel of the school's exercise, cut from a real chart (thesis §3.2.2, the Rotterdam map).

The thesis's students sailed the approach to Rotterdam in the Aboa Mare simulator (§3.1.1); the
thesis drew its map from OpenSeaMap around the experts' positions with a 5 km margin (§3.2.2, fig.
3.2) and does not give the channel's outline. The study takes the channel from the Dutch North Sea
shipping-areas chart (``data/charts/``, with its origin and terms in ``ORIGIN.md``): the feature ``DW route naar
Europoort`` is the Eurogeul, the deep-water route into Rotterdam, drawn as two polygons. Its
eastern polygon runs straight on a bearing of about 82 deg for some 45 km before it bends into the
Maas precautionary area; a 42.6 km west-east section of it is the school's channel. The fairway is
1.2 km wide (1199-1200 m measured across the route every kilometre), except where its south edge
bulges out to about 3 km wide, 17-23 km from the section's west end.

:func:`channel_section` clips that polygon between two cross lines perpendicular to the route
and simplifies it with Douglas-Peucker (:func:`douglas_peucker`, written here); :func:`write_map`
saves the result as ``shipstudy/maps/eurogeul.yaml`` (WGS84 [lat, lon]), which the package then
reads with :func:`shipstudy.sim.maps.channel_polygon`. The chart itself is never copied into the
repository: ``python -m shipstudy.sim.charts [CHART]`` rebuilds the map file from it.

All geometry is in the local frame of :mod:`shipstudy.geo` (metres, x east, y north).
"""

from __future__ import annotations

import argparse
import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from shipstudy import config, geo
from shipstudy.errors import InputError
from shipstudy.sim.maps import MAPS

DEFAULT_CHART = config.CHART
"""The Dutch North Sea shipping-areas chart (GeoJSON, lon/lat), shipped in ``data/charts/``."""
FEATURE = "DW route naar Europoort"
"""Name of the chart feature holding the Eurogeul deep-water route."""
SECTION_WEST = (51.9760, 3.2497)
"""(lat, lon) [deg] of the route's centre line at the section's west cut (local x ~ -17.2 km)."""
SECTION_EAST = (52.0264, 3.8642)
"""(lat, lon) [deg] of the route's centre line at the section's east cut (local x ~ 25 km), west
of the bend into the Maas precautionary area; the section is about 42.6 km long."""
TOLERANCE_M = 10.0
"""Douglas-Peucker tolerance of the simplified outline [m]."""
ORIGIN = ("converted from the Dutch government geo-information objects (GIO) of the "
          "Omgevingsregeling for the North Sea (versions 2021-07), found in the public repository "
          "peetkes/DispatcherPoc; Dutch regulations carry no copyright (Auteurswet art. 11); a close, "
          "unverified copy of the official publication: good for a study map, not for navigation")
"""Where the chart comes from (``data/charts/ORIGIN.md``)."""


@dataclass
class ChannelSection:
    """A simplified section of a route, in the local frame."""

    polygon: np.ndarray
    """Outline ``(n, 2)`` [m], counter-clockwise, not closed (first vertex not repeated)."""
    west: np.ndarray
    """Centre of the west cut ``(2,)`` [m]."""
    east: np.ndarray
    """Centre of the east cut ``(2,)`` [m]."""
    widths: np.ndarray
    """Channel width across the route every kilometre along it ``(k,)`` [m]."""
    n_source_vertices: int
    """Vertices of the chart polygon the section was cut from."""


def read_areas(path: Path | str) -> list[tuple[str, list[np.ndarray]]]:
    """The named areas of a GeoJSON chart (its Polygon and MultiPolygon features; others skipped).

    Args:
        path: a GeoJSON FeatureCollection with a ``name`` property on each feature.

    Returns:
        ``[(name, [outer ring (n, 2) as (lat, lon) deg, ...]), ...]``, the name with its white
        space normalised.

    Raises:
        InputError: the file is missing, unreadable, or not a collection of polygons.
    """
    path = Path(path)
    try:
        data = json.loads(path.read_text())
        out = []
        for f in data["features"]:
            geom, name = f["geometry"], " ".join(str(f["properties"].get("name", "")).split())
            if geom["type"] not in ("Polygon", "MultiPolygon"):
                continue
            polys = geom["coordinates"] if geom["type"] == "MultiPolygon" else [geom["coordinates"]]
            out.append((name, [np.asarray(poly[0], float)[:, ::-1] for poly in polys]))
    except OSError as err:
        raise InputError(f"{path}: cannot read the chart GeoJSON ({err}); pass the path of the "
                         "shipping-areas chart (data/charts/ORIGIN.md)") from None
    except (ValueError, KeyError, TypeError, IndexError) as err:
        raise InputError(f"{path}: not a GeoJSON FeatureCollection of polygons ({err!r})") from None
    return out


def read_feature(path: Path | str, name: str = FEATURE) -> list[np.ndarray]:
    """Outer rings of every polygon of the chart features called ``name`` (see :func:`read_areas`).

    Returns:
        List of ``(n, 2)`` rings in the local frame [m].

    Raises:
        InputError: the file is missing or unreadable, or has no such feature.
    """
    wanted = " ".join(name.split())
    rings = []
    for area, latlon_rings in read_areas(path):
        if area != wanted:
            continue
        for latlon in latlon_rings:
            x, y = geo.to_local(latlon[:, 0], latlon[:, 1])
            rings.append(np.stack([x, y], axis=-1))
    if not rings:
        raise InputError(f"{path}: no feature named {name!r}; is this the shipping-areas chart?")
    return rings


def clip_half_plane(polygon: np.ndarray, point: np.ndarray, normal: np.ndarray) -> np.ndarray:
    """Part of a polygon on the side ``(p - point) . normal >= 0`` (Sutherland-Hodgman, one edge).

    Args:
        polygon: ``(n, 2)`` vertices in order, not closed.
        point, normal: ``(2,)`` a point on the cut line and the normal pointing to the kept side.

    Returns:
        ``(m, 2)`` vertices of the clipped polygon (a single ring; the clipped shapes here are
        cut across a strip, so the ring stays simple).
    """
    side = (polygon - point) @ normal
    out = []
    for i in range(len(polygon)):
        j = (i + 1) % len(polygon)
        if side[i] >= 0:
            out.append(polygon[i])
        if (side[i] >= 0) != (side[j] >= 0):
            t = side[i] / (side[i] - side[j])
            out.append(polygon[i] + t * (polygon[j] - polygon[i]))
    return np.asarray(out)


def _dp_chain(points: np.ndarray, tolerance: float) -> np.ndarray:
    """Douglas-Peucker on an open chain: boolean mask of the vertices kept."""
    keep = np.zeros(len(points), bool)
    keep[[0, -1]] = True
    stack = [(0, len(points) - 1)]
    while stack:
        i, j = stack.pop()
        if j <= i + 1:
            continue
        a, b = points[i], points[j]
        ab = b - a
        rel = points[i + 1:j] - a
        length = np.hypot(*ab)
        if length > 0:
            dist = np.abs(ab[0] * rel[:, 1] - ab[1] * rel[:, 0]) / length
        else:
            dist = np.hypot(rel[:, 0], rel[:, 1])
        k = int(np.argmax(dist))
        if dist[k] > tolerance:
            keep[i + 1 + k] = True
            stack += [(i, i + 1 + k), (i + 1 + k, j)]
    return keep


def douglas_peucker(ring: np.ndarray, tolerance: float) -> np.ndarray:
    """Simplify a closed ring so that no dropped vertex lies farther than ``tolerance`` from it.

    The ring is split at its first vertex and the vertex farthest from it, and each half is
    simplified as an open chain (Douglas & Peucker 1973).

    Args:
        ring: ``(n, 2)`` vertices, not closed.
        tolerance: largest distance [m] of a dropped vertex from the simplified outline.

    Returns:
        ``(m, 2)`` the kept vertices, in the original order.
    """
    far = int(np.argmax(np.hypot(*(ring - ring[0]).T)))
    closed = np.vstack([ring, ring[:1]])
    first = _dp_chain(closed[: far + 1], tolerance)
    second = _dp_chain(closed[far:], tolerance)
    keep = np.concatenate([first, second[1:-1]])
    return ring[keep]


def _signed_area(ring: np.ndarray) -> float:
    x, y = ring[:, 0], ring[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def cross_section(polygon: np.ndarray, point: np.ndarray, direction: np.ndarray) -> tuple[float, float]:
    """Where the line through ``point`` along ``direction`` leaves the polygon, both ways.

    Args:
        polygon: ``(n, 2)`` vertices; point: ``(2,)`` inside it; direction: unit ``(2,)``.

    Returns:
        ``(back, ahead)``: signed distances [m] along ``direction`` to the nearest edge behind
        (negative) and ahead (positive).
    """
    a = polygon - point
    b = np.roll(polygon, -1, axis=0) - point
    e = b - a
    denom = direction[0] * e[:, 1] - direction[1] * e[:, 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (a[:, 0] * e[:, 1] - a[:, 1] * e[:, 0]) / denom  # distance along the line
        u = (a[:, 0] * direction[1] - a[:, 1] * direction[0]) / denom  # position on the edge
    hit = (np.abs(denom) > 1e-12) & (u >= 0) & (u <= 1)
    t = t[hit]
    return float(t[t < 0].max(initial=-np.inf)), float(t[t > 0].min(initial=np.inf))


def channel_section(chart: Path | str = DEFAULT_CHART, west=SECTION_WEST, east=SECTION_EAST,
                    tolerance: float = TOLERANCE_M) -> ChannelSection:
    """Cut and simplify the west-east section of the Eurogeul between two centre-line points.

    Args:
        chart: the shipping-areas GeoJSON.
        west, east: ``(lat, lon)`` [deg] of the route's centre line at the two cuts; the cuts
            are perpendicular to the line between them.
        tolerance: Douglas-Peucker tolerance [m].

    Returns:
        The :class:`ChannelSection`, its cut centres recomputed on the simplified outline.
    """
    w = np.array(geo.to_local(*west), float)
    e = np.array(geo.to_local(*east), float)
    axis = (e - w) / np.hypot(*(e - w))
    rings = read_feature(chart)
    source = next((r for r in rings if geo.points_in_polygon((w + e) / 2, r)), None)
    if source is None:
        raise InputError(f"{chart}: no polygon of {FEATURE!r} holds the section's midpoint")
    ring = clip_half_plane(clip_half_plane(source, w, axis), e, -axis)
    ring = douglas_peucker(ring, tolerance)
    if _signed_area(ring) < 0:
        ring = ring[::-1]
    across = np.array([-axis[1], axis[0]])  # to port of the eastbound route
    centres = []
    for cut, inward in ((w, axis), (e, -axis)):
        back, ahead = cross_section(ring, cut + inward, across)  # 1 m inside the cut
        centres.append(cut + across * (back + ahead) / 2)
    length = float(np.hypot(*(e - w)))
    stations = [w + axis * s for s in np.arange(500.0, length - 400.0, 1000.0)]
    widths = np.array([np.diff(cross_section(ring, p, across))[0] for p in stations])
    return ChannelSection(ring, centres[0], centres[1], widths, len(source))


def map_text(section: ChannelSection, chart: Path | str = DEFAULT_CHART,
             tolerance: float = TOLERANCE_M) -> str:
    """The map file's YAML text: ``name``, ``source``, ``route``, ``width_m`` and ``polygon``."""
    lat, lon = geo.to_latlon(section.polygon[:, 0], section.polygon[:, 1])
    (wlat, elat), (wlon, elon) = geo.to_latlon(*np.stack([section.west, section.east], axis=1))
    length = np.hypot(*(section.east - section.west))
    widths = section.widths
    lines = [
        "# Written by `python -m shipstudy.sim.charts` (shipstudy/sim/charts.py); do not edit by hand.",
        "name: eurogeul",
        "source: >-",
        f"  Chart '{Path(chart).name}' (Dutch North Sea shipping areas 2021), feature '{FEATURE}'",
        "  (the Eurogeul deep-water route into Rotterdam), its eastern polygon of",
        f"  {section.n_source_vertices} vertices cut between two cross lines perpendicular to the route",
        f"  and simplified by Douglas-Peucker with a tolerance of {tolerance:g} m. "
        f"Chart origin: {ORIGIN}.",
        "route:",
        "  # centre of the channel at its west and east cuts [lat, lon]; own ships sail west to east",
        f"  west: [{wlat:.7f}, {wlon:.7f}]",
        f"  east: [{elat:.7f}, {elon:.7f}]",
        f"  length_m: {length:.0f}",
        "width_m:  # across the route, every km along it",
        f"  min: {widths.min():.0f}",
        f"  median: {np.median(widths):.0f}",
        f"  max: {widths.max():.0f}",
        "polygon:  # [lat, lon] WGS84 deg, counter-clockwise",
    ]
    lines += [f"  - [{a:.7f}, {b:.7f}]" for a, b in zip(lat, lon)]
    return "\n".join(lines) + "\n"


def write_map(chart: Path | str = DEFAULT_CHART, path: Path | None = None) -> Path:
    """Cut the section from ``chart`` and write it as the map file (default ``maps/eurogeul.yaml``)."""
    path = Path(path) if path is not None else MAPS / "eurogeul.yaml"
    path.write_text(map_text(channel_section(chart), chart))
    return path


def main(argv: list[str] | None = None) -> int:
    """``python -m shipstudy.sim.charts [CHART] [--out PATH]``: rebuild the Eurogeul map file."""
    parser = argparse.ArgumentParser(prog="python -m shipstudy.sim.charts", description=main.__doc__)
    parser.add_argument("chart", nargs="?", default=str(DEFAULT_CHART), help="shipping-areas GeoJSON")
    parser.add_argument("--out", default=None, help="map file to write (default: the package's)")
    args = parser.parse_args(argv)
    out = write_map(args.chart, None if args.out is None else Path(args.out))
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
