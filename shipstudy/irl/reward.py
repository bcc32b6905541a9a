"""The IRL stage of the study: fit the reward on the expert demonstrations and measure its recovery.

Thesis §4.2.6 and §5.2. :mod:`shipstudy.irl.maxent` sees arrays only; this module feeds it the study's
artifacts (the demonstrations of :mod:`shipstudy.demos.demonstrations`, ``P[s, a, s']`` of
:mod:`shipstudy.mdp.transitions`), stores the learned reward with the parameters that made it, and
compares rewards with the school's hidden intent (:mod:`shipstudy.school.groundtruth`), which the
thesis could not do:

* **EVD** (expected value difference): how much ground-truth value the policy that is optimal
  for the learned reward loses against the truly optimal policy, from the held-out experts'
  start states (0 is perfect);
* **correlation** of the learned and the true reward over the 1715 states;
* **agreement**: how often the learned reward's optimal policy picks the expert's action on
  held-out expert runs; and the same over the experts' rudder changes only (``turns``), since
  most expert samples are "keep" and a policy that always keeps already agrees on most.

The stage (the study's one contract, :mod:`shipstudy.artifacts`): :func:`load_or_build` returns
``({"reward": reward}, record)`` for one :class:`FitSettings`; :func:`fit_all` does it for several.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import asdict, dataclass, replace

import numpy as np
import pandas as pd

from shipstudy import artifacts, config, states
from shipstudy.demos import demonstrations
from shipstudy.irl import forms, maxent as irl, metrics, problem
from shipstudy.mdp import rollouts, sampling, solvers, transition_operator, transitions
from shipstudy.school import groundtruth

FORMAT = 3
"""Version of the reward artifact's layout; bump it when the fit changes meaning (3: the deep fit's
standardised features, issue 28)."""
EVAL_GAMMA = 0.9
"""Discount per decision of the EVD: the value a reward's optimal policy loses under the school's
intent is measured in the MDP the reward was fitted in, with this discount (at Δ = 1 s a horizon
of about 10 s; at Δ = 5 s of about 50 s)."""


@dataclass(frozen=True)
class FitSettings:
    """Hyper-parameters of a reward fit (the paper method's defaults; the thesis's in :data:`THESIS`)."""

    variant: str = "wulfmeier"
    """``wulfmeier`` (deep, paper method), ``alger`` (deep, the Theano library's) or ``linear``."""
    representation: str = "features"
    """``features`` (the thesis's 4 features, normalised by the study) or ``onehot``."""
    form: str = "state"
    """``state`` (the thesis's reward per state) or ``situation`` (a reward of the situation plus a
    learned cost of the rudder and of moving it, per state and action): :mod:`shipstudy.irl.forms`."""
    objective: str = "likelihood"
    """What the fit ascends (``wulfmeier`` and ``linear``; :data:`shipstudy.irl.maxent.OBJECTIVES`):
    ``likelihood``, the exact gradient of the demos' action log-likelihood (the fix of the deep fit,
    measured on Levine's objectworld: :mod:`shipstudy.irl.objectworld`), or ``visitation``, the
    visitation gap ``mu_demo - E[mu]`` that the papers' algorithm follows (equal to it only in
    expectation, for the true dynamics), as the study first fitted it (:data:`PAPER`)."""
    standardise: bool = True
    """``wulfmeier`` only: the reward network sees each continuous feature z-scored over the states
    (:func:`shipstudy.irl.problem.standardised`; one-hot columns stay as they are). The default since
    issue 28, which found the deep fit nearly linear in features of a small range
    (:mod:`shipstudy.irl.diagnosis`); False is every deep fit of the study before it. ``alger`` and
    ``linear`` read the features as given and need False (:data:`THESIS`, :data:`LINEAR`)."""
    delta: int = 1
    """Decision interval Δ [s] of the MDP: ``P`` for Δ-second steps (:func:`shipstudy.mdp.sampling.at_interval`)
    and the demonstrations read every Δ seconds (:func:`shipstudy.demos.demonstrations.load_or_build`).
    1 is the thesis's MDP."""
    gamma: float = 0.9
    """Discount per decision of the backward pass. The paper-method fit at Δ = 1 s keeps the value
    the study started with (a 10-s horizon, short against the ship's 30-s time constant); the thesis
    asks for a high one (§2.5.2), which :data:`THESIS` uses."""
    lr: float = 0.003
    """Step size (Adam; the sign step for ``alger``)."""
    hidden: tuple[int, ...] = (32, 32)
    """Hidden layer widths of the reward network (the thesis states no network size)."""
    l2: float = 1e-4
    """Weight decay (``alger``: the library's L2 coefficient)."""
    mirror: bool = True
    """Train on the demonstrations doubled by mirroring, as the thesis did."""
    threshold: float | None = None
    """Mean grade to keep a run (None: the profile's)."""
    seed: int = 0
    """Added to the profile's seed for the network's initial weights (the ablation fits 3 seeds)."""

    def label(self) -> str:
        """A short readable name of the settings, for tables."""
        base = {"wulfmeier": "deep", "alger": "deep (library)", "linear": "linear"}[self.variant]
        fit = "" if self.variant == "alger" else (", gap" if self.objective == "visitation" else ", likelihood")
        raw = ", raw features" if self.variant == "wulfmeier" and not self.standardise else ""
        return f"{base}{fit}{raw}, {self.form}, Δ={self.delta} s, γ={self.gamma:g}, lr={self.lr:g}"


PAPER = FitSettings(objective="visitation")
"""The paper method (Wulfmeier et al. 2015) in the thesis's MDP (Δ = 1 s), as the study first fitted it:
the visitation-gap update, γ = 0.9 per one-second step; since issue 28 on the standardised features,
as every deep fit (``standardise=False`` for the fit as it was)."""
THESIS = FitSettings(variant="alger", gamma=0.99, hidden=(3, 3), l2=0.1, lr=0.01, standardise=False)
"""The thesis's configuration (§4.1.2, §4.2.6): Deep MaxEnt IRL as Alger's library computes it
(:mod:`shipstudy.irl.alger`), with the library's default penalties and a high discount, as §2.5.2
asks ("driving a vessel is a task that requires anticipation"): γ = 0.99 per one-second step, a
horizon of 1 / (1 - γ) = 100 s, the length of the thesis's demonstration trajectories (100
samples, §4.2.5), so that the discounting reaches as far as the visitation counts it is fitted to.
The thesis states neither γ nor the network size: the network is the (3, 3) of the library's own
example script (``examples/deep_maxent_objectworld.py``), as a user of the library would run it,
with its learning rate 0.01; the L2 coefficient is the library's default, 0.1.
``irl-dqn-thesis`` steers by this reward."""
ALGER = THESIS
"""The library variant as the thesis ran it (the same settings as :data:`THESIS`)."""
LINEAR = FitSettings(variant="linear", lr=0.05, l2=0.0, objective="visitation", standardise=False)
"""Linear MaxEnt (Ziebart) on the 4 features."""


def _features(representation: str) -> np.ndarray:
    if representation == "features":
        return states.state_features()
    if representation == "onehot":
        return states.one_hot_features()
    raise ValueError(f"representation must be 'features' or 'onehot', got {representation!r}")


def design(settings: FitSettings) -> sampling.SamplingDesign:
    """The sampling design of the settings' ``P``: the thesis's plain design at the decision interval."""
    return sampling.at_interval("plain", settings.delta)


def operator(prof: config.Profile, delta: int = 1) -> transition_operator.TransitionOperator:
    """``P`` at decision interval ``delta`` [s], prepared for repeated products (built first if needed)."""
    P = transitions.load_P(prof, sampling.at_interval("plain", delta), progress=False)
    return transition_operator.as_operator(P)


def demos_at(prof: config.Profile, settings: FitSettings, mirror: bool | None = None) -> dict:
    """The demonstrations a fit of ``settings`` reads (mirrored as the settings say, unless ``mirror``)."""
    mirror = settings.mirror if mirror is None else mirror
    return demonstrations.load_or_build(prof, mirror=mirror, threshold=settings.threshold,
                                        delta=settings.delta)[0]


def fit(settings: FitSettings = FitSettings(), prof: config.Profile | None = None,
        progress: bool = True) -> irl.IRLResult:
    """Fit a reward on the profile's expert demonstrations (training runs only) and its ``P``."""
    prof = prof or config.profile()
    op = operator(prof, settings.delta)
    return fit_on(settings, prof, op, demonstrations.select(demos_at(prof, settings), "train"), progress)


def fit_on(settings: FitSettings, prof: config.Profile, op: transition_operator.TransitionOperator, demos: np.ndarray,
           progress: bool = False) -> irl.IRLResult:
    """The fit of ``settings`` on given trajectories ``(k, L, 2)`` and ``P`` (the profile's epochs,
    horizon and seed): what :func:`fit` runs on the experts and :func:`recovery_check` on drawn ones."""
    phi = _features(settings.representation)
    common = dict(epochs=prof.irl_epochs, lr=settings.lr, seed=prof.seed + settings.seed,
                  horizon=prof.irl_horizon, return_history=True, progress=progress)
    if settings.variant != "wulfmeier" and settings.standardise:
        raise ValueError(f"standardise is a setting of the wulfmeier variant only; the {settings.variant} fit "
                         "reads the features as given (standardise=False)")
    if settings.variant == "linear":
        return irl.maxent_irl(phi, op, demos, settings.gamma, l2=settings.l2, objective=settings.objective, **common)
    extra = {} if settings.form == "state" else {"form": settings.form}
    if settings.variant == "wulfmeier":
        extra.update(objective=settings.objective, standardise=settings.standardise)
    return irl.deep_maxent_irl(phi, op, demos, settings.gamma, hidden=settings.hidden, l2=settings.l2,
                               variant=settings.variant, **common, **extra)


def artifact_name(settings: FitSettings) -> str:
    """``reward-VARIANT-FORM-DELTAs-...-HASH.npz``: readable, and unique per settings (the hash)."""
    thr = "profile" if settings.threshold is None else f"{settings.threshold:g}"
    digest = hashlib.sha256(json.dumps(asdict(settings), sort_keys=True).encode()).hexdigest()[:8]
    return (f"reward-{settings.variant}-{settings.form}-{settings.delta}s-"
            f"{'mirror' if settings.mirror else 'plain'}-thr{thr}-seed{settings.seed}-{digest}.npz")


def load_or_build(prof: config.Profile | None = None, settings: FitSettings = FitSettings(),
                  progress: bool = True) -> tuple[dict[str, np.ndarray], dict]:
    """The learned reward of one fit setting, fitted once per profile and settings.

    Args:
        prof: run profile (default ``$PROFILE``): its IRL epochs, horizon and seed.
        settings: the fit's hyper-parameters.
        progress: show the fit's progress bar.

    Returns:
        ``(arrays, record)``: ``arrays["reward"]`` ``(n_states,)`` (form ``state``) or
        ``(n_states, n_actions)`` (form ``situation``); the record's ``params`` hold the settings,
        the profile's budgets, the upstream artifacts' parameters (their code included) and this
        stage's code, so a change anywhere upstream refits; ``meta`` holds the training curves.
    """
    prof = prof or config.profile()
    _, p_record = transitions.load_or_build(prof, design(settings), progress=False)
    _, d_record = demonstrations.load_or_build(prof, mirror=settings.mirror, threshold=settings.threshold,
                                               delta=settings.delta)
    params = {"stage": "reward", "format": FORMAT, "settings": asdict(settings), "epochs": prof.irl_epochs,
              "horizon": prof.irl_horizon, "seed": prof.seed, "transitions": p_record["params"],
              "demonstrations": d_record["params"]}

    def build():
        result = fit(settings, prof, progress)
        return {"reward": result.reward}, {"history": result.history}

    return artifacts.load_or_build(config.processed_path(artifact_name(settings), prof), params, build)


def fit_all(fits: dict[str, FitSettings], prof: config.Profile | None = None,
            progress: bool = True) -> tuple[dict[str, np.ndarray], dict[str, dict]]:
    """:func:`load_or_build` for each named setting: ``(rewards, training histories)``."""
    rewards, histories = {}, {}
    for name, settings in fits.items():
        arrays, record = load_or_build(prof, settings, progress)
        rewards[name], histories[name] = arrays["reward"], record["meta"]["history"]
    return rewards, histories


def fit_table(histories: dict[str, dict]) -> pd.DataFrame:
    """Epochs, seconds and final visitation gap of each fit, one row per fit."""
    return pd.DataFrame({name: {"epochs": len(h["epoch"]), "seconds": h["seconds"][-1],
                                "final visitation gap": h["svf_gap"][-1]}
                         for name, h in histories.items()}).T


def tabular_bc_policy(demos: np.ndarray) -> np.ndarray:
    """Behavioural cloning on the grid: the experts' most frequent action per state (keep if unseen)."""
    sa = np.asarray(demos)[..., :2].reshape(-1, 2).astype(np.int64)
    counts = np.zeros((states.N_STATES, states.N_ACTIONS))
    np.add.at(counts, (sa[:, 0], sa[:, 1]), 1.0)
    counts[counts.sum(axis=1) == 0, states.KEEP] = 1.0
    # Ties go to keep, then port (argmax on a reordered view).
    order = np.array([states.KEEP, states.PORT, states.STARBOARD])
    return order[counts[:, order].argmax(axis=1)]


def turn_agreement(policy: np.ndarray, demos: np.ndarray) -> float:
    """Agreement over the demo pairs whose action is a rudder change (port or starboard)."""
    sa = np.asarray(demos)[..., :2].reshape(-1, 2).astype(np.int64)
    turns = sa[sa[:, 1] != states.KEEP]
    return float(np.mean(policy[turns[:, 0]] == turns[:, 1])) if len(turns) else float("nan")


def recovery(rewards: dict[str, np.ndarray], prof: config.Profile | None = None, delta: int = 1,
             gamma: float = EVAL_GAMMA) -> pd.DataFrame:
    """EVD, correlation and held-out agreement of each named reward against the ground truth.

    Each reward is judged by its optimal policy in the estimated MDP at decision interval ``delta``
    (the one it was fitted in), with discount ``gamma`` per decision, from the held-out experts'
    start states (read every ``delta`` seconds). Three policies without a reward are added as
    references: ``tabular BC`` (the experts' most frequent action per state), ``always keep``
    (never touch the rudder) and ``zero reward`` (ties: always port, knowing nothing), which set the
    scale of the EVD. A reward per state and action is correlated with the intent by its state part
    (:func:`shipstudy.irl.forms.state_part`): the intent has no cost of moving the rudder.
    """
    prof = prof or config.profile()
    op = operator(prof, delta)
    demos, _ = demonstrations.load_or_build(prof, mirror=False, delta=delta)
    held, train = demonstrations.select(demos, "held_out"), demonstrations.select(demos, "train")
    start = problem.start_distribution(held, states.N_STATES)
    true = groundtruth.reward_vector()
    v_best = start @ solvers.policy_value(op, solvers.optimal_policy(op, true, gamma), true, gamma)
    policies = {name: solvers.optimal_policy(op, r, gamma) for name, r in rewards.items()}
    policies.update({"tabular BC": tabular_bc_policy(train),
                     "always keep": np.full(states.N_STATES, states.KEEP),
                     "zero reward": solvers.optimal_policy(op, np.zeros(states.N_STATES), gamma)})
    rows = []
    for name, policy in policies.items():
        r = None if rewards.get(name) is None else forms.state_part(rewards[name])
        rows.append({"reward": name,
                     "EVD": float(v_best - start @ solvers.policy_value(op, policy, true, gamma)),
                     "correlation": metrics.reward_correlation(true, r) if r is not None and np.std(r) > 0 else np.nan,
                     "agreement (held-out)": metrics.action_agreement(policy, held),
                     "agreement on turns": turn_agreement(policy, held)})
    return pd.DataFrame(rows).set_index("reward")


def sensitivity(prof: config.Profile | None = None, thresholds=(6.0, 7.0, 8.0), base: FitSettings = PAPER,
                progress: bool = False) -> pd.DataFrame:
    """Recovery of the ``base`` fit with mirroring on and off and at several grade thresholds."""
    prof = prof or config.profile()
    rewards, sizes = {}, {}
    for mirror in (True, False):
        for thr in thresholds:
            name = f"mirror={'on' if mirror else 'off'}, threshold={thr:g}"
            settings = replace(base, mirror=mirror, threshold=thr)
            rewards[name] = load_or_build(prof, settings, progress)[0]["reward"]
            sizes[name] = len(demonstrations.select(demos_at(prof, settings), "train"))
    table = recovery(rewards, prof, base.delta).drop(index=["zero reward", "tabular BC", "always keep"])
    table.insert(0, "training trajectories", pd.Series(sizes))
    return table


def judged(rewards: dict[tuple[str, int], np.ndarray], rows: dict[str, FitSettings],
           prof: config.Profile | None = None) -> pd.DataFrame:
    """EVD and correlation with the intent of every ``(configuration, seed)`` reward of an ablation
    (:func:`shipstudy.irl.sweep.run`), each judged in the MDP of its own decision interval; the
    references ``always keep`` and ``zero reward`` per interval as rows of seed -1. For reporting:
    the selection never reads it."""
    prof = prof or config.profile()
    out = []
    for delta in sorted({s.delta for s in rows.values()}):
        keys = [k for k in rewards if rows[k[0]].delta == delta]
        table = recovery({f"{k[0]}#{k[1]}": rewards[k] for k in keys}, prof, delta)
        for k in keys:
            row = table.loc[f"{k[0]}#{k[1]}"]
            out.append({"configuration": k[0], "seed": k[1], "EVD": row["EVD"], "correlation": row["correlation"]})
        for ref in ("always keep", "zero reward"):
            out.append({"configuration": f"{ref} (Δ={delta} s)", "seed": -1, "EVD": table.loc[ref, "EVD"],
                        "correlation": np.nan})
    return pd.DataFrame(out)


def recovery_check(prof: config.Profile | None = None, settings: FitSettings | None = None, scale: float = 3.0,
                   seed: int = 0) -> pd.DataFrame:
    """Can the fit recover the intent when the experts are what MaxEnt IRL assumes? (A diagnosis.)

    Demonstrations are drawn in the estimated MDP itself from the MaxEnt policy of ``scale`` times
    the school's intent (finite horizon, the settings' discount), from the training trajectories'
    start states, as many trajectories as the training set has; the settings' fit is run on them
    and judged as :func:`recovery` judges (EVD and correlation, held-out start states). A high
    correlation here and a low one on the school's runs says the fit works and the students are
    not MaxEnt agents in this MDP. Judging only: nothing is chosen from it.

    Returns:
        One row per form (``state``, ``situation``) of the settings: EVD, correlation, the "keep"
        share of the drawn demonstrations.
    """
    prof = prof or config.profile()
    settings = settings or FitSettings(delta=5, gamma=0.98)
    op = operator(prof, settings.delta)
    P = op.to_numpy()
    train = demonstrations.select(demos_at(prof, settings), "train")
    start = problem.start_distribution(train, states.N_STATES)
    true = groundtruth.reward_vector()
    _, log_policy = solvers.maxent_forward_backward(op, scale * true, settings.gamma, start, train.shape[1])
    rng = np.random.default_rng(np.random.SeedSequence([prof.seed, seed, 77]))
    drawn = rollouts.sample_trajectories(P, np.exp(log_policy), train[:, 0, 0], rng)
    rows, rewards = {}, {}
    for form in forms.FORMS:
        rewards[form] = fit_on(replace(settings, form=form, seed=seed), prof, op, drawn).reward
        rows[form] = {"keep share of the drawn demos": float(np.mean(drawn[..., 1] == states.KEEP))}
    table = recovery(rewards, prof, settings.delta)
    out = pd.DataFrame(rows).T
    return out.join(table[["EVD", "correlation"]])
