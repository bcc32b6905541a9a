"""Land and the coast: where a ship runs aground, as a raster the compiled step looks up.

The thesis's simulator bounds the sea by its channel (§3.2.2, §4.2.2); real traffic sails between
coasts. A :class:`LandMask` is a raster of square cells (:data:`CELL_M`) in a scenario's local
frame, 1 where the cell's centre is on land: own ship **runs aground** when her position falls in a
land cell (:meth:`LandMask.on_land`, the NumPy reference, and :func:`on_land_one`, the same
arithmetic compiled for :mod:`shipstudy.sim.world_compiled`), which ends the episode as a collision
does. Her reference point is her position; depth is not modelled (shallows charted at sea are sea).
Outside the raster is sea.

A scenario says where land is (``land:`` in :mod:`shipstudy.sim.scenario`) in one of two ways:

* ``land: coastline``: the **OpenStreetMap coastline**, through ``roaring-landmask`` (a small,
  well-kept library that answers "is this point on land?" from OpenStreetMap's land polygons, or
  GSHHG's), over the area own ship can reach in the scenario's time (:func:`reach_box`);
* ``land: [[[x, y], ...], ...]``: polygons of the scenario's frame, drawn by hand (tests, made-up
  coasts), rasterised by :func:`from_polygons`.

OpenStreetMap's polygons rather than GSHHG's: GSHHG's full resolution puts a fifth of the Solent
recording's reports of vessels under way (above 3 kn) on land, in Portsmouth harbour and the
Medina, OpenStreetMap's none (``tests/test_land.py`` checks the latter on the shipped tiles).

**Tiles.** Asking the library is slow (its mask takes about 20 s to load, then some 4 us a point),
so the coastline is rasterised in tiles of :data:`TILE_CELLS` x :data:`TILE_CELLS` cells aligned on
the frame's origin, kept in one file per frame (:func:`tile_path`): first looked for under the
real-data folder (``data/land/``, where the tiles of the shipped ``solent-ais`` family are, built
by this code, with their origin and terms in ``data/land/ORIGIN.md``), then under
``data/interim/land/``, where tiles built on the way are written.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np
from numba import njit

from shipstudy import config, geo, numba_cache

CELL_M = 25.0
"""Side of a raster cell [m]: the accuracy of OpenStreetMap's coastline is of this order, and a
ship is some 150 m long."""
TILE_CELLS = 160
"""Cells along a side of a coastline tile (4 km at :data:`CELL_M`)."""
REACH_MARGIN_M = 1000.0
"""Land is looked at this far beyond where own ship can sail in a scenario's time [m]."""
SOURCE = "OpenStreetMap land polygons (roaring-landmask, OSM provider)"
"""Where ``land: coastline`` comes from."""


@dataclass(frozen=True, eq=False)
class LandMask:
    """Land as a raster in a local frame: ``grid[i, j]`` is the cell ``x0 + j * cell <= x < x0 +
    (j + 1) * cell``, ``y0 + i * cell <= y < ...``."""

    grid: np.ndarray
    """1 on land, 0 at sea ``(ny, nx)`` (uint8)."""
    x0: float
    """West edge of the raster [m, the frame's grid]."""
    y0: float
    """South edge [m]."""
    cell: float = CELL_M
    """Side of a cell [m]."""
    source: str = "polygons"
    """What it was made from, for messages and figures."""

    def on_land(self, pos) -> np.ndarray:
        """Whether each position ``(..., 2)`` [m] is in a land cell (``(...)`` bool); outside the raster: no."""
        pos = np.asarray(pos, float)
        j = np.floor((pos[..., 0] - self.x0) / self.cell)
        i = np.floor((pos[..., 1] - self.y0) / self.cell)
        ny, nx = self.grid.shape
        inside = (i >= 0) & (i < ny) & (j >= 0) & (j < nx)
        out = np.zeros(np.shape(inside), bool)
        out[inside] = self.grid[i[inside].astype(np.int64), j[inside].astype(np.int64)] != 0
        return out

    def line_at_sea(self, a, b) -> bool:
        """Whether the straight line from ``a`` to ``b`` ``(2,)`` [m] stays at sea (sampled every
        half cell, both ends included)."""
        a, b = np.asarray(a, float), np.asarray(b, float)
        n = max(2, int(np.ceil(np.hypot(*(b - a)) / (self.cell / 2))) + 1)
        return not self.on_land(a + np.linspace(0.0, 1.0, n)[:, None] * (b - a)).any()

    def __deepcopy__(self, memo) -> "LandMask":
        return self  # immutable: scenario variants share it

    @property
    def extent(self) -> tuple[float, float, float, float]:
        """``(west, east, south, north)`` [m], as matplotlib's ``imshow`` takes it."""
        ny, nx = self.grid.shape
        return self.x0, self.x0 + nx * self.cell, self.y0, self.y0 + ny * self.cell


@njit(cache=True)
def on_land_one(grid, x0, y0, cell, x, y) -> bool:
    """:meth:`LandMask.on_land` of one position, compiled (the same operations: bit for bit)."""
    j = np.floor((x - x0) / cell)
    i = np.floor((y - y0) / cell)
    if i < 0 or j < 0 or i >= grid.shape[0] or j >= grid.shape[1]:
        return False
    return grid[int(i), int(j)] != 0


NO_LAND = np.zeros((0, 0), np.uint8)
"""The grid a situation without land gives the compiled step."""


def from_polygons(polygons, cell: float = CELL_M) -> LandMask:
    """A mask of hand-drawn land polygons, each ``(k, 2)`` [m], over their bounding box plus a cell.

    A cell is land when its centre lies in one of the polygons (even-odd rule, as
    :func:`shipstudy.geo.points_in_polygon`).
    """
    polys = [np.asarray(p, float) for p in polygons]
    allpts = np.concatenate(polys)
    x0, y0 = np.floor(allpts.min(axis=0) / cell) * cell - cell
    x1, y1 = np.ceil(allpts.max(axis=0) / cell) * cell + cell
    nx, ny = int(round((x1 - x0) / cell)), int(round((y1 - y0) / cell))
    cx = x0 + (np.arange(nx) + 0.5) * cell
    cy = y0 + (np.arange(ny) + 0.5) * cell
    centres = np.stack(np.meshgrid(cx, cy), axis=-1)
    grid = np.zeros((ny, nx), np.uint8)
    for p in polys:
        grid |= geo.points_in_polygon(centres, p).astype(np.uint8)
    return LandMask(grid, float(x0), float(y0), cell, "polygons")


# --- the coastline, by tiles ----------------------------------------------------------------------

def reach_box(start, speed: float, max_steps: int) -> tuple[float, float, float, float]:
    """``(west, south, east, north)`` [m] own ship can reach from ``start`` ``(2,)`` in ``max_steps``
    seconds at ``speed`` [m/s], plus :data:`REACH_MARGIN_M`."""
    r = speed * max_steps + REACH_MARGIN_M
    return start[0] - r, start[1] - r, start[0] + r, start[1] + r


def tile_path(frame: geo.Frame, folder: Path) -> Path:
    """The file of a frame's coastline tiles in ``folder``."""
    return Path(folder) / f"coastline-{frame.lat0:+.4f}{frame.lon0:+.4f}-{CELL_M:g}m.npz"


def library_version() -> str:
    """The land library and its version, as tile files record them (tiles of another are built again)."""
    from importlib.metadata import version

    return f"roaring-landmask {version('roaring-landmask')} OSM"


def _folders() -> tuple[Path, Path]:
    """Where tiles are looked for (shipped, then built) and where new ones are written (the second)."""
    return config.REAL_DATA / "land", config.INTERIM / "land"


@lru_cache(maxsize=1)
def _library():
    """The library's OpenStreetMap mask (loaded once per process: some 20 s)."""
    import roaring_landmask

    return roaring_landmask.RoaringLandmask.new_with_provider(roaring_landmask.LandmaskProvider.Osm)


class _Tiles:
    """A frame's coastline tiles: read from the files, built from the library when missing."""

    def __init__(self, frame: geo.Frame):
        self.frame, self.tiles, self.new = frame, {}, 0
        for folder in _folders():
            path = tile_path(frame, folder)
            if path.exists():
                with np.load(path) as f:
                    if str(f["source"]) != library_version():
                        continue
                    for key, bits in zip(map(tuple, f["keys"]), f["bits"]):
                        self.tiles.setdefault(key, np.unpackbits(bits)[: TILE_CELLS**2].reshape(TILE_CELLS, -1))

    def tile(self, i: int, j: int) -> np.ndarray:
        """The tile whose south-west corner is ``(j, i) * TILE_CELLS * CELL_M`` [m] ``(TILE_CELLS,) * 2``."""
        if (i, j) not in self.tiles:
            side = TILE_CELLS * CELL_M
            c = (np.arange(TILE_CELLS) + 0.5) * CELL_M
            x, y = np.meshgrid(j * side + c, i * side + c)
            lat, lon = self.frame.to_latlon(x.ravel(), y.ravel())
            self.tiles[(i, j)] = _library().contains_many(np.asarray(lon, float), np.asarray(lat, float)).reshape(
                TILE_CELLS, TILE_CELLS).astype(np.uint8)
            self.new += 1
        return self.tiles[(i, j)]

    def save(self) -> None:
        """Write every tile held to the built-tiles folder (atomically), if any was built."""
        if not self.new:
            return
        path = tile_path(self.frame, _folders()[1])
        path.parent.mkdir(parents=True, exist_ok=True)
        keys = sorted(self.tiles)
        tmp = path.with_suffix(f".{os.getpid()}.tmp.npz")
        np.savez_compressed(tmp, source=np.array(library_version()), keys=np.array(keys, np.int32).reshape(-1, 2),
                            bits=np.array([np.packbits(self.tiles[k]) for k in keys]))
        os.replace(tmp, path)
        self.new = 0


@lru_cache(maxsize=16)
def _tiles(frame: geo.Frame) -> _Tiles:
    return _Tiles(frame)


def coastline(frame: geo.Frame, box) -> LandMask:
    """The coastline's mask over ``box`` ``(west, south, east, north)`` [m] of ``frame`` (whole tiles)."""
    side = TILE_CELLS * CELL_M
    j0, i0 = int(np.floor(box[0] / side)), int(np.floor(box[1] / side))
    j1, i1 = int(np.floor(box[2] / side)), int(np.floor(box[3] / side))
    tiles = _tiles(frame)
    grid = np.block([[tiles.tile(i, j) for j in range(j0, j1 + 1)] for i in range(i0, i1 + 1)])
    tiles.save()
    return LandMask(np.ascontiguousarray(grid, np.uint8), j0 * side, i0 * side, CELL_M, SOURCE)



def coastline_held(frame: geo.Frame) -> LandMask | None:
    """For figures: the coastline of every tile held for ``frame`` (shipped or built), over their
    bounding box, the tiles not held left as sea; None when none is."""
    tiles = _tiles(frame)
    if not tiles.tiles:
        return None
    keys = np.array(sorted(tiles.tiles))
    (i0, j0), (i1, j1) = keys.min(axis=0), keys.max(axis=0)
    grid = np.zeros(((i1 - i0 + 1) * TILE_CELLS, (j1 - j0 + 1) * TILE_CELLS), np.uint8)
    for i, j in keys:
        grid[(i - i0) * TILE_CELLS:(i - i0 + 1) * TILE_CELLS, (j - j0) * TILE_CELLS:(j - j0 + 1) * TILE_CELLS] = \
            tiles.tiles[(int(i), int(j))]
    side = TILE_CELLS * CELL_M
    return LandMask(grid, float(j0 * side), float(i0 * side), CELL_M, SOURCE)


numba_cache.refresh_caches(globals(), numba_cache.fingerprint(Path(__file__)))
