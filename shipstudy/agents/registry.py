"""The study's agents, each built (trained) and loaded by name (thesis §4.1.2, §4.2.3).

===============  ====================================================================  ===============
name             what it is                                                            acts by
===============  ====================================================================  ===============
``irl-dqn``      DQN (:mod:`shipstudy.agents.dqn`) on the Deep-IRL reward: the thesis's agent  3 actions / 5 s
``irl-tabular``  exact optimal policy of the estimated MDP ``P`` under the IRL reward   3 actions
``penttinen``    the earlier baseline: DQN on a hand-made reward, 15 rudder angles,    rudder [deg]
                 in control only in risk situations (:mod:`shipstudy.agents.penttinen`)
``bc``           behavioural cloning: a classifier from expert features to actions,    3 actions
                 acting by drawing from the cloned action probabilities
``expert``       the school's best student model at the helm                           rudder [deg]
``oracle``       exact optimal policy of ``P`` under the school's ground-truth reward  3 actions
===============  ====================================================================  ===============

``gt-dqn`` (not in :data:`AGENT_NAMES`) is the DQN trained on the ground-truth reward: it tells
the DQN's own shortcomings apart from the learned reward's.

Every agent has ``reset(env)`` and ``act(observation, env) -> action``; :func:`step` applies the
action to a gymnasium environment (``env.step`` for the 3 rudder-window actions,
``env.unwrapped.step_rudder`` for a rudder angle). :func:`load` returns an agent by name,
training it first if its artifact (``data/processed/PROFILE/agent-NAME.npz``, parameters in the
``.json`` beside it) is missing or stale.

**The DQN's task** (:class:`ShipTask`). Episodes are random open-water encounters
(:func:`shipstudy.agents.vecenv.encounter`: destination 2-5 km away, 0-3 converging ships) and channel
situations from the school's training runs (:class:`shipstudy.agents.vecenv.ChannelSituations`, in the
Eurogeul). The reward is the learned reward of the discrete state the continuous observation falls
in, plus the out-of-channel penalty (§4.2.2), nothing else. MaxEnt IRL learns a reward only up to
an additive constant and a positive scale; the DQN sees it scaled to ``[-1, 0]`` over the 1715
states. Collision and channel exit are absorbing: the ship stays, as it were, in the worst state
for ever (value ``-1 / (1 - gamma)``), so that no ending is better than any state, whatever the
constant. Arrival and the step limit end an episode without being absorbing (bootstrapped), as
the tabular MDP the reward was learned on has no terminal state. The agent decides every
``decision_interval`` seconds (:class:`shipstudy.agents.vecenv.DecisionInterval`).

Command line: ``python -m shipstudy train --agent NAME [--steps N] [--seed S]``.
"""

from __future__ import annotations

import argparse
import hashlib
import time
from dataclasses import asdict, dataclass, replace

import numpy as np
import torch
from torch import nn

from shipstudy import artifacts, config, states
from shipstudy.agents import dqn, penttinen, vecenv
from shipstudy.errors import InputError

AGENT_NAMES = ("irl-dqn", "irl-tabular", "penttinen", "bc", "expert", "oracle")
"""The agents of the study, by name."""
EXTRA_AGENTS = ("gt-dqn",)
"""Agents loadable by name beside :data:`AGENT_NAMES` (references, not in the comparison)."""
FORMAT = 2
"""Version of the agent artifacts' layout; bumped when it changes, so old files are rebuilt."""
SEED_STREAM = 6
"""Stream number mixed with the profile seed for the agents' training."""


# ---------------------------------------------------------------------------------------------
# The agents
# ---------------------------------------------------------------------------------------------


class Agent:
    """Base class: ``act`` returns a Discrete(3) action (``discrete``) or a rudder angle [deg]."""

    name: str = "agent"
    discrete: bool = True

    def reset(self, env) -> None:
        """Called at the start of every episode (after ``env.reset``)."""

    def act(self, observation: np.ndarray, env=None) -> int | float:
        raise NotImplementedError


def episode_rng(env) -> np.random.Generator:
    """A random stream for an agent's own draws in one episode, fixed by the environment's seed.

    It is a child of ``env.np_random`` (``Generator.spawn``, which leaves the environment's own
    stream untouched), so an agent that draws (bc, expert) does the same in an episode reset with
    the same seed, whatever episodes it played before.
    """
    return env.unwrapped.np_random.spawn(1)[0]


def step(env, agent: Agent, observation: np.ndarray):
    """One environment step by the agent: ``env.step(a)`` or ``env.unwrapped.step_rudder(deg)``."""
    action = agent.act(observation, env)
    return env.step(int(action)) if agent.discrete else env.unwrapped.step_rudder(float(action))


def run_episode(env, agent: Agent, seed: int | None = None, options: dict | None = None) -> dict:
    """Play one episode to its end; returns its last ``info`` with ``return`` and ``steps`` added."""
    obs, info = env.reset(seed=seed, options=options)
    agent.reset(env)
    total, done = 0.0, False
    while not done:
        obs, reward, terminated, truncated, info = step(env, agent, obs)
        total += reward
        done = terminated or truncated
    return {**info, "return": total, "steps": env.unwrapped.steps, "truncated": truncated}


class Autopilot(Agent):
    """Heading autopilot towards the destination: P-D on the heading error (:func:`shipstudy.agents.penttinen.autopilot_rudder`).

    Reads the yaw rate from ``env.unwrapped.world`` (taken as 0 without an env).
    """

    name, discrete = "autopilot", False

    def __init__(self, kp: float = penttinen.AUTOPILOT_KP, kd: float = penttinen.AUTOPILOT_KD,
                 limit: float = penttinen.AUTOPILOT_LIMIT):
        self.kp, self.kd, self.limit = kp, kd, limit

    def act(self, observation, env=None) -> float:
        yaw_rate = 0.0 if env is None else float(env.unwrapped.world.own_yaw_rate[0])
        return float(penttinen.autopilot_rudder(observation[1], yaw_rate, self.kp, self.kd, self.limit))


class QAgent(Agent):
    """A trained Q-network acting greedily every ``decision_interval`` steps, keeping the rudder between."""

    def __init__(self, q_network: dqn.QNetwork, decision_interval: int = 1, name: str = "irl-dqn"):
        self.q_network, self.decision_interval, self.name = q_network, int(decision_interval), name
        self.t = 0

    def reset(self, env) -> None:
        self.t = 0

    def act(self, observation, env=None) -> int:
        decide = self.t % self.decision_interval == 0
        self.t += 1
        return int(self.q_network.greedy(np.asarray(observation)[None])[0]) if decide else states.KEEP


class TabularAgent(Agent):
    """A policy over the 1715 states, acting on the state the observation falls in."""

    def __init__(self, policy: np.ndarray, name: str):
        self.policy, self.name = np.asarray(policy, int), name

    def act(self, observation, env=None) -> int:
        return int(self.policy[int(states.encode_observation(observation))])


class BCAgent(Agent):
    """Behavioural cloning: actions drawn from the classifier's expert-action probabilities.

    The experts keep the rudder in more than 99 % of their seconds, so the single most likely
    action is "keep" almost everywhere and a greedy clone would never steer; drawn from the
    cloned probabilities, rudder changes come as often as the experts' (``greedy=True`` for argmax).
    """

    name = "bc"

    def __init__(self, classifier: dqn.QNetwork, seed: int = 0, greedy: bool = False):
        self.classifier, self.greedy = classifier, greedy
        self.rng = np.random.default_rng(seed)

    def reset(self, env) -> None:
        self.rng = episode_rng(env)

    def probabilities(self, observation) -> np.ndarray:
        """Cloned action probabilities ``(3,)`` of one observation (softmax of the logits)."""
        logits = self.classifier.q_values(np.asarray(observation)[None])[0].astype(float)
        p = np.exp(logits - logits.max())
        return p / p.sum()

    def act(self, observation, env=None) -> int:
        p = self.probabilities(observation)
        return int(p.argmax()) if self.greedy else int(self.rng.choice(len(p), p=p))


class PenttinenAgent(Agent):
    """The earlier baseline: its Q-network's rudder angle in risk situations, the autopilot otherwise."""

    name, discrete = "penttinen", False

    def __init__(self, q_network: dqn.QNetwork):
        self.q_network = q_network

    def act(self, observation, env=None) -> float:
        if env is None:
            raise ValueError("the penttinen agent reads the other ships from env.unwrapped.world: pass env")
        world = env.unwrapped.world
        control = penttinen.risk(world)
        action = self.q_network.greedy(penttinen.closest_ship_state(world)) if control[0] else np.zeros(1, int)
        return float(penttinen.choose_rudder(world, control, action)[0])


class ExpertAgent(Agent):
    """The school's best student model at the helm (:class:`shipstudy.school.StudentController`)."""

    name, discrete = "expert", False

    def __init__(self, seed: int = 0):
        self.rng = np.random.default_rng(seed)
        self.controller = None

    def reset(self, env) -> None:
        from shipstudy import school

        self.rng = episode_rng(env)
        self.controller = school.StudentController(school.best_student_skill(), self.rng)

    def act(self, observation, env=None) -> float:
        if self.controller is None:
            self.reset(env)
        return self.controller.control(env)


# ---------------------------------------------------------------------------------------------
# The DQN's task: situations, reward, decisions
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class ShipTask:
    """What the ship DQNs are trained on (see the module docstring)."""

    decision_interval: int = 5
    """Seconds per decision of the agent (the rudder moves at most one window per decision)."""
    gamma: float = 0.995
    """Discount per second (per decision: ``gamma ** decision_interval``): a horizon of about 200 s,
    the time of a turn and a crossing."""
    channel_penalty: float = -1.0
    """Reward on leaving the channel, in units of the scaled reward's range (thesis §4.2.2)."""
    channel_share: float = 0.3
    """Share of training episodes that are channel situations (when the school's runs exist)."""
    max_vessels: int = 3
    """Most other ships of a random encounter."""
    n_envs: int = 32
    """Environments stepped as one batch."""

    def to_dict(self) -> dict:
        return asdict(self)


def dqn_reward(table: np.ndarray) -> np.ndarray:
    """A reward per state scaled to ``[-1, 0]``: ``(r - max r) / (max r - min r)``, shape ``(N_STATES,)``."""
    table = np.asarray(table, float)
    span = table.max() - table.min()
    if table.shape != (states.N_STATES,) or not np.isfinite(table).all() or span <= 0:
        raise ValueError(f"a reward needs {states.N_STATES} finite values, not all equal")
    return (table - table.max()) / span


def reward_fingerprint(table: np.ndarray) -> str:
    """A short hash of a reward vector's float64 bytes (recorded in the agents' parameters)."""
    return hashlib.sha256(np.ascontiguousarray(table, float).tobytes()).hexdigest()[:16]


def ship_env(table: np.ndarray, sampler, task: ShipTask, n_envs: int | None = None,
             n_slots: int | None = None) -> vecenv.DecisionInterval:
    """The batched training (or evaluation) environment of a ship DQN on a reward per state."""
    base = vecenv.ShipVecEnv(n_envs or task.n_envs, sampler,
                             vecenv.BatchStateReward(dqn_reward(table), task.channel_penalty),
                             n_slots=n_slots or getattr(sampler, "max_vessels", task.max_vessels))
    return vecenv.DecisionInterval(base, task.decision_interval, task.gamma)


def channel_source(prof: config.Profile) -> dict | None:
    """Which runs the channel situations come from: the kept runs of the training split.

    Returns:
        ``{"dataset": fingerprint, "runs": [run ids], "map": "eurogeul"}``, or None when the school's
        data cannot be made here (the DQNs then train on open-water encounters alone).
    """
    try:
        from shipstudy.demos import demonstrations
    except ImportError:
        return None
    demos, record = demonstrations.load_or_build(prof)
    held = np.asarray(demos["held_out"], bool)
    runs = sorted(np.asarray(demos["run_ids"])[~held].tolist())
    return {"dataset": record["params"]["dataset"], "runs": runs, "map": "eurogeul"} if runs else None


def channel_situations(prof: config.Profile, source: dict, progress: bool = True) -> vecenv.ChannelSituations:
    """The channel situations of :func:`channel_source`'s runs (reads the school's logs)."""
    from shipstudy import school
    from shipstudy.demos import logs
    from shipstudy.sim import maps

    dataset = logs.load_dataset(school.ensure_dataset(prof, progress=progress),
                                trajectory_length=prof.trajectory_length, progress=progress)
    runs = [r for r in dataset.runs if r.run_id in set(source["runs"])]
    return vecenv.ChannelSituations(runs, maps.channel_polygon(source["map"]), description=source)


def situations_parameters(prof: config.Profile, task: ShipTask) -> dict:
    """What the training episodes are drawn from, for an artifact's parameters."""
    source = channel_source(prof) if task.channel_share > 0 else None
    channel = None if source is None else vecenv.ChannelSituations([], None, description=source).parameters()
    return {"encounters": vecenv.encounter_parameters(), "max_vessels": task.max_vessels,
            "channel_share": task.channel_share if source else 0.0, "channel": channel}


def training_sampler(prof: config.Profile, task: ShipTask, situations: dict, progress: bool = True):
    """The mixture of random encounters and channel situations that :func:`situations_parameters` describes.

    Returns:
        ``(sampler, n_slots)``: the scenario sampler and the most other ships it gives.
    """
    encounters = vecenv.encounter_sampler(None, task.max_vessels)
    if situations["channel"] is None:
        return encounters, task.max_vessels
    channel = channel_situations(prof, situations["channel"], progress)
    share = situations["channel_share"]
    return (vecenv.mixture_sampler([(1.0 - share, encounters), (share, channel)]),
            max(task.max_vessels, channel.max_vessels))


def dqn_config(prof: config.Profile, task: ShipTask, steps: int | None = None, seed: int | None = None,
               **overrides) -> dqn.DQNConfig:
    """The DQN hyper-parameters of a ship agent for a budget of ``steps`` simulator seconds.

    Args:
        prof: the profile (budget ``prof.dqn_steps`` and seed when not given).
        task: the task (decisions per second, discount).
        steps: simulator steps of training, all environments together (default ``prof.dqn_steps``).
        seed: default: derived from the profile's seed.
        overrides: other :class:`~shipstudy.agents.dqn.DQNConfig` fields.
    """
    seconds = prof.dqn_steps if steps is None else int(steps)
    decisions = max(task.n_envs, seconds // task.decision_interval)
    base = dqn.DQNConfig(
        total_steps=decisions, n_envs=task.n_envs, seed=_seed(prof) if seed is None else int(seed),
        gamma=task.gamma ** task.decision_interval, n_step=DQN_N_STEP,
        terminal_value=-1.0 / (1.0 - task.gamma), learning_starts=min(2_000, decisions // 10),
        buffer_size=200_000, batch_size=256, train_frequency=2, target_update_interval=500,
        temperature_start=1.0, temperature_end=0.01,
        validation_interval=max(1, decisions // prof.dqn_validations))
    return replace(base, **overrides)


VALIDATION_SEED = 2_024_002
"""Seed of the validation episodes: drawn like the training episodes, from other generators, and
apart from the held-out encounters the results are reported on (:data:`EVAL_SEED`)."""


def validator(make_env, prof: config.Profile):
    """``validate(q_network) -> success rate`` on the profile's validation episodes (:func:`shipstudy.agents.dqn.train`).

    Args:
        make_env: ``n_envs -> batched environment`` drawing episodes as in training.
    """
    env = make_env(prof.dqn_validation_episodes)
    return lambda net: float(dqn.evaluate(net.greedy, env, VALIDATION_SEED)["success"].mean())


DQN_N_STEP = 3
"""Decisions of real reward per TD target of the ship DQNs."""


def _seed(prof: config.Profile) -> int:
    return int(np.random.SeedSequence([prof.seed, SEED_STREAM]).generate_state(1)[0])


EVAL_SEED = 2_024_001
"""Seed of the held-out evaluation encounters (training draws from other generators)."""


def evaluate_encounters(agent_policy, table: np.ndarray | None, task: ShipTask, n_vessels: int,
                        episodes: int = 100, seed: int = EVAL_SEED) -> dict[str, float]:
    """Success, collision and truncation rates of a greedy DQN policy on fresh random encounters.

    Args:
        agent_policy: ``obs (B, d) -> actions (B,)`` (e.g. ``QNetwork.greedy``).
        table: the reward per state of a ship DQN (its returns only), or None for the earlier
            baseline (:class:`shipstudy.agents.penttinen.PenttinenVecEnv`, autopilot outside risk).
        n_vessels: other ships per encounter (0: open water).
        episodes: number of episodes, played as one batch.
        seed: seeds the encounters; not a training seed. The same seed gives every agent the
            same encounters.

    Returns:
        ``{"success", "collision", "truncated", "mean_length_s"}``.
    """
    sampler, slots = vecenv.encounter_sampler(n_vessels, max(n_vessels, 1)), max(n_vessels, 1)
    if table is None:
        env = penttinen.PenttinenVecEnv(vecenv.ShipVecEnv(episodes, sampler, n_slots=slots))
    else:
        env = ship_env(table, sampler, task, n_envs=episodes, n_slots=slots)
    out = dqn.evaluate(agent_policy, env, seed)
    return {"success": float(out["success"].mean()), "collision": float(out["collided"].mean()),
            "truncated": float(out["truncated"].mean()), "mean_length_s": float(out["length"].mean())}


def _evaluation(policy, table, task: ShipTask, prof: config.Profile) -> dict:
    """Held-out rates in open water and with one converging ship, for an artifact's meta."""
    episodes = prof.dqn_eval_episodes
    return {f"{n}-ships": evaluate_encounters(policy, table, task, n, episodes) for n in (0, 1)}


def _train_ship_dqn(name: str, table: np.ndarray, params: dict, prof: config.Profile,
                    progress: bool) -> tuple[dict, dict]:
    """Train a ship DQN on a reward per state; arrays (checkpoint, curves) and meta (timing, evaluation)."""
    task = ShipTask(**params["task"])
    cfg = dqn.DQNConfig(**{**params["dqn"], "hidden": tuple(params["dqn"]["hidden"])})
    sampler, n_slots = training_sampler(prof, task, params["situations"], progress)
    env = ship_env(table, sampler, task, n_slots=n_slots)
    validate = validator(lambda n: ship_env(table, sampler, task, n_envs=n, n_slots=n_slots), prof)
    result = dqn.train(env, cfg, progress=progress, description=name, validate=validate)
    meta = {"seconds": result.seconds, "steps_per_second": cfg.total_steps * task.decision_interval / result.seconds,
            "evaluation": _evaluation(result.q_network.greedy, table, task, prof)}
    if result.last_network is not None:  # validation kept an earlier network: how the last one does
        meta["evaluation_last_network"] = _evaluation(result.last_network.greedy, table, task, prof)
    return dqn.to_arrays(result), meta


def _train_penttinen(params: dict, prof: config.Profile, progress: bool) -> tuple[dict, dict]:
    """Train the earlier baseline's DQN (:mod:`shipstudy.agents.penttinen`)."""
    task = ShipTask(**params["task"])
    cfg = dqn.DQNConfig(**{**params["dqn"], "hidden": tuple(params["dqn"]["hidden"])})
    sampler, n_slots = training_sampler(prof, task, params["situations"], progress)
    make = lambda n: penttinen.PenttinenVecEnv(vecenv.ShipVecEnv(n, sampler, n_slots=n_slots))  # noqa: E731
    result = dqn.train(make(task.n_envs), cfg, progress=progress, description="penttinen",
                       validate=validator(make, prof))
    meta = {"seconds": result.seconds, "steps_per_second": cfg.total_steps / result.seconds,
            "evaluation": _evaluation(result.q_network.greedy, None, task, prof)}
    if result.last_network is not None:
        meta["evaluation_last_network"] = _evaluation(result.last_network.greedy, None, task, prof)
    return dqn.to_arrays(result), meta


# ---------------------------------------------------------------------------------------------
# Behavioural cloning and the tabular policies
# ---------------------------------------------------------------------------------------------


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


def _train_bc(params: dict, prof: config.Profile, progress: bool) -> tuple[dict, dict]:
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


TABULAR_GAMMA = ShipTask.gamma
"""Discount per second of the exact tabular policies (the ship DQNs' per-second discount)."""


def _build_tabular(table: np.ndarray, prof: config.Profile) -> tuple[dict, dict]:
    from shipstudy.mdp import solvers as mdp, transitions

    P, _, _ = transitions.load_or_build(prof)
    start = time.perf_counter()
    values, q = mdp.value_iteration(P, table, TABULAR_GAMMA)
    return {"policy": q.argmax(axis=1), "values": values, "q": q}, {"seconds": time.perf_counter() - start}


# ---------------------------------------------------------------------------------------------
# Rewards, parameters, building and loading by name
# ---------------------------------------------------------------------------------------------


def learned_reward(prof: config.Profile) -> tuple[np.ndarray, dict]:
    """The Deep-IRL reward per state ``(N_STATES,)`` and its record, fitted first if needed.

    From :func:`shipstudy.irl.reward.load_or_build_reward` (the study's default fit settings).
    """
    from shipstudy.irl import reward as stage

    reward, record = stage.load_or_build_reward(prof)
    return np.asarray(reward, float), record


def ground_truth_reward(prof: config.Profile | None = None) -> tuple[np.ndarray, dict]:
    """The school's hidden reward per state (:func:`shipstudy.school.groundtruth.reward_vector`), for references."""
    from shipstudy.school import groundtruth

    return groundtruth.reward_vector(), {"params": {"source": "shipstudy.school.groundtruth.reward_vector"}}


def _reward_params(table: np.ndarray, record: dict) -> dict:
    return {"fingerprint": reward_fingerprint(table), "record": (record or {}).get("params")}


def _selection_params(prof: config.Profile) -> dict:
    """How a DQN's kept network is chosen and scored (validation and held-out episodes)."""
    return {"validation_episodes": prof.dqn_validation_episodes,
            "validation_seed": VALIDATION_SEED, "validations": prof.dqn_validations,
            "evaluation_seed": EVAL_SEED,
            "evaluation_episodes": prof.dqn_eval_episodes}


def ship_task(prof: config.Profile) -> ShipTask:
    """The task of the ship DQNs under a profile (its share of channel situations from the profile)."""
    return ShipTask(channel_share=float(prof.channel_share))


def _dqn_params(name: str, prof: config.Profile, steps, seed, reward_fn) -> tuple[dict, np.ndarray]:
    task = ship_task(prof)
    table, record = reward_fn(prof)
    return ({"agent": name, "format": FORMAT, "reward": _reward_params(table, record), "task": task.to_dict(),
             "dqn": dqn_config(prof, task, steps, seed).to_dict(), "selection": _selection_params(prof),
             "situations": situations_parameters(prof, task)}, table)


def penttinen_config(prof: config.Profile, task: ShipTask, steps=None, seed=None) -> dqn.DQNConfig:
    """The earlier baseline's DQN hyper-parameters: one decision per second, 15 actions."""
    total = max(task.n_envs, prof.dqn_steps if steps is None else int(steps))
    return dqn.DQNConfig(total_steps=total, n_envs=task.n_envs, seed=_seed(prof) + 1 if seed is None else int(seed),
                         gamma=task.gamma, n_step=DQN_N_STEP, learning_starts=min(2_000, total // 10),
                         train_frequency=10, target_update_interval=1_000, temperature_start=1.0,
                         temperature_end=0.01,
                         validation_interval=max(1, total // prof.dqn_validations))


def _penttinen_params(prof, steps, seed) -> dict:
    task = replace(ship_task(prof), decision_interval=1)
    constants = {k: getattr(penttinen, k) for k in (
        "RISK_DCPA_M", "RISK_TCPA_S", "DISTANCE_CAP_M", "AUTOPILOT_KP", "AUTOPILOT_KD", "AUTOPILOT_LIMIT",
        "COLLISION_PENALTY", "CLOSING_WEIGHT", "COLREGS_PENALTY", "HEAD_ON_SECTOR_DEG", "ABAFT_BEAM_DEG",
        "COURSE_WEIGHT", "CLEARED_BONUS")}
    return {"agent": "penttinen", "format": FORMAT, "task": task.to_dict(), "reward": constants,
            "dqn": penttinen_config(prof, task, steps, seed).to_dict(), "selection": _selection_params(prof),
            "situations": situations_parameters(prof, task)}


def _bc_params(prof, steps, seed) -> dict:
    from shipstudy.demos import demonstrations

    _, record = demonstrations.load_or_build(prof)
    return {"agent": "bc", "format": FORMAT, "bc": BCConfig().to_dict(), "demonstrations": record["params"],
            "seed": _seed(prof) + 2 if seed is None else int(seed)}


def _tabular_params(name, prof, reward_fn) -> tuple[dict, np.ndarray]:
    from shipstudy.mdp import transitions

    table, record = reward_fn(prof)
    return ({"agent": name, "format": FORMAT, "reward": _reward_params(table, record), "gamma": TABULAR_GAMMA,
             "transitions": transitions.artifact_params(prof.n_transition_samples, prof.seed)}, table)


def artifact_path(name: str, prof: config.Profile | None = None):
    """``data/processed/PROFILE/agent-NAME.npz``."""
    return config.processed_path(f"agent-{name}.npz", prof or config.profile())


def _check_name(name: str) -> None:
    if name not in AGENT_NAMES + EXTRA_AGENTS:
        raise InputError(f"unknown agent {name!r}: choose one of {', '.join(AGENT_NAMES + EXTRA_AGENTS)}")


def _plan(name: str, prof: config.Profile, steps=None, seed=None):
    """``(params, build)`` of an agent's artifact: what determines it and how to make it."""
    if name in ("irl-dqn", "gt-dqn"):
        reward_fn = learned_reward if name == "irl-dqn" else ground_truth_reward
        params, table = _dqn_params(name, prof, steps, seed, reward_fn)
        return params, lambda progress: _train_ship_dqn(name, table, params, prof, progress)
    if name == "penttinen":
        params = _penttinen_params(prof, steps, seed)
        return params, lambda progress: _train_penttinen(params, prof, progress)
    if name == "bc":
        params = _bc_params(prof, steps, seed)
        return params, lambda progress: _train_bc(params, prof, progress)
    params, table = _tabular_params(name, prof, learned_reward if name == "irl-tabular" else ground_truth_reward)
    return params, lambda progress: _build_tabular(table, prof)


def _from_arrays(name: str, arrays: dict, record: dict) -> Agent:
    if name in ("irl-tabular", "oracle"):
        return TabularAgent(arrays["policy"], name)
    net = dqn.q_network_from_arrays(arrays)
    if name == "bc":
        return BCAgent(net, seed=record["params"]["seed"])
    if name == "penttinen":
        return PenttinenAgent(net)
    return QAgent(net, record["params"]["task"]["decision_interval"], name)


def build(name: str, prof: config.Profile | None = None, steps: int | None = None, seed: int | None = None,
          force: bool = False, progress: bool = True) -> tuple[dict, dict]:
    """Train (or build) an agent's artifact unless an up-to-date one exists.

    Args:
        name: one of :data:`AGENT_NAMES` (or :data:`EXTRA_AGENTS`); ``expert`` needs no artifact.
        prof: the profile (default ``$PROFILE``).
        steps: DQN training budget in simulator steps (default ``prof.dqn_steps``).
        seed: training seed (default derived from the profile's).
        force: train again even if the artifact is up to date.
        progress: tqdm bars.

    Returns:
        ``(arrays, record)`` of the artifact (``{}, {}`` for ``expert``).
    """
    _check_name(name)
    prof = prof or config.profile()
    if name == "expert":
        return {}, {}
    params, make = _plan(name, prof, steps, seed)
    path = artifact_path(name, prof)
    if force and path.exists():
        path.unlink()
    return artifacts.load_or_build(path, params, lambda: make(progress))


def load(name: str, prof: config.Profile | None = None, train_if_missing: bool = True) -> Agent:
    """The agent ``name``, trained first if its artifact is missing or stale (and ``train_if_missing``).

    Raises:
        InputError: for an unknown name (the message lists the names), or a missing or stale
            artifact with ``train_if_missing=False``.
    """
    _check_name(name)
    prof = prof or config.profile()
    if name == "expert":
        return ExpertAgent(_seed(prof) + 3)
    params, _ = _plan(name, prof)
    path = artifact_path(name, prof)
    if not artifacts.is_fresh(path, params):
        if not train_if_missing:
            why = "missing" if artifacts.read_params(path) is None else "stale (made with other parameters)"
            raise InputError(f"{path}: the {name!r} agent's artifact is {why}; train it with "
                             f"`python -m shipstudy train --agent {name}` (PROFILE={prof.name})")
        arrays, record = build(name, prof)
    else:
        arrays, record = artifacts.load(path)
    return _from_arrays(name, arrays, record)


def _timed_build(name: str, prof: config.Profile, progress: bool) -> float:
    """:func:`build` (in this process or a worker's); returns the seconds it took."""
    t0 = time.perf_counter()
    build(name, prof, progress=progress)
    return time.perf_counter() - t0


def build_all(names, prof: config.Profile | None = None, workers: int = 1, progress: bool = True) -> dict:
    """Train (or build) every agent of ``names`` whose artifact is missing or stale.

    With ``workers > 1`` the trainings run in that many processes at once, longest first (the
    DQNs train on one thread each, so two of them on two cores take the time of one). Each
    artifact is the same as when built alone: a training's randomness comes from its own seed only.
    Everything the trainings read (reward, demonstrations, the school's runs) is made here, before
    any worker starts, so that no two processes build the same artifact.

    Returns:
        ``{name: seconds}`` of the agents built now (the ones already up to date are left out).
    """
    from tqdm.auto import tqdm

    prof = prof or config.profile()
    for name in names:
        _check_name(name)
    missing = [n for n in names if n != "expert"  # planning builds the upstream artifacts
               and not artifacts.is_fresh(artifact_path(n, prof), _plan(n, prof)[0])]
    long_first = ("irl-dqn", "gt-dqn", "penttinen", "bc")
    missing.sort(key=lambda n: long_first.index(n) if n in long_first else len(long_first))
    if workers <= 1 or len(missing) <= 1:
        return {name: _timed_build(name, prof, progress) for name in missing}
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed

    bar = tqdm(total=len(missing), desc=f"agents trained ({workers} processes)", disable=not progress)
    seconds = {}
    with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn")) as pool:
        futures = {pool.submit(_timed_build, name, prof, False): name for name in missing}  # no bars
        for future in as_completed(futures):
            seconds[futures[future]] = future.result()
            bar.set_postfix_str(f"{futures[future]} in {seconds[futures[future]]:.0f} s")
            bar.update()
    bar.close()
    return {name: seconds[name] for name in missing}


def training_record(name: str, prof: config.Profile | None = None) -> tuple[dict, dict]:
    """The arrays (checkpoint, curves) and record of a trained agent, trained first if needed."""
    load(name, prof)
    return artifacts.load(artifact_path(name, prof or config.profile()))


# ---------------------------------------------------------------------------------------------
# For the notebook: summaries, curves, episodes
# ---------------------------------------------------------------------------------------------


def training_summary(names, prof: config.Profile | None = None) -> "pd.DataFrame":
    """One row per agent: training time, rate, and (DQNs) validation and held-out rates.

    A DQN keeps the network that validated best during training (success on validation
    episodes drawn like the training ones); the held-out rates are then measured on fresh random
    encounters (:func:`evaluate_encounters`, open water and one converging ship).
    """
    import pandas as pd

    rows = []
    for name in names:
        if name == "expert":
            rows.append({"agent": name, "trained on": "nothing (the school's model)"})
            continue
        arrays, record = training_record(name, prof)
        meta, params = record["meta"], record["params"]
        row = {"agent": name, "training [s]": round(meta.get("seconds", float("nan")), 1)}
        if "dqn" in params:
            row["simulator steps"] = params["dqn"]["total_steps"] * params["task"]["decision_interval"]
            row["steps/s"] = round(meta["steps_per_second"])
        if "validation/score" in arrays:
            best = int(np.flatnonzero(arrays["validation/score"] == arrays["validation/score"].max())[-1])
            row["kept network, at step"] = int(arrays["validation/step"][best])
            row["validation success"] = float(arrays["validation/score"][best])
        for family, res in meta.get("evaluation", {}).items():
            row[f"success, {family}"] = res["success"]
            row[f"collision, {family}"] = res["collision"]
        for family, res in meta.get("evaluation_last_network", {}).items():
            row[f"success, {family}, last network"] = res["success"]
        if "held_out_accuracy" in meta:
            row["held-out accuracy"] = round(meta["held_out_accuracy"], 4)
        rows.append(row)
    return pd.DataFrame(rows).set_index("agent")


def learning_curves(names, prof: config.Profile | None = None, n_bins: int = 20) -> dict:
    """Agent name -> :func:`shipstudy.agents.dqn.learning_curves` table, for the DQN agents among ``names``."""
    out = {}
    for name in names:
        if name in ("irl-dqn", "gt-dqn", "penttinen"):
            arrays, _ = training_record(name, prof)
            out[name] = dqn.learning_curves(dqn.curves_from_arrays(arrays, "episode"), n_bins)
    return out


def plot_learning_curves(curves: dict):
    """A figure of return (left) and success / collision rates (right) against training steps."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 3.8), dpi=100)
    dqn.plot_learning_curves(axes, curves)
    fig.tight_layout()
    return fig


def play(agent: Agent, scenario, seed: int = 0):
    """Play one scenario to its end in a gymnasium environment; returns ``(env, last info)``."""
    import gymnasium as gym

    import shipstudy

    env = gym.make(shipstudy.ENV_ID).unwrapped
    info = run_episode(env, agent, seed=seed, options={"scenario": scenario})
    return env, info


def draw_episodes(played: dict, ncols: int = 3):
    """Draw played episodes (name -> ``(env, info)`` from :func:`play`) side by side; returns the figure."""
    import matplotlib.pyplot as plt

    nrows = -(-len(played) // ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(4 * ncols, 4 * nrows), dpi=80, squeeze=False)
    for ax, (name, (env, info)) in zip(axes.ravel(), played.items()):
        env.draw(ax)
        outcome = "arrived" if info["arrived"] else "collision" if info["collided"] else \
            "left channel" if info["left_channel"] else "time out"
        ax.set_title(f"{name}: {outcome}, {info['steps']} s", fontsize=9)
    for ax in axes.ravel()[len(played):]:
        ax.axis("off")
    fig.tight_layout()
    return fig


def encounter_table(names, prof: config.Profile | None = None, episodes: int | None = None,
                    seed: int = EVAL_SEED) -> "pd.DataFrame":
    """Success and collision rates of agents on fresh random encounters, in the gymnasium environment.

    Every agent meets the same ``episodes`` open-water runs and single-ship encounters (drawn from
    ``seed``, not a training seed), played one at a time through :func:`step`.
    """
    import pandas as pd

    prof = prof or config.profile()
    episodes = episodes or prof.eval_episodes
    rows = []
    for name in names:
        agent = load(name, prof)
        for n in (0, 1):
            infos = [play(agent, vecenv.encounter(np.random.default_rng([seed, n, i]), n))[1]
                     for i in range(episodes)]
            rows.append({"agent": name, "ships": n, "episodes": episodes,
                         "success": np.mean([i["arrived"] and not i["collided"] for i in infos]),
                         "collision": np.mean([i["collided"] for i in infos]),
                         "time out": np.mean([i["truncated"] for i in infos])})
    return pd.DataFrame(rows).pivot(index="agent", columns="ships", values=["success", "collision", "time out"])


# ---------------------------------------------------------------------------------------------
# Command line: python -m shipstudy train --agent NAME [--steps N] [--seed S]
# ---------------------------------------------------------------------------------------------


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``python -m shipstudy train``."""
    parser.add_argument("--agent", required=True, help=f"one of {', '.join(AGENT_NAMES + EXTRA_AGENTS)}")
    parser.add_argument("--steps", type=int, default=None,
                        help="DQN training budget in simulator steps (default: the profile's dqn_steps)")
    parser.add_argument("--seed", type=int, default=None, help="training seed (default: from the profile's seed)")
    parser.add_argument("--force", action="store_true", help="train again even if an up-to-date artifact exists")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")


def run(args: argparse.Namespace) -> int:
    """Train the agent and print where it went and how it did."""
    _check_name(args.agent)
    if args.steps is not None and args.steps < 1:
        raise InputError(f"--steps must be a positive number of simulator steps, got {args.steps}")
    prof = config.profile()
    _, record = build(args.agent, prof, args.steps, args.seed, args.force, progress=not args.quiet)
    path = artifact_path(args.agent, prof)
    print(f"{args.agent}: {path if args.agent != 'expert' else 'nothing to train (the school model)'}")
    for key, value in (record or {}).get("meta", {}).items():
        print(f"  {key}: {value}")
    return 0
