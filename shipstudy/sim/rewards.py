"""Rewards as named components (HighwayEnv style): a dict of terms, summed, and reported in ``info``.

A reward is any callable ``reward(obs, events) -> dict[str, float]`` where ``obs`` is the
observation after the step (the four features, ``(4,)``) and ``events`` holds the booleans
``arrived``, ``collided``, ``left_channel`` and ``grounded``. The environment sums the components. The hand-made
reward of the earlier agent, the learned reward and the hidden ground-truth reward of the school
are interchangeable parts.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from shipstudy import states


@dataclass
class EventReward:
    """The default reward: terms for arriving, colliding, leaving the channel and running aground
    (the collision's)."""

    arrival: float = 1.0
    """Reward on reaching the destination."""
    collision: float = -1.0
    """Reward on a collision."""
    channel: float = -1.0
    """Reward on leaving the channel (the thesis's out-of-channel penalty, §4.2.2)."""

    def __call__(self, obs: np.ndarray, events: dict) -> dict[str, float]:
        return {
            "arrival": self.arrival if events["arrived"] else 0.0,
            "collision": self.collision if events["collided"] else 0.0,
            "channel": self.channel if events["left_channel"] else 0.0,
            "grounding": self.collision if events.get("grounded") else 0.0,
        }


@dataclass
class StateReward:
    """A reward per discrete state (learned or ground truth), plus the channel penalty.

    ``table[encode(obs)]`` for the state the continuous observation falls in (thesis §4.2.2, §3.3.4).
    """

    table: np.ndarray
    """Reward per state ``(N_STATES,)``."""
    channel: float = -1.0
    """Penalty on leaving the channel, added to the state reward (thesis §4.2.2)."""

    def __call__(self, obs: np.ndarray, events: dict) -> dict[str, float]:
        s = int(states.encode_observation(obs))
        return {"state": float(self.table[s]), "channel": self.channel if events["left_channel"] else 0.0}
