"""The study's agents by name: what determines each one, built (trained) once, loaded (thesis §4.1.2, §4.2.3).

==================  ==================================================================  ===============
name                what it is                                                          acts by
==================  ==================================================================  ===============
``irl-dqn``         DQN (:mod:`shipstudy.agents.dqn`) on the Deep-IRL reward (the        3 actions / 5 s
                    study's fit settings): the thesis's agent
``irl-dqn-thesis``  the same DQN, on the Deep-IRL reward fitted in the thesis's          3 actions / 5 s
                    conditions (:data:`shipstudy.irl.reward.THESIS`)
``irl-tabular``     exact optimal policy of the estimated MDP ``P`` under the IRL reward  3 actions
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

``gt-dqn`` (not in :data:`AGENT_NAMES`) is the DQN trained on the ground-truth reward: it tells
the DQN's own shortcomings apart from the learned reward's.

**The stage** (the study's one contract, :mod:`shipstudy.artifacts`): :func:`load_or_build`
``(prof, name, **settings) -> (arrays, record)`` gives the arrays and record of an agent's artifact
(``data/processed/PROFILE/agent-NAME.npz``, parameters in the ``.json`` beside it), built when it
is missing or stale; :func:`load` returns the agent itself (:mod:`shipstudy.agents.policies`),
built from that artifact. The DQNs train on :mod:`shipstudy.agents.task`, the tabular policies
come from :mod:`shipstudy.agents.tabular`. :func:`build_all` builds several agents, in parallel
processes if asked. Command line: :mod:`shipstudy.agents.cli`.
"""

from __future__ import annotations

import hashlib
import time

import numpy as np

from shipstudy import artifacts, config
from shipstudy.agents import bc, dqn, penttinen, tabular, task
from shipstudy.agents.policies import Agent, BCAgent, ExpertAgent, PenttinenAgent, QAgent, TabularAgent
from shipstudy.errors import InputError

AGENT_NAMES = ("irl-dqn", "irl-dqn-thesis", "irl-tabular", "penttinen", "penttinen-cpa", "bc", "expert", "oracle")
"""The agents of the study, by name."""
EXTRA_AGENTS = ("gt-dqn",)
"""Agents loadable by name beside :data:`AGENT_NAMES` (references, not in the comparison)."""
FORMAT = 2
"""Version of the agent artifacts' layout; bumped when it changes, so old files are rebuilt."""
LONGEST_FIRST = ("irl-dqn", "irl-dqn-thesis", "gt-dqn", "penttinen", "penttinen-cpa", "bc")
"""The order :func:`build_all` starts the trainings in (the slowest first)."""
SHIP_DQNS = ("irl-dqn", "irl-dqn-thesis", "gt-dqn")
"""The DQNs on a reward per state (:func:`shipstudy.agents.task.train_ship_dqn`)."""
PENTTINEN_RULES = {"penttinen": penttinen.THESIS, "penttinen-cpa": penttinen.CPA}
"""The earlier agents and their rules (:class:`shipstudy.agents.penttinen.PenttinenRules`)."""


# --- rewards ---------------------------------------------------------------------------------

def learned_reward(prof: config.Profile, settings=None) -> tuple[np.ndarray, dict]:
    """The Deep-IRL reward per state ``(N_STATES,)`` and its record, fitted first if needed.

    From :func:`shipstudy.irl.reward.load_or_build`.

    Args:
        settings: a :class:`shipstudy.irl.reward.FitSettings` (None: the study's default fit settings).
    """
    from shipstudy.irl import reward as stage

    arrays, record = stage.load_or_build(prof, settings=stage.FitSettings() if settings is None else settings)
    return np.asarray(arrays["reward"], float), record


def thesis_reward(prof: config.Profile) -> tuple[np.ndarray, dict]:
    """The Deep-IRL reward fitted in the thesis's conditions (:data:`shipstudy.irl.reward.THESIS`),
    as :func:`learned_reward`."""
    from shipstudy.irl import reward as stage

    return learned_reward(prof, settings=stage.THESIS)


def ground_truth_reward(prof: config.Profile | None = None) -> tuple[np.ndarray, dict]:
    """The school's hidden reward per state (:func:`shipstudy.school.groundtruth.reward_vector`), for references."""
    from shipstudy.school import groundtruth

    return groundtruth.reward_vector(), {"params": {"source": "shipstudy.school.groundtruth.reward_vector"}}


def reward_fingerprint(table: np.ndarray) -> str:
    """A short hash of a reward vector's float64 bytes (recorded in the agents' parameters)."""
    return hashlib.sha256(np.ascontiguousarray(table, float).tobytes()).hexdigest()[:16]


def _reward_params(table: np.ndarray, record: dict) -> dict:
    return {"fingerprint": reward_fingerprint(table), "record": (record or {}).get("params")}


# --- parameters: everything that determines an agent's artifact ------------------------------------

def _dqn_params(name: str, prof: config.Profile, steps, seed, reward_fn) -> tuple[dict, np.ndarray]:
    ship = task.ship_task(prof)
    table, record = reward_fn(prof)
    return ({"agent": name, "format": FORMAT, "reward": _reward_params(table, record), "task": ship.to_dict(),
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

    _, record = demonstrations.load_or_build(prof)
    return {"agent": "bc", "format": FORMAT, "bc": bc.BCConfig().to_dict(), "demonstrations": record["params"],
            "seed": task.training_seed(prof) + 2 if seed is None else int(seed)}


def _tabular_params(name: str, prof: config.Profile, reward_fn) -> tuple[dict, np.ndarray]:
    from shipstudy.mdp import transitions

    table, record = reward_fn(prof)
    return ({"agent": name, "format": FORMAT, "reward": _reward_params(table, record), "gamma": tabular.GAMMA,
             "transitions": transitions.artifact_params(prof.n_transition_samples, prof.seed)}, table)


def _plan(name: str, prof: config.Profile, steps=None, seed=None):
    """``(params, build, module)`` of an agent's artifact: what determines it, how to make it
    (``build(progress) -> (arrays, meta)``) and the module whose code makes it."""
    if name in SHIP_DQNS:
        reward_fn = {"irl-dqn": learned_reward, "irl-dqn-thesis": thesis_reward, "gt-dqn": ground_truth_reward}[name]
        params, table = _dqn_params(name, prof, steps, seed, reward_fn)
        return params, lambda progress: task.train_ship_dqn(name, table, params, prof, progress), task.__name__
    if name in PENTTINEN_RULES:
        params = _penttinen_params(name, prof, steps, seed)
        return params, lambda progress: task.train_penttinen(params, prof, progress), task.__name__
    if name == "bc":
        params = _bc_params(prof, seed)
        return params, lambda progress: bc.build(params, prof, progress), bc.__name__
    reward_fn = learned_reward if name == "irl-tabular" else ground_truth_reward
    params, table = _tabular_params(name, prof, reward_fn)
    return params, lambda progress: tabular.build(table, prof), tabular.__name__


# --- the stage: artifacts by name -------------------------------------------------------------

def artifact_path(name: str, prof: config.Profile | None = None):
    """``data/processed/PROFILE/agent-NAME.npz``."""
    return config.processed_path(f"agent-{name}.npz", prof or config.profile())


def check_name(name: str) -> None:
    """Raise :class:`~shipstudy.errors.InputError` (listing the names) unless ``name`` is an agent's."""
    if name not in AGENT_NAMES + EXTRA_AGENTS:
        raise InputError(f"unknown agent {name!r}: choose one of {', '.join(AGENT_NAMES + EXTRA_AGENTS)}")


def load_or_build(prof: config.Profile | None, name: str, steps: int | None = None, seed: int | None = None,
                  progress: bool = True) -> tuple[dict, dict]:
    """The arrays and record of agent ``name``'s artifact, trained (built) first if missing or stale.

    Args:
        prof: the profile (None: ``$PROFILE``).
        name: one of :data:`AGENT_NAMES` (or :data:`EXTRA_AGENTS`); ``expert`` needs no artifact.
        steps: DQN training budget in simulator steps (default ``prof.dqn_steps``).
        seed: training seed (default derived from the profile's, :func:`shipstudy.agents.task.training_seed`).
        progress: tqdm bars.

    Returns:
        ``(arrays, record)`` of the artifact (``{}, {}`` for ``expert``): a DQN's checkpoint
        ``q/...`` and curves ``episode/...``, ``loss/...``, ``validation/...``; bc's ``q/...`` and
        ``loss/epoch_loss``; a tabular policy's ``policy``, ``values``, ``q``.
    """
    check_name(name)
    prof = prof or config.profile()
    if name == "expert":
        return {}, {}
    params, make, module = _plan(name, prof, steps, seed)
    return artifacts.load_or_build(artifact_path(name, prof), params, lambda: make(progress), code=module)


def build(name: str, prof: config.Profile | None = None, steps: int | None = None, seed: int | None = None,
          force: bool = False, progress: bool = True) -> tuple[dict, dict]:
    """:func:`load_or_build`, with ``force`` to train again even when the artifact is up to date."""
    check_name(name)
    prof = prof or config.profile()
    path = artifact_path(name, prof)
    if force and name != "expert" and path.exists():
        path.unlink()
    return load_or_build(prof, name, steps, seed, progress)


def is_fresh(name: str, prof: config.Profile) -> bool:
    """Whether agent ``name``'s artifact exists, made with today's parameters and code (``expert``: always)."""
    return name == "expert" or artifacts.is_fresh(artifact_path(name, prof), _plan(name, prof)[0])


def _from_arrays(name: str, arrays: dict, record: dict) -> Agent:
    if name in ("irl-tabular", "oracle"):
        return TabularAgent(arrays["policy"], name)
    net = dqn.q_network_from_arrays(arrays)
    if name == "bc":
        return BCAgent(net, seed=record["params"]["seed"])
    if name in PENTTINEN_RULES:
        return PenttinenAgent(net, penttinen.PenttinenRules.from_dict(record["params"]["rules"]), name)
    return QAgent(net, record["params"]["task"]["decision_interval"], name)


def load(name: str, prof: config.Profile | None = None, train_if_missing: bool = True) -> Agent:
    """The agent ``name``, built from its artifact (trained first if missing or stale and ``train_if_missing``).

    Raises:
        InputError: for an unknown name (the message lists the names), or a missing or stale
            artifact with ``train_if_missing=False``.
    """
    check_name(name)
    prof = prof or config.profile()
    if name == "expert":
        return ExpertAgent(task.training_seed(prof) + 3)
    path = artifact_path(name, prof)
    if not train_if_missing and not is_fresh(name, prof):
        why = "missing" if artifacts.read_params(path) is None else "stale (made with other parameters or code)"
        raise InputError(f"{path}: the {name!r} agent's artifact is {why}; train it with "
                         f"`python -m shipstudy train --agent {name}` (PROFILE={prof.name})")
    arrays, record = load_or_build(prof, name)
    return _from_arrays(name, arrays, record)


def _timed_build(name: str, prof: config.Profile, progress: bool) -> float:
    """:func:`load_or_build` (in this process or a worker's); returns the seconds it took."""
    t0 = time.perf_counter()
    load_or_build(prof, name, progress=progress)
    return time.perf_counter() - t0


def build_all(names, prof: config.Profile | None = None, workers: int = 1, progress: bool = True) -> dict:
    """Train (or build) every agent of ``names`` whose artifact is missing or stale.

    With ``workers > 1`` the trainings run in that many processes at once, longest first (the
    DQNs train on one thread each, so two of them on two cores take the time of one). Each
    artifact is the same as when built alone: a training's randomness comes from its own seed only.
    Everything the trainings read (reward, demonstrations, the school's runs) is made here, before
    any worker starts, so that no two processes build the same artifact.

    Returns:
        ``{name: seconds}`` of the agents built now (the ones already up to date are left out).
    """
    from tqdm.auto import tqdm

    prof = prof or config.profile()
    for name in names:
        check_name(name)
    missing = [n for n in names if not is_fresh(n, prof)]  # planning builds the upstream artifacts
    missing.sort(key=lambda n: LONGEST_FIRST.index(n) if n in LONGEST_FIRST else len(LONGEST_FIRST))
    if workers <= 1 or len(missing) <= 1:
        return {name: _timed_build(name, prof, progress) for name in missing}
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed

    bar = tqdm(total=len(missing), desc=f"agents trained ({workers} processes)", disable=not progress)
    seconds = {}
    with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn")) as pool:
        futures = {pool.submit(_timed_build, name, prof, False): name for name in missing}  # no bars
        for future in as_completed(futures):
            seconds[futures[future]] = future.result()
            bar.set_postfix_str(f"{futures[future]} in {seconds[futures[future]]:.0f} s")
            bar.update()
    bar.close()
    return {name: seconds[name] for name in missing}

