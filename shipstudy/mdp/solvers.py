"""Tabular MDP tools over plain arrays: value iteration, soft value iteration, visitation frequencies.

This is the planning half of the thesis's Deep MaxEnt IRL (background §2.4.3, method §4.2.6, over
the 1715-state grid of §4.2.1 and the transition matrix of §4.2.4): the IRL stage
(:mod:`shipstudy.irl.maxent`) calls these functions once per epoch, and the evaluation uses them to score
a learned reward. Nothing here knows about ships; it sees arrays only.

Conventions, used by every function below:

* ``P[s, a, s']`` is the probability of moving to state ``s'`` when action ``a`` is taken in state
  ``s``. Its shape is ``(n_states, n_actions, n_states)`` and every row ``P[s, a, :]`` sums to 1.
* ``reward`` is per state, shape ``(n_states,)``, received in the state the agent is in, before it
  acts: ``Q(s, a) = reward(s) + gamma * sum_s' P[s, a, s'] V(s')``; or per state and action,
  ``(n_states, n_actions)``: ``Q(s, a) = reward(s, a) + gamma * sum_s' P[s, a, s'] V(s')`` (a cost
  of the action itself, such as moving the rudder, needs this form). Every function takes either.
* Hard-max (optimal) values: ``V(s) = max_a Q(s, a)``. Soft (MaxEnt) values:
  ``V(s) = log sum_a exp Q(s, a)`` and the MaxEnt policy ``policy(a | s) = exp(Q(s, a) - V(s))``.
* ``horizon=None`` means the discounted infinite-horizon problem, iterated to convergence
  (``gamma < 1``). An integer ``horizon = T`` means ``T`` decision steps ``t = 0 .. T-1`` with
  time-indexed arrays ``V[t]``, ``Q[t]``; the last step ``t = T-1`` has no future, so
  ``Q[T-1](s, a) = reward(s)``. Discounting by ``gamma`` applies in both cases.
* A policy is a deterministic action per state (int, ``(n_states,)``), a stationary distribution
  ``(n_states, n_actions)``, or (for finite horizons) a time-varying one ``(T, n_states, n_actions)``.
* ``start`` is a distribution over start states, ``(n_states,)``, or one start state (int).

Every function accepts ``P`` either as a NumPy array or as a :class:`TransitionOperator` prepared
once by :func:`~shipstudy.mdp.transition_operator.as_operator`, which holds ``P`` as a dense or a
sparse (torch CSR) matrix, chosen by size and density (:mod:`shipstudy.mdp.transition_operator`,
with the conversions between the public layout here, states first, and the operator's, actions
first). A fit that solves the same MDP every epoch should prepare it once.
"""

from __future__ import annotations

from contextlib import contextmanager

import numpy as np
import torch

from shipstudy.mdp.transition_operator import (
    TransitionOperator,
    as_operator,
    policy_tensor,
    reward_tensor,
    start_tensor,
    states_first,
)
from shipstudy.threads import torch_threads

LOG_FLOOR = -100.0
"""Exponents below this are raised to it before ``exp``: a log-probability of -100 is already
``4e-44``, nothing beside 1, and ``exp`` of an argument below about -708 (an underflow) takes a
slow path, 20-30 times slower, which sharply peaked policies would otherwise hit every step."""
SOLVER_THREADS: int | None = 1
"""Torch threads inside the Bellman and visitation loops (and the IRL fits that call them); None
keeps the caller's setting.

For the study's MDP each product touches about 1e5 nonzeros, too few to gain from a second
thread, and on a busy 2-core machine a second OpenMP thread stalls every step
(``benchmarks/irl.py`` times both)."""


@contextmanager
def solver_threads():
    """Run the enclosed torch code with :data:`SOLVER_THREADS` threads (read when it starts), then restore
    the caller's (:func:`shipstudy.threads.torch_threads`)."""
    with torch_threads(SOLVER_THREADS):
        yield


# ---------------------------------------------------------------------------------------------
# Bellman backups
# ---------------------------------------------------------------------------------------------


def _soft_max(q: torch.Tensor, out: torch.Tensor | None = None) -> torch.Tensor:
    """Numerically stable ``log sum_a exp q[a, s]``, shape ``(n_states,)``, into ``out`` if given.

    The largest term is taken out first, so nothing overflows; terms below ``e^LOG_FLOOR`` of it
    are counted as ``e^LOG_FLOOR`` (a relative change under 1e-43).
    """
    m = q.amax(dim=0)
    return torch.sum((q - m).clamp_min_(LOG_FLOOR).exp_(), dim=0, out=out).log_().add_(m)


def _hard_max(q: torch.Tensor, out: torch.Tensor | None = None) -> torch.Tensor:
    """``max_a q[a, s]``, shape ``(n_states,)``, into ``out`` if given."""
    return torch.amax(q, dim=0, out=out)


def _convergence_threshold(tol: float, gamma: float, v: torch.Tensor) -> float:
    """Largest sweep-to-sweep change that leaves the values within ``tol`` of the fixed point.

    A change below ``tol * (1 - gamma) / gamma`` bounds the error by ``tol``; ``tol`` is relative
    to the largest ``|V|`` where that exceeds 1, so that rounding cannot stall the iteration.
    """
    scale = max(1.0, float(v.abs().max()))
    return tol * scale * (1.0 - gamma) / max(gamma, 1e-12)


@torch.no_grad()
@solver_threads()
def _backup(op: TransitionOperator, reward: torch.Tensor, gamma: float, horizon: int | None, soft: bool, tol: float,
            max_iter: int, out: tuple[torch.Tensor, torch.Tensor] | None = None) -> tuple[torch.Tensor, torch.Tensor]:
    """Values and Q (actions first) by Bellman backups (:func:`value_iteration`).

    Args:
        op: the MDP's transition operator.
        reward: ``(n_states,)``, or ``(n_actions, n_states)`` actions first.
        gamma: discount factor.
        horizon: None for the infinite-horizon problem, else the number of steps ``T``.
        soft: log-sum-exp backups (soft values) instead of the hard max.
        tol, max_iter: infinite horizon only, as :func:`value_iteration`'s.
        out: finite horizon only: ``(V (T, n_states), Q (T, n_actions, n_states))`` to fill, or None.

    Returns:
        ``(V, Q)``: ``(n_states,)`` and ``(n_actions, n_states)``, or with a leading time axis ``T``.
    """
    combine = _soft_max if soft else _hard_max
    if horizon is not None:
        if horizon < 1:
            raise ValueError(f"horizon must be at least 1, got {horizon}")
        v, q = out or (torch.empty(horizon, op.n_states, dtype=op.dtype),
                       torch.empty(horizon, op.n_actions, op.n_states, dtype=op.dtype))
        qs, vs = q.unbind(0), v.unbind(0)  # views made once; each step writes into them
        qs[-1].copy_(reward)
        combine(qs[-1], out=vs[-1])
        for t in range(horizon - 2, -1, -1):
            torch.add(reward, op.expect(vs[t + 1]), alpha=gamma, out=qs[t])
            combine(qs[t], out=vs[t])
        return v, q
    if not 0.0 <= gamma < 1.0:
        raise ValueError("the infinite-horizon problem needs 0 <= gamma < 1; give a horizon otherwise")
    v = torch.zeros(op.n_states, dtype=op.dtype)
    for _ in range(max_iter):
        q = reward + gamma * op.expect(v)
        v_new = combine(q)
        step = float((v_new - v).abs().max())
        v = v_new
        if step <= _convergence_threshold(tol, gamma, v):
            return v, reward + gamma * op.expect(v)
    raise RuntimeError(f"value iteration did not converge in {max_iter} sweeps (last step {step:.3g})")


def value_iteration(
    P, reward, gamma: float, *, horizon: int | None = None, tol: float = 1e-10, max_iter: int = 100_000
) -> tuple[np.ndarray, np.ndarray]:
    """Optimal values by the hard-max Bellman backup ``V(s) = max_a Q(s, a)``.

    Args:
        P: ``(n_states, n_actions, n_states)`` or a :class:`TransitionOperator`.
        reward: ``(n_states,)`` or ``(n_states, n_actions)``.
        gamma: discount factor.
        horizon: None for the discounted infinite-horizon problem, else the number of steps ``T``.
        tol: infinite horizon only: stop when the values are within ``tol`` of the fixed point
            (relative to the largest ``|V|`` where that exceeds 1).
        max_iter: infinite horizon only: most sweeps before RuntimeError.

    Returns:
        ``(V, Q)``: ``(n_states,)`` and ``(n_states, n_actions)`` for the infinite horizon, or
        ``(T, n_states)`` and ``(T, n_states, n_actions)`` indexed by time step for a finite one.
    """
    op = as_operator(P)
    v, q = _backup(op, reward_tensor(reward, op), gamma, horizon, False, tol, max_iter)
    return v.numpy(), states_first(q)


def soft_value_iteration(
    P, reward, gamma: float, *, horizon: int | None = None, tol: float = 1e-10, max_iter: int = 100_000
) -> tuple[np.ndarray, np.ndarray]:
    """Soft (MaxEnt) values by the log-sum-exp backup ``V(s) = log sum_a exp Q(s, a)``.

    The log-sum-exp subtracts the largest Q of each state first, so large rewards do not overflow.
    Arguments and returns are those of :func:`value_iteration`.
    """
    op = as_operator(P)
    v, q = _backup(op, reward_tensor(reward, op), gamma, horizon, True, tol, max_iter)
    return v.numpy(), states_first(q)


def maxent_policy(q: np.ndarray) -> np.ndarray:
    """The MaxEnt policy, a softmax of soft Q over actions (the last axis).

    Args:
        q: ``(n_states, n_actions)`` or ``(T, n_states, n_actions)``, from :func:`soft_value_iteration`.

    Returns:
        Action probabilities of the same shape, each row summing to 1.
    """
    q = np.asarray(q, dtype=float)
    z = np.exp(q - q.max(axis=-1, keepdims=True))
    return z / z.sum(axis=-1, keepdims=True)


def optimal_policy(P, reward, gamma: float, *, tol: float = 1e-10) -> np.ndarray:
    """A deterministic optimal policy for the discounted problem (ties go to the lowest action).

    Args:
        P: ``(n_states, n_actions, n_states)`` or a :class:`TransitionOperator`.
        reward: ``(n_states,)`` or ``(n_states, n_actions)``.
        gamma: discount factor, below 1.

    Returns:
        Action per state, int array ``(n_states,)``.
    """
    _, q = value_iteration(P, reward, gamma, tol=tol)
    return q.argmax(axis=1)


# ---------------------------------------------------------------------------------------------
# Visitation frequencies and policy values
# ---------------------------------------------------------------------------------------------


@torch.no_grad()
@solver_threads()
def _forward(op: TransitionOperator, policy: torch.Tensor, start: torch.Tensor, horizon: int,
             state_action: bool = False) -> torch.Tensor:
    """Expected visits ``sum_{t<T} D_t`` for an actions-first policy; see :func:`expected_svf`.

    With ``state_action``, the visits of each (state, action), ``sum_{t<T} D_t(s) policy_t(a | s)``,
    actions first ``(n_actions, n_states)``.
    """
    if policy.dim() == 3 and policy.shape[0] != horizon:
        raise ValueError(f"time-varying policy has {policy.shape[0]} steps, horizon is {horizon}")
    d = start.clone()
    svf = torch.zeros((op.n_actions, op.n_states) if state_action else (op.n_states,), dtype=op.dtype)
    steps = policy.unbind(0) if policy.dim() == 3 else [policy] * horizon
    for t in range(horizon):
        flow = steps[t] * d
        svf += flow if state_action else d
        if t < horizon - 1:
            d = op.push(flow)
    return svf


def expected_svf(P, policy, start, horizon: int) -> np.ndarray:
    """Expected state visitation frequencies over a horizon from a start distribution.

    ``D_0 = start``, ``D_{t+1}(s') = sum_{s, a} D_t(s) policy_t(a | s) P[s, a, s']``, and the result is
    ``sum_{t=0}^{T-1} D_t``: the expected number of visits to each state in ``T`` steps (it sums to ``T``).

    Args:
        P: ``(n_states, n_actions, n_states)`` or a :class:`TransitionOperator`.
        policy: ``(n_states,)`` int, ``(n_states, n_actions)``, or ``(T, n_states, n_actions)``.
        start: ``(n_states,)`` distribution, or one start state.
        horizon: the number of steps ``T``.

    Returns:
        ``(n_states,)``.
    """
    op = as_operator(P)
    return _forward(op, policy_tensor(policy, op), start_tensor(start, op), horizon).numpy()


def maxent_forward_backward(P, reward, gamma: float, start, horizon: int,
                            state_action: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """MaxEnt forward-backward: finite-horizon soft values, then the visitations of their policy.

    The backward pass is :func:`soft_value_iteration` over ``horizon`` steps (discounted by
    ``gamma``); its time-varying MaxEnt policy is rolled forward from ``start`` as in
    :func:`expected_svf`. This is the expected-SVF step of one MaxEnt IRL epoch.

    Args:
        P: ``(n_states, n_actions, n_states)`` or a :class:`TransitionOperator`.
        reward: ``(n_states,)`` or ``(n_states, n_actions)``.
        gamma: discount factor.
        start: ``(n_states,)`` distribution, or one start state.
        horizon: the number of steps ``T``.
        state_action: return the expected visits of each (state, action) instead of each state.

    Returns:
        ``(svf, log_policy)``: expected visits ``(n_states,)`` (or ``(n_states, n_actions)`` with
        ``state_action``) summing to ``T``, and ``log policy_t(a | s)``, shape ``(T, n_states, n_actions)``.
    """
    op = as_operator(P)
    log_policy = maxent_log_policy(op, reward_tensor(reward, op), gamma, horizon)
    svf = _forward(op, log_policy.clamp_min(LOG_FLOOR).exp_(), start_tensor(start, op), horizon,
                   state_action=state_action)
    return (states_first(svf) if state_action else svf.numpy()), states_first(log_policy)


def maxent_log_policy(op: TransitionOperator, reward: torch.Tensor, gamma: float, horizon: int,
                      out: tuple[torch.Tensor, torch.Tensor] | None = None) -> torch.Tensor:
    """The MaxEnt log-policy of :func:`maxent_forward_backward`, on tensors (for a fit's loop).

    Args:
        op: the MDP's transition operator.
        reward: float64, ``(n_states,)`` or ``(n_actions, n_states)`` actions first.
        gamma: discount factor.
        horizon: the number of steps ``T``.
        out: the ``(V (T, n_states), Q (T, n_actions, n_states))`` buffers to fill, or None.

    Returns:
        ``log policy_t(a | s)``, ``(T, n_actions, n_states)`` actions first, in Q's memory.
    """
    v, q = _backup(op, reward, gamma, horizon, True, 0.0, 0, out)
    return q.sub_(v.unsqueeze(1))


@torch.no_grad()
@solver_threads()
def policy_value(P, policy, reward, gamma: float, *, tol: float = 1e-10, max_iter: int = 1_000_000) -> np.ndarray:
    """Discounted value of a stationary policy, by iterating its Bellman equation to convergence.

    Args:
        P: ``(n_states, n_actions, n_states)`` or a :class:`TransitionOperator`.
        policy: ``(n_states,)`` int or ``(n_states, n_actions)``.
        reward: ``(n_states,)`` or ``(n_states, n_actions)``.
        gamma: discount factor, below 1.
        tol: stop when the values are within ``tol`` of the fixed point (relative to the
            largest ``|V|`` where that exceeds 1).

    Returns:
        ``V_policy``, ``(n_states,)``.
    """
    op = as_operator(P)
    pi, r = policy_tensor(policy, op), reward_tensor(reward, op)
    if pi.dim() != 2 or not 0.0 <= gamma < 1.0:
        raise ValueError("policy_value needs a stationary policy and 0 <= gamma < 1")
    v = torch.zeros(op.n_states, dtype=op.dtype)
    for _ in range(max_iter):
        v_new = (pi * (r + gamma * op.expect(v))).sum(dim=0)
        step = float((v_new - v).abs().max())
        v = v_new
        if step <= _convergence_threshold(tol, gamma, v):
            return v.numpy()
    raise RuntimeError(f"policy evaluation did not converge in {max_iter} sweeps")


def expected_value_difference(P, true_reward, learned_reward, gamma: float, start=None) -> float:
    """Expected value difference (EVD): the true value lost by acting optimally for the learned reward.

    ``EVD = sum_s start(s) [V*_true(s) - V^{pi_learned}_true(s)]``, where ``pi_learned`` is the
    deterministic policy optimal for ``learned_reward`` and both values are under ``true_reward``.
    It is 0 when the learned reward induces an optimal policy, and never negative (up to rounding).

    Args:
        P: ``(n_states, n_actions, n_states)`` or a :class:`TransitionOperator`.
        true_reward: ``(n_states,)`` or ``(n_states, n_actions)``.
        learned_reward: ``(n_states,)`` or ``(n_states, n_actions)``.
        gamma: discount factor, below 1.
        start: ``(n_states,)`` distribution or one state; None for uniform over states.

    Returns:
        The EVD (float).
    """
    op = as_operator(P)
    start = np.full(op.n_states, 1.0 / op.n_states) if start is None else start
    d = start_tensor(start, op).numpy()
    v_best = policy_value(op, optimal_policy(op, true_reward, gamma), true_reward, gamma)
    v_learned = policy_value(op, optimal_policy(op, learned_reward, gamma), true_reward, gamma)
    return float(d @ (v_best - v_learned))

