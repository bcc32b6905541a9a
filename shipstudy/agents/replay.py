"""Experience replay of the DQN: a ring buffer and the n-step transitions that fill it (thesis §4.1.2).

The thesis trains its DQN with keras-rl (§4.1.2) and gives none of its settings; the buffer, its
size and the n-step returns are the study's.

:class:`NStepCollector` turns the one-step transitions of ``B`` batched environments into
``n``-step ones (each with its own discount), and :class:`ReplayBuffer` keeps the latest of them
for :func:`shipstudy.agents.dqn.train` to draw minibatches from, uniformly.
"""

from __future__ import annotations

import numpy as np
import torch


class ReplayBuffer:
    """A ring buffer of transitions ``(obs, action, reward, next_obs, terminal, discount)`` in NumPy arrays.

    ``reward`` is the discounted sum of the rewards the transition spans and ``discount`` the
    factor its bootstrap value is multiplied by (``gamma`` for a one-step transition, ``gamma^m``
    for one of ``m`` steps, see :class:`NStepCollector`).
    """

    def __init__(self, capacity: int, observation_size: int):
        self.obs = np.zeros((capacity, observation_size), np.float32)
        self.next_obs = np.zeros((capacity, observation_size), np.float32)
        self.actions = np.zeros(capacity, np.int64)
        self.rewards = np.zeros(capacity, np.float32)
        self.terminal = np.zeros(capacity, np.float32)
        self.discount = np.zeros(capacity, np.float32)
        self.capacity, self.size, self.cursor = capacity, 0, 0

    def add(self, obs, actions, rewards, next_obs, terminal, discount) -> None:
        """Store a batch of ``n`` transitions (arrays with ``n`` rows)."""
        n = len(actions)
        idx = (self.cursor + np.arange(n)) % self.capacity
        self.obs[idx], self.next_obs[idx], self.actions[idx] = obs, next_obs, actions
        self.rewards[idx], self.terminal[idx], self.discount[idx] = rewards, terminal, discount
        self.cursor = (self.cursor + n) % self.capacity
        self.size = min(self.size + n, self.capacity)

    @property
    def columns(self) -> tuple[np.ndarray, ...]:
        """The stored arrays in minibatch order: ``(obs, actions, rewards, next_obs, terminal, discount)``."""
        return self.obs, self.actions, self.rewards, self.next_obs, self.terminal, self.discount

    def sample_indices(self, batch_size: int, rng: np.random.Generator) -> np.ndarray:
        """The rows of a minibatch ``(batch_size,)``, drawn uniformly with replacement (one draw from ``rng``)."""
        return rng.integers(0, self.size, batch_size)

    def sample(self, batch_size: int, rng: np.random.Generator) -> tuple[torch.Tensor, ...]:
        """A minibatch drawn uniformly with replacement, as torch tensors (:attr:`columns`' order)."""
        i = self.sample_indices(batch_size, rng)
        return tuple(torch.from_numpy(a[i]) for a in self.columns)


class NStepCollector:
    """Turns the one-step transitions of ``B`` environments into ``n``-step ones (Sutton 1988).

    Each environment keeps its last ``n`` (obs, action) pairs with their discounted return so far
    ``G`` and discount ``D``. A new reward ``r`` adds ``D * r`` to every pending ``G`` and multiplies
    ``D`` by ``gamma`` (or by the step's own discount, when the environment gives one). When
    ``n`` are pending the oldest leaves as the transition
    ``(obs, action, G, next_obs, terminal=False, D = gamma^n)``; when the episode ends, all pending
    ones leave with the episode's last observation (and its terminal flag). With ``n = 1`` this
    is the plain one-step transition.
    """

    def __init__(self, n: int, gamma: float, n_envs: int, observation_size: int):
        self.n, self.gamma = int(n), float(gamma)
        self.obs = np.zeros((self.n, n_envs, observation_size), np.float32)
        self.actions = np.zeros((self.n, n_envs), np.int64)
        self.ret = np.zeros((self.n, n_envs))
        self.disc = np.ones((self.n, n_envs))
        self.count = np.zeros(n_envs, int)

    def push(self, obs, actions, rewards, next_obs, ended, terminal, learn,
             discount=None) -> tuple[np.ndarray, ...]:
        """Add one step of every environment (rows with ``learn`` False are skipped); returns the
        finished transitions ``(obs, actions, returns, next_obs, terminal, discount)``.

        ``discount`` ``(B,)``, if given, is this step's own discount per environment in place of
        ``gamma`` (an environment whose steps last several seconds, and may end inside one, says
        how many: ``gamma_per_second ** seconds``)."""
        envs = np.flatnonzero(learn)
        slot = self.count[envs]
        self.obs[slot, envs], self.actions[slot, envs] = obs[envs], actions[envs]
        self.ret[slot, envs], self.disc[slot, envs] = 0.0, 1.0
        self.count[envs] += 1
        pending = np.arange(self.n)[:, None] < self.count[None, :]
        self.ret += np.where(pending, self.disc * np.where(learn, rewards, 0.0)[None, :], 0.0)
        factor = self.gamma if discount is None else np.asarray(discount, float)[None, :]
        self.disc = np.where(pending & learn[None, :], self.disc * factor, self.disc)
        out = []
        flush = np.flatnonzero(learn & ended)  # every pending transition, to the episode's end
        for j in range(self.n):
            e = flush[self.count[flush] > j]
            out.append((self.obs[j, e], self.actions[j, e], self.ret[j, e], next_obs[e], terminal[e],
                        self.disc[j, e]))
        self.count[flush] = 0
        full = np.flatnonzero(learn & ~ended & (self.count == self.n))  # the oldest, n steps on
        out.append((self.obs[0, full], self.actions[0, full], self.ret[0, full], next_obs[full],
                    np.zeros(len(full), bool), self.disc[0, full]))
        for a in (self.obs, self.actions, self.ret, self.disc):
            a[:, full] = np.roll(a[:, full], -1, axis=0)
        self.count[full] -= 1
        return tuple(np.concatenate(parts) for parts in zip(*out))
