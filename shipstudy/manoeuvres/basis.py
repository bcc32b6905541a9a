"""The reward's basis over the thesis's four features: what a linear reward learned from manoeuvres is made of.

A reward learned from simulated manoeuvres (:mod:`shipstudy.irl.trajectory`) is linear in a basis
of the four features of a moment (thesis §3.3; rudder ``delta``, destination angle ``alpha``, D_CPA
``d``, max-D_CPA angle ``m``), added up second by second, and a cost per rudder move:

* **D_CPA**: hat functions (piecewise-linear interpolation) on the knots :data:`DCPA_KNOTS_M`, 0,
  the seven D_CPA window values (thesis §3.3.2, finer where danger is) and the cap; the one at the
  cap is left out (a constant does not change a choice);
* **|destination angle|**: hats on :data:`ANGLE_KNOTS_DEG` (the window values, then 120 and 180),
  the one at 0 left out;
* **rudder**: ``(delta / 27)^2`` and ``|delta| / 27``, a smooth cost of its size;
* **evasion**: for the four lowest D_CPA knots, the D_CPA hat times
  ``clip(delta / 15) * clip(m / 6)``: the rudder towards the side of the max-D_CPA angle when a
  danger is near, the use the thesis gives that feature (§3.3.3: where the safest heading lies);
* **moves**: one per action that changes the rudder window (a decision's, not a second's).

Every term is mirror-symmetric (negating ``delta``, ``alpha`` and ``m`` leaves it unchanged), so
mirroring the demonstrations, as the thesis did (§3.1.4), would add nothing: the basis is mirrored
by construction. The school's intent is not read; how close a basis can come to it is measured
only to report (notebook 04).

:func:`discounted_sums` turns the features along plans (:mod:`shipstudy.manoeuvres.rollout`) into
the fits' inputs; :class:`shipstudy.irl.feature_reward.FeatureReward` is a reward made of it.
"""

from __future__ import annotations

import numpy as np

from shipstudy import states

DCPA_KNOTS_M = np.array([0.0, 150.0, 500.0, 950.0, 1500.0, 2150.0, 2900.0, 3750.0, 4200.0])
"""Knots of the D_CPA hats [m]: 0, the window values, the cap."""
ANGLE_KNOTS_DEG = np.array([0.0, 12.0, 32.0, 67.0, 120.0, 180.0])
"""Knots of the |destination angle| hats [deg]."""
RUDDER_SCALE_DEG = 27.0
"""The rudder terms' scale [deg] (the largest window value)."""
EVASION_RUDDER_DEG = 15.0
"""Rudder at which the evasion term saturates [deg] (a window value)."""
EVASION_ANGLE_DEG = 6.0
"""Max-D_CPA angle at which the evasion term saturates [deg] (a window value)."""
N_EVASION = 4
"""The evasion term is taken at this many of the lowest D_CPA knots."""


def hats(x: np.ndarray, knots: np.ndarray) -> np.ndarray:
    """Hat functions ``(..., len(knots))`` of ``x`` ``(...)``: linear interpolation weights on the knots
    (clipped to their range; each row sums to 1)."""
    x = np.clip(np.asarray(x, float), knots[0], knots[-1])
    i = np.clip(np.searchsorted(knots, x, side="right") - 1, 0, len(knots) - 2)
    frac = (x - knots[i]) / (knots[i + 1] - knots[i])
    out = np.zeros(x.shape + (len(knots),))
    np.put_along_axis(out, i[..., None], (1.0 - frac)[..., None], axis=-1)
    np.put_along_axis(out, (i + 1)[..., None], frac[..., None], axis=-1)
    return out


def names() -> list[str]:
    """Names of the basis terms, in order (the state terms, then ``moves``)."""
    return ([f"D_CPA {k:g} m" for k in DCPA_KNOTS_M[:-1]] + [f"|dest angle| {k:g} deg" for k in ANGLE_KNOTS_DEG[1:]]
            + ["rudder^2", "|rudder|"] + [f"evasion at D_CPA {k:g} m" for k in DCPA_KNOTS_M[:N_EVASION]] + ["moves"])


N_TERMS = len(names())
"""Size of the basis (state terms and the move cost)."""


def state_terms(phi: np.ndarray) -> np.ndarray:
    """The basis's state terms ``(..., N_TERMS - 1)`` of features ``(..., 4)``."""
    phi = np.asarray(phi, float)
    rudder, dest, dcpa, angle = phi[..., 0], phi[..., 1], phi[..., 2], phi[..., 3]
    d = hats(dcpa, DCPA_KNOTS_M)[..., :-1]
    a = hats(np.abs(dest), ANGLE_KNOTS_DEG)[..., 1:]
    r = rudder / RUDDER_SCALE_DEG
    towards = np.clip(rudder / EVASION_RUDDER_DEG, -1, 1) * np.clip(angle / EVASION_ANGLE_DEG, -1, 1)
    return np.concatenate([d, a, (r ** 2)[..., None], np.abs(r)[..., None], d[..., :N_EVASION] * towards[..., None]],
                          axis=-1)


def discounted_sums(features: np.ndarray, moved: np.ndarray, gamma: float, every: int, delta: int) -> np.ndarray:
    """Each plan's discounted basis sum ``(..., N_TERMS)``: ``sum_t gamma^t b(phi_t)`` over the seconds
    (the samples every ``every`` s, each standing for ``every`` seconds) and ``sum_j gamma^(j delta)``
    over the window moves.

    Args:
        features: ``(..., S, 4)`` along the plans, sample ``s`` at second ``(s + 1) every``.
        moved: ``(..., J)`` bool, whether action ``j`` moved the rudder window
            (:func:`shipstudy.manoeuvres.library.moves`).
        gamma: discount per second.
    """
    n_samples, n_actions = features.shape[-2], moved.shape[-1]
    weight = every * gamma ** (every * np.arange(1, n_samples + 1))
    terms = np.einsum("...sf,s->...f", state_terms(features), weight)
    move = np.asarray(moved, float) @ (gamma ** (delta * np.arange(n_actions)))
    return np.concatenate([terms, move[..., None]], axis=-1)


def state_table(theta: np.ndarray) -> np.ndarray:
    """The reward of a linear ``theta`` ``(N_TERMS,)`` at every state's window values ``(N_STATES,)``
    (the moves left out: a state's reward)."""
    return state_terms(states.decode_many(np.arange(states.N_STATES))) @ np.asarray(theta, float)[:-1]


def action_table(theta: np.ndarray) -> np.ndarray:
    """The reward per state and action ``(N_STATES, N_ACTIONS)``: the state's, plus the move cost on
    port and starboard (as :mod:`shipstudy.irl.forms`' ``situation`` form)."""
    move = np.where(np.arange(states.N_ACTIONS) == states.KEEP, 0.0, float(theta[-1]))
    return state_table(theta)[:, None] + move[None, :]


def corner_grid() -> np.ndarray:
    """Features ``(N, 4)`` spanning what the basis can tell apart: every rudder window value, every
    D_CPA knot, every destination-angle knot on both sides, every max-D_CPA window value."""
    axes = (states.RUDDER_VALUES, np.concatenate([-ANGLE_KNOTS_DEG[:0:-1], ANGLE_KNOTS_DEG]), DCPA_KNOTS_M,
            states.MAX_DCPA_ANGLE_VALUES)
    return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 4)
