"""What the experts do, and how kept runs compare with rejected ones (thesis §3.1.4, §5.1, figs. 3.8, 5.1-5.3).

Notebook 02's analysis of the demonstrations (:mod:`shipstudy.demos.demonstrations`): the split
and summary tables, the three patterns of the thesis's expert histograms measured, a crossing
worth drawing, and the runs' own measures (mean reward per sample, closest approach, collision)
for kept against rejected runs. The mean reward is the school's hidden intent by default
(:mod:`shipstudy.school.groundtruth`), a judge beside the teachers' grades, which alone choose the
experts; nothing here is read by a later stage.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from shipstudy import features, geo, states
from shipstudy.demos import grading, logs
from shipstudy.demos.demonstrations import run_features, select
from shipstudy.progress import progress_bar
from shipstudy.sim import routes
from shipstudy.sim.dynamics import COLLISION_DISTANCE

DANGER_DCPA_M = float(states.window_edges(states.DCPA_VALUES)[2])
"""Upper edge of the third D_CPA window (1225 m): below it a ship is a danger (figs. 3.8, 5.3)."""
SAFE_DCPA_M = float(states.window_edges(states.DCPA_VALUES)[-1])
"""Lower edge of the highest D_CPA window (3325 m): above it the situation is safe (fig. 5.3)."""
UNDER_WAY_SPEED = 3.0
"""A vessel faster than this is under way, for :func:`crossing_sample` [m/s] (about 6 kn)."""


def split_table(demos: dict[str, np.ndarray]) -> pd.DataFrame:
    """The kept runs with their grade, split and number of trajectories (unmirrored)."""
    plain = ~demos["trajectory_mirrored"]
    n_traj = np.bincount(demos["trajectory_run"][plain], minlength=len(demos["run_ids"]))
    return pd.DataFrame({"run_id": demos["run_ids"], "grade": demos["grades"],
                         "split": np.where(demos["held_out"], "held_out", "train"),
                         "trajectories": n_traj})


def summary_table(demos: dict[str, np.ndarray]) -> pd.DataFrame:
    """Per split (train, held_out, all): runs, trajectories, samples and the share of each action."""
    rows = {}
    for split in ("train", "held_out", "all"):
        runs = np.ones(len(demos["run_ids"]), bool) if split == "all" else (
            demos["held_out"] if split == "held_out" else ~demos["held_out"])
        take = runs[demos["sample_run"]]
        share = np.bincount(demos["actions"][take], minlength=states.N_ACTIONS) / max(take.sum(), 1)
        rows[split] = {"runs": int(runs.sum()), "trajectories": len(select(demos, split)),
                       "samples": int(take.sum()),
                       **{f"share_{name}": float(x) for name, x in zip(states.ACTION_NAMES, share)}}
    return pd.DataFrame(rows).T.astype({"runs": int, "trajectories": int, "samples": int})


# ----------------------------------------------------------------------------------------------
# What the experts do, and how kept runs compare with rejected ones


def pattern_table(state_seq: np.ndarray) -> pd.DataFrame:
    """The three patterns of the thesis's expert histograms (figs. 5.1-5.3), measured.

    * share of samples with the rudder to the side of the destination (both off centre);
    * share with the rudder to the side of the max-D_CPA angle (both off centre);
    * mean |rudder| [deg] in the three lowest D_CPA windows (below 1225 m) and in the highest one
      (above 3325 m): the edges of :data:`DANGER_DCPA_M` and :data:`SAFE_DCPA_M`.
    A share above 0.5 means the experts steer to that side more often than away from it.
    """
    v = states.decode_many(state_seq)
    rud, dest, dcpa, safe = v[:, 0], v[:, 1], v[:, 2], v[:, 3]

    def share(other):
        both = (rud != 0) & (other != 0)
        if not both.any():
            return np.nan, 0
        return float(np.mean(np.sign(rud[both]) == np.sign(other[both]))), int(both.sum())

    rows = [("rudder to the side of the destination", *share(dest)),
            ("rudder to the side of the max-D_CPA angle", *share(safe))]
    for name, mask in ((f"mean |rudder| [deg] at D_CPA < {DANGER_DCPA_M:g} m", dcpa < DANGER_DCPA_M),
                       (f"mean |rudder| [deg] at D_CPA > {SAFE_DCPA_M:g} m", dcpa > SAFE_DCPA_M)):
        rows.append((name, float(np.abs(rud[mask]).mean()) if mask.any() else np.nan, int(mask.sum())))
    return pd.DataFrame(rows, columns=["pattern", "value", "samples"])


def crossing_sample(run: logs.Run, phi: np.ndarray, dcpa_below_m: float = DANGER_DCPA_M,
                    min_crossing_deg: float = 45.0, skip_s: float = 60.0) -> int:
    """A sample worth drawing as a crossing (thesis fig. 3.8).

    The first sample (after the first ``skip_s`` seconds) whose D_CPA is below ``dcpa_below_m``
    [m], with a max-D_CPA angle off 0, and whose most dangerous vessel (smallest DCPA ahead in
    time) is under way (faster than :data:`UNDER_WAY_SPEED`) on a course at least
    ``min_crossing_deg`` [deg] off the own heading; failing that, the sample of the smallest D_CPA.

    Args:
        run: the run.
        phi: its features ``(T, 4)`` (:func:`run_features`).
    """
    heading = run.own["heading_deg"].to_numpy()
    d, tcpa = features.cpa(run.own_pos[:, None, :], heading[:, None],
                           run.own["speed_ms"].to_numpy()[:, None], run.others_pos,
                           run.others_course, run.others_speed)
    d = np.where((tcpa >= 0) & (tcpa <= features.TCPA_HORIZON), d, np.inf)
    if d.shape[1] == 0:
        return int(np.argmin(phi[:, 2]))
    k = np.argmin(d, axis=1)
    t = np.arange(run.n_samples)
    off = np.abs(geo.wrap_relative(run.others_course[t, k] - heading))
    crossing = ((off >= min_crossing_deg) & (run.others_speed[t, k] > UNDER_WAY_SPEED)
                & (d[t, k] < dcpa_below_m))
    hit = np.flatnonzero(crossing & (phi[:, 2] < dcpa_below_m) & (phi[:, 3] != 0.0)
                         & (run.time - run.time[0] >= skip_s))
    return int(hit[0]) if len(hit) else int(np.argmin(phi[:, 2]))


def run_metrics(dataset: logs.Dataset, threshold: float = grading.DEFAULT_THRESHOLD,
                reward=None, demos: dict[str, np.ndarray] | None = None,
                progress: bool = True, navigation: str = routes.DEFAULT) -> pd.DataFrame:
    """Per run: grade, kept, mean reward per sample, closest approach, collision.

    The reward is averaged over the samples that have an action (all but each run's last, the
    samples of the demonstrations).

    Args:
        dataset: the runs (kept and rejected).
        threshold: the grade threshold.
        reward: ``reward(rudder, dest_angle, dcpa, max_dcpa_angle) -> (...)`` on continuous features
            (default: the school's hidden ground truth, :func:`shipstudy.school.groundtruth.reward`).
        demos: the demonstrations of this dataset (:func:`load_or_build`), whose per-sample
            features are reused for the runs they hold instead of being computed again.
        navigation: what the other runs' features are measured against (:func:`run_features`).

    Returns:
        DataFrame ``run_id, grade, kept, mean_reward, closest_m, collided, n_samples``.
    """
    if reward is None:
        from shipstudy.school import groundtruth

        reward = groundtruth.reward
    table = grading.grade_table(dataset, threshold).set_index("run_id")
    known = {} if demos is None else {str(r): i for i, r in enumerate(demos["run_ids"])}
    rows = []
    for run in progress_bar(dataset.runs, desc="run metrics", progress=progress, leave=False):
        phi = demos["features"][demos["sample_run"] == known[run.run_id]] if run.run_id in known else None
        if phi is None or len(phi) != run.n_samples - 1:  # not held, or demonstrations at Δ > 1
            phi = run_features(run, navigation)[:-1]
        gap = run.others_pos - run.own_pos[:, None, :]
        closest = float(np.hypot(gap[..., 0], gap[..., 1]).min()) if gap.shape[1] else np.inf
        rows.append({"run_id": run.run_id, "grade": table.loc[run.run_id, "grade"],
                     "kept": bool(table.loc[run.run_id, "kept"]),
                     "mean_reward": float(np.mean(reward(*phi.T))), "closest_m": closest,
                     "collided": closest < COLLISION_DISTANCE, "n_samples": run.n_samples})
    return pd.DataFrame(rows)


def compare_kept_rejected(metrics: pd.DataFrame) -> pd.DataFrame:
    """Kept against rejected runs: runs, mean reward per sample, collisions, closest approach."""
    group = metrics["kept"].map({True: "kept", False: "rejected"})
    out = metrics.groupby(group).agg(
        runs=("run_id", "count"), mean_grade=("grade", "mean"),
        mean_reward_per_sample=("mean_reward", "mean"), collisions=("collided", "sum"),
        collision_rate=("collided", "mean"), median_closest_m=("closest_m", "median"),
        min_closest_m=("closest_m", "min"))
    out = out.reindex(["kept", "rejected"])
    out.index.name = None
    return out
