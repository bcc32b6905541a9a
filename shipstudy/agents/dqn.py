"""Deep Q-learning (DQN) over batched environments, readable top to bottom (thesis §2.5, §4.1.2, §4.2.3).

The thesis steers the ship with a DQN (keras-rl's, §4.1.2) trained on the reward learned by Deep
MaxEnt IRL, over the four continuous features (§3.3.4), exploring by Boltzmann (softmax) action
choice (§2.5.1, §2.5.3). It gives nothing more of it: the Q-network's size, the replay buffer,
the target network, the Huber loss, double Q, n-step returns and the falling temperature are the
study's, the usual DQN of Mnih et al. (2015). This module is that algorithm and nothing
ship-specific: it trains on any batched environment with the interface of
:class:`shipstudy.agents.vecenv.ShipVecEnv` (``reset(seed)``, ``step(actions)`` with
``info["final_observation"]``, ``info["terminal"]`` and ``info["episodes"]``; ``obs_low`` /
``obs_high``, ``n_actions``, ``observation_size``), such as the ship environment or the tiny
:class:`shipstudy.agents.corridor.Corridor`.

One iteration of :func:`train`:

1. every environment acts: Boltzmann sampling ``pi(a | s) ~ exp(Q(s, a) / temperature)``
   (or epsilon-greedy), the temperature falling geometrically from ``temperature_start`` to
   ``temperature_end`` over the first ``exploration_fraction`` of training;
2. the ``B`` transitions go into the replay buffer, as ``n_step``-step transitions
   (:class:`shipstudy.agents.replay.NStepCollector`; rows an environment marks with ``info["learn"] = False`` are left
   out: the earlier baseline uses this while its autopilot steers);
3. every ``train_frequency`` environment steps, one gradient step on a minibatch:
   the TD target ``y = G + gamma^n * max_a' Q_target(s', a')`` with ``G`` the discounted
   reward of the ``n`` steps (with ``double_q``,
   ``Q_target(s', argmax_a' Q(s', a'))``; after a terminal transition ``terminal_value``, 0 by
   default, in place of the max), the Huber loss between ``Q(s, a)`` and ``y``, Adam;
4. every ``target_update_interval`` environment steps the target network copies the Q-network;
5. every ``validation_interval`` steps (if a ``validate`` function is given) the greedy policy is
   scored on validation episodes, and the best network is the one returned.

``terminal`` marks only absorbing ends (collision, channel exit): a step-limit truncation, and for
the ship task arrival too, bootstrap from the last observation.
"""

from __future__ import annotations

import copy
import math
import time
from dataclasses import asdict, dataclass, field

import numpy as np
import torch
from torch import nn
from torch.nn import functional as F

from shipstudy.agents.replay import NStepCollector, ReplayBuffer
from shipstudy.progress import progress_bar
from shipstudy.threads import torch_threads


@dataclass
class DQNConfig:
    """Hyper-parameters of one DQN training run (the seed included)."""

    total_steps: int = 300_000
    """Environment steps of training, all parallel environments together."""
    n_envs: int = 32
    """Environments stepped as one batch (``B``)."""
    seed: int = 0
    """Seeds the environments, the network initialisation, the exploration and the minibatches."""
    gamma: float = 0.99
    """Discount factor per environment step (per decision for the ship: see
    :class:`shipstudy.agents.vecenv.DecisionInterval`, which also gives each step's own discount)."""
    n_step: int = 1
    """Steps of real reward in each TD target before bootstrapping (n-step returns)."""
    learning_rate: float = 5e-4
    """Adam step size."""
    hidden: tuple[int, ...] = (128, 128)
    """Sizes of the Q-network's hidden layers (ReLU)."""
    buffer_size: int = 200_000
    """Capacity of the replay buffer [transitions]; the oldest are overwritten."""
    batch_size: int = 256
    """Transitions per gradient step."""
    learning_starts: int = 5_000
    """Environment steps taken before the first gradient step."""
    train_frequency: int = 8
    """Environment steps per gradient step."""
    target_update_interval: int = 2_000
    """Environment steps between copies of the Q-network into the target network."""
    double_q: bool = True
    """Choose the next action with the Q-network and value it with the target network (van Hasselt 2016)."""
    terminal_value: float = 0.0
    """Value of the absorbing state a terminal transition leads to (0: no more reward). A task whose
    reward is shifted by a constant shifts this by the constant / (1 - gamma) to stay the same task."""
    max_grad_norm: float = 10.0
    """Gradients are clipped to this norm."""
    exploration: str = "boltzmann"
    """``"boltzmann"`` (softmax over Q / temperature, as the thesis) or ``"epsilon"`` (epsilon-greedy)."""
    temperature_start: float = 1.0
    """Boltzmann temperature at the start [units of Q]."""
    temperature_end: float = 0.01
    """Boltzmann temperature after the exploration phase [units of Q]."""
    epsilon_start: float = 1.0
    """Epsilon-greedy: share of random actions at the start."""
    epsilon_end: float = 0.02
    """Epsilon-greedy: share of random actions after the exploration phase."""
    exploration_fraction: float = 0.5
    """Share of training over which the temperature (or epsilon) falls to its end value."""
    validation_interval: int = 0
    """Learner steps between validations of the greedy policy (0: none); with a ``validate``
    function, :func:`train` returns the network that validated best (model selection on
    validation episodes, never on the episodes the result is reported on)."""
    torch_threads: int = 1
    """CPU threads for torch (small networks run fastest on one)."""

    def to_dict(self) -> dict:
        return asdict(self)


# ---------------------------------------------------------------------------------------------
# Q-network
# ---------------------------------------------------------------------------------------------


class QNetwork(nn.Module):
    """An MLP from observations to one Q-value per action, with the observation scaling built in.

    Each observation feature is mapped from ``[low, high]`` to ``[-1, 1]`` before the first layer,
    so a checkpoint holds everything needed to act.
    """

    def __init__(self, observation_size: int, n_actions: int, hidden=(128, 128), obs_low=None, obs_high=None):
        super().__init__()
        low = torch.as_tensor(np.zeros(observation_size) - 1 if obs_low is None else obs_low, dtype=torch.float32)
        high = torch.as_tensor(np.zeros(observation_size) + 1 if obs_high is None else obs_high, dtype=torch.float32)
        self.register_buffer("centre", (high + low) / 2)
        self.register_buffer("half_range", torch.clamp((high - low) / 2, min=1e-6))
        layers, width = [], observation_size
        for h in hidden:
            layers += [nn.Linear(width, h), nn.ReLU()]
            width = h
        layers.append(nn.Linear(width, n_actions))
        self.mlp = nn.Sequential(*layers)
        self.observation_size, self.n_actions, self.hidden = observation_size, n_actions, tuple(hidden)

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        """Q-values ``(batch, n_actions)`` of raw observations ``(batch, observation_size)``."""
        return self.mlp((obs - self.centre) / self.half_range)

    @torch.no_grad()
    def q_values(self, obs: np.ndarray) -> np.ndarray:
        """Q-values ``(batch, n_actions)`` of a NumPy batch of observations."""
        return self(torch.as_tensor(np.asarray(obs, np.float32))).numpy()

    def greedy(self, obs: np.ndarray) -> np.ndarray:
        """Greedy actions ``(batch,)`` (ties to the lowest action)."""
        return self.q_values(obs).argmax(axis=1)


# ---------------------------------------------------------------------------------------------
# Exploration
# ---------------------------------------------------------------------------------------------


def exploration_value(config: DQNConfig, step: int) -> float:
    """Temperature (Boltzmann) or epsilon at environment step ``step``.

    The temperature falls geometrically (it spans orders of magnitude), epsilon linearly, both over
    the first ``exploration_fraction * total_steps`` steps, then stay at their end values.
    """
    frac = min(1.0, step / max(1.0, config.exploration_fraction * config.total_steps))
    if config.exploration == "boltzmann":
        return config.temperature_start * (config.temperature_end / config.temperature_start) ** frac
    return config.epsilon_start + frac * (config.epsilon_end - config.epsilon_start)


def explore(q_values: np.ndarray, value: float, kind: str, rng: np.random.Generator) -> np.ndarray:
    """Exploratory actions ``(batch,)`` from Q-values ``(batch, n_actions)``.

    Boltzmann: ``a ~ softmax(Q / temperature)``, sampled as ``argmax(Q / temperature + Gumbel noise)``.
    Epsilon-greedy: a uniform random action with probability ``epsilon``, else the greedy one.
    """
    if kind == "boltzmann":
        gumbel = -np.log(-np.log(rng.uniform(1e-12, 1.0, q_values.shape)))
        return np.argmax(q_values / value + gumbel, axis=1)
    if kind == "epsilon":
        greedy = q_values.argmax(axis=1)
        random = rng.integers(0, q_values.shape[1], len(q_values))
        return np.where(rng.uniform(size=len(q_values)) < value, random, greedy)
    raise ValueError(f"exploration must be 'boltzmann' or 'epsilon', got {kind!r}")


# ---------------------------------------------------------------------------------------------
# Training
# ---------------------------------------------------------------------------------------------


@dataclass
class TrainResult:
    """A trained Q-network with its learning curves."""

    q_network: QNetwork
    episodes: dict[str, np.ndarray]
    """Per finished episode, in order: ``step`` (simulator steps at its end: learner steps times the
    environment's ``steps_per_action``, 1 unless it says otherwise), ``return``,
    ``length``, ``arrived``, ``collided``, ``left_channel``, ``success`` (arrived, no collision)."""
    losses: dict[str, np.ndarray]
    """Sampled every 50 gradient steps: ``step`` (simulator steps), ``loss`` (Huber), ``q_mean``, ``exploration``."""
    validation: dict[str, np.ndarray] = field(default_factory=dict)
    """``step`` (simulator steps) and ``score`` of each validation; empty without validation."""
    last_network: QNetwork | None = None
    """The network at the end of training when validation kept an earlier one (None otherwise)."""
    seconds: float = 0.0
    """Wall-clock time of training [s]."""
    config: dict = field(default_factory=dict)


def td_update(q_net: QNetwork, target: QNetwork, optimizer, batch, config: DQNConfig) -> tuple[float, float]:
    """One gradient step on the Huber loss of the TD error; returns ``(loss, mean Q)``.

    Only ``Q(s, .)`` is computed with gradients: the double-Q choice ``argmax Q(s', .)`` carries
    none, so it is a forward pass without the autograd graph (half the backward pass of one
    pass over ``s`` and ``s'`` together, the same numbers bit for bit, tested).
    """
    obs, actions, rewards, next_obs, terminal, discount = batch
    with torch.no_grad():
        next_q = target(next_obs)
        if config.double_q:
            best = q_net(next_obs).argmax(dim=1, keepdim=True)
            next_value = next_q.gather(1, best).squeeze(1)
        else:
            next_value = next_q.max(dim=1).values
        next_value = torch.where(terminal > 0, torch.full_like(next_value, config.terminal_value), next_value)
        td_target = rewards + discount * next_value
    q = q_net(obs).gather(1, actions.unsqueeze(1)).squeeze(1)
    loss = F.smooth_l1_loss(q, td_target)
    optimizer.zero_grad()
    loss.backward()
    nn.utils.clip_grad_norm_(q_net.parameters(), config.max_grad_norm, foreach=True)
    optimizer.step()
    return float(loss.detach()), float(q.detach().mean())


def train(env, config: DQNConfig, progress: bool = True, description: str = "DQN",
          validate=None) -> TrainResult:
    """Train a Q-network on a batched environment (see the module docstring for the loop).

    Args:
        env: a batched environment with ``config.n_envs`` environments.
        config: the hyper-parameters.
        progress: show a tqdm bar with the running success and collision rates.
        validate: optional ``validate(q_network) -> score`` (higher is better), called every
            ``config.validation_interval`` learner steps and at the end; the best network is kept.

    Returns:
        The :class:`TrainResult`.
    """
    with torch_threads(config.torch_threads):  # the caller's count given back after the training
        return _train(env, config, progress, description, validate)


def _train(env, config: DQNConfig, progress: bool, description: str, validate) -> TrainResult:
    # --- seeding: everything random below draws from these ----------------------------------
    torch.manual_seed(config.seed)
    rng = np.random.default_rng(config.seed)
    obs = env.reset(seed=config.seed)

    q_net = QNetwork(env.observation_size, env.n_actions, config.hidden, env.obs_low, env.obs_high)
    target = QNetwork(env.observation_size, env.n_actions, config.hidden, env.obs_low, env.obs_high)
    target.load_state_dict(q_net.state_dict())
    optimizer = torch.optim.Adam(q_net.parameters(), lr=config.learning_rate, foreach=True)
    buffer = ReplayBuffer(config.buffer_size, env.observation_size)
    B = env.n_envs
    k = getattr(env, "steps_per_action", 1)  # simulator steps per learner step, for the curves
    collector = NStepCollector(config.n_step, config.gamma, B, env.observation_size)
    log, best = TrainingLog(), BestNetwork()
    n_iterations = math.ceil(config.total_steps / B)
    updates_due, n_updates, start = 0.0, 0, time.perf_counter()
    bar = progress_bar(total=n_iterations * B * k, desc=description, progress=progress, unit="step",
                       mininterval=0.5, smoothing=0.1)
    for it in range(n_iterations):
        step = it * B
        # --- act and store -------------------------------------------------------------------
        value = exploration_value(config, step)
        actions = explore(q_net.q_values(obs), value, config.exploration, rng)
        next_obs, rewards, terminated, truncated, info = env.step(actions)
        ended = (terminated | truncated)[:, None]
        real_next = np.where(ended, info["final_observation"], next_obs)
        learn = info.get("learn", np.ones(B, bool))
        buffer.add(*collector.push(obs, actions, rewards, real_next, ended[:, 0], info["terminal"], learn,
                                   info.get("discount")))
        log.episodes((step + B) * k, info["episodes"])
        obs = next_obs
        # --- learn ---------------------------------------------------------------------------
        if step + B > config.learning_starts and buffer.size >= config.batch_size:
            updates_due += B / config.train_frequency
            while updates_due >= 1.0:
                loss, q_mean = td_update(q_net, target, optimizer, buffer.sample(config.batch_size, rng), config)
                if n_updates % 50 == 0:
                    log.loss((step + B) * k, loss, q_mean, value)
                updates_due -= 1.0
                n_updates += 1
        if (step + B) // config.target_update_interval > step // config.target_update_interval:
            target.load_state_dict(q_net.state_dict())
        if validate is not None and (crossed(step, B, config.validation_interval) or it == n_iterations - 1):
            best.offer(q_net, validate(q_net), (step + B) * k)  # ... and once at the end
        bar.update(B * k)
        if progress and it % 50 == 0:
            bar.set_postfix(log.postfix(), refresh=False)
    bar.close()
    last = None
    if validate is not None and not best.last_won:
        last = copy.deepcopy(q_net)
        q_net.load_state_dict(best.state)
    return TrainResult(q_net, log.episode_arrays(), log.loss_arrays(), best.arrays(), last,
                       time.perf_counter() - start, config.to_dict())


def crossed(step: int, n: int, interval: int) -> bool:
    """Whether steps ``step .. step + n`` cross a multiple of ``interval`` (never for interval 0)."""
    return interval > 0 and (step + n) // interval > step // interval


class BestNetwork:
    """The best-validating network so far (the later one wins a tie)."""

    def __init__(self):
        self.score, self.state, self.steps, self.scores = -np.inf, None, [], []
        self.last_won = False
        """Whether the latest network offered is the best."""

    def offer(self, net: QNetwork, score: float, step: int) -> None:
        self.steps.append(step)
        self.scores.append(float(score))
        self.last_won = score >= self.score
        if self.last_won:
            self.score, self.state = score, {k: v.clone() for k, v in net.state_dict().items()}

    def arrays(self) -> dict[str, np.ndarray]:
        return {"step": np.asarray(self.steps, float), "score": np.asarray(self.scores, float)} if self.steps else {}


class TrainingLog:
    """Collects finished episodes and sampled losses during training."""

    EPISODE_KEYS = ("step", "return", "length", "arrived", "collided", "left_channel", "success")

    def __init__(self):
        self.rows: dict[str, list] = {k: [] for k in self.EPISODE_KEYS}
        self.loss_rows: dict[str, list] = {k: [] for k in ("step", "loss", "q_mean", "exploration")}

    def episodes(self, step: int, ep: dict) -> None:
        n = len(ep["index"])
        if n == 0:
            return
        arrived = np.asarray(ep.get("arrived", np.zeros(n, bool)))
        collided = np.asarray(ep.get("collided", np.zeros(n, bool)))
        left = np.asarray(ep.get("left_channel", np.zeros(n, bool)))
        for k, v in (("step", np.full(n, step)), ("return", ep["return"]), ("length", ep["length"]),
                     ("arrived", arrived), ("collided", collided), ("left_channel", left),
                     ("success", arrived & ~collided)):
            self.rows[k].extend(np.asarray(v).tolist())

    def loss(self, step: int, loss: float, q_mean: float, value: float) -> None:
        for k, v in zip(self.loss_rows, (step, loss, q_mean, value)):
            self.loss_rows[k].append(v)

    def postfix(self, last: int = 200) -> dict:
        s = self.rows["success"][-last:]
        c = self.rows["collided"][-last:]
        out = {"episodes": len(self.rows["step"])}
        if s:
            out.update(success=f"{np.mean(s):.2f}", collision=f"{np.mean(c):.2f}")
        if self.loss_rows["loss"]:
            out["loss"] = f"{self.loss_rows['loss'][-1]:.3g}"
        return out

    def episode_arrays(self) -> dict[str, np.ndarray]:
        kinds = {"arrived": bool, "collided": bool, "left_channel": bool, "success": bool, "step": np.int64,
                 "length": np.int64, "return": float}
        return {k: np.asarray(v, dtype=kinds[k]) for k, v in self.rows.items()}

    def loss_arrays(self) -> dict[str, np.ndarray]:
        return {k: np.asarray(v, float) for k, v in self.loss_rows.items()}


# ---------------------------------------------------------------------------------------------
# Evaluation
# ---------------------------------------------------------------------------------------------


def evaluate(policy, env, seed: int) -> dict[str, np.ndarray]:
    """The first episode of every environment of ``env`` under a greedy policy, run to its end.

    Args:
        policy: callable ``obs (B, d) -> actions (B,)``, e.g. ``QNetwork.greedy``.
        env: a batched environment; each of its ``B`` environments plays one episode.
        seed: seeds the environments' scenarios.

    Returns:
        Per episode ``(B,)``: ``return``, ``length``, ``arrived``, ``collided``, ``left_channel``,
        ``truncated`` and ``success`` (arrived without collision).
    """
    obs = env.reset(seed=seed)
    out: dict[str, np.ndarray] = {}
    pending = np.ones(env.n_envs, bool)
    while pending.any():
        obs, _, _, _, info = env.step(policy(obs))
        ep = info["episodes"]
        first = pending[ep["index"]]
        for k in ("return", "length", "arrived", "collided", "left_channel", "truncated"):
            if k in ep:
                out.setdefault(k, np.zeros(env.n_envs, np.asarray(ep[k]).dtype))[ep["index"][first]] = ep[k][first]
        pending[ep["index"][first]] = False
    out["success"] = out["arrived"] & ~out["collided"]
    return out


# ---------------------------------------------------------------------------------------------
# Checkpoints
# ---------------------------------------------------------------------------------------------


def network_arrays(net: QNetwork) -> dict[str, np.ndarray]:
    """A network's weights and shape as named arrays ``q/...`` (read back by :func:`q_network_from_arrays`)."""
    arrays = {f"q/{k}": v.detach().numpy().copy() for k, v in net.state_dict().items()}
    arrays["q/shape"] = np.array([net.observation_size, net.n_actions, *net.hidden])
    return arrays


def to_arrays(result: TrainResult) -> dict[str, np.ndarray]:
    """A training result as named arrays for an artifact (weights ``q/...``, curves ``episode/...``, ``loss/...``)."""
    arrays = network_arrays(result.q_network)
    arrays.update({f"episode/{k}": v for k, v in result.episodes.items()})
    arrays.update({f"loss/{k}": v for k, v in result.losses.items()})
    arrays.update({f"validation/{k}": v for k, v in result.validation.items()})
    return arrays


def q_network_from_arrays(arrays: dict[str, np.ndarray]) -> QNetwork:
    """The Q-network saved by :func:`to_arrays`."""
    obs_size, n_actions, *hidden = (int(x) for x in arrays["q/shape"])
    net = QNetwork(obs_size, n_actions, tuple(hidden))
    state = {k[2:]: torch.from_numpy(np.asarray(v)) for k, v in arrays.items()
             if k.startswith("q/") and k != "q/shape"}
    net.load_state_dict(state)
    return net.eval()


def curves_from_arrays(arrays: dict[str, np.ndarray], prefix: str) -> dict[str, np.ndarray]:
    """The ``episode`` or ``loss`` curves saved by :func:`to_arrays`."""
    return {k[len(prefix) + 1:]: v for k, v in arrays.items() if k.startswith(prefix + "/")}

