"""The ship DQNs' task: training situations, reward, decisions, validation and held-out scores (thesis §4.2.2-§4.2.3).

Episodes are random open-water encounters (:func:`shipstudy.agents.training_situations.encounter`: destination
2-5 km away, 0-3 converging ships) and channel situations from the school's training runs
(:class:`shipstudy.agents.training_situations.ChannelSituations`, in the Eurogeul). The reward is the learned
reward of the discrete state the continuous observation falls in, plus the out-of-channel penalty
(§4.2.2), nothing else. MaxEnt IRL learns a reward only up to an additive constant and a positive
scale; the DQN sees it scaled to ``[-1, 0]`` over the 1715 states (:func:`dqn_reward`). Collision
and channel exit are absorbing: the ship stays, as it were, in the worst state for ever (value
``-1 / (1 - gamma)``), so that no ending is better than any state, whatever the constant. Arrival
and the step limit end an episode without being absorbing (bootstrapped), as the tabular MDP the
reward was learned on has no terminal state. The agent decides every ``decision_interval``
seconds (:class:`shipstudy.agents.vecenv.DecisionInterval`).

A training keeps the network that validates best on :data:`VALIDATION_SEED`'s episodes (drawn
like the training ones) and is then scored on fresh encounters from :data:`EVAL_SEED`
(:func:`evaluate_encounters`). The earlier agent (:mod:`shipstudy.agents.penttinen`, under either
of its rules) trains on the same situations with its own reward and one decision per second
(:func:`train_penttinen`).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, replace

import numpy as np

from shipstudy import config, states
from shipstudy.agents import dqn, ensemble, penttinen, training_situations, vecenv
from shipstudy.irl import forms
from shipstudy.irl.feature_reward import FeatureReward
from shipstudy.threads import torch_threads

SEED_STREAM = 6
"""Stream number mixed with the profile seed for the agents' training."""
DQN_N_STEP = 3
"""Decisions of real reward per TD target of the ship DQNs."""
VALIDATION_SEED = 2_024_002
"""Seed of the validation episodes: drawn like the training episodes, from other generators, and
apart from the held-out encounters the results are reported on (:data:`EVAL_SEED`)."""
EVAL_SEED = 2_024_001
"""Seed of the held-out evaluation encounters (training draws from other generators)."""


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
    navigation: str = "channel"
    """What the features are measured against (:data:`shipstudy.sim.routes.NAVIGATIONS`): the profile's."""

    def to_dict(self) -> dict:
        return asdict(self)


def ship_task(prof: config.Profile) -> ShipTask:
    """The task of the ship DQNs under a profile (its share of channel situations from the profile)."""
    return ShipTask(channel_share=float(prof.channel_share), navigation=prof.navigation)


def training_seed(prof: config.Profile) -> int:
    """The agents' base training seed, derived from the profile's seed and :data:`SEED_STREAM`."""
    return int(np.random.SeedSequence([prof.seed, SEED_STREAM]).generate_state(1)[0])


# --- the environment: reward per state, situations ----------------------------------------------

def dqn_reward(table: np.ndarray) -> np.ndarray:
    """A reward per state scaled to ``[-1, 0]``: ``(r - max r) / (max r - min r)``, shape ``(N_STATES,)``.

    A reward per state and action ``(N_STATES, N_ACTIONS)`` (the ``situation`` form of
    :mod:`shipstudy.irl.forms`) is scaled by its state part (:func:`dqn_action_reward` gives the
    action part on the same scale).
    """
    table = np.asarray(table, float)
    if table.ndim == 2:
        table = forms.state_part(table)
    span = table.max() - table.min()
    if table.shape != (states.N_STATES,) or not np.isfinite(table).all() or span <= 0:
        raise ValueError(f"a reward needs {states.N_STATES} finite values, not all equal")
    return (table - table.max()) / span


def dqn_action_reward(table: np.ndarray, decision_interval: int) -> np.ndarray:
    """The cost of each action at a decision, ``(N_ACTIONS,)``, on the scale of :func:`dqn_reward`.

    A reward per state and action was learned in the MDP at Δ-second decisions, where a decision's
    reward is ``r(s) + c(a)``; the DQN receives the state's reward every second, ``Δ`` times a
    decision, so the action's cost is scaled by ``Δ`` to keep the learned ratio of the two. Zeros
    for a reward per state.
    """
    table = np.asarray(table, float)
    if table.ndim == 1:
        return np.zeros(states.N_ACTIONS)
    part = forms.state_part(table)
    return forms.action_part(table) / (part.max() - part.min()) * decision_interval


@dataclass
class BatchFeatureReward:
    """A reward of the continuous features (:class:`shipstudy.irl.feature_reward.FeatureReward`) for the
    batched environment, on :func:`dqn_reward`'s scale: ``(r(phi) - max) / span``, the maximum and
    span over :func:`shipstudy.manoeuvres.basis.corner_grid` (every window value, destination angles
    to 180 deg), so within ``[-1, 0]``; the channel penalty on leaving the channel."""

    reward: FeatureReward
    channel: float = -1.0

    def __post_init__(self):
        low, self.top = self.reward.range()
        self.span = self.top - low
        if not np.isfinite(self.span) or self.span <= 0:
            raise ValueError("a feature reward needs a finite range that is not a single value")

    def __call__(self, obs: np.ndarray, events: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        return {"situation": (self.reward.step(np.asarray(obs, float)) - self.top) / self.span,
                "channel": np.where(events["left_channel"], self.channel, 0.0)}

    def move_cost(self) -> np.ndarray:
        """A decision's reward per action ``(N_ACTIONS,)`` on the same scale (0 for keep)."""
        return np.where(np.arange(states.N_ACTIONS) == states.KEEP, 0.0, self.reward.move / self.span)


def ship_env(reward, sampler, task: ShipTask, n_envs: int | None = None,
             n_slots: int | None = None, compiled: bool = True) -> vecenv.DecisionInterval:
    """The batched training (or evaluation) environment of a ship DQN on a learned reward: a table
    ``(N_STATES,)`` or ``(N_STATES, N_ACTIONS)``, or a reward of the continuous features
    (:class:`BatchFeatureReward`); ``compiled=False`` steps the NumPy reference."""
    if isinstance(reward, FeatureReward):
        batch = BatchFeatureReward(reward, task.channel_penalty)
        action_reward = batch.move_cost()
    else:
        batch = vecenv.BatchStateReward(dqn_reward(reward), task.channel_penalty)
        action_reward = dqn_action_reward(reward, task.decision_interval)
    base = vecenv.ShipVecEnv(n_envs or task.n_envs, sampler, batch,
                             n_slots=n_slots or getattr(sampler, "max_vessels", task.max_vessels),
                             navigation=task.navigation, compiled=compiled)
    return vecenv.DecisionInterval(base, task.decision_interval, task.gamma, action_reward=action_reward)


def ship_env_maker(table, task: ShipTask):
    """``make_env(n_envs, sampler, n_slots) -> env``: :func:`ship_env` on a reward (a table or a feature reward)."""
    return lambda n_envs, sampler, n_slots: ship_env(table, sampler, task, n_envs=n_envs, n_slots=n_slots)


def penttinen_env_maker(rules: penttinen.PenttinenRules, navigation: str = "channel"):
    """``make_env(n_envs, sampler, n_slots) -> env``: the earlier agent's environment under ``rules``
    (:class:`shipstudy.agents.penttinen.PenttinenVecEnv`, autopilot outside the network's stretches)."""
    return lambda n_envs, sampler, n_slots: penttinen.PenttinenVecEnv(
        vecenv.ShipVecEnv(n_envs, sampler, n_slots=n_slots, navigation=navigation), rules)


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


def channel_situations(prof: config.Profile, source: dict,
                       progress: bool = True) -> training_situations.ChannelSituations:
    """The channel situations of :func:`channel_source`'s runs (reads the school's logs)."""
    from shipstudy import school
    from shipstudy.demos import logs
    from shipstudy.sim import maps

    dataset = logs.load_dataset(school.ensure_dataset(prof, progress=progress),
                                trajectory_length=prof.trajectory_length, progress=progress)
    runs = [r for r in dataset.runs if r.run_id in set(source["runs"])]
    return training_situations.ChannelSituations(runs, maps.channel_polygon(source["map"]), description=source,
                                    centreline=maps.centreline(source["map"]))


def situations_parameters(prof: config.Profile, task: ShipTask) -> dict:
    """What the training episodes are drawn from, for an artifact's parameters."""
    source = channel_source(prof) if task.channel_share > 0 else None
    channel = (None if source is None
               else training_situations.ChannelSituations([], None, description=source).parameters())
    return {"encounters": training_situations.encounter_parameters(), "max_vessels": task.max_vessels,
            "channel_share": task.channel_share if source else 0.0, "channel": channel}


def training_sampler(prof: config.Profile, task: ShipTask, situations: dict, progress: bool = True):
    """The mixture of random encounters and channel situations that :func:`situations_parameters` describes.

    Returns:
        ``(sampler, n_slots)``: the scenario sampler and the most other ships it gives.
    """
    encounters = training_situations.encounter_sampler(None, task.max_vessels)
    if situations["channel"] is None:
        return encounters, task.max_vessels
    channel = channel_situations(prof, situations["channel"], progress)
    share = situations["channel_share"]
    return (training_situations.mixture_sampler([(1.0 - share, encounters), (share, channel)]),
            max(task.max_vessels, channel.max_vessels))


# --- hyper-parameters ------------------------------------------------------------------------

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
        total_steps=decisions, n_envs=task.n_envs, seed=training_seed(prof) if seed is None else int(seed),
        gamma=task.gamma ** task.decision_interval, n_step=DQN_N_STEP,
        terminal_value=-1.0 / (1.0 - task.gamma), learning_starts=min(2_000, decisions // 10),
        buffer_size=200_000, batch_size=256, train_frequency=2, target_update_interval=500,
        temperature_start=1.0, temperature_end=0.01,
        validation_interval=max(1, decisions // prof.dqn_validations))
    return replace(base, **overrides)


def penttinen_task(prof: config.Profile) -> ShipTask:
    """The earlier agent's task: the ship task with one decision per second."""
    return replace(ship_task(prof), decision_interval=1)


def penttinen_config(prof: config.Profile, task: ShipTask, steps=None, seed=None) -> dqn.DQNConfig:
    """The earlier agent's DQN hyper-parameters: one decision per second, 15 actions (both rules alike)."""
    total = max(task.n_envs, prof.dqn_steps if steps is None else int(steps))
    return dqn.DQNConfig(total_steps=total, n_envs=task.n_envs,
                         seed=training_seed(prof) + 1 if seed is None else int(seed),
                         gamma=task.gamma, n_step=DQN_N_STEP, learning_starts=min(2_000, total // 10),
                         train_frequency=10, target_update_interval=1_000, temperature_start=1.0,
                         temperature_end=0.01,
                         validation_interval=max(1, total // prof.dqn_validations))


def selection_parameters(prof: config.Profile) -> dict:
    """How a DQN's kept network is chosen and scored (validation and held-out episodes)."""
    return {"validation_episodes": prof.dqn_validation_episodes,
            "validation_seed": VALIDATION_SEED, "validations": prof.dqn_validations,
            "evaluation_seed": EVAL_SEED,
            "evaluation_episodes": prof.dqn_eval_episodes}


# --- validation and held-out scores -------------------------------------------------------------

def validator(make_env, sampler, n_slots: int, prof: config.Profile):
    """``validate(q_network) -> success rate`` on the profile's validation episodes
    (:func:`shipstudy.agents.dqn.train`).

    Args:
        make_env: ``(n_envs, sampler, n_slots) -> batched environment`` (:func:`ship_env_maker`,
            :func:`penttinen_env_maker`).
        sampler, n_slots: the training situations and the most other ships they give.
    """
    env = make_env(prof.dqn_validation_episodes, sampler, n_slots)
    return lambda net: float(dqn.evaluate(net.greedy, env, VALIDATION_SEED)["success"].mean())


def evaluate_encounters(agent_policy, make_env, n_vessels: int, episodes: int = 100,
                        seed: int = EVAL_SEED) -> dict[str, float]:
    """Success, collision and truncation rates of a greedy DQN policy on fresh random encounters.

    Args:
        agent_policy: ``obs (B, d) -> actions (B,)`` (e.g. ``QNetwork.greedy``).
        make_env: ``(n_envs, sampler, n_slots) -> batched environment`` of the agent
            (:func:`ship_env_maker`: a ship DQN, its reward for the returns only;
            :func:`penttinen_env_maker`: the earlier agent, the autopilot outside its stretches).
        n_vessels: other ships per encounter (0: open water).
        episodes: number of episodes, played as one batch.
        seed: seeds the encounters; not a training seed. The same seed gives every agent the
            same encounters.

    Returns:
        ``{"success", "collision", "truncated", "mean_length_s"}``.
    """
    slots = max(n_vessels, 1)
    sampler = training_situations.encounter_sampler(n_vessels, slots)
    out = dqn.evaluate(agent_policy, make_env(episodes, sampler, slots), seed)
    return {"success": float(out["success"].mean()), "collision": float(out["collided"].mean()),
            "truncated": float(out["truncated"].mean()), "mean_length_s": float(out["length"].mean())}


def held_out_scores(policy, make_env, prof: config.Profile) -> dict:
    """Held-out rates in open water and with one converging ship, for an artifact's meta
    (``make_env`` as :func:`evaluate_encounters`'s)."""
    episodes = prof.dqn_eval_episodes
    return {f"{n}-ships": evaluate_encounters(policy, make_env, n, episodes) for n in (0, 1)}


# --- training ------------------------------------------------------------------------------------

def _config(params: dict) -> dqn.DQNConfig:
    return dqn.DQNConfig(**{**params["dqn"], "hidden": tuple(params["dqn"]["hidden"])})


def _meta(result: dqn.TrainResult, simulator_steps: int, make_env, prof: config.Profile, threads: int) -> dict:
    """Timing and held-out scores of a training (and of its last network, when validation kept an earlier one),
    scored on the training's torch ``threads``."""
    with torch_threads(threads):
        meta = {"seconds": result.seconds, "steps_per_second": simulator_steps / result.seconds,
                "evaluation": held_out_scores(result.q_network.greedy, make_env, prof)}
        if result.last_network is not None:
            meta["evaluation_last_network"] = held_out_scores(result.last_network.greedy, make_env, prof)
    return meta


def train_ship_dqn(name: str, table, params: dict, prof: config.Profile,
                   progress: bool) -> tuple[dict, dict]:
    """Train a ship DQN on a learned reward (a table per state, or a reward of the continuous features).

    Args:
        params: the artifact's parameters (``task``, ``dqn``, ``situations``).

    Returns:
        ``(arrays, meta)``: checkpoint and curves (:func:`shipstudy.agents.dqn.to_arrays`), timing and held-out scores.
    """
    task = ShipTask(**params["task"])
    cfg = _config(params)
    sampler, n_slots = training_sampler(prof, task, params["situations"], progress)
    make = ship_env_maker(table, task)
    result = dqn.train(make(task.n_envs, sampler, n_slots), cfg, progress=progress, description=name,
                       validate=validator(make, sampler, n_slots, prof))
    return dqn.to_arrays(result), _meta(result, cfg.total_steps * task.decision_interval, make, prof, cfg.torch_threads)


def train_ship_dqns(names: list[str], tables: list[np.ndarray], params: list[dict], prof: config.Profile,
                    progress: bool) -> list[tuple[dict, dict]]:
    """Train several ship DQNs as one ensemble (:func:`shipstudy.agents.ensemble.train`): each the
    same as :func:`train_ship_dqn` alone, bit for bit, its meta naming the ensemble.

    Args:
        names: a label per training (for the progress bar and the meta).
        tables: each training's reward per state ``(N_STATES,)`` (or per state and action).
        params: each training's artifact parameters; the same task and training situations, and
            DQN settings equal but for the seed.

    Returns:
        ``(arrays, meta)`` per training, in order, as :func:`train_ship_dqn`'s.
    """
    if any(len({repr(p[key]) for p in params}) != 1 for key in ("task", "situations")):
        raise ValueError("an ensemble of ship DQNs needs one task and one set of training situations")
    task = ShipTask(**params[0]["task"])
    configs = [_config(p) for p in params]
    sampler, n_slots = training_sampler(prof, task, params[0]["situations"], progress)
    makes = [ship_env_maker(table, task) for table in tables]
    results = ensemble.train([make(task.n_envs, sampler, n_slots) for make in makes], configs, progress=progress,
                             description=" + ".join(names),
                             validates=[validator(make, sampler, n_slots, prof) for make in makes])
    steps = configs[0].total_steps * task.decision_interval
    return [(dqn.to_arrays(r), {**_meta(r, steps, make, prof, configs[0].torch_threads), "ensemble": list(names)})
            for r, make in zip(results, makes)]


def train_penttinen(params: dict, prof: config.Profile, progress: bool) -> tuple[dict, dict]:
    """Train the earlier agent's DQN (:mod:`shipstudy.agents.penttinen`) under the rules of its parameters.

    Args:
        params: the artifact's parameters (``agent``, ``rules``, ``task``, ``dqn``, ``situations``).

    Returns ``(arrays, meta)`` as :func:`train_ship_dqn`.
    """
    task = ShipTask(**params["task"])
    cfg = _config(params)
    sampler, n_slots = training_sampler(prof, task, params["situations"], progress)
    make = penttinen_env_maker(penttinen.PenttinenRules.from_dict(params["rules"]), task.navigation)
    result = dqn.train(make(task.n_envs, sampler, n_slots), cfg, progress=progress, description=params["agent"],
                       validate=validator(make, sampler, n_slots, prof))
    return dqn.to_arrays(result), _meta(result, cfg.total_steps, make, prof, cfg.torch_threads)
