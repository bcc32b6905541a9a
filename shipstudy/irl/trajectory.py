"""Trajectory-level MaxEnt IRL over simulated manoeuvres: the demonstrated plan among its candidates.

Kuderer, Gulati & Burgard (2015) and Huang et al. (2021) learn a driver's reward from the choice of
the demonstrated trajectory among candidate trajectories sampled around the same situation, the
MaxEnt model of a choice: ``P(plan p | decision d) = exp(R_d,p) / sum_q exp(R_d,q)``, ``R`` the
discounted reward along the plan. Here the plans of each decision (plan 0 the demonstrated one)
were rolled out in the simulator (:mod:`shipstudy.manoeuvres`), so ``R`` carries the geometry the
aggregated ``P[s, a, s']`` of the tabular fits lost (the departure, README). This module sees
arrays only:

* :func:`fit_linear`: ``R = theta . Phi`` with ``Phi`` the plans' discounted basis sums
  (:func:`shipstudy.manoeuvres.basis.discounted_sums`); the conditional log-likelihood is concave
  in ``theta``, maximised by L-BFGS with a small L2 penalty (it has a unique maximum);
* :func:`fit_deep`: ``R = sum_s w_s r_psi(phi_s) + c * moves``, ``r_psi`` an MLP over the four
  features at the samples along the plan, mirror-symmetric by its inputs (as the basis is), ``c``
  the cost of a rudder move; Adam on the same likelihood (Wulfmeier et al.'s deep reward, trained
  on choices instead of visitation counts);
* :func:`log_likelihood`: per decision, the log-probability of the demonstrated plan under a
  reward's values ``R (D, P)``, the criterion that chooses between fits on held-out runs.

Candidates that are the demonstrated plan again are masked (``distinct`` of the manoeuvres stage).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch
from torch import nn

from shipstudy.sim.world import OBSERVATION_HIGH

FEATURE_SCALE = OBSERVATION_HIGH.astype(float)
"""Each feature's range, that the deep reward's inputs are divided by (rudder, destination
angle, D_CPA, max-D_CPA angle): the observation box's upper bounds."""
MIRROR = np.array([-1.0, -1.0, 1.0, -1.0])
"""The features of the mirrored situation: the three angles negated."""


def _masked(values: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    return torch.where(mask, values, torch.full_like(values, -torch.inf))


def choice_log_likelihood(values: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    """``(D,)`` log-probability of plan 0 among the masked plans of each decision, values ``(D, P)``."""
    return values[:, 0] - torch.logsumexp(_masked(values, mask), dim=1)


def log_likelihood(values: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """``(D,)`` log-probability of the demonstrated plan (plan 0) under plan values ``(D, P)``."""
    with torch.no_grad():
        return choice_log_likelihood(torch.as_tensor(values, dtype=torch.float64),
                                     torch.as_tensor(mask)).numpy()


def fit_linear(phi: np.ndarray, mask: np.ndarray, l2: float = 1e-4, max_iter: int = 500) -> np.ndarray:
    """The linear reward maximising the demonstrated plans' mean log-likelihood minus ``l2 |theta|^2``.

    Args:
        phi: ``(D, P, F)`` discounted basis sums of every plan; mask: ``(D, P)`` bool, the candidates.

    Returns:
        ``theta (F,)`` float64.
    """
    x = torch.as_tensor(np.asarray(phi, float))
    m = torch.as_tensor(np.asarray(mask, bool))
    theta = torch.zeros(x.shape[-1], dtype=torch.float64, requires_grad=True)
    opt = torch.optim.LBFGS([theta], max_iter=max_iter, tolerance_grad=1e-9, tolerance_change=1e-12,
                            line_search_fn="strong_wolfe")

    def closure():
        opt.zero_grad()
        loss = -choice_log_likelihood(x @ theta, m).mean() + l2 * (theta ** 2).sum()
        loss.backward()
        return loss

    opt.step(closure)
    return theta.detach().numpy().copy()


def mirror_invariants(phi: torch.Tensor) -> torch.Tensor:
    """The deep reward's inputs ``(..., 6)`` of features ``(..., 4)``: what mirroring leaves unchanged.

    ``|rudder|``, ``|destination angle|``, D_CPA, ``|max-D_CPA angle|``, each scaled by its range
    (:data:`FEATURE_SCALE`), and the two products ``rudder x destination angle`` and ``rudder x
    max-D_CPA angle`` (scaled): a function of these is mirror-symmetric (negating the three angles
    changes none of them), as the basis is, at half the cost of averaging a network with its mirror.
    """
    x = phi / torch.as_tensor(FEATURE_SCALE, dtype=phi.dtype)
    return torch.stack([x[..., 0].abs(), x[..., 1].abs(), x[..., 2], x[..., 3].abs(),
                        x[..., 0] * x[..., 1], x[..., 0] * x[..., 3]], dim=-1)


class DeepReward(nn.Module):
    """``r_psi(phi)``: an MLP over the mirror invariants of the features (:func:`mirror_invariants`), and
    the cost of a rudder move ``move`` (a scalar)."""

    def __init__(self, hidden=(32, 32)):
        super().__init__()
        layers, width = [], 6
        for h in hidden:
            layers += [nn.Linear(width, h), nn.ReLU()]
            width = h
        self.mlp = nn.Sequential(*layers, nn.Linear(width, 1))
        self.move = nn.Parameter(torch.zeros(()))
        self.hidden = tuple(hidden)

    def forward(self, phi: torch.Tensor) -> torch.Tensor:
        """The reward ``(...)`` of features ``(..., 4)``."""
        return self.mlp(mirror_invariants(phi)).squeeze(-1)

    @torch.no_grad()
    def reward(self, phi: np.ndarray) -> np.ndarray:
        """:meth:`forward` of a NumPy array ``(..., 4)``, as float64."""
        return self(torch.as_tensor(np.asarray(phi, np.float32))).double().numpy()


@dataclass
class DeepFit:
    """A fitted deep reward with its training curve."""

    network: DeepReward
    losses: np.ndarray
    """Mean negative log-likelihood (penalty excluded) every epoch."""


def plan_values(net: DeepReward, features: torch.Tensor, weight: torch.Tensor, moves: torch.Tensor) -> torch.Tensor:
    """``R (D, P)``: ``sum_s weight_s r_psi(features_s) + move * moves`` of features ``(D, P, S, 4)``."""
    return net(features) @ weight + net.move * moves


def fit_deep(features: np.ndarray, moves: np.ndarray, mask: np.ndarray, weight: np.ndarray,
             hidden=(32, 32), epochs: int = 30, lr: float = 0.003, l2: float = 1e-4, batch: int = 512,
             seed: int = 0) -> DeepFit:
    """The deep reward (:class:`DeepReward`) maximising the demonstrated plans' log-likelihood.

    Adam on minibatches of ``batch`` decisions (float32; a full profile's plans are millions of
    samples), ``epochs`` passes over the decisions in an order drawn from ``seed``.

    Args:
        features: ``(D, P, S, 4)`` along every plan; moves: ``(D, P)`` discounted move counts;
        mask: ``(D, P)`` the candidates; weight: ``(S,)`` each sample's weight (discount times
            the seconds it stands for).
        hidden, epochs, lr, l2, batch: the network, the passes, Adam's step, weight decay, batch size.
        seed: the initial weights' and the batches' order.
    """
    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    net = DeepReward(hidden)
    f = torch.as_tensor(np.asarray(features, np.float32))
    w, mv = torch.as_tensor(np.asarray(weight, np.float32)), torch.as_tensor(np.asarray(moves, np.float32))
    m = torch.as_tensor(np.asarray(mask, bool))
    opt = torch.optim.Adam(net.parameters(), lr=lr, weight_decay=l2)
    losses = np.zeros(epochs)
    for epoch in range(epochs):
        order, total = torch.as_tensor(rng.permutation(len(f))), 0.0
        for start in range(0, len(f), batch):
            i = order[start: start + batch]
            loss = -choice_log_likelihood(plan_values(net, f[i], w, mv[i]), m[i]).mean()
            opt.zero_grad()
            loss.backward()
            opt.step()
            total += float(loss.detach()) * len(i)
        losses[epoch] = total / len(f)
    return DeepFit(net, losses)


def network_arrays(net: DeepReward) -> dict[str, np.ndarray]:
    """A deep reward's weights as arrays ``deep/NAME`` (for an artifact)."""
    return {f"deep/{k}": v.detach().cpu().numpy() for k, v in net.state_dict().items()}


def network_from_arrays(arrays: dict[str, np.ndarray]) -> DeepReward:
    """The :class:`DeepReward` of :func:`network_arrays`."""
    state = {k[len("deep/"):]: torch.as_tensor(v) for k, v in arrays.items() if k.startswith("deep/")}
    n_linear = sum(1 for k in state if k.startswith("mlp.") and k.endswith(".weight"))
    hidden = tuple(int(state[f"mlp.{2 * i}.weight"].shape[0]) for i in range(n_linear - 1))
    net = DeepReward(hidden)
    net.load_state_dict(state)
    return net
