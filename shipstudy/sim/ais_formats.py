"""The AIS archives' file layouts: column names, how time is written, "not available" values, non-vessels.

What :mod:`shipstudy.sim.ais` needs to know about a file before it reads a row, one home for each
fact:

**Archives** (:data:`ARCHIVES`), told apart by their column sets (:func:`archive`):

==================  ==============================================  =================================
archive             columns it is known by                          time
==================  ==============================================  =================================
``dma``             ``# Timestamp``, ``Type of mobile`` (Danish      ``01/06/2018 00:00:00``, day first
                    Maritime Authority, ``aisdk-YYYY-MM-DD.csv``)    (the DMA's documented layout)
``marinecadastre``  ``BaseDateTime``, ``VesselType``, ``Status``     ISO 8601 ``2023-01-01T00:00:01``
                    (MarineCadastre.gov / NOAA, ``AIS_YYYY_MM_DD``)
``kystverket``      ``date_time_utc`` (the Norwegian Coastal         ISO 8601
                    Administration's position exports; ``;`` or
                    ``,`` between fields)
``generic``         any file with the fields of :data:`FIELDS`       read from the values
==================  ==============================================  =================================

**Time** (:func:`time_format`) is read from the values of the file's first block: ISO 8601 (with or
without a zone; without one it is UTC), Unix seconds, or a date with the day and the month as
two numbers (``01/06/2018``, ``01.06.2018``, ``01-06-2018``). The order of those two is never
guessed: the archive's documented order, an option (``dayfirst`` / ``monthfirst``), or the
values (a first number above 12 is a day, a second one above 12 a day too) settle it, and
:mod:`shipstudy.sim.ais` stops with an error naming ``--dayfirst`` / ``--monthfirst`` when
none does and the two readings differ.

**Not available** (ITU-R M.1371-5, the AIS standard, message 1-3 and 18 fields): latitude 91,
longitude 181, SOG 102.3 kn, COG 360 (:data:`NOT_AVAILABLE`); true heading 511 too, but heading
is not read (the study replays course over ground).

**Non-vessels** by MMSI structure (ITU-R M.585-9, :func:`station_kind`): ``00MIDxxxx`` coast
(base) stations, ``111MIDxxx`` search-and-rescue aircraft, ``99MIDxxxx`` aids to navigation,
``970``/``972``/``974`` AIS-SART, man-overboard and EPIRB-AIS devices, and every other number
that is no ship station (groups of ships ``0MIDxxxxx``, hand-held radios ``8MIDxxxxx``, numbers
of another length, the ``123456789`` of an unset transponder); ``Type of mobile`` (DMA) adds
what it says (:data:`MOBILE_KINDS`). A vessel is ``MIDxxxxxx`` (first digit 2-7) or
``98MIDxxxx``, a craft of a parent ship.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np

FIELDS = {
    "time": ("# timestamp", "timestamp", "basedatetime", "base_date_time", "date_time_utc", "time", "datetime",
             "time_utc"),
    "mmsi": ("mmsi",),
    "lat": ("latitude", "latitude_degrees", "lat"),
    "lon": ("longitude", "longitude_degrees", "lon", "long"),
    "cog": ("cog", "cog_degrees"),
    "sog": ("sog", "sog_knots"),
}
"""The report's fields and the column names each is read from (compared without case), the first
found used."""
OPTIONAL = {"mobile": ("type of mobile",)}
"""Fields read when the file has them: ``mobile``, the DMA's kind of station."""


@dataclass(frozen=True)
class Archive:
    """One archive's layout."""

    name: str
    """What it is, for messages."""
    signature: tuple[str, ...]
    """Columns (lower case) that tell a file of this archive."""
    order: str | None = None
    """The documented day/month order of its times (``"dayfirst"``, ``"monthfirst"``), or None."""


ARCHIVES = {
    "dma": Archive("Danish Maritime Authority", ("# timestamp", "type of mobile"), "dayfirst"),
    "marinecadastre": Archive("MarineCadastre / NOAA", ("basedatetime", "vesseltype", "status")),
    "kystverket": Archive("Norwegian Coastal Administration (Kystverket)", ("date_time_utc",)),
    "generic": Archive("a generic AIS table", ()),
    "nmea": Archive("raw NMEA sentences", ("!aivdm",)),
}
"""The archives known by their column sets, in the order they are tried (``generic`` last)."""

NOT_AVAILABLE = {"lat": 91.0, "lon": 181.0, "sog": 102.3, "cog": 360.0}
"""ITU-R M.1371's "not available" value of each field read [deg, kn]."""
ORDERS = ("dayfirst", "monthfirst")
"""The two readings of a date written as two numbers and a year."""


def archive(columns) -> str:
    """The archive a file's columns tell (a key of :data:`ARCHIVES`, but ``nmea``, which has none)."""
    names = {str(c).strip().lower() for c in columns}
    return next(k for k, a in ARCHIVES.items() if k != "nmea" and set(a.signature) <= names)


def find_columns(columns, table: dict[str, tuple[str, ...]]) -> dict[str, str]:
    """``{field: the file's column}`` for the fields of ``table`` the file has (first spelling found)."""
    by_lower = {}
    for c in columns:
        by_lower.setdefault(str(c).strip().lower(), c)
    out = {}
    for key, spellings in table.items():
        found = next((by_lower[s] for s in spellings if s in by_lower), None)
        if found is not None:
            out[key] = found
    return out


# --- time ----------------------------------------------------------------------------------------

ISO = re.compile(r"^\d{4}-\d{2}-\d{2}([T ]\d{2}:\d{2}(:\d{2}(\.\d+)?)?)?(?P<zone>Z|[+-]\d{2}:?\d{2})?$")
NUMERIC_DATE = re.compile(r"^(?P<a>\d{1,2})(?P<sep>[/.-])(?P<b>\d{1,2})(?P=sep)\d{4} \d{2}:\d{2}(?P<sec>:\d{2})?$")
UNIX = re.compile(r"^\d{9,10}(\.\d+)?$")


@dataclass(frozen=True)
class TimeFormat:
    """How a file writes time: ``kind`` ``iso``, ``unix`` or ``numeric`` (day and month as numbers)."""

    kind: str
    zone: bool = False
    """ISO times carry a zone (``Z``, ``+01:00``)."""
    separator: str = "/"
    """Between the numbers of a numeric date."""
    seconds: bool = True
    """A numeric date's time has seconds."""

    def strptime(self, order: str) -> str:
        """The ``strptime`` format of a numeric date read in ``order``."""
        s = self.separator
        date = f"%d{s}%m{s}%Y" if order == "dayfirst" else f"%m{s}%d{s}%Y"
        return date + (" %H:%M:%S" if self.seconds else " %H:%M")


def time_format(values) -> TimeFormat | None:
    """The format of the non-empty time values ``values`` (the first block's), or None when they
    follow none of the known ones or mix them."""
    values = [v.strip() for v in values if v is not None and v.strip()]
    if not values:
        return None
    if all(ISO.match(v) for v in values):
        zones = {bool(ISO.match(v).group("zone")) for v in values}
        return TimeFormat("iso", zone=zones.pop()) if len(zones) == 1 else None
    if all(UNIX.match(v) for v in values):
        return TimeFormat("unix")
    matches = [NUMERIC_DATE.match(v) for v in values]
    if all(matches):
        seps = {m.group("sep") for m in matches}
        secs = {bool(m.group("sec")) for m in matches}
        if len(seps) == 1 and len(secs) == 1:
            return TimeFormat("numeric", separator=seps.pop(), seconds=secs.pop())
    return None


def order_evidence(first: np.ndarray, second: np.ndarray) -> set[str]:
    """The orders the numbers of numeric dates rule out: ``first``, ``second`` ``(n,)`` (int) the
    first and second number of each date. A first number above 12 is no month (rules out
    ``monthfirst``), a second above 12 rules out ``dayfirst``."""
    out = set()
    if first.size and first.max() > 12:
        out.add("monthfirst")
    if second.size and second.max() > 12:
        out.add("dayfirst")
    return out


# --- stations ------------------------------------------------------------------------------------

STATION_KINDS = ("base station", "aid to navigation", "SAR aircraft", "distress device", "no ship station")
"""Why a report is no vessel's (see the module docstring), the reasons :mod:`shipstudy.sim.ais` counts."""
MOBILE_KINDS = {"base station": 0, "aton": 1, "sar airborne": 2, "search and rescue transponder": 3,
                "man overboard device": 3, "epirb": 3}
"""DMA ``Type of mobile`` values (lower case) that are no vessel, with the index of their kind in
:data:`STATION_KINDS`."""
_RANGES = ((1_000_000, 10_000_000, 0),      # 00MIDxxxx: a nine-digit number with two leading zeros
           (990_000_000, 1_000_000_000, 1),  # 99MIDxxxx
           (111_000_000, 112_000_000, 2),    # 111MIDxxx
           (970_000_000, 971_000_000, 3), (972_000_000, 973_000_000, 3), (974_000_000, 975_000_000, 3))
_VESSELS = ((200_000_000, 800_000_000), (980_000_000, 990_000_000))
"""MIDxxxxxx (first digit 2-7) and 98MIDxxxx, craft associated with a parent ship."""


def station_kind(mmsi) -> np.ndarray:
    """The kind of station each MMSI ``(n,)`` (int) is by its structure: an index into
    :data:`STATION_KINDS`, or -1 for a vessel."""
    m = np.asarray(mmsi, np.int64)
    kind = np.full(m.shape, -1, np.int8)
    rest = np.flatnonzero((m < _VESSELS[0][0]) | (m >= _VESSELS[0][1]))  # most reports are ships': test the rest
    if not len(rest):
        return kind
    r = m[rest]
    k = np.full(r.shape, 4, np.int8)
    k[(r >= _VESSELS[1][0]) & (r < _VESSELS[1][1])] = -1
    for lo, hi, code in _RANGES:
        k[(r >= lo) & (r < hi)] = code
    kind[rest] = k
    return kind
