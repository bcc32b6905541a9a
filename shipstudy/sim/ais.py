"""AIS recordings: real position reports read, checked and resampled to the simulator's second.

An AIS file is a table of position reports, one row per report: time, MMSI (the vessel), latitude,
longitude, course and speed over ground. The archives researchers download write them in their own
layouts (:mod:`shipstudy.sim.ais_formats`: the Danish Maritime Authority's, MarineCadastre's,
Kystverket's and generic ``mmsi,time,lat,lon,sog,cog`` tables, told apart by their columns, their
times read in the archive's order); :mod:`shipstudy.sim.ais_csv` reads only the needed columns,
typed and block by block, with a bounding box and a time window applied while reading, and
:mod:`shipstudy.sim.ais_nmea` decodes raw NMEA sentences into the same reports. Nothing more is
needed (a trajectory library such as movingpandas would bring geopandas and shapely for what is
here one ``numpy.interp`` per vessel).

**Checks** (:func:`read`). A malformed file (missing, empty, a needed column missing, text in a
number column, dates whose day/month order nothing settles) is an
:class:`~shipstudy.errors.InputError` naming the file, and the row and column where one is at
fault; so is a file in which no report is usable. Reports left out are counted by reason, never
silently (:attr:`Recording.dropped`, :attr:`Recording.outside`, :func:`describe`), the first
reason that applies being a report's:

========================  ========================================================================
``malformed row``         a row with the wrong number of fields
``MMSI missing``          no MMSI
``base station`` ...      no vessel: the MMSI's structure or ``Type of mobile`` says a base station,
                          an aid to navigation, a SAR aircraft, a distress device, or no ship
                          station (:func:`shipstudy.sim.ais_formats.station_kind`)
``time missing``          no time
``position missing``      no latitude or longitude
``position not available``  latitude 91 or longitude 181 (ITU-R M.1371's "not available")
``position out of range``   latitude outside [-90, 90] or longitude outside [-180, 180]
``speed``                 SOG below 0 or above :data:`MAX_SOG_KN` (but 102.3, "not available")
``duplicate``             a second report of the same vessel at the same time
``jump``                  a position that the vessel could only have reached from its last kept
                          report at more than :data:`MAX_JUMP_KN` (with :data:`JUMP_SLACK_M` for
                          timing and rounding; the Solent file's longitude of 54.83 deg for MMSI
                          245188000, 3 900 km east of the vessel's other reports, is one)
========================  ========================================================================

Reports outside the bounding box or the time window are counted apart (``outside``).

**Fields** of a kept report that are missing (empty), not available (COG 360, SOG 102.3) or out of
range (COG outside [0, 360)) are dropped alone, the report kept, and counted by field and
reason (:attr:`Recording.fields`); the value is NaN in :attr:`Recording.reports`.

**Tracks** (:func:`tracks`): each vessel's kept reports, projected into a local frame
(:class:`shipstudy.geo.Frame`, by default centred on the recording), linearly interpolated to
every whole second between its first and last report; course (true COG turned to the frame's
grid) and speed are interpolated likewise over the reports that have one (the course along the
shorter way round), a report without one left out of that interpolation; a vessel that gives
none at all gets them from her positions (the bearing and length of each leg between reports).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from shipstudy import config, filecache, geo
from shipstudy.errors import InputError
from shipstudy.sim import ais_csv, ais_formats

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
REASONS = ais_csv.READ_REASONS + ("speed", "duplicate", "jump")
"""Why a report is dropped (see the module docstring), in the order they are tested."""
FIELD_REASONS = ("missing", "not available", "out of range")
"""Why a field of a kept report is dropped."""
EARTH_RADIUS_M = 6_371_008.8
"""Mean radius of the Earth [m], for the jump test's quick distance (checked on the ellipsoid where
it matters, :func:`_jumps`)."""
QUICK_LEG_DEG = 0.5
"""Legs shorter than this in latitude and longitude [deg] are screened by the quick distance."""
JUMP_CHUNK = 1 << 18
"""Reports screened for jumps at a time."""


@dataclass
class Recording:
    """The kept reports of an AIS file, with what was dropped and why."""

    path: Path
    reports: pd.DataFrame
    """Columns ``mmsi`` (int), ``t`` [s from the first report], ``lat``, ``lon`` [deg], ``cog``
    [deg true], ``sog`` [kn] (NaN where the field was dropped), ``row`` (the file's line number),
    sorted by vessel and time."""
    start: pd.Timestamp
    """Time of the first kept report (``t = 0``), UTC."""
    dropped: dict[str, int] = field(default_factory=dict)
    """Reports dropped, by reason (:data:`REASONS`)."""
    dropped_rows: pd.DataFrame | None = None
    """The dropped reports: ``row``, ``mmsi`` (-1: none), ``reason``."""
    outside: dict[str, int] = field(default_factory=dict)
    """Reports outside the bounding box or the time window."""
    fields: dict[str, dict[str, int]] = field(default_factory=dict)
    """Fields of kept reports dropped: ``{"cog": {reason: n}, "sog": {reason: n}}``."""
    archive: str = "generic"
    """The archive the file's columns tell (:data:`shipstudy.sim.ais_formats.ARCHIVES`)."""
    times: str = ""
    """How the times were read (their format; for day and month as numbers, the order and what
    settled it)."""

    @property
    def vessels(self) -> list[int]:
        """The MMSIs, in increasing order."""
        return sorted(int(m) for m in self.reports["mmsi"].unique())

    @property
    def duration_s(self) -> float:
        return float(self.reports["t"].max())


def read(path, order: str | None = None, window: ais_csv.Window = ais_csv.Window()) -> Recording:
    """Read, check and sort an AIS file (see the module docstring).

    Args:
        path: a CSV file (:mod:`shipstudy.sim.ais_csv`), or raw NMEA sentences (``.nmea``, ``.txt``,
            :mod:`shipstudy.sim.ais_nmea`).
        order: ``"dayfirst"`` or ``"monthfirst"``: how dates written as numbers are read (None: by the
            archive, else by the values).
        window: a bounding box and a time window applied while reading.

    Raises:
        InputError: the file is missing or empty, a column is missing, a needed column holds text,
            the day/month order is not settled, or no report is usable (naming the file, and the
            row, counting from the header as row 1, and the column where one is at fault).
    """
    path = Path(path)
    if path.suffix.lower() in (".nmea", ".txt", ".ais"):
        from shipstudy.sim import ais_nmea

        scan = ais_nmea.scan(path, window)
    else:
        scan = ais_csv.scan(path, order, window)
    order_ = _sort_order(scan.arrays["mmsi"], scan.arrays["time"])
    a = {k: scan.arrays.pop(k)[order_] for k in list(scan.arrays)}  # each column sorted, its unsorted copy freed
    del order_
    code = np.full(len(a["mmsi"]), -1, np.int8)
    speed = (a["sog"] < 0) | (a["sog"] > MAX_SOG_KN) & (a["sog"] != ais_formats.NOT_AVAILABLE["sog"])
    code[speed] = REASONS.index("speed")
    _duplicates(a, code)
    _jumps(a, code)
    return _recording(scan, a, code)


def _sort_order(mmsi: np.ndarray, time_ms: np.ndarray) -> np.ndarray:
    """The stable order by vessel, then time (file order among equals)."""
    if not len(mmsi):
        return np.zeros(0, np.int64)
    t = time_ms - time_ms.min()
    if mmsi.min() >= 0 and mmsi.max() < (1 << 30) and t.max() < (1 << 33):  # one int64 key: a quick sort
        return np.argsort((mmsi << 33) | t, kind="stable")
    return np.lexsort((t, mmsi))


def _duplicates(a: dict, code: np.ndarray) -> None:
    """Mark a second report of a vessel at the same time (in place)."""
    good = np.flatnonzero(code < 0)
    m, t = a["mmsi"][good], a["time"][good]
    same = (m[1:] == m[:-1]) & (t[1:] == t[:-1])
    code[good[1:][same]] = REASONS.index("duplicate")


def _jumps(a: dict, code: np.ndarray) -> None:
    """Mark the reports no vessel could reach from its last kept one below :data:`MAX_JUMP_KN` (in place).

    The rule runs report by report (a dropped report is not the next one's "last"), but only where
    it can matter: a quick distance between consecutive reports finds the legs that may be too fast
    (within 3 % of the limit, :func:`_quick_m`; by chunks of :data:`JUMP_CHUNK` reports, to bound
    the memory), the ellipsoid's distance (pyproj) decides them, and a vessel with none keeps every
    report; the others are walked from their first fast leg.
    """
    good = np.flatnonzero(code < 0)
    fast = [_fast_legs(a, good[c0: c0 + JUMP_CHUNK + 1]) + c0 for c0 in range(0, max(len(good) - 1, 0), JUMP_CHUNK)]
    fast = np.concatenate(fast) if fast else np.zeros(0, np.int64)
    if not len(fast):
        return
    m = a["mmsi"][good]
    first_fast: dict[int, int] = {}
    for k in fast:  # in order: the first fast leg of each vessel
        first_fast.setdefault(int(m[k]), int(k))
    for vessel, k in first_fast.items():
        end = int(np.searchsorted(m, vessel, side="right"))
        idx = good[k - 1: end]
        t, lat, lon = a["time"][idx] / 1000.0, a["lat"][idx], a["lon"][idx]
        last = 0
        for j in range(1, len(idx)):
            _, _, d = geo._GEOD.inv(lon[last], lat[last], lon[j], lat[j])
            if d > MAX_JUMP_KN * KNOT * (t[j] - t[last]) + JUMP_SLACK_M:
                code[idx[j]] = REASONS.index("jump")
            else:
                last = j


def _fast_legs(a: dict, idx: np.ndarray) -> np.ndarray:
    """The legs between consecutive reports ``idx`` of the same vessel that are too fast on the
    ellipsoid: the positions in ``idx`` of their later reports."""
    m, t = a["mmsi"][idx], a["time"][idx] / 1000.0
    lat, lon = a["lat"][idx], a["lon"][idx]
    limit = MAX_JUMP_KN * KNOT * (t[1:] - t[:-1]) + JUMP_SLACK_M
    maybe = np.flatnonzero((m[1:] == m[:-1]) & (_quick_m(lat[:-1], lon[:-1], lat[1:], lon[1:]) > 0.97 * limit))
    if not len(maybe):
        return maybe
    _, _, dist = geo._GEOD.inv(lon[maybe], lat[maybe], lon[maybe + 1], lat[maybe + 1])
    return maybe[np.asarray(dist) > limit[maybe]] + 1


def _quick_m(lat0, lon0, lat1, lon1) -> np.ndarray:
    """A quick distance [m]: equirectangular on a sphere of :data:`EARTH_RADIUS_M` (within 1.5 % of
    the ellipsoid's for legs under :data:`QUICK_LEG_DEG`), infinite for longer legs, which the
    ellipsoid then decides."""
    dlat, dlon = lat1 - lat0, lon1 - lon0
    east = dlon * np.cos(np.radians(lat0))
    d = np.radians(np.hypot(dlat, east)) * EARTH_RADIUS_M
    return np.where((np.abs(dlat) < QUICK_LEG_DEG) & (np.abs(dlon) < QUICK_LEG_DEG), d, np.inf)


def _field_reasons(values: np.ndarray, name: str) -> tuple[np.ndarray, dict[str, int]]:
    """``values`` with the dropped ones set to NaN, and how many were dropped by reason."""
    missing = np.isnan(values)
    na = values == ais_formats.NOT_AVAILABLE[name]
    out_of_range = ~missing & ~na & ((values < 0) | (values >= 360.0)) if name == "cog" else np.zeros_like(na)
    counts = {"missing": int(missing.sum()), "not available": int(na.sum()), "out of range": int(out_of_range.sum())}
    return np.where(na | out_of_range, np.nan, values), counts


def _recording(scan: ais_csv.Scan, a: dict, code: np.ndarray) -> Recording:
    """The :class:`Recording` of a scan's sorted reports and their codes."""
    keep = code < 0
    counts = dict.fromkeys(REASONS, 0) | {k: n for k, n in scan.counts.items() if k not in ais_csv.OUTSIDE}
    for k in ("speed", "duplicate", "jump"):
        counts[k] = int((code == REASONS.index(k)).sum())
    outside = {k: scan.counts[k] for k in ais_csv.OUTSIDE}
    if not keep.any():
        left = ", ".join(f"{n} {r}" for r, n in (counts | outside).items() if n)
        raise InputError(f"{scan.path}: no usable report among its {scan.rows} rows ({left})")
    drop_rows = np.concatenate([scan.dropped["row"], a["row"][~keep]])
    drop_mmsi = np.concatenate([scan.dropped["mmsi"], a["mmsi"][~keep]])
    drop_code = np.concatenate([scan.dropped["reason"], code[~keep]]).astype(np.int8)
    by_row = np.argsort(drop_rows, kind="stable")
    dropped_rows = pd.DataFrame({"row": drop_rows[by_row], "mmsi": drop_mmsi[by_row],
                                 "reason": pd.Categorical.from_codes(drop_code[by_row], REASONS)})
    fields = {}
    kept = {k: a.pop(k)[keep] for k in list(a)}  # each sorted column freed once filtered
    for name in ("cog", "sog"):
        kept[name], fields[name] = _field_reasons(kept[name], name)
    start_ms = int(kept["time"].min())
    kept["t"] = (kept.pop("time") - start_ms) / 1000.0
    reports = pd.DataFrame({k: kept.pop(k) for k in ("mmsi", "t", "lat", "lon", "cog", "sog", "row")}, copy=False)
    return Recording(scan.path, reports, pd.Timestamp(start_ms, unit="ms", tz="UTC"), counts, dropped_rows,
                     outside, fields, scan.archive, _times(scan))


def _times(scan) -> str:
    if scan.time.kind != "numeric":
        return {"iso": "ISO 8601", "unix": "Unix seconds", "nmea": "NMEA time stamps"}.get(scan.time.kind, "")
    return f"{scan.order.replace('first', ' first')} ({scan.settled_by})"


def geo_inverse(lon0, lat0, lon1, lat1):
    """Forward azimuth, back azimuth [deg] and distance [m] between positions on the WGS84 ellipsoid."""
    return geo._GEOD.inv(lon0, lat0, lon1, lat1)


def describe(rec: Recording) -> str:
    """One line: what was kept, how the times were read, and what was dropped by reason."""
    dropped = ", ".join(f"{n} {r}" for r, n in rec.dropped.items() if n) or "none"
    first = ""
    if rec.dropped_rows is not None and len(rec.dropped_rows):
        d = rec.dropped_rows.iloc[0]
        first = f" (first: row {int(d['row'])}, MMSI {int(d['mmsi'])}, {d['reason']})"
    fields = "; ".join(f"{name.upper()} " + ", ".join(f"{n} {r}" for r, n in c.items() if n)
                       for name, c in rec.fields.items() if any(c.values()))
    outside = ", ".join(f"{n} {r}" for r, n in rec.outside.items() if n)
    archive = ais_formats.ARCHIVES[rec.archive].name
    return (f"{rec.path.name} ({archive}, times {rec.times}): {len(rec.reports)} reports of "
            f"{len(rec.vessels)} vessels over {rec.duration_s / 60:.1f} min kept; dropped: {dropped}{first}"
            + (f"; fields dropped: {fields}" if fields else "") + (f"; {outside}" if outside else ""))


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
    r = rec.reports
    frame = frame or geo.Frame.centred_on(r["lat"], r["lon"])
    lat, lon = r["lat"].to_numpy(), r["lon"].to_numpy()
    x, y = frame.to_local(lat, lon)
    cog = r["cog"].to_numpy()
    grid = np.full(len(cog), np.nan)
    has = ~np.isnan(cog)
    grid[has] = frame.grid_heading(lat[has], lon[has], cog[has])
    mmsi, t, sog = r["mmsi"].to_numpy(), r["t"].to_numpy(), r["sog"].to_numpy()
    starts = np.r_[0, np.flatnonzero(mmsi[1:] != mmsi[:-1]) + 1, len(mmsi)]
    out = {}
    for a, b in zip(starts[:-1], starts[1:]):
        out[int(mmsi[a])] = _track(int(mmsi[a]), t[a:b], x[a:b], y[a:b], grid[a:b], sog[a:b])
    return out


def _track(mmsi: int, t, x, y, grid, sog) -> VesselTrack:
    """One vessel's reports ``(k,)`` resampled to whole seconds (see the module docstring)."""
    seconds = np.arange(np.ceil(t[0]), np.floor(t[-1]) + 1.0)
    if len(seconds) == 0:  # a single report, or two within one second: one moment
        seconds = np.array([np.round(t[0])])
    pos = np.stack([np.interp(seconds, t, x), np.interp(seconds, t, y)], axis=-1)
    has_course, has_speed = ~np.isnan(grid), ~np.isnan(sog)
    if has_course.any() and has_speed.any():
        unwrapped = np.degrees(np.unwrap(np.radians(grid[has_course])))
        course = geo.wrap_heading(np.interp(seconds, t[has_course], unwrapped))
        speed = np.interp(seconds, t[has_speed], sog[has_speed]) * KNOT
    else:
        leg_course, leg_speed = _legs(seconds, t, x, y)
        course = (geo.wrap_heading(np.interp(seconds, t[has_course], np.degrees(np.unwrap(np.radians(
            grid[has_course]))))) if has_course.any() else leg_course)
        speed = np.interp(seconds, t[has_speed], sog[has_speed]) * KNOT if has_speed.any() else leg_speed
    return VesselTrack(mmsi, seconds.astype(int), pos, course, speed)


def _legs(seconds, t, x, y) -> tuple[np.ndarray, np.ndarray]:
    """Course [deg, grid] and speed [m/s] at ``seconds`` of the leg between reports each lies on."""
    if len(t) < 2:
        return np.zeros(len(seconds)), np.zeros(len(seconds))
    leg = np.clip(np.searchsorted(t, seconds, side="right") - 1, 0, len(t) - 2)
    dx, dy, dt = np.diff(x)[leg], np.diff(y)[leg], np.diff(t)[leg]
    return geo.bearing(dx, dy), np.hypot(dx, dy) / dt


def resolve(name: str, source: str = "<dict>") -> Path:
    """The AIS file a scenario names: as given if absolute, else beside the scenario file if there,
    else under the real-data folder (:data:`shipstudy.config.REAL_DATA`, the repository's ``data/``)."""
    path = Path(name)
    if path.is_absolute():
        return path
    if source != "<dict>" and (Path(source).parent / path).exists():
        return Path(source).parent / path
    return config.REAL_DATA / path


@filecache.cached_on_files(lambda path, frame: [path], maxsize=8)
def load_tracks(path: Path, frame: geo.Frame) -> dict[int, VesselTrack]:
    """:func:`tracks` of :func:`read` ``(path)`` in ``frame``, read once per process while the file stays
    as it is (:func:`shipstudy.filecache.cached_on_files`)."""
    return tracks(read(path), frame)
