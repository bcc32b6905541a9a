"""A synthetic day of AIS traffic in the Danish Maritime Authority's layout, for the AIS benchmark.

``write(path, n_reports)`` writes ``n_reports`` position reports (time-ordered, as the DMA's daily
``aisdk-YYYY-MM-DD.csv`` files are) of :data:`N_VESSELS` vessels sailing circles of 2-20 km round
fixed centres in a 1 x 2 degree box of the central North Sea (55.5-56.5 N, 3-5 E: open sea), a tenth of them at
rest (COG 360, "not available"), with the DMA's 26 columns, the ones the loader does not need
filled as a real file fills them; and a few base stations and aids to navigation. Empty SOG and
COG fields and unavailable positions are sprinkled in at the rates of :data:`RATES`. Only the
benchmark uses it (``benchmarks/ais.py``); nothing is real.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.csv as pv

COLUMNS = ("# Timestamp", "Type of mobile", "MMSI", "Latitude", "Longitude", "Navigational status", "ROT", "SOG",
           "COG", "Heading", "IMO", "Callsign", "Name", "Ship type", "Cargo type", "Width", "Length",
           "Type of position fixing device", "Draught", "Destination", "ETA", "Data source type", "A", "B", "C",
           "D")
"""The DMA's columns, in its order."""
N_VESSELS = 1000
"""Vessels in the file (their reports share the day evenly)."""
N_STATIONS = 20
"""Base stations and aids to navigation (half each), reporting every :data:`STATION_INTERVAL_S`."""
STATION_INTERVAL_S = 10.0
BOX = (55.5, 56.5, 3.0, 5.0)
"""South, north, west, east [deg]."""
RATES = {"sog empty": 0.02, "cog empty": 0.01, "position not available": 0.001}
"""Share of vessel reports with each defect."""
START = np.datetime64("2018-06-01T00:00:00", "s")
DAY_S = 86400
KNOT = 1852.0 / 3600.0


def fleet(seed: int = 0) -> dict[str, np.ndarray]:
    """The vessels: MMSI, circle centre [deg], radius [m], speed [m/s], phase, sense, report offset."""
    rng = np.random.default_rng(seed)
    n = N_VESSELS
    speed = rng.uniform(5.0, 20.0, n) * KNOT
    speed[rng.random(n) < 0.1] = 0.0
    return {"mmsi": 219_000_000 + np.arange(n) * 37, "lat0": rng.uniform(BOX[0], BOX[1], n),
            "lon0": rng.uniform(BOX[2], BOX[3], n), "radius": rng.uniform(2000.0, 20000.0, n), "speed": speed,
            "phase": rng.uniform(0, 2 * np.pi, n), "sense": rng.choice([-1.0, 1.0], n), "offset": rng.random(n)}


def _positions(f: dict, v: np.ndarray, t: np.ndarray):
    """Latitude, longitude [deg], course [deg] and speed [kn] of vessels ``v`` at seconds ``t``."""
    angle = f["phase"][v] + f["sense"][v] * f["speed"][v] * t / f["radius"][v]
    north, east = f["radius"][v] * np.cos(angle), f["radius"][v] * np.sin(angle)
    lat = f["lat0"][v] + north / 111_320.0
    lon = f["lon0"][v] + east / (111_320.0 * np.cos(np.radians(f["lat0"][v])))
    course = np.degrees(np.arctan2(np.cos(angle), -np.sin(angle))) * 1.0
    course = np.where(f["sense"][v] > 0, course, course + 180.0) % 360.0
    return lat, lon, course, f["speed"][v] / KNOT


def _hour(f: dict, hour: int, interval: float, rng, clean: bool = False) -> dict[str, np.ndarray]:
    """Every report of the hour ``hour``, time-ordered (``clean``: vessels only, no defect)."""
    k0 = np.ceil((hour * 3600 - f["offset"] * interval) / interval).astype(np.int64)
    k1 = np.ceil(((hour + 1) * 3600 - f["offset"] * interval) / interval).astype(np.int64)
    counts = k1 - k0
    v = np.repeat(np.arange(N_VESSELS), counts)
    k = np.arange(counts.sum()) - np.repeat(np.cumsum(counts) - counts, counts) + np.repeat(k0, counts)
    t = (f["offset"][v] + k) * interval
    lat, lon, cog, sog = _positions(f, v, t)
    mmsi, mobile = f["mmsi"][v], np.zeros(len(v), np.int8)
    st = np.arange(hour * 3600, (hour + 1) * 3600, STATION_INTERVAL_S)
    n_stations = 0 if clean else N_STATIONS
    sid = np.repeat(np.arange(n_stations), len(st))
    t = np.concatenate([t, np.tile(st, n_stations) + sid * 0.37])
    mmsi = np.concatenate([mmsi, np.where(sid % 2 == 0, 2_190_000 + sid, 992_190_000 + sid)])
    mobile = np.concatenate([mobile, np.where(sid % 2 == 0, 1, 2).astype(np.int8)])
    lat = np.concatenate([lat, BOX[0] + 0.05 * sid])
    lon = np.concatenate([lon, np.full(len(sid), BOX[2])])
    sog = np.concatenate([sog, np.full(len(sid), np.nan)])
    cog = np.concatenate([np.where(sog[: len(v)] == 0, 0.0 if clean else 360.0, cog), np.full(len(sid), np.nan)])
    n = 0 if clean else len(v)
    sog[:n][rng.random(n) < RATES["sog empty"]] = np.nan
    cog[:n][rng.random(n) < RATES["cog empty"]] = np.nan
    bad = rng.random(n) < RATES["position not available"]
    lat[:n][bad], lon[:n][bad] = 91.0, 181.0
    order = np.argsort(t, kind="stable")
    return {"t": t[order], "mmsi": mmsi[order], "mobile": mobile[order], "lat": lat[order], "lon": lon[order],
            "sog": sog[order], "cog": cog[order]}


def _text(x: np.ndarray, digits: int) -> pa.Array:
    """Numbers as the DMA writes them (empty where NaN)."""
    return pc.cast(pa.array(np.round(x, digits), mask=np.isnan(x)), pa.string())


def _table(r: dict) -> pa.Table:
    n = len(r["t"])
    stamp = pc.strftime(pa.array(START + np.floor(r["t"]).astype("timedelta64[s]")), format="%d/%m/%Y %H:%M:%S")
    vessel = r["mobile"] == 0
    mobile = pa.DictionaryArray.from_arrays(pa.array(r["mobile"]), pa.array(["Class A", "Base Station", "AtoN"]))
    const = lambda text: pa.DictionaryArray.from_arrays(pa.array(np.zeros(n, np.int8)), pa.array([text]))  # noqa: E731
    cols = {"# Timestamp": stamp, "Type of mobile": mobile.cast(pa.string()), "MMSI": pa.array(r["mmsi"]),
            "Latitude": _text(r["lat"], 6), "Longitude": _text(r["lon"], 6),
            "Navigational status": const("Under way using engine").cast(pa.string()),
            "ROT": _text(np.where(vessel, 0.0, np.nan), 1), "SOG": _text(r["sog"], 1), "COG": _text(r["cog"], 1),
            "Heading": _text(np.where(vessel, np.round(np.nan_to_num(r["cog"], nan=511.0)), np.nan), 0)}
    fills = {"IMO": "Unknown", "Callsign": "OXAB2", "Name": "SYNTHETIC", "Ship type": "Cargo",
             "Cargo type": "", "Width": "20", "Length": "120", "Type of position fixing device": "GPS",
             "Draught": "6.5", "Destination": "AARHUS", "ETA": "02/06/2018 06:00:00", "Data source type": "AIS",
             "A": "100", "B": "20", "C": "10", "D": "10"}
    cols.update({k: const(v).cast(pa.string()) for k, v in fills.items()})
    return pa.table({c: cols[c] for c in COLUMNS})


def write(path, n_reports: int, seed: int = 0, clean: bool = False) -> Path:
    """Write the synthetic day of about ``n_reports`` vessel reports (plus the stations') to ``path``
    (``clean``: the vessels' reports alone, with no empty field or "not available" value: a file the
    reader before issue 24 could read)."""
    path = Path(path)
    f, rng = fleet(seed), np.random.default_rng(seed + 1)
    interval = N_VESSELS * DAY_S / n_reports
    with open(path, "wb") as sink:
        sink.write((",".join(COLUMNS) + "\n").encode())  # the DMA's header, unquoted
        for hour in range(24):
            pv.write_csv(_table(_hour(f, hour, interval, rng, clean)), sink,
                         write_options=pv.WriteOptions(include_header=False, quoting_style="none"))
    return path
