"""The tabular agents (shipstudy.agents.tabular) against MDPs solved by hand (thesis §2.3, §4.2.4).

``tabular.build`` is checked on a four-state MDP whose optimal action flips with the discount per
decision, and ``irl-tabular`` and ``oracle``, built by name, on a 1715-state MDP where the action
only moves the rudder window: its optimal policy is that of a seven-state chain, solved in closed
form. The estimated ``P`` is replaced by these MDPs, so nothing is sampled or trained.
"""

from dataclasses import asdict

import numpy as np
import pytest

from shipstudy import config, states
from shipstudy.agents import agent_rewards, registry, tabular
from shipstudy.agents.policies import TabularAgent
from shipstudy.irl import sweep
from shipstudy.mdp import transitions

GAMMA = 0.995
"""The per-second discount the tabular agents are said to use (the ship DQNs')."""


def four_states() -> np.ndarray:
    """State 0: action 0 to the absorbing state 1, action 1 to state 2 (then the absorbing state 3),
    action 2 stays. ``P[s, a, s']``."""
    P = np.zeros((4, 3, 4))
    P[0, 0, 1] = P[0, 1, 2] = P[0, 2, 0] = 1.0
    P[1, :, 1] = P[2, :, 3] = P[3, :, 3] = 1.0
    return P


@pytest.mark.parametrize("delta", [1, 5])
def test_build_is_value_iteration_at_the_rewards_interval(monkeypatch, delta):
    # Reward 1 a second forever in state 1, or 100 once in state 2. With the reward of the state
    # left, Q(0, 0) = g / (1 - g) and Q(0, 1) = 100 g for g = 0.995 ** delta: 199 against 99.5
    # at 1 s (the lasting reward wins), 39.4 against 97.5 at 5 s (the one-off wins).
    asked = []
    monkeypatch.setattr(transitions, "load_P", lambda prof, design: asked.append(design) or four_states())
    reward = np.array([0.0, 1.0, 100.0, 0.0])
    arrays, meta = tabular.build(reward, config.Profile(name="test"), delta)
    assert [d.step_seconds for d in asked] == [delta] and asked[0].name == ("plain" if delta == 1 else "plain-5s")
    g = GAMMA**delta
    assert tabular.GAMMA == GAMMA
    v1 = 1.0 / (1.0 - g)
    v0 = max(g * v1, 100.0 * g)
    q = np.array([[g * v1, 100.0 * g, g * v0], [1.0 + g * v1] * 3, [100.0] * 3, [0.0] * 3])
    np.testing.assert_allclose(arrays["q"], q, rtol=1e-8)
    np.testing.assert_allclose(arrays["values"], q.max(axis=1), rtol=1e-8)
    assert arrays["policy"][0] == (0 if delta == 1 else 1)
    np.testing.assert_array_equal(arrays["policy"], arrays["q"].argmax(axis=1))
    assert meta["seconds"] >= 0


END_REWARDS = np.array([1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.96])
"""A reward per rudder window: 1 at the port end, 0.96 at the starboard end, nothing between."""


def rudder_chain_P() -> np.ndarray:
    """``P[s, a, s']`` over the 1715 states: the action moves the rudder window (port, keep,
    starboard, stopped at the ends) and leaves the other windows where they are."""
    s = np.arange(states.N_STATES)
    w = states.window_indices(s)
    P = np.zeros((states.N_STATES, states.N_ACTIONS, states.N_STATES))
    for a in range(states.N_ACTIONS):
        moved = w.copy()
        moved[:, 0] = np.clip(w[:, 0] + a - 1, 0, states.SHAPE[0] - 1)
        P[s, a, np.ravel_multi_index(tuple(moved.T), states.SHAPE)] = 1.0
    return P


def chain_policy(g: float) -> np.ndarray:
    """The optimal action per rudder window in closed form: sail to one end and stay, whichever
    end is worth more from here (``g ** steps * reward / (1 - g)``); ties to the lowest action."""
    k = np.arange(7)
    value = np.maximum(g**k * END_REWARDS[0], g ** (6 - k) * END_REWARDS[6]) / (1.0 - g)
    q = END_REWARDS[:, None] + g * value[np.clip(k[:, None] + np.arange(3) - 1, 0, 6)]
    return q.argmax(axis=1)


@pytest.fixture
def chain(monkeypatch, tmp_path):
    """``irl-tabular`` on the selected candidates' interval, ``oracle`` on a reward with none, both
    the reward of :data:`END_REWARDS` on :func:`rudder_chain_P`; artifacts in tmp_path."""
    table = END_REWARDS[states.window_indices(np.arange(states.N_STATES))[:, 0]]
    settings = asdict(next(iter(sweep.candidates().values())))  # every candidate is at sweep.DECISION_INTERVAL
    P = rudder_chain_P()
    monkeypatch.setattr(config, "PROCESSED", tmp_path / "processed")
    monkeypatch.setattr(transitions, "load_P", lambda prof, design: P)
    monkeypatch.setattr(agent_rewards, "mdp_reward", lambda prof: (table, {"params": {"settings": settings}}))
    monkeypatch.setattr(agent_rewards, "ground_truth_reward", lambda prof=None: (table, {"params": {"source": "x"}}))
    return config.Profile(name="test")


def test_irl_tabular_decides_every_5_s_and_oracle_every_second(chain):
    # From rudder window 4 (6 deg) the port end is 4 windows away, the starboard one 2: at 1 s per
    # decision g^2 = 0.990 > 0.96 (port), at 5 s g^2 = 0.951 < 0.96 (starboard).
    assert sweep.DECISION_INTERVAL == 5
    expected = {"irl-tabular": (5, chain_policy(GAMMA**5)), "oracle": (1, chain_policy(GAMMA))}
    assert expected["irl-tabular"][1][4] == states.STARBOARD and expected["oracle"][1][4] == states.PORT
    rudder = states.window_indices(np.arange(states.N_STATES))[:, 0]
    observation = np.array([6.0, 0.0, 4200.0, 0.0])  # rudder window 4
    for name, (every, policy) in expected.items():
        arrays, record = registry.load_or_build(chain, name=name, progress=False)
        assert record["params"]["decision_interval"] == every and record["params"]["gamma"] == GAMMA
        np.testing.assert_array_equal(arrays["policy"], policy[rudder])
        agent = registry.load(name, chain, train_if_missing=False)
        assert isinstance(agent, TabularAgent) and agent.decision_interval == every
        agent.reset(None)
        acts = [agent.act(observation) for _ in range(10)]
        decide = np.arange(10) % every == 0
        assert all(a == policy[4] for a in np.array(acts)[decide])
        assert all(a == states.KEEP for a in np.array(acts)[~decide])
