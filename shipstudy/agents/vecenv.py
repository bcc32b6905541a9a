"""Batched training environments: ``B`` ship situations stepped as one NumPy computation (thesis §4.2.3).

The DQN of the thesis learns from millions of one-second steps; one gymnasium environment at a
time spends most of that in Python overhead, so training steps ``B`` situations together through
the compiled world (:mod:`shipstudy.sim.world_compiled`), as :class:`~shipstudy.sim.env.ShipNavigationEnv`
does: its physics, observation, rudder windows, episode ends and rewards, which a test checks on a
seeded rollout. ``compiled=False`` steps the NumPy reference (:func:`shipstudy.sim.world.step`,
:func:`shipstudy.sim.world.observe`) instead, with the same results.

:class:`ShipVecEnv` follows the (older) gymnasium vector-environment habit of *auto-reset*: an
environment whose episode ends is reset at once to a new situation drawn by its scenario
sampler; the observation it returns is then the new episode's first one, and the last one of the
ended episode is in ``info["final_observation"]``.

Each ``step`` returns ``(obs, reward, terminated, truncated, info)`` with arrays of ``B`` rows:

* ``terminated`` / ``truncated``: as the gym environment (arrival, collision, channel exit / step limit);
* ``info["terminal"]``: the episodes that ended in an *absorbing* state, after which no more
  reward comes, as a learner must see it (by default collision and channel exit; see
  :data:`ABSORBING_EVENTS`). Arrival ends the episode but is not absorbing: the learned reward is a
  reward per state of an MDP without end (the transition matrix has no terminal state), so the
  learner bootstraps through arrival as through the step limit;
* ``info["arrived"]``, ``info["collided"]``, ``info["left_channel"]``: the events, ``(B,)`` bool;
* ``info["episodes"]``: a dict of arrays over the episodes that ended at this step (``index``,
  ``return``, ``length``, ``arrived``, ``collided``, ``left_channel``, ``truncated``).

This module knows nothing about learning; :mod:`shipstudy.agents.dqn` trains on any environment of this
shape (the tiny :class:`shipstudy.agents.corridor.Corridor` included).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from shipstudy import features_compiled, states
from shipstudy.agents.training_situations import Sampler
from shipstudy.geo import points_in_polygon
from shipstudy.sim import dynamics, routes, world as W, world_compiled
from shipstudy.sim.scenario import Scenario

ABSORBING_EVENTS = ("collided", "left_channel")
"""Events after which a learner sees no more reward (absorbing ends)."""

StepResult = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict]
"""``(obs, reward, terminated, truncated, info)`` of a batched step, arrays of ``B`` rows."""


# ---------------------------------------------------------------------------------------------
# Batched rewards (the gym environment's rewards, over arrays)
# ---------------------------------------------------------------------------------------------


@dataclass
class BatchStateReward:
    """A reward per discrete state plus the channel penalty, over ``B`` situations at once.

    The batched twin of :class:`shipstudy.sim.rewards.StateReward`: ``table[encode(obs)]`` for the
    state the continuous observation falls in (thesis §4.2.2, §3.3.4), and ``channel`` on leaving the channel.
    """

    table: np.ndarray
    """Reward per state ``(N_STATES,)``."""
    channel: float = -1.0
    """Added on leaving the channel (the thesis's out-of-channel penalty, §4.2.2)."""

    def __call__(self, obs: np.ndarray, events: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        """Components ``{"state", "channel"}``, each ``(B,)``, of observations ``(B, 4)``."""
        return {"state": np.asarray(self.table, float)[features_compiled.encode_fast(obs)],
                "channel": np.where(events["left_channel"], self.channel, 0.0)}


@dataclass
class BatchEventReward:
    """The gym environment's default reward (+1 arrival, -1 collision or channel exit), batched."""

    arrival: float = 1.0
    collision: float = -1.0
    channel: float = -1.0

    def __call__(self, obs: np.ndarray, events: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        return {"arrival": np.where(events["arrived"], self.arrival, 0.0),
                "collision": np.where(events["collided"], self.collision, 0.0),
                "channel": np.where(events["left_channel"], self.channel, 0.0)}


# ---------------------------------------------------------------------------------------------
# The batched ship environment
# ---------------------------------------------------------------------------------------------


class ShipVecEnv:
    """``B`` :class:`~shipstudy.sim.env.ShipNavigationEnv` situations stepped together, with auto-reset.

    Args:
        n_envs: ``B``.
        sampler: draws the scenario of each new episode from that environment's generator
            (e.g. :func:`shipstudy.agents.training_situations.encounter_sampler`).
        reward: batched reward ``reward(obs (B, 4), events) -> dict of (B,)`` (default
            :class:`BatchEventReward`).
        n_slots: most other ships in one scenario (padding slots are ignored).
        absorbing: events that are absorbing for a learner (``info["terminal"]``).
        navigation: what the features are measured against (as the gym env's, :mod:`shipstudy.sim.routes`).
        compiled: step through :mod:`shipstudy.sim.world_compiled` (False: the NumPy reference).

    Actions of :meth:`step` are the gym environment's: 0 port, 1 keep, 2 starboard (one rudder
    window); :meth:`step_rudder` sets rudder angles [deg] directly, as the gym env's ``step_rudder``.
    """

    n_actions = states.N_ACTIONS
    observation_size = 4
    obs_low = W.OBSERVATION_LOW
    obs_high = W.OBSERVATION_HIGH

    def __init__(self, n_envs: int, sampler: Sampler, reward=None, n_slots: int = 3,
                 absorbing: tuple[str, ...] = ABSORBING_EVENTS,
                 navigation: str | routes.Navigation = routes.DEFAULT, compiled: bool = True):
        self.n_envs = int(n_envs)
        self.compiled = bool(compiled)
        self.sampler = sampler
        self.reward_fn = reward if reward is not None else BatchEventReward()
        self.n_slots = int(n_slots)
        self.absorbing = tuple(absorbing)
        self.navigation = routes.navigation(navigation)
        self.world: W.World | None = None

    # --- resetting -----------------------------------------------------------------------
    def reset(self, seed: int | None = None) -> np.ndarray:
        """Start every environment on a scenario from its own generator; returns obs ``(B, 4)``.

        The generators are spawned from one :class:`numpy.random.SeedSequence` of ``seed``, so one
        seed gives the same scenarios in every environment, in order, on every run.
        """
        self.rngs = [np.random.default_rng(s) for s in np.random.SeedSequence(seed).spawn(self.n_envs)]
        return self.begin([self.sampler(rng) for rng in self.rngs])

    def begin(self, scenarios: list[Scenario]) -> np.ndarray:
        """Start environment ``i`` on ``scenarios[i]``, every one (``B`` scenarios); returns obs ``(B, 4)``.

        :meth:`reset` does it with scenarios drawn by the sampler; the evaluation
        (:mod:`shipstudy.evaluation.batched`) with a family's variants.
        """
        B, n = self.n_envs, self.n_slots
        if len(scenarios) != B:
            raise ValueError(f"{len(scenarios)} scenarios for {B} environments")
        self.world = W.make_world(np.zeros((B, 2)), 0.0, 0.0, np.zeros((B, 2)),
                                  others_pos=np.zeros((B, n, 2)), valid=np.zeros((B, n), bool))
        self.rudder_index = np.zeros(B, int)
        self.steps = np.zeros(B, int)
        self.max_steps = np.zeros(B, int)
        self.returns = np.zeros(B)
        self.channels: list[np.ndarray | None] = [None] * B
        self.channel_rows = world_compiled.Channels(B)
        self.scenarios: list[Scenario | None] = [None] * B
        for i, sc in enumerate(scenarios):
            self.start(i, sc)
        return self.observe()

    def start(self, i: int, sc: Scenario) -> None:
        """Put environment ``i`` at the start of scenario ``sc`` (as the gym env's ``reset``)."""
        if any(v.track is not None for v in sc.vessels):
            raise ValueError(f"scenario {sc.name!r} replays recorded vessels; the batched environment "
                             "moves other ships on straight lines only (use the gymnasium environment)")
        if len(sc.vessels) > self.n_slots:
            raise ValueError(f"scenario {sc.name!r} has {len(sc.vessels)} vessels, more than "
                             f"n_slots={self.n_slots}")
        w, k = self.world, len(sc.vessels)
        self.rudder_index[i] = states.rudder_window(sc.rudder)
        rudder = states.RUDDER_VALUES[self.rudder_index[i]]
        w.own_pos[i] = sc.agent.position
        w.own_heading[i] = sc.agent.heading
        w.own_speed[i] = sc.agent.speed
        w.own_rudder[i] = rudder
        w.own_yaw_rate[i] = dynamics.NOMOTO_K * rudder
        routed = self.navigation.routes and sc.route is not None
        W.set_route(w, i, sc.route if routed else sc.agent.destination[None])
        w.valid[i] = np.arange(self.n_slots) < k
        w.others_pos[i] = 0.0
        w.others_heading[i] = 0.0
        w.others_speed[i] = 0.0
        w.others_dest[i] = np.nan
        for j, v in enumerate(sc.vessels):
            w.others_pos[i, j] = v.position
            w.others_heading[i, j] = v.heading
            w.others_speed[i, j] = v.speed
            if v.destination is not None:
                w.others_dest[i, j] = v.destination
        self.steps[i] = 0
        w.clock[i] = 0
        self.returns[i] = 0.0
        self.max_steps[i] = sc.max_steps
        self.channels[i] = sc.channel
        self.channel_rows.set(i, sc.channel)
        self.scenarios[i] = sc

    # --- stepping ------------------------------------------------------------------------
    def step(self, actions, auto_reset: bool = True) -> StepResult:
        """Step every environment by a rudder-window action ``(B,)`` in {0, 1, 2}.

        With ``auto_reset=False`` ended environments are left as they are (and go on moving if
        stepped again) until :meth:`restart` starts them anew.
        """
        actions = np.asarray(actions)
        if actions.shape != (self.n_envs,) or actions.min() < 0 or actions.max() >= self.n_actions:
            raise ValueError(f"actions must be {self.n_envs} integers in 0..{self.n_actions - 1}")
        self.rudder_index = states.next_rudder_index(self.rudder_index, actions)
        return self._advance(states.RUDDER_VALUES[self.rudder_index], auto_reset)

    def step_rudder(self, rudder_deg, auto_reset: bool = True) -> StepResult:
        """Step every environment with rudder angles ``(B,)`` [deg, clipped to ±35] set directly."""
        rudder = np.clip(np.broadcast_to(np.asarray(rudder_deg, float), (self.n_envs,)),
                         -dynamics.RUDDER_LIMIT, dynamics.RUDDER_LIMIT)
        self.rudder_index = states.feature_windows(rudder, 0, 0, 0)[..., 0]
        return self._advance(rudder, auto_reset)

    def restart(self, index) -> np.ndarray:
        """Start the environments at ``index`` on new scenarios; returns their observations ``(k, 4)``."""
        index = np.asarray(index, int)
        for i in index:
            self.start(i, self.sampler(self.rngs[i]))
        return self.observe(index)

    def _advance(self, rudder: np.ndarray, auto_reset: bool = True) -> StepResult:
        if self.compiled:
            self.world = world_compiled.step(self.world, rudder)
            features, events, _ = world_compiled.observe_events(self.world, self.channel_rows,
                                                                self.navigation.channel_edges)
            obs = W.clip_observation(features)
        else:
            self.world = W.step(self.world, rudder)
            obs, events = self.observe(), self.events()
        self.steps += 1
        components = self.reward_fn(obs, events)
        reward = np.sum([np.asarray(c, float) for c in components.values()], axis=0)
        terminated = events["arrived"] | events["collided"] | events["left_channel"]
        truncated = (self.steps >= self.max_steps) & ~terminated
        terminal = np.zeros(self.n_envs, bool)
        for name in self.absorbing:
            terminal |= events[name]
        self.returns += reward
        info = {**events, "terminal": terminal, "reward_components": components,
                "final_observation": obs.copy()}
        done = np.flatnonzero(terminated | truncated)
        info["episodes"] = {"index": done, "return": self.returns[done].copy(),
                            "length": self.steps[done].copy(), "truncated": truncated[done],
                            **{k: v[done] for k, v in events.items()}}
        if auto_reset and len(done):
            obs = obs.copy()
            obs[done] = self.restart(done)
        return obs, reward, terminated, truncated, info

    # --- observations and events ------------------------------------------------------------
    def observe(self, index=None) -> np.ndarray:
        """The four features ``(B, 4)`` float32 (or of the environments at ``index``), clipped to the Box."""
        index = np.arange(self.n_envs) if index is None else np.asarray(index, int)
        w = self.world.take(index)
        if self.compiled:
            features = world_compiled.observe_events(w, self.channel_rows, self.navigation.channel_edges, index)[0]
            return W.clip_observation(features)
        if not self.navigation.channel_edges:
            return W.clip_observation(W.observe(w))
        obs = np.empty((len(index), self.observation_size))
        groups = _group_by_channel([self.channels[i] for i in index])
        in_channel = np.concatenate(list(groups.values())) if groups else np.zeros(0, int)
        open_water = np.setdiff1d(np.arange(len(index)), in_channel)
        if len(open_water):
            obs[open_water] = W.observe(w.take(open_water))
        for members in groups.values():  # the channel's edge in the trace, channel by channel
            obs[members] = W.observe(w.take(members), self.channels[index[members[0]]])
        return W.clip_observation(obs)

    def events(self) -> dict[str, np.ndarray]:
        """Arrival, collision and channel exit of every environment, ``(B,)`` bool each."""
        left = np.zeros(self.n_envs, bool)
        for members in _group_by_channel(self.channels).values():
            poly = self.channels[members[0]]
            left[members] = ~points_in_polygon(self.world.own_pos[members], poly)
        return {"arrived": W.arrived(self.world), "collided": W.collided(self.world),
                "left_channel": left}


class DecisionInterval:
    """The agent decides every ``k`` seconds: its action in the first second, ``hold`` in the others.

    As the DQN of Mnih et al. (2015) acts on every 4th frame, a decision here spans ``k`` one-second
    simulator steps: the rudder moves by at most one window per decision. The reward of a decision
    is the discounted sum ``r_0 + gamma r_1 + ... + gamma^(k-1) r_(k-1)`` of the seconds up to the
    episode's end, and ``info["discount"] = gamma ** seconds`` is the discount to the next decision
    (``gamma ** k``, or less seconds when the episode ended inside the interval), so the learner's
    return is exactly the one-second one. An episode that ends inside an interval ends the transition there; that
    environment is restarted when the interval is over (its ship goes on, unseen, until then).
    ``steps_per_action = k`` tells the learner to count its curves in simulator steps.

    Args:
        env: a :class:`ShipVecEnv` (anything with ``step(actions, auto_reset)`` and ``restart``).
        k: seconds per decision.
        gamma: discount per second.
        hold: the action of the other seconds (1 = keep the rudder window).
        action_reward: ``(n_actions,)`` added to a decision's reward for its action (a learned cost
            of moving the rudder); None adds nothing.
    """

    def __init__(self, env: ShipVecEnv, k: int, gamma: float, hold: int = states.KEEP,
                 action_reward: np.ndarray | None = None):
        self.env, self.k, self.gamma, self.hold = env, int(k), float(gamma), int(hold)
        self.action_reward = None if action_reward is None or not np.any(action_reward) else \
            np.asarray(action_reward, float)
        self.steps_per_action = self.k
        self.n_envs, self.n_actions = env.n_envs, env.n_actions
        self.observation_size, self.obs_low, self.obs_high = env.observation_size, env.obs_low, env.obs_high

    def reset(self, seed: int | None = None) -> np.ndarray:
        return self.env.reset(seed)

    def step(self, actions) -> StepResult:
        """One decision: ``actions`` ``(B,)`` in the first second, ``hold`` in the ``k - 1`` others."""
        B = self.n_envs
        total, discount = np.zeros(B), 1.0
        if self.action_reward is not None:
            total += self.action_reward[np.asarray(actions, np.int64)]
        ended = np.zeros(B, bool)
        flags = {k: np.zeros(B, bool) for k in ("terminated", "truncated", "terminal", "arrived",
                                                 "collided", "left_channel")}
        final = np.zeros((B, self.observation_size), np.float32)
        episodes, seconds = [], np.zeros(B)
        for j in range(self.k):
            a = actions if j == 0 else np.full(B, self.hold)
            obs, r, term, trunc, info = self.env.step(a, auto_reset=False)
            live = ~ended
            seconds += live
            total += np.where(live, discount * r, 0.0)
            discount *= self.gamma
            for name, x in (("terminated", term), ("truncated", trunc), ("terminal", info["terminal"]),
                            ("arrived", info["arrived"]), ("collided", info["collided"]),
                            ("left_channel", info["left_channel"])):
                flags[name] |= x & live
            now = (term | trunc) & live
            final[now] = obs[now]
            ep = info["episodes"]
            keep = live[ep["index"]]
            episodes.append({name: v[keep] for name, v in ep.items()})
            ended |= now
        final[~ended] = obs[~ended]
        done = np.flatnonzero(ended)
        obs = obs.copy()
        if len(done):
            obs[done] = self.env.restart(done)
        info = {"final_observation": final, "terminal": flags["terminal"], "discount": self.gamma ** seconds,
                "episodes": {name: np.concatenate([e[name] for e in episodes]) for name in episodes[0]},
                **{k: flags[k] for k in ("arrived", "collided", "left_channel")}}
        return obs, total, flags["terminated"], flags["truncated"], info


def _group_by_channel(channels: list) -> dict[int, np.ndarray]:
    """Indices of the environments sharing each channel polygon (by identity), open water left out."""
    groups: dict[int, list[int]] = {}
    for i, c in enumerate(channels):
        if c is not None:
            groups.setdefault(id(c), []).append(i)
    return {k: np.array(v) for k, v in groups.items()}
