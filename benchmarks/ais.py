"""Benchmark: a day of AIS traffic read and searched, against the reader and the search before issue 24.

On a synthetic day in the Danish Maritime Authority's layout (``benchmarks/ais_synthetic.py``:
10 million vessel reports of 1000 vessels, 26 columns, about 2 GB, written here), each measured in a
process of its own (wall and CPU seconds, peak resident memory above the process's start):

* **reading**: :func:`shipstudy.sim.ais.read` of the whole file (reports per second: the file's
  rows over the wall time; the issue's bar is 1 million a second);
* **reading, against the reader before issue 24** (pandas, every column as text; kept below as
  :func:`reference_read`, the code of commit a7940b9) on a clean file of the same layout
  (``--reference`` reports, no empty field: that reader refuses them), and the new reader on the
  same file: the ratio of their rates and of their memory per report;
* **ais-encounters** on a 2-hour window of about 200 vessels (``--bbox``, ``--start``,
  ``--hours``, ``--ordered``; the bar is 10 s): with the land mask (its tiles built first in a run
  of its own, then read; and once reading the whole file, without ``--ordered``), and without it;
  and :func:`shipstudy.evaluation.real_encounters.find` against the
  search of every pair before it (the tests' ``all_pairs``) on the same tracks (the window's first
  :data:`SEARCH_S` seconds);
* **land masks against the Solent recording**: the share of its reports of vessels under way
  (above 3 kn) that each of the library's coastlines (GSHHG, OpenStreetMap) puts on land.

The machine is shared and noisy: the ratios measured in one run are the figures to read, and the
CPU seconds beside the wall ones.

    .venv/bin/python benchmarks/ais.py [--reports 10000000] [--reference 500000] [--folder DIR] [--skip-write]
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import ais_synthetic  # noqa: E402
from record import Record, num, verdict  # noqa: E402  (benchmarks/record.py, beside this file)

WINDOW = {"bbox": "3.0,55.5,3.9,55.95", "start": "2018-06-01T06:00:00", "hours": "2"}
"""The encounters' window: a fifth of the synthetic box (about 200 of its 1000 vessels) over 2 hours."""
SEARCH_S = 1200
"""The k-d tree search and the search of every pair are timed on the window's first 20 minutes [s]."""


def _cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


def _rss_mb() -> float:
    with open("/proc/self/status") as f:
        return next(int(line.split()[1]) for line in f if line.startswith("VmRSS")) / 1024.0


def reference_read(path):
    """The AIS reader before issue 24 (commit a7940b9, ``shipstudy/sim/ais.py``): every column read as
    text by pandas, then converted, checked and sorted; the jump test report by report."""
    import pandas as pd

    from shipstudy import geo

    df = pd.read_csv(path, dtype=str, keep_default_na=False)
    cols = {"mmsi": "MMSI", "lat": "Latitude", "lon": "Longitude", "cog": "COG", "sog": "SOG"}
    time_ = pd.to_datetime(df["# Timestamp"], errors="coerce")
    table = pd.DataFrame({k: pd.to_numeric(df[c], errors="coerce").to_numpy(float) for k, c in cols.items()})
    table["mmsi"] = table["mmsi"].astype(np.int64)
    table["time"] = time_.to_numpy()
    table["row"] = np.arange(len(df)) + 2
    reason = pd.Series("", index=table.index)
    reason[(table["lat"].abs() > 90) | (table["lon"].abs() > 180)] = "position"
    reason[(reason == "") & ((table["sog"] < 0) | (table["sog"] > 50.0))] = "speed"
    table = table.sort_values(["mmsi", "time", "row"], kind="stable")
    reason = reason[table.index]
    reason[(reason == "") & table.duplicated(["mmsi", "time"])] = "duplicate"
    for _, group in table[reason == ""].groupby("mmsi", sort=False):
        t = (group["time"] - group["time"].iloc[0]).dt.total_seconds().to_numpy()
        lat, lon = group["lat"].to_numpy(), group["lon"].to_numpy()
        last = 0
        for k in range(1, len(group)):
            _, _, dist = geo._GEOD.inv(lon[last], lat[last], lon[k], lat[k])
            if dist > 50.0 * 1852.0 / 3600.0 * (t[k] - t[last]) + 100.0:
                reason.loc[group.index[k]] = "jump"
            else:
                last = k
    return table[reason == ""]


def child(task: str, path: str, extra: list[str]) -> dict:
    """One measurement, in this process (called through :func:`measure`)."""
    from shipstudy.sim import ais

    base, c0, t0 = _rss_mb(), _cpu(), time.perf_counter()
    out = {}
    if task == "read":
        rec = ais.read(path)
        out = {"reports": len(rec.reports), "vessels": len(rec.vessels), "describe": ais.describe(rec)}
    elif task == "reference":
        out = {"reports": len(reference_read(path))}
    elif task == "encounters":
        from shipstudy.__main__ import main

        main(["ais-encounters", path, "--out", extra[0], "--name", "bench"] + extra[1:])
    elif task == "search":
        out = search(path)
    wall, cpu = time.perf_counter() - t0, _cpu() - c0
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    return {**out, "wall_s": wall, "cpu_s": cpu, "peak_mb": peak, "base_mb": base}


def search(path: str) -> dict:
    """The k-d tree search and the search of every pair on the window's tracks (timed here)."""
    import pandas as pd

    from shipstudy import geo
    from shipstudy.evaluation import real_encounters as R
    from shipstudy.sim import ais, ais_csv

    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
    from test_real_encounters import all_pairs

    bbox = tuple(float(v) for v in WINDOW["bbox"].split(","))
    rec = ais.read(path, window=ais_csv.Window(bbox, pd.Timestamp(WINDOW["start"], tz="UTC"), float(WINDOW["hours"])))
    tracks = ais.tracks(rec, geo.Frame.centred_on(rec.reports["lat"], rec.reports["lon"]))
    first = {m: ais.VesselTrack(m, tr.t[k], tr.pos[k], tr.course[k], tr.speed[k]) for m, tr in tracks.items()
             if (k := tr.t <= SEARCH_S).any()}  # the plain search takes minutes over the whole window
    tracks = first
    t0 = time.perf_counter()
    found = [(e.own, e.other, e.t0) for e in R.find(tracks)]
    fast = time.perf_counter() - t0
    t0 = time.perf_counter()
    same = found == all_pairs(tracks)
    return {"vessels": len(tracks), "encounters": len(found), "kd_s": fast, "all_pairs_s": time.perf_counter() - t0,
            "same": same}


def measure(task: str, path: Path, *extra: str) -> dict:
    cmd = [sys.executable, __file__, "--child", task, str(path), *extra]
    done = subprocess.run(cmd, capture_output=True, text=True, check=True)
    lines = done.stdout.strip().splitlines()
    result = json.loads(lines[-1])
    result["printed"] = lines[:-1]
    return result


def land_providers() -> dict:
    """Share of the Solent recording's reports under way (above 3 kn) on land, by coastline."""
    import roaring_landmask as rl

    from shipstudy import config
    from shipstudy.sim import ais

    r = ais.read(config.SOLENT_AIS).reports
    r = r[r["sog"] > 3.0]
    out = {}
    for name in ("Gshhg", "Osm"):
        mask = rl.RoaringLandmask.new_with_provider(getattr(rl.LandmaskProvider, name))
        on = mask.contains_many(r["lon"].to_numpy(), r["lat"].to_numpy())
        out[name] = (int(on.sum()), len(on))
    return out


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--reports", type=int, default=10_000_000)
    p.add_argument("--reference", type=int, default=500_000)
    p.add_argument("--folder", default=None, help="where the synthetic files are written (default: a temporary one)")
    p.add_argument("--skip-write", action="store_true", help="reuse the files already in --folder")
    if sys.argv[1:2] == ["--child"]:  # one measurement, in a process of its own
        print(json.dumps(child(sys.argv[2], sys.argv[3], sys.argv[4:])))
        return
    args = p.parse_args()
    record = Record("ais", "real traffic: reading AIS, finding encounters")
    folder = Path(args.folder or tempfile.mkdtemp(prefix="ais-bench-"))
    folder.mkdir(parents=True, exist_ok=True)
    day, clean = folder / "aisdk-2018-06-01.csv", folder / "clean.csv"
    if not args.skip_write:
        t0 = time.perf_counter()
        ais_synthetic.write(day, args.reports)
        ais_synthetic.write(clean, args.reference, clean=True)
        print(f"wrote {day} ({day.stat().st_size / 1e9:.2f} GB) and {clean} in {time.perf_counter() - t0:.0f} s")
    rows = sum(1 for _ in open(day, "rb")) - 1
    print(f"machine: {os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.1f} at the start")
    r = measure("read", day)
    print(f"reading the day: {rows:,} rows in {r['wall_s']:.1f} s wall ({r['cpu_s']:.1f} s CPU): "
          f"{rows / r['wall_s'] / 1e6:.2f} million reports/s; peak memory {r['peak_mb'] - r['base_mb']:.0f} MB "
          f"above the start ({(r['peak_mb'] - r['base_mb']) * 1e6 / rows:.0f} bytes a report)\n  {r['describe']}")
    size = day.stat().st_size / 1e9
    record.row(f"reading a synthetic DMA day ({num(rows)} rows, {size:.1f} GB; `ais.read`, every check)",
               f"{r['wall_s']:.1f} s wall, {r['cpu_s']:.1f} s CPU: {rows / r['wall_s'] / 1e6:.2f} million reports/s "
               f"({rows / r['cpu_s'] / 1e6:.2f} per CPU second); peak {r['peak_mb'] - r['base_mb']:.0f} MB", "", "",
               verdict(rows / r["wall_s"] / 1e6, 1, unit=" million/s"))
    new, old = measure("read", clean), measure("reference", clean)
    n = sum(1 for _ in open(clean, "rb")) - 1
    print(f"against the reader before issue 24, {n:,} clean reports: new {new['wall_s']:.2f} s "
          f"({new['cpu_s']:.2f} s CPU, {new['peak_mb'] - new['base_mb']:.0f} MB), old {old['wall_s']:.2f} s "
          f"({old['cpu_s']:.2f} s CPU, {old['peak_mb'] - old['base_mb']:.0f} MB): "
          f"{old['wall_s'] / new['wall_s']:.0f} x "
          f"faster, {(old['peak_mb'] - old['base_mb']) / max(new['peak_mb'] - new['base_mb'], 1.0):.0f} x less memory")
    record.row(f"reading {num(n)} clean reports", f"{new['wall_s']:.2f} s wall, {new['cpu_s']:.2f} s CPU, "
               f"{new['peak_mb'] - new['base_mb']:.0f} MB", f"the reader before issue 24 (pandas, every column as "
               f"text): {old['wall_s']:.2f} s wall, {old['cpu_s']:.2f} s CPU, {old['peak_mb'] - old['base_mb']:.0f} MB",
               f"{old['wall_s'] / new['wall_s']:.1f}× (CPU {old['cpu_s'] / new['cpu_s']:.1f}×)")
    flags = [f"--{k}={v}" for k, v in WINDOW.items()]
    out = folder / "families"
    os.environ["SHIPSTUDY_DATA"] = str(folder / "data")  # the children build their land tiles there, afresh
    for label, extra in (("with the land mask, its tiles built", flags + ["--ordered"]),
                         ("with the land mask, tiles read", flags + ["--ordered"]),
                         ("with the land mask, tiles read, the whole file read (no --ordered)", flags),
                         ("without land", flags + ["--ordered", "--land", "none"])):
        e = measure("encounters", day, str(out), *extra)
        print(f"ais-encounters, 2-hour window, {label}: {e['wall_s']:.1f} s wall ({e['cpu_s']:.1f} s CPU), "
              f"peak memory {e['peak_mb'] - e['base_mb']:.0f} MB\n  " + "\n  ".join(e["printed"]))
        record.row(f"`ais-encounters`, 2-hour window (`--bbox --start --hours`), {label}",
                   f"{e['wall_s']:.1f} s wall, {e['cpu_s']:.1f} s CPU, {e['peak_mb'] - e['base_mb']:.0f} MB", "", "",
                   verdict(e["wall_s"], 10, higher_is_better=False, unit=" s") if label.endswith("tiles read") else "")
    s = measure("search", day)
    print(f"encounter search, the window's first {SEARCH_S // 60} min, {s['vessels']} vessels: "
          f"k-d tree {s['kd_s']:.2f} s, every pair "
          f"{s['all_pairs_s']:.2f} s ({s['all_pairs_s'] / s['kd_s']:.0f} x); the same {s['encounters']} encounters: "
          f"{s['same']}")
    record.row(f"encounter search, the window's first {SEARCH_S // 60} min, {s['vessels']} vessels", f"k-d tree "
               f"{s['kd_s']:.2f} s", f"every pair, as before issue 24: {s['all_pairs_s']:.0f} s",
               f"{s['all_pairs_s'] / s['kd_s']:.0f}× ({s['encounters']} encounters, "
               f"{'the same' if s['same'] else 'NOT the same'} both ways)")
    for name, (k, total) in land_providers().items():
        print(f"land mask {name}: {k} of the Solent recording's {total} reports under way on land "
              f"({100 * k / total:.1f} %)")
        record.row(f"the Solent recording's reports under way (above 3 kn) on land, {name} coastline",
                   f"{num(k)} of {num(total)} ({100 * k / total:.1f} %)", "", "", "")
    record.write()


if __name__ == "__main__":
    main()
