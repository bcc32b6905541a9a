"""How well the rewards learned under the simulator's dynamics recover the school's intent: judging only.

The rewards of :mod:`shipstudy.irl.manoeuvre_reward` and :mod:`shipstudy.agents.mlirl` are chosen
on the held-out demonstrations (:mod:`shipstudy.agents.selection`); this module, which reads the
school's hidden intent (:mod:`shipstudy.school.groundtruth`), only reports how close they came,
after the choice:

* ``correlation``: Pearson's over the 1715 states at the windows' values (the thesis's grid);
* ``EPIC``: the EPIC distance (:mod:`shipstudy.irl.epic`) over a **coverage set** of transitions
  from real rollouts: the features every 5 s along the candidate plans of the held-out decisions
  (:data:`shipstudy.irl.manoeuvre_reward.EVALUATION`), so it holds the low D_CPA that risky plans
  reach, with each step's action (the rudder-window change), a decision's reward ``5 r(phi) + move``;
* ``EVD``: the intent's value lost by the reward's optimal policy in the estimated MDP at Δ = 5 s
  (:func:`shipstudy.irl.reward.recovery`), as the tabular fits are judged;
* ``D_CPA profile``: the mean reward in each D_CPA window over the other features.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from shipstudy import config, states
from shipstudy.irl import epic, manoeuvre_reward as trajectory_stage, reward as tabular
from shipstudy.irl.feature_reward import FeatureReward
from shipstudy.manoeuvres import rollout, stage
from shipstudy.school import groundtruth

COVERAGE = 4000
"""Transitions drawn (seeded) for the EPIC coverage set."""
DELTA = 5
"""Seconds per decision of the coverage transitions (the sample spacing along the plans)."""


def coverage(prof: config.Profile, n: int = COVERAGE, seed: int = 0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(phi (n, 4), action (n,), phi_next (n, 4))``: consecutive samples along the held-out plans."""
    arrays, _ = stage.load_or_build(prof, trajectory_stage.EVALUATION, runs="held_out", progress=False)
    f = arrays["features"][stage.split(arrays, "held_out")].astype(float)  # (D, P, S, 4)
    if rollout.OBSERVE_EVERY_S != DELTA:
        raise ValueError("the coverage set needs features every decision")
    before, after = f[:, :, :-1].reshape(-1, 4), f[:, :, 1:].reshape(-1, 4)
    w0 = states.feature_windows(before[:, 0], 0, 0, 0)[..., 0]
    w1 = states.feature_windows(after[:, 0], 0, 0, 0)[..., 0]
    action = (np.sign(w1 - w0) + 1).astype(int)
    pick = np.random.default_rng(np.random.SeedSequence([prof.seed, seed, 31])).choice(len(before), n, replace=False)
    return before[pick], action[pick], after[pick]


def truth() -> epic.Reward:
    """The intent as a decision's reward (no move cost)."""
    return epic.state_action(lambda phi: groundtruth.reward(*np.asarray(phi, float).T), 0.0, DELTA)


def judge(rewards: dict[str, FeatureReward], prof: config.Profile | None = None) -> pd.DataFrame:
    """Correlation, EPIC, EVD and the D_CPA profile of each named reward against the intent."""
    prof = prof or config.profile()
    phi, action, phi_next = coverage(prof)
    gamma = trajectory_stage.GAMMA ** DELTA
    evd = tabular.recovery({name: r.action_table() for name, r in rewards.items()}, prof, DELTA)
    true, grid = groundtruth.reward_vector(), states.decode_many(np.arange(states.N_STATES))
    rows = []
    for name, r in rewards.items():
        table = r.state_table()
        learned = epic.state_action(r.step, r.move, DELTA)
        rows.append({"reward": name, "correlation": float(np.corrcoef(table, true)[0, 1]),
                     "EPIC": epic.epic(learned, truth(), phi, action, phi_next, gamma),
                     "EVD": float(evd.loc[name, "EVD"]), "move": r.move,
                     **{f"mean at D_CPA {v:g} m": float(table[grid[:, 2] == v].mean()) for v in states.DCPA_VALUES}})
    return pd.DataFrame(rows).set_index("reward")


def references(prof: config.Profile | None = None) -> pd.DataFrame:
    """EVD of the references without a reward (always keep, zero reward) at Δ = 5 s, for the same table."""
    prof = prof or config.profile()
    table = tabular.recovery({}, prof, DELTA)
    return table.loc[["always keep", "zero reward"], ["EVD"]]


FLOORS = {"correlation": 0.7, "EPIC": 0.3}
"""The recovery the study asks of the selected reward (mean over its seeds): correlation at least,
EPIC at most."""


def seeds_table(rewards: dict[int, FeatureReward], prof: config.Profile | None = None) -> pd.DataFrame:
    """:func:`judge` of one candidate's fits, one row per seed, and their mean as the last row."""
    judged = judge({f"seed {seed}": r for seed, r in rewards.items()}, prof)
    judged.loc["mean"] = judged.mean()
    return judged


def readings_markdown(summary: pd.DataFrame, judged: pd.DataFrame, seeds: pd.DataFrame,
                      references: pd.DataFrame, chosen: str, criterion: str) -> str:
    """The reading of the selection and of its recovery, written from the tables it describes.

    ``summary`` is :func:`shipstudy.agents.selection.summary`; ``judged`` :func:`judge` of every
    candidate (seed 0); ``seeds`` :func:`seeds_table` of the chosen one; ``references``
    :func:`references`."""
    ranked = summary[criterion].sort_values(ascending=False)
    runner_up = ranked.index[1] if len(ranked) > 1 else None
    sd = summary.loc[chosen, f"{criterion} (sd)"]
    n_seeds = int(summary.loc[chosen, "seeds"])
    lines = [f"* **The choice** (held-out runs only): *{chosen}*, {ranked.iloc[0]:.3f} per held-out decision"
             f" (mean over {n_seeds} seed{'s' if n_seeds > 1 else ''}, sd {sd:.3f})"
             + (f", ahead of *{runner_up}* ({ranked.iloc[1]:.3f})." if runner_up else ".")]
    mean = seeds.loc["mean"]
    reached = [f"{k} {mean[k]:.2f} ({'meets' if (mean[k] >= v if k == 'correlation' else mean[k] <= v) else 'misses'}"
               f" the floor {'≥' if k == 'correlation' else '≤'} {v})" for k, v in FLOORS.items()]
    keep = float(references.loc["always keep", "EVD"])
    lines.append(f"* **Its recovery of the intent** (read after the choice): {', '.join(reached)}; its optimal"
                 f" policy in the Δ = 5 s MDP loses {mean['EVD']:.2f} of the intent's value where always keeping"
                 f" the rudder loses {keep:.2f}.")
    low, high = f"mean at D_CPA {states.DCPA_VALUES[0]:g} m", f"mean at D_CPA {states.DCPA_VALUES[-1]:g} m"
    below = mean[low] < mean[high]
    lines.append(f"* **Collision risk.** Its mean reward at the lowest D_CPA window ({states.DCPA_VALUES[0]:g} m) is"
                 f" {mean[low]:.2f}, {'below' if below else 'not below'} that at the highest"
                 f" ({states.DCPA_VALUES[-1]:g} m, {mean[high]:.2f}): the reward"
                 f" {'penalises' if below else 'does not penalise'} a close passing.")
    best = judged["correlation"].idxmax()
    if best != chosen:
        lines.append(f"* **Choice against judgement.** The candidate closest to the intent is *{best}* (correlation"
                     f" {judged.loc[best, 'correlation']:.2f}, EPIC {judged.loc[best, 'EPIC']:.2f}, seed 0), which the"
                     f" held-out criterion ranks at {criterion} {summary.loc[best, criterion]:.3f}: the demonstrations"
                     " alone do not pick it.")
    else:
        lines.append("* **Choice and judgement agree**: the chosen candidate is also the one closest to the intent"
                     " (seed 0).")
    return "\n".join(lines)
