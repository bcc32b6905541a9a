"""AIS tables read fast: only the needed columns, typed, streamed block by block, filtered while read.

A day of a busy area is 10-20 million reports in 2-3 GB of CSV. :func:`scan` reads one with
pyarrow's streaming CSV reader (``pyarrow.csv.open_csv``): only the columns of the fields
(:data:`shipstudy.sim.ais_formats.FIELDS`), each converted in Arrow's C++ code to its type as it is
read (times by the ISO parser or a ``strptime`` format), block by block (:data:`BLOCK_BYTES`);
each block is classified and filtered at once (a bounding box, a time window), so what stays in
memory is the kept reports' six numbers, never the file's text. pyarrow rather than polars:
pandas, which the study already uses, reads through it (``engine="pyarrow"``) and hands its
tables over without a copy, and its stream of typed blocks is all this needs; polars would bring a
second dataframe library for the same reading.

A time-ordered file (:attr:`Window.ordered`) is read from a little before the window's start,
found by :mod:`shipstudy.sim.ais_seek`, up to the first block past its end.

Reports left out while reading are counted by reason (:data:`READ_REASONS`, in the order they are
tested; the first that applies is the report's), and those outside the box or the window
apart (:data:`OUTSIDE`). A value that is not a number (or not a time) in a needed column is an
:class:`~shipstudy.errors.InputError` naming the file, the row (the file's line, the header
being line 1) and the column; empty fields are missing values, never errors.
"""

from __future__ import annotations

import csv
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.csv as pv

from shipstudy.errors import InputError
from shipstudy.sim import ais_formats, ais_seek

BLOCK_BYTES = 1 << 20
"""Bytes of the file read per block [B]."""
SNIFF_ROWS = 20_000
"""Rows of the first block whose times tell the time format."""
READ_REASONS = ("malformed row", "MMSI missing") + ais_formats.STATION_KINDS + (
    "time missing", "position missing", "position not available", "position out of range")
"""Why a report is left out while reading (see :mod:`shipstudy.sim.ais`)."""
OUTSIDE = ("outside the area", "outside the time window")
"""Reports left out by the bounding box and the time window, counted apart."""


@dataclass(frozen=True)
class Window:
    """What to read: a bounding box and a time window (each optional)."""

    bbox: tuple[float, float, float, float] | None = None
    """West, south, east, north [deg]."""
    start: pd.Timestamp | None = None
    """The window's start (UTC); None with ``hours``: the file's first report."""
    hours: float | None = None
    """The window's length [h]."""
    ordered: bool = False
    """The file is in time order (the archives' daily files are): reading starts a little before the
    window (found by bisection on the file's bytes) and stops at the first block past it; the rows
    before and after are counted (as outside the window), not read. The order is the caller's
    word; a block read out of order is an error."""


@dataclass
class Scan:
    """What :func:`scan` read."""

    path: Path
    archive: str
    """The archive the columns tell (:data:`shipstudy.sim.ais_formats.ARCHIVES`)."""
    columns: dict[str, str]
    """The file's column for each field."""
    time: ais_formats.TimeFormat
    order: str | None
    """How numeric dates were read (``dayfirst``, ``monthfirst``), None for other times."""
    settled_by: str
    """What settled ``order`` (``archive``, ``option``, ``values``, ``the same either way``) or ``""``."""
    arrays: dict[str, np.ndarray]
    """The kept reports: ``mmsi`` (int64), ``time`` (int64 ms since 1970 UTC), ``lat``, ``lon``,
    ``cog``, ``sog`` (float64, NaN where empty), ``row`` (int64, the file's line)."""
    counts: dict[str, int] = field(default_factory=dict)
    """Reports left out while reading, by reason (:data:`READ_REASONS`, :data:`OUTSIDE`)."""
    dropped: dict[str, np.ndarray] = field(default_factory=dict)
    """The reports left out (but those outside): ``row``, ``mmsi`` (-1: none), ``reason`` (index
    into :data:`READ_REASONS`)."""
    rows: int = 0
    """Data rows in the file."""


def _header(path: Path) -> tuple[str, list[str]]:
    """The delimiter (``,``, ``;``, tab or ``|``, whichever splits the first line most) and the columns."""
    with open(path, "rb") as f:
        first = f.readline(1 << 16).decode("utf-8", errors="replace").lstrip("\ufeff").rstrip("\r\n")
    if not first.strip():
        raise InputError(f"{path}: the AIS file is empty")
    delimiter = max(",;\t|", key=first.count)
    return delimiter, [c.strip() for c in next(csv.reader([first], delimiter=delimiter))]


def _columns(path: Path, names: list[str]) -> dict[str, str]:
    cols = ais_formats.find_columns(names, ais_formats.FIELDS)
    for key in ais_formats.FIELDS:
        if key not in cols:
            raise InputError(f"{path}: no {key} column (looked for {', '.join(ais_formats.FIELDS[key])}, in any "
                             f"case; the file has {', '.join(map(str, names))})")
    return cols | ais_formats.find_columns(names, ais_formats.OPTIONAL)


def _sniff_times(path: Path, delimiter: str, column: str) -> ais_formats.TimeFormat:
    """The time format of the first block's values (see :func:`shipstudy.sim.ais_formats.time_format`)."""
    reader = pv.open_csv(path, read_options=pv.ReadOptions(block_size=1 << 20),
                         parse_options=pv.ParseOptions(delimiter=delimiter, invalid_row_handler=lambda r: "skip"),
                         convert_options=pv.ConvertOptions(include_columns=[column], strings_can_be_null=True,
                                                           column_types={column: pa.string()}))
    try:
        batch = reader.read_next_batch()
    except StopIteration:
        raise InputError(f"{path}: the AIS file holds a header but no reports") from None
    values = batch.column(0).to_pylist()[:SNIFF_ROWS]
    fmt = ais_formats.time_format(values)
    if fmt is None:
        known = [ais_formats.time_format([v]) for v in values]
        i = next((k for k, (v, f) in enumerate(zip(values, known)) if v and v.strip() and f is None), None)
        where = f"row {i + 2}, column {column!r}: {values[i]!r} is not a time" if i is not None else (
            f"column {column!r}: its times mix formats")
        raise InputError(f"{path}: {where} (times are read as ISO 8601, Unix seconds or day and month as numbers)")
    return fmt


def _order(path: Path, archive: str, fmt: ais_formats.TimeFormat, option: str | None) -> tuple[str | None, str]:
    """The day/month order of numeric dates before reading (None: to be settled by the values)."""
    if fmt.kind != "numeric":
        return None, ""
    if option is not None:
        if option not in ais_formats.ORDERS:
            raise InputError(f"{path}: the day/month order must be one of {ais_formats.ORDERS}, got {option!r}")
        return option, "option"
    if ais_formats.ARCHIVES[archive].order:
        return ais_formats.ARCHIVES[archive].order, "archive"
    return None, ""


def _types(cols: dict[str, str], fmt: ais_formats.TimeFormat, order: str | None) -> tuple[dict, list[str]]:
    """Arrow types of the needed columns, and the timestamp parsers."""
    types = {cols[k]: pa.float64() for k in ("lat", "lon", "cog", "sog")}
    types[cols["mmsi"]] = pa.int64()
    if "mobile" in cols:
        types[cols["mobile"]] = pa.dictionary(pa.int32(), pa.string())  # a few kinds: encoded as read
    parsers = []
    if fmt.kind == "iso":
        types[cols["time"]] = pa.timestamp("ms", tz="UTC" if fmt.zone else None)
    elif fmt.kind == "unix":
        types[cols["time"]] = pa.float64()
    elif order is not None:
        types[cols["time"]], parsers = pa.timestamp("s"), [fmt.strptime(order)]
    else:
        types[cols["time"]] = pa.string()
    return types, parsers


def _milliseconds(arr: pa.Array, fmt: ais_formats.TimeFormat) -> tuple[np.ndarray, np.ndarray]:
    """``(ms since 1970 (n,) int64, missing (n,) bool)`` of a typed time column."""
    missing = arr.is_null().to_numpy(zero_copy_only=False)
    if fmt.kind == "unix":
        ms = np.round(arr.fill_null(0.0).to_numpy() * 1000.0).astype(np.int64)
    else:
        unit = arr.type.unit
        ms = pc.cast(arr.fill_null(0), pa.timestamp(unit, tz=arr.type.tz)).cast(pa.int64()).to_numpy()
        ms = ms * 1000 if unit == "s" else ms
    return ms, missing


def _both_readings(arr: pa.Array, fmt: ais_formats.TimeFormat, offset: int, path: Path, column: str):
    """A numeric date column of unknown order read both ways: ``(ms dayfirst, ms monthfirst,
    missing, orders ruled out)``; a value neither way reads is an error."""
    missing = arr.is_null().to_numpy(zero_copy_only=False)
    out = []
    for order in ais_formats.ORDERS:
        t = pc.strptime(arr, format=fmt.strptime(order), unit="s", error_is_null=True)
        out.append((t.is_null().to_numpy(zero_copy_only=False), t.cast(pa.int64()).fill_null(0).to_numpy() * 1000))
    neither = out[0][0] & out[1][0] & ~missing
    if neither.any():
        i = int(np.flatnonzero(neither)[0])
        raise InputError(f"{path}: row {offset + i + 2}, column {column!r}: {arr[i].as_py()!r} is not a time")
    ruled = {order for order, (null, _) in zip(ais_formats.ORDERS, out) if (null & ~missing).any()}
    return out[0][1], out[1][1], missing, ruled


# --- one block -------------------------------------------------------------------------------------

def _reasons(mmsi, mmsi_missing, mobile, time_missing, lat, lon) -> np.ndarray:
    """Each report's reason to be left out while reading (index into :data:`READ_REASONS`, -1: none)."""
    code = np.full(len(lat), -1, np.int8)

    def mark(mask, reason: str) -> None:
        code[(code < 0) & mask] = READ_REASONS.index(reason)

    mark(mmsi_missing, "MMSI missing")
    kind = ais_formats.station_kind(mmsi)
    if mobile is not None:
        kind = np.where((kind < 0) & (mobile >= 0), mobile, kind)
    for k, name in enumerate(ais_formats.STATION_KINDS):
        mark(kind == k, name)
    mark(time_missing, "time missing")
    mark(np.isnan(lat) | np.isnan(lon), "position missing")
    missing = ais_formats.NOT_AVAILABLE
    mark((lat == missing["lat"]) | (lon == missing["lon"]), "position not available")
    mark((np.abs(lat) > 90.0) | (np.abs(lon) > 180.0), "position out of range")
    return code


def _mobile_kinds(arr: pa.Array) -> np.ndarray:
    """The station kind (index into :data:`~shipstudy.sim.ais_formats.STATION_KINDS`, -1: a vessel or
    not said) of each ``Type of mobile`` value."""
    enc = arr if pa.types.is_dictionary(arr.type) else pc.dictionary_encode(arr)
    kinds = ais_formats.MOBILE_KINDS
    lookup = np.array([kinds.get(str(v).strip().lower(), -1) for v in enc.dictionary.to_pylist()] + [-1], np.int8)
    return lookup[enc.indices.fill_null(len(lookup) - 1).to_numpy()]


def _numbers(batch: pa.RecordBatch, name: str) -> np.ndarray:
    return batch.column(name).to_numpy(zero_copy_only=False).astype(np.float64, copy=False)


class _Reader:
    """The state of one :func:`scan`: the window, the counts, the kept blocks."""

    def __init__(self, path: Path, cols: dict, fmt: ais_formats.TimeFormat, order: str | None, window: Window):
        self.path, self.cols, self.fmt, self.order, self.window = path, cols, fmt, order, window
        self.counts = dict.fromkeys(READ_REASONS + OUTSIDE, 0)
        self.kept: list[dict] = []
        self.dropped: list[tuple] = []
        self.ruled: set[str] = set()
        self.rows = 0
        self.start_ms = None if window.start is None else int(window.start.value // 1_000_000)
        self.last_ms = None
        self.past = False
        """A block wholly after the window was read (in a time-ordered file: stop)."""

    def block(self, batch: pa.RecordBatch) -> None:
        c, n, offset = self.cols, batch.num_rows, self.rows
        self.rows += n
        mmsi_arr = batch.column(c["mmsi"])
        mmsi = mmsi_arr.fill_null(-1).to_numpy()
        mobile = _mobile_kinds(batch.column(c["mobile"])) if "mobile" in c else None
        if self.fmt.kind == "numeric" and self.order is None:
            day, month, time_missing, ruled = _both_readings(batch.column(c["time"]), self.fmt, offset, self.path,
                                                             c["time"])
            self.ruled |= ruled
            times = {"time": day, "time_monthfirst": month}
        else:
            ms, time_missing = _milliseconds(batch.column(c["time"]), self.fmt)
            times = {"time": ms}
        lat, lon = _numbers(batch, c["lat"]), _numbers(batch, c["lon"])
        code = _reasons(mmsi, mmsi_arr.is_null().to_numpy(zero_copy_only=False), mobile, time_missing, lat, lon)
        rows = np.arange(offset + 2, offset + 2 + n)
        bad = code >= 0
        if bad.any():
            self.dropped.append((rows[bad], mmsi[bad], code[bad]))
            for k, m in zip(*np.unique(code[bad], return_counts=True)):
                self.counts[READ_REASONS[k]] += int(m)
        keep = ~bad & self._inside(lat, lon, ~bad, times)
        self.kept.append({"mmsi": mmsi[keep], **{k: v[keep] for k, v in times.items()}, "lat": lat[keep],
                          "lon": lon[keep], "cog": _numbers(batch, c["cog"])[keep],
                          "sog": _numbers(batch, c["sog"])[keep], "row": rows[keep]})

    def _inside(self, lat, lon, good, times) -> np.ndarray:
        """Which reports lie in the box and the window (counting the others)."""
        inside = np.ones(len(lat), bool)
        w = self.window
        if w.bbox is not None:
            west, south, east, north = w.bbox
            inside = (lon >= west) & (lon <= east) & (lat >= south) & (lat <= north)
            self.counts[OUTSIDE[0]] += int((good & ~inside).sum())
        if (w.hours is not None or w.start is not None) and "time_monthfirst" not in times:
            t = times["time"]
            if w.ordered:
                self._check_order(t[good])
            if self.start_ms is None and (good & inside).any():
                self.start_ms = int(t[good & inside][0])
            if self.start_ms is not None:
                end = self._end()
                within = (t >= self.start_ms) & (t < end)
                self.counts[OUTSIDE[1]] += int((good & inside & ~within).sum())
                inside &= within
                self.past = bool(good.any()) and int(t[good].min()) >= end
        return inside

    def _end(self) -> float:
        """The window's end [ms] (infinite without ``hours``)."""
        return np.inf if self.window.hours is None else self.start_ms + self.window.hours * 3_600_000

    def _check_order(self, t: np.ndarray) -> None:
        """A file said to be in time order must be (see :attr:`Window.ordered`)."""
        if not len(t):
            return
        back = np.flatnonzero(np.diff(np.r_[t[:1] if self.last_ms is None else self.last_ms, t]) < 0)
        if len(back):
            raise InputError(f"{self.path}: a report at row {self.rows - len(t) + int(back[0]) + 2} or near it is "
                             "earlier than the one before: the file is not in time order (leave out --ordered)")
        self.last_ms = int(t[-1])

    def finish(self, archive: str, settled_by: str) -> Scan:
        """The :class:`Scan` of the blocks read (numeric dates of unknown order settled here)."""
        arrays = {k: np.concatenate([b.pop(k) for b in self.kept]) for k in list(self.kept[0])}  # block by block freed
        order = self.order
        if self.fmt.kind == "numeric" and order is None:
            order, settled_by = self._settle(arrays)
            arrays["time"] = arrays.pop("time") if order == "dayfirst" else arrays.pop("time_monthfirst")
            arrays.pop("time_monthfirst", None)
            if self.window.hours is not None or self.window.start is not None:
                self._late_window(arrays)
        rows, mmsi, code = (np.concatenate(x) if self.dropped else np.zeros(0, np.int64)
                            for x in zip(*self.dropped)) if self.dropped else (np.zeros(0, np.int64),) * 3
        return Scan(self.path, archive, self.cols, self.fmt, order, settled_by, arrays, self.counts,
                    {"row": rows, "mmsi": mmsi, "reason": code}, self.rows)

    def _settle(self, arrays: dict) -> tuple[str, str]:
        """The day/month order the values settle, or the error that names the options."""
        left = [o for o in ais_formats.ORDERS if o not in self.ruled]
        if len(left) == 1:
            return left[0], "values"
        if not left:
            raise InputError(f"{self.path}: column {self.cols['time']!r}: some dates read only day first and others "
                             "only month first")
        if np.array_equal(arrays["time"], arrays["time_monthfirst"]):
            return "dayfirst", "the same either way"
        raise InputError(f"{self.path}: column {self.cols['time']!r}: the dates (such as "
                         f"{_example(arrays, self.fmt)!r}) read both day first and month first, and the file does not "
                         "settle which; give --dayfirst or --monthfirst (ais.read(..., order=...))")

    def _late_window(self, arrays: dict) -> None:
        t = arrays["time"]
        self.start_ms = self.start_ms if self.start_ms is not None else int(t[0]) if len(t) else 0
        within = (t >= self.start_ms) & (t < self._end())
        self.counts[OUTSIDE[1]] += int((~within).sum())
        for k in arrays:
            arrays[k] = arrays[k][within]


def _example(arrays: dict, fmt: ais_formats.TimeFormat) -> str:
    differ = np.flatnonzero(arrays["time"] != arrays["time_monthfirst"])
    ms = int(arrays["time"][differ[0]]) if len(differ) else int(arrays["time"][0])
    return pd.Timestamp(ms, unit="ms").strftime(fmt.strptime("dayfirst"))


CONVERSION = re.compile(r"In CSV column #(\d+): CSV conversion error to ([^:]+): invalid value '(.*)'")


def _conversion_error(path: Path, names: list[str], delimiter: str, err: pa.ArrowInvalid, fmt) -> InputError:
    """The one-line error for a value Arrow could not convert: the file, the row and the column."""
    m = CONVERSION.search(str(err))
    if not m:
        return InputError(f"{path}: not a CSV table ({str(err).splitlines()[0]})")
    column, target, value = names[int(m.group(1))], m.group(2), m.group(3)
    values = pv.read_csv(path, parse_options=pv.ParseOptions(delimiter=delimiter, invalid_row_handler=lambda r: "skip"),
                         convert_options=pv.ConvertOptions(include_columns=[column], column_types={column: pa.string()},
                                                           strings_can_be_null=True)).column(0)
    hit = pc.index(values, value).as_py()
    where = f"row {hit + 2}, " if hit is not None and hit >= 0 else ""
    what = "a time" if target.startswith("timestamp") else "an MMSI" if target.startswith("int") else "a number"
    hint = ""
    if target.startswith("timestamp") and fmt.kind == "numeric":
        hint = " read day first (--monthfirst reads month first)" if "%d" in fmt.strptime("dayfirst") else ""
    return InputError(f"{path}: {where}column {column!r}: {value!r} is not {what}{hint}")


def scan(path, order: str | None = None, window: Window = Window()) -> Scan:
    """Read the needed columns of an AIS CSV file, block by block (see the module docstring).

    Args:
        path: the file.
        order: ``dayfirst`` or ``monthfirst``: how numeric dates are read (None: by the archive or
            the values).
        window: the bounding box and time window applied while reading.

    Raises:
        InputError: the file is missing or empty, lacks a field, holds text in a needed column, or
            writes dates whose day/month order nothing settles.
    """
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: no such AIS file")
    delimiter, names = _header(path)
    cols = _columns(path, names)
    archive = ais_formats.archive(names)
    fmt = _sniff_times(path, delimiter, cols["time"])
    order_used, settled_by = _order(path, archive, fmt, order)
    types, parsers = _types(cols, fmt, order_used)
    reader = _Reader(path, cols, fmt, order_used, window)

    def malformed(row) -> str:
        reader.counts["malformed row"] += 1
        return "skip"

    offset, skipped = 0, 0
    if window.ordered and window.start is not None and (fmt.kind != "numeric" or order_used):
        offset, skipped = ais_seek.seek(path, delimiter, names.index(cols["time"]), fmt, order_used,
                                        int(window.start.value // 1_000_000))
    reader.rows = reader.counts[OUTSIDE[1]] = skipped  # the rows before the window: counted, not read
    opts = dict(read_options=pv.ReadOptions(block_size=BLOCK_BYTES, column_names=names if offset else None),
                parse_options=pv.ParseOptions(delimiter=delimiter, invalid_row_handler=malformed),
                convert_options=pv.ConvertOptions(include_columns=list(types), column_types=types,
                                                  timestamp_parsers=parsers or None, strings_can_be_null=True))
    try:
        with open(path, "rb") as raw:
            raw.seek(offset)
            for batch in pv.open_csv(raw, memory_pool=pa.system_memory_pool(), **opts):
                reader.block(batch)
                if window.ordered and reader.past:
                    reader.counts[OUTSIDE[1]] += ais_seek.lines(path) - 1 - reader.rows - reader.counts["malformed row"]
                    break
    except pa.ArrowInvalid as err:
        raise _conversion_error(path, names, delimiter, err, fmt) from None
    if not reader.kept or reader.rows == 0:
        raise InputError(f"{path}: the AIS file holds a header but no reports")
    return reader.finish(archive, settled_by)
