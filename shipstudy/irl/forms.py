"""The shape of the learned reward: what the network sees and what it returns.

Two forms, compared by the study's ablation (:mod:`shipstudy.irl.sweep`):

* ``state`` (the thesis's, §4.2.6): one network over the four normalised features of a state
  (rudder, destination angle, D_CPA, max-D_CPA angle) gives a reward per state, ``(n_states,)``.
  The rudder is one input among four, so the fit can spend its capacity on "rudder amidships is
  good": at 1 Hz 97 % of the experts' actions are "keep" and most of their states are on the
  centre rudder window.
* ``situation`` (the study's): a network over the three features of the *situation* (destination
  angle, D_CPA, max-D_CPA angle) plus a learned cost of the rudder and of moving it, a reward per
  state and action, ``(n_states, n_actions)``::

      r(s, a) = f_theta(situation(s)) + c_rudder[|rudder window(s)|] + c_move * [a != keep]

  ``c_rudder`` has one value per rudder magnitude (0, 6, 15, 27 deg: mirror-symmetric) and
  ``c_move`` one for a port or a starboard move. The situation network cannot explain the
  experts' "keep" by itself; only ``c_move`` can, once. What the situation network learns is
  where the experts steer *to* (Fu et al. 2018, AIRL, argue for rewards on the state that leave
  the control effort aside; here the effort is kept, but apart and small).

Both take the same inputs, :func:`shipstudy.states.state_features` (normalised), so that the fit
loop (:mod:`shipstudy.irl.maxent`) treats them alike: a module ``(n_states, 4) -> reward``.
:func:`state_part` is the reward of the states alone (the situation and the rudder), what is
compared with the school's intent, which has no cost of moving the rudder.
"""

from __future__ import annotations

import numpy as np
import torch
from torch import nn

from shipstudy import states

FORMS = ("state", "situation")
"""Names of the reward forms."""
ACTIVATIONS = {"elu": nn.ELU, "relu": nn.ReLU}
"""Hidden-layer nonlinearities of the reward network, by name (the study's is ``elu``)."""
SITUATION_COLUMNS = (1, 2, 3)
"""Columns of :func:`shipstudy.states.state_features` the situation network sees (all but the rudder)."""


def mlp(n_features: int, hidden: tuple[int, ...], activation: str = "elu") -> nn.Module:
    """Reward network: ``Linear -> activation`` per hidden layer (:data:`ACTIVATIONS`), then a linear
    output, ``(n, n_features) -> (n, 1)``."""
    if activation not in ACTIVATIONS:
        raise ValueError(f"activation must be one of {sorted(ACTIVATIONS)}, got {activation!r}")
    layers, width = [], n_features
    for h in hidden:
        layers += [nn.Linear(width, h), ACTIVATIONS[activation]()]
        width = h
    layers.append(nn.Linear(width, 1))
    return nn.Sequential(*layers)


class SituationReward(nn.Module):
    """``r(s, a) = f(situation(s)) + c_rudder[|rudder window|] + c_move [a != keep]``, ``(n_states, n_actions)``.

    Args:
        rudder_magnitude: ``(n_states,)`` int, 0..3: the rudder window's distance from amidships.
        hidden: hidden widths of the situation network.
        network: build the situation network (default :func:`mlp` over three inputs).
        activation: the situation network's nonlinearity (:data:`ACTIVATIONS`).
    """

    def __init__(self, rudder_magnitude: np.ndarray, hidden: tuple[int, ...], network=None, activation: str = "elu"):
        super().__init__()
        n_in = len(SITUATION_COLUMNS)
        self.situation = network(n_in) if network else mlp(n_in, hidden, activation)
        self.rudder_cost = nn.Parameter(torch.zeros(int(np.max(rudder_magnitude)) + 1))
        self.move_cost = nn.Parameter(torch.zeros(1))
        self.register_buffer("magnitude", torch.as_tensor(np.asarray(rudder_magnitude), dtype=torch.long))
        moves = torch.ones(states.N_ACTIONS)
        moves[states.KEEP] = 0.0
        self.register_buffer("moves", moves)

    def state_part(self, inputs: torch.Tensor) -> torch.Tensor:
        """The reward of the states, ``(n_states,)``: the situation's plus the rudder's."""
        dense = inputs.to_dense() if inputs.is_sparse else inputs
        return self.situation(dense[:, list(SITUATION_COLUMNS)]).squeeze(1) + self.rudder_cost[self.magnitude]

    def forward(self, inputs: torch.Tensor) -> torch.Tensor:
        return self.state_part(inputs)[:, None] + self.move_cost * self.moves[None, :]


class StateReward(nn.Module):
    """The thesis's form: one network over the four features, a reward per state ``(n_states,)``."""

    def __init__(self, n_features: int, hidden: tuple[int, ...], activation: str = "elu"):
        super().__init__()
        self.net = mlp(n_features, hidden, activation)

    def state_part(self, inputs: torch.Tensor) -> torch.Tensor:
        return self.net(inputs).squeeze(1)

    def forward(self, inputs: torch.Tensor) -> torch.Tensor:
        return self.state_part(inputs)


def rudder_magnitude() -> np.ndarray:
    """The rudder window's distance from amidships of every state, ``(n_states,)`` int in 0..3."""
    centre = len(states.RUDDER_VALUES) // 2
    return np.abs(states.window_indices(np.arange(states.N_STATES))[:, 0] - centre)


def build(form: str, n_features: int, hidden: tuple[int, ...], activation: str = "elu") -> nn.Module:
    """The reward module of a form (its weights drawn from torch's current generator)."""
    if form == "state":
        return StateReward(n_features, hidden, activation)
    if form == "situation":
        if n_features != len(states.FEATURE_NAMES):
            raise ValueError(f"the situation form needs the {len(states.FEATURE_NAMES)} state features, "
                             f"got {n_features} columns")
        return SituationReward(rudder_magnitude(), hidden, activation=activation)
    raise ValueError(f"unknown reward form {form!r}: choose one of {FORMS}")


def state_part(reward: np.ndarray) -> np.ndarray:
    """The per-state reward of a learned reward: itself if ``(n_states,)``; for ``(n_states, n_actions)``
    its "keep" column, which is the situation and rudder part without the cost of moving."""
    reward = np.asarray(reward, float)
    return reward if reward.ndim == 1 else reward[:, states.KEEP]


def action_part(reward: np.ndarray) -> np.ndarray:
    """The cost of each action beside the state's reward, ``(n_actions,)`` (zeros for a per-state reward).

    Raises:
        ValueError: when the difference between actions depends on the state (not this module's form).
    """
    reward = np.asarray(reward, float)
    if reward.ndim == 1:
        return np.zeros(states.N_ACTIONS)
    diff = reward - reward[:, [states.KEEP]]
    if np.ptp(diff, axis=0).max() > 1e-6 * max(1.0, np.abs(reward).max()):
        raise ValueError("the reward's action cost depends on the state; it is not a situation-form reward")
    return diff[0]
