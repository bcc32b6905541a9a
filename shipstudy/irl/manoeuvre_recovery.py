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
