"""Batched environments against the gym environment, the baseline's parts by hand, agents by name."""

import json

import gymnasium as gym
import numpy as np
import pandas as pd
import pytest
import torch

import shipstudy
from shipstudy import artifacts, config, states
from shipstudy.agents import agent_rewards, bc, dqn, penttinen, policies, registry, task, training_situations, vecenv
from shipstudy.errors import InputError
from shipstudy.irl.feature_reward import FeatureReward
from shipstudy.manoeuvres import basis
from shipstudy.school import groundtruth
from shipstudy.sim import episode, scenario, world as W
from shipstudy.sim.rewards import StateReward

LANE = [[-600, -300], [600, -300], [600, 9000], [-600, 9000]]


def gym_env(reward=None):
    return gym.make(shipstudy.ENV_ID, reward=reward).unwrapped


# ---------------------------------------------------------------------------------------------
# The batched environment is the gym environment
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("k", range(4))
def test_batched_env_equals_gym_env_on_a_seeded_rollout(k):
    table = np.random.default_rng(k).normal(size=states.N_STATES)
    sc = training_situations.encounter(np.random.default_rng(10 + k), n_vessels=k)
    sc.max_steps = 700  # random actions rarely arrive: the step limit ends the episode
    if k == 3:  # a channel: leaving it ends the episode with the penalty
        sc.channel, sc.agent.position = np.array(LANE, float), np.array([0.0, 0.0])
    env = gym_env(StateReward(table, channel=-3.0))
    obs, _ = env.reset(seed=0, options={"scenario": sc})
    venv = vecenv.ShipVecEnv(1, lambda rng: sc, vecenv.BatchStateReward(table, channel=-3.0))
    np.testing.assert_array_equal(venv.reset(seed=0)[0], obs)
    rng = np.random.default_rng(k)
    for t in range(sc.max_steps):
        a = int(rng.integers(0, 3))
        if t % 7 == 3:  # a rudder angle set directly now and then
            deg = float(rng.uniform(-35, 35))
            obs, r, term, trunc, info = env.step_rudder(deg)
            _, vr, vterm, vtrunc, vinfo = venv.step_rudder(np.array([deg]))
        else:
            obs, r, term, trunc, info = env.step(a)
            _, vr, vterm, vtrunc, vinfo = venv.step(np.array([a]))
        np.testing.assert_array_equal(vinfo["final_observation"][0], obs)
        assert (vr[0], vterm[0], vtrunc[0]) == (r, term, trunc)
        for event in ("arrived", "collided", "left_channel"):
            assert vinfo[event][0] == info[event]
        if term or trunc:
            break
    assert term or trunc
    assert vinfo["episodes"]["length"].tolist() == [t + 1]


def test_batched_env_auto_resets_and_reports_episodes():
    venv = vecenv.ShipVecEnv(3, training_situations.encounter_sampler(1),
                             vecenv.BatchStateReward(np.zeros(states.N_STATES)))
    venv.reset(seed=5)
    first = [s.agent.destination.copy() for s in venv.scenarios]
    ended = np.zeros(3, bool)
    for _ in range(3000):
        obs, _, term, trunc, info = venv.step(np.full(3, states.PORT))  # circles: never arrives
        ended |= term | trunc
        if ended.all():
            break
    assert ended.all() and (venv.steps < venv.max_steps).all()
    assert not any(np.array_equal(a, s.agent.destination) for a, s in zip(first, venv.scenarios))
    np.testing.assert_array_equal(obs, venv.observe())


def test_same_seed_same_scenarios():
    def starts(seed):
        v = vecenv.ShipVecEnv(4, training_situations.encounter_sampler(), n_slots=3)
        v.reset(seed=seed)
        return np.concatenate([v.world.destination.ravel(), v.world.others_pos.ravel()])

    np.testing.assert_array_equal(starts(1), starts(1))
    assert not np.array_equal(starts(1), starts(2))


def test_decision_interval_equals_stepping_by_hand():
    table = groundtruth.reward_vector()
    k, gamma, B = 5, 0.99, 4

    def sampler(rng):  # short episodes, so that some end inside a decision interval
        sc = training_situations.encounter(rng, 2)
        sc.max_steps = int(rng.integers(100, 300))
        return sc

    env = vecenv.DecisionInterval(vecenv.ShipVecEnv(B, sampler, vecenv.BatchStateReward(table)), k, gamma)
    ref = vecenv.ShipVecEnv(B, sampler, vecenv.BatchStateReward(table))
    obs, robs = env.reset(seed=3), ref.reset(seed=3)
    np.testing.assert_array_equal(obs, robs)
    rng = np.random.default_rng(0)
    n_ended = 0
    for _ in range(200):
        a = rng.integers(0, 3, B)
        obs, rew, term, trunc, info = env.step(a)
        total, disc, done = np.zeros(B), 1.0, np.zeros(B, bool)
        final, seconds = np.zeros((B, 4), np.float32), np.zeros(B)
        for j in range(k):
            o, r, t1, t2, _ = ref.step(a if j == 0 else np.full(B, states.KEEP), auto_reset=False)
            total += np.where(done, 0.0, disc * r)
            disc *= gamma
            final[~done] = o[~done]
            seconds[~done] += 1
            done |= t1 | t2
        np.testing.assert_allclose(rew, total, rtol=1e-12)
        np.testing.assert_allclose(info["discount"], gamma ** seconds)
        np.testing.assert_array_equal(info["final_observation"], final)
        if done.any():
            o[done] = ref.restart(np.flatnonzero(done))
        n_ended += done.sum()
        np.testing.assert_array_equal(obs, o)
    assert n_ended > 4


def test_encounters_converge_on_the_own_route():
    rng = np.random.default_rng(0)
    miss = []
    for _ in range(300):
        sc = training_situations.encounter(rng, n_vessels=1)
        d = np.hypot(*sc.agent.destination)
        assert training_situations.DESTINATION_RANGE[0] <= d <= training_situations.DESTINATION_RANGE[1]
        v = sc.vessels[0]
        assert np.hypot(*v.position) >= training_situations.MIN_START_DISTANCE
        # distance from the own ship's direct route (a segment) to the other ship's track (a line):
        # 0 if the segment's ends lie on both sides of the line, else the nearer end's distance
        u = shipstudy.geo.heading_vector(v.heading, 1.0)
        ends = np.array([[0.0, 0.0], sc.agent.destination]) - v.position
        side = ends[:, 0] * u[1] - ends[:, 1] * u[0]
        miss.append(0.0 if side[0] * side[1] <= 0 else np.abs(side).min())
    miss = np.array(miss)
    assert (miss == 0).mean() > 0.6  # most tracks cross the route itself
    assert np.median(miss) < training_situations.MEETING_SPREAD


# ---------------------------------------------------------------------------------------------
# The agents on the gym environment
# ---------------------------------------------------------------------------------------------


def test_q_agent_in_the_gym_env_repeats_the_batched_decisions():
    """The same network plays one scenario in both: the gym-side agent keeps between decisions."""
    table = groundtruth.reward_vector()
    ship = task.ShipTask(decision_interval=5)
    torch_seed_net = dqn.QNetwork(4, 3, (16,), W.OBSERVATION_LOW, W.OBSERVATION_HIGH)
    sc = training_situations.encounter(np.random.default_rng(4), n_vessels=1)
    batched = task.ship_env(table, lambda rng: sc, ship, n_envs=1, n_slots=1)
    out = dqn.evaluate(torch_seed_net.greedy, batched, seed=0)
    env = gym_env()
    ep = episode.run_episode(policies.QAgent(torch_seed_net, 5), sc, env=env)
    assert ep.steps == out["length"][0] == env.steps
    assert ep.reached == out["arrived"][0] and ep.collided == out["collided"][0]
    np.testing.assert_array_equal(ep.track.own_pos[-1], env.world.own_pos[0])


def test_autopilot_brings_the_ship_home_from_any_heading():
    env = gym_env()
    for heading in (0.0, 90.0, 179.0, 270.0):
        sc = {"agent": {"position": [0, 0], "heading": heading, "speed": 9.26, "destination": [0, 4000]},
              "vessels": [], "max_steps": 2000}
        ep = episode.run_episode(policies.Autopilot(), sc, env=env)
        turn = min(heading, 360 - heading)
        # straight run, the turn at the autopilot's rudder limit (20 deg: 1 deg/s, radius 530 m),
        # the detour of the turning circle (up to its diameter), and slack
        radius = 9.26 / np.radians(1.0)
        limit = (4000 - 250) / 9.26 + turn / 1.0 + 2 * radius / 9.26 * turn / 180 + 60
        assert ep.reached and ep.steps < limit


def test_step_applies_discrete_and_rudder_actions():
    env = gym_env()
    obs, _ = env.reset(seed=0)
    obs, *_ = episode.step(env, policies.TabularAgent(np.full(states.N_STATES, states.STARBOARD), "t"), obs)
    assert obs[0] == 6.0  # one window to starboard
    obs, *_ = episode.step(env, policies.Autopilot(kp=0, kd=0, limit=35), obs)
    assert obs[0] == 0.0


# ---------------------------------------------------------------------------------------------
# The earlier baseline's parts, by hand
# ---------------------------------------------------------------------------------------------


def one_ship_world(own_heading, other_pos, other_heading, other_speed=6.0, destination=(0.0, 9000.0)):
    return W.make_world([0.0, 0.0], own_heading, 9.26, destination, others_pos=[other_pos],
                        others_heading=[other_heading], others_speed=[other_speed])


def test_closest_ship_state_by_hand():
    s = penttinen.closest_ship_state(one_ship_world(0.0, [1000.0, 1000.0], 270.0))[0]
    np.testing.assert_allclose(s, [np.hypot(1000, 1000), 45.0, -90.0], rtol=1e-6)
    s = penttinen.closest_ship_state(one_ship_world(90.0, [0.0, -2000.0], 90.0))[0]
    np.testing.assert_allclose(s, [2000.0, 90.0, 0.0], atol=1e-4)  # on the starboard beam, same course
    none = W.make_world([0, 0], 0.0, 9.26, [0, 1000])
    np.testing.assert_array_equal(penttinen.closest_ship_state(none)[0], [penttinen.DISTANCE_CAP_M, 0, 0])


def test_risk_by_hand():
    head_on = one_ship_world(0.0, [0.0, 5000.0], 180.0)  # closing at 15.26 m/s: CPA 0 m in 328 s
    far = one_ship_world(0.0, [0.0, 20000.0], 180.0)  # CPA 0 m, but in 1311 s > 900 s
    passing = one_ship_world(0.0, [1500.0, 3000.0], 180.0)  # CPA 1500 m
    behind = one_ship_world(0.0, [0.0, -3000.0], 180.0)  # moving away: CPA in the past
    assert penttinen.risk(head_on)[0] and not penttinen.risk(far)[0]
    assert not penttinen.risk(passing)[0] and not penttinen.risk(behind)[0]
    # heading away from a head-on ship, but the course home still meets it: still a risk
    turned = one_ship_world(60.0, [0.0, 5000.0], 180.0)
    assert penttinen.risk(turned)[0]


def test_penttinen_reward_terms_by_hand():
    before = np.array([[1000.0, 30.0, 180.0], [1000.0, -40.0, 90.0]], np.float32)
    after = before.copy()
    after[:, 0] = [1000.0 - 9.26, 1000.0 + 9.26]
    parts = penttinen.reward_components(before, after, np.array([-10.0, -10.0]), np.array([90.0, 0.0]),
                                        np.array([False, True]), np.array([True, False]))
    np.testing.assert_allclose(parts["closing"], [-penttinen.CLOSING_WEIGHT, penttinen.CLOSING_WEIGHT], rtol=1e-5)
    np.testing.assert_allclose(parts["colregs"], [penttinen.COLREGS_PENALTY, 0.0])  # starboard ship, port rudder
    np.testing.assert_allclose(parts["course"], [penttinen.COURSE_WEIGHT * 0.5, 0.0])
    np.testing.assert_allclose(parts["collision"], [0.0, penttinen.COLLISION_PENALTY])
    np.testing.assert_allclose(parts["cleared"], [penttinen.CLEARED_BONUS, 0.0])


@pytest.mark.parametrize("rules", [penttinen.THESIS, penttinen.CPA], ids=["thesis", "cpa"])
def test_penttinen_env_learns_only_in_control(rules):
    env = penttinen.PenttinenVecEnv(vecenv.ShipVecEnv(8, training_situations.encounter_sampler(1), n_slots=1), rules)
    obs = env.reset(seed=0)
    assert obs.shape == (8, rules.observation_size) == (8, len(rules.state))
    seen_control = seen_auto = 0
    for _ in range(300):
        control = env.in_control.copy()
        np.testing.assert_array_equal(control, penttinen.in_control(env.env.world, rules))
        obs, r, term, trunc, info = env.step(np.full(8, 7))  # rudder 0 when in control
        np.testing.assert_array_equal(info["learn"], control)
        assert not (term & ~control).any()
        seen_control += control.sum()
        seen_auto += (~control).sum()
    assert seen_control > 0 and seen_auto > 0


# A ship coming the other way 300 m to starboard of the own ship's track, 6 km ahead; the own
# ship sails straight north at 9.26 m/s (rudder 0, both under the autopilot and for action 7),
# the other south at 6 m/s: at second t the distance is hypot(300, 6000 - 15.26 t).
OFFSET, AHEAD, CLOSING = 300.0, 6000.0, 9.26 + 6.0


def head_on_from_6_km():
    return scenario.parse({"agent": {"position": [0, 0], "heading": 0, "speed": 9.26, "destination": [0, 9000]},
                           "vessels": [{"position": [OFFSET, AHEAD], "heading": 180, "speed": 6.0}],
                           "max_steps": 800})


def test_thesis_rules_are_in_control_exactly_while_a_ship_is_within_2_nm():
    env = penttinen.PenttinenVecEnv(vecenv.ShipVecEnv(1, lambda rng: head_on_from_6_km(), n_slots=1),
                                    penttinen.THESIS)
    obs = env.reset(seed=0)
    learn, ended, seen = [], [], [obs[0]]
    for _ in range(700):
        obs, _, term, trunc, info = env.step(np.array([7]))  # rudder 0 when in control
        learn.append(bool(info["learn"][0]))
        ended.append(bool(term[0]))
        seen.append(obs[0])
    t = np.arange(701)
    along = AHEAD - CLOSING * t  # north offset of the other ship [m], second by second
    distance = np.hypot(OFFSET, along)
    # 2 nm = 3704 m: reached when 6000 - 15.26 t <= sqrt(3704^2 - 300^2) = 3691.83 m, t >= 151.26 s,
    # left when 15.26 t - 6000 > 3691.83 m, t > 635.1 s: the network steers seconds 152 to 635
    assert np.sqrt(3704.0 ** 2 - OFFSET ** 2) == pytest.approx(3691.83, abs=0.01)
    expected = np.zeros(700, bool)
    expected[152:636] = True
    np.testing.assert_array_equal(expected, distance[:700] <= penttinen.CONTROL_DISTANCE_M)
    np.testing.assert_array_equal(learn, expected)
    assert np.flatnonzero(ended).tolist() == [635]  # the hand-back ends the agent's episode
    # the observation: (distance, relative bearing), 2 numbers, by hand
    seen = np.array(seen)
    assert seen.shape == (701, 2)
    np.testing.assert_allclose(seen[:, 0], distance, rtol=1e-6)
    np.testing.assert_allclose(seen[:, 1], np.degrees(np.arctan2(OFFSET, along)), atol=1e-4)


def test_cpa_rules_take_over_at_once_on_the_same_ship_and_see_its_course():
    """CPA 300 m < 1000 m from the start, 6000 / 15.26 = 393.2 s ahead (< 900 s): in control from
    second 0 until the closest approach is past (second 393 the last)."""
    env = penttinen.PenttinenVecEnv(vecenv.ShipVecEnv(1, lambda rng: head_on_from_6_km(), n_slots=1),
                                    penttinen.CPA)
    obs = env.reset(seed=0)
    np.testing.assert_allclose(obs[0], [np.hypot(OFFSET, AHEAD), np.degrees(np.arctan2(OFFSET, AHEAD)), 180.0],
                               rtol=1e-6)
    learn = [bool(env.step(np.array([7]))[4]["learn"][0]) for _ in range(700)]
    assert np.flatnonzero(learn).tolist() == list(range(394))


@pytest.mark.parametrize("rules", [penttinen.THESIS, penttinen.CPA], ids=["thesis", "cpa"])
def test_penttinen_agent_in_the_gym_env_sails_as_the_batched_env(rules):
    torch.manual_seed(0)
    net = dqn.QNetwork(rules.observation_size, len(penttinen.RUDDER_ACTIONS), (16,), rules.obs_low, rules.obs_high)
    sc = training_situations.encounter(np.random.default_rng(4), n_vessels=1)
    out = dqn.evaluate(net.greedy, task.penttinen_env_maker(rules)(1, lambda rng: sc, 1), seed=0)
    env = gym_env()
    ep = episode.run_episode(policies.PenttinenAgent(net, rules), sc, env=env)
    assert ep.steps == out["length"][0] and ep.reached == out["arrived"][0] and ep.collided == out["collided"][0]
    assert out["length"][0] > 100
    with pytest.raises(ValueError, match="does not fit"):
        policies.PenttinenAgent(net, penttinen.CPA if rules is penttinen.THESIS else penttinen.THESIS)


def test_penttinen_rules_reject_bad_fields_and_round_trip():
    with pytest.raises(ValueError, match="trigger"):
        penttinen.PenttinenRules(trigger="radar")
    with pytest.raises(ValueError, match="state"):
        penttinen.PenttinenRules(state=("distance", "speed"))
    for rules in (penttinen.THESIS, penttinen.CPA):
        assert penttinen.PenttinenRules.from_dict(json.loads(json.dumps(rules.to_dict()))) == rules


# ---------------------------------------------------------------------------------------------
# Agents by name: smoke-trained, saved, reloaded
# ---------------------------------------------------------------------------------------------


STAND_IN_REWARDS = {None: np.random.default_rng(0).normal(size=states.N_STATES),
                    "thesis": np.random.default_rng(1).normal(size=states.N_STATES)}
"""Stand-ins for the tabular learned rewards: of the selected fit settings (None) and of the thesis's."""
STAND_IN_FEATURE_REWARD = FeatureReward(theta=np.random.default_rng(2).normal(size=basis.N_TERMS))
"""A stand-in for the reward learned under the simulator's dynamics (``irl-dqn``'s)."""


@pytest.fixture
def tiny(monkeypatch, tmp_path):
    """A profile with a tiny DQN budget, artifacts in tmp_path, open-water situations only, and
    stand-in learned rewards (the thesis's for the fit settings ``reward.THESIS``)."""
    from shipstudy.irl import reward

    def stand_in(prof, settings=None):
        key = None if settings is None else "thesis" if settings == reward.THESIS else repr(settings)
        return STAND_IN_REWARDS[key], {"params": {"stand-in": str(key)}}

    monkeypatch.setattr(config, "PROCESSED", tmp_path / "processed")
    monkeypatch.setattr(task, "channel_source", lambda prof: None)
    monkeypatch.setattr(agent_rewards, "learned_reward", stand_in)
    monkeypatch.setattr(agent_rewards, "mdp_reward", lambda prof: stand_in(prof))
    monkeypatch.setattr(agent_rewards, "feature_reward", lambda prof: (STAND_IN_FEATURE_REWARD,
                                                                  {"params": {"stand-in": "feature"}}))
    return config.Profile(name="test", dqn_steps=3200, dqn_eval_episodes=2, dqn_validation_episodes=2,
                          dqn_validations=2)


def sailed(agent, n: int = 40) -> tuple[np.ndarray, list]:
    """The observations ``(n, 4)`` the agent saw and its ``n`` actions in a seeded random encounter."""
    env = gym_env()
    obs, _ = env.reset(seed=1)
    agent.reset(env)
    seen, out = [], []
    for _ in range(n):
        seen.append(obs)
        out.append(agent.act(obs, env))
        obs, *_ = env.step(int(out[-1])) if agent.discrete else env.step_rudder(float(out[-1]))
    return np.array(seen), out


def q_values_by_hand(arrays: dict, x: np.ndarray) -> np.ndarray:
    """The Q-values ``(batch, n_actions)`` of a stored network, read from its arrays in NumPy (float64):
    each feature scaled by ``(x - centre) / half_range``, then ReLU layers and a linear output."""
    h = (x - arrays["q/centre"]) / arrays["q/half_range"]
    layers = sorted({int(k.split(".")[1]) for k in arrays if k.startswith("q/mlp.")})
    for i, k in enumerate(layers):
        h = h @ arrays[f"q/mlp.{k}.weight"].astype(float).T + arrays[f"q/mlp.{k}.bias"]
        h = np.maximum(h, 0.0) if i < len(layers) - 1 else h
    return h


@pytest.mark.parametrize("name", ["irl-dqn", "irl-dqn-mdp", "irl-dqn-thesis", "penttinen", "penttinen-cpa"])
def test_smoke_train_save_and_reload(tiny, name):
    arrays, record = registry.build(name, tiny, progress=False)
    assert np.isfinite(arrays["loss/loss"]).all() and len(arrays["loss/loss"]) > 0
    stored, stored_record = registry.load_or_build(tiny, name=name)  # the stage contract: read, not retrained
    assert stored_record["meta"] == record["meta"] and stored.keys() == arrays.keys()
    # the parameters stored are those asked for: the tiny budget, the agent's seed, its decisions
    params, ship = stored_record["params"], name in registry.SHIP_DQNS
    every = task.ShipTask.decision_interval if ship else 1
    assert params["agent"] == name and params["task"]["decision_interval"] == every
    assert params["dqn"]["total_steps"] == tiny.dqn_steps // every
    assert params["dqn"]["seed"] == task.training_seed(tiny) + (0 if ship else 1)
    assert params["dqn"]["gamma"] == pytest.approx(task.ShipTask.gamma ** every)
    n_inputs, n_actions = (4, 3) if ship else (registry.PENTTINEN_RULES[name].observation_size, 15)
    assert list(stored["q/shape"]) == [n_inputs, n_actions, *params["dqn"]["hidden"]]
    # the loaded agent is the stored network: its Q-values are the arrays' by hand
    agent = registry.load(name, tiny, train_if_missing=False)
    assert agent.name == name
    x = np.random.default_rng(0).uniform(stored["q/centre"] - stored["q/half_range"],
                                         stored["q/centre"] + stored["q/half_range"], (50, n_inputs))
    np.testing.assert_allclose(agent.q_network.q_values(x), q_values_by_hand(stored, x), rtol=1e-5, atol=1e-5)
    if not ship:
        assert agent.rules.to_dict() == params["rules"] == registry.PENTTINEN_RULES[name].to_dict()
        return
    # a ship DQN takes the greedy action of those Q-values every 5 s and keeps the rudder between
    assert agent.decision_interval == every
    seen, actions = sailed(agent)
    q = q_values_by_hand(stored, seen)
    top = np.sort(q, axis=1)
    clear = top[:, -1] - top[:, -2] > 1e-4  # no near tie that float32 rounding could flip
    decides = np.arange(len(actions)) % every == 0
    assert clear[decides].sum() >= decides.sum() // 2
    np.testing.assert_array_equal(np.array(actions)[decides & clear], q.argmax(axis=1)[decides & clear])
    assert all(a == states.KEEP for a in np.array(actions)[~decides])


def test_the_irl_dqns_differ_by_their_reward_only(tiny):
    names = ("irl-dqn", "irl-dqn-mdp", "irl-dqn-thesis")
    params = {name: registry.artifact_params(name, tiny) for name in names}
    rewards = {"irl-dqn": (STAND_IN_FEATURE_REWARD, "feature"), "irl-dqn-mdp": (STAND_IN_REWARDS[None], "None"),
               "irl-dqn-thesis": (STAND_IN_REWARDS["thesis"], "thesis")}
    for name, (r, key) in rewards.items():
        assert params[name]["reward"]["fingerprint"] == agent_rewards.reward_fingerprint(r)
        assert params[name]["reward"]["record"] == {"stand-in": key}
    same = lambda p: {k: v for k, v in p.items() if k not in ("agent", "reward")}  # noqa: E731
    assert same(params["irl-dqn"]) == same(params["irl-dqn-mdp"]) == same(params["irl-dqn-thesis"])


@pytest.mark.parametrize("name, rules", [("penttinen", penttinen.THESIS), ("penttinen-cpa", penttinen.CPA)])
def test_the_earlier_agents_record_their_rules(tiny, name, rules):
    params = registry.artifact_params(name, tiny)
    assert params["rules"] == rules.to_dict() and params["agent"] == name
    other = registry.artifact_params("penttinen-cpa" if name == "penttinen" else "penttinen", tiny)
    assert {k: v for k, v in params.items() if k not in ("agent", "rules")} == \
        {k: v for k, v in other.items() if k not in ("agent", "rules")}


def test_stale_artifact_is_retrained_or_refused(tiny):
    registry.build("irl-dqn", tiny, progress=False)
    bigger = config.Profile(name="test", dqn_steps=3520, dqn_eval_episodes=2, dqn_validation_episodes=2,
                            dqn_validations=2)
    with pytest.raises(InputError, match="stale"):
        registry.load("irl-dqn", bigger, train_if_missing=False)
    assert isinstance(registry.load("irl-dqn", bigger), policies.QAgent)
    record = artifacts.read_params(registry.artifact_path("irl-dqn", bigger))
    assert record["params"]["dqn"]["total_steps"] == 3520 // 5


def test_unknown_agent_name_lists_the_names():
    with pytest.raises(InputError, match="irl-dqn.*oracle"):
        registry.load("dqn")


def test_cli_rejects_bad_input(capsys):
    from shipstudy.__main__ import main

    assert main(["train", "--agent", "nobody"]) == 2
    assert "unknown agent 'nobody'" in capsys.readouterr().err
    assert main(["train", "--agent", "irl-dqn", "--steps", "0"]) == 2


def test_bc_learns_a_rule_and_round_trips():
    rng = np.random.default_rng(0)
    phi = rng.uniform(W.OBSERVATION_LOW, W.OBSERVATION_HIGH, (6000, 4)).astype(np.float32)
    actions = np.where(phi[:, 1] < -20, 0, np.where(phi[:, 1] > 20, 2, 1))  # steer towards the destination
    net, losses = bc.train_bc(phi, actions, bc.BCConfig(epochs=20, batch_size=256), seed=0)
    assert losses[-1] < 0.5 * losses[0]
    test = rng.uniform(W.OBSERVATION_LOW, W.OBSERVATION_HIGH, (2000, 4)).astype(np.float32)
    truth = np.where(test[:, 1] < -20, 0, np.where(test[:, 1] > 20, 2, 1))
    assert (net.greedy(test) == truth).mean() > 0.95
    again = policies.BCAgent(dqn.q_network_from_arrays(dqn.network_arrays(net)), greedy=True, decision_interval=1)
    assert [again.act(x) for x in test[:50]] == net.greedy(test[:50]).tolist()


def test_bc_agent_draws_actions_with_the_cloned_probabilities():
    net = dqn.QNetwork(4, 3, (4,))
    with torch.no_grad():  # constant logits log(0.1), log(0.7), log(0.2)
        for p in net.parameters():
            p.zero_()
        net.mlp[-1].bias.copy_(torch.log(torch.tensor([0.1, 0.7, 0.2])))
    agent = policies.BCAgent(net, seed=0, decision_interval=1)  # every second a decision
    freq = np.bincount([agent.act(np.zeros(4)) for _ in range(4000)], minlength=3) / 4000
    np.testing.assert_allclose(freq, [0.1, 0.7, 0.2], atol=0.03)
    assert policies.BCAgent(net, greedy=True).act(np.zeros(4)) == 1


def test_channel_situations_come_from_the_runs(tmp_path):
    from conftest import write_dataset

    from shipstudy.demos import logs

    runs = logs.load_dataset(write_dataset(tmp_path / "school", n_samples=700)).runs
    lane = np.array([[-3000, -3000], [3000, -3000], [3000, 9000], [-3000, 9000]], float)
    situations = training_situations.ChannelSituations(runs, lane)
    rng = np.random.default_rng(0)
    for _ in range(20):
        sc = situations(rng)
        run = next(r for r in runs if r.run_id == sc.source)
        t0 = int(np.flatnonzero((run.own_pos == sc.agent.position).all(axis=1))[0])
        t1 = int(np.flatnonzero((run.own_pos == sc.agent.destination).all(axis=1))[0])
        along = np.sum(np.hypot(*np.diff(run.own_pos[t0:t1 + 1], axis=0).T))
        low, high = training_situations.DESTINATION_RANGE
        assert low <= along <= high + 20 or t1 == len(run.own_pos) - 1
        assert sc.agent.heading == pytest.approx(run.own["heading_deg"].iloc[t0])
        np.testing.assert_array_equal([v.position for v in sc.vessels], run.others_pos[t0])
        assert sc.channel is lane
    assert situations.max_vessels == 2



def _uniform_bc_agent(seed):
    net = dqn.QNetwork(4, 3, (4,))
    with torch.no_grad():  # equal logits: every action drawn with probability 1/3
        for p in net.parameters():
            p.zero_()
    return policies.BCAgent(net, seed=seed)


def test_bc_plays_an_episode_by_the_environment_seed_alone():
    sc = training_situations.encounter(np.random.default_rng(3), n_vessels=1)
    sc.max_steps = 150

    def track(agent, seed):
        env = gym.make(shipstudy.ENV_ID)
        obs, _ = env.reset(seed=seed, options={"scenario": sc})
        agent.reset(env)
        rudders = []
        for _ in range(sc.max_steps):
            obs, _, term, trunc, _ = episode.step(env, agent, obs)
            rudders.append(float(env.unwrapped.world.own_rudder[0]))
            if term or trunc:
                break
        return rudders

    fresh = track(_uniform_bc_agent(0), seed=11)
    used = _uniform_bc_agent(5)  # another construction seed, and episodes played before
    track(used, seed=12)
    track(used, seed=13)
    assert track(used, seed=11) == fresh
    assert track(_uniform_bc_agent(0), seed=12) != fresh


def test_an_agents_episode_stream_is_fixed_by_the_seed_and_leaves_the_environments_alone():
    sc = training_situations.encounter(np.random.default_rng(3), n_vessels=1)

    def draws(agent, seed, played=0):
        env = gym.make(shipstudy.ENV_ID)
        for k in range(played):  # earlier episodes, other seeds
            env.reset(seed=100 + k, options={"scenario": sc})
            agent.reset(env)
            agent.controller.rng.random(7)
        env.reset(seed=seed, options={"scenario": sc})
        agent.reset(env)
        return agent.controller.rng.random(5).tolist(), env.unwrapped.np_random.random(3).tolist()

    env = gym.make(shipstudy.ENV_ID)
    env.reset(seed=11, options={"scenario": sc})
    untouched = env.unwrapped.np_random.random(3).tolist()
    fresh, env_draws = draws(policies.ExpertAgent(seed=0), 11)
    assert env_draws == untouched
    assert draws(policies.ExpertAgent(seed=5), 11, played=2)[0] == fresh
    assert draws(policies.ExpertAgent(seed=0), 12)[0] != fresh


def test_agents_trained_in_parallel_processes_equal_those_trained_one_by_one(monkeypatch, tmp_path):
    # The worker processes start afresh: they find the data folder through the environment only.
    # Ground-truth reward and open water alone, so nothing upstream has to be made.
    prof = config.Profile(name="test", dqn_steps=1600, dqn_eval_episodes=2, dqn_validation_episodes=2,
                          dqn_validations=2, channel_share=0.0)
    names = ["penttinen", "gt-dqn"]
    monkeypatch.setattr(config, "PROCESSED", tmp_path / "alone" / "processed")
    assert set(registry.build_all(names, prof, workers=1, progress=False)) == set(names)
    alone = {n: artifacts.load(registry.artifact_path(n, prof))[0] for n in names}

    monkeypatch.setenv("SHIPSTUDY_DATA", str(tmp_path / "parallel"))
    monkeypatch.setattr(config, "PROCESSED", tmp_path / "parallel" / "processed")
    seconds = registry.build_all(names, prof, workers=2, progress=False)
    assert list(seconds) == ["penttinen", "gt-dqn"]  # longest first (registry.LONGEST_FIRST)
    for n in names:
        path = registry.artifact_path(n, prof)
        assert path.is_relative_to(tmp_path / "parallel")
        together = artifacts.load(path)[0]
        assert together.keys() == alone[n].keys()
        for key in alone[n]:
            np.testing.assert_array_equal(together[key], alone[n][key], err_msg=f"{n}: {key}")
    assert registry.build_all(names, prof, workers=2, progress=False) == {}  # up to date: nothing built


def test_replicates_train_on_their_own_seed_and_file(monkeypatch):
    from shipstudy.demos import demonstrations

    prof = config.Profile(name="test", dqn_replicates=3, channel_share=0.0)
    # bc's parameters name its demonstrations' record; a stand-in spares building a school here
    monkeypatch.setattr(demonstrations, "load_or_build", lambda prof, delta: ({}, {"params": {"stand-in": delta}}))
    base = registry.artifact_params("gt-dqn", prof)["dqn"]["seed"]
    again = registry.artifact_params("gt-dqn", prof, replicate=2)["dqn"]["seed"]
    assert again == base + 2 * registry.REPLICATE_SEED_STEP
    assert registry.artifact_params("gt-dqn.r2", prof) == registry.artifact_params("gt-dqn", prof, replicate=2)
    assert registry.artifact_path("gt-dqn", prof, 2).name == "agent-gt-dqn-r2.npz"
    assert registry.artifact_path("gt-dqn.r2", prof).name == "agent-gt-dqn-r2.npz"
    assert registry.artifact_path("gt-dqn", prof).name == "agent-gt-dqn.npz"
    assert registry.replicate_jobs(["irl-dqn", "expert"], prof) == [("irl-dqn", 0), ("irl-dqn", 1), ("irl-dqn", 2),
                                                                   ("expert", 0)]
    # the earlier agents and bc have replicates too, each moved from its own first seed
    for name, key in (("penttinen", ("dqn", "seed")), ("bc", ("seed",))):
        first, second = (registry.artifact_params(name, prof, replicate=r) for r in (0, 1))
        for k in key:
            first, second = first[k], second[k]
        assert second == first + registry.REPLICATE_SEED_STEP, name
    assert registry.replicate_names(["irl-dqn", "expert", "bc"], prof) == ["irl-dqn.r1", "irl-dqn.r2", "bc.r1", "bc.r2"]
    for bad, match in (("expert.r1", "replicates"), ("irl-mpc.r1", "replicates"), ("nobody.r1", "unknown agent")):
        with pytest.raises(InputError, match=match):
            registry.check_name(bad)
    with pytest.raises(InputError, match="replicates"):
        registry.artifact_params("oracle", prof, replicate=1)
    with pytest.raises(InputError, match="is replicate 2, not 1"):
        registry.artifact_params("gt-dqn.r2", prof, replicate=1)


def test_ship_dqns_trained_as_ensembles_equal_those_trained_one_by_one(tiny, monkeypatch, tmp_path):
    tiny = config.Profile(**{**tiny.to_dict(), "dqn_replicates": 2, "dqn_steps": 1600})
    monkeypatch.setattr(registry, "REPLICATED", ("irl-dqn", "irl-dqn-thesis"))
    names = ["irl-dqn", "irl-dqn-thesis", "gt-dqn"]
    jobs = registry.replicate_jobs(names, tiny)  # 2 + 2 + 1 trainings of one task
    labels = {("irl-dqn", 0): "irl-dqn", ("irl-dqn", 1): "irl-dqn (replicate 1)", ("gt-dqn", 0): "gt-dqn",
              ("irl-dqn-thesis", 0): "irl-dqn-thesis", ("irl-dqn-thesis", 1): "irl-dqn-thesis (replicate 1)"}
    assert sorted(jobs) == sorted(labels)
    assert registry.build_all(names, tiny, progress=False, replicates=True, ensemble_size=1).keys() == \
        set(labels.values())
    alone = {j: artifacts.load(registry.artifact_path(j[0], tiny, j[1])) for j in jobs}
    monkeypatch.setattr(config, "PROCESSED", tmp_path / "ensembles")
    built = registry.build_all(names, tiny, progress=False, replicates=True, ensemble_size=3)
    assert list(built) == ["irl-dqn-thesis + irl-dqn-thesis (replicate 1) + irl-dqn",
                           "irl-dqn (replicate 1) + gt-dqn"]  # longest first, three at most
    for j in jobs:
        arrays, record = artifacts.load(registry.artifact_path(j[0], tiny, j[1]))
        assert record["params"] == alone[j][1]["params"]  # code fingerprint included: fresh for load_or_build
        assert arrays.keys() == alone[j][0].keys()
        for key in arrays:
            np.testing.assert_array_equal(arrays[key], alone[j][0][key], err_msg=f"{j}: {key}")
        assert record["meta"]["evaluation"] == alone[j][1]["meta"]["evaluation"]
        assert labels[j] in record["meta"]["ensemble"]
    assert registry.build_all(names, tiny, progress=False, replicates=True) == {}  # all up to date


def test_ensemble_groups_put_the_ship_dqns_of_one_task_together():
    params = {("irl-dqn", r): {"agent": "irl-dqn", "reward": r, "dqn": {"seed": r, "batch_size": 256}, "task": 1}
              for r in range(3)}
    params[("gt-dqn", 0)] = {"agent": "gt-dqn", "reward": 9, "dqn": {"seed": 0, "batch_size": 256}, "task": 1}
    params[("other", 0)] = {"agent": "other", "reward": 9, "dqn": {"seed": 0, "batch_size": 128}, "task": 1}
    jobs = [("penttinen", 0), *params, ("bc", 0)]
    assert registry.ensemble_groups(jobs, params, 3) == [
        [("irl-dqn", 0), ("irl-dqn", 1), ("irl-dqn", 2)], [("penttinen", 0)], [("gt-dqn", 0)], [("other", 0)],
        [("bc", 0)]]
    assert registry.ensemble_groups(jobs, params, 2) == [
        [("irl-dqn", 0), ("irl-dqn", 1)], [("irl-dqn", 2), ("gt-dqn", 0)], [("penttinen", 0)], [("other", 0)],
        [("bc", 0)]]
    assert registry.ensemble_groups(jobs, params, 1) == [[j] for j in jobs]


def test_the_replay_ratio_comparison_trains_the_irl_dqn_and_its_default_is_the_studys_training(tiny):
    from shipstudy.agents import replay_ratio

    candidates = {"default": {}, "1 step / 4 decisions": {"train_frequency": 4}}
    runs, curves = replay_ratio.compare(tiny, replicates=1, candidates=candidates, episodes=4, progress=False)
    assert runs["candidate"].tolist() == list(candidates) and runs["train_frequency"].tolist() == [2, 4]
    np.testing.assert_allclose(runs["gradient steps per simulator step"], [0.1, 0.05])
    arrays, _ = registry.load_or_build(tiny, name="irl-dqn", progress=False)  # the study's training at this budget
    default = curves[curves["candidate"] == "default"]
    np.testing.assert_array_equal(default["step"], arrays["validation/step"])
    np.testing.assert_array_equal(default["validation success"], arrays["validation/score"])
    assert (np.diff(default["training [s]"]) > 0).all() and (runs["training [s]"] > 0).all()
    assert (runs["training CPU [s]"] > 0).all() and runs["gradient steps"].tolist() == [
        tiny.dqn_steps // 10, tiny.dqn_steps // 20]
    table = replay_ratio.summary(runs)
    assert set(table["chosen"]) == {True, False}
    chosen = table.index[table["chosen"]][0]
    assert replay_ratio.reading(runs).startswith(f"Chosen: **{chosen}**")
    assert f"{table.loc[chosen, 'held-out success']:.3f}" in replay_ratio.reading(runs)
    from shipstudy.agents import plots

    fig = plots.replay_ratio_figure(curves)  # one line per candidate, against time and against steps
    assert [len(ax.get_lines()) for ax in fig.axes] == [len(candidates)] * 2


def test_the_replay_ratio_choice_is_the_fastest_within_one_standard_error_of_the_best():
    from shipstudy.agents import replay_ratio

    def runs(success, seconds):
        return pd.DataFrame([{"candidate": c, "held-out success": s, "training CPU [s]": t, "episodes": 100}
                             for c, ss, t in zip("abc", success, seconds) for s in ss])

    # best a: 0.8 over 200 episodes, standard error 0.028; b (0.78) is within it and faster, c is not
    assert replay_ratio.select(runs([(0.8, 0.8), (0.76, 0.8), (0.7, 0.72)], (100, 50, 10))) == "b"
    assert replay_ratio.select(runs([(0.8, 0.8), (0.7, 0.74), (0.7, 0.72)], (100, 50, 10))) == "a"


def test_replicate_readings_tell_agents_apart_only_where_seed_ranges_do_not_overlap():
    from shipstudy.agents import plots as agent_plots
    reps = pd.DataFrame({"agent": ["a"] * 3 + ["b"] * 3 + ["c"] * 3, "replicate": [0, 1, 2] * 3, "seed": range(9),
                         "1-ships success": [.9, .95, 1, .5, .6, .7, .1, .2, .9], "1-ships collision": [0.0] * 9})
    ranges = agent_plots.replicate_ranges(reps)
    assert ranges.loc["b", ("1-ships success", "mean")] == 60.0
    assert ranges.loc["c", ("1-ships success", "lowest")] == 10.0
    text = agent_plots.replicate_readings(ranges)
    assert "`a` (90-100 %) is above `b` (50-70 %)" in text
    assert "`a` (90-100 %) and `c` (10-90 %)" in text and "is above `c`" not in text
