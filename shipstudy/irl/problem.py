"""What every MaxEnt IRL fit shares: its validated inputs, the demos' statistics, its result.

Thesis §2.4.3 and §4.2.6. Both fit loops, the paper method's (:mod:`shipstudy.irl.maxent`) and the
Theano library's (:mod:`shipstudy.irl.alger`), start from a :class:`Problem` made by
:func:`prepare`, compare the demos' state visitation counts ``mu_demo`` (:func:`empirical_svf`)
with the expected ones from the demos' start states (:func:`start_distribution`), and return an
:class:`IRLResult` whose training curves :func:`record` writes one epoch at a time.

Arguments follow Alger's library: ``features`` ``(n_states, n_features)``, ``P``
``(n_states, n_actions, n_states)`` (see :mod:`shipstudy.mdp.solvers` for the conventions), ``demos``
``(n_trajectories, length, 2 or more)`` of ``(state, action, ...)``. The IRL sees arrays only.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
import torch

from shipstudy.mdp.transition_operator import TransitionOperator, as_operator

__all__ = [
    "IRLResult",
    "Problem",
    "prepare",
    "empirical_svf",
    "empirical_sa_visits",
    "start_distribution",
    "demo_log_likelihood",
    "demo_cells",
    "standardised",
    "new_history",
    "record",
]

SPARSE_FEATURES_DENSITY = 0.1
"""Features with at most this fraction of nonzeros (one-hot) enter the network as a sparse tensor."""


@dataclass
class IRLResult:
    """A fitted reward with its training curves."""

    reward: np.ndarray
    """Learned reward per state, ``(n_states,)``."""
    history: dict[str, list[float]] = field(default_factory=dict)
    """Per-epoch curves (``pandas.DataFrame(history)`` makes a table): ``epoch``,
    ``log_likelihood`` (the demos' mean action log-likelihood per step under the epoch's policy),
    ``svf_gap`` (``sum_s |mu_demo - E[mu]| / horizon``, in [0, 2]), ``reward_std`` (spread of the
    epoch's reward over states) and ``seconds`` since the fit began."""
    params: dict = field(default_factory=dict)
    """The hyper-parameters of the fit, for an artifact's record."""


# ---------------------------------------------------------------------------------------------
# Demonstrations
# ---------------------------------------------------------------------------------------------


def _check_demos(demos, n_states: int, n_actions: int) -> np.ndarray:
    """``demos`` as an int array ``(n_trajectories, length, 2+)``; ValueError if malformed."""
    demos = np.asarray(demos)
    if demos.ndim != 3 or demos.shape[2] < 2 or demos.shape[1] < 1:
        raise ValueError(f"demos must have shape (n_trajectories, length, 2+), got {demos.shape}")
    sa = demos[..., :2].astype(np.int64)
    if (sa != demos[..., :2]).any():
        raise ValueError("demo states and actions must be integers")
    if sa[..., 0].min() < 0 or sa[..., 0].max() >= n_states or sa[..., 1].min() < 0 or sa[..., 1].max() >= n_actions:
        raise ValueError("demo state or action index out of range")
    return sa


def empirical_svf(demos, n_states: int, horizon: int | None = None) -> np.ndarray:
    """The demos' state visitation counts per trajectory, ``mu_demo``, over their first ``horizon`` steps.

    Args:
        demos: ``(n_trajectories, length, 2+)``.
        n_states: number of states.
        horizon: steps counted (default: the whole length).

    Returns:
        ``(n_states,)``, summing to ``horizon``.
    """
    states = np.asarray(demos)[:, :horizon, 0].astype(np.int64)
    return np.bincount(states.ravel(), minlength=n_states) / states.shape[0]


def empirical_sa_visits(demos, n_states: int, n_actions: int, horizon: int | None = None) -> np.ndarray:
    """The demos' (state, action) visitation counts per trajectory over their first ``horizon`` steps.

    Returns:
        ``(n_states, n_actions)``, summing to ``horizon``; its sum over actions is :func:`empirical_svf`.
    """
    sa = np.asarray(demos)[:, :horizon, :2].astype(np.int64)
    flat = np.bincount((sa[..., 0] * n_actions + sa[..., 1]).ravel(), minlength=n_states * n_actions)
    return flat.reshape(n_states, n_actions) / sa.shape[0]


def start_distribution(demos, n_states: int) -> np.ndarray:
    """The demos' empirical start-state distribution, ``(n_states,)``."""
    starts = np.asarray(demos)[:, 0, 0].astype(np.int64)
    return np.bincount(starts, minlength=n_states) / len(starts)


def demo_log_likelihood(log_policy: np.ndarray, demos: np.ndarray, horizon: int) -> float:
    """Mean log-likelihood per step of the demos' actions under a log-policy.

    Args:
        log_policy: ``(horizon, n_states, n_actions)`` (time-varying) or ``(n_states, n_actions)``.
        demos: ``(n_trajectories, length, 2+)`` int.
        horizon: steps counted.
    """
    s, a = demos[:, :horizon, 0], demos[:, :horizon, 1]
    if log_policy.ndim == 3:
        t = np.broadcast_to(np.arange(s.shape[1]), s.shape)
        return float(log_policy[t, s, a].mean())
    return float(log_policy[s, a].mean())


def demo_cells(demos: np.ndarray, n_states: int, n_actions: int, horizon: int) -> tuple[torch.Tensor, torch.Tensor]:
    """Where the demos' steps fall in an actions-first log-policy ``(T, n_actions, n_states)``, and how often.

    The demos' mean log-likelihood is then one gather and one dot product a fit runs every epoch
    (:meth:`Problem.log_likelihood`), in place of a fancy index over all ``n_trajectories * horizon`` steps.

    Returns:
        ``(cells, shares)``: the distinct flat indices ``t * n_actions * n_states + a * n_states + s``
        (int64) and the fraction of the steps at each, float64 (summing to 1).
    """
    s, a = demos[:, :horizon, 0], demos[:, :horizon, 1]
    flat = (np.arange(s.shape[1]) * (n_actions * n_states) + a * n_states + s).ravel()
    cells, counts = np.unique(flat, return_counts=True)
    return torch.from_numpy(cells), torch.from_numpy(counts / flat.size)


# ---------------------------------------------------------------------------------------------
# The problem of one fit
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Problem:
    """The validated inputs of a fit and the demo statistics every epoch needs."""

    phi: torch.Tensor
    """Features ``(n_states, n_features)`` as the network sees them (:func:`standardised` if asked), float32."""
    inputs: torch.Tensor
    """The same, as a sparse COO tensor when at most :data:`SPARSE_FEATURES_DENSITY` is nonzero
    (a one-hot first layer then costs a lookup, not a 1715 x 1715 product)."""
    op: TransitionOperator
    demos: np.ndarray
    """``(n_trajectories, length, 2)`` int."""
    horizon: int
    mu_demo: np.ndarray
    """Demo visitation counts per trajectory over the horizon, ``(n_states,)``."""
    mu_demo_sa: np.ndarray
    """Demo (state, action) visitation counts per trajectory over the horizon, ``(n_states, n_actions)``
    (the gradient of a reward per state and action)."""
    start: np.ndarray
    """Empirical start-state distribution, ``(n_states,)``."""
    cells: tuple[torch.Tensor, torch.Tensor]
    """The demos' steps in an actions-first log-policy and their shares (:func:`demo_cells`)."""

    def log_likelihood(self, log_policy: torch.Tensor) -> float:
        """:func:`demo_log_likelihood` of an actions-first log-policy tensor ``(horizon, n_actions, n_states)``.

        The same mean, summed in another order (equal to rounding, about 1e-16 relative).
        """
        cells, shares = self.cells
        return float(torch.dot(log_policy.reshape(-1).index_select(0, cells), shares))


def standardised(features) -> np.ndarray:
    """The features as a reward network sees them: each continuous column z-scored over the states.

    A column is shifted by its mean and divided by its standard deviation over the states, so that
    every input spans about the same few units whatever its own: distances in cells, in sixteenths
    of a grid, angles in degrees. A column that holds only 0 and 1 (an indicator, such as a one-hot
    state) is kept as it is, and a constant column becomes 0. Why the deep fit needs it:
    :mod:`shipstudy.irl.maxent`, "The features' scale".

    Args:
        features: ``(n_states, n_features)``.

    Returns:
        ``(n_states, n_features)`` float64.
    """
    phi = np.array(features, dtype=float)
    indicator = np.isin(phi, (0.0, 1.0)).all(axis=0)
    spread = phi.std(axis=0)
    scaled = ~indicator & (spread > 0)
    phi[:, scaled] = (phi[:, scaled] - phi[:, scaled].mean(axis=0)) / spread[scaled]
    phi[:, ~indicator & ~scaled] = 0.0
    return phi


def prepare(features, P, demos, horizon: int | None, standardise: bool = False) -> Problem:
    """Validate the inputs of a fit (ValueError if malformed) and compute the demo statistics.

    Args:
        features: ``(n_states, n_features)``.
        P: ``(n_states, n_actions, n_states)`` or a :class:`shipstudy.mdp.transition_operator.TransitionOperator`.
        demos: ``(n_trajectories, length, 2+)`` of ``(state, action, ...)``.
        horizon: steps of the visitation frequencies, at most the demo length (None: the length).
        standardise: give the network the features of :func:`standardised` instead of these.
    """
    op = as_operator(P)
    phi = np.asarray(features, dtype=float)
    if phi.ndim != 2 or phi.shape[0] != op.n_states:
        raise ValueError(f"features must have shape ({op.n_states}, n_features), got {phi.shape}")
    if not np.isfinite(phi).all():
        raise ValueError("features must be finite")
    phi = (standardised(phi) if standardise else phi).astype(np.float32)
    demos = _check_demos(demos, op.n_states, op.n_actions)
    horizon = demos.shape[1] if horizon is None else int(horizon)
    if not 1 <= horizon <= demos.shape[1]:
        raise ValueError(f"horizon must be between 1 and the demo length {demos.shape[1]}, got {horizon}")
    dense = torch.from_numpy(phi)
    inputs = dense.to_sparse() if np.count_nonzero(phi) <= SPARSE_FEATURES_DENSITY * phi.size else dense
    return Problem(dense, inputs, op, demos, horizon, empirical_svf(demos, op.n_states, horizon),
                   empirical_sa_visits(demos, op.n_states, op.n_actions, horizon),
                   start_distribution(demos, op.n_states), demo_cells(demos, op.n_states, op.n_actions, horizon))


# ---------------------------------------------------------------------------------------------
# Training curves
# ---------------------------------------------------------------------------------------------


def new_history() -> dict[str, list[float]]:
    """Empty training curves, the keys of :attr:`IRLResult.history`."""
    return {"epoch": [], "log_likelihood": [], "svf_gap": [], "reward_std": [], "seconds": []}


def record(history: dict, epoch: int, log_likelihood: float, grad: torch.Tensor, reward, began: float) -> None:
    """Append one epoch to the training curves.

    Args:
        history: curves of :func:`new_history`, appended to in place.
        epoch: the epoch's number.
        log_likelihood: the demos' mean action log-likelihood per step.
        grad: ``(mu_demo - E[mu]) / horizon``, ``(n_states,)`` (or per state and action).
        reward: the epoch's reward ``(n_states,)`` (or ``(n_states, n_actions)``).
        began: :func:`time.perf_counter` when the fit began [s].
    """
    history["epoch"].append(epoch)
    history["log_likelihood"].append(log_likelihood)
    history["svf_gap"].append(float(grad.abs().sum()))
    history["reward_std"].append(float(np.std(reward)))
    history["seconds"].append(time.perf_counter() - began)
