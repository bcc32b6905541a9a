"""The manoeuvres stage: every kept run's decisions, their candidate plans, the features along each.

The study's one contract (:mod:`shipstudy.artifacts`): :func:`load_or_build` ``(prof, library)``
returns the arrays below for one :class:`~shipstudy.manoeuvres.library.Library`, built from the
school's logs (the demonstrations' kept runs and train/held-out split,
:mod:`shipstudy.demos.demonstrations`) when missing or stale. Per decision ``d`` of every kept
run (:mod:`shipstudy.manoeuvres.decisions`) and plan ``p`` (plan 0 the demonstrated one):

* ``features (D, P, S, 4)`` float16: the four features every ``OBSERVE_EVERY_S`` seconds along
  the plan (:mod:`shipstudy.manoeuvres.rollout`; float16 keeps a full profile's artifact near
  100 MB, D_CPA to a few metres);
* ``moved (D, P, J)`` bool: which actions moved the rudder window;
* ``distinct (D, P)`` bool: the candidates that are not the demonstrated plan again;
* ``closest (D, P)`` float32 [m]: the smallest distance to any vessel over the plan;
* ``decision_run (D,)`` index into ``run_ids``, ``decision_time (D,)`` the log's second,
  ``held_out (n_runs,)`` the demonstrations' split of ``run_ids``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from shipstudy import artifacts, config
from shipstudy.demos import demonstrations, logs
from shipstudy.manoeuvres import decisions as dec, library as lib, rollout
from shipstudy.progress import progress_bar

FORMAT = 1
"""Version of the artifact's layout."""


def build(dataset: logs.Dataset, demos: dict, library: lib.Library, navigation: str, runs: str = "all",
          stride_s: int = dec.STRIDE_S, progress: bool = True) -> tuple[dict[str, np.ndarray], dict]:
    """The arrays of the module docstring for the kept runs of ``demos`` (their ids and split);
    ``runs``: ``all``, or only the ``train`` or ``held_out`` ones (the others get no decisions)."""
    parts = []
    held = np.asarray(demos["held_out"], bool)
    chosen = {"all": np.ones_like(held), "train": ~held, "held_out": held}[runs]
    for i, run_id in enumerate(progress_bar(demos["run_ids"], desc="manoeuvres", progress=progress, leave=False)):
        if not chosen[i]:
            continue
        d = dec.run_decisions(dataset[str(run_id)], library.horizon_s, library.delta, navigation, stride_s)
        plans = library.plans(d.actions, d.rudder_window)
        features, closest = rollout.rollout(d, plans, delta=library.delta)
        parts.append({"features": features.astype(np.float16), "moved": lib.moves(plans, d.rudder_window),
                      "distinct": lib.distinct(plans, d.rudder_window), "closest": closest.astype(np.float32),
                      "decision_run": np.full(d.n_decisions, i), "decision_time": d.time})
    arrays = {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}
    arrays.update(run_ids=np.asarray(demos["run_ids"]), held_out=np.asarray(demos["held_out"]))
    meta = {"n_decisions": int(len(arrays["decision_run"])), "n_plans": library.n_plans,
            "distinct_share": float(arrays["distinct"][:, 1:].mean())}
    return arrays, meta


def artifact_path(prof: config.Profile, library: lib.Library, runs: str = "all") -> Path:
    """``data/interim/PROFILE/manoeuvres-KIND-HHs.npz`` (``...-held_out.npz`` for one split's runs)."""
    suffix = "" if runs == "all" else f"-{runs}"
    return config.interim_path(f"manoeuvres-{library.kind}-{library.horizon_s}s{suffix}.npz", prof)


def load_or_build(prof: config.Profile | None = None, library: lib.Library | None = None, runs: str = "all",
                  progress: bool = True) -> tuple[dict[str, np.ndarray], dict]:
    """The manoeuvres of ``library`` (default ``Library()``) for the profile's kept runs (the module docstring);
    ``runs``: ``all``, ``train`` or ``held_out`` (only those runs' decisions).

    Returns:
        ``(arrays, record)``, the record's parameters naming the demonstrations, the library and
        the navigation they were made with.
    """
    prof = prof or config.profile()
    library = library or lib.Library()
    demos, demo_record = demonstrations.load_or_build(prof, mirror=True, delta=library.delta)
    params = {"stage": "manoeuvres", "format": FORMAT, "demonstrations": demo_record["params"],
              "library": library.to_dict(), "navigation": prof.navigation, "stride_s": prof.manoeuvre_stride_s,
              "yaw_window_s": dec.YAW_WINDOW_S, "observe_every_s": rollout.OBSERVE_EVERY_S, "runs": runs}

    def make():
        from shipstudy import school

        dataset = logs.load_dataset(school.ensure_dataset(prof), trajectory_length=prof.trajectory_length,
                                    progress=progress)
        return build(dataset, demos, library, prof.navigation, runs, prof.manoeuvre_stride_s, progress)

    return artifacts.load_or_build(artifact_path(prof, library, runs), params, make, progress=progress)


def split(arrays: dict[str, np.ndarray], which: str) -> np.ndarray:
    """``(D,)`` bool: the decisions of the ``train`` or ``held_out`` runs (``all``: every one)."""
    if which == "all":
        return np.ones(len(arrays["decision_run"]), bool)
    held = np.asarray(arrays["held_out"])[arrays["decision_run"]]
    if which not in ("train", "held_out"):
        raise ValueError(f"unknown split {which!r}: train, held_out or all")
    return held if which == "held_out" else ~held
