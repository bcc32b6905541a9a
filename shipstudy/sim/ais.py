"""AIS recordings: real position reports read, checked and resampled to the simulator's second.

An AIS file is a table of position reports, one row per report: time, MMSI (the vessel), latitude,
longitude, course and speed over ground. National archives and research data sets spell the
columns differently (``MMSI``, ``Latitude`` or ``Latitude_degrees`` or ``LAT``, ``COG``, ``SOG``,
``Time`` or ``BaseDateTime``); :data:`COLUMNS` maps the common spellings. pandas reads the table;
nothing else is needed (a trajectory library such as movingpandas would bring geopandas and
shapely for what is here one ``numpy.interp`` per vessel).

**Checks** (:func:`read`). A malformed file (missing, empty, a required column missing, text in a
number column) is an :class:`~shipstudy.errors.InputError` naming the file, and the row and
column where one is at fault. Impossible reports are dropped and counted by reason, never
silently (:attr:`Recording.dropped`, :func:`describe`):

==================  ===============================================================================
``position``        latitude outside [-90, 90] or longitude outside [-180, 180] (AIS sends 91 / 181
                    for "not available")
``speed``           SOG below 0 or above :data:`MAX_SOG_KN` (AIS sends 102.3 for "not available")
``duplicate``       a second report of the same vessel at the same time
``jump``            a position that the vessel could only have reached from its last kept report at
                    more than :data:`MAX_JUMP_KN` (with :data:`JUMP_SLACK_M` for timing and
                    rounding; the Solent file's longitude of 54.83 deg for MMSI 245188000, 3 900 km
                    east of the vessel's other reports, is one)
==================  ===============================================================================

**Tracks** (:func:`tracks`): each vessel's kept reports, projected into a local frame
(:class:`shipstudy.geo.Frame`, by default centred on the recording), linearly interpolated to
every whole second between its first and last report; course (true COG turned to the frame's
grid) and speed are interpolated likewise (the course along the shorter way round).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import numpy as np
import pandas as pd

from shipstudy import config, geo
from shipstudy.errors import InputError

COLUMNS = {
    "time": ("Time", "BaseDateTime", "Timestamp", "# Timestamp", "time", "timestamp", "datetime"),
    "mmsi": ("MMSI", "mmsi"),
    "lat": ("Latitude_degrees", "Latitude", "LAT", "lat", "latitude"),
    "lon": ("Longitude_degrees", "Longitude", "LON", "lon", "longitude"),
    "cog": ("COG_degrees", "COG", "cog"),
    "sog": ("SOG_knots", "SOG", "sog"),
}
"""The recording's fields and the column names each is read from, the first found used."""
MAX_SOG_KN = 50.0
"""Largest plausible speed over ground [kn]; above it (or below 0) a report is dropped."""
MAX_JUMP_KN = 50.0
"""A report the vessel could only reach from its last kept one faster than this [kn] is dropped."""
JUMP_SLACK_M = 100.0
"""Distance allowed beyond :data:`MAX_JUMP_KN` times the time between two reports [m]: report times
are times of reception, a second or two apart from the fix, and positions are rounded (a 27-kn
ferry of the Solent file reads 53 kn between two reports 1.5 s apart)."""
KNOT = 1852.0 / 3600.0
"""One knot [m/s]."""
REASONS = ("position", "speed", "duplicate", "jump")
"""Why a report is dropped (see the module docstring)."""


@dataclass
class Recording:
    """The kept reports of an AIS file, with what was dropped and why."""

    path: Path
    reports: pd.DataFrame
    """Columns ``mmsi`` (int), ``t`` [s from the first report], ``lat``, ``lon`` [deg], ``cog``
    [deg true], ``sog`` [kn], ``row`` (the file's line number), sorted by vessel and time."""
    start: pd.Timestamp
    """Time of the first report (``t = 0``)."""
    dropped: dict[str, int] = field(default_factory=dict)
    """Reports dropped, by reason (:data:`REASONS`)."""
    dropped_rows: pd.DataFrame | None = None
    """The dropped reports: ``row``, ``mmsi``, ``reason``."""

    @property
    def vessels(self) -> list[int]:
        """The MMSIs, in increasing order."""
        return sorted(int(m) for m in self.reports["mmsi"].unique())

    @property
    def duration_s(self) -> float:
        return float(self.reports["t"].max())


def _column(df: pd.DataFrame, key: str, path: Path) -> str:
    for name in COLUMNS[key]:
        if name in df.columns:
            return name
    raise InputError(f"{path}: no {key} column (looked for {', '.join(COLUMNS[key])}; the file has "
                     f"{', '.join(map(str, df.columns))})")


def _numbers(df: pd.DataFrame, name: str, path: Path) -> np.ndarray:
    values = pd.to_numeric(df[name], errors="coerce")
    bad = np.flatnonzero(values.isna().to_numpy())
    if len(bad):
        i = int(bad[0])
        raise InputError(f"{path}: row {i + 2}, column {name!r}: {df[name].iloc[i]!r} is not a number "
                         f"({len(bad)} such rows)")
    return values.to_numpy(float)


def read(path) -> Recording:
    """Read, check and sort an AIS file (see the module docstring).

    Raises:
        InputError: the file is missing or empty, a column is missing, or a number column holds
            text or nothing (naming the file, the first such row, counting from the header as row
            1, and the column).
    """
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: no such AIS file")
    try:
        df = pd.read_csv(path, dtype=str, keep_default_na=False)
    except pd.errors.EmptyDataError:
        raise InputError(f"{path}: the AIS file is empty") from None
    except (pd.errors.ParserError, UnicodeDecodeError) as err:
        raise InputError(f"{path}: not a CSV table ({str(err).splitlines()[0]})") from None
    if df.empty:
        raise InputError(f"{path}: the AIS file holds a header but no reports")
    names = {key: _column(df, key, path) for key in COLUMNS}
    time = pd.to_datetime(df[names["time"]], errors="coerce")
    if time.isna().any():
        i = int(np.flatnonzero(time.isna().to_numpy())[0])
        raise InputError(f"{path}: row {i + 2}, column {names['time']!r}: {df[names['time']].iloc[i]!r} "
                         "is not a time")
    table = pd.DataFrame({key: _numbers(df, names[key], path) for key in ("mmsi", "lat", "lon", "cog", "sog")})
    table["mmsi"] = table["mmsi"].astype(np.int64)
    table["time"] = time.to_numpy()
    table["row"] = np.arange(len(df)) + 2
    reason = pd.Series("", index=table.index)
    reason[(table["lat"].abs() > 90) | (table["lon"].abs() > 180)] = "position"
    reason[(reason == "") & ((table["sog"] < 0) | (table["sog"] > MAX_SOG_KN))] = "speed"
    table = table.sort_values(["mmsi", "time", "row"], kind="stable")
    reason = reason[table.index]
    reason[(reason == "") & table.duplicated(["mmsi", "time"])] = "duplicate"
    reason = _jumps(table, reason)
    kept = table[reason == ""]
    start = kept["time"].min()
    reports = kept.assign(t=(kept["time"] - start).dt.total_seconds()).drop(columns="time")
    dropped = table[reason != ""].assign(reason=reason[reason != ""])[["row", "mmsi", "reason"]]
    return Recording(path, reports.reset_index(drop=True)[["mmsi", "t", "lat", "lon", "cog", "sog", "row"]],
                     pd.Timestamp(start), {r: int((dropped["reason"] == r).sum()) for r in REASONS},
                     dropped.sort_values("row").reset_index(drop=True))


def _jumps(table: pd.DataFrame, reason: pd.Series) -> pd.Series:
    """Mark the reports no vessel could reach from its last kept one below :data:`MAX_JUMP_KN`."""
    reason = reason.copy()
    for _, group in table[reason == ""].groupby("mmsi", sort=False):
        t = (group["time"] - group["time"].iloc[0]).dt.total_seconds().to_numpy()
        lat, lon = group["lat"].to_numpy(), group["lon"].to_numpy()
        last = 0
        for k in range(1, len(group)):
            _, _, dist = geo_inverse(lon[last], lat[last], lon[k], lat[k])
            if dist > MAX_JUMP_KN * KNOT * (t[k] - t[last]) + JUMP_SLACK_M:
                reason[group.index[k]] = "jump"
            else:
                last = k
    return reason


def geo_inverse(lon0, lat0, lon1, lat1):
    """Forward azimuth, back azimuth [deg] and distance [m] between positions on the WGS84 ellipsoid."""
    return geo._GEOD.inv(lon0, lat0, lon1, lat1)


def describe(rec: Recording) -> str:
    """One line: what was kept, and what was dropped by reason."""
    dropped = ", ".join(f"{n} {r}" for r, n in rec.dropped.items() if n) or "none"
    first = ""
    if rec.dropped_rows is not None and len(rec.dropped_rows):
        d = rec.dropped_rows.iloc[0]
        first = f" (first: row {int(d['row'])}, MMSI {int(d['mmsi'])}, {d['reason']})"
    return (f"{rec.path.name}: {len(rec.reports)} reports of {len(rec.vessels)} vessels over "
            f"{rec.duration_s / 60:.1f} min kept; dropped: {dropped}{first}")


@dataclass
class VesselTrack:
    """One vessel's recording resampled to whole seconds, in a local frame."""

    mmsi: int
    t: np.ndarray
    """Whole seconds from the recording's start ``(T,)`` [s]."""
    pos: np.ndarray
    """Positions ``(T, 2)`` [m, the frame's grid]."""
    course: np.ndarray
    """Course over ground ``(T,)`` [deg, the frame's grid]."""
    speed: np.ndarray
    """Speed over ground ``(T,)`` [m/s]."""

    def at(self, t) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """``(pos (..., 2), course, speed, present)`` at whole seconds ``t``; outside the track the
        nearest end is given and ``present`` is False."""
        t = np.asarray(t)
        i = np.clip(np.asarray(t - self.t[0], int), 0, len(self.t) - 1)
        present = (t >= self.t[0]) & (t <= self.t[-1])
        return self.pos[i], self.course[i], self.speed[i], present


def tracks(rec: Recording, frame: geo.Frame | None = None) -> dict[int, VesselTrack]:
    """Every vessel's track at every whole second of its recorded span (see the module docstring).

    Args:
        frame: the local frame (default :meth:`shipstudy.geo.Frame.centred_on` the reports).
    """
    frame = frame or geo.Frame.centred_on(rec.reports["lat"], rec.reports["lon"])
    out = {}
    for mmsi, g in rec.reports.groupby("mmsi"):
        t, lat, lon = g["t"].to_numpy(), g["lat"].to_numpy(), g["lon"].to_numpy()
        x, y = frame.to_local(lat, lon)
        grid = frame.grid_heading(lat, lon, g["cog"].to_numpy())
        seconds = np.arange(np.ceil(t[0]), np.floor(t[-1]) + 1.0)
        if len(seconds) == 0:  # a single report, or two within one second: one moment
            seconds = np.array([np.round(t[0])])
        unwrapped = np.degrees(np.unwrap(np.radians(grid)))
        out[int(mmsi)] = VesselTrack(
            int(mmsi), seconds.astype(int),
            np.stack([np.interp(seconds, t, x), np.interp(seconds, t, y)], axis=-1),
            geo.wrap_heading(np.interp(seconds, t, unwrapped)),
            np.interp(seconds, t, g["sog"].to_numpy()) * KNOT)
    return out


def resolve(name: str, source: str = "<dict>") -> Path:
    """The AIS file a scenario names: as given if absolute, else beside the scenario file if there,
    else under the real-data folder (:data:`shipstudy.config.REAL_DATA`, the repository's ``data/``)."""
    path = Path(name)
    if path.is_absolute():
        return path
    if source != "<dict>" and (Path(source).parent / path).exists():
        return Path(source).parent / path
    return config.REAL_DATA / path


@lru_cache(maxsize=8)
def load_tracks(path: Path, frame: geo.Frame) -> dict[int, VesselTrack]:
    """:func:`tracks` of :func:`read` ``(path)`` in ``frame``, read once per process."""
    return tracks(read(path), frame)
