"""COLREGs encounters found in recorded tracks and judged by rules 13-17 (thesis §5.3, §5.4).

The thesis shows its agent in the classic encounters (§5.3.1, fig. 5.5), judged by eye, and says
that it does not strictly follow COLREGs but takes more efficient paths (§5.4, §6.1); it applies
no rules to its tracks. This module judges the encounters by the rules, from the tracks alone
(pure functions over arrays):

1. **When** does an encounter start? At the first moment the other ship is a *risk of
   collision*: its straight-line closest approach is nearer than :data:`RISK_DCPA_M` and comes
   within :data:`RISK_TCPA_S` from now (rule 7 judged by CPA, as the D_CPA feature does).
2. **What** is it? Classified at that moment by the sector definitions of rules 13-15:

   ====================  =====================================================================
   type                  definition (relative bearings positive to starboard, see :mod:`geo`)
   ====================  =====================================================================
   ``overtaking``        own ship comes up from more than 22.5 deg abaft the other's beam:
                         the bearing of own ship seen from the other exceeds 112.5 deg (r. 13)
   ``overtaken``         the other comes up from more than 22.5 deg abaft own beam (r. 13)
   ``head-on``           courses reciprocal within :data:`HEAD_ON_TOLERANCE_DEG` (rule 14)
   ``crossing-give-way`` any other crossing with the other on own starboard side (r. 15, 16)
   ``crossing-stand-on`` any other crossing with the other on own port side (rule 15, 17)
   ``stationary``        the other is not under way (speed below :data:`STATIONARY_SPEED`)
   ====================  =====================================================================

3. **How** did it end? At the closest approach: the side of own ship on which the other passed
   (``port`` for a port-to-port pass), whether own ship acted (a course change of at least
   :data:`ACTION_TURN_DEG`, rule 16's "substantial action") and to which side, whether the
   give-way ship acted, and whether own ship crossed ahead of the other's bow.

Compliance (``compliant``) is judged as follows; ``None`` where the rules ask nothing of own ship:

* head-on: the ships passed port to port (rule 14: both alter to starboard);
* crossing, give-way: own ship acted and did not cross ahead of the other (rules 15, 16);
* crossing, stand-on: own ship did not turn to port for a ship on her port side (rule 17(c));
* overtaking: own ship kept out of the way, never nearer than :data:`KEEP_CLEAR_M` (rule 13);
* overtaken, stationary: ``None``.

A collision makes any encounter non-compliant. An encounter still unresolved when the episode
ends (own ship arrived, or collided with another ship, before the closest approach) is not
judged (``None``).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from shipstudy import features
from shipstudy.geo import bearing, wrap_relative
from shipstudy.sim import dynamics
from shipstudy.sim.episode import Track

HEAD_ON_TOLERANCE_DEG = 6.0
"""Courses within this of reciprocal make a head-on encounter (rule 14's "nearly reciprocal") [deg]."""
ABAFT_BEAM_DEG = 112.5
"""Relative bearing beyond which a ship is more than 22.5 deg abaft the beam (rule 13) [deg]."""
RISK_DCPA_M = 1000.0
"""A ship whose straight-line closest approach is nearer than this is a risk of collision [m]."""
RISK_TCPA_S = features.TCPA_HORIZON
"""... provided the closest approach comes within this time from now [s] (900 s, as D_CPA)."""
ACTION_TURN_DEG = 10.0
"""A course change at least this large counts as an action to avoid (rule 16 "substantial") [deg]."""
KEEP_CLEAR_M = 300.0
"""An overtaking ship passing nearer than this (two ship lengths) did not keep out of the way [m]."""
STATIONARY_SPEED = 0.1
"""Ships slower than this are not under way [m/s]."""

ENCOUNTER_TYPES = ("head-on", "crossing-give-way", "crossing-stand-on", "overtaking", "overtaken",
                   "stationary")
"""The encounter types, in the order tables list them."""
GIVE_WAY = {"head-on": "both", "crossing-give-way": "own", "crossing-stand-on": "other",
            "overtaking": "own", "overtaken": "other", "stationary": "own"}
"""Which ship must keep out of the way in each type (rules 13-15; both turn in head-on)."""


def relative_bearing(from_pos, from_heading, to_pos):
    """Bearing of ``to_pos`` seen from a ship at ``from_pos`` on ``from_heading``.

    Args:
        from_pos, to_pos: positions ``(..., 2)`` [m]; from_heading: ``(...)`` [deg].

    Returns:
        ``(...)`` relative bearing [deg in (-180, 180]], positive to starboard.
    """
    delta = np.asarray(to_pos, float) - np.asarray(from_pos, float)
    return wrap_relative(bearing(delta[..., 0], delta[..., 1]) - np.asarray(from_heading, float))


def classify(own_pos, own_heading, other_pos, other_heading, other_speed=1.0):
    """COLREGs type of the encounter between own ship and another, by the sectors of rules 13-15.

    Args:
        own_pos, other_pos: ``(..., 2)`` [m]; own_heading, other_heading: ``(...)`` [deg];
        other_speed: ``(...)`` [m/s] (only used to tell a stationary ship).

    Returns:
        One of :data:`ENCOUNTER_TYPES` (a ``str`` for single ships, else an array of ``str``).
    """
    seen_from_own = relative_bearing(own_pos, own_heading, other_pos)
    seen_from_other = relative_bearing(other_pos, other_heading, own_pos)
    off_reciprocal = wrap_relative(np.asarray(other_heading, float) - np.asarray(own_heading, float)
                                   - 180.0)
    kind = np.select(
        [np.asarray(other_speed) < STATIONARY_SPEED,
         np.abs(seen_from_other) > ABAFT_BEAM_DEG,
         np.abs(seen_from_own) > ABAFT_BEAM_DEG,
         np.abs(off_reciprocal) <= HEAD_ON_TOLERANCE_DEG,
         seen_from_own > 0.0],
        ["stationary", "overtaking", "overtaken", "head-on", "crossing-give-way"],
        "crossing-stand-on",
    )
    return str(kind) if kind.ndim == 0 else kind


@dataclass
class Encounter:
    """One other ship met during an episode, and how own ship handled her."""

    ship: int
    """Index of the other ship in the scenario's ``vessels``."""
    type: str
    """One of :data:`ENCOUNTER_TYPES`, at the encounter's start."""
    onset_s: float
    """When the other first became a risk of collision [s from the episode start]."""
    cpa_s: float
    """When the two were nearest [s]."""
    distance_m: float
    """Their smallest distance [m]."""
    resolved: bool
    """The closest approach came before the episode ended (or was a collision with this ship);
    an unresolved encounter (the episode ended first, by arrival or another collision) is not judged."""
    passed: str
    """Side of own ship on which the other passed at the closest approach: ``port``/``starboard``."""
    own_acted: bool
    """Own ship changed course by at least :data:`ACTION_TURN_DEG` between onset and CPA."""
    own_action_side: str | None
    """Direction of own ship's first such course change (``port``/``starboard``), None if none."""
    give_way_acted: bool | None
    """Whether the ship that must keep out of the way changed course (own ship's or the other's)."""
    crossed_ahead: bool | None
    """Own ship crossed the other's course line ahead of her bow (None for a stationary ship)."""
    compliant: bool | None
    """Judged as the module docstring says; None where the rules ask nothing of own ship."""

    def to_dict(self) -> dict:
        return asdict(self)


def course_change(heading, start: int, stop: int) -> tuple[bool, str | None]:
    """Whether a heading track turned by :data:`ACTION_TURN_DEG` in ``[start, stop]`` and which way.

    Args:
        heading: ``(T,)`` headings [deg]; start, stop: step indices (inclusive).

    Returns:
        ``(acted, side)``: side ``starboard``/``port`` of the first change beyond the threshold.
    """
    window = np.asarray(heading, float)[start:stop + 1]
    change = wrap_relative(window - window[0])
    beyond = np.flatnonzero(np.abs(change) >= ACTION_TURN_DEG)
    if beyond.size == 0:
        return False, None
    return True, "starboard" if change[beyond[0]] > 0 else "port"


def crossed_ahead(own_pos, other_pos, other_heading) -> bool:
    """Whether own ship crossed the other's course line ahead of her (in front of her bow).

    The other's course line at each step is the line through her on her heading; own ship crosses
    it when the side on which she lies changes between two steps; it is *ahead* when own ship is
    then in front of the other's beam.

    Args:
        own_pos: ``(T, 2)``; other_pos: ``(T, 2)`` [m]; other_heading: ``(T,)`` [deg].
    """
    rel = np.asarray(own_pos, float) - np.asarray(other_pos, float)
    h = np.radians(np.asarray(other_heading, float))
    along = rel[:, 0] * np.sin(h) + rel[:, 1] * np.cos(h)  # ahead of the other's bow
    across = rel[:, 0] * np.cos(h) - rel[:, 1] * np.sin(h)  # to the other's starboard
    sides = np.sign(across)
    crossing = np.flatnonzero((sides[1:] * sides[:-1] < 0) | ((sides[1:] == 0) & (sides[:-1] != 0)))
    return bool(np.any(along[crossing + 1] > 0))


def _onset(track: Track, k: int) -> int | None:
    """First step at which ship ``k`` is a risk of collision (see the module docstring), or None."""
    dcpa, tcpa = features.cpa(track.own_pos, track.own_heading, track.own_speed,
                              track.others_pos[:, k], track.others_heading[:, k],
                              track.others_speed[:, k])
    risk = np.flatnonzero((dcpa < RISK_DCPA_M) & (tcpa > 0.0) & (tcpa <= RISK_TCPA_S))
    return int(risk[0]) if risk.size else None


def _judge(kind: str, distance: float, passed: str, acted: bool, side: str | None,
           ahead: bool | None) -> bool | None:
    if distance < dynamics.COLLISION_DISTANCE:
        return False
    if kind == "head-on":
        return passed == "port"
    if kind == "crossing-give-way":
        return acted and not ahead
    if kind == "crossing-stand-on":
        return side != "port"
    if kind == "overtaking":
        return distance >= KEEP_CLEAR_M
    return None


def encounter_with(track: Track, k: int) -> Encounter | None:
    """The encounter with other ship ``k`` in a track, or None if she was never a risk of collision."""
    start = _onset(track, k)
    if start is None:
        return None
    kind = classify(track.own_pos[start], track.own_heading[start], track.others_pos[start, k],
                    track.others_heading[start, k], track.others_speed[start, k])
    dist = np.hypot(*(track.others_pos[:, k] - track.own_pos).T)
    cpa = start + int(np.argmin(dist[start:]))
    passed = "starboard" if relative_bearing(track.own_pos[cpa], track.own_heading[cpa],
                                             track.others_pos[cpa, k]) > 0 else "port"
    acted, side = course_change(track.own_heading, start, cpa)
    other_acted, _ = course_change(track.others_heading[:, k], start, cpa)
    give_way_acted = {"own": acted, "other": other_acted, "both": acted and other_acted}[GIVE_WAY[kind]]
    ahead = None if kind == "stationary" else crossed_ahead(
        track.own_pos[start:], track.others_pos[start:, k], track.others_heading[start:, k])
    resolved = bool(cpa < len(dist) - 1 or dist[cpa] < dynamics.COLLISION_DISTANCE)
    return Encounter(k, kind, start * track.dt, cpa * track.dt, float(dist[cpa]), resolved, passed,
                     acted, side, give_way_acted, ahead,
                     _judge(kind, float(dist[cpa]), passed, acted, side, ahead) if resolved else None)


def encounters(track: Track) -> list[Encounter]:
    """Every encounter of an episode: one per other ship that became a risk of collision."""
    found = (encounter_with(track, k) for k in range(track.others_pos.shape[1]) if track.valid[k])
    return [e for e in found if e is not None]
