"""The behaviour criterion: how an agent's D_CPA windows, sailed from the experts' situations, match the experts'.

A demonstrations-only measure of a learned reward (the issue's second criterion beside the held-out
likelihood, :mod:`shipstudy.irl.manoeuvre_reward`): from the profile's ``visitation_situations``
situations of the held-out runs (:class:`shipstudy.manoeuvres.situations.ExpertSituations`, seeded), an agent
sails :data:`HORIZON_S` seconds in the batched simulator; the share of its seconds in each of the
seven D_CPA windows (thesis §3.3.2) is compared with the share of the experts' logged seconds after
the same situations, by the total-variation distance ``0.5 sum |p - q|`` (0: the same, 1: disjoint).
An episode that ends in a collision or a channel exit holds its last features to the horizon (so a
collision counts as seconds at the lowest D_CPA). Also counted: collisions and channel exits.

Agents: a Q-network acting greedily every Δ seconds (:func:`q_policy`) or the planner of a reward
(:func:`planner_policy`, :mod:`shipstudy.agents.planner`), both ``act(env, alive) -> actions``.
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from shipstudy import config, school, states
from shipstudy.agents import planner, vecenv
from shipstudy.demos import demonstrations, logs
from shipstudy.manoeuvres.situations import ExpertSituations

HORIZON_S = 300
"""Seconds sailed from each situation."""
SEED = 2_024_005
"""Seed of the situations drawn (the same for every agent)."""
DELTA = 5
"""Seconds per decision."""

Policy = Callable[[vecenv.ShipVecEnv, np.ndarray], np.ndarray]
"""``act(env, alive) -> actions (B,)``: the agents' actions for the batched environment's situations."""


def dcpa_shares(features: np.ndarray) -> np.ndarray:
    """Share of the samples ``(..., 4)`` in each D_CPA window ``(7,)``."""
    window = states.feature_windows(0.0, 0.0, np.asarray(features)[..., 2].ravel(), 0.0)[..., 2]
    return np.bincount(window, minlength=len(states.DCPA_VALUES)) / max(window.size, 1)


def total_variation(p: np.ndarray, q: np.ndarray) -> float:
    return float(0.5 * np.abs(np.asarray(p) - np.asarray(q)).sum())


def held_out_situations(prof: config.Profile, n: int | None = None) -> tuple[ExpertSituations, list]:
    """The held-out runs' situations and the ``n`` drawn from them (seeded by :data:`SEED`; None:
    the profile's ``visitation_situations``)."""
    n = prof.visitation_situations if n is None else n
    demos, _ = demonstrations.load_or_build(prof, mirror=True, delta=DELTA)
    dataset = logs.load_dataset(school.ensure_dataset(prof), progress=False)
    runs = [dataset[str(r)] for r, held in zip(demos["run_ids"], demos["held_out"]) if held]
    situations = ExpertSituations(runs, prof.navigation, HORIZON_S, DELTA)
    return situations, situations.draw(np.random.default_rng(SEED), n)


def sail(policy: Policy, situations: ExpertSituations, drawn: list, navigation: str) -> dict[str, np.ndarray]:
    """The drawn situations sailed by ``policy``: ``features (N, HORIZON_S, 4)``, ``collided`` and
    ``left_channel`` ``(N,)``."""
    queue = iter([situations.scenario(r, i) for r, i in drawn])
    n = len(drawn)
    env = vecenv.ShipVecEnv(n, lambda _rng: next(queue), n_slots=situations.slots, navigation=navigation)
    env.reset(seed=SEED)
    env.world.own_yaw_rate[:] = [situations.yaw_rate(r, i) for r, i in drawn]
    out = np.zeros((n, situations.horizon_s, 4), np.float32)
    alive = np.ones(n, bool)
    flags = {"collided": np.zeros(n, bool), "left_channel": np.zeros(n, bool)}
    action = np.full(n, states.KEEP)
    for t in range(situations.horizon_s):
        if t % DELTA == 0:
            action = np.where(alive, policy(env, alive), states.KEEP)
        obs, _, term, trunc, info = env.step(action if t % DELTA == 0 else np.full(n, states.KEEP), auto_reset=False)
        out[alive, t] = obs[alive]
        for k in flags:
            flags[k] |= info[k] & alive
        ended = term | trunc
        absorbed = alive & (info["collided"] | info["left_channel"])
        out[absorbed, t:] = obs[absorbed][:, None]  # held to the horizon
        alive &= ~ended
    return {"features": out, **flags}


def q_policy(net) -> Policy:
    """A Q-network's greedy actions."""
    return lambda env, alive: net.greedy(env.observe())


def planner_policy(reward) -> Policy:
    """The planner of ``reward`` (:func:`shipstudy.agents.planner.plan_action`) in every living situation."""
    def act(env, alive):
        edges = env.navigation.channel_edges
        return np.array([planner.plan_action(reward, env.world, i, env.channels[i] if edges else None)
                         if alive[i] else states.KEEP for i in range(env.n_envs)])
    return act


def criterion(policy: Policy, prof: config.Profile | None = None, n: int | None = None) -> dict:
    """The agent's D_CPA-window shares against the experts' after the same held-out situations.

    Returns:
        ``{"gap": total variation, "agent": (7,), "experts": (7,), "collided": share, "left_channel": share}``.
    """
    prof = prof or config.profile()
    situations, drawn = held_out_situations(prof, n)
    sailed = sail(policy, situations, drawn, prof.navigation)
    agent = dcpa_shares(sailed["features"])
    experts = dcpa_shares(np.stack([situations.logged(r, i) for r, i in drawn]))
    return {"gap": total_variation(agent, experts), "agent": agent, "experts": experts,
            "collided": float(sailed["collided"].mean()), "left_channel": float(sailed["left_channel"].mean())}
