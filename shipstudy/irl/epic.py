"""EPIC: the distance between two rewards that ignores potential shaping and positive scale (Gleave et al. 2021).

Pearson's correlation over the 1715 states (:mod:`shipstudy.irl.metrics`) is fooled by shaping:
two rewards with the same optimal policies can correlate poorly. EPIC ("Equivalent-Policy
Invariant Comparison", Gleave, Dennis, Legg, Russell & Leike, ICLR 2021) first **canonicalises**
each reward, which removes any potential shaping,

    C(R)(s, a, s') = R(s, a, s') + E[gamma R(s', A, S') - R(s, A, S') - gamma R(S, A, S')],

with ``S, S'`` drawn independently from a state distribution ``D_S`` and ``A`` from an action
distribution ``D_A``, then takes the **Pearson distance** ``sqrt((1 - rho) / 2)`` between the two
canonical rewards over a coverage distribution of transitions ``(s, a, s')``. It is 0 for rewards
equivalent up to shaping and scale, at most 1, and bounds how differently their optimal policies
can fare (the paper's Theorem 4.9).

The canonicalisation is written for any ``R(s, a, s')``. ``D_S`` is the coverage transitions' own
states (the expectation over ``S'`` taken on a seeded sample of :data:`N_SAMPLE` of them), ``D_A``
uniform over the three actions. The study's rewards do not depend on ``s'`` (a state's reward, and a
learned reward's cost of moving the rudder: :class:`StateActionReward`), so for them the expectation
over ``A`` and ``S'`` is the state's reward plus the mean cost of the actions, computed once per
state instead of summed over the sample (the same value to rounding; ``tests/test_manoeuvres.py``
holds the two together).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from shipstudy import states

Reward = Callable[[np.ndarray, np.ndarray, np.ndarray], np.ndarray]
"""``R(phi (N, 4), action (N,), phi_next (N, 4)) -> (N,)``: a reward of a transition's features."""
N_SAMPLE = 256
"""States drawn from ``D_S`` for the expectations over ``S'``."""


def canonical(reward: Reward, phi: np.ndarray, action: np.ndarray, phi_next: np.ndarray, gamma: float,
              seed: int = 0) -> np.ndarray:
    """``C(R)`` of the coverage transitions ``(phi, action, phi_next)`` ``(N,)`` (see the module docstring)."""
    n = len(phi)
    sample = phi[np.random.default_rng(seed).integers(0, n, min(N_SAMPLE, n))]

    def expected(x):  # E_{A, S'} R(x, A, S') for each row of x, (N,)
        if isinstance(reward, StateActionReward):
            return reward.mean_over_actions(x)
        total = np.zeros(len(x))
        for a in range(states.N_ACTIONS):
            for s2 in sample:
                total += reward(x, np.full(len(x), a), np.broadcast_to(s2, x.shape))
        return total / (states.N_ACTIONS * len(sample))

    here, there = expected(phi), expected(phi_next)
    mean = expected(sample).mean()  # E_{S, A, S'} R(S, A, S')
    return reward(phi, action, phi_next) + gamma * there - here - gamma * mean


def pearson_distance(x: np.ndarray, y: np.ndarray) -> float:
    """``sqrt((1 - rho(x, y)) / 2)`` in ``[0, 1]``; 0.5 when either is constant (no information)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    if np.std(x) == 0 or np.std(y) == 0:
        return 0.5
    rho = float(np.corrcoef(x, y)[0, 1])
    return float(np.sqrt(max(0.0, (1.0 - rho) / 2.0)))


def epic(a: Reward, b: Reward, phi: np.ndarray, action: np.ndarray, phi_next: np.ndarray, gamma: float) -> float:
    """The EPIC distance of rewards ``a`` and ``b`` over coverage transitions ``(phi, action, phi_next)``.

    Args:
        a, b: rewards :data:`Reward`.
        phi, phi_next: ``(N, 4)`` the transitions' states' features; action: ``(N,)`` in {0, 1, 2}.
        gamma: discount per transition.
    """
    return pearson_distance(canonical(a, phi, action, phi_next, gamma), canonical(b, phi, action, phi_next, gamma))


@dataclass(frozen=True)
class StateActionReward:
    """The :data:`Reward` of a decision of ``seconds`` seconds: ``seconds * step(phi) + move`` when the
    action is not keep (the study's rewards: a state's reward per second, a cost per rudder move); it
    does not read ``phi_next``."""

    step: Callable[[np.ndarray], np.ndarray]
    move: float = 0.0
    seconds: int = 1

    def __call__(self, phi: np.ndarray, action: np.ndarray, phi_next: np.ndarray) -> np.ndarray:
        return self.seconds * self.step(phi) + np.where(action == states.KEEP, 0.0, self.move)

    def mean_over_actions(self, phi: np.ndarray) -> np.ndarray:
        """``E_A R(phi, A, .)`` ``(N,)`` with ``A`` uniform over the actions (all but keep cost ``move``)."""
        return self.seconds * self.step(phi) + self.move * (states.N_ACTIONS - 1) / states.N_ACTIONS


def state_action(step: Callable[[np.ndarray], np.ndarray], move: float = 0.0, seconds: int = 1) -> StateActionReward:
    """:class:`StateActionReward` of ``step`` (a state's reward per second), ``move`` and ``seconds``."""
    return StateActionReward(step, float(move), int(seconds))
