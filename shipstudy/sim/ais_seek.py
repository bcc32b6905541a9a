"""Reading a time-ordered AIS file from its window: where the window starts, found in the file's bytes.

The archives' daily files are in time order. With :attr:`shipstudy.sim.ais_csv.Window.ordered`,
:func:`seek` bisects the file's bytes for a line a little before the window's start
(:data:`SEEK_MARGIN_MS`), so that the reader skips the hours before it instead of parsing them;
:func:`lines` counts the rows skipped (before the window, and after it once the reader stops), which
are reported as outside the window. A line on the way that does not read (no time where the time
column should be) makes :func:`seek` give up: the file is then read from its start.
"""

from __future__ import annotations

import csv
from pathlib import Path

import pandas as pd

from shipstudy.sim import ais_formats

SEEK_BYTES = 1 << 16
"""The bisection stops within this many bytes [B]."""
SEEK_MARGIN_MS = 60_000
"""It looks for a line this long before the window's start [ms] (times of reception jitter)."""


def seek(path: Path, delimiter: str, column: int, fmt: ais_formats.TimeFormat, order: str | None, start_ms: int):
    """In a time-ordered file, ``(byte offset, data rows before it)`` of a line a little before the
    first report at ``start_ms`` (bisection on the file's bytes; ``(0, 0)`` when a line on the way
    does not read)."""
    def time_at(pos: int, f) -> tuple[int, int | None]:
        f.seek(pos)
        if pos:
            f.readline()  # to the next line's start
        here = f.tell()
        line = f.readline().decode("utf-8", errors="replace").rstrip("\r\n")
        if not line:
            return here, None
        value = next(csv.reader([line], delimiter=delimiter))[column].strip()
        if fmt.kind == "unix":
            return here, int(float(value) * 1000)
        text = value if fmt.kind == "iso" else pd.to_datetime(value, format=fmt.strptime(order)).isoformat()
        return here, int(pd.Timestamp(text).value // 1_000_000)  # UTC (a time without a zone is UTC)

    with open(path, "rb") as f:
        f.readline()
        lo, hi = f.tell(), path.stat().st_size
        try:
            while hi - lo > SEEK_BYTES:
                mid = (lo + hi) // 2
                here, ms = time_at(mid, f)
                if ms is not None and ms < start_ms - SEEK_MARGIN_MS:
                    lo = here
                else:
                    hi = mid
        except (ValueError, IndexError):
            return 0, 0
    if lo == len(first_line(path)):
        return 0, 0
    return lo, lines(path, lo) - 1


def first_line(path: Path) -> bytes:
    """The header line, as bytes."""
    with open(path, "rb") as f:
        return f.readline()


def lines(path: Path, end: int | None = None) -> int:
    """Lines in the file, or in its first ``end`` bytes (newlines, and a last line without one)."""
    n, last, left = 0, b"\n", end
    with open(path, "rb") as f:
        while chunk := f.read(1 << 24 if left is None else min(1 << 24, left)):
            n, last = n + chunk.count(b"\n"), chunk[-1:]
            left = None if left is None else left - len(chunk)
    return n + (last != b"\n" and end is None)
