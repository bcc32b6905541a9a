"""Maximum-entropy inverse RL over the tabular MDP: linear (Ziebart 2008) and deep (Wulfmeier 2015).

The thesis learns the reward of the 1715-state ship-steering MDP from the expert runs with Deep
MaxEnt IRL (background §2.4.3, method §4.2.6, results §5.2), using Matthew Alger's Theano library.
This module gives

* :func:`maxent_irl`: linear MaxEnt IRL, ``reward = features @ theta`` (Ziebart et al. 2008);
* :func:`deep_maxent_irl`: the reward is an MLP over state features (Wulfmeier et al. 2015), in
  two variants: ``"wulfmeier"`` (the method as the papers describe it) and ``"alger"`` (the Theano
  library's departures from the papers, so the thesis's conditions can be re-created);
* recovery metrics: :func:`reward_correlation`, :func:`action_agreement` and
  :func:`expected_value_difference` (from :mod:`shipstudy.mdp.solvers`).

Arguments follow Alger's library: ``features`` ``(n_states, n_features)``, ``P``
``(n_states, n_actions, n_states)`` (see :mod:`shipstudy.mdp.solvers` for the conventions), ``demos``
``(n_trajectories, length, 2 or more)`` of ``(state, action, ...)``. The IRL sees arrays only.

One epoch of the paper method (both :func:`maxent_irl` and ``variant="wulfmeier"``):

1. ``reward = f_theta(features)``, shape ``(n_states,)``;
2. the MaxEnt forward-backward (:func:`shipstudy.mdp.solvers.maxent_forward_backward`): a finite-horizon soft
   value iteration over ``horizon`` steps, discounted by ``gamma``, gives a time-varying MaxEnt
   policy, rolled forward from the demos' empirical start-state distribution to the expected state
   visitation frequencies ``E[mu]``. The horizon defaults to the demo length, so that ``E[mu]`` and
   the demos' visitation counts ``mu_demo`` count the same number of steps;
3. ``(mu_demo - E[mu]) / horizon`` is backpropagated into ``theta`` as the gradient of the
   reward (gradient ascent, by Adam, with weight decay ``l2``). For ``gamma = 1`` it is exactly the
   gradient of Ziebart's MaxEnt log-likelihood per step, ``(mu_demo . r - E_start[V_0]) / horizon``
   with ``V_0`` the soft value (``tests/test_irl.py`` checks this by finite differences). For
   ``gamma < 1`` it is the approximation of Wulfmeier et al., who discount the backward pass but
   count visits undiscounted.

The training curves record the demos' action log-likelihood under each epoch's policy. It is a
diagnostic, not the objective: the two agree for deterministic dynamics and ``gamma = 1``, but
with stochastic dynamics (or ``gamma < 1``, or too large a step) it can fall while the visitation
gap shrinks.

The Theano library's variant (``deep_maxent_irl(..., variant="alger")``)
-------------------------------------------------------------------------

It re-creates Alger's ``irl/deep_maxent.py``, so the thesis's conditions can be re-run. The network
is the library's (sigmoid hidden layers with biases, a linear output without bias, every weight
drawn ``N(0, 1)``); the gradient is the raw count difference ``mu_demo - E[mu]`` (not divided by the
horizon); and five departures from the papers are kept:

1. **Hard-max value iteration, then a softmax.** The library solves the MDP with hard-max value
   iteration and takes a softmax of the resulting Q as the policy. The paper uses the soft
   (log-sum-exp) backup, whose softmax is the MaxEnt policy. The library's Q puts the reward on
   arrival, ``Q(s, a) = sum_s' P[s, a, s'] (r(s') + gamma V(s'))``; at convergence that is the Q of
   :mod:`shipstudy.mdp.solvers` less ``r(s)``, divided by ``gamma``, so the softmax has temperature
   ``gamma``. The policy is stationary, and the visitations run ``length - 1`` steps from the demos'
   start states (``length`` steps counted, as in the paper method).
2. **Convergence judged on one state.** Each sweep is meant to keep the largest change over states,
   but the comparison is a Python ``if`` on a symbolic Theano value, always true, so the change kept
   is that of the last state alone (index ``n_states - 1``). Iteration stops when it falls below
   ``vi_threshold`` (the library's 1e-2), or after 1000 sweeps. The paper iterates the whole value
   function to convergence.
3. **AdaGrad without memory.** The squared-gradient history is a symbolic sum (output layer) or a
   Theano shared variable never put in the updates (hidden layers), so each step sees only the
   current gradient: ``theta += lr * g / (1e-6 + |g|)``, elementwise a sign-gradient step of size
   ``lr``. AdaGrad divides by the root of the sum of all past squared gradients.
4. **The penalty's value in place of its gradient.** For hidden-layer weights and biases, each
   state's gradient has ``l1 * sum|theta| + l2 * sum(theta^2)`` subtracted, a scalar, so the summed
   gradient is ``g - n_states * penalty``: the same amount off every component, not a pull towards
   zero (with the library's defaults ``l1 = l2 = 0.1`` the scalar typically swamps ``g``, and
   every hidden weight falls by ``lr`` each epoch, whatever its sign). The output weights get no
   penalty. Weight decay adds ``-l2 * theta`` (and ``-l1 * sign(theta)`` for L1) to the gradient.
5. **The reward z-scored every step.** ``r = (r - mean) / std`` (population std) before the MDP is
   solved; the hidden layers' gradients flow through the z-scoring, the output weights' gradient
   ``phi_last.T @ (mu_demo - E[mu])`` does not. The paper uses the raw network output.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
import torch
from torch import nn
from tqdm.auto import tqdm

from shipstudy.mdp.solvers import (
    LOG_FLOOR,
    TransitionOperator,
    as_operator,
    expected_svf,
    expected_value_difference,
    maxent_forward_backward,
    solver_threads,
)

__all__ = [
    "IRLResult",
    "maxent_irl",
    "deep_maxent_irl",
    "empirical_svf",
    "start_distribution",
    "reward_correlation",
    "action_agreement",
    "expected_value_difference",
]

VARIANTS = ("wulfmeier", "alger")
"""Names of the deep MaxEnt IRL variants."""
DEFAULT_L2 = {"wulfmeier": 1e-4, "alger": 0.1}
"""Default ``l2`` of each variant: a light weight decay, and the Theano library's default."""
ALGER_L1 = 0.1
"""The Theano library's default L1 coefficient."""
ALGER_ADAGRAD_EPSILON = 1e-6
"""The Theano library's AdaGrad stabiliser (added to the root of the squared-gradient history)."""
ALGER_MAX_SWEEPS = 1000
"""The Theano library's cap on value-iteration sweeps per epoch."""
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


def start_distribution(demos, n_states: int) -> np.ndarray:
    """The demos' empirical start-state distribution, ``(n_states,)``."""
    starts = np.asarray(demos)[:, 0, 0].astype(np.int64)
    return np.bincount(starts, minlength=n_states) / len(starts)


def _demo_log_likelihood(log_policy: np.ndarray, demos: np.ndarray, horizon: int) -> float:
    """Mean log-likelihood per step of the demos' actions under a (time-varying) log-policy."""
    s, a = demos[:, :horizon, 0], demos[:, :horizon, 1]
    if log_policy.ndim == 3:
        t = np.broadcast_to(np.arange(s.shape[1]), s.shape)
        return float(log_policy[t, s, a].mean())
    return float(log_policy[s, a].mean())


@dataclass(frozen=True)
class _Problem:
    """The validated inputs of a fit and the demo statistics every epoch needs."""

    phi: torch.Tensor
    """Features ``(n_states, n_features)``, float32."""
    inputs: torch.Tensor
    """The same, as a sparse COO tensor when at most :data:`SPARSE_FEATURES_DENSITY` is nonzero
    (a one-hot first layer then costs a lookup, not a 1715 x 1715 product)."""
    op: TransitionOperator
    demos: np.ndarray
    """``(n_trajectories, length, 2)`` int."""
    horizon: int
    mu_demo: np.ndarray
    """Demo visitation counts per trajectory over the horizon, ``(n_states,)``."""
    start: np.ndarray
    """Empirical start-state distribution, ``(n_states,)``."""


def _prepare(features, P, demos, horizon: int | None) -> _Problem:
    """Validate the inputs of a fit (ValueError if malformed) and compute the demo statistics."""
    op = as_operator(P)
    phi = np.asarray(features, dtype=np.float32)
    if phi.ndim != 2 or phi.shape[0] != op.n_states:
        raise ValueError(f"features must have shape ({op.n_states}, n_features), got {phi.shape}")
    demos = _check_demos(demos, op.n_states, op.n_actions)
    horizon = demos.shape[1] if horizon is None else int(horizon)
    if not 1 <= horizon <= demos.shape[1]:
        raise ValueError(f"horizon must be between 1 and the demo length {demos.shape[1]}, got {horizon}")
    dense = torch.from_numpy(phi)
    inputs = dense.to_sparse() if np.count_nonzero(phi) <= SPARSE_FEATURES_DENSITY * phi.size else dense
    return _Problem(dense, inputs, op, demos, horizon, empirical_svf(demos, op.n_states, horizon),
                    start_distribution(demos, op.n_states))


def _new_history() -> dict[str, list[float]]:
    return {"epoch": [], "log_likelihood": [], "svf_gap": [], "reward_std": [], "seconds": []}


def _record(history: dict, epoch: int, log_likelihood: float, grad: torch.Tensor, reward, began: float) -> None:
    """Append one epoch to the training curves; ``grad`` is ``(mu_demo - E[mu]) / horizon``."""
    history["epoch"].append(epoch)
    history["log_likelihood"].append(log_likelihood)
    history["svf_gap"].append(float(grad.abs().sum()))
    history["reward_std"].append(float(np.std(reward)))
    history["seconds"].append(time.perf_counter() - began)


# ---------------------------------------------------------------------------------------------
# The paper method: linear and deep (Wulfmeier) MaxEnt IRL
# ---------------------------------------------------------------------------------------------


def _seeded(seed: int, build):
    """``build()`` with torch's global generator seeded, leaving the caller's generator untouched."""
    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(seed)
        return build()


def _mlp(n_features: int, hidden: tuple[int, ...]) -> nn.Module:
    """Reward network: ``Linear -> ELU`` per hidden layer, then a linear output, ``(n, n_features) -> (n, 1)``."""
    layers, width = [], n_features
    for h in hidden:
        layers += [nn.Linear(width, h), nn.ELU()]
        width = h
    layers.append(nn.Linear(width, 1))
    return nn.Sequential(*layers)


@solver_threads()
def _fit_maxent(model: nn.Module, problem: _Problem, params: dict, progress: bool) -> IRLResult:
    """Gradient ascent of the demos' MaxEnt log-likelihood in the parameters of ``model``.

    ``params`` holds ``gamma``, ``epochs``, ``lr`` and ``l2`` (and is kept in the result).
    """
    pb, horizon = problem, problem.horizon
    mu_demo = torch.from_numpy(pb.mu_demo / horizon)
    optimiser = torch.optim.Adam(model.parameters(), lr=params["lr"], weight_decay=params["l2"])
    history, began = _new_history(), time.perf_counter()
    for epoch in tqdm(range(params["epochs"]), desc=params["method"], disable=not progress):
        reward = model(pb.inputs).squeeze(1)
        r = reward.detach().double().numpy()
        svf, log_policy = maxent_forward_backward(pb.op, r, params["gamma"], pb.start, horizon)
        grad = mu_demo - torch.from_numpy(svf) / horizon  # d log-likelihood per step / d reward
        optimiser.zero_grad()
        reward.backward(-grad.to(reward.dtype))  # the optimiser descends, so hand it the negative
        optimiser.step()
        _record(history, epoch, _demo_log_likelihood(log_policy, pb.demos, horizon), grad, r, began)
    with torch.no_grad():
        final = model(pb.inputs).squeeze(1).double().numpy()
    return IRLResult(reward=final, history=history, params=params)


def maxent_irl(
    features,
    P,
    demos,
    gamma: float,
    epochs: int = 200,
    lr: float = 0.05,
    seed: int = 0,
    *,
    horizon: int | None = None,
    l2: float = 0.0,
    return_history: bool = False,
    progress: bool = False,
) -> np.ndarray | IRLResult:
    """Linear MaxEnt IRL (Ziebart et al. 2008): ``reward = features @ theta``.

    The log-likelihood is concave in ``theta``; its gradient is ``features.T @ (mu_demo - E[mu])``
    (per step). Each epoch runs the MaxEnt forward-backward described in the module docstring.

    Args:
        features: ``(n_states, n_features)``.
        P: ``(n_states, n_actions, n_states)`` or a :class:`shipstudy.mdp.solvers.TransitionOperator`.
        demos: ``(n_trajectories, length, 2+)`` of ``(state, action, ...)``.
        gamma: discount of the soft backward pass (1 allowed: the horizon is finite).
        epochs: gradient steps.
        lr: Adam step size.
        seed: seeds the initial ``theta``, drawn small (``N(0, 0.01^2)``).
        horizon: steps of the forward-backward, at most the demo length (default: the length).
        l2: weight decay on ``theta``.
        return_history: return an :class:`IRLResult` (reward, training curves) instead of the reward.
        progress: show a progress bar.

    Returns:
        The reward per state ``(n_states,)``, or an :class:`IRLResult` if ``return_history``.
    """
    problem = _prepare(features, P, demos, horizon)

    def build() -> nn.Module:
        model = nn.Linear(problem.phi.shape[1], 1, bias=False)
        nn.init.normal_(model.weight, std=0.01)
        return model

    params = dict(method="maxent", gamma=gamma, epochs=epochs, lr=lr, seed=seed, horizon=problem.horizon, l2=l2)
    fit = _fit_maxent(_seeded(seed, build), problem, params, progress)
    return fit if return_history else fit.reward


def deep_maxent_irl(
    features,
    P,
    demos,
    gamma: float,
    epochs: int = 200,
    lr: float = 0.003,
    hidden: tuple[int, ...] = (32, 32),
    l2: float | None = None,
    seed: int = 0,
    variant: str = "wulfmeier",
    horizon: int | None = None,
    *,
    l1: float | None = None,
    vi_threshold: float = 1e-2,
    return_history: bool = False,
    progress: bool = False,
) -> np.ndarray | IRLResult:
    """Deep MaxEnt IRL (Wulfmeier et al. 2015): the reward is an MLP over state features.

    ``variant="wulfmeier"`` is the method of the papers, as in the module docstring: an MLP with
    ELU hidden layers and a linear output, PyTorch's default initialisation, Adam with weight decay
    ``l2``; it returns the reward of the final parameters.

    ``variant="alger"`` re-creates Alger's Theano library, which the thesis used, with its five
    departures from the papers (each described, with what the paper does instead, in the module
    docstring): (1) hard-max value iteration then a softmax, (2) convergence judged on the last
    state, (3) AdaGrad without memory, i.e. a sign-gradient step, (4) the penalty's value subtracted
    in place of its gradient, (5) the reward z-scored every step. It returns the z-scored reward of
    the last epoch, computed before that epoch's update, as the library does.

    Args:
        features: ``(n_states, n_features)``, e.g. :func:`shipstudy.states.state_features` or
            :func:`shipstudy.states.one_hot_features`.
        P: ``(n_states, n_actions, n_states)`` or a :class:`shipstudy.mdp.solvers.TransitionOperator`.
        demos: ``(n_trajectories, length, 2+)`` of ``(state, action, ...)``.
        gamma: discount (``"alger"`` needs ``gamma < 1``; ``"wulfmeier"`` allows 1).
        epochs: gradient steps.
        lr: step size (Adam for ``"wulfmeier"``, the sign step for ``"alger"``). On the quick
            profile's 1715-state MDP and expert demos (99 % "keep"), 0.01 lets the reward scale grow
            until the demos' log-likelihood falls again after ~80 epochs; 0.003 does not in 200.
        hidden: widths of the hidden layers; ``()`` makes the reward linear in the features.
        l2: weight decay (``"wulfmeier"``, default 1e-4) or the library's L2 coefficient
            (``"alger"``, default the library's 0.1).
        seed: seeds the initial weights.
        variant: ``"wulfmeier"`` or ``"alger"``.
        horizon: steps of the visitation frequencies, at most the demo length (default: the length).
        l1: ``"alger"`` only: the library's L1 coefficient (default the library's 0.1).
        vi_threshold: ``"alger"`` only: the value-iteration threshold on the last state.
        return_history: return an :class:`IRLResult` (reward, training curves) instead of the reward.
        progress: show a progress bar.

    Returns:
        The reward per state ``(n_states,)``, or an :class:`IRLResult` if ``return_history``.
    """
    if variant not in VARIANTS:
        raise ValueError(f"variant must be one of {VARIANTS}, got {variant!r}")
    if variant == "wulfmeier" and l1:
        raise ValueError("l1 is a parameter of the alger variant only")
    problem = _prepare(features, P, demos, horizon)
    hidden = tuple(int(h) for h in hidden)
    l2 = DEFAULT_L2[variant] if l2 is None else l2
    params = dict(method=f"deep_maxent/{variant}", gamma=gamma, epochs=epochs, lr=lr, hidden=list(hidden),
                  l2=l2, seed=seed, horizon=problem.horizon)
    if variant == "wulfmeier":
        model = _seeded(seed, lambda: _mlp(problem.phi.shape[1], hidden))
        fit = _fit_maxent(model, problem, params, progress)
    else:
        params.update(l1=ALGER_L1 if l1 is None else l1, vi_threshold=vi_threshold)
        fit = _fit_alger(problem, params, progress)
    return fit if return_history else fit.reward


# ---------------------------------------------------------------------------------------------
# The Theano library's variant (see the module docstring for each departure)
# ---------------------------------------------------------------------------------------------


def _alger_network(n_features: int, hidden: tuple[int, ...], seed: int) -> list[torch.Tensor]:
    """Weights ``[W_1, b_1, ..., W_k, b_k, alpha]`` drawn ``N(0, 1)``; ``W_i`` is ``(out, in)``."""
    gen = torch.Generator().manual_seed(seed)
    params, width = [], n_features
    for h in hidden:
        params += [torch.randn(h, width, generator=gen), torch.randn(h, generator=gen)]
        width = h
    params.append(torch.randn(width, generator=gen))
    return [p.double().requires_grad_() for p in params]


def _alger_forward(phi: torch.Tensor, params: list[torch.Tensor]) -> tuple[torch.Tensor, torch.Tensor]:
    """Last hidden layer ``(n_states, width)`` and the z-scored reward ``(n_states,)`` (departure 5)."""
    h = phi
    for w, b in zip(params[:-1:2], params[1:-1:2]):
        h = torch.sigmoid(h @ w.T + b)
    r = h @ params[-1]
    return h, (r - r.mean()) / r.std(correction=0)


@torch.no_grad()
@solver_threads()
def _alger_policy(op: TransitionOperator, reward: torch.Tensor, gamma: float, threshold: float) -> torch.Tensor:
    """The library's policy: hard-max VI judged on the last state, then a softmax (departures 1, 2).

    Returns:
        Log action probabilities, actions first, ``(n_actions, n_states)``.
    """
    v = torch.zeros(op.n_states, dtype=op.dtype)
    for _ in range(ALGER_MAX_SWEEPS):
        v_new = op.expect(reward + gamma * v).amax(dim=0)
        change = abs(float(v_new[-1] - v[-1]))  # the last state's change only
        v = v_new
        if change < threshold:
            break
    q = op.expect(reward + gamma * v)  # reward on arrival, as the library's Q
    z = (q - q.amax(dim=0)).clamp_min_(LOG_FLOOR)  # see shipstudy.mdp.solvers.LOG_FLOOR
    return z - z.exp().sum(dim=0).log_()


def _alger_step(params: list[torch.Tensor], h, reward, d, lr: float, l1: float, l2: float) -> None:
    """One parameter update with the library's gradient, penalty and AdaGrad (departures 3, 4, 5)."""
    hidden = params[:-1]
    grads = list(torch.autograd.grad(reward, hidden, grad_outputs=d)) if hidden else []
    n_states = reward.shape[0]
    with torch.no_grad():
        for i, p in enumerate(hidden):
            grads[i] = grads[i] - n_states * (l1 * p.abs().sum() + l2 * (p**2).sum())
        grads.append(h.T @ d)  # output weights: the raw (not z-scored) reward's gradient, no penalty
        for p, g in zip(params, grads):
            p += lr * g / (ALGER_ADAGRAD_EPSILON + g.abs())


@solver_threads()
def _fit_alger(problem: _Problem, params: dict, progress: bool) -> IRLResult:
    """Deep MaxEnt IRL as Alger's Theano library computes it (``params`` as :func:`deep_maxent_irl`'s)."""
    pb, horizon, gamma = problem, problem.horizon, params["gamma"]
    if not 0.0 <= gamma < 1.0:
        raise ValueError("the alger variant's value iteration needs 0 <= gamma < 1")
    weights = _alger_network(pb.phi.shape[1], tuple(params["hidden"]), params["seed"])
    phi, mu_demo = pb.phi.double(), torch.from_numpy(pb.mu_demo)
    last = _alger_forward(phi, weights)[1].detach().numpy()
    history, began = _new_history(), time.perf_counter()
    for epoch in tqdm(range(params["epochs"]), desc=params["method"], disable=not progress):
        h, reward = _alger_forward(phi, weights)
        log_policy = _alger_policy(pb.op, reward.detach().to(pb.op.dtype), gamma, params["vi_threshold"])
        policy = log_policy.exp().T.numpy()  # (n_states, n_actions); log_policy >= LOG_FLOOR - log(A)
        d = mu_demo - torch.from_numpy(expected_svf(pb.op, policy, pb.start, horizon))
        _alger_step(weights, h.detach(), reward, d, params["lr"], params["l1"], params["l2"])
        last = reward.detach().numpy().copy()  # the library returns the reward before the update
        ll = _demo_log_likelihood(log_policy.T.numpy(), pb.demos, horizon)
        _record(history, epoch, ll, d / horizon, last, began)
    return IRLResult(reward=last, history=history, params=params)


# ---------------------------------------------------------------------------------------------
# Recovery metrics
# ---------------------------------------------------------------------------------------------


def reward_correlation(true_reward, learned_reward) -> float:
    """Pearson correlation over states between two rewards (NaN if either is constant).

    Args:
        true_reward: ``(n_states,)``.
        learned_reward: ``(n_states,)``.
    """
    x = np.asarray(true_reward, dtype=float) - np.mean(true_reward)
    y = np.asarray(learned_reward, dtype=float) - np.mean(learned_reward)
    denominator = np.sqrt((x @ x) * (y @ y))
    return float(x @ y / denominator) if denominator > 0 else float("nan")


def action_agreement(policy_or_q, demos) -> float:
    """Fraction of demo ``(state, action)`` pairs whose action is the policy's choice in that state.

    Args:
        policy_or_q: action per state ``(n_states,)`` int, or action scores ``(n_states, n_actions)``
            (a stochastic policy or a Q table), whose argmax (lowest action on ties) is the choice.
        demos: ``(n_trajectories, length, 2+)`` of ``(state, action, ...)``.

    Returns:
        A fraction in [0, 1].
    """
    table = np.asarray(policy_or_q)
    choice = table.argmax(axis=1) if table.ndim == 2 else table.astype(np.int64)
    sa = np.asarray(demos)[..., :2].astype(np.int64).reshape(-1, 2)
    return float(np.mean(choice[sa[:, 0]] == sa[:, 1]))
