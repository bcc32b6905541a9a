"""Ship dynamics against the Nomoto closed form, the batched world against the env, geo round trips."""

import numpy as np
import pytest

from shipstudy import geo
from shipstudy.sim import dynamics as D, world as W


def test_nomoto_heading_matches_closed_form():
    # Hold 15 deg of rudder from rest for 200 one-second steps.
    heading, rate = 10.0, 0.0
    hs = []
    for _ in range(200):
        heading, rate = D.nomoto_step(heading, rate, 15.0)
        hs.append(heading)
    t = np.arange(1, 201)
    # Analytic solution of T r' + r = K delta with r(0) = 0, written out here:
    # r(t) = K delta (1 - exp(-t/T)); psi(t) = psi0 + K delta (t - T (1 - exp(-t/T))).
    K, T, delta = 0.05, 30.0, 15.0
    expected = 10.0 + K * delta * (t - T * (1 - np.exp(-t / T)))
    np.testing.assert_allclose(hs, expected, rtol=0, atol=1e-9)
    assert rate == pytest.approx(K * delta * (1 - np.exp(-200 / T)))


def test_nomoto_decays_from_a_turn_when_rudder_centred():
    heading, rate = 0.0, 1.0
    for _ in range(30):
        heading, rate = D.nomoto_step(heading, rate, 0.0)
    assert rate == pytest.approx(np.exp(-1.0))  # one time constant
    assert heading == pytest.approx(30.0 * (1 - np.exp(-1.0)))  # integral of exp(-t/T)


def test_straight_run_and_steady_turn_radius():
    w = W.make_world([0, 0], 90.0, 9.26, [10000, 0])
    for _ in range(100):
        w = W.step(w, 0.0)
    np.testing.assert_allclose(w.own_pos[0], [926.0, 0.0], atol=1e-6)
    # Steady turn at 27 deg: yaw rate K*27 = 1.35 deg/s; radius = U / r = 9.26 / rad(1.35) ~ 393 m.
    w = W.make_world([0, 0], 0.0, 9.26, [10000, 0], own_rudder=27.0)
    pts = []
    for _ in range(267):  # one full circle takes 360 / 1.35 = 266.7 s
        w = W.step(w, 27.0)
        pts.append(w.own_pos[0])
    pts = np.array(pts)
    radius = (pts[:, 0].max() - pts[:, 0].min()) / 2
    assert radius == pytest.approx(9.26 / np.radians(1.35), rel=0.01)
    assert pts[:, 0].max() > 700  # turned to starboard (east) from a northern heading


def test_other_ships_straight_and_to_destination():
    w = W.make_world([0, 0], 0, 9.26, [0, 5000], others_pos=[[0, 3000], [1000, 0], [0, -100]],
                     others_heading=[270, 0, 0], others_speed=[6, 0, 5],
                     others_dest=[[np.nan, np.nan], [np.nan, np.nan], [0, -88]])
    for _ in range(3):
        w = W.step(w, 0.0)
    np.testing.assert_allclose(w.others_pos[0], [[-18, 3000], [1000, 0], [0, -88]], atol=1e-9)
    assert w.others_speed[0, 2] == 0.0  # arrived and stopped


def test_batched_step_equals_env_step():
    import gymnasium as gym

    import shipstudy  # noqa: F401  (registers the env)
    from shipstudy import states as S

    rng = np.random.default_rng(5)
    envs, obs = [], []
    for seed in range(16):
        env = gym.make("shipstudy/ShipNavigation-v0").unwrapped
        o, _ = env.reset(seed=seed)
        envs.append(env)
        obs.append(o)
    # One batched world holding the 16 situations (padded to 3 ships).
    n = 3
    def padded(attr, fill):
        out = np.full((16, n) + getattr(envs[0].world, attr).shape[2:], fill, float)
        for i, e in enumerate(envs):
            a = getattr(e.world, attr)[0]
            out[i, : a.shape[0]] = a
        return out
    batch = W.make_world(
        np.concatenate([e.world.own_pos for e in envs]), [e.world.own_heading[0] for e in envs],
        9.26, np.concatenate([e.world.destination for e in envs]), padded("others_pos", 0.0),
        padded("others_heading", 0.0), padded("others_speed", 0.0), padded("others_dest", np.nan),
        own_rudder=0.0, valid=padded("valid", 0.0).astype(bool))
    rudder_idx = np.full(16, 3)
    for _ in range(40):
        actions = rng.integers(0, 3, 16)
        rudder_idx = S.next_rudder_index(rudder_idx, actions)
        batch = W.step(batch, S.RUDDER_VALUES[rudder_idx])
        env_obs = np.array([e.step(int(a))[0] for e, a in zip(envs, actions)])
        np.testing.assert_allclose(W.observe(batch).astype(np.float32), env_obs, rtol=1e-6, atol=1e-3)
    np.testing.assert_allclose(batch.own_pos, np.concatenate([e.world.own_pos for e in envs]))


def test_geo_round_trip_and_distances():
    lat, lon = np.array([51.95, 52.02]), np.array([3.0, 4.0])
    x, y = geo.to_local(lat, lon)
    lat2, lon2 = geo.to_latlon(x, y)
    np.testing.assert_allclose(lat2, lat, atol=1e-9)
    np.testing.assert_allclose(lon2, lon, atol=1e-9)
    # One minute of latitude is about one nautical mile (1852 m) north at this latitude.
    x0, y0 = geo.to_local(52.0, 3.5)
    x1, y1 = geo.to_local(52.0 + 1 / 60, 3.5)
    assert (float(x0), float(y0)) == (pytest.approx(0.0, abs=1e-6), pytest.approx(0.0, abs=1e-6))
    assert float(y1 - y0) == pytest.approx(1855.0, rel=0.003)
    assert float(x1 - x0) == pytest.approx(0.0, abs=1e-6)


def test_angles_and_polygon():
    np.testing.assert_allclose(geo.wrap_relative([-180, 180, 190, -190, 360, 540]), [180, 180, -170, 170, 0, 180])
    np.testing.assert_allclose(geo.bearing([0, 1, 0, -1], [1, 0, -1, 0]), [0, 90, 180, 270])
    np.testing.assert_allclose(geo.heading_vector(90.0, 2.0), [2.0, 0.0], atol=1e-12)
    square = np.array([[0, 0], [10, 0], [10, 10], [0, 10]])
    np.testing.assert_array_equal(geo.points_in_polygon([[5, 5], [15, 5], [-1, 5], [5, 9.9]], square),
                                  [True, False, False, True])
