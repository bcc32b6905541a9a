"""The reward ablation and its model selection: which fit, chosen from the demonstrations alone.

The thesis fitted one reward (§4.2.6) and judged it by eye (§5.2). The study fits several, each
with 3 seeds of the network's initial weights (``Profile.irl_seeds``), and chooses one by a criterion
that reads the **held-out expert runs only** (:func:`criteria`):

* ``held-out log-likelihood``: the mean log-probability per decision of the held-out experts'
  actions under the fit's own MaxEnt policy (the finite-horizon soft-optimal policy of the
  learned reward, the policy the fit is the maximum-likelihood estimate of), from the held-out
  trajectories' start states. This is the selection criterion (:func:`select`): the candidate
  with the highest mean over the seeds.
* ``agreement`` and ``agreement on turns``: how often the learned reward's optimal policy takes
  the held-out expert's action, overall and on the rudder changes; reported beside it.

The school's hidden intent never enters a choice: this module does not import
:mod:`shipstudy.school.groundtruth`; the EVD and the correlation with the intent in the ablation
table come from :func:`shipstudy.irl.reward.recovery`, added after the selection for reporting
(``tests/test_sweep.py`` swaps the intent and gets the same selection).

**Candidates** (:func:`candidates`) are fits at the DQN's decision interval, :data:`DECISION_INTERVAL`
(the agent the reward is for decides every 5 s; Δ is set by the control problem, not selected):
both reward forms (:mod:`shipstudy.irl.forms`), two discounts per decision (a short and a
manoeuvre-long horizon) and two step sizes, all fitted by the exact likelihood gradient. The
**rows** (:func:`configurations`) add the thesis's configuration, the paper method at Δ = 1 s (its
visitation-gap update, and the same with the likelihood gradient), and both forms at Δ = 10 s,
which are shown and never selected.

The fits run on the study's parallel engine (:func:`shipstudy.parallel.map_tasks`); each fit is
an artifact of :func:`shipstudy.irl.reward.load_or_build` and depends on its settings only, so the
table is the same for any number of workers.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pandas as pd

from shipstudy import config, parallel, states
from shipstudy.demos import demonstrations
from shipstudy.irl import metrics, reward as stage
from shipstudy.irl.problem import demo_log_likelihood, start_distribution
from shipstudy.mdp import solvers

DECISION_INTERVAL = 5
"""Δ [s] of the candidates: the decision interval of the ship DQNs
(:attr:`shipstudy.agents.task.ShipTask.decision_interval`; a test keeps the two equal)."""
SEEDS = None
"""Seeds of the network's initial weights fitted for every configuration (None: ``range(prof.irl_seeds)``,
3 in the full profile)."""
CRITERION = "held-out log-likelihood"
"""The column :func:`select` maximises (mean over seeds)."""
SHORT_GAMMA, LONG_GAMMA = 0.9, 0.98
"""Discounts per decision of the candidates: at Δ = 5 s horizons ``Δ / (1 - γ)`` of 50 s and 250 s
(the ship's Nomoto time constant is 30 s; an evasion takes minutes)."""


LEARNING_RATES = (0.003, 0.01)
"""Adam step sizes of the candidates (with the likelihood objective the reward's scale stays bounded at
0.01 too, :mod:`shipstudy.irl.maxent`)."""


def candidates() -> dict[str, stage.FitSettings]:
    """The fits the selection chooses among, by name: both forms, two discounts and two step sizes,
    the likelihood objective, at :data:`DECISION_INTERVAL`."""
    out = {}
    for form in ("state", "situation"):
        for gamma in (SHORT_GAMMA, LONG_GAMMA):
            for lr in LEARNING_RATES:
                settings = stage.FitSettings(form=form, delta=DECISION_INTERVAL, gamma=gamma, lr=lr)
                out[settings.label()] = settings
    return out


def configurations() -> dict[str, stage.FitSettings]:
    """Every row of the ablation: the thesis's and the paper method's at Δ = 1 s, the candidates,
    and both forms at Δ = 10 s (at the long discount's horizon in seconds)."""
    paper_likelihood = replace(stage.PAPER, objective="likelihood")
    rows = {"thesis (library variant, Δ=1 s, γ=0.99)": stage.THESIS, stage.PAPER.label(): stage.PAPER,
            paper_likelihood.label(): paper_likelihood}
    rows.update(candidates())
    for form in ("state", "situation"):
        settings = stage.FitSettings(form=form, delta=10, gamma=round(LONG_GAMMA ** 2, 4), lr=LEARNING_RATES[-1])
        rows[settings.label()] = settings
    return rows


def criteria(reward: np.ndarray, settings: stage.FitSettings, prof: config.Profile) -> dict[str, float]:
    """The held-out criteria of one fitted reward (see the module docstring); no ground truth."""
    op = stage.operator(prof, settings.delta)
    held = demonstrations.select(stage.demos_at(prof, settings, mirror=False), "held_out")
    horizon = min(prof.irl_horizon, held.shape[1])
    start = start_distribution(held, states.N_STATES)
    _, log_policy = solvers.maxent_forward_backward(op, reward, settings.gamma, start, horizon)
    policy = solvers.optimal_policy(op, reward, stage.EVAL_GAMMA)
    return {CRITERION: demo_log_likelihood(log_policy, held, horizon),
            "agreement": metrics.action_agreement(policy, held),
            "agreement on turns": stage.turn_agreement(policy, held)}


def _fit_one(job) -> tuple[dict, np.ndarray]:
    """One (configuration, seed): fit (or load) its reward and score it on the held-out runs;
    returns the table's row and the reward."""
    name, settings, prof = job
    arrays, record = stage.load_or_build(prof, settings, progress=False)
    history = record["meta"]["history"]
    row = {"configuration": name, "seed": settings.seed, "delta": settings.delta, "form": settings.form,
           "gamma": settings.gamma, "fit seconds": history["seconds"][-1],
           **criteria(arrays["reward"], settings, prof)}
    return row, arrays["reward"]


def run(prof: config.Profile | None = None, rows: dict[str, stage.FitSettings] | None = None,
        seeds=SEEDS, workers: int | None = None, progress: bool = True) -> tuple[pd.DataFrame, dict]:
    """Fit every configuration with every seed and score it by the held-out criteria.

    Args:
        prof: run profile (default ``$PROFILE``).
        rows: the configurations by name (default :func:`configurations`).
        seeds: seeds per configuration (default ``range(prof.irl_seeds)``).
        workers: parallel fits (:func:`shipstudy.parallel.map_tasks`; default: in this process).

    Returns:
        ``(table, rewards)``: one row per (configuration, seed) with the criteria; the rewards by
        ``(configuration, seed)``.
    """
    prof = prof or config.profile()
    rows = configurations() if rows is None else rows
    seeds = range(prof.irl_seeds) if seeds is None else seeds
    jobs = [(name, replace(settings, seed=seed), prof) for name, settings in rows.items() for seed in seeds]
    for delta in sorted({s.delta for _, s, _ in jobs}):  # upstream artifacts first, here, once
        stage.operator(prof, delta)
        for mirror in (True, False):
            demonstrations.load_or_build(prof, mirror=mirror, delta=delta)
    done = parallel.map_tasks(_fit_one, jobs, workers=workers, desc="reward fits", progress=progress)
    rewards = {(name, s.seed): reward for (name, s, _), (_, reward) in zip(jobs, done)}
    return pd.DataFrame([row for row, _ in done]), rewards


def select(table: pd.DataFrame, names=None) -> str:
    """The candidate with the highest mean :data:`CRITERION` over its seeds (default candidates:
    :func:`candidates`). Reads the criterion column only."""
    names = list(candidates()) if names is None else list(names)
    means = table[table["configuration"].isin(names)].groupby("configuration")[CRITERION].mean()
    return str(means.idxmax())


def selected_settings(prof: config.Profile | None = None, workers: int | None = None,
                      progress: bool = False) -> stage.FitSettings:
    """The settings of the selected reward (its seed 0), fitting the candidates first if needed.

    A profile with a ``reward_selection`` takes that profile's selection (a navigation variant,
    :func:`shipstudy.config.navigation_variant`, takes its base profile's).
    """
    prof = prof or config.profile()
    if prof.reward_selection:
        return selected_settings(config.profile(prof.reward_selection), workers, progress)
    table, _ = run(prof, candidates(), workers=workers, progress=progress)
    return candidates()[select(table)]


def summary(table: pd.DataFrame, judged: pd.DataFrame | None = None) -> pd.DataFrame:
    """Mean and spread over seeds per configuration; ``judged`` (one row per configuration and
    seed, with ``EVD`` and ``correlation``) joined in for reporting."""
    data = table if judged is None else table.merge(judged, on=["configuration", "seed"])
    numeric = [c for c in data.columns if c not in ("configuration", "seed", "form")]
    out = data.groupby("configuration", sort=False)[numeric].mean()
    for column in (CRITERION, "EVD", "correlation"):
        if column in data:
            out[f"{column} (sd)"] = data.groupby("configuration", sort=False)[column].std(ddof=0)
    return out
