"""Why the deep fit fell behind on a second objectworld, measured: the factor table and the comparison.

Thesis §2.4.3, §4.2.6, §5.2. Issue 28: on Levine's objectworld as a reviewer wrote it
(:class:`shipstudy.irl.objectworld.ReviewerWorld`: two features, Chebyshev distances over 16),
the study's deep fit (:func:`shipstudy.irl.maxent.deep_maxent_irl`) fell behind its own linear
MaxEnt and far behind a plain implementation of Wulfmeier et al.'s Algorithm 1
(:func:`shipstudy.irl.reference.wulfmeier_reference`). This module measures each way in which the
study's fit differed from the plain one, one at a time, on seeded instances of both generators
(the reviewer's and the study's own, :func:`shipstudy.irl.objectworld.make_objectworld`), each with
64 greedy-optimal demonstrations of 32 steps from uniform starts, ``gamma = 0.9``, 200 epochs at
the step size 0.01 of the issue:

* :data:`ROWS` are the fits: the study's fit as it was before issue 28 (``standardise=False``),
  that fit with one factor changed (the objective, the backward pass, the horizon, the initial
  weights, the gradient's scale, the activation, the features' scale), the study's fit as it is
  now and with its options, Algorithm 1 inside the study's fit, the plain reference, linear MaxEnt;
* :func:`load_or_build` fits every row on every instance (an artifact, fitted once per code);
* :func:`factor_table` is the mean and spread of the EVD per row and generator, with the
  *linear share* of the learned reward (the R² of its least-squares fit by the features and a
  constant: 1 for a reward linear in the features, which cannot express the objectworld's);
* :func:`comparison_table` is the study's fit against linear MaxEnt and the plain reference;
* :func:`readings_markdown` writes what the numbers say, from the numbers.

The EVD (:func:`shipstudy.irl.objectworld.evd`) is judged from uniform starts, ``gamma = 0.9``.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from shipstudy import artifacts, config, parallel
from shipstudy.irl import maxent, objectworld as ow, problem, reference

GAMMA = 0.9
"""Discount of the demonstrators, of every fit and of the EVD."""
N_DEMOS, LENGTH = 64, 32
"""Demonstrations per instance and their length [steps]."""
N_INSTANCES = 10
"""Instances of each generator (world seeds ``0 .. N - 1``, demonstration seeds ``1000 + k``)."""
EPOCHS = 200
"""Epochs of every fit."""
CHECK_INSTANCES = 3
"""Instances of each generator for a profile with fewer IRL epochs than :data:`EPOCHS` (``quick``):
a check that the tables are made, not the measurement (:func:`sizes`)."""
LR = 0.01
"""Adam step size of every deep fit, the issue's (the study's default is 0.003)."""
LINEAR_LR = 0.05
"""Adam step size of linear MaxEnt (its default)."""
GENERATORS = {"reviewer": "the reviewer's objectworld (issue 28)", "levine": "the study's objectworld (Levine)"}
"""The two generators, by key, with their names in the tables."""

BEFORE = {"standardise": False}
"""The study's deep fit before issue 28: the features as given (with :data:`LR`, defaults otherwise)."""
ROWS: dict[str, tuple[str, dict]] = {
    "before: the study's fit before issue 28": ("deep", BEFORE),
    "before, objective: visitation gap": ("deep", {**BEFORE, "objective": "visitation"}),
    "before, backward: stationary soft VI": ("deep", {**BEFORE, "backward": "stationary"}),
    "before, horizon: 16 of the 32 steps": ("deep", {**BEFORE, "horizon": 16}),
    "before, initial weights: seed 1": ("deep", {**BEFORE, "seed": 1}),
    "before, gradient in visits per demo": ("deep", {**BEFORE, "l2": 1e-4 / LENGTH}),
    "before, activation: ReLU": ("deep", {**BEFORE, "activation": "relu"}),
    "before, step size 0.03": ("deep", {**BEFORE, "lr": 0.03}),
    "before, features centred only": ("deep", {**BEFORE, "inputs": "centred"}),
    "before, features scaled only": ("deep", {**BEFORE, "inputs": "scaled"}),
    "the study's fit (features standardised)": ("deep", {}),
    "the study's fit, visitation gap": ("deep", {"objective": "visitation"}),
    "the study's fit, stationary soft VI": ("deep", {"backward": "stationary"}),
    "the study's fit, ReLU": ("deep", {"activation": "relu"}),
    "Algorithm 1 in the study's fit": ("deep", {**BEFORE, "objective": "visitation", "backward": "stationary",
                                                 "activation": "relu", "l2": 1e-4 / LENGTH}),
    "plain reference (Algorithm 1)": ("reference", {}),
    "plain reference, features standardised": ("reference", {"standardise": True}),
    "linear MaxEnt": ("linear", {}),
    "the true reward": ("truth", {}),
}
"""Every fit of the tables: ``label -> (method, options)``. ``deep`` rows call
:func:`shipstudy.irl.maxent.deep_maxent_irl` with :data:`LR` and these options; "gradient in visits
per demo" is the plain implementation's unscaled gradient (visits per trajectory, not per step),
which for Adam is the same update as the weight decay divided by the length; "centred only" and
"scaled only" give the fit as it was the two halves of the standardisation; ``reference`` rows
call :func:`shipstudy.irl.reference.wulfmeier_reference`; ``linear`` is
:func:`shipstudy.irl.maxent.maxent_irl`; ``truth`` is the world's own reward, a reference for the
other columns (its EVD is 0)."""
FIT, BEFORE_ROW = "the study's fit (features standardised)", "before: the study's fit before issue 28"
REFERENCE, LINEAR, TRUTH = "plain reference (Algorithm 1)", "linear MaxEnt", "the true reward"
COMPARED = (FIT, BEFORE_ROW, REFERENCE, LINEAR)
"""The rows :func:`comparison_table` reads (what notebook 04 fits: the factor table needs every row)."""


def sizes(prof: config.Profile) -> tuple[int, int]:
    """``(n_instances, epochs)`` of a profile's tables: :data:`N_INSTANCES` and :data:`EPOCHS` (the
    issue's) when the profile fits the study's rewards with at least as many epochs (``full``), else
    :data:`CHECK_INSTANCES` and the profile's own IRL epochs."""
    if prof.irl_epochs >= EPOCHS:
        return N_INSTANCES, EPOCHS
    return CHECK_INSTANCES, prof.irl_epochs


def instance(generator: str, k: int) -> tuple[ow.GridWorld, np.ndarray]:
    """Instance ``k`` of a generator (:data:`GENERATORS`) and its demonstrations ``(64, 32, 2)``."""
    if generator == "reviewer":
        world = ow.make_reviewer_world(seed=k)
    elif generator == "levine":
        world = ow.make_objectworld(seed=k)
    else:
        raise ValueError(f"generator must be one of {sorted(GENERATORS)}, got {generator!r}")
    return world, ow.expert_demos(world, GAMMA, N_DEMOS, LENGTH, seed=1000 + k)


def fit_row(label: str, features: np.ndarray, P: np.ndarray, demos: np.ndarray, epochs: int = EPOCHS) -> np.ndarray:
    """The reward ``(n_states,)`` the row ``label`` of :data:`ROWS` learns from these demonstrations."""
    method, options = ROWS[label]
    if method == "deep":
        options = {"lr": LR, **options}
        features = _inputs(features, options.pop("inputs", "given"))
        return maxent.deep_maxent_irl(features, P, demos, GAMMA, epochs=epochs, **options)
    if method == "linear":
        return maxent.maxent_irl(features, P, demos, GAMMA, epochs=epochs, lr=LINEAR_LR)
    if method != "reference":
        raise ValueError(f"the row {label!r} is not a fit")
    options = dict(options)
    phi = problem.standardised(features) if options.pop("standardise", False) else features
    return reference.wulfmeier_reference(phi, P, demos, GAMMA, epochs=epochs, lr=LR, **options)


def _inputs(features: np.ndarray, how: str) -> np.ndarray:
    """The features ``given``, ``centred`` (mean 0 per column) or ``scaled`` (standard deviation 1 per
    column, where it is not 0): the two halves of :func:`shipstudy.irl.problem.standardised`."""
    if how == "given":
        return features
    if how == "centred":
        return features - features.mean(axis=0)
    if how == "scaled":
        spread = features.std(axis=0)
        return features / np.where(spread > 0, spread, 1.0)
    raise ValueError(f"inputs must be 'given', 'centred' or 'scaled', got {how!r}")


def linear_share(reward: np.ndarray, features: np.ndarray) -> float:
    """R² of the least-squares fit of ``reward`` ``(n_states,)`` by ``features`` ``(n_states, k)`` and a constant."""
    design = np.column_stack([features, np.ones(len(reward))])
    residual = reward - design @ np.linalg.lstsq(design, reward, rcond=None)[0]
    total = float(np.sum((reward - reward.mean()) ** 2))
    return float(1.0 - np.sum(residual**2) / total) if total > 0 else float("nan")


def _task(job: tuple[str, str, int, int]) -> tuple[float, float, float]:
    """One (row, generator, instance, epochs): the EVD, the linear share and the spread over states of
    the learned reward."""
    label, generator, k, epochs = job
    world, demos = instance(generator, k)
    reward = world.reward if ROWS[label][0] == "truth" else fit_row(label, world.features, world.P, demos, epochs)
    return ow.evd(world, reward, GAMMA), linear_share(reward, world.features), float(np.std(reward))


def load_or_build(prof: config.Profile | None = None, n_instances: int | None = None, epochs: int | None = None,
                  workers: int | None = None, progress: bool = False,
                  rows=None) -> tuple[dict[str, np.ndarray], dict]:
    """Every row of :data:`ROWS` (or of ``rows``) fitted on ``n_instances`` instances of each generator
    (fitted once per code).

    Args:
        rows: labels of :data:`ROWS` to fit (default all; :data:`COMPARED` for the comparison alone).
        prof: where the artifact lives (``data/processed/PROFILE/``) and its default sizes (:func:`sizes`).
        n_instances: instances per generator (default: the profile's).
        epochs: epochs of every fit (default: the profile's).
        workers: parallel fits (:func:`shipstudy.parallel.map_tasks`).
        progress: a progress bar over the fits.

    Returns:
        ``(arrays, record)``: ``arrays["evd"]``, ``arrays["linear_share"]`` and ``arrays["reward_sd"]``
        (the learned reward's standard deviation over the states), each ``(len(ROWS), len(GENERATORS),
        n_instances)``; ``record["meta"]`` holds the row and generator keys.
    """
    prof = prof or config.profile()
    n_instances, epochs = (n if n is not None else d for n, d in zip((n_instances, epochs), sizes(prof)))
    rows, generators = list(rows or ROWS), list(GENERATORS)
    unknown = sorted(set(rows) - set(ROWS))
    if unknown:
        raise ValueError(f"rows not in diagnosis.ROWS: {unknown}")
    params = {"stage": "objectworld diagnosis", "rows": {k: list(ROWS[k]) for k in rows},
              "generators": generators, "n_instances": n_instances, "epochs": epochs, "gamma": GAMMA,
              "demos": [N_DEMOS, LENGTH], "lr": LR}

    def build():
        jobs = [(r, g, k, epochs) for r in rows for g in generators for k in range(n_instances)]
        done = np.array(parallel.map_tasks(_task, jobs, workers=workers, desc="objectworld fits", progress=progress,
                                           label=lambda j: f"{j[0]} / {j[1]} #{j[2]}"))
        shape = (len(rows), len(generators), n_instances)
        return ({"evd": done[:, 0].reshape(shape), "linear_share": done[:, 1].reshape(shape),
                 "reward_sd": done[:, 2].reshape(shape)}, {"rows": rows, "generators": generators})

    subset = "" if rows == list(ROWS) else f"-{len(rows)}rows"
    name = f"objectworld-diagnosis-{n_instances}x{epochs}{subset}.npz"
    return artifacts.load_or_build(config.processed_path(name, prof), params, build, progress=progress)


def factor_table(arrays: dict[str, np.ndarray], record: dict) -> pd.DataFrame:
    """Mean and spread (sd over instances) of the EVD, the mean linear share and the mean spread of the
    learned reward over the states (``reward sd``, the reward's scale), per row and generator.

    Args:
        arrays, record: what :func:`load_or_build` returns.

    Returns:
        One row per fit of :data:`ROWS`; columns ``(generator name, measure)``.
    """
    rows, generators = record["meta"]["rows"], record["meta"]["generators"]
    evd, share = arrays["evd"], arrays["linear_share"]
    columns = {}
    for j, g in enumerate(generators):
        columns[(GENERATORS[g], "EVD mean")] = evd[:, j].mean(axis=1)
        columns[(GENERATORS[g], "EVD sd")] = evd[:, j].std(axis=1, ddof=1)
        columns[(GENERATORS[g], "linear share")] = share[:, j].mean(axis=1)
        columns[(GENERATORS[g], "reward sd")] = arrays["reward_sd"][:, j].mean(axis=1)
    table = pd.DataFrame(columns, index=pd.Index(rows, name="fit"))
    table.columns = pd.MultiIndex.from_tuples(table.columns)
    return table


def comparison_table(arrays: dict[str, np.ndarray], record: dict) -> pd.DataFrame:
    """The study's deep fit, before and after issue 28, against linear MaxEnt and the plain reference:
    the EVD's mean, sd and worst instance per generator (the rows of :func:`factor_table` that
    compare methods)."""
    rows, generators = record["meta"]["rows"], record["meta"]["generators"]
    keep = [FIT, BEFORE_ROW, REFERENCE, LINEAR]
    out = {}
    for j, g in enumerate(generators):
        evd = arrays["evd"][[rows.index(r) for r in keep], j]
        out[(GENERATORS[g], "EVD mean")] = evd.mean(axis=1)
        out[(GENERATORS[g], "EVD sd")] = evd.std(axis=1, ddof=1)
        out[(GENERATORS[g], "worst")] = evd.max(axis=1)
    table = pd.DataFrame(out, index=pd.Index(["deep (the study's fit)", "deep, before issue 28",
                                              "plain reference (Algorithm 1)", "linear MaxEnt"], name="fit"))
    table.columns = pd.MultiIndex.from_tuples(table.columns)
    return table


def readings_markdown(factors: pd.DataFrame, n_instances: int) -> str:
    """What the factor table says, in sentences whose every number is read from it.

    Args:
        factors: :func:`factor_table`.
        n_instances: instances per generator the table was measured on.
    """
    parts = []
    for g in factors.columns.get_level_values(0).unique():
        t = factors[g]
        mean, sd, share = t["EVD mean"], t["EVD sd"], t["linear share"]
        fit, before, ref, lin = (mean[r] for r in (FIT, BEFORE_ROW, REFERENCE, LINEAR))
        verdict = "at least as good as" if fit <= ref else "behind"
        parts.append(
            f"On {n_instances} instances of {g}, the study's deep fit reaches a mean EVD of {fit:.3f} "
            f"(sd {sd[FIT]:.3f}), {verdict} the plain implementation of Algorithm 1 ({ref:.3f}, sd "
            f"{sd[REFERENCE]:.3f}), and {fit / lin:.2f} times linear MaxEnt's {lin:.3f}; before issue 28 "
            f"it reached {before:.3f}.")
        singles = {r.split(", ", 1)[1]: mean[r] for r in t.index if r.startswith("before, ")}
        singles["features standardised"] = fit
        low = round(min(singles.values()), 3)
        lowest = [name for name, value in singles.items() if round(value, 3) == low]
        best = (f"is {lowest[0]}" if len(lowest) == 1 else
                f"are, equal to three decimals, {', '.join(lowest[:-1])} and {lowest[-1]}")
        changes = "; ".join(f"{name} {value:.3f}" for name, value in singles.items())
        variants = "; ".join(f"{r.split(', ', 1)[1]} {mean[r]:.3f}" for r in t.index
                             if r.startswith("the study's fit, "))
        parts.append(
            f"Changed one at a time in the fit as it was ({before:.3f}), the mean EVD becomes: {changes}. "
            f"The lowest of these {best}. With the features standardised, the study's other options give "
            f"{variants}. The learned reward's spread over the states (its standard deviation) is "
            f"{t['reward sd'][BEFORE_ROW]:.2f} before and {t['reward sd'][FIT]:.2f} with the features standardised; "
            f"its linear share (R² of its best fit by the features and a constant) {share[BEFORE_ROW]:.2f} and "
            f"{share[FIT]:.2f}, the true reward's {share[TRUTH]:.2f}.")
    return "\n\n".join(parts)


FLOORS = {"EVD": 0.25, "of linear": 0.6}
"""What issue 28 asks of the deep fit on the reviewer's generator: a mean EVD at most 0.25 and at most
0.6 times linear MaxEnt's."""


def comparison_readings(table: pd.DataFrame, n_instances: int) -> str:
    """What :func:`comparison_table` says, per generator, every number read from it."""
    parts = []
    for g in table.columns.get_level_values(0).unique():
        mean = table[g]["EVD mean"]
        fit, before, ref, lin = (mean[r] for r in table.index)
        meets = fit <= FLOORS["EVD"] and fit <= FLOORS["of linear"] * lin
        parts.append(f"* **{g}** ({n_instances} instances): the deep fit's mean EVD is {fit:.3f} against linear "
                     f"MaxEnt's {lin:.3f} ({fit / lin:.2f} times) and the plain Algorithm 1's {ref:.3f}; before "
                     f"issue 28 it was {before:.3f}. Against the floors (at most {FLOORS['EVD']} and at most "
                     f"{FLOORS['of linear']} times linear) it {'meets both' if meets else 'misses'}.")
    return "\n".join(parts)
