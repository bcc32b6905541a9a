"""Real encounters: close-quarters situations found in an AIS recording, written as a scenario family.

:func:`find` scans a recording (:mod:`shipstudy.sim.ais`, every vessel resampled to whole seconds
in a frame centred on the data) every :data:`SCAN_S` seconds for pairs of vessels under way
(at least :data:`MIN_SPEED_KN`) whose straight-line closest approach (:func:`shipstudy.features.cpa`)
falls below :data:`CPA_BELOW_M` within the next :data:`TCPA_WITHIN_S` seconds while they are still
more than :data:`MIN_RANGE_M` apart: the first such moment of a pair is an encounter (a pair is
found again only after its closest approach has passed). The pairs tested at a scan are those a
k-d tree (``scipy.spatial.cKDTree``) finds near each other, not all pairs: two vessels whose closest
approach within ``T`` = :data:`TCPA_WITHIN_S` is below ``d`` have the midpoints of their next ``T``
seconds' straight runs within ``d + v_max T`` (``v_max`` the fastest vessel's speed), so no pair
the all-pairs test would find is missed (:func:`candidate_pairs`).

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

**Land.** An encounter is kept only when the straight line from own ship's start to her
destination stays at sea on the coastline's land mask (:mod:`shipstudy.sim.land`,
``land: coastline``), and every case carries that mask: an agent that turns onto the coast runs
aground. So coastal and channel encounters are kept when their route is at sea. Without a land
mask (``--land none``) the older **sailed-water rule** applies instead: the straight line must
stay within :data:`WATER_M` of the track the vessel sailed, and the cases have no land; the
counts of both rules are reported (:func:`family`).

:func:`family` makes the encounters of a file a family of cases (``cases:`` in the family
format, :mod:`shipstudy.evaluation.families`), deterministic for a file; the command line
(``python -m shipstudy ais-encounters``) is :mod:`shipstudy.evaluation.ais_cli`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from shipstudy import features, geo
from shipstudy.sim import ais, ais_csv, dynamics, land as L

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
RULES = ("land", "water")
"""How a case's straight line is kept off the land: the coastline's mask, or the water the vessel sailed."""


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


class _Index:
    """Every track's per-second arrays end to end, so that the vessels present at a second are one gather."""

    def __init__(self, tracks: dict[int, ais.VesselTrack]):
        self.ids = np.array(sorted(tracks), np.int64)
        trs = [tracks[m] for m in self.ids]
        self.t0 = np.array([tr.t[0] for tr in trs], np.int64)
        self.t1 = np.array([tr.t[-1] for tr in trs], np.int64)
        self.offset = np.r_[0, np.cumsum([len(tr.t) for tr in trs])[:-1]].astype(np.int64)
        self.pos = np.concatenate([tr.pos for tr in trs]) if trs else np.zeros((0, 2))
        self.course = np.concatenate([tr.course for tr in trs]) if trs else np.zeros(0)
        self.speed = np.concatenate([tr.speed for tr in trs]) if trs else np.zeros(0)

    def at(self, t: int):
        """``(index into ids (k,), pos (k, 2), course (k,), speed (k,))`` of the vessels present at ``t``."""
        here = np.flatnonzero((self.t0 <= t) & (self.t1 >= t))
        k = self.offset[here] + t - self.t0[here]
        return here, self.pos[k], self.course[k], self.speed[k]


def candidate_pairs(pos: np.ndarray, course: np.ndarray, speed: np.ndarray) -> np.ndarray:
    """The pairs ``(i, j)``, ``i < j``, ``(p, 2)`` (in order) of vessels that may close below
    :data:`CPA_BELOW_M` within :data:`TCPA_WITHIN_S` (see the module docstring), by a k-d tree."""
    from scipy.spatial import cKDTree

    if len(pos) < 2:
        return np.zeros((0, 2), np.int64)
    mid = pos + geo.heading_vector(course, speed) * (TCPA_WITHIN_S / 2.0)
    radius = CPA_BELOW_M + float(speed.max()) * TCPA_WITHIN_S
    pairs = cKDTree(mid).query_pairs(radius, output_type="ndarray").astype(np.int64)
    return pairs[np.lexsort((pairs[:, 1], pairs[:, 0]))]


def find(tracks: dict[int, ais.VesselTrack]) -> list[Encounter]:
    """The encounters of resampled tracks (see the module docstring), in time order."""
    if not tracks:
        return []
    index = _Index(tracks)
    out, busy_until = [], {}
    for t in range(0, int(index.t1.max()) + 1, SCAN_S):
        here, pos, course, speed = index.at(t)
        moving = speed >= MIN_SPEED_KN * ais.KNOT
        ids, pos, course, speed = index.ids[here[moving]], pos[moving], course[moving], speed[moving]
        pairs = candidate_pairs(pos, course, speed)
        if not len(pairs):
            continue
        i, j = pairs[:, 0], pairs[:, 1]
        dcpa, tcpa = features.cpa(pos[i], course[i], speed[i], pos[j], course[j], speed[j])
        distance = np.hypot(*(pos[j] - pos[i]).T)
        hit = (dcpa < CPA_BELOW_M) & (tcpa > 0.0) & (tcpa <= TCPA_WITHIN_S) & (distance > MIN_RANGE_M)
        for k in np.flatnonzero(hit):
            a, b = int(ids[i[k]]), int(ids[j[k]])
            if busy_until.get((a, b), -1) >= t:
                continue
            out += [Encounter(a, b, t, float(dcpa[k]), float(tcpa[k]), float(distance[k])),
                    Encounter(b, a, t, float(dcpa[k]), float(tcpa[k]), float(distance[k]))]
            busy_until[(a, b)] = t + int(tcpa[k])
    return out


def scenario(enc: Encounter, tracks: dict[int, ais.VesselTrack], frame: geo.Frame, ais_name: str,
             land: str | None = "coastline", index: "_Index | None" = None) -> dict:
    """The scenario mapping of an encounter, or why it cannot be one (``{"skip": reason}``).

    Args:
        land: ``"coastline"``: the case carries the coastline's mask (``land: coastline``);
            None: no land.
        index: the tracks' :class:`_Index` (built when None).

    Returns:
        A scenario in the format of :mod:`shipstudy.sim.scenario` (``frame: latlon`` with its
        ``centre``, true headings) with ``"rules"``: whether its straight line keeps off the land
        by each of :data:`RULES` (:func:`line_rules`); or ``{"skip": reason}``.
    """
    own = tracks[enc.own]
    if own.t[-1] < enc.t0 + LEG_S:
        return {"skip": "own vessel's recording ends before the leg does"}
    pos, course, speed, _ = own.at(np.array([enc.t0, enc.t0 + LEG_S]))
    if not OWN_SPEED_RANGE[0] <= speed[0] <= OWN_SPEED_RANGE[1]:
        return {"skip": "the vessel sails at a speed own ship does not stand for"}
    if np.hypot(*(pos[1] - pos[0])) < MADE_GOOD * speed[0] * LEG_S:
        return {"skip": "the vessel did not hold her way over the leg"}
    rules = line_rules(own, enc.t0, pos, frame)
    index = index or _Index(tracks)
    near, complete, alongside = _around(index, own, enc, pos[0])
    if enc.other in near[~complete]:
        return {"skip": "the other vessel's recording ends before the scenario does"}
    vessels = [{"name": f"MMSI {m}", "track": {"ais": ais_name, "mmsi": int(m), "start": int(enc.t0)}}
               for m in near[complete & ~alongside]]
    partial, alongside = int((~complete).sum()), int((complete & alongside).sum())
    lat, lon = frame.to_latlon(pos[:, 0], pos[:, 1])
    heading = float(frame.true_heading(lat[0], lon[0], course[0]))
    return {
        "name": f"{enc.own}-meets-{enc.other}-t{enc.t0}",
        "description": (f"MMSI {enc.own} meets MMSI {enc.other} {enc.t0} s into the recording (straight-line "
                        f"CPA {enc.dcpa_m:.0f} m in {enc.tcpa_s:.0f} s, {enc.range_m:.0f} m apart); own ship "
                        f"stands for MMSI {enc.own}; {len(vessels)} vessels replayed; left out: {partial} recorded "
                        f"over only part of the time, {alongside} alongside her"),
        "frame": "latlon", "centre": [frame.lat0, frame.lon0], "max_steps": MAX_STEPS,
        **({"land": land} if land else {}),
        "agent": {"position": [round(float(lat[0]), 7), round(float(lon[0]), 7)], "heading": round(heading, 2),
                  "speed": round(float(speed[0]), 3),
                  "destination": [round(float(lat[1]), 7), round(float(lon[1]), 7)]},
        "vessels": vessels, "rules": rules,
    }


def _around(index: _Index, own: ais.VesselTrack, enc: Encounter, start: np.ndarray):
    """The other vessels recorded within :data:`RADIUS_M` of own ship's ``start`` at the encounter
    (MMSIs ``(k,)``, in order), whether each is recorded over the whole scenario, and whether each
    came within the collision distance of the vessel own ship stands for while she sailed (the
    other of the pair never counts as alongside)."""
    here, pos, _, _ = index.at(enc.t0)
    ids = index.ids[here]
    keep = (np.hypot(*(pos - start).T) <= RADIUS_M) & (ids != enc.own)
    here, ids = here[keep], ids[keep]
    complete = index.t1[here] >= enc.t0 + MAX_STEPS
    window = np.arange(enc.t0, min(enc.t0 + MAX_STEPS, int(own.t[-1])) + 1)
    own_pos = own.at(window)[0]
    k = index.offset[here][:, None] + np.minimum(window[None, :], index.t1[here][:, None]) - index.t0[here][:, None]
    closest = np.hypot(*np.moveaxis(index.pos[k] - own_pos[None], -1, 0)).min(axis=1) if len(here) else np.zeros(0)
    alongside = (closest < dynamics.COLLISION_DISTANCE) & (ids != enc.other)
    return ids, complete, alongside


def line_rules(own: ais.VesselTrack, t0: int, ends: np.ndarray, frame: geo.Frame) -> dict[str, bool]:
    """Whether the straight line between ``ends`` ``(2, 2)`` [m] keeps off the land by each of
    :data:`RULES`: ``land``, at sea on the coastline's mask (the tiles under the line, the same the
    case's own mask holds there); ``water``, within :data:`WATER_M` of the track she sailed over
    the leg from ``t0``."""
    sailed = own.at(np.arange(t0, t0 + LEG_S + 1))[0]
    lo, hi = ends.min(axis=0) - L.CELL_M, ends.max(axis=0) + L.CELL_M
    mask = L.coastline(frame, (lo[0], lo[1], hi[0], hi[1]))
    return {"land": bool(mask.line_at_sea(ends[0], ends[1])), "water": bool(_off_line(sailed, ends[0], ends[1])
                                                                          <= WATER_M)}


def _off_line(points: np.ndarray, a: np.ndarray, b: np.ndarray) -> float:
    """Largest distance [m] from ``points`` ``(k, 2)`` to the segment ``a``-``b``."""
    ab = b - a
    t = np.clip(((points - a) @ ab) / max(float(ab @ ab), 1e-9), 0.0, 1.0)
    return float(np.hypot(*(points - (a + t[:, None] * ab)).T).max())


def _select(found: list[Encounter], made: list[dict], rule: str) -> tuple[list[dict], dict[str, int]]:
    """The cases kept under ``rule`` (of :data:`RULES`), in time order, and the skipped by reason."""
    cases, skipped, starts = [], {}, {}
    separate = f"own vessel already in a case starting less than {SEPARATE_S // 60} min apart"
    off_land = ("the straight line to the destination crosses land" if rule == "land" else
                "the straight line to the destination leaves the water the vessel sailed")
    for enc, sc in zip(found, made):
        if any(abs(enc.t0 - t) < SEPARATE_S for t in starts.get(enc.own, [])):
            why = separate
        elif "skip" in sc:
            why = sc["skip"]
        elif not sc["rules"][rule]:
            why = off_land
        else:
            starts.setdefault(enc.own, []).append(enc.t0)
            cases.append({k: v for k, v in sc.items() if k != "rules"})
            continue
        skipped[why] = skipped.get(why, 0) + 1
    return cases, skipped


def family(path, name: str, ais_name: str | None = None, land: str | None = "coastline", order: str | None = None,
           window: ais_csv.Window = ais_csv.Window()) -> tuple[dict, dict]:
    """The family of a recording's encounters, and counts of what was found and kept.

    Args:
        path: the AIS file.
        name: the family's name.
        ais_name: how the scenarios name the file (default: its path as given).
        land: ``"coastline"``: straight lines kept at sea on the coastline's mask, cases with land;
            None: the sailed-water rule, cases without land (see the module docstring).
        order, window: how the file is read (:func:`shipstudy.sim.ais.read`).

    Returns:
        ``(family mapping, counts)``: the family in the format of
        :mod:`shipstudy.evaluation.families` (``cases:``), and ``{"reports", "dropped",
        "encounters", "kept", "skipped": {reason: n}, "rules": {rule: cases it keeps}}``.
    """
    rec = ais.read(path, order, window)
    frame = geo.Frame.centred_on(rec.reports["lat"], rec.reports["lon"])
    tracks = ais.tracks(rec, frame)
    found = find(tracks)
    index = _Index(tracks)
    made = [scenario(enc, tracks, frame, ais_name or str(path), land, index) for enc in found]
    kept = {rule: _select(found, made, rule) for rule in RULES}
    cases, skipped = kept["land" if land else "water"]
    for case in cases if land else []:  # build (and keep) the land each case sails on
        L.coastline(frame, L.reach_box(*_start_speed(case, frame), MAX_STEPS))
    doc = {"family": name,
           "description": (f"Real close-quarters situations of {Path(path).name}: own ship in the place of one "
                           f"of two vessels whose straight-line CPA fell below {CPA_BELOW_M:g} m within "
                           f"{TCPA_WITHIN_S / 60:g} min, every other vessel around replayed from the recording"
                           + ("; land from the OpenStreetMap coastline" if land else "; no land")),
           "thesis": "added by this study: real traffic (AIS)",
           "cases": cases}
    counts = {"reports": len(rec.reports), "dropped": rec.dropped, "outside": rec.outside, "fields": rec.fields,
              "encounters": len(found), "kept": len(cases), "skipped": skipped,
              "rules": {rule: len(c) for rule, (c, _) in kept.items()},
              "both": len({c["name"] for c in kept["land"][0]} & {c["name"] for c in kept["water"][0]}),
              "describe": ais.describe(rec)}
    return doc, counts


def _start_speed(case: dict, frame: geo.Frame) -> tuple[np.ndarray, float]:
    x, y = frame.to_local(*case["agent"]["position"])
    return np.array([float(x), float(y)]), float(case["agent"]["speed"])
