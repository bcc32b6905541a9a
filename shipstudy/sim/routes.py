"""Routes and what a ship perceives of its waters: waypoints, their switch rule, the navigation modes.

A departure from the thesis (whose destination angle, eq. 4.1, is measured to one destination
tens of kilometres ahead, and whose features cannot see a channel's edges): a ship in a channel
navigates by a **route**, a list of waypoints whose last one is the destination.

* **The destination angle** is measured to the *active* waypoint.
* **The switch rule**: the active waypoint ``k`` (not the last) is passed when the ship crosses
  the line perpendicular to its leg (from waypoint ``k - 1``, or the ship's start, to ``k``) that
  lies :data:`SWITCH_AHEAD_M` before the waypoint, or half the leg before it when the leg is
  shorter than twice that (a wheel-over point: the ship turns for the next leg before reaching the
  corner). One waypoint is passed per second at most. The last waypoint is never passed: the ship
  arrives there (within ``dynamics.ARRIVAL_RADIUS``).
* **A channel's centreline route** (:func:`centreline_route`): waypoints every
  :data:`ROUTE_SPACING_M` along the straight line between the centres of a map's west and east cuts
  (the map file's ``route``, taken from the chart polygon by :mod:`shipstudy.sim.charts`; the
  Eurogeul's edges run parallel to it, 1199-1200 m apart except at the side basin), from the first
  one ahead of the start to the destination. With a waypoint 2-4 km ahead, the destination angle
  tells a ship 300 m off the centreline that it is off by 4-9 deg; a destination 40 km ahead says
  0.4 deg.

A :class:`Navigation` says what the features of a situation are made of: the thesis's (no route,
no edges), routes only, or routes and the channel's edge in the D_CPA trace
(:mod:`shipstudy.features`). :data:`NAVIGATIONS` names them; the profile's ``navigation`` picks one
for the whole study (students, demonstrations, agents and evaluation perceive alike).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from shipstudy.errors import InputError

SWITCH_AHEAD_M = 2000.0
"""A waypoint is passed this far before it, along its leg [m] (half the leg when that is shorter)."""
ROUTE_SPACING_M = 2000.0
"""Spacing of a centreline route's waypoints [m].

Both were chosen on the school's best student's Rotterdam runs (episode outcomes, variants of
seed 1, not the evaluation's seed 0): with waypoints every 1 km passed 1 km before, the pull
back to the centreline turned the student into the group's middle ship while overtaking
(21 of 30 completed); every 2 km passed 2 km before, 27 of 30."""


@dataclass(frozen=True)
class Navigation:
    """What a ship's features are measured against (see the module docstring)."""

    name: str
    routes: bool
    """The destination angle is measured to the active waypoint of the scenario's route (if any)."""
    channel_edges: bool
    """The channel's edge enters the D_CPA trace as an obstacle (:func:`shipstudy.features.edge_run`)."""


NAVIGATIONS = {
    "thesis": Navigation("thesis", routes=False, channel_edges=False),
    "routes": Navigation("routes", routes=True, channel_edges=False),
    "channel": Navigation("channel", routes=True, channel_edges=True),
}
"""The navigation modes: the thesis's features; routes only; routes and the channel-aware trace."""
DEFAULT = "channel"
"""The study's navigation mode."""


def navigation(name: str | Navigation = DEFAULT) -> Navigation:
    """The :class:`Navigation` called ``name`` (one of :data:`NAVIGATIONS`).

    Raises:
        InputError: an unknown name.
    """
    if isinstance(name, Navigation):
        return name
    try:
        return NAVIGATIONS[name]
    except KeyError:
        raise InputError(f"unknown navigation {name!r}: choose one of {', '.join(NAVIGATIONS)}") from None


def with_start(start, route) -> np.ndarray:
    """The waypoints ``(n + 1, 2)`` [m] of a route ``(n, 2)`` preceded by the ship's start ``(2,)``."""
    return np.concatenate([np.asarray(start, float)[None], np.asarray(route, float).reshape(-1, 2)])


def switch_lines(waypoints: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Where each waypoint is passed: leg directions and switch distances of ``waypoints`` ``(..., m, 2)``.

    Args:
        waypoints: the start then the route (:func:`with_start`), NaN-padded at the end.

    Returns:
        ``(unit (..., m, 2), ahead (..., m))``: the unit vector of the leg ending at each waypoint
        and the distance before the waypoint at which it is passed [m]; row 0 (the start) is NaN.
    """
    w = np.asarray(waypoints, float)
    leg = np.full_like(w, np.nan)
    leg[..., 1:, :] = w[..., 1:, :] - w[..., :-1, :]
    length = np.hypot(leg[..., 0], leg[..., 1])
    with np.errstate(invalid="ignore", divide="ignore"):
        unit = leg / length[..., None]
    return unit, np.minimum(SWITCH_AHEAD_M, 0.5 * length)


def advance(waypoints: np.ndarray, active: np.ndarray, pos: np.ndarray) -> np.ndarray:
    """The active waypoints after the ships moved to ``pos``: each passes at most one (the switch rule).

    Args:
        waypoints: ``(B, m, 2)`` [m], the start then the route, NaN-padded.
        active: ``(B,)`` int, index of each ship's active waypoint (``>= 1``).
        pos: ``(B, 2)`` [m] the ships' positions now.

    Returns:
        ``(B,)`` int, the new active indices.
    """
    b = np.arange(len(active))
    last = np.sum(~np.isnan(waypoints[..., 0]), axis=1) - 1
    k = np.minimum(active, last)
    leg = waypoints[b, k] - waypoints[b, k - 1]
    length = np.hypot(leg[:, 0], leg[:, 1])
    ahead = np.minimum(SWITCH_AHEAD_M, 0.5 * length)
    progress = np.sum((pos - waypoints[b, k]) * leg, axis=1) / np.where(length > 0, length, 1.0)
    passed = (k < last) & (progress >= -ahead)
    return k + passed


def replay(waypoints: np.ndarray, track: np.ndarray) -> np.ndarray:
    """The active waypoint at every moment of a logged track (the switch rule, second by second).

    As in the simulator (:func:`shipstudy.sim.world.step`), the rule is applied at every moment,
    the first included, so the waypoint active at moment ``t`` is the one after position ``t``.

    Args:
        waypoints: ``(m, 2)`` [m], the start then the route.
        track: ``(T, 2)`` [m], positions in time order.

    Returns:
        ``(T,)`` int, the index into ``waypoints`` of the waypoint active at each moment.
    """
    w = np.asarray(waypoints, float)
    unit, ahead = switch_lines(w)
    last = len(w) - 1
    track = np.asarray(track, float)
    out = np.empty(len(track), int)
    k = 1
    for t in range(len(track)):  # the scalar form of :func:`advance`, at every moment
        if k < last:
            dx, dy = track[t, 0] - w[k, 0], track[t, 1] - w[k, 1]
            if dx * unit[k, 0] + dy * unit[k, 1] >= -ahead[k]:
                k += 1
        out[t] = k
    return out


def centreline_route(west, east, start, destination, spacing: float = ROUTE_SPACING_M) -> np.ndarray:
    """Waypoints ``(n, 2)`` [m] every ``spacing`` along the line ``west -> east`` from ahead of
    ``start`` to ``destination``, which ends the route.

    A waypoint is kept when it lies more than :data:`SWITCH_AHEAD_M` ahead of the start and before
    the destination, both measured along the line (the ship is bound for the first kept one);
    ships sail from west to east. Points are on the line; the destination is kept as given.
    """
    west, east = np.asarray(west, float), np.asarray(east, float)
    axis = (east - west) / np.hypot(*(east - west))
    s0 = float((np.asarray(start, float) - west) @ axis)
    s1 = float((np.asarray(destination, float) - west) @ axis)
    along = np.arange(np.ceil((s0 + SWITCH_AHEAD_M) / spacing) * spacing, s1, spacing)
    along = along[along < s1 - 0.5 * spacing]
    return np.concatenate([west + along[:, None] * axis, np.asarray(destination, float)[None]])


def check_route(route, where: str, source: str, channel: np.ndarray | None = None) -> np.ndarray:
    """A route ``(n, 2)`` [m], checked: at least one point, each a finite pair, inside ``channel``.

    Raises:
        InputError: naming ``source`` and ``where`` (the key) and what is wrong, in one line.
    """
    from shipstudy.geo import points_in_polygon

    pts = np.asarray(route, float)
    if pts.ndim != 2 or pts.shape[0] < 1 or pts.shape[1] != 2:
        raise InputError(f"{source}: {where} needs at least one point [x, y], got {pts.shape[0] if pts.ndim else 0}")
    if not np.isfinite(pts).all():
        raise InputError(f"{source}: {where} holds a point that is not finite")
    if channel is not None:
        outside = np.flatnonzero(~points_in_polygon(pts, channel))
        if len(outside):
            i = int(outside[0])
            raise InputError(f"{source}: {where}[{i}] = ({pts[i, 0]:.0f}, {pts[i, 1]:.0f}) m lies outside "
                             f"the channel ({len(outside)} of {len(pts)} points do)")
    return pts
