"""Ship dynamics against the Nomoto closed form, the batched world and the env against a per-ship
plain-Python reference, geo round trips."""

import math

import numpy as np
import pytest

from shipstudy import features, geo, states
from shipstudy.sim import dynamics, world as W


def test_nomoto_heading_matches_closed_form():
    # Hold 15 deg of rudder from rest for 200 one-second steps.
    heading, rate = 10.0, 0.0
    hs = []
    for _ in range(200):
        heading, rate = dynamics.nomoto_step(heading, rate, 15.0)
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
        heading, rate = dynamics.nomoto_step(heading, rate, 0.0)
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


# --- The batched world against a per-ship reference ----------------------------------------
# One situation is a dict, stepped one ship at a time in plain Python (math): the own ship by the
# closed-form Nomoto solution, the others on straight lines (those with a destination steer at it
# and stop on arrival), observed by features.observe_reference.


def reference_step(s: dict, rudder: float, dt: float = dynamics.DT) -> dict:
    """One situation after ``dt`` seconds with the own ship's rudder held at ``rudder`` [deg]."""
    K, T = dynamics.NOMOTO_K, dynamics.NOMOTO_T
    heading = float(dynamics.nomoto_heading_closed_form(dt, s["heading"], s["yaw_rate"], rudder))
    yaw_rate = K * rudder + (s["yaw_rate"] - K * rudder) * math.exp(-dt / T)
    mean = math.radians((s["heading"] + heading) / 2)  # along the mean of the step's headings
    x, y = s["pos"]
    step = s["speed"] * dt
    others = []
    for (ox, oy), h, v, dest in s["others"]:
        if dest is not None:
            dx, dy = dest[0] - ox, dest[1] - oy
            if math.hypot(dx, dy) > 1e-9:
                h = math.degrees(math.atan2(dx, dy)) % 360.0
            if math.hypot(dx, dy) <= v * dt:  # arrives within the step: stops on the destination
                others.append((tuple(dest), h, 0.0, dest))
                continue
        others.append(((ox + v * dt * math.sin(math.radians(h)), oy + v * dt * math.cos(math.radians(h))),
                       h, v, dest))
    return {**s, "pos": (x + step * math.sin(mean), y + step * math.cos(mean)), "heading": heading,
            "yaw_rate": yaw_rate, "rudder": rudder, "others": others}


def reference_observe(s: dict) -> tuple[float, ...]:
    """The four features of one situation from the plain-Python reference."""
    return features.observe_reference(s["rudder"], s["pos"], s["heading"], s["speed"], s["destination"],
                               [(pos, h, v) for pos, h, v, _ in s["others"]])


def random_situations(rng, B=16, n=3):
    """``B`` varied situations as reference dicts and as one batched world padded to ``n`` ships.

    Situation ``i`` has ``i % 4`` ships; each has no destination, a far one or one a few hundred
    metres off (reached during the test). Padding slots sit on the own ship, so a padding slot that
    leaked into the features would show.
    """
    situations = []
    arrays = {k: [] for k in ("others_pos", "others_heading", "others_speed", "others_dest", "valid")}
    for i in range(B):
        s = {"pos": tuple(rng.uniform(-2000, 2000, 2)), "heading": rng.uniform(0, 360),
             "yaw_rate": rng.uniform(-1, 1), "rudder": float(rng.choice(states.RUDDER_VALUES)),
             "speed": rng.uniform(5, 10), "destination": tuple(rng.uniform(-5000, 5000, 2)), "others": []}
        for j in range(i % 4):
            pos = np.asarray(s["pos"]) + rng.uniform(-3000, 3000, 2)
            kind = (i + j) % 3
            dest = (None if kind == 0 else pos + rng.uniform(-5000, 5000, 2) if kind == 1
                    else pos + 300 * np.array([np.sin(a := rng.uniform(0, 2 * np.pi)), np.cos(a)]))
            s["others"].append((tuple(pos), rng.uniform(0, 360), rng.uniform(3, 8),
                                None if dest is None else tuple(dest)))
        situations.append(s)
        pad = n - len(s["others"])
        arrays["others_pos"].append([o[0] for o in s["others"]] + [s["pos"]] * pad)
        arrays["others_heading"].append([o[1] for o in s["others"]] + [0.0] * pad)
        arrays["others_speed"].append([o[2] for o in s["others"]] + [5.0] * pad)
        arrays["others_dest"].append([o[3] or (np.nan, np.nan) for o in s["others"]] + [(np.nan, np.nan)] * pad)
        arrays["valid"].append([True] * len(s["others"]) + [False] * pad)
    world = W.make_world([s["pos"] for s in situations], [s["heading"] for s in situations],
                         [s["speed"] for s in situations], [s["destination"] for s in situations],
                         own_rudder=[s["rudder"] for s in situations],
                         own_yaw_rate=[s["yaw_rate"] for s in situations],
                         **{k: np.array(v) for k, v in arrays.items()})
    return situations, world


def assert_world_matches(world, situations):
    for b, s in enumerate(situations):
        np.testing.assert_allclose(world.own_pos[b], s["pos"], rtol=0, atol=1e-6)
        assert geo.wrap_relative(world.own_heading[b] - s["heading"]) == pytest.approx(0.0, abs=1e-9)
        assert world.own_yaw_rate[b] == pytest.approx(s["yaw_rate"], abs=1e-12)
        for j, (pos, _, v, _) in enumerate(s["others"]):
            np.testing.assert_allclose(world.others_pos[b, j], pos, rtol=0, atol=1e-6)
            assert world.others_speed[b, j] == v


def assert_observation_matches(obs, expected):
    """``obs`` ``(B, 4)`` against the reference's ``(B, 4)``; angles compared modulo 360."""
    obs, expected = np.asarray(obs, float), np.asarray(expected, float)
    np.testing.assert_array_equal(obs[:, 0], expected[:, 0])
    np.testing.assert_allclose(geo.wrap_relative(obs[:, 1] - expected[:, 1]), 0.0, atol=1e-4)
    np.testing.assert_allclose(obs[:, 2], expected[:, 2], rtol=1e-6, atol=1e-3)
    np.testing.assert_array_equal(obs[:, 3], expected[:, 3])


def test_batched_step_matches_per_ship_reference():
    rng = np.random.default_rng(5)
    situations, world = random_situations(rng)
    rudder_idx = np.array([int(np.flatnonzero(states.RUDDER_VALUES == s["rudder"])[0]) for s in situations])
    observed = []
    for _ in range(120):
        rudder_idx = np.clip(rudder_idx + rng.integers(-1, 2, len(situations)), 0, len(states.RUDDER_VALUES) - 1)
        rudders = states.RUDDER_VALUES[rudder_idx]
        world = W.step(world, rudders)
        situations = [reference_step(s, float(r)) for s, r in zip(situations, rudders)]
        assert_world_matches(world, situations)
        obs = W.observe(world)
        assert_observation_matches(obs, [reference_observe(s) for s in situations])
        observed.append(obs)
    # The comparison covered what it should: close encounters, evasive angles, arrivals.
    observed = np.array(observed)
    assert (observed[..., 2] < 1000).any() and (observed[..., 3] != 0).any()
    stopped = [v == 0 for s in situations for _, _, v, _ in s["others"]]
    assert any(stopped) and not all(stopped)


def test_env_step_matches_per_ship_reference():
    import gymnasium as gym

    import shipstudy  # noqa: F401  (registers the env)

    rng = np.random.default_rng(6)
    for seed in range(8):
        env = gym.make("shipstudy/ShipNavigation-v0").unwrapped
        env.reset(seed=seed)
        w, idx = env.world, env.rudder_index
        s = {"pos": tuple(w.own_pos[0]), "heading": float(w.own_heading[0]), "yaw_rate": float(w.own_yaw_rate[0]),
             "rudder": float(w.own_rudder[0]), "speed": float(w.own_speed[0]),
             "destination": tuple(w.destination[0]),
             "others": [(tuple(p), float(h), float(v), None if np.isnan(d[0]) else tuple(d))
                        for p, h, v, d in zip(w.others_pos[0], w.others_heading[0], w.others_speed[0],
                                              w.others_dest[0])]}
        for _ in range(40):
            action = int(rng.integers(0, 3))
            idx = min(max(idx + action - 1, 0), len(states.RUDDER_VALUES) - 1)  # port, keep, starboard
            obs = env.step(action)[0]
            s = reference_step(s, float(states.RUDDER_VALUES[idx]))
            expected = np.clip(reference_observe(s), env.observation_space.low, env.observation_space.high)
            assert_observation_matches(obs[None], expected[None].astype(np.float32))
            np.testing.assert_allclose(env.world.own_pos[0], s["pos"], rtol=0, atol=1e-6)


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
