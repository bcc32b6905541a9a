"""Compiled kernel of the transition sampling (thesis §4.2.4): one simulator step and the states around it.

:func:`transition_kernel` does, for every sample of a block, what the NumPy foundation does for
a :class:`~shipstudy.sim.world.World` of one situation:

1. the four features of the situation (:func:`shipstudy.features.observe`) and its state
   (:func:`shipstudy.states.encode_many`);
2. one simulator step with the rudder the action selects (:func:`shipstudy.sim.world.step`);
3. the four features and the state after the step.

Between 1 and 2, a sample may be thinned out by its first state (the stratified design of
:mod:`shipstudy.mdp.transitions`): it is kept when its uniform draw is below ``accept[state]``, and
otherwise stops there with next state -1. The samples are split into contiguous lanes shared out
among numba's threads; each lane owns its scratch arrays, so the threads share nothing they write.

The arithmetic follows the foundation operation by operation, so the results agree to rounding:
the deliberate differences save trigonometry: the own velocity on the 41 headings of the D_CPA
trace is the velocity on the actual heading rotated by the trace angle (four products instead of
``sin`` and ``cos`` 41 times; exact at relative heading 0), and another ship's velocity is its
speed times the unit vector to its destination instead of ``sin`` and ``cos`` of the bearing.
Both change results by rounding only (features agree to about 1e-11 m and deg).
``tests/test_transitions.py`` checks states equal and features ``allclose`` against the
foundation on random and edge situations.

The situations are those of :mod:`shipstudy.mdp.transitions`: the own ship at the origin, the other
ships steering straight at the own ship's destination.
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange

from shipstudy import features, states
from shipstudy.sim import dynamics

_TRACE = features.TRACE_ANGLES.copy()
"""Relative headings of the D_CPA trace [deg] (41 values)."""
_N_TRACE = len(_TRACE)
_ZERO = int(np.flatnonzero(_TRACE == 0.0)[0])
"""Index of relative heading 0 in the trace."""
_COS_TRACE = np.cos(np.radians(_TRACE))
_SIN_TRACE = np.sin(np.radians(_TRACE))
_DEG = np.pi / 180.0
"""Degrees to radians, the factor ``np.radians`` multiplies by."""

_RUDDER = states.RUDDER_VALUES.copy()
_N_RUDDER = len(_RUDDER)
_DECAY = float(np.exp(-dynamics.DT / dynamics.NOMOTO_T))
"""Yaw-rate decay over one step, ``exp(-dt / T)``, computed by NumPy as the foundation does."""


def _half_edges(values: np.ndarray) -> np.ndarray:
    """Window edges of a symmetric feature on its non-negative half (see ``states._window_index``)."""
    half = values[len(values) // 2:]
    return (half[1:] + half[:-1]) / 2.0


_RUDDER_EDGES = _half_edges(states.RUDDER_VALUES)
_DEST_EDGES = _half_edges(states.DEST_ANGLE_VALUES)
_MAXDCPA_EDGES = _half_edges(states.MAX_DCPA_ANGLE_VALUES)
_DCPA_EDGES = (states.DCPA_VALUES[1:] + states.DCPA_VALUES[:-1]) / 2.0
_SHAPE = states.SHAPE


# --- small helpers, each the scalar twin of a foundation function --------------------------


@njit(cache=True, inline="always")
def _bearing(dx: float, dy: float) -> float:
    """``geo.bearing``: degrees clockwise from north in [0, 360)."""
    return np.degrees(np.arctan2(dx, dy)) % 360.0


@njit(cache=True, inline="always")
def _wrap_relative(a: float) -> float:
    """``geo.wrap_relative``: degrees into (-180, 180]."""
    a = a % 360.0
    return a - 360.0 if a > 180.0 else a


@njit(cache=True, inline="always")
def _symmetric_window(x: float, edges: np.ndarray, centre: int) -> int:
    """Window index of a symmetric feature: ``np.searchsorted(edges, |x|, 'left')`` reflected."""
    a = abs(x)
    k = 0
    for e in edges:
        if e < a:
            k += 1
    return centre - k if x < 0.0 else centre + k


@njit(cache=True, inline="always")
def _dcpa_window(x: float) -> int:
    """Window index of D_CPA: ``np.searchsorted(edges, x, 'right')``."""
    k = 0
    for e in _DCPA_EDGES:
        if e <= x:
            k += 1
    return k


@njit(cache=True, inline="always")
def _encode(rudder: float, dest_angle: float, dcpa: float, max_angle: float) -> int:
    """``states.encode``: row-major over (rudder, destination angle, D_CPA, max-D_CPA angle)."""
    i_r = _symmetric_window(rudder, _RUDDER_EDGES, _SHAPE[0] // 2)
    i_d = _symmetric_window(dest_angle, _DEST_EDGES, _SHAPE[1] // 2)
    i_c = _dcpa_window(dcpa)
    i_m = _symmetric_window(max_angle, _MAXDCPA_EDGES, _SHAPE[3] // 2)
    return ((i_r * _SHAPE[1] + i_d) * _SHAPE[2] + i_c) * _SHAPE[3] + i_m


@njit(cache=True, inline="always")
def _dcpa_trace(heading: float, speed: float, rel_x: np.ndarray, rel_y: np.ndarray,
                other_vx: np.ndarray, other_vy: np.ndarray, own_vx: np.ndarray, own_vy: np.ndarray,
                trace: np.ndarray) -> float:
    """``features.dcpa_trace`` of one situation, written into ``trace`` (41,) [m]; returns its maximum.

    Args:
        heading: own heading [deg]; speed: own speed [m/s].
        rel_x, rel_y: other ships' positions relative to the own ship (n_ships,) [m].
        other_vx, other_vy: other ships' velocities (n_ships,) [m/s].
        own_vx, own_vy, trace: scratch (41,) and the output.
    """
    h = heading * _DEG
    sin_h, cos_h = np.sin(h), np.cos(h)
    for k in range(_N_TRACE):  # own velocity on heading + TRACE[k], by rotation
        own_vx[k] = speed * (sin_h * _COS_TRACE[k] + cos_h * _SIN_TRACE[k])
        own_vy[k] = speed * (cos_h * _COS_TRACE[k] - sin_h * _SIN_TRACE[k])
        trace[k] = np.inf  # squared D_CPA so far
    for j in range(rel_x.shape[0]):
        px, py = rel_x[j], rel_y[j]
        for k in range(_N_TRACE):  # features._cpa_from_relative, TCPA clipped to [0, 900]
            vx = other_vx[j] - own_vx[k]
            vy = other_vy[j] - own_vy[k]
            vv = vx * vx + vy * vy
            t = -(px * vx + py * vy) / vv if vv > 1e-12 else 0.0
            t = min(max(t, 0.0), features.TCPA_HORIZON)
            cx = px + vx * t
            cy = py + vy * t
            trace[k] = min(trace[k], cx * cx + cy * cy)
    highest = 0.0
    for k in range(_N_TRACE):  # sqrt is monotone: min of sqrt = sqrt of min
        trace[k] = min(np.sqrt(trace[k]), features.DCPA_CAP)
        highest = max(highest, trace[k])
    return highest


@njit(cache=True, inline="always")
def _max_dcpa_angle(trace: np.ndarray, highest: float) -> float:
    """``features.max_dcpa_angle``: nearest local maximum to 0 deg among those >= 0.8 x the highest.

    The foundation takes the argmin of ``|angle| - 1e-6 (angle > 0)`` over the peaks; here the
    angles are visited in that cost order (0, +1, -1, +2, -2, ...) and the first peak is returned.
    """
    threshold = features.MAX_DCPA_SHARE * highest
    for m in range(_ZERO + 1):
        for k in (_ZERO + m, _ZERO - m):  # starboard first
            if 0 <= k < _N_TRACE:
                left = trace[k - 1] if k > 0 else -np.inf
                right = trace[k + 1] if k < _N_TRACE - 1 else -np.inf
                if trace[k] >= left and trace[k] >= right and trace[k] >= threshold:
                    return _TRACE[k]
    return _TRACE[_ZERO]  # not reached: the highest value is always a peak


@njit(cache=True, inline="always")
def _observe(rudder, x, y, heading, speed, dest_x, dest_y, others_x, others_y, other_vx, other_vy,
             scratch) -> tuple:
    """``features.observe`` + ``states.encode`` of one situation.

    ``scratch`` = (rel_x, rel_y) (n_ships,) and (own_vx, own_vy, trace) (41,).

    Returns:
        ``(state, dest_angle, dcpa, max_dcpa_angle)``.
    """
    rel_x, rel_y, own_vx, own_vy, trace = scratch
    for j in range(others_x.shape[0]):
        rel_x[j] = others_x[j] - x
        rel_y[j] = others_y[j] - y
    highest = _dcpa_trace(heading, speed, rel_x, rel_y, other_vx, other_vy, own_vx, own_vy, trace)
    dest_angle = _wrap_relative(_bearing(dest_x - x, dest_y - y) - heading)
    max_angle = _max_dcpa_angle(trace, highest)
    return _encode(rudder, dest_angle, trace[_ZERO], max_angle), dest_angle, trace[_ZERO], max_angle


@njit(cache=True, inline="always")
def _ships_at_start(i, others, dest_x, dest_y, speed, ox, oy, ovx, ovy) -> None:
    """Positions and velocities of sample ``i``'s other ships, steering at the destination.

    Velocity = speed times the unit vector to the destination, equal to rounding to the
    foundation's ``heading_vector(bearing(...), speed)``.
    """
    for j in range(others.shape[1]):
        ox[j], oy[j] = others[i, j, 0], others[i, j, 1]
        ex, ey = dest_x - ox[j], dest_y - oy[j]
        dist = np.hypot(ex, ey)
        if dist > 1e-9:
            ovx[j], ovy[j] = speed * (ex / dist), speed * (ey / dist)
        else:  # on the destination: bearing(0, 0) = 0, north
            ovx[j], ovy[j] = 0.0, speed


@njit(cache=True, inline="always")
def _step_ships(dest_x, dest_y, speed, ox, oy, ovx, ovy) -> None:
    """``world.step`` for the other ships (in place): straight on, or stop on the destination."""
    for j in range(ox.shape[0]):
        if np.hypot(dest_x - ox[j], dest_y - oy[j]) <= speed * dynamics.DT:
            ox[j], oy[j], ovx[j], ovy[j] = dest_x, dest_y, 0.0, 0.0
        else:
            ox[j] = ox[j] + ovx[j] * dynamics.DT
            oy[j] = oy[j] + ovy[j] * dynamics.DT


@njit(cache=True, inline="always")
def _step_own(heading, yaw_rate, rudder, speed) -> tuple:
    """``world.step`` for the own ship from the origin: ``(x, y, heading)`` after one step.

    Exact Nomoto step with the rudder held (``dynamics.nomoto_step``), then ``dynamics.advance``
    along the mean of the start and end headings; the heading returned is wrapped to [0, 360).
    """
    steady = dynamics.NOMOTO_K * rudder
    excess = yaw_rate - steady
    heading1 = heading + steady * dynamics.DT + excess * dynamics.NOMOTO_T * (1.0 - _DECAY)
    mean = (heading + heading1) / 2.0 * _DEG
    x1 = speed * dynamics.DT * np.sin(mean)
    y1 = speed * dynamics.DT * np.cos(mean)
    return x1, y1, heading1 % 360.0


@njit(cache=True, inline="always")
def _one_transition(i, sit, accept, own_speed, other_speed, ships, scratch, out) -> None:
    """Sample ``i``: its state, then (unless rejected) one step and the state after it.

    Args: see :func:`transition_kernel`; ``ships`` = (x, y, vx, vy) of the other ships and
    ``scratch`` = (rel_x, rel_y, own_vx, own_vy, trace), arrays owned by the calling lane.
    """
    heading, yaw_rate, rudder_index, action, destination, others, u = sit
    state_out, next_out, features_out = out
    ox, oy, ovx, ovy = ships
    dx, dy = destination[i, 0], destination[i, 1]
    _ships_at_start(i, others, dx, dy, other_speed, ox, oy, ovx, ovy)
    rudder0 = _RUDDER[rudder_index[i]]
    s0, dest0, dcpa0, max0 = _observe(rudder0, 0.0, 0.0, heading[i], own_speed, dx, dy,
                                      ox, oy, ovx, ovy, scratch)
    state_out[i] = s0
    if u[i] >= accept[s0]:  # rejected by the state-based thinning
        next_out[i] = -1
        return

    rudder1 = _RUDDER[min(max(rudder_index[i] + action[i] - 1, 0), _N_RUDDER - 1)]
    x1, y1, heading1 = _step_own(heading[i], yaw_rate[i], rudder1, own_speed)
    _step_ships(dx, dy, other_speed, ox, oy, ovx, ovy)
    s1, dest1, dcpa1, max1 = _observe(rudder1, x1, y1, heading1, own_speed, dx, dy,
                                      ox, oy, ovx, ovy, scratch)
    next_out[i] = s1
    if features_out.shape[0] > 0:
        features_out[i, 0, 0], features_out[i, 0, 1] = rudder0, dest0
        features_out[i, 0, 2], features_out[i, 0, 3] = dcpa0, max0
        features_out[i, 1, 0], features_out[i, 1, 1] = rudder1, dest1
        features_out[i, 1, 2], features_out[i, 1, 3] = dcpa1, max1


@njit(cache=True)
def _transition_range(start, stop, sit, accept, own_speed, other_speed, out) -> None:
    """Samples ``start .. stop - 1`` one after the other, with scratch arrays of their own."""
    n_ships = sit[5].shape[1]
    ships = (np.empty(n_ships), np.empty(n_ships), np.empty(n_ships), np.empty(n_ships))
    scratch = (np.empty(n_ships), np.empty(n_ships), np.empty(_N_TRACE), np.empty(_N_TRACE),
               np.empty(_N_TRACE))
    for i in range(start, stop):
        _one_transition(i, sit, accept, own_speed, other_speed, ships, scratch, out)


@njit(parallel=True, cache=True)
def transition_kernel(sit, accept, own_speed, other_speed, out, n_lanes) -> None:
    """States (and optionally features) before and after one step, for every sample.

    Args:
        sit: the samples, a tuple of arrays ``(heading (n,) [deg], yaw_rate (n,) [deg/s],
            rudder_index (n,) int, action (n,) int in {0, 1, 2}, destination (n, 2) [m],
            others (n, n_ships, 2) [m], u (n,) in [0, 1))``.
        accept: (n_states,) probability of keeping a sample in each state: a sample is kept
            when ``u < accept[state]`` (all ones: every sample kept).
        own_speed, other_speed: [m/s].
        out: outputs ``(state (n,) int, next_state (n,) int, features (n, 2, 4) or (0, 2, 4))``;
            ``next_state`` is -1 for a rejected sample; features before/after are written only
            when the array is not empty.
        n_lanes: number of contiguous ranges of samples, shared out among the threads.
    """
    n = sit[0].shape[0]
    for lane in prange(n_lanes):
        _transition_range(lane * n // n_lanes, (lane + 1) * n // n_lanes, sit, accept,
                          own_speed, other_speed, out)


@njit(cache=True)
def accumulate(counts, state, action, next_state, n_actions, n_states) -> None:
    """``counts[s, a, s'] += 1`` for each sample with ``s' >= 0``; ``counts`` flat
    ``(n_states * n_actions * n_states,)``."""
    for i in range(state.shape[0]):
        if next_state[i] >= 0:
            counts[(state[i] * n_actions + action[i]) * n_states + next_state[i]] += 1
