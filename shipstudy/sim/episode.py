"""One episode of an agent in the ship environment, recorded step by step (thesis §4.2.3, §5.3).

Every stage that sails an agent through :class:`shipstudy.sim.env.ShipNavigationEnv` does it
here, one way: the agents stage (to show its agents), the COLREGs judge and the scenario
evaluation (to measure them). An *agent* is any object with

* ``name`` (a string) and ``discrete`` (True: it returns a Discrete(3) rudder-window action;
  False: a rudder angle [deg, positive to starboard]);
* ``reset(env)``, called once at the start of every episode, after ``env.reset``;
* ``act(observation, env) -> action``, for an observation ``(4,)`` of the environment.

:func:`step` applies one action (``env.step`` or ``env.unwrapped.step_rudder``),
:func:`run_episode` plays an episode to its end and returns an :class:`Episode`: how it ended and
its :class:`Track`, the own ship's and the other ships' motion at every second. An agent that draws
random numbers takes them from :func:`episode_rng`, a stream fixed by the environment's seed.
This module knows nothing of the agents or of the evaluation that use it.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from shipstudy.geo import bearing
from shipstudy.sim import dynamics, routes, world as W
from shipstudy.sim.env import ShipNavigationEnv
from shipstudy.threads import torch_threads


@dataclass
class Track:
    """What happened in one episode, step by step (``T`` recorded moments, the start included)."""

    own_pos: np.ndarray
    """Own positions ``(T, 2)`` [m, local frame]."""
    own_heading: np.ndarray
    """Own headings ``(T,)`` [deg clockwise from north]."""
    own_speed: np.ndarray
    """Own speeds ``(T,)`` [m/s]."""
    rudder: np.ndarray
    """Rudder angle in effect at each moment ``(T,)`` [deg, positive to starboard]."""
    others_pos: np.ndarray
    """Other ships' positions ``(T, n, 2)`` [m]."""
    others_heading: np.ndarray
    """Other ships' headings ``(T, n)`` [deg]."""
    others_speed: np.ndarray
    """Other ships' speeds ``(T, n)`` [m/s]."""
    valid: np.ndarray
    """Which of the ``n`` slots hold a ship ``(n,)``."""
    destination: np.ndarray
    """Own destination ``(2,)`` [m]."""
    channel: np.ndarray | None = None
    """Channel polygon ``(m, 2)`` [m], or None in open water."""
    dt: float = 1.0
    """Time between moments [s]."""
    land: object | None = None
    """The scenario's land (:class:`shipstudy.sim.land.LandMask`), or None."""

    @property
    def duration_s(self) -> float:
        """Time from the first to the last moment [s]."""
        return (len(self.own_pos) - 1) * self.dt

    def until(self, step: int) -> "Track":
        """The track up to and including moment ``step``."""
        cut = slice(0, step + 1)
        return replace(self, own_pos=self.own_pos[cut], own_heading=self.own_heading[cut],
                       own_speed=self.own_speed[cut], rudder=self.rudder[cut],
                       others_pos=self.others_pos[cut], others_heading=self.others_heading[cut],
                       others_speed=self.others_speed[cut])


def track_from_positions(own_pos, others_pos=None, destination=None, rudder=None,
                         dt: float = 1.0, channel=None) -> Track:
    """A :class:`Track` from positions alone (hand-made tracks, logged runs).

    Headings and speeds are those of the step to the next moment (the last moment repeats the
    one before); a ship that does not move gets speed 0 and heading 0.

    Args:
        own_pos: ``(T, 2)`` [m]; others_pos: ``(T, n, 2)`` [m] or None.
        destination: ``(2,)`` [m], default the last own position.
        rudder: ``(T,)`` [deg], default zeros.
    """
    own_pos = np.asarray(own_pos, float)
    T = len(own_pos)
    others = np.zeros((T, 0, 2)) if others_pos is None else np.asarray(others_pos, float)

    def motion(pos):  # (T, ..., 2) -> headings (T, ...), speeds (T, ...)
        step_ = np.diff(pos, axis=0)
        step_ = np.concatenate([step_, step_[-1:]], axis=0) if T > 1 else np.zeros_like(pos)
        speed = np.hypot(step_[..., 0], step_[..., 1]) / dt
        return np.where(speed > 0, bearing(step_[..., 0], step_[..., 1]), 0.0), speed

    own_heading, own_speed = motion(own_pos)
    o_heading, o_speed = motion(others)
    return Track(own_pos, own_heading, own_speed,
                 np.zeros(T) if rudder is None else np.asarray(rudder, float), others, o_heading,
                 o_speed, np.ones(others.shape[1], bool),
                 own_pos[-1].copy() if destination is None else np.asarray(destination, float),
                 channel, dt)


@dataclass
class Episode:
    """A recorded episode: the track and how it ended."""

    track: Track
    scenario: str
    """The scenario's name."""
    reached: bool
    """Own ship came within the arrival distance of her destination."""
    collided: bool
    """Another ship came within the collision distance."""
    left_channel: bool
    """Own ship left the channel polygon."""
    truncated: bool
    """The scenario's step limit ended the episode."""
    total_reward: float = 0.0
    """Sum of the environment's rewards over the episode (undiscounted)."""
    grounded: bool = False
    """Own ship ran aground (on the scenario's land)."""

    @property
    def steps(self) -> int:
        """Environment steps (seconds) the episode lasted."""
        return len(self.track.own_pos) - 1


def episode_rng(env) -> np.random.Generator:
    """A random stream for an agent's own draws in one episode, fixed by the environment's seed.

    It is a child of ``env.np_random`` (``Generator.spawn``, which leaves the environment's own
    stream untouched), so an agent that draws (bc, expert) does the same in an episode reset with
    the same seed, whatever episodes it played before.
    """
    return env.unwrapped.np_random.spawn(1)[0]


def seeded_episode_rng(seed: int) -> np.random.Generator:
    """:func:`episode_rng` of an environment reset with ``seed`` (and no draw of its own since), without the
    environment: the same stream, for an agent sailing a batch of episodes (:mod:`shipstudy.evaluation.batched`)."""
    from gymnasium.utils import seeding

    return seeding.np_random(seed)[0].spawn(1)[0]


def step(env, agent, observation: np.ndarray):
    """One environment step by the agent: ``env.step(a)`` or ``env.unwrapped.step_rudder(deg)``.

    Returns:
        gymnasium's ``(observation, reward, terminated, truncated, info)``.
    """
    action = agent.act(observation, env)
    if agent.discrete:
        return env.step(int(action))
    return env.unwrapped.step_rudder(float(action))


def one_torch_thread():
    """Run with torch on one thread (if torch is in use), restoring its setting afterwards
    (:func:`shipstudy.threads.torch_threads`).

    Agents act on one observation at a time; for such tiny networks torch's thread pool only
    costs time (a hundredfold on a busy two-core machine).
    """
    return torch_threads(1)


def _snapshot(world) -> tuple:
    return (world.own_pos[0].copy(), float(world.own_heading[0]), float(world.own_speed[0]),
            float(world.own_rudder[0]), world.others_pos[0].copy(), world.others_heading[0].copy(),
            world.others_speed[0].copy())


def _track(moments: list[tuple], base: ShipNavigationEnv) -> Track:
    """The :class:`Track` of the snapshots taken during an episode of ``base``."""
    cols = list(zip(*moments))
    T, n = len(moments), base.world.others_pos.shape[1]
    return Track(np.array(cols[0]), np.array(cols[1]), np.array(cols[2]), np.array(cols[3]),
                 np.array(cols[4]).reshape(T, n, 2), np.array(cols[5]).reshape(T, n),
                 np.array(cols[6]).reshape(T, n), base.world.valid[0].copy(),
                 W.final_destination(base.world)[0].copy(), base.scenario.channel, dynamics.DT, base.scenario.land)


def run_episode(agent, scenario=None, seed: int = 0, env=None) -> Episode:
    """Sail one episode with ``agent`` until arrival, collision, channel exit, grounding or the step limit.

    Args:
        agent: an agent (see the module docstring).
        scenario: a :class:`~shipstudy.sim.scenario.Scenario`, a scenario mapping or YAML path;
            None: the environment's own (its default scenario, else a random encounter).
        seed: seeds ``env.reset`` (and so :func:`episode_rng`).
        env: the environment to sail in (by default a fresh :class:`ShipNavigationEnv` under the
            agent's ``navigation``, :mod:`shipstudy.sim.routes`; a gymnasium-wrapped one will do);
            it is left at the episode's end, for drawing.

    Returns:
        The :class:`Episode`.
    """
    env = ShipNavigationEnv(navigation=getattr(agent, "navigation", routes.DEFAULT)) if env is None else env
    base = env.unwrapped
    obs, _ = env.reset(seed=seed, options=None if scenario is None else {"scenario": scenario})
    agent.reset(env)
    moments = [_snapshot(base.world)]
    total, terminated, truncated, info = 0.0, False, False, {}
    with one_torch_thread():
        while not (terminated or truncated):
            obs, reward, terminated, truncated, info = step(env, agent, obs)
            total += reward
            moments.append(_snapshot(base.world))
    return Episode(_track(moments, base), base.scenario.name, bool(info.get("arrived", False)),
                   bool(info.get("collided", False)), bool(info.get("left_channel", False)),
                   bool(truncated), float(total), bool(info.get("grounded", False)))


def outcome(episode: Episode) -> str:
    """A few words on how an episode ended: collision, ran aground, left the channel, reached or time out."""
    if episode.collided:
        return "collision"
    if episode.grounded:
        return "ran aground"
    if episode.left_channel:
        return "left the channel"
    return "reached" if episode.reached else "time out"
