"""The ship simulator as a gymnasium environment, ``shipstudy/ShipNavigation-v0`` (thesis §3.2.1, §4.1.1, §4.2.2)."""

from __future__ import annotations

from typing import Any, Callable

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from shipstudy import features_compiled, states
from shipstudy.geo import points_in_polygon
from shipstudy.sim import dynamics, render as _render, routes, world as W, world_compiled
from shipstudy.sim.rewards import EventReward
from shipstudy.sim.scenario import Scenario, load, random_encounter


class ShipNavigationEnv(gym.Env):
    """Steer one ship to its destination among other ships, by rudder steps.

    ## Description
    The own ship sails at constant speed; its heading follows the rudder through a first-order
    Nomoto model (:mod:`shipstudy.sim.dynamics`). Other ships keep straight courses (or steer
    straight at their destinations). The agent is fully in control: no autopilot.

    ## Observation Space
    ``Box(4,)`` of float32, the thesis's four features (:mod:`shipstudy.features`):

    | index | feature           | unit | range        | sign               |
    |-------|-------------------|------|--------------|--------------------|
    | 0     | rudder angle      | deg  | -35 ... 35   | + starboard        |
    | 1     | destination angle | deg  | -180 ... 180 | + to starboard     |
    | 2     | D_CPA             | m    | 0 ... 4200   |                    |
    | 3     | max-D_CPA angle   | deg  | -20 ... 20   | + to starboard     |

    ``navigation`` (:mod:`shipstudy.sim.routes`) says what they are measured against: under
    ``"channel"`` (the default) the destination angle is measured to the active waypoint of the
    scenario's route and the channel's edge enters the D_CPA trace (:mod:`shipstudy.features`);
    under ``"thesis"`` to the destination, in a trace of ships alone; ``"routes"`` is the first
    without the second. Outside a channel and without a route all three are the same.

    ## Action Space
    ``Discrete(3)``: 0 = rudder one window to port, 1 = keep, 2 = one window to starboard, over
    the seven rudder windows -27, -15, -6, 0, 6, 15, 27 deg (instant transitions between them).

    ## Transition Dynamics
    ``T dr/dt + r = K delta``, ``dpsi/dt = r``, integrated exactly over 1 s steps with
    ``K = 0.05 1/s`` and ``T = 30 s``; position advances at the ship's speed.

    ## Reward
    Pluggable: ``reward(obs, events) -> dict`` of named components (:mod:`shipstudy.sim.rewards`),
    summed; the components are returned in ``info["reward_components"]``. Default
    :class:`~shipstudy.sim.rewards.EventReward`: +1 on arrival, -1 on collision, leaving the channel or
    running aground.

    ## Starting State
    The scenario's: ``reset(options={"scenario": path_or_dict_or_Scenario})``, else the one given
    at construction, else a random encounter drawn from ``self.np_random``
    (:func:`~shipstudy.sim.scenario.random_encounter`).

    ## Episode End
    Terminated on arrival (within 250 m of the destination, the route's last waypoint), on collision
    (another ship within 150 m), on leaving the channel polygon (a collision, as in the thesis) or on
    running aground (own ship on the scenario's land, :mod:`shipstudy.sim.land`; ``info["grounded"]``).
    Truncated after the scenario's ``max_steps``; registration also sets ``max_episode_steps``.

    ## Arguments
    ``gym.make("shipstudy/ShipNavigation-v0", scenario=None, reward=None, render_mode="rgb_array",
    navigation="channel", compiled=True)``; ``info["waypoint"]`` is the index of the active waypoint
    (1: the route's first). ``compiled`` steps the world by :mod:`shipstudy.sim.world_compiled`; False
    takes the NumPy reference (:mod:`shipstudy.sim.world`), with the same observations, rewards and
    events.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(self, scenario=None, reward: Callable[[np.ndarray, dict], dict] | None = None,
                 render_mode: str | None = None, n_vessels: int | None = None,
                 navigation: str | routes.Navigation = routes.DEFAULT, compiled: bool = True):
        self.observation_space = spaces.Box(low=W.OBSERVATION_LOW, high=W.OBSERVATION_HIGH, dtype=np.float32)
        self.action_space = spaces.Discrete(states.N_ACTIONS)
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']}")
        self.render_mode = render_mode
        self.default_scenario = None if scenario is None else load(scenario)
        self.reward_fn = reward if reward is not None else EventReward()
        self.n_vessels = n_vessels
        self.navigation = routes.navigation(navigation)
        self.compiled = bool(compiled)
        self._channels = world_compiled.Channels(1)
        self.scenario: Scenario | None = None
        self.world: W.World | None = None

    # --- gymnasium API -------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        given = (options or {}).get("scenario", self.default_scenario)
        self.scenario = load(given) if given is not None else random_encounter(
            self.np_random, self.n_vessels)
        sc = self.scenario
        self.rudder_index = states.rudder_window(sc.rudder)
        self.world = W.make_world(
            sc.agent.position, sc.agent.heading, sc.agent.speed, sc.agent.destination,
            others_pos=[v.position for v in sc.vessels] or None,
            others_heading=[v.heading for v in sc.vessels],
            others_speed=[v.speed for v in sc.vessels],
            others_dest=[v.destination if v.destination is not None else [np.nan, np.nan]
                         for v in sc.vessels] or None,
            own_rudder=states.RUDDER_VALUES[self.rudder_index],
            route=sc.route if (self.navigation.routes and sc.route is not None) else None,
            replay=replay_arrays(sc),
        )
        self.steps = 0
        self._tracks = [(self.world.own_pos[0].copy(), self.world.others_pos[0].copy())]
        self._channels.set(0, sc.channel)
        obs = self._observation()
        return obs, {"state": int(features_compiled.encode_fast(obs)), "scenario": sc.name,
                     "waypoint": int(self.world.active[0])}

    def step(self, action):
        if self.world is None:
            raise RuntimeError("call reset() before step()")
        if not self.action_space.contains(action):
            raise ValueError(f"invalid action {action!r}: expected 0 (port), 1 (keep) or 2 (starboard)")
        self.rudder_index = int(states.next_rudder_index(self.rudder_index, int(action)))
        return self._advance(states.RUDDER_VALUES[self.rudder_index])

    def step_rudder(self, rudder_deg: float):
        """Step with a rudder angle set directly [deg, ±35] instead of a rudder-window action.

        For controllers outside the thesis's action space (the students, the earlier agent's 15
        absolute rudder angles, an autopilot). The rudder window of the observation follows.
        """
        if self.world is None:
            raise RuntimeError("call reset() before step_rudder()")
        rudder = float(np.clip(rudder_deg, -dynamics.RUDDER_LIMIT, dynamics.RUDDER_LIMIT))
        self.rudder_index = states.rudder_window(rudder)
        return self._advance(rudder)

    def _advance(self, rudder: float):
        if self.compiled:
            self.world = world_compiled.step(self.world, rudder)
            features, flags, closest = world_compiled.observe_events(
                self.world, self._channels, self.navigation.channel_edges, land=self.scenario.land)
            obs = self._clip(features[0])
            events = {k: bool(v[0]) for k, v in flags.items()}
            closest = float(closest[0])
        else:
            self.world = W.step(self.world, rudder)
            obs, events = self._observation(), self.events()
            closest = float(W.closest_distance(self.world)[0])
        self.steps += 1
        self._tracks.append((self.world.own_pos[0].copy(), self.world.others_pos[0].copy()))
        components = self.reward_fn(obs, events)
        terminated = bool(events["arrived"] or events["collided"] or events["left_channel"] or events["grounded"])
        truncated = bool(self.steps >= self.scenario.max_steps and not terminated)
        info = {"reward_components": components, "state": int(features_compiled.encode_fast(obs)),
                "min_distance": closest, "step": self.steps, "waypoint": int(self.world.active[0]), **events}
        return obs, float(sum(components.values())), terminated, truncated, info

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        return _render.to_rgb_array(self.draw())

    def close(self):
        self.world = None

    # --- helpers -------------------------------------------------------------------------
    def events(self) -> dict[str, bool]:
        """Arrival, collision, channel exit and running aground of the current situation."""
        left = False
        if self.scenario.channel is not None:
            left = not bool(points_in_polygon(self.world.own_pos[0], self.scenario.channel))
        return {"arrived": bool(W.arrived(self.world)[0]), "collided": bool(W.collided(self.world)[0]),
                "left_channel": left, "grounded": bool(W.grounded(self.world, self.scenario.land)[0])}

    def _observation(self) -> np.ndarray:
        if self.compiled:
            features = world_compiled.observe_events(self.world, self._channels, self.navigation.channel_edges)[0]
            return self._clip(features[0])
        edges = self.scenario.channel if self.navigation.channel_edges else None
        return self._clip(W.observe(self.world, edges)[0])

    def _clip(self, features: np.ndarray) -> np.ndarray:
        return W.clip_observation(features)

    def draw(self, ax=None, scale: float = 3.0):
        """Draw the episode so far on ``ax`` (a new figure when None); returns the figure."""
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=(6, 6), dpi=80) if ax is None else ax.figure
        ax = ax or fig.add_subplot()
        own = np.array([t[0] for t in self._tracks])
        others = np.array([t[1] for t in self._tracks])
        _render.draw(ax, own, self.world.own_heading[0], others, self.world.others_heading[0],
                     W.final_destination(self.world)[0], self.scenario.channel, scale,
                     f"{self.scenario.name}: t = {self.steps} s")
        return fig


def replay_arrays(sc: Scenario):
    """The recordings of a scenario's replayed vessels, as :func:`shipstudy.sim.world.make_world`'s
    ``replay`` (``max_steps + 1`` seconds from each one's ``track_start``), or None without any."""
    if not any(v.track is not None for v in sc.vessels):
        return None
    n, T = len(sc.vessels), sc.max_steps + 1
    replayed = np.array([v.track is not None for v in sc.vessels])
    pos, course, speed = np.zeros((n, T, 2)), np.zeros((n, T)), np.zeros((n, T))
    for j, v in enumerate(sc.vessels):
        if v.track is not None:
            pos[j], course[j], speed[j] = v.replay(T)
    return replayed[None], pos[None], course[None], speed[None]


def rollout(env, policy: Callable[[np.ndarray], int], seed: int | None = None,
            options: dict | None = None, max_steps: int | None = None) -> dict:
    """Run one episode with ``policy(observation) -> action``; returns what happened.

    Returns:
        dict with ``observations`` ``(t+1, 4)``, ``actions`` ``(t,)``, ``rewards`` ``(t,)``,
        ``infos`` (list) and the final ``terminated`` / ``truncated`` flags.
    """
    obs, info = env.reset(seed=seed, options=options)
    observations, actions, rewards, infos = [obs], [], [], [info]
    terminated = truncated = False
    while not (terminated or truncated) and (max_steps is None or len(actions) < max_steps):
        action = policy(obs)
        obs, reward, terminated, truncated, info = env.step(action)
        observations.append(obs)
        actions.append(action)
        rewards.append(reward)
        infos.append(info)
    return {"observations": np.array(observations), "actions": np.array(actions),
            "rewards": np.array(rewards), "infos": infos, "terminated": terminated,
            "truncated": truncated}


def steer_to_destination(observation: np.ndarray) -> int:
    """A naive rule for demonstrations: put the rudder to the side of the destination, ignore traffic."""
    rudder, dest_angle = float(observation[0]), float(observation[1])
    target = float(np.clip(dest_angle, -27.0, 27.0))
    if target > rudder + 4.0:
        return states.STARBOARD
    if target < rudder - 4.0:
        return states.PORT
    return states.KEEP
