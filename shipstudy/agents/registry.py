"""The study's agents by name: what determines each one, built (trained) once, loaded (thesis §4.1.2, §4.2.3).

==================  ==================================================================  ===============
name                what it is                                                          acts by
==================  ==================================================================  ===============
``irl-dqn``         DQN (:mod:`shipstudy.agents.dqn`) on the reward learned under the    3 actions / 5 s
                    simulator's dynamics selected from the held-out demonstrations
                    (:mod:`shipstudy.agents.selection`), per second of the continuous
                    features
``irl-mpc``         the planner of that reward (:mod:`shipstudy.agents.planner`): the    3 actions / 5 s
                    candidate manoeuvres re-planned every 5 s, a diagnostic of the reward
``irl-dqn-mdp``     the same DQN, on the tabular Deep-IRL reward selected from the       3 actions / 5 s
                    held-out demonstrations in the MDP ``P`` at the DQN's 5-s interval
                    (:func:`shipstudy.irl.sweep.selected_settings`)
``irl-dqn-paper``   the same DQN, on the paper method's reward in the thesis's 1-s MDP   3 actions / 5 s
                    (:data:`shipstudy.irl.reward.PAPER`), the study's first fit
``irl-dqn-thesis``  the same DQN, on the Deep-IRL reward fitted in the thesis's          3 actions / 5 s
                    conditions (:data:`shipstudy.irl.reward.THESIS`)
``irl-tabular``     exact optimal policy of the estimated MDP ``P`` (at the reward's Δ)   3 actions / Δ
                    under the tabular selected reward
``gt-dqn``          the same DQN on the school's hidden intent: the learner's ceiling;   3 actions / 5 s
                    it **reads the intent**, a reference, never a candidate
``penttinen``       the earlier agent as the thesis describes it: DQN on a hand-made     rudder [deg]
                    reward, 15 rudder angles, in control only while another ship is
                    within 2 nm, seeing its distance and bearing
                    (:data:`shipstudy.agents.penttinen.THESIS`)
``penttinen-cpa``   a stronger variant of it: in control on a CPA look-ahead, seeing     rudder [deg]
                    the relative course too (:data:`shipstudy.agents.penttinen.CPA`)
``bc``              behavioural cloning (:mod:`shipstudy.agents.bc`): a classifier from  3 actions
                    expert features to actions, acting by drawing from its probabilities
``expert``          the school's best student model at the helm                         rudder [deg]
``oracle``          exact optimal policy of ``P`` under the school's ground-truth reward  3 actions
==================  ==================================================================  ===============

**Seeds.** The ship DQNs (``irl-dqn``, ``irl-dqn-thesis``, ``gt-dqn``) share one training seed
(:func:`shipstudy.agents.task.training_seed`), as do the two earlier agents (that seed + 1): on
one seed the trainings draw from the same random streams (the initial weights, where the
networks have the same shape; each environment's sequence of situations; the exploration), so
two of them differ by their reward (or rules) rather than by their luck (common random numbers).
They are therefore not independent draws of a training: the spread from seed to seed is
measured by training again with ``seed=``.

``gt-dqn`` is the DQN trained on the ground-truth reward: it tells the DQN's own shortcomings
apart from the learned reward's; ``oracle`` and it are the only agents that read the intent.

**Replicates.** ``load_or_build(prof, name=name, replicate=r)`` trains an agent again with its
training seed moved by :data:`REPLICATE_SEED_STEP` times ``r`` (artifact ``agent-NAME-rR.npz``);
:data:`REPLICATED` agents (every trained one: the ship DQNs, ``penttinen*`` and ``bc``) are trained
``Profile.dqn_replicates`` times (3 in the full profile), so that the spread of a training shows beside
the difference between agents. Replicate ``r > 0`` is loaded, sailed and reported under the name
``NAME.rR`` (:mod:`shipstudy.agents.replicates`; :func:`replicate_names`), which every function here takes.

**The stage** (the study's one contract, :mod:`shipstudy.artifacts`): :func:`load_or_build`
``(prof, name=..., **settings) -> (arrays, record)`` gives the arrays and record of an agent's artifact
(``data/processed/PROFILE/agent-NAME.npz``, parameters in the ``.json`` beside it), built when it
is missing or stale; :func:`load` returns the agent itself (:mod:`shipstudy.agents.policies`),
built from that artifact. The DQNs train on :mod:`shipstudy.agents.task`, the tabular policies
come from :mod:`shipstudy.agents.tabular`. :func:`build_all` builds several agents, in parallel
processes if asked. Command line: :mod:`shipstudy.agents.cli`.
"""

from __future__ import annotations

import time

import numpy as np

from shipstudy import artifacts, config
from shipstudy.agents import agent_rewards, bc, dqn, penttinen, tabular, task
from shipstudy.agents.policies import Agent, BCAgent, ExpertAgent, PenttinenAgent, QAgent, TabularAgent
from shipstudy.agents.replicates import replicate_name, split_name
from shipstudy.errors import InputError

AGENT_NAMES = ("irl-dqn", "irl-mpc", "irl-dqn-mdp", "irl-dqn-paper", "irl-dqn-thesis", "irl-tabular", "gt-dqn",
               "penttinen", "penttinen-cpa", "bc", "expert", "oracle")
"""The agents of the study, by name."""
EXTRA_AGENTS = ()
"""Agents loadable by name beside :data:`AGENT_NAMES`."""
READS_INTENT = ("gt-dqn", "oracle")
"""The references built on the school's hidden intent (labelled so in every table)."""
FORMAT = 2
"""Version of the agent artifacts' layout; bumped when it changes, so old files are rebuilt."""
LONGEST_FIRST = ("penttinen", "penttinen-cpa", "irl-dqn-thesis", "irl-dqn", "irl-dqn-mdp", "irl-dqn-paper", "gt-dqn",
                 "bc")
"""The order :func:`build_all` starts the trainings in (the slowest first)."""
SHIP_DQNS = ("irl-dqn", "irl-dqn-mdp", "irl-dqn-paper", "irl-dqn-thesis", "gt-dqn")
"""The DQNs on a learned (or the true) reward (:func:`shipstudy.agents.task.train_ship_dqn`)."""
REPLICATED = SHIP_DQNS + ("penttinen", "penttinen-cpa", "bc")
"""The agents trained ``Profile.dqn_replicates`` times (their seed spread is reported): every trained one."""
REPLICATE_SEED_STEP = 1000
"""Replicate ``r`` trains with the agent's seed plus ``r`` times this."""
ENSEMBLE_SIZE = 4
"""Most ship DQN trainings :func:`build_all` runs as one ensemble (:mod:`shipstudy.agents.ensemble`): beyond a
few members the ensemble gains little per member, and two ensembles keep two workers busy."""
PENTTINEN_RULES = {"penttinen": penttinen.THESIS, "penttinen-cpa": penttinen.CPA}
"""The earlier agents and their rules (:class:`shipstudy.agents.penttinen.PenttinenRules`)."""
NO_ARTIFACT = ("expert", "irl-mpc")
"""Agents made without training: the school's student model, the planner of the selected reward."""


# --- parameters: everything that determines an agent's artifact ------------------------------------

def _reward_delta(record: dict) -> int:
    """The decision interval [s] of the MDP a learned reward was fitted in (1 for others)."""
    return int((((record or {}).get("params") or {}).get("settings") or {}).get("delta", 1))


def _dqn_params(name: str, prof: config.Profile, steps, seed, reward_fn) -> tuple[dict, np.ndarray]:
    ship = task.ship_task(prof)
    table, record = reward_fn(prof)
    return ({"agent": name, "format": FORMAT, "reward": agent_rewards.reward_params(table, record),
             "task": ship.to_dict(),
             "dqn": task.dqn_config(prof, ship, steps, seed).to_dict(),
             "selection": task.selection_parameters(prof),
             "situations": task.situations_parameters(prof, ship)}, table)


def _penttinen_params(name: str, prof: config.Profile, steps, seed) -> dict:
    ship = task.penttinen_task(prof)
    constants = lambda *names: {k: getattr(penttinen, k) for k in names}  # noqa: E731
    return {"agent": name, "format": FORMAT, "rules": PENTTINEN_RULES[name].to_dict(),
            "autopilot": constants("AUTOPILOT_KP", "AUTOPILOT_KD", "AUTOPILOT_LIMIT"),
            "reward": constants("DISTANCE_CAP_M", "COLLISION_PENALTY", "CLOSING_WEIGHT", "COLREGS_PENALTY",
                                "HEAD_ON_SECTOR_DEG", "ABAFT_BEAM_DEG", "COURSE_WEIGHT", "CLEARED_BONUS"),
            "task": ship.to_dict(), "dqn": task.penttinen_config(prof, ship, steps, seed).to_dict(),
            "selection": task.selection_parameters(prof), "situations": task.situations_parameters(prof, ship)}


def _bc_params(prof: config.Profile, seed) -> dict:
    from shipstudy.demos import demonstrations

    cfg = bc.BCConfig()
    _, record = demonstrations.load_or_build(prof, delta=cfg.decision_interval)
    return {"agent": "bc", "format": FORMAT, "bc": cfg.to_dict(), "demonstrations": record["params"],
            "seed": task.training_seed(prof) + 2 if seed is None else int(seed)}


def _tabular_params(name: str, prof: config.Profile, reward_fn) -> tuple[dict, np.ndarray]:
    from shipstudy.mdp import sampling, transitions

    table, record = reward_fn(prof)
    delta = _reward_delta(record)
    design = sampling.at_interval("plain", delta)
    return ({"agent": name, "format": FORMAT, "reward": agent_rewards.reward_params(table, record),
             "gamma": tabular.GAMMA,
             "decision_interval": delta,
             "transitions": transitions.artifact_params(prof.n_transition_samples, prof.seed, design)}, table)


def _default_seed(name: str, prof: config.Profile) -> int:
    """The training seed of replicate 0 of a :data:`REPLICATED` agent: the ship DQNs'
    :func:`~shipstudy.agents.task.training_seed`, the earlier agents' that + 1, ``bc``'s that + 2."""
    return task.training_seed(prof) + (1 if name in PENTTINEN_RULES else 2 if name == "bc" else 0)


def _replicate_seed(name: str, prof: config.Profile, seed, replicate: int):
    """The training seed of replicate ``replicate`` (None: the agent's default when ``replicate`` is 0)."""
    if replicate == 0:
        return seed
    if name not in REPLICATED:
        raise InputError(f"only the trained agents ({', '.join(REPLICATED)}) have replicates, not {name!r}")
    return (_default_seed(name, prof) if seed is None else int(seed)) + REPLICATE_SEED_STEP * int(replicate)


def _job(name: str, replicate: int = 0) -> tuple[str, int]:
    """``(agent, replicate)`` of a name that may carry its replicate (``irl-dqn.r1``) and a ``replicate`` argument."""
    base, named = split_name(name)
    if named and replicate and named != replicate:
        raise InputError(f"{name!r} is replicate {named}, not {replicate}")
    return base, named or int(replicate)


def _ship_reward(name: str, prof: config.Profile) -> tuple:
    """The reward a ship DQN (:data:`SHIP_DQNS`) is trained on (a table, or a feature reward), and its record."""
    source = {"irl-dqn": "feature_reward", "irl-dqn-mdp": "mdp_reward", "irl-dqn-paper": "paper_reward",
              "irl-dqn-thesis": "thesis_reward", "gt-dqn": "ground_truth_reward"}[name]
    return getattr(agent_rewards, source)(prof)


def _ship_plan(name: str, prof: config.Profile, steps=None, seed=None, replicate: int = 0,
               reward: tuple | None = None) -> tuple[dict, np.ndarray]:
    """``(params, reward table)`` of a ship DQN's artifact (:data:`SHIP_DQNS`); ``reward``: its
    :func:`_ship_reward`, when the caller has it already (the replicates of an agent share it)."""
    reward = reward or _ship_reward(name, prof)
    return _dqn_params(name, prof, steps, _replicate_seed(name, prof, seed, replicate), lambda prof: reward)


def _plan(name: str, prof: config.Profile, steps=None, seed=None, replicate: int = 0):
    """``(params, build, module)`` of an agent's artifact: what determines it, how to make it
    (``build(progress) -> (arrays, meta)``) and the module whose code makes it."""
    name, replicate = _job(name, replicate)
    if name in SHIP_DQNS:
        params, table = _ship_plan(name, prof, steps, seed, replicate)
        return params, lambda progress: task.train_ship_dqn(name, table, params, prof, progress), task.__name__
    seed = _replicate_seed(name, prof, seed, replicate)
    if name in PENTTINEN_RULES:
        params = _penttinen_params(name, prof, steps, seed)
        return params, lambda progress: task.train_penttinen(params, prof, progress), task.__name__
    if name == "bc":
        params = _bc_params(prof, seed)
        return params, lambda progress: bc.build(params, prof, progress), bc.__name__
    reward_fn = agent_rewards.mdp_reward if name == "irl-tabular" else agent_rewards.ground_truth_reward
    params, table = _tabular_params(name, prof, reward_fn)
    return params, lambda progress: tabular.build(table, prof, params["decision_interval"]), tabular.__name__


# --- the stage: artifacts by name -------------------------------------------------------------

def artifact_params(name: str, prof: config.Profile | None = None, steps: int | None = None,
                    seed: int | None = None, replicate: int = 0) -> dict:
    """What determines agent ``name``'s artifact (the parameters :func:`load_or_build` records), not built."""
    return _plan(name, prof or config.profile(), steps, seed, replicate)[0]


def replicate_names(names, prof: config.Profile | None = None) -> list[str]:
    """The names of the further trainings of ``names`` (``NAME.r1`` ...), ``prof.dqn_replicates`` in all
    of each :data:`REPLICATED` one, in the order given; the others have none."""
    prof = prof or config.profile()
    return [replicate_name(n, r) for n in names if n in REPLICATED for r in range(1, prof.dqn_replicates)]


def artifact_path(name: str, prof: config.Profile | None = None, replicate: int = 0):
    """``data/processed/PROFILE/agent-NAME.npz`` (replicate ``r > 0``: ``agent-NAME-rR.npz``)."""
    name, replicate = _job(name, replicate)
    suffix = f"-r{int(replicate)}" if replicate else ""
    return config.processed_path(f"agent-{name}{suffix}.npz", prof or config.profile())


def check_name(name: str) -> None:
    """Raise :class:`~shipstudy.errors.InputError` (listing the names) unless ``name`` is an agent's, or
    a further training (``NAME.rR``) of a :data:`REPLICATED` one."""
    base, replicate = split_name(name)
    if base not in AGENT_NAMES + EXTRA_AGENTS:
        raise InputError(f"unknown agent {name!r}: choose one of {', '.join(AGENT_NAMES + EXTRA_AGENTS)}"
                         f" (or NAME.rR, replicate R of one of {', '.join(REPLICATED)})")
    if replicate and base not in REPLICATED:
        raise InputError(f"{name!r}: only the trained agents ({', '.join(REPLICATED)}) have replicates")


def load_or_build(prof: config.Profile | None = None, *, name: str, steps: int | None = None, seed: int | None = None,
                  progress: bool = True, replicate: int = 0) -> tuple[dict, dict]:
    """The arrays and record of agent ``name``'s artifact, trained (built) first if missing or stale.

    Args:
        prof: the profile (None: ``$PROFILE``).
        name: one of :data:`AGENT_NAMES` (or :data:`EXTRA_AGENTS`); ``expert`` needs no artifact.
        steps: DQN training budget in simulator steps (default ``prof.dqn_steps``).
        seed: training seed (default derived from the profile's, :func:`shipstudy.agents.task.training_seed`).
        progress: tqdm bars.
        replicate: train again with another seed (see the module docstring; :data:`REPLICATED` only).

    Returns:
        ``(arrays, record)`` of the artifact (``{}, {}`` for ``expert``): a DQN's checkpoint
        ``q/...`` and curves ``episode/...``, ``loss/...``, ``validation/...``; bc's ``q/...`` and
        ``loss/epoch_loss``; a tabular policy's ``policy``, ``values``, ``q``.
    """
    check_name(name)
    name, replicate = _job(name, replicate)
    prof = prof or config.profile()
    if name == "expert":
        return {}, {}
    if name == "irl-mpc":
        reward, record = agent_rewards.feature_reward(prof)
        params = {"agent": name, "reward": agent_rewards.reward_params(reward, record)}
        return reward.to_arrays(), {"params": params, "meta": {}}
    params, make, module = _plan(name, prof, steps, seed, replicate)
    return artifacts.load_or_build(artifact_path(name, prof, replicate), params, lambda: make(progress), code=module)


def build(name: str, prof: config.Profile | None = None, steps: int | None = None, seed: int | None = None,
          force: bool = False, progress: bool = True) -> tuple[dict, dict]:
    """:func:`load_or_build`, with ``force`` to train again even when the artifact is up to date."""
    check_name(name)
    prof = prof or config.profile()
    path = artifact_path(name, prof)
    if force and name not in NO_ARTIFACT and path.exists():
        path.unlink()
    return load_or_build(prof, name=name, steps=steps, seed=seed, progress=progress)


def is_fresh(name: str, prof: config.Profile, replicate: int = 0) -> bool:
    """Whether agent ``name``'s artifact exists, made with the current parameters and code (``expert``: always)."""
    name, replicate = _job(name, replicate)
    return name in NO_ARTIFACT or artifacts.is_fresh(artifact_path(name, prof, replicate),
                                                  _plan(name, prof, replicate=replicate)[0])


def _expert_seed(prof: config.Profile) -> int:
    """The seed of the school's student model at the helm (``expert``) before its first episode."""
    return task.training_seed(prof) + 3


def description(name: str, prof: config.Profile | None = None, agent: Agent | None = None) -> dict:
    """What determines agent ``name`` as :func:`load` gives it, for the parameters of what is made with it
    (an evaluation, :mod:`shipstudy.evaluation.runner`): its artifact's parameters and code fingerprint
    (as recorded beside it), the expert's seed, or the planner's reward; and the navigation it sails under.

    Args:
        agent: the planner (``irl-mpc``) already loaded, whose reward is described (None: loaded here).

    Raises:
        InputError: an unknown name, or an agent whose artifact has not been made.
    """
    check_name(name)
    prof = prof or config.profile()
    if name == "expert":
        made = {"agent": name, "seed": _expert_seed(prof)}
    elif name == "irl-mpc":
        reward = agent.reward if agent is not None else agent_rewards.feature_reward(prof)[0]
        made = {"agent": name, "reward": agent_rewards.reward_fingerprint(reward)}
    else:
        record = artifacts.read_params(artifact_path(name, prof))
        if record is None:
            raise InputError(f"{config.shown_path(artifact_path(name, prof))}: the {name!r} agent's artifact is "
                             f"missing; train it with `python -m shipstudy train --agent {name}` (PROFILE={prof.name})")
        made = record["params"]
    return {**made, "navigation": prof.navigation}


def _from_arrays(name: str, arrays: dict, record: dict, label: str | None = None) -> Agent:
    """Agent ``name`` (its kind) from its artifact, called ``label`` (default ``name``; a replicate's ``NAME.rR``)."""
    label = label or name
    if name in ("irl-tabular", "oracle"):
        return TabularAgent(arrays["policy"], label, record["params"].get("decision_interval", 1))
    net = dqn.q_network_from_arrays(arrays)
    if name == "bc":
        agent = BCAgent(net, seed=record["params"]["seed"],
                        decision_interval=record["params"]["bc"].get("decision_interval", 1))
        agent.name = label
        return agent
    if name in PENTTINEN_RULES:
        return PenttinenAgent(net, penttinen.PenttinenRules.from_dict(record["params"]["rules"]), label)
    return QAgent(net, record["params"]["task"]["decision_interval"], label)


def load(name: str, prof: config.Profile | None = None, train_if_missing: bool = True) -> Agent:
    """The agent ``name``, built from its artifact (trained first if missing or stale and ``train_if_missing``).

    Raises:
        InputError: for an unknown name (the message lists the names), or a missing or stale
            artifact with ``train_if_missing=False``.
    """
    check_name(name)
    prof = prof or config.profile()
    if name == "expert":
        agent = ExpertAgent(_expert_seed(prof))
    elif name == "irl-mpc":
        from shipstudy.agents.planner import PlannerAgent

        agent = PlannerAgent(agent_rewards.feature_reward(prof)[0], name)
    else:
        path = artifact_path(name, prof)
        if not train_if_missing and not is_fresh(name, prof):
            why = "missing" if artifacts.read_params(path) is None else "stale (made with other parameters or code)"
            raise InputError(f"{path}: the {name!r} agent's artifact is {why}; train it with "
                             f"`python -m shipstudy train --agent {name}` (PROFILE={prof.name})")
        arrays, record = load_or_build(prof, name=name)
        agent = _from_arrays(split_name(name)[0], arrays, record, name)
    agent.navigation = prof.navigation
    return agent


def _label(job: tuple[str, int]) -> str:
    """``NAME`` of replicate 0, ``NAME (replicate r)`` of the others."""
    return job[0] if job[1] == 0 else f"{job[0]} (replicate {job[1]})"


def _timed_build(group: list[tuple[str, int]], prof: config.Profile, progress: bool, plans: dict) -> float:
    """:func:`load_or_build` of the ``(name, replicate)`` jobs of ``group``, in this process or a
    worker's: one training, or one ensemble of ship DQNs (:func:`build_ensemble`, their ``plans``
    made by the caller); returns the seconds it took."""
    t0 = time.perf_counter()
    if len(group) == 1:
        load_or_build(prof, name=group[0][0], progress=progress, replicate=group[0][1])
    else:
        build_ensemble(group, prof, progress, {job: plans[job] for job in group})
    return time.perf_counter() - t0


def build_ensemble(group: list[tuple[str, int]], prof: config.Profile, progress: bool = True,
                   plans: dict | None = None) -> None:
    """Train the ship DQNs ``group`` (``(name, replicate)``, :func:`ensemble_groups`) as one ensemble
    (:func:`shipstudy.agents.task.train_ship_dqns`) and store each one's artifact as :func:`load_or_build`
    would make it alone (its parameters, code fingerprint, and arrays bit for bit).

    Args:
        plans: ``{job: (params, reward table)}`` (:func:`_ship_plan`), made here when None.
    """
    plans = plans or {job: _ship_plan(job[0], prof, replicate=job[1]) for job in group}
    made = task.train_ship_dqns([_label(j) for j in group], [plans[j][1] for j in group],
                                [plans[j][0] for j in group], prof, progress)
    for (name, r), (arrays, meta) in zip(group, made):
        artifacts.save_built(artifact_path(name, prof, r), plans[(name, r)][0], arrays, meta, code=task.__name__)


def ensemble_groups(jobs: list[tuple[str, int]], params: dict,
                    size: int = ENSEMBLE_SIZE) -> list[list[tuple[str, int]]]:
    """The ``(name, replicate)`` jobs as :func:`build_all`'s tasks: the ship DQNs (those in ``params``,
    ``{job: artifact parameters}``) that share a task, training situations and DQN settings (all but
    the seed and the reward) in ensembles of at most ``size``, in the order given, first; every other
    job alone (a ship DQN left without a partner too), in the order given. The artifacts do not
    depend on the grouping."""
    def key(job):
        return repr({k: ({**v, "seed": None} if k == "dqn" else v) for k, v in params[job].items()
                     if k not in ("agent", "reward")})

    shared: dict[str, list] = {}
    for job in jobs:
        if job in params and size > 1:
            shared.setdefault(key(job), []).append(job)
    groups = [g[i:i + size] for g in shared.values() for i in range(0, len(g), size)]
    grouped = {job for g in groups if len(g) > 1 for job in g}  # the ensembles first, then the others in order
    return [g for g in groups if len(g) > 1] + [[job] for job in jobs if job not in grouped]


def replicate_jobs(names, prof: config.Profile) -> list[tuple[str, int]]:
    """``(name, replicate)`` of every training of ``names``: replicate 0 of each, and the others of the
    :data:`REPLICATED` ones (``prof.dqn_replicates`` in all)."""
    return [(n, r) for n in names for r in (range(prof.dqn_replicates) if n in REPLICATED else (0,))]


def build_all(names, prof: config.Profile | None = None, workers: int = 1, progress: bool = True,
              replicates: bool = False, ensemble_size: int = ENSEMBLE_SIZE) -> dict:
    """Train (or build) every agent of ``names`` whose artifact is missing or stale.

    The ship DQNs that share a task are trained as ensembles of up to ``ensemble_size``
    (:func:`ensemble_groups`; 1: one by one), which give each one the artifact it has alone, bit for bit.
    The trainings are the tasks of :func:`shipstudy.parallel.map_tasks`: with ``workers > 1``
    they run on a Dask cluster of that many single-threaded worker processes (or on the cluster at
    ``$SHIPSTUDY_SCHEDULER``), the ensembles first, then the others longest first (two DQNs on two
    cores take the time of one). Each artifact is the same as when built alone: a training's
    randomness comes from its own seed only. Everything the trainings read (reward, demonstrations,
    the school's runs) is made here, before any worker starts, so that no two processes build the
    same artifact. With ``replicates``, the :data:`REPLICATED` agents are trained ``prof.dqn_replicates`` times.

    Returns:
        ``{name: seconds}`` of the agents built now, in the order they were started (the ones
        already up to date are left out; a replicate ``r > 0`` is named ``"NAME (replicate r)"``,
        an ensemble ``"NAME + NAME + ..."`` with its time).
    """
    from functools import partial

    from shipstudy import parallel

    prof = prof or config.profile()
    for name in names:
        check_name(name)
    named = [_job(n) for n in names]
    jobs = list(dict.fromkeys((replicate_jobs([n for n, r in named if r == 0], prof) + [j for j in named if j[1]])
                              if replicates else named))
    # the ship DQNs' rewards once per agent (the replicates share one; a learned one is fitted and selected here)
    rewards = {n: _ship_reward(n, prof) for n in dict.fromkeys(j[0] for j in jobs) if n in SHIP_DQNS}
    plans = {j: _ship_plan(j[0], prof, replicate=j[1], reward=rewards[j[0]]) for j in jobs if j[0] in rewards}
    missing = [j for j in jobs if not (artifacts.is_fresh(artifact_path(j[0], prof, j[1]), plans[j][0])
                                       if j in plans else is_fresh(j[0], prof, j[1]))]
    missing.sort(key=lambda j: (LONGEST_FIRST.index(j[0]) if j[0] in LONGEST_FIRST else len(LONGEST_FIRST), j[1]))
    groups = ensemble_groups(missing, {j: plans[j][0] for j in missing if j in plans}, ensemble_size)
    here = parallel.runs_in_process(workers, len(groups))  # a training's own bars only in this process
    label = lambda group: " + ".join(_label(j) for j in group)  # noqa: E731
    build = partial(_timed_build, prof=prof, progress=progress and here,
                    plans={j: plans[j] for g in groups if len(g) > 1 for j in g})
    seconds = parallel.map_tasks(build, groups, workers, desc="agents trained", progress=progress, label=label)
    return {label(g): t for g, t in zip(groups, seconds)}


def replicate_scores(prof: config.Profile | None = None, names=SHIP_DQNS):
    """Held-out rates of every replicate of ``names`` (training them first if needed): success and
    collision in open water and with one converging ship, from each training's own held-out
    encounters (:func:`shipstudy.agents.task.held_out_scores`), one row per (agent, replicate)."""
    import pandas as pd

    prof = prof or config.profile()
    rows = []
    for name, replicate in replicate_jobs(names, prof):
        _, record = load_or_build(prof, name=name, progress=False, replicate=replicate)
        scores = record["meta"]["evaluation"]
        rows.append({"agent": name, "replicate": replicate, "seed": record["params"]["dqn"]["seed"],
                     **{f"{k} {m}": scores[k][m] for k in ("0-ships", "1-ships") for m in ("success", "collision")}})
    return pd.DataFrame(rows)
