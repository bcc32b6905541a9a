"""A planning agent: the candidate manoeuvres re-planned every Δ seconds, chosen by a learned reward (``irl-mpc``).

A diagnostic beside the DQN (a receding-horizon planner, model-predictive control): every
``delta`` seconds it rolls out the library's manoeuvres (:func:`shipstudy.manoeuvres.library.manoeuvres`:
to every rudder window, held, back to midships) from the situation it is in, with the simulator's
own-ship dynamics and the other ships on straight lines at their present course and speed (what
the D_CPA feature assumes; it does not know where a replayed vessel will turn), values each by the
reward (:meth:`shipstudy.irl.feature_reward.FeatureReward.plan_values`) and takes the best plan's
first action (or draws one, with a ``temperature``). Where the planner steers safely by a reward
and the DQN trained on it does not, the fault is the learner's, not the reward's.

:func:`plan_action` is the planning step on any world; :class:`PlannerAgent` is the agent of the
evaluation (:mod:`shipstudy.agents.policies`' contract, acting on ``env.unwrapped``).
"""

from __future__ import annotations

import numpy as np

from shipstudy import features_compiled, states
from shipstudy.agents.policies import Agent, BatchPolicy
from shipstudy.irl.feature_reward import FeatureReward
from shipstudy.manoeuvres import library as lib, rollout
from shipstudy.manoeuvres.decisions import RunDecisions
from shipstudy.sim import routes, world as W

HORIZON_S = 120
"""How far the planner looks ahead [s]."""
HOLDS_S = (20, 60)
"""How long its manoeuvres hold their rudder window [s] (and the whole horizon)."""
GAMMA = 0.995
"""Discount per second of a plan's reward (the ship DQNs')."""


def _situation(world: W.World, i: int, horizon_s: int, channel: np.ndarray | None) -> RunDecisions:
    """Situation ``i`` of ``world`` as one decision, the other ships moved on straight lines."""
    t = np.arange(horizon_s + 1)[:, None, None]
    valid = world.valid[i]
    vel = np.stack([np.sin(np.radians(world.others_heading[i])), np.cos(np.radians(world.others_heading[i]))],
                   axis=-1) * world.others_speed[i][:, None]
    pos = world.others_pos[i][None] + vel[None] * t
    n_w = int(np.sum(~np.isnan(world.waypoints[i, :, 0])))
    return RunDecisions(
        run_id="plan", time=np.zeros(1, np.int64),
        own=np.array([[*world.own_pos[i], world.own_heading[i], world.own_yaw_rate[i], world.own_speed[i]]]),
        rudder=world.own_rudder[i: i + 1].copy(), active=np.array([world.active[i]], np.int64),
        actions=np.zeros((1, 0), np.int8), waypoints=np.ascontiguousarray(world.waypoints[i, :n_w]),
        others_pos=np.ascontiguousarray(pos[:, valid]), others_vel=np.ascontiguousarray(np.broadcast_to(
            vel[valid], (horizon_s + 1, int(valid.sum()), 2))), logged_rudder=np.zeros(0),
        channel=features_compiled.channel_array(channel))


def plan_action(reward: FeatureReward, world: W.World, i: int = 0, channel: np.ndarray | None = None,
                horizon_s: int = HORIZON_S, delta: int = 5, temperature: float = 0.0,
                rng: np.random.Generator | None = None) -> int:
    """The first action of the best (or a drawn) manoeuvre of situation ``i`` of ``world``.

    Args:
        reward: the reward plans are valued by.
        channel: the polygon whose edge enters the D_CPA trace (as the agent perceives), or None.
        temperature: 0 takes the best plan; above, a plan is drawn from ``softmax(value / temperature)``.
    """
    decision = _situation(world, i, horizon_s, channel)
    window = decision.rudder_window
    plans = lib.manoeuvres(window, horizon_s // delta, HOLDS_S, delta)
    features, _ = rollout.rollout(decision, plans, delta=delta)
    values = reward.plan_values(features.astype(float), lib.moves(plans, window), GAMMA, rollout.OBSERVE_EVERY_S,
                                delta)[0]
    if temperature > 0:
        p = np.exp((values - values.max()) / temperature)
        best = int((rng or np.random.default_rng()).choice(len(p), p=p / p.sum()))
    else:
        best = int(np.argmax(values))
    return int(plans[0, best, 0])


class PlannerAgent(Agent):
    """``irl-mpc``: :func:`plan_action` every ``delta`` seconds, the rudder window kept in between."""

    def __init__(self, reward: FeatureReward, name: str = "irl-mpc", delta: int = 5, horizon_s: int = HORIZON_S):
        self.reward, self.name, self.delta, self.horizon_s = reward, name, int(delta), int(horizon_s)
        self.t = 0

    def reset(self, env) -> None:
        self.t = 0

    def act(self, observation, env=None) -> int:
        decide = self.t % self.delta == 0
        self.t += 1
        if not decide:
            return states.KEEP
        u = env.unwrapped
        channel = u.scenario.channel if u.navigation.channel_edges else None
        return plan_action(self.reward, u.world, 0, channel, self.horizon_s, self.delta)

    def batched(self, seeds) -> BatchPolicy:
        """:func:`plan_action` in every episode of a batch (each row as :meth:`act` would, the same numbers)."""
        def decide(obs, world):
            edges = routes.navigation(self.navigation).channel_edges
            return np.array([plan_action(self.reward, world, i, policy.scenarios[i].channel if edges else None,
                                         self.horizon_s, self.delta) for i in range(len(obs))])

        policy = BatchPolicy(self, decide, self.delta)
        return policy
