"""Deep MaxEnt IRL as Matthew Alger's Theano library computes it, which the thesis used (§4.1.2, §4.2.6, §5.2).

:func:`fit` is what ``deep_maxent_irl(..., variant="alger")`` (:mod:`shipstudy.irl.maxent`) runs. It
re-creates Alger's ``irl/deep_maxent.py``, so the thesis's conditions can be re-run. The network is
the library's (sigmoid hidden layers with biases, a linear output without bias, every weight drawn
``N(0, 1)``); the gradient is the raw count difference ``mu_demo - E[mu]`` (not divided by the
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

The reward returned is the z-scored reward of the last epoch, computed before that epoch's
update, as the library does.
"""

from __future__ import annotations

import time

import torch

from shipstudy.irl.problem import IRLResult, Problem, demo_log_likelihood, new_history, record
from shipstudy.mdp.solvers import LOG_FLOOR, expected_svf, solver_threads
from shipstudy.mdp.transition_operator import TransitionOperator
from shipstudy.progress import progress_bar

__all__ = ["fit", "network", "forward", "log_policy", "step"]

L1 = 0.1
"""The library's default L1 coefficient."""
L2 = 0.1
"""The library's default L2 coefficient."""
VI_THRESHOLD = 1e-2
"""The library's value-iteration threshold on the last state's change (departure 2)."""
ADAGRAD_EPSILON = 1e-6
"""The library's AdaGrad stabiliser (added to the root of the squared-gradient history)."""
MAX_SWEEPS = 1000
"""The library's cap on value-iteration sweeps per epoch."""


def network(n_features: int, hidden: tuple[int, ...], seed: int) -> list[torch.Tensor]:
    """Weights ``[W_1, b_1, ..., W_k, b_k, alpha]`` drawn ``N(0, 1)``; ``W_i`` is ``(out, in)``."""
    gen = torch.Generator().manual_seed(seed)
    params, width = [], n_features
    for h in hidden:
        params += [torch.randn(h, width, generator=gen), torch.randn(h, generator=gen)]
        width = h
    params.append(torch.randn(width, generator=gen))
    return [p.double().requires_grad_() for p in params]


def forward(phi: torch.Tensor, params: list[torch.Tensor]) -> tuple[torch.Tensor, torch.Tensor]:
    """Last hidden layer ``(n_states, width)`` and the z-scored reward ``(n_states,)`` (departure 5).

    Args:
        phi: features ``(n_states, n_features)``, float64.
        params: the weights of :func:`network`.
    """
    h = phi
    for w, b in zip(params[:-1:2], params[1:-1:2]):
        h = torch.sigmoid(h @ w.T + b)
    r = h @ params[-1]
    return h, (r - r.mean()) / r.std(correction=0)


@torch.no_grad()
@solver_threads()
def log_policy(op: TransitionOperator, reward: torch.Tensor, gamma: float, threshold: float) -> torch.Tensor:
    """The library's policy: hard-max VI judged on the last state, then a softmax (departures 1, 2).

    Args:
        op: the transition operator.
        reward: ``(n_states,)``, received on arrival.
        gamma: discount, ``0 <= gamma < 1``.
        threshold: value iteration stops once the last state's value changes by less.

    Returns:
        Log action probabilities, actions first, ``(n_actions, n_states)``.
    """
    v = torch.zeros(op.n_states, dtype=op.dtype)
    for _ in range(MAX_SWEEPS):
        v_new = op.expect(reward + gamma * v).amax(dim=0)
        change = abs(float(v_new[-1] - v[-1]))  # the last state's change only
        v = v_new
        if change < threshold:
            break
    q = op.expect(reward + gamma * v)  # reward on arrival, as the library's Q
    z = (q - q.amax(dim=0)).clamp_min_(LOG_FLOOR)  # see shipstudy.mdp.solvers.LOG_FLOOR
    return z - z.exp().sum(dim=0).log_()


def step(params: list[torch.Tensor], h, reward, d, lr: float, l1: float, l2: float) -> None:
    """One parameter update with the library's gradient, penalty and AdaGrad (departures 3, 4, 5).

    Args:
        params: the weights of :func:`network`, updated in place.
        h: last hidden layer ``(n_states, width)``, detached.
        reward: the z-scored reward ``(n_states,)`` of :func:`forward`, still in the graph.
        d: ``mu_demo - E[mu]`` ``(n_states,)``.
        lr: step size of the sign step.
        l1, l2: the library's penalty coefficients.
    """
    hidden = params[:-1]
    grads = list(torch.autograd.grad(reward, hidden, grad_outputs=d)) if hidden else []
    n_states = reward.shape[0]
    with torch.no_grad():
        for i, p in enumerate(hidden):
            grads[i] = grads[i] - n_states * (l1 * p.abs().sum() + l2 * (p**2).sum())
        grads.append(h.T @ d)  # output weights: the raw (not z-scored) reward's gradient, no penalty
        for p, g in zip(params, grads):
            p += lr * g / (ADAGRAD_EPSILON + g.abs())


@solver_threads()
def fit(problem: Problem, params: dict, progress: bool) -> IRLResult:
    """Deep MaxEnt IRL as Alger's Theano library computes it.

    Args:
        problem: the validated inputs (:func:`shipstudy.irl.problem.prepare`).
        params: ``method, gamma, epochs, lr, hidden, l1, l2, seed, vi_threshold`` (as
            :func:`shipstudy.irl.maxent.deep_maxent_irl` fills them); kept in the result.
        progress: show a progress bar.
    """
    pb, horizon, gamma = problem, problem.horizon, params["gamma"]
    if not 0.0 <= gamma < 1.0:
        raise ValueError("the alger variant's value iteration needs 0 <= gamma < 1")
    weights = network(pb.phi.shape[1], tuple(params["hidden"]), params["seed"])
    phi, mu_demo = pb.phi.double(), torch.from_numpy(pb.mu_demo)
    last = forward(phi, weights)[1].detach().numpy()
    history, began = new_history(), time.perf_counter()
    for epoch in progress_bar(range(params["epochs"]), desc=params["method"], progress=progress):
        h, reward = forward(phi, weights)
        logp = log_policy(pb.op, reward.detach().to(pb.op.dtype), gamma, params["vi_threshold"])
        policy = logp.exp().T.numpy()  # (n_states, n_actions); logp >= LOG_FLOOR - log(A)
        d = mu_demo - torch.from_numpy(expected_svf(pb.op, policy, pb.start, horizon))
        step(weights, h.detach(), reward, d, params["lr"], params["l1"], params["l2"])
        last = reward.detach().numpy().copy()  # the library returns the reward before the update
        ll = demo_log_likelihood(logp.T.numpy(), pb.demos, horizon)
        record(history, epoch, ll, d / horizon, last, began)
    return IRLResult(reward=last, history=history, params=params)
