"""Scenario evaluation of agents: safety, efficiency and COLREGs behaviour (thesis §5.3, §5.4).

The thesis shows its agent in four simple situations (fig. 5.5) and one Rotterdam run (fig. 5.6)
and claims (i) full AI control, (ii) safe handling of multi-ship situations and (iii) more
efficient navigation than strict COLREGs. Here every claim gets numbers: each agent sails many
seeded variants of each scenario family (:mod:`shipstudy.evaluation.families`) and every episode is measured
from its recorded :class:`Track`:

==========================  =====================================================================
metric                      definition
==========================  =====================================================================
reached                     own ship came within 250 m of the destination
collided                    another ship came within 150 m
left channel                own ship left the channel polygon (ends the episode, as a collision)
min distance [m]            smallest distance to any ship (NaN with no ships)
min D_CPA [m]               smallest D_CPA feature over the episode (TCPA in [0, 900] s; NaN: none)
time [s]                    time to the destination, reached episodes only
path ratio                  path length / straight distance from start to end, reached only
rudder changes / min        moves of the rudder by at least 1 deg from where it was last set
COLREGs                     encounters found and judged by :mod:`shipstudy.evaluation.colregs` (rules 13-17)
==========================  =====================================================================

Aggregates carry 95 % confidence intervals: Wilson score intervals for rates and seeded
percentile bootstrap intervals for means. ``python -m shipstudy evaluate --agent NAME
--scenario FILE_OR_FAMILY`` prints the table; ``--json OUT`` keeps every episode's record.

Agents come from :mod:`shipstudy.agents.registry` (imported only when needed); any object with ``name``,
``discrete``, ``reset(env)`` and ``act(observation, env)`` will do.
"""

from __future__ import annotations

import importlib
import json
import sys
import zlib
from contextlib import contextmanager
from dataclasses import dataclass, replace
from pathlib import Path
from statistics import NormalDist

import numpy as np
from tqdm.auto import tqdm

from shipstudy import config, features
from shipstudy.evaluation import colregs, families
from shipstudy.errors import InputError
from shipstudy.geo import bearing
from shipstudy.sim import dynamics
from shipstudy.sim.env import ShipNavigationEnv
from shipstudy.sim.scenario import Scenario

CONFIDENCE = 0.95
"""Level of every confidence interval."""
N_BOOTSTRAP = 2000
"""Bootstrap resamples of a mean."""
RUDDER_CHANGE_DEG = 1.0
"""The rudder counts as moved when it is this far from where it was last set [deg]."""
SITUATIONS = ("open-water", "overtaking", "head-on", "crossing-starboard")
"""The families drawn in the thesis's fig. 5.5: destination, overtaking, head-on, crossing."""


# --- one episode ----------------------------------------------------------------------------

@dataclass
class Track:
    """What happened in one episode, step by step (``T`` recorded moments, the start included)."""

    own_pos: np.ndarray
    """Own positions ``(T, 2)`` [m, local frame]."""
    own_heading: np.ndarray
    """Own headings ``(T,)`` [deg clockwise from north]."""
    own_speed: np.ndarray
    """Own speeds ``(T,)`` [m/s]."""
    rudder: np.ndarray
    """Rudder angle in effect at each moment ``(T,)`` [deg, positive to starboard]."""
    others_pos: np.ndarray
    """Other ships' positions ``(T, n, 2)`` [m]."""
    others_heading: np.ndarray
    """Other ships' headings ``(T, n)`` [deg]."""
    others_speed: np.ndarray
    """Other ships' speeds ``(T, n)`` [m/s]."""
    valid: np.ndarray
    """Which of the ``n`` slots hold a ship ``(n,)``."""
    destination: np.ndarray
    """Own destination ``(2,)`` [m]."""
    channel: np.ndarray | None = None
    """Channel polygon ``(m, 2)`` [m], or None in open water."""
    dt: float = 1.0
    """Time between moments [s]."""

    @property
    def duration_s(self) -> float:
        return (len(self.own_pos) - 1) * self.dt

    def until(self, step: int) -> "Track":
        """The track up to and including moment ``step``."""
        cut = slice(0, step + 1)
        return replace(self, own_pos=self.own_pos[cut], own_heading=self.own_heading[cut],
                       own_speed=self.own_speed[cut], rudder=self.rudder[cut],
                       others_pos=self.others_pos[cut], others_heading=self.others_heading[cut],
                       others_speed=self.others_speed[cut])


def track_from_positions(own_pos, others_pos=None, destination=None, rudder=None,
                         dt: float = 1.0, channel=None) -> Track:
    """A :class:`Track` from positions alone (hand-made tracks, logged runs).

    Headings and speeds are those of the step to the next moment (the last moment repeats the
    one before); a ship that does not move gets speed 0 and heading 0.

    Args:
        own_pos: ``(T, 2)`` [m]; others_pos: ``(T, n, 2)`` [m] or None.
        destination: ``(2,)`` [m], default the last own position.
        rudder: ``(T,)`` [deg], default zeros.
    """
    own_pos = np.asarray(own_pos, float)
    T = len(own_pos)
    others = np.zeros((T, 0, 2)) if others_pos is None else np.asarray(others_pos, float)

    def motion(pos):  # (T, ..., 2) -> headings (T, ...), speeds (T, ...)
        step_ = np.diff(pos, axis=0)
        step_ = np.concatenate([step_, step_[-1:]], axis=0) if T > 1 else np.zeros_like(pos)
        speed = np.hypot(step_[..., 0], step_[..., 1]) / dt
        return np.where(speed > 0, bearing(step_[..., 0], step_[..., 1]), 0.0), speed

    own_heading, own_speed = motion(own_pos)
    o_heading, o_speed = motion(others)
    return Track(own_pos, own_heading, own_speed,
                 np.zeros(T) if rudder is None else np.asarray(rudder, float), others, o_heading,
                 o_speed, np.ones(others.shape[1], bool),
                 own_pos[-1].copy() if destination is None else np.asarray(destination, float),
                 channel, dt)


@dataclass
class Episode:
    """A recorded episode: the track and how it ended."""

    track: Track
    scenario: str
    reached: bool
    collided: bool
    left_channel: bool
    truncated: bool


def step(env, agent, observation):
    """One environment step by the agent: ``env.step`` for discrete agents, else a rudder angle.

    The same contract as ``shipstudy.agents.registry.step``.
    """
    action = agent.act(observation, env)
    if agent.discrete:
        return env.step(int(action))
    return env.unwrapped.step_rudder(float(action))


def _snapshot(world) -> tuple:
    return (world.own_pos[0].copy(), float(world.own_heading[0]), float(world.own_speed[0]),
            float(world.own_rudder[0]), world.others_pos[0].copy(), world.others_heading[0].copy(),
            world.others_speed[0].copy())


@contextmanager
def one_torch_thread():
    """Run with torch on one thread (if torch is in use), restoring its setting afterwards.

    Agents act on one observation at a time; for such tiny networks torch's thread pool only
    costs time (a hundredfold on a busy two-core machine).
    """
    torch = sys.modules.get("torch")
    if torch is None:
        yield
        return
    before = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        yield
    finally:
        torch.set_num_threads(before)


def run_episode(agent, scenario: Scenario, seed: int = 0) -> Episode:
    """Sail one episode of ``scenario`` with ``agent`` until arrival, collision, exit or ``max_steps``."""
    env = ShipNavigationEnv(scenario=scenario)
    obs, _ = env.reset(seed=seed)
    agent.reset(env)
    moments = [_snapshot(env.world)]
    terminated = truncated = False
    info: dict = {}
    with one_torch_thread():
        while not (terminated or truncated):
            obs, _, terminated, truncated, info = step(env, agent, obs)
            moments.append(_snapshot(env.world))
    cols = list(zip(*moments))
    T, n = len(moments), env.world.others_pos.shape[1]
    track = Track(np.array(cols[0]), np.array(cols[1]), np.array(cols[2]), np.array(cols[3]),
                  np.array(cols[4]).reshape(T, n, 2), np.array(cols[5]).reshape(T, n),
                  np.array(cols[6]).reshape(T, n), env.world.valid[0].copy(),
                  env.world.destination[0].copy(), env.scenario.channel, dynamics.DT)
    return Episode(track, env.scenario.name, bool(info.get("arrived", False)),
                   bool(info.get("collided", False)), bool(info.get("left_channel", False)),
                   bool(truncated))


# --- metrics: pure functions over tracks ------------------------------------------------------

def distances(track: Track) -> np.ndarray:
    """Distance from own ship to each other ship ``(T, n)`` [m]; ``inf`` for padding slots."""
    d = np.hypot(*np.moveaxis(track.others_pos - track.own_pos[:, None, :], -1, 0))
    return np.where(track.valid[None, :], d, np.inf)


def min_distance(track: Track) -> float:
    """Smallest distance to any other ship over the episode [m]; NaN with no ships."""
    d = distances(track)
    return float(d.min()) if d.size and np.isfinite(d).any() else float("nan")


def min_dcpa(track: Track) -> float:
    """Smallest D_CPA feature over the episode [m] (see :func:`shipstudy.features.dcpa_feature`).

    NaN with no ships (the feature would read its cap, 4200 m, throughout).
    """
    if not track.valid.any():
        return float("nan")
    d = features.dcpa_feature(track.own_pos, track.own_heading, track.own_speed, track.others_pos,
                              track.others_heading, track.others_speed,
                              np.broadcast_to(track.valid, track.others_heading.shape))
    return float(d.min())


def path_length(positions: np.ndarray) -> float:
    """Length of a polyline ``(T, 2)`` [m]."""
    return float(np.hypot(*np.diff(np.asarray(positions, float), axis=0).T).sum())


def path_ratio(positions: np.ndarray) -> float:
    """Path length over the straight distance from its first to its last point (1 = straight).

    NaN when the two ends are less than 1 m apart.
    """
    straight = float(np.hypot(*(positions[-1] - positions[0])))
    return path_length(positions) / straight if straight >= 1.0 else float("nan")


def rudder_changes(rudder: np.ndarray, threshold: float = RUDDER_CHANGE_DEG) -> int:
    """How many times the rudder was moved: steps at which it is ``threshold`` [deg] or more from
    where it was last moved to (so a slow sweep of 10 deg counts about 10 moves of 1 deg)."""
    count, last = 0, float(rudder[0])
    for r in np.asarray(rudder, float)[1:]:
        if abs(r - last) >= threshold:
            count, last = count + 1, float(r)
    return count


def rudder_changes_per_minute(rudder: np.ndarray, dt: float = 1.0) -> float:
    """Rudder activity: :func:`rudder_changes` per minute of the episode (0 for an empty one)."""
    minutes = (len(rudder) - 1) * dt / 60.0
    return rudder_changes(rudder) / minutes if minutes > 0 else 0.0


def episode_record(episode: Episode, variant: int | None = None) -> dict:
    """All metrics of an episode as a JSON-ready dict (NaN where a metric does not apply)."""
    t = episode.track
    return {
        "scenario": episode.scenario, "variant": variant, "steps": len(t.own_pos) - 1,
        "reached": episode.reached, "collided": episode.collided,
        "left_channel": episode.left_channel, "truncated": episode.truncated,
        "time_to_destination_s": t.duration_s if episode.reached else float("nan"),
        "min_distance_m": min_distance(t), "min_dcpa_m": min_dcpa(t),
        "path_ratio": path_ratio(t.own_pos) if episode.reached else float("nan"),
        "rudder_changes_per_min": rudder_changes_per_minute(t.rudder, t.dt),
        "encounters": [e.to_dict() for e in colregs.encounters(t)],
    }


# --- confidence intervals ---------------------------------------------------------------------

def wilson_interval(k: int, n: int, level: float = CONFIDENCE) -> tuple[float, float]:
    """Wilson score interval of a proportion ``k / n`` (NaNs when ``n == 0``)."""
    if n == 0:
        return float("nan"), float("nan")
    z = NormalDist().inv_cdf(0.5 + level / 2.0)
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * np.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return float(max(0.0, centre - half)), float(min(1.0, centre + half))


def bootstrap_interval(values, seed: int, level: float = CONFIDENCE,
                       n_boot: int = N_BOOTSTRAP) -> tuple[float, float]:
    """Percentile bootstrap interval of the mean of ``values`` (NaNs below two values).

    Args:
        values: ``(n,)`` finite numbers.
        seed: seeds the resampling, so the interval is the same on every run.
    """
    x = np.asarray(values, float)
    if x.size < 2:
        return float("nan"), float("nan")
    rng = np.random.default_rng(seed)
    means = x[rng.integers(0, x.size, (n_boot, x.size))].mean(axis=1)
    lo, hi = np.quantile(means, [(1 - level) / 2, (1 + level) / 2])
    return float(lo), float(hi)


def rate(flags) -> dict:
    """``{"k", "n", "rate", "lo", "hi"}`` of a list of booleans, with its Wilson interval."""
    flags = [bool(f) for f in flags]
    k, n = sum(flags), len(flags)
    lo, hi = wilson_interval(k, n)
    return {"k": k, "n": n, "rate": k / n if n else float("nan"), "lo": lo, "hi": hi}


def mean(values, seed: int) -> dict:
    """``{"n", "mean", "lo", "hi"}`` of the finite ``values``, with a bootstrap interval."""
    x = np.asarray([v for v in values if v is not None and np.isfinite(v)], float)
    lo, hi = bootstrap_interval(x, seed)
    return {"n": int(x.size), "mean": float(x.mean()) if x.size else float("nan"), "lo": lo, "hi": hi}


# --- aggregates -------------------------------------------------------------------------------

RATES = ("reached", "collided", "left_channel")
"""Per-episode flags aggregated as rates."""
MEANS = ("min_distance_m", "min_dcpa_m", "time_to_destination_s", "path_ratio",
         "rudder_changes_per_min")
"""Per-episode numbers aggregated as means."""


def success(record: dict) -> bool:
    """Reached the destination with no collision and without leaving the channel."""
    return record["reached"] and not record["collided"] and not record["left_channel"]


def colregs_summary(records: list[dict]) -> dict:
    """Per encounter type: how many, compliance rate, side passed, whether own or give-way ship acted."""
    out = {}
    found = [e for r in records for e in r["encounters"]]
    for kind in colregs.ENCOUNTER_TYPES:
        enc = [e for e in found if e["type"] == kind]
        if not enc:
            continue
        judged = [e["compliant"] for e in enc if e["compliant"] is not None]
        out[kind] = {"n": len(enc), "compliant": rate(judged),
                     "passed_port": sum(e["passed"] == "port" for e in enc),
                     "passed_starboard": sum(e["passed"] == "starboard" for e in enc),
                     "own_acted": rate(e["own_acted"] for e in enc),
                     "give_way_acted": rate(e["give_way_acted"] for e in enc)}
    judged = [e["compliant"] for e in found if e["compliant"] is not None
              and e["type"] in ("head-on", "crossing-give-way", "crossing-stand-on", "overtaking")]
    out["all"] = {"n": len(found), "compliant": rate(judged)}
    return out


def aggregate(records: list[dict], seed: int = 0) -> dict:
    """Rates (Wilson) and means (bootstrap, seeded) over episode records, plus the COLREGs summary."""
    out = {"episodes": len(records), "success": rate(success(r) for r in records)}
    for key in RATES:
        out[key] = rate(r[key] for r in records)
    for i, key in enumerate(MEANS):
        out[key] = mean([r[key] for r in records], seed=zlib.crc32(f"{seed}:{key}".encode()))
    out["colregs"] = colregs_summary(records)
    return out


# --- evaluating agents on families ----------------------------------------------------------

def load_agent(name: str, prof: config.Profile | None = None, train_if_missing: bool = True):
    """The agent called ``name`` from :mod:`shipstudy.agents.registry`, trained or loaded on demand.

    Raises:
        InputError: unknown name, no agents module in this version, or (with
            ``train_if_missing=False``) no up-to-date artifact of the agent.
    """
    try:
        agents = importlib.import_module("shipstudy.agents.registry")
    except ModuleNotFoundError as err:
        if err.name != "shipstudy.agents.registry":
            raise
        raise InputError(f"agent {name!r}: this version has no agents (shipstudy/agents.py is "
                         "missing)") from None
    return agents.load(name, prof, train_if_missing=train_if_missing)


def env_seed(seed: int, index: int, family: str) -> int:
    """The environment seed of episode ``index`` of ``family`` under the evaluation ``seed``."""
    return int(np.random.SeedSequence([int(seed), int(index), zlib.crc32(family.encode())])
               .generate_state(1)[0])


def evaluate(agent, scenario, episodes: int | None = None, seed: int | None = None,
             prof: config.Profile | None = None, progress: bool = True) -> dict:
    """Run ``agent`` on variants ``0 .. episodes-1`` of a family (or a scenario file) and measure them.

    Args:
        agent: an agent (see the module docstring).
        scenario: a family name, a family or scenario YAML path, or a :class:`families.Family`.
        episodes: how many; default the profile's ``eval_episodes`` times the family's
            ``episode_fraction``.
        seed: draws the variants and seeds the environment and the bootstrap; default the
            profile's seed.

    Returns:
        ``{"agent", "family", "source", "seed", "vessels", "episodes": [record, ...],
        "aggregates": {...}}`` (``vessels``: ships other than own in the family's base scenario;
        records: :func:`episode_record`; aggregates: :func:`aggregate`).
    """
    prof = prof or config.profile()
    family = families.load(scenario)
    n = family.n_episodes(prof.eval_episodes) if episodes is None else int(episodes)
    if n < 1:
        raise InputError(f"--episodes must be at least 1, got {n}")
    seed = prof.seed if seed is None else int(seed)
    records = []
    for i in tqdm(range(n), desc=f"{agent.name} on {family.name}", disable=not progress, leave=False):
        episode = run_episode(agent, family.variant(i, seed), env_seed(seed, i, family.name))
        records.append(episode_record(episode, i))
    return {"agent": agent.name, "family": family.name, "source": family.source, "seed": seed,
            "vessels": len(family.base.vessels), "episodes": records,
            "aggregates": aggregate(records, seed)}


def evaluate_all(agent_names, family_names=None, episodes: int | None = None,
                 seed: int | None = None, prof: config.Profile | None = None,
                 progress: bool = True, workers: int = 1) -> list[dict]:
    """:func:`evaluate` every agent on every family (default: all shipped families).

    An agent given by name is loaded afresh for each family, so that a family's numbers do not
    depend on which families came before (the shipped agents that draw, bc and expert, take their
    stream from each episode's environment seed, but an agent object passed in may carry state
    from episode to episode). Missing agents are trained first, here, once (``workers`` at a
    time); the loads for the families then only read artifacts (an artifact gone stale in the
    meantime is an error, not a silent retraining).

    Args:
        agent_names: agent names (see :func:`load_agent`) or agent objects.
        workers: with more than one, the (agent, family) evaluations of agents given by name run
            in that many worker processes; the results are the same as with one.

    Returns:
        One result per (agent, family), agents outer, in the order given.
    """
    prof = prof or config.profile()
    family_list = [families.load(f) for f in (family_names or families.names())]
    named = [a for a in agent_names if isinstance(a, str)]
    if workers > 1 and len(named) > 1:  # train what is missing, in parallel, before any evaluation
        importlib.import_module("shipstudy.agents.registry").build_all(named, prof, workers=workers, progress=progress)
    for a in named:  # (and check every name) here, once, before any worker starts
        load_agent(a, prof)
    jobs = [(a, f, episodes, seed, prof) for a in agent_names for f in family_list]
    bar = tqdm(total=len(jobs), desc="evaluations", disable=not progress)
    if workers <= 1 or not all(isinstance(a, str) for a in agent_names):
        out = []
        for job in jobs:
            out.append(_evaluate_job(*job))
            bar.update()
    else:
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor

        with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn")) as pool:
            futures = [pool.submit(_evaluate_job, *job) for job in jobs]
            for f in futures:
                f.add_done_callback(lambda _: bar.update())
            out = [f.result() for f in futures]
    bar.close()
    return out


def _evaluate_job(agent, family, episodes, seed, prof) -> dict:
    """One (agent, family) evaluation; an agent given by name is loaded for it from its artifact."""
    if isinstance(agent, str):
        agent = load_agent(agent, prof, train_if_missing=False)
    return evaluate(agent, family, episodes, seed, prof, progress=False)


def pooled(results: list[dict], agent: str, family_names=None, seed: int = 0) -> dict:
    """Aggregates of one agent's episodes pooled over families (all, or those named)."""
    records = [r for res in results if res["agent"] == agent
               and (family_names is None or res["family"] in family_names) for r in res["episodes"]]
    return aggregate(records, seed)


# --- tables -----------------------------------------------------------------------------------

MEAN_COLUMNS = {"min_distance_m": ("min dist [m]", 0), "min_dcpa_m": ("min D_CPA [m]", 0),
                "time_to_destination_s": ("time [s]", 0), "path_ratio": ("path ratio", 3),
                "rudder_changes_per_min": ("rudder / min", 1)}
"""Display name and decimals of each mean in the tables."""
JUDGED = ("head-on", "crossing-give-way", "crossing-stand-on", "overtaking")
"""Encounter types whose COLREGs compliance the tables show."""


def format_rate(d: dict) -> str:
    """``"83 % (44-97)"``: a rate in percent with its interval; ``-`` when nothing was counted."""
    if not d["n"]:
        return "-"
    return f"{100 * d['rate']:.0f} % ({100 * d['lo']:.0f}-{100 * d['hi']:.0f})"


def format_mean(d: dict, digits: int) -> str:
    """``"1.05 (1.02-1.09)"``, ``"-0.15 (-0.34 to -0.02)"``: a mean with its interval; ``-`` when
    there are no values."""
    if not d["n"]:
        return "-"
    text = f"{d['mean']:.{digits}f}"
    if not np.isfinite(d["lo"]):
        return text
    dash = " to " if d["lo"] < 0 else "-"
    return text + f" ({d['lo']:.{digits}f}{dash}{d['hi']:.{digits}f})"


def summary_row(agg: dict) -> dict[str, str]:
    """One table row of display strings from :func:`aggregate`'s output."""
    row = {"episodes": str(agg["episodes"]), "success": format_rate(agg["success"]),
           "reached": format_rate(agg["reached"]), "collided": format_rate(agg["collided"]),
           "left channel": format_rate(agg["left_channel"])}
    for key, (label, digits) in MEAN_COLUMNS.items():
        row[label] = format_mean(agg[key], digits)
    row["COLREGs"] = format_rate(agg["colregs"]["all"]["compliant"])
    return row


def table(results: list[dict], by_agent: bool = False, seed: int = 0):
    """The metrics table (pandas DataFrame of display strings).

    Args:
        results: from :func:`evaluate` / :func:`evaluate_all`.
        by_agent: pool each agent's episodes over all families (one row per agent) instead of
            one row per (agent, family).
    """
    import pandas as pd

    if by_agent:
        agents = list(dict.fromkeys(r["agent"] for r in results))
        rows = {a: summary_row(pooled(results, a, seed=seed)) for a in agents}
        return pd.DataFrame.from_dict(rows, orient="index").rename_axis("agent")
    index = pd.MultiIndex.from_tuples([(r["agent"], r["family"]) for r in results],
                                      names=["agent", "family"])
    return pd.DataFrame([summary_row(r["aggregates"]) for r in results], index=index)


def pivot(results: list[dict], key: str = "success"):
    """One rate (``success``, ``reached``, ``collided``, ``left_channel``) by agent and family."""
    import pandas as pd

    cells = {(r["agent"], r["family"]): format_rate(r["aggregates"][key]) for r in results}
    agents = list(dict.fromkeys(a for a, _ in cells))
    fams = list(dict.fromkeys(f for _, f in cells))
    return pd.DataFrame([[cells.get((a, f), "") for f in fams] for a in agents],
                        index=pd.Index(agents, name="agent"), columns=fams)


def colregs_table(results: list[dict], seed: int = 0):
    """COLREGs by agent, pooled over families: compliance per encounter type and passing sides."""
    import pandas as pd

    rows = {}
    for a in dict.fromkeys(r["agent"] for r in results):
        c = pooled(results, a, seed=seed)["colregs"]
        row = {kind: format_rate(c[kind]["compliant"]) if kind in c else "-" for kind in JUDGED}
        if "head-on" in c:
            row["head-on passed port / stbd"] = (f"{c['head-on']['passed_port']} / "
                                                 f"{c['head-on']['passed_starboard']}")
        if "crossing-give-way" in c:
            row["give-way acted"] = format_rate(c["crossing-give-way"]["own_acted"])
        row["all judged"] = format_rate(c["all"]["compliant"])
        rows[a] = row
    return pd.DataFrame.from_dict(rows, orient="index").rename_axis("agent").fillna("-")


def episodes_frame(episodes: list[Episode]):
    """One row of metrics per recorded episode (pandas DataFrame, numbers rounded for reading)."""
    import pandas as pd

    rows = []
    for ep in episodes:
        rec = episode_record(ep)
        rows.append({"scenario": rec["scenario"], "outcome": outcome(ep),
                     "time [s]": rec["steps"] * ep.track.dt, "min dist [m]": rec["min_distance_m"],
                     "min D_CPA [m]": rec["min_dcpa_m"], "path ratio": rec["path_ratio"],
                     "rudder / min": rec["rudder_changes_per_min"],
                     "encounters": len(rec["encounters"]),
                     "COLREGs compliant": sum(e["compliant"] is True for e in rec["encounters"])})
    return pd.DataFrame(rows).set_index("scenario").round(
        {"min dist [m]": 0, "min D_CPA [m]": 0, "path ratio": 3, "rudder / min": 1})


def encounters_frame(episode: Episode):
    """The COLREGs encounters of one episode, one row per other ship met (pandas DataFrame)."""
    import pandas as pd

    rows = [e.to_dict() for e in colregs.encounters(episode.track)]
    columns = list(colregs.Encounter.__dataclass_fields__)
    return pd.DataFrame(rows, columns=columns).set_index("ship").round(
        {"onset_s": 0, "cpa_s": 0, "distance_m": 0})


def markdown(df) -> str:
    """A DataFrame as a GitHub markdown table (index included), without extra packages."""
    names = [n or "" for n in df.index.names]
    header = names + [str(c) for c in df.columns]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for idx, row in zip(df.index, df.itertuples(index=False)):
        keys = list(idx) if isinstance(idx, tuple) else [idx]
        lines.append("| " + " | ".join(str(v) for v in [*keys, *row]) + " |")
    return "\n".join(lines)


# --- the thesis's claims, read from the numbers ---------------------------------------------------

CLAIM_BAR = 0.8
"""A claim on success is read as supported when the lower 95 % bound of the success rate is at
least this, and as not supported when the upper bound is below it."""
THESIS_AGENT = "irl-dqn"
"""The thesis's agent: a DQN steering by the Deep MaxEnt IRL reward."""


def _verdict(d: dict) -> str:
    if not d["n"]:
        return "not tested (no episodes)"
    if d["lo"] >= CLAIM_BAR:
        return "supported"
    if d["hi"] < CLAIM_BAR:
        return "not supported"
    return f"not settled by {d['n']} episodes"


def _pct(d: dict) -> str:
    return f"{d['k']} of {d['n']} ({format_rate(d)})"


def _claim_control(results: list[dict], agent: str, seed: int) -> str:
    agg = pooled(results, agent, seed=seed)
    mine = [r for r in results if r["agent"] == agent]
    worst = min(mine, key=lambda r: r["aggregates"]["success"]["rate"])
    return (f"**1. Full AI control.** {agent} steered alone, by rudder only, in {agg['episodes']} "
            f"episodes over {len(mine)} families. It reached its destination without collision or "
            f"leaving the channel in {_pct(agg['success'])}; it collided in "
            f"{_pct(agg['collided'])} and left the channel in {_pct(agg['left_channel'])}. Its "
            f"weakest family was {worst['family']} ({format_rate(worst['aggregates']['success'])}). "
            f"Read against a bar of {100 * CLAIM_BAR:.0f} % success at the lower 95 % bound, the "
            f"claim is **{_verdict(agg['success'])}** in these runs.")


def _claim_multi(results: list[dict], agent: str, seed: int) -> str:
    multi = sorted({r["family"] for r in results if r["vessels"] >= 2})
    if not multi:
        return "**2. Multi-ship situations.** Not tested: no family with two or more other ships."
    agg = pooled(results, agent, multi, seed)
    text = (f"**2. Multi-ship situations.** On {', '.join(multi)} ({agg['episodes']} episodes), "
            f"{agent} succeeded in {_pct(agg['success'])} and collided in {_pct(agg['collided'])}; "
            f"its mean smallest distance to another ship was "
            f"{format_mean(agg['min_distance_m'], 0)} m.")
    others = [a for a in dict.fromkeys(r["agent"] for r in results) if a != agent]
    if others:
        text += " For comparison: " + "; ".join(
            f"{a} {format_rate(pooled(results, a, multi, seed)['success'])}" for a in others) + "."
    return text + f" Against the same bar, the claim is **{_verdict(agg['success'])}** here."


def paired_difference(results: list[dict], agent: str, other: str, key: str = "path_ratio",
                      family_names=None, seed: int = 0) -> dict:
    """Mean of ``agent``'s minus ``other``'s ``key`` over the episodes both have a value for.

    Both agents sail the same variants (same family, variant and seed), so the episodes pair up;
    the interval is a seeded bootstrap of the paired differences.

    Returns:
        ``{"n", "mean", "lo", "hi"}`` as :func:`mean`.
    """
    def values(name):
        return {(res["family"], rec["variant"]): rec[key] for res in results
                if res["agent"] == name and (family_names is None or res["family"] in family_names)
                for rec in res["episodes"] if np.isfinite(rec[key])}

    mine, theirs = values(agent), values(other)
    return mean([mine[k] - theirs[k] for k in mine if k in theirs], seed)


def _claim_efficiency(results: list[dict], agent: str, seed: int) -> str:
    head = "**3. More efficient than strict COLREGs.** "
    traffic = sorted({r["family"] for r in results if r["vessels"] >= 1})
    aggs = {a: pooled(results, a, traffic, seed) for a in dict.fromkeys(r["agent"] for r in results)}
    rivals = {a: g for a, g in aggs.items() if a != agent and g["colregs"]["all"]["compliant"]["n"]}
    if not rivals or not traffic:
        return head + "Not tested: it needs other agents' encounters to compare with."
    ref = max(rivals, key=lambda a: rivals[a]["colregs"]["all"]["compliant"]["rate"])
    me, them = aggs[agent]["colregs"]["all"]["compliant"], aggs[ref]["colregs"]["all"]["compliant"]
    text = (f"{head}In the families with traffic, the most COLREGs-compliant other agent is {ref}: "
            f"compliance {format_rate(them)}, against {format_rate(me)} for {agent}; success "
            f"{format_rate(aggs[ref]['success'])} against {format_rate(aggs[agent]['success'])}. ")
    if not me["n"] or them["rate"] <= me["rate"]:
        return text + (f"No other agent follows the rules more closely than {agent}, so there is no "
                       "stricter agent to be more efficient than: **not tested** here.")
    diff = paired_difference(results, agent, ref, "path_ratio", traffic, seed)
    text += (f"On the {diff['n']} variants both reached, {agent}'s path ratio minus {ref}'s is "
             f"{format_mean(diff, 3)}. ")
    if aggs[agent]["success"]["hi"] < aggs[ref]["success"]["lo"]:
        return text + ("Its success rate is measurably lower than the stricter agent's, and shorter "
                       "paths on the few variants it does reach are not more efficient navigation: "
                       "the claim is **not supported**.")
    if diff["n"] < 2:
        return text + "Too few episodes reached by both to compare path lengths: **not tested**."
    if diff["hi"] < 0:
        return text + ("Its paths are measurably shorter than the stricter agent's: the claim is "
                       "**supported** on path length.")
    if diff["lo"] > 0:
        return text + "Its paths are measurably longer: the claim is **not supported**."
    return text + "The interval holds 0: **no difference in efficiency is shown**."


def reading(results: list[dict], agent: str = THESIS_AGENT, seed: int = 0) -> str:
    """A plain reading of the thesis's three claims, written from the numbers in ``results``.

    Every figure quoted is computed here from the episode records; the verdicts follow the
    stated rules (:data:`CLAIM_BAR`, non-overlapping 95 % intervals), nothing else.
    """
    if agent not in {r["agent"] for r in results}:
        agent = results[0]["agent"]
    return "\n\n".join([_claim_control(results, agent, seed), _claim_multi(results, agent, seed),
                        _claim_efficiency(results, agent, seed)])


def write_results(results: list[dict], prof: config.Profile | None = None, path=None,
                  agent: str = THESIS_AGENT) -> Path:
    """Write the comparison tables and the reading as markdown (default ``figure_path("results.md")``)."""
    prof = prof or config.profile()
    path = Path(path) if path is not None else config.figure_path("results.md", prof)
    seed = results[0]["seed"] if results else prof.seed
    parts = [
        "# Scenario evaluation (thesis §5.3, §5.4)",
        f"Written by `shipstudy.evaluation.evaluate.write_results` (notebook 06), profile `{prof.name}`, seed "
        f"{seed}. Rates are in percent with 95 % Wilson intervals, means with 95 % bootstrap "
        "intervals; success = reached without collision or leaving the channel.",
        "## All families pooled, by agent", markdown(table(results, by_agent=True, seed=seed)),
        "## Success by agent and family", markdown(pivot(results, "success")),
        "## COLREGs compliance by encounter type (rules 13-17)", markdown(colregs_table(results, seed)),
        "## Every agent on every family", markdown(table(results)),
        "## What the numbers say about the thesis's claims", reading(results, agent, seed),
    ]
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n\n".join(parts) + "\n")
    return path


# --- figures: the thesis's fig. 5.5 and fig. 5.6 ----------------------------------------------

def draw_moment(ax, track: Track, step: int | None = None, title: str | None = None,
                half_width_m: float | None = None, scale: float = 3.0):
    """Draw a track up to moment ``step`` (default: the end), optionally zoomed on own ship.

    Args:
        half_width_m: show a square of this half width [m] around own ship; None: everything.
        scale: ship outlines drawn this many times their real size.
    """
    from shipstudy.sim import render

    step = len(track.own_pos) - 1 if step is None else int(np.clip(step, 0, len(track.own_pos) - 1))
    part = track.until(step)
    render.draw(ax, part.own_pos, part.own_heading[-1], part.others_pos, part.others_heading[-1],
                track.destination, track.channel, scale, title)
    if half_width_m is not None:
        centre, half = part.own_pos[-1], half_width_m
    else:  # a square around everything drawn, so that panels side by side share a shape
        pts = np.concatenate([part.own_pos, part.others_pos.reshape(-1, 2), track.destination[None]])
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        centre, half = (lo + hi) / 2, 0.55 * float(np.max(hi - lo)) + 300.0
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.locator_params(nbins=5)
    return ax


def outcome(episode: Episode) -> str:
    """A few words on how an episode ended."""
    if episode.collided:
        return "collision"
    if episode.left_channel:
        return "left the channel"
    return "reached" if episode.reached else "time out"


def situations_figure(agent, seed: int = 0, names=SITUATIONS, variant: int | None = None):
    """The thesis's fig. 5.5: the agent in the four simple situations, drawn at the episode's end.

    Args:
        agent: the agent to sail them.
        names: four family names.
        variant: which variant of each family (None: the nominal scenario).

    Returns:
        ``(figure, episodes)``.
    """
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2, figsize=(9, 9), dpi=100)
    episodes = []
    for i, (ax, name) in enumerate(zip(axes.flat, names)):
        family = families.load(name)
        scenario = family.nominal() if variant is None else family.variant(variant, seed)
        episode = run_episode(agent, scenario, env_seed(seed, i, name))
        episodes.append(episode)
        d = min_distance(episode.track)
        extra = f", closest {d:.0f} m" if np.isfinite(d) else ""
        draw_moment(ax, episode.track, title=f"{name}: {outcome(episode)}, "
                    f"{episode.track.duration_s:.0f} s{extra}")
        ax.title.set_fontsize(9)
    fig.suptitle(f"{agent.name} in the four simple situations (thesis fig. 5.5)")
    fig.tight_layout()
    return fig, episodes


def stage_moments(track: Track, stages: dict[str, list[int]], lead_s: float = 180.0) -> dict:
    """Two moments per stage: ``lead_s`` before and after own ship is nearest the stage's ships.

    Returns:
        ``{stage: (step_before, step_after)}`` clipped to the episode, or ``{stage: None}`` for a
        stage the run never got to (still nearing its ships, not collided with one, at the end).
    """
    d = distances(track)
    last = len(track.own_pos) - 1
    lead = int(round(lead_s / track.dt))
    out = {}
    for name, ships in stages.items():
        near = d[:, ships].min(axis=1)
        nearest = int(np.argmin(near))
        unreached = nearest == last and near[last] >= dynamics.COLLISION_DISTANCE
        out[name] = None if unreached else (max(0, nearest - lead), min(last, nearest + lead))
    return out


def rotterdam_figure(episode: Episode, family, lead_s: float = 180.0, half_width_m: float = 2500.0):
    """The thesis's fig. 5.6: the whole channel run on top, then each stage at a pair of moments.

    Args:
        episode: a run of the family (e.g. ``run_episode(agent, family.variant(0, seed))``).
        family: the family (name or :class:`families.Family`), for its ``stages``.
        lead_s: the moments are this long before and after own ship is nearest the stage's ships.
        half_width_m: half width of the square shown around own ship at each moment [m].
    """
    import matplotlib.pyplot as plt

    family = families.load(family)
    moments = stage_moments(episode.track, family.stages, lead_s)
    fig = plt.figure(figsize=(10, 3 + 4 * len(moments)), dpi=100)
    grid = fig.add_gridspec(1 + len(moments), 2, height_ratios=[0.7] + [1.0] * len(moments))
    overview = fig.add_subplot(grid[0, :])
    end = f"{outcome(episode)} after {episode.track.duration_s:.0f} s"
    draw_moment(overview, episode.track, scale=1.0, title=f"{episode.scenario}: {end}")
    overview.set_aspect("auto")
    if episode.track.channel is not None:  # the channel and a margin, not the traffic far off it
        lo, hi = episode.track.channel.min(axis=0), episode.track.channel.max(axis=0)
        overview.set_xlim(lo[0] - 1000.0, hi[0] + 1000.0)
        overview.set_ylim(lo[1] - 2500.0, hi[1] + 2500.0)
    for row, (stage, steps) in enumerate(moments.items(), start=1):
        if steps is None:
            ax = fig.add_subplot(grid[row, :])
            ax.text(0.5, 0.5, f"{stage}: not reached (the run ended: {end})", ha="center",
                    va="center", transform=ax.transAxes)
            ax.set_axis_off()
            continue
        for col, t in enumerate(steps):
            ax = fig.add_subplot(grid[row, col])
            draw_moment(ax, episode.track, t, f"{stage}: t = {t * episode.track.dt:.0f} s",
                        half_width_m, scale=2.0)
            ax.title.set_fontsize(9)
    fig.tight_layout()
    return fig


# --- command line -----------------------------------------------------------------------------

def json_safe(obj):
    """``obj`` with NaN and infinities replaced by None and NumPy scalars by Python ones."""
    if isinstance(obj, dict):
        return {k: json_safe(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [json_safe(v) for v in obj]
    if isinstance(obj, (bool, np.bool_)):
        return bool(obj)
    if isinstance(obj, (int, np.integer)):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        return float(obj) if np.isfinite(obj) else None
    return obj


def resolve_families(spec: str) -> list:
    """The families a ``--scenario`` argument names: ``all``, a shipped name or a YAML file."""
    return [families.load(n) for n in families.names()] if spec == "all" else [families.load(spec)]


def add_arguments(parser) -> None:
    """Arguments of ``python -m shipstudy evaluate``."""
    parser.add_argument("--agent", required=True,
                        help="agent name, as shipstudy.agents.registry knows it (e.g. irl-dqn, expert)")
    parser.add_argument("--scenario", required=True, metavar="FILE_OR_FAMILY",
                        help="a scenario or family YAML file, a shipped family name "
                             f"({', '.join(families.names())}), or 'all'")
    parser.add_argument("--episodes", type=int, default=None,
                        help="episodes per family (default: the profile's eval_episodes, times "
                             "the family's episode_fraction)")
    parser.add_argument("--seed", type=int, default=None, help="default: the profile's seed")
    parser.add_argument("--json", default=None, metavar="OUT",
                        help="write every episode's record and the aggregates to this JSON file")


def run(args) -> int:
    """Evaluate one agent, print the table, optionally write the JSON. Bad input: InputError."""
    prof = config.profile()
    family_list = resolve_families(args.scenario)  # a bad file fails before any agent is trained
    if args.episodes is not None and args.episodes < 1:
        raise InputError(f"--episodes must be at least 1, got {args.episodes}")
    agent = load_agent(args.agent, prof)
    results = [evaluate(agent, f, args.episodes, args.seed, prof) for f in family_list]
    with_index = table(results).droplevel("agent")
    print(f"agent {agent.name}, profile {prof.name}, seed {results[0]['seed']}")
    print(with_index.to_string())
    if args.json:
        out = Path(args.json)
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(json.dumps(json_safe({"agent": agent.name, "profile": prof.name,
                                             "results": results}), indent=1) + "\n")
        print(f"wrote {out}")
    return 0
