"""Sample-based MaxEnt IRL with a soft-Q learner in the simulator (ML-IRL, Zeng et al. 2022; Finn et al. 2016).

The second reward learned under the simulator's own dynamics (a departure from the thesis's
tabular fit, README). MaxEnt IRL's gradient is the gap between the experts' feature expectations
and those of the soft-optimal policy of the current reward; the tabular fits take the second from
the aggregated ``P``, this one from the policy's own rollouts in the batched simulator, started
from the experts' situations. One iteration:

1. :data:`MLIRLSettings.episodes` situations are drawn from the training runs (own ship,
   rudder, yaw rate, route and every logged vessel at a random second of the log, as
   :mod:`shipstudy.manoeuvres.decisions` restores them) and sailed for ``horizon_s`` seconds by
   the current policy: actions drawn from ``softmax(Q / temperature)`` every Δ seconds;
2. the rollouts go into a replay buffer holding each decision's discounted basis sum
   (:mod:`shipstudy.manoeuvres.basis`), so the reward of a stored decision is ``theta . B`` for the
   ``theta`` of the moment; ``updates`` soft-Q steps follow (the soft Bellman backup
   ``V(s') = temperature * logsumexp(Q_target(s', .) / temperature)``; after a collision or a
   channel exit, the value of staying where the ship ended, for ever);
3. ``theta <- theta + lr * Adam(mu_expert - mu_policy)``, both the discounted basis sums over the
   horizon from the same situations (the experts' from their logs; an episode that ended in a
   collision or channel exit holds its last features to the horizon), with ``|theta|`` bounded by
   ``max_norm``.

The reward returned is the mean ``theta`` of the last third of the iterations (the iterates are
noisy). Choices: the experts' situations and their logged continuations only; the school's intent
is never read.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import asdict, dataclass, replace

import numpy as np
import torch
from torch.nn import functional as F

from shipstudy import artifacts, config, states
from shipstudy.agents import dqn, vecenv
from shipstudy.demos import demonstrations, logs
from shipstudy.irl.feature_reward import FeatureReward
from shipstudy.manoeuvres import basis, decisions as dec
from shipstudy.manoeuvres.situations import ExpertSituations
from shipstudy.sim import world
from shipstudy.threads import torch_threads

FORMAT = 1
"""Version of the reward artifact's layout."""


@dataclass(frozen=True)
class MLIRLSettings:
    """Hyper-parameters of an ML-IRL fit."""

    iterations: int | None = None
    """Iterations (None: the profile's ``mlirl_iterations``)."""
    episodes: int | None = None
    """Situations sailed per iteration (None: the profile's ``mlirl_episodes``)."""
    horizon_s: int = 300
    """Length of an episode [s]."""
    delta: int = 5
    gamma: float = 0.995
    """Discount per second (the ship DQNs')."""
    updates: int | None = None
    """Soft-Q gradient steps per iteration (None: the profile's ``mlirl_updates``)."""
    batch_size: int = 256
    temperature: float = 1.0
    """Of the soft policy and backup [reward units x seconds]."""
    lr: float = 0.02
    """Adam's step on ``theta``."""
    max_norm: float = 20.0
    hidden: tuple[int, ...] = (128, 128)
    seed: int = 0

    def to_dict(self) -> dict:
        return asdict(self)

    def for_profile(self, prof: config.Profile) -> "MLIRLSettings":
        """These settings with the profile's budgets where they are None."""
        return replace(self, iterations=self.iterations or prof.mlirl_iterations,
                       episodes=self.episodes or prof.mlirl_episodes, updates=self.updates or prof.mlirl_updates)


def _sail(env: vecenv.ShipVecEnv, q_net: dqn.QNetwork, settings: MLIRLSettings, rng) -> tuple[dict, np.ndarray]:
    """Sail the envs' episodes with the soft policy; the decisions' transitions and each episode's sums."""
    s, n = settings, env.n_envs
    obs = env.observe()
    alive, mu, discount = np.ones(n, bool), np.zeros((n, basis.N_TERMS)), 1.0
    within = (s.gamma ** np.arange(1, s.delta + 1)).sum()  # a decision's seconds, discounted
    rows = {k: [] for k in ("obs", "action", "sums", "next_obs", "terminal", "stay")}
    for _ in range(s.horizon_s // s.delta):
        q = q_net.q_values(obs)
        action = dqn.explore(q, s.temperature, "boltzmann", rng)
        sums, d_in = np.zeros((n, basis.N_TERMS)), 1.0
        sums[:, -1] = action != states.KEEP
        terminal, ended, start = np.zeros(n, bool), ~alive, obs
        for j in range(s.delta):
            obs, _, term, trunc, info = env.step(action if j == 0 else np.full(n, states.KEEP), auto_reset=False)
            live = ~ended
            d_in *= s.gamma
            sums[live, :-1] += d_in * basis.state_terms(obs[live])
            terminal |= info["terminal"] & live
            ended = ended | term | trunc
        stay = np.zeros((n, basis.N_TERMS))
        stay[:, :-1] = basis.state_terms(obs) * within / (1.0 - s.gamma ** s.delta)
        mu[alive] += discount * sums[alive]
        dead_now = terminal & alive
        discount *= s.gamma ** s.delta
        for k, v in (("obs", start), ("action", action), ("sums", sums), ("next_obs", obs), ("terminal", terminal),
                     ("stay", stay)):
            rows[k].append(v[alive])
        # an absorbing end: its last features held to the horizon (the rest of mu)
        mu[dead_now, :-1] += basis.state_terms(obs[dead_now]) * _tail(s, discount)
        alive = alive & ~ended
        if not alive.any():
            break
    return {k: np.concatenate(v) for k, v in rows.items()}, mu


def _tail(settings: MLIRLSettings, discount: float) -> float:
    """``sum`` of the per-second discounts from the decision after ``discount`` to the horizon."""
    s = settings
    horizon_discount = s.gamma ** s.horizon_s
    return float(s.gamma * (discount - horizon_discount) / (1.0 - s.gamma)) if discount > horizon_discount else 0.0


class _Replay:
    """Decisions with their basis sums, so their reward follows ``theta`` (a ring buffer)."""

    def __init__(self, capacity: int):
        self.capacity, self.size, self.cursor, self.data = capacity, 0, 0, None

    def add(self, rows: dict[str, np.ndarray]) -> None:
        n = len(rows["action"])
        if self.data is None:
            self.data = {k: np.zeros((self.capacity,) + v.shape[1:], np.float32 if k != "action" else np.int64)
                         for k, v in rows.items()}
        idx = (self.cursor + np.arange(n)) % self.capacity
        for k, v in rows.items():
            self.data[k][idx] = v
        self.cursor, self.size = (self.cursor + n) % self.capacity, min(self.size + n, self.capacity)

    def sample(self, n: int, rng) -> dict[str, torch.Tensor]:
        i = rng.integers(0, self.size, n)
        return {k: torch.from_numpy(v[i]) for k, v in self.data.items()}


def _soft_update(q_net, target, optimizer, batch, theta: torch.Tensor, settings: MLIRLSettings) -> float:
    """One soft-Q step: ``Q(s, a) <- theta.B + gamma^Δ V(s')``, ``V`` the soft maximum of the target
    network, or after an absorbing end ``theta.stay`` (the ship's last features for ever)."""
    s = settings
    with torch.no_grad():
        soft = s.temperature * torch.logsumexp(target(batch["next_obs"]) / s.temperature, dim=1)
        nxt = torch.where(batch["terminal"] > 0, batch["stay"] @ theta, soft)
        y = batch["sums"] @ theta + s.gamma ** s.delta * nxt
    q = q_net(batch["obs"]).gather(1, batch["action"][:, None])[:, 0]
    loss = F.smooth_l1_loss(q, y)
    optimizer.zero_grad()
    loss.backward()
    torch.nn.utils.clip_grad_norm_(q_net.parameters(), 10.0)
    optimizer.step()
    return float(loss.detach())


def fit(runs: list[logs.Run], navigation: str, settings: MLIRLSettings, progress: bool = True) -> dict:
    """ML-IRL on the training runs (see the module docstring).

    Returns:
        ``{"theta": (N_TERMS,), "history": {"gap_norm", "theta", "expert", "policy"}}``.
    """
    with torch_threads(1):  # a small network: one thread is fastest; the caller's count given back
        return _fit(runs, navigation, settings, progress)


def _fit(runs: list[logs.Run], navigation: str, settings: MLIRLSettings, progress: bool) -> dict:
    from shipstudy.progress import progress_bar

    s = settings
    rng = np.random.default_rng(np.random.SeedSequence([s.seed, 41]))
    torch.manual_seed(s.seed)
    situations = ExpertSituations(runs, navigation, s.horizon_s, s.delta)
    q_net = dqn.QNetwork(4, states.N_ACTIONS, s.hidden, world.OBSERVATION_LOW, world.OBSERVATION_HIGH)
    target = dqn.QNetwork(4, states.N_ACTIONS, s.hidden, world.OBSERVATION_LOW, world.OBSERVATION_HIGH)
    target.load_state_dict(q_net.state_dict())
    optimizer = torch.optim.Adam(q_net.parameters(), lr=5e-4)
    replay = _Replay(200_000)
    theta, m, v = np.zeros(basis.N_TERMS), np.zeros(basis.N_TERMS), np.zeros(basis.N_TERMS)
    history = {"gap_norm": [], "theta": [], "expert": [], "policy": []}
    for it in progress_bar(range(s.iterations), desc="ML-IRL", progress=progress, leave=False):
        drawn = situations.draw(rng, s.episodes)
        queue = iter([situations.scenario(r, i) for r, i in drawn])
        env = vecenv.ShipVecEnv(s.episodes, lambda _rng: next(queue), n_slots=situations.slots, navigation=navigation)
        env.reset(seed=int(rng.integers(1 << 31)))
        env.world.own_yaw_rate[:] = [situations.yaw_rate(r, i) for r, i in drawn]
        rows, mu = _sail(env, q_net, s, rng)
        replay.add(rows)
        expert = np.stack([situations.expert_sums(r, i, s.gamma) for r, i in drawn])
        gap = expert.mean(0) - mu.mean(0)
        m, v = 0.9 * m + 0.1 * gap, 0.999 * v + 0.001 * gap ** 2
        theta = theta + s.lr * (m / (1 - 0.9 ** (it + 1))) / (np.sqrt(v / (1 - 0.999 ** (it + 1))) + 1e-8)
        theta *= min(1.0, s.max_norm / max(np.linalg.norm(theta), 1e-12))
        t = torch.as_tensor(theta, dtype=torch.float32)
        for k in range(s.updates):
            _soft_update(q_net, target, optimizer, replay.sample(s.batch_size, rng), t, s)
            if k % 250 == 249:
                target.load_state_dict(q_net.state_dict())
        for key, val in (("gap_norm", np.linalg.norm(gap)), ("theta", theta.copy()), ("expert", expert.mean(0)),
                         ("policy", mu.mean(0))):
            history[key].append(val)
    last = np.stack(history["theta"])[-max(1, s.iterations // 3):]
    return {"theta": last.mean(0), "history": {k: np.asarray(v) for k, v in history.items()}}


def artifact_path(prof: config.Profile, settings: MLIRLSettings):
    """``data/processed/PROFILE/reward-mlirl-seedS-HASH.npz`` (the hash of the settings)."""
    digest = hashlib.sha256(json.dumps(settings.to_dict(), sort_keys=True).encode()).hexdigest()[:8]
    return config.processed_path(f"reward-mlirl-seed{settings.seed}-{digest}.npz", prof)


def load_or_build(prof: config.Profile | None = None, settings: MLIRLSettings = MLIRLSettings(),
                  progress: bool = True) -> tuple[dict[str, np.ndarray], dict]:
    """The ML-IRL reward of the profile's training runs: ``theta``, ``table`` (the action table over the
    1715 states) and the history's arrays ``history/...``; fitted when missing or stale."""
    from shipstudy import school

    prof = prof or config.profile()
    settings = settings.for_profile(prof)
    demos, record = demonstrations.load_or_build(prof, mirror=True, delta=settings.delta)
    params = {"stage": "mlirl reward", "format": FORMAT, "settings": settings.to_dict(), "seed": prof.seed,
              "demonstrations": record["params"], "navigation": prof.navigation, "stride_s": dec.STRIDE_S,
              "yaw_window_s": dec.YAW_WINDOW_S}

    def make():
        dataset = logs.load_dataset(school.ensure_dataset(prof), progress=False)
        runs = [dataset[str(r)] for r, held in zip(demos["run_ids"], demos["held_out"]) if not held]
        out = fit(runs, prof.navigation, settings, progress)
        reward = FeatureReward(theta=out["theta"])
        return ({"theta": out["theta"], "table": reward.action_table(),
                 **{f"history/{k}": v for k, v in out["history"].items()}}, {})

    return artifacts.load_or_build(artifact_path(prof, settings), params, make, progress=progress)
