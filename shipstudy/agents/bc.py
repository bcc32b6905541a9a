"""Behavioural cloning: a classifier from the experts' features to their actions (thesis §2.4.1).

The simplest way to imitate the experts, without any reward: a network (the DQN's MLP, its
outputs read as logits) trained by cross-entropy on the expert seconds of the training split
(:func:`shipstudy.demos.demonstrations.expert_samples`), scored by its accuracy on the held-out
split. :class:`shipstudy.agents.policies.BCAgent` sails with it.
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass

import numpy as np
import torch
from torch import nn

from shipstudy import config, states
from shipstudy.agents import dqn, vecenv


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

    def to_dict(self) -> dict:
        return asdict(self)


def train_bc(phi: np.ndarray, actions: np.ndarray, cfg: BCConfig, seed: int,
             progress: bool = False) -> tuple[dqn.QNetwork, np.ndarray]:
    """A classifier from expert features ``(N, 4)`` to their actions ``(N,)`` by cross-entropy.

    Returns:
        ``(classifier, losses)``: the network (``greedy`` gives the most likely action) and the
        mean training loss of every epoch ``(epochs,)``.
    """
    from tqdm.auto import tqdm

    torch.set_num_threads(1)  # small networks: one thread is fastest, and it leaves the other core free
    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    net = dqn.QNetwork(4, states.N_ACTIONS, cfg.hidden, vecenv.OBS_LOW, vecenv.OBS_HIGH)
    opt = torch.optim.Adam(net.parameters(), lr=cfg.learning_rate)
    x = torch.as_tensor(np.asarray(phi, np.float32))
    y = torch.as_tensor(np.asarray(actions, np.int64))
    losses = []
    for _ in tqdm(range(cfg.epochs), desc="bc", disable=not progress):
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


def build(params: dict, prof: config.Profile, progress: bool) -> tuple[dict, dict]:
    """Train the bc agent's classifier on the demonstrations of ``prof``.

    Args:
        params: the artifact's parameters (``bc``: a :class:`BCConfig` as a dict, ``seed``).

    Returns:
        ``(arrays, meta)``: weights ``q/...`` and ``loss/epoch_loss`` ``(epochs,)``; timing,
        sample count, held-out accuracy and the held-out share of "keep" actions.
    """
    from shipstudy.demos import demonstrations

    cfg = BCConfig(**{**params["bc"], "hidden": tuple(params["bc"]["hidden"])})
    phi, actions, _ = demonstrations.expert_samples(prof, split="train", mirror=cfg.mirror)
    start = time.perf_counter()
    net, losses = train_bc(phi, actions, cfg, params["seed"], progress)
    held_phi, held_actions, _ = demonstrations.expert_samples(prof, split="held_out")
    accuracy = float((net.greedy(held_phi) == held_actions).mean()) if len(held_actions) else float("nan")
    arrays = {**dqn.network_arrays(net), "loss/epoch_loss": losses}
    keep_share = float((held_actions == states.KEEP).mean()) if len(held_actions) else float("nan")
    return arrays, {"seconds": time.perf_counter() - start, "samples": int(len(actions)),
                    "held_out_accuracy": accuracy, "held_out_keep_share": keep_share}
