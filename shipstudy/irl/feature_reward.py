"""A reward of the four continuous features, second by second, and a cost per rudder move.

The rewards learned under the simulator's own dynamics (the trajectory fit,
:mod:`shipstudy.irl.trajectory`; ML-IRL, :mod:`shipstudy.agents.mlirl`) are functions of a
moment's features ``phi = (rudder, destination angle, D_CPA, max-D_CPA angle)``, not of a state
window: linear in the basis of :mod:`shipstudy.manoeuvres.basis` (``theta``), or a deep network
(:class:`shipstudy.irl.trajectory.DeepReward`). :class:`FeatureReward` is either, with what the
other stages read of it:

* :meth:`FeatureReward.step`: the reward of features ``(..., 4)``, per second;
* :attr:`FeatureReward.move`: the cost of a decision that moves the rudder window;
* :meth:`FeatureReward.state_table` / :meth:`FeatureReward.action_table`: the reward at the 1715
  states' window values (``(N_STATES,)``, or ``(N_STATES, N_ACTIONS)`` with the move cost), what
  fig. 5.4, the recovery measures and the tabular agents read, as of the other fits;
* :meth:`FeatureReward.plan_values`: a plan's discounted reward, for the choice likelihood;
* :meth:`FeatureReward.to_arrays` / :meth:`FeatureReward.from_arrays`: an artifact's arrays.
"""

from __future__ import annotations

import numpy as np

from shipstudy import states
from shipstudy.irl import trajectory
from shipstudy.manoeuvres import basis


class FeatureReward:
    """A linear reward over the basis (``theta (N_TERMS,)``) or a deep one (``network``); see the module docstring."""

    def __init__(self, theta: np.ndarray | None = None, network: trajectory.DeepReward | None = None):
        if (theta is None) == (network is None):
            raise ValueError("a feature reward is linear (theta) or deep (network), one of the two")
        self.theta = None if theta is None else np.asarray(theta, float)
        self.network = network
        if self.theta is not None and self.theta.shape != (basis.N_TERMS,):
            raise ValueError(f"theta must have the basis's {basis.N_TERMS} terms, not {self.theta.shape}")

    @property
    def kind(self) -> str:
        return "linear" if self.theta is not None else "deep"

    @property
    def move(self) -> float:
        """Reward of a decision that moves the rudder window (a cost when negative)."""
        return float(self.theta[-1]) if self.theta is not None else float(self.network.move.detach())

    def step(self, phi: np.ndarray) -> np.ndarray:
        """The reward per second of features ``(..., 4)``, ``(...)``."""
        if self.theta is not None:
            return basis.state_terms(phi) @ self.theta[:-1]
        return self.network.reward(phi)

    def state_table(self) -> np.ndarray:
        """``(N_STATES,)``: :meth:`step` at every state's window values."""
        return self.step(states.decode_many(np.arange(states.N_STATES)))

    def action_table(self) -> np.ndarray:
        """``(N_STATES, N_ACTIONS)``: the state's reward and the move cost on port and starboard."""
        move = np.where(np.arange(states.N_ACTIONS) == states.KEEP, 0.0, self.move)
        return self.state_table()[:, None] + move[None, :]

    def plan_values(self, features: np.ndarray, moved: np.ndarray, gamma: float, every: int,
                    delta: int) -> np.ndarray:
        """``(...)``: each plan's ``sum_t gamma^t r(phi_t)`` (samples every ``every`` s, each for ``every``
        seconds) ``+ move * sum_j gamma^(j delta) moved_j``, of features ``(..., S, 4)`` and moves ``(..., J)``."""
        if self.theta is not None:
            return basis.discounted_sums(features, moved, gamma, every, delta) @ self.theta
        weight = every * gamma ** (every * np.arange(1, features.shape[-2] + 1))
        moves = np.asarray(moved, float) @ (gamma ** (delta * np.arange(moved.shape[-1])))
        return self.step(features) @ weight + self.move * moves

    def range(self) -> tuple[float, float]:
        """The smallest and largest :meth:`step` over :func:`shipstudy.manoeuvres.basis.corner_grid`."""
        r = self.step(basis.corner_grid())
        return float(r.min()), float(r.max())

    def to_arrays(self) -> dict[str, np.ndarray]:
        """The arrays of an artifact: ``theta``, or the network's ``deep/...`` weights."""
        return {"theta": self.theta} if self.theta is not None else trajectory.network_arrays(self.network)

    @classmethod
    def from_arrays(cls, arrays: dict[str, np.ndarray]) -> "FeatureReward":
        """The reward of :meth:`to_arrays`."""
        if "theta" in arrays:
            return cls(theta=arrays["theta"])
        return cls(network=trajectory.network_from_arrays(arrays))
