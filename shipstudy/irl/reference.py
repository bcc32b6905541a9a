"""Wulfmeier et al.'s Algorithm 1, written plainly: the reference the study's deep fit is held against.

Thesis §2.4.3 and §4.2.6. Issue 28 found a plain implementation of Maximum Entropy Deep IRL
(Wulfmeier, Ondrúška and Posner 2015, Algorithm 1) three to five times better than the study's fit
on a second objectworld generator (:class:`shipstudy.irl.objectworld.ReviewerWorld`). This module is
that implementation, as the issue describes it, in one function of dense torch arrays that shares
nothing with :mod:`shipstudy.irl.maxent` but the inputs' layout, so that the two can be compared
(:mod:`shipstudy.irl.diagnosis`; it runs on the solvers' thread count,
:data:`shipstudy.mdp.solvers.SOLVER_THREADS`). Each epoch:

1. ``r = f_theta(features)``, an MLP ``n_features -> 32 -> 32 -> 1`` with ReLU, float64, PyTorch's
   default initialisation;
2. infinite-horizon soft value iteration, ``Q = r + gamma P V``, ``V = log sum_a exp Q``, until no
   value moves by more than :data:`VI_TOL`, and the MaxEnt policy ``pi = exp(Q - V)``;
3. ``E[mu]``: the policy's expected state visits over the demos' length, from the demos' empirical
   start-state distribution;
4. ``theta`` ascends ``dr/dtheta . (mu_demo - E[mu])``, with ``mu_demo`` the demos' visits per
   trajectory (not divided by the length), by Adam with weight decay.

One liberty, for speed only: each epoch's value iteration starts from the last epoch's values
(the paper starts from ``V = -inf``); it stops at the same tolerance of the same fixed point.
"""

from __future__ import annotations

import numpy as np
import torch
from torch import nn

from shipstudy.mdp.solvers import solver_threads

__all__ = ["VI_TOL", "wulfmeier_reference"]

VI_TOL = 1e-6
"""Soft value iteration stops when the largest change of a value in a sweep is below this."""
MAX_SWEEPS = 100_000
"""Most sweeps of one value iteration before RuntimeError."""


def _network(n_features: int, hidden: tuple[int, ...], seed: int) -> nn.Module:
    """The reward MLP, ReLU hidden layers and a linear output, float64, seeded."""
    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(seed)
        layers, width = [], n_features
        for h in hidden:
            layers += [nn.Linear(width, h), nn.ReLU()]
            width = h
        return nn.Sequential(*layers, nn.Linear(width, 1)).double()


def _soft_values(P: torch.Tensor, r: torch.Tensor, gamma: float, v: torch.Tensor) -> torch.Tensor:
    """Infinite-horizon soft values ``(n_states,)`` from ``v``; ``P`` is ``(n_states * n_actions, n_states)``
    (row ``s * n_actions + a`` is ``P[s, a, :]``)."""
    n_states = r.shape[0]
    for _ in range(MAX_SWEEPS):
        new = torch.logsumexp(r[:, None] + gamma * (P @ v).view(n_states, -1), dim=1)
        if float((new - v).abs().max()) < VI_TOL:
            return new
        v = new
    raise RuntimeError(f"soft value iteration did not converge in {MAX_SWEEPS} sweeps")


@torch.no_grad()
def _visitation_gap(P: torch.Tensor, r: torch.Tensor, gamma: float, v: torch.Tensor, start: torch.Tensor,
                    mu_demo: torch.Tensor, length: int) -> tuple[torch.Tensor, torch.Tensor]:
    """One epoch's MDP solve, ``P`` as in :func:`_soft_values`: ``(mu_demo - E[mu], V)``."""
    n_states = r.shape[0]
    v = _soft_values(P, r, gamma, v)
    policy = torch.exp(r[:, None] + gamma * (P @ v).view(n_states, -1) - v[:, None])  # (n_states, n_actions)
    d, mu = start.clone(), torch.zeros_like(start)
    for _ in range(length):
        mu += d
        d = (d[:, None] * policy).reshape(-1) @ P  # sum_{s, a} d(s) pi(a | s) P[s, a, :]
    return mu_demo - mu, v


@solver_threads()
def wulfmeier_reference(features, P, demos, gamma: float = 0.9, epochs: int = 200, lr: float = 0.01,
                        l2: float = 1e-4, hidden: tuple[int, ...] = (32, 32), seed: int = 0) -> np.ndarray:
    """Maximum Entropy Deep IRL by Algorithm 1 of Wulfmeier et al. (2015), as the module docstring says.

    Args:
        features: ``(n_states, n_features)``, given to the network as they are.
        P: ``(n_states, n_actions, n_states)``.
        demos: ``(n_trajectories, length, 2+)`` of ``(state, action, ...)``.
        gamma: discount, below 1.
        epochs: gradient steps.
        lr: Adam step size.
        l2: Adam's weight decay.
        hidden: hidden layer widths.
        seed: seeds the initial weights.

    Returns:
        The reward of the last parameters, ``(n_states,)``.
    """
    P = np.asarray(P, dtype=float)
    P_t = torch.from_numpy(P.reshape(-1, P.shape[2]))  # (n_states * n_actions, n_states)
    states = np.asarray(demos)[..., 0].astype(np.int64)
    n_states, (n_demos, length) = P.shape[0], states.shape
    mu_demo = torch.from_numpy(np.bincount(states.ravel(), minlength=n_states) / n_demos)
    start = torch.from_numpy(np.bincount(states[:, 0], minlength=n_states) / n_demos)
    x = torch.as_tensor(np.asarray(features, dtype=float))
    model = _network(x.shape[1], hidden, seed)
    optimiser = torch.optim.Adam(model.parameters(), lr=lr, weight_decay=l2)
    v = torch.zeros(n_states, dtype=torch.float64)
    for _ in range(epochs):
        r = model(x).squeeze(1)
        gap, v = _visitation_gap(P_t, r.detach(), gamma, v, start, mu_demo, length)
        optimiser.zero_grad()
        r.backward(-gap)  # ascend: the optimiser descends
        optimiser.step()
    with torch.no_grad():
        return model(x).squeeze(1).numpy()
