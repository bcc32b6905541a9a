"""The reward stage under the simulator's dynamics: trajectory-level MaxEnt IRL on the experts' manoeuvres.

The departure from the thesis's tabular route (§4.2.4-§4.2.6; README): the reward is fitted to the
experts' choices among candidate plans rolled out in the simulator from their own situations
(:mod:`shipstudy.manoeuvres`), by the conditional likelihood of :mod:`shipstudy.irl.trajectory`,
linear in the basis of :mod:`shipstudy.manoeuvres.basis` or deep. The training runs of the
demonstrations' split are fitted; the held-out runs judge (:func:`held_out_log_likelihood`).

**What chooses.** The library, the horizon and linear or deep are chosen on the held-out runs
only: by the mean log-likelihood of the demonstrated plan among the candidates of one common
library, :data:`EVALUATION` (every fit's reward valued on the same plans, so that fits made with
different libraries are compared on the same question). The school's intent is read only to
report (:mod:`shipstudy.irl.reward` ``recovery``; EPIC, :mod:`shipstudy.irl.epic`).

**Seeds.** A deep fit's seed draws its initial weights and batch order. The linear fit has one
optimum; its seed ``s > 0`` refits on the training decisions resampled with replacement (a
bootstrap), so the spread of three seeds is the fit's sampling spread.

The stage (the study's one contract, :mod:`shipstudy.artifacts`): :func:`load_or_build` ``(prof,
settings)`` returns the reward's arrays (``theta``, or the deep network's weights) and ``table``,
its :meth:`~shipstudy.irl.feature_reward.FeatureReward.action_table` over the 1715 states.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import asdict, dataclass

import numpy as np

from shipstudy import artifacts, config
from shipstudy.irl import trajectory
from shipstudy.irl.feature_reward import FeatureReward
from shipstudy.manoeuvres import basis, library as lib, rollout, stage

FORMAT = 1
"""Version of the reward artifact's layout."""
GAMMA = 0.995
"""Discount per second of a plan's reward: the ship DQNs' (:class:`shipstudy.agents.task.ShipTask`), so
that the DQN maximises what the fit says the experts did."""
DEEP_THINNING = 2
"""A deep fit reads every second sample along the plans (each then standing for 10 s), for half the cost."""
EVALUATION = lib.Library("wide", 120)
"""The candidates every fit is judged on, on the held-out runs: the widest library, the longest horizon."""


@dataclass(frozen=True)
class TrajectorySettings:
    """Hyper-parameters of a trajectory fit (see the module docstring)."""

    method: str = "linear"
    """``linear`` (in the basis) or ``deep`` (an MLP over the four features)."""
    kind: str = "local"
    """The library (:class:`shipstudy.manoeuvres.library.Library`): ``local`` or ``wide``."""
    horizon_s: int = 60
    """The plans' horizon [s]."""
    l2: float = 1e-4
    """Penalty on ``|theta|^2`` (linear) or Adam's weight decay (deep)."""
    hidden: tuple[int, ...] = (32, 32)
    """Deep: the MLP's hidden widths."""
    epochs: int | None = None
    """Deep: passes over the training decisions (None: the profile's ``deep_trajectory_epochs``)."""
    lr: float = 0.003
    """Deep: Adam's step."""
    seed: int = 0
    """Deep: initial weights and batches; linear: a bootstrap of the training decisions when > 0."""

    def library(self) -> lib.Library:
        return lib.Library(self.kind, self.horizon_s)

    def label(self) -> str:
        return f"{self.method}, {self.kind}, H={self.horizon_s} s"


def inputs(arrays: dict[str, np.ndarray], which: str, gamma: float = GAMMA,
           delta: int = 5) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(features (D, P, S, 4), moved (D, P, J), mask (D, P))`` of the ``which`` split of a manoeuvres artifact."""
    take = stage.split(arrays, which)
    return arrays["features"][take], arrays["moved"][take], arrays["distinct"][take]


def fit(settings: TrajectorySettings, prof: config.Profile, progress: bool = True) -> FeatureReward:
    """The reward of ``settings`` fitted on the training runs' decisions."""
    arrays, _ = stage.load_or_build(prof, settings.library(), progress=progress)
    features, moved, mask = inputs(arrays, "train")
    if settings.seed > 0 and settings.method == "linear":  # a bootstrap of the decisions
        pick = np.random.default_rng(np.random.SeedSequence([prof.seed, settings.seed, 23])).integers(
            0, len(mask), len(mask))
        features, moved, mask = features[pick], moved[pick], mask[pick]
    every, delta = rollout.OBSERVE_EVERY_S, settings.library().delta
    if settings.method == "linear":
        phi = basis.discounted_sums(features.astype(float), moved, GAMMA, every, delta)
        return FeatureReward(theta=trajectory.fit_linear(phi, mask, settings.l2))
    if settings.method != "deep":
        raise ValueError(f"a trajectory fit is linear or deep, not {settings.method!r}")
    thin = DEEP_THINNING  # every other sample, standing for twice the seconds
    features = features[:, :, thin - 1::thin]
    weight = thin * every * GAMMA ** (thin * every * np.arange(1, features.shape[2] + 1))
    moves = moved.astype(float) @ (GAMMA ** (delta * np.arange(moved.shape[2])))
    epochs = prof.deep_trajectory_epochs if settings.epochs is None else settings.epochs
    result = trajectory.fit_deep(features, moves, mask, weight, settings.hidden, epochs, settings.lr,
                                 settings.l2, seed=prof.seed + settings.seed)
    return FeatureReward(network=result.network)


def artifact_name(settings: TrajectorySettings) -> str:
    """``reward-trajectory-METHOD-KIND-HHs-seedS-HASH.npz``."""
    digest = hashlib.sha256(json.dumps(asdict(settings), sort_keys=True).encode()).hexdigest()[:8]
    return (f"reward-trajectory-{settings.method}-{settings.kind}-{settings.horizon_s}s-"
            f"seed{settings.seed}-{digest}.npz")


def load_or_build(prof: config.Profile | None = None, settings: TrajectorySettings = TrajectorySettings(),
                  progress: bool = True) -> tuple[dict[str, np.ndarray], dict]:
    """The reward of one trajectory fit, fitted once per profile and settings (the module docstring)."""
    prof = prof or config.profile()
    _, m_record = stage.load_or_build(prof, settings.library(), progress=progress)
    params = {"stage": "trajectory reward", "format": FORMAT, "settings": asdict(settings), "gamma": GAMMA,
              "seed": prof.seed, "manoeuvres": m_record["params"],
              "epochs": prof.deep_trajectory_epochs if settings.method == "deep" else None}

    def make():
        reward = fit(settings, prof, progress)
        return {**reward.to_arrays(), "table": reward.action_table()}, {"move": reward.move}

    return artifacts.load_or_build(config.processed_path(artifact_name(settings), prof), params, make,
                                   progress=progress)


def reward_of(arrays: dict[str, np.ndarray]) -> FeatureReward:
    """The :class:`~shipstudy.irl.feature_reward.FeatureReward` of a reward artifact's arrays."""
    return FeatureReward.from_arrays(arrays)


def plan_log_likelihood(reward: FeatureReward, arrays: dict[str, np.ndarray], which: str = "held_out",
                        delta: int = 5) -> np.ndarray:
    """``(D,)`` log-probability of each ``which`` decision's demonstrated plan among its candidates under ``reward``."""
    features, moved, mask = inputs(arrays, which)
    values = reward.plan_values(features.astype(float), moved, GAMMA, rollout.OBSERVE_EVERY_S, delta)
    return trajectory.log_likelihood(values, mask)


def scale_free(values: np.ndarray, mask: np.ndarray) -> tuple[float, float]:
    """``(mean log-likelihood, beta)`` of plan 0 under ``beta * values`` ``(D, P)`` at the best ``beta >= 0``.

    MaxEnt IRL learns a reward up to its scale (the scale is the experts' assumed noise), and a fit
    on one library is over- or under-confident on another; the criterion compares rewards at their
    own best scale (the likelihood is concave in ``beta``; golden-section search on a log grid).
    """
    def mean_ll(beta):
        return float(trajectory.log_likelihood(beta * values, mask).mean())

    grid = np.logspace(-4, 3, 29)
    scores = [mean_ll(b) for b in grid]
    k = int(np.argmax(scores))
    lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, len(grid) - 1)]
    for _ in range(30):  # golden-section refinement between the grid's neighbours
        a, b = lo + 0.382 * (hi - lo), lo + 0.618 * (hi - lo)
        lo, hi = (lo, b) if mean_ll(a) > mean_ll(b) else (a, hi)
    beta = 0.5 * (lo + hi)
    return max(mean_ll(beta), scores[k], mean_ll(0.0)), beta


def held_out_log_likelihood(reward: FeatureReward, prof: config.Profile | None = None,
                            progress: bool = False) -> float:
    """The selection criterion: the held-out decisions' mean log-likelihood of their demonstrated plan
    among :data:`EVALUATION`'s candidates, at the reward's best scale (:func:`scale_free`)."""
    arrays, _ = stage.load_or_build(prof or config.profile(), EVALUATION, runs="held_out", progress=progress)
    features, moved, mask = inputs(arrays, "held_out")
    values = reward.plan_values(features.astype(float), moved, GAMMA, rollout.OBSERVE_EVERY_S, EVALUATION.delta)
    return scale_free(values, mask)[0]
