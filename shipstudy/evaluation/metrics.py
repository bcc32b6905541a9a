"""Metrics of one recorded episode: pure functions over its track (thesis §5.3, §5.4).

==========================  =====================================================================
metric                      definition
==========================  =====================================================================
reached                     own ship came within 250 m of the destination
collided                    another ship came within 150 m
left channel                own ship left the channel polygon (ends the episode, as a collision)
grounded                    own ship ran aground on the scenario's land (ends the episode, as a collision)
min distance [m]            smallest distance to any ship (NaN with no ships)
min D_CPA [m]               smallest D_CPA feature over the episode (TCPA in [0, 900] s; NaN: none)
time [s]                    time to the destination, reached episodes only
path ratio                  path length / straight distance from start to end, reached only
rudder changes / min        moves of the rudder by at least 1 deg from where it was last set
COLREGs                     encounters found and judged by :mod:`shipstudy.evaluation.colregs` (rules 13-17)
==========================  =====================================================================

The track and the episode are :mod:`shipstudy.sim.episode`'s; :func:`episode_record` gathers all
metrics of an episode into the JSON-ready record the evaluation keeps.
"""

from __future__ import annotations

import numpy as np

from shipstudy import features
from shipstudy.evaluation import colregs
from shipstudy.sim.episode import Episode, Track

RUDDER_CHANGE_DEG = 1.0
"""The rudder counts as moved when it is this far from where it was last set [deg]."""


def distances(track: Track) -> np.ndarray:
    """Distance from own ship to each other ship ``(T, n)`` [m]; ``inf`` for padding slots."""
    d = np.hypot(*np.moveaxis(track.others_pos - track.own_pos[:, None, :], -1, 0))
    return np.where(track.valid[None, :], d, np.inf)


def min_distance(track: Track) -> float:
    """Smallest distance to any other ship over the episode [m]; NaN with no ships."""
    d = distances(track)
    return float(d.min()) if d.size and np.isfinite(d).any() else float("nan")


def min_dcpa(track: Track) -> float:
    """Smallest D_CPA feature over the episode [m] (see :func:`shipstudy.features.dcpa_feature`).

    NaN with no ships (the feature would read its cap, 4200 m, throughout).
    """
    if not track.valid.any():
        return float("nan")
    d = features.dcpa_feature(track.own_pos, track.own_heading, track.own_speed, track.others_pos,
                              track.others_heading, track.others_speed,
                              np.broadcast_to(track.valid, track.others_heading.shape))
    return float(d.min())


def path_length(positions: np.ndarray) -> float:
    """Length of a polyline ``(T, 2)`` [m]."""
    return float(np.hypot(*np.diff(np.asarray(positions, float), axis=0).T).sum())


def path_ratio(positions: np.ndarray) -> float:
    """Path length over the straight distance from its first to its last point (1 = straight).

    Args:
        positions: ``(T, 2)`` [m].

    Returns:
        The ratio, NaN when the two ends are less than 1 m apart.
    """
    straight = float(np.hypot(*(positions[-1] - positions[0])))
    return path_length(positions) / straight if straight >= 1.0 else float("nan")


def rudder_changes(rudder: np.ndarray, threshold: float = RUDDER_CHANGE_DEG) -> int:
    """How many times the rudder ``(T,)`` [deg] was moved: steps at which it is ``threshold`` [deg]
    or more from where it was last moved to (so a slow sweep of 10 deg counts about 10 moves of 1 deg)."""
    count, last = 0, float(rudder[0])
    for r in np.asarray(rudder, float)[1:]:
        if abs(r - last) >= threshold:
            count, last = count + 1, float(r)
    return count


def rudder_changes_per_minute(rudder: np.ndarray, dt: float = 1.0) -> float:
    """Rudder activity: :func:`rudder_changes` per minute of the episode (0 for an empty one)."""
    minutes = (len(rudder) - 1) * dt / 60.0
    return rudder_changes(rudder) / minutes if minutes > 0 else 0.0


def episode_record(episode: Episode, variant: int | None = None) -> dict:
    """All metrics of an episode as a JSON-ready dict (NaN where a metric does not apply)."""
    t = episode.track
    return {
        "scenario": episode.scenario, "variant": variant, "steps": len(t.own_pos) - 1,
        "reached": episode.reached, "collided": episode.collided,
        "left_channel": episode.left_channel, "grounded": episode.grounded, "truncated": episode.truncated,
        "time_to_destination_s": t.duration_s if episode.reached else float("nan"),
        "min_distance_m": min_distance(t), "min_dcpa_m": min_dcpa(t),
        "path_ratio": path_ratio(t.own_pos) if episode.reached else float("nan"),
        "rudder_changes_per_min": rudder_changes_per_minute(t.rudder, t.dt),
        "encounters": [e.to_dict() for e in colregs.encounters(t)],
    }


def success(record: dict) -> bool:
    """An episode record's success: reached the destination with no collision, without leaving the
    channel and without running aground."""
    return (record["reached"] and not record["collided"] and not record["left_channel"]
            and not record.get("grounded", False))
