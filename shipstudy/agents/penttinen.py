"""The earlier DQN baseline: a hand-made reward, 15 rudder angles, in control only in risk situations (thesis §4.1.2).

Before the thesis, an agent for the same simulator (Penttinen's) was trained by DQN on a reward
designed by hand. The thesis compares its IRL agent against it. It is rebuilt here from the
thesis's description, with every choice stated:

* **Control**: a heading autopilot (:func:`autopilot_rudder`) steers towards the destination;
  the DQN takes over only while a ship is a *risk* (:func:`risk`): its closest point of approach
  is nearer than :data:`RISK_DCPA_M` within :data:`RISK_TCPA_S`, on the own ship's heading or on
  the direct course to the destination (so the autopilot gets the ship back only once its course
  home is clear).
* **State** (:func:`closest_ship_state`): the closest ship's distance [m], relative bearing
  [deg, positive to starboard] and relative course (its heading minus ours) [deg].
* **Actions**: 15 absolute rudder angles, ``-35 + 5 i`` degrees (:data:`RUDDER_ACTIONS`).
* **Reward** (:func:`reward_components`), per second in control:

  - ``collision``: :data:`COLLISION_PENALTY` on a collision (the episode ends);
  - ``closing``: :data:`CLOSING_WEIGHT` times the change of the distance to the closest ship
    over the step, in units of the own ship's run per step (negative while closing in);
  - ``colregs``: :data:`COLREGS_PENALTY` for port rudder while the closest ship is a head-on or
    crossing-from-starboard one (relative bearing from -:data:`HEAD_ON_SECTOR_DEG` to
    :data:`ABAFT_BEAM_DEG`), where COLREGs rules 14-15 call for a turn to starboard;
  - ``course``: :data:`COURSE_WEIGHT` times ``|destination angle| / 180``, not to stray far;
  - ``cleared``: :data:`CLEARED_BONUS` when the risk is over (the agent's part of the episode ends).

For learning, an agent episode is one risk situation: it ends (absorbing) on collision, channel
exit, arrival or when the risk clears; seconds steered by the autopilot are not learned from.
"""

from __future__ import annotations

import numpy as np

from shipstudy import features
from shipstudy.agents.vecenv import ShipVecEnv
from shipstudy.geo import bearing, wrap_relative
from shipstudy.sim import dynamics, world as W

RUDDER_ACTIONS = -35.0 + 5.0 * np.arange(15)
"""The 15 absolute rudder angles of the earlier agent [deg, positive to starboard]: -35, -30, ..., 35."""
RISK_DCPA_M = 1000.0
"""A ship is a risk when its distance at closest approach is below this [m] ..."""
RISK_TCPA_S = 900.0
"""... and the closest approach is ahead in time, within this [s] (the D_CPA feature's horizon)."""
DISTANCE_CAP_M = 8000.0
"""Distance of the state with no ship around, and upper end of its scaling [m]."""
AUTOPILOT_KP = 1.0
"""Autopilot proportional gain [deg rudder per deg of heading error]."""
AUTOPILOT_KD = 20.0
"""Autopilot derivative gain [deg rudder per deg/s of yaw rate]: with the Nomoto model
(K = 0.05 1/s, T = 30 s) the closed loop ``T s^2 + (1 + K Kd) s + K Kp`` has damping about 0.8."""
AUTOPILOT_LIMIT = 20.0
"""Largest autopilot rudder angle [deg]."""
COLLISION_PENALTY = -10.0
"""Reward on a collision."""
CLOSING_WEIGHT = 0.5
"""Weight of the closing-distance term (per own-ship run of one step)."""
COLREGS_PENALTY = -0.2
"""Reward per second of port rudder towards a head-on or starboard-crossing ship."""
HEAD_ON_SECTOR_DEG = 6.0
"""Half-width of the head-on sector on the port bow [deg] (the rest of the port side is left free)."""
ABAFT_BEAM_DEG = 112.5
"""Starboard relative bearings up to this are crossing from starboard (COLREGs' sidelight sector) [deg]."""
COURSE_WEIGHT = -0.1
"""Weight of the destination-angle term."""
CLEARED_BONUS = 1.0
"""Reward when the risk is over."""
OBS_LOW = np.array([0.0, -180.0, -180.0], np.float32)
"""Lower bounds of the state: distance [m], relative bearing [deg], relative course [deg]."""
OBS_HIGH = np.array([DISTANCE_CAP_M, 180.0, 180.0], np.float32)
"""Upper bounds of the state."""


def autopilot_rudder(dest_angle_deg, yaw_rate_deg_s, kp: float = AUTOPILOT_KP, kd: float = AUTOPILOT_KD,
                     limit: float = AUTOPILOT_LIMIT):
    """Heading autopilot: P-D control of the heading error towards the destination.

    ``rudder = clip(kp * destination_angle - kd * yaw_rate, -limit, limit)``.

    Args:
        dest_angle_deg: destination angle [deg, positive to starboard], any shape.
        yaw_rate_deg_s: yaw rate [deg/s, positive clockwise], same shape.

    Returns:
        Rudder angle [deg, positive to starboard], same shape.
    """
    return np.clip(kp * np.asarray(dest_angle_deg, float) - kd * np.asarray(yaw_rate_deg_s, float), -limit, limit)


def _relative(world: W.World):
    """Offsets ``(B, n, 2)`` [m] from the own ship to the others and their distances ``(B, n)`` (inf for padding)."""
    rel = world.others_pos - world.own_pos[:, None, :]
    dist = np.where(world.valid, np.hypot(rel[..., 0], rel[..., 1]), np.inf)
    return rel, dist


def closest_ship_state(world: W.World) -> np.ndarray:
    """The baseline's state ``(B, 3)`` float32: distance [m], relative bearing [deg], relative course [deg].

    Of the closest other ship; with none: ``(DISTANCE_CAP_M, 0, 0)``. Angles in (-180, 180],
    positive to starboard. The distance is capped at :data:`DISTANCE_CAP_M`.
    """
    rel, dist = _relative(world)
    B = world.batch_size
    out = np.tile(np.array([DISTANCE_CAP_M, 0.0, 0.0]), (B, 1))
    if dist.shape[1] == 0:
        return out.astype(np.float32)
    j = np.argmin(dist, axis=1)
    rows = np.arange(B)
    some = np.isfinite(dist[rows, j])
    out[some, 0] = np.minimum(dist[rows, j][some], DISTANCE_CAP_M)
    out[some, 1] = wrap_relative(bearing(rel[rows, j, 0], rel[rows, j, 1]) - world.own_heading)[some]
    out[some, 2] = wrap_relative(world.others_heading[rows, j] - world.own_heading)[some]
    return out.astype(np.float32)


def risk(world: W.World) -> np.ndarray:
    """Whether any ship is a collision risk ``(B,)``: CPA nearer than 1000 m within 900 s ahead.

    Checked on the own ship's heading and on the direct course to its destination.
    """
    if world.others_pos.shape[1] == 0:
        return np.zeros(world.batch_size, bool)
    direct = bearing(*(world.destination - world.own_pos).T)
    out = np.zeros(world.batch_size, bool)
    for heading in (world.own_heading, direct):
        dcpa, tcpa = features.cpa(world.own_pos[:, None, :], heading[:, None], world.own_speed[:, None],
                                  world.others_pos, world.others_heading, world.others_speed)
        out |= (world.valid & (dcpa < RISK_DCPA_M) & (tcpa >= 0.0) & (tcpa <= RISK_TCPA_S)).any(axis=1)
    return out


def reward_components(state_before: np.ndarray, state_after: np.ndarray, rudder: np.ndarray,
                      dest_angle: np.ndarray, collided: np.ndarray, cleared: np.ndarray,
                      dt: float = dynamics.DT) -> dict[str, np.ndarray]:
    """The hand-made reward's named terms, each ``(B,)`` (see the module docstring).

    Args:
        state_before, state_after: :func:`closest_ship_state` before and after the step ``(B, 3)``.
        rudder: rudder held over the step [deg] ``(B,)``.
        dest_angle: destination angle after the step [deg] ``(B,)``.
        collided, cleared: events after the step ``(B,)`` bool.
    """
    opening = (state_after[:, 0] - state_before[:, 0]) / (dynamics.OWN_SPEED * dt)
    rel_bearing = state_before[:, 1]
    give_way = (rel_bearing >= -HEAD_ON_SECTOR_DEG) & (rel_bearing <= ABAFT_BEAM_DEG)
    return {
        "collision": np.where(collided, COLLISION_PENALTY, 0.0),
        "closing": CLOSING_WEIGHT * np.clip(opening, -2.0, 2.0),
        "colregs": np.where(give_way & (rudder < 0.0), COLREGS_PENALTY, 0.0),
        "course": COURSE_WEIGHT * np.abs(dest_angle) / 180.0,
        "cleared": np.where(cleared, CLEARED_BONUS, 0.0),
    }


def choose_rudder(world: W.World, in_control: np.ndarray, actions: np.ndarray) -> np.ndarray:
    """Rudder ``(B,)`` [deg]: the agent's angle where it is in control, the autopilot's elsewhere."""
    dest_angle = features.destination_angle(world.own_pos, world.own_heading, world.destination)
    auto = autopilot_rudder(dest_angle, world.own_yaw_rate)
    return np.where(in_control, RUDDER_ACTIONS[np.asarray(actions, int)], auto)


class PenttinenVecEnv:
    """Batched training environment of the baseline: the autopilot steers, the agent only in risk.

    Wraps a :class:`~shipstudy.agents.vecenv.ShipVecEnv` (the same ships, scenarios and physics). For the
    learner (see :mod:`shipstudy.agents.dqn`) an episode is one risk situation: ``terminated`` is true
    when the agent's part ends (collision, channel exit, arrival, risk cleared), ``truncated`` at
    the voyage's step limit, and ``info["learn"]`` marks the environments the agent steered this
    second. ``info["episodes"]`` reports whole voyages, for the learning curves.
    """

    n_actions = len(RUDDER_ACTIONS)
    observation_size = 3
    obs_low, obs_high = OBS_LOW, OBS_HIGH

    def __init__(self, env: ShipVecEnv):
        self.env = env
        self.n_envs = env.n_envs

    def reset(self, seed: int | None = None) -> np.ndarray:
        self.env.reset(seed)
        self.in_control = risk(self.env.world)
        return closest_ship_state(self.env.world)

    def step(self, actions):
        """One second: the agent's rudder angles ``RUDDER_ACTIONS[actions]`` where in control,
        the autopilot's elsewhere."""
        env, control = self.env, self.in_control
        before = closest_ship_state(env.world)
        rudder = choose_rudder(env.world, control, actions)
        obs4, _, term, trunc, info = env.step_rudder(rudder, auto_reset=False)
        after = closest_ship_state(env.world)
        still = risk(env.world)
        cleared = control & ~still & ~term
        parts = reward_components(before, after, rudder, obs4[:, 1], info["collided"], cleared)
        agent_end = control & (term | cleared)
        ended = np.flatnonzero(term | trunc)
        if len(ended):
            env.restart(ended)
        obs = closest_ship_state(env.world)
        self.in_control = risk(env.world)
        info = {**info, "reward_components": parts, "learn": control, "terminal": agent_end,
                "final_observation": after}
        return obs, np.sum(list(parts.values()), axis=0), agent_end, control & trunc, info
