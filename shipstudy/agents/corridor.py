"""A tiny environment with a known optimal policy, for testing learners (:mod:`shipstudy.agents.dqn`).

It has the shape of the batched ship environments (:class:`shipstudy.agents.vecenv.ShipVecEnv`):
``reset(seed) -> obs (B, 1)``, ``step(actions) -> (obs, reward, terminated, truncated, info)``
with ``info["terminal"]``, ``info["final_observation"]`` and ``info["episodes"]``, and auto-reset.
"""

from __future__ import annotations

import numpy as np


class Corridor:
    """``B`` corridors of ``length`` cells: start in the middle, reward 1 at the right end (absorbing).

    Actions: 0 left, 1 stay, 2 right; a step costs ``step_cost``. Reaching the right end ends the
    episode with reward 1 (absorbing); the left end is a wall. The optimal policy is "right" in
    every cell, whatever the discount. Observation: the cell index, ``(B, 1)`` float32.
    """

    n_actions = 3
    observation_size = 1

    def __init__(self, n_envs: int = 8, length: int = 7, step_cost: float = 0.01, max_steps: int = 50):
        self.n_envs, self.length, self.step_cost, self.max_steps = n_envs, length, step_cost, max_steps
        self.obs_low = np.array([0.0], np.float32)
        self.obs_high = np.array([length - 1.0], np.float32)

    def reset(self, seed: int | None = None) -> np.ndarray:
        self.rng = np.random.default_rng(seed)
        self.pos = self.rng.integers(0, self.length - 1, self.n_envs)
        self.steps = np.zeros(self.n_envs, int)
        self.returns = np.zeros(self.n_envs)
        return self.pos[:, None].astype(np.float32)

    def step(self, actions):
        self.pos = np.clip(self.pos + np.asarray(actions) - 1, 0, self.length - 1)
        self.steps += 1
        arrived = self.pos == self.length - 1
        reward = np.where(arrived, 1.0, -self.step_cost)
        truncated = (self.steps >= self.max_steps) & ~arrived
        self.returns += reward
        final = self.pos[:, None].astype(np.float32)
        done = np.flatnonzero(arrived | truncated)
        info = {"terminal": arrived, "final_observation": final,
                "episodes": {"index": done, "return": self.returns[done].copy(),
                             "length": self.steps[done].copy(), "arrived": arrived[done],
                             "collided": np.zeros(len(done), bool), "truncated": truncated[done]}}
        self.pos[done] = self.rng.integers(0, self.length - 1, len(done))
        self.steps[done] = 0
        self.returns[done] = 0.0
        return self.pos[:, None].astype(np.float32), reward, arrived, truncated, info
