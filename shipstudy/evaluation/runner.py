"""Agents sailed on the seeded variants of scenario families, and measured (thesis §5.3, §5.4).

:func:`evaluate` sails one agent on variants ``0 .. n-1`` of one family
(:mod:`shipstudy.evaluation.families`), each as in a fresh environment seeded by :func:`env_seed`
(:func:`shipstudy.sim.episode.run_episode`; all at once in the compiled world where the agent acts on a
batch, :mod:`shipstudy.evaluation.batched`, with the same records), and keeps every episode's record
(:func:`shipstudy.evaluation.metrics.episode_record`) with their aggregates
(:func:`shipstudy.evaluation.stats.aggregate`). :func:`evaluate_all` does it for every agent and
family, in worker processes if asked; the results do not depend on how many.

**The stage.** The evaluation of an agent given by name on a family file is an artifact, as every
stage's (:mod:`shipstudy.artifacts`): :func:`load_or_build` ``(prof, agent=, family=, ...) -> (arrays,
record)`` stores the episodes' records (``data/processed/PROFILE/evaluations/``, :func:`artifact_path`)
with what determines them (:func:`artifact_params`: the agent's own artifact and code, the family's
file and every map and AIS recording it names, by their hashes, the episodes and the seed) and the
fingerprint of the code that sails and measures, and reads them back while all of it is unchanged;
an edited map, recording, agent or simulator makes the next evaluation sail again.

Agents given by name come from :mod:`shipstudy.agents.registry` (imported only when needed, by
:func:`load_agent`, so that an evaluation of agent objects never loads torch); any object with
``name``, ``discrete``, ``reset(env)`` and ``act(observation, env)`` will do.
"""

from __future__ import annotations

import copy
import json
import zlib
from pathlib import Path

import numpy as np

from shipstudy import artifacts, config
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
    n = _episodes(family, episodes, prof)
    seed = prof.seed if seed is None else int(seed)
    records = [episode_record(run, i) for i, run in enumerate(sail_all(agent, family, n, seed, batched, progress))]
    return {"agent": agent.name, "family": family.name, "source": family.source, "seed": seed,
            "vessels": len(family.base.vessels), "episodes": records,
            "aggregates": aggregate(records, seed)}


# --- the stage: an (agent, family) evaluation as an artifact -------------------------------------------

FORMAT = 1
"""Version of the evaluation artifacts' layout; bumped when it changes, so old files are rebuilt."""


def artifact_path(agent: str, family: str, episodes: int, seed: int, prof: config.Profile | None = None) -> Path:
    """``data/processed/PROFILE/evaluations/AGENT--FAMILY--Nx-seedS.npz``: one (agent, family) evaluation."""
    return config.processed_path(f"evaluations/{agent}--{family}--{episodes}x-seed{seed}.npz", prof or config.profile())


def artifact_params(agent: str, family, episodes: int | None = None, seed: int | None = None,
                    prof: config.Profile | None = None, loaded=None) -> dict:
    """What determines the evaluation of agent ``agent`` (a name) on a family file: the agent as it was made
    (:func:`shipstudy.agents.registry.description`: its artifact's parameters and code), every file the
    family is made from with its hash (:func:`shipstudy.evaluation.families.files`: the family's YAML, the
    maps and AIS recordings it names), the coastline's source where it has one, the episodes and the seed.
    The code that sails and measures is the artifact's code (:func:`shipstudy.artifacts.load_or_build`).

    Args:
        family: a family name or YAML path.
        episodes, seed: as :func:`evaluate`'s (None: the profile's).
        loaded: the agent already loaded (:func:`load_agent`), when the caller has it.
    """
    from shipstudy.agents import registry

    prof = prof or config.profile()
    return {"stage": "evaluation", "format": FORMAT, "agent": registry.description(agent, prof, loaded),
            **_family_params(families.load(family), family, episodes, prof),
            "seed": prof.seed if seed is None else int(seed)}


def _family_params(fam: families.Family, family, episodes: int | None, prof: config.Profile) -> dict:
    """The family's part of :func:`artifact_params`: name, episodes, files and their hashes, the coastline's source."""
    from shipstudy import filecache

    params = {"family": fam.name, "episodes": _episodes(fam, episodes, prof),
              "files": {config.shown_path(p): filecache.sha256(p) for p in families.files(family)}}
    if families.names_land(family):
        from shipstudy.sim import land

        params["land"] = land.library_version()
    return params


def load_or_build(prof: config.Profile | None = None, *, agent: str, family, episodes: int | None = None,
                  seed: int | None = None, progress: bool = True, loaded=None,
                  reuse: bool = True) -> tuple[dict, dict]:
    """The stored evaluation of agent ``agent`` (a name) on ``family`` (a name or YAML path), sailed first
    when missing or stale (:func:`evaluate` by a fresh copy of the agent, :func:`store`).

    Args:
        loaded: the agent already loaded by name (:func:`load_agent`), to sail a copy of; None loads it.
        reuse: take a fresh stored evaluation (False: sail it again and store it).

    Returns:
        ``(arrays, record)``: ``arrays["records"]`` one JSON text per episode
        (:func:`~shipstudy.evaluation.metrics.episode_record`), ``record["params"]``
        (:func:`artifact_params` and the code), ``record["meta"]``; :func:`result_of` makes the result of them.
    """
    prof = prof or config.profile()
    loaded = loaded if loaded is not None else load_agent(agent, prof)
    params = artifact_params(agent, family, episodes, seed, prof, loaded)
    path = artifact_path(agent, params["family"], params["episodes"], params["seed"], prof)
    if not reuse or not artifacts.is_fresh(path, params):
        store(path, params, _evaluate_job(loaded, family, params["episodes"], params["seed"], prof, True, progress))
    return artifacts.load(path)


def store(path: Path, params: dict, result: dict) -> None:
    """Write an evaluation's result (:func:`evaluate`'s) as the artifact of :func:`load_or_build`."""
    arrays = {"records": np.array([json.dumps(r) for r in result["episodes"]])}  # keys in their order
    meta = {k: result[k] for k in ("agent", "family", "source", "seed", "vessels")}
    artifacts.save_built(path, params, arrays, meta, code=__name__)


def result_of(arrays: dict, record: dict) -> dict:
    """The result :func:`evaluate` gave, from a stored evaluation (the aggregates made again from its records)."""
    meta = record["meta"]
    records = [json.loads(str(text)) for text in arrays["records"]]
    return {"agent": meta["agent"], "family": meta["family"], "source": meta["source"], "seed": meta["seed"],
            "vessels": meta["vessels"], "episodes": records, "aggregates": aggregate(records, meta["seed"])}


def evaluate_all(agent_names, family_names=None, episodes: int | None = None,
                 seed: int | None = None, prof: config.Profile | None = None,
                 progress: bool = True, workers: int = 1, reuse: bool = True) -> list[dict]:
    """:func:`evaluate` every agent on every family (default: all shipped families).

    An agent given by name is loaded once, here (trained first if missing, ``workers`` at a
    time), and each family is sailed by a fresh copy of it, so that a family's numbers do not
    depend on which families came before (the shipped agents that draw, bc and expert, take their
    stream from each episode's environment seed, but an agent object passed in may carry state
    from episode to episode). Loading once matters: a load re-plans the agent's artifact, and for
    the agents on the selected reward that re-reads the reward selection. Each evaluation of a named
    agent on a family file is an artifact (:func:`load_or_build`): one stored with the same parameters
    and code is read, not sailed again.

    Args:
        agent_names: agent names (see :func:`load_agent`) or agent objects.
        workers: the (agent, family) evaluations to sail are the tasks of
            :func:`shipstudy.parallel.map_tasks` on that many Dask worker processes (or on the
            cluster at ``$SHIPSTUDY_SCHEDULER``), each sent its agent (tens of kB); the results
            are the same as with one, and stored here. With an agent object among the agents,
            every evaluation runs in this process, in order, with that object itself.
        reuse: take the stored evaluations that are fresh (False: sail every one again).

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
    per_family = {str(spec): _family_params(fam, spec, episodes, prof)
                  for fam, spec in zip(family_list, specs) if not isinstance(spec, families.Family)}
    code = artifacts.code_params(__name__)
    stored = [_stored(a, spec, seed, prof, loaded.get(a), per_family, code) for a, spec in pairs]
    todo = [i for i, (path, params) in enumerate(stored) if path is None or not reuse
            or not artifacts.is_fresh(path, params)]
    jobs = [(loaded[a], spec, episodes, seed, prof, True) if isinstance(a, str)
            else (a, spec, episodes, seed, prof, False) for a, spec in (pairs[i] for i in todo)]
    fresh = dict(zip(todo, parallel.map_tasks(
        lambda job: _evaluate_job(*job), jobs, workers if len(named) == len(agent_names) else 0,
        desc="evaluations", progress=progress,
        label=lambda job: f"{getattr(job[0], 'name', job[0])} on {_family_name(job[1])}")))
    for i, res in fresh.items():
        if stored[i][0] is not None:
            store(*stored[i], res)
    return [fresh[i] if stored[i][0] is None else result_of(*artifacts.load(stored[i][0])) for i in range(len(pairs))]


def _stored(agent, spec, seed, prof: config.Profile, loaded, per_family: dict,
            code: dict) -> tuple[Path | None, dict | None]:
    """``(artifact path, parameters)`` of the evaluation of ``agent`` on ``spec`` (as :func:`artifact_params`,
    the family's part from ``per_family`` and the ``code`` given); ``(None, None)`` for an agent object or a
    family made in memory (sailed, not stored)."""
    from shipstudy.agents import registry

    if not isinstance(agent, str) or isinstance(spec, families.Family):
        return None, None
    params = {"stage": "evaluation", "format": FORMAT, "agent": registry.description(agent, prof, loaded),
              **per_family[str(spec)], "seed": prof.seed if seed is None else int(seed), "code": code}
    return artifact_path(agent, params["family"], params["episodes"], params["seed"], prof), params


def _episodes(family: families.Family, episodes: int | None, prof: config.Profile) -> int:
    """How many episodes :func:`evaluate` sails of ``family``: ``episodes``, or the profile's share of it."""
    n = family.n_episodes(prof.eval_episodes) if episodes is None else int(episodes)
    if n < 1:
        raise InputError(f"--episodes must be at least 1, got {n}")
    return n


def _family_name(spec) -> str:
    return spec.name if isinstance(spec, families.Family) else Path(spec).stem


def _evaluate_job(agent, family, episodes, seed, prof, fresh: bool, progress: bool = False) -> dict:
    """One (agent, family) evaluation; with ``fresh`` (an agent loaded by name), by a copy of the
    agent, as if loaded for it alone (in a worker the agent is already a copy, unpickled)."""
    return evaluate(copy.deepcopy(agent) if fresh else agent, family, episodes, seed, prof, progress=progress)
