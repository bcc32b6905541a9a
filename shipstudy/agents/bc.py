"""Behavioural cloning: a classifier from the experts' features to their actions (thesis §2.4.1).

The simplest way to imitate the experts, without any reward: a network (the DQN's MLP, its
outputs read as logits) trained by cross-entropy on the expert seconds of the training split
(:func:`shipstudy.demos.demonstrations.expert_samples`), scored by its accuracy on the held-out
split. :class:`shipstudy.agents.policies.BCAgent` sails with it.

It learns and acts at the ship DQNs' decision interval Δ (:attr:`BCConfig.decision_interval`, 5 s,
:class:`shipstudy.agents.task.ShipTask`), as behavioural cloning on real AIS tracks does at its
10 s step: every expert second's features paired with the rudder-window change over the next Δ
seconds (one window at most, ``expert_samples(delta=Δ)``), and the agent decides every Δ seconds,
holding the window in between. At Δ = 1 s some 96-97 % of the experts' actions are "keep" and the
clone, drawing every second, reached the destination in 0 and 14 % of the 50 open-water episodes
(two trainings, full profile); at Δ = 5 s "keep" falls to some 85-88 % and the clone reaches it in
96-100 % (five trainings; :class:`shipstudy.agents.policies.BCAgent` gives the numbers).
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass

import numpy as np
import torch
from torch import nn

from shipstudy import config, states
from shipstudy.agents import dqn
from shipstudy.agents.task import ShipTask
from shipstudy.errors import whole_seconds
from shipstudy.threads import torch_threads


@dataclass(frozen=True)
class BCConfig:
    """Hyper-parameters of behavioural cloning."""

    hidden: tuple[int, ...] = (64, 64)
    """Hidden layers of the classifier (the Q-network's MLP, its outputs read as logits)."""
    epochs: int = 20
    """Passes over the expert samples."""
    batch_size: int = 1024
    """Samples per gradient step."""
    learning_rate: float = 1e-3
    """Adam step size."""
    mirror: bool = True
    """Add the mirrored samples (port and starboard swapped), as the demonstrations do."""
    decision_interval: int = ShipTask.decision_interval
    """Seconds per decision Δ [s], the ship DQNs' (5 s): the classifier learns the rudder-window change
    over the next Δ seconds (``expert_samples(delta=Δ)``) and the agent decides every Δ seconds."""

    def __post_init__(self):
        object.__setattr__(self, "decision_interval", whole_seconds(self.decision_interval, "bc.decision_interval"))

    def to_dict(self) -> dict:
        return asdict(self)


def train_bc(phi: np.ndarray, actions: np.ndarray, cfg: BCConfig, seed: int,
             progress: bool = False) -> tuple[dqn.QNetwork, np.ndarray]:
    """A classifier from expert features ``(N, 4)`` to their actions ``(N,)`` by cross-entropy.

    The actions are whatever the pairs hold (at ``cfg.decision_interval`` when they come from
    :func:`build`); ``cfg.decision_interval`` itself is not read here. The network scales each
    feature by its range over ``phi`` (the experts' box, not the observation space's): what it
    is asked outside that box it never saw, and :func:`in_support` clips it in (see there).

    Returns:
        ``(classifier, losses)``: the network (``greedy`` gives the most likely action) and the
        mean training loss of every epoch ``(epochs,)``.
    """
    if len(phi) == 0 or len(phi) != len(actions):
        raise ValueError(f"bc needs as many actions as feature rows, at least one: got {len(phi)} and {len(actions)}")
    with torch_threads(1):  # small networks: one thread is fastest, and it leaves the other core free
        return _train_bc(phi, actions, cfg, seed, progress)


def _train_bc(phi: np.ndarray, actions: np.ndarray, cfg: BCConfig, seed: int,
              progress: bool) -> tuple[dqn.QNetwork, np.ndarray]:
    from shipstudy.progress import progress_bar

    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    phi = np.asarray(phi, np.float32)
    net = dqn.QNetwork(4, states.N_ACTIONS, cfg.hidden, phi.min(axis=0), phi.max(axis=0))
    opt = torch.optim.Adam(net.parameters(), lr=cfg.learning_rate)
    x = torch.as_tensor(phi)
    y = torch.as_tensor(np.asarray(actions, np.int64))
    losses = []
    for _ in progress_bar(range(cfg.epochs), desc="bc", progress=progress):
        order = torch.from_numpy(rng.permutation(len(y)))
        total = 0.0
        for start in range(0, len(y), cfg.batch_size):
            i = order[start:start + cfg.batch_size]
            loss = nn.functional.cross_entropy(net(x[i]), y[i])
            opt.zero_grad()
            loss.backward()
            opt.step()
            total += float(loss.detach()) * len(i)
        losses.append(total / len(y))
    return net.eval(), np.array(losses)


def in_support(net: dqn.QNetwork, phi: np.ndarray) -> np.ndarray:
    """Features ``(..., 4)`` clipped, one by one, into the box the classifier was trained on.

    The box is the network's scaling range, ``centre ± half_range``: the experts' smallest and
    largest value of each feature (:func:`train_bc`). The experts sail towards their destination,
    never more than some 51 deg off it, while an open-water evaluation starts up to 120 deg off.
    What a classifier answers out there is an extrapolation its seed decides: scaled to the
    observation space (±180 deg, the experts' angles then fill the middle 28 % of its input), one
    training kept the rudder amidships at 120-150 deg off with probability 0.94-0.99 per decision,
    another turned to port at -150 deg with 0.996 but to starboard at +150 deg with only 0.25,
    mirrored data notwithstanding. Scaled to the experts' box and clipped into it, a situation
    outside the box is met as at its edge. In open water (Δ = 5 s, drawn, 50 episodes each of the
    profile's variants, five trainings, and of ``task.VALIDATION_SEED``'s, three) the observation-space
    scaling reached the destination in 92-100 % (mean 97.5 %), the experts' box in 96-100 % (99.5 %).

    Returns:
        float32 features of the same shape, inside the box.
    """
    low = (net.centre - net.half_range).numpy()
    high = (net.centre + net.half_range).numpy()
    return np.clip(np.asarray(phi, np.float32), low, high)


def build(params: dict, prof: config.Profile, progress: bool) -> tuple[dict, dict]:
    """Train the bc agent's classifier on the demonstrations of ``prof``, at ``decision_interval``.

    Args:
        params: the artifact's parameters (``bc``: a :class:`BCConfig` as a dict, ``seed``).
        prof: the profile whose demonstrations it learns from.
        progress: a tqdm bar over the epochs.

    Returns:
        ``(arrays, meta)``: weights ``q/...`` and ``loss/epoch_loss`` ``(epochs,)``; timing,
        sample count, held-out accuracy and the held-out share of "keep" actions.
    """
    from shipstudy.demos import demonstrations

    cfg = BCConfig(**{**params["bc"], "hidden": tuple(params["bc"]["hidden"])})
    delta = cfg.decision_interval
    phi, actions, _ = demonstrations.expert_samples(prof, split="train", mirror=cfg.mirror, delta=delta)
    start = time.perf_counter()
    net, losses = train_bc(phi, actions, cfg, params["seed"], progress)
    held_phi, held_actions, _ = demonstrations.expert_samples(prof, split="held_out", delta=delta)
    accuracy = (float((net.greedy(in_support(net, held_phi)) == held_actions).mean()) if len(held_actions)
                else float("nan"))
    arrays = {**dqn.network_arrays(net), "loss/epoch_loss": losses}
    keep_share = float((held_actions == states.KEEP).mean()) if len(held_actions) else float("nan")
    return arrays, {"seconds": time.perf_counter() - start, "samples": int(len(actions)),
                    "held_out_accuracy": accuracy, "held_out_keep_share": keep_share}
