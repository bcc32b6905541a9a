"""The tabular agents: exact optimal policies of the estimated MDP ``P`` under a reward (thesis §2.3, §4.2.4).

``irl-tabular`` (the Deep-IRL reward) and ``oracle`` (the school's hidden reward) act on the
discrete state the observation falls in, by the greedy policy of value iteration
(:func:`shipstudy.mdp.solvers.value_iteration`) on the transitions estimated from the simulator
(:mod:`shipstudy.mdp.transitions`). They show what the reward asks for, without a DQN's errors.
"""

from __future__ import annotations

import time

import numpy as np

from shipstudy import config
from shipstudy.agents.task import ShipTask

GAMMA = ShipTask.gamma
"""Discount per second of the exact tabular policies (the ship DQNs' per-second discount)."""


def build(table: np.ndarray, prof: config.Profile, decision_interval: int = 1) -> tuple[dict, dict]:
    """The optimal policy of the profile's ``P[s, a, s']`` under a reward, ``(N_STATES,)`` or ``(N_STATES, N_ACTIONS)``.

    Args:
        decision_interval: Δ [s] of the MDP (the reward's): ``P`` for Δ-second steps
            (:func:`shipstudy.mdp.sampling.at_interval`), discount ``GAMMA ** Δ`` per decision.

    Returns:
        ``(arrays, meta)``: ``policy`` ``(N_STATES,)``, ``values`` ``(N_STATES,)``, ``q``
        ``(N_STATES, N_ACTIONS)``; the seconds value iteration took.
    """
    from shipstudy.mdp import sampling, solvers, transitions

    P = transitions.load_P(prof, sampling.at_interval("plain", decision_interval))
    start = time.perf_counter()
    values, q = solvers.value_iteration(P, table, GAMMA ** decision_interval)
    return {"policy": q.argmax(axis=1), "values": values, "q": q}, {"seconds": time.perf_counter() - start}
