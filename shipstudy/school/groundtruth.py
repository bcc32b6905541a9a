"""The school's hidden navigation intent: the ground-truth reward the IRL stage tries to recover.

The thesis (§3.3.4, §4.2.6, §5.2) learns a reward over the 1715 states from the runs of navigation
students whose intent nobody wrote down. The study's synthetic students (:mod:`shipstudy.school`)
steer by looking ahead and scoring the predicted features with *this* reward, so the intent is
known and the learned reward can be compared with it. Nothing downstream of the CSV logs (the
demonstrations, the IRL, the agents) may read this module except to evaluate against it.

The reward is a function of the thesis's four continuous features (rudder ``delta`` [deg],
destination angle ``alpha`` [deg], D_CPA ``d`` [m], max-D_CPA angle ``m`` [deg]; angles positive
to starboard), made of named components:

* ``danger``  = ``-W_DANGER * D(d)``, with ``D(d) = exp(-(d / DANGER_RANGE_M)^2)``: a low D_CPA is
  penalised strongly (D = 0.87 at 150 m, 0.28 at 450 m, 0.03 at 750 m, about 0 beyond 1 km);
* ``heading`` = ``-W_HEADING * (1 - RELAX * D(d)) * (1 - cos(alpha))``: keep the destination
  ahead (0.02 at 12 deg, 0.6 at 67 deg, 2 with the destination astern), less strictly in danger;
* ``rudder``  = ``-W_RUDDER * (delta / RUDDER_SCALE_DEG)^2``: small rudder angles;
* ``evasion`` = ``+W_EVASION * D(d) * tanh(delta / EVASION_RUDDER_DEG) * tanh(m / EVASION_ANGLE_DEG)``:
  when D_CPA is low, rudder towards the side of the safest heading (a positive rudder when the
  max-D_CPA angle is to starboard); rudder to the other side is penalised.

The reward is nonlinear (the danger level gates the heading and evasion terms), mirror-symmetric
(negating ``delta``, ``alpha`` and ``m`` leaves it unchanged), largest at ``alpha = 0`` for any
other values, and non-decreasing in ``d`` (see :func:`reward`'s notes).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from shipstudy import states

W_DANGER = 1.5
"""Weight of the low-D_CPA penalty [reward units]."""
DANGER_RANGE_M = 400.0
"""D_CPA scale of the danger level ``D(d) = exp(-(d / DANGER_RANGE_M)^2)`` [m]."""
W_HEADING = 1.0
"""Weight of the destination-angle penalty."""
RELAX = 0.3
"""Share of the heading penalty waived at full danger (D = 1)."""
W_RUDDER = 0.3
"""Weight of the rudder penalty."""
RUDDER_SCALE_DEG = 27.0
"""Rudder angle at which the rudder penalty equals its weight [deg] (the largest window value)."""
W_EVASION = 0.6
"""Weight of the evasion term (rudder towards the max-D_CPA angle when in danger)."""
EVASION_RUDDER_DEG = 10.0
"""Rudder scale of the evasion term [deg]."""
EVASION_ANGLE_DEG = 5.0
"""Max-D_CPA-angle scale of the evasion term [deg]."""


def danger_level(dcpa):
    """``D(d) = exp(-(d / DANGER_RANGE_M)^2)`` in ``(0, 1]``, 1 at D_CPA 0 [m]."""
    return np.exp(-(np.asarray(dcpa, float) / DANGER_RANGE_M) ** 2)


def components(rudder, dest_angle, dcpa, max_dcpa_angle) -> dict[str, np.ndarray]:
    """The named reward terms; all arguments broadcast together.

    Args:
        rudder: rudder angle [deg], positive to starboard.
        dest_angle: destination angle [deg], positive to starboard.
        dcpa: D_CPA feature [m].
        max_dcpa_angle: max-D_CPA angle [deg], positive to starboard.

    Returns:
        ``{"danger", "heading", "rudder", "evasion"}``, arrays of the broadcast shape.
    """
    delta = np.asarray(rudder, float)
    alpha = np.asarray(dest_angle, float)
    m = np.asarray(max_dcpa_angle, float)
    danger = danger_level(dcpa)
    towards_safe = np.tanh(delta / EVASION_RUDDER_DEG) * np.tanh(m / EVASION_ANGLE_DEG)
    off_course = 1.0 - np.cos(np.radians(alpha))
    return {
        "danger": -W_DANGER * danger,
        "heading": -W_HEADING * (1.0 - RELAX * danger) * off_course,
        "rudder": -W_RUDDER * (delta / RUDDER_SCALE_DEG) ** 2,
        "evasion": W_EVASION * danger * towards_safe,
    }


def reward(rudder, dest_angle, dcpa, max_dcpa_angle) -> np.ndarray:
    """The ground-truth reward of continuous features (sum of :func:`components`), vectorised.

    Notes:
        Non-decreasing in D_CPA: ``dr/dD = -W_DANGER + W_EVASION * tanh * tanh + W_HEADING *
        RELAX * (1 - cos(alpha)) <= -1.5 + 0.6 + 0.6 < 0`` and ``D`` falls with ``d``.

    Returns:
        Array of the broadcast shape of the arguments.
    """
    return sum(components(rudder, dest_angle, dcpa, max_dcpa_angle).values())


def reward_vector() -> np.ndarray:
    """The reward of every state at its window values (:func:`shipstudy.states.decode_many`).

    Returns:
        ``(N_STATES,)`` = ``(1715,)`` float array, indexed like :mod:`shipstudy.states`.
    """
    phi = states.decode_many(np.arange(states.N_STATES))
    return reward(phi[:, 0], phi[:, 1], phi[:, 2], phi[:, 3])


@dataclass
class GroundTruthReward:
    """The ground truth as an environment reward (``reward(obs, events) -> dict``, see
    :mod:`shipstudy.sim.rewards`), on the continuous observation, with the channel penalty."""

    channel: float = -1.0
    """Penalty on leaving the channel (as :class:`shipstudy.sim.rewards.StateReward`)."""

    def __call__(self, obs: np.ndarray, events: dict) -> dict[str, float]:
        terms = {k: float(v) for k, v in components(*np.asarray(obs, float)[:4]).items()}
        terms["channel"] = self.channel if events.get("left_channel") else 0.0
        return terms
