"""The gymnasium environment: API contract, determinism, scenarios and their validation."""

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import shipstudy
from shipstudy.sim import scenario
from shipstudy.sim.rewards import StateReward

CROSSING = {
    "name": "crossing",
    "agent": {"position": [0, 0], "heading": 0, "speed": 9.26, "destination": [0, 6000]},
    "vessels": [{"position": [2500, 2500], "heading": 270, "speed": 6.0}],
    "max_steps": 900,
}


def make(**kw):
    return gym.make(shipstudy.ENV_ID, **kw)


def test_check_env_passes():
    check_env(make().unwrapped)
    check_env(make(scenario=CROSSING).unwrapped)


def rollout(seed, n=300):
    env = make()
    obs, _ = env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    out = [obs]
    for _ in range(n):
        obs, r, term, trunc, _ = env.step(int(rng.integers(0, 3)))
        out.append(np.append(obs, r))
        if term or trunc:
            break
    return out


def test_same_seed_same_rollout_and_other_seed_differs():
    a, b, c = rollout(3), rollout(3), rollout(4)
    assert len(a) == len(b)
    for x, y in zip(a, b):
        np.testing.assert_array_equal(x, y)
    assert not np.array_equal(a[0], c[0])


def test_scenario_episode_reaches_destination_keeping_course():
    env = make(scenario={**CROSSING, "vessels": []})
    obs, info = env.reset(seed=0)
    np.testing.assert_allclose(obs, [0, 0, 4200, 0])
    steps, term = 0, False
    while not term:
        obs, r, term, trunc, info = env.step(1)
        steps += 1
        assert not trunc
    # 6000 m at 9.26 m/s, arriving within 250 m: ceil(5750 / 9.26) = 621 steps.
    assert info["arrived"] and r == 1.0 and steps == 621
    assert info["reward_components"]["arrival"] == 1.0


def test_collision_ends_episode():
    head_on = {**CROSSING, "vessels": [{"position": [0, 2000], "heading": 180, "speed": 6.0}]}
    env = make(scenario=head_on)
    env.reset(seed=0)
    for t in range(1, 400):
        obs, r, term, trunc, info = env.step(1)
        if term:
            break
    # Closing at 15.26 m/s from 2000 m; collision below 150 m: after ceil(1850 / 15.26) = 122 s.
    assert info["collided"] and r == -1.0 and t == 122


def test_leaving_the_channel_ends_episode_with_penalty():
    lane = {**CROSSING, "vessels": [], "channel": [[-300, -100], [300, -100], [300, 7000], [-300, 7000]]}
    env = make(scenario=lane)
    env.reset(seed=0)
    for _ in range(600):
        obs, r, term, trunc, info = env.step(2)  # hard to starboard: leaves the lane
        if term:
            break
    assert info["left_channel"] and r == -1.0


def test_actions_step_the_rudder_windows():
    env = make(scenario=CROSSING)
    env.reset(seed=0)
    seen = [env.step(2)[0][0] for _ in range(4)] + [env.step(0)[0][0] for _ in range(8)]
    assert seen == [6, 15, 27, 27, 15, 6, 0, -6, -15, -27, -27, -27]


def test_pluggable_state_reward_reports_components():
    table = np.arange(shipstudy.states.N_STATES, dtype=float)
    env = make(scenario=CROSSING, reward=StateReward(table, channel=-5.0))
    env.reset(seed=0)
    obs, r, *_, info = env.step(1)
    assert r == info["state"] == shipstudy.states.encode_observation(obs)
    assert set(info["reward_components"]) == {"state", "channel"}


def test_render_rgb_array():
    env = make(scenario=CROSSING, render_mode="rgb_array")
    env.reset(seed=0)
    env.step(1)
    img = env.render()
    assert img.ndim == 3 and img.shape[2] == 3 and img.dtype == np.uint8
    assert img.std() > 0


def test_scenario_yaml_and_latlon(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text("frame: latlon\nagent: {position: [51.98, 3.2], heading: 90, speed: 9.26, "
                    "destination: [51.98, 3.3]}\nvessels:\n  - {position: [51.99, 3.25], speed: 6, "
                    "destination: [51.96, 3.25]}\nmax_steps: 1000\n")
    sc = scenario.load(path)
    assert sc.name == "s" and sc.max_steps == 1000
    assert sc.vessels[0].heading == pytest.approx(180.0, abs=0.5)  # heading from destination
    assert 6000 < np.hypot(*(sc.agent.destination - sc.agent.position)) < 7000  # 0.1 deg lon ~ 6.9 km


@pytest.mark.parametrize("text, message", [
    ("agent: {position: [0, 0], heading: 0, speed: 9, destination: [0, 1]}\nvessels: []\nmax_step: 10\n",
     "unknown key 'max_step'"),
    ("agent: {position: [0, 0], heding: 0, speed: 9, destination: [0, 1]}\nvessels: []\nmax_steps: 10\n",
     "unknown key agent.'heding'"),
    ("agent: {position: [0, 0], heading: 0, speed: 9}\nvessels: []\nmax_steps: 10\n",
     "missing field agent.'destination'"),
    ("agent: {position: [0, 0], heading: 0, speed: fast, destination: [0, 1]}\nvessels: []\nmax_steps: 10\n",
     "agent.'speed' must be a number"),
    ("agent: {position: [0, 0], heading: 0, speed: 9, destination: [0, 1]}\n"
     "vessels: [{position: [1, 2], speed: 3}]\nmax_steps: 10\n",
     "missing field vessels\\[0\\].'heading'"),
    ("agent: {position: [0], heading: 0, speed: 9, destination: [0, 1]}\nvessels: []\nmax_steps: 10\n",
     "agent.'position' must be a pair of numbers"),
    ("agent: [1, 2\n", "not valid YAML"),
])
def test_scenario_errors_name_file_and_key(tmp_path, text, message):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(scenario.ScenarioError, match=message) as err:
        scenario.load(path)
    assert str(path) in str(err.value)


def test_the_observation_box_is_the_features_range_in_every_environment():
    """One home (shipstudy.sim.world): the rudder limit, relative angles, D_CPA up to its cap, the trace's angles."""
    from shipstudy import features
    from shipstudy.agents import vecenv
    from shipstudy.sim import dynamics, world
    from shipstudy.sim.env import ShipNavigationEnv

    env = ShipNavigationEnv()
    low = [-dynamics.RUDDER_LIMIT, -180.0, 0.0, features.TRACE_ANGLES.min()]
    high = [dynamics.RUDDER_LIMIT, 180.0, features.DCPA_CAP, features.TRACE_ANGLES.max()]
    assert env.observation_space.low.tolist() == low and env.observation_space.high.tolist() == high
    boxes = ((vecenv.ShipVecEnv.obs_low, vecenv.ShipVecEnv.obs_high), (world.OBSERVATION_LOW, world.OBSERVATION_HIGH))
    for box in boxes:
        np.testing.assert_array_equal(box[0], env.observation_space.low)
        np.testing.assert_array_equal(box[1], env.observation_space.high)
    far = world.clip_observation(np.array([[40.0, -200.0, 5000.0, 25.0]]))
    assert far.dtype == np.float32 and far.tolist() == [[35.0, -180.0, 4200.0, 20.0]]
