"""Real encounters: close-quarters situations found in an AIS recording, written as a scenario family.

:func:`find` scans a recording (:mod:`shipstudy.sim.ais`, every vessel resampled to whole seconds
in a frame centred on the data) every :data:`SCAN_S` seconds for pairs of vessels under way
(at least :data:`MIN_SPEED_KN`) whose straight-line closest approach (:func:`shipstudy.features.cpa`)
falls below :data:`CPA_BELOW_M` within the next :data:`TCPA_WITHIN_S` seconds while they are still
more than :data:`MIN_RANGE_M` apart: the first such moment of a pair is an encounter (a pair is
found again only after its closest approach has passed).

An encounter is found once per role: own ship may take the place of either vessel.
:func:`scenario` turns it into a scenario in which own ship takes the vessel's place (when her
speed is one own ship can stand for, :data:`OWN_SPEED_RANGE`): her recorded start, course and
speed, bound for where she was :data:`LEG_S` seconds later (she must have held her way,
:data:`MADE_GOOD`); every other vessel recorded within :data:`RADIUS_M` of her start over
the scenario's whole time (:data:`MAX_STEPS`) is replayed from the recording (``track:`` in the
scenario format, :mod:`shipstudy.sim.scenario`), the other vessel of the pair included. Vessels
recorded over only part of that time are left out and counted, and so are those that came
within the collision distance (150 m) of the vessel own ship stands for while she sailed
(alongside her, moored beside her, her pilot boat: passes the study would call collisions, which
were none; the other vessel of the pair is always kept). Of several encounters of the same
own vessel within :data:`SEPARATE_S`, the first is kept (they would replay the same scene).

**Land is not modelled.** The Solent has the Isle of Wight in its middle; an encounter is kept
only when the straight line from own ship's start to her destination stays within
:data:`WATER_M` of the track the vessel sailed (so it runs over water a ship used), which keeps
the chosen encounters in open water. An agent's evasive turn could still cross land unseen.

:func:`family` writes the encounters of a file as a family of cases (``cases:`` in the family
format, :mod:`shipstudy.evaluation.families`), deterministic for a file: the shipped
``solent-ais`` family is ``python -m shipstudy ais-encounters data/ais/SolentAIS_20160112_130211.csv
--out shipstudy/scenarios --name solent-ais``.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from shipstudy import features, geo
from shipstudy.sim import ais, dynamics

SCAN_S = 10
"""Time between scans of the recording [s]."""
MIN_SPEED_KN = 5.0
"""Both vessels of an encounter are under way at least this fast [kn]."""
CPA_BELOW_M = 926.0
"""Straight-line closest approach below which two vessels are in close quarters [m]: half a nautical
mile, the usual close-quarters distance of near-miss studies on AIS data."""
TCPA_WITHIN_S = 600.0
"""The closest approach is at most this far ahead [s] (10 min)."""
MIN_RANGE_M = 1000.0
"""The vessels are at least this far apart when the encounter is found [m]."""
OWN_SPEED_RANGE = (3.0, 13.0)
"""Speeds [m/s] of a vessel own ship may stand for (own ship keeps the vessel's recorded speed)."""
LEG_S = 600
"""Own ship is bound for where the vessel was this long after the encounter's start [s]."""
MAX_STEPS = 900
"""Length of a scenario [s]: the leg and five minutes more."""
RADIUS_M = 6000.0
"""Vessels recorded within this distance of own ship's start are replayed [m]."""
WATER_M = 250.0
"""The straight line start-destination keeps within this distance of the vessel's track [m]."""
MADE_GOOD = 0.7
"""The vessel made good at least this share of her starting speed over the leg (else she stopped or
turned back, and her start and end are no passage for own ship)."""
SEPARATE_S = 300
"""Cases of the same own vessel start at least this far apart [s] (else they replay the same scene)."""


@dataclass(frozen=True)
class Encounter:
    """Two vessels found in close quarters."""

    own: int
    """MMSI of the vessel own ship stands for (each pair is found twice, once in each role)."""
    other: int
    """MMSI of the other vessel of the pair."""
    t0: int
    """Second of the recording at which it is found [s]."""
    dcpa_m: float
    tcpa_s: float
    range_m: float


def find(tracks: dict[int, ais.VesselTrack]) -> list[Encounter]:
    """The encounters of resampled tracks (see the module docstring), in time order."""
    ids = sorted(tracks)
    if not ids:
        return []
    end = max(int(tracks[m].t[-1]) for m in ids)
    out, busy_until = [], {}
    for t in range(0, end + 1, SCAN_S):
        here = [m for m in ids if tracks[m].t[0] <= t <= tracks[m].t[-1]]
        state = {m: tracks[m].at(np.array([t]))[:3] for m in here}
        moving = [m for m in here if state[m][2][0] >= MIN_SPEED_KN * ais.KNOT]
        for i, a in enumerate(moving):
            for b in moving[i + 1:]:
                if busy_until.get((a, b), -1) >= t:
                    continue
                (pa, ca, va), (pb, cb, vb) = state[a], state[b]
                dcpa, tcpa = features.cpa(pa[0], ca[0], va[0], pb[0], cb[0], vb[0])
                distance = float(np.hypot(*(pb[0] - pa[0])))
                if dcpa < CPA_BELOW_M and 0.0 < tcpa <= TCPA_WITHIN_S and distance > MIN_RANGE_M:
                    out += [Encounter(a, b, t, float(dcpa), float(tcpa), distance),
                            Encounter(b, a, t, float(dcpa), float(tcpa), distance)]
                    busy_until[(a, b)] = t + int(tcpa)
    return out


def scenario(enc: Encounter, tracks: dict[int, ais.VesselTrack], frame: geo.Frame, ais_name: str) -> dict | None:
    """The scenario mapping of an encounter, or None when it cannot be one (and why, in ``"skip"``).

    Returns:
        A scenario in the format of :mod:`shipstudy.sim.scenario` (``frame: latlon`` with its
        ``centre``, true headings), or ``{"skip": reason}``.
    """
    own = tracks[enc.own]
    end = enc.t0 + MAX_STEPS
    if own.t[-1] < enc.t0 + LEG_S:
        return {"skip": "own vessel's recording ends before the leg does"}
    pos, course, speed, _ = own.at(np.array([enc.t0, enc.t0 + LEG_S]))
    if not OWN_SPEED_RANGE[0] <= speed[0] <= OWN_SPEED_RANGE[1]:
        return {"skip": "the vessel sails at a speed own ship does not stand for"}
    if np.hypot(*(pos[1] - pos[0])) < MADE_GOOD * speed[0] * LEG_S:
        return {"skip": "the vessel did not hold her way over the leg"}
    sailed = own.at(np.arange(enc.t0, enc.t0 + LEG_S + 1))[0]
    if _off_line(sailed, pos[0], pos[1]) > WATER_M:
        return {"skip": "the straight line to the destination leaves the water the vessel sailed"}
    vessels, partial, alongside = [], 0, 0
    window = np.arange(enc.t0, min(end, int(own.t[-1])) + 1)
    for m in sorted(tracks):
        if m == enc.own:
            continue
        tr = tracks[m]
        near = tr.t[0] <= enc.t0 <= tr.t[-1] and np.hypot(*(tr.at(np.array([enc.t0]))[0][0] - pos[0])) <= RADIUS_M
        if not near:
            continue
        if tr.t[-1] < end or tr.t[0] > enc.t0:
            partial += 1
            if m == enc.other:
                return {"skip": "the other vessel's recording ends before the scenario does"}
            continue
        if m != enc.other and np.hypot(*(tr.at(window)[0] - own.at(window)[0]).T).min() < dynamics.COLLISION_DISTANCE:
            alongside += 1
            continue
        vessels.append({"name": f"MMSI {m}", "track": {"ais": ais_name, "mmsi": int(m), "start": int(enc.t0)}})
    lat, lon = frame.to_latlon(pos[:, 0], pos[:, 1])
    heading = float(frame.true_heading(lat[0], lon[0], course[0]))
    return {
        "name": f"{enc.own}-meets-{enc.other}-t{enc.t0}",
        "description": (f"MMSI {enc.own} meets MMSI {enc.other} {enc.t0} s into the recording (straight-line "
                        f"CPA {enc.dcpa_m:.0f} m in {enc.tcpa_s:.0f} s, {enc.range_m:.0f} m apart); own ship "
                        f"stands for MMSI {enc.own}; {len(vessels)} vessels replayed; left out: {partial} recorded "
                        f"over only part of the time, {alongside} alongside her"),
        "frame": "latlon", "centre": [frame.lat0, frame.lon0], "max_steps": MAX_STEPS,
        "agent": {"position": [round(float(lat[0]), 7), round(float(lon[0]), 7)], "heading": round(heading, 2),
                  "speed": round(float(speed[0]), 3),
                  "destination": [round(float(lat[1]), 7), round(float(lon[1]), 7)]},
        "vessels": vessels,
    }


def _off_line(points: np.ndarray, a: np.ndarray, b: np.ndarray) -> float:
    """Largest distance [m] from ``points`` ``(k, 2)`` to the segment ``a``-``b``."""
    ab = b - a
    t = np.clip(((points - a) @ ab) / max(float(ab @ ab), 1e-9), 0.0, 1.0)
    return float(np.hypot(*(points - (a + t[:, None] * ab)).T).max())


def family(path, name: str, ais_name: str | None = None) -> tuple[dict, dict]:
    """The family of a recording's encounters, and counts of what was found and kept.

    Args:
        path: the AIS file.
        name: the family's name.
        ais_name: how the scenarios name the file (default: its path as given).

    Returns:
        ``(family mapping, counts)``: the family in the format of
        :mod:`shipstudy.evaluation.families` (``cases:``), and ``{"reports", "dropped",
        "encounters", "kept", "skipped": {reason: n}}``.
    """
    rec = ais.read(path)
    frame = geo.Frame.centred_on(rec.reports["lat"], rec.reports["lon"])
    tracks = ais.tracks(rec, frame)
    found = find(tracks)
    cases, skipped, starts = [], {}, {}
    for enc in found:
        if any(abs(enc.t0 - t) < SEPARATE_S for t in starts.get(enc.own, [])):
            skipped["own vessel already in a case starting less than 5 min apart"] = skipped.get(
                "own vessel already in a case starting less than 5 min apart", 0) + 1
            continue
        sc = scenario(enc, tracks, frame, ais_name or str(path))
        if "skip" not in sc:
            starts.setdefault(enc.own, []).append(enc.t0)
        if "skip" in sc:
            skipped[sc["skip"]] = skipped.get(sc["skip"], 0) + 1
        else:
            cases.append(sc)
    doc = {"family": name,
           "description": (f"Real close-quarters situations of {Path(path).name}: own ship in the place of one "
                           f"of two vessels whose straight-line CPA fell below {CPA_BELOW_M:g} m within "
                           f"{TCPA_WITHIN_S / 60:g} min, every other vessel around replayed from the recording"),
           "thesis": "added by this study: real traffic (AIS)",
           "cases": cases}
    counts = {"reports": len(rec.reports), "dropped": rec.dropped, "encounters": len(found), "kept": len(cases),
              "skipped": skipped}
    return doc, counts


# --- command line: python -m shipstudy ais-encounters FILE --out DIR ------------------------------

def add_arguments(parser) -> None:
    """Arguments of ``python -m shipstudy ais-encounters``."""
    parser.add_argument("file", help="an AIS CSV file (columns: see shipstudy.sim.ais.COLUMNS)")
    parser.add_argument("--out", required=True, help="folder the family file NAME.yaml is written to")
    parser.add_argument("--name", default=None, help="the family's name (default: FILE's name, -encounters)")


def ais_reference(path: Path) -> str:
    """How a scenario names an AIS file: relative to the real-data folder (:data:`config.REAL_DATA`)
    when under it, so that the family reads the repository's copy wherever it is cloned; else absolute."""
    from shipstudy import config

    path = Path(path).resolve()
    real = Path(config.REAL_DATA).resolve()
    return str(path.relative_to(real)) if path.is_relative_to(real) else str(path)


def _shown(path: Path) -> str:
    """``path`` as the family's header names it: relative to the repository when inside it."""
    from shipstudy import config

    path = path.resolve()
    return path.relative_to(config.ROOT).as_posix() if path.is_relative_to(config.ROOT) else path.name


def run(args) -> int:
    """Find the encounters of ``args.file`` and write them as the family ``args.name``."""
    import yaml

    name = args.name or f"{Path(args.file).stem.lower()}-encounters"
    doc, counts = family(args.file, name, ais_reference(Path(args.file)))
    out = Path(args.out) / f"{name}.yaml"
    out.parent.mkdir(parents=True, exist_ok=True)
    header = (f"# Scenario family of cases (format: shipstudy/evaluation/families.py), written by\n"
              f"# `python -m shipstudy ais-encounters {_shown(Path(args.file))} --name {name}`\n"
              f"# (shipstudy/evaluation/real_encounters.py); AIS data from the Stone Soup project demos\n"
              f"# when the file is the Solent recording. Do not edit by hand: run the command again.\n")
    out.write_text(header + yaml.safe_dump(doc, sort_keys=False, width=110))
    skipped = ", ".join(f"{n} {why}" for why, n in counts["skipped"].items()) or "none"
    dropped = ", ".join(f"{n} {r}" for r, n in counts["dropped"].items() if n) or "none"
    print(f"{counts['reports']} reports kept ({dropped} dropped); {counts['encounters']} encounters "
          f"(both roles) found, {counts['kept']} written to {out}; skipped: {skipped}")
    return 0
