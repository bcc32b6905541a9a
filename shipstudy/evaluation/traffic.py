"""The school's synthetic traffic held against real traffic, by the same measures (notebook 07).

Both are turned into vessel tracks at whole seconds (:class:`shipstudy.sim.ais.VesselTrack`): an
AIS recording by :func:`shipstudy.sim.ais.tracks`, a school run by :func:`run_tracks` (own ship and
every other vessel of its Traffic log). Then, for the vessels under way (at least
:data:`UNDER_WAY_KN`):

* :func:`motion`: speed and turn rate at every :data:`SAMPLE_S`-th second (the turn rate from the
  course :data:`TURN_WINDOW_S` seconds apart);
* :func:`encounters`: the close-quarters situations of :func:`shipstudy.evaluation.real_encounters.find`
  (the same thresholds), each with its COLREGs type from the first vessel's point of view
  (:func:`shipstudy.evaluation.colregs.classify`), its CPA and TCPA at first detection. In the
  school only own ship meets the others (they sail straight lines and meet nobody), so the
  recording is read over every pair and the school over own ship's pairs.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from shipstudy.evaluation import colregs, real_encounters
from shipstudy.sim import ais

UNDER_WAY_KN = 2.0
"""A vessel faster than this is under way [kn]; the others (moored, anchored) are left out."""
SAMPLE_S = 10
"""Speed and turn rate are read every this many seconds of a track [s]."""
TURN_WINDOW_S = 10
"""The turn rate is the course change over this many seconds, per second [s]."""
GROUPS = {"head-on": "head-on", "crossing-give-way": "crossing", "crossing-stand-on": "crossing",
          "overtaking": "overtaking", "overtaken": "overtaking", "stationary": "stationary"}
"""The COLREGs types (:data:`shipstudy.evaluation.colregs.ENCOUNTER_TYPES`) in the three groups compared."""


OWN = "own"
"""The key of a school run's own ship in :func:`run_tracks`."""


def run_tracks(run) -> dict[str, ais.VesselTrack]:
    """A school run (:class:`shipstudy.demos.logs.Run`) as tracks: :data:`OWN` and its vessels
    (``RUN/vessel J``, J the slot)."""
    t = np.asarray(run.time, float).astype(int)
    out = {OWN: ais.VesselTrack(-1, t, run.own_pos, run.own["heading_deg"].to_numpy(float),
                                run.own["speed_ms"].to_numpy(float))}
    for j in range(run.others_pos.shape[1]):
        seen = run.valid[:, j]
        if seen.sum() > 1:
            out[f"{run.run_id}/vessel {j}"] = ais.VesselTrack(j, t[seen], run.others_pos[seen, j],
                                                              run.others_course[seen, j], run.others_speed[seen, j])
    return out


def school(dataset, max_runs: int | None = None) -> tuple[pd.DataFrame, pd.DataFrame]:
    """:func:`motion` of the school's traffic (own ships left out) and :func:`encounters` of own ship,
    over the runs of ``dataset`` (the first ``max_runs``)."""
    motions, found = [], []
    for run in list(dataset.runs)[:max_runs]:
        tracks = run_tracks(run)
        motions.append(motion({k: v for k, v in tracks.items() if k != OWN}, "school"))
        found.append(encounters(tracks, "school", own=OWN))
    return pd.concat(motions, ignore_index=True), pd.concat(found, ignore_index=True)


def motion(tracks: dict, source: str) -> pd.DataFrame:
    """Speed [kn] and turn rate [deg/s] of the vessels under way, every :data:`SAMPLE_S` s.

    Returns:
        DataFrame ``source, vessel, speed_kn, turn_deg_s``.
    """
    rows = []
    for key, tr in tracks.items():
        k = np.arange(0, len(tr.t) - TURN_WINDOW_S, SAMPLE_S)
        if len(k) == 0:
            continue
        speed = tr.speed[k] / ais.KNOT
        turn = np.abs((tr.course[k + TURN_WINDOW_S] - tr.course[k] + 180.0) % 360.0 - 180.0) / TURN_WINDOW_S
        keep = speed >= UNDER_WAY_KN
        rows.append(pd.DataFrame({"source": source, "vessel": str(key), "speed_kn": speed[keep],
                                  "turn_deg_s": turn[keep]}))
    return pd.concat(rows, ignore_index=True) if rows else pd.DataFrame(
        columns=["source", "vessel", "speed_kn", "turn_deg_s"])


def encounters(tracks: dict, source: str, own: str | None = None) -> pd.DataFrame:
    """The close-quarters situations of ``tracks`` at first detection, one row per pair and moment.

    Args:
        own: only pairs with this vessel (the school's ``"own"``); None: every pair, each once.

    Returns:
        DataFrame ``source, type, dcpa_m, tcpa_s, range_m``.
    """
    keys = sorted(tracks, key=str)
    index = {k: i for i, k in enumerate(keys)}
    found = real_encounters.find({index[k]: tracks[k] for k in keys})
    rows = []
    for e in found:
        a, b = keys[e.own], keys[e.other]
        if (own is not None and a != own) or (own is None and index[a] > index[b]):
            continue
        pa, ca, _, _ = tracks[a].at(np.array([e.t0]))
        pb, cb, vb, _ = tracks[b].at(np.array([e.t0]))
        rows.append({"source": source, "type": colregs.classify(pa[0], ca[0], pb[0], cb[0], vb[0]),
                     "dcpa_m": e.dcpa_m, "tcpa_s": e.tcpa_s, "range_m": e.range_m})
    return pd.DataFrame(rows, columns=["source", "type", "dcpa_m", "tcpa_s", "range_m"])


def summary(motions: pd.DataFrame, found: pd.DataFrame) -> pd.DataFrame:
    """Side by side per source: vessels, speed and turn-rate quantiles, encounters and their type shares."""
    out = {}
    for source, m in motions.groupby("source", sort=False):
        e = found[found["source"] == source]
        row = {"vessels under way": m["vessel"].nunique(),
               "speed median [kn]": m["speed_kn"].median(), "speed 90 % [kn]": m["speed_kn"].quantile(0.9),
               "turn rate median [deg/s]": m["turn_deg_s"].median(),
               "turn rate 90 % [deg/s]": m["turn_deg_s"].quantile(0.9),
               "share turning > 0.5 deg/s": (m["turn_deg_s"] > 0.5).mean(),
               "encounters": len(e), "CPA median [m]": e["dcpa_m"].median(), "TCPA median [s]": e["tcpa_s"].median()}
        groups = e["type"].map(GROUPS)
        for kind in ("head-on", "crossing", "overtaking"):
            row[f"share {kind}"] = float((groups == kind).mean()) if len(e) else np.nan
        out[source] = row
    return pd.DataFrame(out)


def differences_markdown(table: pd.DataFrame, school: str = "school") -> str:
    """Where the synthetic school's traffic differs from each recording of :func:`summary`'s table,
    in sentences whose every number is read from it."""
    s = table[school]
    lines = []
    for source in (c for c in table.columns if c != school):
        r = table[source]
        commonest = max(("head-on", "crossing", "overtaking"), key=lambda k: r[f"share {k}"])
        lines += [
            f"**Against {source}:**",
            "",
            "* **Turning.** A school vessel under way turns faster than 0.5°/s in"
            f" {100 * s['share turning > 0.5 deg/s']:.0f} % of the samples (90 % turn rate"
            f" {s['turn rate 90 % [deg/s]']:.2f}°/s), a vessel of {source} in"
            f" {100 * r['share turning > 0.5 deg/s']:.0f} % ({r['turn rate 90 % [deg/s]']:.2f}°/s): an agent trained"
            " on the school has met few ships that turn while they are being avoided.",
            f"* **Speed.** Median {s['speed median [kn]']:.1f} kn and 90 % {s['speed 90 % [kn]']:.1f} kn in the school;"
            f" {r['speed median [kn]']:.1f} kn and {r['speed 90 % [kn]']:.1f} kn in {source}.",
            f"* **Encounter types.** The school's close-quarters situations are {100 * s['share overtaking']:.0f} %"
            f" overtaking, {100 * s['share crossing']:.0f} % crossing and {100 * s['share head-on']:.0f} % head-on;"
            f" {source}'s {100 * r['share overtaking']:.0f} %, {100 * r['share crossing']:.0f} % and"
            f" {100 * r['share head-on']:.0f} % (most often {commonest}).",
            f"* **CPA and TCPA at first detection**: medians {s['CPA median [m]']:.0f} m and"
            f" {s['TCPA median [s]']:.0f} s in the school, {r['CPA median [m]']:.0f} m and"
            f" {r['TCPA median [s]']:.0f} s in {source} (the same"
            " detection thresholds).",
            ""]
    return "\n".join(lines).strip()
