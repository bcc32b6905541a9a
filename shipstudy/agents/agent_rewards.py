"""The reward each agent steers by: one learned, or the school's hidden intent (thesis §4.2.2, §4.2.6).

:mod:`shipstudy.agents.registry` trains every agent on one of these: ``irl-dqn`` and ``irl-mpc`` on
the reward learned under the simulator's dynamics and selected from the held-out demonstrations
(:func:`feature_reward`), ``irl-dqn-mdp`` and ``irl-tabular`` on the tabular Deep-IRL reward selected
in ``P`` (:func:`mdp_reward`), ``irl-dqn-paper`` and ``irl-dqn-thesis`` on the fits of
:data:`shipstudy.irl.reward.PAPER` and :data:`shipstudy.irl.reward.THESIS`, and the references
``gt-dqn`` and ``oracle`` on the school's hidden intent (:func:`ground_truth_reward`). Each comes with
its record; :func:`reward_fingerprint` is what an agent's parameters record of it.
"""

from __future__ import annotations

import hashlib

import numpy as np

from shipstudy import config
from shipstudy.irl.feature_reward import FeatureReward


def learned_reward(prof: config.Profile, settings=None) -> tuple[np.ndarray, dict]:
    """The reward ``irl-dqn`` steers by, as a table ``(N_STATES, N_ACTIONS)`` over the 1715 states at
    the windows' values (fig. 5.4 and the recovery measures read it), and its record.

    ``settings``: a :class:`shipstudy.irl.reward.FitSettings` gives that tabular fit's reward instead
    (``(N_STATES,)`` or ``(N_STATES, N_ACTIONS)``).
    """
    if settings is not None:
        from shipstudy.irl import reward as stage

        arrays, record = stage.load_or_build(prof, settings=settings)
        return np.asarray(arrays["reward"], float), record
    reward, record = feature_reward(prof)
    return reward.action_table(), record


def feature_reward(prof: config.Profile):
    """The selected reward learned under the simulator's dynamics
    (:class:`shipstudy.irl.feature_reward.FeatureReward`, :func:`shipstudy.agents.selection.selected`)
    and its record (its ``params["selection"]`` names the candidate)."""
    from shipstudy.agents import selection

    name, reward, record = selection.selected(prof)
    return reward, {**record, "params": {**record["params"], "selection": name}}


def mdp_reward(prof: config.Profile) -> tuple[np.ndarray, dict]:
    """The tabular Deep-IRL reward selected in ``P`` (:func:`shipstudy.irl.sweep.selected_settings`), as
    :func:`learned_reward`."""
    from shipstudy.irl import sweep

    return learned_reward(prof, settings=sweep.selected_settings(prof))


def paper_reward(prof: config.Profile) -> tuple[np.ndarray, dict]:
    """The paper method's reward in the thesis's 1-s MDP (:data:`shipstudy.irl.reward.PAPER`),
    as :func:`learned_reward`."""
    from shipstudy.irl import reward as stage

    return learned_reward(prof, settings=stage.PAPER)


def thesis_reward(prof: config.Profile) -> tuple[np.ndarray, dict]:
    """The Deep-IRL reward fitted in the thesis's conditions (:data:`shipstudy.irl.reward.THESIS`),
    as :func:`learned_reward`."""
    from shipstudy.irl import reward as stage

    return learned_reward(prof, settings=stage.THESIS)


def ground_truth_reward(prof: config.Profile | None = None) -> tuple[np.ndarray, dict]:
    """The school's hidden reward per state (:func:`shipstudy.school.groundtruth.reward_vector`), for references."""
    from shipstudy.school import groundtruth

    return groundtruth.reward_vector(), {"params": {"source": "shipstudy.school.groundtruth.reward_vector"}}


def reward_fingerprint(reward) -> str:
    """A short hash of a reward's float64 bytes (a table, or a feature reward's arrays), recorded in the
    agents' parameters."""
    if isinstance(reward, FeatureReward):
        h = hashlib.sha256()
        for k, v in sorted(reward.to_arrays().items()):
            h.update(k.encode() + np.ascontiguousarray(v, float).tobytes())
        return h.hexdigest()[:16]
    return hashlib.sha256(np.ascontiguousarray(reward, float).tobytes()).hexdigest()[:16]


def reward_params(table, record: dict) -> dict:
    """What an agent's parameters record of its reward: its :func:`reward_fingerprint` and the parameters
    it was made with."""
    return {"fingerprint": reward_fingerprint(table), "record": (record or {}).get("params")}
