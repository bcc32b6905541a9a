"""The earlier DQN agent (Penttinen's): a hand-made reward, 15 rudder angles, in control only near other ships.

Before the thesis, an agent for the same simulator (Penttinen's) was trained by DQN on a reward
designed by hand; the thesis compares its IRL agent against it (§1, §3.3.1, §5.4). The thesis
describes it in a few lines: it "was piloted by the neural network only during critical
situations, where another vessel is close to the agent. An autopilot function guides, the rest
of the time, the agent towards its destination"; it "only considered the current distance to the
closest vessel and its relative angle of approach", so it "is blind to every other vessel"; its
15 actions set the rudder to ``-35 + 5 i`` degrees. It is rebuilt here from that description,
with every choice the description leaves open stated. :class:`PenttinenRules` says when the
network is in control and what it sees; two configurations of the same code are study agents:

=================  ===============  =========================================  ===============================
agent              rules            the network is in control while            it sees (of the closest ship)
=================  ===============  =========================================  ===============================
``penttinen``      :data:`THESIS`   the closest other ship is within           distance [m], relative bearing
                                    :data:`CONTROL_DISTANCE_M` (2 nautical     [deg]: the thesis's description
                                    miles)
``penttinen-cpa``  :data:`CPA`      a ship's closest point of approach is      distance, relative bearing,
                                    nearer than :data:`RISK_DCPA_M` within     relative course [deg]: stronger
                                    :data:`RISK_TCPA_S`, on our heading or     than the agent the thesis
                                    on the direct course home                  compared with (it looks ahead)
=================  ===============  =========================================  ===============================

* **Control** (:func:`in_control`): a heading autopilot (:func:`autopilot_rudder`) steers towards
  the destination; the network takes over while its trigger holds and hands back as soon as it
  no longer does: with :data:`THESIS`, the second no other ship is within the distance (no
  hysteresis: the take-over and the hand-back are the same test, so the network is in control
  exactly while a ship is close, as the thesis says); with :data:`CPA`, once no ship is a risk on
  either course, so the autopilot gets the ship back only when its course home is clear.
* **Why 2 nautical miles** (3704 m): a usual close-quarters distance at sea for ships of these
  speeds (the COLREGs fix no number). The own ship makes 18 kn (9.26 m/s), the others about 12 kn
  (6 m/s): head-on they close at 15.26 m/s, so 2 nm leave 4 minutes, time for a hard turn
  (steady rate 1.75 deg/s at 35 deg rudder, Nomoto K = 0.05 1/s, T = 30 s: 90 deg in under
  1.5 minutes) and about 1.5 km of sideways run before the meeting. The choice was made before
  any evaluation of the agent.
* **State** (:func:`observe`): columns of :func:`closest_ship_state` (distance [m], relative
  bearing [deg, positive to starboard], relative course = its heading minus ours [deg]), those
  that the rules' ``state`` names.
* **Actions**: 15 absolute rudder angles, ``-35 + 5 i`` degrees (:data:`RUDDER_ACTIONS`).
* **Reward** (:func:`reward_components`): the thesis does not describe Penttinen's reward, so the
  study's own design is used, the same for both rules; it may use whatever the
  simulator knows (the closest ship's distance and bearing, the destination angle, the events),
  not only what the network sees. Per second in control:

  - ``collision``: :data:`COLLISION_PENALTY` on a collision (the episode ends);
  - ``closing``: :data:`CLOSING_WEIGHT` times the change of the distance to the closest ship
    over the step, in units of the own ship's run per step (negative while closing in);
  - ``colregs``: :data:`COLREGS_PENALTY` for port rudder while the closest ship is a head-on or
    crossing-from-starboard one (relative bearing from -:data:`HEAD_ON_SECTOR_DEG` to
    :data:`ABAFT_BEAM_DEG`), where COLREGs rules 14-15 call for a turn to starboard;
  - ``course``: :data:`COURSE_WEIGHT` times ``|destination angle| / 180``, not to stray far;
  - ``cleared``: :data:`CLEARED_BONUS` when the network hands back (the agent's part ends).

For learning, an agent episode is one stretch in control: it ends (absorbing) on collision,
channel exit, arrival or the hand-back; seconds steered by the autopilot are not learned from.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from shipstudy import features
from shipstudy.agents.vecenv import ShipVecEnv
from shipstudy.geo import bearing, wrap_relative
from shipstudy.sim import dynamics, world as W

RUDDER_ACTIONS = -35.0 + 5.0 * np.arange(15)
"""The 15 absolute rudder angles of the earlier agent [deg, positive to starboard]: -35, -30, ..., 35."""
CONTROL_DISTANCE_M = 3704.0
"""Distance trigger: the network is in control while the closest other ship is at most this far
[m]: 2 nautical miles (why: the module docstring)."""
RISK_DCPA_M = 1000.0
"""CPA trigger: a ship is a risk when its distance at closest approach is below this [m] ..."""
RISK_TCPA_S = 900.0
"""... and the closest approach is ahead in time, within this [s] (the D_CPA feature's horizon)."""
DISTANCE_CAP_M = 8000.0
"""Distance of the state with no ship around, and upper end of its scaling [m]."""
STATE_NAMES = ("distance", "bearing", "course")
"""The columns of :func:`closest_ship_state`: distance [m], relative bearing [deg], relative course [deg]."""
STATE_LOW = np.array([0.0, -180.0, -180.0], np.float32)
"""Lower bounds of the columns of :data:`STATE_NAMES`."""
STATE_HIGH = np.array([DISTANCE_CAP_M, 180.0, 180.0], np.float32)
"""Upper bounds of the columns of :data:`STATE_NAMES`."""
TRIGGERS = ("distance", "cpa")
"""What puts the network in control (see :class:`PenttinenRules`)."""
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
"""Reward when the network hands back."""


@dataclass(frozen=True)
class PenttinenRules:
    """When the earlier agent's network is in control, and what it sees (see the module docstring).

    Recorded in the agent's artifact (:meth:`to_dict`); :data:`THESIS` and :data:`CPA` are the
    study's two configurations.
    """

    trigger: str = "distance"
    """``distance``: in control while the closest other ship is within ``control_distance_m``;
    ``cpa``: while a ship's CPA is nearer than ``risk_dcpa_m`` within ``risk_tcpa_s`` (:func:`risk`)."""
    state: tuple[str, ...] = ("distance", "bearing")
    """The closest ship's quantities the network sees, in this order (names of :data:`STATE_NAMES`)."""
    control_distance_m: float = CONTROL_DISTANCE_M
    """Distance of the ``distance`` trigger [m] (unused by ``cpa``)."""
    risk_dcpa_m: float = RISK_DCPA_M
    """CPA distance of the ``cpa`` trigger [m] (unused by ``distance``)."""
    risk_tcpa_s: float = RISK_TCPA_S
    """CPA time horizon of the ``cpa`` trigger [s] (unused by ``distance``)."""

    def __post_init__(self):
        object.__setattr__(self, "state", tuple(self.state))
        if self.trigger not in TRIGGERS:
            raise ValueError(f"PenttinenRules.trigger must be one of {', '.join(TRIGGERS)}, got {self.trigger!r}")
        unknown = [s for s in self.state if s not in STATE_NAMES]
        if unknown or not self.state or len(set(self.state)) != len(self.state):
            raise ValueError(f"PenttinenRules.state must name distinct quantities of {', '.join(STATE_NAMES)}, "
                             f"got {self.state!r}")

    @property
    def columns(self) -> list[int]:
        """Indices of the state's quantities in :func:`closest_ship_state`'s columns."""
        return [STATE_NAMES.index(s) for s in self.state]

    @property
    def observation_size(self) -> int:
        return len(self.state)

    @property
    def obs_low(self) -> np.ndarray:
        return STATE_LOW[self.columns]

    @property
    def obs_high(self) -> np.ndarray:
        return STATE_HIGH[self.columns]

    def to_dict(self) -> dict:
        return {**asdict(self), "state": list(self.state)}

    @classmethod
    def from_dict(cls, d: dict) -> PenttinenRules:
        """The rules of :meth:`to_dict`'s dict (as an artifact's parameters hold them)."""
        return cls(**d)


THESIS = PenttinenRules(trigger="distance", state=("distance", "bearing"))
"""The agent as the thesis describes it (``penttinen``)."""
CPA = PenttinenRules(trigger="cpa", state=("distance", "bearing", "course"))
"""The stronger variant: CPA look-ahead trigger, relative course seen (``penttinen-cpa``)."""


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


# --- what the agent sees, and when it is in control ----------------------------------------------

def closest_ship_state(world: W.World) -> np.ndarray:
    """The closest other ship ``(B, 3)`` float32: distance [m], relative bearing [deg], relative course [deg].

    With none: ``(DISTANCE_CAP_M, 0, 0)``. Angles in (-180, 180], positive to starboard; the
    relative course is its heading minus ours. The distance is capped at :data:`DISTANCE_CAP_M`.
    """
    rel = world.others_pos - world.own_pos[:, None, :]
    dist = np.where(world.valid, np.hypot(rel[..., 0], rel[..., 1]), np.inf)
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


def observe(world: W.World, rules: PenttinenRules) -> np.ndarray:
    """The network's observation ``(B, len(rules.state))`` float32: the columns of :func:`closest_ship_state`
    that ``rules.state`` names, in its order."""
    return closest_ship_state(world)[:, rules.columns]


def close_quarters(world: W.World, distance_m: float = CONTROL_DISTANCE_M) -> np.ndarray:
    """Whether another ship is at most ``distance_m`` [m] away ``(B,)``."""
    return W.closest_distance(world) <= distance_m


def risk(world: W.World, dcpa_m: float = RISK_DCPA_M, tcpa_s: float = RISK_TCPA_S) -> np.ndarray:
    """Whether any ship is a collision risk ``(B,)``: CPA nearer than ``dcpa_m`` within ``tcpa_s`` ahead.

    Checked on the own ship's heading and on the direct course to its destination.
    """
    if world.others_pos.shape[1] == 0:
        return np.zeros(world.batch_size, bool)
    direct = bearing(*(world.destination - world.own_pos).T)
    out = np.zeros(world.batch_size, bool)
    for heading in (world.own_heading, direct):
        dcpa, tcpa = features.cpa(world.own_pos[:, None, :], heading[:, None], world.own_speed[:, None],
                                  world.others_pos, world.others_heading, world.others_speed)
        out |= (world.valid & (dcpa < dcpa_m) & (tcpa >= 0.0) & (tcpa <= tcpa_s)).any(axis=1)
    return out


def in_control(world: W.World, rules: PenttinenRules) -> np.ndarray:
    """Whether the network steers the next second ``(B,)``: the rules' trigger holds
    (:func:`close_quarters` or :func:`risk`)."""
    if rules.trigger == "distance":
        return close_quarters(world, rules.control_distance_m)
    return risk(world, rules.risk_dcpa_m, rules.risk_tcpa_s)


# --- reward and rudder -----------------------------------------------------------------------------

def reward_components(state_before: np.ndarray, state_after: np.ndarray, rudder: np.ndarray,
                      dest_angle: np.ndarray, collided: np.ndarray, cleared: np.ndarray,
                      dt: float = dynamics.DT) -> dict[str, np.ndarray]:
    """The hand-made reward's named terms, each ``(B,)`` (see the module docstring).

    Args:
        state_before, state_after: :func:`closest_ship_state` before and after the step ``(B, 3)``
            (the whole measurement, whatever the network sees).
        rudder: rudder held over the step [deg] ``(B,)``.
        dest_angle: destination angle after the step [deg] ``(B,)``.
        collided, cleared: events after the step ``(B,)`` bool (``cleared``: the network handed back).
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


def choose_rudder(world: W.World, control: np.ndarray, actions: np.ndarray) -> np.ndarray:
    """Rudder ``(B,)`` [deg]: the network's angle ``RUDDER_ACTIONS[actions]`` where ``control``, the
    autopilot's elsewhere."""
    dest_angle = features.destination_angle(world.own_pos, world.own_heading, world.destination)
    auto = autopilot_rudder(dest_angle, world.own_yaw_rate)
    return np.where(control, RUDDER_ACTIONS[np.asarray(actions, int)], auto)


class PenttinenVecEnv:
    """Batched training environment of the earlier agent: the autopilot steers, the network only while its rules say.

    Wraps a :class:`~shipstudy.agents.vecenv.ShipVecEnv` (the same ships, scenarios and physics). For the
    learner (see :mod:`shipstudy.agents.dqn`) an episode is one stretch in control: ``terminated`` is
    true when the agent's part ends (collision, channel exit, arrival, hand-back), ``truncated`` at
    the voyage's step limit, and ``info["learn"]`` marks the environments the network steered this
    second. ``info["episodes"]`` reports whole voyages, for the learning curves.

    Args:
        env: the batched ship environment.
        rules: when the network is in control and what it sees (:data:`THESIS` or :data:`CPA`).
    """

    n_actions = len(RUDDER_ACTIONS)

    def __init__(self, env: ShipVecEnv, rules: PenttinenRules):
        self.env, self.rules = env, rules
        self.n_envs = env.n_envs
        self.observation_size = rules.observation_size
        self.obs_low, self.obs_high = rules.obs_low, rules.obs_high

    def reset(self, seed: int | None = None) -> np.ndarray:
        self.env.reset(seed)
        self.in_control = in_control(self.env.world, self.rules)
        return observe(self.env.world, self.rules)

    def step(self, actions):
        """One second: the network's rudder angles ``RUDDER_ACTIONS[actions]`` where in control,
        the autopilot's elsewhere."""
        env, control, rules = self.env, self.in_control, self.rules
        before = closest_ship_state(env.world)
        rudder = choose_rudder(env.world, control, actions)
        obs4, _, term, trunc, info = env.step_rudder(rudder, auto_reset=False)
        after = closest_ship_state(env.world)
        cleared = control & ~in_control(env.world, rules) & ~term
        parts = reward_components(before, after, rudder, obs4[:, 1], info["collided"], cleared)
        agent_end = control & (term | cleared)
        ended = np.flatnonzero(term | trunc)
        if len(ended):
            env.restart(ended)
        self.in_control = in_control(env.world, rules)
        info = {**info, "reward_components": parts, "learn": control, "terminal": agent_end,
                "final_observation": after[:, rules.columns]}
        return observe(env.world, rules), np.sum(list(parts.values()), axis=0), agent_end, control & trunc, info
