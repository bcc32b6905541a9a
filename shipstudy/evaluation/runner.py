"""Agents sailed on the seeded variants of scenario families, and measured (thesis §5.3, §5.4).

:func:`evaluate` sails one agent on variants ``0 .. n-1`` of one family
(:mod:`shipstudy.evaluation.families`), each as in a fresh environment seeded by :func:`env_seed`
(:func:`shipstudy.sim.episode.run_episode`; all at once in the compiled world where the agent acts on a
batch, :mod:`shipstudy.evaluation.batched`, with the same records), and keeps every episode's record
(:func:`shipstudy.evaluation.metrics.episode_record`) with their aggregates
(:func:`shipstudy.evaluation.stats.aggregate`). :func:`evaluate_all` does it for every agent and
family, in worker processes if asked; the results do not depend on how many.

Agents given by name come from :mod:`shipstudy.agents.registry` (imported only when needed, by
:func:`load_agent`, so that an evaluation of agent objects never loads torch); any object with
``name``, ``discrete``, ``reset(env)`` and ``act(observation, env)`` will do.
"""

from __future__ import annotations

import copy
import zlib
from pathlib import Path

import numpy as np

from shipstudy import config
from shipstudy.errors import InputError
from shipstudy.evaluation import families
from shipstudy.evaluation.metrics import episode_record
from shipstudy.evaluation.stats import aggregate
from shipstudy.progress import progress_bar
from shipstudy.sim.episode import Episode, run_episode


def load_agent(name: str, prof: config.Profile | None = None, train_if_missing: bool = True):
    """The agent called ``name`` from :mod:`shipstudy.agents.registry`, trained or loaded on demand.

    Raises:
        InputError: unknown name, or (with ``train_if_missing=False``) no up-to-date artifact of
            the agent.
    """
    from shipstudy.agents import registry

    return registry.load(name, prof, train_if_missing=train_if_missing)


def env_seed(seed: int, index: int, family: str) -> int:
    """The environment seed of episode ``index`` of ``family`` under the evaluation ``seed``."""
    return int(np.random.SeedSequence([int(seed), int(index), zlib.crc32(family.encode())])
               .generate_state(1)[0])


def sail_variant(agent, family, index: int, seed: int) -> Episode:
    """Variant ``index`` of ``family`` (a :class:`~shipstudy.evaluation.families.Family` or name) under
    ``seed``, sailed by ``agent`` in an environment seeded by :func:`env_seed`."""
    family = families.load(family)
    return run_episode(agent, family.variant(index, seed), env_seed(seed, index, family.name))


def completed_run(agents, family, seed: int, tries: int = 10) -> tuple[Episode, str, int] | None:
    """The first variant of ``family`` (``0 .. tries-1``) that one of ``agents`` completes (reached,
    no collision, never left the channel), the agents tried in order on each variant in turn.

    Returns:
        ``(episode, agent name, variant index)``, or None when none of them completes any.
    """
    from shipstudy.evaluation.metrics import episode_record, success

    family = families.load(family)
    for agent in agents:
        for i in range(tries):
            run = sail_variant(agent, family, i, seed)
            if success(episode_record(run, i)):
                return run, agent.name, i
    return None


def sail_all(agent, family, n: int, seed: int, batched: bool = True, progress: bool = False) -> list[Episode]:
    """Variants ``0 .. n-1`` of ``family`` under ``seed``, sailed by ``agent``: as one batch in the
    compiled world when the agent and the family allow it (:mod:`shipstudy.evaluation.batched`, the same
    episodes bit for bit), else one by one (:func:`sail_variant`)."""
    from shipstudy.evaluation import batched as batch

    family = families.load(family)
    scenarios = [family.variant(i, seed) for i in range(n)]
    if batched and batch.can_sail(agent, scenarios):
        return batch.sail(agent, scenarios, [env_seed(seed, i, family.name) for i in range(n)])
    return [run_episode(agent, sc, env_seed(seed, i, family.name))
            for i, sc in enumerate(progress_bar(scenarios, desc=f"{agent.name} on {family.name}", progress=progress,
                                        leave=False))]


def evaluate(agent, scenario, episodes: int | None = None, seed: int | None = None,
             prof: config.Profile | None = None, progress: bool = True, batched: bool = True) -> dict:
    """Run ``agent`` on variants ``0 .. episodes-1`` of a family (or a scenario file) and measure them.

    Args:
        agent: an agent (see the module docstring).
        scenario: a family name, a family or scenario YAML path, or a :class:`families.Family`.
        episodes: how many; default the profile's ``eval_episodes`` times the family's
            ``episode_fraction``.
        seed: draws the variants and seeds the environment and the bootstrap; default the
            profile's seed.
        batched: sail the episodes as one batch where the agent and family allow it (:func:`sail_all`;
            the same records); False: one gymnasium episode at a time.

    Returns:
        ``{"agent", "family", "source", "seed", "vessels", "episodes": [record, ...],
        "aggregates": {...}}`` (``vessels``: ships other than own in the family's base scenario;
        records: :func:`~shipstudy.evaluation.metrics.episode_record`; aggregates:
        :func:`~shipstudy.evaluation.stats.aggregate`).
    """
    prof = prof or config.profile()
    family = families.load(scenario)
    n = family.n_episodes(prof.eval_episodes) if episodes is None else int(episodes)
    if n < 1:
        raise InputError(f"--episodes must be at least 1, got {n}")
    seed = prof.seed if seed is None else int(seed)
    records = [episode_record(run, i) for i, run in enumerate(sail_all(agent, family, n, seed, batched, progress))]
    return {"agent": agent.name, "family": family.name, "source": family.source, "seed": seed,
            "vessels": len(family.base.vessels), "episodes": records,
            "aggregates": aggregate(records, seed)}


def evaluate_all(agent_names, family_names=None, episodes: int | None = None,
                 seed: int | None = None, prof: config.Profile | None = None,
                 progress: bool = True, workers: int = 1, reuse: bool = True) -> list[dict]:
    """:func:`evaluate` every agent on every family (default: all shipped families).

    An agent given by name is loaded once, here (trained first if missing, ``workers`` at a
    time), and each family is sailed by a fresh copy of it, so that a family's numbers do not
    depend on which families came before (the shipped agents that draw, bc and expert, take their
    stream from each episode's environment seed, but an agent object passed in may carry state
    from episode to episode). Loading once matters: a load re-plans the agent's artifact, and for
    the agents on the selected reward (``irl-dqn``, ``irl-tabular``) that re-runs the reward
    selection (:func:`shipstudy.irl.sweep.selected_settings`: every candidate fit read again and
    scored, tens of seconds), which a load per family repeated 16 times in the full comparison.

    Args:
        agent_names: agent names (see :func:`load_agent`) or agent objects.
        workers: the (agent, family) evaluations are the tasks of
            :func:`shipstudy.parallel.map_tasks` on that many Dask worker processes (or on the
            cluster at ``$SHIPSTUDY_SCHEDULER``), each sent its agent (tens of kB); the results
            are the same as with one. With an agent object among the agents, every evaluation
            runs in this process, in order, with that object itself.
        reuse: take an evaluation already made in this process with the same arguments (a named
            agent with the same artifact record, the same family file, episodes, seed and profile)
            instead of sailing it again (False: always sail).

    Returns:
        One result per (agent, family), agents outer, in the order given.
    """
    from shipstudy import parallel

    prof = prof or config.profile()
    family_list = [families.load(f) for f in (family_names or families.names())]
    named = [a for a in agent_names if isinstance(a, str)]
    if workers > 1 and len(named) > 1:  # train what is missing, in parallel, before any evaluation
        from shipstudy.agents import registry

        registry.build_all(named, prof, workers=workers, progress=progress)
    loaded = {a: load_agent(a, prof) for a in dict.fromkeys(named)}  # (and check every name) here, once
    # A family read from a file travels as its path (a family of replayed vessels carries megabytes
    # of recorded tracks), and is read again where the job runs.
    specs = [f.source if Path(f.source).is_file() else f for f in family_list]
    pairs = [(a, spec) for a in agent_names for spec in specs]
    keys = _done_keys(pairs, episodes, seed, prof) if reuse else [None] * len(pairs)
    todo = [i for i, key in enumerate(keys) if key is None or key not in _DONE]
    jobs = [(loaded[a], spec, episodes, seed, prof, True) if isinstance(a, str)
            else (a, spec, episodes, seed, prof, False) for a, spec in (pairs[i] for i in todo)]
    fresh = dict(zip(todo, parallel.map_tasks(
        lambda job: _evaluate_job(*job), jobs, workers if len(named) == len(agent_names) else 0,
        desc="evaluations", progress=progress,
        label=lambda job: f"{getattr(job[0], 'name', job[0])} on {_family_name(job[1])}")))
    for i, result in fresh.items():
        if keys[i] is not None:
            _DONE[keys[i]] = copy.deepcopy(result)  # the caller may change what it is given
    return [fresh[i] if i in fresh else copy.deepcopy(_DONE[keys[i]]) for i in range(len(pairs))]


_DONE: dict[tuple, dict] = {}
"""The evaluations of agents given by name already made in this process, by :func:`_done_keys`
(notebook 06 sails ``irl-dqn`` and ``expert`` on every family twice with the same arguments: in
the comparison of navigation modes, and in the table of all agents)."""


def _done_keys(pairs, episodes, seed, prof: config.Profile) -> list[tuple | None]:
    """What determines the evaluation of each ``(agent, family)``: a named agent's artifact record
    (its parameters and code fingerprint), the family file's bytes, the episodes, the seed and the
    profile; None (not memoised) for an agent object, an agent with no artifact yet, or a family
    made in memory. Each record and family file is read once."""
    import hashlib

    from shipstudy.agents import registry

    def made(agent):  # what the agent was made from
        if not isinstance(agent, str):
            return None
        if agent == "expert":
            return agent.encode()
        record = registry.artifact_path(agent, prof).with_suffix(".json")
        return record.read_bytes() if record.exists() else None

    agents = {a: made(a) for a, _ in pairs if isinstance(a, str)}
    files = {str(s): Path(s).read_bytes() for _, s in pairs if not isinstance(s, families.Family)}
    keys = []
    for agent, spec in pairs:
        basis = agents.get(agent) if isinstance(agent, str) else None
        if basis is None or isinstance(spec, families.Family):
            keys.append(None)
            continue
        digest = hashlib.sha256(basis + b"\0" + files[str(spec)]).hexdigest()
        keys.append((agent, str(spec), episodes, seed, repr(prof), digest))
    return keys


def _family_name(spec) -> str:
    return spec.name if isinstance(spec, families.Family) else Path(spec).stem


def _evaluate_job(agent, family, episodes, seed, prof, fresh: bool) -> dict:
    """One (agent, family) evaluation; with ``fresh`` (an agent loaded by name), by a copy of the
    agent, as if loaded for it alone (in a worker the agent is already a copy, unpickled)."""
    return evaluate(copy.deepcopy(agent) if fresh else agent, family, episodes, seed, prof, progress=False)
