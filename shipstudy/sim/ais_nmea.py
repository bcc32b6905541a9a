"""Raw AIS: NMEA 0183 sentences (``!AIVDM``) decoded by pyais into the reports :mod:`shipstudy.sim.ais` reads.

A receiver's log is one sentence a line, its time given one of three ways, each recognised per line:

==================================  ========================================================
``\\c:1671620143*hh\\!AIVDM,...``     an NMEA 4.10 tag block, ``c:`` the Unix time [s] (or [ms]
                                    with 13 digits)
``2022-12-21 10:55:43,!AIVDM,...``  an ISO 8601 time before the sentence (UTC)
``!AIVDM,...*hh,1671620143``        a Unix time after the checksum
==================================  ========================================================

``pyais`` (a maintained decoder of the AIS messages, ITU-R M.1371) decodes each sentence, and
joins the fragments of a message sent in several; the position reports (message types 1-3, 18, 19
and 27) become reports of the same fields as a CSV file's, checked by the same rules
(:func:`shipstudy.sim.ais_csv.scan`'s reasons, the window applied as they are read). Lines that
are no AIS sentence (``malformed row``) and messages that are no position report (``not a
position report``: static data, base station reports and the rest) are counted, not read. A
line's ``row`` is its line number (the first line is row 1).
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pandas as pd

from shipstudy.errors import InputError
from shipstudy.sim import ais_csv, ais_formats

POSITION_TYPES = (1, 2, 3, 18, 19, 27)
"""AIS message types that report a position."""
_TAG_TIME = re.compile(r"(?:^|,)c:(\d{9,13})")
_ISO_TIME = re.compile(r"^(\d{4}-\d{2}-\d{2}[T ]\d{2}:\d{2}:\d{2}(?:\.\d+)?)Z?\s*[,;\s]\s*(?=[!$])")
_TRAILING_TIME = re.compile(r"\*[0-9A-Fa-f]{2},(\d{9,13}(?:\.\d+)?)\s*$")


def split(line: str) -> tuple[int | None, str | None]:
    """``(time [ms since 1970] or None, the bare sentence or None)`` of one line."""
    line = line.strip()
    ms = None
    if line.startswith("\\"):
        tag, _, line = line[1:].partition("\\")
        m = _TAG_TIME.search(tag.split("*")[0])
        if m:
            ms = int(m.group(1)) * (1 if len(m.group(1)) == 13 else 1000)
    elif m := _ISO_TIME.match(line):
        ms = int(pd.Timestamp(m.group(1), tz="UTC").value // 1_000_000)
        line = line[m.end():]
    if m := _TRAILING_TIME.search(line):
        ms = round(float(m.group(1)) * (1 if len(m.group(1).split(".")[0]) == 13 else 1000)) if ms is None else ms
        line = line[: m.start() + 3]
    start = line.find("!")
    return ms, (line[start:] if start >= 0 else None)


def _decode(lines):
    """``(row, time ms or None, decoded message or None)`` of each message (a message sent in
    fragments at its last fragment's row), and the rows that are no AIS sentence."""
    from pyais import decode

    pending: dict[tuple, list[bytes]] = {}
    for row, text in enumerate(lines, start=1):
        ms, sentence = split(text)
        if sentence is None:
            yield row, ms, None
            continue
        parts = sentence.split(",")
        try:
            count, number, seq = int(parts[1]), int(parts[2]), parts[3]
        except (IndexError, ValueError):
            yield row, ms, None
            continue
        key = (seq, parts[4] if len(parts) > 4 else "")
        if count > 1:
            pending.setdefault(key, []).append(sentence.encode())
            if number < count:
                continue
            frags = pending.pop(key)
        else:
            frags = [sentence.encode()]
        try:
            yield row, ms, decode(*frags)
        except Exception:  # pyais raises its own exceptions and ValueError on damaged sentences
            yield row, ms, None


def scan(path, window: ais_csv.Window = ais_csv.Window()) -> ais_csv.Scan:
    """Decode a file of raw NMEA sentences into the reports of an :class:`~shipstudy.sim.ais_csv.Scan`."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: no such AIS file")
    cols = {k: k for k in ais_formats.FIELDS}
    reader = ais_csv._Reader(path, cols, ais_formats.TimeFormat("nmea"), None, window)
    reader.counts["not a position report"] = 0
    rows, values = [], []
    with open(path, encoding="ascii", errors="replace") as f:
        for row, ms, msg in _decode(f):
            if msg is None:
                reader.counts["malformed row"] += 1
                continue
            if msg.msg_type not in POSITION_TYPES:
                reader.counts["not a position report"] += 1
                continue
            rows.append(row)
            values.append((msg.mmsi, -1 if ms is None else ms, msg.lat, msg.lon, msg.course, msg.speed))
    if not values and not reader.counts["malformed row"] and not reader.counts["not a position report"]:
        raise InputError(f"{path}: the AIS file holds no NMEA sentence")
    a = np.array(values, float).reshape(-1, 6)
    mmsi, ms = a[:, 0].astype(np.int64), a[:, 1].astype(np.int64)
    time_missing = ms < 0
    lat, lon = a[:, 2], a[:, 3]
    code = ais_csv._reasons(mmsi, np.zeros(len(mmsi), bool), None, time_missing, lat, lon)
    row = np.array(rows, np.int64)
    bad = code >= 0
    for k, n in zip(*np.unique(code[bad], return_counts=True)):
        reader.counts[ais_csv.READ_REASONS[k]] += int(n)
    if bad.any():
        reader.dropped.append((row[bad], mmsi[bad], code[bad]))
    keep = ~bad & reader._inside(lat, lon, ~bad, {"time": ms})
    reader.kept.append({"mmsi": mmsi[keep], "time": ms[keep], "lat": lat[keep], "lon": lon[keep],
                        "cog": a[keep, 4], "sog": a[keep, 5], "row": row[keep]})
    reader.rows = len(rows) + reader.counts["malformed row"] + reader.counts["not a position report"]
    return reader.finish("nmea", "")
