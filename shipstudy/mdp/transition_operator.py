"""``P[s, a, s']`` prepared for the solvers' repeated products; the layouts they convert between (thesis §4.2.6).

The solvers (:mod:`shipstudy.mdp.solvers`) multiply by the same ``P`` thousands of times in a fit;
:func:`as_operator` prepares it once as a :class:`TransitionOperator`, a dense or a sparse (torch
CSR) matrix, chosen by size and density. Inside, arrays are *actions first*: row
``a * n_states + s`` of the matrix is ``P[s, a, :]``, a Q-table is ``(n_actions, n_states)``, so that
reductions over actions run over the first axis; the public layout of every function of the
solvers is *states first* (``(n_states, n_actions)``, :mod:`shipstudy.mdp.solvers`). The conversions
between the two are here: :func:`reward_tensor`, :func:`policy_tensor`, :func:`start_tensor`,
:func:`vector` into the operator's layout and dtype, :func:`states_first` back.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
import torch

SPARSE_MIN_SIZE = 200_000
"""Smallest ``n_states * n_actions * n_states`` for which the sparse path is chosen automatically."""
SPARSE_MAX_DENSITY = 0.1
"""Largest fraction of nonzero entries of ``P`` for which the sparse path is chosen automatically."""
ROW_SUM_TOL = 1e-6
"""Tolerance on ``sum_s' P[s, a, s'] = 1``."""
DTYPE = torch.float64
"""Floating-point type of every product (tests compare against hand arithmetic to 1e-12)."""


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


def check_transitions(P: np.ndarray) -> None:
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
    check_transitions(P)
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


# --- conversions between the public layout (states first) and the internal one (actions first) ---------


def vector(x, op: TransitionOperator, name: str) -> torch.Tensor:
    """``x`` as a ``(n_states,)`` tensor of the operator's dtype."""
    t = torch.as_tensor(np.asarray(x), dtype=op.dtype)
    if t.shape != (op.n_states,):
        raise ValueError(f"{name} must have shape ({op.n_states},), got {tuple(t.shape)}")
    return t


def reward_tensor(x, op: TransitionOperator) -> torch.Tensor:
    """A reward as a tensor: ``(n_states,)`` per state, or ``(n_actions, n_states)`` (actions first)
    from a public ``(n_states, n_actions)`` per state and action; both broadcast against Q."""
    r = np.asarray(x)
    if r.shape == (op.n_states, op.n_actions) and r.ndim == 2:
        return torch.as_tensor(r, dtype=op.dtype).t().contiguous()
    if r.shape != (op.n_states,):
        raise ValueError(f"reward must have shape ({op.n_states},) or ({op.n_states}, {op.n_actions}), "
                         f"got {r.shape}")
    return torch.as_tensor(r, dtype=op.dtype)


def start_tensor(start, op: TransitionOperator) -> torch.Tensor:
    """Start distribution ``(n_states,)`` from a distribution or a single state index."""
    if np.ndim(start) == 0:
        d = torch.zeros(op.n_states, dtype=op.dtype)
        d[int(start)] = 1.0
        return d
    d = vector(start, op, "start")
    if (d < 0).any() or abs(float(d.sum()) - 1.0) > ROW_SUM_TOL:
        raise ValueError("start must be a probability distribution over states")
    return d


def policy_tensor(policy, op: TransitionOperator) -> torch.Tensor:
    """Policy as action probabilities, actions first: ``(n_actions, n_states)`` or ``(T, n_actions, n_states)``."""
    p = np.asarray(policy)
    if p.shape == (op.n_states,) and np.issubdtype(p.dtype, np.integer):
        p = np.eye(op.n_actions)[p]
    if p.shape[-2:] != (op.n_states, op.n_actions) or p.ndim not in (2, 3):
        raise ValueError(f"policy shape {p.shape} is not (n_states,), (n_states, n_actions) "
                         "or (T, n_states, n_actions)")
    return torch.as_tensor(p, dtype=op.dtype).transpose(-1, -2)


def states_first(q: torch.Tensor) -> np.ndarray:
    """Actions-first tensor ``(..., n_actions, n_states)`` as a states-first array ``(..., n_states, n_actions)``."""
    return q.transpose(-1, -2).numpy()
