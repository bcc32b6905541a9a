"""Expert demonstrations: the kept runs as (state, action) trajectories on the state grid (thesis §4.2.5).

For every kept run (:mod:`shipstudy.demos.grading`):

1. **Features per sample** (:func:`shipstudy.features.observe`, by its compiled twin
   :func:`shipstudy.features_compiled.observe_fast`): rudder, destination angle, D_CPA and max-D_CPA angle.
   The destination is the run's last position (thesis §4.2.5); under a ``navigation`` with routes
   (:mod:`shipstudy.sim.routes`, the study's default) the destination angle is measured to the
   active waypoint of the exercise channel's centreline route from the run's start to that
   position, the switch rule replayed along the logged track, and with the channel's edge the
   D_CPA trace sees the exercise channel (:data:`EXERCISE_MAP`) as the students did. The own
   ship's heading is the logged one, its speed and the other vessels' courses and speeds are
   recomputed from positions (:mod:`shipstudy.demos.logs`).
2. **State** of each sample: :func:`shipstudy.states.encode_many`.
3. **Action** of each sample: the change of the rudder *window* from this sample to the one
   ``delta`` seconds later (the decision interval Δ, default 1 s, the next sample): window index
   up = starboard (2), down = port (0), same = keep (1). A jump of more than one window (a fast
   rudder movement) counts as one step in its direction, the most the 3-action MDP can express.
   The last Δ samples of a run have no sample Δ seconds later and so no action: a run of ``T``
   samples gives ``T - Δ`` (state, action) pairs; the Δ left out are counted.
4. **Trajectories**: the pairs cut from the start of the run into non-overlapping pieces of
   ``trajectory_length`` (100) decisions. For Δ > 1 the run is read every Δ seconds, at each of
   the Δ phases ``p = 0 .. Δ-1`` (samples ``p, p + Δ, p + 2Δ, ...``), and each phase is cut so:
   a decision is the state at a sample and the window change over the next Δ seconds, so the
   next decision's rudder window is where the action led. The remainder at the end of each
   phase (fewer than 100 pairs) is left out of the trajectories, counted and reported per run
   (it stays in the per-sample arrays).
5. **Mirroring** (``mirror=True``): every trajectory again with port and starboard swapped
   (:func:`shipstudy.states.mirror_state`, :func:`shipstudy.states.mirror_action`), doubling the
   data as the thesis did (§3.1.4, §4.2.5).

**Why a decision interval.** At 1 Hz the rudder window rarely changes between two samples: some
97 % of the experts' actions are "keep", and a learner that always keeps is nearly always right.
A student decides every 5 s (:data:`shipstudy.school.students.DECISION_INTERVAL_S`) and the DQN
acts every 5 s (``decision_interval`` of :mod:`shipstudy.agents.task`); read every Δ = 5 s, an
action is the rudder change of one decision. The per-sample arrays keep every 1-s sample
(features, states), each with the action over the next Δ seconds, so behavioural cloning at Δ
trains on every second's situation with the Δ-ahead action.

The artifact ``data/interim/PROFILE/demos-thrT-{mirror,plain}.npz`` (``...-5s.npz`` at Δ = 5 s)
also keeps the per-sample continuous features and actions of the kept runs (the
behavioural-cloning baseline trains on them) and a seeded train/held-out split of the kept runs
(the evaluation replays held-out runs). Its parameters record the dataset's fingerprint, seed,
threshold, mirroring, length and Δ, and the code that made it (:mod:`shipstudy.artifacts`), so a
stale artifact is rebuilt. :func:`load_or_build` is the stage, in the study's one contract:
``(demos, record)``, ``demos`` the arrays above.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from shipstudy import artifacts, config, features_compiled, geo, states
from shipstudy.demos import dataset_fingerprint, grading, logs
from shipstudy.errors import InputError, whole_seconds
from shipstudy.progress import progress_bar
from shipstudy.sim import maps, routes

HELD_OUT_FRACTION = 0.2
"""Share of the kept runs held out from training, for evaluation (the rest: training)."""
SPLIT_STREAM = 3
"""Stream number mixed with the profile seed for the train/held-out split."""
EXERCISE_MAP = "eurogeul"
"""The map of the runs' exercise (the thesis's Rotterdam approach): its channel and centreline route."""
FORMAT = 1
"""Version of the artifact's layout; bumped when it changes, so old files are rebuilt."""
SPLITS = ("all", "train", "held_out")



# ----------------------------------------------------------------------------------------------
# One run: features, states, actions


def exercise_navigation(run: logs.Run, navigation: str = routes.DEFAULT) -> tuple[routes.Navigation, np.ndarray]:
    """What a run's features are measured against, and its waypoints.

    Returns:
        ``(nav, waypoints)``: the :class:`~shipstudy.sim.routes.Navigation` (the thesis's when the
        run does not start in the exercise's channel: open water) and the run's start then its
        route ``(m, 2)`` [m]: the exercise channel's centreline route to the run's last position
        under a navigation with routes, else that position alone.
    """
    nav, polygon = routes.navigation(navigation), maps.channel_polygon(EXERCISE_MAP)
    nav = nav if geo.points_in_polygon(run.own_pos[0], polygon) else routes.navigation("thesis")
    start = run.own_pos[0]
    if not nav.routes:
        return nav, routes.with_start(start, run.destination)
    west, east = maps.centreline(EXERCISE_MAP)
    return nav, routes.with_start(start, routes.centreline_route(west, east, start, run.destination))


def run_features(run: logs.Run, navigation: str = routes.DEFAULT) -> np.ndarray:
    """The four features of every sample of a run, ``(T, 4)`` (rudder, dest angle, D_CPA, max-D_CPA angle).

    ``navigation``: what they are measured against (the module docstring, :mod:`shipstudy.sim.routes`);
    a run that does not start in the exercise's channel is in open water (the thesis's features).
    """
    own, polygon = run.own, maps.channel_polygon(EXERCISE_MAP)
    nav, w = exercise_navigation(run, navigation)
    dest = w[routes.replay(w, run.own_pos)]
    return features_compiled.observe_fast(
        own["rudder_deg"].to_numpy(), run.own_pos, own["heading_deg"].to_numpy(), own["speed_ms"].to_numpy(),
        dest, run.others_pos, run.others_course, run.others_speed, run.valid, polygon if nav.channel_edges else None)


def delta_seconds(delta) -> int:
    """The decision interval Δ as an int >= 1 [s]; a clear error otherwise."""
    return whole_seconds(delta, "delta (the decision interval)")


def rudder_actions(rudder_deg: np.ndarray, delta: int = 1) -> np.ndarray:
    """Actions from a rudder sequence: the sign of the rudder-window change over the next Δ samples.

    Args:
        rudder_deg: ``(T,)`` rudder angles [deg, positive to starboard], one per second.
        delta: decision interval Δ [s]: the action at ``t`` is ``sign(window[t + Δ] - window[t])``.

    Returns:
        ``(max(T - Δ, 0),)`` int actions: 0 port (window down), 1 keep, 2 starboard (window up); a
        jump of several windows counts as one step. The last Δ samples have none.
    """
    delta = delta_seconds(delta)
    window = states.feature_windows(np.asarray(rudder_deg, float), 0.0, 0.0, 0.0)[..., 0]
    return (np.sign(window[delta:] - window[:max(len(window) - delta, 0)]) + 1).astype(np.int64)


def run_samples(run: logs.Run, delta: int = 1,
                navigation: str = routes.DEFAULT) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(features, states, actions) of a run's samples that have an action (all but the last Δ).

    Args:
        run: the run.
        delta: decision interval Δ [s]; each sample's action is the window change over the next Δ s.
        navigation: what the features are measured against (:func:`run_features`).

    Returns:
        ``features (T-Δ, 4)``, ``states (T-Δ,)`` int, ``actions (T-Δ,)`` int.
    """
    acts = rudder_actions(run.own["rudder_deg"].to_numpy(), delta)
    phi = run_features(run, navigation)[:len(acts)]
    return phi, states.encode_observation(phi), acts


def cut_trajectories(state_seq: np.ndarray, actions: np.ndarray, length: int) -> tuple[np.ndarray, int]:
    """Non-overlapping (state, action) trajectories from the start of a sequence.

    Args:
        state_seq, actions: ``(n,)`` int each.
        length: pairs per trajectory.

    Returns:
        ``(trajectories (n // length, length, 2), remainder)``: the pairs left at the end.
    """
    k = len(state_seq) // length
    pairs = np.stack([state_seq, actions], axis=-1)[: k * length]
    return pairs.reshape(k, length, 2).astype(np.int64), len(state_seq) - k * length


def phase_trajectories(state_seq: np.ndarray, actions: np.ndarray, length: int,
                       delta: int = 1) -> tuple[np.ndarray, np.ndarray, np.ndarray, int]:
    """Trajectories of decisions every Δ samples, at each of the Δ phases, from per-sample pairs.

    Phase ``p`` reads samples ``p, p + Δ, p + 2Δ, ...`` and is cut by :func:`cut_trajectories`;
    with per-sample actions over the next Δ samples (:func:`run_samples`), the action of one
    decision leads to the rudder window of the next.

    Args:
        state_seq, actions: ``(n,)`` int each, one pair per sample.
        length: decisions per trajectory.
        delta: decision interval Δ [samples].

    Returns:
        ``(trajectories (k, length, 2), start (k,), phase (k,), remainder)``, phase by phase:
        ``start`` the sample index of each trajectory's first decision, ``remainder`` the pairs
        left at the ends of all phases.
    """
    out, starts, phases, rest = [], [], [], 0
    for p in range(delta_seconds(delta)):
        t, r = cut_trajectories(state_seq[p::delta], actions[p::delta], length)
        out.append(t)
        starts.append(p + np.arange(len(t)) * length * delta)
        phases.append(np.full(len(t), p))
        rest += r
    return (np.concatenate(out), np.concatenate(starts).astype(np.int64),
            np.concatenate(phases).astype(np.int64), rest)


def mirror_trajectories(trajectories: np.ndarray) -> np.ndarray:
    """Trajectories ``(k, L, 2)`` with port and starboard swapped (states and actions)."""
    out = np.empty_like(trajectories)
    out[..., 0] = states.mirror_state(trajectories[..., 0])
    out[..., 1] = states.mirror_action(trajectories[..., 1])
    return out


def mirror_features(phi: np.ndarray) -> np.ndarray:
    """Features ``(..., 4)`` of the mirrored situations: the three angles negated, D_CPA kept."""
    return np.asarray(phi, float) * np.array([-1.0, -1.0, 1.0, -1.0])


# ----------------------------------------------------------------------------------------------
# The whole set of kept runs


def split_runs(n_runs: int, seed: int, held_out_fraction: float = HELD_OUT_FRACTION) -> np.ndarray:
    """Seeded held-out mask over ``n_runs`` runs; at least one run on each side when ``n_runs >= 2``.

    Returns:
        ``(n_runs,)`` bool, True for held-out runs.
    """
    rng = np.random.default_rng(np.random.SeedSequence([seed, SPLIT_STREAM]))
    n_held = int(round(held_out_fraction * n_runs))
    if n_runs >= 2:
        n_held = min(max(n_held, 1), n_runs - 1)
    held = np.zeros(n_runs, bool)
    held[rng.permutation(n_runs)[:n_held]] = True
    return held


def build(dataset: logs.Dataset, threshold: float, trajectory_length: int, mirror: bool,
          seed: int, held_out_fraction: float = HELD_OUT_FRACTION,
          progress: bool = True, delta: int = 1,
          navigation: str = routes.DEFAULT) -> tuple[dict[str, np.ndarray], dict]:
    """Demonstrations of the runs kept at ``threshold``: the arrays and counts of the artifact.

    Args:
        delta: decision interval Δ [s] (see the module docstring); 1 reads every sample.
        navigation: what the features are measured against (:func:`run_features`).

    Returns:
        ``(arrays, meta)``. Arrays: ``trajectories (n_traj, L, 2)`` int (state, action);
        ``trajectory_run (n_traj,)`` index into ``run_ids``; ``trajectory_start (n_traj,)`` sample
        index in its run of the first decision; ``trajectory_phase (n_traj,)`` its phase in
        ``0 .. Δ-1`` (all 0 for Δ = 1); ``trajectory_mirrored (n_traj,)`` bool; ``run_ids
        (n_kept,)`` str, ``grades (n_kept,)``, ``held_out (n_kept,)`` bool; per sample (all kept
        runs, unmirrored, all but each run's last Δ): ``features (N, 4)``, ``states (N,)``,
        ``actions (N,)`` (over the next Δ s), ``sample_run (N,)``, ``sample_time (N,)`` [s].
        Meta: counts (``remainder_samples`` per run, and ``no_action_samples``, the samples
        without a Δ-ahead action, included).
    """
    delta = delta_seconds(delta)
    kept = grading.kept_run_ids(dataset, threshold)
    if not kept:
        raise InputError(f"{dataset.path}: no run has a mean grade >= {threshold:g}; lower the "
                         f"threshold or check the grades")
    per_sample, trajs, remainders = [], [], {}
    for i, run_id in enumerate(progress_bar(kept, desc="demonstrations", progress=progress, leave=False)):
        run = dataset[run_id]
        phi, s, a = run_samples(run, delta, navigation)
        per_sample.append((phi, s, a, np.full(len(s), i), run.time[:len(s)]))
        t, b, p, remainders[run_id] = phase_trajectories(s, a, trajectory_length, delta)
        trajs.append((t, np.full(len(t), i), b, p))
    traj, run_index, start, phase = (np.concatenate(c) for c in zip(*trajs))
    mirrored = np.zeros(len(traj), bool)
    if mirror:
        traj = np.concatenate([traj, mirror_trajectories(traj)])
        run_index, start, phase = np.tile(run_index, 2), np.tile(start, 2), np.tile(phase, 2)
        mirrored = np.repeat([False, True], len(mirrored))
    cols = [np.concatenate(c) for c in zip(*per_sample)]
    arrays = {
        "trajectories": traj, "trajectory_run": run_index, "trajectory_start": start,
        "trajectory_phase": phase, "trajectory_mirrored": mirrored, "run_ids": np.array(kept),
        "grades": np.array([dataset[r].grade for r in kept]),
        "held_out": split_runs(len(kept), seed, held_out_fraction),
        "features": cols[0], "states": cols[1].astype(np.int64), "actions": cols[2],
        "sample_run": cols[3].astype(np.int64), "sample_time": cols[4],
    }
    meta = {"n_runs": len(dataset), "n_kept": len(kept), "n_trajectories": int(len(traj)),
            "n_samples": int(len(cols[1])), "remainder_samples": remainders,
            "remainder_total": int(sum(remainders.values())), "delta": delta,
            "no_action_samples": int(sum(min(delta, dataset[r].n_samples) for r in kept))}
    return arrays, meta


def describe(meta: dict, params: dict) -> str:
    """One line saying what the demonstrations hold and what was left out."""
    mirrored = " (half of them mirrored)" if params["mirror"] else ""
    delta = params.get("delta", 1)
    every = f" decisions every {delta} s (in {delta} phases)" if delta > 1 else ""
    return (f"{meta['n_kept']} of {meta['n_runs']} runs kept at grade >= {params['threshold']:g}: "
            f"{meta['n_trajectories']} trajectories of {params['trajectory_length']}{every}{mirrored}; "
            f"{meta['remainder_total']} (state, action) pairs at run ends, shorter than a "
            f"trajectory, left out of the trajectories")


def artifact_path(prof: config.Profile, threshold: float, mirror: bool, delta: int = 1) -> Path:
    """``data/interim/PROFILE/demos-thrT-{mirror,plain}.npz``; ``...-{mirror,plain}-5s.npz`` at Δ = 5 s."""
    every = f"-{delta_seconds(delta)}s" if delta != 1 else ""
    return config.interim_path(f"demos-thr{threshold:g}-{'mirror' if mirror else 'plain'}{every}.npz", prof)


def load_or_build(prof: config.Profile | None = None, mirror: bool = True,
                  threshold: float | None = None, dataset_dir: Path | None = None,
                  path: Path | None = None, dataset: logs.Dataset | None = None,
                  delta: int = 1) -> tuple[dict[str, np.ndarray], dict]:
    """The demonstrations artifact, built (and the school's data generated) if missing or stale.

    Args:
        prof: run profile (default: ``$PROFILE``).
        mirror: add the mirrored trajectories.
        threshold: mean grade to keep a run (default: the profile's).
        dataset_dir: dataset folder (default: the profile's, generated by
            :func:`shipstudy.school.ensure_dataset` if needed).
        path: artifact file (default: :func:`artifact_path`).
        dataset: the runs of ``dataset_dir`` already loaded (saves reading them again).
        delta: decision interval Δ [s] (the module docstring); 1 reads every sample.

    Returns:
        ``(demos, record)``: the arrays of :func:`build` and ``{"params": ..., "meta": ...}``
        (``params["code"]``: this module's code and its imports, :mod:`shipstudy.artifacts`).
    """
    prof = prof or config.profile()
    threshold = prof.grade_threshold if threshold is None else float(threshold)
    delta = delta_seconds(delta)
    if dataset_dir is None:
        from shipstudy import school

        dataset_dir = school.ensure_dataset(prof)
    params = {"stage": "demonstrations", "format": FORMAT, "dataset": dataset_fingerprint.fingerprint(dataset_dir),
              "seed": prof.seed, "threshold": threshold, "mirror": bool(mirror),
              "trajectory_length": prof.trajectory_length, "held_out_fraction": HELD_OUT_FRACTION,
              "delta": delta, "navigation": prof.navigation}

    def make():
        runs = dataset or logs.load_dataset(dataset_dir, trajectory_length=prof.trajectory_length)
        return build(runs, threshold, prof.trajectory_length, mirror, prof.seed, delta=delta,
                     navigation=prof.navigation)

    return artifacts.load_or_build(path or artifact_path(prof, threshold, mirror, delta), params, make)


def select(demos: dict[str, np.ndarray], split: str = "all") -> np.ndarray:
    """The trajectories ``(k, L, 2)`` of one split: ``all``, ``train`` or ``held_out`` runs."""
    if split not in SPLITS:
        raise ValueError(f"unknown split {split!r}: choose one of {SPLITS}")
    if split == "all":
        return demos["trajectories"]
    held = demos["held_out"][demos["trajectory_run"]]
    return demos["trajectories"][held if split == "held_out" else ~held]


def expert_samples(prof: config.Profile | None = None, split: str = "train", mirror: bool = False,
                   threshold: float | None = None, delta: int = 1,
                   **kwargs) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Continuous (features, action) pairs of the experts, for behavioural cloning.

    Args:
        prof, threshold, delta, kwargs: as :func:`load_or_build`; at Δ > 1 every second's
            situation with the action over the next Δ seconds.
        split: ``all``, ``train`` or ``held_out`` runs.
        mirror: add the mirrored pairs.

    Returns:
        ``features (N, 4)`` (rudder, dest angle, D_CPA, max-D_CPA angle), ``actions (N,)`` int,
        ``run_ids (N,)`` str (the run of each pair).
    """
    if split not in SPLITS:
        raise ValueError(f"unknown split {split!r}: choose one of {SPLITS}")
    demos, _ = load_or_build(prof, mirror=True, threshold=threshold, delta=delta, **kwargs)
    held = demos["held_out"][demos["sample_run"]]
    take = np.ones(len(held), bool) if split == "all" else (held if split == "held_out" else ~held)
    phi, acts = demos["features"][take], demos["actions"][take]
    ids = demos["run_ids"][demos["sample_run"][take]]
    if mirror:
        phi = np.concatenate([phi, mirror_features(phi)])
        acts = np.concatenate([acts, states.mirror_action(acts)])
        ids = np.concatenate([ids, ids])
    return phi, acts, ids
