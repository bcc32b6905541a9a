"""The compiled world (shipstudy.sim.world_compiled) against the NumPy reference: the same numbers, bit for bit.

Bit for bit where NumPy's ``sin`` and ``cos`` are the platform's libm (as numba's are): on a CPU
where NumPy takes its own vector code for them (AVX-512 builds), the two paths differ in the last
bits, and the floats are compared to 1e-9 relative instead.
"""

import math

import gymnasium as gym
import numpy as np
import pytest

import shipstudy
from shipstudy.agents import training_situations, vecenv
from shipstudy.evaluation import families
from shipstudy.geo import points_in_polygon
from shipstudy.sim import maps, scenario, world as W, world_compiled
from shipstudy.sim.rewards import StateReward

RUDDERS = np.array([-27.0, -15, -6, 0, 6, 15, 27])
_PROBE = np.random.default_rng(0).uniform(-10, 10, 10_000)
LIBM = bool((np.sin(_PROBE) == [math.sin(x) for x in _PROBE]).all()
            and (np.cos(_PROBE) == [math.cos(x) for x in _PROBE]).all())
"""Whether NumPy's sine and cosine are libm's here (then the two paths agree bit for bit)."""


def assert_same(actual, expected, err_msg=""):
    if LIBM or not np.issubdtype(np.asarray(expected).dtype, np.floating):
        np.testing.assert_array_equal(actual, expected, err_msg=err_msg)
    else:
        np.testing.assert_allclose(actual, expected, rtol=1e-9, atol=1e-9, err_msg=err_msg)
WORLD_FIELDS = ("own_pos", "own_heading", "own_yaw_rate", "own_rudder", "others_pos", "others_heading",
                "others_speed", "active", "destination", "clock")


def random_world(rng, B=400, n=3):
    """Situations with padding slots, ships with and without destinations, and 4-leg routes."""
    return W.make_world(rng.uniform(-3000, 3000, (B, 2)), rng.uniform(0, 360, B), rng.uniform(3, 10, B),
                        rng.uniform(-5000, 5000, (B, 2)), others_pos=rng.uniform(-4000, 4000, (B, n, 2)),
                        others_heading=rng.uniform(0, 360, (B, n)), others_speed=rng.uniform(0, 8, (B, n)),
                        own_rudder=rng.choice(RUDDERS, B), valid=rng.random((B, n)) < 0.8,
                        others_dest=np.where(rng.random((B, n, 1)) < 0.5, rng.uniform(-4000, 4000, (B, n, 2)),
                                             np.nan),
                        route=np.cumsum(rng.uniform(-3000, 3000, (B, 4, 2)), axis=1))


def test_step_is_the_reference_bit_for_bit_over_many_steps():
    rng = np.random.default_rng(0)
    a = b = random_world(rng)
    for _ in range(400):
        r = rng.choice(RUDDERS, a.batch_size) + rng.normal(0, 1, a.batch_size)
        a, b = W.step(a, r), world_compiled.step(b, r)
    for name in WORLD_FIELDS:
        assert_same(getattr(b, name), getattr(a, name), err_msg=name)
    assert (a.active > 1).any() and (a.others_speed == 0).any()  # waypoints passed, ships arrived


def test_step_leaves_the_world_alone_and_replays_recorded_ships():
    rng = np.random.default_rng(1)
    w = random_world(rng, B=5, n=2)
    T = 30
    replay = (np.array([[True, False]] * 5), rng.uniform(-100, 100, (5, 2, T, 2)), rng.uniform(0, 360, (5, 2, T)),
              rng.uniform(0, 5, (5, 2, T)))
    w = W.make_world(w.own_pos, w.own_heading, w.own_speed, w.destination, w.others_pos, w.others_heading,
                     w.others_speed, replay=replay)
    before = w.copy()
    a, b = W.step(w, 6.0), world_compiled.step(w, 6.0)
    for name in WORLD_FIELDS:
        assert_same(getattr(w, name), getattr(before, name))
        assert_same(getattr(b, name), getattr(a, name), err_msg=name)
    assert_same(b.others_pos[:, 0], replay[1][:, 0, 1])  # the recording's second 1


@pytest.mark.parametrize("edges", [False, True])
def test_observation_and_events_are_the_reference(edges):
    rng = np.random.default_rng(2)
    w = random_world(rng, B=600)
    for _ in range(50):
        w = W.step(w, rng.choice(RUDDERS, w.batch_size))
    channel = maps.channel_polygon("eurogeul")
    w.own_pos[::2] = channel.mean(axis=0) + rng.uniform(-3000, 3000, (300, 2))  # some in, some out
    rows = world_compiled.Channels(w.batch_size)
    for i in range(0, w.batch_size, 2):
        rows.set(i, channel)
    obs, events, closest = world_compiled.observe_events(w, rows, edges)
    inside = points_in_polygon(w.own_pos[::2], channel)
    assert 0 < inside.sum() < len(inside)
    expected = np.empty_like(obs)
    expected[1::2] = W.observe(w.take(np.arange(1, w.batch_size, 2)))
    expected[::2] = W.observe(w.take(np.arange(0, w.batch_size, 2)), channel if edges else None)
    assert_same(obs, expected)
    assert_same(events["arrived"], W.arrived(w))
    assert_same(events["collided"], W.collided(w))
    assert_same(closest, W.closest_distance(w))
    left = np.zeros(w.batch_size, bool)
    left[::2] = ~inside
    assert_same(events["left_channel"], left)
    # the channel rows' D_CPA is not what the other choice gives: with edges the edge enters the
    # trace, without them it stays out (so each parametrisation tells the two apart)
    other = W.observe(w.take(np.arange(0, w.batch_size, 2)), None if edges else channel)
    assert not np.array_equal(obs[::2, 2], other[:, 2])


def gym_rollout(compiled, situation, navigation, seed, steps=1500):
    env = gym.make(shipstudy.ENV_ID, compiled=compiled, navigation=navigation,
                   reward=StateReward(np.random.default_rng(9).normal(size=1715)))
    obs, info = env.reset(seed=seed, options=None if situation is None else {"scenario": situation})
    rng = np.random.default_rng(seed)
    out = [(obs, 0.0, info["state"])]
    for _ in range(steps):
        obs, r, term, trunc, info = env.step(int(rng.integers(0, 3)))
        out.append((obs, r, info["state"], info["min_distance"], info["waypoint"], term, trunc,
                    info["arrived"], info["collided"], info["left_channel"], info["grounded"]))
        if term or trunc:
            break
    return out


@pytest.mark.parametrize("family,navigation", [(None, "channel"), ("rotterdam", "channel"),
                                               ("rotterdam", "thesis"), ("solent-ais", "channel"),
                                               ("crossing-starboard", "routes")])
def test_gym_env_rollouts_are_the_reference(family, navigation):
    situation = None if family is None else families.load(family).variant(0, 3)
    for seed in (0, 1):
        a, b = gym_rollout(True, situation, navigation, seed), gym_rollout(False, situation, navigation, seed)
        assert len(a) == len(b) > 1
        for x, y in zip(a, b):
            assert_same(x[0], y[0])
            assert x[1:] == y[1:] or not LIBM and np.allclose(np.array(x[1:], float), np.array(y[1:], float),
                                                               rtol=1e-9)


def test_grounding_rollouts_are_the_reference():
    """A made-up coast 300 m off the start, random rudder: the compiled and NumPy environments run
    aground at the same second (and some seeds do not)."""
    coast = {"name": "coast", "max_steps": 900, "vessels": [],
             "land": [[[-9000.0, 300.0], [9000.0, 300.0], [9000.0, 6000.0], [-9000.0, 6000.0]]],
             "agent": {"position": [0.0, 0.0], "heading": 80.0, "speed": 9.26, "destination": [3000.0, 0.0]}}
    ends = []
    for seed in range(6):
        a, b = gym_rollout(True, coast, "channel", seed), gym_rollout(False, coast, "channel", seed)
        assert len(a) == len(b) > 1
        for x, y in zip(a, b):
            assert_same(x[0], y[0])
            assert x[1:] == y[1:] or not LIBM and np.allclose(np.array(x[1:], float), np.array(y[1:], float),
                                                               rtol=1e-9)
        ends.append(a[-1][-1])
    assert any(ends) and not all(ends)


def test_batched_env_rollouts_are_the_reference():
    rotterdam = scenario.load(families.load("rotterdam").variant(0, 0))
    sampler = training_situations.mixture_sampler([(1.0, training_situations.encounter_sampler(None, 3)),
                                                   (1.0, lambda rng: rotterdam)])
    reward = vecenv.BatchStateReward(np.random.default_rng(9).normal(size=1715))
    slots = max(3, len(rotterdam.vessels))
    envs = [vecenv.ShipVecEnv(16, sampler, reward, n_slots=slots, compiled=c) for c in (True, False)]
    first = [e.reset(seed=4) for e in envs]
    assert_same(*first)
    rng = np.random.default_rng(4)
    ended = 0
    for _ in range(600):
        a = rng.integers(0, 3, 16)
        (o1, r1, t1, u1, i1), (o2, r2, t2, u2, i2) = (e.step(a) for e in envs)
        for x, y in ((o1, o2), (r1, r2), (t1, t2), (u1, u2), (i1["final_observation"], i2["final_observation"]),
                     *((i1[k], i2[k]) for k in ("arrived", "collided", "left_channel", "terminal"))):
            assert_same(x, y)
        ended += len(i1["episodes"]["index"])
    assert ended > 10 and rotterdam.channel is not None and rotterdam.route is not None
