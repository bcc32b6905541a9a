"""The reward learned under the simulator's dynamics that the agents steer by: candidates, criterion, choice.

The candidates (:func:`candidates`) are the trajectory fits (:mod:`shipstudy.irl.manoeuvre_reward`:
linear and deep, each with the ``local`` and the ``wide`` library, each at a 60-s and a 120-s
horizon) and ML-IRL (:mod:`shipstudy.agents.mlirl`), each fitted with ``Profile.irl_seeds`` seeds.
They are scored on the **held-out runs only** (:func:`scores`):

* ``held-out plan log-likelihood`` (the criterion, :data:`CRITERION`): the mean log-probability of
  the held-out experts' demonstrated plans among the candidates of one common library, at each
  reward's own best scale (:func:`shipstudy.irl.manoeuvre_reward.held_out_log_likelihood`);
  the candidate with the highest mean over its seeds is chosen (:func:`select`);
* ``D_CPA visitation gap`` (reported beside it, seed 0): the total-variation distance between the
  D_CPA windows of the reward's planner, sailed from held-out situations, and the experts'
  (:mod:`shipstudy.agents.visitation`), with the planner's collisions and channel exits.

The school's intent is never read here (``tests/test_selection.py`` checks the imports and that
swapping the intent changes nothing); the notebook joins the recovery measures after the choice.
The scored table is an artifact (:func:`load_or_build`), rebuilt when any candidate's reward changes.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import replace

import numpy as np
import pandas as pd

from shipstudy import artifacts, config, parallel
from shipstudy.agents import mlirl, visitation
from shipstudy.irl import manoeuvre_reward as trajectory_stage
from shipstudy.irl.feature_reward import FeatureReward
from shipstudy.manoeuvres import library as lib, stage as manoeuvres

CRITERION = "held-out plan log-likelihood"
"""The column :func:`select` maximises (mean over seeds)."""
FORMAT = 1
"""Version of the selection artifact's layout."""
MLIRL = "ML-IRL"
"""The name of the ML-IRL candidate."""


def candidates() -> dict[str, object]:
    """The candidates by name: eight :class:`~shipstudy.irl.manoeuvre_reward.TrajectorySettings` and ML-IRL's."""
    out: dict[str, object] = {}
    for method in ("linear", "deep"):
        for kind in ("local", "wide"):
            for horizon in (60, 120):
                settings = trajectory_stage.TrajectorySettings(method=method, kind=kind, horizon_s=horizon)
                out[settings.label()] = settings
    out[MLIRL] = mlirl.MLIRLSettings()
    return out


def reward(prof: config.Profile, settings, progress: bool = False) -> tuple[FeatureReward, dict]:
    """A candidate's reward and its record (fitted first if needed)."""
    if isinstance(settings, mlirl.MLIRLSettings):
        arrays, record = mlirl.load_or_build(prof, settings, progress)
    else:
        arrays, record = trajectory_stage.load_or_build(prof, settings, progress)
    return FeatureReward.from_arrays(arrays), record


def _score(job) -> dict:
    """One (candidate, seed): its reward fitted (or loaded) and scored on the held-out runs."""
    name, settings, prof, seed, with_planner = job
    r, _ = reward(prof, replace(settings, seed=seed))
    row = {"candidate": name, "seed": seed, CRITERION: trajectory_stage.held_out_log_likelihood(r, prof)}
    if with_planner:
        found = visitation.criterion(visitation.planner_policy(r), prof)
        row.update({"D_CPA visitation gap": found["gap"], "planner collided": found["collided"],
                    "planner left channel": found["left_channel"]})
    return row


def _upstream(prof: config.Profile, progress: bool) -> None:
    """Every manoeuvres artifact the candidates and the criterion read, made here, once, before workers start."""
    for library in sorted({(s.kind, s.horizon_s) for s in candidates().values() if hasattr(s, "kind")}):
        manoeuvres.load_or_build(prof, lib.Library(*library), progress=progress)
    manoeuvres.load_or_build(prof, trajectory_stage.EVALUATION, runs="held_out", progress=progress)


def load_or_build(prof: config.Profile | None = None, workers: int | None = None,
                  progress: bool = True) -> tuple[dict[str, np.ndarray], dict]:
    """The scored candidates (every seed) as an artifact: arrays of the table's columns, ``meta["selected"]``."""
    prof = prof or config.profile()
    if prof.reward_selection:
        return load_or_build(config.profile(prof.reward_selection), workers, progress)
    _upstream(prof, progress)
    seeds = range(prof.irl_seeds)
    jobs = [(name, s, prof, seed, seed == 0) for name, s in candidates().items() for seed in seeds]
    records = parallel.map_tasks(_record, [(s, prof, seed) for _, s, _, seed, _ in jobs], workers=workers,
                                 desc="simulator-dynamics rewards", progress=progress)
    params = {"stage": "reward selection", "format": FORMAT, "criterion": CRITERION,
              "candidates": {f"{j[0]}#{j[3]}": r for j, r in zip(jobs, records)},
              "visitation": {"horizon_s": visitation.HORIZON_S, "situations": prof.visitation_situations,
                             "seed": visitation.SEED}}

    def make():
        rows = parallel.map_tasks(_score, jobs, workers=workers, desc="criteria", progress=progress)
        table = pd.DataFrame(rows)
        columns = {c: table[c].to_numpy() for c in table.columns}
        columns = {c: v.astype(str) if v.dtype == object else v for c, v in columns.items()}
        return columns, {"selected": select(table)}

    digest = hashlib.sha256(json.dumps(sorted(params["candidates"]), default=str).encode()).hexdigest()[:8]
    return artifacts.load_or_build(config.processed_path(f"reward-selection-{digest}.npz", prof), params, make,
                                   progress=progress)


def _record(job) -> dict:
    settings, prof, seed = job
    return reward(prof, replace(settings, seed=seed))[1]["params"]


def table(arrays: dict[str, np.ndarray]) -> pd.DataFrame:
    """The scored candidates of :func:`load_or_build` as a DataFrame."""
    return pd.DataFrame({k: v for k, v in arrays.items()})


def select(scored: pd.DataFrame) -> str:
    """The candidate with the highest mean :data:`CRITERION` over its seeds (reads that column only)."""
    return str(scored.groupby("candidate")[CRITERION].mean().idxmax())


def selected(prof: config.Profile | None = None, workers: int | None = None) -> tuple[str, FeatureReward, dict]:
    """``(name, reward, record)`` of the selected candidate at seed 0."""
    prof = prof or config.profile()
    _, record = load_or_build(prof, workers, progress=False)
    name = record["meta"]["selected"]  # a navigation variant: its base profile's choice, fitted on its own runs
    r, r_record = reward(prof, candidates()[name])
    return name, r, r_record


def summary(scored: pd.DataFrame) -> pd.DataFrame:
    """Per candidate: the criterion's mean and spread over seeds, and the seed-0 behaviour columns."""
    by = scored.groupby("candidate", sort=False)
    out = by[[CRITERION]].mean()
    out[f"{CRITERION} (sd)"] = by[CRITERION].std(ddof=0)
    out["seeds"] = by["seed"].count()
    first = scored[scored["seed"] == 0].set_index("candidate")
    for column in ("D_CPA visitation gap", "planner collided", "planner left channel"):
        if column in first:
            out[column] = first[column]
    return out
