"""Every episode of a family sailed as one batch in the compiled world, recorded as one by one (thesis §5.3).

:func:`shipstudy.evaluation.runner.evaluate` sails a family's variants; one gymnasium episode at a
time, each second of each episode costs a Python round trip through the environment. Here the
``B`` variants start together in one :class:`shipstudy.agents.vecenv.ShipVecEnv` (the compiled
world, :mod:`shipstudy.sim.world_compiled`, whose steps equal the gymnasium environment's, tested), the
agent acts on the ``B`` observations at once (:meth:`shipstudy.agents.policies.Agent.batched`), and
each episode's :class:`~shipstudy.sim.episode.Episode` (track, ending, total reward) is cut from the
batch's snapshots where it ended: the same records as :func:`shipstudy.sim.episode.run_episode`
gives, bit for bit (``tests/test_evaluate.py``). An episode that has ended goes on moving unseen
until the longest has ended.

Who sails here: the agents that act on observations (``irl-dqn`` and the other DQNs, ``irl-tabular``,
``oracle``, ``bc``) and the earlier agent (``penttinen``, whose rules read the batch's world).
The school's expert acts one episode at a time (its students' look-ahead predicts nine manoeuvres
from each ship's own state), as do families whose ships replay recorded tracks (the batched world
moves other ships on straight lines only): :func:`can_sail` says which.
"""

from __future__ import annotations

import numpy as np

from shipstudy.agents.vecenv import BatchEventReward, ShipVecEnv
from shipstudy.sim import dynamics, routes, world as W
from shipstudy.sim.episode import Episode, Track, one_torch_thread
from shipstudy.sim.scenario import Scenario


def can_sail(agent, scenarios: list[Scenario]) -> bool:
    """Whether ``agent`` can sail ``scenarios`` as one batch (it acts batched; no ship replays a track)."""
    return (getattr(agent, "batched", lambda seeds: None)([0]) is not None and len(scenarios) > 0
            and not any(v.track is not None for sc in scenarios for v in sc.vessels))


def _snapshot(world: W.World) -> tuple:
    return (world.own_pos.copy(), world.own_heading.copy(), world.own_speed.copy(), world.own_rudder.copy(),
            world.others_pos.copy(), world.others_heading.copy(), world.others_speed.copy())


def _track(moments: list[tuple], i: int, steps: int, sc: Scenario, valid: np.ndarray,
           destination: np.ndarray) -> Track:
    """Row ``i``'s :class:`Track` over its ``steps`` seconds, from the batch's snapshots ``moments``
    (the scenario's own ships only, as the gymnasium environment holds them)."""
    k = len(sc.vessels)
    cols = [np.stack([m[c][i] for m in moments[:steps + 1]]) for c in range(7)]
    return Track(cols[0], cols[1], cols[2], cols[3], cols[4][:, :k], cols[5][:, :k], cols[6][:, :k],
                 valid[i, :k].copy(), destination[i].copy(), sc.channel, dynamics.DT)


def sail(agent, scenarios: list[Scenario], seeds: list[int]) -> list[Episode]:
    """Sail every scenario with ``agent``, all at once, each as :func:`shipstudy.sim.episode.run_episode`
    would in an environment reset with its seed (the agent's draws come from that seed).

    Args:
        agent: an agent whose :meth:`~shipstudy.agents.policies.Agent.batched` is not None.
        scenarios: ``B`` scenarios without replayed ships (:func:`can_sail`).
        seeds: ``B`` environment seeds.

    Returns:
        ``B`` episodes, in order.
    """
    B = len(scenarios)
    policy = agent.batched(list(seeds))
    policy.scenarios = list(scenarios)
    env = ShipVecEnv(B, None, BatchEventReward(), n_slots=max(1, max(len(sc.vessels) for sc in scenarios)),
                     navigation=getattr(agent, "navigation", routes.DEFAULT))
    obs = env.begin(list(scenarios))
    valid, destination = env.world.valid.copy(), W.final_destination(env.world).copy()
    moments = [_snapshot(env.world)]
    ends: dict[int, tuple] = {}
    totals, live = np.zeros(B), np.ones(B, bool)
    with one_torch_thread():
        while live.any():
            actions = policy.act(obs, env.world)
            if agent.discrete:
                obs, reward, terminated, truncated, info = env.step(np.asarray(actions, int), auto_reset=False)
            else:
                obs, reward, terminated, truncated, info = env.step_rudder(actions, auto_reset=False)
            totals[live] += reward[live]
            moments.append(_snapshot(env.world))
            for i in np.flatnonzero(live & (terminated | truncated)):
                ends[int(i)] = (int(env.steps[i]), bool(info["arrived"][i]), bool(info["collided"][i]),
                                bool(info["left_channel"][i]), bool(truncated[i]))
                live[i] = False
    return [Episode(_track(moments, i, ends[i][0], sc, valid, destination), sc.name, *ends[i][1:], float(totals[i]))
            for i, sc in enumerate(scenarios)]
