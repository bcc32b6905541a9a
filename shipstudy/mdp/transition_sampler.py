"""Compiled kernel of the transition sampling (thesis §4.2.4): one decision interval and the states around it.

:func:`transition_kernel` does, for every sample of a block, what the NumPy foundation does for
a :class:`~shipstudy.sim.world.World` of one situation:

1. the four features of the situation and its state (:func:`shipstudy.features_compiled.observe_one`, the
   compiled :func:`shipstudy.features.observe` and :func:`shipstudy.states.encode_many`);
2. ``n_steps`` one-second simulator steps with the rudder the action selects held
   (:func:`shipstudy.sim.world.step` applied ``n_steps`` times; the own ship's yaw rate carried
   from step to step, the other ships re-aimed at the destination at each step, as the
   foundation does); ``n_steps = 1`` is the thesis's one-second MDP;
3. the four features and the state after the last step.

Between 1 and 2, a sample may be thinned out by its first state (the stratified design of
:mod:`shipstudy.mdp.transitions`): it is kept when its uniform draw is below ``accept[state]``, and
otherwise stops there with next state -1. The samples are split into contiguous lanes shared out
among numba's threads; each lane owns its scratch arrays, so the threads share nothing they write.

The arithmetic follows the foundation operation by operation, with two deliberate differences
that save trigonometry: the D_CPA trace rotates the own velocity onto its headings (see
:mod:`shipstudy.features_compiled`), and another ship's velocity is its speed times the unit vector to its
destination instead of ``heading_vector(bearing(...), speed)``. Both change features by rounding
only (about 1e-11 m and deg, also after many steps); the states and max-D_CPA angles are the foundation's:
``tests/test_transitions.py`` and ``tests/test_features_compiled.py`` check this on random and edge situations.

The situations are those of :mod:`shipstudy.mdp.transitions`: the own ship at the origin, the other
ships steering straight at the own ship's destination.
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange

from shipstudy import features_compiled, numba_cache, states
from shipstudy.sim import dynamics, world_compiled

_RUDDER = states.RUDDER_VALUES.copy()
_N_RUDDER = len(_RUDDER)
_DECAY = float(np.exp(-dynamics.DT / dynamics.NOMOTO_T))
_OPEN_WATER = np.zeros((0, 2))
"""No channel: the random situations of the sampling design are in open water."""
"""Yaw-rate decay over one step, ``exp(-dt / T)``, computed by NumPy as the foundation does."""


@njit(cache=True, inline="always")
def _ships_at_start(i, others, dest_x, dest_y, speed, pos, vel) -> None:
    """Positions and velocities ``(n, 2)`` of sample ``i``'s other ships, steering at the destination.

    Velocity = speed times the unit vector to the destination: the foundation's
    ``heading_vector(bearing(...), speed)`` to rounding, without the trigonometry (north when on
    the destination, as ``bearing(0, 0) = 0``).
    """
    for j in range(others.shape[1]):
        pos[j, 0], pos[j, 1] = others[i, j, 0], others[i, j, 1]
        ex, ey = dest_x - pos[j, 0], dest_y - pos[j, 1]
        dist = np.hypot(ex, ey)
        if dist > 1e-9:
            vel[j, 0], vel[j, 1] = speed * (ex / dist), speed * (ey / dist)
        else:
            vel[j, 0], vel[j, 1] = 0.0, speed


@njit(cache=True, inline="always")
def _step_ships(dest_x, dest_y, speed, pos, vel) -> None:
    """``world.step`` for the other ships (in place): one second straight at the destination, or
    stop on it when it is within a step (and stay there, velocity 0).

    The velocity is set again towards the destination from the present position, as the
    foundation's bearing is; on the first step it is the one :func:`_ships_at_start` set.
    """
    for j in range(pos.shape[0]):
        ex, ey = dest_x - pos[j, 0], dest_y - pos[j, 1]
        dist = np.hypot(ex, ey)
        if dist <= speed * dynamics.DT:
            pos[j, 0], pos[j, 1], vel[j, 0], vel[j, 1] = dest_x, dest_y, 0.0, 0.0
        else:
            vel[j, 0], vel[j, 1] = speed * (ex / dist), speed * (ey / dist)
            pos[j, 0] = pos[j, 0] + vel[j, 0] * dynamics.DT
            pos[j, 1] = pos[j, 1] + vel[j, 1] * dynamics.DT


@njit(cache=True, inline="always")
def _one_transition(i, sit, accept, own_speed, other_speed, n_steps, scratch, out) -> None:
    """Sample ``i``: its state, then (unless rejected) ``n_steps`` steps and the state after them.

    Args: see :func:`transition_kernel`; ``scratch`` = (positions ``(n, 2)``, velocities
    ``(n, 2)``, valid ``(n,)``, trace ``(41,)``) of the other ships, owned by the calling lane.
    """
    heading, yaw_rate, rudder_index, action, destination, others, u = sit
    state_out, next_out, features_out = out
    pos, vel, valid, trace = scratch
    dx, dy = destination[i, 0], destination[i, 1]
    _ships_at_start(i, others, dx, dy, other_speed, pos, vel)
    rudder0 = _RUDDER[rudder_index[i]]
    dest0, dcpa0, max0, s0 = features_compiled.observe_one(rudder0, 0.0, 0.0, heading[i], own_speed, dx, dy,
                                                 pos, vel, valid, _OPEN_WATER, trace)
    state_out[i] = s0
    if u[i] >= accept[s0]:  # rejected by the state-based thinning
        next_out[i] = -1
        return

    rudder1 = _RUDDER[min(max(rudder_index[i] + action[i] - 1, 0), _N_RUDDER - 1)]
    x1, y1, heading1, yaw1 = 0.0, 0.0, heading[i], yaw_rate[i]
    for _ in range(n_steps):
        x1, y1, heading1, yaw1 = world_compiled.own_ship_step(x1, y1, heading1, yaw1, rudder1, own_speed,
                                                        dynamics.DT, _DECAY)
        heading1 = heading1 % 360.0  # as world.step stores it
        _step_ships(dx, dy, other_speed, pos, vel)
    dest1, dcpa1, max1, s1 = features_compiled.observe_one(rudder1, x1, y1, heading1, own_speed, dx, dy,
                                                 pos, vel, valid, _OPEN_WATER, trace)
    next_out[i] = s1
    if features_out.shape[0] > 0:
        features_out[i, 0, 0], features_out[i, 0, 1] = rudder0, dest0
        features_out[i, 0, 2], features_out[i, 0, 3] = dcpa0, max0
        features_out[i, 1, 0], features_out[i, 1, 1] = rudder1, dest1
        features_out[i, 1, 2], features_out[i, 1, 3] = dcpa1, max1


@njit(cache=True)
def _transition_range(start, stop, sit, accept, own_speed, other_speed, n_steps, out) -> None:
    """Samples ``start .. stop - 1`` one after the other, with scratch arrays of their own."""
    n_ships = sit[5].shape[1]
    scratch = (np.empty((n_ships, 2)), np.empty((n_ships, 2)), np.ones(n_ships, np.bool_),
               np.empty(features_compiled.N_TRACE))
    for i in range(start, stop):
        _one_transition(i, sit, accept, own_speed, other_speed, n_steps, scratch, out)


@njit(parallel=True, cache=True)
def transition_kernel(sit, accept, own_speed, other_speed, n_steps, out, n_lanes) -> None:
    """States (and optionally features) before and after ``n_steps`` one-second steps, for every sample.

    Args:
        sit: the samples, a tuple of arrays ``(heading (n,) [deg], yaw_rate (n,) [deg/s],
            rudder_index (n,) int, action (n,) int in {0, 1, 2}, destination (n, 2) [m],
            others (n, n_ships, 2) [m], u (n,) in [0, 1))``.
        accept: (n_states,) probability of keeping a sample in each state: a sample is kept
            when ``u < accept[state]`` (all ones: every sample kept).
        own_speed, other_speed: [m/s].
        n_steps: one-second steps the rudder is held for (the decision interval [s], >= 1).
        out: outputs ``(state (n,) int, next_state (n,) int, features (n, 2, 4) or (0, 2, 4))``;
            ``next_state`` is -1 for a rejected sample; features before/after are written only
            when the array is not empty.
        n_lanes: number of contiguous ranges of samples, shared out among the threads.
    """
    n = sit[0].shape[0]
    for lane in prange(n_lanes):
        _transition_range(lane * n // n_lanes, (lane + 1) * n // n_lanes, sit, accept,
                          own_speed, other_speed, n_steps, out)


@njit(cache=True)
def accumulate(counts, state, action, next_state, n_actions, n_states) -> None:
    """``counts[s, a, s'] += 1`` for each sample with ``s' >= 0``; ``counts`` flat
    ``(n_states * n_actions * n_states,)``."""
    for i in range(state.shape[0]):
        if next_state[i] >= 0:
            counts[(state[i] * n_actions + action[i]) * n_states + next_state[i]] += 1


numba_cache.refresh_caches(globals(), numba_cache.fingerprint(
    features_compiled.KERNEL_FINGERPRINT, world_compiled.STEP_FINGERPRINT, _RUDDER.tolist(), _DECAY, dynamics.DT,
    dynamics.NOMOTO_K, dynamics.NOMOTO_T))
