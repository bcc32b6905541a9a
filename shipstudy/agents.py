"""The study's agents, each built (trained) and loaded by name (thesis §4.1.2, §4.2.3).

=============  =====================================================================  ==========
name           what it is                                                             acts by
=============  =====================================================================  ==========
``irl-dqn``    DQN (:mod:`shipstudy.dqn`) on the Deep-IRL reward: the thesis's agent   3 actions
``irl-tabular``exact optimal policy of the estimated MDP ``P`` under the IRL reward    3 actions
``penttinen``  the earlier baseline: DQN on a hand-made reward, 15 rudder angles,     rudder [deg]
               in control only in risk situations (:mod:`shipstudy.penttinen`)
``bc``         behavioural cloning: a classifier from expert features to actions      3 actions
``expert``     the school's best student model at the helm                            rudder [deg]
``oracle``     exact optimal policy of ``P`` under the school's ground-truth reward   3 actions
=============  =====================================================================  ==========

``gt-dqn`` (not in :data:`AGENT_NAMES`) is the DQN trained on the ground-truth reward: it tells
the DQN's own shortcomings apart from the learned reward's.

Every agent has ``reset(env)`` and ``act(observation, env) -> action``; :func:`step` applies the
action to a gymnasium environment (``env.step`` for the 3 rudder-window actions,
``env.unwrapped.step_rudder`` for a rudder angle). :func:`load` returns an agent by name,
training it first if its artifact (``data/processed/PROFILE/agent-NAME.npz``, parameters in the
``.json`` beside it) is missing or stale.

**The DQN's task** (:class:`ShipTask`). Episodes are random open-water encounters
(:func:`shipstudy.vecenv.encounter`: destination 2-5 km away, 0-3 converging ships) and channel
situations from the school's training runs (:class:`shipstudy.vecenv.ChannelSituations`, in the
Eurogeul). The reward is the learned reward of the discrete state the continuous observation falls
in, plus the out-of-channel penalty (§4.2.2), nothing else. MaxEnt IRL learns a reward only up to
an additive constant and a positive scale; the DQN sees it scaled to ``[-1, 0]`` over the 1715
states. Collision and channel exit are absorbing: the ship stays, as it were, in the worst state
for ever (value ``-1 / (1 - gamma)``), so that no ending is better than any state, whatever the
constant. Arrival and the step limit end an episode without being absorbing (bootstrapped), as
the tabular MDP the reward was learned on has no terminal state. The agent decides every
``decision_interval`` seconds (:class:`shipstudy.vecenv.DecisionInterval`).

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

from shipstudy import artifacts, config, dqn, penttinen, states, vecenv
from shipstudy.errors import InputError

AGENT_NAMES = ("irl-dqn", "irl-tabular", "penttinen", "bc", "expert", "oracle")
"""The agents of the study, by name."""
EXTRA_AGENTS = ("gt-dqn",)
"""Agents loadable by name beside :data:`AGENT_NAMES` (references, not in the comparison)."""
FORMAT = 1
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
    """Heading autopilot towards the destination (P-D on the heading error, :func:`shipstudy.penttinen.autopilot_rudder`).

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
    """Behavioural cloning: the most likely expert action of the continuous features."""

    name = "bc"

    def __init__(self, classifier: dqn.QNetwork):
        self.classifier = classifier

    def act(self, observation, env=None) -> int:
        return int(self.classifier.greedy(np.asarray(observation)[None])[0])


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
    gamma: float = 0.99
    """Discount per second (per decision: ``gamma ** decision_interval``)."""
    channel_penalty: float = -1.0
    """Reward on leaving the channel, in units of the scaled reward's range (thesis §4.2.2)."""
    channel_share: float = 0.3
    """Share of training episodes that are channel situations (when the school's runs exist)."""
    max_vessels: int = 3
    """Most other ships of a random encounter."""
    n_envs: int = 64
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


def training_sampler(prof: config.Profile, task: ShipTask):
    """The mixture of random encounters and (if the school's runs are there) channel situations.

    Returns:
        ``(sampler, description)``: the sampler (with a ``max_vessels`` attribute) and a dict of
        what it draws from, for the artifact's parameters.
    """
    encounters = vecenv.encounter_sampler(None, task.max_vessels)
    channel = channel_situations(prof)
    if channel is None or task.channel_share <= 0:
        sampler, desc = encounters, {"channel": None}
    else:
        sampler = vecenv.mixture_sampler([(1.0 - task.channel_share, encounters), (task.channel_share, channel)])
        desc = {"channel": channel.description}
    sampler.max_vessels = max(task.max_vessels, channel.max_vessels if channel else 0)
    return sampler, {**desc, "encounters": vecenv.encounter_parameters()}


def channel_situations(prof: config.Profile) -> vecenv.ChannelSituations | None:
    """Channel situations from the training split of the school's kept runs, or None without them."""
    try:
        from shipstudy import demonstrations, logs, maps, school
    except ImportError:
        return None
    dataset_dir = school.ensure_dataset(prof)
    demos, record = demonstrations.load_or_build(prof)
    train_ids = set(np.asarray(demos["run_ids"])[~np.asarray(demos["held_out"], bool)].tolist())
    dataset = logs.load_dataset(dataset_dir, trajectory_length=prof.trajectory_length)
    runs = [r for r in dataset.runs if r.run_id in train_ids]
    if not runs:
        return None
    out = vecenv.ChannelSituations(runs, maps.channel_polygon("eurogeul"))
    out.description = {"dataset": logs.fingerprint(dataset_dir), "runs": sorted(train_ids),
                       "map": "eurogeul", **out.parameters()}
    return out
