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
once by :func:`as_operator`, which holds ``P`` as a dense or a sparse (torch CSR) matrix, chosen by
size and density. A fit that solves the same MDP every epoch should prepare it once.
"""

from __future__ import annotations

import warnings
from contextlib import contextmanager
from dataclasses import dataclass

import numpy as np
import torch

SPARSE_MIN_SIZE = 200_000
"""Smallest ``n_states * n_actions * n_states`` for which the sparse path is chosen automatically."""
SPARSE_MAX_DENSITY = 0.1
"""Largest fraction of nonzero entries of ``P`` for which the sparse path is chosen automatically."""
ROW_SUM_TOL = 1e-6
"""Tolerance on ``sum_s' P[s, a, s'] = 1``."""
LOG_FLOOR = -100.0
"""Exponents below this are raised to it before ``exp``: a log-probability of -100 is already
``4e-44``, nothing beside 1, and ``exp`` of an argument below about -708 (an underflow) takes a
slow path, 20-30 times slower, which sharply peaked policies would otherwise hit every step."""
DTYPE = torch.float64
"""Floating-point type of every product (tests compare against hand arithmetic to 1e-12)."""
SOLVER_THREADS: int | None = 1
"""Torch threads inside the Bellman and visitation loops (and the IRL fits that call them); None
keeps the caller's setting.

For the study's MDP each product touches about 1e5 nonzeros, too few to gain from a second
thread, and on a busy 2-core machine a second OpenMP thread stalls every step
(``benchmarks/irl.py`` times both)."""


@contextmanager
def solver_threads():
    """Run the enclosed torch code with :data:`SOLVER_THREADS` threads, then restore the caller's."""
    before, wanted = torch.get_num_threads(), SOLVER_THREADS
    if wanted is None or wanted == before:
        yield
        return
    torch.set_num_threads(wanted)
    try:
        yield
    finally:
        torch.set_num_threads(before)


# ---------------------------------------------------------------------------------------------
# The transition operator
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class TransitionOperator:
    """``P[s, a, s']`` prepared for repeated products, as a dense or sparse (CSR) torch matrix.

    Rows are action-major: row ``a * n_states + s`` of :attr:`matrix` is ``P[s, a, :]``, so that
    reductions over actions run over the first axis of an ``(n_actions, n_states)`` array.
    """

    n_states: int
    n_actions: int
    matrix: torch.Tensor
    """``(n_actions * n_states, n_states)``, dense or ``torch.sparse_csr``."""
    matrix_t: torch.Tensor
    """Its transpose, ``(n_states, n_actions * n_states)``, stored separately in the same layout."""
    sparse: bool
    """True when the matrices are torch sparse CSR tensors."""

    @property
    def dtype(self) -> torch.dtype:
        """Floating-point type of the products."""
        return self.matrix.dtype

    def expect(self, value: torch.Tensor) -> torch.Tensor:
        """Expected next-state value ``sum_s' P[s, a, s'] value[s']``, shape ``(n_actions, n_states)``.

        Args:
            value: ``(n_states,)``.
        """
        return torch.mv(self.matrix, value).view(self.n_actions, self.n_states)

    def push(self, weight: torch.Tensor, out: torch.Tensor | None = None) -> torch.Tensor:
        """Next-state mass ``sum_{s, a} weight[a, s] P[s, a, s']``, shape ``(n_states,)``.

        Args:
            weight: ``(n_actions, n_states)``, e.g. state probability times action probability.
            out: a contiguous ``(n_states,)`` buffer to write into (a loop's, reused), or None.
        """
        return torch.mv(self.matrix_t, weight.reshape(-1), out=out)

    def to_numpy(self) -> np.ndarray:
        """The dense ``P``, shape ``(n_states, n_actions, n_states)``."""
        dense = self.matrix.to_dense() if self.sparse else self.matrix
        return dense.view(self.n_actions, self.n_states, self.n_states).permute(1, 0, 2).numpy().copy()


def _check_transitions(P: np.ndarray) -> None:
    """Raise ValueError unless ``P`` is a ``(n_states, n_actions, n_states)`` stochastic array."""
    if P.ndim != 3 or P.shape[0] != P.shape[2]:
        raise ValueError(f"P must have shape (n_states, n_actions, n_states), got {P.shape}")
    if (P < 0).any():
        raise ValueError("P has negative probabilities")
    worst = np.abs(P.sum(axis=2) - 1.0).max()
    if worst > ROW_SUM_TOL:
        raise ValueError(f"rows P[s, a, :] must sum to 1 (worst deviation {worst:.3g})")


def _csr(rows: np.ndarray, cols: np.ndarray, vals: np.ndarray, shape: tuple) -> torch.Tensor:
    """A torch CSR matrix from coordinates whose ``rows`` are sorted.

    Indices are int32, which MKL's sparse kernels take as they are (int64 ones cost a conversion
    on every product, about half the time of a matrix-vector product here).
    """
    crow = np.zeros(shape[0] + 1, dtype=np.int32)
    np.cumsum(np.bincount(rows, minlength=shape[0]), out=crow[1:])
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message=".*[Ss]parse CSR tensor support is in beta.*")
        return torch.sparse_csr_tensor(
            torch.from_numpy(crow),
            torch.from_numpy(cols.astype(np.int32)),
            torch.from_numpy(vals).to(DTYPE),
            size=shape,
            check_invariants=True,
        )


def as_operator(P, sparse: bool | None = None) -> TransitionOperator:
    """Prepare ``P`` for repeated products (build once per MDP, reuse every epoch).

    Args:
        P: ``(n_states, n_actions, n_states)`` array, or an operator (returned as it is unless
            ``sparse`` asks for the other form).
        sparse: force the sparse (True) or dense (False) path; None chooses sparse when ``P``
            has at least :data:`SPARSE_MIN_SIZE` entries of which at most
            :data:`SPARSE_MAX_DENSITY` are nonzero.

    Returns:
        The :class:`TransitionOperator`.
    """
    if isinstance(P, TransitionOperator):
        if sparse is None or sparse == P.sparse:
            return P
        P = P.to_numpy()
    P = np.asarray(P, dtype=float)
    _check_transitions(P)
    n_states, n_actions, _ = P.shape
    flat = np.ascontiguousarray(P.transpose(1, 0, 2)).reshape(n_actions * n_states, n_states)
    if sparse is None:
        sparse = P.size >= SPARSE_MIN_SIZE and np.count_nonzero(flat) <= SPARSE_MAX_DENSITY * P.size
    if not sparse:
        matrix = torch.from_numpy(flat).to(DTYPE)
        return TransitionOperator(n_states, n_actions, matrix, matrix.t().contiguous(), False)
    rows, cols = np.nonzero(flat)
    vals = flat[rows, cols]
    order = np.lexsort((rows, cols))  # sort by column, then row: the transpose's row order
    matrix = _csr(rows, cols, vals, flat.shape)
    matrix_t = _csr(cols[order], rows[order], vals[order], flat.shape[::-1])
    return TransitionOperator(n_states, n_actions, matrix, matrix_t, True)


# ---------------------------------------------------------------------------------------------
# Conversions between the public layout (states first) and the internal one (actions first)
# ---------------------------------------------------------------------------------------------


def _vector(x, op: TransitionOperator, name: str) -> torch.Tensor:
    """``x`` as a ``(n_states,)`` tensor of the operator's dtype."""
    t = torch.as_tensor(np.asarray(x), dtype=op.dtype)
    if t.shape != (op.n_states,):
        raise ValueError(f"{name} must have shape ({op.n_states},), got {tuple(t.shape)}")
    return t


def _reward(x, op: TransitionOperator) -> torch.Tensor:
    """A reward as a tensor: ``(n_states,)`` per state, or ``(n_actions, n_states)`` (actions first)
    from a public ``(n_states, n_actions)`` per state and action; both broadcast against Q."""
    r = np.asarray(x)
    if r.shape == (op.n_states, op.n_actions) and r.ndim == 2:
        return torch.as_tensor(r, dtype=op.dtype).t().contiguous()
    if r.shape != (op.n_states,):
        raise ValueError(f"reward must have shape ({op.n_states},) or ({op.n_states}, {op.n_actions}), "
                         f"got {r.shape}")
    return torch.as_tensor(r, dtype=op.dtype)


def _start(start, op: TransitionOperator) -> torch.Tensor:
    """Start distribution ``(n_states,)`` from a distribution or a single state index."""
    if np.ndim(start) == 0:
        d = torch.zeros(op.n_states, dtype=op.dtype)
        d[int(start)] = 1.0
        return d
    d = _vector(start, op, "start")
    if (d < 0).any() or abs(float(d.sum()) - 1.0) > ROW_SUM_TOL:
        raise ValueError("start must be a probability distribution over states")
    return d


def _policy_internal(policy, op: TransitionOperator) -> torch.Tensor:
    """Policy as action probabilities, actions first: ``(n_actions, n_states)`` or ``(T, n_actions, n_states)``."""
    p = np.asarray(policy)
    if p.shape == (op.n_states,) and np.issubdtype(p.dtype, np.integer):
        p = np.eye(op.n_actions)[p]
    if p.shape[-2:] != (op.n_states, op.n_actions) or p.ndim not in (2, 3):
        raise ValueError(f"policy shape {p.shape} is not (n_states,), (n_states, n_actions) "
                         "or (T, n_states, n_actions)")
    return torch.as_tensor(p, dtype=op.dtype).transpose(-1, -2)


def _public(q: torch.Tensor) -> np.ndarray:
    """Actions-first tensor ``(..., n_actions, n_states)`` as a states-first array ``(..., n_states, n_actions)``."""
    return q.transpose(-1, -2).numpy()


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


def _stop(tol: float, gamma: float, v: torch.Tensor) -> float:
    """Largest sweep-to-sweep change that leaves the values within ``tol`` of the fixed point.

    A change below ``tol * (1 - gamma) / gamma`` bounds the error by ``tol``; ``tol`` is relative
    to the largest ``|V|`` where that exceeds 1, so that rounding cannot stall the iteration.
    """
    scale = max(1.0, float(v.abs().max()))
    return tol * scale * (1.0 - gamma) / max(gamma, 1e-12)


@torch.no_grad()
@solver_threads()
def _backup(op, reward, gamma, horizon, soft, tol, max_iter, out=None) -> tuple[torch.Tensor, torch.Tensor]:
    """Values and Q (actions first) by Bellman backups (:func:`value_iteration`); ``out``: ``(V, Q)`` to fill."""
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
        if step <= _stop(tol, gamma, v):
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
    v, q = _backup(op, _reward(reward, op), gamma, horizon, False, tol, max_iter)
    return v.numpy(), _public(q)


def soft_value_iteration(
    P, reward, gamma: float, *, horizon: int | None = None, tol: float = 1e-10, max_iter: int = 100_000
) -> tuple[np.ndarray, np.ndarray]:
    """Soft (MaxEnt) values by the log-sum-exp backup ``V(s) = log sum_a exp Q(s, a)``.

    The log-sum-exp subtracts the largest Q of each state first, so large rewards do not overflow.
    Arguments and returns are those of :func:`value_iteration`.
    """
    op = as_operator(P)
    v, q = _backup(op, _reward(reward, op), gamma, horizon, True, tol, max_iter)
    return v.numpy(), _public(q)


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
    return _forward(op, _policy_internal(policy, op), _start(start, op), horizon).numpy()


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
    log_policy = maxent_log_policy(op, _reward(reward, op), gamma, horizon)
    svf = _forward(op, log_policy.clamp_min(LOG_FLOOR).exp_(), _start(start, op), horizon, state_action=state_action)
    return (_public(svf) if state_action else svf.numpy()), _public(log_policy)


def maxent_log_policy(op: TransitionOperator, reward: torch.Tensor, gamma: float, horizon: int,
                      out: tuple[torch.Tensor, torch.Tensor] | None = None) -> torch.Tensor:
    """The log-policy ``(T, n_actions, n_states)`` of :func:`maxent_forward_backward`, on tensors (a fit's loop):
    ``reward`` float64 actions first; ``out`` the ``(V, Q)`` buffers to fill, or None; the result is Q's memory."""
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
    pi, r = _policy_internal(policy, op), _reward(reward, op)
    if pi.dim() != 2 or not 0.0 <= gamma < 1.0:
        raise ValueError("policy_value needs a stationary policy and 0 <= gamma < 1")
    v = torch.zeros(op.n_states, dtype=op.dtype)
    for _ in range(max_iter):
        v_new = (pi * (r + gamma * op.expect(v))).sum(dim=0)
        step = float((v_new - v).abs().max())
        v = v_new
        if step <= _stop(tol, gamma, v):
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
    d = _start(start, op).numpy()
    v_best = policy_value(op, optimal_policy(op, true_reward, gamma), true_reward, gamma)
    v_learned = policy_value(op, optimal_policy(op, learned_reward, gamma), true_reward, gamma)
    return float(d @ (v_best - v_learned))

