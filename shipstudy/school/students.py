"""The students: look-ahead helmsmen steering by the hidden intent, each with a skill (thesis §3.1.1).

Every :data:`DECISION_INTERVAL_S` seconds a student considers the candidate rudder commands
:data:`CANDIDATES_DEG`, predicts for each where the ships will be over the student's look-ahead
horizon if the command were held for the first third of it and the rudder then put midships (a
change of heading; the same Nomoto dynamics as the simulator, the other ships on their courses,
batched over runs and candidates), and scores each prediction by the ground-truth reward
(:mod:`shipstudy.school.groundtruth`) of the features seen at 1/3, 2/3 and all of the horizon, plus a
penalty for nearing or leaving the channel edge (the exercise's rule, as the environment's
channel penalty). The command is drawn from a softmax over the scores. It reaches the rudder
after the student's reaction delay, and the rudder turns towards it at :data:`RUDDER_RATE_DEG_S`.

A :class:`Skill` sets how well a student does this:

* ``temperature``: decision noise of the softmax [reward units] (0: always the best candidate);
* ``reaction_delay_s``: time from decision to the rudder order taking effect [s];
* ``horizon_s``: how far ahead the student looks [s];
* ``lookout_m``: ships farther than this are not noticed [m] (a poor lookout reacts late);
* ``dcpa_bias`` and ``dcpa_noise``: misjudged distances: the perceived D_CPA is the true one
  times ``exp(dcpa_bias + dcpa_noise * N(0, 1))`` (a positive bias: ships seem to pass farther);
* ``side_error``: the chance, per decision and scaled by the danger level the student sees, of
  confusing port and starboard for :data:`CONFUSION_S` seconds (the mirror of the best choice).

An excellent student (:func:`best_student_skill`) is near-optimal for the ground-truth reward
within this look-ahead; a poor one turns late, or the wrong way, and passes close.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np
from numba import njit

from shipstudy import geo, numba_cache
from shipstudy.school import groundtruth
from shipstudy.school.perception import predicted_features
from shipstudy.school.route import edge_distance
from shipstudy.sim import dynamics, world as W, world_compiled

CANDIDATES_DEG = np.array([-25.0, -15.0, -8.0, -3.0, 0.0, 3.0, 8.0, 15.0, 25.0])
"""Candidate rudder commands [deg, positive to starboard]."""
RUDDER_RATE_DEG_S = 2.5
"""Largest rudder rate [deg/s] (steering gears turn 2.3-3 deg/s; 35 to -30 deg in 28 s)."""
DECISION_INTERVAL_S = 5
"""Time between a student's decisions [s]."""
PLAN_DT_S = 5.0
"""Time step of the look-ahead prediction [s]."""
N_LOOKS = 3
"""Times at which a prediction is scored: at 1/3, 2/3 and all of the horizon."""
MAX_HORIZON_S = 180.0
"""Longest look-ahead [s]."""
CHANNEL_WEIGHT = 1.0
"""Channel penalty at the edge [reward units]; it grows quadratically outside."""
CHANNEL_MARGIN_M = 200.0
"""The channel penalty starts this far inside the edge [m]."""
CHANNEL_PENALTY_CAP = 9.0
"""Largest channel penalty [reward units] (400 m outside)."""
CONFUSION_S = 30
"""Length of a spell of port-starboard confusion [s]."""


@dataclass(frozen=True)
class Skill:
    """How one student steers (see the module docstring)."""

    temperature: float = 1e-3
    """Softmax temperature of the decisions [reward units]."""
    reaction_delay_s: int = 2
    """Delay from decision to rudder order [s]."""
    horizon_s: float = 150.0
    """Look-ahead horizon [s], at most :data:`MAX_HORIZON_S`."""
    lookout_m: float = 20_000.0
    """Range [m] within which the student notices other ships."""
    dcpa_bias: float = 0.0
    """Log-ratio of perceived to true D_CPA (positive: overestimates the distance)."""
    dcpa_noise: float = 0.0
    """Standard deviation of the log perceived D_CPA, drawn anew at every decision."""
    side_error: float = 0.0
    """Chance per decision at full danger of a spell of port-starboard confusion."""


def best_student_skill() -> Skill:
    """The skill of an excellent student: nearly no noise, quick, far-sighted, good judge of distance."""
    return Skill(temperature=1e-4, reaction_delay_s=1, horizon_s=150.0, lookout_m=20_000.0,
                 dcpa_bias=0.0, dcpa_noise=0.0, side_error=0.0)


def sample_skill(rng: np.random.Generator, quality: float) -> Skill:
    """A student's skill from a quality in [0, 1] (1: excellent) with individual scatter.

    Args:
        rng: random stream.
        quality: the student's overall quality.
    """
    poor = 1.0 - float(np.clip(quality, 0.0, 1.0))
    return Skill(
        temperature=float(10 ** (-3.5 + 2.5 * poor + rng.normal(0.0, 0.2))),
        reaction_delay_s=int(round(1 + 20 * poor ** 1.5 + rng.uniform(0.0, 3.0))),
        horizon_s=float(np.clip(160.0 - 120.0 * poor + rng.normal(0.0, 10.0), 30.0, MAX_HORIZON_S)),
        lookout_m=float(np.clip(10 ** (4.3 - 1.1 * poor ** 1.5 + rng.normal(0.0, 0.1)),
                                1500.0, 20_000.0)),
        dcpa_bias=float(rng.normal(0.0, 0.05 + 0.4 * poor)),
        dcpa_noise=float(0.03 + 0.3 * poor),
        side_error=float(0.06 * poor ** 2),
    )


@dataclass
class SkillArrays:
    """The skills of a batch of students as arrays ``(B,)``, field by field."""

    temperature: np.ndarray
    reaction_delay_s: np.ndarray
    horizon_s: np.ndarray
    lookout_m: np.ndarray
    dcpa_bias: np.ndarray
    dcpa_noise: np.ndarray
    side_error: np.ndarray

    @classmethod
    def of(cls, skills: list[Skill]) -> "SkillArrays":
        return cls(**{f.name: np.array([getattr(s, f.name) for s in skills]) for f in fields(Skill)})

    def take(self, index) -> "SkillArrays":
        return SkillArrays(**{f.name: getattr(self, f.name)[index] for f in fields(self)})


def rate_limit(rudder: np.ndarray, command: np.ndarray, dt: float = 1.0) -> np.ndarray:
    """Rudder ``(B,)`` [deg] after turning towards ``command`` for ``dt`` s at the rudder rate."""
    step = RUDDER_RATE_DEG_S * dt
    return rudder + np.clip(command - rudder, -step, step)


def predict(world: W.World, n_steps: int, hold_steps: np.ndarray,
            dt: float = PLAN_DT_S) -> dict[str, np.ndarray]:
    """The own ship carrying out each candidate manoeuvre for ``n_steps`` steps of ``dt`` seconds.

    A manoeuvre is the candidate rudder command held for ``hold_steps`` steps, then midships:
    a change of heading of about ``K * command * hold`` (the Nomoto model's yaw integral). The
    rudder turns towards the order at the rudder rate (:func:`rate_limit`); heading and position
    follow the simulator's dynamics (:func:`shipstudy.sim.dynamics.nomoto_step`, ``advance``),
    their operations in their order, compiled (``tests/test_school.py`` checks the NumPy
    composition of those functions gives the same numbers, bit for bit).

    Args:
        world: ``B`` situations; n_steps: steps to predict; hold_steps: ``(B,)`` steps of the
            command before midships.

    Returns:
        Arrays over steps ``1..n_steps`` (axis 0): ``pos (K, B, C, 2)``, ``heading`` and
        ``rudder`` ``(K, B, C)``.
    """
    B, C = world.batch_size, len(CANDIDATES_DEG)
    out = {"pos": np.empty((n_steps, B, C, 2)), "heading": np.empty((n_steps, B, C)),
           "rudder": np.empty((n_steps, B, C))}
    _predict_steps(world.own_pos, world.own_heading, world.own_yaw_rate, world.own_rudder, world.own_speed,
                   np.asarray(hold_steps, np.int64), CANDIDATES_DEG, float(dt), float(np.exp(-dt / dynamics.NOMOTO_T)),
                   RUDDER_RATE_DEG_S * dt, out["pos"], out["heading"], out["rudder"])
    return out


@njit(cache=True)
def _predict_steps(pos0, heading0, yaw0, rudder0, speed, hold, candidates, dt, decay, rate, pos, heading, rudder):
    """:func:`predict` into ``pos``, ``heading``, ``rudder`` ``(K, B, C[, 2])``; ``rate`` = the rudder's
    turn in one step [deg], ``decay`` = ``exp(-dt / T)``."""
    for b in range(pos0.shape[0]):
        for c in range(candidates.shape[0]):
            x, y, h, yaw, r = pos0[b, 0], pos0[b, 1], heading0[b], yaw0[b], rudder0[b]
            for k in range(pos.shape[0]):
                order = candidates[c] if k < hold[b] else 0.0
                r = r + min(max(order - r, -rate), rate)  # rate_limit
                x, y, h, yaw = world_compiled.own_ship_step(x, y, h, yaw, r, speed[b], dt, decay)
                pos[k, b, c, 0], pos[k, b, c, 1], heading[k, b, c], rudder[k, b, c] = x, y, h, r


def others_at(world: W.World, tau: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The other ships ``tau`` seconds ahead, by the rule of :func:`shipstudy.sim.world.step`.

    A ship keeps its course and speed, or steers straight at its destination and stops there;
    both are straight lines, so one long step is exact (``tests/test_school.py`` checks it
    against stepping the world second by second).

    Args:
        world: ``B`` situations with ``n`` other ships.
        tau: ``(B, E)`` look-ahead times [s].

    Returns:
        ``(pos (B, E, n, 2), heading (B, E, n), speed (B, E, n))``.
    """
    has_dest = ~np.isnan(world.others_dest[..., 0])
    delta = np.where(has_dest[..., None], world.others_dest - world.others_pos, 0.0)
    dist = np.hypot(delta[..., 0], delta[..., 1])
    heading = np.where(has_dest & (dist > 1e-9), geo.bearing(delta[..., 0], delta[..., 1]),
                       world.others_heading)
    travel = world.others_speed[:, None, :] * tau[:, :, None]  # (B, E, n)
    arrive = has_dest[:, None, :] & (dist[:, None, :] <= travel)
    moved = (world.others_pos[:, None] + geo.heading_vector(heading, world.others_speed)[:, None]
             * tau[:, :, None, None])
    pos = np.where(arrive[..., None], np.nan_to_num(world.others_dest)[:, None], moved)
    shape = travel.shape
    return (pos, np.broadcast_to(heading[:, None, :], shape),
            np.where(arrive, 0.0, np.broadcast_to(world.others_speed[:, None, :], shape)))


def channel_penalty(points: np.ndarray, polygon: np.ndarray | None) -> np.ndarray:
    """Penalty ``(...)`` [reward units, <= 0] for positions ``(..., 2)`` near or beyond the edge."""
    if polygon is None:
        return np.zeros(points.shape[:-1])
    depth = np.clip(1.0 - edge_distance(points, polygon) / CHANNEL_MARGIN_M, 0.0, None)
    return -np.minimum(CHANNEL_WEIGHT * depth ** 2, CHANNEL_PENALTY_CAP)


def scores(world: W.World, skills: SkillArrays, channel: np.ndarray | None,
           misjudge: np.ndarray, perceived: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Score of every candidate command for every student, and the danger each one sees.

    Args:
        world: the ``B`` current situations (the destination angle is measured to each one's
            active waypoint, ``world.destination``).
        skills: the students' skills ``(B,)``.
        channel: channel polygon ``(m, 2)`` [m] of the channel penalty, or None.
        misjudge: ``(B,)`` standard normal draws of this decision's D_CPA misjudgement.
        perceived: channel polygon ``(m, 2)`` [m] whose edge enters the predicted D_CPA traces
            (the features the demonstrations and the agents see, :mod:`shipstudy.features`), or None.

    Returns:
        ``(score (B, C), danger (B,))``: the mean predicted reward of each candidate, and the
        danger level (:func:`shipstudy.school.groundtruth.danger_level`) of the perceived D_CPA at the
        first look with the rudder midships.
    """
    B, C, E = world.batch_size, len(CANDIDATES_DEG), N_LOOKS
    n_steps = int(np.ceil(skills.horizon_s.max() / PLAN_DT_S))
    looks = np.arange(1, E + 1) / E * skills.horizon_s[:, None] / PLAN_DT_S  # (B, E) in steps
    k = np.clip(np.rint(looks).astype(int), 1, n_steps)
    pred = predict(world, n_steps, hold_steps=k[:, 0])
    b = np.arange(B)
    own = (k[:, None, :] - 1, b[:, None, None], np.arange(C)[None, :, None])  # -> (B, C, E)
    pos, heading, rudder = pred["pos"][own], pred["heading"][own], pred["rudder"][own]
    o_pos, o_heading, o_speed = others_at(world, k * PLAN_DT_S)
    n = world.valid.shape[1]
    gap = world.others_pos - world.own_pos[:, None, :]
    noticed = world.valid & (np.hypot(gap[..., 0], gap[..., 1]) < skills.lookout_m[:, None])
    group = np.broadcast_to((b[:, None] * E + np.arange(E))[:, None, :], (B, C, E))
    feats = predicted_features(
        pos.reshape(-1, 2), heading.reshape(-1), np.repeat(world.own_speed, C * E),
        np.repeat(world.destination, C * E, axis=0), group.reshape(-1),
        o_pos.reshape(B * E, n, 2), o_heading.reshape(B * E, n), o_speed.reshape(B * E, n),
        np.repeat(noticed, E, axis=0), perceived,
    ).reshape(B, C, E, 3)
    dcpa = feats[..., 1] * np.exp(skills.dcpa_bias + skills.dcpa_noise * misjudge)[:, None, None]
    value = groundtruth.reward(rudder, feats[..., 0], dcpa, feats[..., 2])
    danger = groundtruth.danger_level(dcpa[:, int(np.argmin(np.abs(CANDIDATES_DEG))), 0])
    return (value + channel_penalty(pos, channel)).mean(axis=-1), danger


def choose(score: np.ndarray, temperature: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Candidate index per student ``(B,)`` drawn from ``softmax(score / temperature)``.

    Args:
        score: ``(B, C)`` candidate scores; temperature: ``(B,)``; u: ``(B,)`` uniforms in [0, 1).
    """
    z = (score - score.max(axis=1, keepdims=True)) / np.maximum(temperature, 1e-9)[:, None]
    p = np.exp(z)
    cdf = np.cumsum(p, axis=1) / p.sum(axis=1, keepdims=True)
    return np.minimum((cdf < u[:, None]).sum(axis=1), score.shape[1] - 1)


class Helm:
    """The rudder of ``B`` ships steered by students: decisions, reaction delay, rudder rate.

    Args:
        skills: the students' skills ``(B,)``.
        rng: random stream of the decisions (softmax draws and distance misjudgements).
        channel: channel polygon ``(m, 2)`` [m] of the channel penalty, or None.
        rudder: initial rudder ``(B,)`` [deg], also the initial command.
        perceived: channel polygon whose edge the students see in their D_CPA traces, or None
            (:func:`scores`).
    """

    def __init__(self, skills: SkillArrays, rng: np.random.Generator, channel: np.ndarray | None,
                 rudder: np.ndarray, perceived: np.ndarray | None = None):
        self.skills, self.rng, self.channel, self.perceived = skills, rng, channel, perceived
        self.rudder = np.asarray(rudder, float).copy()
        self.command = self.rudder.copy()
        self.delay = skills.reaction_delay_s.astype(int)
        self.orders = np.repeat(self.command[None, :], self.delay.max() + 1, axis=0)
        self.confused_until = np.full(len(self.rudder), -1)
        self.t = 0

    def decide(self, world: W.World, active: np.ndarray) -> None:
        """New commands for the students at indices ``active`` from their situations ``world``."""
        if len(active) == 0:
            return
        skills = self.skills.take(active)
        u, slip = self.rng.random((2, len(active)))
        misjudge = self.rng.standard_normal(len(active))
        score, danger = scores(world, skills, self.channel, misjudge, self.perceived)
        best = choose(score, skills.temperature, u)
        start = (slip < skills.side_error * danger) & (self.confused_until[active] < self.t)
        self.confused_until[active[start]] = self.t + CONFUSION_S
        confused = self.confused_until[active] >= self.t
        best = np.where(confused, len(CANDIDATES_DEG) - 1 - best, best)  # the mirror candidate
        self.command[active] = CANDIDATES_DEG[best]

    def step(self, t: int, world: W.World, active: np.ndarray | None = None) -> np.ndarray:
        """The rudder ``(B,)`` [deg] to hold over second ``t`` (deciding first when it is time)."""
        self.t = t
        if t % DECISION_INTERVAL_S == 0:
            active = np.arange(len(self.rudder)) if active is None else active
            self.decide(world if len(active) == len(self.rudder) else world.take(active), active)
        n = len(self.orders)
        self.orders[t % n] = self.command
        ordered = self.orders[(t - self.delay) % n, np.arange(len(self.rudder))]
        self.rudder = rate_limit(self.rudder, ordered)
        return self.rudder.copy()


class StudentController:
    """A student at the helm of the gymnasium environment (for the "expert" agent).

    ``control(env)`` reads ``env.unwrapped.world`` (and the scenario's channel) and returns the
    rudder angle [deg] to pass to ``env.unwrapped.step_rudder``; the student perceives what the
    environment's ``navigation`` says (the active waypoint, the channel's edge). A new episode (step 0) resets it.

    Args:
        skill: the student's skill (default :func:`best_student_skill`).
        rng: random stream or seed of the decisions.

    Example:
        ``ctrl = StudentController(best_student_skill(), 0); obs, _ = env.reset(seed=0)``, then
        ``env.unwrapped.step_rudder(ctrl.control(env))`` until the episode ends.
    """

    def __init__(self, skill: Skill | None = None, rng: np.random.Generator | int | None = None):
        self.skill = skill or best_student_skill()
        self.rng = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)
        self.helm: Helm | None = None
        self._last_step = -1

    def control(self, env) -> float:
        """The rudder [deg] for the environment's next step."""
        u = env.unwrapped
        if self.helm is None or u.steps == 0 or u.steps <= self._last_step:
            edges = u.scenario.channel if u.navigation.channel_edges else None
            self.helm = Helm(SkillArrays.of([self.skill]), self.rng, u.scenario.channel,
                             u.world.own_rudder, edges)
        self._last_step = u.steps
        return float(self.helm.step(u.steps, u.world)[0])


numba_cache.refresh_caches(globals(), numba_cache.fingerprint(world_compiled.STEP_FINGERPRINT,
                                                                          "school.students._predict_steps"))
