"""Maximum-entropy inverse RL over the tabular MDP: linear (Ziebart 2008) and deep (Wulfmeier 2015).

The thesis learns the reward of the 1715-state ship-steering MDP from the expert runs with Deep
MaxEnt IRL (background §2.4.3, method §4.2.6, results §5.2), using Matthew Alger's Theano library (§4.1.2).
This module gives

* :func:`maxent_irl`: linear MaxEnt IRL, ``reward = features @ theta`` (Ziebart et al. 2008);
* :func:`deep_maxent_irl`: the reward is an MLP over state features (Wulfmeier et al. 2015), in
  two variants: ``"wulfmeier"`` (the method as the papers describe it, below) and ``"alger"``
  (the Theano library's departures from the papers, so the thesis's conditions can be re-created;
  :mod:`shipstudy.irl.alger` computes it and describes each departure).

The inputs, the demos' statistics and the result are shared with the library's variant
(:mod:`shipstudy.irl.problem`); how well a fit recovers a known reward is measured by
:mod:`shipstudy.irl.metrics`. Arguments follow Alger's library: ``features``
``(n_states, n_features)``, ``P`` ``(n_states, n_actions, n_states)`` (see
:mod:`shipstudy.mdp.solvers` for the conventions), ``demos`` ``(n_trajectories, length, 2 or
more)`` of ``(state, action, ...)``. The IRL sees arrays only.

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
"""

from __future__ import annotations

import time

import numpy as np
import torch
from torch import nn
from tqdm.auto import tqdm

from shipstudy.irl import alger, forms
from shipstudy.irl.problem import IRLResult, Problem, demo_log_likelihood, new_history, prepare, record
from shipstudy.mdp.solvers import maxent_forward_backward, solver_threads

__all__ = ["IRLResult", "maxent_irl", "deep_maxent_irl"]

VARIANTS = ("wulfmeier", "alger")
"""Names of the deep MaxEnt IRL variants."""
DEFAULT_L2 = {"wulfmeier": 1e-4, "alger": alger.L2}
"""Default ``l2`` of each variant: a light weight decay, and the Theano library's default."""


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
def _fit_maxent(model: nn.Module, problem: Problem, params: dict, progress: bool) -> IRLResult:
    """Gradient ascent of the demos' MaxEnt log-likelihood in the parameters of ``model``.

    ``params`` holds ``gamma``, ``epochs``, ``lr`` and ``l2`` (and is kept in the result).
    """
    pb, horizon = problem, problem.horizon
    mu_demo = torch.from_numpy(pb.mu_demo / horizon)
    mu_demo_sa = torch.from_numpy(pb.mu_demo_sa / horizon)
    optimiser = torch.optim.Adam(model.parameters(), lr=params["lr"], weight_decay=params["l2"])
    history, began = new_history(), time.perf_counter()
    for epoch in tqdm(range(params["epochs"]), desc=params["method"], disable=not progress):
        reward = model(pb.inputs)
        reward = reward.squeeze(1) if reward.dim() == 2 and reward.shape[1] == 1 else reward
        per_action = reward.dim() == 2  # a reward per state and action (forms.SituationReward)
        r = reward.detach().double().numpy()
        svf, log_policy = maxent_forward_backward(pb.op, r, params["gamma"], pb.start, horizon,
                                                  state_action=per_action)
        # d log-likelihood per step / d reward
        grad = (mu_demo_sa if per_action else mu_demo) - torch.from_numpy(svf) / horizon
        optimiser.zero_grad()
        reward.backward(-grad.to(reward.dtype))  # the optimiser descends, so hand it the negative
        optimiser.step()
        record(history, epoch, demo_log_likelihood(log_policy, pb.demos, horizon), grad, r, began)
    with torch.no_grad():
        final = model(pb.inputs)
        final = (final.squeeze(1) if final.dim() == 2 and final.shape[1] == 1 else final).double().numpy()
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
    problem = prepare(features, P, demos, horizon)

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
    vi_threshold: float = alger.VI_THRESHOLD,
    form: str = "state",
    return_history: bool = False,
    progress: bool = False,
) -> np.ndarray | IRLResult:
    """Deep MaxEnt IRL (Wulfmeier et al. 2015): the reward is an MLP over state features.

    ``variant="wulfmeier"`` is the method of the papers, as in the module docstring: an MLP with
    ELU hidden layers and a linear output, PyTorch's default initialisation, Adam with weight decay
    ``l2``; it returns the reward of the final parameters.

    ``variant="alger"`` re-creates Alger's Theano library, which the thesis used, with its five
    departures from the papers (each described, with what the paper does instead, in
    :mod:`shipstudy.irl.alger`): (1) hard-max value iteration then a softmax, (2) convergence judged on the last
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
        form: ``"wulfmeier"`` only: the reward's form (:mod:`shipstudy.irl.forms`): ``"state"``, one
            network over the features, a reward per state; ``"situation"``, a network over the
            situation's features plus a learned cost of the rudder and of moving it, a reward per
            state and action ``(n_states, n_actions)`` (the features must be the 4 state features).
        return_history: return an :class:`IRLResult` (reward, training curves) instead of the reward.
        progress: show a progress bar.

    Returns:
        The reward per state ``(n_states,)``, or an :class:`IRLResult` if ``return_history``.
    """
    if variant not in VARIANTS:
        raise ValueError(f"variant must be one of {VARIANTS}, got {variant!r}")
    if variant == "wulfmeier" and l1:
        raise ValueError("l1 is a parameter of the alger variant only")
    if variant != "wulfmeier" and form != "state":
        raise ValueError(f"the {form!r} reward form is fitted by the wulfmeier variant only")
    problem = prepare(features, P, demos, horizon)
    hidden = tuple(int(h) for h in hidden)
    l2 = DEFAULT_L2[variant] if l2 is None else l2
    params = dict(method=f"deep_maxent/{variant}", gamma=gamma, epochs=epochs, lr=lr, hidden=list(hidden),
                  l2=l2, seed=seed, horizon=problem.horizon, form=form)
    if variant == "wulfmeier":
        model = _seeded(seed, lambda: forms.build(form, problem.phi.shape[1], hidden))
        fit = _fit_maxent(model, problem, params, progress)
    else:
        params.update(l1=alger.L1 if l1 is None else l1, vi_threshold=vi_threshold)
        fit = alger.fit(problem, params, progress)
    return fit if return_history else fit.reward
