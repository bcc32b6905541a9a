"""Trajectories drawn from a tabular MDP under a stochastic policy (thesis §2.4.3: demonstrations as
an IRL fit assumes them).

:func:`shipstudy.irl.reward.recovery_check` draws such demonstrations from the MaxEnt policy of the
school's intent in the estimated ``P``, to see whether the fit recovers an intent it can represent.
Arrays only, in the conventions of :mod:`shipstudy.mdp.solvers`.
"""

from __future__ import annotations

import numpy as np


def sample_trajectories(P, policy, start_states, rng: np.random.Generator) -> np.ndarray:
    """Trajectories drawn from ``P`` under a time-varying stochastic policy.

    Args:
        P: ``(n_states, n_actions, n_states)`` array.
        policy: ``(T, n_states, n_actions)`` action probabilities (e.g. ``exp`` of the log-policy of
            :func:`shipstudy.mdp.solvers.maxent_forward_backward`).
        start_states: ``(n,)`` int, the first state of each trajectory.
        rng: the draws' generator (actions, then next states, one step at a time).

    Returns:
        ``(n, T, 2)`` int of ``(state, action)``.
    """
    P, policy = np.asarray(P, float), np.asarray(policy, float)
    s = np.asarray(start_states, np.int64).copy()
    n, horizon = s.shape[0], policy.shape[0]
    out = np.empty((n, horizon, 2), np.int64)
    cum_p = np.cumsum(P, axis=-1)
    for t in range(horizon):
        a = np.minimum((np.cumsum(policy[t, s], axis=-1) < rng.random((n, 1))).sum(axis=-1), P.shape[1] - 1)
        out[:, t, 0], out[:, t, 1] = s, a
        s = np.minimum((cum_p[s, a] < rng.random((n, 1))).sum(axis=-1), P.shape[0] - 1)
    return out
