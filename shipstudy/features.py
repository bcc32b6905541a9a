"""The four navigation features of the thesis (§3.3, §4.2.1), vectorised over ships and situations.

* rudder angle: read from the ship (see :mod:`shipstudy.sim.dynamics`);
* destination angle (thesis eq. 4.1): the bearing of the destination relative to the heading;
* D_CPA: the smallest distance at closest point of approach over all other ships, with the time
  of closest approach limited to ``[0, TCPA_HORIZON]`` and the result capped at ``DCPA_CAP``;
* max-D_CPA angle: the safest relative heading in a ±20° fan, from the D_CPA trace over that fan.

**In a channel** (a departure from the thesis, whose features cannot see the channel's edges) the
edge enters the D_CPA trace as an obstacle: on each relative heading of the trace, the value is
the smaller of the ships' D_CPA and the **run to the edge**, the distance the ship would sail on
that heading before leaving the channel polygon (:func:`edge_run`, ``DCPA_CAP`` at most; outside
the channel, 0 on a heading that does not lead back in). A heading that leaves the channel
within a minute (556 m at 9.26 m/s) thus reads as a pass at that range, one that leaves within
16 s as a collision (150 m); a heading along the channel reads as open water. So the D_CPA
feature (the trace at relative heading 0) warns of an edge ahead as of a ship, and the max-D_CPA
angle points to a heading that is safe from both. With no channel (``channel=None``) every
feature is the thesis's, unchanged.

Positions are ``(..., 2)`` in the local frame [m], headings in degrees clockwise from north,
speeds in m/s, relative angles positive to starboard (see :mod:`shipstudy.geo`). Every function
broadcasts over leading axes; the other ships sit on the last axis (``(..., n_ships)``).

Three implementations, one arithmetic: the batched NumPy functions here are the readable
reference; :func:`observe_reference` (plain Python, one ship at a time) is the test oracle; the
compiled scalar kernel :mod:`shipstudy.features_compiled` is what the fast callers run (its
:func:`~shipstudy.features_compiled.observe_fast` is :func:`observe` compiled, the same arguments and
values). ``tests/test_features_compiled.py`` holds all three to the same max-D_CPA angles and states.
"""

from __future__ import annotations

import numpy as np

from shipstudy.geo import bearing, heading_vector, points_in_polygon, wrap_relative

TCPA_HORIZON = 900.0
"""Largest time of closest approach considered by the D_CPA feature [s]."""
DCPA_CAP = 4200.0
"""D_CPA feature cap, also its value with no ships around [m]."""
TRACE_ANGLES = np.arange(-20.0, 21.0, 1.0)
"""Relative headings of the D_CPA trace [deg], positive to starboard (41 values)."""
MAX_DCPA_SHARE = 0.8
"""Local maxima of the trace below this share of the highest one are dropped."""


def cpa(own_pos, own_heading, own_speed, other_pos, other_heading, other_speed):
    """Closest point of approach between two ships on straight courses (closed form).

    Args:
        own_pos, other_pos: positions ``(..., 2)`` [m].
        own_heading, other_heading: headings [deg clockwise from north].
        own_speed, other_speed: speeds [m/s].

    Returns:
        ``(dcpa_m, tcpa_s)``: distance at closest approach [m] and its time [s] from now,
        unclipped (negative when the closest point is already past). With zero relative
        speed, TCPA is 0 and DCPA the current distance.
    """
    rel_p = np.asarray(other_pos, float) - np.asarray(own_pos, float)
    rel_v = heading_vector(other_heading, other_speed) - heading_vector(own_heading, own_speed)
    return _cpa_from_relative(rel_p, rel_v)


def _cpa_from_relative(rel_p: np.ndarray, rel_v: np.ndarray, t_max: float | None = None):
    vv = np.sum(rel_v * rel_v, axis=-1)
    moving = vv > 1e-12
    tcpa = np.where(moving, -np.sum(rel_p * rel_v, axis=-1) / np.where(moving, vv, 1.0), 0.0)
    t = tcpa if t_max is None else np.clip(tcpa, 0.0, t_max)
    closest = rel_p + rel_v * t[..., None]
    return np.sqrt(np.sum(closest * closest, axis=-1)), tcpa


def dcpa_feature(own_pos, own_heading, own_speed, others_pos, others_heading, others_speed, valid=None):
    """The D_CPA feature: smallest DCPA over the other ships, TCPA limited to [0, 900] s, capped.

    Args:
        own_pos: ``(..., 2)`` [m]; own_heading, own_speed: ``(...)``.
        others_pos: ``(..., n_ships, 2)`` [m]; others_heading, others_speed: ``(..., n_ships)``.
        valid: optional boolean ``(..., n_ships)``; ships marked False are ignored (padding).

    Returns:
        ``(...)`` D_CPA feature [m], in ``[0, DCPA_CAP]`` (``DCPA_CAP`` with no ships).
    """
    own_v = heading_vector(own_heading, own_speed)[..., None, :]
    rel_p = np.asarray(others_pos, float) - np.asarray(own_pos, float)[..., None, :]
    rel_v = heading_vector(others_heading, others_speed) - own_v
    d, _ = _cpa_from_relative(rel_p, rel_v, TCPA_HORIZON)
    if valid is not None:
        d = np.where(valid, d, DCPA_CAP)
    if d.shape[-1] == 0:
        return np.full(d.shape[:-1], DCPA_CAP)
    return np.minimum(d.min(axis=-1), DCPA_CAP)


def destination_angle(own_pos, own_heading, destination):
    """Destination angle (thesis eq. 4.1) [deg in (-180, 180]], positive when it lies to starboard."""
    delta = np.asarray(destination, float) - np.asarray(own_pos, float)
    return wrap_relative(bearing(delta[..., 0], delta[..., 1]) - np.asarray(own_heading, float))


def edge_run(own_pos, heading, channel) -> np.ndarray:
    """The run to the channel's edge: how far a ship sails on ``heading`` before leaving the polygon.

    The first crossing of the ray from ``own_pos`` on ``heading`` with the polygon's boundary
    (an edge met exactly at a vertex counts once, the nearer crossing wins).

    Args:
        own_pos: ``(..., 2)`` [m].
        heading: ``(...)`` [deg clockwise from north]; broadcast with ``own_pos``'s leading axes.
        channel: polygon ``(m, 2)`` [m], vertices in order (not closed).

    Returns:
        ``(...)`` distance [m] in ``[0, DCPA_CAP]``, ``DCPA_CAP`` when the ray meets no edge within
        that range. A ship outside the polygon gets ``DCPA_CAP`` on a heading that leads back in
        within that range and 0 on one that does not (it has left: as unsafe as a collision).
    """
    poly = np.asarray(channel, float)
    pos = np.asarray(own_pos, float)
    u = heading_vector(heading)  # (..., 2)
    shape = np.broadcast_shapes(pos.shape[:-1], u.shape[:-1])
    pos, u = np.broadcast_to(pos, shape + (2,)), np.broadcast_to(u, shape + (2,))
    a = poly - pos[..., None, :]  # (..., m, 2): vertices relative to the ship
    e = np.roll(poly, -1, axis=0) - poly  # (m, 2): the polygon's sides
    ux, uy = u[..., None, 0], u[..., None, 1]
    denom = ux * e[:, 1] - uy * e[:, 0]
    safe = np.where(np.abs(denom) > 1e-12, denom, 1.0)
    run = (a[..., 0] * e[:, 1] - a[..., 1] * e[:, 0]) / safe  # along the ray
    side = (a[..., 0] * uy - a[..., 1] * ux) / safe  # along the side, 0..1 on it
    hit = (np.abs(denom) > 1e-12) & (side >= 0.0) & (side <= 1.0) & (run >= 0.0)
    first = np.where(hit, run, np.inf).min(axis=-1)
    back_in = np.where(first <= DCPA_CAP, DCPA_CAP, 0.0)  # outside: a heading back in is safe
    return np.where(points_in_polygon(pos, poly), np.minimum(first, DCPA_CAP), back_in)


def edge_trace(own_pos, own_heading, channel) -> np.ndarray:
    """:func:`edge_run` on the trace's relative headings, ``(..., 41)`` [m]."""
    headings = np.asarray(own_heading, float)[..., None] + TRACE_ANGLES
    return edge_run(np.asarray(own_pos, float)[..., None, :], headings, channel)


def dcpa_trace(own_pos, own_heading, own_speed, others_pos, others_heading, others_speed, valid=None,
               channel=None):
    """The D_CPA feature for own relative headings -20...+20 deg (1 deg steps, 41 values).

    Args: as :func:`dcpa_feature`, and ``channel``: a polygon ``(m, 2)`` [m] shared by every
        situation, whose edge enters the trace (:func:`edge_trace`), or None (open water).

    Returns:
        ``(angles_deg, dcpa_m)``: ``angles_deg`` is :data:`TRACE_ANGLES` ``(41,)`` and ``dcpa_m``
        has shape ``(..., 41)``.
    """
    headings = np.asarray(own_heading, float)[..., None] + TRACE_ANGLES  # (..., 41)
    d = dcpa_feature(
        np.asarray(own_pos, float)[..., None, :],
        headings,
        np.asarray(own_speed, float)[..., None],
        np.asarray(others_pos, float)[..., None, :, :],
        np.asarray(others_heading, float)[..., None, :],
        np.asarray(others_speed, float)[..., None, :],
        None if valid is None else np.asarray(valid)[..., None, :],
    )
    if channel is not None:
        d = np.minimum(d, edge_trace(own_pos, own_heading, channel))
    return TRACE_ANGLES.copy(), d


def max_dcpa_angle(angles_deg, dcpa_m):
    """The safest relative heading of a D_CPA trace (thesis §4.2.1).

    Local maxima of the trace are found (end points count, and every point of a plateau counts,
    so a flat trace gives 0 deg); those below 0.8 x the highest are dropped; the one nearest
    0 deg is taken, starboard winning a tie (COLREGs favour turns to starboard).

    Args:
        angles_deg: ``(n_angles,)`` increasing relative headings [deg].
        dcpa_m: ``(..., n_angles)`` trace values [m].

    Returns:
        ``(...)`` chosen relative heading [deg]; a float for a single trace.
    """
    angles = np.asarray(angles_deg, float)
    d = np.asarray(dcpa_m, float)
    pad = np.full(d.shape[:-1] + (1,), -np.inf)
    left = np.concatenate([pad, d[..., :-1]], axis=-1)
    right = np.concatenate([d[..., 1:], pad], axis=-1)
    is_peak = (d >= left) & (d >= right) & (d >= MAX_DCPA_SHARE * d.max(axis=-1, keepdims=True))
    # Nearest to 0 deg; a tiny bonus for starboard breaks ties.
    cost = np.where(is_peak, np.abs(angles) - 1e-6 * (angles > 0), np.inf)
    out = angles[np.argmin(cost, axis=-1)]
    return float(out) if out.ndim == 0 else out


def observe(rudder, own_pos, own_heading, own_speed, destination, others_pos, others_heading,
            others_speed, valid=None, channel=None) -> np.ndarray:
    """The four features of situations, ``(..., 4)``: rudder, destination angle, D_CPA, max-D_CPA angle.

    The D_CPA feature is the trace's value at relative heading 0, so one trace gives both; with a
    ``channel`` polygon its edge enters the trace (:func:`dcpa_trace`). ``destination`` is the
    point the destination angle is measured to (the active waypoint of a route).
    :func:`shipstudy.features_compiled.observe_fast` computes the same, compiled and without temporaries.
    """
    angles, trace = dcpa_trace(own_pos, own_heading, own_speed, others_pos, others_heading,
                               others_speed, valid, channel)
    dcpa = trace[..., int(np.flatnonzero(angles == 0.0)[0])]
    return np.stack(
        np.broadcast_arrays(
            np.asarray(rudder, float),
            destination_angle(own_pos, own_heading, destination),
            dcpa,
            max_dcpa_angle(angles, trace),
        ),
        axis=-1,
    )


def observe_reference(rudder: float, own_pos, own_heading: float, own_speed: float, destination,
                      others: list[tuple[tuple[float, float], float, float]],
                      channel=None) -> tuple[float, ...]:
    """The four features of one situation, in plain Python (``math``), one ship at a time.

    The readable per-ship reference that :func:`observe` and the compiled kernel
    (:mod:`shipstudy.features_compiled`) are tested and benchmarked against. ``others`` is a list of
    ``((x, y), heading_deg, speed)``; ``channel`` a list of polygon vertices ``(x, y)`` or None.
    """
    import math

    def velocity(h, v):
        return v * math.sin(math.radians(h)), v * math.cos(math.radians(h))

    def d_cpa(heading):
        best = DCPA_CAP
        ovx, ovy = velocity(heading, own_speed)
        for (x, y), h, v in others:
            px, py = x - own_pos[0], y - own_pos[1]
            vx, vy = velocity(h, v)
            vx, vy = vx - ovx, vy - ovy
            vv = vx * vx + vy * vy
            t = 0.0 if vv <= 1e-12 else min(max(-(px * vx + py * vy) / vv, 0.0), TCPA_HORIZON)
            best = min(best, math.hypot(px + vx * t, py + vy * t))
        return min(best, run_to_edge(heading)) if channel is not None else best

    def inside():
        x, y, count = own_pos[0], own_pos[1], 0
        for (x1, y1), (x2, y2) in zip(channel, channel[1:] + channel[:1]):
            if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
                count += 1
        return count % 2 == 1

    def run_to_edge(heading):
        ux, uy = velocity(heading, 1.0)
        best = math.inf
        for (x1, y1), (x2, y2) in zip(channel, channel[1:] + channel[:1]):
            ax, ay, ex, ey = x1 - own_pos[0], y1 - own_pos[1], x2 - x1, y2 - y1
            denom = ux * ey - uy * ex
            if abs(denom) > 1e-12:
                run, side = (ax * ey - ay * ex) / denom, (ax * uy - ay * ux) / denom
                if 0.0 <= side <= 1.0 and run >= 0.0:
                    best = min(best, run)
        if inside():
            return min(best, DCPA_CAP)
        return DCPA_CAP if best <= DCPA_CAP else 0.0

    channel = None if channel is None else [tuple(map(float, p)) for p in channel]
    trace = [d_cpa(own_heading + a) for a in TRACE_ANGLES]
    top = max(trace)
    peaks = [a for i, a in enumerate(TRACE_ANGLES)
             if (i == 0 or trace[i] >= trace[i - 1]) and (i == len(trace) - 1 or trace[i] >= trace[i + 1])
             and trace[i] >= MAX_DCPA_SHARE * top]
    chosen = min(peaks, key=lambda a: (abs(a), -a))
    dx, dy = destination[0] - own_pos[0], destination[1] - own_pos[1]
    dest = (math.degrees(math.atan2(dx, dy)) - own_heading) % 360.0
    dest = dest - 360.0 if dest > 180.0 else dest
    return float(rudder), dest, trace[len(trace) // 2], float(chosen)
