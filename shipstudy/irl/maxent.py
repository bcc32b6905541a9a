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

1. ``reward = f_theta(features)``, shape ``(n_states,)`` (the deep fit's features standardised, below);
2. the MaxEnt forward-backward (:func:`shipstudy.mdp.solvers.maxent_forward_backward`): a finite-horizon soft
   value iteration over ``horizon`` steps, discounted by ``gamma``, gives a time-varying MaxEnt
   policy ``pi_t(a | s) = exp(Q_t(s, a) - V_t(s))``, rolled forward from the demos' empirical
   start-state distribution to the expected state visitation frequencies ``E[mu]``. The horizon
   defaults to the demo length, so that ``E[mu]`` and the demos' visitation counts ``mu_demo``
   count the same number of steps (``backward="stationary"``: infinite-horizon soft value iteration
   to a tolerance instead, one policy for every step, as Algorithm 1 has it;
   :mod:`shipstudy.irl.stationary`);
3. the gradient in the reward of the objective (``objective``) is backpropagated into ``theta``
   (gradient ascent, by Adam, with weight decay ``l2``).

The objective is the one both papers state, the demos' log-likelihood, here the mean action
log-likelihood per step ``L = mean_{n, t} log pi_t(a_t | s_t)`` (Ziebart's causal likelihood, which
conditions on the states the dynamics actually produced). Its gradient in the reward is
:func:`likelihood_gradient`::

    dL/dr = ( mu_demo + sum_t m_t ) / horizon,   m_t = src_t + gamma * push_{t-1}(m_{t-1}),
    src_t = gamma * (1/N) sum_n P[s_{t-1}, a_{t-1}, :] - (1/N) sum_n onehot(s_t)

over the ``N`` demos and ``t < horizon`` (no ``P`` term at ``t = 0``), with ``push_t`` one step of
the model's policy ``pi_t`` through ``P`` (the forward pass of ``E[mu]``, here carrying signed mass,
discounted). For a reward per state and action, ``mu_demo`` counts (state, action) visits and
``m_t`` is replaced by its flow ``pi_t(a | s) m_t(s)``. For deterministic dynamics and ``gamma = 1`` the
sources after ``t = 0`` cancel (the next state is the one the demo reached) and ``dL/dr`` is the
familiar visitation gap ``(mu_demo - E[mu]) / horizon`` of Ziebart (2008) and Wulfmeier et al.
(2015), Algorithm 1. With stochastic dynamics the gap is the likelihood gradient only in
expectation over the wind: each demo's realised successor states enter ``mu_demo`` as noise that
the sources ``src_t`` remove, and for ``gamma < 1`` the gap (discounted backward pass, visits
counted undiscounted) is not even that. ``objective="visitation"`` keeps that update (the study's
until the objectworld check below, and Wulfmeier et al.'s algorithm as written).

Why the likelihood is the default: on Levine's objectworld (:mod:`shipstudy.irl.objectworld`;
16 x 16, 30 % wind, 64 optimal demos of 32 steps, ``gamma = 0.9``), deep MaxEnt following the gap
reaches an EVD of 0.37 (mean of 10 instances), against 0.78 for linear MaxEnt and 0.39 for a plain
stationary soft-value-iteration implementation, also following the gap; following the likelihood it
reaches 0.17 (linear stays at 0.79). On three of these instances it reaches 0.10 in 400 epochs, and no
other change brings the gap's EVD below 0.26: learning rate (0.001 to 0.1), weight decay, no
division by the horizon, 1000 epochs, ReLU for ELU, standardised features, a stationary soft policy,
discounted counts; 256 demos instead of 64 bring it to 0.19, the mark of an estimate that its noise,
not its model, limits. ``tests/test_objectworld.py`` checks :func:`likelihood_gradient` against
finite differences and the EVDs on a seeded instance. (These figures are of the fit on the raw
features, before the next paragraph.)

The features' scale (issue 28): ``variant="wulfmeier"`` feeds the network the *standardised*
features, each continuous column shifted to mean 0 and scaled to standard deviation 1 over the
states (:func:`shipstudy.irl.problem.standardised`; one-hot columns are kept). Adam moves every
weight by about its step size whatever the size of its gradient, so how far an epoch moves the
reward along a feature, and how differently it moves the hidden units, depends on the features'
units. The reviewer's objectworld (:class:`shipstudy.irl.objectworld.ReviewerWorld`) gives two
features of standard deviation 0.06 to 0.08 (Chebyshev distances over 16); Levine's as the study
builds it four that are all positive (mean about 2 cells). Measured by :mod:`shipstudy.irl.diagnosis`
(10 instances of each, 64 greedy demos of 32 steps, 200 epochs at step 0.01), the fit on the raw
features reaches a mean EVD of 0.262 and 0.171, behind a plain implementation of Algorithm 1 on the
first (0.211) and ahead of linear MaxEnt (0.433 and 0.793); standardised, 0.035 and 0.079, against
0.211 and 0.306 for the plain implementation. The half that matters is the one each generator
lacks: scaling alone gives 0.089 on the reviewer's (centring alone 0.268), centring alone 0.079 on
Levine's (scaling alone 0.169). No other single change comes near: the visitation gap 0.297 and
0.266, the stationary backward pass 0.335 and 0.154, a horizon of 16 steps 0.157 and 0.138, ReLU
0.170 and 0.159, another initial seed 0.231 and 0.148, the plain implementation's unscaled gradient
0.255 and 0.164, three times the step size 0.211 and 0.140. On the reviewer's features the learned
reward's spread over the states is 6.2 before and 73 after, in the same 200 epochs: standardised,
the fit goes further along the features.
The thesis states no scaling of the features, Alger's library takes them as given (its variant here
too), and Wulfmeier et al.'s Algorithm 1 leaves it open; ``standardise=False`` is the fit as it was.
With the features standardised, the likelihood gradient stays ahead of the visitation gap (0.035
against 0.084, 0.079 against 0.176), and the stationary backward pass does as well as the finite one
(0.036, 0.084).

The training curves record the demos' action log-likelihood under each epoch's policy (the
objective) and the visitation gap ``sum_s |mu_demo - E[mu]| / horizon`` (a diagnostic: with
stochastic dynamics it need not close when the likelihood is highest).
"""

from __future__ import annotations

import time

import numpy as np
import torch
from torch import nn

from shipstudy.irl import alger, forms, stationary
from shipstudy.irl.problem import IRLResult, Problem, new_history, prepare, record
from shipstudy.mdp.solvers import LOG_FLOOR, maxent_log_policy, solver_threads
from shipstudy.mdp.transition_operator import TransitionOperator
from shipstudy.progress import progress_bar

__all__ = ["IRLResult", "maxent_irl", "deep_maxent_irl", "likelihood_gradient"]

VARIANTS = ("wulfmeier", "alger")
"""Names of the deep MaxEnt IRL variants."""
DEFAULT_L2 = {"wulfmeier": 1e-4, "alger": alger.L2}
"""Default ``l2`` of each variant: a light weight decay, and the Theano library's default."""
OBJECTIVES = ("likelihood", "visitation")
"""What the paper method's fits ascend: the demos' action log-likelihood (its exact gradient), or the
visitation gap ``mu_demo - E[mu]`` of Wulfmeier et al.'s Algorithm 1 (see the module docstring)."""
BACKWARDS = ("finite", "stationary")
"""The backward pass of an epoch: finite-horizon soft value iteration over the horizon (a policy per
step), or infinite-horizon soft value iteration to a tolerance (one policy, Wulfmeier et al.'s
Algorithm 1; :mod:`shipstudy.irl.stationary`)."""


def _seeded(seed: int, build):
    """``build()`` with torch's global generator seeded, leaving the caller's generator untouched."""
    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(seed)
        return build()


# ---------------------------------------------------------------------------------------------
# The gradient of the demos' log-likelihood
# ---------------------------------------------------------------------------------------------


@torch.no_grad()
def _likelihood_sources(op: TransitionOperator, demos: np.ndarray, horizon: int, gamma: float) -> torch.Tensor:
    """The sources ``src_t`` of the likelihood gradient (module docstring), ``(horizon, n_states)``.

    ``src_t = gamma * mean_n P[s_{t-1}, a_{t-1}, :] - mean_n onehot(s_t)``: where the demos' chosen
    actions lead in expectation, less where the demos are. They do not depend on the reward, so a
    fit computes them once.
    """
    s = torch.from_numpy(np.ascontiguousarray(demos[:, :horizon, 0]))
    a = torch.from_numpy(np.ascontiguousarray(demos[:, :horizon, 1]))
    share = torch.full((s.shape[0],), 1.0 / s.shape[0], dtype=op.dtype)
    sources = torch.zeros(horizon, op.n_states, dtype=op.dtype)
    for t in range(horizon):
        sources[t].index_add_(0, s[:, t], share, alpha=-1.0)
        if t + 1 < horizon:
            chosen = torch.zeros(op.n_actions * op.n_states, dtype=op.dtype)
            chosen.index_add_(0, a[:, t] * op.n_states + s[:, t], share)  # actions-first layout
            sources[t + 1].add_(op.push(chosen.view(op.n_actions, op.n_states)), alpha=gamma)
    return sources


@torch.no_grad()
def _roll_forward(op: TransitionOperator, policy: torch.Tensor, start: torch.Tensor | None,
                  sources: torch.Tensor | None, gamma: float, state_action: bool) -> list[torch.Tensor]:
    """The forward pass of an epoch: ``E[mu]`` and the sources' sweep ``sum_t m_t``, in one loop over time.

    ``D_0 = start``, ``D_{t+1} = push_t(D_t)`` (:func:`shipstudy.mdp.solvers.expected_svf`), and
    ``m_0 = src_0``, ``m_{t+1} = src_{t+1} + gamma * push_t(m_t)`` (module docstring), with ``push_t``
    one step of the policy ``pi_t`` through ``P``. Both are rows of one ``(k, n_states)`` tensor, so
    one product by ``pi_t`` and one sum serve both every step, each into a buffer made once.

    Args:
        op: the prepared ``P``.
        policy: ``pi_t(a | s)``, actions first ``(T, n_actions, n_states)``.
        start: ``(n_states,)``, or None for the sweep alone.
        sources: ``src_t``, ``(T, n_states)``, or None for ``E[mu]`` alone.
        gamma: discount of the sweep.
        state_action: count flows ``pi_t(a | s) D_t(s)`` (actions first ``(n_actions, n_states)``).

    Returns:
        ``[E[mu]]``, ``[sum_t m_t]`` or both, in that order, each ``(n_states,)`` or ``(n_actions, n_states)``.
    """
    horizon, sweep = policy.shape[0], sources is not None
    mass = torch.stack(([] if start is None else [start]) + ([sources[0]] if sweep else []))  # (k, n_states)
    flow = torch.empty(mass.shape[0], op.n_actions, op.n_states, dtype=op.dtype)
    counted = flow if state_action else mass
    total = torch.zeros_like(counted)
    steps, rows, flows = policy.unbind(0), mass.unbind(0), flow.unbind(0)  # views, made once
    later = sources.unbind(0) if sweep else None
    for t in range(horizon):
        torch.mul(steps[t], mass.unsqueeze(1), out=flow)  # pi_t(a | s) times each row's mass at s
        total += counted
        if t + 1 < horizon:
            for row, out in zip(flows, rows):
                op.push(row, out=out)
            if sweep:
                rows[-1].mul_(gamma).add_(later[t + 1])
    return list(total.unbind(0))


def _policy(log_policy: torch.Tensor, out: torch.Tensor | None = None) -> torch.Tensor:
    """``exp`` of a log-policy, floored at :data:`shipstudy.mdp.solvers.LOG_FLOOR` (into ``out`` if given)."""
    return torch.clamp_min(log_policy, LOG_FLOOR, out=out).exp_()


def likelihood_gradient(P, reward, gamma: float, demos, horizon: int | None = None) -> np.ndarray:
    """Gradient in the reward of the demos' mean action log-likelihood per step.

    The objective is :func:`shipstudy.irl.problem.demo_log_likelihood` of the finite-horizon MaxEnt
    policy of ``reward`` (:func:`shipstudy.mdp.solvers.maxent_forward_backward`); the gradient is
    the one the paper method's fits follow by default (the module docstring derives it).

    Args:
        P: ``(n_states, n_actions, n_states)`` or a :class:`shipstudy.mdp.transition_operator.TransitionOperator`.
        reward: ``(n_states,)``, or ``(n_states, n_actions)`` for a reward per state and action.
        gamma: discount of the backward pass.
        demos: ``(n_trajectories, length, 2+)`` of ``(state, action, ...)``.
        horizon: steps counted, at most the demo length (default: the length).

    Returns:
        ``d L / d reward``, the shape of ``reward``.
    """
    reward = np.asarray(reward, dtype=float)
    pb = prepare(np.zeros((reward.shape[0], 1)), P, demos, horizon)  # the features play no part here
    state_action = reward.ndim == 2
    if reward.shape not in ((pb.op.n_states,), (pb.op.n_states, pb.op.n_actions)):
        raise ValueError(f"reward must have shape ({pb.op.n_states},) or ({pb.op.n_states}, {pb.op.n_actions}), "
                         f"got {reward.shape}")
    r = torch.from_numpy(np.ascontiguousarray(reward.T))  # actions first
    policy = _policy(maxent_log_policy(pb.op, r, gamma, pb.horizon))
    sources = _likelihood_sources(pb.op, pb.demos, pb.horizon, gamma)
    swept = _roll_forward(pb.op, policy, None, sources, gamma, state_action)[0]
    mu = pb.mu_demo_sa if state_action else pb.mu_demo
    return (mu + (swept.t().numpy() if state_action else swept.numpy())) / pb.horizon


# ---------------------------------------------------------------------------------------------
# The fit loop
# ---------------------------------------------------------------------------------------------


@solver_threads()
def _fit_maxent(model: nn.Module, problem: Problem, params: dict, progress: bool) -> IRLResult:
    """Gradient ascent of the demos' MaxEnt log-likelihood in the parameters of ``model``.

    ``params`` holds ``gamma``, ``epochs``, ``lr``, ``l2`` and ``objective`` (and is kept in the result).
    Everything an epoch needs besides the network is made once, before the loop: the sources, the
    demo statistics as tensors, and the buffers of the backward and forward passes, which every
    epoch fills again; an epoch runs on tensors only.
    """
    pb, op, horizon, gamma = problem, problem.op, problem.horizon, params["gamma"]
    if params["objective"] not in OBJECTIVES:
        raise ValueError(f"objective must be one of {OBJECTIVES}, got {params['objective']!r}")
    if params.setdefault("backward", "finite") not in BACKWARDS:
        raise ValueError(f"backward must be one of {BACKWARDS}, got {params['backward']!r}")
    likelihood, steady = params["objective"] == "likelihood", params["backward"] == "stationary"
    sources = _likelihood_sources(op, pb.demos, horizon, gamma) if likelihood and not steady else None
    start = torch.from_numpy(pb.start)
    mu_demo = torch.from_numpy(pb.mu_demo / horizon)
    mu_demo_sa = torch.from_numpy(pb.mu_demo_sa / horizon)
    values = (torch.empty(horizon, op.n_states, dtype=op.dtype),  # V and Q of the backward pass
              torch.empty(horizon, op.n_actions, op.n_states, dtype=op.dtype))
    policy = torch.empty_like(values[1])
    optimiser = torch.optim.Adam(model.parameters(), lr=params["lr"], weight_decay=params["l2"])
    history, began = new_history(), time.perf_counter()
    for epoch in progress_bar(range(params["epochs"]), desc=params["method"], progress=progress):
        reward = model(pb.inputs)
        reward = reward.squeeze(1) if reward.dim() == 2 and reward.shape[1] == 1 else reward
        per_action = reward.dim() == 2  # a reward per state and action (forms.SituationReward)
        r = reward.detach().double()
        r_first = r.t().contiguous() if per_action else r  # actions first
        if steady:  # one policy for every step
            log_policy = stationary.log_policy(op, r_first, gamma).expand(horizon, -1, -1)
        else:
            log_policy = maxent_log_policy(op, r_first, gamma, horizon, out=values)
        visits = _roll_forward(op, _policy(log_policy, out=policy), start, sources, gamma, per_action)
        mu = mu_demo_sa if per_action else mu_demo
        gap = mu - (visits[0].t() if per_action else visits[0]) / horizon
        if likelihood and steady:
            grad = stationary.likelihood_gradient(op, policy[0], mu_demo, mu_demo_sa.t(), gamma, per_action)
            grad = grad.t() if per_action else grad
        else:
            grad = (mu + (visits[1].t() if per_action else visits[1]) / horizon) if likelihood else gap
        optimiser.zero_grad()
        reward.backward(-grad.to(reward.dtype))  # the optimiser descends, so hand it the negative
        optimiser.step()
        record(history, epoch, pb.log_likelihood(log_policy), gap, r.numpy(), began)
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
    objective: str = "likelihood",
    return_history: bool = False,
    progress: bool = False,
) -> np.ndarray | IRLResult:
    """Linear MaxEnt IRL (Ziebart et al. 2008): ``reward = features @ theta``.

    The gradient in ``theta`` is ``features.T @ dL/dr``, with ``dL/dr`` that of the module docstring
    (for deterministic dynamics and ``gamma = 1``, ``(mu_demo - E[mu]) / horizon``, and the
    log-likelihood is concave in ``theta``). Each epoch runs the MaxEnt forward-backward described
    in the module docstring.

    Args:
        features: ``(n_states, n_features)``.
        P: ``(n_states, n_actions, n_states)`` or a :class:`shipstudy.mdp.transition_operator.TransitionOperator`.
        demos: ``(n_trajectories, length, 2+)`` of ``(state, action, ...)``.
        gamma: discount of the soft backward pass (1 allowed: the horizon is finite).
        epochs: gradient steps.
        lr: Adam step size.
        seed: seeds the initial ``theta``, drawn small (``N(0, 0.01^2)``).
        horizon: steps of the forward-backward, at most the demo length (default: the length).
        l2: weight decay on ``theta``.
        objective: ``"likelihood"`` (the exact gradient of the demos' log-likelihood) or
            ``"visitation"`` (the gap ``mu_demo - E[mu]``); see :data:`OBJECTIVES`.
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

    params = dict(method="maxent", gamma=gamma, epochs=epochs, lr=lr, seed=seed, horizon=problem.horizon, l2=l2,
                  objective=objective)
    fit = _fit_maxent(_seeded(seed, build), problem, params, progress)
    return fit if return_history else fit.reward


def _check_variant_options(variant, l1, form, objective, standardise, activation, backward) -> None:
    """ValueError for an option the chosen variant of :func:`deep_maxent_irl` does not have."""
    if variant not in VARIANTS:
        raise ValueError(f"variant must be one of {VARIANTS}, got {variant!r}")
    if variant == "wulfmeier":
        if l1:
            raise ValueError("l1 is a parameter of the alger variant only")
        return
    if form != "state":
        raise ValueError(f"the {form!r} reward form is fitted by the wulfmeier variant only")
    if objective is not None:
        raise ValueError("objective is a parameter of the wulfmeier variant only (alger follows its count gap)")
    if standardise or activation != "elu" or backward != "finite":
        raise ValueError("standardise, activation and backward are parameters of the wulfmeier variant only "
                         "(alger keeps the library's raw features, sigmoid layers and value iteration)")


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
    objective: str | None = None,
    standardise: bool | None = None,
    activation: str = "elu",
    backward: str = "finite",
    return_history: bool = False,
    progress: bool = False,
) -> np.ndarray | IRLResult:
    """Deep MaxEnt IRL (Wulfmeier et al. 2015): the reward is an MLP over state features.

    ``variant="wulfmeier"`` is the method of the papers, as in the module docstring: an MLP with
    ELU hidden layers and a linear output over the standardised features (each continuous column
    z-scored over the states, :func:`shipstudy.irl.problem.standardised`), PyTorch's default
    initialisation, Adam with weight decay ``l2``, ascending the demos' log-likelihood by its exact
    gradient (``objective="likelihood"``) or by the visitation gap of Wulfmeier et al.'s Algorithm 1
    (``"visitation"``); it returns the reward of the final parameters.

    Which objective for what: ``"likelihood"`` (the default) is the exact gradient of the demos'
    action log-likelihood, right wherever the dynamics are stochastic (the wind of an objectworld,
    the ship's estimated ``P``), because it does not count the states the noise took the demos to
    as the experts' choice; ``"visitation"`` is Algorithm 1 as the paper writes it, equal to the
    likelihood gradient for deterministic dynamics and ``gamma = 1``, and otherwise only in
    expectation: the one to re-run the paper method as written (the study's ``PAPER`` row). On
    greedy demonstrations, which no MaxEnt policy draws, both are estimates; measured on two
    objectworld generators in :mod:`shipstudy.irl.diagnosis`.

    ``variant="alger"`` re-creates Alger's Theano library, which the thesis used, with its five
    departures from the papers (each described, with what the paper does instead, in
    :mod:`shipstudy.irl.alger`): (1) hard-max value iteration then a softmax, (2) convergence judged on the last
    state, (3) AdaGrad without memory, i.e. a sign-gradient step, (4) the penalty's value subtracted
    in place of its gradient, (5) the reward z-scored every step. It returns the z-scored reward of
    the last epoch, computed before that epoch's update, as the library does.

    Args:
        features: ``(n_states, n_features)``, e.g. :func:`shipstudy.states.state_features` or
            :func:`shipstudy.states.one_hot_features`.
        P: ``(n_states, n_actions, n_states)`` or a :class:`shipstudy.mdp.transition_operator.TransitionOperator`.
        demos: ``(n_trajectories, length, 2+)`` of ``(state, action, ...)``.
        gamma: discount (``"alger"`` needs ``gamma < 1``; ``"wulfmeier"`` allows 1).
        epochs: gradient steps.
        lr: step size (Adam for ``"wulfmeier"``, the sign step for ``"alger"``). On the quick
            profile's 1715-state MDP and expert demos (horizon 100, ``gamma = 0.9``), the demos'
            log-likelihood per step rises through 200 epochs at 0.003 and at 0.01 (-1.10 to -0.47 and
            -0.44); following the visitation gap instead it peaks (at epoch 123 and 59, at -0.63 and
            -0.62), then falls as the reward's scale runs away (its spread over states 27 and 71 at
            epoch 200, against 3.6 and 1.8; measured on the raw features, before issue 28).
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
        objective: ``"wulfmeier"`` only: ``"likelihood"`` (default) or ``"visitation"``; see :data:`OBJECTIVES`.
        standardise: ``"wulfmeier"`` only: the network sees the standardised features (default
            True; False feeds them as given, the study's fit before issue 28). ``"alger"`` feeds
            them as given, as the library does.
        activation: ``"wulfmeier"`` only: the hidden layers' nonlinearity, ``"elu"`` or ``"relu"``
            (:data:`shipstudy.irl.forms.ACTIVATIONS`).
        backward: ``"wulfmeier"`` only: ``"finite"`` (default) or ``"stationary"``; see :data:`BACKWARDS`.
        return_history: return an :class:`IRLResult` (reward, training curves) instead of the reward.
        progress: show a progress bar.

    Returns:
        The reward per state ``(n_states,)``, or an :class:`IRLResult` if ``return_history``.
    """
    _check_variant_options(variant, l1, form, objective, standardise, activation, backward)
    standardise = variant == "wulfmeier" if standardise is None else standardise
    problem = prepare(features, P, demos, horizon, standardise=standardise)
    hidden = tuple(int(h) for h in hidden)
    l2 = DEFAULT_L2[variant] if l2 is None else l2
    params = dict(method=f"deep_maxent/{variant}", gamma=gamma, epochs=epochs, lr=lr, hidden=list(hidden),
                  l2=l2, seed=seed, horizon=problem.horizon, form=form, standardise=standardise)
    if variant == "wulfmeier":
        params.update(objective="likelihood" if objective is None else objective, activation=activation,
                      backward=backward)
        model = _seeded(seed, lambda: forms.build(form, problem.phi.shape[1], hidden, activation))
        fit = _fit_maxent(model, problem, params, progress)
    else:
        params.update(l1=alger.L1 if l1 is None else l1, vi_threshold=vi_threshold)
        fit = alger.fit(problem, params, progress)
    return fit if return_history else fit.reward
