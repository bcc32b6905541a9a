"""How well a learned reward recovers a known one (thesis §5.2; the thesis itself had no known reward).

* :func:`reward_correlation`: Pearson correlation over states of the learned and the true reward;
* :func:`action_agreement`: how often a policy picks the demonstrated action.

The third measure, the expected value difference, is a computation over ``P`` and lives with the
other solvers (:func:`shipstudy.mdp.solvers.expected_value_difference`). The study's recovery
table (:func:`shipstudy.irl.reward.recovery`) puts the three side by side.
"""

from __future__ import annotations

import numpy as np

__all__ = ["reward_correlation", "action_agreement"]


def reward_correlation(true_reward, learned_reward) -> float:
    """Pearson correlation over states between two rewards (NaN if either is constant).

    Args:
        true_reward: ``(n_states,)``.
        learned_reward: ``(n_states,)``.
    """
    x = np.asarray(true_reward, dtype=float) - np.mean(true_reward)
    y = np.asarray(learned_reward, dtype=float) - np.mean(learned_reward)
    denominator = np.sqrt((x @ x) * (y @ y))
    return float(x @ y / denominator) if denominator > 0 else float("nan")


def action_agreement(policy_or_q, demos) -> float:
    """Fraction of demo ``(state, action)`` pairs whose action is the policy's choice in that state.

    Args:
        policy_or_q: action per state ``(n_states,)`` int, or action scores ``(n_states, n_actions)``
            (a stochastic policy or a Q table), whose argmax (lowest action on ties) is the choice.
        demos: ``(n_trajectories, length, 2+)`` of ``(state, action, ...)``.

    Returns:
        A fraction in [0, 1].
    """
    table = np.asarray(policy_or_q)
    choice = table.argmax(axis=1) if table.ndim == 2 else table.astype(np.int64)
    sa = np.asarray(demos)[..., :2].astype(np.int64).reshape(-1, 2)
    return float(np.mean(choice[sa[:, 0]] == sa[:, 1]))
