"""The navigation features of one situation, compiled: the one home of their arithmetic (thesis §3.3, §4.2.1).

:mod:`shipstudy.features` defines the four features and computes them with NumPy, batched over
situations; it is the readable reference, and :func:`shipstudy.features.observe_reference` (plain
Python, one ship at a time) is the test oracle. Compiled code needs the same numbers one situation
at a time, without NumPy's ``(..., 41, n_ships, 2)`` temporaries, so they are written here once,
as numba scalar functions:

* :func:`dcpa`: the D_CPA of one own ship (position, velocity) against ``n`` others, TCPA
  clipped to ``[0, TCPA_HORIZON]``, capped at ``DCPA_CAP``, padding ships ignored;
* :func:`dcpa_trace`: that D_CPA on the 41 relative headings of ``features.TRACE_ANGLES``, with a
  channel's edge as an obstacle (:func:`edge_trace`, ``features.edge_run``) when one is given;
* :func:`max_dcpa_angle`: the rule of :func:`shipstudy.features.max_dcpa_angle` (end points and
  plateaus count, ``>= MAX_DCPA_SHARE`` x the highest, nearest 0 deg, starboard wins a tie);
* :func:`destination_angle` (thesis eq. 4.1) and :func:`state_index` (the windows of
  :mod:`shipstudy.states`);
* :func:`observe_one` (all of them for one situation) and :func:`observe_many` (a batch whose
  situations may share their other ships, ``group``).

Its callers: :func:`observe_fast` and :func:`encode_fast` here (the compiled twins of
:func:`shipstudy.features.observe` and :func:`shipstudy.states.encode_observation`), the transition
sampler (:mod:`shipstudy.mdp.transition_sampler`) and the students' perception (:mod:`shipstudy.school.perception`).

**Exactness.** Every function does the NumPy path's operations in the same order (TCPA
``-(p . v) / |v|^2``, 0 when ``|v|^2 <= 1e-12``, clipped; the distance ``sqrt(x^2 + y^2)``), with one
deliberate difference that saves trigonometry: the own velocity on each trace heading is the
velocity on the heading rotated by the trace angle, not ``speed * (sin, cos)`` of
``radians(heading + angle)`` (the transition sampler runs about three times faster). At the
relative heading 0 the rotation is exact, so the compiled D_CPA is the float :func:`shipstudy.features.observe` gives;
the other trace values agree to about 1e-12 m, and the ties that occur by construction stay ties
(a trace symmetric about 0 deg at heading north; plateaus where TCPA is clipped to 0 or the D_CPA
capped, which do not depend on the own velocity), so the max-D_CPA angles and the states are
equal. The destination angle may differ in the last bit (NumPy's ``arctan2`` is its own SIMD code).
``tests/test_features_compiled.py`` checks all this on 10 000 random and edge situations, against the
per-ship reference too.

**numba's cache.** ``cache=True`` keys a compiled function on its own file only: a function that
calls these kernels from another module, or freezes another module's constants (as every
function here freezes those of ``features`` and ``states``), would keep its old machine code
after that module changed (numba issue #1833). :func:`shipstudy.numba_cache.refresh_caches` flushes a module's
cache when a fingerprint of what it was compiled from has changed; this module and its callers call
it at import.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from numba import njit

from shipstudy import features, numba_cache, states
from shipstudy.geo import heading_vector

TRACE_ANGLES = features.TRACE_ANGLES.copy()
"""Relative headings of the D_CPA trace [deg], positive to starboard (41 values)."""
N_TRACE = len(TRACE_ANGLES)
"""Length of a D_CPA trace: the scratch array :func:`dcpa_trace` fills has this shape."""
ZERO = int(np.flatnonzero(TRACE_ANGLES == 0.0)[0])
"""Index of relative heading 0 in the trace, its centre: the angles are symmetric about 0 deg."""
assert np.array_equal(TRACE_ANGLES, -TRACE_ANGLES[::-1]), "the trace angles must be symmetric about 0"
_HORIZON, _CAP, _SHARE = features.TCPA_HORIZON, features.DCPA_CAP, features.MAX_DCPA_SHARE
_SIN_TRACE, _COS_TRACE = np.sin(np.radians(TRACE_ANGLES)), np.cos(np.radians(TRACE_ANGLES))
"""Sine and cosine of the trace angles, to rotate the own velocity onto each trace heading."""


_SHAPE = states.SHAPE
_SYMMETRIC = states._SYMMETRIC
_EDGES_RUDDER, _EDGES_DEST, _EDGES_DCPA, _EDGES_MAX = (
    states.window_edges(v, s) for v, s in zip(states.FEATURE_VALUES, _SYMMETRIC))


# --- one situation ---------------------------------------------------------------------------


@njit(cache=True, inline="always")
def ship_velocity(heading_deg: float, speed: float) -> tuple[float, float]:
    """``geo.heading_vector``: velocity ``(east, north)`` [m/s] on a heading [deg] at a speed [m/s]."""
    h = np.radians(heading_deg)
    return speed * np.sin(h), speed * np.cos(h)


@njit(cache=True, inline="always")
def _closest_squared(px: float, py: float, rx: float, ry: float) -> float:
    """Squared distance at closest approach [m^2] of a ship at relative position ``(px, py)`` [m]
    moving at relative velocity ``(rx, ry)`` [m/s], TCPA clipped to ``[0, TCPA_HORIZON]``."""
    vv = rx * rx + ry * ry
    t = -(px * rx + py * ry) / vv if vv > 1e-12 else 0.0
    t = min(max(t, 0.0), _HORIZON)
    cx, cy = px + rx * t, py + ry * t
    return cx * cx + cy * cy


@njit(cache=True)
def dcpa(x: float, y: float, vx: float, vy: float, others_pos: np.ndarray, others_vel: np.ndarray,
         valid: np.ndarray) -> float:
    """The D_CPA feature of one own ship against ``n`` others (``features.dcpa_feature``).

    Args:
        x, y: own position [m]; vx, vy: own velocity [m/s].
        others_pos: ``(n, 2)`` [m]; others_vel: ``(n, 2)`` [m/s]; valid: ``(n,)`` bool, False
            for padding (ignored).

    Returns:
        The smallest distance at closest approach [m], TCPA clipped to ``[0, TCPA_HORIZON]``,
        capped at ``DCPA_CAP`` (also its value with no ships).
    """
    closest = np.inf  # squared; sqrt is monotone, so sqrt of the min = min of the sqrt
    for j in range(others_pos.shape[0]):
        if valid[j]:
            closest = min(closest, _closest_squared(others_pos[j, 0] - x, others_pos[j, 1] - y,
                                                    others_vel[j, 0] - vx, others_vel[j, 1] - vy))
    return min(np.sqrt(closest), _CAP)


@njit(cache=True)
def inside(x: float, y: float, polygon: np.ndarray) -> bool:
    """``geo.points_in_polygon`` of one point (even-odd ray casting, the same comparisons)."""
    count = 0
    m = polygon.shape[0]
    for k in range(m):
        x1, y1 = polygon[k, 0], polygon[k, 1]
        x2, y2 = polygon[(k + 1) % m, 0], polygon[(k + 1) % m, 1]
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            count += 1
    return count % 2 == 1


@njit(cache=True)
def edge_trace(x: float, y: float, heading: float, channel: np.ndarray, trace: np.ndarray) -> None:
    """Lower ``trace`` ``(41,)`` [m] to ``features.edge_run`` on each trace heading (in place).

    The ray's direction on each heading is ``geo.heading_vector(heading + angle)``, as the NumPy
    path computes it; sides of the polygon farther than ``DCPA_CAP`` from the ship are skipped
    (they cannot lower a capped value, nor let a ship outside back in within that range). A ship
    outside the polygon keeps its trace on a heading that leads back in within ``DCPA_CAP`` and
    gets 0 on the others.
    """
    m = channel.shape[0]
    if m == 0:
        return
    first = np.full(N_TRACE, np.inf)
    for k in range(m):
        ax, ay = channel[k, 0] - x, channel[k, 1] - y
        ex, ey = channel[(k + 1) % m, 0] - channel[k, 0], channel[(k + 1) % m, 1] - channel[k, 1]
        ee = ex * ex + ey * ey
        t = min(max(-(ax * ex + ay * ey) / ee, 0.0), 1.0) if ee > 0.0 else 0.0
        gx, gy = ax + t * ex, ay + t * ey
        if gx * gx + gy * gy > _CAP * _CAP:
            continue
        for j in range(N_TRACE):
            ux, uy = ship_velocity(heading + TRACE_ANGLES[j], 1.0)
            denom = ux * ey - uy * ex
            if abs(denom) > 1e-12:
                run = (ax * ey - ay * ex) / denom
                side = (ax * uy - ay * ux) / denom
                if side >= 0.0 and side <= 1.0 and run >= 0.0 and run < first[j]:
                    first[j] = run
    if inside(x, y, channel):
        for j in range(N_TRACE):
            trace[j] = min(trace[j], first[j])
    else:
        for j in range(N_TRACE):
            if first[j] > _CAP:
                trace[j] = 0.0


@njit(cache=True, inline="always")
def dcpa_trace(x: float, y: float, heading: float, speed: float, others_pos: np.ndarray,
               others_vel: np.ndarray, valid: np.ndarray, channel: np.ndarray,
               trace: np.ndarray) -> np.ndarray:
    """``features.dcpa_trace`` of one situation, written into ``trace`` ``(41,)`` [m] and returned.

    :func:`dcpa` on each trace heading, the ships in the outer loop so that the inner loop over
    the headings compiles to vector instructions. The own velocity on heading + angle is the
    velocity on the heading rotated by the angle (four products instead of a sine and a cosine per
    angle; exact at 0 deg, see the module docstring). Then the channel's edge
    (:func:`edge_trace`), when ``channel`` has vertices.

    Args: as :func:`dcpa`, with the own heading [deg] and speed [m/s] instead of the velocity,
        and ``channel`` ``(m, 2)`` [m] (``m = 0``: open water).
    """
    vx0, vy0 = ship_velocity(heading, speed)
    trace[:] = np.inf  # squared D_CPA so far
    for j in range(others_pos.shape[0]):
        if not valid[j]:
            continue
        px, py = others_pos[j, 0] - x, others_pos[j, 1] - y
        ox, oy = others_vel[j, 0], others_vel[j, 1]
        for k in range(N_TRACE):
            vx = vx0 * _COS_TRACE[k] + vy0 * _SIN_TRACE[k]
            vy = vy0 * _COS_TRACE[k] - vx0 * _SIN_TRACE[k]
            trace[k] = min(trace[k], _closest_squared(px, py, ox - vx, oy - vy))
    for k in range(N_TRACE):
        trace[k] = min(np.sqrt(trace[k]), _CAP)
    edge_trace(x, y, heading, channel, trace)
    return trace


@njit(cache=True, inline="always")
def max_dcpa_angle(trace: np.ndarray) -> float:
    """``features.max_dcpa_angle`` of one trace ``(41,)`` [m]: the safest relative heading [deg].

    A point is a local maximum when it is at least its neighbours (end points count, every point
    of a plateau counts); those below ``MAX_DCPA_SHARE`` x the highest are dropped; of the rest the
    one nearest 0 deg is taken, starboard winning a tie: the angles are visited in that order
    (0, +1, -1, +2, -2, ... deg) and the first local maximum kept is the answer.
    """
    threshold = _SHARE * trace.max()
    for m in range(ZERO + 1):
        for k in (ZERO + m, ZERO - m):  # starboard first
            left = trace[k - 1] if k > 0 else -np.inf
            right = trace[k + 1] if k < N_TRACE - 1 else -np.inf
            if trace[k] >= left and trace[k] >= right and trace[k] >= threshold:
                return TRACE_ANGLES[k]
    return TRACE_ANGLES[ZERO]  # not reached: the highest value is a local maximum


@njit(cache=True, inline="always")
def destination_angle(x: float, y: float, heading: float, dest_x: float, dest_y: float) -> float:
    """``features.destination_angle`` (eq. 4.1) [deg in (-180, 180]], positive to starboard."""
    return relative_angle(np.degrees(np.arctan2(dest_x - x, dest_y - y)) % 360.0, heading)  # geo.bearing


@njit(cache=True, inline="always")
def relative_angle(bearing: float, heading: float) -> float:
    """``geo.wrap_relative(bearing - heading)`` [deg in (-180, 180]]: a bearing seen from a heading."""
    rel = (bearing - heading) % 360.0
    return rel - 360.0 if rel > 180.0 else rel


@njit(cache=True, inline="always")
def _window(x: float, edges: np.ndarray, symmetric: bool) -> int:
    """``states._window_index`` of one value: ``searchsorted(edges, x, 'right')``, or when
    symmetric ``searchsorted(edges, |x|, 'left')`` reflected about the centre window."""
    if np.isnan(x):
        raise ValueError("cannot encode NaN into a state window")
    k = 0
    if not symmetric:
        for e in edges:
            k += e <= x
        return k
    for e in edges:
        k += e < abs(x)
    return edges.shape[0] - k if x < 0.0 else edges.shape[0] + k


@njit(cache=True, inline="always")
def state_index(rudder: float, dest_angle: float, dcpa_m: float, max_angle: float) -> int:
    """``states.encode``: row-major over (rudder, destination angle, D_CPA, max-D_CPA angle)."""
    i_r = _window(rudder, _EDGES_RUDDER, _SYMMETRIC[0])
    i_d = _window(dest_angle, _EDGES_DEST, _SYMMETRIC[1])
    i_c = _window(dcpa_m, _EDGES_DCPA, _SYMMETRIC[2])
    i_m = _window(max_angle, _EDGES_MAX, _SYMMETRIC[3])
    return ((i_r * _SHAPE[1] + i_d) * _SHAPE[2] + i_c) * _SHAPE[3] + i_m


@njit(cache=True, inline="always")
def observe_one(rudder: float, x: float, y: float, heading: float, speed: float, dest_x: float,
                dest_y: float, others_pos: np.ndarray, others_vel: np.ndarray, valid: np.ndarray,
                channel: np.ndarray, trace: np.ndarray) -> tuple[float, float, float, int]:
    """The features and the state of one situation (``features.observe`` + ``states.encode``).

    Args:
        rudder: [deg]; x, y: own position [m]; heading [deg]; speed [m/s]; dest_x, dest_y:
            destination [m]; others_pos, others_vel, valid: as :func:`dcpa`; channel: ``(m, 2)``
            [m], ``m = 0`` in open water; trace: scratch ``(41,)``.

    Returns:
        ``(dest_angle [deg], dcpa [m], max_dcpa_angle [deg], state)``.
    """
    dcpa_trace(x, y, heading, speed, others_pos, others_vel, valid, channel, trace)
    angle = max_dcpa_angle(trace)
    dest = destination_angle(x, y, heading, dest_x, dest_y)
    return dest, trace[ZERO], angle, state_index(rudder, dest, trace[ZERO], angle)


@njit(cache=True)
def observe_many(rudder, own_pos, own_heading, own_speed, destination, group, others_pos,
                 others_vel, valid, channel, out) -> None:
    """The four features of ``N`` situations into ``out`` ``(N, 4)``, in the order of ``features.observe``.

    Args:
        rudder, own_heading, own_speed: ``(N,)`` [deg], [deg], [m/s]; own_pos, destination:
            ``(N, 2)`` [m].
        group: ``(N,)`` int, the row of the other-ship arrays situation ``i`` sees (situations
            may share their other ships, as a student's candidate manoeuvres do).
        others_pos: ``(G, n, 2)`` [m]; others_vel: ``(G, n, 2)`` [m/s]; valid: ``(G, n)`` bool.
        channel: ``(m, 2)`` [m], the polygon every situation is in (``m = 0``: open water).
        out: ``(N, 4)``: rudder, destination angle, D_CPA, max-D_CPA angle.
    """
    trace = np.empty(N_TRACE)
    for i in range(own_pos.shape[0]):
        g = group[i]
        dest, d, angle, _ = observe_one(rudder[i], own_pos[i, 0], own_pos[i, 1], own_heading[i],
                                        own_speed[i], destination[i, 0], destination[i, 1],
                                        others_pos[g], others_vel[g], valid[g], channel, trace)
        out[i, 0], out[i, 1], out[i, 2], out[i, 3] = rudder[i], dest, d, angle


@njit(cache=True)
def _encode_rows(obs, out) -> None:
    for i in range(obs.shape[0]):
        out[i] = state_index(obs[i, 0], obs[i, 1], obs[i, 2], obs[i, 3])


# --- NumPy-facing twins -------------------------------------------------------------------------


def observe_fast(rudder, own_pos, own_heading, own_speed, destination, others_pos, others_heading,
                 others_speed, valid=None, channel=None) -> np.ndarray:
    """:func:`shipstudy.features.observe` by the compiled kernel: the same arguments and values.

    Args: as :func:`shipstudy.features.observe` (leading axes broadcast; the other ships on the
        last axis but one of ``others_pos`` ``(..., n, 2)``).

    Returns:
        ``(..., 4)``: rudder, destination angle, D_CPA, max-D_CPA angle.
    """
    own_pos, destination = np.asarray(own_pos, float), np.asarray(destination, float)
    others_pos = np.asarray(others_pos, float)
    others_vel = heading_vector(others_heading, others_speed)  # (..., n, 2), as features does
    valid = np.ones(others_pos.shape[:-1], bool) if valid is None else np.asarray(valid, bool)
    lead = np.broadcast_shapes(np.shape(rudder), own_pos.shape[:-1], np.shape(own_heading),
                               np.shape(own_speed), destination.shape[:-1], others_pos.shape[:-2],
                               others_vel.shape[:-2], valid.shape[:-1])
    n = np.broadcast_shapes(others_pos.shape[-2:-1], others_vel.shape[-2:-1], valid.shape[-1:])[0]
    N = int(np.prod(lead))

    def flat(a, tail=()):  # a fresh C array: one compiled specialisation for every caller
        return np.array(np.broadcast_to(a, lead + tail).reshape((N,) + tail), order="C")

    out = np.empty((N, 4))
    observe_many(flat(np.asarray(rudder, float)), flat(own_pos, (2,)), flat(np.asarray(own_heading, float)),
                 flat(np.asarray(own_speed, float)), flat(destination, (2,)), np.arange(N),
                 flat(others_pos, (n, 2)), flat(others_vel, (n, 2)), flat(valid, (n,)),
                 channel_array(channel), out)
    return out.reshape(lead + (4,))


def channel_array(channel) -> np.ndarray:
    """A channel polygon as the kernels take it: ``(m, 2)`` float C array, ``(0, 2)`` for None."""
    return np.zeros((0, 2)) if channel is None else np.ascontiguousarray(channel, float).reshape(-1, 2)


def encode_fast(obs) -> np.ndarray:
    """:func:`shipstudy.states.encode_observation` by the compiled kernel: state indices ``(...)``."""
    obs = np.asarray(obs, float)
    rows = np.ascontiguousarray(obs.reshape(-1, 4))
    out = np.empty(rows.shape[0], np.int64)
    _encode_rows(rows, out)
    return out.reshape(obs.shape[:-1])


# --- numba's cache -------------------------------------------------------------------------------


KERNEL_FINGERPRINT = numba_cache.fingerprint(Path(__file__), TRACE_ANGLES.tolist(), _SIN_TRACE.tolist(),
                                             _COS_TRACE.tolist(), _HORIZON, _CAP, _SHARE,
                                             [v.tolist() for v in states.FEATURE_VALUES], _SYMMETRIC)
"""What this module's compiled functions are made from: its source and the constants they freeze."""


numba_cache.refresh_caches(globals(), KERNEL_FINGERPRINT)
