"""The backward pass of Wulfmeier et al.'s Algorithm 1: a stationary MaxEnt policy, and its gradients.

Thesis §2.4.3 and §4.2.6. Wulfmeier, Ondrúška and Posner (2015, "Maximum Entropy Deep Inverse
Reinforcement Learning", Algorithm 1) solve the MDP of each epoch's reward by *approximate value
iteration*: infinite-horizon soft value iteration, ``Q(s, a) = r(s) + gamma sum_s' P[s, a, s'] V(s')``,
``V(s) = log sum_a exp Q(s, a)``, iterated to a tolerance, whose MaxEnt policy
``pi(a | s) = exp(Q(s, a) - V(s))`` is the same at every step. The study's fit
(:mod:`shipstudy.irl.maxent`) solves a finite-horizon problem instead, whose policy changes with
the steps left (``backward="finite"``, the default); ``backward="stationary"`` uses this module, so
that the two can be compared on the same fit (:mod:`shipstudy.irl.diagnosis`).

With a stationary policy the gradient in the reward of the demos' mean action log-likelihood per
step, ``L = mean_{n, t} log pi(a_t | s_t)``, has a closed form. For a reward per state,
``d log pi(a | s) / d r = gamma (P[s, a, :] - P_pi[s, :]) M`` with ``M = (I - gamma P_pi)^-1`` the
discounted occupancy of the policy (the terms of the state itself cancel), so::

    dL/dr = gamma * y,   y = c + gamma * P_pi^T y,   c = mean_{n, t} (P[s_t, a_t, :] - P_pi[s_t, :]) / T

where ``c`` pushes the demos' chosen actions through ``P`` less the policy's own, and ``y`` is
found by iterating its equation (a contraction by ``gamma``). For a reward per state and action,
``dL/dr(x, b) = mu_sa(x, b) + pi(b | x) (gamma y(x) - mu_s(x))``, with ``mu_s`` and ``mu_sa`` the demos'
state and (state, action) visits per step. The visitation gap of Algorithm 1 needs no more than
the policy: ``E[mu]`` is rolled forward from the demos' start states as for the finite horizon.
"""

from __future__ import annotations

import numpy as np
import torch

from shipstudy.irl.problem import prepare
from shipstudy.mdp.solvers import TransitionOperator, soft_value_iteration

__all__ = ["VI_TOL", "log_policy", "likelihood_gradient", "stationary_likelihood_gradient"]

VI_TOL = 1e-6
"""Soft value iteration stops when the values are within this of the fixed point (the tolerance of
the plain implementation of issue 28; :func:`shipstudy.mdp.solvers.soft_value_iteration`)."""
SWEEP_TOL = 1e-12
"""The gradient's sweep ``y = c + gamma P_pi^T y`` stops when a step changes ``y`` by less than this
(in L1, per step of the demos)."""
MAX_SWEEPS = 100_000
"""Most sweeps of that iteration before RuntimeError."""


def log_policy(op: TransitionOperator, reward: torch.Tensor, gamma: float, tol: float = VI_TOL) -> torch.Tensor:
    """``log pi(a | s)`` of the infinite-horizon soft values, actions first ``(n_actions, n_states)``.

    Args:
        op: the prepared ``P``.
        reward: float64, ``(n_states,)`` or actions first ``(n_actions, n_states)``.
        gamma: discount, below 1.
        tol: of the soft value iteration.
    """
    r = reward.numpy() if reward.dim() == 1 else reward.t().numpy()  # the public layout is states first
    v, q = soft_value_iteration(op, r, gamma, tol=tol)
    return torch.from_numpy(np.ascontiguousarray((q - v[:, None]).T))


@torch.no_grad()
def likelihood_gradient(op: TransitionOperator, policy: torch.Tensor, mu_s: torch.Tensor, mu_sa: torch.Tensor,
                        gamma: float, state_action: bool) -> torch.Tensor:
    """``dL/dr`` of the module docstring for a stationary policy.

    Args:
        op: the prepared ``P``.
        policy: ``pi(a | s)``, actions first ``(n_actions, n_states)``.
        mu_s: the demos' state visits per step, ``(n_states,)`` (summing to 1).
        mu_sa: the demos' (state, action) visits per step, actions first ``(n_actions, n_states)``.
        gamma: discount of the soft values.
        state_action: the reward is per state and action.

    Returns:
        ``(n_states,)``, or actions first ``(n_actions, n_states)`` with ``state_action``.
    """
    c = op.push(mu_sa - policy * mu_s)
    y = c.clone()
    for _ in range(MAX_SWEEPS):
        step = op.push(policy * y).mul_(gamma).add_(c)
        change = float((step - y).abs().sum())
        y = step
        if change <= SWEEP_TOL:
            break
    else:
        raise RuntimeError(f"the stationary likelihood sweep did not converge in {MAX_SWEEPS} sweeps")
    if not state_action:
        return gamma * y
    return mu_sa + policy * (gamma * y - mu_s)


def stationary_likelihood_gradient(P, reward, gamma: float, demos, horizon: int | None = None,
                                   tol: float = VI_TOL) -> np.ndarray:
    """Gradient in the reward of the demos' mean action log-likelihood under the stationary MaxEnt policy.

    The public form of :func:`likelihood_gradient` (what a fit with ``backward="stationary"`` and the
    likelihood objective follows), for tests and readers.

    Args:
        P: ``(n_states, n_actions, n_states)`` or a :class:`shipstudy.mdp.solvers.TransitionOperator`.
        reward: ``(n_states,)``, or ``(n_states, n_actions)`` for a reward per state and action.
        gamma: discount, below 1.
        demos: ``(n_trajectories, length, 2+)`` of ``(state, action, ...)``.
        horizon: steps counted, at most the demo length (default: the length).
        tol: of the soft value iteration.

    Returns:
        ``d L / d reward``, the shape of ``reward``.
    """
    reward = np.asarray(reward, dtype=float)
    pb = prepare(np.zeros((reward.shape[0], 1)), P, demos, horizon)
    state_action = reward.ndim == 2
    r = torch.from_numpy(np.ascontiguousarray(reward.T))  # actions first
    policy = log_policy(pb.op, r, gamma, tol).exp()
    mu_s = torch.from_numpy(pb.mu_demo / pb.horizon)
    mu_sa = torch.from_numpy(np.ascontiguousarray(pb.mu_demo_sa.T) / pb.horizon)
    grad = likelihood_gradient(pb.op, policy, mu_s, mu_sa, gamma, state_action)
    return grad.t().numpy() if state_action else grad.numpy()
