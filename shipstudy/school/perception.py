"""What a student sees ahead: the four features of many predicted situations, compiled (thesis §4.2.1).

A student scores every candidate rudder command by the features of the situations it predicts
(:mod:`shipstudy.school.students`): for 135 runs, 9 candidates and 3 look-ahead times that is
some 3600 situations per decision, 900 decisions per run. :func:`shipstudy.features.observe`
is the readable reference; :func:`predicted_features` computes the same destination angle,
D_CPA and max-D_CPA angle in a compiled loop, without the ``(..., 41, n_ships, 2)`` temporaries.
``tests/test_school.py`` checks it against the reference on random situations.

The situations share their other ships: several own-ship predictions (candidates) see the same
other ships at the same time, so the other ships are given once per group (``group`` maps each
situation to its row of the other-ship arrays).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from shipstudy import features
from shipstudy.geo import heading_vector

_TRACE = features.TRACE_ANGLES.copy()
"""Relative headings of the D_CPA trace [deg] (41 values)."""
_ZERO = int(np.flatnonzero(_TRACE == 0.0)[0])
"""Index of relative heading 0 in the trace."""
_SHARE = features.MAX_DCPA_SHARE
_TCPA = features.TCPA_HORIZON
_CAP = features.DCPA_CAP


@njit(cache=True)
def _max_dcpa_angle(trace: np.ndarray) -> float:
    """:func:`shipstudy.features.max_dcpa_angle` of one trace ``(41,)`` [m]."""
    n = trace.shape[0]
    threshold = _SHARE * trace.max()
    best, out = np.inf, 0.0
    for k in range(n):
        left = trace[k - 1] if k > 0 else -np.inf
        right = trace[k + 1] if k < n - 1 else -np.inf
        if trace[k] >= left and trace[k] >= right and trace[k] >= threshold:
            cost = abs(_TRACE[k]) - (1e-6 if _TRACE[k] > 0 else 0.0)
            if cost < best:
                best, out = cost, _TRACE[k]
    return out


@njit(cache=True)
def _features_kernel(own_pos, own_heading, own_speed, destination, group, others_pos,
                     others_vel, valid, out):
    n_angles = _TRACE.shape[0]
    sin_t = np.sin(np.radians(_TRACE))
    cos_t = np.cos(np.radians(_TRACE))
    trace = np.empty(n_angles)
    own_vx, own_vy = np.empty(n_angles), np.empty(n_angles)
    for i in range(own_pos.shape[0]):
        x, y, h = own_pos[i, 0], own_pos[i, 1], np.radians(own_heading[i])
        sh, ch, v = np.sin(h), np.cos(h), own_speed[i]
        for k in range(n_angles):
            if _TRACE[k] == 0.0:  # the heading itself: exactly as the reference
                own_vx[k], own_vy[k] = v * sh, v * ch
            else:  # heading + TRACE[k], by rotation
                own_vx[k] = v * (sh * cos_t[k] + ch * sin_t[k])
                own_vy[k] = v * (ch * cos_t[k] - sh * sin_t[k])
            trace[k] = _CAP
        g = group[i]
        for j in range(others_pos.shape[1]):
            px, py = others_pos[g, j, 0] - x, others_pos[g, j, 1] - y
            ox, oy = others_vel[g, j, 0], others_vel[g, j, 1]
            reach = _CAP + _TCPA * (v + np.sqrt(ox * ox + oy * oy))
            if not valid[g, j] or px * px + py * py > reach * reach:
                continue  # padding, or too far to come within the cap in the horizon
            for k in range(n_angles):
                rx, ry = ox - own_vx[k], oy - own_vy[k]
                vv = rx * rx + ry * ry
                t = -(px * rx + py * ry) / vv if vv > 1e-12 else 0.0
                t = min(max(t, 0.0), _TCPA)
                cx, cy = px + rx * t, py + ry * t
                trace[k] = min(trace[k], np.sqrt(cx * cx + cy * cy))
        brg = np.degrees(np.arctan2(destination[i, 0] - x, destination[i, 1] - y)) % 360.0
        rel = (brg - own_heading[i]) % 360.0
        out[i, 0] = rel - 360.0 if rel > 180.0 else rel
        out[i, 1] = trace[_ZERO]
        out[i, 2] = _max_dcpa_angle(trace)


def predicted_features(own_pos, own_heading, own_speed, destination, group, others_pos,
                       others_heading, others_speed, valid) -> np.ndarray:
    """Destination angle, D_CPA and max-D_CPA angle of ``N`` situations sharing other ships.

    Args:
        own_pos: ``(N, 2)`` [m]; own_heading: ``(N,)`` [deg]; own_speed: ``(N,)`` [m/s].
        destination: ``(N, 2)`` [m].
        group: ``(N,)`` int, the row of the other-ship arrays each situation sees.
        others_pos: ``(G, n, 2)`` [m]; others_heading, others_speed: ``(G, n)`` [deg], [m/s].
        valid: ``(G, n)`` bool, False for padding.

    Returns:
        ``(N, 3)``: destination angle [deg], D_CPA [m], max-D_CPA angle [deg], as
        :func:`shipstudy.features.observe` gives them (columns 1-3), to rounding.
    """
    n = own_pos.shape[0]
    out = np.empty((n, 3))
    _features_kernel(
        np.ascontiguousarray(own_pos, float), np.ascontiguousarray(own_heading, float),
        np.ascontiguousarray(np.broadcast_to(own_speed, (n,)), float),
        np.ascontiguousarray(destination, float), np.ascontiguousarray(group, np.int64),
        np.ascontiguousarray(others_pos, float),
        np.ascontiguousarray(heading_vector(others_heading, others_speed), float),
        np.ascontiguousarray(valid, np.bool_), out)
    return out
