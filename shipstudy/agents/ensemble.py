"""Several DQN trainings run as one batched computation: an ensemble of learners (thesis §4.1.2, §4.2.3).

A ship DQN's training is bound by its learner, not by the simulator (one gradient step of batch
256 on two layers of 128 per two decisions). The replicates of an agent, and agents that share a
task, differ only in their seed and their reward: :func:`train` runs ``M`` such trainings side by
side, each with its own environment, replay buffer, exploration stream, target network, Adam state
and validation, and does the matrix products of their ``M`` networks as one batched product
(``torch.baddbmm`` / ``torch.bmm`` over weights stacked member by member, :class:`Ensemble`), so
that one product serves ``M`` learners and the per-operation overhead of a small network is paid
once; the TD target's two networks (target and online) run as one pass of ``2M``.

**The same numbers as one learner, bit for bit.** Member ``m`` is :func:`shipstudy.agents.dqn.train`
with ``configs[m]`` on ``envs[m]``: its network is made after ``torch.manual_seed(seed)`` as there,
its generator draws the exploration and the minibatches in the same order, and every operation
gives the single learner's bits: a batched product's slices are the per-member products, and the
gradients are written out as autograd computes them (:func:`huber_gradients`: the weight gradient
``grad^T x`` as for ``nn.Linear``, ReLU's ``threshold_backward``, the Huber loss's own backward, one
call per member); the clipping (each member's norm of its gradients' norms) and Adam
(:class:`StackedAdam`, torch's operations elementwise on whole rows) are the same operations on the
same values. ``tests/test_dqn.py`` checks every member's weights, curves and losses against the
single learner, and Adam and the clipping against torch's. Which way the product is batched was
measured on the study's machine (``benchmarks/dqn.py``): ``torch.func.vmap`` of
``functional_call`` over ``stack_module_state`` costs more per step than these explicit batched
products.

The members must share everything but the seed (the configurations equal but for it; the
environments of one batch size, observation and action count): they then take their gradient
steps together. A member whose replay buffer is not yet full enough when the others' are waits
(it takes no step, and its parameters and Adam moments stay as they are), as it would alone.
"""

from __future__ import annotations

import copy
import math
import time
from dataclasses import asdict

import numpy as np
import torch
from torch.nn import functional as F

from shipstudy.agents import dqn
from shipstudy.agents.replay import NStepCollector, ReplayBuffer
from shipstudy.progress import progress_bar
from shipstudy.threads import torch_threads

# ---------------------------------------------------------------------------------------------
# Stacked networks
# ---------------------------------------------------------------------------------------------


def _mlp(h: torch.Tensor, weights: list[torch.Tensor]) -> torch.Tensor:
    """The stacked networks' layers on scaled inputs ``h`` ``(k, n, in)``: ``y[m] = x[m] W[m]^T + b[m]``
    for every member ``m`` in one batched product (``torch.baddbmm``), ReLU between the layers."""
    last = len(weights) // 2 - 1
    for j in range(last + 1):
        h = torch.baddbmm(weights[2 * j + 1].unsqueeze(1), h, weights[2 * j].transpose(1, 2))
        if j < last:
            h = h.relu_()
    return h


class Ensemble:
    """``M`` :class:`~shipstudy.agents.dqn.QNetwork` s of one shape as one network on stacked parameters.

    Every member's parameters lie in one row of :attr:`flat` ``(M, P)``; :meth:`weights` gives the
    layers' weights and biases as views of it, in the order of ``QNetwork.parameters()``, each
    ``(M, ...)``, and :attr:`grad` ``(M, P)`` holds their gradients, so that clipping and Adam are a few
    operations on whole rows. :meth:`network` gives member ``m`` back as a plain ``QNetwork`` (a copy).

    Args:
        nets: the members' networks (their weights are copied in).
    """

    def __init__(self, nets: list[dqn.QNetwork]):
        shapes = {(n.observation_size, n.n_actions, n.hidden) for n in nets}
        if len(shapes) != 1:
            raise ValueError(f"the members' networks differ in shape: {sorted(shapes)}")
        self.template = copy.deepcopy(nets[0])
        self.shapes = [tuple(p.shape) for p in self.template.parameters()]
        self.sizes = [int(np.prod(shape)) for shape in self.shapes]
        self.size = len(nets)
        self.flat = torch.stack([torch.cat([p.detach().reshape(-1) for p in n.parameters()]) for n in nets])
        self.grad = torch.zeros_like(self.flat)
        """Every member's gradients, in the layout of :attr:`flat` (written by :func:`td_update`)."""
        self.centre = torch.stack([n.centre for n in nets]).unsqueeze(1)
        self.half_range = torch.stack([n.half_range for n in nets]).unsqueeze(1)
        self.pair = torch.cat([self.flat, self.flat])
        """The target networks' parameters (rows ``0 .. M-1``, :meth:`update_target`) above a copy of
        :attr:`flat` (rows ``M .. 2M-1``): the two networks a TD target needs, evaluated as one."""
        self.pair_centre = torch.cat([self.centre, self.centre])
        self.pair_half_range = torch.cat([self.half_range, self.half_range])
        # the views of the kept tensors, made once (the tensors change in place, their views with them)
        self.flat_views, self.grad_views = self.views(self.flat), self.views(self.grad)
        self.pair_views, self.target_views = self.views(self.pair), self.views(self.pair[:self.size])

    def update_target(self) -> None:
        """Copy every member's network into its target network."""
        self.pair[:self.size].copy_(self.flat)

    def target_weights(self, members=None) -> list[torch.Tensor]:
        """The target networks' stacked parameters of ``members`` (None: all)."""
        ps = self.target_views
        return ps if members is None or len(members) == self.size else [p[list(members)] for p in ps]

    def views(self, flat: torch.Tensor) -> list[torch.Tensor]:
        """The parameters' views ``(M, ...)`` of a flat ``(M, P)`` tensor (:attr:`flat`, a copy, :attr:`grad`)."""
        out, start = [], 0
        for shape, n in zip(self.shapes, self.sizes):
            out.append(flat[:, start:start + n].view((len(flat),) + shape))
            start += n
        return out

    def weights(self, members=None) -> list[torch.Tensor]:
        """The stacked parameters ``(k, ...)`` of ``members`` (None: all), in the order of ``QNetwork.parameters()``."""
        ps = self.flat_views
        return ps if members is None or len(members) == self.size else [p[list(members)] for p in ps]

    def forward(self, obs: torch.Tensor, weights: list[torch.Tensor], members=None) -> torch.Tensor:
        """Q-values ``(k, n, n_actions)`` of observations ``(k, n, observation_size)`` of the ``k``
        ``members`` (None: all), under ``weights`` (:meth:`weights`, or a target's)."""
        index = slice(None) if members is None or len(members) == self.size else list(members)
        return _mlp((obs - self.centre[index]) / self.half_range[index], weights)

    @torch.no_grad()
    def target_and_online(self, obs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Q-values ``(M, n, n_actions)`` of every member's target network and of the member itself, of
        observations ``(M, n, observation_size)``: one forward pass over :attr:`pair`."""
        self.pair[self.size:].copy_(self.flat)
        both = torch.cat([obs, obs])
        out = _mlp((both - self.pair_centre) / self.pair_half_range, self.pair_views)
        return out[:self.size], out[self.size:]

    @torch.no_grad()
    def q_values(self, obs: np.ndarray) -> np.ndarray:
        """Q-values ``(M, n, n_actions)`` of a NumPy batch ``(M, n, observation_size)``, every member."""
        return self.forward(torch.as_tensor(np.asarray(obs, np.float32)), self.weights()).numpy()

    def network(self, m: int) -> dqn.QNetwork:
        """Member ``m`` as a :class:`~shipstudy.agents.dqn.QNetwork` of its own (copied weights)."""
        net = copy.deepcopy(self.template)
        with torch.no_grad():
            for p, stacked in zip(net.parameters(), self.views(self.flat)):
                p.copy_(stacked[m])
            net.centre.copy_(self.centre[m, 0])
            net.half_range.copy_(self.half_range[m, 0])
        return net


class StackedAdam:
    """Adam on the rows of a flat ``(M, P)`` parameter tensor, member by member:
    ``torch.optim.Adam(foreach=True)``'s operations (torch 2.13, default settings), elementwise, each
    member with its own step count.

    A member that takes no step (not in ``members``) keeps its parameters and its moments as they
    are, as Adam leaves a parameter without a gradient. Tested bit for bit against
    ``torch.optim.Adam`` on each member's own parameters (``tests/test_dqn.py``).
    """

    def __init__(self, flat: torch.Tensor, lr: float, betas=(0.9, 0.999), eps: float = 1e-8):
        self.flat, self.lr, self.betas, self.eps = flat, float(lr), betas, float(eps)
        self.exp_avg = torch.zeros_like(flat)
        self.exp_avg_sq = torch.zeros_like(flat)
        self.steps = np.zeros(len(flat), np.int64)

    @torch.no_grad()
    def step(self, grad: torch.Tensor, members: list[int]) -> None:
        """One Adam step of ``members`` from the gradients ``grad`` ``(M, P)``."""
        beta1, beta2 = self.betas
        self.steps[members] += 1
        for count in sorted(set(self.steps[members].tolist())):
            group = [m for m in members if self.steps[m] == count]
            pick = (lambda t: [t]) if len(group) == len(self.steps) else (lambda t: [t[m] for m in group])  # noqa: E731
            params, grads, exp_avg, exp_avg_sq = pick(self.flat), pick(grad), pick(self.exp_avg), pick(self.exp_avg_sq)
            torch._foreach_lerp_(exp_avg, grads, 1 - beta1)
            torch._foreach_mul_(exp_avg_sq, beta2)
            torch._foreach_addcmul_(exp_avg_sq, grads, grads, 1 - beta2)
            step_size = (self.lr / (1 - beta1 ** float(count))) * -1
            denom = torch._foreach_sqrt(exp_avg_sq)
            torch._foreach_div_(denom, (1 - beta2 ** float(count)) ** 0.5)
            torch._foreach_add_(denom, self.eps)
            torch._foreach_addcdiv_(params, exp_avg, denom, step_size)


def clip_grad_norms(grads: list[torch.Tensor], flat_grad: torch.Tensor, members: list[int], max_norm: float) -> None:
    """``torch.nn.utils.clip_grad_norm_`` of each member's gradients on its own: the norm of the
    norms of its gradients ``grads`` (views ``(M, ...)`` of ``flat_grad`` ``(M, P)``), the same operations,
    and its row of ``flat_grad`` scaled by ``max_norm / (norm + 1e-6)`` where that is below 1."""
    norms = torch.stack([torch.linalg.vector_norm(g, 2.0, dim=tuple(range(1, g.dim()))) for g in grads], dim=1)
    coef = torch.clamp(max_norm / (torch.linalg.vector_norm(norms, 2.0, dim=1) + 1e-6), max=1.0)
    if len(members) == len(flat_grad):
        flat_grad.mul_(coef.unsqueeze(1))
    else:
        for m in members:
            flat_grad[m].mul_(coef[m])


def td_update(q: Ensemble, optimizer: StackedAdam, batch: tuple, members: list[int],
              config: dqn.DQNConfig) -> tuple[torch.Tensor, torch.Tensor]:
    """One gradient step of ``members``, each as :func:`shipstudy.agents.dqn.td_update` does for one.

    Args:
        q: the ensemble (its target networks included).
        batch: ``(obs, actions, rewards, next_obs, terminal, discount)``, each stacked ``(k, batch, ...)``
            over the ``k`` members.

    Returns:
        ``(loss (k,), Q(s, a) (k, batch))``.
    """
    obs, actions, rewards, next_obs, terminal, discount = batch
    with torch.no_grad():
        if len(members) == q.size:
            next_q, online = q.target_and_online(next_obs)
        else:
            next_q = q.forward(next_obs, q.target_weights(members), members)
            online = q.forward(next_obs, q.weights(members), members)
        if config.double_q:
            best = online.argmax(dim=2, keepdim=True)
            next_value = next_q.gather(2, best).squeeze(2)
        else:
            next_value = next_q.max(dim=2).values
        next_value = torch.where(terminal > 0, torch.full_like(next_value, config.terminal_value), next_value)
        td_target = rewards + discount * next_value
        losses, values, grads = huber_gradients(q, obs, actions, td_target, members)
        grad = q.grad
        if len(members) == q.size:
            torch.cat([g.reshape(len(members), -1) for g in grads], dim=1, out=grad)
        else:
            grad.zero_()
            grad[members] = torch.cat([g.reshape(len(members), -1) for g in grads], dim=1)
    clip_grad_norms(q.grad_views, grad, members, config.max_grad_norm)
    optimizer.step(grad, members)
    return losses, values


@torch.no_grad()
def huber_gradients(q: Ensemble, obs: torch.Tensor, actions: torch.Tensor, td_target: torch.Tensor,
                    members: list[int]) -> tuple[torch.Tensor, torch.Tensor, list[torch.Tensor]]:
    """Each member's Huber loss of ``Q(s, a)`` against its TD target and its gradients, written out as
    autograd computes them for ``nn.Linear``, ``ReLU``, ``gather`` and ``smooth_l1_loss`` (the same
    operations, so the same bits: ``dW = grad^T x``, ``dx = grad W``, ``db = sum grad``, the ReLU's
    ``threshold_backward`` on its output, the gather's ``scatter_add`` into zeros).

    Args:
        obs, actions, td_target: ``(k, batch, observation_size)``, ``(k, batch)``, ``(k, batch)`` of the ``k``
            ``members``.

    Returns:
        ``(loss (k,), Q(s, a) (k, batch), gradients)``, the gradients ``(k, ...)`` in the order of
        :attr:`Ensemble.shapes`.
    """
    weights = q.weights(members)
    index = slice(None) if len(members) == q.size else list(members)
    h = (obs - q.centre[index]) / q.half_range[index]
    inputs, n_layers = [h], len(weights) // 2
    for j in range(n_layers):
        h = torch.baddbmm(weights[2 * j + 1].unsqueeze(1), h, weights[2 * j].transpose(1, 2))
        if j < n_layers - 1:
            h = torch.relu(h)
            inputs.append(h)
    chosen = actions.unsqueeze(2)
    values = h.gather(2, chosen).squeeze(2)
    losses = torch.stack([F.smooth_l1_loss(values[i], td_target[i]) for i in range(len(members))])
    one = torch.ones(())  # d(sum of the members' losses) / d(loss of each)
    d_values = torch.stack([torch.ops.aten.smooth_l1_loss_backward(one, values[i], td_target[i], 1, 1.0)
                            for i in range(len(members))])  # reduction 1: the mean
    g = torch.zeros_like(h).scatter_add_(2, chosen, d_values.unsqueeze(2))
    grads: list[torch.Tensor] = [None] * len(weights)  # type: ignore[list-item]
    for j in reversed(range(n_layers)):
        grads[2 * j], grads[2 * j + 1] = torch.bmm(g.transpose(1, 2), inputs[j]), g.sum(1)
        if j > 0:
            g = torch.ops.aten.threshold_backward(torch.bmm(g, weights[2 * j]), inputs[j], 0)
    return losses, values, grads


# ---------------------------------------------------------------------------------------------
# Training
# ---------------------------------------------------------------------------------------------


class _Member:
    """One learner of the ensemble: its environment, generator, buffer, curves and best network."""

    def __init__(self, env, config: dqn.DQNConfig, validate):
        torch.manual_seed(config.seed)  # the network's initial weights, as dqn.train makes them
        self.env, self.config, self.validate = env, config, validate
        self.rng = np.random.default_rng(config.seed)
        self.obs = env.reset(seed=config.seed)
        self.initial = dqn.QNetwork(env.observation_size, env.n_actions, config.hidden, env.obs_low, env.obs_high)
        self.buffer = ReplayBuffer(config.buffer_size, env.observation_size)
        self.collector = NStepCollector(config.n_step, config.gamma, env.n_envs, env.observation_size)
        self.log, self.best = dqn.TrainingLog(), dqn.BestNetwork()
        self.updates_due, self.n_updates = 0.0, 0

    def act_and_store(self, q_values: np.ndarray, value: float, step: int, k: int) -> None:
        """One step of the member's environments (as an iteration of :func:`shipstudy.agents.dqn.train`)."""
        B = self.env.n_envs
        actions = dqn.explore(q_values, value, self.config.exploration, self.rng)
        next_obs, rewards, terminated, truncated, info = self.env.step(actions)
        ended = (terminated | truncated)[:, None]
        real_next = np.where(ended, info["final_observation"], next_obs)
        learn = info.get("learn", np.ones(B, bool))
        self.buffer.add(*self.collector.push(self.obs, actions, rewards, real_next, ended[:, 0], info["terminal"],
                                             learn, info.get("discount")))
        self.log.episodes((step + B) * k, info["episodes"])
        self.obs = next_obs

    def updates_now(self, step: int) -> int:
        """Gradient steps the member takes after this iteration's transitions (0 before learning starts)."""
        cfg, n = self.config, 0
        if step + self.env.n_envs > cfg.learning_starts and self.buffer.size >= cfg.batch_size:
            self.updates_due += self.env.n_envs / cfg.train_frequency
            while self.updates_due >= 1.0:
                self.updates_due -= 1.0
                n += 1
        return n

    def result(self, net: dqn.QNetwork, seconds: float) -> dqn.TrainResult:
        last = None
        if self.validate is not None and not self.best.last_won:
            last = copy.deepcopy(net)
            net.load_state_dict(self.best.state)
        return dqn.TrainResult(net, self.log.episode_arrays(), self.log.loss_arrays(), self.best.arrays(),
                               last, seconds, self.config.to_dict())


def check_members(envs, configs: list[dqn.DQNConfig]) -> None:
    """Raise ``ValueError`` unless the trainings can run as one ensemble (the same configuration
    but for the seed; environments of one batch size, observation size, action count and clock)."""
    if len(envs) != len(configs) or not configs:
        raise ValueError(f"an ensemble needs one environment per configuration, got {len(envs)} and {len(configs)}")
    rest = {repr({**asdict(c), "seed": None}) for c in configs}
    if len(rest) != 1:
        raise ValueError("the members' DQN configurations differ in more than the seed")
    shapes = {(e.n_envs, e.observation_size, e.n_actions, getattr(e, "steps_per_action", 1)) for e in envs}
    if len(shapes) != 1 or envs[0].n_envs != configs[0].n_envs:
        raise ValueError(f"the members' environments differ (n_envs, observation size, actions, clock): {shapes}")


def train(envs, configs: list[dqn.DQNConfig], progress: bool = True, description: str = "DQN ensemble",
          validates=None) -> list[dqn.TrainResult]:
    """Train ``M`` Q-networks side by side, each as :func:`shipstudy.agents.dqn.train` would alone.

    Args:
        envs: ``M`` batched environments (one per member, each with ``config.n_envs`` environments).
        configs: ``M`` configurations equal but for their seeds (:func:`check_members`).
        progress: one tqdm bar over all members' simulator steps.
        validates: ``M`` functions ``validate(q_network) -> score`` (or None), as :func:`shipstudy.agents.dqn.train`'s.

    Returns:
        One :class:`~shipstudy.agents.dqn.TrainResult` per member, in order; ``seconds`` is the
        ensemble's wall-clock time.
    """
    check_members(envs, configs)
    validates = list(validates) if validates is not None else [None] * len(envs)
    with torch_threads(configs[0].torch_threads):  # the caller's count given back after the training
        return _train(envs, configs, progress, description, validates)


def _train(envs, configs: list[dqn.DQNConfig], progress: bool, description: str,
           validates: list) -> list[dqn.TrainResult]:
    cfg = configs[0]
    members = [_Member(env, c, v) for env, c, v in zip(envs, configs, validates)]
    q = Ensemble([m.initial for m in members])
    optimizer = StackedAdam(q.flat, cfg.learning_rate)
    B, k = cfg.n_envs, getattr(envs[0], "steps_per_action", 1)
    n_iterations = math.ceil(cfg.total_steps / B)
    batch = _BatchBuffers(len(members), cfg.batch_size, envs[0].observation_size)
    start = time.perf_counter()
    bar = progress_bar(total=n_iterations * B * k * len(members), desc=description, progress=progress,
                       unit="step", mininterval=0.5, smoothing=0.1)
    for it in range(n_iterations):
        step = it * B
        value = dqn.exploration_value(cfg, step)
        for m, qv in zip(members, q.q_values(np.stack([m.obs for m in members]))):
            m.act_and_store(qv, value, step, k)
        _learn(members, q, optimizer, batch, cfg, [m.updates_now(step) for m in members], value, (step + B) * k)
        if (step + B) // cfg.target_update_interval > step // cfg.target_update_interval:
            q.update_target()
        if dqn.crossed(step, B, cfg.validation_interval) or it == n_iterations - 1:
            for i, m in enumerate(members):
                if m.validate is not None:
                    net = q.network(i)
                    m.best.offer(net, m.validate(net), (step + B) * k)
        bar.update(B * k * len(members))
        if progress and it % 50 == 0:
            bar.set_postfix(members[0].log.postfix(), refresh=False)
    bar.close()
    seconds = time.perf_counter() - start
    return [m.result(q.network(i), seconds) for i, m in enumerate(members)]


class _BatchBuffers:
    """The minibatches of every member, stacked ``(M, batch, ...)``, filled in place from each replay buffer."""

    def __init__(self, n_members: int, batch_size: int, observation_size: int):
        shapes = ((observation_size,), (), (), (observation_size,), (), ())
        kinds = (np.float32, np.int64, np.float32, np.float32, np.float32, np.float32)
        self.arrays = [np.zeros((n_members, batch_size) + s, t) for s, t in zip(shapes, kinds)]
        self.tensors = [torch.from_numpy(a) for a in self.arrays]

    def fill(self, members: list, active: list[int], batch_size: int) -> tuple[torch.Tensor, ...]:
        """Draw a minibatch of every ``active`` member from its buffer (its generator, as ``ReplayBuffer.sample``)."""
        for row, i in enumerate(active):
            m = members[i]
            rows = m.buffer.sample_indices(batch_size, m.rng)
            for column, out in zip(m.buffer.columns, self.arrays):
                np.take(column, rows, axis=0, out=out[row])
        n = len(active)
        return tuple(t if n == len(t) else t[:n] for t in self.tensors)


def _learn(members: list[_Member], q: Ensemble, optimizer: StackedAdam, batch: _BatchBuffers,
           cfg: dqn.DQNConfig, counts: list[int], value: float, step: int) -> None:
    """The gradient steps of one iteration: ``counts[m]`` for member ``m``, taken together while several are due."""
    for u in range(max(counts)):
        active = [i for i, c in enumerate(counts) if c > u]
        losses, values = td_update(q, optimizer, batch.fill(members, active, cfg.batch_size), active, cfg)
        for row, i in enumerate(active):
            m = members[i]
            if m.n_updates % 50 == 0:
                m.log.loss(step, float(losses[row]), float(values[row].mean()), value)
            m.n_updates += 1
